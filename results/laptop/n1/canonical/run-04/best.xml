<?xml version="1.0" encoding="UTF-8"?>
<genome version="1">
  <lrf orientation="186" range="66" threshold="3" />
  <horizontal>
    <add>
      <mul>
        <cos>
          <sin>
            <mul>
              <pi />
              <time />
            </mul>
          </sin>
        </cos>
        <sub>
          <sin>
            <cos>
              <time />
            </cos>
          </sin>
          <sin>
            <cos>
              <add>
                <time />
                <segment_id />
              </add>
            </cos>
          </sin>
        </sub>
      </mul>
      <div>
        <div>
          <sub>
            <sin>
              <lrf />
            </sin>
            <sub>
              <segment_id />
              <time />
            </sub>
          </sub>
          <cos>
            <add>
              <time />
              <segment_id />
            </add>
          </cos>
        </div>
        <sub>
          <sub>
            <lrf />
            <segment_id />
          </sub>
          <cos>
            <cos>
              <sin>
                <mul>
                  <pi />
                  <time />
                </mul>
              </sin>
            </cos>
          </cos>
        </sub>
      </div>
    </add>
  </horizontal>
  <vertical>
    <add>
      <sin>
        <time />
      </sin>
      <mul>
        <adf />
        <time />
      </mul>
    </add>
  </vertical>
</genome>
