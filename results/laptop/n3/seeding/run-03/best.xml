<?xml version="1.0" encoding="UTF-8"?>
<genome version="1">
  <lrf orientation="132" range="100" threshold="177" />
  <horizontal>
    <sin>
      <add>
        <div>
          <sub>
            <sin>
              <const value="1.8291029138820052" />
            </sin>
            <mul>
              <segment_id />
              <const value="0.8226277056800271" />
            </mul>
          </sub>
          <mul>
            <pi />
            <mul>
              <const value="1.5287307416346214" />
              <const value="1.8291029138820052" />
            </mul>
          </mul>
        </div>
        <sub>
          <sin>
            <cos>
              <pi />
            </cos>
          </sin>
          <add>
            <cos>
              <pi />
            </cos>
            <sin>
              <segment_id />
            </sin>
          </add>
        </sub>
      </add>
    </sin>
  </horizontal>
  <vertical>
    <div>
      <cos>
        <sub>
          <cos>
            <adf />
          </cos>
          <sub>
            <adf />
            <time />
          </sub>
        </sub>
      </cos>
      <cos>
        <segment_id />
      </cos>
    </div>
  </vertical>
</genome>
