<?xml version="1.0" encoding="UTF-8"?>
<genome version="2">
  <lrf orientation="214" range="180" threshold="101" />
  <horizontal>
    <sin>
      <add>
        <segment_id />
        <time />
      </add>
    </sin>
  </horizontal>
  <vertical>
    <sub>
      <sub>
        <sub>
          <cos>
            <time />
          </cos>
          <adf />
        </sub>
        <sin>
          <mul>
            <add>
              <add>
                <sub>
                  <sub>
                    <lrf />
                    <adf />
                  </sub>
                  <mul>
                    <cos>
                      <lrf />
                    </cos>
                    <time />
                  </mul>
                </sub>
                <time />
              </add>
              <mul>
                <cos>
                  <sin>
                    <cos>
                      <time />
                    </cos>
                  </sin>
                </cos>
                <mul>
                  <cos>
                    <div>
                      <cos>
                        <pi />
                      </cos>
                      <cos>
                        <lrf />
                      </cos>
                    </div>
                  </cos>
                  <sin>
                    <mul>
                      <add>
                        <add>
                          <sin>
                            <mul>
                              <lrf />
                              <pi />
                            </mul>
                          </sin>
                          <sub>
                            <mul>
                              <pi />
                              <lrf />
                            </mul>
                            <mul>
                              <segment_id />
                              <mul>
                                <lrf />
                                <pi />
                              </mul>
                            </mul>
                          </sub>
                        </add>
                        <sub>
                          <lrf />
                          <adf />
                        </sub>
                      </add>
                      <sub>
                        <sub>
                          <cos>
                            <time />
                          </cos>
                          <sin>
                            <add>
                              <time />
                              <adf />
                            </add>
                          </sin>
                        </sub>
                        <segment_id />
                      </sub>
                    </mul>
                  </sin>
                </mul>
              </mul>
            </add>
            <mul>
              <sub>
                <cos>
                  <lrf />
                </cos>
                <segment_id />
              </sub>
              <mul>
                <lrf />
                <segment_id />
              </mul>
            </mul>
          </mul>
        </sin>
      </sub>
      <cos>
        <time />
      </cos>
    </sub>
  </vertical>
</genome>
