<?xml version="1.0" encoding="UTF-8"?>
<genome version="2">
  <lrf orientation="2" range="92" threshold="182" />
  <horizontal>
    <cos>
      <add>
        <time />
        <segment_id />
      </add>
    </cos>
  </horizontal>
  <vertical>
    <sub>
      <lrf />
      <add>
        <add>
          <div>
            <div>
              <sin>
                <add>
                  <add>
                    <div>
                      <div>
                        <sin>
                          <const value="1.525913199621112" />
                        </sin>
                        <div>
                          <pi />
                          <segment_id />
                        </div>
                      </div>
                      <div>
                        <div>
                          <time />
                          <adf />
                        </div>
                        <sub>
                          <lrf />
                          <time />
                        </sub>
                      </div>
                    </div>
                    <sin>
                      <add>
                        <sub>
                          <lrf />
                          <adf />
                        </sub>
                        <sub>
                          <sub>
                            <sin>
                              <div>
                                <pi />
                                <const value="0.590633811836262" />
                              </div>
                            </sin>
                            <sin>
                              <cos>
                                <time />
                              </cos>
                            </sin>
                          </sub>
                          <mul>
                            <div>
                              <time />
                              <lrf />
                            </div>
                            <add>
                              <pi />
                              <div>
                                <div>
                                  <div>
                                    <div>
                                      <time />
                                      <adf />
                                    </div>
                                    <div>
                                      <pi />
                                      <segment_id />
                                    </div>
                                  </div>
                                  <sub>
                                    <lrf />
                                    <adf />
                                  </sub>
                                </div>
                                <div>
                                  <div>
                                    <div>
                                      <time />
                                      <adf />
                                    </div>
                                    <sub>
                                      <lrf />
                                      <time />
                                    </sub>
                                  </div>
                                  <add>
                                    <sin>
                                      <div>
                                        <pi />
                                        <const value="0.590633811836262" />
                                      </div>
                                    </sin>
                                    <segment_id />
                                  </add>
                                </div>
                              </div>
                            </add>
                          </mul>
                        </sub>
                      </add>
                    </sin>
                  </add>
                  <mul>
                    <cos>
                      <mul>
                        <add>
                          <time />
                          <pi />
                        </add>
                        <add>
                          <sin>
                            <mul>
                              <div>
                                <add>
                                  <pi />
                                  <const value="1.0050412202947212" />
                                </add>
                                <sub>
                                  <lrf />
                                  <adf />
                                </sub>
                              </div>
                              <add>
                                <segment_id />
                                <time />
                              </add>
                            </mul>
                          </sin>
                          <time />
                        </add>
                      </mul>
                    </cos>
                    <mul>
                      <div>
                        <lrf />
                        <const value="1.3825548505252245" />
                      </div>
                      <sin>
                        <div>
                          <pi />
                          <const value="0.590633811836262" />
                        </div>
                      </sin>
                    </mul>
                  </mul>
                </add>
              </sin>
              <div>
                <pi />
                <segment_id />
              </div>
            </div>
            <div>
              <div>
                <time />
                <adf />
              </div>
              <adf />
            </div>
          </div>
          <mul>
            <const value="0.7718146762803191" />
            <lrf />
          </mul>
        </add>
        <adf />
      </add>
    </sub>
  </vertical>
</genome>
