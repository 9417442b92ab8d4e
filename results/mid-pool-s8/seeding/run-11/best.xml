<?xml version="1.0" encoding="UTF-8"?>
<genome version="2">
  <lrf orientation="89" range="242" threshold="56" />
  <horizontal>
    <div>
      <sin>
        <time />
      </sin>
      <sub>
        <cos>
          <const value="1.598750241797609" />
        </cos>
        <div>
          <sin>
            <segment_id />
          </sin>
          <sin>
            <div>
              <sin>
                <const value="0.6571425456583861" />
              </sin>
              <cos>
                <const value="1.598750241797609" />
              </cos>
            </div>
          </sin>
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
            <sub>
              <add>
                <add>
                  <time />
                  <segment_id />
                </add>
                <sin>
                  <pi />
                </sin>
              </add>
              <cos>
                <cos>
                  <add>
                    <time />
                    <segment_id />
                  </add>
                </cos>
              </cos>
            </sub>
          </cos>
        </cos>
      </sub>
    </cos>
  </vertical>
</genome>
