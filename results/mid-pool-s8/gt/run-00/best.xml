<?xml version="1.0" encoding="UTF-8"?>
<genome version="2">
  <lrf orientation="37" range="225" threshold="213" />
  <horizontal>
    <add>
      <div>
        <sin>
          <time />
        </sin>
        <sub>
          <sin>
            <div>
              <sin>
                <const value="0.6571425456583861" />
              </sin>
              <sin>
                <const value="0.6571425456583861" />
              </sin>
            </div>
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
      <mul>
        <lrf />
        <mul>
          <segment_id />
          <add>
            <cos>
              <segment_id />
            </cos>
            <add>
              <cos>
                <sub>
                  <cos>
                    <segment_id />
                  </cos>
                  <sin>
                    <segment_id />
                  </sin>
                </sub>
              </cos>
              <sin>
                <segment_id />
              </sin>
            </add>
          </add>
        </mul>
      </mul>
    </add>
  </horizontal>
  <vertical>
    <add>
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
                          <time />
                        </add>
                        <cos>
                          <const value="0.9026762387436846" />
                        </cos>
                      </add>
                      <sin>
                        <sin>
                          <add>
                            <div>
                              <sub>
                                <adf />
                                <segment_id />
                              </sub>
                              <sin>
                                <segment_id />
                              </sin>
                            </div>
                            <sin>
                              <cos>
                                <segment_id />
                              </cos>
                            </sin>
                          </add>
                        </sin>
                      </sin>
                    </sub>
                  </cos>
                </cos>
              </sub>
            </cos>
          </cos>
        </sub>
      </cos>
      <mul>
        <lrf />
        <sub>
          <div>
            <pi />
            <pi />
          </div>
          <sin>
            <mul>
              <div>
                <sub>
                  <pi />
                  <const value="1.0833258704851332" />
                </sub>
                <sin>
                  <segment_id />
                </sin>
              </div>
              <add>
                <add>
                  <time />
                  <time />
                </add>
                <cos>
                  <const value="0.9026762387436846" />
                </cos>
              </add>
            </mul>
          </sin>
        </sub>
      </mul>
    </add>
  </vertical>
</genome>
