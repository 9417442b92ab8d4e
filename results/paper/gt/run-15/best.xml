<?xml version="1.0" encoding="UTF-8"?>
<genome version="2">
  <lrf orientation="139" range="112" threshold="165" />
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
                        <div>
                          <const value="0.5217497401831357" />
                          <time />
                        </div>
                      </sin>
                    </sin>
                  </div>
                </sub>
                <sub>
                  <div>
                    <segment_id />
                    <sin>
                      <cos>
                        <const value="0.15120957784209943" />
                      </cos>
                    </sin>
                  </div>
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
                    <sin>
                      <sub>
                        <mul>
                          <sin>
                            <div>
                              <mul>
                                <time />
                                <sin>
                                  <sin>
                                    <pi />
                                  </sin>
                                </sin>
                              </mul>
                              <cos>
                                <cos>
                                  <segment_id />
                                </cos>
                              </cos>
                            </div>
                          </sin>
                          <mul>
                            <segment_id />
                            <time />
                          </mul>
                        </mul>
                        <const value="1.936106521194348" />
                      </sub>
                    </sin>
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
    <adf />
  </vertical>
</genome>
