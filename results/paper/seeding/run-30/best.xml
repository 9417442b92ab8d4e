<?xml version="1.0" encoding="UTF-8"?>
<genome version="2">
  <lrf orientation="144" range="191" threshold="196" />
  <horizontal>
    <sub>
      <sub>
        <time />
        <time />
      </sub>
      <cos>
        <sub>
          <add>
            <time />
            <segment_id />
          </add>
          <add>
            <cos>
              <sub>
                <div>
                  <pi />
                  <time />
                </div>
                <cos>
                  <sub>
                    <sub>
                      <cos>
                        <sub>
                          <add>
                            <time />
                            <segment_id />
                          </add>
                          <add>
                            <cos>
                              <sub>
                                <cos>
                                  <sub>
                                    <add>
                                      <time />
                                      <segment_id />
                                    </add>
                                    <add>
                                      <cos>
                                        <sub>
                                          <div>
                                            <pi />
                                            <time />
                                          </div>
                                          <cos>
                                            <cos>
                                              <sub>
                                                <div>
                                                  <pi />
                                                  <time />
                                                </div>
                                                <const value="1.5347993655475771" />
                                              </sub>
                                            </cos>
                                          </cos>
                                        </sub>
                                      </cos>
                                      <const value="1.242810387412864" />
                                    </add>
                                  </sub>
                                </cos>
                                <const value="1.5347993655475771" />
                              </sub>
                            </cos>
                            <const value="1.242810387412864" />
                          </add>
                        </sub>
                      </cos>
                      <cos>
                        <sub>
                          <div>
                            <pi />
                            <time />
                          </div>
                          <const value="1.5347993655475771" />
                        </sub>
                      </cos>
                    </sub>
                    <mul>
                      <time />
                      <pi />
                    </mul>
                  </sub>
                </cos>
              </sub>
            </cos>
            <const value="1.242810387412864" />
          </add>
        </sub>
      </cos>
    </sub>
  </horizontal>
  <vertical>
    <sin>
      <adf />
    </sin>
  </vertical>
</genome>
