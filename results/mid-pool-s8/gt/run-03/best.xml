<?xml version="1.0" encoding="UTF-8"?>
<genome version="2">
  <lrf orientation="173" range="33" threshold="56" />
  <horizontal>
    <sub>
      <div>
        <sin>
          <time />
        </sin>
        <sub>
          <sin>
            <add>
              <cos>
                <add>
                  <cos>
                    <segment_id />
                  </cos>
                  <sin>
                    <time />
                  </sin>
                </add>
              </cos>
              <cos>
                <const value="1.5802147427347484" />
              </cos>
            </add>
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
        <add>
          <lrf />
          <mul>
            <cos>
              <lrf />
            </cos>
            <sin>
              <segment_id />
            </sin>
          </mul>
        </add>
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
        <mul>
          <lrf />
          <sin>
            <div>
              <sub>
                <mul>
                  <pi />
                  <time />
                </mul>
                <div>
                  <sub>
                    <mul>
                      <pi />
                      <time />
                    </mul>
                    <sin>
                      <lrf />
                    </sin>
                  </sub>
                  <sin>
                    <sin>
                      <add>
                        <sin>
                          <pi />
                        </sin>
                        <sin>
                          <add>
                            <time />
                            <segment_id />
                          </add>
                        </sin>
                      </add>
                    </sin>
                  </sin>
                </div>
              </sub>
              <sin>
                <sin>
                  <add>
                    <mul>
                      <add>
                        <add>
                          <time />
                          <segment_id />
                        </add>
                        <cos>
                          <const value="0.9026762387436846" />
                        </cos>
                      </add>
                      <sin>
                        <lrf />
                      </sin>
                    </mul>
                    <sin>
                      <sin>
                        <div>
                          <mul>
                            <div>
                              <segment_id />
                              <const value="1.8262988290324806" />
                            </div>
                            <sin>
                              <add>
                                <time />
                                <segment_id />
                              </add>
                            </sin>
                          </mul>
                          <sin>
                            <cos>
                              <segment_id />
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
        </mul>
      </mul>
    </sub>
  </vertical>
</genome>
