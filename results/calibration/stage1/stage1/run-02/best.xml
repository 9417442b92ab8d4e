<?xml version="1.0" encoding="UTF-8"?>
<genome version="2">
  <lrf orientation="114" range="84" threshold="242" />
  <horizontal>
    <add>
      <sin>
        <sub>
          <time />
          <const value="1.5290495967184947" />
        </sub>
      </sin>
      <mul>
        <sub>
          <mul>
            <add>
              <mul>
                <time />
                <cos>
                  <const value="0.3642556015385612" />
                </cos>
              </mul>
              <sub>
                <div>
                  <sub>
                    <time />
                    <const value="1.5290495967184947" />
                  </sub>
                  <time />
                </div>
                <add>
                  <mul>
                    <add>
                      <mul>
                        <time />
                        <cos>
                          <const value="0.3642556015385612" />
                        </cos>
                      </mul>
                      <sub>
                        <div>
                          <sub>
                            <const value="0.9491357557270206" />
                            <segment_id />
                          </sub>
                          <time />
                        </div>
                        <add>
                          <mul>
                            <add>
                              <pi />
                              <pi />
                            </add>
                            <sub>
                              <segment_id />
                              <time />
                            </sub>
                          </mul>
                          <mul>
                            <sub>
                              <segment_id />
                              <time />
                            </sub>
                            <div>
                              <div>
                                <pi />
                                <pi />
                              </div>
                              <sin>
                                <const value="0.387029351809961" />
                              </sin>
                            </div>
                          </mul>
                        </add>
                      </sub>
                    </add>
                    <sub>
                      <segment_id />
                      <time />
                    </sub>
                  </mul>
                  <add>
                    <add>
                      <sin>
                        <sin>
                          <mul>
                            <div>
                              <pi />
                              <pi />
                            </div>
                            <add>
                              <segment_id />
                              <time />
                            </add>
                          </mul>
                        </sin>
                      </sin>
                      <sin>
                        <const value="1.3711158796280285" />
                      </sin>
                    </add>
                    <add>
                      <segment_id />
                      <sin>
                        <time />
                      </sin>
                    </add>
                  </add>
                </add>
              </sub>
            </add>
            <sub>
              <time />
              <const value="1.5290495967184947" />
            </sub>
          </mul>
          <sub>
            <mul>
              <sin>
                <const value="1.3711158796280285" />
              </sin>
              <sub>
                <time />
                <const value="1.5290495967184947" />
              </sub>
            </mul>
            <mul>
              <mul>
                <div>
                  <const value="1.3463787191340486" />
                  <const value="1.354303545485959" />
                </div>
                <segment_id />
              </mul>
              <cos>
                <pi />
              </cos>
            </mul>
          </sub>
        </sub>
        <cos>
          <add>
            <sin>
              <cos>
                <sin>
                  <time />
                </sin>
              </cos>
            </sin>
            <sub>
              <time />
              <segment_id />
            </sub>
          </add>
        </cos>
      </mul>
    </add>
  </horizontal>
  <vertical>
    <add>
      <cos>
        <add>
          <cos>
            <div>
              <time />
              <mul>
                <segment_id />
                <pi />
              </mul>
            </div>
          </cos>
          <sin>
            <add>
              <add>
                <segment_id />
                <pi />
              </add>
              <const value="1.29310631449126" />
            </add>
          </sin>
        </add>
      </cos>
      <mul>
        <sub>
          <add>
            <sin>
              <const value="1.231638586573929" />
            </sin>
            <mul>
              <adf />
              <pi />
            </mul>
          </add>
          <mul>
            <time />
            <sub>
              <sin>
                <sub>
                  <sub>
                    <sin>
                      <segment_id />
                    </sin>
                    <segment_id />
                  </sub>
                  <time />
                </sub>
              </sin>
              <cos>
                <cos>
                  <cos>
                    <cos>
                      <pi />
                    </cos>
                  </cos>
                </cos>
              </cos>
            </sub>
          </mul>
        </sub>
        <sub>
          <sin>
            <sub>
              <sub>
                <sin>
                  <segment_id />
                </sin>
                <segment_id />
              </sub>
              <time />
            </sub>
          </sin>
          <div>
            <mul>
              <segment_id />
              <pi />
            </mul>
            <cos>
              <pi />
            </cos>
          </div>
        </sub>
      </mul>
    </add>
  </vertical>
</genome>
