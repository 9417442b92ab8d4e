<?xml version="1.0" encoding="UTF-8"?>
<genome version="2">
  <lrf orientation="194" range="48" threshold="31" />
  <horizontal>
    <sub>
      <div>
        <sin>
          <time />
        </sin>
        <sub>
          <mul>
            <cos>
              <cos>
                <time />
              </cos>
            </cos>
            <add>
              <cos>
                <mul>
                  <cos>
                    <segment_id />
                  </cos>
                  <sin>
                    <time />
                  </sin>
                </mul>
              </cos>
              <sub>
                <cos>
                  <time />
                </cos>
                <sin>
                  <time />
                </sin>
              </sub>
            </add>
          </mul>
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
          <const value="1.292298113787361" />
          <sub>
            <cos>
              <pi />
            </cos>
            <mul>
              <cos>
                <cos>
                  <time />
                </cos>
              </cos>
              <add>
                <sin>
                  <pi />
                </sin>
                <div>
                  <sin>
                    <const value="0.6571425456583861" />
                  </sin>
                  <segment_id />
                </div>
              </add>
            </mul>
          </sub>
        </sub>
      </mul>
    </sub>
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
                        <cos>
                          <const value="0.9026762387436846" />
                        </cos>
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
          <adf />
          <sin>
            <div>
              <sub>
                <div>
                  <mul>
                    <sub>
                      <const value="0.33622064103386107" />
                      <lrf />
                    </sub>
                    <sin>
                      <segment_id />
                    </sin>
                  </mul>
                  <sin>
                    <div>
                      <const value="0.9810871359424629" />
                      <segment_id />
                    </div>
                  </sin>
                </div>
                <sin>
                  <segment_id />
                </sin>
              </sub>
              <sin>
                <sin>
                  <mul>
                    <sub>
                      <mul>
                        <const value="1.544205836710549" />
                        <time />
                      </mul>
                      <sin>
                        <cos>
                          <add>
                            <lrf />
                            <pi />
                          </add>
                        </cos>
                      </sin>
                    </sub>
                    <sin>
                      <sin>
                        <div>
                          <mul>
                            <sub>
                              <const value="0.33622064103386107" />
                              <lrf />
                            </sub>
                            <sin>
                              <segment_id />
                            </sin>
                          </mul>
                          <sin>
                            <div>
                              <const value="0.9810871359424629" />
                              <segment_id />
                            </div>
                          </sin>
                        </div>
                      </sin>
                    </sin>
                  </mul>
                </sin>
              </sin>
            </div>
          </sin>
        </sub>
      </mul>
    </sub>
  </vertical>
</genome>
