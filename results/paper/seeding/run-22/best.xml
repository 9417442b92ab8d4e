<?xml version="1.0" encoding="UTF-8"?>
<genome version="2">
  <lrf orientation="202" range="32" threshold="43" />
  <horizontal>
    <add>
      <cos>
        <const value="1.6081493556906106" />
      </cos>
      <sub>
        <time />
        <time />
      </sub>
    </add>
  </horizontal>
  <vertical>
    <mul>
      <sin>
        <mul>
          <cos>
            <cos>
              <adf />
            </cos>
          </cos>
          <add>
            <add>
              <lrf />
              <adf />
            </add>
            <add>
              <segment_id />
              <time />
            </add>
          </add>
        </mul>
      </sin>
      <sub>
        <cos>
          <add>
            <sin>
              <time />
            </sin>
            <sin>
              <lrf />
            </sin>
          </add>
        </cos>
        <div>
          <cos>
            <const value="0.6591221846824817" />
          </cos>
          <time />
        </div>
      </sub>
    </mul>
  </vertical>
</genome>
