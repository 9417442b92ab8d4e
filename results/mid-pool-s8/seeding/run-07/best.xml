<?xml version="1.0" encoding="UTF-8"?>
<genome version="2">
  <lrf orientation="89" range="234" threshold="56" />
  <horizontal>
    <div>
      <sin>
        <time />
      </sin>
      <sub>
        <sub>
          <sin>
            <const value="0.44772634058098437" />
          </sin>
          <div>
            <sin>
              <segment_id />
            </sin>
            <sub>
              <cos>
                <const value="1.598750241797609" />
              </cos>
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
        </sub>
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
                  <time />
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
  </vertical>
</genome>
