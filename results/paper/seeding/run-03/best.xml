<?xml version="1.0" encoding="UTF-8"?>
<genome version="2">
  <lrf orientation="234" range="43" threshold="47" />
  <horizontal>
    <div>
      <div>
        <mul>
          <mul>
            <div>
              <sub>
                <const value="0.3630153686511739" />
                <const value="0.8244911919508833" />
              </sub>
              <cos>
                <cos>
                  <add>
                    <segment_id />
                    <time />
                  </add>
                </cos>
              </cos>
            </div>
            <const value="1.1196661463586197" />
          </mul>
          <add>
            <segment_id />
            <time />
          </add>
        </mul>
        <cos>
          <add>
            <segment_id />
            <time />
          </add>
        </cos>
      </div>
      <cos>
        <cos>
          <div>
            <mul>
              <const value="0.28993816316016363" />
              <add>
                <segment_id />
                <time />
              </add>
            </mul>
            <cos>
              <add>
                <segment_id />
                <time />
              </add>
            </cos>
          </div>
        </cos>
      </cos>
    </div>
  </horizontal>
  <vertical>
    <sub>
      <time />
      <div>
        <mul>
          <segment_id />
          <adf />
        </mul>
        <div>
          <const value="0.1885788787623892" />
          <div>
            <cos>
              <const value="0.3267873334052034" />
            </cos>
            <div>
              <const value="0.1885788787623892" />
              <sub>
                <time />
                <const value="0.6616856005222089" />
              </sub>
            </div>
          </div>
        </div>
      </div>
    </sub>
  </vertical>
</genome>
