<?xml version="1.0" encoding="UTF-8"?>
<genome version="2">
  <lrf orientation="149" range="157" threshold="35" />
  <horizontal>
    <sub>
      <div>
        <sin>
          <time />
        </sin>
        <sub>
          <sin>
            <sin>
              <segment_id />
            </sin>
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
      <mul>
        <lrf />
        <sub>
          <segment_id />
          <add>
            <cos>
              <segment_id />
            </cos>
            <sin>
              <segment_id />
            </sin>
          </add>
        </sub>
      </mul>
    </sub>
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
                          <time />
                          <time />
                        </add>
                        <cos>
                          <const value="0.9026762387436846" />
                        </cos>
                      </add>
                      <cos>
                        <sub>
                          <segment_id />
                          <time />
                        </sub>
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
        <mul>
          <sin>
            <adf />
          </sin>
          <sin>
            <mul>
              <mul>
                <sub>
                  <const value="0.643582919530828" />
                  <adf />
                </sub>
                <sin>
                  <lrf />
                </sin>
              </mul>
              <sin>
                <sin>
                  <mul>
                    <mul>
                      <div>
                        <adf />
                        <const value="0.5384308170753012" />
                      </div>
                      <sin>
                        <lrf />
                      </sin>
                    </mul>
                    <sin>
                      <sin>
                        <mul>
                          <div>
                            <mul>
                              <segment_id />
                              <segment_id />
                            </mul>
                            <sin>
                              <adf />
                            </sin>
                          </div>
                          <sin>
                            <div>
                              <lrf />
                              <pi />
                            </div>
                          </sin>
                        </mul>
                      </sin>
                    </sin>
                  </mul>
                </sin>
              </sin>
            </mul>
          </sin>
        </mul>
      </mul>
    </add>
  </vertical>
</genome>
