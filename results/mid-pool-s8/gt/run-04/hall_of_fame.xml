<?xml version="1.0" encoding="UTF-8"?>
<hall_of_fame version="1" size="10" aggregate="mean">
  <entry stage="2" rank="0" fitness="85.03478671361391" generation="3" index="19" scene="corridor" terrain="rough" map_seed="7413398392636981937" trial_seeds="15747873111395919428">
    <genome version="2">
      <lrf orientation="156" range="80" threshold="122" />
      <horizontal>
        <add>
          <div>
            <sin>
              <time />
            </sin>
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
          </div>
          <mul>
            <lrf />
            <div>
              <segment_id />
              <add>
                <cos>
                  <const value="0.928616747278036" />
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
              </add>
            </div>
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
                    <div>
                      <segment_id />
                      <lrf />
                    </div>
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
                <time />
              </cos>
              <sin>
                <add>
                  <mul>
                    <div>
                      <pi />
                      <pi />
                    </div>
                    <sin>
                      <pi />
                    </sin>
                  </mul>
                  <sin>
                    <sin>
                      <mul>
                        <sub>
                          <sub>
                            <const value="0.1803263564986568" />
                            <adf />
                          </sub>
                          <sin>
                            <adf />
                          </sin>
                        </sub>
                        <sin>
                          <sin>
                            <div>
                              <div>
                                <mul>
                                  <const value="0.04927214838602634" />
                                  <segment_id />
                                </mul>
                                <sin>
                                  <time />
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
                      </mul>
                    </sin>
                  </sin>
                </add>
              </sin>
            </sub>
          </mul>
        </add>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="1" fitness="82.61576035166179" generation="14" index="4" scene="corridor" terrain="rough" map_seed="7068963110254673199" trial_seeds="845663353386510803">
    <genome version="2">
      <lrf orientation="217" range="84" threshold="43" />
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
            <mul>
              <lrf />
              <sub>
                <cos>
                  <pi />
                </cos>
                <mul>
                  <cos>
                    <cos>
                      <pi />
                    </cos>
                  </cos>
                  <cos>
                    <cos>
                      <pi />
                    </cos>
                  </cos>
                </mul>
              </sub>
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
                      <add>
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
                        <sin>
                          <cos>
                            <sub>
                              <pi />
                              <const value="0.45654073565474707" />
                            </sub>
                          </cos>
                        </sin>
                      </add>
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
            <mul>
              <sub>
                <pi />
                <const value="1.4059211453531235" />
              </sub>
              <sin>
                <mul>
                  <mul>
                    <div>
                      <adf />
                      <time />
                    </div>
                    <sin>
                      <time />
                    </sin>
                  </mul>
                  <sin>
                    <cos>
                      <mul>
                        <add>
                          <sub>
                            <cos>
                              <pi />
                            </cos>
                            <div>
                              <cos>
                                <adf />
                              </cos>
                              <segment_id />
                            </div>
                          </sub>
                          <add>
                            <pi />
                            <adf />
                          </add>
                        </add>
                        <div>
                          <div>
                            <lrf />
                            <cos>
                              <cos>
                                <pi />
                              </cos>
                            </cos>
                          </div>
                          <add>
                            <const value="0.7367426608131593" />
                            <adf />
                          </add>
                        </div>
                      </mul>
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
  <entry stage="2" rank="2" fitness="80.17884904233344" generation="2" index="13" scene="corridor" terrain="rough" map_seed="2676994174172422812" trial_seeds="17774856250868597429">
    <genome version="2">
      <lrf orientation="217" range="134" threshold="48" />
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
            </sub>
          </div>
          <mul>
            <lrf />
            <mul>
              <lrf />
              <sub>
                <cos>
                  <pi />
                </cos>
                <mul>
                  <cos>
                    <cos>
                      <pi />
                    </cos>
                  </cos>
                  <add>
                    <cos>
                      <const value="0.7155443743166507" />
                    </cos>
                    <sin>
                      <time />
                    </sin>
                  </add>
                </mul>
              </sub>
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
            <mul>
              <sub>
                <pi />
                <const value="1.4059211453531235" />
              </sub>
              <sin>
                <mul>
                  <mul>
                    <div>
                      <adf />
                      <time />
                    </div>
                    <sin>
                      <time />
                    </sin>
                  </mul>
                  <sin>
                    <cos>
                      <mul>
                        <add>
                          <sub>
                            <cos>
                              <pi />
                            </cos>
                            <div>
                              <cos>
                                <adf />
                              </cos>
                              <segment_id />
                            </div>
                          </sub>
                          <add>
                            <pi />
                            <adf />
                          </add>
                        </add>
                        <div>
                          <div>
                            <lrf />
                            <cos>
                              <cos>
                                <pi />
                              </cos>
                            </cos>
                          </div>
                          <add>
                            <const value="0.7367426608131593" />
                            <adf />
                          </add>
                        </div>
                      </mul>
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
  <entry stage="2" rank="3" fitness="79.40931525939038" generation="0" index="25" scene="corridor" terrain="smooth" map_seed="1" trial_seeds="1106912353978494415">
    <genome version="2">
      <lrf orientation="217" range="134" threshold="48" />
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
            <mul>
              <lrf />
              <sub>
                <cos>
                  <pi />
                </cos>
                <mul>
                  <cos>
                    <cos>
                      <pi />
                    </cos>
                  </cos>
                  <add>
                    <cos>
                      <const value="0.7155443743166507" />
                    </cos>
                    <sin>
                      <time />
                    </sin>
                  </add>
                </mul>
              </sub>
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
            <mul>
              <sub>
                <pi />
                <const value="1.4059211453531235" />
              </sub>
              <sin>
                <mul>
                  <mul>
                    <div>
                      <adf />
                      <time />
                    </div>
                    <sin>
                      <time />
                    </sin>
                  </mul>
                  <sin>
                    <cos>
                      <mul>
                        <add>
                          <sub>
                            <cos>
                              <pi />
                            </cos>
                            <div>
                              <cos>
                                <adf />
                              </cos>
                              <segment_id />
                            </div>
                          </sub>
                          <add>
                            <pi />
                            <adf />
                          </add>
                        </add>
                        <div>
                          <div>
                            <lrf />
                            <cos>
                              <cos>
                                <pi />
                              </cos>
                            </cos>
                          </div>
                          <add>
                            <const value="0.7367426608131593" />
                            <adf />
                          </add>
                        </div>
                      </mul>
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
  <entry stage="2" rank="4" fitness="79.1226129478788" generation="9" index="47" scene="corridor" terrain="rough" map_seed="8772501569894674189" trial_seeds="7593151701094474622">
    <genome version="2">
      <lrf orientation="175" range="198" threshold="48" />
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
            <add>
              <add>
                <segment_id />
                <pi />
              </add>
              <mul>
                <cos>
                  <const value="0.10322607482560953" />
                </cos>
                <div>
                  <cos>
                    <mul>
                      <lrf />
                      <div>
                        <segment_id />
                        <pi />
                      </div>
                    </mul>
                  </cos>
                  <sub>
                    <cos>
                      <const value="0.39588838445845664" />
                    </cos>
                    <sin>
                      <time />
                    </sin>
                  </sub>
                </div>
              </mul>
            </add>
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
              <div>
                <adf />
                <const value="1.688290243760913" />
              </div>
              <sin>
                <mul>
                  <sub>
                    <mul>
                      <pi />
                      <adf />
                    </mul>
                    <sin>
                      <segment_id />
                    </sin>
                  </sub>
                  <sin>
                    <sin>
                      <div>
                        <sin>
                          <add>
                            <sub>
                              <mul>
                                <adf />
                                <adf />
                              </mul>
                              <sin>
                                <adf />
                              </sin>
                            </sub>
                            <sin>
                              <cos>
                                <sub>
                                  <pi />
                                  <const value="0.45654073565474707" />
                                </sub>
                              </cos>
                            </sin>
                          </add>
                        </sin>
                        <sin>
                          <sin>
                            <div>
                              <div>
                                <mul>
                                  <segment_id />
                                  <lrf />
                                </mul>
                                <sin>
                                  <lrf />
                                </sin>
                              </div>
                              <sin>
                                <mul>
                                  <pi />
                                  <const value="1.9051331030457395" />
                                </mul>
                              </sin>
                            </div>
                          </sin>
                        </sin>
                      </div>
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
  <entry stage="2" rank="5" fitness="78.88948981707183" generation="1" index="1" scene="corridor" terrain="rough" map_seed="2354483966338537457" trial_seeds="11247844242228649474">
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
  <entry stage="2" rank="6" fitness="78.88948981707183" generation="1" index="6" scene="corridor" terrain="rough" map_seed="2354483966338537457" trial_seeds="11247844242228649474">
    <genome version="2">
      <lrf orientation="89" range="114" threshold="172" />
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
  <entry stage="2" rank="7" fitness="78.88948981707183" generation="1" index="20" scene="corridor" terrain="rough" map_seed="2354483966338537457" trial_seeds="11247844242228649474">
    <genome version="2">
      <lrf orientation="89" range="10" threshold="43" />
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
  <entry stage="2" rank="8" fitness="78.88948981707183" generation="1" index="27" scene="corridor" terrain="rough" map_seed="2354483966338537457" trial_seeds="11247844242228649474">
    <genome version="2">
      <lrf orientation="89" range="83" threshold="222" />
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
  <entry stage="2" rank="9" fitness="78.4637087359964" generation="15" index="17" scene="corridor" terrain="rough" map_seed="3343336493976255325" trial_seeds="16912774115672941188">
    <genome version="2">
      <lrf orientation="217" range="84" threshold="43" />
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
                <time />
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
              <sub>
                <cos>
                  <pi />
                </cos>
                <mul>
                  <cos>
                    <cos>
                      <pi />
                    </cos>
                  </cos>
                  <const value="0.10322607482560953" />
                </mul>
              </sub>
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
                <sin>
                  <sub>
                    <mul>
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
                      <add>
                        <add>
                          <time />
                          <time />
                        </add>
                        <sin>
                          <div>
                            <adf />
                            <const value="0.5318463826503388" />
                          </div>
                        </sin>
                      </add>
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
            <mul>
              <const value="1.1118460316595176" />
              <sin>
                <mul>
                  <mul>
                    <div>
                      <adf />
                      <time />
                    </div>
                    <sin>
                      <time />
                    </sin>
                  </mul>
                  <sin>
                    <cos>
                      <mul>
                        <add>
                          <sub>
                            <cos>
                              <pi />
                            </cos>
                            <div>
                              <cos>
                                <adf />
                              </cos>
                              <segment_id />
                            </div>
                          </sub>
                          <add>
                            <pi />
                            <cos>
                              <mul>
                                <add>
                                  <sub>
                                    <cos>
                                      <pi />
                                    </cos>
                                    <div>
                                      <cos>
                                        <adf />
                                      </cos>
                                      <segment_id />
                                    </div>
                                  </sub>
                                  <add>
                                    <pi />
                                    <adf />
                                  </add>
                                </add>
                                <div>
                                  <div>
                                    <lrf />
                                    <cos>
                                      <cos>
                                        <pi />
                                      </cos>
                                    </cos>
                                  </div>
                                  <add>
                                    <const value="0.7367426608131593" />
                                    <adf />
                                  </add>
                                </div>
                              </mul>
                            </cos>
                          </add>
                        </add>
                        <div>
                          <div>
                            <lrf />
                            <cos>
                              <cos>
                                <pi />
                              </cos>
                            </cos>
                          </div>
                          <add>
                            <const value="0.7367426608131593" />
                            <adf />
                          </add>
                        </div>
                      </mul>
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
</hall_of_fame>
