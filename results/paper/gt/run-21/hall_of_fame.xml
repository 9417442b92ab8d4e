<?xml version="1.0" encoding="UTF-8"?>
<hall_of_fame version="1" size="10" aggregate="mean">
  <entry stage="2" rank="0" fitness="120" generation="33" index="16" scene="corridor" terrain="rough" map_seed="3807416836354013958" trial_seeds="6517185551672812900">
    <genome version="2">
      <lrf orientation="59" range="57" threshold="117" />
      <horizontal>
        <sub>
          <sin>
            <pi />
          </sin>
          <sub>
            <sub>
              <sin>
                <cos>
                  <sub>
                    <segment_id />
                    <add>
                      <time />
                      <const value="1.8359190041364193" />
                    </add>
                  </sub>
                </cos>
              </sin>
              <sub>
                <const value="0.07974833322920238" />
                <sin>
                  <pi />
                </sin>
              </sub>
            </sub>
            <sub>
              <const value="0.07974833322920238" />
              <sin>
                <pi />
              </sin>
            </sub>
          </sub>
        </sub>
      </horizontal>
      <vertical>
        <sub>
          <cos>
            <add>
              <sub>
                <segment_id />
                <time />
              </sub>
              <sin>
                <cos>
                  <div>
                    <const value="0.48470086053435524" />
                    <segment_id />
                  </div>
                </cos>
              </sin>
            </add>
          </cos>
          <mul>
            <lrf />
            <mul>
              <cos>
                <segment_id />
              </cos>
              <sin>
                <sub>
                  <div>
                    <lrf />
                    <lrf />
                  </div>
                  <cos>
                    <sub>
                      <segment_id />
                      <time />
                    </sub>
                  </cos>
                </sub>
              </sin>
            </mul>
          </mul>
        </sub>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="1" fitness="106.5386147837966" generation="31" index="31" scene="corridor" terrain="rough" map_seed="7748124378070767526" trial_seeds="6705206587431483322">
    <genome version="2">
      <lrf orientation="59" range="228" threshold="178" />
      <horizontal>
        <sub>
          <sub>
            <sin>
              <cos>
                <sub>
                  <segment_id />
                  <add>
                    <time />
                    <const value="1.8359190041364193" />
                  </add>
                </sub>
              </cos>
            </sin>
            <sub>
              <const value="0.07974833322920238" />
              <sin>
                <pi />
              </sin>
            </sub>
          </sub>
          <sub>
            <const value="0.07974833322920238" />
            <sin>
              <pi />
            </sin>
          </sub>
        </sub>
      </horizontal>
      <vertical>
        <sub>
          <cos>
            <add>
              <sub>
                <segment_id />
                <time />
              </sub>
              <sin>
                <cos>
                  <cos>
                    <add>
                      <sub>
                        <sub>
                          <sin>
                            <sin>
                              <adf />
                            </sin>
                          </sin>
                          <cos>
                            <sub>
                              <segment_id />
                              <time />
                            </sub>
                          </cos>
                        </sub>
                        <cos>
                          <sub>
                            <segment_id />
                            <time />
                          </sub>
                        </cos>
                      </sub>
                      <add>
                        <cos>
                          <div>
                            <const value="0.48470086053435524" />
                            <segment_id />
                          </div>
                        </cos>
                        <div>
                          <segment_id />
                          <sub>
                            <sub>
                              <const value="0.21957474293147894" />
                              <adf />
                            </sub>
                            <lrf />
                          </sub>
                        </div>
                      </add>
                    </add>
                  </cos>
                </cos>
              </sin>
            </add>
          </cos>
          <mul>
            <lrf />
            <mul>
              <add>
                <pi />
                <adf />
              </add>
              <sin>
                <sub>
                  <div>
                    <lrf />
                    <lrf />
                  </div>
                  <cos>
                    <sub>
                      <segment_id />
                      <time />
                    </sub>
                  </cos>
                </sub>
              </sin>
            </mul>
          </mul>
        </sub>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="2" fitness="103.46628864401823" generation="31" index="151" scene="corridor" terrain="rough" map_seed="7748124378070767526" trial_seeds="6705206587431483322">
    <genome version="2">
      <lrf orientation="59" range="228" threshold="178" />
      <horizontal>
        <sub>
          <sub>
            <sin>
              <cos>
                <sub>
                  <segment_id />
                  <add>
                    <time />
                    <const value="1.8359190041364193" />
                  </add>
                </sub>
              </cos>
            </sin>
            <sub>
              <const value="0.07974833322920238" />
              <mul>
                <sub>
                  <sin>
                    <pi />
                  </sin>
                  <sin>
                    <sin>
                      <sub>
                        <sub>
                          <sub>
                            <const value="0.07974833322920238" />
                            <sin>
                              <pi />
                            </sin>
                          </sub>
                          <sin>
                            <pi />
                          </sin>
                        </sub>
                        <sub>
                          <const value="0.07974833322920238" />
                          <sin>
                            <pi />
                          </sin>
                        </sub>
                      </sub>
                    </sin>
                  </sin>
                </sub>
                <cos>
                  <const value="1.4409441717328786" />
                </cos>
              </mul>
            </sub>
          </sub>
          <mul>
            <lrf />
            <sub>
              <segment_id />
              <div>
                <cos>
                  <add>
                    <add>
                      <lrf />
                      <cos>
                        <mul>
                          <lrf />
                          <sub>
                            <pi />
                            <div>
                              <cos>
                                <time />
                              </cos>
                              <mul>
                                <time />
                                <const value="0.7145438395455006" />
                              </mul>
                            </div>
                          </sub>
                        </mul>
                      </cos>
                    </add>
                    <mul>
                      <time />
                      <mul>
                        <time />
                        <cos>
                          <lrf />
                        </cos>
                      </mul>
                    </mul>
                  </add>
                </cos>
                <mul>
                  <lrf />
                  <add>
                    <add>
                      <sin>
                        <pi />
                      </sin>
                      <div>
                        <segment_id />
                        <lrf />
                      </div>
                    </add>
                    <sin>
                      <time />
                    </sin>
                  </add>
                </mul>
              </div>
            </sub>
          </mul>
        </sub>
      </horizontal>
      <vertical>
        <sub>
          <cos>
            <add>
              <sub>
                <segment_id />
                <time />
              </sub>
              <sin>
                <cos>
                  <cos>
                    <add>
                      <sub>
                        <cos>
                          <add>
                            <sub>
                              <segment_id />
                              <time />
                            </sub>
                            <sin>
                              <cos>
                                <cos>
                                  <add>
                                    <segment_id />
                                    <time />
                                  </add>
                                </cos>
                              </cos>
                            </sin>
                          </add>
                        </cos>
                        <cos>
                          <cos>
                            <add>
                              <segment_id />
                              <sin>
                                <cos>
                                  <segment_id />
                                </cos>
                              </sin>
                            </add>
                          </cos>
                        </cos>
                      </sub>
                      <sin>
                        <cos>
                          <segment_id />
                        </cos>
                      </sin>
                    </add>
                  </cos>
                </cos>
              </sin>
            </add>
          </cos>
          <mul>
            <lrf />
            <mul>
              <add>
                <pi />
                <adf />
              </add>
              <sin>
                <sub>
                  <div>
                    <sin>
                      <cos>
                        <cos>
                          <add>
                            <sub>
                              <sub>
                                <sin>
                                  <sin>
                                    <adf />
                                  </sin>
                                </sin>
                                <cos>
                                  <sub>
                                    <segment_id />
                                    <time />
                                  </sub>
                                </cos>
                              </sub>
                              <cos>
                                <sub>
                                  <segment_id />
                                  <time />
                                </sub>
                              </cos>
                            </sub>
                            <add>
                              <cos>
                                <div>
                                  <const value="0.48470086053435524" />
                                  <segment_id />
                                </div>
                              </cos>
                              <sin>
                                <cos>
                                  <segment_id />
                                </cos>
                              </sin>
                            </add>
                          </add>
                        </cos>
                      </cos>
                    </sin>
                    <lrf />
                  </div>
                  <cos>
                    <sub>
                      <segment_id />
                      <time />
                    </sub>
                  </cos>
                </sub>
              </sin>
            </mul>
          </mul>
        </sub>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="3" fitness="97.44684957424609" generation="0" index="2" scene="corridor" terrain="smooth" map_seed="1" trial_seeds="13014140877728991723">
    <genome version="2">
      <lrf orientation="105" range="236" threshold="27" />
      <horizontal>
        <sub>
          <sin>
            <div>
              <const value="0.28653460565073563" />
              <div>
                <const value="0.28653460565073563" />
                <pi />
              </div>
            </div>
          </sin>
          <sub>
            <const value="0.07974833322920238" />
            <sin>
              <pi />
            </sin>
          </sub>
        </sub>
      </horizontal>
      <vertical>
        <cos>
          <add>
            <sub>
              <segment_id />
              <time />
            </sub>
            <sin>
              <cos>
                <sub>
                  <add>
                    <cos>
                      <sin>
                        <mul>
                          <pi />
                          <const value="0.9916080990292635" />
                        </mul>
                      </sin>
                    </cos>
                    <sin>
                      <cos>
                        <div>
                          <const value="0.48470086053435524" />
                          <segment_id />
                        </div>
                      </cos>
                    </sin>
                  </add>
                  <sub>
                    <segment_id />
                    <segment_id />
                  </sub>
                </sub>
              </cos>
            </sin>
          </add>
        </cos>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="4" fitness="97.44684957424609" generation="0" index="14" scene="corridor" terrain="smooth" map_seed="1" trial_seeds="13014140877728991723">
    <genome version="2">
      <lrf orientation="173" range="98" threshold="250" />
      <horizontal>
        <sub>
          <sub>
            <sin>
              <div>
                <const value="0.28653460565073563" />
                <div>
                  <const value="0.28653460565073563" />
                  <pi />
                </div>
              </div>
            </sin>
            <sub>
              <const value="0.07974833322920238" />
              <sin>
                <pi />
              </sin>
            </sub>
          </sub>
          <mul>
            <lrf />
            <add>
              <cos>
                <lrf />
              </cos>
              <div>
                <cos>
                  <add>
                    <pi />
                    <mul>
                      <time />
                      <lrf />
                    </mul>
                  </add>
                </cos>
                <add>
                  <time />
                  <cos>
                    <lrf />
                  </cos>
                </add>
              </div>
            </add>
          </mul>
        </sub>
      </horizontal>
      <vertical>
        <sub>
          <cos>
            <add>
              <sub>
                <segment_id />
                <time />
              </sub>
              <sin>
                <cos>
                  <sub>
                    <add>
                      <cos>
                        <sin>
                          <mul>
                            <pi />
                            <const value="0.9916080990292635" />
                          </mul>
                        </sin>
                      </cos>
                      <sin>
                        <cos>
                          <div>
                            <const value="0.48470086053435524" />
                            <segment_id />
                          </div>
                        </cos>
                      </sin>
                    </add>
                    <sub>
                      <segment_id />
                      <segment_id />
                    </sub>
                  </sub>
                </cos>
              </sin>
            </add>
          </cos>
          <mul>
            <lrf />
            <add>
              <adf />
              <sin>
                <div>
                  <mul>
                    <adf />
                    <const value="0.5150392608723535" />
                  </mul>
                  <cos>
                    <sin>
                      <div>
                        <sub>
                          <sin>
                            <cos>
                              <div>
                                <time />
                                <segment_id />
                              </div>
                            </cos>
                          </sin>
                          <cos>
                            <sin>
                              <sub>
                                <adf />
                                <time />
                              </sub>
                            </sin>
                          </cos>
                        </sub>
                        <mul>
                          <lrf />
                          <const value="1.6889586292000542" />
                        </mul>
                      </div>
                    </sin>
                  </cos>
                </div>
              </sin>
            </add>
          </mul>
        </sub>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="5" fitness="97.44684957424609" generation="0" index="26" scene="corridor" terrain="smooth" map_seed="1" trial_seeds="13014140877728991723">
    <genome version="2">
      <lrf orientation="247" range="69" threshold="210" />
      <horizontal>
        <add>
          <sub>
            <sin>
              <div>
                <const value="0.28653460565073563" />
                <div>
                  <const value="0.28653460565073563" />
                  <pi />
                </div>
              </div>
            </sin>
            <sub>
              <const value="0.07974833322920238" />
              <sin>
                <pi />
              </sin>
            </sub>
          </sub>
          <mul>
            <lrf />
            <mul>
              <segment_id />
              <mul>
                <cos>
                  <mul>
                    <pi />
                    <sub>
                      <time />
                      <const value="0.7096834262768228" />
                    </sub>
                  </mul>
                </cos>
                <add>
                  <segment_id />
                  <cos>
                    <lrf />
                  </cos>
                </add>
              </mul>
            </mul>
          </mul>
        </add>
      </horizontal>
      <vertical>
        <sub>
          <cos>
            <add>
              <sub>
                <segment_id />
                <time />
              </sub>
              <sin>
                <cos>
                  <sub>
                    <add>
                      <cos>
                        <sin>
                          <mul>
                            <pi />
                            <const value="0.9916080990292635" />
                          </mul>
                        </sin>
                      </cos>
                      <sin>
                        <cos>
                          <div>
                            <const value="0.48470086053435524" />
                            <segment_id />
                          </div>
                        </cos>
                      </sin>
                    </add>
                    <sub>
                      <segment_id />
                      <segment_id />
                    </sub>
                  </sub>
                </cos>
              </sin>
            </add>
          </cos>
          <mul>
            <lrf />
            <sub>
              <segment_id />
              <sin>
                <mul>
                  <add>
                    <const value="1.6980735093390116" />
                    <adf />
                  </add>
                  <cos>
                    <sin>
                      <div>
                        <mul>
                          <sin>
                            <cos>
                              <sub>
                                <segment_id />
                                <segment_id />
                              </sub>
                            </cos>
                          </sin>
                          <cos>
                            <sin>
                              <mul>
                                <pi />
                                <lrf />
                              </mul>
                            </sin>
                          </cos>
                        </mul>
                        <mul>
                          <adf />
                          <lrf />
                        </mul>
                      </div>
                    </sin>
                  </cos>
                </mul>
              </sin>
            </sub>
          </mul>
        </sub>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="6" fitness="97.44684957424609" generation="0" index="32" scene="corridor" terrain="smooth" map_seed="1" trial_seeds="13014140877728991723">
    <genome version="2">
      <lrf orientation="138" range="240" threshold="209" />
      <horizontal>
        <add>
          <sub>
            <sin>
              <div>
                <const value="0.28653460565073563" />
                <div>
                  <const value="0.28653460565073563" />
                  <pi />
                </div>
              </div>
            </sin>
            <sub>
              <const value="0.07974833322920238" />
              <sin>
                <pi />
              </sin>
            </sub>
          </sub>
          <mul>
            <lrf />
            <div>
              <lrf />
              <div>
                <cos>
                  <sub>
                    <lrf />
                    <mul>
                      <segment_id />
                      <const value="0.28033292251629005" />
                    </mul>
                  </sub>
                </cos>
                <add>
                  <time />
                  <cos>
                    <const value="0.5551412713532304" />
                  </cos>
                </add>
              </div>
            </div>
          </mul>
        </add>
      </horizontal>
      <vertical>
        <sub>
          <cos>
            <add>
              <sub>
                <segment_id />
                <time />
              </sub>
              <sin>
                <cos>
                  <sub>
                    <add>
                      <cos>
                        <sin>
                          <mul>
                            <pi />
                            <const value="0.9916080990292635" />
                          </mul>
                        </sin>
                      </cos>
                      <sin>
                        <cos>
                          <div>
                            <const value="0.48470086053435524" />
                            <segment_id />
                          </div>
                        </cos>
                      </sin>
                    </add>
                    <sub>
                      <segment_id />
                      <segment_id />
                    </sub>
                  </sub>
                </cos>
              </sin>
            </add>
          </cos>
          <mul>
            <lrf />
            <add>
              <lrf />
              <sin>
                <div>
                  <div>
                    <lrf />
                    <const value="1.1985170372758194" />
                  </div>
                  <cos>
                    <sin>
                      <add>
                        <mul>
                          <sin>
                            <cos>
                              <sub>
                                <const value="0.8224618226294296" />
                                <lrf />
                              </sub>
                            </cos>
                          </sin>
                          <cos>
                            <sin>
                              <add>
                                <time />
                                <time />
                              </add>
                            </sin>
                          </cos>
                        </mul>
                        <div>
                          <lrf />
                          <lrf />
                        </div>
                      </add>
                    </sin>
                  </cos>
                </div>
              </sin>
            </add>
          </mul>
        </sub>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="7" fitness="97.44684957424609" generation="0" index="44" scene="corridor" terrain="smooth" map_seed="1" trial_seeds="13014140877728991723">
    <genome version="2">
      <lrf orientation="149" range="121" threshold="228" />
      <horizontal>
        <add>
          <sub>
            <sin>
              <div>
                <const value="0.28653460565073563" />
                <div>
                  <const value="0.28653460565073563" />
                  <pi />
                </div>
              </div>
            </sin>
            <sub>
              <const value="0.07974833322920238" />
              <sin>
                <pi />
              </sin>
            </sub>
          </sub>
          <mul>
            <lrf />
            <add>
              <sub>
                <lrf />
                <pi />
              </sub>
              <div>
                <cos>
                  <mul>
                    <pi />
                    <sub>
                      <lrf />
                      <time />
                    </sub>
                  </mul>
                </cos>
                <add>
                  <segment_id />
                  <cos>
                    <segment_id />
                  </cos>
                </add>
              </div>
            </add>
          </mul>
        </add>
      </horizontal>
      <vertical>
        <add>
          <cos>
            <add>
              <sub>
                <segment_id />
                <time />
              </sub>
              <sin>
                <cos>
                  <sub>
                    <add>
                      <cos>
                        <sin>
                          <mul>
                            <pi />
                            <const value="0.9916080990292635" />
                          </mul>
                        </sin>
                      </cos>
                      <sin>
                        <cos>
                          <div>
                            <const value="0.48470086053435524" />
                            <segment_id />
                          </div>
                        </cos>
                      </sin>
                    </add>
                    <sub>
                      <segment_id />
                      <segment_id />
                    </sub>
                  </sub>
                </cos>
              </sin>
            </add>
          </cos>
          <mul>
            <lrf />
            <sub>
              <time />
              <sin>
                <mul>
                  <mul>
                    <const value="1.9882142819792386" />
                    <pi />
                  </mul>
                  <cos>
                    <sin>
                      <mul>
                        <sub>
                          <sin>
                            <cos>
                              <div>
                                <segment_id />
                                <segment_id />
                              </div>
                            </cos>
                          </sin>
                          <cos>
                            <sin>
                              <mul>
                                <time />
                                <time />
                              </mul>
                            </sin>
                          </cos>
                        </sub>
                        <mul>
                          <const value="1.602391473364027" />
                          <time />
                        </mul>
                      </mul>
                    </sin>
                  </cos>
                </mul>
              </sin>
            </sub>
          </mul>
        </add>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="8" fitness="97.44684957424609" generation="0" index="50" scene="corridor" terrain="smooth" map_seed="1" trial_seeds="13014140877728991723">
    <genome version="2">
      <lrf orientation="123" range="57" threshold="158" />
      <horizontal>
        <sub>
          <sub>
            <sin>
              <div>
                <const value="0.28653460565073563" />
                <div>
                  <const value="0.28653460565073563" />
                  <pi />
                </div>
              </div>
            </sin>
            <sub>
              <const value="0.07974833322920238" />
              <sin>
                <pi />
              </sin>
            </sub>
          </sub>
          <mul>
            <lrf />
            <mul>
              <cos>
                <segment_id />
              </cos>
              <mul>
                <cos>
                  <mul>
                    <pi />
                    <add>
                      <time />
                      <const value="1.6054150008314891" />
                    </add>
                  </mul>
                </cos>
                <mul>
                  <pi />
                  <cos>
                    <const value="0.7727903138859189" />
                  </cos>
                </mul>
              </mul>
            </mul>
          </mul>
        </sub>
      </horizontal>
      <vertical>
        <sub>
          <cos>
            <add>
              <sub>
                <segment_id />
                <time />
              </sub>
              <sin>
                <cos>
                  <sub>
                    <add>
                      <cos>
                        <sin>
                          <mul>
                            <pi />
                            <const value="0.9916080990292635" />
                          </mul>
                        </sin>
                      </cos>
                      <sin>
                        <cos>
                          <div>
                            <const value="0.48470086053435524" />
                            <segment_id />
                          </div>
                        </cos>
                      </sin>
                    </add>
                    <sub>
                      <segment_id />
                      <segment_id />
                    </sub>
                  </sub>
                </cos>
              </sin>
            </add>
          </cos>
          <mul>
            <lrf />
            <mul>
              <segment_id />
              <sin>
                <mul>
                  <div>
                    <pi />
                    <const value="1.5619982998503978" />
                  </div>
                  <cos>
                    <sin>
                      <div>
                        <div>
                          <sin>
                            <cos>
                              <sub>
                                <time />
                                <lrf />
                              </sub>
                            </cos>
                          </sin>
                          <cos>
                            <sin>
                              <sub>
                                <lrf />
                                <time />
                              </sub>
                            </sin>
                          </cos>
                        </div>
                        <mul>
                          <time />
                          <const value="0.28702389263399497" />
                        </mul>
                      </div>
                    </sin>
                  </cos>
                </mul>
              </sin>
            </mul>
          </mul>
        </sub>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="9" fitness="97.44684957424609" generation="0" index="62" scene="corridor" terrain="smooth" map_seed="1" trial_seeds="13014140877728991723">
    <genome version="2">
      <lrf orientation="77" range="55" threshold="178" />
      <horizontal>
        <sub>
          <sub>
            <sin>
              <div>
                <const value="0.28653460565073563" />
                <div>
                  <const value="0.28653460565073563" />
                  <pi />
                </div>
              </div>
            </sin>
            <sub>
              <const value="0.07974833322920238" />
              <sin>
                <pi />
              </sin>
            </sub>
          </sub>
          <mul>
            <lrf />
            <div>
              <sin>
                <const value="0.3326191864405055" />
              </sin>
              <mul>
                <cos>
                  <mul>
                    <pi />
                    <sub>
                      <segment_id />
                      <segment_id />
                    </sub>
                  </mul>
                </cos>
                <mul>
                  <lrf />
                  <cos>
                    <segment_id />
                  </cos>
                </mul>
              </mul>
            </div>
          </mul>
        </sub>
      </horizontal>
      <vertical>
        <add>
          <cos>
            <add>
              <sub>
                <segment_id />
                <time />
              </sub>
              <sin>
                <cos>
                  <sub>
                    <add>
                      <cos>
                        <sin>
                          <mul>
                            <pi />
                            <const value="0.9916080990292635" />
                          </mul>
                        </sin>
                      </cos>
                      <sin>
                        <cos>
                          <div>
                            <const value="0.48470086053435524" />
                            <segment_id />
                          </div>
                        </cos>
                      </sin>
                    </add>
                    <sub>
                      <segment_id />
                      <segment_id />
                    </sub>
                  </sub>
                </cos>
              </sin>
            </add>
          </cos>
          <mul>
            <lrf />
            <sub>
              <const value="0.4665427249527365" />
              <sin>
                <sub>
                  <mul>
                    <const value="1.6897572079630225" />
                    <pi />
                  </mul>
                  <cos>
                    <sin>
                      <div>
                        <mul>
                          <sin>
                            <cos>
                              <sub>
                                <segment_id />
                                <time />
                              </sub>
                            </cos>
                          </sin>
                          <cos>
                            <sin>
                              <mul>
                                <segment_id />
                                <pi />
                              </mul>
                            </sin>
                          </cos>
                        </mul>
                        <mul>
                          <adf />
                          <time />
                        </mul>
                      </div>
                    </sin>
                  </cos>
                </sub>
              </sin>
            </sub>
          </mul>
        </add>
      </vertical>
    </genome>
  </entry>
</hall_of_fame>
