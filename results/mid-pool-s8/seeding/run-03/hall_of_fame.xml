<?xml version="1.0" encoding="UTF-8"?>
<hall_of_fame version="1" size="10" aggregate="mean">
  <entry stage="2" rank="0" fitness="116.95163231070713" generation="12" index="35" scene="corridor" terrain="rough" map_seed="5143519345140154048" trial_seeds="9132242927042606177">
    <genome version="2">
      <lrf orientation="89" range="10" threshold="56" />
      <horizontal>
        <div>
          <sin>
            <time />
          </sin>
          <sub>
            <div>
              <sin>
                <segment_id />
              </sin>
              <mul>
                <segment_id />
                <time />
              </mul>
            </div>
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
      </horizontal>
      <vertical>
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
                            <cos>
                              <cos>
                                <cos>
                                  <time />
                                </cos>
                              </cos>
                            </cos>
                          </add>
                          <sub>
                            <mul>
                              <add>
                                <time />
                                <segment_id />
                              </add>
                              <mul>
                                <segment_id />
                                <const value="1.7431371285049166" />
                              </mul>
                            </mul>
                            <sub>
                              <mul>
                                <time />
                                <sin>
                                  <cos>
                                    <const value="0.9026762387436846" />
                                  </cos>
                                </sin>
                              </mul>
                              <cos>
                                <div>
                                  <mul>
                                    <adf />
                                    <adf />
                                  </mul>
                                  <cos>
                                    <adf />
                                  </cos>
                                </div>
                              </cos>
                            </sub>
                          </sub>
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
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="1" fitness="114.58915924769711" generation="17" index="45" scene="corridor" terrain="rough" map_seed="8223896320342745091" trial_seeds="14763664384940693463">
    <genome version="2">
      <lrf orientation="89" range="10" threshold="17" />
      <horizontal>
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
                  <sin>
                    <time />
                  </sin>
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
      </horizontal>
      <vertical>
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
                            <cos>
                              <cos>
                                <cos>
                                  <time />
                                </cos>
                              </cos>
                            </cos>
                          </add>
                          <sub>
                            <mul>
                              <add>
                                <time />
                                <segment_id />
                              </add>
                              <mul>
                                <segment_id />
                                <const value="1.7431371285049166" />
                              </mul>
                            </mul>
                            <sub>
                              <mul>
                                <time />
                                <sin>
                                  <cos>
                                    <const value="0.9026762387436846" />
                                  </cos>
                                </sin>
                              </mul>
                              <cos>
                                <div>
                                  <mul>
                                    <sin>
                                      <pi />
                                    </sin>
                                    <adf />
                                  </mul>
                                  <cos>
                                    <adf />
                                  </cos>
                                </div>
                              </cos>
                            </sub>
                          </sub>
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
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="2" fitness="112.086198083732" generation="17" index="39" scene="corridor" terrain="rough" map_seed="8223896320342745091" trial_seeds="14763664384940693463">
    <genome version="2">
      <lrf orientation="89" range="10" threshold="56" />
      <horizontal>
        <div>
          <sin>
            <time />
          </sin>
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
                <mul>
                  <cos>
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
                  </cos>
                  <time />
                </mul>
              </div>
            </sub>
          </div>
        </div>
      </horizontal>
      <vertical>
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
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="3" fitness="96.16546093129172" generation="3" index="20" scene="corridor" terrain="rough" map_seed="7080969998478202059" trial_seeds="10882440265951225338">
    <genome version="2">
      <lrf orientation="89" range="10" threshold="15" />
      <horizontal>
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
                  <add>
                    <const value="0.4595063986075134" />
                    <lrf />
                  </add>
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
      </horizontal>
      <vertical>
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
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="4" fitness="95.20737938253461" generation="16" index="6" scene="corridor" terrain="rough" map_seed="8514130763846082728" trial_seeds="9273051146686175805">
    <genome version="2">
      <lrf orientation="89" range="10" threshold="56" />
      <horizontal>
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
                  <add>
                    <const value="0.4595063986075134" />
                    <lrf />
                  </add>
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
      </horizontal>
      <vertical>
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
                            <cos>
                              <cos>
                                <cos>
                                  <time />
                                </cos>
                              </cos>
                            </cos>
                          </add>
                          <add>
                            <add>
                              <time />
                              <time />
                            </add>
                            <cos>
                              <const value="0.9026762387436846" />
                            </cos>
                          </add>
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
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="5" fitness="90.96755928619794" generation="18" index="30" scene="corridor" terrain="rough" map_seed="8885077346946037349" trial_seeds="7863304072019126953">
    <genome version="2">
      <lrf orientation="89" range="10" threshold="56" />
      <horizontal>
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
                  <sin>
                    <div>
                      <sin>
                        <const value="0.6571425456583861" />
                      </sin>
                      <cos>
                        <div>
                          <sin>
                            <segment_id />
                          </sin>
                          <sin>
                            <div>
                              <sub>
                                <sin>
                                  <time />
                                </sin>
                                <cos>
                                  <sin>
                                    <segment_id />
                                  </sin>
                                </cos>
                              </sub>
                              <cos>
                                <const value="1.598750241797609" />
                              </cos>
                            </div>
                          </sin>
                        </div>
                      </cos>
                    </div>
                  </sin>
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
      </horizontal>
      <vertical>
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
                    <add>
                      <time />
                      <time />
                    </add>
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
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="6" fitness="90.84582445210984" generation="16" index="28" scene="corridor" terrain="rough" map_seed="8514130763846082728" trial_seeds="9273051146686175805">
    <genome version="2">
      <lrf orientation="89" range="10" threshold="56" />
      <horizontal>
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
                  <sin>
                    <div>
                      <sub>
                        <sin>
                          <time />
                        </sin>
                        <cos>
                          <sin>
                            <segment_id />
                          </sin>
                        </cos>
                      </sub>
                      <cos>
                        <const value="1.598750241797609" />
                      </cos>
                    </div>
                  </sin>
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
      </horizontal>
      <vertical>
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
                    <sub>
                      <mul>
                        <time />
                        <const value="0.9026762387436846" />
                      </mul>
                      <cos>
                        <div>
                          <mul>
                            <adf />
                            <adf />
                          </mul>
                          <cos>
                            <adf />
                          </cos>
                        </div>
                      </cos>
                    </sub>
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
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="7" fitness="87.97113272695279" generation="7" index="22" scene="corridor" terrain="rough" map_seed="9148115322009061073" trial_seeds="16736623140358155472">
    <genome version="2">
      <lrf orientation="89" range="10" threshold="15" />
      <horizontal>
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
                  <add>
                    <const value="0.4595063986075134" />
                    <lrf />
                  </add>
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
      </horizontal>
      <vertical>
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
                            <cos>
                              <cos>
                                <cos>
                                  <time />
                                </cos>
                              </cos>
                            </cos>
                          </add>
                          <sub>
                            <mul>
                              <add>
                                <time />
                                <segment_id />
                              </add>
                              <mul>
                                <segment_id />
                                <const value="1.7431371285049166" />
                              </mul>
                            </mul>
                            <sub>
                              <mul>
                                <time />
                                <sin>
                                  <cos>
                                    <const value="0.9026762387436846" />
                                  </cos>
                                </sin>
                              </mul>
                              <cos>
                                <div>
                                  <mul>
                                    <adf />
                                    <adf />
                                  </mul>
                                  <cos>
                                    <adf />
                                  </cos>
                                </div>
                              </cos>
                            </sub>
                          </sub>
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
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="8" fitness="86.56547803866859" generation="12" index="2" scene="corridor" terrain="rough" map_seed="5143519345140154048" trial_seeds="9132242927042606177">
    <genome version="2">
      <lrf orientation="89" range="10" threshold="56" />
      <horizontal>
        <div>
          <sin>
            <time />
          </sin>
          <sub>
            <sin>
              <div>
                <const value="1.598750241797609" />
                <cos>
                  <add>
                    <const value="0.4595063986075134" />
                    <lrf />
                  </add>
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
      </horizontal>
      <vertical>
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
                            <cos>
                              <cos>
                                <cos>
                                  <time />
                                </cos>
                              </cos>
                            </cos>
                          </add>
                          <sub>
                            <mul>
                              <add>
                                <time />
                                <segment_id />
                              </add>
                              <mul>
                                <segment_id />
                                <const value="1.7431371285049166" />
                              </mul>
                            </mul>
                            <sub>
                              <mul>
                                <time />
                                <sin>
                                  <cos>
                                    <const value="0.9026762387436846" />
                                  </cos>
                                </sin>
                              </mul>
                              <cos>
                                <div>
                                  <mul>
                                    <adf />
                                    <adf />
                                  </mul>
                                  <cos>
                                    <adf />
                                  </cos>
                                </div>
                              </cos>
                            </sub>
                          </sub>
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
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="9" fitness="82.65483817266276" generation="11" index="13" scene="corridor" terrain="rough" map_seed="8559633780142751566" trial_seeds="14731243775333795895">
    <genome version="2">
      <lrf orientation="89" range="10" threshold="56" />
      <horizontal>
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
                  <sin>
                    <div>
                      <sub>
                        <sin>
                          <time />
                        </sin>
                        <cos>
                          <sin>
                            <segment_id />
                          </sin>
                        </cos>
                      </sub>
                      <cos>
                        <const value="1.598750241797609" />
                      </cos>
                    </div>
                  </sin>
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
      </horizontal>
      <vertical>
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
                    <sub>
                      <mul>
                        <time />
                        <sin>
                          <cos>
                            <const value="0.9026762387436846" />
                          </cos>
                        </sin>
                      </mul>
                      <cos>
                        <div>
                          <mul>
                            <adf />
                            <adf />
                          </mul>
                          <cos>
                            <adf />
                          </cos>
                        </div>
                      </cos>
                    </sub>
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
      </vertical>
    </genome>
  </entry>
</hall_of_fame>
