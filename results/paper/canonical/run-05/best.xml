<?xml version="1.0" encoding="UTF-8"?>
<genome version="2">
  <lrf orientation="63" range="255" threshold="84" />
  <horizontal>
    <cos>
      <sub>
        <time />
        <segment_id />
      </sub>
    </cos>
  </horizontal>
  <vertical>
    <add>
      <sub>
        <sub>
          <cos>
            <sub>
              <lrf />
              <lrf />
            </sub>
          </cos>
          <div>
            <segment_id />
            <lrf />
          </div>
        </sub>
        <mul>
          <sub>
            <const value="1.3107493587913008" />
            <lrf />
          </sub>
          <add>
            <div>
              <time />
              <adf />
            </div>
            <cos>
              <time />
            </cos>
          </add>
        </mul>
      </sub>
      <cos>
        <add>
          <div>
            <add>
              <pi />
              <add>
                <const value="1.8101515272224695" />
                <lrf />
              </add>
            </add>
            <sin>
              <adf />
            </sin>
          </div>
          <sin>
            <pi />
          </sin>
        </add>
      </cos>
    </add>
  </vertical>
</genome>
