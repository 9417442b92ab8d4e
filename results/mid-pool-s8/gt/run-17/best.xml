<?xml version="1.0" encoding="UTF-8"?>
<genome version="2">
  <lrf orientation="244" range="18" threshold="227" />
  <horizontal>
    <sub>
      <div>
        <sin>
          <time />
        </sin>
        <sub>
          <sin>
            <div>
              <sub>
                <div>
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
                <mul>
                  <lrf />
                  <sub>
                    <div>
                      <time />
                      <lrf />
                    </div>
                    <add>
                      <sin>
                        <time />
                      </sin>
                      <div>
                        <cos>
                          <mul>
                            <cos>
                              <time />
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
                            <pi />
                          </sin>
                        </sub>
                      </div>
                    </add>
                  </sub>
                </mul>
              </sub>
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
        <sub>
          <div>
            <time />
            <lrf />
          </div>
          <add>
            <sin>
              <sin>
                <segment_id />
              </sin>
            </sin>
            <div>
              <mul>
                <lrf />
                <div>
                  <lrf />
                  <sub>
                    <lrf />
                    <cos>
                      <lrf />
                    </cos>
                  </sub>
                </div>
              </mul>
              <sub>
                <time />
                <sin>
                  <pi />
                </sin>
              </sub>
            </div>
          </add>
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
                                        <sub>
                                          <segment_id />
                                          <time />
                                        </sub>
                                      </cos>
                                    </sub>
                                  </cos>
                                </cos>
                              </sub>
                            </cos>
                          </cos>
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
          <pi />
          <sin>
            <div>
              <div>
                <div>
                  <pi />
                  <pi />
                </div>
                <sin>
                  <lrf />
                </sin>
              </div>
              <sin>
                <sin>
                  <div>
                    <sub>
                      <div>
                        <adf />
                        <adf />
                      </div>
                      <sin>
                        <time />
                      </sin>
                    </sub>
                    <sin>
                      <sin>
                        <mul>
                          <mul>
                            <div>
                              <pi />
                              <pi />
                            </div>
                            <sin>
                              <lrf />
                            </sin>
                          </mul>
                          <sin>
                            <cos>
                              <adf />
                            </cos>
                          </sin>
                        </mul>
                      </sin>
                    </sin>
                  </div>
                </sin>
              </sin>
            </div>
          </sin>
        </add>
      </mul>
    </sub>
  </vertical>
</genome>
