<?xml version="1.0" encoding="UTF-8"?>
<genome version="2">
  <lrf orientation="189" range="214" threshold="55" />
  <horizontal>
    <sub>
      <cos>
        <add>
          <mul>
            <sin>
              <const value="1.7493525323197006" />
            </sin>
            <add>
              <segment_id />
              <time />
            </add>
          </mul>
          <cos>
            <pi />
          </cos>
        </add>
      </cos>
      <mul>
        <lrf />
        <div>
          <sin>
            <pi />
          </sin>
          <sin>
            <div>
              <sub>
                <cos>
                  <time />
                </cos>
                <mul>
                  <time />
                  <pi />
                </mul>
              </sub>
              <sub>
                <div>
                  <segment_id />
                  <const value="1.6134902504570319" />
                </div>
                <sin>
                  <sub>
                    <add>
                      <pi />
                      <add>
                        <sin>
                          <mul>
                            <sub>
                              <cos>
                                <time />
                              </cos>
                              <sub>
                                <time />
                                <const value="1.0863820401916513" />
                              </sub>
                            </sub>
                            <sin>
                              <lrf />
                            </sin>
                          </mul>
                        </sin>
                        <sub>
                          <add>
                            <sub>
                              <pi />
                              <const value="1.112568672667749" />
                            </sub>
                            <mul>
                              <lrf />
                              <sub>
                                <add>
                                  <time />
                                  <segment_id />
                                </add>
                                <pi />
                              </sub>
                            </mul>
                          </add>
                          <mul>
                            <lrf />
                            <sub>
                              <segment_id />
                              <sin>
                                <div>
                                  <sub>
                                    <lrf />
                                    <const value="0.5008374547502343" />
                                  </sub>
                                  <time />
                                </div>
                              </sin>
                            </sub>
                          </mul>
                        </sub>
                      </add>
                    </add>
                    <sub>
                      <pi />
                      <lrf />
                    </sub>
                  </sub>
                </sin>
              </sub>
            </div>
          </sin>
        </div>
      </mul>
    </sub>
  </horizontal>
  <vertical>
    <adf />
  </vertical>
</genome>
