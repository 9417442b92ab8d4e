<?xml version="1.0" encoding="UTF-8"?>
<hall_of_fame version="1" size="10" aggregate="mean">
  <entry stage="2" rank="0" fitness="120" generation="0" index="0" scene="corridor" terrain="smooth" map_seed="1" trial_seeds="2568028792418529755">
    <genome version="2">
      <lrf orientation="158" range="103" threshold="248" />
      <horizontal>
        <div>
          <div>
            <add>
              <cos>
                <cos>
                  <pi />
                </cos>
              </cos>
              <cos>
                <sin>
                  <pi />
                </sin>
              </cos>
            </add>
            <sin>
              <sub>
                <segment_id />
                <time />
              </sub>
            </sin>
          </div>
          <sub>
            <div>
              <add>
                <mul>
                  <cos>
                    <sin>
                      <sub>
                        <const value="1.880808765254049" />
                        <cos>
                          <time />
                        </cos>
                      </sub>
                    </sin>
                  </cos>
                  <const value="1.0093823025956392" />
                </mul>
                <sin>
                  <div>
                    <sub>
                      <add>
                        <div>
                          <segment_id />
                          <pi />
                        </div>
                        <time />
                      </add>
                      <pi />
                    </sub>
                    <mul>
                      <time />
                      <pi />
                    </mul>
                  </div>
                </sin>
              </add>
              <mul>
                <time />
                <sin>
                  <pi />
                </sin>
              </mul>
            </div>
            <sin>
              <time />
            </sin>
          </sub>
        </div>
      </horizontal>
      <vertical>
        <sub>
          <cos>
            <cos>
              <mul>
                <pi />
                <adf />
              </mul>
            </cos>
          </cos>
          <add>
            <mul>
              <div>
                <const value="0.41920551084618163" />
                <time />
              </div>
              <add>
                <sin>
                  <segment_id />
                </sin>
                <mul>
                  <cos>
                    <cos>
                      <add>
                        <div>
                          <cos>
                            <add>
                              <cos>
                                <div>
                                  <const value="1.0983411724406495" />
                                  <const value="0.47286652082908964" />
                                </div>
                              </cos>
                              <adf />
                            </add>
                          </cos>
                          <mul>
                            <div>
                              <const value="0.41920551084618163" />
                              <time />
                            </div>
                            <cos>
                              <cos>
                                <mul>
                                  <cos>
                                    <div>
                                      <cos>
                                        <segment_id />
                                      </cos>
                                      <const value="0.47286652082908964" />
                                    </div>
                                  </cos>
                                  <adf />
                                </mul>
                              </cos>
                            </cos>
                          </mul>
                        </div>
                        <adf />
                      </add>
                    </cos>
                  </cos>
                  <pi />
                </mul>
              </add>
            </mul>
            <adf />
          </add>
        </sub>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="1" fitness="120" generation="0" index="4" scene="corridor" terrain="smooth" map_seed="1" trial_seeds="2568028792418529755">
    <genome version="2">
      <lrf orientation="158" range="103" threshold="248" />
      <horizontal>
        <div>
          <div>
            <add>
              <cos>
                <mul>
                  <time />
                  <sin>
                    <pi />
                  </sin>
                </mul>
              </cos>
              <cos>
                <sin>
                  <pi />
                </sin>
              </cos>
            </add>
            <sin>
              <sub>
                <segment_id />
                <time />
              </sub>
            </sin>
          </div>
          <sub>
            <div>
              <add>
                <mul>
                  <const value="1.244081166069848" />
                  <const value="1.0093823025956392" />
                </mul>
                <sin>
                  <div>
                    <sub>
                      <add>
                        <mul>
                          <const value="1.244081166069848" />
                          <const value="1.0093823025956392" />
                        </mul>
                        <div>
                          <pi />
                          <sub>
                            <sub>
                              <const value="1.880808765254049" />
                              <cos>
                                <cos>
                                  <add>
                                    <mul>
                                      <const value="1.244081166069848" />
                                      <const value="1.0093823025956392" />
                                    </mul>
                                    <sin>
                                      <const value="1.0093823025956392" />
                                    </sin>
                                  </add>
                                </cos>
                              </cos>
                            </sub>
                            <mul>
                              <const value="1.9248152553252997" />
                              <pi />
                            </mul>
                          </sub>
                        </div>
                      </add>
                      <pi />
                    </sub>
                    <mul>
                      <time />
                      <pi />
                    </mul>
                  </div>
                </sin>
              </add>
              <mul>
                <time />
                <sin>
                  <pi />
                </sin>
              </mul>
            </div>
            <mul>
              <cos>
                <pi />
              </cos>
              <pi />
            </mul>
          </sub>
        </div>
      </horizontal>
      <vertical>
        <sub>
          <cos>
            <cos>
              <div>
                <div>
                  <const value="1.0983411724406495" />
                  <const value="0.47286652082908964" />
                </div>
                <const value="1.304364549311001" />
              </div>
            </cos>
          </cos>
          <add>
            <div>
              <const value="0.7851741506774221" />
              <const value="0.9175827305883995" />
            </div>
            <adf />
          </add>
        </sub>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="2" fitness="83.49023397593834" generation="0" index="2" scene="corridor" terrain="smooth" map_seed="1" trial_seeds="2568028792418529755">
    <genome version="2">
      <lrf orientation="158" range="103" threshold="248" />
      <horizontal>
        <div>
          <div>
            <add>
              <cos>
                <cos>
                  <pi />
                </cos>
              </cos>
              <cos>
                <sin>
                  <pi />
                </sin>
              </cos>
            </add>
            <sin>
              <sub>
                <segment_id />
                <time />
              </sub>
            </sin>
          </div>
          <sub>
            <div>
              <add>
                <mul>
                  <cos>
                    <cos>
                      <add>
                        <mul>
                          <const value="0.9624887692161197" />
                          <time />
                        </mul>
                        <time />
                      </add>
                    </cos>
                  </cos>
                  <const value="1.0093823025956392" />
                </mul>
                <sin>
                  <div>
                    <sub>
                      <sin>
                        <pi />
                      </sin>
                      <sub>
                        <mul>
                          <const value="1.9248152553252997" />
                          <pi />
                        </mul>
                        <add>
                          <mul>
                            <const value="1.244081166069848" />
                            <const value="1.0093823025956392" />
                          </mul>
                          <cos>
                            <time />
                          </cos>
                        </add>
                      </sub>
                    </sub>
                    <mul>
                      <time />
                      <pi />
                    </mul>
                  </div>
                </sin>
              </add>
              <mul>
                <time />
                <sin>
                  <pi />
                </sin>
              </mul>
            </div>
            <sin>
              <time />
            </sin>
          </sub>
        </div>
      </horizontal>
      <vertical>
        <sub>
          <cos>
            <cos>
              <cos>
                <div>
                  <const value="1.0983411724406495" />
                  <const value="0.47286652082908964" />
                </div>
              </cos>
            </cos>
          </cos>
          <add>
            <mul>
              <div>
                <const value="0.41920551084618163" />
                <time />
              </div>
              <add>
                <div>
                  <const value="1.0983411724406495" />
                  <const value="0.47286652082908964" />
                </div>
                <mul>
                  <div>
                    <adf />
                    <adf />
                  </div>
                  <add>
                    <const value="1.0384221520210837" />
                    <adf />
                  </add>
                </mul>
              </add>
            </mul>
            <adf />
          </add>
        </sub>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="3" fitness="59.575015033085386" generation="0" index="182" scene="corridor" terrain="smooth" map_seed="1" trial_seeds="2568028792418529755">
    <genome version="2">
      <lrf orientation="145" range="81" threshold="196" />
      <horizontal>
        <div>
          <add>
            <add>
              <pi />
              <pi />
            </add>
            <cos>
              <pi />
            </cos>
          </add>
          <add>
            <div>
              <time />
              <pi />
            </div>
            <div>
              <const value="0.24980453124866053" />
              <lrf />
            </div>
          </add>
        </div>
      </horizontal>
      <vertical>
        <sub>
          <sub>
            <mul>
              <lrf />
              <time />
            </mul>
            <sin>
              <pi />
            </sin>
          </sub>
          <sin>
            <add>
              <segment_id />
              <time />
            </add>
          </sin>
        </sub>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="4" fitness="55.42275180570313" generation="0" index="1" scene="corridor" terrain="smooth" map_seed="1" trial_seeds="2568028792418529755">
    <genome version="2">
      <lrf orientation="26" range="7" threshold="137" />
      <horizontal>
        <div>
          <add>
            <cos>
              <sin>
                <time />
              </sin>
            </cos>
            <cos>
              <sin>
                <pi />
              </sin>
            </cos>
          </add>
          <sin>
            <sub>
              <segment_id />
              <time />
            </sub>
          </sin>
        </div>
      </horizontal>
      <vertical>
        <div>
          <sub>
            <cos>
              <cos>
                <add>
                  <cos>
                    <cos>
                      <segment_id />
                    </cos>
                  </cos>
                  <adf />
                </add>
              </cos>
            </cos>
            <add>
              <cos>
                <div>
                  <const value="1.0983411724406495" />
                  <const value="0.47286652082908964" />
                </div>
              </cos>
              <adf />
            </add>
          </sub>
          <mul>
            <mul>
              <time />
              <const value="1.1467369973387256" />
            </mul>
            <const value="1.4321734535214679" />
          </mul>
        </div>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="5" fitness="54.23122282657269" generation="0" index="5" scene="corridor" terrain="smooth" map_seed="1" trial_seeds="2568028792418529755">
    <genome version="2">
      <lrf orientation="158" range="103" threshold="248" />
      <horizontal>
        <div>
          <div>
            <add>
              <cos>
                <cos>
                  <pi />
                </cos>
              </cos>
              <cos>
                <sin>
                  <pi />
                </sin>
              </cos>
            </add>
            <sin>
              <sub>
                <segment_id />
                <time />
              </sub>
            </sin>
          </div>
          <sub>
            <div>
              <add>
                <mul>
                  <cos>
                    <cos>
                      <add>
                        <mul>
                          <const value="0.9624887692161197" />
                          <time />
                        </mul>
                        <time />
                      </add>
                    </cos>
                  </cos>
                  <const value="1.0093823025956392" />
                </mul>
                <sin>
                  <div>
                    <add>
                      <time />
                      <time />
                    </add>
                    <mul>
                      <time />
                      <pi />
                    </mul>
                  </div>
                </sin>
              </add>
              <mul>
                <time />
                <sin>
                  <pi />
                </sin>
              </mul>
            </div>
            <sin>
              <time />
            </sin>
          </sub>
        </div>
      </horizontal>
      <vertical>
        <sub>
          <cos>
            <cos>
              <mul>
                <pi />
                <adf />
              </mul>
            </cos>
          </cos>
          <add>
            <mul>
              <div>
                <const value="0.41920551084618163" />
                <time />
              </div>
              <add>
                <sin>
                  <segment_id />
                </sin>
                <mul>
                  <cos>
                    <cos>
                      <add>
                        <div>
                          <cos>
                            <add>
                              <mul>
                                <pi />
                                <adf />
                              </mul>
                              <adf />
                            </add>
                          </cos>
                          <mul>
                            <div>
                              <const value="0.41920551084618163" />
                              <time />
                            </div>
                            <add>
                              <const value="0.9175827305883995" />
                              <mul>
                                <div>
                                  <adf />
                                  <adf />
                                </div>
                                <pi />
                              </mul>
                            </add>
                          </mul>
                        </div>
                        <adf />
                      </add>
                    </cos>
                  </cos>
                  <pi />
                </mul>
              </add>
            </mul>
            <adf />
          </add>
        </sub>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="6" fitness="38.18240558516405" generation="0" index="3" scene="corridor" terrain="smooth" map_seed="1" trial_seeds="2568028792418529755">
    <genome version="2">
      <lrf orientation="158" range="103" threshold="248" />
      <horizontal>
        <div>
          <div>
            <add>
              <cos>
                <mul>
                  <time />
                  <sin>
                    <pi />
                  </sin>
                </mul>
              </cos>
              <cos>
                <sin>
                  <pi />
                </sin>
              </cos>
            </add>
            <sin>
              <sub>
                <segment_id />
                <time />
              </sub>
            </sin>
          </div>
          <sub>
            <div>
              <add>
                <mul>
                  <const value="1.244081166069848" />
                  <const value="1.0093823025956392" />
                </mul>
                <sin>
                  <div>
                    <sub>
                      <add>
                        <mul>
                          <const value="1.244081166069848" />
                          <const value="1.0093823025956392" />
                        </mul>
                        <div>
                          <pi />
                          <sub>
                            <sub>
                              <const value="1.880808765254049" />
                              <cos>
                                <time />
                              </cos>
                            </sub>
                            <mul>
                              <const value="1.9248152553252997" />
                              <pi />
                            </mul>
                          </sub>
                        </div>
                      </add>
                      <pi />
                    </sub>
                    <mul>
                      <time />
                      <pi />
                    </mul>
                  </div>
                </sin>
              </add>
              <mul>
                <time />
                <sin>
                  <pi />
                </sin>
              </mul>
            </div>
            <mul>
              <cos>
                <pi />
              </cos>
              <pi />
            </mul>
          </sub>
        </div>
      </horizontal>
      <vertical>
        <sub>
          <cos>
            <cos>
              <mul>
                <pi />
                <sub>
                  <const value="1.0983411724406495" />
                  <add>
                    <const value="1.0384221520210837" />
                    <adf />
                  </add>
                </sub>
              </mul>
            </cos>
          </cos>
          <add>
            <div>
              <const value="0.7851741506774221" />
              <const value="0.9175827305883995" />
            </div>
            <adf />
          </add>
        </sub>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="7" fitness="24.67413898003769" generation="0" index="74" scene="corridor" terrain="smooth" map_seed="1" trial_seeds="2568028792418529755">
    <genome version="2">
      <lrf orientation="237" range="203" threshold="92" />
      <horizontal>
        <add>
          <sub>
            <sub>
              <sin>
                <sin>
                  <pi />
                </sin>
              </sin>
              <div>
                <div>
                  <const value="1.712005023970453" />
                  <lrf />
                </div>
                <mul>
                  <const value="0.17367751853144653" />
                  <segment_id />
                </mul>
              </div>
            </sub>
            <cos>
              <div>
                <add>
                  <lrf />
                  <segment_id />
                </add>
                <mul>
                  <time />
                  <time />
                </mul>
              </div>
            </cos>
          </sub>
          <sin>
            <div>
              <mul>
                <sub>
                  <const value="0.6826569592798535" />
                  <time />
                </sub>
                <div>
                  <segment_id />
                  <const value="1.6776359086106913" />
                </div>
              </mul>
              <mul>
                <cos>
                  <time />
                </cos>
                <mul>
                  <segment_id />
                  <lrf />
                </mul>
              </mul>
            </div>
          </sin>
        </add>
      </horizontal>
      <vertical>
        <cos>
          <cos>
            <div>
              <add>
                <sub>
                  <time />
                  <const value="1.385183430745547" />
                </sub>
                <mul>
                  <pi />
                  <adf />
                </mul>
              </add>
              <cos>
                <sin>
                  <adf />
                </sin>
              </cos>
            </div>
          </cos>
        </cos>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="8" fitness="23.223238994844962" generation="0" index="69" scene="corridor" terrain="smooth" map_seed="1" trial_seeds="2568028792418529755">
    <genome version="2">
      <lrf orientation="31" range="160" threshold="209" />
      <horizontal>
        <cos>
          <pi />
        </cos>
      </horizontal>
      <vertical>
        <div>
          <cos>
            <time />
          </cos>
          <div>
            <div>
              <add>
                <adf />
                <sub>
                  <adf />
                  <const value="0.8615922718059401" />
                </sub>
              </add>
              <time />
            </div>
            <const value="1.0530263370666322" />
          </div>
        </div>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="9" fitness="23.14358749514949" generation="0" index="184" scene="corridor" terrain="smooth" map_seed="1" trial_seeds="2568028792418529755">
    <genome version="2">
      <lrf orientation="58" range="135" threshold="189" />
      <horizontal>
        <mul>
          <mul>
            <sub>
              <sin>
                <mul>
                  <lrf />
                  <lrf />
                </mul>
              </sin>
              <sub>
                <cos>
                  <lrf />
                </cos>
                <sin>
                  <const value="0.15953947307237115" />
                </sin>
              </sub>
            </sub>
            <cos>
              <sub>
                <mul>
                  <time />
                  <pi />
                </mul>
                <sin>
                  <time />
                </sin>
              </sub>
            </cos>
          </mul>
          <sin>
            <sin>
              <add>
                <div>
                  <lrf />
                  <pi />
                </div>
                <cos>
                  <time />
                </cos>
              </add>
            </sin>
          </sin>
        </mul>
      </horizontal>
      <vertical>
        <mul>
          <cos>
            <div>
              <sin>
                <div>
                  <time />
                  <segment_id />
                </div>
              </sin>
              <cos>
                <mul>
                  <pi />
                  <pi />
                </mul>
              </cos>
            </div>
          </cos>
          <mul>
            <div>
              <sin>
                <add>
                  <const value="1.757004025670672" />
                  <const value="1.3272053838378857" />
                </add>
              </sin>
              <cos>
                <sin>
                  <time />
                </sin>
              </cos>
            </div>
            <div>
              <div>
                <sin>
                  <segment_id />
                </sin>
                <cos>
                  <const value="0.30195967267947776" />
                </cos>
              </div>
              <sin>
                <add>
                  <time />
                  <const value="1.111918017082053" />
                </add>
              </sin>
            </div>
          </mul>
        </mul>
      </vertical>
    </genome>
  </entry>
</hall_of_fame>
