<?xml version="1.0" encoding="UTF-8"?>
<hall_of_fame version="1" size="10" aggregate="mean">
  <entry stage="2" rank="0" fitness="95.36437781249633" generation="4" index="25" scene="corridor" terrain="rough" map_seed="1938441090381519709" trial_seeds="7615481905840092561">
    <genome version="2">
      <lrf orientation="240" range="27" threshold="225" />
      <horizontal>
        <sub>
          <div>
            <sin>
              <time />
            </sin>
            <sub>
              <sin>
                <cos>
                  <lrf />
                </cos>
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
              <const value="1.322569183212032" />
              <add>
                <cos>
                  <segment_id />
                </cos>
                <add>
                  <sin>
                    <segment_id />
                  </sin>
                  <sub>
                    <cos>
                      <time />
                    </cos>
                    <sin>
                      <time />
                    </sin>
                  </sub>
                </add>
              </add>
            </mul>
          </mul>
        </sub>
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
                              <add>
                                <time />
                                <segment_id />
                              </add>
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
            <mul>
              <add>
                <const value="1.8960068628573297" />
                <time />
              </add>
              <sin>
                <mul>
                  <pi />
                  <lrf />
                </mul>
              </sin>
            </mul>
          </mul>
        </add>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="1" fitness="86.9758152139266" generation="9" index="0" scene="corridor" terrain="rough" map_seed="3783262758415754407" trial_seeds="15231898414211888577">
    <genome version="2">
      <lrf orientation="240" range="27" threshold="225" />
      <horizontal>
        <sub>
          <div>
            <sin>
              <time />
            </sin>
            <sub>
              <sin>
                <cos>
                  <lrf />
                </cos>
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
              <const value="1.322569183212032" />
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
                      <time />
                      <cos>
                        <const value="1.598750241797609" />
                      </cos>
                    </div>
                  </sub>
                </div>
                <add>
                  <sin>
                    <segment_id />
                  </sin>
                  <sub>
                    <cos>
                      <time />
                    </cos>
                    <sin>
                      <cos>
                        <lrf />
                      </cos>
                    </sin>
                  </sub>
                </add>
              </add>
            </mul>
          </mul>
        </sub>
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
                              <add>
                                <time />
                                <segment_id />
                              </add>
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
            <mul>
              <add>
                <const value="1.8960068628573297" />
                <time />
              </add>
              <sin>
                <mul>
                  <pi />
                  <lrf />
                </mul>
              </sin>
            </mul>
          </mul>
        </add>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="2" fitness="85.2903572208783" generation="11" index="42" scene="corridor" terrain="rough" map_seed="7725340693063527230" trial_seeds="6268284831161825452">
    <genome version="2">
      <lrf orientation="240" range="27" threshold="225" />
      <horizontal>
        <sub>
          <div>
            <sin>
              <time />
            </sin>
            <sub>
              <sin>
                <cos>
                  <lrf />
                </cos>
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
              <const value="1.322569183212032" />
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
                      <time />
                      <cos>
                        <const value="1.598750241797609" />
                      </cos>
                    </div>
                  </sub>
                </div>
                <add>
                  <sin>
                    <segment_id />
                  </sin>
                  <sub>
                    <cos>
                      <time />
                    </cos>
                    <sin>
                      <cos>
                        <lrf />
                      </cos>
                    </sin>
                  </sub>
                </add>
              </add>
            </mul>
          </mul>
        </sub>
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
                      <add>
                        <time />
                        <segment_id />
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
                              <add>
                                <time />
                                <segment_id />
                              </add>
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
            <mul>
              <add>
                <const value="1.8960068628573297" />
                <time />
              </add>
              <sin>
                <mul>
                  <pi />
                  <lrf />
                </mul>
              </sin>
            </mul>
          </mul>
        </add>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="3" fitness="85.28298440323769" generation="11" index="0" scene="corridor" terrain="rough" map_seed="7725340693063527230" trial_seeds="6268284831161825452">
    <genome version="2">
      <lrf orientation="240" range="27" threshold="225" />
      <horizontal>
        <sub>
          <div>
            <sin>
              <time />
            </sin>
            <sub>
              <sin>
                <cos>
                  <lrf />
                </cos>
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
              <const value="1.322569183212032" />
              <add>
                <cos>
                  <segment_id />
                </cos>
                <sin>
                  <segment_id />
                </sin>
              </add>
            </mul>
          </mul>
        </sub>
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
                      <mul>
                        <div>
                          <div>
                            <lrf />
                            <const value="1.516775345837981" />
                          </div>
                          <sin>
                            <pi />
                          </sin>
                        </div>
                        <sin>
                          <cos>
                            <mul>
                              <add>
                                <div>
                                  <cos>
                                    <time />
                                  </cos>
                                  <div>
                                    <cos>
                                      <segment_id />
                                    </cos>
                                    <adf />
                                  </div>
                                </div>
                                <sub>
                                  <adf />
                                  <adf />
                                </sub>
                              </add>
                              <add>
                                <sub>
                                  <lrf />
                                  <cos>
                                    <cos>
                                      <const value="0.10658489721556608" />
                                    </cos>
                                  </cos>
                                </sub>
                                <mul>
                                  <time />
                                  <lrf />
                                </mul>
                              </add>
                            </mul>
                          </cos>
                        </sin>
                      </mul>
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
                              <add>
                                <time />
                                <segment_id />
                              </add>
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
            <mul>
              <cos>
                <const value="0.9026762387436846" />
              </cos>
              <sin>
                <mul>
                  <pi />
                  <lrf />
                </mul>
              </sin>
            </mul>
          </mul>
        </add>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="4" fitness="85.1363060101163" generation="19" index="20" scene="corridor" terrain="rough" map_seed="5838879692341890727" trial_seeds="1849365319697988963">
    <genome version="2">
      <lrf orientation="240" range="27" threshold="225" />
      <horizontal>
        <sub>
          <div>
            <sin>
              <time />
            </sin>
            <sub>
              <sin>
                <cos>
                  <lrf />
                </cos>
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
              <const value="1.322569183212032" />
              <cos>
                <const value="1.598750241797609" />
              </cos>
            </mul>
          </mul>
        </sub>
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
                      <mul>
                        <div>
                          <div>
                            <lrf />
                            <const value="1.516775345837981" />
                          </div>
                          <sin>
                            <pi />
                          </sin>
                        </div>
                        <sin>
                          <cos>
                            <mul>
                              <time />
                              <lrf />
                            </mul>
                          </cos>
                        </sin>
                      </mul>
                      <cos>
                        <const value="0.9026762387436846" />
                      </cos>
                    </add>
                    <cos>
                      <sin>
                        <add>
                          <time />
                          <segment_id />
                        </add>
                      </sin>
                    </cos>
                  </sub>
                </cos>
              </cos>
            </sub>
          </cos>
          <mul>
            <lrf />
            <mul>
              <cos>
                <const value="0.9026762387436846" />
              </cos>
              <sin>
                <mul>
                  <pi />
                  <lrf />
                </mul>
              </sin>
            </mul>
          </mul>
        </add>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="5" fitness="83.44640007424024" generation="18" index="15" scene="corridor" terrain="rough" map_seed="5250201749011435537" trial_seeds="8295119781070808841">
    <genome version="2">
      <lrf orientation="240" range="179" threshold="248" />
      <horizontal>
        <sub>
          <div>
            <sin>
              <time />
            </sin>
            <sub>
              <sin>
                <cos>
                  <lrf />
                </cos>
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
              <const value="1.322569183212032" />
              <add>
                <div>
                  <sin>
                    <time />
                  </sin>
                  <sub>
                    <sin>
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
                    </sin>
                    <div>
                      <time />
                      <cos>
                        <const value="1.598750241797609" />
                      </cos>
                    </div>
                  </sub>
                </div>
                <add>
                  <cos>
                    <segment_id />
                  </cos>
                  <div>
                    <sin>
                      <segment_id />
                    </sin>
                    <cos>
                      <const value="1.598750241797609" />
                    </cos>
                  </div>
                </add>
              </add>
            </mul>
          </mul>
        </sub>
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
                  <sin>
                    <segment_id />
                  </sin>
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
                            <sin>
                              <add>
                                <time />
                                <segment_id />
                              </add>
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
            <mul>
              <add>
                <const value="1.8960068628573297" />
                <time />
              </add>
              <sin>
                <mul>
                  <pi />
                  <lrf />
                </mul>
              </sin>
            </mul>
          </mul>
        </add>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="6" fitness="83.44640007424024" generation="18" index="49" scene="corridor" terrain="rough" map_seed="5250201749011435537" trial_seeds="8295119781070808841">
    <genome version="2">
      <lrf orientation="240" range="179" threshold="248" />
      <horizontal>
        <sub>
          <div>
            <sin>
              <time />
            </sin>
            <sub>
              <sin>
                <cos>
                  <lrf />
                </cos>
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
              <const value="1.322569183212032" />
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
                      <time />
                      <cos>
                        <const value="1.598750241797609" />
                      </cos>
                    </div>
                  </sub>
                </div>
                <add>
                  <cos>
                    <segment_id />
                  </cos>
                  <div>
                    <sin>
                      <segment_id />
                    </sin>
                    <cos>
                      <const value="1.598750241797609" />
                    </cos>
                  </div>
                </add>
              </add>
            </mul>
          </mul>
        </sub>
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
                  <sin>
                    <segment_id />
                  </sin>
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
                            <sin>
                              <add>
                                <time />
                                <segment_id />
                              </add>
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
            <mul>
              <add>
                <const value="1.8960068628573297" />
                <time />
              </add>
              <sin>
                <mul>
                  <pi />
                  <lrf />
                </mul>
              </sin>
            </mul>
          </mul>
        </add>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="7" fitness="83.03534878431849" generation="14" index="5" scene="corridor" terrain="rough" map_seed="5792051320278781515" trial_seeds="6870863089363805039">
    <genome version="2">
      <lrf orientation="240" range="27" threshold="225" />
      <horizontal>
        <sub>
          <div>
            <sin>
              <time />
            </sin>
            <sub>
              <sin>
                <cos>
                  <lrf />
                </cos>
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
              <const value="1.322569183212032" />
              <add>
                <cos>
                  <segment_id />
                </cos>
                <sin>
                  <segment_id />
                </sin>
              </add>
            </mul>
          </mul>
        </sub>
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
                      <mul>
                        <div>
                          <div>
                            <lrf />
                            <const value="1.516775345837981" />
                          </div>
                          <sin>
                            <pi />
                          </sin>
                        </div>
                        <sin>
                          <cos>
                            <mul>
                              <add>
                                <div>
                                  <cos>
                                    <time />
                                  </cos>
                                  <div>
                                    <cos>
                                      <segment_id />
                                    </cos>
                                    <adf />
                                  </div>
                                </div>
                                <sub>
                                  <adf />
                                  <adf />
                                </sub>
                              </add>
                              <add>
                                <sub>
                                  <lrf />
                                  <cos>
                                    <cos>
                                      <const value="0.10658489721556608" />
                                    </cos>
                                  </cos>
                                </sub>
                                <mul>
                                  <time />
                                  <lrf />
                                </mul>
                              </add>
                            </mul>
                          </cos>
                        </sin>
                      </mul>
                      <cos>
                        <const value="0.9026762387436846" />
                      </cos>
                    </add>
                    <cos>
                      <sin>
                        <add>
                          <time />
                          <segment_id />
                        </add>
                      </sin>
                    </cos>
                  </sub>
                </cos>
              </cos>
            </sub>
          </cos>
          <mul>
            <lrf />
            <mul>
              <cos>
                <const value="0.9026762387436846" />
              </cos>
              <sin>
                <mul>
                  <pi />
                  <lrf />
                </mul>
              </sin>
            </mul>
          </mul>
        </add>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="8" fitness="82.545302265645" generation="17" index="37" scene="corridor" terrain="rough" map_seed="4362648344135336241" trial_seeds="8619267309501015342">
    <genome version="2">
      <lrf orientation="240" range="27" threshold="225" />
      <horizontal>
        <sub>
          <div>
            <sin>
              <time />
            </sin>
            <sub>
              <sin>
                <sin>
                  <cos>
                    <lrf />
                  </cos>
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
              <const value="1.322569183212032" />
              <add>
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
                  <sin>
                    <segment_id />
                  </sin>
                </add>
                <add>
                  <sin>
                    <segment_id />
                  </sin>
                  <sub>
                    <cos>
                      <time />
                    </cos>
                    <sin>
                      <const value="1.598750241797609" />
                    </sin>
                  </sub>
                </add>
              </add>
            </mul>
          </mul>
        </sub>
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
                              <add>
                                <time />
                                <segment_id />
                              </add>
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
            <mul>
              <add>
                <const value="1.8960068628573297" />
                <time />
              </add>
              <sin>
                <mul>
                  <pi />
                  <lrf />
                </mul>
              </sin>
            </mul>
          </mul>
        </add>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="9" fitness="82.49314909856466" generation="17" index="3" scene="corridor" terrain="rough" map_seed="4362648344135336241" trial_seeds="8619267309501015342">
    <genome version="2">
      <lrf orientation="240" range="27" threshold="225" />
      <horizontal>
        <sub>
          <div>
            <sin>
              <time />
            </sin>
            <sub>
              <sin>
                <cos>
                  <lrf />
                </cos>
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
              <const value="1.322569183212032" />
              <add>
                <cos>
                  <segment_id />
                </cos>
                <sin>
                  <segment_id />
                </sin>
              </add>
            </mul>
          </mul>
        </sub>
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
                      <mul>
                        <div>
                          <div>
                            <lrf />
                            <const value="1.516775345837981" />
                          </div>
                          <sin>
                            <pi />
                          </sin>
                        </div>
                        <sin>
                          <cos>
                            <mul>
                              <time />
                              <lrf />
                            </mul>
                          </cos>
                        </sin>
                      </mul>
                      <cos>
                        <const value="0.9026762387436846" />
                      </cos>
                    </add>
                    <cos>
                      <sin>
                        <add>
                          <time />
                          <segment_id />
                        </add>
                      </sin>
                    </cos>
                  </sub>
                </cos>
              </cos>
            </sub>
          </cos>
          <mul>
            <lrf />
            <mul>
              <cos>
                <const value="0.9026762387436846" />
              </cos>
              <sin>
                <mul>
                  <pi />
                  <lrf />
                </mul>
              </sin>
            </mul>
          </mul>
        </add>
      </vertical>
    </genome>
  </entry>
</hall_of_fame>
