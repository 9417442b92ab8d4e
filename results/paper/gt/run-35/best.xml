<?xml version="1.0" encoding="UTF-8"?>
<genome version="2">
  <lrf orientation="205" range="97" threshold="51" />
  <horizontal>
    <add>
      <div>
        <sin>
          <time />
        </sin>
        <add>
          <cos>
            <div>
              <add>
                <lrf />
                <const value="0.17561375547920077" />
              </add>
              <add>
                <cos>
                  <segment_id />
                </cos>
                <sub>
                  <sin>
                    <sin>
                      <time />
                    </sin>
                  </sin>
                  <segment_id />
                </sub>
              </add>
            </div>
          </cos>
          <pi />
        </add>
      </div>
      <mul>
        <lrf />
        <div>
          <mul>
            <lrf />
            <div>
              <add>
                <lrf />
                <const value="0.17561375547920077" />
              </add>
              <div>
                <time />
                <add>
                  <cos>
                    <segment_id />
                  </cos>
                  <mul>
                    <lrf />
                    <div>
                      <add>
                        <lrf />
                        <sin>
                          <time />
                        </sin>
                      </add>
                      <add>
                        <cos>
                          <segment_id />
                        </cos>
                        <sub>
                          <sin>
                            <sin>
                              <time />
                            </sin>
                          </sin>
                          <segment_id />
                        </sub>
                      </add>
                    </div>
                  </mul>
                </add>
              </div>
            </div>
          </mul>
          <add>
            <sin>
              <time />
            </sin>
            <sub>
              <sin>
                <div>
                  <sin>
                    <time />
                  </sin>
                  <add>
                    <cos>
                      <div>
                        <sin>
                          <time />
                        </sin>
                        <add>
                          <lrf />
                          <const value="0.17561375547920077" />
                        </add>
                      </div>
                    </cos>
                    <sin>
                      <time />
                    </sin>
                  </add>
                </div>
              </sin>
              <segment_id />
            </sub>
          </add>
        </div>
      </mul>
    </add>
  </horizontal>
  <vertical>
    <add>
      <sin>
        <sub>
          <div>
            <pi />
            <segment_id />
          </div>
          <sub>
            <mul>
              <segment_id />
              <segment_id />
            </mul>
            <sub>
              <div>
                <const value="0.2828921675629146" />
                <segment_id />
              </div>
              <add>
                <pi />
                <time />
              </add>
            </sub>
          </sub>
        </sub>
      </sin>
      <mul>
        <lrf />
        <mul>
          <adf />
          <cos>
            <mul>
              <mul>
                <adf />
                <time />
              </mul>
              <mul>
                <sub>
                  <lrf />
                  <pi />
                </sub>
                <mul>
                  <add>
                    <time />
                    <lrf />
                  </add>
                  <sub>
                    <sin>
                      <sub>
                        <div>
                          <time />
                          <segment_id />
                        </div>
                        <sub>
                          <mul>
                            <segment_id />
                            <segment_id />
                          </mul>
                          <sub>
                            <div>
                              <pi />
                              <segment_id />
                            </div>
                            <sub>
                              <mul>
                                <segment_id />
                                <segment_id />
                              </mul>
                              <sub>
                                <div>
                                  <const value="0.2828921675629146" />
                                  <segment_id />
                                </div>
                                <add>
                                  <pi />
                                  <time />
                                </add>
                              </sub>
                            </sub>
                          </sub>
                        </sub>
                      </sub>
                    </sin>
                    <mul>
                      <lrf />
                      <div>
                        <segment_id />
                        <cos>
                          <add>
                            <mul>
                              <adf />
                              <lrf />
                            </mul>
                            <mul>
                              <lrf />
                              <div>
                                <const value="1.30664269396572" />
                                <cos>
                                  <mul>
                                    <add>
                                      <const value="0.3132112211722262" />
                                      <pi />
                                    </add>
                                    <div>
                                      <div>
                                        <const value="0.2828921675629146" />
                                        <segment_id />
                                      </div>
                                      <div>
                                        <sub>
                                          <time />
                                          <time />
                                        </sub>
                                        <div>
                                          <time />
                                          <lrf />
                                        </div>
                                      </div>
                                    </div>
                                  </mul>
                                </cos>
                              </div>
                            </mul>
                          </add>
                        </cos>
                      </div>
                    </mul>
                  </sub>
                </mul>
              </mul>
            </mul>
          </cos>
        </mul>
      </mul>
    </add>
  </vertical>
</genome>
