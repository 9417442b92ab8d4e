<?xml version="1.0" encoding="UTF-8"?>
<hall_of_fame version="1" size="10" aggregate="mean">
  <entry stage="2" rank="0" fitness="103.6955435651971" generation="4" index="48" scene="corridor" terrain="rough" map_seed="4631120545898578068" trial_seeds="3545183852701191727">
    <genome version="2">
      <lrf orientation="184" range="50" threshold="154" />
      <horizontal>
        <add>
          <div>
            <sin>
              <time />
            </sin>
            <sub>
              <cos>
                <lrf />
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
                <add>
                  <cos>
                    <cos>
                      <const value="0.15537235416585204" />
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
                            <sin>
                              <sin>
                                <div>
                                  <sub>
                                    <mul>
                                      <lrf />
                                      <time />
                                    </mul>
                                    <sin>
                                      <lrf />
                                    </sin>
                                  </sub>
                                  <sin>
                                    <sin>
                                      <div>
                                        <div>
                                          <mul>
                                            <segment_id />
                                            <const value="0.18340859507788165" />
                                          </mul>
                                          <sin>
                                            <lrf />
                                          </sin>
                                        </div>
                                        <sin>
                                          <cos>
                                            <adf />
                                          </cos>
                                        </sin>
                                      </div>
                                    </sin>
                                  </sin>
                                </div>
                              </sin>
                            </sin>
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
            <div>
              <const value="0.4336271926206039" />
              <sin>
                <add>
                  <div>
                    <mul>
                      <const value="1.8035373965684554" />
                      <pi />
                    </mul>
                    <sin>
                      <segment_id />
                    </sin>
                  </div>
                  <sin>
                    <sin>
                      <add>
                        <sub>
                          <div>
                            <segment_id />
                            <lrf />
                          </div>
                          <sin>
                            <pi />
                          </sin>
                        </sub>
                        <sin>
                          <sin>
                            <add>
                              <sub>
                                <div>
                                  <segment_id />
                                  <lrf />
                                </div>
                                <sin>
                                  <adf />
                                </sin>
                              </sub>
                              <sin>
                                <cos>
                                  <lrf />
                                </cos>
                              </sin>
                            </add>
                          </sin>
                        </sin>
                      </add>
                    </sin>
                  </sin>
                </add>
              </sin>
            </div>
          </mul>
        </sub>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="1" fitness="102.34004797535086" generation="18" index="0" scene="corridor" terrain="rough" map_seed="1953530716105431249" trial_seeds="3334005139421475504">
    <genome version="2">
      <lrf orientation="93" range="164" threshold="251" />
      <horizontal>
        <sub>
          <div>
            <sin>
              <segment_id />
            </sin>
            <sub>
              <sin>
                <sin>
                  <segment_id />
                </sin>
              </sin>
              <div>
                <div>
                  <sub>
                    <lrf />
                    <segment_id />
                  </sub>
                  <div>
                    <sin>
                      <segment_id />
                    </sin>
                    <cos>
                      <const value="1.598750241797609" />
                    </cos>
                  </div>
                </div>
                <cos>
                  <const value="1.598750241797609" />
                </cos>
              </div>
            </sub>
          </div>
          <mul>
            <lrf />
            <div>
              <sub>
                <const value="0.11317590068984962" />
                <lrf />
              </sub>
              <sub>
                <cos>
                  <segment_id />
                </cos>
                <mul>
                  <cos>
                    <sin>
                      <segment_id />
                    </sin>
                  </cos>
                  <mul>
                    <cos>
                      <pi />
                    </cos>
                    <mul>
                      <cos>
                        <time />
                      </cos>
                      <sin>
                        <time />
                      </sin>
                    </mul>
                  </mul>
                </mul>
              </sub>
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
                <sin>
                  <sub>
                    <mul>
                      <mul>
                        <sin>
                          <segment_id />
                        </sin>
                        <mul>
                          <sin>
                            <pi />
                          </sin>
                          <const value="1.7431371285049166" />
                        </mul>
                      </mul>
                      <mul>
                        <segment_id />
                        <const value="1.7431371285049166" />
                      </mul>
                    </mul>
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
                          <adf />
                        </cos>
                      </sub>
                    </cos>
                  </sub>
                </sin>
              </cos>
            </sub>
          </cos>
          <mul>
            <lrf />
            <sin>
              <sin>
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
              </sin>
            </sin>
          </mul>
        </sub>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="2" fitness="102.34004797535086" generation="18" index="7" scene="corridor" terrain="rough" map_seed="1953530716105431249" trial_seeds="3334005139421475504">
    <genome version="2">
      <lrf orientation="93" range="164" threshold="251" />
      <horizontal>
        <sub>
          <div>
            <sin>
              <segment_id />
            </sin>
            <sub>
              <sin>
                <sin>
                  <segment_id />
                </sin>
              </sin>
              <div>
                <div>
                  <sub>
                    <lrf />
                    <segment_id />
                  </sub>
                  <div>
                    <sin>
                      <segment_id />
                    </sin>
                    <cos>
                      <const value="1.598750241797609" />
                    </cos>
                  </div>
                </div>
                <cos>
                  <const value="1.598750241797609" />
                </cos>
              </div>
            </sub>
          </div>
          <mul>
            <lrf />
            <div>
              <sub>
                <const value="0.11317590068984962" />
                <lrf />
              </sub>
              <sub>
                <cos>
                  <segment_id />
                </cos>
                <mul>
                  <cos>
                    <sin>
                      <segment_id />
                    </sin>
                  </cos>
                  <mul>
                    <cos>
                      <pi />
                    </cos>
                    <mul>
                      <cos>
                        <time />
                      </cos>
                      <sin>
                        <time />
                      </sin>
                    </mul>
                  </mul>
                </mul>
              </sub>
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
                <sin>
                  <sub>
                    <mul>
                      <mul>
                        <sin>
                          <segment_id />
                        </sin>
                        <mul>
                          <sin>
                            <pi />
                          </sin>
                          <const value="1.7431371285049166" />
                        </mul>
                      </mul>
                      <mul>
                        <segment_id />
                        <const value="1.7431371285049166" />
                      </mul>
                    </mul>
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
                          <adf />
                        </cos>
                      </sub>
                    </cos>
                  </sub>
                </sin>
              </cos>
            </sub>
          </cos>
          <mul>
            <lrf />
            <sin>
              <sin>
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
                                  <cos>
                                    <const value="1.3052630512945143" />
                                  </cos>
                                </sin>
                              </cos>
                            </sub>
                          </cos>
                        </cos>
                      </sub>
                    </cos>
                  </cos>
                </sub>
              </sin>
            </sin>
          </mul>
        </sub>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="3" fitness="102.34004797535086" generation="18" index="9" scene="corridor" terrain="rough" map_seed="1953530716105431249" trial_seeds="3334005139421475504">
    <genome version="2">
      <lrf orientation="93" range="164" threshold="251" />
      <horizontal>
        <sub>
          <div>
            <sin>
              <segment_id />
            </sin>
            <sub>
              <sin>
                <sin>
                  <segment_id />
                </sin>
              </sin>
              <div>
                <div>
                  <sub>
                    <lrf />
                    <segment_id />
                  </sub>
                  <div>
                    <sin>
                      <segment_id />
                    </sin>
                    <cos>
                      <const value="1.598750241797609" />
                    </cos>
                  </div>
                </div>
                <cos>
                  <const value="1.598750241797609" />
                </cos>
              </div>
            </sub>
          </div>
          <mul>
            <lrf />
            <div>
              <sub>
                <const value="0.11317590068984962" />
                <lrf />
              </sub>
              <sub>
                <cos>
                  <segment_id />
                </cos>
                <mul>
                  <cos>
                    <sin>
                      <segment_id />
                    </sin>
                  </cos>
                  <sin>
                    <segment_id />
                  </sin>
                </mul>
              </sub>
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
                <sin>
                  <sub>
                    <mul>
                      <mul>
                        <sin>
                          <segment_id />
                        </sin>
                        <mul>
                          <sin>
                            <pi />
                          </sin>
                          <const value="1.7431371285049166" />
                        </mul>
                      </mul>
                      <mul>
                        <segment_id />
                        <const value="1.7431371285049166" />
                      </mul>
                    </mul>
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
                          <adf />
                        </cos>
                      </sub>
                    </cos>
                  </sub>
                </sin>
              </cos>
            </sub>
          </cos>
          <mul>
            <lrf />
            <sin>
              <sin>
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
              </sin>
            </sin>
          </mul>
        </sub>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="4" fitness="102.34004797535086" generation="18" index="39" scene="corridor" terrain="rough" map_seed="1953530716105431249" trial_seeds="3334005139421475504">
    <genome version="2">
      <lrf orientation="93" range="164" threshold="232" />
      <horizontal>
        <sub>
          <div>
            <sin>
              <segment_id />
            </sin>
            <sub>
              <sin>
                <sin>
                  <segment_id />
                </sin>
              </sin>
              <div>
                <div>
                  <sub>
                    <lrf />
                    <segment_id />
                  </sub>
                  <div>
                    <sin>
                      <segment_id />
                    </sin>
                    <cos>
                      <const value="1.598750241797609" />
                    </cos>
                  </div>
                </div>
                <cos>
                  <const value="1.598750241797609" />
                </cos>
              </div>
            </sub>
          </div>
          <mul>
            <lrf />
            <div>
              <sub>
                <const value="0.11317590068984962" />
                <lrf />
              </sub>
              <sub>
                <cos>
                  <segment_id />
                </cos>
                <mul>
                  <cos>
                    <sin>
                      <segment_id />
                    </sin>
                  </cos>
                  <mul>
                    <cos>
                      <pi />
                    </cos>
                    <mul>
                      <cos>
                        <time />
                      </cos>
                      <sin>
                        <time />
                      </sin>
                    </mul>
                  </mul>
                </mul>
              </sub>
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
                <sin>
                  <sub>
                    <mul>
                      <mul>
                        <sin>
                          <segment_id />
                        </sin>
                        <mul>
                          <sin>
                            <pi />
                          </sin>
                          <const value="1.7431371285049166" />
                        </mul>
                      </mul>
                      <mul>
                        <segment_id />
                        <const value="1.7431371285049166" />
                      </mul>
                    </mul>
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
                          <adf />
                        </cos>
                      </sub>
                    </cos>
                  </sub>
                </sin>
              </cos>
            </sub>
          </cos>
          <mul>
            <lrf />
            <sin>
              <sin>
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
              </sin>
            </sin>
          </mul>
        </sub>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="5" fitness="92.88735593316156" generation="19" index="33" scene="corridor" terrain="rough" map_seed="2101492889072945706" trial_seeds="1962091538547767218">
    <genome version="2">
      <lrf orientation="214" range="161" threshold="167" />
      <horizontal>
        <add>
          <div>
            <sin>
              <time />
            </sin>
            <sub>
              <cos>
                <lrf />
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
          <mul>
            <lrf />
            <div>
              <sub>
                <lrf />
                <segment_id />
              </sub>
              <div>
                <sin>
                  <segment_id />
                </sin>
                <cos>
                  <const value="1.598750241797609" />
                </cos>
              </div>
            </div>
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
            <add>
              <sin>
                <cos>
                  <const value="1.3052630512945143" />
                </cos>
              </sin>
              <sin>
                <add>
                  <div>
                    <div>
                      <adf />
                      <lrf />
                    </div>
                    <sin>
                      <time />
                    </sin>
                  </div>
                  <sin>
                    <sin>
                      <add>
                        <div>
                          <sub>
                            <segment_id />
                            <const value="1.0129394465643173" />
                          </sub>
                          <sin>
                            <adf />
                          </sin>
                        </div>
                        <sin>
                          <sin>
                            <cos>
                              <const value="1.3052630512945143" />
                            </cos>
                          </sin>
                        </sin>
                      </add>
                    </sin>
                  </sin>
                </add>
              </sin>
            </add>
          </mul>
        </sub>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="6" fitness="90.95494110178925" generation="14" index="40" scene="corridor" terrain="rough" map_seed="8936433197152136656" trial_seeds="11382072196738825074">
    <genome version="2">
      <lrf orientation="214" range="164" threshold="251" />
      <horizontal>
        <add>
          <div>
            <sin>
              <time />
            </sin>
            <sub>
              <cos>
                <lrf />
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
          <mul>
            <lrf />
            <div>
              <sub>
                <lrf />
                <segment_id />
              </sub>
              <div>
                <sin>
                  <segment_id />
                </sin>
                <cos>
                  <const value="1.598750241797609" />
                </cos>
              </div>
            </div>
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
                            <cos>
                              <const value="0.9026762387436846" />
                            </cos>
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
              <sin>
                <cos>
                  <const value="1.3052630512945143" />
                </cos>
              </sin>
              <sin>
                <add>
                  <div>
                    <div>
                      <adf />
                      <lrf />
                    </div>
                    <sin>
                      <time />
                    </sin>
                  </div>
                  <sin>
                    <sin>
                      <add>
                        <div>
                          <sub>
                            <segment_id />
                            <const value="1.0129394465643173" />
                          </sub>
                          <sin>
                            <adf />
                          </sin>
                        </div>
                        <sin>
                          <sin>
                            <cos>
                              <const value="1.3052630512945143" />
                            </cos>
                          </sin>
                        </sin>
                      </add>
                    </sin>
                  </sin>
                </add>
              </sin>
            </add>
          </mul>
        </sub>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="7" fitness="86.42214054365702" generation="12" index="11" scene="corridor" terrain="rough" map_seed="5358583975549364169" trial_seeds="17870787769324516563">
    <genome version="2">
      <lrf orientation="214" range="164" threshold="232" />
      <horizontal>
        <add>
          <div>
            <sin>
              <time />
            </sin>
            <sub>
              <cos>
                <lrf />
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
          <mul>
            <lrf />
            <div>
              <sub>
                <lrf />
                <segment_id />
              </sub>
              <mul>
                <cos>
                  <segment_id />
                </cos>
                <div>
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
            </div>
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
            <add>
              <lrf />
              <sin>
                <add>
                  <div>
                    <div>
                      <adf />
                      <lrf />
                    </div>
                    <sin>
                      <time />
                    </sin>
                  </div>
                  <sin>
                    <sin>
                      <sin>
                        <sin>
                          <add>
                            <sub>
                              <sub>
                                <const value="1.85488261421086" />
                                <lrf />
                              </sub>
                              <sin>
                                <lrf />
                              </sin>
                            </sub>
                            <sin>
                              <pi />
                            </sin>
                          </add>
                        </sin>
                      </sin>
                    </sin>
                  </sin>
                </add>
              </sin>
            </add>
          </mul>
        </sub>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="8" fitness="85.49921868460731" generation="7" index="7" scene="corridor" terrain="rough" map_seed="5696023067338857180" trial_seeds="18041307783754626564">
    <genome version="2">
      <lrf orientation="214" range="161" threshold="42" />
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
            <div>
              <sub>
                <lrf />
                <segment_id />
              </sub>
              <mul>
                <cos>
                  <segment_id />
                </cos>
                <div>
                  <cos>
                    <sub>
                      <mul>
                        <cos>
                          <lrf />
                        </cos>
                        <sin>
                          <segment_id />
                        </sin>
                      </mul>
                      <sin>
                        <time />
                      </sin>
                    </sub>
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
            </div>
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
                        <sin>
                          <cos>
                            <segment_id />
                          </cos>
                        </sin>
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
              <lrf />
              <sin>
                <add>
                  <div>
                    <div>
                      <adf />
                      <lrf />
                    </div>
                    <sin>
                      <time />
                    </sin>
                  </div>
                  <sin>
                    <sin>
                      <add>
                        <div>
                          <sub>
                            <segment_id />
                            <const value="1.0129394465643173" />
                          </sub>
                          <sin>
                            <adf />
                          </sin>
                        </div>
                        <sin>
                          <sin>
                            <cos>
                              <const value="1.3052630512945143" />
                            </cos>
                          </sin>
                        </sin>
                      </add>
                    </sin>
                  </sin>
                </add>
              </sin>
            </add>
          </mul>
        </sub>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="9" fitness="83.80025561100204" generation="10" index="1" scene="corridor" terrain="rough" map_seed="344726259030979620" trial_seeds="15799796970370900707">
    <genome version="2">
      <lrf orientation="214" range="237" threshold="234" />
      <horizontal>
        <add>
          <div>
            <sin>
              <sin>
                <time />
              </sin>
            </sin>
            <sub>
              <cos>
                <lrf />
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
          <mul>
            <lrf />
            <div>
              <sub>
                <lrf />
                <segment_id />
              </sub>
              <mul>
                <cos>
                  <segment_id />
                </cos>
                <div>
                  <cos>
                    <sub>
                      <cos>
                        <pi />
                      </cos>
                      <sin>
                        <time />
                      </sin>
                    </sub>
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
            </div>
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
            <add>
              <lrf />
              <sin>
                <add>
                  <div>
                    <div>
                      <adf />
                      <lrf />
                    </div>
                    <sin>
                      <time />
                    </sin>
                  </div>
                  <sin>
                    <sin>
                      <add>
                        <div>
                          <sub>
                            <segment_id />
                            <add>
                              <div>
                                <div>
                                  <adf />
                                  <lrf />
                                </div>
                                <sin>
                                  <time />
                                </sin>
                              </div>
                              <sin>
                                <sin>
                                  <add>
                                    <div>
                                      <sub>
                                        <segment_id />
                                        <const value="1.0129394465643173" />
                                      </sub>
                                      <sin>
                                        <adf />
                                      </sin>
                                    </div>
                                    <sin>
                                      <sin>
                                        <cos>
                                          <const value="1.3052630512945143" />
                                        </cos>
                                      </sin>
                                    </sin>
                                  </add>
                                </sin>
                              </sin>
                            </add>
                          </sub>
                          <sin>
                            <adf />
                          </sin>
                        </div>
                        <sin>
                          <sin>
                            <cos>
                              <const value="1.3052630512945143" />
                            </cos>
                          </sin>
                        </sin>
                      </add>
                    </sin>
                  </sin>
                </add>
              </sin>
            </add>
          </mul>
        </sub>
      </vertical>
    </genome>
  </entry>
</hall_of_fame>
