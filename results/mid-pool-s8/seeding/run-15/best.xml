<?xml version="1.0" encoding="UTF-8"?>
<genome version="2">
  <lrf orientation="89" range="10" threshold="60" />
  <horizontal>
    <div>
      <div>
        <sin>
          <time />
        </sin>
        <cos>
          <const value="1.598750241797609" />
        </cos>
      </div>
      <sub>
        <sin>
          <mul>
            <lrf />
            <const value="0.7508332064543835" />
          </mul>
        </sin>
        <div>
          <sin>
            <time />
          </sin>
          <sin>
            <time />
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
                        <time />
                      </add>
                      <cos>
                        <const value="0.9026762387436846" />
                      </cos>
                    </add>
                    <cos>
                      <sub>
                        <segment_id />
                        <time />
                      </sub>
                    </cos>
                  </sub>
                </cos>
              </cos>
            </sub>
          </cos>
        </cos>
      </sub>
    </cos>
  </vertical>
</genome>
