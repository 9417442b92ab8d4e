<?xml version="1.0" encoding="UTF-8"?>
<hall_of_fame version="1" size="10" aggregate="mean">
  <entry stage="1" rank="0" fitness="224.42913605967885" generation="37" index="62" scene="plain" terrain="smooth" map_seed="1" trial_seeds="13844864899659510490">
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
  <entry stage="1" rank="1" fitness="204.75031808300437" generation="30" index="55" scene="plain" terrain="smooth" map_seed="1" trial_seeds="7611887976928278363">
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
  <entry stage="1" rank="2" fitness="197.24300516813622" generation="35" index="0" scene="plain" terrain="smooth" map_seed="1" trial_seeds="16078428220148151246">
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
                      <add>
                        <mul>
                          <const value="1.244081166069848" />
                          <const value="1.0093823025956392" />
                        </mul>
                        <div>
                          <pi />
                          <sub>
                            <mul>
                              <time />
                              <pi />
                            </mul>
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
                            <mul>
                              <pi />
                              <adf />
                            </mul>
                          </cos>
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
  <entry stage="1" rank="3" fitness="197.24300516813622" generation="35" index="182" scene="plain" terrain="smooth" map_seed="1" trial_seeds="16078428220148151246">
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
                      <add>
                        <mul>
                          <const value="1.244081166069848" />
                          <const value="1.0093823025956392" />
                        </mul>
                        <div>
                          <pi />
                          <sub>
                            <div>
                              <add>
                                <cos>
                                  <time />
                                </cos>
                                <cos>
                                  <sin>
                                    <pi />
                                  </sin>
                                </cos>
                              </add>
                              <sin>
                                <pi />
                              </sin>
                            </div>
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
                            <mul>
                              <pi />
                              <adf />
                            </mul>
                          </cos>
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
  <entry stage="1" rank="4" fitness="191.81867350749295" generation="37" index="43" scene="plain" terrain="smooth" map_seed="1" trial_seeds="13844864899659510490">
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
  <entry stage="1" rank="5" fitness="190.0221384226522" generation="36" index="91" scene="plain" terrain="smooth" map_seed="1" trial_seeds="3476023415862044734">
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
                    <mul>
                      <time />
                      <cos>
                        <sub>
                          <sin>
                            <sub>
                              <segment_id />
                              <time />
                            </sub>
                          </sin>
                          <div>
                            <cos>
                              <sin>
                                <cos>
                                  <time />
                                </cos>
                              </sin>
                            </cos>
                            <pi />
                          </div>
                        </sub>
                      </cos>
                    </mul>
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
                              <sin>
                                <segment_id />
                              </sin>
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
  <entry stage="1" rank="6" fitness="190.0221384226522" generation="36" index="182" scene="plain" terrain="smooth" map_seed="1" trial_seeds="3476023415862044734">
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
                              <sin>
                                <segment_id />
                              </sin>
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
  <entry stage="1" rank="7" fitness="189.9759504327835" generation="37" index="153" scene="plain" terrain="smooth" map_seed="1" trial_seeds="13844864899659510490">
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
  <entry stage="1" rank="8" fitness="182.2188130484507" generation="32" index="62" scene="plain" terrain="smooth" map_seed="1" trial_seeds="171615049990087913">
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
  <entry stage="1" rank="9" fitness="154.67139029386453" generation="25" index="161" scene="plain" terrain="smooth" map_seed="1" trial_seeds="15264268913520985798">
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
</hall_of_fame>
