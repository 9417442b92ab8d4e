<?xml version="1.0" encoding="UTF-8"?>
<genome version="2">
  <lrf orientation="89" range="178" threshold="56" />
  <horizontal>
    <div>
      <div>
        <sin>
          <time />
        </sin>
        <sub>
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
          <div>
            <sin>
              <segment_id />
            </sin>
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
                    <cos>
                      <const value="1.598750241797609" />
                    </cos>
                  </sin>
                  <div>
                    <sin>
                      <time />
                    </sin>
                    <sub>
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
                </div>
              </sub>
            </div>
          </div>
        </sub>
      </div>
      <sub>
        <sin>
          <const value="1.598750241797609" />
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
                  <time />
                  <segment_id />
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
                          <time />
                        </add>
                        <cos>
                          <sin>
                            <pi />
                          </sin>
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
              </cos>
            </sub>
          </cos>
        </cos>
      </sub>
    </cos>
  </vertical>
</genome>
