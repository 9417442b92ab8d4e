<?xml version="1.0" encoding="UTF-8"?>
<hall_of_fame version="1" size="10" aggregate="mean">
  <entry stage="2" rank="0" fitness="107.441601912187" generation="18" index="41" scene="corridor" terrain="rough" map_seed="5122649838248102790" trial_seeds="14263538789175888628">
    <genome version="2">
      <lrf orientation="194" range="48" threshold="31" />
      <horizontal>
        <sub>
          <div>
            <sin>
              <time />
            </sin>
            <sub>
              <mul>
                <cos>
                  <cos>
                    <time />
                  </cos>
                </cos>
                <add>
                  <cos>
                    <mul>
                      <cos>
                        <segment_id />
                      </cos>
                      <sin>
                        <time />
                      </sin>
                    </mul>
                  </cos>
                  <sub>
                    <cos>
                      <time />
                    </cos>
                    <sin>
                      <time />
                    </sin>
                  </sub>
                </add>
              </mul>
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
              <const value="1.292298113787361" />
              <sub>
                <cos>
                  <pi />
                </cos>
                <mul>
                  <cos>
                    <cos>
                      <time />
                    </cos>
                  </cos>
                  <add>
                    <sin>
                      <pi />
                    </sin>
                    <div>
                      <sin>
                        <const value="0.6571425456583861" />
                      </sin>
                      <segment_id />
                    </div>
                  </add>
                </mul>
              </sub>
            </sub>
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
                            <cos>
                              <const value="0.9026762387436846" />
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
              <adf />
              <sin>
                <div>
                  <sub>
                    <div>
                      <mul>
                        <sub>
                          <const value="0.33622064103386107" />
                          <lrf />
                        </sub>
                        <sin>
                          <segment_id />
                        </sin>
                      </mul>
                      <sin>
                        <div>
                          <const value="0.9810871359424629" />
                          <segment_id />
                        </div>
                      </sin>
                    </div>
                    <sin>
                      <segment_id />
                    </sin>
                  </sub>
                  <sin>
                    <sin>
                      <mul>
                        <sub>
                          <mul>
                            <const value="1.544205836710549" />
                            <time />
                          </mul>
                          <sin>
                            <cos>
                              <add>
                                <lrf />
                                <pi />
                              </add>
                            </cos>
                          </sin>
                        </sub>
                        <sin>
                          <sin>
                            <div>
                              <mul>
                                <sub>
                                  <const value="0.33622064103386107" />
                                  <lrf />
                                </sub>
                                <sin>
                                  <segment_id />
                                </sin>
                              </mul>
                              <sin>
                                <div>
                                  <const value="0.9810871359424629" />
                                  <segment_id />
                                </div>
                              </sin>
                            </div>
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
  <entry stage="2" rank="1" fitness="101.36091924589368" generation="13" index="21" scene="corridor" terrain="rough" map_seed="8547996633547945414" trial_seeds="1623328649352756009">
    <genome version="2">
      <lrf orientation="180" range="10" threshold="31" />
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
                  <segment_id />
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
            <add>
              <pi />
              <mul>
                <cos>
                  <segment_id />
                </cos>
                <mul>
                  <cos>
                    <cos>
                      <const value="0.8669580640276779" />
                    </cos>
                  </cos>
                  <add>
                    <cos>
                      <const value="0.4455523092321878" />
                    </cos>
                    <sin>
                      <cos>
                        <cos>
                          <time />
                        </cos>
                      </cos>
                    </sin>
                  </add>
                </mul>
              </mul>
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
            <sub>
              <cos>
                <pi />
              </cos>
              <sin>
                <mul>
                  <mul>
                    <lrf />
                    <sub>
                      <adf />
                      <sin>
                        <div>
                          <sub>
                            <div>
                              <segment_id />
                              <lrf />
                            </div>
                            <sin>
                              <segment_id />
                            </sin>
                          </sub>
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
                                    <const value="0.9026762387436846" />
                                  </cos>
                                </cos>
                              </sub>
                            </cos>
                          </cos>
                        </div>
                      </sin>
                    </sub>
                  </mul>
                  <sin>
                    <sin>
                      <div>
                        <segment_id />
                        <lrf />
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
  <entry stage="2" rank="2" fitness="88.45464702846984" generation="19" index="43" scene="corridor" terrain="rough" map_seed="8244702731726886774" trial_seeds="14316181853922476400">
    <genome version="2">
      <lrf orientation="194" range="10" threshold="31" />
      <horizontal>
        <sub>
          <div>
            <sin>
              <time />
            </sin>
            <sub>
              <sin>
                <sub>
                  <cos>
                    <time />
                  </cos>
                  <sin>
                    <time />
                  </sin>
                </sub>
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
            <sin>
              <time />
            </sin>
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
                            <cos>
                              <const value="0.9026762387436846" />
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
              <adf />
              <sin>
                <div>
                  <sub>
                    <div>
                      <mul>
                        <sub>
                          <const value="0.33622064103386107" />
                          <lrf />
                        </sub>
                        <sin>
                          <segment_id />
                        </sin>
                      </mul>
                      <sin>
                        <div>
                          <const value="0.9810871359424629" />
                          <segment_id />
                        </div>
                      </sin>
                    </div>
                    <sin>
                      <segment_id />
                    </sin>
                  </sub>
                  <sin>
                    <sin>
                      <mul>
                        <sub>
                          <mul>
                            <const value="1.544205836710549" />
                            <time />
                          </mul>
                          <sin>
                            <cos>
                              <add>
                                <lrf />
                                <pi />
                              </add>
                            </cos>
                          </sin>
                        </sub>
                        <sin>
                          <sin>
                            <div>
                              <mul>
                                <sub>
                                  <const value="0.33622064103386107" />
                                  <lrf />
                                </sub>
                                <sin>
                                  <segment_id />
                                </sin>
                              </mul>
                              <add>
                                <time />
                                <segment_id />
                              </add>
                            </div>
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
  <entry stage="2" rank="3" fitness="83.2796828974643" generation="18" index="19" scene="corridor" terrain="rough" map_seed="5122649838248102790" trial_seeds="14263538789175888628">
    <genome version="2">
      <lrf orientation="194" range="48" threshold="31" />
      <horizontal>
        <sub>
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
            <sub>
              <const value="1.292298113787361" />
              <sub>
                <cos>
                  <pi />
                </cos>
                <mul>
                  <cos>
                    <cos>
                      <time />
                    </cos>
                  </cos>
                  <add>
                    <cos>
                      <div>
                        <sin>
                          <segment_id />
                        </sin>
                        <cos>
                          <const value="1.598750241797609" />
                        </cos>
                      </div>
                    </cos>
                    <sub>
                      <div>
                        <sin>
                          <const value="0.6571425456583861" />
                        </sin>
                        <segment_id />
                      </div>
                      <sin>
                        <time />
                      </sin>
                    </sub>
                  </add>
                </mul>
              </sub>
            </sub>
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
                            <cos>
                              <const value="0.9026762387436846" />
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
              <adf />
              <sin>
                <div>
                  <sub>
                    <div>
                      <segment_id />
                      <lrf />
                    </div>
                    <sin>
                      <segment_id />
                    </sin>
                  </sub>
                  <sin>
                    <sin>
                      <mul>
                        <sub>
                          <mul>
                            <const value="1.544205836710549" />
                            <time />
                          </mul>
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
                                <sub>
                                  <segment_id />
                                  <time />
                                </sub>
                              </cos>
                            </sub>
                          </cos>
                        </sub>
                        <sin>
                          <sin>
                            <div>
                              <mul>
                                <sub>
                                  <const value="0.33622064103386107" />
                                  <lrf />
                                </sub>
                                <sin>
                                  <segment_id />
                                </sin>
                              </mul>
                              <sin>
                                <div>
                                  <const value="0.9810871359424629" />
                                  <segment_id />
                                </div>
                              </sin>
                            </div>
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
  <entry stage="2" rank="4" fitness="82.2768653191389" generation="12" index="31" scene="corridor" terrain="rough" map_seed="7378950292946433917" trial_seeds="9997493502273094893">
    <genome version="2">
      <lrf orientation="194" range="10" threshold="31" />
      <horizontal>
        <sub>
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
            <sub>
              <const value="1.292298113787361" />
              <sub>
                <cos>
                  <pi />
                </cos>
                <mul>
                  <cos>
                    <cos>
                      <time />
                    </cos>
                  </cos>
                  <add>
                    <sin>
                      <add>
                        <sin>
                          <time />
                        </sin>
                        <mul>
                          <cos>
                            <lrf />
                          </cos>
                          <mul>
                            <cos>
                              <cos>
                                <lrf />
                              </cos>
                            </cos>
                            <sub>
                              <cos>
                                <time />
                              </cos>
                              <sin>
                                <time />
                              </sin>
                            </sub>
                          </mul>
                        </mul>
                      </add>
                    </sin>
                    <sin>
                      <pi />
                    </sin>
                  </add>
                </mul>
              </sub>
            </sub>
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
                            <cos>
                              <const value="0.9026762387436846" />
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
              <adf />
              <sin>
                <div>
                  <sub>
                    <div>
                      <mul>
                        <sub>
                          <const value="0.33622064103386107" />
                          <lrf />
                        </sub>
                        <sin>
                          <segment_id />
                        </sin>
                      </mul>
                      <sin>
                        <div>
                          <const value="0.9810871359424629" />
                          <segment_id />
                        </div>
                      </sin>
                    </div>
                    <sin>
                      <segment_id />
                    </sin>
                  </sub>
                  <sin>
                    <sin>
                      <mul>
                        <sub>
                          <mul>
                            <const value="1.544205836710549" />
                            <time />
                          </mul>
                          <sin>
                            <cos>
                              <add>
                                <lrf />
                                <pi />
                              </add>
                            </cos>
                          </sin>
                        </sub>
                        <sin>
                          <sin>
                            <div>
                              <mul>
                                <sub>
                                  <const value="0.33622064103386107" />
                                  <lrf />
                                </sub>
                                <sin>
                                  <segment_id />
                                </sin>
                              </mul>
                              <add>
                                <time />
                                <segment_id />
                              </add>
                            </div>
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
  <entry stage="2" rank="5" fitness="81.37136755678556" generation="15" index="8" scene="corridor" terrain="rough" map_seed="6494728643166583910" trial_seeds="2097698234036872685">
    <genome version="2">
      <lrf orientation="194" range="48" threshold="31" />
      <horizontal>
        <sub>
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
            <sub>
              <const value="1.292298113787361" />
              <sub>
                <cos>
                  <pi />
                </cos>
                <mul>
                  <cos>
                    <cos>
                      <time />
                    </cos>
                  </cos>
                  <add>
                    <sin>
                      <pi />
                    </sin>
                    <div>
                      <sin>
                        <const value="0.6571425456583861" />
                      </sin>
                      <segment_id />
                    </div>
                  </add>
                </mul>
              </sub>
            </sub>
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
                            <cos>
                              <const value="0.9026762387436846" />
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
              <adf />
              <sin>
                <div>
                  <sub>
                    <div>
                      <mul>
                        <sub>
                          <const value="0.33622064103386107" />
                          <lrf />
                        </sub>
                        <sin>
                          <segment_id />
                        </sin>
                      </mul>
                      <sin>
                        <div>
                          <const value="0.9810871359424629" />
                          <segment_id />
                        </div>
                      </sin>
                    </div>
                    <sin>
                      <segment_id />
                    </sin>
                  </sub>
                  <sin>
                    <sin>
                      <mul>
                        <sub>
                          <mul>
                            <const value="1.544205836710549" />
                            <time />
                          </mul>
                          <sin>
                            <cos>
                              <add>
                                <lrf />
                                <pi />
                              </add>
                            </cos>
                          </sin>
                        </sub>
                        <sin>
                          <sin>
                            <div>
                              <mul>
                                <sub>
                                  <const value="0.33622064103386107" />
                                  <lrf />
                                </sub>
                                <sin>
                                  <segment_id />
                                </sin>
                              </mul>
                              <sin>
                                <div>
                                  <const value="0.9810871359424629" />
                                  <segment_id />
                                </div>
                              </sin>
                            </div>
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
  <entry stage="2" rank="6" fitness="81.15447511121884" generation="7" index="11" scene="corridor" terrain="rough" map_seed="132155892288175971" trial_seeds="6438003483569458446">
    <genome version="2">
      <lrf orientation="194" range="10" threshold="31" />
      <horizontal>
        <sub>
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
            <sub>
              <const value="1.292298113787361" />
              <sub>
                <cos>
                  <pi />
                </cos>
                <mul>
                  <cos>
                    <cos>
                      <time />
                    </cos>
                  </cos>
                  <add>
                    <cos>
                      <lrf />
                    </cos>
                    <sin>
                      <pi />
                    </sin>
                  </add>
                </mul>
              </sub>
            </sub>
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
                            <cos>
                              <const value="0.9026762387436846" />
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
              <adf />
              <sin>
                <div>
                  <sub>
                    <div>
                      <segment_id />
                      <lrf />
                    </div>
                    <sin>
                      <segment_id />
                    </sin>
                  </sub>
                  <sin>
                    <sin>
                      <mul>
                        <sub>
                          <mul>
                            <const value="1.544205836710549" />
                            <time />
                          </mul>
                          <segment_id />
                        </sub>
                        <sin>
                          <sin>
                            <div>
                              <mul>
                                <sub>
                                  <const value="0.33622064103386107" />
                                  <lrf />
                                </sub>
                                <sin>
                                  <segment_id />
                                </sin>
                              </mul>
                              <sin>
                                <div>
                                  <const value="0.9810871359424629" />
                                  <segment_id />
                                </div>
                              </sin>
                            </div>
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
  <entry stage="2" rank="7" fitness="80.17793795676508" generation="6" index="2" scene="corridor" terrain="rough" map_seed="3072502309623132951" trial_seeds="8383738889791843449">
    <genome version="2">
      <lrf orientation="194" range="10" threshold="31" />
      <horizontal>
        <sub>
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
            <sub>
              <const value="1.292298113787361" />
              <sub>
                <cos>
                  <pi />
                </cos>
                <mul>
                  <cos>
                    <cos>
                      <time />
                    </cos>
                  </cos>
                  <add>
                    <cos>
                      <lrf />
                    </cos>
                    <sin>
                      <pi />
                    </sin>
                  </add>
                </mul>
              </sub>
            </sub>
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
                            <cos>
                              <const value="0.9026762387436846" />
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
              <adf />
              <sin>
                <div>
                  <sub>
                    <div>
                      <segment_id />
                      <lrf />
                    </div>
                    <sin>
                      <segment_id />
                    </sin>
                  </sub>
                  <sin>
                    <sin>
                      <mul>
                        <sub>
                          <mul>
                            <const value="1.544205836710549" />
                            <time />
                          </mul>
                          <sin>
                            <cos>
                              <add>
                                <lrf />
                                <pi />
                              </add>
                            </cos>
                          </sin>
                        </sub>
                        <sin>
                          <sin>
                            <div>
                              <mul>
                                <sub>
                                  <const value="0.33622064103386107" />
                                  <lrf />
                                </sub>
                                <sin>
                                  <segment_id />
                                </sin>
                              </mul>
                              <sin>
                                <div>
                                  <const value="0.9810871359424629" />
                                  <segment_id />
                                </div>
                              </sin>
                            </div>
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
  <entry stage="2" rank="8" fitness="79.62581357383635" generation="3" index="27" scene="corridor" terrain="rough" map_seed="1225124541322118391" trial_seeds="8362041667510037717">
    <genome version="2">
      <lrf orientation="194" range="48" threshold="35" />
      <horizontal>
        <sub>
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
            <sub>
              <const value="1.292298113787361" />
              <sub>
                <lrf />
                <mul>
                  <cos>
                    <cos>
                      <time />
                    </cos>
                  </cos>
                  <add>
                    <cos>
                      <lrf />
                    </cos>
                    <sin>
                      <pi />
                    </sin>
                  </add>
                </mul>
              </sub>
            </sub>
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
                            <sub>
                              <add>
                                <time />
                                <time />
                              </add>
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
              <adf />
              <sin>
                <div>
                  <sub>
                    <div>
                      <segment_id />
                      <lrf />
                    </div>
                    <sin>
                      <segment_id />
                    </sin>
                  </sub>
                  <sin>
                    <sin>
                      <mul>
                        <sub>
                          <mul>
                            <const value="1.544205836710549" />
                            <time />
                          </mul>
                          <sin>
                            <time />
                          </sin>
                        </sub>
                        <sin>
                          <sin>
                            <div>
                              <mul>
                                <sub>
                                  <const value="0.33622064103386107" />
                                  <lrf />
                                </sub>
                                <sin>
                                  <segment_id />
                                </sin>
                              </mul>
                              <sin>
                                <div>
                                  <const value="0.9810871359424629" />
                                  <segment_id />
                                </div>
                              </sin>
                            </div>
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
  <entry stage="2" rank="9" fitness="79.46376677065481" generation="6" index="28" scene="corridor" terrain="rough" map_seed="3072502309623132951" trial_seeds="8383738889791843449">
    <genome version="2">
      <lrf orientation="180" range="10" threshold="238" />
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
                  <segment_id />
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
              <lrf />
              <div>
                <lrf />
                <mul>
                  <cos>
                    <lrf />
                  </cos>
                  <add>
                    <cos>
                      <cos>
                        <lrf />
                      </cos>
                    </cos>
                    <sub>
                      <sin>
                        <time />
                      </sin>
                      <sin>
                        <pi />
                      </sin>
                    </sub>
                  </add>
                </mul>
              </div>
            </sub>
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
            <sub>
              <cos>
                <pi />
              </cos>
              <sin>
                <time />
              </sin>
            </sub>
          </mul>
        </sub>
      </vertical>
    </genome>
  </entry>
</hall_of_fame>
