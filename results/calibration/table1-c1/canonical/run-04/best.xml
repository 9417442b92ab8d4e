<?xml version="1.0" encoding="UTF-8"?>
<genome version="2">
  <lrf orientation="39" range="252" threshold="209" />
  <horizontal>
    <div>
      <segment_id />
      <add>
        <mul>
          <mul>
            <const value="1.9426099596743378" />
            <lrf />
          </mul>
          <mul>
            <time />
            <mul>
              <time />
              <mul>
                <segment_id />
                <segment_id />
              </mul>
            </mul>
          </mul>
        </mul>
        <time />
      </add>
    </div>
  </horizontal>
  <vertical>
    <mul>
      <div>
        <add>
          <add>
            <sub>
              <const value="0.24357452954587355" />
              <const value="1.1071591343636826" />
            </sub>
            <add>
              <pi />
              <const value="0.6500427913518849" />
            </add>
          </add>
          <sub>
            <sub>
              <lrf />
              <lrf />
            </sub>
            <div>
              <pi />
              <lrf />
            </div>
          </sub>
        </add>
        <sin>
          <mul>
            <sub>
              <adf />
              <const value="1.7887312623943272" />
            </sub>
            <cos>
              <pi />
            </cos>
          </mul>
        </sin>
      </div>
      <sin>
        <add>
          <mul>
            <sub>
              <time />
              <lrf />
            </sub>
            <add>
              <pi />
              <adf />
            </add>
          </mul>
          <mul>
            <sin>
              <cos>
                <mul>
                  <mul>
                    <time />
                    <lrf />
                  </mul>
                  <cos>
                    <const value="1.1110154886736707" />
                  </cos>
                </mul>
              </cos>
            </sin>
            <cos>
              <lrf />
            </cos>
          </mul>
        </add>
      </sin>
    </mul>
  </vertical>
</genome>
