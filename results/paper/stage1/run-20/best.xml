<?xml version="1.0" encoding="UTF-8"?>
<genome version="2">
  <lrf orientation="116" range="16" threshold="66" />
  <horizontal>
    <sin>
      <add>
        <segment_id />
        <time />
      </add>
    </sin>
  </horizontal>
  <vertical>
    <div>
      <mul>
        <adf />
        <cos>
          <pi />
        </cos>
      </mul>
      <sub>
        <pi />
        <div>
          <add>
            <adf />
            <time />
          </add>
          <sub>
            <sin>
              <sub>
                <pi />
                <add>
                  <adf />
                  <time />
                </add>
              </sub>
            </sin>
            <sub>
              <cos>
                <pi />
              </cos>
              <cos>
                <adf />
              </cos>
            </sub>
          </sub>
        </div>
      </sub>
    </div>
  </vertical>
</genome>
