<?xml version="1.0" encoding="UTF-8"?>
<genome version="2">
  <lrf orientation="242" range="6" threshold="252" />
  <horizontal>
    <add>
      <add>
        <mul>
          <lrf />
          <div>
            <sin>
              <pi />
            </sin>
            <mul>
              <segment_id />
              <pi />
            </mul>
          </div>
        </mul>
        <sin>
          <sub>
            <cos>
              <cos>
                <const value="0.004784368925507154" />
              </cos>
            </cos>
            <mul>
              <time />
              <pi />
            </mul>
          </sub>
        </sin>
      </add>
      <mul>
        <lrf />
        <div>
          <mul>
            <sin>
              <pi />
            </sin>
            <sin>
              <pi />
            </sin>
          </mul>
          <mul>
            <sub>
              <div>
                <pi />
                <div>
                  <add>
                    <pi />
                    <pi />
                  </add>
                  <add>
                    <pi />
                    <segment_id />
                  </add>
                </div>
              </div>
              <cos>
                <cos>
                  <time />
                </cos>
              </cos>
            </sub>
            <cos>
              <add>
                <sub>
                  <lrf />
                  <lrf />
                </sub>
                <sin>
                  <pi />
                </sin>
              </add>
            </cos>
          </mul>
        </div>
      </mul>
    </add>
  </horizontal>
  <vertical>
    <sub>
      <sin>
        <add>
          <cos>
            <mul>
              <sin>
                <mul>
                  <adf />
                  <segment_id />
                </mul>
              </sin>
              <cos>
                <const value="0.8550916375732995" />
              </cos>
            </mul>
          </cos>
          <mul>
            <pi />
            <time />
          </mul>
        </add>
      </sin>
      <mul>
        <lrf />
        <cos>
          <cos>
            <add>
              <cos>
                <cos>
                  <time />
                </cos>
              </cos>
              <sin>
                <sin>
                  <mul>
                    <pi />
                    <pi />
                  </mul>
                </sin>
              </sin>
            </add>
          </cos>
        </cos>
      </mul>
    </sub>
  </vertical>
</genome>
