<?xml version="1.0" encoding="UTF-8"?>
<genome version="2">
  <lrf orientation="89" range="10" threshold="52" />
  <horizontal>
    <div>
      <div>
        <div>
          <sin>
            <time />
          </sin>
          <sub>
            <sin>
              <const value="0.6571425456583861" />
            </sin>
            <div>
              <sin>
                <segment_id />
              </sin>
              <cos>
                <const value="1.598750241797609" />
              </cos>
            </div>
          </sub>
        </div>
        <cos>
          <const value="1.598750241797609" />
        </cos>
      </div>
      <sin>
        <const value="0.6571425456583861" />
      </sin>
    </div>
  </horizontal>
  <vertical>
    <cos>
      <sub>
        <add>
          <add>
            <time />
            <segment_id />
          </add>
          <cos>
            <const value="0.9026762387436846" />
          </cos>
        </add>
        <cos>
          <cos>
            <sub>
              <add>
                <add>
                  <time />
                  <segment_id />
                </add>
                <sub>
                  <add>
                    <add>
                      <time />
                      <segment_id />
                    </add>
                    <cos>
                      <const value="0.9026762387436846" />
                    </cos>
                  </add>
                  <cos>
                    <cos>
                      <sub>
                        <add>
                          <add>
                            <time />
                            <segment_id />
                          </add>
                          <cos>
                            <const value="0.9026762387436846" />
                          </cos>
                        </add>
                        <cos>
                          <cos>
                            <sub>
                              <add>
                                <add>
                                  <add>
                                    <time />
                                    <segment_id />
                                  </add>
                                  <cos>
                                    <const value="0.9026762387436846" />
                                  </cos>
                                </add>
                                <cos>
                                  <sin>
                                    <pi />
                                  </sin>
                                </cos>
                              </add>
                              <cos>
                                <sin>
                                  <pi />
                                </sin>
                              </cos>
                            </sub>
                          </cos>
                        </cos>
                      </sub>
                    </cos>
                  </cos>
                </sub>
              </add>
              <cos>
                <cos>
                  <sub>
                    <add>
                      <add>
                        <time />
                        <time />
                      </add>
                      <cos>
                        <const value="0.9026762387436846" />
                      </cos>
                    </add>
                    <cos>
                      <sin>
                        <pi />
                      </sin>
                    </cos>
                  </sub>
                </cos>
              </cos>
            </sub>
          </cos>
        </cos>
      </sub>
    </cos>
  </vertical>
</genome>
