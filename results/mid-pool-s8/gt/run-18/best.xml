<?xml version="1.0" encoding="UTF-8"?>
<genome version="2">
  <lrf orientation="211" range="10" threshold="56" />
  <horizontal>
    <add>
      <div>
        <sin>
          <time />
        </sin>
        <sub>
          <add>
            <cos>
              <mul>
                <cos>
                  <pi />
                </cos>
                <add>
                  <cos>
                    <cos>
                      <const value="0.38758399018674994" />
                    </cos>
                  </cos>
                  <add>
                    <cos>
                      <pi />
                    </cos>
                    <mul>
                      <sub>
                        <div>
                          <const value="1.8636553746218483" />
                          <lrf />
                        </div>
                        <lrf />
                      </sub>
                      <time />
                    </mul>
                  </add>
                </add>
              </mul>
            </cos>
            <sub>
              <cos>
                <time />
              </cos>
              <sin>
                <segment_id />
              </sin>
            </sub>
          </add>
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
        <add>
          <add>
            <pi />
            <time />
          </add>
          <add>
            <cos>
              <pi />
            </cos>
            <add>
              <cos>
                <cos>
                  <time />
                </cos>
              </cos>
              <sub>
                <cos>
                  <time />
                </cos>
                <const value="0.6571425456583861" />
              </sub>
            </add>
          </add>
        </add>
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
                <sub>
                  <add>
                    <add>
                      <time />
                      <segment_id />
                    </add>
                    <add>
                      <segment_id />
                      <adf />
                    </add>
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
      <mul>
        <lrf />
        <add>
          <lrf />
          <sin>
            <div>
              <mul>
                <div>
                  <segment_id />
                  <adf />
                </div>
                <sin>
                  <adf />
                </sin>
              </mul>
              <sin>
                <sin>
                  <mul>
                    <sub>
                      <div>
                        <adf />
                        <lrf />
                      </div>
                      <sin>
                        <time />
                      </sin>
                    </sub>
                    <sin>
                      <sin>
                        <add>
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
                          <sin>
                            <cos>
                              <sub>
                                <lrf />
                                <lrf />
                              </sub>
                            </cos>
                          </sin>
                        </add>
                      </sin>
                    </sin>
                  </mul>
                </sin>
              </sin>
            </div>
          </sin>
        </add>
      </mul>
    </sub>
  </vertical>
</genome>
