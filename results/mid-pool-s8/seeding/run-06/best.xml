<?xml version="1.0" encoding="UTF-8"?>
<genome version="2">
  <lrf orientation="89" range="10" threshold="56" />
  <horizontal>
    <div>
      <sin>
        <time />
      </sin>
      <sub>
        <sin>
          <div>
            <sin>
              <cos>
                <const value="1.598750241797609" />
              </cos>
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
                  <add>
                    <time />
                    <time />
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
                  <cos>
                    <sub>
                      <add>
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
                                      <time />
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
                                            <div>
                                              <cos>
                                                <sin>
                                                  <pi />
                                                </sin>
                                              </cos>
                                              <sin>
                                                <time />
                                              </sin>
                                            </div>
                                          </cos>
                                        </cos>
                                      </sub>
                                    </cos>
                                  </cos>
                                </cos>
                              </sub>
                            </cos>
                          </cos>
                        </sub>
                        <cos>
                          <const value="0.9026762387436846" />
                        </cos>
                      </add>
                      <cos>
                        <cos>
                          <div>
                            <cos>
                              <sin>
                                <pi />
                              </sin>
                            </cos>
                            <sin>
                              <time />
                            </sin>
                          </div>
                        </cos>
                      </cos>
                    </sub>
                  </cos>
                </cos>
              </cos>
            </sub>
          </cos>
        </cos>
      </sub>
    </cos>
  </vertical>
</genome>
