<?xml version="1.0" encoding="UTF-8"?>
<genome version="2">
  <lrf orientation="246" range="228" threshold="28" />
  <horizontal>
    <sub>
      <sin>
        <cos>
          <sub>
            <cos>
              <time />
            </cos>
            <cos>
              <mul>
                <time />
                <time />
              </mul>
            </cos>
          </sub>
        </cos>
      </sin>
      <cos>
        <sub>
          <segment_id />
          <time />
        </sub>
      </cos>
    </sub>
  </horizontal>
  <vertical>
    <sub>
      <sin>
        <cos>
          <add>
            <adf />
            <const value="0.8137977757531012" />
          </add>
        </cos>
      </sin>
      <mul>
        <add>
          <pi />
          <segment_id />
        </add>
        <div>
          <const value="0.39767848385674376" />
          <segment_id />
        </div>
      </mul>
    </sub>
  </vertical>
</genome>
