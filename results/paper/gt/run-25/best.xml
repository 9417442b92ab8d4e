<?xml version="1.0" encoding="UTF-8"?>
<genome version="2">
  <lrf orientation="130" range="141" threshold="95" />
  <horizontal>
    <sub>
      <cos>
        <sub>
          <time />
          <segment_id />
        </sub>
      </cos>
      <mul>
        <lrf />
        <mul>
          <lrf />
          <sub>
            <div>
              <sin>
                <pi />
              </sin>
              <time />
            </div>
            <cos>
              <add>
                <const value="1.6884252308554704" />
                <pi />
              </add>
            </cos>
          </sub>
        </mul>
      </mul>
    </sub>
  </horizontal>
  <vertical>
    <add>
      <sin>
        <adf />
      </sin>
      <mul>
        <lrf />
        <sub>
          <sin>
            <adf />
          </sin>
          <mul>
            <lrf />
            <sub>
              <sin>
                <adf />
              </sin>
              <cos>
                <segment_id />
              </cos>
            </sub>
          </mul>
        </sub>
      </mul>
    </add>
  </vertical>
</genome>
