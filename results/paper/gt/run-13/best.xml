<?xml version="1.0" encoding="UTF-8"?>
<genome version="2">
  <lrf orientation="133" range="80" threshold="95" />
  <horizontal>
    <sub>
      <div>
        <div>
          <add>
            <cos>
              <mul>
                <time />
                <sin>
                  <pi />
                </sin>
              </mul>
            </cos>
            <cos>
              <sin>
                <pi />
              </sin>
            </cos>
          </add>
          <sin>
            <sub>
              <segment_id />
              <time />
            </sub>
          </sin>
        </div>
        <sub>
          <div>
            <add>
              <mul>
                <const value="1.244081166069848" />
                <const value="1.0093823025956392" />
              </mul>
              <sin>
                <div>
                  <sub>
                    <add>
                      <mul>
                        <const value="1.244081166069848" />
                        <const value="1.0093823025956392" />
                      </mul>
                      <div>
                        <pi />
                        <sub>
                          <sub>
                            <const value="1.880808765254049" />
                            <cos>
                              <time />
                            </cos>
                          </sub>
                          <mul>
                            <const value="1.9248152553252997" />
                            <pi />
                          </mul>
                        </sub>
                      </div>
                    </add>
                    <pi />
                  </sub>
                  <mul>
                    <time />
                    <pi />
                  </mul>
                </div>
              </sin>
            </add>
            <mul>
              <time />
              <sin>
                <pi />
              </sin>
            </mul>
          </div>
          <mul>
            <cos>
              <pi />
            </cos>
            <pi />
          </mul>
        </sub>
      </div>
      <mul>
        <lrf />
        <div>
          <mul>
            <const value="0.25147158855161766" />
            <time />
          </mul>
          <sub>
            <add>
              <sub>
                <sin>
                  <add>
                    <segment_id />
                    <cos>
                      <const value="1.6755548137063514" />
                    </cos>
                  </add>
                </sin>
                <sin>
                  <cos>
                    <const value="0.7752676807255727" />
                  </cos>
                </sin>
              </sub>
              <cos>
                <add>
                  <pi />
                  <segment_id />
                </add>
              </cos>
            </add>
            <add>
              <mul>
                <div>
                  <add>
                    <segment_id />
                    <lrf />
                  </add>
                  <cos>
                    <mul>
                      <add>
                        <mul>
                          <add>
                            <time />
                            <segment_id />
                          </add>
                          <mul>
                            <time />
                            <div>
                              <div>
                                <segment_id />
                                <sin>
                                  <lrf />
                                </sin>
                              </div>
                              <add>
                                <lrf />
                                <segment_id />
                              </add>
                            </div>
                          </mul>
                        </mul>
                        <lrf />
                      </add>
                      <add>
                        <lrf />
                        <time />
                      </add>
                    </mul>
                  </cos>
                </div>
                <add>
                  <segment_id />
                  <cos>
                    <segment_id />
                  </cos>
                </add>
              </mul>
              <sub>
                <sin>
                  <segment_id />
                </sin>
                <const value="0.688848962979931" />
              </sub>
            </add>
          </sub>
        </div>
      </mul>
    </sub>
  </horizontal>
  <vertical>
    <sub>
      <sub>
        <cos>
          <cos>
            <mul>
              <pi />
              <sub>
                <const value="1.0983411724406495" />
                <add>
                  <const value="1.0384221520210837" />
                  <adf />
                </add>
              </sub>
            </mul>
          </cos>
        </cos>
        <add>
          <div>
            <const value="0.7851741506774221" />
            <const value="0.9175827305883995" />
          </div>
          <adf />
        </add>
      </sub>
      <mul>
        <lrf />
        <add>
          <div>
            <lrf />
            <segment_id />
          </div>
          <div>
            <sin>
              <sin>
                <add>
                  <const value="0.6640205305362512" />
                  <mul>
                    <pi />
                    <div>
                      <adf />
                      <time />
                    </div>
                  </mul>
                </add>
              </sin>
            </sin>
            <div>
              <mul>
                <pi />
                <adf />
              </mul>
              <pi />
            </div>
          </div>
        </add>
      </mul>
    </sub>
  </vertical>
</genome>
