<?xml version="1.0" encoding="UTF-8"?>
<genome version="2">
  <lrf orientation="2" range="79" threshold="217" />
  <horizontal>
    <sub>
      <mul>
        <cos>
          <add>
            <time />
            <segment_id />
          </add>
        </cos>
        <time />
      </mul>
      <cos>
        <div>
          <div>
            <add>
              <const value="0.2764240452381286" />
              <segment_id />
            </add>
            <cos>
              <time />
            </cos>
          </div>
          <add>
            <segment_id />
            <pi />
          </add>
        </div>
      </cos>
    </sub>
  </horizontal>
  <vertical>
    <div>
      <adf />
      <const value="1.9076688942968367" />
    </div>
  </vertical>
</genome>
