<?xml version="1.0" encoding="UTF-8"?>
<hall_of_fame version="1" size="10" aggregate="mean">
  <entry stage="2" rank="0" fitness="73.56709694666536" generation="68" index="114" scene="corridor" terrain="rough" map_seed="1650895251680643282" trial_seeds="9066357365232834826">
    <genome version="2">
      <lrf orientation="108" range="110" threshold="185" />
      <horizontal>
        <sin>
          <div>
            <sub>
              <div>
                <time />
                <mul>
                  <sub>
                    <lrf />
                    <cos>
                      <segment_id />
                    </cos>
                  </sub>
                  <time />
                </mul>
              </div>
              <add>
                <time />
                <mul>
                  <pi />
                  <time />
                </mul>
              </add>
            </sub>
            <add>
              <sub>
                <lrf />
                <sub>
                  <sin>
                    <time />
                  </sin>
                  <mul>
                    <sub>
                      <cos>
                        <cos>
                          <mul>
                            <mul>
                              <pi />
                              <time />
                            </mul>
                            <add>
                              <sub>
                                <lrf />
                                <lrf />
                              </sub>
                              <sin>
                                <div>
                                  <sub>
                                    <div>
                                      <time />
                                      <sin>
                                        <time />
                                      </sin>
                                    </div>
                                    <add>
                                      <time />
                                      <mul>
                                        <pi />
                                        <time />
                                      </mul>
                                    </add>
                                  </sub>
                                  <add>
                                    <sub>
                                      <cos>
                                        <segment_id />
                                      </cos>
                                      <sub>
                                        <sin>
                                          <time />
                                        </sin>
                                        <mul>
                                          <sub>
                                            <pi />
                                            <cos>
                                              <sub>
                                                <sub>
                                                  <lrf />
                                                  <lrf />
                                                </sub>
                                                <time />
                                              </sub>
                                            </cos>
                                          </sub>
                                          <time />
                                        </mul>
                                      </sub>
                                    </sub>
                                    <sub>
                                      <cos>
                                        <time />
                                      </cos>
                                      <lrf />
                                    </sub>
                                  </add>
                                </div>
                              </sin>
                            </add>
                          </mul>
                        </cos>
                      </cos>
                      <cos>
                        <sub>
                          <sub>
                            <lrf />
                            <lrf />
                          </sub>
                          <time />
                        </sub>
                      </cos>
                    </sub>
                    <time />
                  </mul>
                </sub>
              </sub>
              <sub>
                <cos>
                  <sub>
                    <cos>
                      <time />
                    </cos>
                    <add>
                      <time />
                      <sin>
                        <time />
                      </sin>
                    </add>
                  </sub>
                </cos>
                <lrf />
              </sub>
            </add>
          </div>
        </sin>
      </horizontal>
      <vertical>
        <sin>
          <add>
            <mul>
              <cos>
                <mul>
                  <cos>
                    <mul>
                      <segment_id />
                      <adf />
                    </mul>
                  </cos>
                  <add>
                    <mul>
                      <lrf />
                      <sin>
                        <sub>
                          <time />
                          <segment_id />
                        </sub>
                      </sin>
                    </mul>
                    <add>
                      <cos>
                        <cos>
                          <cos>
                            <cos>
                              <time />
                            </cos>
                          </cos>
                        </cos>
                      </cos>
                      <sub>
                        <time />
                        <segment_id />
                      </sub>
                    </add>
                  </add>
                </mul>
              </cos>
              <div>
                <sin>
                  <time />
                </sin>
                <pi />
              </div>
            </mul>
            <add>
              <sin>
                <const value="1.3957481256110222" />
              </sin>
              <sub>
                <time />
                <segment_id />
              </sub>
            </add>
          </add>
        </sin>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="1" fitness="71.56528438608797" generation="67" index="99" scene="corridor" terrain="rough" map_seed="8460273147454419134" trial_seeds="10371525281501223048">
    <genome version="2">
      <lrf orientation="108" range="110" threshold="61" />
      <horizontal>
        <sin>
          <div>
            <mul>
              <segment_id />
              <sin>
                <cos>
                  <time />
                </cos>
              </sin>
            </mul>
            <sin>
              <div>
                <cos>
                  <cos>
                    <time />
                  </cos>
                </cos>
                <sub>
                  <lrf />
                  <lrf />
                </sub>
              </div>
            </sin>
          </div>
        </sin>
      </horizontal>
      <vertical>
        <sin>
          <add>
            <mul>
              <cos>
                <sub>
                  <time />
                  <segment_id />
                </sub>
              </cos>
              <sin>
                <cos>
                  <lrf />
                </cos>
              </sin>
            </mul>
            <add>
              <mul>
                <add>
                  <sin>
                    <const value="1.3957481256110222" />
                  </sin>
                  <lrf />
                </add>
                <sin>
                  <lrf />
                </sin>
              </mul>
              <sub>
                <time />
                <segment_id />
              </sub>
            </add>
          </add>
        </sin>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="2" fitness="67.57444712629089" generation="28" index="139" scene="corridor" terrain="rough" map_seed="5574607386285916057" trial_seeds="8225728507559825219">
    <genome version="2">
      <lrf orientation="108" range="81" threshold="185" />
      <horizontal>
        <sin>
          <div>
            <sub>
              <mul>
                <lrf />
                <lrf />
              </mul>
              <add>
                <time />
                <time />
              </add>
            </sub>
            <add>
              <lrf />
              <mul>
                <pi />
                <const value="1.1452544951768107" />
              </mul>
            </add>
          </div>
        </sin>
      </horizontal>
      <vertical>
        <sin>
          <add>
            <mul>
              <cos>
                <sub>
                  <time />
                  <segment_id />
                </sub>
              </cos>
              <sin>
                <cos>
                  <time />
                </cos>
              </sin>
            </mul>
            <add>
              <sin>
                <const value="1.3957481256110222" />
              </sin>
              <add>
                <div>
                  <cos>
                    <cos>
                      <mul>
                        <sin>
                          <sin>
                            <sin>
                              <adf />
                            </sin>
                          </sin>
                        </sin>
                        <mul>
                          <segment_id />
                          <adf />
                        </mul>
                      </mul>
                    </cos>
                  </cos>
                  <pi />
                </div>
                <sub>
                  <time />
                  <segment_id />
                </sub>
              </add>
            </add>
          </add>
        </sin>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="3" fitness="65.65789552805236" generation="56" index="194" scene="corridor" terrain="rough" map_seed="4382680352733874683" trial_seeds="7867513866368091951">
    <genome version="2">
      <lrf orientation="108" range="249" threshold="185" />
      <horizontal>
        <sin>
          <div>
            <sub>
              <cos>
                <time />
              </cos>
              <add>
                <time />
                <time />
              </add>
            </sub>
            <add>
              <sub>
                <lrf />
                <lrf />
              </sub>
              <sin>
                <div>
                  <sub>
                    <div>
                      <time />
                      <sin>
                        <time />
                      </sin>
                    </div>
                    <add>
                      <time />
                      <mul>
                        <div>
                          <time />
                          <lrf />
                        </div>
                        <time />
                      </mul>
                    </add>
                  </sub>
                  <add>
                    <sub>
                      <lrf />
                      <lrf />
                    </sub>
                    <sin>
                      <div>
                        <cos>
                          <add>
                            <lrf />
                            <sub>
                              <sin>
                                <time />
                              </sin>
                              <add>
                                <time />
                                <time />
                              </add>
                            </sub>
                          </add>
                        </cos>
                        <sub>
                          <lrf />
                          <lrf />
                        </sub>
                      </div>
                    </sin>
                  </add>
                </div>
              </sin>
            </add>
          </div>
        </sin>
      </horizontal>
      <vertical>
        <sin>
          <sin>
            <add>
              <cos>
                <cos>
                  <time />
                </cos>
              </cos>
              <add>
                <mul>
                  <cos>
                    <mul>
                      <add>
                        <sin>
                          <const value="1.3957481256110222" />
                        </sin>
                        <cos>
                          <time />
                        </cos>
                      </add>
                      <add>
                        <mul>
                          <lrf />
                          <sin>
                            <sub>
                              <time />
                              <segment_id />
                            </sub>
                          </sin>
                        </mul>
                        <sin>
                          <const value="1.3957481256110222" />
                        </sin>
                      </add>
                    </mul>
                  </cos>
                  <sin>
                    <cos>
                      <time />
                    </cos>
                  </sin>
                </mul>
                <sub>
                  <time />
                  <segment_id />
                </sub>
              </add>
            </add>
          </sin>
        </sin>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="4" fitness="64.23707515294286" generation="72" index="103" scene="corridor" terrain="rough" map_seed="6308440431484917356" trial_seeds="5559091429965791378">
    <genome version="2">
      <lrf orientation="108" range="110" threshold="61" />
      <horizontal>
        <cos>
          <mul>
            <mul>
              <pi />
              <time />
            </mul>
            <add>
              <sub>
                <lrf />
                <lrf />
              </sub>
              <sin>
                <div>
                  <sub>
                    <sin>
                      <time />
                    </sin>
                    <mul>
                      <sub>
                        <pi />
                        <cos>
                          <sub>
                            <sub>
                              <lrf />
                              <lrf />
                            </sub>
                            <time />
                          </sub>
                        </cos>
                      </sub>
                      <time />
                    </mul>
                  </sub>
                  <add>
                    <time />
                    <div>
                      <sub>
                        <div>
                          <time />
                          <sin>
                            <time />
                          </sin>
                        </div>
                        <add>
                          <time />
                          <sub>
                            <lrf />
                            <sin>
                              <time />
                            </sin>
                          </sub>
                        </add>
                      </sub>
                      <add>
                        <sub>
                          <lrf />
                          <sub>
                            <sin>
                              <time />
                            </sin>
                            <time />
                          </sub>
                        </sub>
                        <mul>
                          <sin>
                            <div>
                              <mul>
                                <pi />
                                <sin>
                                  <cos>
                                    <time />
                                  </cos>
                                </sin>
                              </mul>
                              <sin>
                                <time />
                              </sin>
                            </div>
                          </sin>
                          <sin>
                            <div>
                              <div>
                                <sin>
                                  <time />
                                </sin>
                                <lrf />
                              </div>
                              <cos>
                                <time />
                              </cos>
                            </div>
                          </sin>
                        </mul>
                      </add>
                    </div>
                  </add>
                </div>
              </sin>
            </add>
          </mul>
        </cos>
      </horizontal>
      <vertical>
        <sin>
          <sin>
            <sin>
              <add>
                <mul>
                  <cos>
                    <cos>
                      <sin>
                        <add>
                          <cos>
                            <sub>
                              <time />
                              <segment_id />
                            </sub>
                          </cos>
                          <add>
                            <sin>
                              <const value="1.3957481256110222" />
                            </sin>
                            <sub>
                              <time />
                              <segment_id />
                            </sub>
                          </add>
                        </add>
                      </sin>
                    </cos>
                  </cos>
                  <div>
                    <const value="1.3957481256110222" />
                    <time />
                  </div>
                </mul>
                <sub>
                  <time />
                  <segment_id />
                </sub>
              </add>
            </sin>
          </sin>
        </sin>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="5" fitness="64.14772245322985" generation="54" index="80" scene="corridor" terrain="rough" map_seed="243453732680723903" trial_seeds="13686749735609685180">
    <genome version="2">
      <lrf orientation="108" range="249" threshold="61" />
      <horizontal>
        <sin>
          <div>
            <sub>
              <cos>
                <time />
              </cos>
              <add>
                <time />
                <time />
              </add>
            </sub>
            <add>
              <sub>
                <lrf />
                <lrf />
              </sub>
              <sin>
                <div>
                  <sub>
                    <div>
                      <time />
                      <sin>
                        <time />
                      </sin>
                    </div>
                    <add>
                      <time />
                      <mul>
                        <div>
                          <time />
                          <lrf />
                        </div>
                        <time />
                      </mul>
                    </add>
                  </sub>
                  <add>
                    <sub>
                      <lrf />
                      <lrf />
                    </sub>
                    <sin>
                      <div>
                        <cos>
                          <add>
                            <lrf />
                            <sub>
                              <sin>
                                <time />
                              </sin>
                              <add>
                                <time />
                                <time />
                              </add>
                            </sub>
                          </add>
                        </cos>
                        <sub>
                          <lrf />
                          <lrf />
                        </sub>
                      </div>
                    </sin>
                  </add>
                </div>
              </sin>
            </add>
          </div>
        </sin>
      </horizontal>
      <vertical>
        <sin>
          <sin>
            <add>
              <cos>
                <mul>
                  <cos>
                    <mul>
                      <add>
                        <sin>
                          <const value="1.3957481256110222" />
                        </sin>
                        <cos>
                          <time />
                        </cos>
                      </add>
                      <add>
                        <mul>
                          <lrf />
                          <sin>
                            <sub>
                              <time />
                              <segment_id />
                            </sub>
                          </sin>
                        </mul>
                        <cos>
                          <time />
                        </cos>
                      </add>
                    </mul>
                  </cos>
                  <sin>
                    <cos>
                      <cos>
                        <time />
                      </cos>
                    </cos>
                  </sin>
                </mul>
              </cos>
              <add>
                <sin>
                  <const value="1.3957481256110222" />
                </sin>
                <sub>
                  <time />
                  <segment_id />
                </sub>
              </add>
            </add>
          </sin>
        </sin>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="6" fitness="63.360690581080874" generation="0" index="47" scene="corridor" terrain="smooth" map_seed="1" trial_seeds="6441711154667527843">
    <genome version="2">
      <lrf orientation="205" range="71" threshold="231" />
      <horizontal>
        <sin>
          <add>
            <time />
            <sub>
              <segment_id />
              <lrf />
            </sub>
          </add>
        </sin>
      </horizontal>
      <vertical>
        <sub>
          <div>
            <const value="1.8565646041299628" />
            <time />
          </div>
          <sub>
            <add>
              <lrf />
              <adf />
            </add>
            <lrf />
          </sub>
        </sub>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="7" fitness="60.667066114847756" generation="49" index="53" scene="corridor" terrain="rough" map_seed="7062551951660255182" trial_seeds="5175419288350542628">
    <genome version="2">
      <lrf orientation="108" range="110" threshold="130" />
      <horizontal>
        <cos>
          <time />
        </cos>
      </horizontal>
      <vertical>
        <sin>
          <add>
            <mul>
              <cos>
                <cos>
                  <mul>
                    <mul>
                      <div>
                        <const value="1.3957481256110222" />
                        <time />
                      </div>
                      <sub>
                        <time />
                        <segment_id />
                      </sub>
                    </mul>
                    <sub>
                      <segment_id />
                      <segment_id />
                    </sub>
                  </mul>
                </cos>
              </cos>
              <sin>
                <sin>
                  <sin>
                    <sub>
                      <sin>
                        <cos>
                          <time />
                        </cos>
                      </sin>
                      <segment_id />
                    </sub>
                  </sin>
                </sin>
              </sin>
            </mul>
            <add>
              <sin>
                <const value="1.3957481256110222" />
              </sin>
              <sub>
                <time />
                <segment_id />
              </sub>
            </add>
          </add>
        </sin>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="8" fitness="60.601201155181045" generation="27" index="127" scene="corridor" terrain="rough" map_seed="614407936720159726" trial_seeds="13745918957050001745">
    <genome version="2">
      <lrf orientation="108" range="110" threshold="255" />
      <horizontal>
        <sin>
          <div>
            <sub>
              <cos>
                <sub>
                  <mul>
                    <lrf />
                    <lrf />
                  </mul>
                  <sin>
                    <div>
                      <sub>
                        <mul>
                          <lrf />
                          <lrf />
                        </mul>
                        <add>
                          <time />
                          <time />
                        </add>
                      </sub>
                      <add>
                        <sub>
                          <lrf />
                          <lrf />
                        </sub>
                        <sub>
                          <lrf />
                          <lrf />
                        </sub>
                      </add>
                    </div>
                  </sin>
                </sub>
              </cos>
              <cos>
                <sub>
                  <div>
                    <sin>
                      <div>
                        <sub>
                          <mul>
                            <pi />
                            <const value="1.1452544951768107" />
                          </mul>
                          <add>
                            <time />
                            <time />
                          </add>
                        </sub>
                        <add>
                          <sub>
                            <lrf />
                            <lrf />
                          </sub>
                          <cos>
                            <sub>
                              <lrf />
                              <time />
                            </sub>
                          </cos>
                        </add>
                      </div>
                    </sin>
                    <add>
                      <sub>
                        <lrf />
                        <lrf />
                      </sub>
                      <div>
                        <div>
                          <div>
                            <lrf />
                            <time />
                          </div>
                          <lrf />
                        </div>
                        <sin>
                          <time />
                        </sin>
                      </div>
                    </add>
                  </div>
                  <time />
                </sub>
              </cos>
            </sub>
            <add>
              <cos>
                <mul>
                  <pi />
                  <time />
                </mul>
              </cos>
              <lrf />
            </add>
          </div>
        </sin>
      </horizontal>
      <vertical>
        <sin>
          <add>
            <mul>
              <cos>
                <sub>
                  <time />
                  <segment_id />
                </sub>
              </cos>
              <sin>
                <adf />
              </sin>
            </mul>
            <add>
              <sin>
                <const value="1.3957481256110222" />
              </sin>
              <sub>
                <time />
                <segment_id />
              </sub>
            </add>
          </add>
        </sin>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="9" fitness="60.143668941598314" generation="74" index="170" scene="corridor" terrain="rough" map_seed="2897393546314044191" trial_seeds="373263199295613819">
    <genome version="2">
      <lrf orientation="108" range="110" threshold="61" />
      <horizontal>
        <sin>
          <sin>
            <time />
          </sin>
        </sin>
      </horizontal>
      <vertical>
        <sin>
          <add>
            <mul>
              <cos>
                <cos>
                  <mul>
                    <mul>
                      <div>
                        <const value="1.3957481256110222" />
                        <time />
                      </div>
                      <sub>
                        <time />
                        <segment_id />
                      </sub>
                    </mul>
                    <sub>
                      <segment_id />
                      <segment_id />
                    </sub>
                  </mul>
                </cos>
              </cos>
              <cos>
                <sub>
                  <time />
                  <segment_id />
                </sub>
              </cos>
            </mul>
            <sin>
              <add>
                <mul>
                  <cos>
                    <cos>
                      <mul>
                        <mul>
                          <div>
                            <const value="1.3957481256110222" />
                            <time />
                          </div>
                          <sin>
                            <sub>
                              <time />
                              <segment_id />
                            </sub>
                          </sin>
                        </mul>
                        <sub>
                          <segment_id />
                          <segment_id />
                        </sub>
                      </mul>
                    </cos>
                  </cos>
                  <sin>
                    <sin>
                      <cos>
                        <mul>
                          <add>
                            <sin>
                              <const value="1.3957481256110222" />
                            </sin>
                            <mul>
                              <lrf />
                              <sin>
                                <sub>
                                  <time />
                                  <segment_id />
                                </sub>
                              </sin>
                            </mul>
                          </add>
                          <mul>
                            <segment_id />
                            <adf />
                          </mul>
                        </mul>
                      </cos>
                    </sin>
                  </sin>
                </mul>
                <add>
                  <sin>
                    <const value="1.3957481256110222" />
                  </sin>
                  <sub>
                    <time />
                    <segment_id />
                  </sub>
                </add>
              </add>
            </sin>
          </add>
        </sin>
      </vertical>
    </genome>
  </entry>
</hall_of_fame>
