<?xml version="1.0" encoding="UTF-8"?>
<hall_of_fame version="1" size="10" aggregate="mean">
  <entry stage="2" rank="0" fitness="120" generation="61" index="28" scene="corridor" terrain="rough" map_seed="5987547645473110902" trial_seeds="11776991407562960867">
    <genome version="2">
      <lrf orientation="2" range="92" threshold="182" />
      <horizontal>
        <cos>
          <add>
            <time />
            <segment_id />
          </add>
        </cos>
      </horizontal>
      <vertical>
        <sub>
          <lrf />
          <add>
            <add>
              <div>
                <div>
                  <sin>
                    <add>
                      <add>
                        <div>
                          <div>
                            <sin>
                              <const value="1.525913199621112" />
                            </sin>
                            <div>
                              <pi />
                              <segment_id />
                            </div>
                          </div>
                          <div>
                            <div>
                              <time />
                              <adf />
                            </div>
                            <sub>
                              <lrf />
                              <time />
                            </sub>
                          </div>
                        </div>
                        <sin>
                          <add>
                            <sub>
                              <lrf />
                              <adf />
                            </sub>
                            <sub>
                              <sub>
                                <sin>
                                  <div>
                                    <pi />
                                    <const value="0.590633811836262" />
                                  </div>
                                </sin>
                                <sin>
                                  <cos>
                                    <time />
                                  </cos>
                                </sin>
                              </sub>
                              <mul>
                                <div>
                                  <time />
                                  <lrf />
                                </div>
                                <add>
                                  <pi />
                                  <div>
                                    <div>
                                      <div>
                                        <div>
                                          <time />
                                          <adf />
                                        </div>
                                        <div>
                                          <pi />
                                          <segment_id />
                                        </div>
                                      </div>
                                      <sub>
                                        <lrf />
                                        <adf />
                                      </sub>
                                    </div>
                                    <div>
                                      <div>
                                        <div>
                                          <time />
                                          <adf />
                                        </div>
                                        <sub>
                                          <lrf />
                                          <time />
                                        </sub>
                                      </div>
                                      <add>
                                        <sin>
                                          <div>
                                            <pi />
                                            <const value="0.590633811836262" />
                                          </div>
                                        </sin>
                                        <segment_id />
                                      </add>
                                    </div>
                                  </div>
                                </add>
                              </mul>
                            </sub>
                          </add>
                        </sin>
                      </add>
                      <mul>
                        <cos>
                          <mul>
                            <add>
                              <time />
                              <pi />
                            </add>
                            <add>
                              <sin>
                                <mul>
                                  <div>
                                    <add>
                                      <pi />
                                      <const value="1.0050412202947212" />
                                    </add>
                                    <sub>
                                      <lrf />
                                      <adf />
                                    </sub>
                                  </div>
                                  <add>
                                    <segment_id />
                                    <time />
                                  </add>
                                </mul>
                              </sin>
                              <time />
                            </add>
                          </mul>
                        </cos>
                        <mul>
                          <div>
                            <lrf />
                            <const value="1.3825548505252245" />
                          </div>
                          <sin>
                            <div>
                              <pi />
                              <const value="0.590633811836262" />
                            </div>
                          </sin>
                        </mul>
                      </mul>
                    </add>
                  </sin>
                  <div>
                    <pi />
                    <segment_id />
                  </div>
                </div>
                <div>
                  <div>
                    <time />
                    <adf />
                  </div>
                  <adf />
                </div>
              </div>
              <mul>
                <const value="0.7718146762803191" />
                <lrf />
              </mul>
            </add>
            <adf />
          </add>
        </sub>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="1" fitness="118.92536326705086" generation="34" index="21" scene="corridor" terrain="rough" map_seed="5281644467306984502" trial_seeds="8457561112658387583">
    <genome version="2">
      <lrf orientation="169" range="16" threshold="162" />
      <horizontal>
        <cos>
          <add>
            <time />
            <segment_id />
          </add>
        </cos>
      </horizontal>
      <vertical>
        <sub>
          <lrf />
          <adf />
        </sub>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="2" fitness="97.7318938162906" generation="57" index="3" scene="corridor" terrain="rough" map_seed="6052413969473614127" trial_seeds="15407390639796262568">
    <genome version="2">
      <lrf orientation="169" range="195" threshold="12" />
      <horizontal>
        <sub>
          <sin>
            <sin>
              <add>
                <add>
                  <time />
                  <segment_id />
                </add>
                <pi />
              </add>
            </sin>
          </sin>
          <sin>
            <add>
              <time />
              <segment_id />
            </add>
          </sin>
        </sub>
      </horizontal>
      <vertical>
        <add>
          <add>
            <div>
              <div>
                <sin>
                  <add>
                    <add>
                      <div>
                        <div>
                          <sin>
                            <const value="1.525913199621112" />
                          </sin>
                          <div>
                            <pi />
                            <segment_id />
                          </div>
                        </div>
                        <div>
                          <div>
                            <time />
                            <adf />
                          </div>
                          <sub>
                            <lrf />
                            <time />
                          </sub>
                        </div>
                      </div>
                      <sin>
                        <add>
                          <sub>
                            <lrf />
                            <adf />
                          </sub>
                          <sub>
                            <sub>
                              <sin>
                                <div>
                                  <pi />
                                  <const value="0.590633811836262" />
                                </div>
                              </sin>
                              <add>
                                <pi />
                                <div>
                                  <div>
                                    <time />
                                    <sub>
                                      <lrf />
                                      <adf />
                                    </sub>
                                  </div>
                                  <sub>
                                    <lrf />
                                    <time />
                                  </sub>
                                </div>
                              </add>
                            </sub>
                            <mul>
                              <div>
                                <time />
                                <lrf />
                              </div>
                              <add>
                                <pi />
                                <div>
                                  <div>
                                    <time />
                                    <sub>
                                      <lrf />
                                      <adf />
                                    </sub>
                                  </div>
                                  <sub>
                                    <lrf />
                                    <time />
                                  </sub>
                                </div>
                              </add>
                            </mul>
                          </sub>
                        </add>
                      </sin>
                    </add>
                    <mul>
                      <cos>
                        <mul>
                          <add>
                            <div>
                              <time />
                              <adf />
                            </div>
                            <adf />
                          </add>
                          <add>
                            <segment_id />
                            <time />
                          </add>
                        </mul>
                      </cos>
                      <mul>
                        <div>
                          <lrf />
                          <const value="1.3825548505252245" />
                        </div>
                        <sin>
                          <div>
                            <pi />
                            <const value="0.590633811836262" />
                          </div>
                        </sin>
                      </mul>
                    </mul>
                  </add>
                </sin>
                <div>
                  <sub>
                    <lrf />
                    <time />
                  </sub>
                  <segment_id />
                </div>
              </div>
              <div>
                <div>
                  <time />
                  <adf />
                </div>
                <adf />
              </div>
            </div>
            <mul>
              <const value="0.7718146762803191" />
              <lrf />
            </mul>
          </add>
          <adf />
        </add>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="3" fitness="96.96094335724068" generation="60" index="96" scene="corridor" terrain="rough" map_seed="6464150983692039471" trial_seeds="17711229154870354253">
    <genome version="2">
      <lrf orientation="169" range="73" threshold="182" />
      <horizontal>
        <sub>
          <sin>
            <div>
              <cos>
                <sub>
                  <sin>
                    <sub>
                      <const value="1.7992153369011503" />
                      <lrf />
                    </sub>
                  </sin>
                  <add>
                    <add>
                      <time />
                      <segment_id />
                    </add>
                    <pi />
                  </add>
                </sub>
              </cos>
              <add>
                <time />
                <segment_id />
              </add>
            </div>
          </sin>
          <sin>
            <add>
              <time />
              <segment_id />
            </add>
          </sin>
        </sub>
      </horizontal>
      <vertical>
        <add>
          <add>
            <div>
              <div>
                <sin>
                  <add>
                    <add>
                      <div>
                        <div>
                          <sin>
                            <const value="1.525913199621112" />
                          </sin>
                          <div>
                            <pi />
                            <segment_id />
                          </div>
                        </div>
                        <div>
                          <div>
                            <time />
                            <adf />
                          </div>
                          <sub>
                            <lrf />
                            <time />
                          </sub>
                        </div>
                      </div>
                      <add>
                        <sub>
                          <lrf />
                          <time />
                        </sub>
                        <sub>
                          <sub>
                            <add>
                              <pi />
                              <const value="1.0050412202947212" />
                            </add>
                            <sin>
                              <cos>
                                <time />
                              </cos>
                            </sin>
                          </sub>
                          <mul>
                            <div>
                              <time />
                              <lrf />
                            </div>
                            <add>
                              <pi />
                              <const value="1.0050412202947212" />
                            </add>
                          </mul>
                        </sub>
                      </add>
                    </add>
                    <mul>
                      <add>
                        <pi />
                        <const value="1.0050412202947212" />
                      </add>
                      <mul>
                        <div>
                          <lrf />
                          <const value="1.3825548505252245" />
                        </div>
                        <sin>
                          <div>
                            <pi />
                            <const value="0.590633811836262" />
                          </div>
                        </sin>
                      </mul>
                    </mul>
                  </add>
                </sin>
                <div>
                  <pi />
                  <segment_id />
                </div>
              </div>
              <div>
                <div>
                  <time />
                  <adf />
                </div>
                <adf />
              </div>
            </div>
            <mul>
              <const value="0.7718146762803191" />
              <lrf />
            </mul>
          </add>
          <adf />
        </add>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="4" fitness="96.3220779976145" generation="61" index="8" scene="corridor" terrain="rough" map_seed="5987547645473110902" trial_seeds="11776991407562960867">
    <genome version="2">
      <lrf orientation="2" range="92" threshold="182" />
      <horizontal>
        <cos>
          <add>
            <time />
            <add>
              <time />
              <segment_id />
            </add>
          </add>
        </cos>
      </horizontal>
      <vertical>
        <sub>
          <lrf />
          <add>
            <add>
              <div>
                <div>
                  <sin>
                    <add>
                      <add>
                        <div>
                          <div>
                            <sin>
                              <sub>
                                <sin>
                                  <div>
                                    <pi />
                                    <const value="0.590633811836262" />
                                  </div>
                                </sin>
                                <sin>
                                  <cos>
                                    <time />
                                  </cos>
                                </sin>
                              </sub>
                            </sin>
                            <div>
                              <pi />
                              <segment_id />
                            </div>
                          </div>
                          <div>
                            <div>
                              <time />
                              <adf />
                            </div>
                            <adf />
                          </div>
                        </div>
                        <mul>
                          <const value="0.7718146762803191" />
                          <lrf />
                        </mul>
                      </add>
                      <mul>
                        <cos>
                          <mul>
                            <add>
                              <time />
                              <pi />
                            </add>
                            <add>
                              <sin>
                                <mul>
                                  <div>
                                    <add>
                                      <pi />
                                      <const value="1.0050412202947212" />
                                    </add>
                                    <sub>
                                      <lrf />
                                      <adf />
                                    </sub>
                                  </div>
                                  <add>
                                    <segment_id />
                                    <time />
                                  </add>
                                </mul>
                              </sin>
                              <time />
                            </add>
                          </mul>
                        </cos>
                        <mul>
                          <div>
                            <lrf />
                            <const value="1.3825548505252245" />
                          </div>
                          <sub>
                            <lrf />
                            <time />
                          </sub>
                        </mul>
                      </mul>
                    </add>
                  </sin>
                  <div>
                    <pi />
                    <segment_id />
                  </div>
                </div>
                <div>
                  <div>
                    <time />
                    <adf />
                  </div>
                  <adf />
                </div>
              </div>
              <mul>
                <const value="0.7718146762803191" />
                <lrf />
              </mul>
            </add>
            <adf />
          </add>
        </sub>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="5" fitness="93.47726111640434" generation="54" index="55" scene="corridor" terrain="rough" map_seed="1677266620245381177" trial_seeds="10790729895061237510">
    <genome version="2">
      <lrf orientation="169" range="73" threshold="162" />
      <horizontal>
        <sub>
          <sin>
            <sin>
              <add>
                <add>
                  <time />
                  <segment_id />
                </add>
                <pi />
              </add>
            </sin>
          </sin>
          <sin>
            <add>
              <time />
              <segment_id />
            </add>
          </sin>
        </sub>
      </horizontal>
      <vertical>
        <add>
          <add>
            <div>
              <div>
                <sin>
                  <add>
                    <add>
                      <div>
                        <div>
                          <sin>
                            <const value="1.525913199621112" />
                          </sin>
                          <div>
                            <pi />
                            <segment_id />
                          </div>
                        </div>
                        <div>
                          <div>
                            <time />
                            <adf />
                          </div>
                          <sub>
                            <lrf />
                            <time />
                          </sub>
                        </div>
                      </div>
                      <sin>
                        <add>
                          <sub>
                            <lrf />
                            <adf />
                          </sub>
                          <sub>
                            <sub>
                              <sin>
                                <div>
                                  <pi />
                                  <const value="0.590633811836262" />
                                </div>
                              </sin>
                              <sin>
                                <cos>
                                  <time />
                                </cos>
                              </sin>
                            </sub>
                            <div>
                              <sin>
                                <add>
                                  <add>
                                    <div>
                                      <div>
                                        <sin>
                                          <const value="1.525913199621112" />
                                        </sin>
                                        <div>
                                          <pi />
                                          <segment_id />
                                        </div>
                                      </div>
                                      <div>
                                        <div>
                                          <time />
                                          <adf />
                                        </div>
                                        <sub>
                                          <lrf />
                                          <time />
                                        </sub>
                                      </div>
                                    </div>
                                    <sin>
                                      <add>
                                        <sub>
                                          <lrf />
                                          <adf />
                                        </sub>
                                        <sub>
                                          <sub>
                                            <sin>
                                              <div>
                                                <pi />
                                                <const value="0.590633811836262" />
                                              </div>
                                            </sin>
                                            <sin>
                                              <cos>
                                                <time />
                                              </cos>
                                            </sin>
                                          </sub>
                                          <mul>
                                            <div>
                                              <time />
                                              <lrf />
                                            </div>
                                            <add>
                                              <pi />
                                              <div>
                                                <div>
                                                  <time />
                                                  <sub>
                                                    <lrf />
                                                    <adf />
                                                  </sub>
                                                </div>
                                                <add>
                                                  <time />
                                                  <pi />
                                                </add>
                                              </div>
                                            </add>
                                          </mul>
                                        </sub>
                                      </add>
                                    </sin>
                                  </add>
                                  <mul>
                                    <cos>
                                      <mul>
                                        <add>
                                          <time />
                                          <pi />
                                        </add>
                                        <add>
                                          <segment_id />
                                          <time />
                                        </add>
                                      </mul>
                                    </cos>
                                    <lrf />
                                  </mul>
                                </add>
                              </sin>
                              <div>
                                <pi />
                                <segment_id />
                              </div>
                            </div>
                          </sub>
                        </add>
                      </sin>
                    </add>
                    <mul>
                      <cos>
                        <sub>
                          <lrf />
                          <adf />
                        </sub>
                      </cos>
                      <mul>
                        <div>
                          <lrf />
                          <const value="1.3825548505252245" />
                        </div>
                        <sin>
                          <div>
                            <pi />
                            <const value="0.590633811836262" />
                          </div>
                        </sin>
                      </mul>
                    </mul>
                  </add>
                </sin>
                <div>
                  <pi />
                  <segment_id />
                </div>
              </div>
              <div>
                <div>
                  <time />
                  <adf />
                </div>
                <adf />
              </div>
            </div>
            <mul>
              <const value="0.7718146762803191" />
              <lrf />
            </mul>
          </add>
          <adf />
        </add>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="6" fitness="89.9989676642233" generation="61" index="80" scene="corridor" terrain="rough" map_seed="5987547645473110902" trial_seeds="11776991407562960867">
    <genome version="2">
      <lrf orientation="2" range="92" threshold="162" />
      <horizontal>
        <sin>
          <add>
            <time />
            <segment_id />
          </add>
        </sin>
      </horizontal>
      <vertical>
        <sub>
          <lrf />
          <add>
            <add>
              <div>
                <div>
                  <sin>
                    <cos>
                      <time />
                    </cos>
                  </sin>
                  <div>
                    <pi />
                    <segment_id />
                  </div>
                </div>
                <div>
                  <div>
                    <time />
                    <adf />
                  </div>
                  <adf />
                </div>
              </div>
              <mul>
                <const value="0.7718146762803191" />
                <lrf />
              </mul>
            </add>
            <adf />
          </add>
        </sub>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="7" fitness="89.75360677276323" generation="61" index="197" scene="corridor" terrain="rough" map_seed="5987547645473110902" trial_seeds="11776991407562960867">
    <genome version="2">
      <lrf orientation="169" range="73" threshold="162" />
      <horizontal>
        <sin>
          <cos>
            <add>
              <sin>
                <sub>
                  <const value="1.7992153369011503" />
                  <lrf />
                </sub>
              </sin>
              <add>
                <add>
                  <time />
                  <segment_id />
                </add>
                <time />
              </add>
            </add>
          </cos>
        </sin>
      </horizontal>
      <vertical>
        <add>
          <div>
            <sub>
              <lrf />
              <adf />
            </sub>
            <add>
              <sin>
                <sin>
                  <div>
                    <pi />
                    <const value="0.590633811836262" />
                  </div>
                </sin>
              </sin>
              <segment_id />
            </add>
          </div>
          <div>
            <div>
              <time />
              <adf />
            </div>
            <sub>
              <lrf />
              <time />
            </sub>
          </div>
        </add>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="8" fitness="89.15977299167112" generation="60" index="146" scene="corridor" terrain="rough" map_seed="6464150983692039471" trial_seeds="17711229154870354253">
    <genome version="2">
      <lrf orientation="2" range="73" threshold="182" />
      <horizontal>
        <cos>
          <add>
            <add>
              <time />
              <segment_id />
            </add>
            <add>
              <cos>
                <sin>
                  <add>
                    <add>
                      <time />
                      <segment_id />
                    </add>
                    <pi />
                  </add>
                </sin>
              </cos>
              <pi />
            </add>
          </add>
        </cos>
      </horizontal>
      <vertical>
        <sub>
          <lrf />
          <add>
            <add>
              <div>
                <div>
                  <sin>
                    <add>
                      <add>
                        <div>
                          <lrf />
                          <div>
                            <div>
                              <time />
                              <adf />
                            </div>
                            <sub>
                              <lrf />
                              <time />
                            </sub>
                          </div>
                        </div>
                        <sin>
                          <add>
                            <sub>
                              <lrf />
                              <adf />
                            </sub>
                            <sub>
                              <sub>
                                <sin>
                                  <div>
                                    <pi />
                                    <const value="0.590633811836262" />
                                  </div>
                                </sin>
                                <sin>
                                  <cos>
                                    <time />
                                  </cos>
                                </sin>
                              </sub>
                              <mul>
                                <div>
                                  <time />
                                  <lrf />
                                </div>
                                <add>
                                  <pi />
                                  <div>
                                    <div>
                                      <div>
                                        <div>
                                          <time />
                                          <adf />
                                        </div>
                                        <div>
                                          <pi />
                                          <segment_id />
                                        </div>
                                      </div>
                                      <sub>
                                        <lrf />
                                        <adf />
                                      </sub>
                                    </div>
                                    <div>
                                      <sub>
                                        <lrf />
                                        <adf />
                                      </sub>
                                      <add>
                                        <sin>
                                          <div>
                                            <pi />
                                            <const value="0.590633811836262" />
                                          </div>
                                        </sin>
                                        <segment_id />
                                      </add>
                                    </div>
                                  </div>
                                </add>
                              </mul>
                            </sub>
                          </add>
                        </sin>
                      </add>
                      <mul>
                        <cos>
                          <mul>
                            <add>
                              <time />
                              <pi />
                            </add>
                            <add>
                              <sin>
                                <sin>
                                  <div>
                                    <pi />
                                    <const value="0.590633811836262" />
                                  </div>
                                </sin>
                              </sin>
                              <time />
                            </add>
                          </mul>
                        </cos>
                        <mul>
                          <div>
                            <lrf />
                            <const value="1.3825548505252245" />
                          </div>
                          <sin>
                            <div>
                              <pi />
                              <const value="0.590633811836262" />
                            </div>
                          </sin>
                        </mul>
                      </mul>
                    </add>
                  </sin>
                  <div>
                    <pi />
                    <segment_id />
                  </div>
                </div>
                <div>
                  <div>
                    <time />
                    <adf />
                  </div>
                  <adf />
                </div>
              </div>
              <mul>
                <const value="0.7718146762803191" />
                <lrf />
              </mul>
            </add>
            <adf />
          </add>
        </sub>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="9" fitness="89.07285171578764" generation="56" index="21" scene="corridor" terrain="rough" map_seed="8413518394668138770" trial_seeds="10486014284192748138">
    <genome version="2">
      <lrf orientation="2" range="73" threshold="162" />
      <horizontal>
        <cos>
          <add>
            <time />
            <add>
              <time />
              <segment_id />
            </add>
          </add>
        </cos>
      </horizontal>
      <vertical>
        <sub>
          <lrf />
          <add>
            <add>
              <div>
                <div>
                  <sin>
                    <add>
                      <add>
                        <div>
                          <div>
                            <sin>
                              <const value="1.525913199621112" />
                            </sin>
                            <div>
                              <pi />
                              <segment_id />
                            </div>
                          </div>
                          <div>
                            <div>
                              <time />
                              <adf />
                            </div>
                            <sub>
                              <lrf />
                              <time />
                            </sub>
                          </div>
                        </div>
                        <sin>
                          <add>
                            <sub>
                              <lrf />
                              <adf />
                            </sub>
                            <sub>
                              <sub>
                                <sin>
                                  <div>
                                    <pi />
                                    <const value="0.590633811836262" />
                                  </div>
                                </sin>
                                <sin>
                                  <cos>
                                    <time />
                                  </cos>
                                </sin>
                              </sub>
                              <mul>
                                <div>
                                  <time />
                                  <lrf />
                                </div>
                                <add>
                                  <pi />
                                  <div>
                                    <div>
                                      <div>
                                        <div>
                                          <time />
                                          <adf />
                                        </div>
                                        <div>
                                          <pi />
                                          <segment_id />
                                        </div>
                                      </div>
                                      <sub>
                                        <lrf />
                                        <adf />
                                      </sub>
                                    </div>
                                    <div>
                                      <div>
                                        <div>
                                          <time />
                                          <adf />
                                        </div>
                                        <sub>
                                          <lrf />
                                          <time />
                                        </sub>
                                      </div>
                                      <add>
                                        <sin>
                                          <div>
                                            <pi />
                                            <const value="0.590633811836262" />
                                          </div>
                                        </sin>
                                        <segment_id />
                                      </add>
                                    </div>
                                  </div>
                                </add>
                              </mul>
                            </sub>
                          </add>
                        </sin>
                      </add>
                      <mul>
                        <cos>
                          <mul>
                            <add>
                              <time />
                              <pi />
                            </add>
                            <add>
                              <sin>
                                <mul>
                                  <div>
                                    <add>
                                      <pi />
                                      <const value="1.0050412202947212" />
                                    </add>
                                    <sub>
                                      <lrf />
                                      <adf />
                                    </sub>
                                  </div>
                                  <add>
                                    <segment_id />
                                    <time />
                                  </add>
                                </mul>
                              </sin>
                              <time />
                            </add>
                          </mul>
                        </cos>
                        <mul>
                          <div>
                            <lrf />
                            <const value="1.3825548505252245" />
                          </div>
                          <sin>
                            <div>
                              <pi />
                              <const value="0.590633811836262" />
                            </div>
                          </sin>
                        </mul>
                      </mul>
                    </add>
                  </sin>
                  <div>
                    <pi />
                    <segment_id />
                  </div>
                </div>
                <div>
                  <div>
                    <time />
                    <adf />
                  </div>
                  <adf />
                </div>
              </div>
              <mul>
                <const value="0.7718146762803191" />
                <lrf />
              </mul>
            </add>
            <adf />
          </add>
        </sub>
      </vertical>
    </genome>
  </entry>
</hall_of_fame>
