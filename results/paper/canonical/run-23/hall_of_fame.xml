<?xml version="1.0" encoding="UTF-8"?>
<hall_of_fame version="1" size="10" aggregate="mean">
  <entry stage="2" rank="0" fitness="120" generation="44" index="110" scene="corridor" terrain="rough" map_seed="1491776624851701145" trial_seeds="8192290457716623359">
    <genome version="2">
      <lrf orientation="242" range="41" threshold="219" />
      <horizontal>
        <sub>
          <div>
            <lrf />
            <sub>
              <const value="0.9293371723919011" />
              <pi />
            </sub>
          </div>
          <sub>
            <add>
              <mul>
                <div>
                  <time />
                  <cos>
                    <add>
                      <mul>
                        <add>
                          <const value="1.173136740658924" />
                          <segment_id />
                        </add>
                        <cos>
                          <add>
                            <add>
                              <pi />
                              <add>
                                <lrf />
                                <const value="0.00880428278671963" />
                              </add>
                            </add>
                            <mul>
                              <sub>
                                <pi />
                                <segment_id />
                              </sub>
                              <div>
                                <lrf />
                                <const value="0.5286869498709357" />
                              </div>
                            </mul>
                          </add>
                        </cos>
                      </mul>
                      <time />
                    </add>
                  </cos>
                </div>
                <div>
                  <pi />
                  <pi />
                </div>
              </mul>
              <add>
                <mul>
                  <time />
                  <lrf />
                </mul>
                <sin>
                  <div>
                    <add>
                      <div>
                        <lrf />
                        <sub>
                          <const value="0.9293371723919011" />
                          <pi />
                        </sub>
                      </div>
                      <sub>
                        <time />
                        <segment_id />
                      </sub>
                    </add>
                    <div>
                      <time />
                      <cos>
                        <add>
                          <mul>
                            <add>
                              <const value="1.173136740658924" />
                              <segment_id />
                            </add>
                            <div>
                              <div>
                                <const value="0.90426579979202" />
                                <div>
                                  <lrf />
                                  <const value="0.5286869498709357" />
                                </div>
                              </div>
                              <sub>
                                <const value="0.9293371723919011" />
                                <pi />
                              </sub>
                            </div>
                          </mul>
                          <time />
                        </add>
                      </cos>
                    </div>
                  </div>
                </sin>
              </add>
            </add>
            <sin>
              <div>
                <const value="0.90426579979202" />
                <div>
                  <lrf />
                  <const value="0.5286869498709357" />
                </div>
              </div>
            </sin>
          </sub>
        </sub>
      </horizontal>
      <vertical>
        <mul>
          <const value="1.1707716376051405" />
          <add>
            <adf />
            <lrf />
          </add>
        </mul>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="1" fitness="108.70867421620913" generation="40" index="144" scene="corridor" terrain="rough" map_seed="508833411953864837" trial_seeds="13755529650506300508">
    <genome version="2">
      <lrf orientation="48" range="41" threshold="148" />
      <horizontal>
        <div>
          <time />
          <cos>
            <add>
              <sub>
                <pi />
                <segment_id />
              </sub>
              <time />
            </add>
          </cos>
        </div>
      </horizontal>
      <vertical>
        <div>
          <add>
            <sub>
              <sub>
                <pi />
                <add>
                  <segment_id />
                  <div>
                    <add>
                      <const value="0.013363542390929961" />
                      <pi />
                    </add>
                    <add>
                      <adf />
                      <const value="0.17209485972091665" />
                    </add>
                  </div>
                </add>
              </sub>
              <mul>
                <adf />
                <div>
                  <pi />
                  <const value="1.1138243493538484" />
                </div>
              </mul>
            </sub>
            <cos>
              <sub>
                <add>
                  <segment_id />
                  <div>
                    <add>
                      <adf />
                      <lrf />
                    </add>
                    <div>
                      <sub>
                        <adf />
                        <time />
                      </sub>
                      <pi />
                    </div>
                  </div>
                </add>
                <adf />
              </sub>
            </cos>
          </add>
          <sub>
            <add>
              <const value="1.5343777948826705" />
              <const value="0.6036161903705404" />
            </add>
            <cos>
              <cos>
                <sub>
                  <sub>
                    <mul>
                      <segment_id />
                      <time />
                    </mul>
                    <sin>
                      <segment_id />
                    </sin>
                  </sub>
                  <mul>
                    <div>
                      <adf />
                      <lrf />
                    </div>
                    <mul>
                      <adf />
                      <add>
                        <adf />
                        <lrf />
                      </add>
                    </mul>
                  </mul>
                </sub>
              </cos>
            </cos>
          </sub>
        </div>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="2" fitness="106.45463178529153" generation="38" index="171" scene="corridor" terrain="rough" map_seed="5750229095852543918" trial_seeds="562043052491532538">
    <genome version="2">
      <lrf orientation="242" range="239" threshold="219" />
      <horizontal>
        <sub>
          <sub>
            <add>
              <div>
                <lrf />
                <sub>
                  <const value="0.9293371723919011" />
                  <pi />
                </sub>
              </div>
              <sub>
                <time />
                <segment_id />
              </sub>
            </add>
            <div>
              <pi />
              <lrf />
            </div>
          </sub>
          <sub>
            <add>
              <mul>
                <div>
                  <time />
                  <cos>
                    <add>
                      <mul>
                        <add>
                          <const value="1.173136740658924" />
                          <segment_id />
                        </add>
                        <cos>
                          <div>
                            <add>
                              <mul>
                                <lrf />
                                <time />
                              </mul>
                              <div>
                                <const value="0.33567776850277387" />
                                <mul>
                                  <segment_id />
                                  <time />
                                </mul>
                              </div>
                            </add>
                            <sin>
                              <div>
                                <const value="0.90426579979202" />
                                <div>
                                  <lrf />
                                  <const value="0.5286869498709357" />
                                </div>
                              </div>
                            </sin>
                          </div>
                        </cos>
                      </mul>
                      <time />
                    </add>
                  </cos>
                </div>
                <time />
              </mul>
              <add>
                <mul>
                  <time />
                  <lrf />
                </mul>
                <sub>
                  <const value="0.5681874809478489" />
                  <add>
                    <const value="1.173136740658924" />
                    <segment_id />
                  </add>
                </sub>
              </add>
            </add>
            <sin>
              <div>
                <add>
                  <const value="1.173136740658924" />
                  <segment_id />
                </add>
                <div>
                  <lrf />
                  <const value="0.5286869498709357" />
                </div>
              </div>
            </sin>
          </sub>
        </sub>
      </horizontal>
      <vertical>
        <div>
          <sub>
            <adf />
            <mul>
              <sin>
                <adf />
              </sin>
              <sin>
                <time />
              </sin>
            </mul>
          </sub>
          <pi />
        </div>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="3" fitness="106.08219395970387" generation="31" index="170" scene="corridor" terrain="rough" map_seed="5196176646835426328" trial_seeds="8418277068214167867">
    <genome version="2">
      <lrf orientation="242" range="213" threshold="219" />
      <horizontal>
        <sub>
          <div>
            <lrf />
            <sub>
              <const value="0.9293371723919011" />
              <pi />
            </sub>
          </div>
          <sub>
            <add>
              <mul>
                <div>
                  <time />
                  <cos>
                    <add>
                      <mul>
                        <add>
                          <const value="1.173136740658924" />
                          <segment_id />
                        </add>
                        <cos>
                          <add>
                            <add>
                              <pi />
                              <add>
                                <lrf />
                                <const value="0.00880428278671963" />
                              </add>
                            </add>
                            <mul>
                              <sub>
                                <pi />
                                <segment_id />
                              </sub>
                              <div>
                                <lrf />
                                <const value="0.5286869498709357" />
                              </div>
                            </mul>
                          </add>
                        </cos>
                      </mul>
                      <time />
                    </add>
                  </cos>
                </div>
                <div>
                  <pi />
                  <pi />
                </div>
              </mul>
              <add>
                <mul>
                  <time />
                  <lrf />
                </mul>
                <sin>
                  <div>
                    <add>
                      <div>
                        <lrf />
                        <sub>
                          <const value="0.9293371723919011" />
                          <pi />
                        </sub>
                      </div>
                      <sub>
                        <time />
                        <segment_id />
                      </sub>
                    </add>
                    <mul>
                      <cos>
                        <cos>
                          <const value="1.3118254869049975" />
                        </cos>
                      </cos>
                      <div>
                        <sin>
                          <segment_id />
                        </sin>
                        <sin>
                          <segment_id />
                        </sin>
                      </div>
                    </mul>
                  </div>
                </sin>
              </add>
            </add>
            <sin>
              <div>
                <const value="0.90426579979202" />
                <div>
                  <lrf />
                  <const value="0.5286869498709357" />
                </div>
              </div>
            </sin>
          </sub>
        </sub>
      </horizontal>
      <vertical>
        <mul>
          <const value="1.1707716376051405" />
          <add>
            <adf />
            <lrf />
          </add>
        </mul>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="4" fitness="99.78964229422527" generation="42" index="34" scene="corridor" terrain="rough" map_seed="211881054859820787" trial_seeds="4618356247110466893">
    <genome version="2">
      <lrf orientation="242" range="89" threshold="219" />
      <horizontal>
        <sub>
          <div>
            <lrf />
            <add>
              <div>
                <lrf />
                <sub>
                  <const value="0.9293371723919011" />
                  <pi />
                </sub>
              </div>
              <sub>
                <time />
                <segment_id />
              </sub>
            </add>
          </div>
          <sub>
            <add>
              <mul>
                <div>
                  <time />
                  <cos>
                    <add>
                      <mul>
                        <add>
                          <const value="1.173136740658924" />
                          <segment_id />
                        </add>
                        <cos>
                          <add>
                            <add>
                              <pi />
                              <add>
                                <lrf />
                                <const value="0.00880428278671963" />
                              </add>
                            </add>
                            <mul>
                              <sub>
                                <pi />
                                <segment_id />
                              </sub>
                              <div>
                                <lrf />
                                <const value="0.5286869498709357" />
                              </div>
                            </mul>
                          </add>
                        </cos>
                      </mul>
                      <time />
                    </add>
                  </cos>
                </div>
                <div>
                  <pi />
                  <pi />
                </div>
              </mul>
              <add>
                <mul>
                  <time />
                  <lrf />
                </mul>
                <sin>
                  <div>
                    <add>
                      <div>
                        <lrf />
                        <sub>
                          <const value="0.9293371723919011" />
                          <pi />
                        </sub>
                      </div>
                      <sub>
                        <time />
                        <segment_id />
                      </sub>
                    </add>
                    <mul>
                      <cos>
                        <cos>
                          <const value="1.3118254869049975" />
                        </cos>
                      </cos>
                      <div>
                        <sin>
                          <segment_id />
                        </sin>
                        <sin>
                          <segment_id />
                        </sin>
                      </div>
                    </mul>
                  </div>
                </sin>
              </add>
            </add>
            <sin>
              <div>
                <const value="0.90426579979202" />
                <sub>
                  <add>
                    <mul>
                      <div>
                        <time />
                        <cos>
                          <add>
                            <mul>
                              <add>
                                <mul>
                                  <sub>
                                    <time />
                                    <segment_id />
                                  </sub>
                                  <add>
                                    <div>
                                      <lrf />
                                      <sub>
                                        <const value="0.9293371723919011" />
                                        <pi />
                                      </sub>
                                    </div>
                                    <sub>
                                      <time />
                                      <segment_id />
                                    </sub>
                                  </add>
                                </mul>
                                <segment_id />
                              </add>
                              <cos>
                                <add>
                                  <add>
                                    <pi />
                                    <add>
                                      <lrf />
                                      <const value="0.00880428278671963" />
                                    </add>
                                  </add>
                                  <mul>
                                    <sub>
                                      <pi />
                                      <segment_id />
                                    </sub>
                                    <div>
                                      <lrf />
                                      <const value="0.5286869498709357" />
                                    </div>
                                  </mul>
                                </add>
                              </cos>
                            </mul>
                            <time />
                          </add>
                        </cos>
                      </div>
                      <div>
                        <pi />
                        <pi />
                      </div>
                    </mul>
                    <add>
                      <mul>
                        <time />
                        <lrf />
                      </mul>
                      <add>
                        <add>
                          <pi />
                          <add>
                            <lrf />
                            <const value="0.00880428278671963" />
                          </add>
                        </add>
                        <div>
                          <const value="0.8546016232684193" />
                          <time />
                        </div>
                      </add>
                    </add>
                  </add>
                  <sin>
                    <div>
                      <const value="0.90426579979202" />
                      <div>
                        <lrf />
                        <const value="0.5286869498709357" />
                      </div>
                    </div>
                  </sin>
                </sub>
              </div>
            </sin>
          </sub>
        </sub>
      </horizontal>
      <vertical>
        <add>
          <adf />
          <const value="0.17209485972091665" />
        </add>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="5" fitness="92.80261143316407" generation="44" index="71" scene="corridor" terrain="rough" map_seed="1491776624851701145" trial_seeds="8192290457716623359">
    <genome version="2">
      <lrf orientation="242" range="213" threshold="219" />
      <horizontal>
        <sub>
          <sub>
            <add>
              <div>
                <lrf />
                <sub>
                  <const value="0.9293371723919011" />
                  <pi />
                </sub>
              </div>
              <sub>
                <time />
                <segment_id />
              </sub>
            </add>
            <div>
              <pi />
              <lrf />
            </div>
          </sub>
          <sub>
            <add>
              <mul>
                <div>
                  <time />
                  <cos>
                    <add>
                      <mul>
                        <add>
                          <const value="1.173136740658924" />
                          <segment_id />
                        </add>
                        <cos>
                          <div>
                            <add>
                              <mul>
                                <lrf />
                                <time />
                              </mul>
                              <div>
                                <const value="0.33567776850277387" />
                                <mul>
                                  <segment_id />
                                  <time />
                                </mul>
                              </div>
                            </add>
                            <sin>
                              <div>
                                <const value="0.90426579979202" />
                                <div>
                                  <lrf />
                                  <const value="0.5286869498709357" />
                                </div>
                              </div>
                            </sin>
                          </div>
                        </cos>
                      </mul>
                      <time />
                    </add>
                  </cos>
                </div>
                <time />
              </mul>
              <add>
                <mul>
                  <time />
                  <lrf />
                </mul>
                <sub>
                  <const value="0.5681874809478489" />
                  <add>
                    <const value="1.173136740658924" />
                    <segment_id />
                  </add>
                </sub>
              </add>
            </add>
            <sin>
              <div>
                <add>
                  <const value="1.173136740658924" />
                  <segment_id />
                </add>
                <div>
                  <lrf />
                  <const value="0.5286869498709357" />
                </div>
              </div>
            </sin>
          </sub>
        </sub>
      </horizontal>
      <vertical>
        <div>
          <sub>
            <adf />
            <mul>
              <sub>
                <adf />
                <mul>
                  <const value="1.1707716376051405" />
                  <add>
                    <pi />
                    <segment_id />
                  </add>
                </mul>
              </sub>
              <sin>
                <time />
              </sin>
            </mul>
          </sub>
          <pi />
        </div>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="6" fitness="90.24353772216772" generation="42" index="68" scene="corridor" terrain="rough" map_seed="211881054859820787" trial_seeds="4618356247110466893">
    <genome version="2">
      <lrf orientation="48" range="213" threshold="200" />
      <horizontal>
        <div>
          <time />
          <cos>
            <add>
              <sub>
                <pi />
                <segment_id />
              </sub>
              <time />
            </add>
          </cos>
        </div>
      </horizontal>
      <vertical>
        <div>
          <add>
            <sub>
              <sub>
                <pi />
                <add>
                  <segment_id />
                  <div>
                    <add>
                      <const value="0.013363542390929961" />
                      <pi />
                    </add>
                    <add>
                      <adf />
                      <const value="0.17209485972091665" />
                    </add>
                  </div>
                </add>
              </sub>
              <mul>
                <adf />
                <div>
                  <pi />
                  <const value="1.1138243493538484" />
                </div>
              </mul>
            </sub>
            <cos>
              <sub>
                <add>
                  <segment_id />
                  <div>
                    <add>
                      <adf />
                      <lrf />
                    </add>
                    <div>
                      <sub>
                        <adf />
                        <time />
                      </sub>
                      <pi />
                    </div>
                  </div>
                </add>
                <adf />
              </sub>
            </cos>
          </add>
          <sub>
            <add>
              <const value="1.5343777948826705" />
              <const value="0.6036161903705404" />
            </add>
            <cos>
              <cos>
                <sub>
                  <sub>
                    <mul>
                      <segment_id />
                      <time />
                    </mul>
                    <sin>
                      <segment_id />
                    </sin>
                  </sub>
                  <mul>
                    <div>
                      <adf />
                      <lrf />
                    </div>
                    <mul>
                      <adf />
                      <add>
                        <adf />
                        <lrf />
                      </add>
                    </mul>
                  </mul>
                </sub>
              </cos>
            </cos>
          </sub>
        </div>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="7" fitness="90.24353772216772" generation="42" index="179" scene="corridor" terrain="rough" map_seed="211881054859820787" trial_seeds="4618356247110466893">
    <genome version="2">
      <lrf orientation="48" range="213" threshold="219" />
      <horizontal>
        <div>
          <time />
          <cos>
            <add>
              <sub>
                <pi />
                <segment_id />
              </sub>
              <time />
            </add>
          </cos>
        </div>
      </horizontal>
      <vertical>
        <div>
          <add>
            <sub>
              <sub>
                <pi />
                <add>
                  <segment_id />
                  <div>
                    <add>
                      <const value="0.013363542390929961" />
                      <pi />
                    </add>
                    <add>
                      <adf />
                      <const value="0.17209485972091665" />
                    </add>
                  </div>
                </add>
              </sub>
              <mul>
                <adf />
                <div>
                  <pi />
                  <const value="1.1138243493538484" />
                </div>
              </mul>
            </sub>
            <cos>
              <sub>
                <add>
                  <segment_id />
                  <div>
                    <add>
                      <adf />
                      <lrf />
                    </add>
                    <div>
                      <sub>
                        <adf />
                        <time />
                      </sub>
                      <pi />
                    </div>
                  </div>
                </add>
                <adf />
              </sub>
            </cos>
          </add>
          <sub>
            <add>
              <const value="1.5343777948826705" />
              <const value="0.6036161903705404" />
            </add>
            <cos>
              <cos>
                <sub>
                  <sub>
                    <mul>
                      <segment_id />
                      <time />
                    </mul>
                    <sin>
                      <segment_id />
                    </sin>
                  </sub>
                  <mul>
                    <div>
                      <adf />
                      <lrf />
                    </div>
                    <mul>
                      <adf />
                      <add>
                        <adf />
                        <lrf />
                      </add>
                    </mul>
                  </mul>
                </sub>
              </cos>
            </cos>
          </sub>
        </div>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="8" fitness="90.24353772216772" generation="42" index="195" scene="corridor" terrain="rough" map_seed="211881054859820787" trial_seeds="4618356247110466893">
    <genome version="2">
      <lrf orientation="48" range="239" threshold="219" />
      <horizontal>
        <div>
          <time />
          <cos>
            <add>
              <sub>
                <pi />
                <segment_id />
              </sub>
              <time />
            </add>
          </cos>
        </div>
      </horizontal>
      <vertical>
        <div>
          <add>
            <sub>
              <sub>
                <pi />
                <add>
                  <segment_id />
                  <div>
                    <add>
                      <const value="0.013363542390929961" />
                      <pi />
                    </add>
                    <add>
                      <adf />
                      <const value="0.17209485972091665" />
                    </add>
                  </div>
                </add>
              </sub>
              <mul>
                <adf />
                <div>
                  <pi />
                  <const value="1.1138243493538484" />
                </div>
              </mul>
            </sub>
            <add>
              <lrf />
              <segment_id />
            </add>
          </add>
          <sub>
            <add>
              <const value="1.5343777948826705" />
              <const value="0.6036161903705404" />
            </add>
            <cos>
              <cos>
                <sub>
                  <sub>
                    <mul>
                      <segment_id />
                      <time />
                    </mul>
                    <sin>
                      <segment_id />
                    </sin>
                  </sub>
                  <mul>
                    <div>
                      <adf />
                      <lrf />
                    </div>
                    <mul>
                      <adf />
                      <add>
                        <adf />
                        <lrf />
                      </add>
                    </mul>
                  </mul>
                </sub>
              </cos>
            </cos>
          </sub>
        </div>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="9" fitness="88.6181369487097" generation="31" index="33" scene="corridor" terrain="rough" map_seed="5196176646835426328" trial_seeds="8418277068214167867">
    <genome version="2">
      <lrf orientation="242" range="41" threshold="200" />
      <horizontal>
        <sub>
          <sub>
            <mul>
              <segment_id />
              <lrf />
            </mul>
            <div>
              <pi />
              <lrf />
            </div>
          </sub>
          <sub>
            <add>
              <mul>
                <div>
                  <time />
                  <cos>
                    <add>
                      <mul>
                        <add>
                          <const value="1.173136740658924" />
                          <segment_id />
                        </add>
                        <cos>
                          <add>
                            <add>
                              <pi />
                              <add>
                                <lrf />
                                <const value="0.00880428278671963" />
                              </add>
                            </add>
                            <mul>
                              <sub>
                                <pi />
                                <segment_id />
                              </sub>
                              <div>
                                <lrf />
                                <const value="0.5286869498709357" />
                              </div>
                            </mul>
                          </add>
                        </cos>
                      </mul>
                      <time />
                    </add>
                  </cos>
                </div>
                <time />
              </mul>
              <add>
                <mul>
                  <time />
                  <lrf />
                </mul>
                <sub>
                  <const value="0.5681874809478489" />
                  <mul>
                    <sin>
                      <sin>
                        <time />
                      </sin>
                    </sin>
                    <mul>
                      <sub>
                        <time />
                        <segment_id />
                      </sub>
                      <div>
                        <mul>
                          <sin>
                            <sin>
                              <time />
                            </sin>
                          </sin>
                          <mul>
                            <sub>
                              <time />
                              <segment_id />
                            </sub>
                            <div>
                              <pi />
                              <pi />
                            </div>
                          </mul>
                        </mul>
                        <pi />
                      </div>
                    </mul>
                  </mul>
                </sub>
              </add>
            </add>
            <sin>
              <div>
                <const value="0.90426579979202" />
                <div>
                  <lrf />
                  <const value="0.5286869498709357" />
                </div>
              </div>
            </sin>
          </sub>
        </sub>
      </horizontal>
      <vertical>
        <sub>
          <mul>
            <sub>
              <add>
                <pi />
                <const value="0.08287094097498238" />
              </add>
              <mul>
                <const value="0.20489221292313342" />
                <pi />
              </mul>
            </sub>
            <add>
              <adf />
              <lrf />
            </add>
          </mul>
          <sub>
            <cos>
              <time />
            </cos>
            <mul>
              <const value="0.20489221292313342" />
              <pi />
            </mul>
          </sub>
        </sub>
      </vertical>
    </genome>
  </entry>
</hall_of_fame>
