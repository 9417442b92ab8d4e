<?xml version="1.0" encoding="UTF-8"?>
<genome version="2">
  <lrf orientation="102" range="230" threshold="161" />
  <horizontal>
    <cos>
      <add>
        <mul>
          <const value="0.09174102417973984" />
          <cos>
            <add>
              <add>
                <sub>
                  <lrf />
                  <sub>
                    <sin>
                      <lrf />
                    </sin>
                    <div>
                      <sin>
                        <pi />
                      </sin>
                      <add>
                        <div>
                          <sin>
                            <mul>
                              <sin>
                                <lrf />
                              </sin>
                              <add>
                                <segment_id />
                                <lrf />
                              </add>
                            </mul>
                          </sin>
                          <sub>
                            <time />
                            <pi />
                          </sub>
                        </div>
                        <sub>
                          <lrf />
                          <sub>
                            <pi />
                            <segment_id />
                          </sub>
                        </sub>
                      </add>
                    </div>
                  </sub>
                </sub>
                <add>
                  <cos>
                    <add>
                      <div>
                        <sin>
                          <pi />
                        </sin>
                        <sin>
                          <lrf />
                        </sin>
                      </div>
                      <add>
                        <sub>
                          <sub>
                            <pi />
                            <sub>
                              <pi />
                              <segment_id />
                            </sub>
                          </sub>
                          <sub>
                            <time />
                            <pi />
                          </sub>
                        </sub>
                        <sub>
                          <sub>
                            <pi />
                            <segment_id />
                          </sub>
                          <sub>
                            <time />
                            <pi />
                          </sub>
                        </sub>
                      </add>
                    </add>
                  </cos>
                  <sub>
                    <sub>
                      <pi />
                      <segment_id />
                    </sub>
                    <sub>
                      <time />
                      <pi />
                    </sub>
                  </sub>
                </add>
              </add>
              <sub>
                <sub>
                  <pi />
                  <segment_id />
                </sub>
                <sub>
                  <time />
                  <pi />
                </sub>
              </sub>
            </add>
          </cos>
        </mul>
        <add>
          <sub>
            <sub>
              <pi />
              <segment_id />
            </sub>
            <sub>
              <time />
              <pi />
            </sub>
          </sub>
          <pi />
        </add>
      </add>
    </cos>
  </horizontal>
  <vertical>
    <sin>
      <cos>
        <add>
          <segment_id />
          <time />
        </add>
      </cos>
    </sin>
  </vertical>
</genome>
