<?xml version="1.0" encoding="UTF-8"?>
<genome version="2">
  <lrf orientation="65" range="26" threshold="164" />
  <horizontal>
    <sub>
      <sub>
        <cos>
          <sin>
            <sin>
              <segment_id />
            </sin>
          </sin>
        </cos>
        <cos>
          <sin>
            <cos>
              <cos>
                <add>
                  <div>
                    <cos>
                      <const value="0.10198904027448763" />
                    </cos>
                    <add>
                      <add>
                        <const value="1.5804305996828174" />
                        <cos>
                          <div>
                            <cos>
                              <const value="0.10198904027448763" />
                            </cos>
                            <mul>
                              <const value="1.9593186980018031" />
                              <const value="0.8061281202886739" />
                            </mul>
                          </div>
                        </cos>
                      </add>
                      <time />
                    </add>
                  </div>
                  <add>
                    <time />
                    <time />
                  </add>
                </add>
              </cos>
            </cos>
          </sin>
        </cos>
      </sub>
      <mul>
        <lrf />
        <sub>
          <time />
          <div>
            <sin>
              <cos>
                <cos>
                  <mul>
                    <lrf />
                    <sin>
                      <lrf />
                    </sin>
                  </mul>
                </cos>
              </cos>
            </sin>
            <add>
              <cos>
                <add>
                  <div>
                    <cos>
                      <const value="0.10198904027448763" />
                    </cos>
                    <add>
                      <add>
                        <const value="1.5804305996828174" />
                        <cos>
                          <div>
                            <cos>
                              <const value="0.10198904027448763" />
                            </cos>
                            <mul>
                              <const value="1.9593186980018031" />
                              <const value="0.8061281202886739" />
                            </mul>
                          </div>
                        </cos>
                      </add>
                      <time />
                    </add>
                  </div>
                  <add>
                    <time />
                    <time />
                  </add>
                </add>
              </cos>
              <add>
                <time />
                <time />
              </add>
            </add>
          </div>
        </sub>
      </mul>
    </sub>
  </horizontal>
  <vertical>
    <add>
      <div>
        <sin>
          <sin>
            <mul>
              <pi />
              <pi />
            </mul>
          </sin>
        </sin>
        <sin>
          <sub>
            <add>
              <time />
              <adf />
            </add>
            <sub>
              <time />
              <adf />
            </sub>
          </sub>
        </sin>
      </div>
      <mul>
        <lrf />
        <sub>
          <cos>
            <sub>
              <add>
                <time />
                <adf />
              </add>
              <sub>
                <time />
                <adf />
              </sub>
            </sub>
          </cos>
          <div>
            <sin>
              <sub>
                <add>
                  <cos>
                    <pi />
                  </cos>
                  <add>
                    <div>
                      <sin>
                        <sin>
                          <mul>
                            <pi />
                            <pi />
                          </mul>
                        </sin>
                      </sin>
                      <sin>
                        <sub>
                          <add>
                            <time />
                            <adf />
                          </add>
                          <sub>
                            <time />
                            <adf />
                          </sub>
                        </sub>
                      </sin>
                    </div>
                    <lrf />
                  </add>
                </add>
                <sin>
                  <add>
                    <time />
                    <adf />
                  </add>
                </sin>
              </sub>
            </sin>
            <sin>
              <sub>
                <add>
                  <time />
                  <adf />
                </add>
                <sub>
                  <time />
                  <adf />
                </sub>
              </sub>
            </sin>
          </div>
        </sub>
      </mul>
    </add>
  </vertical>
</genome>
