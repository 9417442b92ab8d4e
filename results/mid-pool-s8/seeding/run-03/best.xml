<?xml version="1.0" encoding="UTF-8"?>
<genome version="2">
  <lrf orientation="89" range="10" threshold="56" />
  <horizontal>
    <div>
      <sin>
        <time />
      </sin>
      <sub>
        <div>
          <sin>
            <segment_id />
          </sin>
          <mul>
            <segment_id />
            <time />
          </mul>
        </div>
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
                            <cos>
                              <time />
                            </cos>
                          </cos>
                        </cos>
                      </add>
                      <sub>
                        <mul>
                          <add>
                            <time />
                            <segment_id />
                          </add>
                          <mul>
                            <segment_id />
                            <const value="1.7431371285049166" />
                          </mul>
                        </mul>
                        <sub>
                          <mul>
                            <time />
                            <sin>
                              <cos>
                                <const value="0.9026762387436846" />
                              </cos>
                            </sin>
                          </mul>
                          <cos>
                            <div>
                              <mul>
                                <adf />
                                <adf />
                              </mul>
                              <cos>
                                <adf />
                              </cos>
                            </div>
                          </cos>
                        </sub>
                      </sub>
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
  </vertical>
</genome>
