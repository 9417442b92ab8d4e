<?xml version="1.0" encoding="UTF-8"?>
<genome version="2">
  <lrf orientation="50" range="244" threshold="239" />
  <horizontal>
    <mul>
      <cos>
        <sub>
          <div>
            <div>
              <mul>
                <time />
                <pi />
              </mul>
              <mul>
                <time />
                <time />
              </mul>
            </div>
            <mul>
              <time />
              <time />
            </mul>
          </div>
          <add>
            <add>
              <time />
              <segment_id />
            </add>
            <div>
              <pi />
              <time />
            </div>
          </add>
        </sub>
      </cos>
      <mul>
        <time />
        <pi />
      </mul>
    </mul>
  </horizontal>
  <vertical>
    <mul>
      <adf />
      <sin>
        <cos>
          <cos>
            <time />
          </cos>
        </cos>
      </sin>
    </mul>
  </vertical>
</genome>
