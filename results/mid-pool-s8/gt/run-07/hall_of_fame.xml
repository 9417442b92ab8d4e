<?xml version="1.0" encoding="UTF-8"?>
<hall_of_fame version="1" size="10" aggregate="mean">
  <entry stage="2" rank="0" fitness="123.25855039563884" generation="13" index="29" scene="corridor" terrain="rough" map_seed="9563411631751477" trial_seeds="6646890691859652323">
    <genome version="2">
      <lrf orientation="26" range="43" threshold="188" />
      <horizontal>
        <add>
          <div>
            <sin>
              <time />
            </sin>
            <sub>
              <sin>
                <div>
                  <cos>
                    <cos>
                      <time />
                    </cos>
                  </cos>
                  <mul>
                    <cos>
                      <const value="0.1764355465448928" />
                    </cos>
                    <sin>
                      <pi />
                    </sin>
                  </mul>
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
            <sin>
              <time />
            </sin>
            <div>
              <mul>
                <pi />
                <lrf />
              </mul>
              <mul>
                <cos>
                  <pi />
                </cos>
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
                      <sin>
                        <time />
                      </sin>
                      <mul>
                        <pi />
                        <lrf />
                      </mul>
                    </sub>
                  </mul>
                </add>
              </mul>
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
                    <add>
                      <add>
                        <time />
                        <sin>
                          <segment_id />
                        </sin>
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
                <pi />
              </sin>
              <sin>
                <div>
                  <mul>
                    <sub>
                      <segment_id />
                      <const value="0.882318664705541" />
                    </sub>
                    <sin>
                      <lrf />
                    </sin>
                  </mul>
                  <sin>
                    <sin>
                      <add>
                        <div>
                          <div>
                            <pi />
                            <const value="0.6677140870586726" />
                          </div>
                          <sin>
                            <time />
                          </sin>
                        </div>
                        <sin>
                          <sin>
                            <add>
                              <div>
                                <mul>
                                  <adf />
                                  <segment_id />
                                </mul>
                                <sin>
                                  <pi />
                                </sin>
                              </div>
                              <sin>
                                <cos>
                                  <cos>
                                    <sub>
                                      <add>
                                        <add>
                                          <time />
                                          <segment_id />
                                        </add>
                                        <cos>
                                          <sin>
                                            <pi />
                                          </sin>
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
                              </sin>
                            </add>
                          </sin>
                        </sin>
                      </add>
                    </sin>
                  </sin>
                </div>
              </sin>
            </add>
          </mul>
        </add>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="1" fitness="105.88193817118687" generation="12" index="28" scene="corridor" terrain="rough" map_seed="2139256841895599095" trial_seeds="2217712296055603085">
    <genome version="2">
      <lrf orientation="26" range="254" threshold="246" />
      <horizontal>
        <add>
          <div>
            <sin>
              <time />
            </sin>
            <sub>
              <sin>
                <div>
                  <cos>
                    <cos>
                      <time />
                    </cos>
                  </cos>
                  <mul>
                    <cos>
                      <const value="0.1764355465448928" />
                    </cos>
                    <sin>
                      <pi />
                    </sin>
                  </mul>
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
            <sin>
              <pi />
            </sin>
            <div>
              <mul>
                <pi />
                <lrf />
              </mul>
              <mul>
                <cos>
                  <pi />
                </cos>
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
                      <sin>
                        <time />
                      </sin>
                      <mul>
                        <pi />
                        <lrf />
                      </mul>
                    </sub>
                  </mul>
                </add>
              </mul>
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
                    <add>
                      <cos>
                        <const value="0.9026762387436846" />
                      </cos>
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
                <pi />
              </sin>
              <sin>
                <div>
                  <mul>
                    <sub>
                      <segment_id />
                      <const value="0.882318664705541" />
                    </sub>
                    <sin>
                      <lrf />
                    </sin>
                  </mul>
                  <sin>
                    <sin>
                      <add>
                        <div>
                          <div>
                            <pi />
                            <const value="0.6677140870586726" />
                          </div>
                          <sin>
                            <time />
                          </sin>
                        </div>
                        <sin>
                          <sin>
                            <add>
                              <div>
                                <mul>
                                  <adf />
                                  <segment_id />
                                </mul>
                                <sin>
                                  <pi />
                                </sin>
                              </div>
                              <sin>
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
                                          <pi />
                                        </sin>
                                      </cos>
                                    </sub>
                                  </cos>
                                </cos>
                              </sin>
                            </add>
                          </sin>
                        </sin>
                      </add>
                    </sin>
                  </sin>
                </div>
              </sin>
            </add>
          </mul>
        </add>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="2" fitness="96.58838352215074" generation="4" index="18" scene="corridor" terrain="rough" map_seed="142007725391845245" trial_seeds="5933478138099760199">
    <genome version="2">
      <lrf orientation="24" range="151" threshold="178" />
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
                  <div>
                    <sin>
                      <segment_id />
                    </sin>
                    <cos>
                      <const value="1.598750241797609" />
                    </cos>
                  </div>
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
            <mul>
              <lrf />
              <mul>
                <cos>
                  <pi />
                </cos>
                <div>
                  <cos>
                    <add>
                      <cos>
                        <segment_id />
                      </cos>
                      <sin>
                        <time />
                      </sin>
                    </add>
                  </cos>
                  <add>
                    <cos>
                      <pi />
                    </cos>
                    <lrf />
                  </add>
                </div>
              </mul>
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
                  </sub>
                </cos>
              </cos>
            </sub>
          </cos>
          <mul>
            <lrf />
            <add>
              <sub>
                <pi />
                <const value="1.7695221736297195" />
              </sub>
              <sin>
                <add>
                  <div>
                    <mul>
                      <adf />
                      <time />
                    </mul>
                    <sin>
                      <segment_id />
                    </sin>
                  </div>
                  <sin>
                    <sin>
                      <add>
                        <mul>
                          <mul>
                            <pi />
                            <adf />
                          </mul>
                          <sin>
                            <time />
                          </sin>
                        </mul>
                        <sin>
                          <sin>
                            <div>
                              <div>
                                <mul>
                                  <lrf />
                                  <adf />
                                </mul>
                                <sin>
                                  <adf />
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
  <entry stage="2" rank="3" fitness="86.66566548084917" generation="12" index="5" scene="corridor" terrain="rough" map_seed="2139256841895599095" trial_seeds="2217712296055603085">
    <genome version="2">
      <lrf orientation="106" range="254" threshold="246" />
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
                  <mul>
                    <sin>
                      <sin>
                        <segment_id />
                      </sin>
                    </sin>
                    <const value="0.6271916696141566" />
                  </mul>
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
            <mul>
              <segment_id />
              <mul>
                <cos>
                  <segment_id />
                </cos>
                <add>
                  <cos>
                    <segment_id />
                  </cos>
                  <mul>
                    <sin>
                      <div>
                        <div>
                          <const value="0.6373987901986211" />
                          <const value="1.10248115897924" />
                        </div>
                        <mul>
                          <cos>
                            <cos>
                              <lrf />
                            </cos>
                          </cos>
                          <segment_id />
                        </mul>
                      </div>
                    </sin>
                    <sin>
                      <pi />
                    </sin>
                  </mul>
                </add>
              </mul>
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
            <mul>
              <cos>
                <time />
              </cos>
              <sin>
                <mul>
                  <sub>
                    <sub>
                      <segment_id />
                      <const value="1.9417052851632044" />
                    </sub>
                    <sin>
                      <adf />
                    </sin>
                  </sub>
                  <sin>
                    <sin>
                      <div>
                        <div>
                          <sub>
                            <pi />
                            <add>
                              <mul>
                                <mul>
                                  <lrf />
                                  <segment_id />
                                </mul>
                                <sin>
                                  <adf />
                                </sin>
                              </mul>
                              <sin>
                                <cos>
                                  <time />
                                </cos>
                              </sin>
                            </add>
                          </sub>
                          <sin>
                            <adf />
                          </sin>
                        </div>
                        <sin>
                          <sin>
                            <add>
                              <mul>
                                <mul>
                                  <lrf />
                                  <segment_id />
                                </mul>
                                <sin>
                                  <adf />
                                </sin>
                              </mul>
                              <sin>
                                <cos>
                                  <time />
                                </cos>
                              </sin>
                            </add>
                          </sin>
                        </sin>
                      </div>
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
  <entry stage="2" rank="4" fitness="86.66566548084917" generation="12" index="10" scene="corridor" terrain="rough" map_seed="2139256841895599095" trial_seeds="2217712296055603085">
    <genome version="2">
      <lrf orientation="106" range="254" threshold="246" />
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
                  <mul>
                    <sin>
                      <sin>
                        <segment_id />
                      </sin>
                    </sin>
                    <const value="0.6271916696141566" />
                  </mul>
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
            <mul>
              <segment_id />
              <mul>
                <cos>
                  <segment_id />
                </cos>
                <add>
                  <cos>
                    <segment_id />
                  </cos>
                  <mul>
                    <sin>
                      <div>
                        <div>
                          <const value="0.6373987901986211" />
                          <const value="1.10248115897924" />
                        </div>
                        <mul>
                          <cos>
                            <cos>
                              <lrf />
                            </cos>
                          </cos>
                          <mul>
                            <cos>
                              <cos>
                                <time />
                              </cos>
                            </cos>
                            <add>
                              <cos>
                                <const value="1.8058490303565833" />
                              </cos>
                              <sin>
                                <pi />
                              </sin>
                            </add>
                          </mul>
                        </mul>
                      </div>
                    </sin>
                    <sin>
                      <pi />
                    </sin>
                  </mul>
                </add>
              </mul>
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
            <mul>
              <cos>
                <time />
              </cos>
              <sin>
                <mul>
                  <sub>
                    <sub>
                      <segment_id />
                      <const value="1.9417052851632044" />
                    </sub>
                    <sin>
                      <adf />
                    </sin>
                  </sub>
                  <sin>
                    <sin>
                      <div>
                        <div>
                          <sub>
                            <pi />
                            <add>
                              <mul>
                                <mul>
                                  <lrf />
                                  <segment_id />
                                </mul>
                                <sin>
                                  <adf />
                                </sin>
                              </mul>
                              <sin>
                                <cos>
                                  <time />
                                </cos>
                              </sin>
                            </add>
                          </sub>
                          <sin>
                            <adf />
                          </sin>
                        </div>
                        <sin>
                          <sin>
                            <add>
                              <mul>
                                <mul>
                                  <lrf />
                                  <segment_id />
                                </mul>
                                <sin>
                                  <adf />
                                </sin>
                              </mul>
                              <sin>
                                <cos>
                                  <time />
                                </cos>
                              </sin>
                            </add>
                          </sin>
                        </sin>
                      </div>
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
  <entry stage="2" rank="5" fitness="83.17424712382284" generation="3" index="19" scene="corridor" terrain="rough" map_seed="5124456609906172856" trial_seeds="5115884954770346048">
    <genome version="2">
      <lrf orientation="24" range="151" threshold="178" />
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
                  <div>
                    <sin>
                      <segment_id />
                    </sin>
                    <cos>
                      <const value="1.598750241797609" />
                    </cos>
                  </div>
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
            <mul>
              <lrf />
              <mul>
                <cos>
                  <pi />
                </cos>
                <div>
                  <cos>
                    <add>
                      <cos>
                        <segment_id />
                      </cos>
                      <sin>
                        <time />
                      </sin>
                    </add>
                  </cos>
                  <add>
                    <cos>
                      <pi />
                    </cos>
                    <lrf />
                  </add>
                </div>
              </mul>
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
              <sub>
                <pi />
                <const value="1.7695221736297195" />
              </sub>
              <sin>
                <add>
                  <div>
                    <mul>
                      <adf />
                      <time />
                    </mul>
                    <sin>
                      <segment_id />
                    </sin>
                  </div>
                  <sin>
                    <sin>
                      <add>
                        <mul>
                          <mul>
                            <pi />
                            <adf />
                          </mul>
                          <sin>
                            <time />
                          </sin>
                        </mul>
                        <sin>
                          <sin>
                            <div>
                              <div>
                                <mul>
                                  <lrf />
                                  <adf />
                                </mul>
                                <sin>
                                  <adf />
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
  <entry stage="2" rank="6" fitness="82.35932119424763" generation="11" index="29" scene="corridor" terrain="rough" map_seed="2229703478340041206" trial_seeds="1255950228058732038">
    <genome version="2">
      <lrf orientation="89" range="254" threshold="246" />
      <horizontal>
        <div>
          <sin>
            <time />
          </sin>
          <sub>
            <sin>
              <sub>
                <cos>
                  <mul>
                    <cos>
                      <cos>
                        <time />
                      </cos>
                    </cos>
                    <add>
                      <cos>
                        <const value="1.8058490303565833" />
                      </cos>
                      <sin>
                        <pi />
                      </sin>
                    </add>
                  </mul>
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
                  <div>
                    <mul>
                      <adf />
                      <segment_id />
                    </mul>
                    <sin>
                      <pi />
                    </sin>
                  </div>
                  <cos>
                    <cos>
                      <sub>
                        <div>
                          <pi />
                          <time />
                        </div>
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
  <entry stage="2" rank="7" fitness="80.75925204470279" generation="7" index="4" scene="corridor" terrain="rough" map_seed="5102510296316185146" trial_seeds="9411654900856481465">
    <genome version="2">
      <lrf orientation="26" range="43" threshold="100" />
      <horizontal>
        <add>
          <div>
            <sin>
              <time />
            </sin>
            <sub>
              <sin>
                <div>
                  <cos>
                    <cos>
                      <time />
                    </cos>
                  </cos>
                  <mul>
                    <cos>
                      <const value="0.1764355465448928" />
                    </cos>
                    <sin>
                      <pi />
                    </sin>
                  </mul>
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
            <sin>
              <pi />
            </sin>
            <div>
              <mul>
                <pi />
                <lrf />
              </mul>
              <mul>
                <cos>
                  <pi />
                </cos>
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
                      <sin>
                        <time />
                      </sin>
                      <add>
                        <cos>
                          <pi />
                        </cos>
                        <mul>
                          <cos>
                            <cos>
                              <pi />
                            </cos>
                          </cos>
                          <mul>
                            <cos>
                              <const value="1.6683367510395184" />
                            </cos>
                            <sin>
                              <lrf />
                            </sin>
                          </mul>
                        </mul>
                      </add>
                    </sub>
                  </mul>
                </add>
              </mul>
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
                    <add>
                      <add>
                        <time />
                        <sin>
                          <segment_id />
                        </sin>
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
                <pi />
              </sin>
              <sin>
                <div>
                  <mul>
                    <sub>
                      <segment_id />
                      <const value="0.882318664705541" />
                    </sub>
                    <sin>
                      <lrf />
                    </sin>
                  </mul>
                  <sin>
                    <sin>
                      <add>
                        <div>
                          <div>
                            <pi />
                            <const value="0.6677140870586726" />
                          </div>
                          <sin>
                            <time />
                          </sin>
                        </div>
                        <sin>
                          <sin>
                            <add>
                              <div>
                                <mul>
                                  <adf />
                                  <segment_id />
                                </mul>
                                <sin>
                                  <pi />
                                </sin>
                              </div>
                              <sin>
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
                                          <pi />
                                        </sin>
                                      </cos>
                                    </sub>
                                  </cos>
                                </cos>
                              </sin>
                            </add>
                          </sin>
                        </sin>
                      </add>
                    </sin>
                  </sin>
                </div>
              </sin>
            </add>
          </mul>
        </add>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="8" fitness="80.23021661724282" generation="8" index="17" scene="corridor" terrain="rough" map_seed="1398535065839287876" trial_seeds="7154839019281686473">
    <genome version="2">
      <lrf orientation="26" range="43" threshold="100" />
      <horizontal>
        <add>
          <div>
            <sin>
              <time />
            </sin>
            <sub>
              <sin>
                <div>
                  <cos>
                    <cos>
                      <time />
                    </cos>
                  </cos>
                  <mul>
                    <cos>
                      <const value="0.1764355465448928" />
                    </cos>
                    <sin>
                      <pi />
                    </sin>
                  </mul>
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
            <sin>
              <pi />
            </sin>
            <div>
              <mul>
                <pi />
                <lrf />
              </mul>
              <mul>
                <cos>
                  <pi />
                </cos>
                <div>
                  <cos>
                    <const value="1.598750241797609" />
                  </cos>
                  <sin>
                    <sin>
                      <segment_id />
                    </sin>
                  </sin>
                </div>
              </mul>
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
                    <add>
                      <add>
                        <time />
                        <sin>
                          <segment_id />
                        </sin>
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
                <pi />
              </sin>
              <sin>
                <div>
                  <mul>
                    <sub>
                      <segment_id />
                      <const value="0.882318664705541" />
                    </sub>
                    <sin>
                      <lrf />
                    </sin>
                  </mul>
                  <sin>
                    <sin>
                      <add>
                        <div>
                          <div>
                            <pi />
                            <const value="0.6677140870586726" />
                          </div>
                          <sin>
                            <time />
                          </sin>
                        </div>
                        <sin>
                          <sin>
                            <add>
                              <div>
                                <mul>
                                  <adf />
                                  <segment_id />
                                </mul>
                                <sin>
                                  <pi />
                                </sin>
                              </div>
                              <sin>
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
                                          <pi />
                                        </sin>
                                      </cos>
                                    </sub>
                                  </cos>
                                </cos>
                              </sin>
                            </add>
                          </sin>
                        </sin>
                      </add>
                    </sin>
                  </sin>
                </div>
              </sin>
            </add>
          </mul>
        </add>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="9" fitness="80.19483530365997" generation="12" index="48" scene="corridor" terrain="rough" map_seed="2139256841895599095" trial_seeds="2217712296055603085">
    <genome version="2">
      <lrf orientation="106" range="43" threshold="188" />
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
                  <mul>
                    <sin>
                      <sin>
                        <segment_id />
                      </sin>
                    </sin>
                    <const value="0.6271916696141566" />
                  </mul>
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
            <mul>
              <segment_id />
              <mul>
                <cos>
                  <segment_id />
                </cos>
                <add>
                  <cos>
                    <segment_id />
                  </cos>
                  <mul>
                    <sin>
                      <div>
                        <div>
                          <const value="0.6373987901986211" />
                          <const value="1.10248115897924" />
                        </div>
                        <mul>
                          <cos>
                            <cos>
                              <lrf />
                            </cos>
                          </cos>
                          <mul>
                            <cos>
                              <cos>
                                <time />
                              </cos>
                            </cos>
                            <add>
                              <cos>
                                <const value="1.8058490303565833" />
                              </cos>
                              <sin>
                                <pi />
                              </sin>
                            </add>
                          </mul>
                        </mul>
                      </div>
                    </sin>
                    <sin>
                      <pi />
                    </sin>
                  </mul>
                </add>
              </mul>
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
                              <mul>
                                <lrf />
                                <segment_id />
                              </mul>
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
            <mul>
              <cos>
                <time />
              </cos>
              <sin>
                <mul>
                  <sub>
                    <sub>
                      <segment_id />
                      <const value="1.9417052851632044" />
                    </sub>
                    <sin>
                      <adf />
                    </sin>
                  </sub>
                  <sin>
                    <sin>
                      <div>
                        <div>
                          <sub>
                            <pi />
                            <const value="1.9289467346147893" />
                          </sub>
                          <sin>
                            <adf />
                          </sin>
                        </div>
                        <sin>
                          <sin>
                            <add>
                              <mul>
                                <mul>
                                  <lrf />
                                  <segment_id />
                                </mul>
                                <sin>
                                  <adf />
                                </sin>
                              </mul>
                              <sin>
                                <cos>
                                  <time />
                                </cos>
                              </sin>
                            </add>
                          </sin>
                        </sin>
                      </div>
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
</hall_of_fame>
