<?xml version="1.0" encoding="UTF-8"?>
<genome version="2">
  <lrf orientation="89" range="224" threshold="111" />
  <horizontal>
    <div>
      <sin>
        <segment_id />
      </sin>
      <sub>
        <sin>
          <sin>
            <segment_id />
          </sin>
        </sin>
        <div>
          <sin>
            <segment_id />
          </sin>
          <cos>
            <div>
              <sin>
                <segment_id />
              </sin>
              <cos>
                <const value="1.598750241797609" />
              </cos>
            </div>
          </cos>
        </div>
      </sub>
    </div>
  </horizontal>
  <vertical>
    <cos>
      <sub>
        <add>
          <add>
            <time />
            <segment_id />
          </add>
          <cos>
            <const value="0.9026762387436846" />
          </cos>
        </add>
        <cos>
          <cos>
            <cos>
              <sub>
                <add>
                  <add>
                    <time />
                    <add>
                      <time />
                      <segment_id />
                    </add>
                  </add>
                  <cos>
                    <const value="0.9026762387436846" />
                  </cos>
                </add>
                <sin>
                  <adf />
                </sin>
              </sub>
            </cos>
          </cos>
        </cos>
      </sub>
    </cos>
  </vertical>
</genome>
