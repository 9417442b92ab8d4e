<?xml version="1.0" encoding="UTF-8"?>
<genome version="2">
  <lrf orientation="89" range="10" threshold="56" />
  <horizontal>
    <div>
      <sin>
        <time />
      </sin>
      <sub>
        <div>
          <add>
            <pi />
            <segment_id />
          </add>
          <cos>
            <mul>
              <const value="1.3076598493671518" />
              <segment_id />
            </mul>
          </cos>
        </div>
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
            <sin>
              <add>
                <sub>
                  <pi />
                  <lrf />
                </sub>
                <add>
                  <add>
                    <const value="1.0896527520282202" />
                    <const value="0.47590159622898964" />
                  </add>
                  <pi />
                </add>
              </add>
            </sin>
          </cos>
        </cos>
      </sub>
    </cos>
  </vertical>
</genome>
