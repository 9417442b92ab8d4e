<?xml version="1.0" encoding="UTF-8"?>
<genome version="2">
  <lrf orientation="39" range="147" threshold="237" />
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
              <cos>
                <sin>
                  <sin>
                    <segment_id />
                  </sin>
                </sin>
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
          <mul>
            <lrf />
            <const value="0.14136234395546232" />
          </mul>
          <sub>
            <cos>
              <segment_id />
            </cos>
            <mul>
              <add>
                <cos>
                  <cos>
                    <pi />
                  </cos>
                </cos>
                <sin>
                  <segment_id />
                </sin>
              </add>
              <mul>
                <cos>
                  <const value="0.26348121021113613" />
                </cos>
                <sin>
                  <segment_id />
                </sin>
              </mul>
            </mul>
          </sub>
        </sub>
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
              <sin>
                <sin>
                  <mul>
                    <div>
                      <div>
                        <mul>
                          <div>
                            <adf />
                            <const value="1.4405357462546489" />
                          </div>
                          <sin>
                            <segment_id />
                          </sin>
                        </mul>
                        <sin>
                          <sin>
                            <div>
                              <div>
                                <div>
                                  <lrf />
                                  <const value="0.8216209663693765" />
                                </div>
                                <sin>
                                  <adf />
                                </sin>
                              </div>
                              <sin>
                                <sin>
                                  <mul>
                                    <div>
                                      <sub>
                                        <pi />
                                        <lrf />
                                      </sub>
                                      <sin>
                                        <lrf />
                                      </sin>
                                    </div>
                                    <sin>
                                      <cos>
                                        <lrf />
                                      </cos>
                                    </sin>
                                  </mul>
                                </sin>
                              </sin>
                            </div>
                          </sin>
                        </sin>
                      </div>
                      <sin>
                        <lrf />
                      </sin>
                    </div>
                    <sin>
                      <cos>
                        <lrf />
                      </cos>
                    </sin>
                  </mul>
                </sin>
              </sin>
            </cos>
          </cos>
        </sub>
      </cos>
      <mul>
        <lrf />
        <add>
          <time />
          <sin>
            <sin>
              <segment_id />
            </sin>
          </sin>
        </add>
      </mul>
    </add>
  </vertical>
</genome>
