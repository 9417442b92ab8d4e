<?xml version="1.0" encoding="UTF-8"?>
<hall_of_fame version="1" size="10" aggregate="mean">
  <entry stage="2" rank="0" fitness="107.46268846423256" generation="7" index="19" scene="corridor" terrain="rough" map_seed="6790460948723377712" trial_seeds="4110664218017014499">
    <genome version="2">
      <lrf orientation="37" range="225" threshold="213" />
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
                  <sin>
                    <const value="0.6571425456583861" />
                  </sin>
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
            <mul>
              <segment_id />
              <add>
                <cos>
                  <segment_id />
                </cos>
                <add>
                  <cos>
                    <sub>
                      <cos>
                        <segment_id />
                      </cos>
                      <sin>
                        <segment_id />
                      </sin>
                    </sub>
                  </cos>
                  <sin>
                    <segment_id />
                  </sin>
                </add>
              </add>
            </mul>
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
                          <sin>
                            <sin>
                              <add>
                                <div>
                                  <sub>
                                    <adf />
                                    <segment_id />
                                  </sub>
                                  <sin>
                                    <segment_id />
                                  </sin>
                                </div>
                                <sin>
                                  <cos>
                                    <segment_id />
                                  </cos>
                                </sin>
                              </add>
                            </sin>
                          </sin>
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
              <div>
                <pi />
                <pi />
              </div>
              <sin>
                <mul>
                  <div>
                    <sub>
                      <pi />
                      <const value="1.0833258704851332" />
                    </sub>
                    <sin>
                      <segment_id />
                    </sin>
                  </div>
                  <add>
                    <add>
                      <time />
                      <time />
                    </add>
                    <cos>
                      <const value="0.9026762387436846" />
                    </cos>
                  </add>
                </mul>
              </sin>
            </sub>
          </mul>
        </add>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="1" fitness="90.23138811846316" generation="12" index="32" scene="corridor" terrain="rough" map_seed="1263685569429566705" trial_seeds="17388973540748801922">
    <genome version="2">
      <lrf orientation="37" range="225" threshold="213" />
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
                  <sin>
                    <const value="0.6571425456583861" />
                  </sin>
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
            <mul>
              <segment_id />
              <add>
                <cos>
                  <segment_id />
                </cos>
                <add>
                  <cos>
                    <sub>
                      <cos>
                        <segment_id />
                      </cos>
                      <sin>
                        <segment_id />
                      </sin>
                    </sub>
                  </cos>
                  <sin>
                    <sin>
                      <segment_id />
                    </sin>
                  </sin>
                </add>
              </add>
            </mul>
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
                          <sin>
                            <sin>
                              <add>
                                <div>
                                  <sub>
                                    <adf />
                                    <segment_id />
                                  </sub>
                                  <sin>
                                    <segment_id />
                                  </sin>
                                </div>
                                <sin>
                                  <cos>
                                    <segment_id />
                                  </cos>
                                </sin>
                              </add>
                            </sin>
                          </sin>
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
              <div>
                <pi />
                <pi />
              </div>
              <sin>
                <mul>
                  <div>
                    <sub>
                      <pi />
                      <const value="1.0833258704851332" />
                    </sub>
                    <sin>
                      <segment_id />
                    </sin>
                  </div>
                  <add>
                    <add>
                      <time />
                      <time />
                    </add>
                    <cos>
                      <const value="0.9026762387436846" />
                    </cos>
                  </add>
                </mul>
              </sin>
            </sub>
          </mul>
        </add>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="2" fitness="90.09837383559797" generation="12" index="14" scene="corridor" terrain="rough" map_seed="1263685569429566705" trial_seeds="17388973540748801922">
    <genome version="2">
      <lrf orientation="37" range="225" threshold="213" />
      <horizontal>
        <add>
          <div>
            <sin>
              <time />
            </sin>
            <sub>
              <sin>
                <div>
                  <cos>
                    <lrf />
                  </cos>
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
            <mul>
              <segment_id />
              <add>
                <cos>
                  <segment_id />
                </cos>
                <add>
                  <cos>
                    <sub>
                      <cos>
                        <segment_id />
                      </cos>
                      <sin>
                        <segment_id />
                      </sin>
                    </sub>
                  </cos>
                  <mul>
                    <cos>
                      <div>
                        <sin>
                          <const value="0.6571425456583861" />
                        </sin>
                        <sin>
                          <const value="0.6571425456583861" />
                        </sin>
                      </div>
                    </cos>
                    <sub>
                      <cos>
                        <segment_id />
                      </cos>
                      <sin>
                        <segment_id />
                      </sin>
                    </sub>
                  </mul>
                </add>
              </add>
            </mul>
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
                            <pi />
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
            <cos>
              <const value="0.9026762387436846" />
            </cos>
          </mul>
        </add>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="3" fitness="90.03345285209595" generation="9" index="1" scene="corridor" terrain="rough" map_seed="832594381140411700" trial_seeds="14616430074682024486">
    <genome version="2">
      <lrf orientation="37" range="225" threshold="213" />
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
                  <sin>
                    <const value="0.6571425456583861" />
                  </sin>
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
            <mul>
              <segment_id />
              <add>
                <cos>
                  <segment_id />
                </cos>
                <add>
                  <cos>
                    <sub>
                      <cos>
                        <segment_id />
                      </cos>
                      <sin>
                        <segment_id />
                      </sin>
                    </sub>
                  </cos>
                  <sin>
                    <segment_id />
                  </sin>
                </add>
              </add>
            </mul>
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
                          <sin>
                            <sin>
                              <add>
                                <div>
                                  <sub>
                                    <adf />
                                    <segment_id />
                                  </sub>
                                  <sin>
                                    <segment_id />
                                  </sin>
                                </div>
                                <sin>
                                  <cos>
                                    <segment_id />
                                  </cos>
                                </sin>
                              </add>
                            </sin>
                          </sin>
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
              <div>
                <pi />
                <pi />
              </div>
              <sin>
                <mul>
                  <div>
                    <sub>
                      <pi />
                      <const value="1.0833258704851332" />
                    </sub>
                    <sin>
                      <segment_id />
                    </sin>
                  </div>
                  <sin>
                    <sin>
                      <sin>
                        <sin>
                          <mul>
                            <div>
                              <div>
                                <pi />
                                <time />
                              </div>
                              <sin>
                                <pi />
                              </sin>
                            </div>
                            <sin>
                              <sin>
                                <div>
                                  <sub>
                                    <mul>
                                      <pi />
                                      <lrf />
                                    </mul>
                                    <sin>
                                      <lrf />
                                    </sin>
                                  </sub>
                                  <sin>
                                    <cos>
                                      <mul>
                                        <pi />
                                        <time />
                                      </mul>
                                    </cos>
                                  </sin>
                                </div>
                              </sin>
                            </sin>
                          </mul>
                        </sin>
                      </sin>
                    </sin>
                  </sin>
                </mul>
              </sin>
            </sub>
          </mul>
        </add>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="4" fitness="87.80077160821372" generation="11" index="49" scene="corridor" terrain="rough" map_seed="24561004404456445" trial_seeds="18295838793315012342">
    <genome version="2">
      <lrf orientation="37" range="225" threshold="213" />
      <horizontal>
        <add>
          <div>
            <sin>
              <time />
            </sin>
            <sub>
              <sin>
                <div>
                  <cos>
                    <lrf />
                  </cos>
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
            <mul>
              <segment_id />
              <add>
                <cos>
                  <const value="1.598750241797609" />
                </cos>
                <add>
                  <cos>
                    <sub>
                      <cos>
                        <segment_id />
                      </cos>
                      <sin>
                        <segment_id />
                      </sin>
                    </sub>
                  </cos>
                  <mul>
                    <cos>
                      <div>
                        <sin>
                          <const value="0.6571425456583861" />
                        </sin>
                        <sin>
                          <const value="0.6571425456583861" />
                        </sin>
                      </div>
                    </cos>
                    <sin>
                      <pi />
                    </sin>
                  </mul>
                </add>
              </add>
            </mul>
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
                  <div>
                    <sub>
                      <mul>
                        <lrf />
                        <adf />
                      </mul>
                      <sin>
                        <time />
                      </sin>
                    </sub>
                    <sin>
                      <sin>
                        <div>
                          <sub>
                            <mul>
                              <const value="0.17346206124005215" />
                              <pi />
                            </mul>
                            <sin>
                              <segment_id />
                            </sin>
                          </sub>
                          <sin>
                            <cos>
                              <lrf />
                            </cos>
                          </sin>
                        </div>
                      </sin>
                    </sin>
                  </div>
                </cos>
              </cos>
            </sub>
          </cos>
          <mul>
            <lrf />
            <sub>
              <div>
                <pi />
                <pi />
              </div>
              <sin>
                <div>
                  <mul>
                    <const value="0.25919006082501506" />
                    <pi />
                  </mul>
                  <sin>
                    <adf />
                  </sin>
                </div>
              </sin>
            </sub>
          </mul>
        </add>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="5" fitness="84.18383962328079" generation="17" index="15" scene="corridor" terrain="rough" map_seed="8443792940114451572" trial_seeds="2787280125176301445">
    <genome version="2">
      <lrf orientation="37" range="225" threshold="173" />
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
                  <sin>
                    <const value="0.6571425456583861" />
                  </sin>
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
            <mul>
              <segment_id />
              <add>
                <cos>
                  <segment_id />
                </cos>
                <sin>
                  <div>
                    <sin>
                      <const value="0.6571425456583861" />
                    </sin>
                    <sin>
                      <const value="0.6571425456583861" />
                    </sin>
                  </div>
                </sin>
              </add>
            </mul>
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
                    <add>
                      <cos>
                        <sub>
                          <add>
                            <div>
                              <pi />
                              <pi />
                            </div>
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
                          <sin>
                            <sin>
                              <add>
                                <div>
                                  <sub>
                                    <adf />
                                    <segment_id />
                                  </sub>
                                  <sin>
                                    <segment_id />
                                  </sin>
                                </div>
                                <sin>
                                  <cos>
                                    <segment_id />
                                  </cos>
                                </sin>
                              </add>
                            </sin>
                          </sin>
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
              <div>
                <pi />
                <pi />
              </div>
              <sin>
                <mul>
                  <div>
                    <sub>
                      <pi />
                      <const value="1.0833258704851332" />
                    </sub>
                    <sin>
                      <segment_id />
                    </sin>
                  </div>
                  <add>
                    <add>
                      <time />
                      <time />
                    </add>
                    <cos>
                      <const value="0.9026762387436846" />
                    </cos>
                  </add>
                </mul>
              </sin>
            </sub>
          </mul>
        </add>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="6" fitness="84.02788447198401" generation="17" index="8" scene="corridor" terrain="rough" map_seed="8443792940114451572" trial_seeds="2787280125176301445">
    <genome version="2">
      <lrf orientation="37" range="225" threshold="213" />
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
                  <sin>
                    <const value="0.6571425456583861" />
                  </sin>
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
            <mul>
              <segment_id />
              <add>
                <cos>
                  <segment_id />
                </cos>
                <sin>
                  <div>
                    <sin>
                      <const value="0.6571425456583861" />
                    </sin>
                    <sin>
                      <const value="0.6571425456583861" />
                    </sin>
                  </div>
                </sin>
              </add>
            </mul>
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
                          <sin>
                            <sin>
                              <sub>
                                <cos>
                                  <div>
                                    <pi />
                                    <pi />
                                  </div>
                                </cos>
                                <cos>
                                  <sin>
                                    <pi />
                                  </sin>
                                </cos>
                              </sub>
                            </sin>
                          </sin>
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
              <div>
                <pi />
                <pi />
              </div>
              <sin>
                <mul>
                  <div>
                    <sub>
                      <pi />
                      <const value="1.0833258704851332" />
                    </sub>
                    <sin>
                      <segment_id />
                    </sin>
                  </div>
                  <add>
                    <add>
                      <time />
                      <time />
                    </add>
                    <cos>
                      <const value="0.9026762387436846" />
                    </cos>
                  </add>
                </mul>
              </sin>
            </sub>
          </mul>
        </add>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="7" fitness="83.8751897187813" generation="12" index="39" scene="corridor" terrain="rough" map_seed="1263685569429566705" trial_seeds="17388973540748801922">
    <genome version="2">
      <lrf orientation="37" range="243" threshold="173" />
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
                    <sin>
                      <div>
                        <cos>
                          <lrf />
                        </cos>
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
              <segment_id />
              <add>
                <cos>
                  <segment_id />
                </cos>
                <add>
                  <cos>
                    <sub>
                      <cos>
                        <segment_id />
                      </cos>
                      <sin>
                        <segment_id />
                      </sin>
                    </sub>
                  </cos>
                  <sin>
                    <segment_id />
                  </sin>
                </add>
              </add>
            </mul>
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
                          <sin>
                            <sin>
                              <add>
                                <div>
                                  <sub>
                                    <adf />
                                    <segment_id />
                                  </sub>
                                  <sin>
                                    <segment_id />
                                  </sin>
                                </div>
                                <sin>
                                  <cos>
                                    <segment_id />
                                  </cos>
                                </sin>
                              </add>
                            </sin>
                          </sin>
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
              <div>
                <pi />
                <pi />
              </div>
              <sin>
                <mul>
                  <div>
                    <sub>
                      <pi />
                      <const value="1.0833258704851332" />
                    </sub>
                    <sin>
                      <segment_id />
                    </sin>
                  </div>
                  <sin>
                    <sin>
                      <sin>
                        <sin>
                          <mul>
                            <div>
                              <div>
                                <pi />
                                <time />
                              </div>
                              <sin>
                                <pi />
                              </sin>
                            </div>
                            <sin>
                              <sin>
                                <div>
                                  <sub>
                                    <mul>
                                      <pi />
                                      <lrf />
                                    </mul>
                                    <sin>
                                      <lrf />
                                    </sin>
                                  </sub>
                                  <sin>
                                    <cos>
                                      <mul>
                                        <pi />
                                        <time />
                                      </mul>
                                    </cos>
                                  </sin>
                                </div>
                              </sin>
                            </sin>
                          </mul>
                        </sin>
                      </sin>
                    </sin>
                  </sin>
                </mul>
              </sin>
            </sub>
          </mul>
        </add>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="8" fitness="83.82518435782993" generation="16" index="43" scene="corridor" terrain="rough" map_seed="5519256663686245474" trial_seeds="7234146363234770257">
    <genome version="2">
      <lrf orientation="37" range="225" threshold="173" />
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
                  <sin>
                    <const value="0.6571425456583861" />
                  </sin>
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
            <mul>
              <segment_id />
              <add>
                <cos>
                  <segment_id />
                </cos>
                <sin>
                  <div>
                    <sin>
                      <const value="0.6571425456583861" />
                    </sin>
                    <sin>
                      <const value="0.6571425456583861" />
                    </sin>
                  </div>
                </sin>
              </add>
            </mul>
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
                          <sin>
                            <sin>
                              <add>
                                <div>
                                  <sub>
                                    <adf />
                                    <segment_id />
                                  </sub>
                                  <sin>
                                    <segment_id />
                                  </sin>
                                </div>
                                <sin>
                                  <cos>
                                    <segment_id />
                                  </cos>
                                </sin>
                              </add>
                            </sin>
                          </sin>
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
              <div>
                <pi />
                <pi />
              </div>
              <sin>
                <mul>
                  <div>
                    <sub>
                      <pi />
                      <const value="1.0833258704851332" />
                    </sub>
                    <sin>
                      <segment_id />
                    </sin>
                  </div>
                  <add>
                    <add>
                      <time />
                      <time />
                    </add>
                    <cos>
                      <const value="0.9026762387436846" />
                    </cos>
                  </add>
                </mul>
              </sin>
            </sub>
          </mul>
        </add>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="9" fitness="83.79301219663687" generation="16" index="45" scene="corridor" terrain="rough" map_seed="5519256663686245474" trial_seeds="7234146363234770257">
    <genome version="2">
      <lrf orientation="37" range="225" threshold="213" />
      <horizontal>
        <add>
          <div>
            <sin>
              <time />
            </sin>
            <sub>
              <sin>
                <div>
                  <cos>
                    <lrf />
                  </cos>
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
            <mul>
              <segment_id />
              <add>
                <cos>
                  <segment_id />
                </cos>
                <add>
                  <cos>
                    <sub>
                      <add>
                        <cos>
                          <time />
                        </cos>
                        <mul>
                          <cos>
                            <lrf />
                          </cos>
                          <add>
                            <cos>
                              <segment_id />
                            </cos>
                            <add>
                              <cos>
                                <sub>
                                  <cos>
                                    <segment_id />
                                  </cos>
                                  <sin>
                                    <segment_id />
                                  </sin>
                                </sub>
                              </cos>
                              <mul>
                                <cos>
                                  <div>
                                    <sin>
                                      <const value="0.6571425456583861" />
                                    </sin>
                                    <sin>
                                      <const value="0.6571425456583861" />
                                    </sin>
                                  </div>
                                </cos>
                                <sin>
                                  <pi />
                                </sin>
                              </mul>
                            </add>
                          </add>
                        </mul>
                      </add>
                      <sin>
                        <segment_id />
                      </sin>
                    </sub>
                  </cos>
                  <mul>
                    <cos>
                      <lrf />
                    </cos>
                    <sin>
                      <pi />
                    </sin>
                  </mul>
                </add>
              </add>
            </mul>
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
              <div>
                <pi />
                <pi />
              </div>
              <sin>
                <mul>
                  <div>
                    <sub>
                      <pi />
                      <const value="1.0833258704851332" />
                    </sub>
                    <sin>
                      <segment_id />
                    </sin>
                  </div>
                  <sin>
                    <sin>
                      <div>
                        <sub>
                          <mul>
                            <lrf />
                            <adf />
                          </mul>
                          <sin>
                            <time />
                          </sin>
                        </sub>
                        <sin>
                          <sin>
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
                                            <add>
                                              <time />
                                              <segment_id />
                                            </add>
                                            <segment_id />
                                          </add>
                                          <cos>
                                            <const value="0.9026762387436846" />
                                          </cos>
                                        </add>
                                        <cos>
                                          <cos>
                                            <mul>
                                              <const value="0.25919006082501506" />
                                              <pi />
                                            </mul>
                                          </cos>
                                        </cos>
                                      </sub>
                                    </cos>
                                  </cos>
                                </sub>
                              </cos>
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
                                              <add>
                                                <add>
                                                  <time />
                                                  <segment_id />
                                                </add>
                                                <cos>
                                                  <const value="0.9026762387436846" />
                                                </cos>
                                              </add>
                                            </add>
                                            <cos>
                                              <const value="0.9026762387436846" />
                                            </cos>
                                          </add>
                                          <sin>
                                            <sin>
                                              <add>
                                                <div>
                                                  <sub>
                                                    <adf />
                                                    <segment_id />
                                                  </sub>
                                                  <sin>
                                                    <segment_id />
                                                  </sin>
                                                </div>
                                                <sin>
                                                  <cos>
                                                    <segment_id />
                                                  </cos>
                                                </sin>
                                              </add>
                                            </sin>
                                          </sin>
                                        </sub>
                                      </cos>
                                    </cos>
                                  </sub>
                                </cos>
                              </cos>
                            </sub>
                          </sin>
                        </sin>
                      </div>
                    </sin>
                  </sin>
                </mul>
              </sin>
            </sub>
          </mul>
        </add>
      </vertical>
    </genome>
  </entry>
</hall_of_fame>
