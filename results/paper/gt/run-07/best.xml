<?xml version="1.0" encoding="UTF-8"?>
<genome version="2">
  <lrf orientation="35" range="125" threshold="231" />
  <horizontal>
    <add>
      <sin>
        <sub>
          <sub>
            <segment_id />
            <time />
          </sub>
          <sub>
            <pi />
            <cos>
              <sin>
                <sin>
                  <sub>
                    <cos>
                      <pi />
                    </cos>
                    <sin>
                      <sin>
                        <add>
                          <cos>
                            <cos>
                              <time />
                            </cos>
                          </cos>
                          <add>
                            <sin>
                              <sin>
                                <div>
                                  <sin>
                                    <sub>
                                      <const value="0.59388951995595" />
                                      <pi />
                                    </sub>
                                  </sin>
                                  <sin>
                                    <div>
                                      <pi />
                                      <time />
                                    </div>
                                  </sin>
                                </div>
                              </sin>
                            </sin>
                            <sin>
                              <time />
                            </sin>
                          </add>
                        </add>
                      </sin>
                    </sin>
                  </sub>
                </sin>
              </sin>
            </cos>
          </sub>
        </sub>
      </sin>
      <mul>
        <lrf />
        <add>
          <cos>
            <const value="0.4031420834648827" />
          </cos>
          <cos>
            <mul>
              <div>
                <const value="1.933019122675133" />
                <segment_id />
              </div>
              <div>
                <lrf />
                <sin>
                  <cos>
                    <cos>
                      <div>
                        <sin>
                          <lrf />
                        </sin>
                        <cos>
                          <cos>
                            <mul>
                              <sin>
                                <sin>
                                  <segment_id />
                                </sin>
                              </sin>
                              <mul>
                                <cos>
                                  <cos>
                                    <sub>
                                      <cos>
                                        <add>
                                          <lrf />
                                          <lrf />
                                        </add>
                                      </cos>
                                      <cos>
                                        <sub>
                                          <segment_id />
                                          <const value="1.826059064055732" />
                                        </sub>
                                      </cos>
                                    </sub>
                                  </cos>
                                </cos>
                                <cos>
                                  <pi />
                                </cos>
                              </mul>
                            </mul>
                          </cos>
                        </cos>
                      </div>
                    </cos>
                  </cos>
                </sin>
              </div>
            </mul>
          </cos>
        </add>
      </mul>
    </add>
  </horizontal>
  <vertical>
    <add>
      <sub>
        <div>
          <adf />
          <time />
        </div>
        <sin>
          <sin>
            <adf />
          </sin>
        </sin>
      </sub>
      <mul>
        <lrf />
        <add>
          <sub>
            <lrf />
            <time />
          </sub>
          <mul>
            <mul>
              <lrf />
              <pi />
            </mul>
            <cos>
              <cos>
                <const value="0.32913456108456085" />
              </cos>
            </cos>
          </mul>
        </add>
      </mul>
    </add>
  </vertical>
</genome>
