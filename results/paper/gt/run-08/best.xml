<?xml version="1.0" encoding="UTF-8"?>
<genome version="2">
  <lrf orientation="19" range="180" threshold="224" />
  <horizontal>
    <add>
      <sin>
        <add>
          <time />
          <segment_id />
        </add>
      </sin>
      <mul>
        <lrf />
        <mul>
          <add>
            <pi />
            <time />
          </add>
          <cos>
            <mul>
              <segment_id />
              <time />
            </mul>
          </cos>
        </mul>
      </mul>
    </add>
  </horizontal>
  <vertical>
    <sub>
      <div>
        <adf />
        <mul>
          <cos>
            <const value="1.8547841075177847" />
          </cos>
          <div>
            <segment_id />
            <pi />
          </div>
        </mul>
      </div>
      <mul>
        <lrf />
        <mul>
          <add>
            <adf />
            <pi />
          </add>
          <add>
            <time />
            <add>
              <sin>
                <time />
              </sin>
              <sub>
                <pi />
                <segment_id />
              </sub>
            </add>
          </add>
        </mul>
      </mul>
    </sub>
  </vertical>
</genome>
