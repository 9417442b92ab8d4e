<?xml version="1.0" encoding="UTF-8"?>
<genome version="2">
  <lrf orientation="124" range="164" threshold="7" />
  <horizontal>
    <sin>
      <add>
        <const value="0.2492721112752907" />
        <add>
          <mul>
            <cos>
              <const value="1.40770742195705" />
            </cos>
            <sub>
              <add>
                <mul>
                  <cos>
                    <const value="1.40770742195705" />
                  </cos>
                  <sub>
                    <add>
                      <lrf />
                      <segment_id />
                    </add>
                    <cos>
                      <div>
                        <div>
                          <add>
                            <div>
                              <add>
                                <time />
                                <segment_id />
                              </add>
                              <time />
                            </div>
                            <div>
                              <sub>
                                <add>
                                  <div>
                                    <add>
                                      <add>
                                        <div>
                                          <add>
                                            <time />
                                            <segment_id />
                                          </add>
                                          <time />
                                        </div>
                                        <div>
                                          <sub>
                                            <cos>
                                              <const value="0.42198461312562463" />
                                            </cos>
                                            <cos>
                                              <const value="1.40770742195705" />
                                            </cos>
                                          </sub>
                                          <sub>
                                            <time />
                                            <segment_id />
                                          </sub>
                                        </div>
                                      </add>
                                      <mul>
                                        <cos>
                                          <const value="1.40770742195705" />
                                        </cos>
                                        <cos>
                                          <const value="1.40770742195705" />
                                        </cos>
                                      </mul>
                                    </add>
                                    <time />
                                  </div>
                                  <div>
                                    <add>
                                      <div>
                                        <sub>
                                          <lrf />
                                          <time />
                                        </sub>
                                        <add>
                                          <time />
                                          <time />
                                        </add>
                                      </div>
                                      <sin>
                                        <time />
                                      </sin>
                                    </add>
                                    <time />
                                  </div>
                                </add>
                                <cos>
                                  <const value="1.40770742195705" />
                                </cos>
                              </sub>
                              <time />
                            </div>
                          </add>
                          <time />
                        </div>
                        <time />
                      </div>
                    </cos>
                  </sub>
                </mul>
                <add>
                  <time />
                  <segment_id />
                </add>
              </add>
              <pi />
            </sub>
          </mul>
          <add>
            <time />
            <segment_id />
          </add>
        </add>
      </add>
    </sin>
  </horizontal>
  <vertical>
    <sub>
      <mul>
        <sub>
          <div>
            <mul>
              <segment_id />
              <segment_id />
            </mul>
            <sub>
              <lrf />
              <time />
            </sub>
          </div>
          <sin>
            <add>
              <lrf />
              <adf />
            </add>
          </sin>
        </sub>
        <sub>
          <sin>
            <mul>
              <time />
              <const value="0.7055774362721701" />
            </mul>
          </sin>
          <div>
            <add>
              <adf />
              <pi />
            </add>
            <sin>
              <pi />
            </sin>
          </div>
        </sub>
      </mul>
      <sub>
        <mul>
          <adf />
          <time />
        </mul>
        <add>
          <sin>
            <time />
          </sin>
          <div>
            <cos>
              <time />
            </cos>
            <pi />
          </div>
        </add>
      </sub>
    </sub>
  </vertical>
</genome>
