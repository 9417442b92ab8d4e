<?xml version="1.0" encoding="UTF-8"?>
<genome version="2">
  <lrf orientation="68" range="130" threshold="88" />
  <horizontal>
    <mul>
      <cos>
        <sub>
          <time />
          <segment_id />
        </sub>
      </cos>
      <add>
        <add>
          <sub>
            <time />
            <segment_id />
          </sub>
          <time />
        </add>
        <sub>
          <add>
            <cos>
              <sub>
                <time />
                <segment_id />
              </sub>
            </cos>
            <cos>
              <add>
                <mul>
                  <cos>
                    <sub>
                      <time />
                      <segment_id />
                    </sub>
                  </cos>
                  <add>
                    <mul>
                      <cos>
                        <sub>
                          <time />
                          <segment_id />
                        </sub>
                      </cos>
                      <div>
                        <add>
                          <time />
                          <sub>
                            <pi />
                            <time />
                          </sub>
                        </add>
                        <sin>
                          <time />
                        </sin>
                      </div>
                    </mul>
                    <sub>
                      <div>
                        <sin>
                          <sub>
                            <time />
                            <pi />
                          </sub>
                        </sin>
                        <sin>
                          <time />
                        </sin>
                      </div>
                      <div>
                        <lrf />
                        <cos>
                          <sub>
                            <time />
                            <segment_id />
                          </sub>
                        </cos>
                      </div>
                    </sub>
                  </add>
                </mul>
                <const value="1.5258920018907207" />
              </add>
            </cos>
          </add>
          <sin>
            <div>
              <lrf />
              <cos>
                <sub>
                  <time />
                  <segment_id />
                </sub>
              </cos>
            </div>
          </sin>
        </sub>
      </add>
    </mul>
  </horizontal>
  <vertical>
    <add>
      <adf />
      <sin>
        <time />
      </sin>
    </add>
  </vertical>
</genome>
