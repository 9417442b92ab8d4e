<?xml version="1.0" encoding="UTF-8"?>
<genome version="2">
  <lrf orientation="156" range="80" threshold="122" />
  <horizontal>
    <add>
      <div>
        <sin>
          <time />
        </sin>
        <sin>
          <div>
            <sin>
              <const value="0.6571425456583861" />
            </sin>
            <cos>
              <const value="1.598750241797609" />
            </cos>
          </div>
        </sin>
      </div>
      <mul>
        <lrf />
        <div>
          <segment_id />
          <add>
            <cos>
              <const value="0.928616747278036" />
            </cos>
            <mul>
              <cos>
                <cos>
                  <time />
                </cos>
              </cos>
              <add>
                <cos>
                  <lrf />
                </cos>
                <sin>
                  <pi />
                </sin>
              </add>
            </mul>
          </add>
        </div>
      </mul>
    </add>
  </horizontal>
  <vertical>
    <add>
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
                <div>
                  <segment_id />
                  <lrf />
                </div>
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
                          <pi />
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
        <sub>
          <cos>
            <time />
          </cos>
          <sin>
            <add>
              <mul>
                <div>
                  <pi />
                  <pi />
                </div>
                <sin>
                  <pi />
                </sin>
              </mul>
              <sin>
                <sin>
                  <mul>
                    <sub>
                      <sub>
                        <const value="0.1803263564986568" />
                        <adf />
                      </sub>
                      <sin>
                        <adf />
                      </sin>
                    </sub>
                    <sin>
                      <sin>
                        <div>
                          <div>
                            <mul>
                              <const value="0.04927214838602634" />
                              <segment_id />
                            </mul>
                            <sin>
                              <time />
                            </sin>
                          </div>
                          <sin>
                            <cos>
                              <adf />
                            </cos>
                          </sin>
                        </div>
                      </sin>
                    </sin>
                  </mul>
                </sin>
              </sin>
            </add>
          </sin>
        </sub>
      </mul>
    </add>
  </vertical>
</genome>
