<?xml version="1.0" encoding="UTF-8"?>
<hall_of_fame version="1" size="10" aggregate="mean">
  <entry stage="2" rank="0" fitness="103.59258670254859" generation="73" index="17" scene="corridor" terrain="rough" map_seed="6729196358071214451" trial_seeds="10084704871838631313">
    <genome version="2">
      <lrf orientation="22" range="227" threshold="21" />
      <horizontal>
        <sub>
          <sub>
            <mul>
              <const value="1.3368678247101038" />
              <segment_id />
            </mul>
            <div>
              <sub>
                <const value="0.7220988316536427" />
                <time />
              </sub>
              <mul>
                <const value="1.3368678247101038" />
                <sin>
                  <sub>
                    <mul>
                      <const value="1.3368678247101038" />
                      <segment_id />
                    </mul>
                    <sub>
                      <cos>
                        <const value="1.522413676176879" />
                      </cos>
                      <add>
                        <pi />
                        <time />
                      </add>
                    </sub>
                  </sub>
                </sin>
              </mul>
            </div>
          </sub>
          <sub>
            <sin>
              <sub>
                <const value="0.7220988316536427" />
                <time />
              </sub>
            </sin>
            <div>
              <sin>
                <cos>
                  <const value="1.522413676176879" />
                </cos>
              </sin>
              <lrf />
            </div>
          </sub>
        </sub>
      </horizontal>
      <vertical>
        <add>
          <sub>
            <const value="1.1819628813726308" />
            <adf />
          </sub>
          <sub>
            <cos>
              <const value="0.5744220920416785" />
            </cos>
            <sub>
              <add>
                <sub>
                  <sub>
                    <sub>
                      <const value="1.1819628813726308" />
                      <adf />
                    </sub>
                    <sub>
                      <add>
                        <adf />
                        <add>
                          <cos>
                            <sin>
                              <pi />
                            </sin>
                          </cos>
                          <adf />
                        </add>
                      </add>
                      <add>
                        <sin>
                          <add>
                            <segment_id />
                            <adf />
                          </add>
                        </sin>
                        <add>
                          <cos>
                            <time />
                          </cos>
                          <sin>
                            <const value="0.8608373029087879" />
                          </sin>
                        </add>
                      </add>
                    </sub>
                  </sub>
                  <segment_id />
                </sub>
                <sub>
                  <cos>
                    <const value="0.5744220920416785" />
                  </cos>
                  <cos>
                    <lrf />
                  </cos>
                </sub>
              </add>
              <sub>
                <sin>
                  <const value="0.8608373029087879" />
                </sin>
                <div>
                  <const value="0.9462476202409702" />
                  <segment_id />
                </div>
              </sub>
            </sub>
          </sub>
        </add>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="1" fitness="102.73691005542578" generation="70" index="164" scene="corridor" terrain="rough" map_seed="961701209150442709" trial_seeds="4956624929051919768">
    <genome version="2">
      <lrf orientation="22" range="23" threshold="20" />
      <horizontal>
        <sub>
          <sub>
            <div>
              <sin>
                <cos>
                  <const value="1.522413676176879" />
                </cos>
              </sin>
              <lrf />
            </div>
            <div>
              <sub>
                <mul>
                  <const value="1.3368678247101038" />
                  <sub>
                    <sin>
                      <cos>
                        <const value="1.522413676176879" />
                      </cos>
                    </sin>
                    <sin>
                      <mul>
                        <const value="1.3368678247101038" />
                        <segment_id />
                      </mul>
                    </sin>
                  </sub>
                </mul>
                <sub>
                  <cos>
                    <const value="1.522413676176879" />
                  </cos>
                  <add>
                    <pi />
                    <time />
                  </add>
                </sub>
              </sub>
              <mul>
                <const value="1.3368678247101038" />
                <sin>
                  <sub>
                    <mul>
                      <const value="1.3368678247101038" />
                      <segment_id />
                    </mul>
                    <sub>
                      <cos>
                        <const value="1.522413676176879" />
                      </cos>
                      <add>
                        <pi />
                        <time />
                      </add>
                    </sub>
                  </sub>
                </sin>
              </mul>
            </div>
          </sub>
          <sub>
            <sin>
              <cos>
                <mul>
                  <const value="1.3368678247101038" />
                  <sin>
                    <div>
                      <pi />
                      <lrf />
                    </div>
                  </sin>
                </mul>
              </cos>
            </sin>
            <sin>
              <sin>
                <div>
                  <pi />
                  <div>
                    <pi />
                    <lrf />
                  </div>
                </div>
              </sin>
            </sin>
          </sub>
        </sub>
      </horizontal>
      <vertical>
        <sub>
          <add>
            <sub>
              <const value="1.1819628813726308" />
              <adf />
            </sub>
            <sub>
              <cos>
                <const value="0.5744220920416785" />
              </cos>
              <cos>
                <lrf />
              </cos>
            </sub>
          </add>
          <sub>
            <sin>
              <const value="0.8608373029087879" />
            </sin>
            <div>
              <const value="0.9462476202409702" />
              <segment_id />
            </div>
          </sub>
        </sub>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="2" fitness="101.17218258036439" generation="68" index="95" scene="corridor" terrain="rough" map_seed="7874615447088992191" trial_seeds="8734811867329522937">
    <genome version="2">
      <lrf orientation="22" range="23" threshold="0" />
      <horizontal>
        <sub>
          <sub>
            <cos>
              <sub>
                <mul>
                  <const value="1.3368678247101038" />
                  <segment_id />
                </mul>
                <sub>
                  <mul>
                    <const value="1.3368678247101038" />
                    <segment_id />
                  </mul>
                  <const value="1.3368678247101038" />
                </sub>
              </sub>
            </cos>
            <div>
              <sub>
                <const value="0.7220988316536427" />
                <time />
              </sub>
              <mul>
                <const value="1.3368678247101038" />
                <sin>
                  <sub>
                    <mul>
                      <const value="1.3368678247101038" />
                      <segment_id />
                    </mul>
                    <sub>
                      <cos>
                        <const value="1.522413676176879" />
                      </cos>
                      <add>
                        <pi />
                        <time />
                      </add>
                    </sub>
                  </sub>
                </sin>
              </mul>
            </div>
          </sub>
          <sub>
            <sin>
              <sub>
                <cos>
                  <cos>
                    <const value="1.522413676176879" />
                  </cos>
                </cos>
                <add>
                  <pi />
                  <time />
                </add>
              </sub>
            </sin>
            <sin>
              <sin>
                <div>
                  <pi />
                  <div>
                    <pi />
                    <lrf />
                  </div>
                </div>
              </sin>
            </sin>
          </sub>
        </sub>
      </horizontal>
      <vertical>
        <sub>
          <add>
            <sub>
              <sub>
                <cos>
                  <const value="0.5744220920416785" />
                </cos>
                <cos>
                  <lrf />
                </cos>
              </sub>
              <adf />
            </sub>
            <sub>
              <add>
                <sub>
                  <const value="1.1819628813726308" />
                  <adf />
                </sub>
                <sub>
                  <cos>
                    <const value="0.5744220920416785" />
                  </cos>
                  <cos>
                    <lrf />
                  </cos>
                </sub>
              </add>
              <adf />
            </sub>
          </add>
          <sub>
            <sin>
              <add>
                <segment_id />
                <adf />
              </add>
            </sin>
            <sin>
              <add>
                <segment_id />
                <adf />
              </add>
            </sin>
          </sub>
        </sub>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="3" fitness="99.62900586568566" generation="63" index="35" scene="corridor" terrain="rough" map_seed="2514403584745080765" trial_seeds="13264375003068439907">
    <genome version="2">
      <lrf orientation="22" range="227" threshold="117" />
      <horizontal>
        <sub>
          <sub>
            <cos>
              <sin>
                <segment_id />
              </sin>
            </cos>
            <div>
              <sub>
                <const value="0.7220988316536427" />
                <time />
              </sub>
              <mul>
                <const value="1.3368678247101038" />
                <sin>
                  <sub>
                    <mul>
                      <const value="1.3368678247101038" />
                      <segment_id />
                    </mul>
                    <sub>
                      <cos>
                        <const value="1.522413676176879" />
                      </cos>
                      <add>
                        <pi />
                        <time />
                      </add>
                    </sub>
                  </sub>
                </sin>
              </mul>
            </div>
          </sub>
          <sub>
            <cos>
              <const value="1.522413676176879" />
            </cos>
            <sin>
              <mul>
                <const value="1.3368678247101038" />
                <segment_id />
              </mul>
            </sin>
          </sub>
        </sub>
      </horizontal>
      <vertical>
        <sub>
          <sub>
            <const value="1.1819628813726308" />
            <adf />
          </sub>
          <add>
            <cos>
              <time />
            </cos>
            <sin>
              <const value="0.8608373029087879" />
            </sin>
          </add>
        </sub>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="4" fitness="98.5267240322075" generation="66" index="63" scene="corridor" terrain="rough" map_seed="5192788362425791134" trial_seeds="8632405353996985454">
    <genome version="2">
      <lrf orientation="245" range="114" threshold="21" />
      <horizontal>
        <sub>
          <sub>
            <cos>
              <sin>
                <segment_id />
              </sin>
            </cos>
            <div>
              <sub>
                <const value="0.7220988316536427" />
                <time />
              </sub>
              <mul>
                <const value="1.3368678247101038" />
                <sin>
                  <sub>
                    <mul>
                      <const value="1.3368678247101038" />
                      <segment_id />
                    </mul>
                    <sub>
                      <cos>
                        <const value="1.522413676176879" />
                      </cos>
                      <add>
                        <pi />
                        <time />
                      </add>
                    </sub>
                  </sub>
                </sin>
              </mul>
            </div>
          </sub>
          <sub>
            <sin>
              <const value="1.5425873941688883" />
            </sin>
            <sub>
              <sin>
                <sub>
                  <cos>
                    <const value="1.522413676176879" />
                  </cos>
                  <add>
                    <pi />
                    <time />
                  </add>
                </sub>
              </sin>
              <sin>
                <sub>
                  <cos>
                    <sin>
                      <segment_id />
                    </sin>
                  </cos>
                  <div>
                    <sub>
                      <mul>
                        <const value="1.3368678247101038" />
                        <sin>
                          <sub>
                            <mul>
                              <const value="1.3368678247101038" />
                              <segment_id />
                            </mul>
                            <sub>
                              <cos>
                                <const value="1.522413676176879" />
                              </cos>
                              <div>
                                <sub>
                                  <const value="0.7220988316536427" />
                                  <time />
                                </sub>
                                <mul>
                                  <const value="1.3368678247101038" />
                                  <sin>
                                    <sub>
                                      <mul>
                                        <const value="1.3368678247101038" />
                                        <segment_id />
                                      </mul>
                                      <sub>
                                        <cos>
                                          <const value="1.522413676176879" />
                                        </cos>
                                        <add>
                                          <pi />
                                          <time />
                                        </add>
                                      </sub>
                                    </sub>
                                  </sin>
                                </mul>
                              </div>
                            </sub>
                          </sub>
                        </sin>
                      </mul>
                      <sub>
                        <cos>
                          <const value="1.522413676176879" />
                        </cos>
                        <add>
                          <pi />
                          <time />
                        </add>
                      </sub>
                    </sub>
                    <mul>
                      <const value="1.3368678247101038" />
                      <sin>
                        <add>
                          <pi />
                          <time />
                        </add>
                      </sin>
                    </mul>
                  </div>
                </sub>
              </sin>
            </sub>
          </sub>
        </sub>
      </horizontal>
      <vertical>
        <sub>
          <add>
            <sub>
              <div>
                <const value="0.9462476202409702" />
                <segment_id />
              </div>
              <add>
                <mul>
                  <adf />
                  <segment_id />
                </mul>
                <add>
                  <cos>
                    <const value="0.5744220920416785" />
                  </cos>
                  <adf />
                </add>
              </add>
            </sub>
            <sub>
              <sin>
                <sub>
                  <sub>
                    <add>
                      <adf />
                      <add>
                        <cos>
                          <sin>
                            <pi />
                          </sin>
                        </cos>
                        <adf />
                      </add>
                    </add>
                    <add>
                      <sin>
                        <add>
                          <segment_id />
                          <adf />
                        </add>
                      </sin>
                      <add>
                        <cos>
                          <time />
                        </cos>
                        <sin>
                          <const value="0.8608373029087879" />
                        </sin>
                      </add>
                    </add>
                  </sub>
                  <sin>
                    <adf />
                  </sin>
                </sub>
              </sin>
              <cos>
                <lrf />
              </cos>
            </sub>
          </add>
          <sub>
            <sin>
              <pi />
            </sin>
            <add>
              <sin>
                <pi />
              </sin>
              <sin>
                <pi />
              </sin>
            </add>
          </sub>
        </sub>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="5" fitness="96.51869778778831" generation="57" index="100" scene="corridor" terrain="rough" map_seed="8373268967924795159" trial_seeds="11225758403888626053">
    <genome version="2">
      <lrf orientation="220" range="227" threshold="0" />
      <horizontal>
        <sub>
          <sub>
            <cos>
              <sin>
                <segment_id />
              </sin>
            </cos>
            <div>
              <sub>
                <const value="0.7220988316536427" />
                <time />
              </sub>
              <mul>
                <const value="1.3368678247101038" />
                <sin>
                  <sub>
                    <mul>
                      <const value="1.3368678247101038" />
                      <segment_id />
                    </mul>
                    <sub>
                      <cos>
                        <const value="1.522413676176879" />
                      </cos>
                      <add>
                        <pi />
                        <time />
                      </add>
                    </sub>
                  </sub>
                </sin>
              </mul>
            </div>
          </sub>
          <sub>
            <sin>
              <cos>
                <const value="1.522413676176879" />
              </cos>
            </sin>
            <const value="1.3368678247101038" />
          </sub>
        </sub>
      </horizontal>
      <vertical>
        <sub>
          <sin>
            <add>
              <sub>
                <pi />
                <segment_id />
              </sub>
              <adf />
            </add>
          </sin>
          <add>
            <sin>
              <lrf />
            </sin>
            <add>
              <cos>
                <const value="0.5744220920416785" />
              </cos>
              <adf />
            </add>
          </add>
        </sub>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="6" fitness="95.8423652104907" generation="62" index="14" scene="corridor" terrain="rough" map_seed="4742576524705938870" trial_seeds="9615287960129608462">
    <genome version="2">
      <lrf orientation="22" range="23" threshold="21" />
      <horizontal>
        <sub>
          <sub>
            <mul>
              <const value="1.3368678247101038" />
              <segment_id />
            </mul>
            <div>
              <sub>
                <const value="0.7220988316536427" />
                <time />
              </sub>
              <mul>
                <const value="1.3368678247101038" />
                <sin>
                  <sub>
                    <mul>
                      <const value="1.3368678247101038" />
                      <segment_id />
                    </mul>
                    <sub>
                      <cos>
                        <const value="1.522413676176879" />
                      </cos>
                      <add>
                        <pi />
                        <time />
                      </add>
                    </sub>
                  </sub>
                </sin>
              </mul>
            </div>
          </sub>
          <sub>
            <sin>
              <cos>
                <const value="1.522413676176879" />
              </cos>
            </sin>
            <cos>
              <const value="1.522413676176879" />
            </cos>
          </sub>
        </sub>
      </horizontal>
      <vertical>
        <sub>
          <sub>
            <const value="1.1819628813726308" />
            <adf />
          </sub>
          <sub>
            <add>
              <sin>
                <mul>
                  <lrf />
                  <mul>
                    <const value="1.335133351236193" />
                    <time />
                  </mul>
                </mul>
              </sin>
              <add>
                <cos>
                  <time />
                </cos>
                <adf />
              </add>
            </add>
            <add>
              <sin>
                <add>
                  <segment_id />
                  <adf />
                </add>
              </sin>
              <add>
                <cos>
                  <time />
                </cos>
                <sin>
                  <const value="0.8608373029087879" />
                </sin>
              </add>
            </add>
          </sub>
        </sub>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="7" fitness="94.62315744349573" generation="61" index="61" scene="corridor" terrain="rough" map_seed="4897465428249327657" trial_seeds="9783519539799662384">
    <genome version="2">
      <lrf orientation="22" range="23" threshold="0" />
      <horizontal>
        <sub>
          <sub>
            <cos>
              <sin>
                <segment_id />
              </sin>
            </cos>
            <div>
              <sub>
                <const value="0.7220988316536427" />
                <time />
              </sub>
              <mul>
                <const value="1.3368678247101038" />
                <sin>
                  <sub>
                    <mul>
                      <const value="1.3368678247101038" />
                      <segment_id />
                    </mul>
                    <sub>
                      <cos>
                        <const value="1.522413676176879" />
                      </cos>
                      <add>
                        <pi />
                        <time />
                      </add>
                    </sub>
                  </sub>
                </sin>
              </mul>
            </div>
          </sub>
          <sub>
            <sin>
              <cos>
                <mul>
                  <const value="1.3368678247101038" />
                  <segment_id />
                </mul>
              </cos>
            </sin>
            <sin>
              <sin>
                <div>
                  <pi />
                  <div>
                    <pi />
                    <lrf />
                  </div>
                </div>
              </sin>
            </sin>
          </sub>
        </sub>
      </horizontal>
      <vertical>
        <sub>
          <add>
            <sub>
              <add>
                <segment_id />
                <cos>
                  <lrf />
                </cos>
              </add>
              <adf />
            </sub>
            <sub>
              <cos>
                <const value="0.5744220920416785" />
              </cos>
              <cos>
                <lrf />
              </cos>
            </sub>
          </add>
          <sub>
            <sin>
              <const value="0.8608373029087879" />
            </sin>
            <div>
              <const value="0.9462476202409702" />
              <segment_id />
            </div>
          </sub>
        </sub>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="8" fitness="93.80254322187743" generation="62" index="45" scene="corridor" terrain="rough" map_seed="4742576524705938870" trial_seeds="9615287960129608462">
    <genome version="2">
      <lrf orientation="22" range="227" threshold="89" />
      <horizontal>
        <sub>
          <sub>
            <cos>
              <sub>
                <mul>
                  <const value="1.3368678247101038" />
                  <segment_id />
                </mul>
                <sub>
                  <cos>
                    <const value="1.522413676176879" />
                  </cos>
                  <const value="1.3368678247101038" />
                </sub>
              </sub>
            </cos>
            <div>
              <sub>
                <const value="0.7220988316536427" />
                <time />
              </sub>
              <mul>
                <const value="1.3368678247101038" />
                <sin>
                  <sub>
                    <mul>
                      <const value="1.3368678247101038" />
                      <segment_id />
                    </mul>
                    <sub>
                      <cos>
                        <const value="1.522413676176879" />
                      </cos>
                      <add>
                        <pi />
                        <time />
                      </add>
                    </sub>
                  </sub>
                </sin>
              </mul>
            </div>
          </sub>
          <sub>
            <sin>
              <sub>
                <cos>
                  <const value="1.522413676176879" />
                </cos>
                <add>
                  <pi />
                  <time />
                </add>
              </sub>
            </sin>
            <sin>
              <sin>
                <div>
                  <pi />
                  <div>
                    <pi />
                    <lrf />
                  </div>
                </div>
              </sin>
            </sin>
          </sub>
        </sub>
      </horizontal>
      <vertical>
        <sub>
          <add>
            <sub>
              <const value="1.1819628813726308" />
              <adf />
            </sub>
            <sub>
              <add>
                <sub>
                  <const value="1.1819628813726308" />
                  <adf />
                </sub>
                <sub>
                  <cos>
                    <const value="0.5744220920416785" />
                  </cos>
                  <cos>
                    <lrf />
                  </cos>
                </sub>
              </add>
              <adf />
            </sub>
          </add>
          <sub>
            <sin>
              <add>
                <segment_id />
                <adf />
              </add>
            </sin>
            <div>
              <const value="0.9462476202409702" />
              <segment_id />
            </div>
          </sub>
        </sub>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="9" fitness="93.66933659195513" generation="55" index="50" scene="corridor" terrain="rough" map_seed="5422518975527735998" trial_seeds="11184045266240925560">
    <genome version="2">
      <lrf orientation="22" range="227" threshold="92" />
      <horizontal>
        <sub>
          <sub>
            <cos>
              <sin>
                <segment_id />
              </sin>
            </cos>
            <div>
              <sub>
                <cos>
                  <sin>
                    <segment_id />
                  </sin>
                </cos>
                <time />
              </sub>
              <mul>
                <const value="1.3368678247101038" />
                <sin>
                  <sub>
                    <mul>
                      <const value="1.3368678247101038" />
                      <segment_id />
                    </mul>
                    <sub>
                      <cos>
                        <const value="1.522413676176879" />
                      </cos>
                      <add>
                        <pi />
                        <time />
                      </add>
                    </sub>
                  </sub>
                </sin>
              </mul>
            </div>
          </sub>
          <sub>
            <sin>
              <cos>
                <const value="1.522413676176879" />
              </cos>
            </sin>
            <sin>
              <div>
                <pi />
                <lrf />
              </div>
            </sin>
          </sub>
        </sub>
      </horizontal>
      <vertical>
        <sub>
          <sub>
            <add>
              <sub>
                <const value="1.1819628813726308" />
                <adf />
              </sub>
              <sub>
                <cos>
                  <const value="0.5744220920416785" />
                </cos>
                <cos>
                  <lrf />
                </cos>
              </sub>
            </add>
            <sub>
              <sin>
                <add>
                  <segment_id />
                  <cos>
                    <lrf />
                  </cos>
                </add>
              </sin>
              <add>
                <sin>
                  <pi />
                </sin>
                <add>
                  <add>
                    <sin>
                      <pi />
                    </sin>
                    <add>
                      <div>
                        <sub>
                          <mul>
                            <sub>
                              <add>
                                <segment_id />
                                <adf />
                              </add>
                              <sub>
                                <time />
                                <segment_id />
                              </sub>
                            </sub>
                            <mul>
                              <sin>
                                <pi />
                              </sin>
                              <mul>
                                <const value="1.335133351236193" />
                                <time />
                              </mul>
                            </mul>
                          </mul>
                          <const value="1.6566631951054547" />
                        </sub>
                        <sin>
                          <pi />
                        </sin>
                      </div>
                      <sin>
                        <const value="0.8608373029087879" />
                      </sin>
                    </add>
                  </add>
                  <sin>
                    <const value="0.8608373029087879" />
                  </sin>
                </add>
              </add>
            </sub>
          </sub>
          <sub>
            <sin>
              <add>
                <segment_id />
                <adf />
              </add>
            </sin>
            <add>
              <sin>
                <pi />
              </sin>
              <add>
                <sub>
                  <sin>
                    <add>
                      <segment_id />
                      <adf />
                    </add>
                  </sin>
                  <add>
                    <sin>
                      <add>
                        <add>
                          <add>
                            <mul>
                              <adf />
                              <segment_id />
                            </mul>
                            <mul>
                              <adf />
                              <segment_id />
                            </mul>
                          </add>
                          <add>
                            <add>
                              <sub>
                                <sin>
                                  <add>
                                    <segment_id />
                                    <adf />
                                  </add>
                                </sin>
                                <sub>
                                  <const value="1.1819628813726308" />
                                  <adf />
                                </sub>
                              </sub>
                              <sub>
                                <cos>
                                  <const value="0.5744220920416785" />
                                </cos>
                                <cos>
                                  <lrf />
                                </cos>
                              </sub>
                            </add>
                            <adf />
                          </add>
                        </add>
                        <sin>
                          <pi />
                        </sin>
                      </add>
                    </sin>
                    <add>
                      <cos>
                        <time />
                      </cos>
                      <adf />
                    </add>
                  </add>
                </sub>
                <sin>
                  <const value="0.8608373029087879" />
                </sin>
              </add>
            </add>
          </sub>
        </sub>
      </vertical>
    </genome>
  </entry>
</hall_of_fame>
