<?xml version="1.0" encoding="UTF-8"?>
<genome version="2">
  <lrf orientation="13" range="100" threshold="220" />
  <horizontal>
    <div>
      <mul>
        <add>
          <add>
            <mul>
              <segment_id />
              <lrf />
            </mul>
            <mul>
              <segment_id />
              <lrf />
            </mul>
          </add>
          <time />
        </add>
        <pi />
      </mul>
      <cos>
        <sub>
          <sub>
            <const value="1.6502897605311568" />
            <segment_id />
          </sub>
          <sub>
            <const value="1.5539239278663535" />
            <time />
          </sub>
        </sub>
      </cos>
    </div>
  </horizontal>
  <vertical>
    <add>
      <add>
        <mul>
          <pi />
          <segment_id />
        </mul>
        <cos>
          <adf />
        </cos>
      </add>
      <add>
        <segment_id />
        <add>
          <adf />
          <time />
        </add>
      </add>
    </add>
  </vertical>
</genome>
