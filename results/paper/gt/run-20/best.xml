<?xml version="1.0" encoding="UTF-8"?>
<genome version="2">
  <lrf orientation="104" range="133" threshold="215" />
  <horizontal>
    <add>
      <div>
        <add>
          <sub>
            <time />
            <pi />
          </sub>
          <sub>
            <mul>
              <sin>
                <cos>
                  <pi />
                </cos>
              </sin>
              <add>
                <cos>
                  <mul>
                    <sub>
                      <pi />
                      <const value="0.5393149237872565" />
                    </sub>
                    <mul>
                      <lrf />
                      <div>
                        <time />
                        <add>
                          <sub>
                            <sin>
                              <div>
                                <mul>
                                  <lrf />
                                  <pi />
                                </mul>
                                <sin>
                                  <add>
                                    <sub>
                                      <add>
                                        <pi />
                                        <lrf />
                                      </add>
                                      <segment_id />
                                    </sub>
                                    <add>
                                      <div>
                                        <segment_id />
                                        <time />
                                      </div>
                                      <sin>
                                        <const value="1.731272203199024" />
                                      </sin>
                                    </add>
                                  </add>
                                </sin>
                              </div>
                            </sin>
                            <sub>
                              <const value="0.4435111909079472" />
                              <sub>
                                <cos>
                                  <pi />
                                </cos>
                                <sub>
                                  <mul>
                                    <pi />
                                    <const value="1.3446967392369322" />
                                  </mul>
                                  <mul>
                                    <add>
                                      <segment_id />
                                      <const value="1.7197550154294223" />
                                    </add>
                                    <div>
                                      <segment_id />
                                      <const value="0.49900485257949856" />
                                    </div>
                                  </mul>
                                </sub>
                              </sub>
                            </sub>
                          </sub>
                          <sin>
                            <div>
                              <segment_id />
                              <time />
                            </div>
                          </sin>
                        </add>
                      </div>
                    </mul>
                  </mul>
                </cos>
                <mul>
                  <pi />
                  <mul>
                    <add>
                      <segment_id />
                      <time />
                    </add>
                    <add>
                      <segment_id />
                      <time />
                    </add>
                  </mul>
                </mul>
              </add>
            </mul>
            <sub>
              <sin>
                <mul>
                  <mul>
                    <sub>
                      <pi />
                      <cos>
                        <segment_id />
                      </cos>
                    </sub>
                    <cos>
                      <cos>
                        <time />
                      </cos>
                    </cos>
                  </mul>
                  <sub>
                    <sin>
                      <add>
                        <segment_id />
                        <time />
                      </add>
                    </sin>
                    <mul>
                      <lrf />
                      <add>
                        <const value="0.265341108258232" />
                        <cos>
                          <mul>
                            <time />
                            <lrf />
                          </mul>
                        </cos>
                      </add>
                    </mul>
                  </sub>
                </mul>
              </sin>
              <mul>
                <sub>
                  <pi />
                  <cos>
                    <segment_id />
                  </cos>
                </sub>
                <cos>
                  <cos>
                    <time />
                  </cos>
                </cos>
              </mul>
            </sub>
          </sub>
        </add>
        <sin>
          <add>
            <segment_id />
            <time />
          </add>
        </sin>
      </div>
      <mul>
        <lrf />
        <const value="0.43321735154098784" />
      </mul>
    </add>
  </horizontal>
  <vertical>
    <sub>
      <sub>
        <add>
          <pi />
          <const value="0.5848296550763692" />
        </add>
        <add>
          <adf />
          <cos>
            <time />
          </cos>
        </add>
      </sub>
      <mul>
        <lrf />
        <add>
          <div>
            <sub>
              <cos>
                <time />
              </cos>
              <time />
            </sub>
            <sin>
              <segment_id />
            </sin>
          </div>
          <div>
            <sub>
              <add>
                <adf />
                <time />
              </add>
              <cos>
                <adf />
              </cos>
            </sub>
            <adf />
          </div>
        </add>
      </mul>
    </sub>
  </vertical>
</genome>
