<?xml version="1.0" encoding="UTF-8"?>
<genome version="2">
  <lrf orientation="90" range="109" threshold="244" />
  <horizontal>
    <sin>
      <sub>
        <segment_id />
        <time />
      </sub>
    </sin>
  </horizontal>
  <vertical>
    <sin>
      <add>
        <sin>
          <cos>
            <pi />
          </cos>
        </sin>
        <add>
          <mul>
            <adf />
            <const value="1.1140720050161836" />
          </mul>
          <cos>
            <lrf />
          </cos>
        </add>
      </add>
    </sin>
  </vertical>
</genome>
