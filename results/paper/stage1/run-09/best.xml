<?xml version="1.0" encoding="UTF-8"?>
<genome version="2">
  <lrf orientation="123" range="44" threshold="248" />
  <horizontal>
    <mul>
      <add>
        <add>
          <add>
            <time />
            <add>
              <pi />
              <time />
            </add>
          </add>
          <add>
            <sub>
              <time />
              <pi />
            </sub>
            <segment_id />
          </add>
        </add>
        <div>
          <cos>
            <pi />
          </cos>
          <add>
            <pi />
            <time />
          </add>
        </div>
      </add>
      <sub>
        <div>
          <pi />
          <mul>
            <pi />
            <time />
          </mul>
        </div>
        <cos>
          <add>
            <segment_id />
            <time />
          </add>
        </cos>
      </sub>
    </mul>
  </horizontal>
  <vertical>
    <sub>
      <mul>
        <const value="1.140512820091212" />
        <cos>
          <div>
            <time />
            <pi />
          </div>
        </cos>
      </mul>
      <add>
        <segment_id />
        <mul>
          <segment_id />
          <adf />
        </mul>
      </add>
    </sub>
  </vertical>
</genome>
