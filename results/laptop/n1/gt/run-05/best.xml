<?xml version="1.0" encoding="UTF-8"?>
<genome version="1">
  <lrf orientation="31" range="95" threshold="4" />
  <horizontal>
    <mul>
      <cos>
        <add>
          <add>
            <time />
            <const value="0.6020492521346847" />
          </add>
          <sin>
            <segment_id />
          </sin>
        </add>
      </cos>
      <sub>
        <cos>
          <segment_id />
        </cos>
        <add>
          <time />
          <const value="0.6020492521346847" />
        </add>
      </sub>
    </mul>
  </horizontal>
  <vertical>
    <add>
      <cos>
        <mul>
          <time />
          <const value="1.5859283104170863" />
        </mul>
      </cos>
      <mul>
        <pi />
        <sin>
          <sub>
            <pi />
            <adf />
          </sub>
        </sin>
      </mul>
    </add>
  </vertical>
</genome>
