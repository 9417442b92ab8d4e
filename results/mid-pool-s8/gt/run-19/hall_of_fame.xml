<?xml version="1.0" encoding="UTF-8"?>
<hall_of_fame version="1" size="10" aggregate="mean">
  <entry stage="2" rank="0" fitness="84.9532708047903" generation="15" index="31" scene="corridor" terrain="rough" map_seed="3606482824953166370" trial_seeds="675635394758678367">
    <genome version="2">
      <lrf orientation="107" range="81" threshold="223" />
      <horizontal>
        <sub>
          <div>
            <sin>
              <time />
            </sin>
            <sub>
              <sin>
                <cos>
                  <cos>
                    <const value="0.9815367686755034" />
                  </cos>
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
            <sin>
              <time />
            </sin>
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
                    <sub>
                      <mul>
                        <sub>
                          <div>
                            <const value="0.5359892660768604" />
                            <lrf />
                          </div>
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
                        </sub>
                        <sin>
                          <sin>
                            <div>
                              <div>
                                <mul>
                                  <const value="1.746671300464732" />
                                  <pi />
                                </mul>
                                <sin>
                                  <time />
                                </sin>
                              </div>
                              <sin>
                                <cos>
                                  <const value="0.09860105348671588" />
                                </cos>
                              </sin>
                            </div>
                          </sin>
                        </sin>
                      </mul>
                      <div>
                        <adf />
                        <const value="0.5318463826503388" />
                      </div>
                    </sub>
                  </sub>
                </sin>
              </cos>
            </sub>
          </cos>
          <mul>
            <lrf />
            <mul>
              <const value="1.0101297002826977" />
              <sin>
                <pi />
              </sin>
            </mul>
          </mul>
        </add>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="1" fitness="83.59160409125028" generation="4" index="24" scene="corridor" terrain="rough" map_seed="7015345933261125325" trial_seeds="14679921324368430730">
    <genome version="2">
      <lrf orientation="89" range="10" threshold="194" />
      <horizontal>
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
                  <sub>
                    <mul>
                      <time />
                      <sin>
                        <mul>
                          <add>
                            <time />
                            <segment_id />
                          </add>
                          <sin>
                            <pi />
                          </sin>
                        </mul>
                      </sin>
                    </mul>
                    <div>
                      <adf />
                      <const value="0.5318463826503388" />
                    </div>
                  </sub>
                </sub>
              </sin>
            </cos>
          </sub>
        </cos>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="2" fitness="83.49201854120518" generation="16" index="8" scene="corridor" terrain="rough" map_seed="5866536445911566123" trial_seeds="12433629866786502879">
    <genome version="2">
      <lrf orientation="107" range="81" threshold="223" />
      <horizontal>
        <sub>
          <div>
            <sin>
              <time />
            </sin>
            <sub>
              <sin>
                <cos>
                  <cos>
                    <const value="0.9815367686755034" />
                  </cos>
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
            <sin>
              <time />
            </sin>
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
                      <const value="0.9026762387436846" />
                    </cos>
                  </sub>
                </sin>
              </cos>
            </sub>
          </cos>
          <mul>
            <lrf />
            <mul>
              <const value="1.0101297002826977" />
              <sin>
                <pi />
              </sin>
            </mul>
          </mul>
        </add>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="3" fitness="83.2050033838123" generation="6" index="44" scene="corridor" terrain="rough" map_seed="3391304678443110458" trial_seeds="10107479280620666617">
    <genome version="2">
      <lrf orientation="107" range="81" threshold="170" />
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
              <time />
              <add>
                <cos>
                  <const value="1.5348438297844436" />
                </cos>
                <div>
                  <cos>
                    <cos>
                      <time />
                    </cos>
                  </cos>
                  <mul>
                    <cos>
                      <pi />
                    </cos>
                    <sin>
                      <time />
                    </sin>
                  </mul>
                </div>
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
                <sin>
                  <sub>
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
                    <sub>
                      <mul>
                        <sub>
                          <div>
                            <const value="0.5359892660768604" />
                            <lrf />
                          </div>
                          <sin>
                            <lrf />
                          </sin>
                        </sub>
                        <sin>
                          <sin>
                            <div>
                              <div>
                                <mul>
                                  <const value="1.746671300464732" />
                                  <pi />
                                </mul>
                                <sin>
                                  <time />
                                </sin>
                              </div>
                              <sin>
                                <cos>
                                  <const value="0.09860105348671588" />
                                </cos>
                              </sin>
                            </div>
                          </sin>
                        </sin>
                      </mul>
                      <div>
                        <adf />
                        <const value="0.5318463826503388" />
                      </div>
                    </sub>
                  </sub>
                </sin>
              </cos>
            </sub>
          </cos>
          <mul>
            <lrf />
            <mul>
              <const value="1.0101297002826977" />
              <sin>
                <pi />
              </sin>
            </mul>
          </mul>
        </add>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="4" fitness="82.7072515249121" generation="7" index="32" scene="corridor" terrain="rough" map_seed="4095839330615242819" trial_seeds="17075702054989108878">
    <genome version="2">
      <lrf orientation="107" range="81" threshold="214" />
      <horizontal>
        <sub>
          <div>
            <sin>
              <time />
            </sin>
            <sub>
              <sin>
                <cos>
                  <cos>
                    <const value="0.9815367686755034" />
                  </cos>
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
              <time />
              <add>
                <cos>
                  <const value="1.5348438297844436" />
                </cos>
                <div>
                  <cos>
                    <cos>
                      <time />
                    </cos>
                  </cos>
                  <mul>
                    <cos>
                      <pi />
                    </cos>
                    <sin>
                      <time />
                    </sin>
                  </mul>
                </div>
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
                    <sub>
                      <mul>
                        <sub>
                          <div>
                            <const value="0.5359892660768604" />
                            <lrf />
                          </div>
                          <sin>
                            <lrf />
                          </sin>
                        </sub>
                        <sin>
                          <sin>
                            <div>
                              <div>
                                <mul>
                                  <const value="1.746671300464732" />
                                  <pi />
                                </mul>
                                <sin>
                                  <time />
                                </sin>
                              </div>
                              <sin>
                                <cos>
                                  <const value="0.09860105348671588" />
                                </cos>
                              </sin>
                            </div>
                          </sin>
                        </sin>
                      </mul>
                      <div>
                        <adf />
                        <const value="0.5318463826503388" />
                      </div>
                    </sub>
                  </sub>
                </sin>
              </cos>
            </sub>
          </cos>
          <mul>
            <lrf />
            <mul>
              <const value="1.0101297002826977" />
              <sin>
                <pi />
              </sin>
            </mul>
          </mul>
        </add>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="5" fitness="81.95059055619973" generation="4" index="26" scene="corridor" terrain="rough" map_seed="7015345933261125325" trial_seeds="14679921324368430730">
    <genome version="2">
      <lrf orientation="89" range="10" threshold="223" />
      <horizontal>
        <div>
          <sin>
            <time />
          </sin>
          <sub>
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
                  <time />
                  <add>
                    <cos>
                      <const value="1.5348438297844436" />
                    </cos>
                    <div>
                      <cos>
                        <cos>
                          <time />
                        </cos>
                      </cos>
                      <mul>
                        <cos>
                          <pi />
                        </cos>
                        <sin>
                          <time />
                        </sin>
                      </mul>
                    </div>
                  </add>
                </mul>
              </mul>
            </sub>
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
                  <sub>
                    <mul>
                      <time />
                      <sin>
                        <mul>
                          <add>
                            <time />
                            <segment_id />
                          </add>
                          <sin>
                            <pi />
                          </sin>
                        </mul>
                      </sin>
                    </mul>
                    <div>
                      <adf />
                      <const value="0.5318463826503388" />
                    </div>
                  </sub>
                </sub>
              </sin>
            </cos>
          </sub>
        </cos>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="6" fitness="81.2124459097317" generation="2" index="1" scene="corridor" terrain="rough" map_seed="784548439254244785" trial_seeds="1350792009755845057">
    <genome version="2">
      <lrf orientation="107" range="248" threshold="151" />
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
              <time />
              <add>
                <cos>
                  <const value="1.5348438297844436" />
                </cos>
                <div>
                  <cos>
                    <cos>
                      <time />
                    </cos>
                  </cos>
                  <mul>
                    <cos>
                      <pi />
                    </cos>
                    <sin>
                      <time />
                    </sin>
                  </mul>
                </div>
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
                    <sub>
                      <mul>
                        <sub>
                          <div>
                            <const value="0.5359892660768604" />
                            <lrf />
                          </div>
                          <sin>
                            <lrf />
                          </sin>
                        </sub>
                        <sin>
                          <sin>
                            <div>
                              <div>
                                <mul>
                                  <const value="1.746671300464732" />
                                  <pi />
                                </mul>
                                <sin>
                                  <time />
                                </sin>
                              </div>
                              <sin>
                                <cos>
                                  <const value="0.09860105348671588" />
                                </cos>
                              </sin>
                            </div>
                          </sin>
                        </sin>
                      </mul>
                      <div>
                        <adf />
                        <const value="0.5318463826503388" />
                      </div>
                    </sub>
                  </sub>
                </sin>
              </cos>
            </sub>
          </cos>
          <mul>
            <lrf />
            <mul>
              <const value="1.0101297002826977" />
              <sin>
                <mul>
                  <mul>
                    <div>
                      <segment_id />
                      <lrf />
                    </div>
                    <sin>
                      <pi />
                    </sin>
                  </mul>
                  <sin>
                    <cos>
                      <add>
                        <sub>
                          <sub>
                            <cos>
                              <lrf />
                            </cos>
                            <sub>
                              <cos>
                                <segment_id />
                              </cos>
                              <lrf />
                            </sub>
                          </sub>
                          <add>
                            <pi />
                            <adf />
                          </add>
                        </sub>
                        <div>
                          <add>
                            <pi />
                            <cos>
                              <cos>
                                <adf />
                              </cos>
                            </cos>
                          </add>
                          <add>
                            <const value="0.39991154990317246" />
                            <time />
                          </add>
                        </div>
                      </add>
                    </cos>
                  </sin>
                </mul>
              </sin>
            </mul>
          </mul>
        </add>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="7" fitness="80.18461650929183" generation="14" index="30" scene="corridor" terrain="rough" map_seed="3388778376584232664" trial_seeds="14386443914014762869">
    <genome version="2">
      <lrf orientation="234" range="200" threshold="223" />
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
            <add>
              <sin>
                <sin>
                  <segment_id />
                </sin>
              </sin>
              <mul>
                <cos>
                  <time />
                </cos>
                <cos>
                  <lrf />
                </cos>
              </mul>
            </add>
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
                <sin>
                  <sub>
                    <mul>
                      <mul>
                        <sin>
                          <cos>
                            <mul>
                              <sin>
                                <pi />
                              </sin>
                              <div>
                                <sub>
                                  <pi />
                                  <cos>
                                    <cos>
                                      <const value="1.664391730281856" />
                                    </cos>
                                  </cos>
                                </sub>
                                <add>
                                  <const value="0.2683009801660219" />
                                  <time />
                                </add>
                              </div>
                            </mul>
                          </cos>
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
                    <sub>
                      <mul>
                        <time />
                        <sin>
                          <sin>
                            <segment_id />
                          </sin>
                        </sin>
                      </mul>
                      <div>
                        <adf />
                        <const value="0.5318463826503388" />
                      </div>
                    </sub>
                  </sub>
                </sin>
              </cos>
            </sub>
          </cos>
          <mul>
            <lrf />
            <sub>
              <adf />
              <sin>
                <add>
                  <div>
                    <sub>
                      <lrf />
                      <const value="0.021042265923790104" />
                    </sub>
                    <sin>
                      <adf />
                    </sin>
                  </div>
                  <sin>
                    <cos>
                      <mul>
                        <sub>
                          <mul>
                            <segment_id />
                            <adf />
                          </mul>
                          <sin>
                            <segment_id />
                          </sin>
                        </sub>
                        <div>
                          <sub>
                            <pi />
                            <cos>
                              <cos>
                                <const value="1.664391730281856" />
                              </cos>
                            </cos>
                          </sub>
                          <add>
                            <const value="0.2683009801660219" />
                            <time />
                          </add>
                        </div>
                      </mul>
                    </cos>
                  </sin>
                </add>
              </sin>
            </sub>
          </mul>
        </add>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="8" fitness="79.89039813654955" generation="16" index="10" scene="corridor" terrain="rough" map_seed="5866536445911566123" trial_seeds="12433629866786502879">
    <genome version="2">
      <lrf orientation="234" range="200" threshold="223" />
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
            <add>
              <sin>
                <sin>
                  <segment_id />
                </sin>
              </sin>
              <mul>
                <cos>
                  <time />
                </cos>
                <cos>
                  <lrf />
                </cos>
              </mul>
            </add>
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
                <sin>
                  <mul>
                    <sin>
                      <pi />
                    </sin>
                    <const value="1.7431371285049166" />
                  </mul>
                </sin>
              </cos>
            </sub>
          </cos>
          <mul>
            <lrf />
            <sub>
              <adf />
              <sin>
                <add>
                  <div>
                    <sub>
                      <lrf />
                      <const value="0.021042265923790104" />
                    </sub>
                    <sin>
                      <adf />
                    </sin>
                  </div>
                  <sin>
                    <cos>
                      <mul>
                        <sub>
                          <mul>
                            <segment_id />
                            <adf />
                          </mul>
                          <sin>
                            <segment_id />
                          </sin>
                        </sub>
                        <div>
                          <sub>
                            <pi />
                            <cos>
                              <cos>
                                <const value="1.664391730281856" />
                              </cos>
                            </cos>
                          </sub>
                          <add>
                            <const value="0.2683009801660219" />
                            <time />
                          </add>
                        </div>
                      </mul>
                    </cos>
                  </sin>
                </add>
              </sin>
            </sub>
          </mul>
        </add>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="9" fitness="79.73956293067778" generation="9" index="4" scene="corridor" terrain="rough" map_seed="7889309514037605833" trial_seeds="2708284444991235519">
    <genome version="2">
      <lrf orientation="107" range="248" threshold="223" />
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
              <time />
              <add>
                <cos>
                  <const value="1.5348438297844436" />
                </cos>
                <div>
                  <cos>
                    <cos>
                      <time />
                    </cos>
                  </cos>
                  <mul>
                    <cos>
                      <pi />
                    </cos>
                    <sin>
                      <time />
                    </sin>
                  </mul>
                </div>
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
                <sin>
                  <sub>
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
                    <sub>
                      <mul>
                        <sub>
                          <div>
                            <const value="0.5359892660768604" />
                            <lrf />
                          </div>
                          <sin>
                            <lrf />
                          </sin>
                        </sub>
                        <sin>
                          <sin>
                            <div>
                              <div>
                                <mul>
                                  <const value="1.746671300464732" />
                                  <pi />
                                </mul>
                                <sin>
                                  <time />
                                </sin>
                              </div>
                              <sin>
                                <cos>
                                  <const value="0.09860105348671588" />
                                </cos>
                              </sin>
                            </div>
                          </sin>
                        </sin>
                      </mul>
                      <div>
                        <adf />
                        <const value="0.5318463826503388" />
                      </div>
                    </sub>
                  </sub>
                </sin>
              </cos>
            </sub>
          </cos>
          <mul>
            <lrf />
            <mul>
              <const value="1.0101297002826977" />
              <sin>
                <pi />
              </sin>
            </mul>
          </mul>
        </add>
      </vertical>
    </genome>
  </entry>
</hall_of_fame>
