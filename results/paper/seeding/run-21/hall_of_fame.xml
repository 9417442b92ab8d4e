<?xml version="1.0" encoding="UTF-8"?>
<hall_of_fame version="1" size="10" aggregate="mean">
  <entry stage="2" rank="0" fitness="99.06756060835194" generation="0" index="2" scene="corridor" terrain="smooth" map_seed="1" trial_seeds="7954103698314728213">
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
  <entry stage="2" rank="1" fitness="84.57144248345578" generation="0" index="4" scene="corridor" terrain="smooth" map_seed="1" trial_seeds="7954103698314728213">
    <genome version="2">
      <lrf orientation="105" range="236" threshold="27" />
      <horizontal>
        <sub>
          <sin>
            <sub>
              <sub>
                <const value="0.07974833322920238" />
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
          <sub>
            <const value="0.07974833322920238" />
            <mul>
              <sub>
                <sin>
                  <pi />
                </sin>
                <sin>
                  <pi />
                </sin>
              </sub>
              <cos>
                <const value="1.4409441717328786" />
              </cos>
            </mul>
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
            </sin>
          </add>
        </cos>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="2" fitness="79.82768575552787" generation="12" index="195" scene="corridor" terrain="rough" map_seed="6638719580611079022" trial_seeds="13085177638843703819">
    <genome version="2">
      <lrf orientation="7" range="158" threshold="167" />
      <horizontal>
        <sin>
          <mul>
            <sub>
              <time />
              <segment_id />
            </sub>
            <cos>
              <const value="0.0729829225157359" />
            </cos>
          </mul>
        </sin>
      </horizontal>
      <vertical>
        <sin>
          <sub>
            <segment_id />
            <time />
          </sub>
        </sin>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="3" fitness="72.23204803364344" generation="37" index="174" scene="corridor" terrain="rough" map_seed="4719782469109801586" trial_seeds="10150218542722192957">
    <genome version="2">
      <lrf orientation="105" range="143" threshold="9" />
      <horizontal>
        <sub>
          <sin>
            <sub>
              <div>
                <cos>
                  <sub>
                    <sin>
                      <sub>
                        <const value="0.07974833322920238" />
                        <cos>
                          <const value="1.4409441717328786" />
                        </cos>
                      </sub>
                    </sin>
                    <cos>
                      <cos>
                        <segment_id />
                      </cos>
                    </cos>
                  </sub>
                </cos>
                <pi />
              </div>
              <sin>
                <sub>
                  <const value="0.07974833322920238" />
                  <sub>
                    <time />
                    <segment_id />
                  </sub>
                </sub>
              </sin>
            </sub>
          </sin>
          <sub>
            <const value="0.07974833322920238" />
            <mul>
              <cos>
                <segment_id />
              </cos>
              <cos>
                <const value="1.4409441717328786" />
              </cos>
            </mul>
          </sub>
        </sub>
      </horizontal>
      <vertical>
        <cos>
          <add>
            <sub>
              <add>
                <segment_id />
                <cos>
                  <add>
                    <sin>
                      <cos>
                        <sub>
                          <segment_id />
                          <time />
                        </sub>
                      </cos>
                    </sin>
                    <add>
                      <div>
                        <cos>
                          <const value="1.155308575448751" />
                        </cos>
                        <div>
                          <adf />
                          <time />
                        </div>
                      </div>
                      <time />
                    </add>
                  </add>
                </cos>
              </add>
              <time />
            </sub>
            <sin>
              <cos>
                <cos>
                  <add>
                    <time />
                    <sin>
                      <cos>
                        <add>
                          <sub>
                            <sin>
                              <cos>
                                <time />
                              </cos>
                            </sin>
                            <time />
                          </sub>
                          <cos>
                            <const value="1.155308575448751" />
                          </cos>
                        </add>
                      </cos>
                    </sin>
                  </add>
                </cos>
              </cos>
            </sin>
          </add>
        </cos>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="4" fitness="61.83797070202906" generation="16" index="33" scene="corridor" terrain="rough" map_seed="8581201237272470192" trial_seeds="9380364176455181370">
    <genome version="2">
      <lrf orientation="105" range="236" threshold="89" />
      <horizontal>
        <sub>
          <sin>
            <sub>
              <sub>
                <const value="0.07974833322920238" />
                <mul>
                  <sub>
                    <time />
                    <segment_id />
                  </sub>
                  <cos>
                    <cos>
                      <pi />
                    </cos>
                  </cos>
                </mul>
              </sub>
              <sub>
                <const value="0.07974833322920238" />
                <sin>
                  <pi />
                </sin>
              </sub>
            </sub>
          </sin>
          <sub>
            <const value="0.07974833322920238" />
            <mul>
              <sub>
                <cos>
                  <cos>
                    <pi />
                  </cos>
                </cos>
                <sin>
                  <pi />
                </sin>
              </sub>
              <cos>
                <const value="1.4409441717328786" />
              </cos>
            </mul>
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
                <cos>
                  <add>
                    <cos>
                      <sin>
                        <cos>
                          <cos>
                            <add>
                              <cos>
                                <div>
                                  <const value="0.48470086053435524" />
                                  <div>
                                    <const value="0.34520598968880734" />
                                    <segment_id />
                                  </div>
                                </div>
                              </cos>
                              <add>
                                <div>
                                  <cos>
                                    <const value="1.155308575448751" />
                                  </cos>
                                  <div>
                                    <adf />
                                    <time />
                                  </div>
                                </div>
                                <time />
                              </add>
                            </add>
                          </cos>
                        </cos>
                      </sin>
                    </cos>
                    <sin>
                      <segment_id />
                    </sin>
                  </add>
                </cos>
              </cos>
            </sin>
          </add>
        </cos>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="5" fitness="61.83797070202906" generation="16" index="106" scene="corridor" terrain="rough" map_seed="8581201237272470192" trial_seeds="9380364176455181370">
    <genome version="2">
      <lrf orientation="105" range="162" threshold="27" />
      <horizontal>
        <sub>
          <sin>
            <sub>
              <sub>
                <const value="0.07974833322920238" />
                <mul>
                  <sub>
                    <time />
                    <segment_id />
                  </sub>
                  <cos>
                    <cos>
                      <pi />
                    </cos>
                  </cos>
                </mul>
              </sub>
              <sub>
                <const value="0.07974833322920238" />
                <sin>
                  <pi />
                </sin>
              </sub>
            </sub>
          </sin>
          <sub>
            <const value="0.07974833322920238" />
            <mul>
              <sub>
                <cos>
                  <cos>
                    <pi />
                  </cos>
                </cos>
                <sin>
                  <pi />
                </sin>
              </sub>
              <cos>
                <const value="1.4409441717328786" />
              </cos>
            </mul>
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
                <cos>
                  <add>
                    <cos>
                      <sin>
                        <cos>
                          <cos>
                            <add>
                              <cos>
                                <div>
                                  <const value="0.48470086053435524" />
                                  <div>
                                    <const value="0.34520598968880734" />
                                    <segment_id />
                                  </div>
                                </div>
                              </cos>
                              <add>
                                <div>
                                  <cos>
                                    <const value="1.155308575448751" />
                                  </cos>
                                  <div>
                                    <adf />
                                    <time />
                                  </div>
                                </div>
                                <time />
                              </add>
                            </add>
                          </cos>
                        </cos>
                      </sin>
                    </cos>
                    <sin>
                      <segment_id />
                    </sin>
                  </add>
                </cos>
              </cos>
            </sin>
          </add>
        </cos>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="6" fitness="61.83797070202906" generation="16" index="182" scene="corridor" terrain="rough" map_seed="8581201237272470192" trial_seeds="9380364176455181370">
    <genome version="2">
      <lrf orientation="105" range="6" threshold="125" />
      <horizontal>
        <sub>
          <sin>
            <sub>
              <sub>
                <const value="0.07974833322920238" />
                <mul>
                  <sub>
                    <time />
                    <segment_id />
                  </sub>
                  <cos>
                    <cos>
                      <pi />
                    </cos>
                  </cos>
                </mul>
              </sub>
              <sub>
                <const value="0.07974833322920238" />
                <sin>
                  <pi />
                </sin>
              </sub>
            </sub>
          </sin>
          <sub>
            <const value="0.07974833322920238" />
            <mul>
              <sub>
                <cos>
                  <cos>
                    <pi />
                  </cos>
                </cos>
                <sin>
                  <pi />
                </sin>
              </sub>
              <cos>
                <const value="1.4409441717328786" />
              </cos>
            </mul>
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
                <cos>
                  <add>
                    <cos>
                      <sin>
                        <cos>
                          <cos>
                            <add>
                              <cos>
                                <div>
                                  <const value="0.48470086053435524" />
                                  <div>
                                    <const value="0.34520598968880734" />
                                    <segment_id />
                                  </div>
                                </div>
                              </cos>
                              <add>
                                <div>
                                  <cos>
                                    <const value="1.155308575448751" />
                                  </cos>
                                  <div>
                                    <adf />
                                    <time />
                                  </div>
                                </div>
                                <time />
                              </add>
                            </add>
                          </cos>
                        </cos>
                      </sin>
                    </cos>
                    <sin>
                      <segment_id />
                    </sin>
                  </add>
                </cos>
              </cos>
            </sin>
          </add>
        </cos>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="7" fitness="61.83797070202906" generation="16" index="188" scene="corridor" terrain="rough" map_seed="8581201237272470192" trial_seeds="9380364176455181370">
    <genome version="2">
      <lrf orientation="105" range="236" threshold="28" />
      <horizontal>
        <sub>
          <sin>
            <sub>
              <sub>
                <const value="0.07974833322920238" />
                <mul>
                  <sub>
                    <time />
                    <segment_id />
                  </sub>
                  <cos>
                    <cos>
                      <pi />
                    </cos>
                  </cos>
                </mul>
              </sub>
              <sub>
                <const value="0.07974833322920238" />
                <sin>
                  <pi />
                </sin>
              </sub>
            </sub>
          </sin>
          <sub>
            <const value="0.07974833322920238" />
            <mul>
              <sub>
                <cos>
                  <cos>
                    <pi />
                  </cos>
                </cos>
                <sin>
                  <pi />
                </sin>
              </sub>
              <cos>
                <const value="1.4409441717328786" />
              </cos>
            </mul>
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
                <cos>
                  <add>
                    <cos>
                      <sin>
                        <cos>
                          <cos>
                            <add>
                              <cos>
                                <div>
                                  <const value="0.48470086053435524" />
                                  <div>
                                    <const value="0.34520598968880734" />
                                    <segment_id />
                                  </div>
                                </div>
                              </cos>
                              <add>
                                <div>
                                  <cos>
                                    <const value="1.155308575448751" />
                                  </cos>
                                  <div>
                                    <adf />
                                    <time />
                                  </div>
                                </div>
                                <time />
                              </add>
                            </add>
                          </cos>
                        </cos>
                      </sin>
                    </cos>
                    <sin>
                      <segment_id />
                    </sin>
                  </add>
                </cos>
              </cos>
            </sin>
          </add>
        </cos>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="8" fitness="60.15860931570494" generation="39" index="84" scene="corridor" terrain="rough" map_seed="3256402957855997792" trial_seeds="12895551943497875099">
    <genome version="2">
      <lrf orientation="105" range="244" threshold="27" />
      <horizontal>
        <sub>
          <sin>
            <sub>
              <sub>
                <const value="0.07974833322920238" />
                <mul>
                  <sub>
                    <time />
                    <segment_id />
                  </sub>
                  <cos>
                    <mul>
                      <pi />
                      <cos>
                        <const value="1.4409441717328786" />
                      </cos>
                    </mul>
                  </cos>
                </mul>
              </sub>
              <sin>
                <sub>
                  <sin>
                    <pi />
                  </sin>
                  <sin>
                    <sin>
                      <pi />
                    </sin>
                  </sin>
                </sub>
              </sin>
            </sub>
          </sin>
          <sub>
            <const value="0.07974833322920238" />
            <mul>
              <sub>
                <cos>
                  <cos>
                    <pi />
                  </cos>
                </cos>
                <sin>
                  <mul>
                    <sub>
                      <sin>
                        <sub>
                          <const value="0.07974833322920238" />
                          <mul>
                            <time />
                            <pi />
                          </mul>
                        </sub>
                      </sin>
                      <sub>
                        <const value="0.07974833322920238" />
                        <sub>
                          <const value="0.07974833322920238" />
                          <mul>
                            <cos>
                              <div>
                                <mul>
                                  <lrf />
                                  <add>
                                    <pi />
                                    <pi />
                                  </add>
                                </mul>
                                <cos>
                                  <segment_id />
                                </cos>
                              </div>
                            </cos>
                            <cos>
                              <const value="1.4409441717328786" />
                            </cos>
                          </mul>
                        </sub>
                      </sub>
                    </sub>
                    <cos>
                      <const value="1.4409441717328786" />
                    </cos>
                  </mul>
                </sin>
              </sub>
              <cos>
                <const value="1.4409441717328786" />
              </cos>
            </mul>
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
                  <segment_id />
                  <time />
                </sub>
              </cos>
            </sin>
          </add>
        </cos>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="9" fitness="59.825024181764775" generation="36" index="78" scene="corridor" terrain="rough" map_seed="4091758027149059154" trial_seeds="11909599980658380620">
    <genome version="2">
      <lrf orientation="105" range="127" threshold="27" />
      <horizontal>
        <sub>
          <sin>
            <sub>
              <sub>
                <const value="0.07974833322920238" />
                <mul>
                  <sub>
                    <time />
                    <segment_id />
                  </sub>
                  <cos>
                    <sin>
                      <pi />
                    </sin>
                  </cos>
                </mul>
              </sub>
              <sin>
                <sub>
                  <const value="0.07974833322920238" />
                  <sin>
                    <sin>
                      <pi />
                    </sin>
                  </sin>
                </sub>
              </sin>
            </sub>
          </sin>
          <sub>
            <const value="0.07974833322920238" />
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
        <cos>
          <add>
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
                      <sin>
                        <cos>
                          <sub>
                            <segment_id />
                            <time />
                          </sub>
                        </cos>
                      </sin>
                    </add>
                  </cos>
                </cos>
              </sin>
            </add>
            <sin>
              <cos>
                <cos>
                  <add>
                    <time />
                    <sub>
                      <segment_id />
                      <time />
                    </sub>
                  </add>
                </cos>
              </cos>
            </sin>
          </add>
        </cos>
      </vertical>
    </genome>
  </entry>
</hall_of_fame>
