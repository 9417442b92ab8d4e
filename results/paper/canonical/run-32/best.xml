<?xml version="1.0" encoding="UTF-8"?>
<genome version="2">
  <lrf orientation="58" range="68" threshold="200" />
  <horizontal>
    <div>
      <cos>
        <add>
          <add>
            <time />
            <add>
              <lrf />
              <mul>
                <lrf />
                <add>
                  <add>
                    <add>
                      <time />
                      <add>
                        <lrf />
                        <mul>
                          <lrf />
                          <add>
                            <add>
                              <add>
                                <pi />
                                <time />
                              </add>
                              <cos>
                                <segment_id />
                              </cos>
                            </add>
                            <time />
                          </add>
                        </mul>
                      </add>
                    </add>
                    <time />
                  </add>
                  <time />
                </add>
              </mul>
            </add>
          </add>
          <segment_id />
        </add>
      </cos>
      <cos>
        <pi />
      </cos>
    </div>
  </horizontal>
  <vertical>
    <sin>
      <sin>
        <sub>
          <const value="1.2387543931004112" />
          <sub>
            <div>
              <add>
                <sin>
                  <const value="0.9060656199548134" />
                </sin>
                <div>
                  <lrf />
                  <pi />
                </div>
              </add>
              <cos>
                <sin>
                  <add>
                    <sub>
                      <adf />
                      <mul>
                        <sin>
                          <add>
                            <cos>
                              <sin>
                                <sin>
                                  <time />
                                </sin>
                              </sin>
                            </cos>
                            <cos>
                              <segment_id />
                            </cos>
                          </add>
                        </sin>
                        <add>
                          <const value="1.2387543931004112" />
                          <time />
                        </add>
                      </mul>
                    </sub>
                    <sin>
                      <mul>
                        <time />
                        <lrf />
                      </mul>
                    </sin>
                  </add>
                </sin>
              </cos>
            </div>
            <add>
              <mul>
                <time />
                <lrf />
              </mul>
              <add>
                <segment_id />
                <add>
                  <const value="1.2387543931004112" />
                  <time />
                </add>
              </add>
            </add>
          </sub>
        </sub>
      </sin>
    </sin>
  </vertical>
</genome>
