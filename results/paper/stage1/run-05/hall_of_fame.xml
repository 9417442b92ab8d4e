<?xml version="1.0" encoding="UTF-8"?>
<hall_of_fame version="1" size="10" aggregate="mean">
  <entry stage="1" rank="0" fitness="72.3801060988949" generation="38" index="48" scene="plain" terrain="smooth" map_seed="1" trial_seeds="5019334048466594263">
    <genome version="2">
      <lrf orientation="204" range="65" threshold="116" />
      <horizontal>
        <add>
          <add>
            <mul>
              <sin>
                <pi />
              </sin>
              <sin>
                <pi />
              </sin>
            </mul>
            <sin>
              <sin>
                <pi />
              </sin>
            </sin>
          </add>
          <sin>
            <sub>
              <div>
                <segment_id />
                <segment_id />
              </div>
              <mul>
                <time />
                <pi />
              </mul>
            </sub>
          </sin>
        </add>
      </horizontal>
      <vertical>
        <sin>
          <add>
            <cos>
              <const value="1.6061746172299527" />
            </cos>
            <mul>
              <pi />
              <time />
            </mul>
          </add>
        </sin>
      </vertical>
    </genome>
  </entry>
  <entry stage="1" rank="1" fitness="69.0815169948577" generation="34" index="0" scene="plain" terrain="smooth" map_seed="1" trial_seeds="2895800100772817891">
    <genome version="2">
      <lrf orientation="204" range="65" threshold="116" />
      <horizontal>
        <add>
          <add>
            <mul>
              <mul>
                <time />
                <pi />
              </mul>
              <sin>
                <pi />
              </sin>
            </mul>
            <sin>
              <sin>
                <pi />
              </sin>
            </sin>
          </add>
          <sin>
            <sub>
              <div>
                <segment_id />
                <segment_id />
              </div>
              <mul>
                <time />
                <pi />
              </mul>
            </sub>
          </sin>
        </add>
      </horizontal>
      <vertical>
        <sin>
          <add>
            <cos>
              <mul>
                <sin>
                  <sub>
                    <div>
                      <mul>
                        <adf />
                        <segment_id />
                      </mul>
                      <mul>
                        <adf />
                        <time />
                      </mul>
                    </div>
                    <pi />
                  </sub>
                </sin>
                <cos>
                  <const value="0.8550916375732995" />
                </cos>
              </mul>
            </cos>
            <mul>
              <pi />
              <time />
            </mul>
          </add>
        </sin>
      </vertical>
    </genome>
  </entry>
  <entry stage="1" rank="2" fitness="68.7533808331515" generation="38" index="0" scene="plain" terrain="smooth" map_seed="1" trial_seeds="5019334048466594263">
    <genome version="2">
      <lrf orientation="204" range="65" threshold="116" />
      <horizontal>
        <add>
          <add>
            <mul>
              <mul>
                <time />
                <pi />
              </mul>
              <sin>
                <pi />
              </sin>
            </mul>
            <sin>
              <sin>
                <pi />
              </sin>
            </sin>
          </add>
          <sin>
            <sub>
              <div>
                <segment_id />
                <segment_id />
              </div>
              <mul>
                <time />
                <pi />
              </mul>
            </sub>
          </sin>
        </add>
      </horizontal>
      <vertical>
        <sin>
          <add>
            <cos>
              <const value="1.6061746172299527" />
            </cos>
            <mul>
              <pi />
              <time />
            </mul>
          </add>
        </sin>
      </vertical>
    </genome>
  </entry>
  <entry stage="1" rank="3" fitness="52.658512409684455" generation="25" index="139" scene="plain" terrain="smooth" map_seed="1" trial_seeds="14213663132533228506">
    <genome version="2">
      <lrf orientation="204" range="65" threshold="116" />
      <horizontal>
        <add>
          <add>
            <sin>
              <cos>
                <time />
              </cos>
            </sin>
            <mul>
              <sub>
                <sub>
                  <segment_id />
                  <const value="1.0772228376529216" />
                </sub>
                <sin>
                  <segment_id />
                </sin>
              </sub>
              <add>
                <sin>
                  <sub>
                    <time />
                    <const value="0.6853001220959538" />
                  </sub>
                </sin>
                <sin>
                  <pi />
                </sin>
              </add>
            </mul>
          </add>
          <sin>
            <sub>
              <sub>
                <cos>
                  <time />
                </cos>
                <sin>
                  <time />
                </sin>
              </sub>
              <pi />
            </sub>
          </sin>
        </add>
      </horizontal>
      <vertical>
        <mul>
          <add>
            <const value="0.6404255644206258" />
            <segment_id />
          </add>
          <sin>
            <div>
              <add>
                <pi />
                <time />
              </add>
              <add>
                <sub>
                  <time />
                  <time />
                </sub>
                <const value="1.1724281637843637" />
              </add>
            </div>
          </sin>
        </mul>
      </vertical>
    </genome>
  </entry>
  <entry stage="1" rank="4" fitness="51.036170531439666" generation="27" index="73" scene="plain" terrain="smooth" map_seed="1" trial_seeds="17671729573389559218">
    <genome version="2">
      <lrf orientation="204" range="65" threshold="116" />
      <horizontal>
        <add>
          <add>
            <sin>
              <cos>
                <time />
              </cos>
            </sin>
            <cos>
              <const value="1.7604758895546682" />
            </cos>
          </add>
          <sin>
            <sub>
              <sub>
                <cos>
                  <time />
                </cos>
                <sin>
                  <time />
                </sin>
              </sub>
              <pi />
            </sub>
          </sin>
        </add>
      </horizontal>
      <vertical>
        <mul>
          <add>
            <const value="0.6404255644206258" />
            <mul>
              <sub>
                <const value="0.4831204630878696" />
                <const value="0.5585924919385081" />
              </sub>
              <adf />
            </mul>
          </add>
          <sin>
            <cos>
              <time />
            </cos>
          </sin>
        </mul>
      </vertical>
    </genome>
  </entry>
  <entry stage="1" rank="5" fitness="50.953208497183184" generation="37" index="4" scene="plain" terrain="smooth" map_seed="1" trial_seeds="2197237986601945796">
    <genome version="2">
      <lrf orientation="204" range="65" threshold="116" />
      <horizontal>
        <add>
          <add>
            <mul>
              <mul>
                <time />
                <pi />
              </mul>
              <sin>
                <pi />
              </sin>
            </mul>
            <sin>
              <sin>
                <pi />
              </sin>
            </sin>
          </add>
          <sin>
            <sub>
              <div>
                <segment_id />
                <segment_id />
              </div>
              <mul>
                <time />
                <pi />
              </mul>
            </sub>
          </sin>
        </add>
      </horizontal>
      <vertical>
        <sin>
          <add>
            <cos>
              <sub>
                <div>
                  <segment_id />
                  <segment_id />
                </div>
                <time />
              </sub>
            </cos>
            <mul>
              <pi />
              <time />
            </mul>
          </add>
        </sin>
      </vertical>
    </genome>
  </entry>
  <entry stage="1" rank="6" fitness="50.264279231534964" generation="29" index="113" scene="plain" terrain="smooth" map_seed="1" trial_seeds="1463968073740038205">
    <genome version="2">
      <lrf orientation="204" range="65" threshold="116" />
      <horizontal>
        <const value="0.2870582746281052" />
      </horizontal>
      <vertical>
        <mul>
          <sin>
            <cos>
              <mul>
                <sub>
                  <cos>
                    <time />
                  </cos>
                  <const value="1.5684168799527944" />
                </sub>
                <mul>
                  <sin>
                    <sub>
                      <sub>
                        <time />
                        <pi />
                      </sub>
                      <sin>
                        <segment_id />
                      </sin>
                    </sub>
                  </sin>
                  <cos>
                    <add>
                      <cos>
                        <const value="1.6061746172299527" />
                      </cos>
                      <mul>
                        <sin>
                          <cos>
                            <mul>
                              <cos>
                                <add>
                                  <cos>
                                    <const value="1.6061746172299527" />
                                  </cos>
                                  <div>
                                    <time />
                                    <sin>
                                      <const value="1.85440523025402" />
                                    </sin>
                                  </div>
                                </add>
                              </cos>
                              <mul>
                                <sin>
                                  <sin>
                                    <mul>
                                      <pi />
                                      <pi />
                                    </mul>
                                  </sin>
                                </sin>
                                <cos>
                                  <add>
                                    <cos>
                                      <const value="1.6061746172299527" />
                                    </cos>
                                    <add>
                                      <pi />
                                      <time />
                                    </add>
                                  </add>
                                </cos>
                              </mul>
                            </mul>
                          </cos>
                        </sin>
                        <mul>
                          <div>
                            <adf />
                            <const value="0.009070339730427701" />
                          </div>
                          <cos>
                            <add>
                              <cos>
                                <cos>
                                  <time />
                                </cos>
                              </cos>
                              <pi />
                            </add>
                          </cos>
                        </mul>
                      </mul>
                    </add>
                  </cos>
                </mul>
              </mul>
            </cos>
          </sin>
          <mul>
            <div>
              <adf />
              <const value="0.009070339730427701" />
            </div>
            <cos>
              <add>
                <cos>
                  <cos>
                    <time />
                  </cos>
                </cos>
                <add>
                  <pi />
                  <time />
                </add>
              </add>
            </cos>
          </mul>
        </mul>
      </vertical>
    </genome>
  </entry>
  <entry stage="1" rank="7" fitness="48.87268517172547" generation="39" index="87" scene="plain" terrain="smooth" map_seed="1" trial_seeds="493676247299433415">
    <genome version="2">
      <lrf orientation="204" range="65" threshold="116" />
      <horizontal>
        <div>
          <div>
            <div>
              <sin>
                <pi />
              </sin>
              <sin>
                <const value="0.2870582746281052" />
              </sin>
            </div>
            <cos>
              <div>
                <div>
                  <add>
                    <time />
                    <pi />
                  </add>
                  <sin>
                    <add>
                      <time />
                      <pi />
                    </add>
                  </sin>
                </div>
                <sin>
                  <pi />
                </sin>
              </div>
            </cos>
          </div>
          <time />
        </div>
      </horizontal>
      <vertical>
        <mul>
          <sin>
            <cos>
              <mul>
                <sub>
                  <cos>
                    <time />
                  </cos>
                  <const value="1.5684168799527944" />
                </sub>
                <mul>
                  <sin>
                    <add>
                      <pi />
                      <time />
                    </add>
                  </sin>
                  <cos>
                    <add>
                      <cos>
                        <const value="1.6061746172299527" />
                      </cos>
                      <div>
                        <time />
                        <add>
                          <mul>
                            <adf />
                            <segment_id />
                          </mul>
                          <sin>
                            <sub>
                              <adf />
                              <time />
                            </sub>
                          </sin>
                        </add>
                      </div>
                    </add>
                  </cos>
                </mul>
              </mul>
            </cos>
          </sin>
          <mul>
            <div>
              <adf />
              <const value="0.009070339730427701" />
            </div>
            <cos>
              <add>
                <cos>
                  <cos>
                    <time />
                  </cos>
                </cos>
                <add>
                  <pi />
                  <time />
                </add>
              </add>
            </cos>
          </mul>
        </mul>
      </vertical>
    </genome>
  </entry>
  <entry stage="1" rank="8" fitness="48.8033637100237" generation="34" index="1" scene="plain" terrain="smooth" map_seed="1" trial_seeds="2895800100772817891">
    <genome version="2">
      <lrf orientation="204" range="65" threshold="116" />
      <horizontal>
        <cos>
          <add>
            <pi />
            <mul>
              <segment_id />
              <pi />
            </mul>
          </add>
        </cos>
      </horizontal>
      <vertical>
        <mul>
          <sin>
            <cos>
              <mul>
                <sub>
                  <cos>
                    <time />
                  </cos>
                  <const value="1.5684168799527944" />
                </sub>
                <mul>
                  <sin>
                    <sin>
                      <add>
                        <cos>
                          <const value="1.6061746172299527" />
                        </cos>
                        <mul>
                          <sin>
                            <cos>
                              <mul>
                                <add>
                                  <const value="0.6404255644206258" />
                                  <segment_id />
                                </add>
                                <mul>
                                  <sin>
                                    <sin>
                                      <mul>
                                        <pi />
                                        <pi />
                                      </mul>
                                    </sin>
                                  </sin>
                                  <cos>
                                    <add>
                                      <cos>
                                        <const value="1.6061746172299527" />
                                      </cos>
                                      <add>
                                        <pi />
                                        <time />
                                      </add>
                                    </add>
                                  </cos>
                                </mul>
                              </mul>
                            </cos>
                          </sin>
                          <mul>
                            <div>
                              <adf />
                              <const value="0.009070339730427701" />
                            </div>
                            <mul>
                              <sub>
                                <const value="0.4831204630878696" />
                                <const value="0.5585924919385081" />
                              </sub>
                              <adf />
                            </mul>
                          </mul>
                        </mul>
                      </add>
                    </sin>
                  </sin>
                  <cos>
                    <add>
                      <cos>
                        <const value="1.6061746172299527" />
                      </cos>
                      <div>
                        <time />
                        <add>
                          <mul>
                            <adf />
                            <segment_id />
                          </mul>
                          <sin>
                            <sub>
                              <adf />
                              <time />
                            </sub>
                          </sin>
                        </add>
                      </div>
                    </add>
                  </cos>
                </mul>
              </mul>
            </cos>
          </sin>
          <mul>
            <div>
              <adf />
              <const value="0.009070339730427701" />
            </div>
            <cos>
              <add>
                <cos>
                  <cos>
                    <time />
                  </cos>
                </cos>
                <add>
                  <pi />
                  <time />
                </add>
              </add>
            </cos>
          </mul>
        </mul>
      </vertical>
    </genome>
  </entry>
  <entry stage="1" rank="9" fitness="48.77496375688805" generation="5" index="186" scene="plain" terrain="smooth" map_seed="1" trial_seeds="867956970146118452">
    <genome version="2">
      <lrf orientation="237" range="247" threshold="13" />
      <horizontal>
        <cos>
          <time />
        </cos>
      </horizontal>
      <vertical>
        <cos>
          <sub>
            <sub>
              <adf />
              <time />
            </sub>
            <segment_id />
          </sub>
        </cos>
      </vertical>
    </genome>
  </entry>
</hall_of_fame>
