<?xml version="1.0" encoding="UTF-8"?>
<hall_of_fame version="1" size="10" aggregate="mean">
  <entry stage="2" rank="0" fitness="108.85233407006889" generation="30" index="181" scene="corridor" terrain="rough" map_seed="2436501792585384733" trial_seeds="7164213297932363649">
    <genome version="2">
      <lrf orientation="124" range="164" threshold="7" />
      <horizontal>
        <sin>
          <add>
            <const value="0.2492721112752907" />
            <add>
              <mul>
                <cos>
                  <const value="1.40770742195705" />
                </cos>
                <sub>
                  <add>
                    <mul>
                      <cos>
                        <const value="1.40770742195705" />
                      </cos>
                      <sub>
                        <add>
                          <lrf />
                          <segment_id />
                        </add>
                        <cos>
                          <div>
                            <div>
                              <add>
                                <div>
                                  <add>
                                    <time />
                                    <segment_id />
                                  </add>
                                  <time />
                                </div>
                                <div>
                                  <sub>
                                    <add>
                                      <div>
                                        <add>
                                          <add>
                                            <div>
                                              <add>
                                                <time />
                                                <segment_id />
                                              </add>
                                              <time />
                                            </div>
                                            <div>
                                              <sub>
                                                <cos>
                                                  <const value="0.42198461312562463" />
                                                </cos>
                                                <cos>
                                                  <const value="1.40770742195705" />
                                                </cos>
                                              </sub>
                                              <sub>
                                                <time />
                                                <segment_id />
                                              </sub>
                                            </div>
                                          </add>
                                          <mul>
                                            <cos>
                                              <const value="1.40770742195705" />
                                            </cos>
                                            <cos>
                                              <const value="1.40770742195705" />
                                            </cos>
                                          </mul>
                                        </add>
                                        <time />
                                      </div>
                                      <div>
                                        <add>
                                          <div>
                                            <sub>
                                              <lrf />
                                              <time />
                                            </sub>
                                            <add>
                                              <time />
                                              <time />
                                            </add>
                                          </div>
                                          <sin>
                                            <time />
                                          </sin>
                                        </add>
                                        <time />
                                      </div>
                                    </add>
                                    <cos>
                                      <const value="1.40770742195705" />
                                    </cos>
                                  </sub>
                                  <time />
                                </div>
                              </add>
                              <time />
                            </div>
                            <time />
                          </div>
                        </cos>
                      </sub>
                    </mul>
                    <add>
                      <time />
                      <segment_id />
                    </add>
                  </add>
                  <pi />
                </sub>
              </mul>
              <add>
                <time />
                <segment_id />
              </add>
            </add>
          </add>
        </sin>
      </horizontal>
      <vertical>
        <sub>
          <mul>
            <sub>
              <div>
                <mul>
                  <segment_id />
                  <segment_id />
                </mul>
                <sub>
                  <lrf />
                  <time />
                </sub>
              </div>
              <sin>
                <add>
                  <lrf />
                  <adf />
                </add>
              </sin>
            </sub>
            <sub>
              <sin>
                <mul>
                  <time />
                  <const value="0.7055774362721701" />
                </mul>
              </sin>
              <div>
                <add>
                  <adf />
                  <pi />
                </add>
                <sin>
                  <pi />
                </sin>
              </div>
            </sub>
          </mul>
          <sub>
            <mul>
              <adf />
              <time />
            </mul>
            <add>
              <sin>
                <time />
              </sin>
              <div>
                <cos>
                  <time />
                </cos>
                <pi />
              </div>
            </add>
          </sub>
        </sub>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="1" fitness="100.81010357463983" generation="38" index="44" scene="corridor" terrain="rough" map_seed="3178628195783938166" trial_seeds="8786599985600741837">
    <genome version="2">
      <lrf orientation="124" range="21" threshold="249" />
      <horizontal>
        <sin>
          <add>
            <const value="0.2492721112752907" />
            <add>
              <mul>
                <cos>
                  <const value="1.40770742195705" />
                </cos>
                <sub>
                  <add>
                    <mul>
                      <cos>
                        <const value="1.40770742195705" />
                      </cos>
                      <sub>
                        <add>
                          <lrf />
                          <segment_id />
                        </add>
                        <cos>
                          <add>
                            <div>
                              <add>
                                <time />
                                <segment_id />
                              </add>
                              <time />
                            </div>
                            <div>
                              <sub>
                                <lrf />
                                <time />
                              </sub>
                              <add>
                                <time />
                                <time />
                              </add>
                            </div>
                          </add>
                        </cos>
                      </sub>
                    </mul>
                    <add>
                      <time />
                      <segment_id />
                    </add>
                  </add>
                  <pi />
                </sub>
              </mul>
              <add>
                <time />
                <segment_id />
              </add>
            </add>
          </add>
        </sin>
      </horizontal>
      <vertical>
        <sub>
          <sub>
            <div>
              <adf />
              <sub>
                <adf />
                <sin>
                  <mul>
                    <sin>
                      <const value="0.8839085515279015" />
                    </sin>
                    <sin>
                      <mul>
                        <adf />
                        <time />
                      </mul>
                    </sin>
                  </mul>
                </sin>
              </sub>
            </div>
            <sin>
              <add>
                <lrf />
                <adf />
              </add>
            </sin>
          </sub>
          <sub>
            <mul>
              <adf />
              <time />
            </mul>
            <div>
              <sub>
                <sin>
                  <mul>
                    <time />
                    <const value="0.7055774362721701" />
                  </mul>
                </sin>
                <div>
                  <add>
                    <adf />
                    <pi />
                  </add>
                  <mul>
                    <adf />
                    <time />
                  </mul>
                </div>
              </sub>
              <pi />
            </div>
          </sub>
        </sub>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="2" fitness="97.90202272651115" generation="33" index="128" scene="corridor" terrain="rough" map_seed="2828962043720486580" trial_seeds="1755473263197457085">
    <genome version="2">
      <lrf orientation="118" range="88" threshold="249" />
      <horizontal>
        <sin>
          <add>
            <const value="0.2492721112752907" />
            <add>
              <mul>
                <cos>
                  <const value="1.40770742195705" />
                </cos>
                <sub>
                  <segment_id />
                  <sin>
                    <add>
                      <mul>
                        <time />
                        <pi />
                      </mul>
                      <mul>
                        <sub>
                          <lrf />
                          <time />
                        </sub>
                        <segment_id />
                      </mul>
                    </add>
                  </sin>
                </sub>
              </mul>
              <sub>
                <add>
                  <mul>
                    <cos>
                      <const value="1.40770742195705" />
                    </cos>
                    <sub>
                      <sin>
                        <add>
                          <mul>
                            <sub>
                              <time />
                              <pi />
                            </sub>
                            <add>
                              <div>
                                <add>
                                  <sin>
                                    <add>
                                      <const value="0.2492721112752907" />
                                      <time />
                                    </add>
                                  </sin>
                                  <const value="0.18306408851615918" />
                                </add>
                                <sin>
                                  <cos>
                                    <mul>
                                      <const value="0.2492721112752907" />
                                      <sub>
                                        <const value="1.3487581999108198" />
                                        <time />
                                      </sub>
                                    </mul>
                                  </cos>
                                </sin>
                              </div>
                              <mul>
                                <const value="1.2383776077630908" />
                                <cos>
                                  <lrf />
                                </cos>
                              </mul>
                            </add>
                          </mul>
                          <sub>
                            <const value="0.2492721112752907" />
                            <pi />
                          </sub>
                        </add>
                      </sin>
                      <cos>
                        <sin>
                          <time />
                        </sin>
                      </cos>
                    </sub>
                  </mul>
                  <add>
                    <sin>
                      <cos>
                        <const value="1.40770742195705" />
                      </cos>
                    </sin>
                    <segment_id />
                  </add>
                </add>
                <sub>
                  <const value="1.3487581999108198" />
                  <time />
                </sub>
              </sub>
            </add>
          </add>
        </sin>
      </horizontal>
      <vertical>
        <sub>
          <mul>
            <mul>
              <adf />
              <div>
                <time />
                <time />
              </div>
            </mul>
            <sub>
              <mul>
                <sub>
                  <div>
                    <sub>
                      <mul>
                        <mul>
                          <adf />
                          <div>
                            <time />
                            <time />
                          </div>
                        </mul>
                        <sub>
                          <mul>
                            <sub>
                              <div>
                                <mul>
                                  <segment_id />
                                  <segment_id />
                                </mul>
                                <sub>
                                  <lrf />
                                  <time />
                                </sub>
                              </div>
                              <sin>
                                <add>
                                  <lrf />
                                  <sin>
                                    <sin>
                                      <time />
                                    </sin>
                                  </sin>
                                </add>
                              </sin>
                            </sub>
                            <sin>
                              <mul>
                                <adf />
                                <time />
                              </mul>
                            </sin>
                          </mul>
                          <sub>
                            <mul>
                              <adf />
                              <div>
                                <segment_id />
                                <segment_id />
                              </div>
                            </mul>
                            <add>
                              <sin>
                                <time />
                              </sin>
                              <div>
                                <sin>
                                  <const value="0.8839085515279015" />
                                </sin>
                                <pi />
                              </div>
                            </add>
                          </sub>
                        </sub>
                      </mul>
                      <sub>
                        <mul>
                          <adf />
                          <div>
                            <segment_id />
                            <div>
                              <div>
                                <time />
                                <sub>
                                  <adf />
                                  <time />
                                </sub>
                              </div>
                              <pi />
                            </div>
                          </div>
                        </mul>
                        <add>
                          <sin>
                            <time />
                          </sin>
                          <div>
                            <cos>
                              <time />
                            </cos>
                            <pi />
                          </div>
                        </add>
                      </sub>
                    </sub>
                    <sub>
                      <lrf />
                      <time />
                    </sub>
                  </div>
                  <sub>
                    <mul>
                      <sub>
                        <div>
                          <mul>
                            <segment_id />
                            <segment_id />
                          </mul>
                          <sub>
                            <lrf />
                            <time />
                          </sub>
                        </div>
                        <sin>
                          <add>
                            <lrf />
                            <adf />
                          </add>
                        </sin>
                      </sub>
                      <sin>
                        <mul>
                          <adf />
                          <time />
                        </mul>
                      </sin>
                    </mul>
                    <sub>
                      <mul>
                        <adf />
                        <div>
                          <segment_id />
                          <segment_id />
                        </div>
                      </mul>
                      <add>
                        <sin>
                          <time />
                        </sin>
                        <div>
                          <sin>
                            <const value="0.8839085515279015" />
                          </sin>
                          <pi />
                        </div>
                      </add>
                    </sub>
                  </sub>
                </sub>
                <sin>
                  <mul>
                    <adf />
                    <time />
                  </mul>
                </sin>
              </mul>
              <sub>
                <mul>
                  <adf />
                  <div>
                    <segment_id />
                    <segment_id />
                  </div>
                </mul>
                <add>
                  <sin>
                    <time />
                  </sin>
                  <div>
                    <sin>
                      <const value="0.8839085515279015" />
                    </sin>
                    <pi />
                  </div>
                </add>
              </sub>
            </sub>
          </mul>
          <sub>
            <mul>
              <adf />
              <div>
                <segment_id />
                <div>
                  <div>
                    <adf />
                    <adf />
                  </div>
                  <pi />
                </div>
              </div>
            </mul>
            <add>
              <sin>
                <time />
              </sin>
              <div>
                <sub>
                  <sin>
                    <mul>
                      <time />
                      <const value="0.7055774362721701" />
                    </mul>
                  </sin>
                  <div>
                    <add>
                      <adf />
                      <pi />
                    </add>
                    <sub>
                      <adf />
                      <time />
                    </sub>
                  </div>
                </sub>
                <pi />
              </div>
            </add>
          </sub>
        </sub>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="3" fitness="93.32791658413461" generation="39" index="86" scene="corridor" terrain="rough" map_seed="4070350434581005143" trial_seeds="397888774325489576">
    <genome version="2">
      <lrf orientation="124" range="241" threshold="146" />
      <horizontal>
        <sin>
          <add>
            <const value="0.2492721112752907" />
            <add>
              <mul>
                <cos>
                  <const value="1.40770742195705" />
                </cos>
                <sub>
                  <add>
                    <mul>
                      <cos>
                        <const value="1.40770742195705" />
                      </cos>
                      <sub>
                        <add>
                          <lrf />
                          <segment_id />
                        </add>
                        <cos>
                          <add>
                            <div>
                              <add>
                                <time />
                                <segment_id />
                              </add>
                              <time />
                            </div>
                            <div>
                              <sub>
                                <lrf />
                                <time />
                              </sub>
                              <add>
                                <time />
                                <time />
                              </add>
                            </div>
                          </add>
                        </cos>
                      </sub>
                    </mul>
                    <add>
                      <time />
                      <segment_id />
                    </add>
                  </add>
                  <pi />
                </sub>
              </mul>
              <add>
                <time />
                <segment_id />
              </add>
            </add>
          </add>
        </sin>
      </horizontal>
      <vertical>
        <sub>
          <sub>
            <div>
              <adf />
              <sub>
                <adf />
                <sin>
                  <mul>
                    <sin>
                      <const value="0.8839085515279015" />
                    </sin>
                    <sin>
                      <mul>
                        <adf />
                        <time />
                      </mul>
                    </sin>
                  </mul>
                </sin>
              </sub>
            </div>
            <sin>
              <add>
                <lrf />
                <adf />
              </add>
            </sin>
          </sub>
          <sub>
            <mul>
              <adf />
              <time />
            </mul>
            <div>
              <sub>
                <sin>
                  <mul>
                    <time />
                    <const value="0.7055774362721701" />
                  </mul>
                </sin>
                <div>
                  <add>
                    <adf />
                    <pi />
                  </add>
                  <mul>
                    <adf />
                    <time />
                  </mul>
                </div>
              </sub>
              <pi />
            </div>
          </sub>
        </sub>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="4" fitness="92.91590887222097" generation="32" index="76" scene="corridor" terrain="rough" map_seed="3685414441081916589" trial_seeds="8958826477853261419">
    <genome version="2">
      <lrf orientation="124" range="88" threshold="249" />
      <horizontal>
        <sin>
          <add>
            <const value="0.2492721112752907" />
            <add>
              <mul>
                <cos>
                  <const value="1.40770742195705" />
                </cos>
                <sub>
                  <segment_id />
                  <sin>
                    <add>
                      <mul>
                        <time />
                        <pi />
                      </mul>
                      <mul>
                        <sub>
                          <lrf />
                          <time />
                        </sub>
                        <segment_id />
                      </mul>
                    </add>
                  </sin>
                </sub>
              </mul>
              <sub>
                <add>
                  <mul>
                    <cos>
                      <const value="1.40770742195705" />
                    </cos>
                    <sub>
                      <sin>
                        <add>
                          <mul>
                            <sub>
                              <time />
                              <pi />
                            </sub>
                            <add>
                              <div>
                                <add>
                                  <sin>
                                    <add>
                                      <const value="0.2492721112752907" />
                                      <time />
                                    </add>
                                  </sin>
                                  <const value="0.18306408851615918" />
                                </add>
                                <sin>
                                  <cos>
                                    <mul>
                                      <const value="0.2492721112752907" />
                                      <sub>
                                        <const value="1.3487581999108198" />
                                        <time />
                                      </sub>
                                    </mul>
                                  </cos>
                                </sin>
                              </div>
                              <mul>
                                <const value="1.2383776077630908" />
                                <cos>
                                  <lrf />
                                </cos>
                              </mul>
                            </add>
                          </mul>
                          <sub>
                            <const value="0.2492721112752907" />
                            <pi />
                          </sub>
                        </add>
                      </sin>
                      <sin>
                        <time />
                      </sin>
                    </sub>
                  </mul>
                  <add>
                    <sin>
                      <cos>
                        <const value="1.40770742195705" />
                      </cos>
                    </sin>
                    <segment_id />
                  </add>
                </add>
                <sub>
                  <const value="1.3487581999108198" />
                  <time />
                </sub>
              </sub>
            </add>
          </add>
        </sin>
      </horizontal>
      <vertical>
        <sub>
          <mul>
            <mul>
              <adf />
              <div>
                <time />
                <time />
              </div>
            </mul>
            <sin>
              <time />
            </sin>
          </mul>
          <sub>
            <mul>
              <adf />
              <div>
                <segment_id />
                <div>
                  <div>
                    <adf />
                    <adf />
                  </div>
                  <pi />
                </div>
              </div>
            </mul>
            <add>
              <sin>
                <time />
              </sin>
              <div>
                <sub>
                  <sin>
                    <mul>
                      <time />
                      <const value="0.7055774362721701" />
                    </mul>
                  </sin>
                  <div>
                    <add>
                      <adf />
                      <pi />
                    </add>
                    <sub>
                      <adf />
                      <time />
                    </sub>
                  </div>
                </sub>
                <pi />
              </div>
            </add>
          </sub>
        </sub>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="5" fitness="92.74141395322614" generation="38" index="126" scene="corridor" terrain="rough" map_seed="3178628195783938166" trial_seeds="8786599985600741837">
    <genome version="2">
      <lrf orientation="124" range="88" threshold="249" />
      <horizontal>
        <sin>
          <add>
            <const value="0.2492721112752907" />
            <add>
              <mul>
                <cos>
                  <const value="1.40770742195705" />
                </cos>
                <sub>
                  <add>
                    <mul>
                      <cos>
                        <const value="1.40770742195705" />
                      </cos>
                      <sub>
                        <add>
                          <lrf />
                          <segment_id />
                        </add>
                        <cos>
                          <add>
                            <div>
                              <add>
                                <time />
                                <segment_id />
                              </add>
                              <time />
                            </div>
                            <div>
                              <sub>
                                <lrf />
                                <add>
                                  <time />
                                  <segment_id />
                                </add>
                              </sub>
                              <add>
                                <time />
                                <time />
                              </add>
                            </div>
                          </add>
                        </cos>
                      </sub>
                    </mul>
                    <add>
                      <time />
                      <segment_id />
                    </add>
                  </add>
                  <pi />
                </sub>
              </mul>
              <add>
                <time />
                <segment_id />
              </add>
            </add>
          </add>
        </sin>
      </horizontal>
      <vertical>
        <sub>
          <mul>
            <adf />
            <sub>
              <lrf />
              <time />
            </sub>
          </mul>
          <sub>
            <mul>
              <adf />
              <time />
            </mul>
            <add>
              <sin>
                <time />
              </sin>
              <div>
                <cos>
                  <time />
                </cos>
                <pi />
              </div>
            </add>
          </sub>
        </sub>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="6" fitness="91.28168378527158" generation="39" index="191" scene="corridor" terrain="rough" map_seed="4070350434581005143" trial_seeds="397888774325489576">
    <genome version="2">
      <lrf orientation="118" range="88" threshold="177" />
      <horizontal>
        <sin>
          <add>
            <const value="0.2492721112752907" />
            <add>
              <mul>
                <cos>
                  <const value="1.40770742195705" />
                </cos>
                <sub>
                  <segment_id />
                  <sin>
                    <add>
                      <mul>
                        <time />
                        <pi />
                      </mul>
                      <mul>
                        <sub>
                          <lrf />
                          <time />
                        </sub>
                        <segment_id />
                      </mul>
                    </add>
                  </sin>
                </sub>
              </mul>
              <sub>
                <add>
                  <mul>
                    <cos>
                      <const value="1.40770742195705" />
                    </cos>
                    <sub>
                      <sin>
                        <mul>
                          <cos>
                            <const value="1.40770742195705" />
                          </cos>
                          <sub>
                            <segment_id />
                            <sin>
                              <add>
                                <mul>
                                  <time />
                                  <pi />
                                </mul>
                                <mul>
                                  <sub>
                                    <lrf />
                                    <time />
                                  </sub>
                                  <segment_id />
                                </mul>
                              </add>
                            </sin>
                          </sub>
                        </mul>
                      </sin>
                      <cos>
                        <sin>
                          <time />
                        </sin>
                      </cos>
                    </sub>
                  </mul>
                  <add>
                    <sin>
                      <cos>
                        <const value="1.40770742195705" />
                      </cos>
                    </sin>
                    <segment_id />
                  </add>
                </add>
                <sub>
                  <const value="1.3487581999108198" />
                  <time />
                </sub>
              </sub>
            </add>
          </add>
        </sin>
      </horizontal>
      <vertical>
        <sub>
          <sub>
            <mul>
              <adf />
              <sub>
                <lrf />
                <time />
              </sub>
            </mul>
            <sub>
              <mul>
                <adf />
                <time />
              </mul>
              <add>
                <sin>
                  <time />
                </sin>
                <div>
                  <cos>
                    <time />
                  </cos>
                  <pi />
                </div>
              </add>
            </sub>
          </sub>
          <sub>
            <mul>
              <adf />
              <div>
                <segment_id />
                <div>
                  <div>
                    <adf />
                    <adf />
                  </div>
                  <pi />
                </div>
              </div>
            </mul>
            <add>
              <sin>
                <time />
              </sin>
              <div>
                <sub>
                  <sin>
                    <mul>
                      <time />
                      <const value="0.7055774362721701" />
                    </mul>
                  </sin>
                  <div>
                    <add>
                      <adf />
                      <pi />
                    </add>
                    <sub>
                      <adf />
                      <time />
                    </sub>
                  </div>
                </sub>
                <pi />
              </div>
            </add>
          </sub>
        </sub>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="7" fitness="89.80491299525289" generation="39" index="184" scene="corridor" terrain="rough" map_seed="4070350434581005143" trial_seeds="397888774325489576">
    <genome version="2">
      <lrf orientation="124" range="241" threshold="146" />
      <horizontal>
        <sin>
          <add>
            <const value="0.2492721112752907" />
            <add>
              <mul>
                <cos>
                  <const value="1.40770742195705" />
                </cos>
                <sub>
                  <add>
                    <mul>
                      <cos>
                        <const value="1.40770742195705" />
                      </cos>
                      <sub>
                        <add>
                          <lrf />
                          <segment_id />
                        </add>
                        <cos>
                          <add>
                            <div>
                              <add>
                                <time />
                                <segment_id />
                              </add>
                              <time />
                            </div>
                            <div>
                              <sub>
                                <sub>
                                  <segment_id />
                                  <cos>
                                    <sin>
                                      <time />
                                    </sin>
                                  </cos>
                                </sub>
                                <time />
                              </sub>
                              <add>
                                <time />
                                <time />
                              </add>
                            </div>
                          </add>
                        </cos>
                      </sub>
                    </mul>
                    <add>
                      <time />
                      <segment_id />
                    </add>
                  </add>
                  <pi />
                </sub>
              </mul>
              <add>
                <time />
                <segment_id />
              </add>
            </add>
          </add>
        </sin>
      </horizontal>
      <vertical>
        <sub>
          <sub>
            <div>
              <adf />
              <sub>
                <sin>
                  <lrf />
                </sin>
                <sin>
                  <mul>
                    <sin>
                      <const value="0.8839085515279015" />
                    </sin>
                    <sin>
                      <mul>
                        <adf />
                        <time />
                      </mul>
                    </sin>
                  </mul>
                </sin>
              </sub>
            </div>
            <sin>
              <add>
                <lrf />
                <adf />
              </add>
            </sin>
          </sub>
          <sub>
            <mul>
              <adf />
              <time />
            </mul>
            <add>
              <sin>
                <cos>
                  <time />
                </cos>
              </sin>
              <sin>
                <div>
                  <sub>
                    <sin>
                      <mul>
                        <time />
                        <const value="0.7055774362721701" />
                      </mul>
                    </sin>
                    <div>
                      <div>
                        <add>
                          <adf />
                          <pi />
                        </add>
                        <sin>
                          <pi />
                        </sin>
                      </div>
                      <sub>
                        <adf />
                        <time />
                      </sub>
                    </div>
                  </sub>
                  <pi />
                </div>
              </sin>
            </add>
          </sub>
        </sub>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="8" fitness="88.7329323310744" generation="24" index="51" scene="corridor" terrain="rough" map_seed="2221850134951685759" trial_seeds="3142899826482241098">
    <genome version="2">
      <lrf orientation="124" range="21" threshold="146" />
      <horizontal>
        <sin>
          <add>
            <const value="0.2492721112752907" />
            <add>
              <mul>
                <cos>
                  <const value="1.40770742195705" />
                </cos>
                <sub>
                  <sin>
                    <add>
                      <mul>
                        <sub>
                          <time />
                          <pi />
                        </sub>
                        <add>
                          <div>
                            <add>
                              <sin>
                                <add>
                                  <const value="0.2492721112752907" />
                                  <time />
                                </add>
                              </sin>
                              <const value="0.18306408851615918" />
                            </add>
                            <time />
                          </div>
                          <mul>
                            <const value="1.2383776077630908" />
                            <mul>
                              <add>
                                <div>
                                  <add>
                                    <pi />
                                    <const value="1.4622923215076802" />
                                  </add>
                                  <add>
                                    <time />
                                    <time />
                                  </add>
                                </div>
                                <sin>
                                  <time />
                                </sin>
                              </add>
                              <sin>
                                <add>
                                  <pi />
                                  <pi />
                                </add>
                              </sin>
                            </mul>
                          </mul>
                        </add>
                      </mul>
                      <sub>
                        <const value="0.2492721112752907" />
                        <pi />
                      </sub>
                    </add>
                  </sin>
                  <sin>
                    <add>
                      <mul>
                        <time />
                        <pi />
                      </mul>
                      <add>
                        <time />
                        <segment_id />
                      </add>
                    </add>
                  </sin>
                </sub>
              </mul>
              <sub>
                <add>
                  <add>
                    <div>
                      <add>
                        <time />
                        <segment_id />
                      </add>
                      <time />
                    </div>
                    <div>
                      <sub>
                        <segment_id />
                        <cos>
                          <const value="1.40770742195705" />
                        </cos>
                      </sub>
                      <time />
                    </div>
                  </add>
                  <add>
                    <sin>
                      <cos>
                        <const value="1.40770742195705" />
                      </cos>
                    </sin>
                    <segment_id />
                  </add>
                </add>
                <sub>
                  <const value="1.3487581999108198" />
                  <time />
                </sub>
              </sub>
            </add>
          </add>
        </sin>
      </horizontal>
      <vertical>
        <adf />
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="9" fitness="88.43532824111394" generation="34" index="3" scene="corridor" terrain="rough" map_seed="884527085060205241" trial_seeds="17468126998342303537">
    <genome version="2">
      <lrf orientation="124" range="88" threshold="249" />
      <horizontal>
        <sin>
          <add>
            <const value="0.2492721112752907" />
            <add>
              <mul>
                <cos>
                  <const value="1.40770742195705" />
                </cos>
                <sub>
                  <add>
                    <mul>
                      <cos>
                        <const value="1.40770742195705" />
                      </cos>
                      <sub>
                        <segment_id />
                        <cos>
                          <sin>
                            <time />
                          </sin>
                        </cos>
                      </sub>
                    </mul>
                    <add>
                      <time />
                      <segment_id />
                    </add>
                  </add>
                  <pi />
                </sub>
              </mul>
              <add>
                <time />
                <segment_id />
              </add>
            </add>
          </add>
        </sin>
      </horizontal>
      <vertical>
        <sub>
          <sub>
            <div>
              <adf />
              <sub>
                <sin>
                  <lrf />
                </sin>
                <sin>
                  <mul>
                    <sin>
                      <const value="0.8839085515279015" />
                    </sin>
                    <sin>
                      <adf />
                    </sin>
                  </mul>
                </sin>
              </sub>
            </div>
            <sin>
              <add>
                <lrf />
                <adf />
              </add>
            </sin>
          </sub>
          <sub>
            <mul>
              <adf />
              <time />
            </mul>
            <add>
              <sin>
                <time />
              </sin>
              <div>
                <cos>
                  <time />
                </cos>
                <pi />
              </div>
            </add>
          </sub>
        </sub>
      </vertical>
    </genome>
  </entry>
</hall_of_fame>
