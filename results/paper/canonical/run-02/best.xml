<?xml version="1.0" encoding="UTF-8"?>
<genome version="2">
  <lrf orientation="108" range="110" threshold="185" />
  <horizontal>
    <sin>
      <div>
        <sub>
          <div>
            <time />
            <mul>
              <sub>
                <lrf />
                <cos>
                  <segment_id />
                </cos>
              </sub>
              <time />
            </mul>
          </div>
          <add>
            <time />
            <mul>
              <pi />
              <time />
            </mul>
          </add>
        </sub>
        <add>
          <sub>
            <lrf />
            <sub>
              <sin>
                <time />
              </sin>
              <mul>
                <sub>
                  <cos>
                    <cos>
                      <mul>
                        <mul>
                          <pi />
                          <time />
                        </mul>
                        <add>
                          <sub>
                            <lrf />
                            <lrf />
                          </sub>
                          <sin>
                            <div>
                              <sub>
                                <div>
                                  <time />
                                  <sin>
                                    <time />
                                  </sin>
                                </div>
                                <add>
                                  <time />
                                  <mul>
                                    <pi />
                                    <time />
                                  </mul>
                                </add>
                              </sub>
                              <add>
                                <sub>
                                  <cos>
                                    <segment_id />
                                  </cos>
                                  <sub>
                                    <sin>
                                      <time />
                                    </sin>
                                    <mul>
                                      <sub>
                                        <pi />
                                        <cos>
                                          <sub>
                                            <sub>
                                              <lrf />
                                              <lrf />
                                            </sub>
                                            <time />
                                          </sub>
                                        </cos>
                                      </sub>
                                      <time />
                                    </mul>
                                  </sub>
                                </sub>
                                <sub>
                                  <cos>
                                    <time />
                                  </cos>
                                  <lrf />
                                </sub>
                              </add>
                            </div>
                          </sin>
                        </add>
                      </mul>
                    </cos>
                  </cos>
                  <cos>
                    <sub>
                      <sub>
                        <lrf />
                        <lrf />
                      </sub>
                      <time />
                    </sub>
                  </cos>
                </sub>
                <time />
              </mul>
            </sub>
          </sub>
          <sub>
            <cos>
              <sub>
                <cos>
                  <time />
                </cos>
                <add>
                  <time />
                  <sin>
                    <time />
                  </sin>
                </add>
              </sub>
            </cos>
            <lrf />
          </sub>
        </add>
      </div>
    </sin>
  </horizontal>
  <vertical>
    <sin>
      <add>
        <mul>
          <cos>
            <mul>
              <cos>
                <mul>
                  <segment_id />
                  <adf />
                </mul>
              </cos>
              <add>
                <mul>
                  <lrf />
                  <sin>
                    <sub>
                      <time />
                      <segment_id />
                    </sub>
                  </sin>
                </mul>
                <add>
                  <cos>
                    <cos>
                      <cos>
                        <cos>
                          <time />
                        </cos>
                      </cos>
                    </cos>
                  </cos>
                  <sub>
                    <time />
                    <segment_id />
                  </sub>
                </add>
              </add>
            </mul>
          </cos>
          <div>
            <sin>
              <time />
            </sin>
            <pi />
          </div>
        </mul>
        <add>
          <sin>
            <const value="1.3957481256110222" />
          </sin>
          <sub>
            <time />
            <segment_id />
          </sub>
        </add>
      </add>
    </sin>
  </vertical>
</genome>
