<?xml version="1.0" encoding="UTF-8"?>
<genome version="2">
  <lrf orientation="70" range="109" threshold="125" />
  <horizontal>
    <sub>
      <mul>
        <sin>
          <segment_id />
        </sin>
        <cos>
          <segment_id />
        </cos>
      </mul>
      <mul>
        <div>
          <lrf />
          <pi />
        </div>
        <sub>
          <add>
            <mul>
              <time />
              <time />
            </mul>
            <sub>
              <sub>
                <mul>
                  <div>
                    <lrf />
                    <pi />
                  </div>
                  <mul>
                    <div>
                      <lrf />
                      <pi />
                    </div>
                    <add>
                      <cos>
                        <sin>
                          <lrf />
                        </sin>
                      </cos>
                      <add>
                        <mul>
                          <sin>
                            <lrf />
                          </sin>
                          <add>
                            <pi />
                            <time />
                          </add>
                        </mul>
                        <mul>
                          <const value="1.7485934015424407" />
                          <pi />
                        </mul>
                      </add>
                    </add>
                  </mul>
                </mul>
                <cos>
                  <time />
                </cos>
              </sub>
              <sin>
                <sin>
                  <segment_id />
                </sin>
              </sin>
            </sub>
          </add>
          <add>
            <cos>
              <mul>
                <mul>
                  <lrf />
                  <add>
                    <pi />
                    <lrf />
                  </add>
                </mul>
                <sub>
                  <time />
                  <lrf />
                </sub>
              </mul>
            </cos>
            <sub>
              <mul>
                <lrf />
                <cos>
                  <segment_id />
                </cos>
              </mul>
              <mul>
                <div>
                  <lrf />
                  <pi />
                </div>
                <add>
                  <sub>
                    <time />
                    <lrf />
                  </sub>
                  <div>
                    <lrf />
                    <segment_id />
                  </div>
                </add>
              </mul>
            </sub>
          </add>
        </sub>
      </mul>
    </sub>
  </horizontal>
  <vertical>
    <sin>
      <add>
        <segment_id />
        <time />
      </add>
    </sin>
  </vertical>
</genome>
