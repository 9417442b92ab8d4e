<?xml version="1.0" encoding="UTF-8"?>
<genome version="2">
  <lrf orientation="184" range="50" threshold="154" />
  <horizontal>
    <add>
      <div>
        <sin>
          <time />
        </sin>
        <sub>
          <cos>
            <lrf />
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
      <mul>
        <lrf />
        <sub>
          <sin>
            <segment_id />
          </sin>
          <mul>
            <cos>
              <lrf />
            </cos>
            <add>
              <cos>
                <cos>
                  <const value="0.15537235416585204" />
                </cos>
              </cos>
              <sub>
                <cos>
                  <pi />
                </cos>
                <sin>
                  <time />
                </sin>
              </sub>
            </add>
          </mul>
        </sub>
      </mul>
    </add>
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
                        <sin>
                          <sin>
                            <div>
                              <sub>
                                <mul>
                                  <lrf />
                                  <time />
                                </mul>
                                <sin>
                                  <lrf />
                                </sin>
                              </sub>
                              <sin>
                                <sin>
                                  <div>
                                    <div>
                                      <mul>
                                        <segment_id />
                                        <const value="0.18340859507788165" />
                                      </mul>
                                      <sin>
                                        <lrf />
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
                            </div>
                          </sin>
                        </sin>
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
        <div>
          <const value="0.4336271926206039" />
          <sin>
            <add>
              <div>
                <mul>
                  <const value="1.8035373965684554" />
                  <pi />
                </mul>
                <sin>
                  <segment_id />
                </sin>
              </div>
              <sin>
                <sin>
                  <add>
                    <sub>
                      <div>
                        <segment_id />
                        <lrf />
                      </div>
                      <sin>
                        <pi />
                      </sin>
                    </sub>
                    <sin>
                      <sin>
                        <add>
                          <sub>
                            <div>
                              <segment_id />
                              <lrf />
                            </div>
                            <sin>
                              <adf />
                            </sin>
                          </sub>
                          <sin>
                            <cos>
                              <lrf />
                            </cos>
                          </sin>
                        </add>
                      </sin>
                    </sin>
                  </add>
                </sin>
              </sin>
            </add>
          </sin>
        </div>
      </mul>
    </sub>
  </vertical>
</genome>
