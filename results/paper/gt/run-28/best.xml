<?xml version="1.0" encoding="UTF-8"?>
<genome version="2">
  <lrf orientation="62" range="56" threshold="240" />
  <horizontal>
    <add>
      <sin>
        <sub>
          <mul>
            <sin>
              <const value="1.2897205175756503" />
            </sin>
            <sub>
              <mul>
                <pi />
                <add>
                  <time />
                  <segment_id />
                </add>
              </mul>
              <segment_id />
            </sub>
          </mul>
          <add>
            <time />
            <segment_id />
          </add>
        </sub>
      </sin>
      <mul>
        <lrf />
        <sub>
          <cos>
            <const value="0.9579491319817655" />
          </cos>
          <sin>
            <mul>
              <cos>
                <sub>
                  <pi />
                  <sub>
                    <sin>
                      <const value="1.2897205175756503" />
                    </sin>
                    <sin>
                      <pi />
                    </sin>
                  </sub>
                </sub>
              </cos>
              <pi />
            </mul>
          </sin>
        </sub>
      </mul>
    </add>
  </horizontal>
  <vertical>
    <add>
      <sub>
        <cos>
          <segment_id />
        </cos>
        <mul>
          <sin>
            <sin>
              <const value="0.9633951450620302" />
            </sin>
          </sin>
          <segment_id />
        </mul>
      </sub>
      <sub>
        <mul>
          <sin>
            <const value="0.9633951450620302" />
          </sin>
          <div>
            <time />
            <adf />
          </div>
        </mul>
        <sin>
          <const value="0.033616240437514655" />
        </sin>
      </sub>
    </add>
  </vertical>
</genome>
