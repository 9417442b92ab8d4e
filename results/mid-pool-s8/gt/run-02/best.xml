<?xml version="1.0" encoding="UTF-8"?>
<genome version="2">
  <lrf orientation="197" range="23" threshold="125" />
  <horizontal>
    <sub>
      <div>
        <sin>
          <time />
        </sin>
        <sub>
          <sin>
            <div>
              <sin>
                <time />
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
                    <const value="1.598750241797609" />
                  </cos>
                </div>
              </sub>
            </div>
          </sin>
          <div>
            <sin>
              <segment_id />
            </sin>
            <cos>
              <const value="1.598750241797609" />
            </cos>
          </div>
        </sub>
      </div>
      <mul>
        <lrf />
        <mul>
          <sub>
            <segment_id />
            <time />
          </sub>
          <mul>
            <cos>
              <pi />
            </cos>
            <mul>
              <cos>
                <cos>
                  <lrf />
                </cos>
              </cos>
              <add>
                <cos>
                  <pi />
                </cos>
                <sin>
                  <time />
                </sin>
              </add>
            </mul>
          </mul>
        </mul>
      </mul>
    </sub>
  </horizontal>
  <vertical>
    <add>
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
                  <cos>
                    <const value="0.9026762387436846" />
                  </cos>
                </add>
                <add>
                  <time />
                  <segment_id />
                </add>
              </sub>
            </cos>
          </cos>
        </sub>
      </cos>
      <mul>
        <lrf />
        <mul>
          <pi />
          <sin>
            <sin>
              <time />
            </sin>
          </sin>
        </mul>
      </mul>
    </add>
  </vertical>
</genome>
