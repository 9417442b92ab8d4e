<?xml version="1.0" encoding="UTF-8"?>
<genome version="2">
  <lrf orientation="193" range="157" threshold="15" />
  <horizontal>
    <mul>
      <cos>
        <sin>
          <sub>
            <segment_id />
            <time />
          </sub>
        </sin>
      </cos>
      <mul>
        <div>
          <cos>
            <lrf />
          </cos>
          <sin>
            <add>
              <time />
              <segment_id />
            </add>
          </sin>
        </div>
        <div>
          <add>
            <pi />
            <lrf />
          </add>
          <cos>
            <pi />
          </cos>
        </div>
      </mul>
    </mul>
  </horizontal>
  <vertical>
    <sub>
      <add>
        <adf />
        <cos>
          <sub>
            <add>
              <sub>
                <add>
                  <adf />
                  <adf />
                </add>
                <sin>
                  <cos>
                    <time />
                  </cos>
                </sin>
              </sub>
              <cos>
                <cos>
                  <sub>
                    <const value="1.0738955817864209" />
                    <segment_id />
                  </sub>
                </cos>
              </cos>
            </add>
            <mul>
              <mul>
                <lrf />
                <const value="1.459275322598723" />
              </mul>
              <mul>
                <segment_id />
                <pi />
              </mul>
            </mul>
          </sub>
        </cos>
      </add>
      <sin>
        <cos>
          <time />
        </cos>
      </sin>
    </sub>
  </vertical>
</genome>
