<?xml version="1.0" encoding="UTF-8"?>
<genome version="2">
  <lrf orientation="42" range="243" threshold="226" />
  <horizontal>
    <mul>
      <sin>
        <sub>
          <add>
            <const value="1.9271332243561041" />
            <segment_id />
          </add>
          <time />
        </sub>
      </sin>
      <add>
        <sub>
          <mul>
            <time />
            <const value="1.7030839226057064" />
          </mul>
          <sin>
            <time />
          </sin>
        </sub>
        <div>
          <sin>
            <const value="0.565645962632372" />
          </sin>
          <add>
            <add>
              <cos>
                <cos>
                  <add>
                    <const value="1.9271332243561041" />
                    <segment_id />
                  </add>
                </cos>
              </cos>
              <cos>
                <const value="1.4990782989791227" />
              </cos>
            </add>
            <sub>
              <add>
                <const value="1.9271332243561041" />
                <segment_id />
              </add>
              <time />
            </sub>
          </add>
        </div>
      </add>
    </mul>
  </horizontal>
  <vertical>
    <add>
      <add>
        <mul>
          <sin>
            <div>
              <pi />
              <adf />
            </div>
          </sin>
          <segment_id />
        </mul>
        <div>
          <adf />
          <pi />
        </div>
      </add>
      <sin>
        <sub>
          <mul>
            <time />
            <cos>
              <add>
                <segment_id />
                <const value="0.7212968503968635" />
              </add>
            </cos>
          </mul>
          <cos>
            <segment_id />
          </cos>
        </sub>
      </sin>
    </add>
  </vertical>
</genome>
