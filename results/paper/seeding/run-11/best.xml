<?xml version="1.0" encoding="UTF-8"?>
<genome version="2">
  <lrf orientation="83" range="162" threshold="40" />
  <horizontal>
    <div>
      <mul>
        <cos>
          <pi />
        </cos>
        <cos>
          <add>
            <add>
              <segment_id />
              <const value="1.9777904085778089" />
            </add>
            <add>
              <segment_id />
              <time />
            </add>
          </add>
        </cos>
      </mul>
      <sin>
        <cos>
          <add>
            <lrf />
            <segment_id />
          </add>
        </cos>
      </sin>
    </div>
  </horizontal>
  <vertical>
    <add>
      <sin>
        <div>
          <pi />
          <cos>
            <cos>
              <time />
            </cos>
          </cos>
        </div>
      </sin>
      <add>
        <mul>
          <sub>
            <time />
            <sin>
              <lrf />
            </sin>
          </sub>
          <sin>
            <add>
              <time />
              <segment_id />
            </add>
          </sin>
        </mul>
        <mul>
          <cos>
            <mul>
              <cos>
                <sub>
                  <div>
                    <sub>
                      <sub>
                        <segment_id />
                        <time />
                      </sub>
                      <sin>
                        <adf />
                      </sin>
                    </sub>
                    <cos>
                      <div>
                        <pi />
                        <cos>
                          <sub>
                            <div>
                              <sub>
                                <sub>
                                  <segment_id />
                                  <time />
                                </sub>
                                <sin>
                                  <adf />
                                </sin>
                              </sub>
                              <cos>
                                <div>
                                  <pi />
                                  <cos>
                                    <pi />
                                  </cos>
                                </div>
                              </cos>
                            </div>
                            <add>
                              <pi />
                              <pi />
                            </add>
                          </sub>
                        </cos>
                      </div>
                    </cos>
                  </div>
                  <sin>
                    <add>
                      <const value="0.2340208398872312" />
                      <adf />
                    </add>
                  </sin>
                </sub>
              </cos>
              <sin>
                <sin>
                  <segment_id />
                </sin>
              </sin>
            </mul>
          </cos>
          <sin>
            <sin>
              <segment_id />
            </sin>
          </sin>
        </mul>
      </add>
    </add>
  </vertical>
</genome>
