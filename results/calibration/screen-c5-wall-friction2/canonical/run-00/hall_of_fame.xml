<?xml version="1.0" encoding="UTF-8"?>
<hall_of_fame version="1" size="10" aggregate="mean">
  <entry stage="2" rank="0" fitness="80.19597726171851" generation="38" index="28" scene="corridor" terrain="smooth" map_seed="1" trial_seeds="16618045772515372617">
    <genome version="2">
      <lrf orientation="110" range="57" threshold="238" />
      <horizontal>
        <div>
          <sin>
            <div>
              <sin>
                <add>
                  <pi />
                  <time />
                </add>
              </sin>
              <sin>
                <mul>
                  <const value="1.9883145765100365" />
                  <div>
                    <sin>
                      <div>
                        <const value="1.0613609994990483" />
                        <sin>
                          <mul>
                            <const value="1.9883145765100365" />
                            <sin>
                              <div>
                                <pi />
                                <const value="1.0613609994990483" />
                              </div>
                            </sin>
                          </mul>
                        </sin>
                      </div>
                    </sin>
                    <sin>
                      <mul>
                        <const value="1.9883145765100365" />
                        <sin>
                          <div>
                            <pi />
                            <const value="1.0613609994990483" />
                          </div>
                        </sin>
                      </mul>
                    </sin>
                  </div>
                </mul>
              </sin>
            </div>
          </sin>
          <sin>
            <mul>
              <const value="1.9883145765100365" />
              <sin>
                <div>
                  <pi />
                  <const value="1.0613609994990483" />
                </div>
              </sin>
            </mul>
          </sin>
        </div>
      </horizontal>
      <vertical>
        <add>
          <sin>
            <segment_id />
          </sin>
          <add>
            <sin>
              <segment_id />
            </sin>
            <add>
              <sin>
                <segment_id />
              </sin>
              <add>
                <sin>
                  <segment_id />
                </sin>
                <mul>
                  <const value="1.8947004123657254" />
                  <adf />
                </mul>
              </add>
            </add>
          </add>
        </add>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="1" fitness="55.046135830433094" generation="22" index="40" scene="corridor" terrain="smooth" map_seed="1" trial_seeds="12405784009153307976">
    <genome version="2">
      <lrf orientation="110" range="57" threshold="238" />
      <horizontal>
        <sin>
          <add>
            <sin>
              <add>
                <add>
                  <pi />
                  <time />
                </add>
                <lrf />
              </add>
            </sin>
            <lrf />
          </add>
        </sin>
      </horizontal>
      <vertical>
        <add>
          <add>
            <mul>
              <add>
                <sin>
                  <segment_id />
                </sin>
                <mul>
                  <const value="1.8947004123657254" />
                  <adf />
                </mul>
              </add>
              <sin>
                <cos>
                  <lrf />
                </cos>
              </sin>
            </mul>
            <sin>
              <add>
                <cos>
                  <segment_id />
                </cos>
                <mul>
                  <add>
                    <div>
                      <time />
                      <segment_id />
                    </div>
                    <sin>
                      <mul>
                        <div>
                          <time />
                          <segment_id />
                        </div>
                        <mul>
                          <adf />
                          <lrf />
                        </mul>
                      </mul>
                    </sin>
                  </add>
                  <cos>
                    <sub>
                      <segment_id />
                      <adf />
                    </sub>
                  </cos>
                </mul>
              </add>
            </sin>
          </add>
          <cos>
            <add>
              <div>
                <pi />
                <segment_id />
              </div>
              <add>
                <div>
                  <pi />
                  <segment_id />
                </div>
                <div>
                  <segment_id />
                  <pi />
                </div>
              </add>
            </add>
          </cos>
        </add>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="2" fitness="54.432108184343036" generation="18" index="25" scene="corridor" terrain="smooth" map_seed="1" trial_seeds="9605253982670205008">
    <genome version="2">
      <lrf orientation="110" range="241" threshold="120" />
      <horizontal>
        <sin>
          <div>
            <pi />
            <const value="1.0613609994990483" />
          </div>
        </sin>
      </horizontal>
      <vertical>
        <add>
          <add>
            <cos>
              <add>
                <add>
                  <add>
                    <time />
                    <adf />
                  </add>
                  <sub>
                    <segment_id />
                    <const value="0.47274849920182493" />
                  </sub>
                </add>
                <pi />
              </add>
            </cos>
            <cos>
              <lrf />
            </cos>
          </add>
          <cos>
            <add>
              <div>
                <pi />
                <segment_id />
              </div>
              <add>
                <div>
                  <pi />
                  <segment_id />
                </div>
                <div>
                  <segment_id />
                  <pi />
                </div>
              </add>
            </add>
          </cos>
        </add>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="3" fitness="51.458874547487575" generation="20" index="17" scene="corridor" terrain="smooth" map_seed="1" trial_seeds="14264741671550660489">
    <genome version="2">
      <lrf orientation="110" range="57" threshold="238" />
      <horizontal>
        <div>
          <mul>
            <const value="1.9883145765100365" />
            <sin>
              <div>
                <pi />
                <const value="1.0613609994990483" />
              </div>
            </sin>
          </mul>
          <div>
            <sin>
              <sin>
                <add>
                  <pi />
                  <time />
                </add>
              </sin>
            </sin>
            <div>
              <pi />
              <const value="1.0613609994990483" />
            </div>
          </div>
        </div>
      </horizontal>
      <vertical>
        <add>
          <add>
            <mul>
              <add>
                <sin>
                  <segment_id />
                </sin>
                <mul>
                  <const value="1.8947004123657254" />
                  <adf />
                </mul>
              </add>
              <sin>
                <cos>
                  <lrf />
                </cos>
              </sin>
            </mul>
            <sin>
              <mul>
                <div>
                  <time />
                  <add>
                    <mul>
                      <add>
                        <sin>
                          <segment_id />
                        </sin>
                        <mul>
                          <const value="1.8947004123657254" />
                          <adf />
                        </mul>
                      </add>
                      <sin>
                        <cos>
                          <lrf />
                        </cos>
                      </sin>
                    </mul>
                    <sin>
                      <mul>
                        <div>
                          <time />
                          <segment_id />
                        </div>
                        <mul>
                          <const value="1.8947004123657254" />
                          <adf />
                        </mul>
                      </mul>
                    </sin>
                  </add>
                </div>
                <sub>
                  <pi />
                  <adf />
                </sub>
              </mul>
            </sin>
          </add>
          <cos>
            <add>
              <add>
                <add>
                  <time />
                  <adf />
                </add>
                <sub>
                  <segment_id />
                  <const value="0.47274849920182493" />
                </sub>
              </add>
              <add>
                <div>
                  <pi />
                  <segment_id />
                </div>
                <add>
                  <add>
                    <time />
                    <adf />
                  </add>
                  <add>
                    <add>
                      <add>
                        <time />
                        <adf />
                      </add>
                      <sub>
                        <segment_id />
                        <const value="0.47274849920182493" />
                      </sub>
                    </add>
                    <add>
                      <div>
                        <pi />
                        <segment_id />
                      </div>
                      <mul>
                        <div>
                          <time />
                          <segment_id />
                        </div>
                        <mul>
                          <adf />
                          <lrf />
                        </mul>
                      </mul>
                    </add>
                  </add>
                </add>
              </add>
            </add>
          </cos>
        </add>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="4" fitness="48.216011255740526" generation="26" index="23" scene="corridor" terrain="smooth" map_seed="1" trial_seeds="12421080336531811037">
    <genome version="2">
      <lrf orientation="110" range="82" threshold="238" />
      <horizontal>
        <sin>
          <add>
            <sin>
              <add>
                <add>
                  <pi />
                  <sin>
                    <add>
                      <add>
                        <pi />
                        <time />
                      </add>
                      <lrf />
                    </add>
                  </sin>
                </add>
                <lrf />
              </add>
            </sin>
            <lrf />
          </add>
        </sin>
      </horizontal>
      <vertical>
        <add>
          <add>
            <mul>
              <add>
                <sin>
                  <segment_id />
                </sin>
                <mul>
                  <const value="1.8947004123657254" />
                  <adf />
                </mul>
              </add>
              <sin>
                <cos>
                  <adf />
                </cos>
              </sin>
            </mul>
            <sin>
              <add>
                <cos>
                  <segment_id />
                </cos>
                <mul>
                  <pi />
                  <cos>
                    <sub>
                      <segment_id />
                      <adf />
                    </sub>
                  </cos>
                </mul>
              </add>
            </sin>
          </add>
          <cos>
            <add>
              <div>
                <pi />
                <segment_id />
              </div>
              <add>
                <div>
                  <pi />
                  <segment_id />
                </div>
                <div>
                  <segment_id />
                  <pi />
                </div>
              </add>
            </add>
          </cos>
        </add>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="5" fitness="48.04484099200638" generation="10" index="30" scene="corridor" terrain="smooth" map_seed="1" trial_seeds="15465331390977492616">
    <genome version="2">
      <lrf orientation="55" range="82" threshold="120" />
      <horizontal>
        <sin>
          <div>
            <div>
              <const value="1.9883145765100365" />
              <cos>
                <time />
              </cos>
            </div>
            <add>
              <sub>
                <div>
                  <segment_id />
                  <const value="1.2074275316893444" />
                </div>
                <mul>
                  <lrf />
                  <time />
                </mul>
              </sub>
              <cos>
                <sub>
                  <const value="1.8835164321492048" />
                  <pi />
                </sub>
              </cos>
            </add>
          </div>
        </sin>
      </horizontal>
      <vertical>
        <add>
          <add>
            <mul>
              <add>
                <sin>
                  <segment_id />
                </sin>
                <mul>
                  <const value="1.8947004123657254" />
                  <adf />
                </mul>
              </add>
              <div>
                <segment_id />
                <pi />
              </div>
            </mul>
            <sin>
              <mul>
                <div>
                  <time />
                  <segment_id />
                </div>
                <mul>
                  <time />
                  <adf />
                </mul>
              </mul>
            </sin>
          </add>
          <cos>
            <add>
              <add>
                <add>
                  <time />
                  <adf />
                </add>
                <sub>
                  <segment_id />
                  <const value="0.47274849920182493" />
                </sub>
              </add>
              <add>
                <div>
                  <pi />
                  <segment_id />
                </div>
                <div>
                  <segment_id />
                  <pi />
                </div>
              </add>
            </add>
          </cos>
        </add>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="6" fitness="47.524203848541696" generation="38" index="45" scene="corridor" terrain="smooth" map_seed="1" trial_seeds="16618045772515372617">
    <genome version="2">
      <lrf orientation="110" range="57" threshold="167" />
      <horizontal>
        <div>
          <sin>
            <div>
              <sin>
                <sin>
                  <add>
                    <pi />
                    <time />
                  </add>
                </sin>
              </sin>
              <sin>
                <mul>
                  <const value="1.9883145765100365" />
                  <sin>
                    <div>
                      <pi />
                      <const value="1.0613609994990483" />
                    </div>
                  </sin>
                </mul>
              </sin>
            </div>
          </sin>
          <sin>
            <mul>
              <const value="1.9883145765100365" />
              <sin>
                <mul>
                  <const value="1.9883145765100365" />
                  <sin>
                    <div>
                      <pi />
                      <const value="1.0613609994990483" />
                    </div>
                  </sin>
                </mul>
              </sin>
            </mul>
          </sin>
        </div>
      </horizontal>
      <vertical>
        <add>
          <add>
            <mul>
              <add>
                <sin>
                  <segment_id />
                </sin>
                <mul>
                  <const value="1.8947004123657254" />
                  <adf />
                </mul>
              </add>
              <sin>
                <cos>
                  <lrf />
                </cos>
              </sin>
            </mul>
            <sin>
              <mul>
                <div>
                  <time />
                  <segment_id />
                </div>
                <add>
                  <sin>
                    <segment_id />
                  </sin>
                  <mul>
                    <const value="1.8947004123657254" />
                    <adf />
                  </mul>
                </add>
              </mul>
            </sin>
          </add>
          <cos>
            <add>
              <add>
                <add>
                  <mul>
                    <div>
                      <time />
                      <segment_id />
                    </div>
                    <mul>
                      <adf />
                      <lrf />
                    </mul>
                  </mul>
                  <adf />
                </add>
                <sub>
                  <segment_id />
                  <const value="0.47274849920182493" />
                </sub>
              </add>
              <add>
                <add>
                  <const value="0.47274849920182493" />
                  <cos>
                    <add>
                      <add>
                        <add>
                          <time />
                          <adf />
                        </add>
                        <sub>
                          <segment_id />
                          <const value="0.47274849920182493" />
                        </sub>
                      </add>
                      <mul>
                        <add>
                          <sin>
                            <segment_id />
                          </sin>
                          <mul>
                            <const value="1.8947004123657254" />
                            <adf />
                          </mul>
                        </add>
                        <sin>
                          <cos>
                            <lrf />
                          </cos>
                        </sin>
                      </mul>
                    </add>
                  </cos>
                </add>
                <div>
                  <segment_id />
                  <pi />
                </div>
              </add>
            </add>
          </cos>
        </add>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="7" fitness="47.059950182953465" generation="23" index="25" scene="corridor" terrain="smooth" map_seed="1" trial_seeds="12347391866436950537">
    <genome version="2">
      <lrf orientation="110" range="57" threshold="167" />
      <horizontal>
        <div>
          <sin>
            <div>
              <sin>
                <sin>
                  <add>
                    <pi />
                    <time />
                  </add>
                </sin>
              </sin>
              <sin>
                <mul>
                  <const value="1.9883145765100365" />
                  <sin>
                    <div>
                      <pi />
                      <const value="1.0613609994990483" />
                    </div>
                  </sin>
                </mul>
              </sin>
            </div>
          </sin>
          <sin>
            <mul>
              <const value="1.9883145765100365" />
              <sin>
                <div>
                  <pi />
                  <const value="1.0613609994990483" />
                </div>
              </sin>
            </mul>
          </sin>
        </div>
      </horizontal>
      <vertical>
        <add>
          <add>
            <mul>
              <add>
                <sin>
                  <segment_id />
                </sin>
                <mul>
                  <const value="1.8947004123657254" />
                  <adf />
                </mul>
              </add>
              <sin>
                <cos>
                  <lrf />
                </cos>
              </sin>
            </mul>
            <sin>
              <mul>
                <div>
                  <time />
                  <segment_id />
                </div>
                <add>
                  <sin>
                    <segment_id />
                  </sin>
                  <mul>
                    <const value="1.8947004123657254" />
                    <adf />
                  </mul>
                </add>
              </mul>
            </sin>
          </add>
          <cos>
            <add>
              <add>
                <add>
                  <time />
                  <adf />
                </add>
                <sub>
                  <segment_id />
                  <const value="0.47274849920182493" />
                </sub>
              </add>
              <add>
                <add>
                  <add>
                    <mul>
                      <time />
                      <sin>
                        <cos>
                          <lrf />
                        </cos>
                      </sin>
                    </mul>
                    <sin>
                      <mul>
                        <div>
                          <time />
                          <segment_id />
                        </div>
                        <mul>
                          <adf />
                          <lrf />
                        </mul>
                      </mul>
                    </sin>
                  </add>
                  <cos>
                    <add>
                      <add>
                        <add>
                          <time />
                          <adf />
                        </add>
                        <sub>
                          <segment_id />
                          <const value="0.47274849920182493" />
                        </sub>
                      </add>
                      <mul>
                        <add>
                          <sin>
                            <segment_id />
                          </sin>
                          <mul>
                            <const value="1.8947004123657254" />
                            <adf />
                          </mul>
                        </add>
                        <sin>
                          <cos>
                            <lrf />
                          </cos>
                        </sin>
                      </mul>
                    </add>
                  </cos>
                </add>
                <div>
                  <segment_id />
                  <pi />
                </div>
              </add>
            </add>
          </cos>
        </add>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="8" fitness="46.732925262906" generation="37" index="25" scene="corridor" terrain="smooth" map_seed="1" trial_seeds="6584343751478184743">
    <genome version="2">
      <lrf orientation="110" range="57" threshold="238" />
      <horizontal>
        <div>
          <sin>
            <div>
              <sin>
                <sin>
                  <add>
                    <pi />
                    <time />
                  </add>
                </sin>
              </sin>
              <sin>
                <mul>
                  <const value="1.9883145765100365" />
                  <div>
                    <sin>
                      <div>
                        <const value="1.0613609994990483" />
                        <sin>
                          <mul>
                            <const value="1.9883145765100365" />
                            <sin>
                              <div>
                                <pi />
                                <const value="1.0613609994990483" />
                              </div>
                            </sin>
                          </mul>
                        </sin>
                      </div>
                    </sin>
                    <sin>
                      <mul>
                        <const value="1.9883145765100365" />
                        <sin>
                          <div>
                            <pi />
                            <const value="1.0613609994990483" />
                          </div>
                        </sin>
                      </mul>
                    </sin>
                  </div>
                </mul>
              </sin>
            </div>
          </sin>
          <sin>
            <mul>
              <const value="1.9883145765100365" />
              <sin>
                <div>
                  <pi />
                  <const value="1.0613609994990483" />
                </div>
              </sin>
            </mul>
          </sin>
        </div>
      </horizontal>
      <vertical>
        <add>
          <sin>
            <segment_id />
          </sin>
          <add>
            <sin>
              <segment_id />
            </sin>
            <add>
              <sin>
                <segment_id />
              </sin>
              <add>
                <sin>
                  <segment_id />
                </sin>
                <mul>
                  <const value="1.8947004123657254" />
                  <adf />
                </mul>
              </add>
            </add>
          </add>
        </add>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="9" fitness="46.62646726875852" generation="9" index="13" scene="corridor" terrain="smooth" map_seed="1" trial_seeds="14330740669885619617">
    <genome version="2">
      <lrf orientation="192" range="57" threshold="238" />
      <horizontal>
        <sub>
          <sin>
            <div>
              <pi />
              <const value="1.0613609994990483" />
            </div>
          </sin>
          <mul>
            <sin>
              <add>
                <add>
                  <pi />
                  <time />
                </add>
                <lrf />
              </add>
            </sin>
            <sub>
              <mul>
                <sub>
                  <time />
                  <time />
                </sub>
                <add>
                  <pi />
                  <time />
                </add>
              </mul>
              <sin>
                <sin>
                  <segment_id />
                </sin>
              </sin>
            </sub>
          </mul>
        </sub>
      </horizontal>
      <vertical>
        <sub>
          <cos>
            <mul>
              <mul>
                <div>
                  <adf />
                  <adf />
                </div>
                <cos>
                  <lrf />
                </cos>
              </mul>
              <add>
                <sub>
                  <pi />
                  <adf />
                </sub>
                <mul>
                  <segment_id />
                  <adf />
                </mul>
              </add>
            </mul>
          </cos>
          <sub>
            <sub>
              <cos>
                <cos>
                  <pi />
                </cos>
              </cos>
              <add>
                <sub>
                  <pi />
                  <adf />
                </sub>
                <mul>
                  <segment_id />
                  <adf />
                </mul>
              </add>
            </sub>
            <mul>
              <cos>
                <sub>
                  <segment_id />
                  <adf />
                </sub>
              </cos>
              <add>
                <sub>
                  <segment_id />
                  <time />
                </sub>
                <div>
                  <segment_id />
                  <pi />
                </div>
              </add>
            </mul>
          </sub>
        </sub>
      </vertical>
    </genome>
  </entry>
</hall_of_fame>
