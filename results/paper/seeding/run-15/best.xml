<?xml version="1.0" encoding="UTF-8"?>
<genome version="2">
  <lrf orientation="139" range="245" threshold="106" />
  <horizontal>
    <sin>
      <sub>
        <sub>
          <time />
          <pi />
        </sub>
        <sub>
          <cos>
            <const value="0.6299028815123939" />
          </cos>
          <add>
            <div>
              <sin>
                <sin>
                  <mul>
                    <cos>
                      <segment_id />
                    </cos>
                    <div>
                      <time />
                      <time />
                    </div>
                  </mul>
                </sin>
              </sin>
              <sub>
                <sub>
                  <sin>
                    <sub>
                      <time />
                      <sub>
                        <add>
                          <time />
                          <const value="0.6299028815123939" />
                        </add>
                        <cos>
                          <add>
                            <segment_id />
                            <segment_id />
                          </add>
                        </cos>
                      </sub>
                    </sub>
                  </sin>
                  <div>
                    <segment_id />
                    <sin>
                      <sin>
                        <add>
                          <segment_id />
                          <lrf />
                        </add>
                      </sin>
                    </sin>
                  </div>
                </sub>
                <sub>
                  <mul>
                    <mul>
                      <segment_id />
                      <time />
                    </mul>
                    <cos>
                      <time />
                    </cos>
                  </mul>
                  <div>
                    <const value="0.5217497401831357" />
                    <time />
                  </div>
                </sub>
              </sub>
            </div>
            <sub>
              <sub>
                <cos>
                  <const value="0.6299028815123939" />
                </cos>
                <add>
                  <div>
                    <div>
                      <const value="0.5217497401831357" />
                      <time />
                    </div>
                    <mul>
                      <mul>
                        <time />
                        <pi />
                      </mul>
                      <time />
                    </mul>
                  </div>
                  <add>
                    <time />
                    <pi />
                  </add>
                </add>
              </sub>
              <cos>
                <sub>
                  <segment_id />
                  <time />
                </sub>
              </cos>
            </sub>
          </add>
        </sub>
      </sub>
    </sin>
  </horizontal>
  <vertical>
    <sin>
      <sin>
        <adf />
      </sin>
    </sin>
  </vertical>
</genome>
