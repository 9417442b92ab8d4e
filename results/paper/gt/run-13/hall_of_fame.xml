<?xml version="1.0" encoding="UTF-8"?>
<hall_of_fame version="1" size="10" aggregate="mean">
  <entry stage="2" rank="0" fitness="120" generation="0" index="15" scene="corridor" terrain="smooth" map_seed="1" trial_seeds="8905613281248353360">
    <genome version="2">
      <lrf orientation="133" range="80" threshold="95" />
      <horizontal>
        <sub>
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
          <mul>
            <lrf />
            <div>
              <mul>
                <const value="0.25147158855161766" />
                <time />
              </mul>
              <sub>
                <add>
                  <sub>
                    <sin>
                      <add>
                        <segment_id />
                        <cos>
                          <const value="1.6755548137063514" />
                        </cos>
                      </add>
                    </sin>
                    <sin>
                      <cos>
                        <const value="0.7752676807255727" />
                      </cos>
                    </sin>
                  </sub>
                  <cos>
                    <add>
                      <pi />
                      <segment_id />
                    </add>
                  </cos>
                </add>
                <add>
                  <mul>
                    <div>
                      <add>
                        <segment_id />
                        <lrf />
                      </add>
                      <cos>
                        <mul>
                          <add>
                            <mul>
                              <add>
                                <time />
                                <segment_id />
                              </add>
                              <mul>
                                <time />
                                <div>
                                  <div>
                                    <segment_id />
                                    <sin>
                                      <lrf />
                                    </sin>
                                  </div>
                                  <add>
                                    <lrf />
                                    <segment_id />
                                  </add>
                                </div>
                              </mul>
                            </mul>
                            <lrf />
                          </add>
                          <add>
                            <lrf />
                            <time />
                          </add>
                        </mul>
                      </cos>
                    </div>
                    <add>
                      <segment_id />
                      <cos>
                        <segment_id />
                      </cos>
                    </add>
                  </mul>
                  <sub>
                    <sin>
                      <segment_id />
                    </sin>
                    <const value="0.688848962979931" />
                  </sub>
                </add>
              </sub>
            </div>
          </mul>
        </sub>
      </horizontal>
      <vertical>
        <sub>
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
          <mul>
            <lrf />
            <add>
              <div>
                <lrf />
                <segment_id />
              </div>
              <div>
                <sin>
                  <sin>
                    <add>
                      <const value="0.6640205305362512" />
                      <mul>
                        <pi />
                        <div>
                          <adf />
                          <time />
                        </div>
                      </mul>
                    </add>
                  </sin>
                </sin>
                <div>
                  <mul>
                    <pi />
                    <adf />
                  </mul>
                  <pi />
                </div>
              </div>
            </add>
          </mul>
        </sub>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="1" fitness="120" generation="0" index="54" scene="corridor" terrain="smooth" map_seed="1" trial_seeds="8905613281248353360">
    <genome version="2">
      <lrf orientation="139" range="217" threshold="138" />
      <horizontal>
        <add>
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
          <mul>
            <lrf />
            <add>
              <cos>
                <const value="1.7955023513412762" />
              </cos>
              <add>
                <add>
                  <mul>
                    <sin>
                      <sin>
                        <time />
                      </sin>
                    </sin>
                    <sin>
                      <cos>
                        <time />
                      </cos>
                    </sin>
                  </mul>
                  <cos>
                    <div>
                      <time />
                      <lrf />
                    </div>
                  </cos>
                </add>
                <div>
                  <mul>
                    <mul>
                      <add>
                        <sin>
                          <cos>
                            <mul>
                              <time />
                              <sin>
                                <lrf />
                              </sin>
                            </mul>
                          </cos>
                        </sin>
                        <lrf />
                      </add>
                      <cos>
                        <add>
                          <div>
                            <div>
                              <add>
                                <const value="0.6942026959418139" />
                                <time />
                              </add>
                              <pi />
                            </div>
                            <lrf />
                          </div>
                          <sub>
                            <pi />
                            <lrf />
                          </sub>
                        </add>
                      </cos>
                    </mul>
                    <sub>
                      <lrf />
                      <cos>
                        <lrf />
                      </cos>
                    </sub>
                  </mul>
                  <cos>
                    <segment_id />
                  </cos>
                </div>
              </add>
            </add>
          </mul>
        </add>
      </horizontal>
      <vertical>
        <sub>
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
          <mul>
            <lrf />
            <sub>
              <pi />
              <div>
                <sin>
                  <sin>
                    <sub>
                      <adf />
                      <const value="0.88634012365876" />
                    </sub>
                  </sin>
                </sin>
                <sub>
                  <sub>
                    <mul>
                      <segment_id />
                      <lrf />
                    </mul>
                    <div>
                      <cos>
                        <lrf />
                      </cos>
                      <add>
                        <sin>
                          <sin>
                            <sub>
                              <sub>
                                <sin>
                                  <mul>
                                    <sin>
                                      <sub>
                                        <lrf />
                                        <adf />
                                      </sub>
                                    </sin>
                                    <pi />
                                  </mul>
                                </sin>
                                <sub>
                                  <mul>
                                    <adf />
                                    <segment_id />
                                  </mul>
                                  <sin>
                                    <sin>
                                      <add>
                                        <sin>
                                          <sub>
                                            <sin>
                                              <const value="0.34849587354688283" />
                                            </sin>
                                            <lrf />
                                          </sub>
                                        </sin>
                                        <const value="0.21357510552756764" />
                                      </add>
                                    </sin>
                                  </sin>
                                </sub>
                              </sub>
                              <lrf />
                            </sub>
                          </sin>
                        </sin>
                        <adf />
                      </add>
                    </div>
                  </sub>
                  <time />
                </sub>
              </div>
            </sub>
          </mul>
        </sub>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="2" fitness="120" generation="0" index="113" scene="corridor" terrain="smooth" map_seed="1" trial_seeds="8905613281248353360">
    <genome version="2">
      <lrf orientation="37" range="211" threshold="63" />
      <horizontal>
        <add>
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
          <mul>
            <lrf />
            <sub>
              <const value="0.763212422244224" />
              <mul>
                <add>
                  <mul>
                    <sin>
                      <sin>
                        <time />
                      </sin>
                    </sin>
                    <sin>
                      <cos>
                        <const value="0.2936542426700952" />
                      </cos>
                    </sin>
                  </mul>
                  <cos>
                    <add>
                      <lrf />
                      <segment_id />
                    </add>
                  </cos>
                </add>
                <mul>
                  <sub>
                    <div>
                      <div>
                        <sin>
                          <sin>
                            <sub>
                              <add>
                                <pi />
                                <pi />
                              </add>
                              <const value="1.393697544683404" />
                            </sub>
                          </sin>
                        </sin>
                        <segment_id />
                      </div>
                      <cos>
                        <mul>
                          <sub>
                            <pi />
                            <pi />
                          </sub>
                          <add>
                            <pi />
                            <lrf />
                          </add>
                        </mul>
                      </cos>
                    </div>
                    <sub>
                      <pi />
                      <cos>
                        <time />
                      </cos>
                    </sub>
                  </sub>
                  <cos>
                    <lrf />
                  </cos>
                </mul>
              </mul>
            </sub>
          </mul>
        </add>
      </horizontal>
      <vertical>
        <add>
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
          <mul>
            <lrf />
            <add>
              <pi />
              <div>
                <sin>
                  <sin>
                    <div>
                      <time />
                      <const value="0.41319305319701183" />
                    </div>
                  </sin>
                </sin>
                <sub>
                  <div>
                    <sub>
                      <adf />
                      <pi />
                    </sub>
                    <div>
                      <cos>
                        <const value="0.5122022163437001" />
                      </cos>
                      <sub>
                        <sin>
                          <sin>
                            <div>
                              <mul>
                                <sin>
                                  <div>
                                    <div>
                                      <lrf />
                                      <pi />
                                    </div>
                                    <segment_id />
                                  </div>
                                </sin>
                                <sub>
                                  <mul>
                                    <segment_id />
                                    <adf />
                                  </mul>
                                  <mul>
                                    <segment_id />
                                    <sub>
                                      <add>
                                        <lrf />
                                        <lrf />
                                      </add>
                                      <lrf />
                                    </sub>
                                  </mul>
                                </sub>
                              </mul>
                              <lrf />
                            </div>
                          </sin>
                        </sin>
                        <adf />
                      </sub>
                    </div>
                  </div>
                  <segment_id />
                </sub>
              </div>
            </add>
          </mul>
        </add>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="3" fitness="120" generation="0" index="155" scene="corridor" terrain="smooth" map_seed="1" trial_seeds="8905613281248353360">
    <genome version="2">
      <lrf orientation="114" range="237" threshold="48" />
      <horizontal>
        <add>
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
          <mul>
            <lrf />
            <div>
              <div>
                <lrf />
                <time />
              </div>
              <sub>
                <sub>
                  <div>
                    <sin>
                      <sin>
                        <const value="0.2541585494468144" />
                      </sin>
                    </sin>
                    <sin>
                      <cos>
                        <segment_id />
                      </cos>
                    </sin>
                  </div>
                  <cos>
                    <mul>
                      <const value="0.7044994265045654" />
                      <lrf />
                    </mul>
                  </cos>
                </sub>
                <add>
                  <mul>
                    <sub>
                      <div>
                        <sin>
                          <sin>
                            <mul>
                              <div>
                                <time />
                                <const value="0.6488891027656416" />
                              </div>
                              <lrf />
                            </mul>
                          </sin>
                        </sin>
                        <lrf />
                      </div>
                      <cos>
                        <sub>
                          <div>
                            <pi />
                            <const value="1.698275909618858" />
                          </div>
                          <div>
                            <const value="1.8476434822061107" />
                            <segment_id />
                          </div>
                        </sub>
                      </cos>
                    </sub>
                    <add>
                      <segment_id />
                      <cos>
                        <time />
                      </cos>
                    </add>
                  </mul>
                  <cos>
                    <const value="1.2823588677080084" />
                  </cos>
                </add>
              </sub>
            </div>
          </mul>
        </add>
      </horizontal>
      <vertical>
        <sub>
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
          <mul>
            <lrf />
            <mul>
              <const value="0.7920606145455353" />
              <mul>
                <sin>
                  <sin>
                    <sub>
                      <adf />
                      <const value="0.27660462073516845" />
                    </sub>
                  </sin>
                </sin>
                <div>
                  <sub>
                    <add>
                      <adf />
                      <const value="1.857535846026458" />
                    </add>
                    <div>
                      <cos>
                        <time />
                      </cos>
                      <sub>
                        <sin>
                          <sin>
                            <div>
                              <add>
                                <sin>
                                  <mul>
                                    <sub>
                                      <time />
                                      <segment_id />
                                    </sub>
                                    <segment_id />
                                  </mul>
                                </sin>
                                <sub>
                                  <sub>
                                    <lrf />
                                    <pi />
                                  </sub>
                                  <mul>
                                    <segment_id />
                                    <sub>
                                      <add>
                                        <lrf />
                                        <lrf />
                                      </add>
                                      <const value="1.9198501830006292" />
                                    </sub>
                                  </mul>
                                </sub>
                              </add>
                              <pi />
                            </div>
                          </sin>
                        </sin>
                        <time />
                      </sub>
                    </div>
                  </sub>
                  <segment_id />
                </div>
              </mul>
            </mul>
          </mul>
        </sub>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="4" fitness="120" generation="0" index="166" scene="corridor" terrain="smooth" map_seed="1" trial_seeds="8905613281248353360">
    <genome version="2">
      <lrf orientation="6" range="117" threshold="147" />
      <horizontal>
        <sub>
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
          <mul>
            <lrf />
            <add>
              <time />
              <add>
                <mul>
                  <sub>
                    <sin>
                      <sub>
                        <segment_id />
                        <cos>
                          <time />
                        </cos>
                      </sub>
                    </sin>
                    <sin>
                      <cos>
                        <const value="1.8481277138393841" />
                      </cos>
                    </sin>
                  </sub>
                  <cos>
                    <div>
                      <time />
                      <const value="1.2443675403284955" />
                    </div>
                  </cos>
                </mul>
                <div>
                  <sub>
                    <sub>
                      <sub>
                        <segment_id />
                        <time />
                      </sub>
                      <cos>
                        <add>
                          <div>
                            <div>
                              <add>
                                <segment_id />
                                <lrf />
                              </add>
                              <sub>
                                <time />
                                <add>
                                  <div>
                                    <lrf />
                                    <sin>
                                      <sin>
                                        <sub>
                                          <add>
                                            <pi />
                                            <time />
                                          </add>
                                          <cos>
                                            <pi />
                                          </cos>
                                        </sub>
                                      </sin>
                                    </sin>
                                  </div>
                                  <sub>
                                    <pi />
                                    <time />
                                  </sub>
                                </add>
                              </sub>
                            </div>
                            <segment_id />
                          </div>
                          <sub>
                            <lrf />
                            <lrf />
                          </sub>
                        </add>
                      </cos>
                    </sub>
                    <div>
                      <pi />
                      <cos>
                        <segment_id />
                      </cos>
                    </div>
                  </sub>
                  <div>
                    <sin>
                      <time />
                    </sin>
                    <lrf />
                  </div>
                </div>
              </add>
            </add>
          </mul>
        </sub>
      </horizontal>
      <vertical>
        <sub>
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
          <mul>
            <lrf />
            <mul>
              <cos>
                <adf />
              </cos>
              <mul>
                <sin>
                  <sin>
                    <sub>
                      <sub>
                        <time />
                        <lrf />
                      </sub>
                      <segment_id />
                    </sub>
                  </sin>
                </sin>
                <mul>
                  <sub>
                    <pi />
                    <time />
                  </sub>
                  <lrf />
                </mul>
              </mul>
            </mul>
          </mul>
        </sub>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="5" fitness="108.9876697335639" generation="0" index="125" scene="corridor" terrain="smooth" map_seed="1" trial_seeds="8905613281248353360">
    <genome version="2">
      <lrf orientation="157" range="7" threshold="128" />
      <horizontal>
        <add>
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
          <mul>
            <lrf />
            <mul>
              <segment_id />
              <add>
                <sub>
                  <div>
                    <sin>
                      <sin>
                        <lrf />
                      </sin>
                    </sin>
                    <sin>
                      <cos>
                        <time />
                      </cos>
                    </sin>
                  </div>
                  <cos>
                    <add>
                      <pi />
                      <const value="1.9140688064842533" />
                    </add>
                  </cos>
                </sub>
                <mul>
                  <mul>
                    <div>
                      <div>
                        <sin>
                          <sin>
                            <mul>
                              <div>
                                <segment_id />
                                <segment_id />
                              </div>
                              <pi />
                            </mul>
                          </sin>
                        </sin>
                        <lrf />
                      </div>
                      <cos>
                        <sub>
                          <mul>
                            <lrf />
                            <lrf />
                          </mul>
                          <div>
                            <lrf />
                            <lrf />
                          </div>
                        </sub>
                      </cos>
                    </div>
                    <add>
                      <segment_id />
                      <cos>
                        <const value="0.21761437161035557" />
                      </cos>
                    </add>
                  </mul>
                  <cos>
                    <pi />
                  </cos>
                </mul>
              </add>
            </mul>
          </mul>
        </add>
      </horizontal>
      <vertical>
        <add>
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
          <mul>
            <lrf />
            <add>
              <time />
              <add>
                <sin>
                  <sin>
                    <div>
                      <segment_id />
                      <segment_id />
                    </div>
                  </sin>
                </sin>
                <mul>
                  <div>
                    <sub>
                      <segment_id />
                      <adf />
                    </sub>
                    <sub>
                      <cos>
                        <time />
                      </cos>
                      <add>
                        <sin>
                          <sin>
                            <mul>
                              <mul>
                                <sin>
                                  <sub>
                                    <div>
                                      <segment_id />
                                      <pi />
                                    </div>
                                    <pi />
                                  </sub>
                                </sin>
                                <add>
                                  <add>
                                    <segment_id />
                                    <segment_id />
                                  </add>
                                  <mul>
                                    <adf />
                                    <sub>
                                      <sub>
                                        <lrf />
                                        <const value="0.6255362343766533" />
                                      </sub>
                                      <lrf />
                                    </sub>
                                  </mul>
                                </add>
                              </mul>
                              <const value="1.7873502595122985" />
                            </mul>
                          </sin>
                        </sin>
                        <lrf />
                      </add>
                    </sub>
                  </div>
                  <time />
                </mul>
              </add>
            </add>
          </mul>
        </add>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="6" fitness="107.41058424904193" generation="0" index="48" scene="corridor" terrain="smooth" map_seed="1" trial_seeds="8905613281248353360">
    <genome version="2">
      <lrf orientation="10" range="55" threshold="205" />
      <horizontal>
        <add>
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
          <mul>
            <lrf />
            <mul>
              <sub>
                <pi />
                <lrf />
              </sub>
              <mul>
                <add>
                  <div>
                    <sin>
                      <sin>
                        <segment_id />
                      </sin>
                    </sin>
                    <sin>
                      <cos>
                        <const value="0.5269771578980358" />
                      </cos>
                    </sin>
                  </div>
                  <cos>
                    <add>
                      <time />
                      <const value="1.455570746273781" />
                    </add>
                  </cos>
                </add>
                <div>
                  <mul>
                    <div>
                      <sub>
                        <sin>
                          <cos>
                            <mul>
                              <segment_id />
                              <sin>
                                <pi />
                              </sin>
                            </mul>
                          </cos>
                        </sin>
                        <time />
                      </sub>
                      <cos>
                        <add>
                          <mul>
                            <mul>
                              <sub>
                                <const value="1.013780758653358" />
                                <const value="1.28109099250742" />
                              </sub>
                              <segment_id />
                            </mul>
                            <lrf />
                          </mul>
                          <add>
                            <segment_id />
                            <segment_id />
                          </add>
                        </add>
                      </cos>
                    </div>
                    <add>
                      <lrf />
                      <cos>
                        <const value="0.0566497671436208" />
                      </cos>
                    </add>
                  </mul>
                  <cos>
                    <pi />
                  </cos>
                </div>
              </mul>
            </mul>
          </mul>
        </add>
      </horizontal>
      <vertical>
        <add>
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
          <mul>
            <lrf />
            <add>
              <time />
              <div>
                <sin>
                  <sin>
                    <add>
                      <time />
                      <const value="0.24683225561619815" />
                    </add>
                  </sin>
                </sin>
                <mul>
                  <sub>
                    <add>
                      <time />
                      <const value="0.47704934102188257" />
                    </add>
                    <sub>
                      <cos>
                        <lrf />
                      </cos>
                      <div>
                        <sin>
                          <sin>
                            <div>
                              <sub>
                                <sin>
                                  <mul>
                                    <sin>
                                      <sub>
                                        <lrf />
                                        <segment_id />
                                      </sub>
                                    </sin>
                                    <pi />
                                  </mul>
                                </sin>
                                <div>
                                  <sub>
                                    <pi />
                                    <const value="0.1758098982904881" />
                                  </sub>
                                  <sin>
                                    <sin>
                                      <add>
                                        <sin>
                                          <mul>
                                            <sin>
                                              <lrf />
                                            </sin>
                                            <lrf />
                                          </mul>
                                        </sin>
                                        <const value="0.7369393243951765" />
                                      </add>
                                    </sin>
                                  </sin>
                                </div>
                              </sub>
                              <pi />
                            </div>
                          </sin>
                        </sin>
                        <const value="1.7554083212836267" />
                      </div>
                    </sub>
                  </sub>
                  <lrf />
                </mul>
              </div>
            </add>
          </mul>
        </add>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="7" fitness="101.59003590863682" generation="0" index="137" scene="corridor" terrain="smooth" map_seed="1" trial_seeds="8905613281248353360">
    <genome version="2">
      <lrf orientation="202" range="4" threshold="123" />
      <horizontal>
        <add>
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
          <mul>
            <lrf />
            <sub>
              <time />
              <mul>
                <sub>
                  <mul>
                    <sin>
                      <sin>
                        <const value="1.168093769312181" />
                      </sin>
                    </sin>
                    <sin>
                      <cos>
                        <lrf />
                      </cos>
                    </sin>
                  </mul>
                  <cos>
                    <mul>
                      <lrf />
                      <segment_id />
                    </mul>
                  </cos>
                </sub>
                <div>
                  <sub>
                    <mul>
                      <sub>
                        <sin>
                          <sin>
                            <div>
                              <div>
                                <segment_id />
                                <const value="0.18576317887214722" />
                              </div>
                              <const value="0.47523222741725646" />
                            </div>
                          </sin>
                        </sin>
                        <pi />
                      </sub>
                      <cos>
                        <add>
                          <mul>
                            <lrf />
                            <const value="1.6207945717842263" />
                          </mul>
                          <add>
                            <lrf />
                            <time />
                          </add>
                        </add>
                      </cos>
                    </mul>
                    <div>
                      <pi />
                      <cos>
                        <time />
                      </cos>
                    </div>
                  </sub>
                  <cos>
                    <const value="0.9025368669494875" />
                  </cos>
                </div>
              </mul>
            </sub>
          </mul>
        </add>
      </horizontal>
      <vertical>
        <add>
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
          <mul>
            <lrf />
            <sub>
              <sub>
                <lrf />
                <const value="0.12517453571681103" />
              </sub>
              <mul>
                <sin>
                  <sin>
                    <add>
                      <const value="1.9817250711073533" />
                      <const value="1.5941307450863023" />
                    </add>
                  </sin>
                </sin>
                <div>
                  <div>
                    <sub>
                      <pi />
                      <adf />
                    </sub>
                    <sub>
                      <cos>
                        <pi />
                      </cos>
                      <add>
                        <sin>
                          <sin>
                            <sub>
                              <add>
                                <sin>
                                  <mul>
                                    <sub>
                                      <const value="0.4520694582408078" />
                                      <const value="1.8356159079436984" />
                                    </sub>
                                    <time />
                                  </mul>
                                </sin>
                                <add>
                                  <sub>
                                    <lrf />
                                    <const value="0.7191298251674367" />
                                  </sub>
                                  <sub>
                                    <adf />
                                    <add>
                                      <add>
                                        <pi />
                                        <segment_id />
                                      </add>
                                      <segment_id />
                                    </add>
                                  </sub>
                                </add>
                              </add>
                              <const value="1.354509809033459" />
                            </sub>
                          </sin>
                        </sin>
                        <adf />
                      </add>
                    </sub>
                  </div>
                  <segment_id />
                </div>
              </mul>
            </sub>
          </mul>
        </add>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="8" fitness="100.35250986147646" generation="0" index="107" scene="corridor" terrain="smooth" map_seed="1" trial_seeds="8905613281248353360">
    <genome version="2">
      <lrf orientation="11" range="173" threshold="250" />
      <horizontal>
        <add>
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
          <mul>
            <lrf />
            <add>
              <div>
                <pi />
                <const value="1.8263522562870065" />
              </div>
              <sub>
                <mul>
                  <sub>
                    <sin>
                      <sin>
                        <time />
                      </sin>
                    </sin>
                    <sin>
                      <cos>
                        <time />
                      </cos>
                    </sin>
                  </sub>
                  <cos>
                    <add>
                      <time />
                      <segment_id />
                    </add>
                  </cos>
                </mul>
                <mul>
                  <mul>
                    <mul>
                      <sub>
                        <sin>
                          <sin>
                            <div>
                              <div>
                                <pi />
                                <segment_id />
                              </div>
                              <const value="1.9934744545912901" />
                            </div>
                          </sin>
                        </sin>
                        <time />
                      </sub>
                      <cos>
                        <mul>
                          <div>
                            <segment_id />
                            <const value="0.5795861095372126" />
                          </div>
                          <add>
                            <segment_id />
                            <time />
                          </add>
                        </mul>
                      </cos>
                    </mul>
                    <sub>
                      <const value="0.800223602960574" />
                      <cos>
                        <segment_id />
                      </cos>
                    </sub>
                  </mul>
                  <cos>
                    <lrf />
                  </cos>
                </mul>
              </sub>
            </add>
          </mul>
        </add>
      </horizontal>
      <vertical>
        <sub>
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
          <mul>
            <lrf />
            <add>
              <lrf />
              <add>
                <sin>
                  <sin>
                    <div>
                      <time />
                      <segment_id />
                    </div>
                  </sin>
                </sin>
                <div>
                  <add>
                    <sub>
                      <adf />
                      <pi />
                    </sub>
                    <div>
                      <cos>
                        <time />
                      </cos>
                      <add>
                        <sin>
                          <sin>
                            <mul>
                              <sub>
                                <sin>
                                  <div>
                                    <add>
                                      <segment_id />
                                      <pi />
                                    </add>
                                    <pi />
                                  </div>
                                </sin>
                                <add>
                                  <sub>
                                    <lrf />
                                    <adf />
                                  </sub>
                                  <mul>
                                    <lrf />
                                    <add>
                                      <mul>
                                        <lrf />
                                        <lrf />
                                      </mul>
                                      <const value="1.5227994593688818" />
                                    </add>
                                  </mul>
                                </add>
                              </sub>
                              <pi />
                            </mul>
                          </sin>
                        </sin>
                        <lrf />
                      </add>
                    </div>
                  </add>
                  <lrf />
                </div>
              </add>
            </add>
          </mul>
        </sub>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="9" fitness="98.0823382742812" generation="0" index="176" scene="corridor" terrain="smooth" map_seed="1" trial_seeds="8905613281248353360">
    <genome version="2">
      <lrf orientation="180" range="63" threshold="190" />
      <horizontal>
        <add>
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
          <mul>
            <lrf />
            <mul>
              <segment_id />
              <add>
                <mul>
                  <mul>
                    <sin>
                      <sin>
                        <const value="0.6179881130029337" />
                      </sin>
                    </sin>
                    <sin>
                      <cos>
                        <segment_id />
                      </cos>
                    </sin>
                  </mul>
                  <cos>
                    <div>
                      <const value="0.3548038990192772" />
                      <segment_id />
                    </div>
                  </cos>
                </mul>
                <mul>
                  <add>
                    <div>
                      <sub>
                        <sin>
                          <sin>
                            <mul>
                              <div>
                                <lrf />
                                <lrf />
                              </div>
                              <const value="1.3135645763276593" />
                            </mul>
                          </sin>
                        </sin>
                        <time />
                      </sub>
                      <cos>
                        <mul>
                          <div>
                            <cos>
                              <segment_id />
                            </cos>
                            <mul>
                              <sub>
                                <segment_id />
                                <const value="0.031707951118573385" />
                              </sub>
                              <div>
                                <div>
                                  <pi />
                                  <lrf />
                                </div>
                                <sin>
                                  <segment_id />
                                </sin>
                              </div>
                            </mul>
                          </div>
                          <sub>
                            <pi />
                            <const value="0.6310237883715868" />
                          </sub>
                        </mul>
                      </cos>
                    </div>
                    <div>
                      <lrf />
                      <cos>
                        <segment_id />
                      </cos>
                    </div>
                  </add>
                  <cos>
                    <pi />
                  </cos>
                </mul>
              </add>
            </mul>
          </mul>
        </add>
      </horizontal>
      <vertical>
        <add>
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
          <mul>
            <lrf />
            <add>
              <time />
              <add>
                <sin>
                  <sin>
                    <sin>
                      <mul>
                        <time />
                        <lrf />
                      </mul>
                    </sin>
                  </sin>
                </sin>
                <mul>
                  <div>
                    <add>
                      <adf />
                      <pi />
                    </add>
                    <mul>
                      <add>
                        <pi />
                        <pi />
                      </add>
                      <add>
                        <sub>
                          <lrf />
                          <time />
                        </sub>
                        <sub>
                          <lrf />
                          <const value="0.08825009058775479" />
                        </sub>
                      </add>
                    </mul>
                  </div>
                  <segment_id />
                </mul>
              </add>
            </add>
          </mul>
        </add>
      </vertical>
    </genome>
  </entry>
</hall_of_fame>
