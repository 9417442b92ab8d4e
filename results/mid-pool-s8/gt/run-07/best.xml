<?xml version="1.0" encoding="UTF-8"?>
<genome version="2">
  <lrf orientation="26" range="43" threshold="188" />
  <horizontal>
    <add>
      <div>
        <sin>
          <time />
        </sin>
        <sub>
          <sin>
            <div>
              <cos>
                <cos>
                  <time />
                </cos>
              </cos>
              <mul>
                <cos>
                  <const value="0.1764355465448928" />
                </cos>
                <sin>
                  <pi />
                </sin>
              </mul>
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
      <mul>
        <sin>
          <time />
        </sin>
        <div>
          <mul>
            <pi />
            <lrf />
          </mul>
          <mul>
            <cos>
              <pi />
            </cos>
            <add>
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
                  <sin>
                    <time />
                  </sin>
                  <mul>
                    <pi />
                    <lrf />
                  </mul>
                </sub>
              </mul>
            </add>
          </mul>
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
                <add>
                  <add>
                    <time />
                    <sin>
                      <segment_id />
                    </sin>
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
          <sin>
            <pi />
          </sin>
          <sin>
            <div>
              <mul>
                <sub>
                  <segment_id />
                  <const value="0.882318664705541" />
                </sub>
                <sin>
                  <lrf />
                </sin>
              </mul>
              <sin>
                <sin>
                  <add>
                    <div>
                      <div>
                        <pi />
                        <const value="0.6677140870586726" />
                      </div>
                      <sin>
                        <time />
                      </sin>
                    </div>
                    <sin>
                      <sin>
                        <add>
                          <div>
                            <mul>
                              <adf />
                              <segment_id />
                            </mul>
                            <sin>
                              <pi />
                            </sin>
                          </div>
                          <sin>
                            <cos>
                              <cos>
                                <sub>
                                  <add>
                                    <add>
                                      <time />
                                      <segment_id />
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
                          </sin>
                        </add>
                      </sin>
                    </sin>
                  </add>
                </sin>
              </sin>
            </div>
          </sin>
        </add>
      </mul>
    </add>
  </vertical>
</genome>
