<?xml version="1.0" encoding="UTF-8"?>
<genome version="2">
  <lrf orientation="49" range="237" threshold="188" />
  <horizontal>
    <div>
      <sin>
        <sub>
          <div>
            <sin>
              <sub>
                <div>
                  <div>
                    <add>
                      <pi />
                      <const value="1.5055822422672496" />
                    </add>
                    <add>
                      <time />
                      <segment_id />
                    </add>
                  </div>
                  <div>
                    <sub>
                      <pi />
                      <pi />
                    </sub>
                    <sub>
                      <const value="0.7817984849823265" />
                      <const value="0.8308781423624652" />
                    </sub>
                  </div>
                </div>
                <div>
                  <add>
                    <time />
                    <segment_id />
                  </add>
                  <mul>
                    <time />
                    <sub>
                      <pi />
                      <time />
                    </sub>
                  </mul>
                </div>
              </sub>
            </sin>
            <div>
              <sub>
                <pi />
                <pi />
              </sub>
              <segment_id />
            </div>
          </div>
          <div>
            <sub>
              <sub>
                <pi />
                <time />
              </sub>
              <cos>
                <time />
              </cos>
            </sub>
            <mul>
              <time />
              <sub>
                <pi />
                <time />
              </sub>
            </mul>
          </div>
        </sub>
      </sin>
      <sin>
        <add>
          <sub>
            <pi />
            <segment_id />
          </sub>
          <add>
            <pi />
            <time />
          </add>
        </add>
      </sin>
    </div>
  </horizontal>
  <vertical>
    <sub>
      <sub>
        <sub>
          <sub>
            <const value="0.39004797758590337" />
            <sin>
              <pi />
            </sin>
          </sub>
          <adf />
        </sub>
        <adf />
      </sub>
      <mul>
        <adf />
        <segment_id />
      </mul>
    </sub>
  </vertical>
</genome>
