<?xml version="1.0" encoding="UTF-8"?>
<genome version="2">
  <lrf orientation="138" range="75" threshold="38" />
  <horizontal>
    <sin>
      <mul>
        <sub>
          <mul>
            <sub>
              <div>
                <sin>
                  <segment_id />
                </sin>
                <sin>
                  <mul>
                    <sin>
                      <div>
                        <segment_id />
                        <sin>
                          <time />
                        </sin>
                      </div>
                    </sin>
                    <segment_id />
                  </mul>
                </sin>
              </div>
              <sin>
                <sin>
                  <time />
                </sin>
              </sin>
            </sub>
            <segment_id />
          </mul>
          <sin>
            <mul>
              <sub>
                <segment_id />
                <div>
                  <segment_id />
                  <segment_id />
                </div>
              </sub>
              <segment_id />
            </mul>
          </sin>
        </sub>
        <segment_id />
      </mul>
    </sin>
  </horizontal>
  <vertical>
    <add>
      <mul>
        <add>
          <time />
          <adf />
        </add>
        <cos>
          <add>
            <time />
            <segment_id />
          </add>
        </cos>
      </mul>
      <cos>
        <add>
          <time />
          <segment_id />
        </add>
      </cos>
    </add>
  </vertical>
</genome>
