<?xml version="1.0" encoding="UTF-8"?>
<genome version="2">
  <lrf orientation="215" range="22" threshold="103" />
  <horizontal>
    <cos>
      <const value="1.7678286674662669" />
    </cos>
  </horizontal>
  <vertical>
    <sub>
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
        <add>
          <cos>
            <time />
          </cos>
          <sin>
            <div>
              <sub>
                <mul>
                  <pi />
                  <lrf />
                </mul>
                <sin>
                  <time />
                </sin>
              </sub>
              <sin>
                <sin>
                  <add>
                    <div>
                      <sub>
                        <lrf />
                        <pi />
                      </sub>
                      <mul>
                        <sin>
                          <pi />
                        </sin>
                        <const value="1.7431371285049166" />
                      </mul>
                    </div>
                    <sin>
                      <sin>
                        <div>
                          <mul>
                            <div>
                              <segment_id />
                              <const value="0.2634041818574331" />
                            </div>
                            <sin>
                              <time />
                            </sin>
                          </mul>
                          <sin>
                            <cos>
                              <const value="1.672533748396858" />
                            </cos>
                          </sin>
                        </div>
                      </sin>
                    </sin>
                  </add>
                </sin>
              </sin>
            </div>
          </sin>
        </add>
      </mul>
    </sub>
  </vertical>
</genome>
