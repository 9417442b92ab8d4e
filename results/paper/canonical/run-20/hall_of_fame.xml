<?xml version="1.0" encoding="UTF-8"?>
<hall_of_fame version="1" size="10" aggregate="mean">
  <entry stage="2" rank="0" fitness="120" generation="72" index="147" scene="corridor" terrain="rough" map_seed="38377778836336486" trial_seeds="10734184539831329404">
    <genome version="2">
      <lrf orientation="102" range="230" threshold="161" />
      <horizontal>
        <cos>
          <add>
            <mul>
              <const value="0.09174102417973984" />
              <cos>
                <add>
                  <add>
                    <sub>
                      <lrf />
                      <sub>
                        <sin>
                          <lrf />
                        </sin>
                        <div>
                          <sin>
                            <pi />
                          </sin>
                          <add>
                            <div>
                              <sin>
                                <mul>
                                  <sin>
                                    <lrf />
                                  </sin>
                                  <add>
                                    <segment_id />
                                    <lrf />
                                  </add>
                                </mul>
                              </sin>
                              <sub>
                                <time />
                                <pi />
                              </sub>
                            </div>
                            <sub>
                              <lrf />
                              <sub>
                                <pi />
                                <segment_id />
                              </sub>
                            </sub>
                          </add>
                        </div>
                      </sub>
                    </sub>
                    <add>
                      <cos>
                        <add>
                          <div>
                            <sin>
                              <pi />
                            </sin>
                            <sin>
                              <lrf />
                            </sin>
                          </div>
                          <add>
                            <sub>
                              <sub>
                                <pi />
                                <sub>
                                  <pi />
                                  <segment_id />
                                </sub>
                              </sub>
                              <sub>
                                <time />
                                <pi />
                              </sub>
                            </sub>
                            <sub>
                              <sub>
                                <pi />
                                <segment_id />
                              </sub>
                              <sub>
                                <time />
                                <pi />
                              </sub>
                            </sub>
                          </add>
                        </add>
                      </cos>
                      <sub>
                        <sub>
                          <pi />
                          <segment_id />
                        </sub>
                        <sub>
                          <time />
                          <pi />
                        </sub>
                      </sub>
                    </add>
                  </add>
                  <sub>
                    <sub>
                      <pi />
                      <segment_id />
                    </sub>
                    <sub>
                      <time />
                      <pi />
                    </sub>
                  </sub>
                </add>
              </cos>
            </mul>
            <add>
              <sub>
                <sub>
                  <pi />
                  <segment_id />
                </sub>
                <sub>
                  <time />
                  <pi />
                </sub>
              </sub>
              <pi />
            </add>
          </add>
        </cos>
      </horizontal>
      <vertical>
        <sin>
          <cos>
            <add>
              <segment_id />
              <time />
            </add>
          </cos>
        </sin>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="1" fitness="104.20973731726048" generation="49" index="18" scene="corridor" terrain="rough" map_seed="7746375788588834273" trial_seeds="11516473350480470999">
    <genome version="2">
      <lrf orientation="102" range="230" threshold="161" />
      <horizontal>
        <cos>
          <add>
            <add>
              <div>
                <sin>
                  <pi />
                </sin>
                <add>
                  <div>
                    <sin>
                      <mul>
                        <sub>
                          <time />
                          <pi />
                        </sub>
                        <add>
                          <segment_id />
                          <lrf />
                        </add>
                      </mul>
                    </sin>
                    <cos>
                      <mul>
                        <const value="0.09174102417973984" />
                        <segment_id />
                      </mul>
                    </cos>
                  </div>
                  <sub>
                    <lrf />
                    <sin>
                      <sin>
                        <pi />
                      </sin>
                    </sin>
                  </sub>
                </add>
              </div>
              <sub>
                <sub>
                  <pi />
                  <segment_id />
                </sub>
                <sub>
                  <time />
                  <pi />
                </sub>
              </sub>
            </add>
            <div>
              <sin>
                <pi />
              </sin>
              <mul>
                <const value="1.241547829551204" />
                <const value="1.569245503528631" />
              </mul>
            </div>
          </add>
        </cos>
      </horizontal>
      <vertical>
        <cos>
          <add>
            <segment_id />
            <time />
          </add>
        </cos>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="2" fitness="103.7799724494557" generation="59" index="146" scene="corridor" terrain="rough" map_seed="4435175533284623616" trial_seeds="13356977026582411801">
    <genome version="2">
      <lrf orientation="204" range="230" threshold="161" />
      <horizontal>
        <cos>
          <add>
            <add>
              <div>
                <sin>
                  <pi />
                </sin>
                <add>
                  <div>
                    <add>
                      <add>
                        <div>
                          <div>
                            <sin>
                              <pi />
                            </sin>
                            <mul>
                              <const value="1.241547829551204" />
                              <const value="1.569245503528631" />
                            </mul>
                          </div>
                          <sub>
                            <sub>
                              <pi />
                              <segment_id />
                            </sub>
                            <sub>
                              <time />
                              <pi />
                            </sub>
                          </sub>
                        </div>
                        <sub>
                          <sub>
                            <pi />
                            <segment_id />
                          </sub>
                          <sub>
                            <sub>
                              <time />
                              <pi />
                            </sub>
                            <pi />
                          </sub>
                        </sub>
                      </add>
                      <sub>
                        <cos>
                          <add>
                            <add>
                              <div>
                                <sin>
                                  <pi />
                                </sin>
                                <sub>
                                  <time />
                                  <pi />
                                </sub>
                              </div>
                              <sub>
                                <sub>
                                  <pi />
                                  <segment_id />
                                </sub>
                                <sub>
                                  <time />
                                  <pi />
                                </sub>
                              </sub>
                            </add>
                            <sub>
                              <cos>
                                <add>
                                  <mul>
                                    <const value="0.09174102417973984" />
                                    <segment_id />
                                  </mul>
                                  <add>
                                    <sub>
                                      <sub>
                                        <pi />
                                        <segment_id />
                                      </sub>
                                      <sub>
                                        <time />
                                        <pi />
                                      </sub>
                                    </sub>
                                    <sub>
                                      <sub>
                                        <pi />
                                        <segment_id />
                                      </sub>
                                      <sub>
                                        <time />
                                        <pi />
                                      </sub>
                                    </sub>
                                  </add>
                                </add>
                              </cos>
                              <sub>
                                <time />
                                <pi />
                              </sub>
                            </sub>
                          </add>
                        </cos>
                        <sub>
                          <time />
                          <pi />
                        </sub>
                      </sub>
                    </add>
                    <cos>
                      <const value="0.32234877117256744" />
                    </cos>
                  </div>
                  <sub>
                    <lrf />
                    <sub>
                      <sub>
                        <pi />
                        <segment_id />
                      </sub>
                      <div>
                        <sin>
                          <pi />
                        </sin>
                        <add>
                          <div>
                            <sin>
                              <mul>
                                <sub>
                                  <add>
                                    <div>
                                      <sin>
                                        <pi />
                                      </sin>
                                      <sin>
                                        <lrf />
                                      </sin>
                                    </div>
                                    <sub>
                                      <sub>
                                        <pi />
                                        <segment_id />
                                      </sub>
                                      <sub>
                                        <time />
                                        <pi />
                                      </sub>
                                    </sub>
                                  </add>
                                  <sin>
                                    <pi />
                                  </sin>
                                </sub>
                                <add>
                                  <segment_id />
                                  <lrf />
                                </add>
                              </mul>
                            </sin>
                            <cos>
                              <const value="0.32234877117256744" />
                            </cos>
                          </div>
                          <sub>
                            <lrf />
                            <sin>
                              <sin>
                                <pi />
                              </sin>
                            </sin>
                          </sub>
                        </add>
                      </div>
                    </sub>
                  </sub>
                </add>
              </div>
              <sub>
                <sub>
                  <pi />
                  <segment_id />
                </sub>
                <sub>
                  <time />
                  <pi />
                </sub>
              </sub>
            </add>
            <sub>
              <sub>
                <pi />
                <segment_id />
              </sub>
              <sub>
                <time />
                <pi />
              </sub>
            </sub>
          </add>
        </cos>
      </horizontal>
      <vertical>
        <sin>
          <cos>
            <add>
              <segment_id />
              <time />
            </add>
          </cos>
        </sin>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="3" fitness="101.99995956334095" generation="67" index="170" scene="corridor" terrain="rough" map_seed="3837251985338196998" trial_seeds="3252236091013567997">
    <genome version="2">
      <lrf orientation="102" range="230" threshold="58" />
      <horizontal>
        <cos>
          <add>
            <mul>
              <const value="0.09174102417973984" />
              <cos>
                <add>
                  <add>
                    <sub>
                      <lrf />
                      <sub>
                        <sin>
                          <lrf />
                        </sin>
                        <div>
                          <sin>
                            <pi />
                          </sin>
                          <add>
                            <div>
                              <sin>
                                <mul>
                                  <sin>
                                    <lrf />
                                  </sin>
                                  <add>
                                    <segment_id />
                                    <lrf />
                                  </add>
                                </mul>
                              </sin>
                              <sub>
                                <time />
                                <pi />
                              </sub>
                            </div>
                            <sub>
                              <lrf />
                              <sin>
                                <sin>
                                  <pi />
                                </sin>
                              </sin>
                            </sub>
                          </add>
                        </div>
                      </sub>
                    </sub>
                    <add>
                      <cos>
                        <add>
                          <mul>
                            <const value="0.09174102417973984" />
                            <segment_id />
                          </mul>
                          <add>
                            <sub>
                              <sub>
                                <pi />
                                <sub>
                                  <pi />
                                  <segment_id />
                                </sub>
                              </sub>
                              <sub>
                                <time />
                                <pi />
                              </sub>
                            </sub>
                            <sub>
                              <sub>
                                <pi />
                                <segment_id />
                              </sub>
                              <sub>
                                <time />
                                <pi />
                              </sub>
                            </sub>
                          </add>
                        </add>
                      </cos>
                      <sub>
                        <sub>
                          <pi />
                          <segment_id />
                        </sub>
                        <sub>
                          <time />
                          <pi />
                        </sub>
                      </sub>
                    </add>
                  </add>
                  <sub>
                    <sub>
                      <pi />
                      <segment_id />
                    </sub>
                    <sub>
                      <time />
                      <pi />
                    </sub>
                  </sub>
                </add>
              </cos>
            </mul>
            <add>
              <sub>
                <sub>
                  <pi />
                  <segment_id />
                </sub>
                <sub>
                  <time />
                  <pi />
                </sub>
              </sub>
              <pi />
            </add>
          </add>
        </cos>
      </horizontal>
      <vertical>
        <sin>
          <cos>
            <add>
              <segment_id />
              <time />
            </add>
          </cos>
        </sin>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="4" fitness="100.36050117060866" generation="65" index="124" scene="corridor" terrain="rough" map_seed="2071198232596247188" trial_seeds="10850263773402744083">
    <genome version="2">
      <lrf orientation="102" range="230" threshold="58" />
      <horizontal>
        <cos>
          <add>
            <mul>
              <const value="0.09174102417973984" />
              <cos>
                <add>
                  <add>
                    <sub>
                      <sub>
                        <pi />
                        <segment_id />
                      </sub>
                      <sub>
                        <time />
                        <pi />
                      </sub>
                    </sub>
                    <add>
                      <cos>
                        <add>
                          <mul>
                            <const value="0.09174102417973984" />
                            <segment_id />
                          </mul>
                          <add>
                            <sub>
                              <sub>
                                <pi />
                                <sub>
                                  <time />
                                  <pi />
                                </sub>
                              </sub>
                              <sub>
                                <lrf />
                                <sin>
                                  <sin>
                                    <pi />
                                  </sin>
                                </sin>
                              </sub>
                            </sub>
                            <sub>
                              <sub>
                                <pi />
                                <segment_id />
                              </sub>
                              <sub>
                                <time />
                                <pi />
                              </sub>
                            </sub>
                          </add>
                        </add>
                      </cos>
                      <sub>
                        <sub>
                          <pi />
                          <segment_id />
                        </sub>
                        <sub>
                          <time />
                          <pi />
                        </sub>
                      </sub>
                    </add>
                  </add>
                  <sub>
                    <sub>
                      <pi />
                      <segment_id />
                    </sub>
                    <sub>
                      <time />
                      <pi />
                    </sub>
                  </sub>
                </add>
              </cos>
            </mul>
            <add>
              <sub>
                <sub>
                  <pi />
                  <segment_id />
                </sub>
                <sub>
                  <time />
                  <pi />
                </sub>
              </sub>
              <pi />
            </add>
          </add>
        </cos>
      </horizontal>
      <vertical>
        <sin>
          <sub>
            <pi />
            <adf />
          </sub>
        </sin>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="5" fitness="100.31094034153456" generation="72" index="131" scene="corridor" terrain="rough" map_seed="38377778836336486" trial_seeds="10734184539831329404">
    <genome version="2">
      <lrf orientation="102" range="23" threshold="58" />
      <horizontal>
        <cos>
          <add>
            <add>
              <div>
                <sin>
                  <pi />
                </sin>
                <sub>
                  <cos>
                    <add>
                      <mul>
                        <const value="0.09174102417973984" />
                        <segment_id />
                      </mul>
                      <add>
                        <sub>
                          <sub>
                            <pi />
                            <segment_id />
                          </sub>
                          <sub>
                            <time />
                            <pi />
                          </sub>
                        </sub>
                        <sub>
                          <sub>
                            <pi />
                            <segment_id />
                          </sub>
                          <sub>
                            <time />
                            <pi />
                          </sub>
                        </sub>
                      </add>
                    </add>
                  </cos>
                  <div>
                    <sin>
                      <pi />
                    </sin>
                    <add>
                      <div>
                        <sin>
                          <mul>
                            <sub>
                              <pi />
                              <sin>
                                <pi />
                              </sin>
                            </sub>
                            <add>
                              <segment_id />
                              <lrf />
                            </add>
                          </mul>
                        </sin>
                        <cos>
                          <const value="0.32234877117256744" />
                        </cos>
                      </div>
                      <sub>
                        <lrf />
                        <lrf />
                      </sub>
                    </add>
                  </div>
                </sub>
              </div>
              <add>
                <div>
                  <sin>
                    <pi />
                  </sin>
                  <sub>
                    <time />
                    <pi />
                  </sub>
                </div>
                <sub>
                  <time />
                  <sub>
                    <time />
                    <pi />
                  </sub>
                </sub>
              </add>
            </add>
            <sub>
              <sub>
                <pi />
                <segment_id />
              </sub>
              <sub>
                <time />
                <pi />
              </sub>
            </sub>
          </add>
        </cos>
      </horizontal>
      <vertical>
        <cos>
          <add>
            <segment_id />
            <time />
          </add>
        </cos>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="6" fitness="100.30873530657173" generation="53" index="120" scene="corridor" terrain="rough" map_seed="4363944442722850740" trial_seeds="2307689355936257908">
    <genome version="2">
      <lrf orientation="102" range="230" threshold="58" />
      <horizontal>
        <cos>
          <add>
            <mul>
              <const value="0.09174102417973984" />
              <cos>
                <add>
                  <add>
                    <sub>
                      <sub>
                        <pi />
                        <segment_id />
                      </sub>
                      <sub>
                        <time />
                        <pi />
                      </sub>
                    </sub>
                    <sub>
                      <sub>
                        <pi />
                        <segment_id />
                      </sub>
                      <sub>
                        <time />
                        <pi />
                      </sub>
                    </sub>
                  </add>
                  <sub>
                    <sub>
                      <pi />
                      <segment_id />
                    </sub>
                    <sub>
                      <time />
                      <pi />
                    </sub>
                  </sub>
                </add>
              </cos>
            </mul>
            <add>
              <sub>
                <sub>
                  <pi />
                  <segment_id />
                </sub>
                <sub>
                  <time />
                  <pi />
                </sub>
              </sub>
              <pi />
            </add>
          </add>
        </cos>
      </horizontal>
      <vertical>
        <sin>
          <cos>
            <add>
              <segment_id />
              <time />
            </add>
          </cos>
        </sin>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="7" fitness="98.78123269725926" generation="63" index="174" scene="corridor" terrain="rough" map_seed="1969476044504983167" trial_seeds="7739637735588184439">
    <genome version="2">
      <lrf orientation="204" range="23" threshold="58" />
      <horizontal>
        <cos>
          <add>
            <add>
              <div>
                <sin>
                  <pi />
                </sin>
                <add>
                  <div>
                    <add>
                      <add>
                        <div>
                          <div>
                            <sin>
                              <pi />
                            </sin>
                            <mul>
                              <const value="1.241547829551204" />
                              <const value="1.569245503528631" />
                            </mul>
                          </div>
                          <sub>
                            <add>
                              <div>
                                <sin>
                                  <pi />
                                </sin>
                                <sub>
                                  <sub>
                                    <pi />
                                    <segment_id />
                                  </sub>
                                  <sub>
                                    <time />
                                    <pi />
                                  </sub>
                                </sub>
                              </div>
                              <sub>
                                <sin>
                                  <div>
                                    <sub>
                                      <sub>
                                        <pi />
                                        <segment_id />
                                      </sub>
                                      <sub>
                                        <time />
                                        <pi />
                                      </sub>
                                    </sub>
                                    <mul>
                                      <const value="1.241547829551204" />
                                      <const value="1.569245503528631" />
                                    </mul>
                                  </div>
                                </sin>
                                <sub>
                                  <time />
                                  <pi />
                                </sub>
                              </sub>
                            </add>
                            <sub>
                              <time />
                              <pi />
                            </sub>
                          </sub>
                        </div>
                        <sub>
                          <sub>
                            <pi />
                            <segment_id />
                          </sub>
                          <sub>
                            <sub>
                              <time />
                              <pi />
                            </sub>
                            <pi />
                          </sub>
                        </sub>
                      </add>
                      <sub>
                        <cos>
                          <add>
                            <add>
                              <div>
                                <sin>
                                  <pi />
                                </sin>
                                <sub>
                                  <time />
                                  <pi />
                                </sub>
                              </div>
                              <sub>
                                <time />
                                <sub>
                                  <time />
                                  <pi />
                                </sub>
                              </sub>
                            </add>
                            <sub>
                              <cos>
                                <add>
                                  <mul>
                                    <const value="0.09174102417973984" />
                                    <segment_id />
                                  </mul>
                                  <add>
                                    <sub>
                                      <sub>
                                        <pi />
                                        <segment_id />
                                      </sub>
                                      <sub>
                                        <time />
                                        <pi />
                                      </sub>
                                    </sub>
                                    <sub>
                                      <sub>
                                        <pi />
                                        <segment_id />
                                      </sub>
                                      <sub>
                                        <time />
                                        <pi />
                                      </sub>
                                    </sub>
                                  </add>
                                </add>
                              </cos>
                              <sub>
                                <time />
                                <pi />
                              </sub>
                            </sub>
                          </add>
                        </cos>
                        <sub>
                          <time />
                          <pi />
                        </sub>
                      </sub>
                    </add>
                    <cos>
                      <const value="0.32234877117256744" />
                    </cos>
                  </div>
                  <sub>
                    <lrf />
                    <sub>
                      <sub>
                        <pi />
                        <segment_id />
                      </sub>
                      <div>
                        <sin>
                          <pi />
                        </sin>
                        <add>
                          <div>
                            <sin>
                              <mul>
                                <sub>
                                  <add>
                                    <div>
                                      <sin>
                                        <pi />
                                      </sin>
                                      <sin>
                                        <lrf />
                                      </sin>
                                    </div>
                                    <sub>
                                      <sub>
                                        <pi />
                                        <segment_id />
                                      </sub>
                                      <sub>
                                        <time />
                                        <pi />
                                      </sub>
                                    </sub>
                                  </add>
                                  <sin>
                                    <pi />
                                  </sin>
                                </sub>
                                <add>
                                  <segment_id />
                                  <lrf />
                                </add>
                              </mul>
                            </sin>
                            <cos>
                              <const value="0.32234877117256744" />
                            </cos>
                          </div>
                          <sub>
                            <lrf />
                            <sin>
                              <sin>
                                <pi />
                              </sin>
                            </sin>
                          </sub>
                        </add>
                      </div>
                    </sub>
                  </sub>
                </add>
              </div>
              <sub>
                <sub>
                  <pi />
                  <segment_id />
                </sub>
                <sub>
                  <time />
                  <pi />
                </sub>
              </sub>
            </add>
            <sub>
              <sub>
                <pi />
                <segment_id />
              </sub>
              <sub>
                <time />
                <pi />
              </sub>
            </sub>
          </add>
        </cos>
      </horizontal>
      <vertical>
        <cos>
          <add>
            <segment_id />
            <time />
          </add>
        </cos>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="8" fitness="98.78123269725926" generation="63" index="178" scene="corridor" terrain="rough" map_seed="1969476044504983167" trial_seeds="7739637735588184439">
    <genome version="2">
      <lrf orientation="204" range="23" threshold="58" />
      <horizontal>
        <cos>
          <add>
            <add>
              <div>
                <sin>
                  <pi />
                </sin>
                <add>
                  <div>
                    <add>
                      <add>
                        <div>
                          <div>
                            <sin>
                              <pi />
                            </sin>
                            <mul>
                              <const value="1.241547829551204" />
                              <const value="1.569245503528631" />
                            </mul>
                          </div>
                          <sub>
                            <sub>
                              <pi />
                              <segment_id />
                            </sub>
                            <sub>
                              <time />
                              <pi />
                            </sub>
                          </sub>
                        </div>
                        <sub>
                          <sub>
                            <pi />
                            <segment_id />
                          </sub>
                          <sub>
                            <sub>
                              <time />
                              <pi />
                            </sub>
                            <pi />
                          </sub>
                        </sub>
                      </add>
                      <sub>
                        <cos>
                          <add>
                            <add>
                              <div>
                                <sin>
                                  <pi />
                                </sin>
                                <sub>
                                  <time />
                                  <pi />
                                </sub>
                              </div>
                              <sub>
                                <time />
                                <sub>
                                  <time />
                                  <pi />
                                </sub>
                              </sub>
                            </add>
                            <sub>
                              <cos>
                                <add>
                                  <mul>
                                    <const value="0.09174102417973984" />
                                    <segment_id />
                                  </mul>
                                  <add>
                                    <sub>
                                      <sub>
                                        <pi />
                                        <segment_id />
                                      </sub>
                                      <sub>
                                        <time />
                                        <pi />
                                      </sub>
                                    </sub>
                                    <sub>
                                      <sub>
                                        <pi />
                                        <segment_id />
                                      </sub>
                                      <sub>
                                        <time />
                                        <pi />
                                      </sub>
                                    </sub>
                                  </add>
                                </add>
                              </cos>
                              <sub>
                                <time />
                                <pi />
                              </sub>
                            </sub>
                          </add>
                        </cos>
                        <sub>
                          <time />
                          <pi />
                        </sub>
                      </sub>
                    </add>
                    <cos>
                      <const value="0.32234877117256744" />
                    </cos>
                  </div>
                  <sub>
                    <lrf />
                    <sub>
                      <sub>
                        <pi />
                        <segment_id />
                      </sub>
                      <div>
                        <sin>
                          <pi />
                        </sin>
                        <add>
                          <div>
                            <sin>
                              <mul>
                                <sub>
                                  <add>
                                    <div>
                                      <sin>
                                        <pi />
                                      </sin>
                                      <sin>
                                        <lrf />
                                      </sin>
                                    </div>
                                    <sub>
                                      <sub>
                                        <cos>
                                          <add>
                                            <mul>
                                              <sub>
                                                <time />
                                                <pi />
                                              </sub>
                                              <sub>
                                                <sub>
                                                  <pi />
                                                  <segment_id />
                                                </sub>
                                                <sub>
                                                  <time />
                                                  <pi />
                                                </sub>
                                              </sub>
                                            </mul>
                                            <add>
                                              <sub>
                                                <sub>
                                                  <pi />
                                                  <segment_id />
                                                </sub>
                                                <sub>
                                                  <time />
                                                  <pi />
                                                </sub>
                                              </sub>
                                              <pi />
                                            </add>
                                          </add>
                                        </cos>
                                        <sub>
                                          <time />
                                          <pi />
                                        </sub>
                                      </sub>
                                      <sub>
                                        <time />
                                        <pi />
                                      </sub>
                                    </sub>
                                  </add>
                                  <sin>
                                    <pi />
                                  </sin>
                                </sub>
                                <add>
                                  <segment_id />
                                  <lrf />
                                </add>
                              </mul>
                            </sin>
                            <cos>
                              <const value="0.32234877117256744" />
                            </cos>
                          </div>
                          <sub>
                            <lrf />
                            <sin>
                              <sin>
                                <pi />
                              </sin>
                            </sin>
                          </sub>
                        </add>
                      </div>
                    </sub>
                  </sub>
                </add>
              </div>
              <sub>
                <sub>
                  <pi />
                  <segment_id />
                </sub>
                <sub>
                  <time />
                  <pi />
                </sub>
              </sub>
            </add>
            <sub>
              <sub>
                <pi />
                <segment_id />
              </sub>
              <sub>
                <time />
                <pi />
              </sub>
            </sub>
          </add>
        </cos>
      </horizontal>
      <vertical>
        <cos>
          <add>
            <segment_id />
            <time />
          </add>
        </cos>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="9" fitness="96.83596410775469" generation="63" index="194" scene="corridor" terrain="rough" map_seed="1969476044504983167" trial_seeds="7739637735588184439">
    <genome version="2">
      <lrf orientation="102" range="23" threshold="58" />
      <horizontal>
        <cos>
          <add>
            <add>
              <div>
                <sin>
                  <pi />
                </sin>
                <sub>
                  <sub>
                    <pi />
                    <segment_id />
                  </sub>
                  <div>
                    <sin>
                      <pi />
                    </sin>
                    <add>
                      <div>
                        <sin>
                          <mul>
                            <sub>
                              <add>
                                <div>
                                  <sin>
                                    <pi />
                                  </sin>
                                  <sin>
                                    <lrf />
                                  </sin>
                                </div>
                                <sub>
                                  <sub>
                                    <pi />
                                    <segment_id />
                                  </sub>
                                  <sub>
                                    <time />
                                    <pi />
                                  </sub>
                                </sub>
                              </add>
                              <sin>
                                <pi />
                              </sin>
                            </sub>
                            <add>
                              <segment_id />
                              <lrf />
                            </add>
                          </mul>
                        </sin>
                        <cos>
                          <const value="0.32234877117256744" />
                        </cos>
                      </div>
                      <sub>
                        <lrf />
                        <sin>
                          <sin>
                            <pi />
                          </sin>
                        </sin>
                      </sub>
                    </add>
                  </div>
                </sub>
              </div>
              <sub>
                <sub>
                  <pi />
                  <segment_id />
                </sub>
                <sub>
                  <time />
                  <pi />
                </sub>
              </sub>
            </add>
            <sub>
              <sub>
                <pi />
                <segment_id />
              </sub>
              <sub>
                <time />
                <pi />
              </sub>
            </sub>
          </add>
        </cos>
      </horizontal>
      <vertical>
        <cos>
          <add>
            <lrf />
            <add>
              <segment_id />
              <time />
            </add>
          </add>
        </cos>
      </vertical>
    </genome>
  </entry>
</hall_of_fame>
