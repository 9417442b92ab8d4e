<?xml version="1.0" encoding="UTF-8"?>
<genome version="2">
  <lrf orientation="208" range="160" threshold="63" />
  <horizontal>
    <sub>
      <div>
        <cos>
          <cos>
            <time />
          </cos>
        </cos>
        <sub>
          <sin>
            <segment_id />
          </sin>
          <div>
            <sin>
              <time />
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
          <lrf />
          <mul>
            <sin>
              <segment_id />
            </sin>
            <sub>
              <cos>
                <lrf />
              </cos>
              <mul>
                <cos>
                  <cos>
                    <time />
                  </cos>
                </cos>
                <sub>
                  <cos>
                    <const value="0.9727330469693232" />
                  </cos>
                  <sin>
                    <lrf />
                  </sin>
                </sub>
              </mul>
            </sub>
          </mul>
        </mul>
      </mul>
    </sub>
  </horizontal>
  <vertical>
    <sub>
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
      <mul>
        <lrf />
        <mul>
          <adf />
          <sin>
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
                      <div>
                        <mul>
                          <sub>
                            <segment_id />
                            <const value="1.7658295146558598" />
                          </sub>
                          <sin>
                            <time />
                          </sin>
                        </mul>
                        <sin>
                          <div>
                            <lrf />
                            <pi />
                          </div>
                        </sin>
                      </div>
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
                              <sin>
                                <add>
                                  <time />
                                  <segment_id />
                                </add>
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
          </sin>
        </mul>
      </mul>
    </sub>
  </vertical>
</genome>
