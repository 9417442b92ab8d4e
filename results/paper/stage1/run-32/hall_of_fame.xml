<?xml version="1.0" encoding="UTF-8"?>
<hall_of_fame version="1" size="10" aggregate="mean">
  <entry stage="1" rank="0" fitness="172.62570821361476" generation="31" index="2" scene="plain" terrain="smooth" map_seed="1" trial_seeds="12345890359494428719">
    <genome version="2">
      <lrf orientation="10" range="165" threshold="250" />
      <horizontal>
        <sin>
          <div>
            <div>
              <const value="0.14787968599397838" />
              <mul>
                <time />
                <time />
              </mul>
            </div>
            <add>
              <div>
                <sin>
                  <pi />
                </sin>
                <mul>
                  <time />
                  <time />
                </mul>
              </div>
              <pi />
            </add>
          </div>
        </sin>
      </horizontal>
      <vertical>
        <sin>
          <sub>
            <adf />
            <pi />
          </sub>
        </sin>
      </vertical>
    </genome>
  </entry>
  <entry stage="1" rank="1" fitness="158.18189580839052" generation="31" index="0" scene="plain" terrain="smooth" map_seed="1" trial_seeds="12345890359494428719">
    <genome version="2">
      <lrf orientation="10" range="165" threshold="250" />
      <horizontal>
        <div>
          <sin>
            <sin>
              <sub>
                <mul>
                  <time />
                  <segment_id />
                </mul>
                <mul>
                  <sub>
                    <mul>
                      <time />
                      <segment_id />
                    </mul>
                    <add>
                      <div>
                        <pi />
                        <sin>
                          <sub>
                            <time />
                            <segment_id />
                          </sub>
                        </sin>
                      </div>
                      <cos>
                        <const value="0.004020694954545823" />
                      </cos>
                    </add>
                  </sub>
                  <time />
                </mul>
              </sub>
            </sin>
          </sin>
          <mul>
            <time />
            <time />
          </mul>
        </div>
      </horizontal>
      <vertical>
        <add>
          <mul>
            <cos>
              <pi />
            </cos>
            <div>
              <adf />
              <pi />
            </div>
          </mul>
          <sin>
            <pi />
          </sin>
        </add>
      </vertical>
    </genome>
  </entry>
  <entry stage="1" rank="2" fitness="157.51014532416107" generation="31" index="5" scene="plain" terrain="smooth" map_seed="1" trial_seeds="12345890359494428719">
    <genome version="2">
      <lrf orientation="10" range="165" threshold="250" />
      <horizontal>
        <sin>
          <div>
            <div>
              <const value="0.14787968599397838" />
              <mul>
                <time />
                <time />
              </mul>
            </div>
            <add>
              <div>
                <sin>
                  <pi />
                </sin>
                <sin>
                  <sin>
                    <sub>
                      <mul>
                        <time />
                        <segment_id />
                      </mul>
                      <add>
                        <div>
                          <pi />
                          <sin>
                            <mul>
                              <time />
                              <time />
                            </mul>
                          </sin>
                        </div>
                        <cos>
                          <cos>
                            <pi />
                          </cos>
                        </cos>
                      </add>
                    </sub>
                  </sin>
                </sin>
              </div>
              <pi />
            </add>
          </div>
        </sin>
      </horizontal>
      <vertical>
        <sin>
          <sin>
            <sin>
              <add>
                <sin>
                  <mul>
                    <sin>
                      <sin>
                        <sub>
                          <adf />
                          <pi />
                        </sub>
                      </sin>
                    </sin>
                    <div>
                      <adf />
                      <pi />
                    </div>
                  </mul>
                </sin>
                <sin>
                  <sin>
                    <sin>
                      <add>
                        <sin>
                          <add>
                            <div>
                              <adf />
                              <pi />
                            </div>
                            <sin>
                              <sin>
                                <sin>
                                  <mul>
                                    <sub>
                                      <adf />
                                      <pi />
                                    </sub>
                                    <div>
                                      <adf />
                                      <pi />
                                    </div>
                                  </mul>
                                </sin>
                              </sin>
                            </sin>
                          </add>
                        </sin>
                        <sin>
                          <sub>
                            <adf />
                            <pi />
                          </sub>
                        </sin>
                      </add>
                    </sin>
                  </sin>
                </sin>
              </add>
            </sin>
          </sin>
        </sin>
      </vertical>
    </genome>
  </entry>
  <entry stage="1" rank="3" fitness="152.4255093724141" generation="26" index="0" scene="plain" terrain="smooth" map_seed="1" trial_seeds="3389184457421459557">
    <genome version="2">
      <lrf orientation="10" range="165" threshold="250" />
      <horizontal>
        <div>
          <sin>
            <sin>
              <sub>
                <mul>
                  <time />
                  <segment_id />
                </mul>
                <add>
                  <div>
                    <pi />
                    <sin>
                      <sub>
                        <time />
                        <segment_id />
                      </sub>
                    </sin>
                  </div>
                  <cos>
                    <const value="0.004020694954545823" />
                  </cos>
                </add>
              </sub>
            </sin>
          </sin>
          <mul>
            <time />
            <time />
          </mul>
        </div>
      </horizontal>
      <vertical>
        <add>
          <sin>
            <mul>
              <cos>
                <pi />
              </cos>
              <div>
                <adf />
                <pi />
              </div>
            </mul>
          </sin>
          <mul>
            <sin>
              <mul>
                <cos>
                  <pi />
                </cos>
                <div>
                  <adf />
                  <pi />
                </div>
              </mul>
            </sin>
            <div>
              <adf />
              <pi />
            </div>
          </mul>
        </add>
      </vertical>
    </genome>
  </entry>
  <entry stage="1" rank="4" fitness="145.79213928998698" generation="17" index="78" scene="plain" terrain="smooth" map_seed="1" trial_seeds="8334487027076766947">
    <genome version="2">
      <lrf orientation="10" range="165" threshold="250" />
      <horizontal>
        <div>
          <sin>
            <sin>
              <sub>
                <sub>
                  <mul>
                    <time />
                    <segment_id />
                  </mul>
                  <cos>
                    <sub>
                      <time />
                      <segment_id />
                    </sub>
                  </cos>
                </sub>
                <add>
                  <div>
                    <pi />
                    <sin>
                      <sub>
                        <time />
                        <segment_id />
                      </sub>
                    </sin>
                  </div>
                  <cos>
                    <const value="0.004020694954545823" />
                  </cos>
                </add>
              </sub>
            </sin>
          </sin>
          <mul>
            <time />
            <time />
          </mul>
        </div>
      </horizontal>
      <vertical>
        <add>
          <sin>
            <mul>
              <cos>
                <pi />
              </cos>
              <div>
                <adf />
                <pi />
              </div>
            </mul>
          </sin>
          <sin>
            <sin>
              <sub>
                <adf />
                <pi />
              </sub>
            </sin>
          </sin>
        </add>
      </vertical>
    </genome>
  </entry>
  <entry stage="1" rank="5" fitness="145.5158047989276" generation="19" index="2" scene="plain" terrain="smooth" map_seed="1" trial_seeds="5756959724426206859">
    <genome version="2">
      <lrf orientation="10" range="165" threshold="250" />
      <horizontal>
        <div>
          <sin>
            <sin>
              <sub>
                <sub>
                  <mul>
                    <time />
                    <segment_id />
                  </mul>
                  <cos>
                    <pi />
                  </cos>
                </sub>
                <add>
                  <div>
                    <pi />
                    <sin>
                      <sub>
                        <time />
                        <segment_id />
                      </sub>
                    </sin>
                  </div>
                  <cos>
                    <const value="0.004020694954545823" />
                  </cos>
                </add>
              </sub>
            </sin>
          </sin>
          <mul>
            <time />
            <time />
          </mul>
        </div>
      </horizontal>
      <vertical>
        <add>
          <sin>
            <mul>
              <cos>
                <pi />
              </cos>
              <div>
                <adf />
                <pi />
              </div>
            </mul>
          </sin>
          <sin>
            <sin>
              <sub>
                <adf />
                <pi />
              </sub>
            </sin>
          </sin>
        </add>
      </vertical>
    </genome>
  </entry>
  <entry stage="1" rank="6" fitness="141.66726940930803" generation="29" index="46" scene="plain" terrain="smooth" map_seed="1" trial_seeds="9389049580812759776">
    <genome version="2">
      <lrf orientation="10" range="165" threshold="250" />
      <horizontal>
        <sin>
          <div>
            <div>
              <const value="0.14787968599397838" />
              <mul>
                <time />
                <time />
              </mul>
            </div>
            <add>
              <div>
                <sin>
                  <sin>
                    <sub>
                      <const value="1.031041615491202" />
                      <segment_id />
                    </sub>
                  </sin>
                </sin>
                <mul>
                  <time />
                  <time />
                </mul>
              </div>
              <pi />
            </add>
          </div>
        </sin>
      </horizontal>
      <vertical>
        <sin>
          <sub>
            <adf />
            <pi />
          </sub>
        </sin>
      </vertical>
    </genome>
  </entry>
  <entry stage="1" rank="7" fitness="139.2068146643539" generation="25" index="34" scene="plain" terrain="smooth" map_seed="1" trial_seeds="16251025306728659329">
    <genome version="2">
      <lrf orientation="10" range="165" threshold="250" />
      <horizontal>
        <div>
          <sin>
            <sin>
              <sub>
                <sub>
                  <mul>
                    <time />
                    <segment_id />
                  </mul>
                  <cos>
                    <pi />
                  </cos>
                </sub>
                <add>
                  <div>
                    <pi />
                    <sin>
                      <sub>
                        <time />
                        <segment_id />
                      </sub>
                    </sin>
                  </div>
                  <cos>
                    <const value="0.004020694954545823" />
                  </cos>
                </add>
              </sub>
            </sin>
          </sin>
          <mul>
            <time />
            <time />
          </mul>
        </div>
      </horizontal>
      <vertical>
        <add>
          <sin>
            <mul>
              <sin>
                <mul>
                  <sin>
                    <mul>
                      <cos>
                        <pi />
                      </cos>
                      <div>
                        <adf />
                        <pi />
                      </div>
                    </mul>
                  </sin>
                  <sin>
                    <sin>
                      <sub>
                        <adf />
                        <pi />
                      </sub>
                    </sin>
                  </sin>
                </mul>
              </sin>
              <div>
                <adf />
                <pi />
              </div>
            </mul>
          </sin>
          <sin>
            <mul>
              <cos>
                <pi />
              </cos>
              <div>
                <adf />
                <pi />
              </div>
            </mul>
          </sin>
        </add>
      </vertical>
    </genome>
  </entry>
  <entry stage="1" rank="8" fitness="133.8648637321264" generation="31" index="64" scene="plain" terrain="smooth" map_seed="1" trial_seeds="12345890359494428719">
    <genome version="2">
      <lrf orientation="10" range="165" threshold="250" />
      <horizontal>
        <div>
          <sin>
            <sin>
              <sub>
                <mul>
                  <time />
                  <segment_id />
                </mul>
                <add>
                  <div>
                    <pi />
                    <sin>
                      <sub>
                        <time />
                        <segment_id />
                      </sub>
                    </sin>
                  </div>
                  <cos>
                    <const value="0.004020694954545823" />
                  </cos>
                </add>
              </sub>
            </sin>
          </sin>
          <mul>
            <time />
            <time />
          </mul>
        </div>
      </horizontal>
      <vertical>
        <add>
          <sin>
            <mul>
              <cos>
                <pi />
              </cos>
              <div>
                <adf />
                <pi />
              </div>
            </mul>
          </sin>
          <mul>
            <sin>
              <mul>
                <cos>
                  <pi />
                </cos>
                <div>
                  <sin>
                    <sin>
                      <sin>
                        <sub>
                          <adf />
                          <pi />
                        </sub>
                      </sin>
                    </sin>
                  </sin>
                  <pi />
                </div>
              </mul>
            </sin>
            <div>
              <adf />
              <pi />
            </div>
          </mul>
        </add>
      </vertical>
    </genome>
  </entry>
  <entry stage="1" rank="9" fitness="133.7188425927592" generation="23" index="47" scene="plain" terrain="smooth" map_seed="1" trial_seeds="5279171845226637068">
    <genome version="2">
      <lrf orientation="10" range="165" threshold="250" />
      <horizontal>
        <sin>
          <div>
            <div>
              <const value="0.14787968599397838" />
              <mul>
                <time />
                <time />
              </mul>
            </div>
            <add>
              <mul>
                <const value="0.14787968599397838" />
                <time />
              </mul>
              <pi />
            </add>
          </div>
        </sin>
      </horizontal>
      <vertical>
        <sin>
          <sub>
            <adf />
            <pi />
          </sub>
        </sin>
      </vertical>
    </genome>
  </entry>
</hall_of_fame>
