<?xml version="1.0" encoding="UTF-8"?>
<hall_of_fame version="1" size="10" aggregate="mean">
  <entry stage="2" rank="0" fitness="89.92286395369794" generation="6" index="20" scene="corridor" terrain="rough" map_seed="4178895366923160593" trial_seeds="4241816945531422609">
    <genome version="2">
      <lrf orientation="149" range="157" threshold="35" />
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
              <segment_id />
              <add>
                <cos>
                  <segment_id />
                </cos>
                <sin>
                  <segment_id />
                </sin>
              </add>
            </sub>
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
            <mul>
              <sin>
                <adf />
              </sin>
              <sin>
                <mul>
                  <mul>
                    <sub>
                      <const value="0.643582919530828" />
                      <adf />
                    </sub>
                    <sin>
                      <lrf />
                    </sin>
                  </mul>
                  <sin>
                    <sin>
                      <mul>
                        <mul>
                          <div>
                            <adf />
                            <const value="0.5384308170753012" />
                          </div>
                          <sin>
                            <lrf />
                          </sin>
                        </mul>
                        <sin>
                          <sin>
                            <mul>
                              <div>
                                <mul>
                                  <segment_id />
                                  <segment_id />
                                </mul>
                                <sin>
                                  <adf />
                                </sin>
                              </div>
                              <sin>
                                <div>
                                  <lrf />
                                  <pi />
                                </div>
                              </sin>
                            </mul>
                          </sin>
                        </sin>
                      </mul>
                    </sin>
                  </sin>
                </mul>
              </sin>
            </mul>
          </mul>
        </add>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="1" fitness="88.99255065462167" generation="4" index="25" scene="corridor" terrain="rough" map_seed="9152400197656117115" trial_seeds="11956223275695858865">
    <genome version="2">
      <lrf orientation="159" range="10" threshold="56" />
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
              <cos>
                <pi />
              </cos>
              <mul>
                <cos>
                  <const value="0.7599506509011316" />
                </cos>
                <div>
                  <cos>
                    <cos>
                      <lrf />
                    </cos>
                  </cos>
                  <add>
                    <cos>
                      <const value="0.21144623222293957" />
                    </cos>
                    <sin>
                      <segment_id />
                    </sin>
                  </add>
                </div>
              </mul>
            </sub>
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
            <add>
              <cos>
                <adf />
              </cos>
              <sin>
                <add>
                  <div>
                    <sub>
                      <segment_id />
                      <pi />
                    </sub>
                    <sin>
                      <segment_id />
                    </sin>
                  </div>
                  <sin>
                    <sin>
                      <add>
                        <sub>
                          <div>
                            <pi />
                            <adf />
                          </div>
                          <sin>
                            <time />
                          </sin>
                        </sub>
                        <sin>
                          <sin>
                            <div>
                              <div>
                                <sub>
                                  <adf />
                                  <pi />
                                </sub>
                                <sin>
                                  <lrf />
                                </sin>
                              </div>
                              <sin>
                                <cos>
                                  <div>
                                    <adf />
                                    <adf />
                                  </div>
                                </cos>
                              </sin>
                            </div>
                          </sin>
                        </sin>
                      </add>
                    </sin>
                  </sin>
                </add>
              </sin>
            </add>
          </mul>
        </add>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="2" fitness="85.66733575507112" generation="14" index="35" scene="corridor" terrain="rough" map_seed="5953635811898375669" trial_seeds="12728058992893183841">
    <genome version="2">
      <lrf orientation="149" range="157" threshold="214" />
      <horizontal>
        <add>
          <lrf />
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
                            <sub>
                              <sin>
                                <sin>
                                  <mul>
                                    <mul>
                                      <mul>
                                        <sub>
                                          <const value="0.643582919530828" />
                                          <adf />
                                        </sub>
                                        <sin>
                                          <lrf />
                                        </sin>
                                      </mul>
                                      <cos>
                                        <const value="0.9026762387436846" />
                                      </cos>
                                    </mul>
                                    <sin>
                                      <sin>
                                        <div>
                                          <sin>
                                            <sin>
                                              <div>
                                                <mul>
                                                  <div>
                                                    <const value="1.7850725579480224" />
                                                    <segment_id />
                                                  </div>
                                                  <mul>
                                                    <div>
                                                      <adf />
                                                      <const value="0.5384308170753012" />
                                                    </div>
                                                    <sin>
                                                      <lrf />
                                                    </sin>
                                                  </mul>
                                                </mul>
                                                <sin>
                                                  <div>
                                                    <lrf />
                                                    <pi />
                                                  </div>
                                                </sin>
                                              </div>
                                            </sin>
                                          </sin>
                                          <sin>
                                            <add>
                                              <pi />
                                              <adf />
                                            </add>
                                          </sin>
                                        </div>
                                      </sin>
                                    </sin>
                                  </mul>
                                </sin>
                              </sin>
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
            <mul>
              <sin>
                <adf />
              </sin>
              <sin>
                <mul>
                  <mul>
                    <sub>
                      <const value="0.643582919530828" />
                      <adf />
                    </sub>
                    <sin>
                      <lrf />
                    </sin>
                  </mul>
                  <sin>
                    <sin>
                      <mul>
                        <mul>
                          <div>
                            <adf />
                            <const value="0.5384308170753012" />
                          </div>
                          <sin>
                            <lrf />
                          </sin>
                        </mul>
                        <sin>
                          <sin>
                            <sin>
                              <sin>
                                <mul>
                                  <mul>
                                    <div>
                                      <adf />
                                      <const value="1.0785260709771594" />
                                    </div>
                                    <sin>
                                      <adf />
                                    </sin>
                                  </mul>
                                  <sin>
                                    <cos>
                                      <time />
                                    </cos>
                                  </sin>
                                </mul>
                              </sin>
                            </sin>
                          </sin>
                        </sin>
                      </mul>
                    </sin>
                  </sin>
                </mul>
              </sin>
            </mul>
          </mul>
        </add>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="3" fitness="84.63269583864906" generation="7" index="3" scene="corridor" terrain="rough" map_seed="3392373168825837907" trial_seeds="10634774342228232244">
    <genome version="2">
      <lrf orientation="149" range="65" threshold="214" />
      <horizontal>
        <add>
          <lrf />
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
                            <sub>
                              <sin>
                                <sin>
                                  <mul>
                                    <sub>
                                      <div>
                                        <pi />
                                        <lrf />
                                      </div>
                                      <sin>
                                        <adf />
                                      </sin>
                                    </sub>
                                    <sin>
                                      <sin>
                                        <div>
                                          <mul>
                                            <div>
                                              <const value="1.7850725579480224" />
                                              <segment_id />
                                            </div>
                                            <sin>
                                              <time />
                                            </sin>
                                          </mul>
                                          <sin>
                                            <add>
                                              <pi />
                                              <adf />
                                            </add>
                                          </sin>
                                        </div>
                                      </sin>
                                    </sin>
                                  </mul>
                                </sin>
                              </sin>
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
            <mul>
              <sin>
                <adf />
              </sin>
              <sin>
                <mul>
                  <mul>
                    <sub>
                      <const value="0.643582919530828" />
                      <adf />
                    </sub>
                    <sin>
                      <lrf />
                    </sin>
                  </mul>
                  <sin>
                    <sin>
                      <mul>
                        <mul>
                          <div>
                            <adf />
                            <const value="0.5384308170753012" />
                          </div>
                          <sin>
                            <lrf />
                          </sin>
                        </mul>
                        <sin>
                          <sin>
                            <mul>
                              <cos>
                                <const value="0.9026762387436846" />
                              </cos>
                              <sin>
                                <div>
                                  <lrf />
                                  <pi />
                                </div>
                              </sin>
                            </mul>
                          </sin>
                        </sin>
                      </mul>
                    </sin>
                  </sin>
                </mul>
              </sin>
            </mul>
          </mul>
        </add>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="4" fitness="80.13131400043224" generation="3" index="25" scene="corridor" terrain="rough" map_seed="2846173067058152298" trial_seeds="9072213472809314724">
    <genome version="2">
      <lrf orientation="159" range="196" threshold="214" />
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
              <cos>
                <pi />
              </cos>
              <mul>
                <cos>
                  <const value="0.7599506509011316" />
                </cos>
                <div>
                  <cos>
                    <cos>
                      <sin>
                        <segment_id />
                      </sin>
                    </cos>
                  </cos>
                  <add>
                    <cos>
                      <const value="0.21144623222293957" />
                    </cos>
                    <sin>
                      <segment_id />
                    </sin>
                  </add>
                </div>
              </mul>
            </sub>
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
            <add>
              <cos>
                <adf />
              </cos>
              <sin>
                <add>
                  <div>
                    <sub>
                      <segment_id />
                      <pi />
                    </sub>
                    <sin>
                      <segment_id />
                    </sin>
                  </div>
                  <sin>
                    <sin>
                      <add>
                        <sub>
                          <div>
                            <pi />
                            <adf />
                          </div>
                          <sin>
                            <time />
                          </sin>
                        </sub>
                        <sin>
                          <sin>
                            <div>
                              <div>
                                <sub>
                                  <adf />
                                  <pi />
                                </sub>
                                <sin>
                                  <lrf />
                                </sin>
                              </div>
                              <sin>
                                <cos>
                                  <div>
                                    <adf />
                                    <adf />
                                  </div>
                                </cos>
                              </sin>
                            </div>
                          </sin>
                        </sin>
                      </add>
                    </sin>
                  </sin>
                </add>
              </sin>
            </add>
          </mul>
        </add>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="5" fitness="79.62508015193913" generation="17" index="10" scene="corridor" terrain="rough" map_seed="2144605792580043150" trial_seeds="14705791394191241396">
    <genome version="2">
      <lrf orientation="149" range="65" threshold="35" />
      <horizontal>
        <add>
          <lrf />
          <div>
            <sin>
              <time />
            </sin>
            <sub>
              <sin>
                <cos>
                  <const value="1.598750241797609" />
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
                            <add>
                              <add>
                                <time />
                                <segment_id />
                              </add>
                              <adf />
                            </add>
                          </sub>
                        </cos>
                      </cos>
                    </sub>
                  </sub>
                </cos>
              </cos>
            </sub>
          </cos>
          <mul>
            <lrf />
            <mul>
              <sin>
                <adf />
              </sin>
              <sin>
                <mul>
                  <mul>
                    <sub>
                      <const value="0.643582919530828" />
                      <adf />
                    </sub>
                    <sin>
                      <lrf />
                    </sin>
                  </mul>
                  <sin>
                    <sin>
                      <mul>
                        <mul>
                          <div>
                            <adf />
                            <const value="0.5384308170753012" />
                          </div>
                          <sin>
                            <lrf />
                          </sin>
                        </mul>
                        <sin>
                          <sin>
                            <sin>
                              <sin>
                                <mul>
                                  <mul>
                                    <div>
                                      <adf />
                                      <const value="1.0785260709771594" />
                                    </div>
                                    <sin>
                                      <adf />
                                    </sin>
                                  </mul>
                                  <sin>
                                    <cos>
                                      <time />
                                    </cos>
                                  </sin>
                                </mul>
                              </sin>
                            </sin>
                          </sin>
                        </sin>
                      </mul>
                    </sin>
                  </sin>
                </mul>
              </sin>
            </mul>
          </mul>
        </add>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="6" fitness="79.56954423927385" generation="17" index="6" scene="corridor" terrain="rough" map_seed="2144605792580043150" trial_seeds="14705791394191241396">
    <genome version="2">
      <lrf orientation="149" range="65" threshold="56" />
      <horizontal>
        <add>
          <lrf />
          <div>
            <sin>
              <time />
            </sin>
            <sub>
              <cos>
                <const value="1.598750241797609" />
              </cos>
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
                            <sub>
                              <const value="0.643582919530828" />
                              <adf />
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
            <mul>
              <sin>
                <adf />
              </sin>
              <sin>
                <mul>
                  <mul>
                    <sub>
                      <const value="0.643582919530828" />
                      <adf />
                    </sub>
                    <sin>
                      <lrf />
                    </sin>
                  </mul>
                  <sin>
                    <sin>
                      <mul>
                        <mul>
                          <div>
                            <adf />
                            <const value="0.5384308170753012" />
                          </div>
                          <sin>
                            <lrf />
                          </sin>
                        </mul>
                        <sin>
                          <sin>
                            <sin>
                              <sin>
                                <mul>
                                  <mul>
                                    <div>
                                      <adf />
                                      <const value="1.0785260709771594" />
                                    </div>
                                    <sin>
                                      <adf />
                                    </sin>
                                  </mul>
                                  <sin>
                                    <cos>
                                      <time />
                                    </cos>
                                  </sin>
                                </mul>
                              </sin>
                            </sin>
                          </sin>
                        </sin>
                      </mul>
                    </sin>
                  </sin>
                </mul>
              </sin>
            </mul>
          </mul>
        </add>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="7" fitness="78.94812693748206" generation="1" index="31" scene="corridor" terrain="rough" map_seed="3913996062376664427" trial_seeds="4593745424561949053">
    <genome version="2">
      <lrf orientation="66" range="65" threshold="240" />
      <horizontal>
        <sub>
          <div>
            <sin>
              <time />
            </sin>
            <sub>
              <sin>
                <cos>
                  <const value="0.09106318119966161" />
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
              <lrf />
              <add>
                <cos>
                  <lrf />
                </cos>
                <div>
                  <cos>
                    <cos>
                      <const value="1.7911805957439604" />
                    </cos>
                  </cos>
                  <add>
                    <cos>
                      <pi />
                    </cos>
                    <sin>
                      <pi />
                    </sin>
                  </add>
                </div>
              </add>
            </mul>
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
            <mul>
              <sub>
                <time />
                <segment_id />
              </sub>
              <sin>
                <mul>
                  <mul>
                    <mul>
                      <segment_id />
                      <lrf />
                    </mul>
                    <sin>
                      <pi />
                    </sin>
                  </mul>
                  <sin>
                    <sin>
                      <mul>
                        <sub>
                          <div>
                            <pi />
                            <lrf />
                          </div>
                          <sin>
                            <adf />
                          </sin>
                        </sub>
                        <sin>
                          <sin>
                            <div>
                              <mul>
                                <div>
                                  <const value="1.7850725579480224" />
                                  <segment_id />
                                </div>
                                <sin>
                                  <time />
                                </sin>
                              </mul>
                              <sin>
                                <add>
                                  <pi />
                                  <adf />
                                </add>
                              </sin>
                            </div>
                          </sin>
                        </sin>
                      </mul>
                    </sin>
                  </sin>
                </mul>
              </sin>
            </mul>
          </mul>
        </sub>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="8" fitness="78.82981701861988" generation="6" index="15" scene="corridor" terrain="rough" map_seed="4178895366923160593" trial_seeds="4241816945531422609">
    <genome version="2">
      <lrf orientation="19" range="196" threshold="214" />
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
            <mul>
              <pi />
              <sub>
                <cos>
                  <segment_id />
                </cos>
                <add>
                  <cos>
                    <cos>
                      <lrf />
                    </cos>
                  </cos>
                  <sub>
                    <cos>
                      <pi />
                    </cos>
                    <sin>
                      <time />
                    </sin>
                  </sub>
                </add>
              </sub>
            </mul>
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
            <add>
              <const value="0.8984601245748705" />
              <sin>
                <mul>
                  <div>
                    <mul>
                      <pi />
                      <adf />
                    </mul>
                    <sin>
                      <pi />
                    </sin>
                  </div>
                  <mul>
                    <sub>
                      <div>
                        <pi />
                        <lrf />
                      </div>
                      <sin>
                        <adf />
                      </sin>
                    </sub>
                    <sin>
                      <sin>
                        <div>
                          <mul>
                            <div>
                              <const value="1.7850725579480224" />
                              <segment_id />
                            </div>
                            <sin>
                              <time />
                            </sin>
                          </mul>
                          <sin>
                            <add>
                              <pi />
                              <adf />
                            </add>
                          </sin>
                        </div>
                      </sin>
                    </sin>
                  </mul>
                </mul>
              </sin>
            </add>
          </mul>
        </sub>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="9" fitness="78.22218221258835" generation="3" index="41" scene="corridor" terrain="rough" map_seed="2846173067058152298" trial_seeds="9072213472809314724">
    <genome version="2">
      <lrf orientation="156" range="212" threshold="35" />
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
            <sub>
              <sub>
                <const value="0.3060737628041581" />
                <time />
              </sub>
              <sub>
                <cos>
                  <pi />
                </cos>
                <div>
                  <cos>
                    <cos>
                      <pi />
                    </cos>
                  </cos>
                  <sub>
                    <cos>
                      <const value="0.31036642978170814" />
                    </cos>
                    <sin>
                      <pi />
                    </sin>
                  </sub>
                </div>
              </sub>
            </sub>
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
                      <adf />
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
            <lrf />
          </mul>
        </add>
      </vertical>
    </genome>
  </entry>
</hall_of_fame>
