<?xml version="1.0" encoding="UTF-8"?>
<genome version="2">
  <lrf orientation="169" range="165" threshold="39" />
  <horizontal>
    <mul>
      <sin>
        <sub>
          <segment_id />
          <time />
        </sub>
      </sin>
      <sub>
        <mul>
          <sin>
            <sub>
              <segment_id />
              <time />
            </sub>
          </sin>
          <sin>
            <sin>
              <sub>
                <segment_id />
                <time />
              </sub>
            </sin>
          </sin>
        </mul>
        <sub>
          <sub>
            <div>
              <pi />
              <pi />
            </div>
            <sub>
              <segment_id />
              <time />
            </sub>
          </sub>
          <sub>
            <segment_id />
            <time />
          </sub>
        </sub>
      </sub>
    </mul>
  </horizontal>
  <vertical>
    <add>
      <cos>
        <mul>
          <add>
            <mul>
              <adf />
              <time />
            </mul>
            <cos>
              <div>
                <cos>
                  <cos>
                    <adf />
                  </cos>
                </cos>
                <mul>
                  <adf />
                  <time />
                </mul>
              </div>
            </cos>
          </add>
          <mul>
            <adf />
            <time />
          </mul>
        </mul>
      </cos>
      <mul>
        <adf />
        <time />
      </mul>
    </add>
  </vertical>
</genome>
