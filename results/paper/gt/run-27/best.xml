<?xml version="1.0" encoding="UTF-8"?>
<genome version="2">
  <lrf orientation="69" range="118" threshold="5" />
  <horizontal>
    <add>
      <sub>
        <mul>
          <cos>
            <add>
              <time />
              <segment_id />
            </add>
          </cos>
          <time />
        </mul>
        <cos>
          <div>
            <cos>
              <mul>
                <const value="1.1685895000172986" />
                <const value="0.49084762122563386" />
              </mul>
            </cos>
            <add>
              <segment_id />
              <pi />
            </add>
          </div>
        </cos>
      </sub>
      <mul>
        <lrf />
        <div>
          <div>
            <pi />
            <segment_id />
          </div>
          <add>
            <div>
              <sin>
                <sub>
                  <lrf />
                  <const value="1.3707750206865938" />
                </sub>
              </sin>
              <const value="1.6540033840999944" />
            </div>
            <sin>
              <mul>
                <sin>
                  <div>
                    <segment_id />
                    <segment_id />
                  </div>
                </sin>
                <div>
                  <pi />
                  <lrf />
                </div>
              </mul>
            </sin>
          </add>
        </div>
      </mul>
    </add>
  </horizontal>
  <vertical>
    <add>
      <adf />
      <mul>
        <lrf />
        <div>
          <sin>
            <const value="0.04572661536496758" />
          </sin>
          <time />
        </div>
      </mul>
    </add>
  </vertical>
</genome>
