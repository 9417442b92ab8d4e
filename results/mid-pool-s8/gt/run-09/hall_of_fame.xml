<?xml version="1.0" encoding="UTF-8"?>
<hall_of_fame version="1" size="10" aggregate="mean">
  <entry stage="2" rank="0" fitness="85.48412344810917" generation="8" index="36" scene="corridor" terrain="rough" map_seed="6742380966660549525" trial_seeds="13615903440996074733">
    <genome version="2">
      <lrf orientation="222" range="190" threshold="215" />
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
                  <cos>
                    <const value="1.598750241797609" />
                  </cos>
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
            <sub>
              <add>
                <const value="1.0860359873608258" />
                <time />
              </add>
              <mul>
                <cos>
                  <lrf />
                </cos>
                <div>
                  <cos>
                    <mul>
                      <cos>
                        <lrf />
                      </cos>
                      <sin>
                        <pi />
                      </sin>
                    </mul>
                  </cos>
                  <add>
                    <cos>
                      <lrf />
                    </cos>
                    <sin>
                      <time />
                    </sin>
                  </add>
                </div>
              </mul>
            </sub>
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
              </cos>
            </sub>
          </cos>
          <mul>
            <lrf />
            <sub>
              <cos>
                <segment_id />
              </cos>
              <sin>
                <mul>
                  <sub>
                    <sub>
                      <adf />
                      <lrf />
                    </sub>
                    <sin>
                      <pi />
                    </sin>
                  </sub>
                  <sin>
                    <sin>
                      <div>
                        <add>
                          <add>
                            <time />
                            <segment_id />
                          </add>
                          <cos>
                            <const value="0.9026762387436846" />
                          </cos>
                        </add>
                        <sin>
                          <sin>
                            <add>
                              <add>
                                <time />
                                <segment_id />
                              </add>
                              <sin>
                                <cos>
                                  <time />
                                </cos>
                              </sin>
                            </add>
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
  <entry stage="2" rank="1" fitness="83.66390741386626" generation="13" index="36" scene="corridor" terrain="rough" map_seed="6718985453670431512" trial_seeds="10698447363220289877">
    <genome version="2">
      <lrf orientation="222" range="146" threshold="152" />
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
                  <cos>
                    <const value="1.598750241797609" />
                  </cos>
                </div>
              </sin>
              <div>
                <sin>
                  <segment_id />
                </sin>
                <cos>
                  <sin>
                    <div>
                      <mul>
                        <cos>
                          <const value="1.2993099647865975" />
                        </cos>
                        <sin>
                          <lrf />
                        </sin>
                      </mul>
                      <cos>
                        <const value="1.598750241797609" />
                      </cos>
                    </div>
                  </sin>
                </cos>
              </div>
            </sub>
          </div>
          <mul>
            <lrf />
            <sub>
              <add>
                <const value="1.0860359873608258" />
                <time />
              </add>
              <mul>
                <cos>
                  <lrf />
                </cos>
                <div>
                  <cos>
                    <mul>
                      <cos>
                        <lrf />
                      </cos>
                      <sin>
                        <pi />
                      </sin>
                    </mul>
                  </cos>
                  <add>
                    <cos>
                      <lrf />
                    </cos>
                    <sin>
                      <time />
                    </sin>
                  </add>
                </div>
              </mul>
            </sub>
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
            <sub>
              <cos>
                <segment_id />
              </cos>
              <sin>
                <mul>
                  <sub>
                    <sub>
                      <adf />
                      <lrf />
                    </sub>
                    <cos>
                      <const value="0.9026762387436846" />
                    </cos>
                  </sub>
                  <sin>
                    <sin>
                      <div>
                        <add>
                          <add>
                            <time />
                            <segment_id />
                          </add>
                          <cos>
                            <const value="0.9026762387436846" />
                          </cos>
                        </add>
                        <sin>
                          <sin>
                            <add>
                              <sub>
                                <mul>
                                  <segment_id />
                                  <pi />
                                </mul>
                                <cos>
                                  <lrf />
                                </cos>
                              </sub>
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
                                <sin>
                                  <add>
                                    <segment_id />
                                    <adf />
                                  </add>
                                </sin>
                              </sub>
                            </add>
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
  <entry stage="2" rank="2" fitness="82.51304639708607" generation="17" index="12" scene="corridor" terrain="rough" map_seed="8316383135147460097" trial_seeds="15058828179099466286">
    <genome version="2">
      <lrf orientation="2" range="183" threshold="215" />
      <horizontal>
        <sub>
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
                  <cos>
                    <const value="1.598750241797609" />
                  </cos>
                </div>
              </sin>
              <div>
                <sin>
                  <sin>
                    <segment_id />
                  </sin>
                </sin>
                <cos>
                  <const value="1.598750241797609" />
                </cos>
              </div>
            </sub>
          </div>
          <mul>
            <lrf />
            <div>
              <div>
                <sin>
                  <time />
                </sin>
                <sub>
                  <sin>
                    <segment_id />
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
              <cos>
                <const value="1.598750241797609" />
              </cos>
            </div>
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
                      <sub>
                        <sub>
                          <lrf />
                          <const value="0.19521122409510228" />
                        </sub>
                        <sin>
                          <segment_id />
                        </sin>
                      </sub>
                      <cos>
                        <const value="0.9026762387436846" />
                      </cos>
                    </add>
                    <sin>
                      <mul>
                        <sub>
                          <sub>
                            <adf />
                            <lrf />
                          </sub>
                          <sin>
                            <pi />
                          </sin>
                        </sub>
                        <sin>
                          <sin>
                            <div>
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
                              <sin>
                                <sin>
                                  <add>
                                    <sub>
                                      <mul>
                                        <segment_id />
                                        <pi />
                                      </mul>
                                      <add>
                                        <time />
                                        <segment_id />
                                      </add>
                                    </sub>
                                    <sin>
                                      <cos>
                                        <time />
                                      </cos>
                                    </sin>
                                  </add>
                                </sin>
                              </sin>
                            </div>
                          </sin>
                        </sin>
                      </mul>
                    </sin>
                  </sub>
                </cos>
              </cos>
            </sub>
          </cos>
          <mul>
            <lrf />
            <sub>
              <lrf />
              <const value="0.19521122409510228" />
            </sub>
          </mul>
        </sub>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="3" fitness="81.57283159527086" generation="5" index="15" scene="corridor" terrain="rough" map_seed="2762778504975898701" trial_seeds="14691576150735388894">
    <genome version="2">
      <lrf orientation="222" range="190" threshold="215" />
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
                  <cos>
                    <const value="1.598750241797609" />
                  </cos>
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
            <sub>
              <add>
                <const value="1.0860359873608258" />
                <time />
              </add>
              <mul>
                <cos>
                  <lrf />
                </cos>
                <div>
                  <cos>
                    <mul>
                      <cos>
                        <lrf />
                      </cos>
                      <sin>
                        <pi />
                      </sin>
                    </mul>
                  </cos>
                  <add>
                    <cos>
                      <cos>
                        <time />
                      </cos>
                    </cos>
                    <sin>
                      <time />
                    </sin>
                  </add>
                </div>
              </mul>
            </sub>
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
            <sub>
              <cos>
                <segment_id />
              </cos>
              <sin>
                <mul>
                  <sub>
                    <sub>
                      <adf />
                      <lrf />
                    </sub>
                    <sin>
                      <pi />
                    </sin>
                  </sub>
                  <sin>
                    <sin>
                      <div>
                        <add>
                          <add>
                            <time />
                            <segment_id />
                          </add>
                          <cos>
                            <const value="0.9026762387436846" />
                          </cos>
                        </add>
                        <sin>
                          <sin>
                            <add>
                              <sub>
                                <mul>
                                  <segment_id />
                                  <pi />
                                </mul>
                                <cos>
                                  <lrf />
                                </cos>
                              </sub>
                              <sin>
                                <cos>
                                  <time />
                                </cos>
                              </sin>
                            </add>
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
  <entry stage="2" rank="4" fitness="81.50798862680658" generation="8" index="38" scene="corridor" terrain="rough" map_seed="6742380966660549525" trial_seeds="13615903440996074733">
    <genome version="2">
      <lrf orientation="2" range="146" threshold="248" />
      <horizontal>
        <sub>
          <div>
            <sin>
              <time />
            </sin>
            <sub>
              <sin>
                <segment_id />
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
              <pi />
              <sub>
                <cos>
                  <pi />
                </cos>
                <mul>
                  <cos>
                    <sub>
                      <cos>
                        <lrf />
                      </cos>
                      <sin>
                        <pi />
                      </sin>
                    </sub>
                  </cos>
                  <add>
                    <cos>
                      <lrf />
                    </cos>
                    <sin>
                      <segment_id />
                    </sin>
                  </add>
                </mul>
              </sub>
            </add>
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
              <segment_id />
              <sin>
                <div>
                  <sub>
                    <sub>
                      <lrf />
                      <const value="0.19521122409510228" />
                    </sub>
                    <sin>
                      <segment_id />
                    </sin>
                  </sub>
                  <sin>
                    <sin>
                      <div>
                        <div>
                          <add>
                            <add>
                              <time />
                              <segment_id />
                            </add>
                            <cos>
                              <const value="0.9026762387436846" />
                            </cos>
                          </add>
                          <sin>
                            <time />
                          </sin>
                        </div>
                        <sin>
                          <sin>
                            <add>
                              <sub>
                                <mul>
                                  <time />
                                  <sin>
                                    <add>
                                      <sub>
                                        <mul>
                                          <segment_id />
                                          <pi />
                                        </mul>
                                        <cos>
                                          <lrf />
                                        </cos>
                                      </sub>
                                      <sin>
                                        <cos>
                                          <time />
                                        </cos>
                                      </sin>
                                    </add>
                                  </sin>
                                </mul>
                                <div>
                                  <adf />
                                  <const value="0.5318463826503388" />
                                </div>
                              </sub>
                              <sin>
                                <cos>
                                  <const value="1.9763622113550148" />
                                </cos>
                              </sin>
                            </add>
                          </sin>
                        </sin>
                      </div>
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
  <entry stage="2" rank="5" fitness="81.40509329744346" generation="15" index="26" scene="corridor" terrain="rough" map_seed="7806166376239925104" trial_seeds="13529955666667361466">
    <genome version="2">
      <lrf orientation="2" range="190" threshold="248" />
      <horizontal>
        <sub>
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
                  <cos>
                    <const value="1.598750241797609" />
                  </cos>
                </div>
              </sin>
              <div>
                <sin>
                  <sin>
                    <segment_id />
                  </sin>
                </sin>
                <cos>
                  <const value="1.598750241797609" />
                </cos>
              </div>
            </sub>
          </div>
          <mul>
            <lrf />
            <div>
              <div>
                <sin>
                  <time />
                </sin>
                <sub>
                  <sin>
                    <segment_id />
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
              <cos>
                <const value="1.598750241797609" />
              </cos>
            </div>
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
                      <sub>
                        <sub>
                          <lrf />
                          <const value="0.19521122409510228" />
                        </sub>
                        <sin>
                          <segment_id />
                        </sin>
                      </sub>
                      <cos>
                        <const value="0.9026762387436846" />
                      </cos>
                    </add>
                    <sin>
                      <mul>
                        <sub>
                          <sub>
                            <adf />
                            <lrf />
                          </sub>
                          <sin>
                            <pi />
                          </sin>
                        </sub>
                        <sin>
                          <sin>
                            <div>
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
                              <sin>
                                <sin>
                                  <add>
                                    <sub>
                                      <mul>
                                        <segment_id />
                                        <pi />
                                      </mul>
                                      <add>
                                        <time />
                                        <segment_id />
                                      </add>
                                    </sub>
                                    <sin>
                                      <cos>
                                        <time />
                                      </cos>
                                    </sin>
                                  </add>
                                </sin>
                              </sin>
                            </div>
                          </sin>
                        </sin>
                      </mul>
                    </sin>
                  </sub>
                </cos>
              </cos>
            </sub>
          </cos>
          <mul>
            <lrf />
            <add>
              <segment_id />
              <cos>
                <sin>
                  <pi />
                </sin>
              </cos>
            </add>
          </mul>
        </sub>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="6" fitness="80.91715313628706" generation="15" index="11" scene="corridor" terrain="rough" map_seed="7806166376239925104" trial_seeds="13529955666667361466">
    <genome version="2">
      <lrf orientation="2" range="190" threshold="215" />
      <horizontal>
        <sub>
          <div>
            <sin>
              <time />
            </sin>
            <sub>
              <sin>
                <div>
                  <cos>
                    <const value="1.598750241797609" />
                  </cos>
                  <cos>
                    <const value="1.598750241797609" />
                  </cos>
                </div>
              </sin>
              <div>
                <sin>
                  <sin>
                    <segment_id />
                  </sin>
                </sin>
                <cos>
                  <const value="1.598750241797609" />
                </cos>
              </div>
            </sub>
          </div>
          <mul>
            <lrf />
            <div>
              <div>
                <sin>
                  <time />
                </sin>
                <sub>
                  <sin>
                    <segment_id />
                  </sin>
                  <div>
                    <lrf />
                    <sin>
                      <time />
                    </sin>
                  </div>
                </sub>
              </div>
              <cos>
                <const value="1.598750241797609" />
              </cos>
            </div>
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
              <add>
                <time />
                <time />
              </add>
              <div>
                <lrf />
                <adf />
              </div>
            </add>
          </mul>
        </sub>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="7" fitness="79.84031853684381" generation="16" index="16" scene="corridor" terrain="rough" map_seed="3861392493338073594" trial_seeds="2241903058328768560">
    <genome version="2">
      <lrf orientation="222" range="190" threshold="215" />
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
                  <cos>
                    <const value="1.598750241797609" />
                  </cos>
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
            <sub>
              <sin>
                <segment_id />
              </sin>
              <mul>
                <cos>
                  <lrf />
                </cos>
                <div>
                  <cos>
                    <mul>
                      <cos>
                        <lrf />
                      </cos>
                      <sin>
                        <pi />
                      </sin>
                    </mul>
                  </cos>
                  <add>
                    <cos>
                      <lrf />
                    </cos>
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
                            <cos>
                              <lrf />
                            </cos>
                          </div>
                        </sin>
                        <cos>
                          <const value="1.598750241797609" />
                        </cos>
                      </sub>
                    </div>
                  </add>
                </div>
              </mul>
            </sub>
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
                    <add>
                      <cos>
                        <const value="0.9026762387436846" />
                      </cos>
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
              </cos>
            </sub>
          </cos>
          <mul>
            <lrf />
            <sub>
              <cos>
                <segment_id />
              </cos>
              <sin>
                <mul>
                  <sub>
                    <sub>
                      <adf />
                      <lrf />
                    </sub>
                    <sin>
                      <pi />
                    </sin>
                  </sub>
                  <sin>
                    <sin>
                      <div>
                        <add>
                          <add>
                            <time />
                            <segment_id />
                          </add>
                          <cos>
                            <const value="0.9026762387436846" />
                          </cos>
                        </add>
                        <sin>
                          <sin>
                            <add>
                              <add>
                                <time />
                                <segment_id />
                              </add>
                              <sin>
                                <cos>
                                  <time />
                                </cos>
                              </sin>
                            </add>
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
  <entry stage="2" rank="8" fitness="79.48467813755624" generation="4" index="8" scene="corridor" terrain="rough" map_seed="825924514370270971" trial_seeds="1614182499386348235">
    <genome version="2">
      <lrf orientation="2" range="146" threshold="248" />
      <horizontal>
        <sub>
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
                  <cos>
                    <const value="1.598750241797609" />
                  </cos>
                </div>
              </sin>
              <div>
                <sin>
                  <sin>
                    <segment_id />
                  </sin>
                </sin>
                <cos>
                  <const value="1.598750241797609" />
                </cos>
              </div>
            </sub>
          </div>
          <mul>
            <lrf />
            <div>
              <sin>
                <const value="0.6571425456583861" />
              </sin>
              <cos>
                <const value="1.598750241797609" />
              </cos>
            </div>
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
              <segment_id />
              <sin>
                <div>
                  <sub>
                    <sub>
                      <lrf />
                      <const value="0.19521122409510228" />
                    </sub>
                    <sin>
                      <segment_id />
                    </sin>
                  </sub>
                  <sin>
                    <sin>
                      <div>
                        <div>
                          <sub>
                            <adf />
                            <lrf />
                          </sub>
                          <sin>
                            <time />
                          </sin>
                        </div>
                        <sin>
                          <sin>
                            <add>
                              <mul>
                                <sub>
                                  <pi />
                                  <adf />
                                </sub>
                                <sin>
                                  <adf />
                                </sin>
                              </mul>
                              <sin>
                                <cos>
                                  <const value="1.9763622113550148" />
                                </cos>
                              </sin>
                            </add>
                          </sin>
                        </sin>
                      </div>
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
  <entry stage="2" rank="9" fitness="79.45824603177755" generation="5" index="14" scene="corridor" terrain="rough" map_seed="2762778504975898701" trial_seeds="14691576150735388894">
    <genome version="2">
      <lrf orientation="182" range="183" threshold="70" />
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
            <mul>
              <cos>
                <pi />
              </cos>
              <add>
                <cos>
                  <segment_id />
                </cos>
                <div>
                  <cos>
                    <cos>
                      <time />
                    </cos>
                  </cos>
                  <mul>
                    <cos>
                      <const value="1.2993099647865975" />
                    </cos>
                    <sin>
                      <lrf />
                    </sin>
                  </mul>
                </div>
              </add>
            </mul>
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
                    <add>
                      <sub>
                        <pi />
                        <lrf />
                      </sub>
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
            </sub>
          </cos>
          <mul>
            <lrf />
            <sub>
              <sin>
                <time />
              </sin>
              <sin>
                <div>
                  <mul>
                    <sub>
                      <adf />
                      <lrf />
                    </sub>
                    <pi />
                  </mul>
                  <sin>
                    <sin>
                      <mul>
                        <div>
                          <div>
                            <pi />
                            <lrf />
                          </div>
                          <sin>
                            <segment_id />
                          </sin>
                        </div>
                        <sin>
                          <sin>
                            <mul>
                              <mul>
                                <div>
                                  <lrf />
                                  <adf />
                                </div>
                                <sin>
                                  <adf />
                                </sin>
                              </mul>
                              <sin>
                                <div>
                                  <const value="0.4525087832750907" />
                                  <pi />
                                </div>
                              </sin>
                            </mul>
                          </sin>
                        </sin>
                      </mul>
                    </sin>
                  </sin>
                </div>
              </sin>
            </sub>
          </mul>
        </sub>
      </vertical>
    </genome>
  </entry>
</hall_of_fame>
