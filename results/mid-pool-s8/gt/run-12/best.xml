<?xml version="1.0" encoding="UTF-8"?>
<genome version="2">
  <lrf orientation="91" range="151" threshold="180" />
  <horizontal>
    <sub>
      <div>
        <sin>
          <time />
        </sin>
        <sub>
          <sin>
            <sub>
              <cos>
                <lrf />
              </cos>
              <sub>
                <div>
                  <sin>
                    <time />
                  </sin>
                  <sub>
                    <sin>
                      <div>
                        <sin>
                          <cos>
                            <const value="1.598750241797609" />
                          </cos>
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
                <mul>
                  <lrf />
                  <add>
                    <lrf />
                    <mul>
                      <cos>
                        <pi />
                      </cos>
                      <div>
                        <cos>
                          <div>
                            <sin>
                              <const value="0.6571425456583861" />
                            </sin>
                            <add>
                              <cos>
                                <segment_id />
                              </cos>
                              <sub>
                                <cos>
                                  <segment_id />
                                </cos>
                                <sub>
                                  <sin>
                                    <div>
                                      <sin>
                                        <cos>
                                          <const value="1.598750241797609" />
                                        </cos>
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
                              </sub>
                            </add>
                          </div>
                        </cos>
                        <add>
                          <cos>
                            <pi />
                          </cos>
                          <sin>
                            <time />
                          </sin>
                        </add>
                      </div>
                    </mul>
                  </add>
                </mul>
              </sub>
            </sub>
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
              <pi />
            </cos>
            <div>
              <cos>
                <add>
                  <cos>
                    <time />
                  </cos>
                  <sin>
                    <pi />
                  </sin>
                </add>
              </cos>
              <add>
                <cos>
                  <mul>
                    <lrf />
                    <div>
                      <div>
                        <segment_id />
                        <lrf />
                      </div>
                      <add>
                        <cos>
                          <const value="1.6007467967563096" />
                        </cos>
                        <div>
                          <cos>
                            <cos>
                              <const value="1.429119218385385" />
                            </cos>
                          </cos>
                          <sub>
                            <cos>
                              <lrf />
                            </cos>
                            <sin>
                              <time />
                            </sin>
                          </sub>
                        </div>
                      </add>
                    </div>
                  </mul>
                </cos>
                <sin>
                  <time />
                </sin>
              </add>
            </div>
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
                      <cos>
                        <cos>
                          <add>
                            <time />
                            <time />
                          </add>
                        </cos>
                      </cos>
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
      <sin>
        <adf />
      </sin>
    </sub>
  </vertical>
</genome>
