<?xml version="1.0" encoding="UTF-8"?>
<genome version="2">
  <lrf orientation="222" range="190" threshold="215" />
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
              <cos>
                <const value="1.598750241797609" />
              </cos>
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
        <sub>
          <add>
            <const value="1.0860359873608258" />
            <time />
          </add>
          <mul>
            <cos>
              <lrf />
            </cos>
            <div>
              <cos>
                <mul>
                  <cos>
                    <lrf />
                  </cos>
                  <sin>
                    <pi />
                  </sin>
                </mul>
              </cos>
              <add>
                <cos>
                  <lrf />
                </cos>
                <sin>
                  <time />
                </sin>
              </add>
            </div>
          </mul>
        </sub>
      </mul>
    </add>
  </horizontal>
  <vertical>
    <sub>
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
          </cos>
        </sub>
      </cos>
      <mul>
        <lrf />
        <sub>
          <cos>
            <segment_id />
          </cos>
          <sin>
            <mul>
              <sub>
                <sub>
                  <adf />
                  <lrf />
                </sub>
                <sin>
                  <pi />
                </sin>
              </sub>
              <sin>
                <sin>
                  <div>
                    <add>
                      <add>
                        <time />
                        <segment_id />
                      </add>
                      <cos>
                        <const value="0.9026762387436846" />
                      </cos>
                    </add>
                    <sin>
                      <sin>
                        <add>
                          <add>
                            <time />
                            <segment_id />
                          </add>
                          <sin>
                            <cos>
                              <time />
                            </cos>
                          </sin>
                        </add>
                      </sin>
                    </sin>
                  </div>
                </sin>
              </sin>
            </mul>
          </sin>
        </sub>
      </mul>
    </sub>
  </vertical>
</genome>
