<?xml version="1.0" encoding="UTF-8"?>
<hall_of_fame version="1" size="10" aggregate="mean">
  <entry stage="2" rank="0" fitness="86.9603134911995" generation="6" index="162" scene="corridor" terrain="smooth" map_seed="1" trial_seeds="4060756310172082714">
    <genome version="2">
      <lrf orientation="94" range="119" threshold="120" />
      <horizontal>
        <cos>
          <add>
            <sub>
              <const value="1.589897410312553" />
              <time />
            </sub>
            <sub>
              <mul>
                <add>
                  <lrf />
                  <lrf />
                </add>
                <sub>
                  <add>
                    <time />
                    <cos>
                      <add>
                        <segment_id />
                        <time />
                      </add>
                    </cos>
                  </add>
                  <sin>
                    <time />
                  </sin>
                </sub>
              </mul>
              <segment_id />
            </sub>
          </add>
        </cos>
      </horizontal>
      <vertical>
        <sub>
          <sin>
            <sub>
              <adf />
              <pi />
            </sub>
          </sin>
          <mul>
            <lrf />
            <sin>
              <sub>
                <adf />
                <pi />
              </sub>
            </sin>
          </mul>
        </sub>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="1" fitness="51.097810984395025" generation="12" index="90" scene="corridor" terrain="rough" map_seed="446917082148829793" trial_seeds="6603056799071122439">
    <genome version="2">
      <lrf orientation="194" range="78" threshold="181" />
      <horizontal>
        <cos>
          <sub>
            <add>
              <lrf />
              <time />
            </add>
            <mul>
              <mul>
                <cos>
                  <segment_id />
                </cos>
                <div>
                  <div>
                    <const value="0.14787968599397838" />
                    <mul>
                      <time />
                      <time />
                    </mul>
                  </div>
                  <add>
                    <mul>
                      <const value="0.14787968599397838" />
                      <time />
                    </mul>
                    <pi />
                  </add>
                </div>
              </mul>
              <const value="1.1712453161767649" />
            </mul>
          </sub>
        </cos>
      </horizontal>
      <vertical>
        <add>
          <sin>
            <sin>
              <sin>
                <add>
                  <sin>
                    <mul>
                      <sin>
                        <sin>
                          <sub>
                            <adf />
                            <pi />
                          </sub>
                        </sin>
                      </sin>
                      <div>
                        <adf />
                        <pi />
                      </div>
                    </mul>
                  </sin>
                  <sin>
                    <sin>
                      <sin>
                        <add>
                          <sin>
                            <add>
                              <div>
                                <adf />
                                <pi />
                              </div>
                              <sin>
                                <sin>
                                  <sin>
                                    <mul>
                                      <sub>
                                        <adf />
                                        <pi />
                                      </sub>
                                      <div>
                                        <adf />
                                        <pi />
                                      </div>
                                    </mul>
                                  </sin>
                                </sin>
                              </sin>
                            </add>
                          </sin>
                          <sin>
                            <sub>
                              <adf />
                              <pi />
                            </sub>
                          </sin>
                        </add>
                      </sin>
                    </sin>
                  </sin>
                </add>
              </sin>
            </sin>
          </sin>
          <mul>
            <lrf />
            <sub>
              <adf />
              <cos>
                <cos>
                  <cos>
                    <sub>
                      <cos>
                        <div>
                          <cos>
                            <cos>
                              <mul>
                                <lrf />
                                <adf />
                              </mul>
                            </cos>
                          </cos>
                          <sub>
                            <segment_id />
                            <adf />
                          </sub>
                        </div>
                      </cos>
                      <cos>
                        <cos>
                          <cos>
                            <mul>
                              <cos>
                                <div>
                                  <sub>
                                    <segment_id />
                                    <const value="0.013221287527164671" />
                                  </sub>
                                  <cos>
                                    <cos>
                                      <div>
                                        <mul>
                                          <lrf />
                                          <segment_id />
                                        </mul>
                                        <add>
                                          <time />
                                          <const value="0.11457422425045305" />
                                        </add>
                                      </div>
                                    </cos>
                                  </cos>
                                </div>
                              </cos>
                              <cos>
                                <div>
                                  <pi />
                                  <const value="1.3863452679276878" />
                                </div>
                              </cos>
                            </mul>
                          </cos>
                        </cos>
                      </cos>
                    </sub>
                  </cos>
                </cos>
              </cos>
            </sub>
          </mul>
        </add>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="2" fitness="46.63218718055054" generation="22" index="84" scene="corridor" terrain="rough" map_seed="3326013950088824030" trial_seeds="1636702633032833474">
    <genome version="2">
      <lrf orientation="78" range="20" threshold="147" />
      <horizontal>
        <sub>
          <add>
            <sin>
              <time />
            </sin>
            <cos>
              <add>
                <add>
                  <time />
                  <add>
                    <lrf />
                    <pi />
                  </add>
                </add>
                <add>
                  <lrf />
                  <add>
                    <const value="0.6987236018750216" />
                    <pi />
                  </add>
                </add>
              </add>
            </cos>
          </add>
          <mul>
            <lrf />
            <mul>
              <lrf />
              <cos>
                <mul>
                  <add>
                    <time />
                    <div>
                      <const value="0.10147165624581933" />
                      <pi />
                    </div>
                  </add>
                  <sub>
                    <mul>
                      <cos>
                        <lrf />
                      </cos>
                      <cos>
                        <cos>
                          <add>
                            <add>
                              <pi />
                              <const value="0.18766538507502561" />
                            </add>
                            <div>
                              <mul>
                                <segment_id />
                                <mul>
                                  <lrf />
                                  <sub>
                                    <const value="1.5854084146576575" />
                                    <cos>
                                      <mul>
                                        <add>
                                          <pi />
                                          <div>
                                            <const value="1.5832348572445114" />
                                            <lrf />
                                          </div>
                                        </add>
                                        <mul>
                                          <add>
                                            <pi />
                                            <lrf />
                                          </add>
                                          <time />
                                        </mul>
                                      </mul>
                                    </cos>
                                  </sub>
                                </mul>
                              </mul>
                              <sin>
                                <sin>
                                  <lrf />
                                </sin>
                              </sin>
                            </div>
                          </add>
                        </cos>
                      </cos>
                    </mul>
                    <segment_id />
                  </sub>
                </mul>
              </cos>
            </mul>
          </mul>
        </sub>
      </horizontal>
      <vertical>
        <sub>
          <sin>
            <sin>
              <sin>
                <add>
                  <sin>
                    <mul>
                      <sin>
                        <sin>
                          <sub>
                            <adf />
                            <pi />
                          </sub>
                        </sin>
                      </sin>
                      <div>
                        <adf />
                        <pi />
                      </div>
                    </mul>
                  </sin>
                  <sin>
                    <sin>
                      <sin>
                        <add>
                          <sin>
                            <add>
                              <div>
                                <adf />
                                <pi />
                              </div>
                              <sin>
                                <sin>
                                  <sin>
                                    <mul>
                                      <sub>
                                        <adf />
                                        <pi />
                                      </sub>
                                      <div>
                                        <adf />
                                        <pi />
                                      </div>
                                    </mul>
                                  </sin>
                                </sin>
                              </sin>
                            </add>
                          </sin>
                          <sin>
                            <sub>
                              <adf />
                              <pi />
                            </sub>
                          </sin>
                        </add>
                      </sin>
                    </sin>
                  </sin>
                </add>
              </sin>
            </sin>
          </sin>
          <mul>
            <sin>
              <sin>
                <sub>
                  <adf />
                  <pi />
                </sub>
              </sin>
            </sin>
            <div>
              <adf />
              <pi />
            </div>
          </mul>
        </sub>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="3" fitness="46.14122502269351" generation="27" index="156" scene="corridor" terrain="rough" map_seed="7189851962853227518" trial_seeds="14865083950678105791">
    <genome version="2">
      <lrf orientation="79" range="197" threshold="16" />
      <horizontal>
        <add>
          <div>
            <sin>
              <sin>
                <sub>
                  <sub>
                    <mul>
                      <time />
                      <segment_id />
                    </mul>
                    <mul>
                      <add>
                        <lrf />
                        <pi />
                      </add>
                      <add>
                        <pi />
                        <sub>
                          <cos>
                            <cos>
                              <mul>
                                <add>
                                  <pi />
                                  <lrf />
                                </add>
                                <div>
                                  <sin>
                                    <div>
                                      <div>
                                        <const value="0.14787968599397838" />
                                        <mul>
                                          <time />
                                          <time />
                                        </mul>
                                      </div>
                                      <add>
                                        <mul>
                                          <const value="0.14787968599397838" />
                                          <time />
                                        </mul>
                                        <pi />
                                      </add>
                                    </div>
                                  </sin>
                                  <lrf />
                                </div>
                              </mul>
                            </cos>
                          </cos>
                          <mul>
                            <add>
                              <time />
                              <div>
                                <sub>
                                  <segment_id />
                                  <const value="1.7385797729520178" />
                                </sub>
                                <mul>
                                  <time />
                                  <time />
                                </mul>
                              </div>
                            </add>
                            <sub>
                              <mul>
                                <cos>
                                  <lrf />
                                </cos>
                                <cos>
                                  <cos>
                                    <add>
                                      <add>
                                        <pi />
                                        <const value="0.18766538507502561" />
                                      </add>
                                      <div>
                                        <mul>
                                          <segment_id />
                                          <sin>
                                            <sin>
                                              <cos>
                                                <add>
                                                  <const value="0.4248705814945448" />
                                                  <time />
                                                </add>
                                              </cos>
                                            </sin>
                                          </sin>
                                        </mul>
                                        <sin>
                                          <sin>
                                            <lrf />
                                          </sin>
                                        </sin>
                                      </div>
                                    </add>
                                  </cos>
                                </cos>
                              </mul>
                              <segment_id />
                            </sub>
                          </mul>
                        </sub>
                      </add>
                    </mul>
                  </sub>
                  <cos>
                    <const value="0.451621956122388" />
                  </cos>
                </sub>
              </sin>
            </sin>
            <div>
              <segment_id />
              <pi />
            </div>
          </div>
          <mul>
            <lrf />
            <div>
              <div>
                <const value="1.5832348572445114" />
                <lrf />
              </div>
              <sub>
                <cos>
                  <cos>
                    <const value="0.14787968599397838" />
                  </cos>
                </cos>
                <sub>
                  <pi />
                  <const value="1.5908230741403409" />
                </sub>
              </sub>
            </div>
          </mul>
        </add>
      </horizontal>
      <vertical>
        <add>
          <add>
            <sin>
              <mul>
                <cos>
                  <pi />
                </cos>
                <div>
                  <adf />
                  <pi />
                </div>
              </mul>
            </sin>
            <sin>
              <add>
                <sin>
                  <mul>
                    <lrf />
                    <cos>
                      <div>
                        <cos>
                          <cos>
                            <mul>
                              <lrf />
                              <adf />
                            </mul>
                          </cos>
                        </cos>
                        <sub>
                          <segment_id />
                          <adf />
                        </sub>
                      </div>
                    </cos>
                  </mul>
                </sin>
                <sin>
                  <sin>
                    <sub>
                      <adf />
                      <pi />
                    </sub>
                  </sin>
                </sin>
              </add>
            </sin>
          </add>
          <mul>
            <lrf />
            <mul>
              <const value="1.9656186219943776" />
              <mul>
                <sub>
                  <adf />
                  <pi />
                </sub>
                <div>
                  <adf />
                  <pi />
                </div>
              </mul>
            </mul>
          </mul>
        </add>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="4" fitness="43.11506295823912" generation="19" index="111" scene="corridor" terrain="rough" map_seed="7462235986048060760" trial_seeds="11934947989527335977">
    <genome version="2">
      <lrf orientation="78" range="219" threshold="8" />
      <horizontal>
        <sub>
          <add>
            <cos>
              <cos>
                <mul>
                  <sub>
                    <pi />
                    <time />
                  </sub>
                  <mul>
                    <mul>
                      <const value="0.413978695932226" />
                      <cos>
                        <div>
                          <segment_id />
                          <const value="1.338966069642903" />
                        </div>
                      </cos>
                    </mul>
                    <sin>
                      <sin>
                        <lrf />
                      </sin>
                    </sin>
                  </mul>
                </mul>
              </cos>
            </cos>
            <cos>
              <add>
                <add>
                  <time />
                  <add>
                    <lrf />
                    <pi />
                  </add>
                </add>
                <sub>
                  <cos>
                    <cos>
                      <cos>
                        <cos>
                          <pi />
                        </cos>
                      </cos>
                    </cos>
                  </cos>
                  <lrf />
                </sub>
              </add>
            </cos>
          </add>
          <mul>
            <lrf />
            <mul>
              <lrf />
              <cos>
                <mul>
                  <add>
                    <time />
                    <div>
                      <const value="0.10147165624581933" />
                      <pi />
                    </div>
                  </add>
                  <sub>
                    <mul>
                      <cos>
                        <lrf />
                      </cos>
                      <cos>
                        <cos>
                          <add>
                            <add>
                              <pi />
                              <const value="0.18766538507502561" />
                            </add>
                            <div>
                              <sin>
                                <sin>
                                  <sin>
                                    <time />
                                  </sin>
                                </sin>
                              </sin>
                              <sin>
                                <sin>
                                  <lrf />
                                </sin>
                              </sin>
                            </div>
                          </add>
                        </cos>
                      </cos>
                    </mul>
                    <segment_id />
                  </sub>
                </mul>
              </cos>
            </mul>
          </mul>
        </sub>
      </horizontal>
      <vertical>
        <sub>
          <sin>
            <sin>
              <sin>
                <add>
                  <sin>
                    <mul>
                      <cos>
                        <cos>
                          <cos>
                            <sub>
                              <cos>
                                <div>
                                  <cos>
                                    <cos>
                                      <mul>
                                        <lrf />
                                        <adf />
                                      </mul>
                                    </cos>
                                  </cos>
                                  <sub>
                                    <segment_id />
                                    <adf />
                                  </sub>
                                </div>
                              </cos>
                              <cos>
                                <cos>
                                  <sin>
                                    <mul>
                                      <sin>
                                        <sin>
                                          <sub>
                                            <adf />
                                            <pi />
                                          </sub>
                                        </sin>
                                      </sin>
                                      <sub>
                                        <sin>
                                          <sin>
                                            <sin>
                                              <sin>
                                                <mul>
                                                  <sub>
                                                    <adf />
                                                    <pi />
                                                  </sub>
                                                  <div>
                                                    <adf />
                                                    <pi />
                                                  </div>
                                                </mul>
                                              </sin>
                                            </sin>
                                          </sin>
                                        </sin>
                                        <mul>
                                          <lrf />
                                          <mul>
                                            <cos>
                                              <sub>
                                                <div>
                                                  <lrf />
                                                  <const value="1.6247240153798859" />
                                                </div>
                                                <sub>
                                                  <time />
                                                  <const value="0.40430248338820696" />
                                                </sub>
                                              </sub>
                                            </cos>
                                            <cos>
                                              <div>
                                                <time />
                                                <time />
                                              </div>
                                            </cos>
                                          </mul>
                                        </mul>
                                      </sub>
                                    </mul>
                                  </sin>
                                </cos>
                              </cos>
                            </sub>
                          </cos>
                        </cos>
                      </cos>
                      <div>
                        <adf />
                        <pi />
                      </div>
                    </mul>
                  </sin>
                  <sin>
                    <sin>
                      <sub>
                        <adf />
                        <pi />
                      </sub>
                    </sin>
                  </sin>
                </add>
              </sin>
            </sin>
          </sin>
          <mul>
            <lrf />
            <div>
              <div>
                <const value="1.2314820341016504" />
                <adf />
              </div>
              <cos>
                <cos>
                  <cos>
                    <div>
                      <cos>
                        <div>
                          <add>
                            <div>
                              <adf />
                              <pi />
                            </div>
                            <sin>
                              <sin>
                                <sin>
                                  <mul>
                                    <sub>
                                      <adf />
                                      <pi />
                                    </sub>
                                    <div>
                                      <adf />
                                      <pi />
                                    </div>
                                  </mul>
                                </sin>
                              </sin>
                            </sin>
                          </add>
                          <sub>
                            <pi />
                            <segment_id />
                          </sub>
                        </div>
                      </cos>
                      <cos>
                        <cos>
                          <cos>
                            <sub>
                              <add>
                                <div>
                                  <adf />
                                  <pi />
                                </div>
                                <sin>
                                  <sin>
                                    <sin>
                                      <mul>
                                        <cos>
                                          <add>
                                            <time />
                                            <lrf />
                                          </add>
                                        </cos>
                                        <div>
                                          <adf />
                                          <pi />
                                        </div>
                                      </mul>
                                    </sin>
                                  </sin>
                                </sin>
                              </add>
                              <cos>
                                <add>
                                  <const value="1.4465644370710116" />
                                  <const value="0.06348339944511694" />
                                </add>
                              </cos>
                            </sub>
                          </cos>
                        </cos>
                      </cos>
                    </div>
                  </cos>
                </cos>
              </cos>
            </div>
          </mul>
        </sub>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="5" fitness="42.25267946282115" generation="24" index="165" scene="corridor" terrain="rough" map_seed="574235620372178040" trial_seeds="9688408708429513559">
    <genome version="2">
      <lrf orientation="79" range="197" threshold="13" />
      <horizontal>
        <add>
          <div>
            <sin>
              <sin>
                <sub>
                  <sub>
                    <mul>
                      <time />
                      <segment_id />
                    </mul>
                    <mul>
                      <add>
                        <lrf />
                        <pi />
                      </add>
                      <add>
                        <pi />
                        <sub>
                          <cos>
                            <cos>
                              <mul>
                                <add>
                                  <pi />
                                  <lrf />
                                </add>
                                <div>
                                  <sin>
                                    <div>
                                      <div>
                                        <const value="0.14787968599397838" />
                                        <mul>
                                          <time />
                                          <time />
                                        </mul>
                                      </div>
                                      <add>
                                        <mul>
                                          <const value="0.14787968599397838" />
                                          <time />
                                        </mul>
                                        <pi />
                                      </add>
                                    </div>
                                  </sin>
                                  <lrf />
                                </div>
                              </mul>
                            </cos>
                          </cos>
                          <mul>
                            <add>
                              <time />
                              <div>
                                <sub>
                                  <segment_id />
                                  <const value="1.7385797729520178" />
                                </sub>
                                <mul>
                                  <time />
                                  <time />
                                </mul>
                              </div>
                            </add>
                            <sub>
                              <mul>
                                <cos>
                                  <lrf />
                                </cos>
                                <cos>
                                  <cos>
                                    <add>
                                      <add>
                                        <pi />
                                        <const value="0.18766538507502561" />
                                      </add>
                                      <div>
                                        <mul>
                                          <segment_id />
                                          <sin>
                                            <sin>
                                              <cos>
                                                <add>
                                                  <const value="0.4248705814945448" />
                                                  <time />
                                                </add>
                                              </cos>
                                            </sin>
                                          </sin>
                                        </mul>
                                        <sin>
                                          <sin>
                                            <lrf />
                                          </sin>
                                        </sin>
                                      </div>
                                    </add>
                                  </cos>
                                </cos>
                              </mul>
                              <segment_id />
                            </sub>
                          </mul>
                        </sub>
                      </add>
                    </mul>
                  </sub>
                  <cos>
                    <const value="0.451621956122388" />
                  </cos>
                </sub>
              </sin>
            </sin>
            <div>
              <segment_id />
              <pi />
            </div>
          </div>
          <mul>
            <lrf />
            <div>
              <div>
                <const value="1.5832348572445114" />
                <lrf />
              </div>
              <sub>
                <cos>
                  <cos>
                    <const value="0.14787968599397838" />
                  </cos>
                </cos>
                <sub>
                  <pi />
                  <const value="1.5908230741403409" />
                </sub>
              </sub>
            </div>
          </mul>
        </add>
      </horizontal>
      <vertical>
        <add>
          <add>
            <sin>
              <mul>
                <cos>
                  <pi />
                </cos>
                <div>
                  <adf />
                  <pi />
                </div>
              </mul>
            </sin>
            <sin>
              <sin>
                <sub>
                  <adf />
                  <pi />
                </sub>
              </sin>
            </sin>
          </add>
          <mul>
            <lrf />
            <mul>
              <const value="1.9656186219943776" />
              <sub>
                <cos>
                  <div>
                    <sin>
                      <time />
                    </sin>
                    <sub>
                      <segment_id />
                      <lrf />
                    </sub>
                  </div>
                </cos>
                <sin>
                  <mul>
                    <add>
                      <sin>
                        <add>
                          <div>
                            <adf />
                            <pi />
                          </div>
                          <sin>
                            <sin>
                              <sin>
                                <mul>
                                  <sub>
                                    <adf />
                                    <pi />
                                  </sub>
                                  <div>
                                    <adf />
                                    <pi />
                                  </div>
                                </mul>
                              </sin>
                            </sin>
                          </sin>
                        </add>
                      </sin>
                      <sin>
                        <sub>
                          <adf />
                          <pi />
                        </sub>
                      </sin>
                    </add>
                    <cos>
                      <div>
                        <adf />
                        <adf />
                      </div>
                    </cos>
                  </mul>
                </sin>
              </sub>
            </mul>
          </mul>
        </add>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="6" fitness="40.455995851982706" generation="37" index="16" scene="corridor" terrain="rough" map_seed="8370977301543768251" trial_seeds="8522843300915852617">
    <genome version="2">
      <lrf orientation="79" range="136" threshold="8" />
      <horizontal>
        <add>
          <div>
            <sin>
              <sin>
                <sub>
                  <sub>
                    <mul>
                      <time />
                      <segment_id />
                    </mul>
                    <mul>
                      <add>
                        <lrf />
                        <pi />
                      </add>
                      <add>
                        <pi />
                        <sub>
                          <cos>
                            <cos>
                              <mul>
                                <add>
                                  <pi />
                                  <lrf />
                                </add>
                                <div>
                                  <div>
                                    <div>
                                      <const value="0.14787968599397838" />
                                      <mul>
                                        <time />
                                        <segment_id />
                                      </mul>
                                    </div>
                                    <div>
                                      <segment_id />
                                      <const value="0.46124689225613236" />
                                    </div>
                                  </div>
                                  <lrf />
                                </div>
                              </mul>
                            </cos>
                          </cos>
                          <div>
                            <segment_id />
                            <const value="0.46124689225613236" />
                          </div>
                        </sub>
                      </add>
                    </mul>
                  </sub>
                  <cos>
                    <const value="0.451621956122388" />
                  </cos>
                </sub>
              </sin>
            </sin>
            <mul>
              <time />
              <time />
            </mul>
          </div>
          <div>
            <mul>
              <segment_id />
              <cos>
                <add>
                  <lrf />
                  <const value="1.471934483630162" />
                </add>
              </cos>
            </mul>
            <sin>
              <sin>
                <lrf />
              </sin>
            </sin>
          </div>
        </add>
      </horizontal>
      <vertical>
        <add>
          <add>
            <sin>
              <mul>
                <cos>
                  <pi />
                </cos>
                <div>
                  <adf />
                  <pi />
                </div>
              </mul>
            </sin>
            <sin>
              <sin>
                <sub>
                  <adf />
                  <pi />
                </sub>
              </sin>
            </sin>
          </add>
          <mul>
            <lrf />
            <mul>
              <const value="1.9656186219943776" />
              <sub>
                <cos>
                  <div>
                    <sin>
                      <time />
                    </sin>
                    <sub>
                      <segment_id />
                      <lrf />
                    </sub>
                  </div>
                </cos>
                <sin>
                  <mul>
                    <add>
                      <sin>
                        <add>
                          <div>
                            <adf />
                            <pi />
                          </div>
                          <mul>
                            <div>
                              <pi />
                              <const value="1.3863452679276878" />
                            </div>
                            <div>
                              <adf />
                              <pi />
                            </div>
                          </mul>
                        </add>
                      </sin>
                      <sin>
                        <sub>
                          <adf />
                          <pi />
                        </sub>
                      </sin>
                    </add>
                    <cos>
                      <div>
                        <adf />
                        <adf />
                      </div>
                    </cos>
                  </mul>
                </sin>
              </sub>
            </mul>
          </mul>
        </add>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="7" fitness="40.153369352324496" generation="33" index="15" scene="corridor" terrain="rough" map_seed="3665010614493131062" trial_seeds="11199524836142499153">
    <genome version="2">
      <lrf orientation="252" range="136" threshold="16" />
      <horizontal>
        <sin>
          <const value="0.28706777131780425" />
        </sin>
      </horizontal>
      <vertical>
        <add>
          <sin>
            <sin>
              <sin>
                <add>
                  <sin>
                    <mul>
                      <sin>
                        <sin>
                          <sin>
                            <sub>
                              <adf />
                              <pi />
                            </sub>
                          </sin>
                        </sin>
                      </sin>
                      <div>
                        <adf />
                        <pi />
                      </div>
                    </mul>
                  </sin>
                  <sin>
                    <sin>
                      <sin>
                        <add>
                          <sin>
                            <add>
                              <div>
                                <adf />
                                <pi />
                              </div>
                              <sin>
                                <sin>
                                  <sin>
                                    <sub>
                                      <div>
                                        <segment_id />
                                        <lrf />
                                      </div>
                                      <pi />
                                    </sub>
                                  </sin>
                                </sin>
                              </sin>
                            </add>
                          </sin>
                          <sin>
                            <sub>
                              <adf />
                              <pi />
                            </sub>
                          </sin>
                        </add>
                      </sin>
                    </sin>
                  </sin>
                </add>
              </sin>
            </sin>
          </sin>
          <mul>
            <lrf />
            <add>
              <time />
              <cos>
                <cos>
                  <cos>
                    <sub>
                      <sub>
                        <cos>
                          <div>
                            <cos>
                              <sub>
                                <pi />
                                <segment_id />
                              </sub>
                            </cos>
                            <sub>
                              <segment_id />
                              <lrf />
                            </sub>
                          </div>
                        </cos>
                        <sin>
                          <mul>
                            <lrf />
                            <cos>
                              <div>
                                <pi />
                                <const value="1.3863452679276878" />
                              </div>
                            </cos>
                          </mul>
                        </sin>
                      </sub>
                      <cos>
                        <pi />
                      </cos>
                    </sub>
                  </cos>
                </cos>
              </cos>
            </add>
          </mul>
        </add>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="8" fitness="40.153369352324496" generation="33" index="131" scene="corridor" terrain="rough" map_seed="3665010614493131062" trial_seeds="11199524836142499153">
    <genome version="2">
      <lrf orientation="252" range="136" threshold="8" />
      <horizontal>
        <sin>
          <const value="0.28706777131780425" />
        </sin>
      </horizontal>
      <vertical>
        <add>
          <sin>
            <sin>
              <sin>
                <add>
                  <sin>
                    <mul>
                      <sin>
                        <sin>
                          <sin>
                            <sub>
                              <adf />
                              <pi />
                            </sub>
                          </sin>
                        </sin>
                      </sin>
                      <div>
                        <adf />
                        <pi />
                      </div>
                    </mul>
                  </sin>
                  <sin>
                    <sin>
                      <sin>
                        <add>
                          <sin>
                            <add>
                              <div>
                                <adf />
                                <pi />
                              </div>
                              <sin>
                                <sin>
                                  <sin>
                                    <sub>
                                      <div>
                                        <segment_id />
                                        <lrf />
                                      </div>
                                      <pi />
                                    </sub>
                                  </sin>
                                </sin>
                              </sin>
                            </add>
                          </sin>
                          <sin>
                            <sub>
                              <adf />
                              <pi />
                            </sub>
                          </sin>
                        </add>
                      </sin>
                    </sin>
                  </sin>
                </add>
              </sin>
            </sin>
          </sin>
          <mul>
            <lrf />
            <add>
              <time />
              <cos>
                <cos>
                  <cos>
                    <sub>
                      <sub>
                        <cos>
                          <div>
                            <cos>
                              <sub>
                                <pi />
                                <segment_id />
                              </sub>
                            </cos>
                            <sub>
                              <segment_id />
                              <lrf />
                            </sub>
                          </div>
                        </cos>
                        <sin>
                          <mul>
                            <lrf />
                            <cos>
                              <div>
                                <pi />
                                <const value="1.3863452679276878" />
                              </div>
                            </cos>
                          </mul>
                        </sin>
                      </sub>
                      <cos>
                        <pi />
                      </cos>
                    </sub>
                  </cos>
                </cos>
              </cos>
            </add>
          </mul>
        </add>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="9" fitness="39.915866717007766" generation="38" index="50" scene="corridor" terrain="rough" map_seed="1691129859435365595" trial_seeds="4497436426752216774">
    <genome version="2">
      <lrf orientation="79" range="197" threshold="8" />
      <horizontal>
        <add>
          <div>
            <sin>
              <sin>
                <sub>
                  <sub>
                    <mul>
                      <time />
                      <segment_id />
                    </mul>
                    <mul>
                      <add>
                        <lrf />
                        <pi />
                      </add>
                      <add>
                        <pi />
                        <sub>
                          <cos>
                            <cos>
                              <mul>
                                <add>
                                  <pi />
                                  <lrf />
                                </add>
                                <div>
                                  <sin>
                                    <div>
                                      <div>
                                        <const value="0.14787968599397838" />
                                        <mul>
                                          <time />
                                          <time />
                                        </mul>
                                      </div>
                                      <sin>
                                        <sin>
                                          <lrf />
                                        </sin>
                                      </sin>
                                    </div>
                                  </sin>
                                  <lrf />
                                </div>
                              </mul>
                            </cos>
                          </cos>
                          <div>
                            <segment_id />
                            <const value="0.46124689225613236" />
                          </div>
                        </sub>
                      </add>
                    </mul>
                  </sub>
                  <cos>
                    <const value="0.451621956122388" />
                  </cos>
                </sub>
              </sin>
            </sin>
            <mul>
              <time />
              <time />
            </mul>
          </div>
          <div>
            <add>
              <const value="0.6913375023474897" />
              <cos>
                <sub>
                  <const value="1.9397630646270063" />
                  <pi />
                </sub>
              </cos>
            </add>
            <sin>
              <sin>
                <time />
              </sin>
            </sin>
          </div>
        </add>
      </horizontal>
      <vertical>
        <add>
          <add>
            <sin>
              <mul>
                <cos>
                  <pi />
                </cos>
                <div>
                  <adf />
                  <pi />
                </div>
              </mul>
            </sin>
            <sin>
              <sin>
                <sub>
                  <adf />
                  <pi />
                </sub>
              </sin>
            </sin>
          </add>
          <mul>
            <lrf />
            <mul>
              <const value="1.9656186219943776" />
              <sub>
                <cos>
                  <div>
                    <sin>
                      <time />
                    </sin>
                    <sub>
                      <segment_id />
                      <lrf />
                    </sub>
                  </div>
                </cos>
                <sin>
                  <mul>
                    <add>
                      <sin>
                        <add>
                          <div>
                            <adf />
                            <pi />
                          </div>
                          <mul>
                            <div>
                              <pi />
                              <const value="1.3863452679276878" />
                            </div>
                            <div>
                              <adf />
                              <pi />
                            </div>
                          </mul>
                        </add>
                      </sin>
                      <sin>
                        <sub>
                          <adf />
                          <pi />
                        </sub>
                      </sin>
                    </add>
                    <cos>
                      <div>
                        <adf />
                        <adf />
                      </div>
                    </cos>
                  </mul>
                </sin>
              </sub>
            </mul>
          </mul>
        </add>
      </vertical>
    </genome>
  </entry>
</hall_of_fame>
