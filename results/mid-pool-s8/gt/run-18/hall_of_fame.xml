<?xml version="1.0" encoding="UTF-8"?>
<hall_of_fame version="1" size="10" aggregate="mean">
  <entry stage="2" rank="0" fitness="99.68508289558136" generation="12" index="0" scene="corridor" terrain="rough" map_seed="4238037388552754935" trial_seeds="4346197910554686755">
    <genome version="2">
      <lrf orientation="211" range="10" threshold="56" />
      <horizontal>
        <add>
          <div>
            <sin>
              <time />
            </sin>
            <sub>
              <add>
                <cos>
                  <mul>
                    <cos>
                      <pi />
                    </cos>
                    <add>
                      <cos>
                        <cos>
                          <const value="0.38758399018674994" />
                        </cos>
                      </cos>
                      <add>
                        <cos>
                          <pi />
                        </cos>
                        <mul>
                          <sub>
                            <div>
                              <const value="1.8636553746218483" />
                              <lrf />
                            </div>
                            <lrf />
                          </sub>
                          <time />
                        </mul>
                      </add>
                    </add>
                  </mul>
                </cos>
                <sub>
                  <cos>
                    <time />
                  </cos>
                  <sin>
                    <segment_id />
                  </sin>
                </sub>
              </add>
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
            <add>
              <add>
                <pi />
                <time />
              </add>
              <add>
                <cos>
                  <pi />
                </cos>
                <add>
                  <cos>
                    <cos>
                      <time />
                    </cos>
                  </cos>
                  <sub>
                    <cos>
                      <time />
                    </cos>
                    <const value="0.6571425456583861" />
                  </sub>
                </add>
              </add>
            </add>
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
                <cos>
                  <sub>
                    <sub>
                      <add>
                        <add>
                          <time />
                          <segment_id />
                        </add>
                        <add>
                          <segment_id />
                          <adf />
                        </add>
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
                              <sin>
                                <add>
                                  <time />
                                  <segment_id />
                                </add>
                              </sin>
                            </cos>
                          </sub>
                        </cos>
                      </cos>
                    </sub>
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
                            <sin>
                              <add>
                                <time />
                                <segment_id />
                              </add>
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
              <lrf />
              <sin>
                <div>
                  <mul>
                    <div>
                      <segment_id />
                      <adf />
                    </div>
                    <sin>
                      <adf />
                    </sin>
                  </mul>
                  <sin>
                    <sin>
                      <mul>
                        <sub>
                          <div>
                            <adf />
                            <lrf />
                          </div>
                          <sin>
                            <time />
                          </sin>
                        </sub>
                        <sin>
                          <sin>
                            <add>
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
                                  <sin>
                                    <pi />
                                  </sin>
                                </cos>
                              </sub>
                              <sin>
                                <cos>
                                  <sub>
                                    <lrf />
                                    <lrf />
                                  </sub>
                                </cos>
                              </sin>
                            </add>
                          </sin>
                        </sin>
                      </mul>
                    </sin>
                  </sin>
                </div>
              </sin>
            </add>
          </mul>
        </sub>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="1" fitness="88.40476009438284" generation="15" index="7" scene="corridor" terrain="rough" map_seed="1386370376440145116" trial_seeds="13042673700086508802">
    <genome version="2">
      <lrf orientation="211" range="10" threshold="56" />
      <horizontal>
        <add>
          <div>
            <sin>
              <time />
            </sin>
            <sub>
              <add>
                <cos>
                  <mul>
                    <cos>
                      <pi />
                    </cos>
                    <add>
                      <cos>
                        <cos>
                          <const value="0.38758399018674994" />
                        </cos>
                      </cos>
                      <add>
                        <cos>
                          <pi />
                        </cos>
                        <mul>
                          <sub>
                            <div>
                              <const value="1.8636553746218483" />
                              <lrf />
                            </div>
                            <lrf />
                          </sub>
                          <time />
                        </mul>
                      </add>
                    </add>
                  </mul>
                </cos>
                <sub>
                  <cos>
                    <mul>
                      <cos>
                        <add>
                          <cos>
                            <segment_id />
                          </cos>
                          <sin>
                            <time />
                          </sin>
                        </add>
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
                  </cos>
                  <sin>
                    <sin>
                      <segment_id />
                    </sin>
                  </sin>
                </sub>
              </add>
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
            <add>
              <add>
                <pi />
                <time />
              </add>
              <add>
                <cos>
                  <pi />
                </cos>
                <add>
                  <cos>
                    <cos>
                      <time />
                    </cos>
                  </cos>
                  <sub>
                    <cos>
                      <time />
                    </cos>
                    <const value="0.6571425456583861" />
                  </sub>
                </add>
              </add>
            </add>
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
                <cos>
                  <sub>
                    <sub>
                      <add>
                        <add>
                          <time />
                          <segment_id />
                        </add>
                        <add>
                          <segment_id />
                          <adf />
                        </add>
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
                              <sin>
                                <add>
                                  <time />
                                  <segment_id />
                                </add>
                              </sin>
                            </cos>
                          </sub>
                        </cos>
                      </cos>
                    </sub>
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
                            <sin>
                              <add>
                                <time />
                                <segment_id />
                              </add>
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
              <lrf />
              <sin>
                <div>
                  <mul>
                    <div>
                      <segment_id />
                      <adf />
                    </div>
                    <sin>
                      <adf />
                    </sin>
                  </mul>
                  <sin>
                    <sin>
                      <mul>
                        <sub>
                          <div>
                            <adf />
                            <lrf />
                          </div>
                          <sin>
                            <time />
                          </sin>
                        </sub>
                        <sin>
                          <sin>
                            <add>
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
                                  <sin>
                                    <pi />
                                  </sin>
                                </cos>
                              </sub>
                              <sin>
                                <cos>
                                  <sub>
                                    <lrf />
                                    <lrf />
                                  </sub>
                                </cos>
                              </sin>
                            </add>
                          </sin>
                        </sin>
                      </mul>
                    </sin>
                  </sin>
                </div>
              </sin>
            </add>
          </mul>
        </sub>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="2" fitness="88.40476009438284" generation="15" index="9" scene="corridor" terrain="rough" map_seed="1386370376440145116" trial_seeds="13042673700086508802">
    <genome version="2">
      <lrf orientation="211" range="10" threshold="58" />
      <horizontal>
        <add>
          <div>
            <sin>
              <time />
            </sin>
            <sub>
              <add>
                <cos>
                  <mul>
                    <cos>
                      <pi />
                    </cos>
                    <add>
                      <cos>
                        <cos>
                          <const value="0.38758399018674994" />
                        </cos>
                      </cos>
                      <add>
                        <cos>
                          <pi />
                        </cos>
                        <mul>
                          <sub>
                            <div>
                              <const value="1.8636553746218483" />
                              <lrf />
                            </div>
                            <lrf />
                          </sub>
                          <time />
                        </mul>
                      </add>
                    </add>
                  </mul>
                </cos>
                <sub>
                  <cos>
                    <mul>
                      <cos>
                        <add>
                          <cos>
                            <segment_id />
                          </cos>
                          <sin>
                            <time />
                          </sin>
                        </add>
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
                  </cos>
                  <sin>
                    <sin>
                      <segment_id />
                    </sin>
                  </sin>
                </sub>
              </add>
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
            <add>
              <add>
                <pi />
                <time />
              </add>
              <add>
                <cos>
                  <pi />
                </cos>
                <add>
                  <cos>
                    <cos>
                      <time />
                    </cos>
                  </cos>
                  <sub>
                    <cos>
                      <time />
                    </cos>
                    <const value="0.6571425456583861" />
                  </sub>
                </add>
              </add>
            </add>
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
                <cos>
                  <sub>
                    <sub>
                      <add>
                        <add>
                          <time />
                          <segment_id />
                        </add>
                        <add>
                          <segment_id />
                          <adf />
                        </add>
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
                              <sin>
                                <add>
                                  <time />
                                  <segment_id />
                                </add>
                              </sin>
                            </cos>
                          </sub>
                        </cos>
                      </cos>
                    </sub>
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
                            <sin>
                              <add>
                                <time />
                                <segment_id />
                              </add>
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
              <lrf />
              <sin>
                <div>
                  <mul>
                    <div>
                      <segment_id />
                      <adf />
                    </div>
                    <sin>
                      <adf />
                    </sin>
                  </mul>
                  <sin>
                    <sin>
                      <mul>
                        <sub>
                          <div>
                            <adf />
                            <lrf />
                          </div>
                          <sin>
                            <time />
                          </sin>
                        </sub>
                        <sin>
                          <sin>
                            <add>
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
                                  <sin>
                                    <pi />
                                  </sin>
                                </cos>
                              </sub>
                              <sin>
                                <cos>
                                  <sub>
                                    <lrf />
                                    <lrf />
                                  </sub>
                                </cos>
                              </sin>
                            </add>
                          </sin>
                        </sin>
                      </mul>
                    </sin>
                  </sin>
                </div>
              </sin>
            </add>
          </mul>
        </sub>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="3" fitness="84.32751813798207" generation="15" index="42" scene="corridor" terrain="rough" map_seed="1386370376440145116" trial_seeds="13042673700086508802">
    <genome version="2">
      <lrf orientation="211" range="10" threshold="56" />
      <horizontal>
        <add>
          <div>
            <sin>
              <time />
            </sin>
            <sub>
              <add>
                <cos>
                  <mul>
                    <cos>
                      <pi />
                    </cos>
                    <add>
                      <cos>
                        <cos>
                          <const value="0.38758399018674994" />
                        </cos>
                      </cos>
                      <add>
                        <cos>
                          <pi />
                        </cos>
                        <mul>
                          <sub>
                            <div>
                              <const value="1.8636553746218483" />
                              <lrf />
                            </div>
                            <lrf />
                          </sub>
                          <time />
                        </mul>
                      </add>
                    </add>
                  </mul>
                </cos>
                <sub>
                  <cos>
                    <time />
                  </cos>
                  <sin>
                    <segment_id />
                  </sin>
                </sub>
              </add>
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
            <add>
              <add>
                <pi />
                <time />
              </add>
              <add>
                <cos>
                  <pi />
                </cos>
                <add>
                  <cos>
                    <cos>
                      <time />
                    </cos>
                  </cos>
                  <sub>
                    <cos>
                      <time />
                    </cos>
                    <const value="0.6571425456583861" />
                  </sub>
                </add>
              </add>
            </add>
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
                <cos>
                  <sub>
                    <sub>
                      <add>
                        <add>
                          <time />
                          <segment_id />
                        </add>
                        <add>
                          <segment_id />
                          <adf />
                        </add>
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
                              <sin>
                                <add>
                                  <time />
                                  <time />
                                </add>
                              </sin>
                            </cos>
                          </sub>
                        </cos>
                      </cos>
                    </sub>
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
                            <sin>
                              <add>
                                <time />
                                <segment_id />
                              </add>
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
              <lrf />
              <sin>
                <div>
                  <mul>
                    <div>
                      <segment_id />
                      <adf />
                    </div>
                    <sin>
                      <adf />
                    </sin>
                  </mul>
                  <sin>
                    <sin>
                      <mul>
                        <sub>
                          <div>
                            <adf />
                            <lrf />
                          </div>
                          <sin>
                            <time />
                          </sin>
                        </sub>
                        <sin>
                          <sin>
                            <add>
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
                                  <sin>
                                    <pi />
                                  </sin>
                                </cos>
                              </sub>
                              <sin>
                                <cos>
                                  <sub>
                                    <lrf />
                                    <lrf />
                                  </sub>
                                </cos>
                              </sin>
                            </add>
                          </sin>
                        </sin>
                      </mul>
                    </sin>
                  </sin>
                </div>
              </sin>
            </add>
          </mul>
        </sub>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="4" fitness="82.45173894867833" generation="9" index="33" scene="corridor" terrain="rough" map_seed="6137456442709312166" trial_seeds="12990156766318995429">
    <genome version="2">
      <lrf orientation="71" range="7" threshold="147" />
      <horizontal>
        <sub>
          <div>
            <sin>
              <time />
            </sin>
            <sub>
              <cos>
                <lrf />
              </cos>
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
              <cos>
                <cos>
                  <time />
                </cos>
              </cos>
              <mul>
                <sin>
                  <time />
                </sin>
                <mul>
                  <cos>
                    <cos>
                      <const value="0.6068400298172139" />
                    </cos>
                  </cos>
                  <mul>
                    <cos>
                      <time />
                    </cos>
                    <sin>
                      <time />
                    </sin>
                  </mul>
                </mul>
              </mul>
            </mul>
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
                      <add>
                        <segment_id />
                        <adf />
                      </add>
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
                            <sin>
                              <add>
                                <time />
                                <segment_id />
                              </add>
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
            <sub>
              <adf />
              <sin>
                <mul>
                  <sub>
                    <div>
                      <lrf />
                      <pi />
                    </div>
                    <sin>
                      <pi />
                    </sin>
                  </sub>
                  <sin>
                    <sin>
                      <div>
                        <cos>
                          <const value="0.9026762387436846" />
                        </cos>
                        <sin>
                          <sin>
                            <div>
                              <div>
                                <div>
                                  <segment_id />
                                  <segment_id />
                                </div>
                                <sin>
                                  <pi />
                                </sin>
                              </div>
                              <sin>
                                <cos>
                                  <sub>
                                    <adf />
                                    <pi />
                                  </sub>
                                </cos>
                              </sin>
                            </div>
                          </sin>
                        </sin>
                      </div>
                    </sin>
                  </sin>
                </mul>
              </sin>
            </sub>
          </mul>
        </sub>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="5" fitness="82.25855181987266" generation="3" index="32" scene="corridor" terrain="rough" map_seed="93809241718409961" trial_seeds="303868890969561577">
    <genome version="2">
      <lrf orientation="89" range="175" threshold="197" />
      <horizontal>
        <div>
          <sin>
            <time />
          </sin>
          <sub>
            <sin>
              <sin>
                <segment_id />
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
      </horizontal>
      <vertical>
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
                        <sin>
                          <add>
                            <time />
                            <segment_id />
                          </add>
                        </sin>
                      </cos>
                    </sub>
                  </cos>
                </cos>
              </cos>
            </cos>
          </sub>
        </cos>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="6" fitness="82.25855181987266" generation="3" index="41" scene="corridor" terrain="rough" map_seed="93809241718409961" trial_seeds="303868890969561577">
    <genome version="2">
      <lrf orientation="89" range="175" threshold="56" />
      <horizontal>
        <div>
          <sin>
            <time />
          </sin>
          <sub>
            <sin>
              <sin>
                <segment_id />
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
      </horizontal>
      <vertical>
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
                        <sin>
                          <add>
                            <time />
                            <segment_id />
                          </add>
                        </sin>
                      </cos>
                    </sub>
                  </cos>
                </cos>
              </cos>
            </cos>
          </sub>
        </cos>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="7" fitness="82.2256411385555" generation="9" index="48" scene="corridor" terrain="rough" map_seed="6137456442709312166" trial_seeds="12990156766318995429">
    <genome version="2">
      <lrf orientation="116" range="107" threshold="149" />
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
                  <sub>
                    <cos>
                      <time />
                    </cos>
                    <sin>
                      <segment_id />
                    </sin>
                  </sub>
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
            <add>
              <div>
                <lrf />
                <const value="1.6898837643103795" />
              </div>
              <sub>
                <cos>
                  <lrf />
                </cos>
                <mul>
                  <cos>
                    <add>
                      <cos>
                        <segment_id />
                      </cos>
                      <sin>
                        <time />
                      </sin>
                    </add>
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
            </add>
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
                  <sub>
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
              <sin>
                <lrf />
              </sin>
              <sin>
                <add>
                  <mul>
                    <sub>
                      <const value="0.21826723954616356" />
                      <adf />
                    </sub>
                    <sin>
                      <pi />
                    </sin>
                  </mul>
                  <sin>
                    <sin>
                      <add>
                        <div>
                          <mul>
                            <lrf />
                            <pi />
                          </mul>
                          <sin>
                            <segment_id />
                          </sin>
                        </div>
                        <sin>
                          <sin>
                            <add>
                              <sub>
                                <sub>
                                  <adf />
                                  <lrf />
                                </sub>
                                <sin>
                                  <segment_id />
                                </sin>
                              </sub>
                              <sin>
                                <cos>
                                  <segment_id />
                                </cos>
                              </sin>
                            </add>
                          </sin>
                        </sin>
                      </add>
                    </sin>
                  </sin>
                </add>
              </sin>
            </add>
          </mul>
        </add>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="8" fitness="80.70374613504426" generation="6" index="42" scene="corridor" terrain="rough" map_seed="3987914167156374094" trial_seeds="13047107425666023534">
    <genome version="2">
      <lrf orientation="211" range="10" threshold="56" />
      <horizontal>
        <add>
          <div>
            <sin>
              <time />
            </sin>
            <sub>
              <sin>
                <sin>
                  <segment_id />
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
            <add>
              <add>
                <pi />
                <time />
              </add>
              <add>
                <cos>
                  <pi />
                </cos>
                <add>
                  <cos>
                    <cos>
                      <time />
                    </cos>
                  </cos>
                  <sub>
                    <cos>
                      <time />
                    </cos>
                    <sin>
                      <segment_id />
                    </sin>
                  </sub>
                </add>
              </add>
            </add>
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
                <cos>
                  <sub>
                    <sub>
                      <add>
                        <add>
                          <time />
                          <segment_id />
                        </add>
                        <add>
                          <segment_id />
                          <adf />
                        </add>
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
                            <segment_id />
                          </sub>
                        </cos>
                      </cos>
                    </sub>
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
                            <sin>
                              <add>
                                <time />
                                <segment_id />
                              </add>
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
              <lrf />
              <sin>
                <div>
                  <mul>
                    <div>
                      <segment_id />
                      <adf />
                    </div>
                    <sin>
                      <adf />
                    </sin>
                  </mul>
                  <sin>
                    <sin>
                      <mul>
                        <sub>
                          <div>
                            <adf />
                            <lrf />
                          </div>
                          <sin>
                            <time />
                          </sin>
                        </sub>
                        <sin>
                          <sin>
                            <add>
                              <mul>
                                <sub>
                                  <adf />
                                  <adf />
                                </sub>
                                <sin>
                                  <pi />
                                </sin>
                              </mul>
                              <sin>
                                <cos>
                                  <sub>
                                    <lrf />
                                    <lrf />
                                  </sub>
                                </cos>
                              </sin>
                            </add>
                          </sin>
                        </sin>
                      </mul>
                    </sin>
                  </sin>
                </div>
              </sin>
            </add>
          </mul>
        </sub>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="9" fitness="80.36860645409607" generation="11" index="25" scene="corridor" terrain="rough" map_seed="3711901768499578570" trial_seeds="7120615668860823318">
    <genome version="2">
      <lrf orientation="211" range="107" threshold="149" />
      <horizontal>
        <add>
          <div>
            <sin>
              <time />
            </sin>
            <sub>
              <sin>
                <sin>
                  <segment_id />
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
            <add>
              <add>
                <pi />
                <time />
              </add>
              <div>
                <sin>
                  <segment_id />
                </sin>
                <cos>
                  <const value="1.598750241797609" />
                </cos>
              </div>
            </add>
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
                <cos>
                  <sub>
                    <sub>
                      <add>
                        <add>
                          <time />
                          <segment_id />
                        </add>
                        <add>
                          <segment_id />
                          <adf />
                        </add>
                      </add>
                      <cos>
                        <mul>
                          <lrf />
                          <add>
                            <lrf />
                            <sin>
                              <div>
                                <mul>
                                  <div>
                                    <segment_id />
                                    <adf />
                                  </div>
                                  <sin>
                                    <adf />
                                  </sin>
                                </mul>
                                <sin>
                                  <sin>
                                    <mul>
                                      <sub>
                                        <div>
                                          <adf />
                                          <lrf />
                                        </div>
                                        <sin>
                                          <time />
                                        </sin>
                                      </sub>
                                      <sin>
                                        <sin>
                                          <add>
                                            <mul>
                                              <sub>
                                                <adf />
                                                <adf />
                                              </sub>
                                              <sin>
                                                <pi />
                                              </sin>
                                            </mul>
                                            <sin>
                                              <cos>
                                                <sub>
                                                  <lrf />
                                                  <lrf />
                                                </sub>
                                              </cos>
                                            </sin>
                                          </add>
                                        </sin>
                                      </sin>
                                    </mul>
                                  </sin>
                                </sin>
                              </div>
                            </sin>
                          </add>
                        </mul>
                      </cos>
                    </sub>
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
                            <sin>
                              <add>
                                <time />
                                <segment_id />
                              </add>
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
              <lrf />
              <sin>
                <div>
                  <mul>
                    <div>
                      <segment_id />
                      <adf />
                    </div>
                    <sin>
                      <adf />
                    </sin>
                  </mul>
                  <sin>
                    <sin>
                      <mul>
                        <sub>
                          <div>
                            <adf />
                            <lrf />
                          </div>
                          <sin>
                            <time />
                          </sin>
                        </sub>
                        <sin>
                          <sin>
                            <add>
                              <mul>
                                <sub>
                                  <adf />
                                  <adf />
                                </sub>
                                <sin>
                                  <pi />
                                </sin>
                              </mul>
                              <sin>
                                <cos>
                                  <sub>
                                    <lrf />
                                    <lrf />
                                  </sub>
                                </cos>
                              </sin>
                            </add>
                          </sin>
                        </sin>
                      </mul>
                    </sin>
                  </sin>
                </div>
              </sin>
            </add>
          </mul>
        </sub>
      </vertical>
    </genome>
  </entry>
</hall_of_fame>
