<?xml version="1.0" encoding="UTF-8"?>
<genome version="2">
  <lrf orientation="158" range="103" threshold="248" />
  <horizontal>
    <div>
      <div>
        <add>
          <cos>
            <cos>
              <pi />
            </cos>
          </cos>
          <cos>
            <sin>
              <pi />
            </sin>
          </cos>
        </add>
        <sin>
          <sub>
            <segment_id />
            <time />
          </sub>
        </sin>
      </div>
      <sub>
        <div>
          <add>
            <mul>
              <cos>
                <sin>
                  <sub>
                    <const value="1.880808765254049" />
                    <cos>
                      <time />
                    </cos>
                  </sub>
                </sin>
              </cos>
              <const value="1.0093823025956392" />
            </mul>
            <sin>
              <div>
                <sub>
                  <add>
                    <div>
                      <segment_id />
                      <pi />
                    </div>
                    <time />
                  </add>
                  <pi />
                </sub>
                <mul>
                  <time />
                  <pi />
                </mul>
              </div>
            </sin>
          </add>
          <mul>
            <time />
            <sin>
              <pi />
            </sin>
          </mul>
        </div>
        <sin>
          <time />
        </sin>
      </sub>
    </div>
  </horizontal>
  <vertical>
    <sub>
      <cos>
        <cos>
          <mul>
            <pi />
            <adf />
          </mul>
        </cos>
      </cos>
      <add>
        <mul>
          <div>
            <const value="0.41920551084618163" />
            <time />
          </div>
          <add>
            <sin>
              <segment_id />
            </sin>
            <mul>
              <cos>
                <cos>
                  <add>
                    <div>
                      <cos>
                        <add>
                          <cos>
                            <div>
                              <const value="1.0983411724406495" />
                              <const value="0.47286652082908964" />
                            </div>
                          </cos>
                          <adf />
                        </add>
                      </cos>
                      <mul>
                        <div>
                          <const value="0.41920551084618163" />
                          <time />
                        </div>
                        <cos>
                          <cos>
                            <mul>
                              <cos>
                                <div>
                                  <cos>
                                    <segment_id />
                                  </cos>
                                  <const value="0.47286652082908964" />
                                </div>
                              </cos>
                              <adf />
                            </mul>
                          </cos>
                        </cos>
                      </mul>
                    </div>
                    <adf />
                  </add>
                </cos>
              </cos>
              <pi />
            </mul>
          </add>
        </mul>
        <adf />
      </add>
    </sub>
  </vertical>
</genome>
