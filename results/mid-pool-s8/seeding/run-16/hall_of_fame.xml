<?xml version="1.0" encoding="UTF-8"?>
<hall_of_fame version="1" size="10" aggregate="mean">
  <entry stage="2" rank="0" fitness="99.13437425178648" generation="19" index="15" scene="corridor" terrain="rough" map_seed="4195557716999714447" trial_seeds="15848229520742308250">
    <genome version="2">
      <lrf orientation="89" range="10" threshold="56" />
      <horizontal>
        <div>
          <div>
            <sin>
              <time />
            </sin>
            <sub>
              <const value="0.6571425456583861" />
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
            <sin>
              <time />
            </sin>
          </cos>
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
                  <mul>
                    <div>
                      <lrf />
                      <lrf />
                    </div>
                    <cos>
                      <cos>
                        <sub>
                          <segment_id />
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
                                      <const value="0.9026762387436846" />
                                    </cos>
                                  </sub>
                                </cos>
                              </cos>
                            </sub>
                          </cos>
                        </sub>
                      </cos>
                    </cos>
                  </mul>
                </sub>
              </cos>
            </cos>
          </sub>
        </cos>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="1" fitness="83.94053043244442" generation="16" index="12" scene="corridor" terrain="rough" map_seed="1263282098598781935" trial_seeds="15181073450931009617">
    <genome version="2">
      <lrf orientation="89" range="10" threshold="56" />
      <horizontal>
        <div>
          <sin>
            <time />
          </sin>
          <sub>
            <sin>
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
                    <sin>
                      <time />
                    </sin>
                  </cos>
                </div>
              </sub>
            </sin>
            <div>
              <sin>
                <segment_id />
              </sin>
              <cos>
                <sin>
                  <time />
                </sin>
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
                  <mul>
                    <div>
                      <lrf />
                      <lrf />
                    </div>
                    <cos>
                      <cos>
                        <sub>
                          <segment_id />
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
                                      <const value="0.9026762387436846" />
                                    </cos>
                                  </sub>
                                </cos>
                              </cos>
                            </sub>
                          </cos>
                        </sub>
                      </cos>
                    </cos>
                  </mul>
                </sub>
              </cos>
            </cos>
          </sub>
        </cos>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="2" fitness="83.36236678693211" generation="18" index="4" scene="corridor" terrain="rough" map_seed="2493351425472119724" trial_seeds="9159111707673805338">
    <genome version="2">
      <lrf orientation="89" range="10" threshold="56" />
      <horizontal>
        <div>
          <sin>
            <time />
          </sin>
          <sub>
            <const value="0.6571425456583861" />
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
                    <add>
                      <time />
                      <time />
                    </add>
                  </cos>
                </sub>
              </cos>
            </cos>
          </sub>
        </cos>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="3" fitness="81.99598922171411" generation="12" index="5" scene="corridor" terrain="rough" map_seed="8883548005047905318" trial_seeds="12693551289549913659">
    <genome version="2">
      <lrf orientation="89" range="10" threshold="56" />
      <horizontal>
        <div>
          <sin>
            <time />
          </sin>
          <sub>
            <sin>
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
                    <sin>
                      <time />
                    </sin>
                  </cos>
                </div>
              </sub>
            </sin>
            <div>
              <sin>
                <segment_id />
              </sin>
              <cos>
                <sin>
                  <time />
                </sin>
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
                  <mul>
                    <div>
                      <lrf />
                      <lrf />
                    </div>
                    <cos>
                      <cos>
                        <sub>
                          <segment_id />
                          <cos>
                            <cos>
                              <sub>
                                <time />
                                <cos>
                                  <const value="0.9026762387436846" />
                                </cos>
                              </sub>
                            </cos>
                          </cos>
                        </sub>
                      </cos>
                    </cos>
                  </mul>
                </sub>
              </cos>
            </cos>
          </sub>
        </cos>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="4" fitness="81.35140939745669" generation="18" index="36" scene="corridor" terrain="rough" map_seed="2493351425472119724" trial_seeds="9159111707673805338">
    <genome version="2">
      <lrf orientation="89" range="10" threshold="56" />
      <horizontal>
        <div>
          <sin>
            <time />
          </sin>
          <sub>
            <const value="0.6571425456583861" />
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
                    <add>
                      <cos>
                        <sub>
                          <time />
                          <cos>
                            <const value="0.9026762387436846" />
                          </cos>
                        </sub>
                      </cos>
                      <time />
                    </add>
                  </cos>
                </sub>
              </cos>
            </cos>
          </sub>
        </cos>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="5" fitness="78.97290912399626" generation="6" index="5" scene="corridor" terrain="smooth" map_seed="1" trial_seeds="10102117585461038176">
    <genome version="2">
      <lrf orientation="89" range="10" threshold="152" />
      <horizontal>
        <div>
          <cos>
            <const value="1.598750241797609" />
          </cos>
          <sin>
            <const value="0.6571425456583861" />
          </sin>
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
                    <time />
                  </cos>
                </sub>
              </cos>
            </cos>
          </sub>
        </cos>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="6" fitness="78.48574812553791" generation="17" index="48" scene="corridor" terrain="rough" map_seed="8444918802108457417" trial_seeds="9441790235850867039">
    <genome version="2">
      <lrf orientation="89" range="10" threshold="56" />
      <horizontal>
        <div>
          <sin>
            <time />
          </sin>
          <sub>
            <const value="0.6571425456583861" />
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
                  <add>
                    <add>
                      <time />
                      <time />
                    </add>
                    <cos>
                      <const value="0.9026762387436846" />
                    </cos>
                  </add>
                </sub>
              </cos>
            </cos>
          </sub>
        </cos>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="7" fitness="78.41435677441211" generation="14" index="6" scene="corridor" terrain="rough" map_seed="4120174049749513224" trial_seeds="7147800018163842469">
    <genome version="2">
      <lrf orientation="89" range="10" threshold="56" />
      <horizontal>
        <div>
          <sin>
            <time />
          </sin>
          <sub>
            <const value="0.6571425456583861" />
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
                          <const value="0.9026762387436846" />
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
  <entry stage="2" rank="8" fitness="77.90357380602454" generation="18" index="16" scene="corridor" terrain="rough" map_seed="2493351425472119724" trial_seeds="9159111707673805338">
    <genome version="2">
      <lrf orientation="89" range="10" threshold="56" />
      <horizontal>
        <div>
          <sin>
            <time />
          </sin>
          <sub>
            <const value="0.6571425456583861" />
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
                                  <const value="0.9026762387436846" />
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
            </cos>
          </sub>
        </cos>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="9" fitness="77.73444547607333" generation="16" index="34" scene="corridor" terrain="rough" map_seed="1263282098598781935" trial_seeds="15181073450931009617">
    <genome version="2">
      <lrf orientation="89" range="10" threshold="56" />
      <horizontal>
        <div>
          <sin>
            <time />
          </sin>
          <sub>
            <const value="0.6571425456583861" />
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
                            <mul>
                              <div>
                                <lrf />
                                <lrf />
                              </div>
                              <cos>
                                <const value="0.2539435384881006" />
                              </cos>
                            </mul>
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
      </vertical>
    </genome>
  </entry>
</hall_of_fame>
