<?xml version="1.0" encoding="UTF-8"?>
<genome version="2">
  <lrf orientation="128" range="8" threshold="84" />
  <horizontal>
    <add>
      <sin>
        <add>
          <add>
            <pi />
            <const value="1.9649746517762425" />
          </add>
          <cos>
            <lrf />
          </cos>
        </add>
      </sin>
      <mul>
        <lrf />
        <sub>
          <mul>
            <lrf />
            <pi />
          </mul>
          <cos>
            <div>
              <mul>
                <segment_id />
                <pi />
              </mul>
              <cos>
                <sub>
                  <sub>
                    <lrf />
                    <segment_id />
                  </sub>
                  <sin>
                    <add>
                      <sin>
                        <sin>
                          <mul>
                            <sub>
                              <lrf />
                              <segment_id />
                            </sub>
                            <const value="0.022933337778462626" />
                          </mul>
                        </sin>
                      </sin>
                      <sub>
                        <cos>
                          <segment_id />
                        </cos>
                        <cos>
                          <lrf />
                        </cos>
                      </sub>
                    </add>
                  </sin>
                </sub>
              </cos>
            </div>
          </cos>
        </sub>
      </mul>
    </add>
  </horizontal>
  <vertical>
    <sub>
      <cos>
        <sub>
          <div>
            <sub>
              <sub>
                <segment_id />
                <time />
              </sub>
              <sin>
                <adf />
              </sin>
            </sub>
            <cos>
              <div>
                <pi />
                <cos>
                  <pi />
                </cos>
              </div>
            </cos>
          </div>
          <mul>
            <div>
              <const value="1.3387787672191174" />
              <const value="1.7261248841128085" />
            </div>
            <const value="1.19580268550161" />
          </mul>
        </sub>
      </cos>
      <mul>
        <lrf />
        <mul>
          <adf />
          <pi />
        </mul>
      </mul>
    </sub>
  </vertical>
</genome>
