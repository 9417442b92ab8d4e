<?xml version="1.0" encoding="UTF-8"?>
<genome version="2">
  <lrf orientation="61" range="90" threshold="127" />
  <horizontal>
    <mul>
      <div>
        <mul>
          <add>
            <mul>
              <pi />
              <sub>
                <const value="1.1199019802335046" />
                <const value="1.5490502185661823" />
              </sub>
            </mul>
            <mul>
              <sin>
                <sin>
                  <sub>
                    <time />
                    <segment_id />
                  </sub>
                </sin>
              </sin>
              <add>
                <pi />
                <sub>
                  <sub>
                    <time />
                    <pi />
                  </sub>
                  <const value="1.5490502185661823" />
                </sub>
              </add>
            </mul>
          </add>
          <segment_id />
        </mul>
        <pi />
      </div>
      <add>
        <sub>
          <sub>
            <pi />
            <pi />
          </sub>
          <mul>
            <segment_id />
            <add>
              <pi />
              <sub>
                <sin>
                  <time />
                </sin>
                <const value="1.5490502185661823" />
              </sub>
            </add>
          </mul>
        </sub>
        <cos>
          <sin>
            <add>
              <sub>
                <sub>
                  <pi />
                  <pi />
                </sub>
                <sub>
                  <sub>
                    <time />
                    <pi />
                  </sub>
                  <add>
                    <time />
                    <segment_id />
                  </add>
                </sub>
              </sub>
              <cos>
                <sub>
                  <time />
                  <segment_id />
                </sub>
              </cos>
            </add>
          </sin>
        </cos>
      </add>
    </mul>
  </horizontal>
  <vertical>
    <mul>
      <add>
        <pi />
        <sub>
          <cos>
            <mul>
              <segment_id />
              <adf />
            </mul>
          </cos>
          <adf />
        </sub>
      </add>
      <cos>
        <sin>
          <sub>
            <add>
              <sub>
                <pi />
                <pi />
              </sub>
              <cos>
                <time />
              </cos>
            </add>
            <adf />
          </sub>
        </sin>
      </cos>
    </mul>
  </vertical>
</genome>
