<?xml version="1.0" encoding="UTF-8"?>
<hall_of_fame version="1" size="10" aggregate="mean">
  <entry stage="2" rank="0" fitness="83.88422392457285" generation="13" index="29" scene="corridor" terrain="rough" map_seed="5859648863217327820" trial_seeds="13723740042750788275">
    <genome version="2">
      <lrf orientation="89" range="184" threshold="223" />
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
                      <sin>
                        <pi />
                      </sin>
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
  <entry stage="2" rank="1" fitness="82.42597996612405" generation="13" index="24" scene="corridor" terrain="rough" map_seed="5859648863217327820" trial_seeds="13723740042750788275">
    <genome version="2">
      <lrf orientation="89" range="184" threshold="223" />
      <horizontal>
        <div>
          <sin>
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
                <cos>
                  <const value="1.598750241797609" />
                </cos>
                <cos>
                  <const value="1.598750241797609" />
                </cos>
              </div>
            </sub>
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
            </cos>
          </sub>
        </cos>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="2" fitness="79.47741043558565" generation="10" index="45" scene="corridor" terrain="rough" map_seed="4109524294194754938" trial_seeds="17339347753913552190">
    <genome version="2">
      <lrf orientation="89" range="184" threshold="223" />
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
              <sin>
                <pi />
              </sin>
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
  <entry stage="2" rank="3" fitness="78.84318219285359" generation="17" index="0" scene="corridor" terrain="rough" map_seed="7242777444018795601" trial_seeds="10519554380077734423">
    <genome version="2">
      <lrf orientation="89" range="184" threshold="223" />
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
                  </div>
                </sub>
              </div>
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
                                    <const value="0.9026762387436846" />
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
                        <add>
                          <time />
                          <time />
                        </add>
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
  <entry stage="2" rank="4" fitness="78.02698354254287" generation="18" index="49" scene="corridor" terrain="rough" map_seed="5035164723738159395" trial_seeds="8093628742714855983">
    <genome version="2">
      <lrf orientation="89" range="184" threshold="223" />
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
                    <div>
                      <sin>
                        <time />
                      </sin>
                      <sub>
                        <sin>
                          <div>
                            <sin>
                              <segment_id />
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
                  </div>
                </sub>
              </div>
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
                        <add>
                          <time />
                          <sub>
                            <const value="0.9026762387436846" />
                            <cos>
                              <sin>
                                <pi />
                              </sin>
                            </cos>
                          </sub>
                        </add>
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
  <entry stage="2" rank="5" fitness="77.7808876792623" generation="17" index="49" scene="corridor" terrain="rough" map_seed="7242777444018795601" trial_seeds="10519554380077734423">
    <genome version="2">
      <lrf orientation="89" range="184" threshold="223" />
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
                  </div>
                </sub>
              </div>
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
                        <add>
                          <time />
                          <time />
                        </add>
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
  <entry stage="2" rank="6" fitness="76.68560579563405" generation="6" index="38" scene="corridor" terrain="rough" map_seed="1568336345625774178" trial_seeds="16359473554883014636">
    <genome version="2">
      <lrf orientation="89" range="196" threshold="72" />
      <horizontal>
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
                    <mul>
                      <time />
                      <adf />
                    </mul>
                    <cos>
                      <const value="0.9026762387436846" />
                    </cos>
                  </add>
                  <sin>
                    <add>
                      <segment_id />
                      <adf />
                    </add>
                  </sin>
                </sub>
              </cos>
            </cos>
          </sub>
        </cos>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="7" fitness="76.60385583372874" generation="13" index="7" scene="corridor" terrain="rough" map_seed="5859648863217327820" trial_seeds="13723740042750788275">
    <genome version="2">
      <lrf orientation="89" range="184" threshold="92" />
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
              <div>
                <sin>
                  <time />
                </sin>
                <sub>
                  <sin>
                    <segment_id />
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
  <entry stage="2" rank="8" fitness="76.08595868409745" generation="19" index="48" scene="corridor" terrain="rough" map_seed="1884979191181921985" trial_seeds="9344656898311108480">
    <genome version="2">
      <lrf orientation="89" range="184" threshold="223" />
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
                  </div>
                </sub>
              </div>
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
                        <time />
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
  <entry stage="2" rank="9" fitness="75.9744606877738" generation="19" index="45" scene="corridor" terrain="rough" map_seed="1884979191181921985" trial_seeds="9344656898311108480">
    <genome version="2">
      <lrf orientation="89" range="184" threshold="223" />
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
                  </div>
                </sub>
              </div>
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
                                    <const value="0.9026762387436846" />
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
                        </cos>
                        <add>
                          <time />
                          <time />
                        </add>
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
