<?xml version="1.0" encoding="UTF-8"?>
<genome version="2">
  <lrf orientation="240" range="27" threshold="225" />
  <horizontal>
    <sub>
      <div>
        <sin>
          <time />
        </sin>
        <sub>
          <sin>
            <cos>
              <lrf />
            </cos>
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
        <mul>
          <const value="1.322569183212032" />
          <add>
            <cos>
              <segment_id />
            </cos>
            <add>
              <sin>
                <segment_id />
              </sin>
              <sub>
                <cos>
                  <time />
                </cos>
                <sin>
                  <time />
                </sin>
              </sub>
            </add>
          </add>
        </mul>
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
                        <sin>
                          <add>
                            <time />
                            <segment_id />
                          </add>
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
        <mul>
          <add>
            <const value="1.8960068628573297" />
            <time />
          </add>
          <sin>
            <mul>
              <pi />
              <lrf />
            </mul>
          </sin>
        </mul>
      </mul>
    </add>
  </vertical>
</genome>
