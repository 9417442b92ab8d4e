<?xml version="1.0" encoding="UTF-8"?>
<genome version="2">
  <lrf orientation="207" range="203" threshold="196" />
  <horizontal>
    <add>
      <div>
        <sin>
          <time />
        </sin>
        <sub>
          <sin>
            <sin>
              <const value="0.6571425456583861" />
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
        <mul>
          <add>
            <cos>
              <const value="1.335767414594849" />
            </cos>
            <div>
              <cos>
                <cos>
                  <pi />
                </cos>
              </cos>
              <mul>
                <cos>
                  <lrf />
                </cos>
                <sin>
                  <pi />
                </sin>
              </mul>
            </div>
          </add>
          <sub>
            <cos>
              <segment_id />
            </cos>
            <mul>
              <cos>
                <cos>
                  <lrf />
                </cos>
              </cos>
              <add>
                <cos>
                  <lrf />
                </cos>
                <sin>
                  <time />
                </sin>
              </add>
            </mul>
          </sub>
        </mul>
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
            <sin>
              <mul>
                <sin>
                  <div>
                    <div>
                      <mul>
                        <lrf />
                        <pi />
                      </mul>
                      <sin>
                        <lrf />
                      </sin>
                    </div>
                    <sin>
                      <sin>
                        <div>
                          <div>
                            <div>
                              <const value="0.9373590018045683" />
                              <segment_id />
                            </div>
                            <sin>
                              <adf />
                            </sin>
                          </div>
                          <sin>
                            <cos>
                              <lrf />
                            </cos>
                          </sin>
                        </div>
                      </sin>
                    </sin>
                  </div>
                </sin>
                <sin>
                  <sin>
                    <mul>
                      <mul>
                        <sub>
                          <adf />
                          <const value="0.053552248538048186" />
                        </sub>
                        <sin>
                          <segment_id />
                        </sin>
                      </mul>
                      <sin>
                        <mul>
                          <lrf />
                          <const value="1.1969795877438327" />
                        </mul>
                      </sin>
                    </mul>
                  </sin>
                </sin>
              </mul>
            </sin>
          </cos>
        </sub>
      </cos>
      <mul>
        <lrf />
        <sub>
          <div>
            <segment_id />
            <time />
          </div>
          <sin>
            <add>
              <sub>
                <sub>
                  <pi />
                  <const value="1.5154714308457857" />
                </sub>
                <sin>
                  <segment_id />
                </sin>
              </sub>
              <sin>
                <sin>
                  <mul>
                    <sin>
                      <div>
                        <div>
                          <mul>
                            <lrf />
                            <pi />
                          </mul>
                          <sin>
                            <lrf />
                          </sin>
                        </div>
                        <sin>
                          <sin>
                            <div>
                              <add>
                                <time />
                                <time />
                              </add>
                              <sin>
                                <cos>
                                  <lrf />
                                </cos>
                              </sin>
                            </div>
                          </sin>
                        </sin>
                      </div>
                    </sin>
                    <sin>
                      <sin>
                        <mul>
                          <mul>
                            <sub>
                              <adf />
                              <const value="0.053552248538048186" />
                            </sub>
                            <sin>
                              <segment_id />
                            </sin>
                          </mul>
                          <sin>
                            <mul>
                              <lrf />
                              <const value="1.1969795877438327" />
                            </mul>
                          </sin>
                        </mul>
                      </sin>
                    </sin>
                  </mul>
                </sin>
              </sin>
            </add>
          </sin>
        </sub>
      </mul>
    </sub>
  </vertical>
</genome>
