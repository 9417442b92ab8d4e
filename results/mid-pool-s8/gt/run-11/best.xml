<?xml version="1.0" encoding="UTF-8"?>
<genome version="2">
  <lrf orientation="250" range="10" threshold="56" />
  <horizontal>
    <add>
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
              <div>
                <cos>
                  <cos>
                    <pi />
                  </cos>
                </cos>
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
                  <sin>
                    <pi />
                  </sin>
                </sub>
              </div>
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
        <lrf />
        <mul>
          <mul>
            <lrf />
            <const value="1.5785697891602497" />
          </mul>
          <mul>
            <cos>
              <lrf />
            </cos>
            <mul>
              <cos>
                <mul>
                  <cos>
                    <time />
                  </cos>
                  <sin>
                    <pi />
                  </sin>
                </mul>
              </cos>
              <add>
                <cos>
                  <pi />
                </cos>
                <sin>
                  <segment_id />
                </sin>
              </add>
            </mul>
          </mul>
        </mul>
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
                      <sin>
                        <sin>
                          <div>
                            <sin>
                              <mul>
                                <sub>
                                  <sub>
                                    <segment_id />
                                    <segment_id />
                                  </sub>
                                  <sin>
                                    <lrf />
                                  </sin>
                                </sub>
                                <sin>
                                  <cos>
                                    <const value="1.8872031483364726" />
                                  </cos>
                                </sin>
                              </mul>
                            </sin>
                            <sin>
                              <sin>
                                <div>
                                  <mul>
                                    <mul>
                                      <pi />
                                      <pi />
                                    </mul>
                                    <sin>
                                      <adf />
                                    </sin>
                                  </mul>
                                  <sin>
                                    <div>
                                      <time />
                                      <adf />
                                    </div>
                                  </sin>
                                </div>
                              </sin>
                            </sin>
                          </div>
                        </sin>
                      </sin>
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
            <segment_id />
            <adf />
          </add>
          <sin>
            <mul>
              <sub>
                <sub>
                  <segment_id />
                  <const value="0.14747603570649037" />
                </sub>
                <sin>
                  <time />
                </sin>
              </sub>
              <sin>
                <sin>
                  <div>
                    <div>
                      <div>
                        <lrf />
                        <time />
                      </div>
                      <sin>
                        <segment_id />
                      </sin>
                    </div>
                    <sin>
                      <sin>
                        <mul>
                          <mul>
                            <mul>
                              <adf />
                              <adf />
                            </mul>
                            <sin>
                              <lrf />
                            </sin>
                          </mul>
                          <sin>
                            <cos>
                              <time />
                            </cos>
                          </sin>
                        </mul>
                      </sin>
                    </sin>
                  </div>
                </sin>
              </sin>
            </mul>
          </sin>
        </mul>
      </mul>
    </add>
  </vertical>
</genome>
