<?xml version="1.0" encoding="UTF-8"?>
<genome version="2">
  <lrf orientation="204" range="213" threshold="116" />
  <horizontal>
    <add>
      <add>
        <mul>
          <sin>
            <pi />
          </sin>
          <sin>
            <pi />
          </sin>
        </mul>
        <sin>
          <sin>
            <pi />
          </sin>
        </sin>
      </add>
      <sin>
        <sub>
          <div>
            <segment_id />
            <segment_id />
          </div>
          <mul>
            <time />
            <pi />
          </mul>
        </sub>
      </sin>
    </add>
  </horizontal>
  <vertical>
    <sin>
      <add>
        <cos>
          <mul>
            <sin>
              <mul>
                <sin>
                  <sub>
                    <div>
                      <mul>
                        <adf />
                        <segment_id />
                      </mul>
                      <sub>
                        <sin>
                          <sub>
                            <sin>
                              <segment_id />
                            </sin>
                            <cos>
                              <const value="1.7147724723729347" />
                            </cos>
                          </sub>
                        </sin>
                        <segment_id />
                      </sub>
                    </div>
                    <pi />
                  </sub>
                </sin>
                <cos>
                  <const value="0.8550916375732995" />
                </cos>
              </mul>
            </sin>
            <cos>
              <const value="0.8550916375732995" />
            </cos>
          </mul>
        </cos>
        <mul>
          <pi />
          <time />
        </mul>
      </add>
    </sin>
  </vertical>
</genome>
