<?xml version="1.0" encoding="UTF-8"?>
<genome version="2">
  <lrf orientation="244" range="69" threshold="241" />
  <horizontal>
    <sub>
      <div>
        <sub>
          <time />
          <pi />
        </sub>
        <add>
          <mul>
            <pi />
            <sub>
              <time />
              <time />
            </sub>
          </mul>
          <sin>
            <sin>
              <add>
                <time />
                <segment_id />
              </add>
            </sin>
          </sin>
        </add>
      </div>
      <sin>
        <mul>
          <sin>
            <sin>
              <mul>
                <sin>
                  <sin>
                    <const value="1.8941799392873973" />
                  </sin>
                </sin>
                <pi />
              </mul>
            </sin>
          </sin>
          <pi />
        </mul>
      </sin>
    </sub>
  </horizontal>
  <vertical>
    <add>
      <sin>
        <cos>
          <mul>
            <time />
            <cos>
              <adf />
            </cos>
          </mul>
        </cos>
      </sin>
      <sub>
        <pi />
        <mul>
          <mul>
            <pi />
            <time />
          </mul>
          <adf />
        </mul>
      </sub>
    </add>
  </vertical>
</genome>
