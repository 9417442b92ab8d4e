<?xml version="1.0" encoding="UTF-8"?>
<genome version="2">
  <lrf orientation="149" range="15" threshold="252" />
  <horizontal>
    <mul>
      <cos>
        <sin>
          <add>
            <sin>
              <segment_id />
            </sin>
            <time />
          </add>
        </sin>
      </cos>
      <mul>
        <cos>
          <mul>
            <mul>
              <mul>
                <lrf />
                <sin>
                  <sin>
                    <sin>
                      <sub>
                        <sin>
                          <add>
                            <segment_id />
                            <time />
                          </add>
                        </sin>
                        <add>
                          <pi />
                          <segment_id />
                        </add>
                      </sub>
                    </sin>
                  </sin>
                </sin>
              </mul>
              <sin>
                <const value="0.976739786137232" />
              </sin>
            </mul>
            <sin>
              <sin>
                <const value="0.976739786137232" />
              </sin>
            </sin>
          </mul>
        </cos>
        <sin>
          <cos>
            <add>
              <segment_id />
              <time />
            </add>
          </cos>
        </sin>
      </mul>
    </mul>
  </horizontal>
  <vertical>
    <sub>
      <sub>
        <sin>
          <mul>
            <add>
              <sub>
                <sin>
                  <time />
                </sin>
                <sin>
                  <lrf />
                </sin>
              </sub>
              <sin>
                <pi />
              </sin>
            </add>
            <sin>
              <lrf />
            </sin>
          </mul>
        </sin>
        <sin>
          <pi />
        </sin>
      </sub>
      <adf />
    </sub>
  </vertical>
</genome>
