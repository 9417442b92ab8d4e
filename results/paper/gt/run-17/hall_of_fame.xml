<?xml version="1.0" encoding="UTF-8"?>
<hall_of_fame version="1" size="10" aggregate="mean">
  <entry stage="2" rank="0" fitness="120" generation="9" index="5" scene="corridor" terrain="rough" map_seed="1819780724062790797" trial_seeds="10309588150916132120">
    <genome version="2">
      <lrf orientation="59" range="59" threshold="164" />
      <horizontal>
        <sub>
          <cos>
            <sub>
              <segment_id />
              <time />
            </sub>
          </cos>
          <mul>
            <lrf />
            <add>
              <pi />
              <sin>
                <mul>
                  <lrf />
                  <lrf />
                </mul>
              </sin>
            </add>
          </mul>
        </sub>
      </horizontal>
      <vertical>
        <add>
          <const value="0.15602294901484592" />
          <adf />
        </add>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="1" fitness="101.40942423435831" generation="6" index="1" scene="corridor" terrain="rough" map_seed="6482717245373172515" trial_seeds="859306707243221829">
    <genome version="2">
      <lrf orientation="59" range="36" threshold="243" />
      <horizontal>
        <sub>
          <cos>
            <sub>
              <segment_id />
              <time />
            </sub>
          </cos>
          <mul>
            <lrf />
            <add>
              <pi />
              <sin>
                <mul>
                  <lrf />
                  <lrf />
                </mul>
              </sin>
            </add>
          </mul>
        </sub>
      </horizontal>
      <vertical>
        <add>
          <const value="0.15602294901484592" />
          <adf />
        </add>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="2" fitness="84.80235365657943" generation="8" index="190" scene="corridor" terrain="rough" map_seed="4302848209493080047" trial_seeds="8100390962873531428">
    <genome version="2">
      <lrf orientation="79" range="237" threshold="112" />
      <horizontal>
        <cos>
          <sub>
            <segment_id />
            <time />
          </sub>
        </cos>
      </horizontal>
      <vertical>
        <div>
          <adf />
          <sin>
            <cos>
              <cos>
                <sin>
                  <add>
                    <sub>
                      <sub>
                        <add>
                          <const value="0.15602294901484592" />
                          <adf />
                        </add>
                        <add>
                          <adf />
                          <const value="0.9004776457067611" />
                        </add>
                      </sub>
                      <add>
                        <adf />
                        <const value="0.9004776457067611" />
                      </add>
                    </sub>
                    <sub>
                      <sin>
                        <time />
                      </sin>
                      <sub>
                        <sub>
                          <time />
                          <const value="1.2447563321708182" />
                        </sub>
                        <sub>
                          <add>
                            <sin>
                              <pi />
                            </sin>
                            <pi />
                          </add>
                          <sub>
                            <add>
                              <sin>
                                <pi />
                              </sin>
                              <sin>
                                <pi />
                              </sin>
                            </add>
                            <mul>
                              <add>
                                <adf />
                                <time />
                              </add>
                              <sin>
                                <segment_id />
                              </sin>
                            </mul>
                          </sub>
                        </sub>
                      </sub>
                    </sub>
                  </add>
                </sin>
              </cos>
            </cos>
          </sin>
        </div>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="3" fitness="79.54907079177934" generation="7" index="34" scene="corridor" terrain="rough" map_seed="4960956482580140675" trial_seeds="1733436117724469627">
    <genome version="2">
      <lrf orientation="28" range="84" threshold="247" />
      <horizontal>
        <add>
          <sin>
            <cos>
              <sub>
                <segment_id />
                <time />
              </sub>
            </cos>
          </sin>
          <cos>
            <sub>
              <segment_id />
              <time />
            </sub>
          </cos>
        </add>
      </horizontal>
      <vertical>
        <sub>
          <div>
            <adf />
            <sub>
              <sub>
                <sin>
                  <pi />
                </sin>
                <const value="1.2447563321708182" />
              </sub>
              <sin>
                <cos>
                  <cos>
                    <cos>
                      <time />
                    </cos>
                  </cos>
                </cos>
              </sin>
            </sub>
          </div>
          <mul>
            <lrf />
            <mul>
              <const value="1.519927434953801" />
              <sub>
                <segment_id />
                <div>
                  <add>
                    <add>
                      <div>
                        <pi />
                        <adf />
                      </div>
                      <sin>
                        <pi />
                      </sin>
                    </add>
                    <pi />
                  </add>
                  <cos>
                    <sin>
                      <sin>
                        <sin>
                          <const value="1.3837340726059681" />
                        </sin>
                      </sin>
                    </sin>
                  </cos>
                </div>
              </sub>
            </mul>
          </mul>
        </sub>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="4" fitness="74.34924884699466" generation="0" index="14" scene="corridor" terrain="smooth" map_seed="1" trial_seeds="8404142831738243175">
    <genome version="2">
      <lrf orientation="194" range="8" threshold="212" />
      <horizontal>
        <add>
          <cos>
            <sub>
              <segment_id />
              <time />
            </sub>
          </cos>
          <mul>
            <lrf />
            <mul>
              <add>
                <segment_id />
                <segment_id />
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
      </horizontal>
      <vertical>
        <sub>
          <div>
            <adf />
            <sub>
              <sub>
                <time />
                <const value="1.2447563321708182" />
              </sub>
              <sin>
                <mul>
                  <add>
                    <sin>
                      <add>
                        <mul>
                          <cos>
                            <time />
                          </cos>
                          <sub>
                            <time />
                            <const value="1.2447563321708182" />
                          </sub>
                        </mul>
                        <sub>
                          <sin>
                            <time />
                          </sin>
                          <sub>
                            <sub>
                              <time />
                              <const value="1.2447563321708182" />
                            </sub>
                            <sin>
                              <sub>
                                <sin>
                                  <add>
                                    <sub>
                                      <const value="0.347924966299646" />
                                      <time />
                                    </sub>
                                    <pi />
                                  </add>
                                </sin>
                                <adf />
                              </sub>
                            </sin>
                          </sub>
                        </sub>
                      </add>
                    </sin>
                    <sub>
                      <add>
                        <sin>
                          <pi />
                        </sin>
                        <pi />
                      </add>
                      <sub>
                        <add>
                          <sin>
                            <pi />
                          </sin>
                          <sin>
                            <pi />
                          </sin>
                        </add>
                        <mul>
                          <add>
                            <adf />
                            <time />
                          </add>
                          <add>
                            <sub>
                              <sin>
                                <time />
                              </sin>
                              <sub>
                                <sub>
                                  <time />
                                  <const value="1.2447563321708182" />
                                </sub>
                                <sin>
                                  <sub>
                                    <sin>
                                      <add>
                                        <sub>
                                          <const value="0.347924966299646" />
                                          <time />
                                        </sub>
                                        <pi />
                                      </add>
                                    </sin>
                                    <adf />
                                  </sub>
                                </sin>
                              </sub>
                            </sub>
                            <sin>
                              <pi />
                            </sin>
                          </add>
                        </mul>
                      </sub>
                    </sub>
                  </add>
                  <sub>
                    <sub>
                      <time />
                      <const value="1.2447563321708182" />
                    </sub>
                    <cos>
                      <time />
                    </cos>
                  </sub>
                </mul>
              </sin>
            </sub>
          </div>
          <mul>
            <lrf />
            <div>
              <time />
              <mul>
                <lrf />
                <div>
                  <add>
                    <segment_id />
                    <lrf />
                  </add>
                  <cos>
                    <add>
                      <mul>
                        <cos>
                          <div>
                            <div>
                              <sin>
                                <adf />
                              </sin>
                              <mul>
                                <pi />
                                <pi />
                              </mul>
                            </div>
                            <div>
                              <cos>
                                <adf />
                              </cos>
                              <div>
                                <add>
                                  <segment_id />
                                  <lrf />
                                </add>
                                <cos>
                                  <mul>
                                    <cos>
                                      <sub>
                                        <add>
                                          <time />
                                          <adf />
                                        </add>
                                        <lrf />
                                      </sub>
                                    </cos>
                                    <time />
                                  </mul>
                                </cos>
                              </div>
                            </div>
                          </div>
                        </cos>
                        <add>
                          <mul>
                            <cos>
                              <const value="0.6438110801800019" />
                            </cos>
                            <segment_id />
                          </mul>
                          <div>
                            <mul>
                              <cos>
                                <const value="1.6539979868604802" />
                              </cos>
                              <cos>
                                <const value="0.009923219439981867" />
                              </cos>
                            </mul>
                            <div>
                              <sub>
                                <const value="0.12005015930011464" />
                                <segment_id />
                              </sub>
                              <div>
                                <add>
                                  <cos>
                                    <pi />
                                  </cos>
                                  <mul>
                                    <add>
                                      <pi />
                                      <pi />
                                    </add>
                                    <cos>
                                      <div>
                                        <cos>
                                          <mul>
                                            <mul>
                                              <lrf />
                                              <lrf />
                                            </mul>
                                            <adf />
                                          </mul>
                                        </cos>
                                        <pi />
                                      </div>
                                    </cos>
                                  </mul>
                                </add>
                                <cos>
                                  <adf />
                                </cos>
                              </div>
                            </div>
                          </div>
                        </add>
                      </mul>
                      <mul>
                        <add>
                          <segment_id />
                          <adf />
                        </add>
                        <sin>
                          <pi />
                        </sin>
                      </mul>
                    </add>
                  </cos>
                </div>
              </mul>
            </div>
          </mul>
        </sub>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="5" fitness="73.03857235018624" generation="5" index="3" scene="corridor" terrain="rough" map_seed="4534453061599119654" trial_seeds="9730142013664541314">
    <genome version="2">
      <lrf orientation="183" range="7" threshold="38" />
      <horizontal>
        <sub>
          <cos>
            <sub>
              <segment_id />
              <time />
            </sub>
          </cos>
          <mul>
            <lrf />
            <mul>
              <div>
                <const value="1.6657421988450494" />
                <const value="0.9251199782500725" />
              </div>
              <sin>
                <mul>
                  <time />
                  <pi />
                </mul>
              </sin>
            </mul>
          </mul>
        </sub>
      </horizontal>
      <vertical>
        <add>
          <div>
            <adf />
            <sub>
              <const value="1.2447563321708182" />
              <sin>
                <cos>
                  <cos>
                    <cos>
                      <time />
                    </cos>
                  </cos>
                </cos>
              </sin>
            </sub>
          </div>
          <mul>
            <lrf />
            <div>
              <sin>
                <const value="0.7615391775970763" />
              </sin>
              <mul>
                <segment_id />
                <div>
                  <mul>
                    <const value="0.9537064094857397" />
                    <lrf />
                  </mul>
                  <cos>
                    <sin>
                      <sin>
                        <sin>
                          <const value="0.8346289456984097" />
                        </sin>
                      </sin>
                    </sin>
                  </cos>
                </div>
              </mul>
            </div>
          </mul>
        </add>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="6" fitness="71.65979020515013" generation="0" index="162" scene="corridor" terrain="smooth" map_seed="1" trial_seeds="8404142831738243175">
    <genome version="2">
      <lrf orientation="138" range="184" threshold="0" />
      <horizontal>
        <add>
          <cos>
            <sub>
              <segment_id />
              <time />
            </sub>
          </cos>
          <mul>
            <lrf />
            <sub>
              <time />
              <sin>
                <mul>
                  <pi />
                  <const value="1.6260438370953991" />
                </mul>
              </sin>
            </sub>
          </mul>
        </add>
      </horizontal>
      <vertical>
        <sub>
          <div>
            <adf />
            <sub>
              <sub>
                <time />
                <const value="1.2447563321708182" />
              </sub>
              <sin>
                <mul>
                  <add>
                    <sin>
                      <add>
                        <cos>
                          <add>
                            <const value="1.2447563321708182" />
                            <cos>
                              <time />
                            </cos>
                          </add>
                        </cos>
                        <sub>
                          <sin>
                            <time />
                          </sin>
                          <sub>
                            <sub>
                              <time />
                              <const value="1.2447563321708182" />
                            </sub>
                            <div>
                              <adf />
                              <pi />
                            </div>
                          </sub>
                        </sub>
                      </add>
                    </sin>
                    <sub>
                      <add>
                        <sin>
                          <pi />
                        </sin>
                        <pi />
                      </add>
                      <sub>
                        <add>
                          <add>
                            <adf />
                            <pi />
                          </add>
                          <sin>
                            <pi />
                          </sin>
                        </add>
                        <mul>
                          <add>
                            <adf />
                            <time />
                          </add>
                          <add>
                            <adf />
                            <pi />
                          </add>
                        </mul>
                      </sub>
                    </sub>
                  </add>
                  <sub>
                    <sub>
                      <time />
                      <const value="1.2447563321708182" />
                    </sub>
                    <cos>
                      <time />
                    </cos>
                  </sub>
                </mul>
              </sin>
            </sub>
          </div>
          <mul>
            <lrf />
            <add>
              <cos>
                <const value="0.5093504770968804" />
              </cos>
              <mul>
                <lrf />
                <add>
                  <mul>
                    <adf />
                    <adf />
                  </mul>
                  <cos>
                    <sub>
                      <mul>
                        <cos>
                          <mul>
                            <sin>
                              <sub>
                                <time />
                                <sin>
                                  <const value="0.02755845236978094" />
                                </sin>
                              </sub>
                            </sin>
                            <mul>
                              <cos>
                                <adf />
                              </cos>
                              <add>
                                <mul>
                                  <const value="1.9221406993032362" />
                                  <time />
                                </mul>
                                <sub>
                                  <const value="0.9999533172339228" />
                                  <adf />
                                </sub>
                              </add>
                            </mul>
                          </mul>
                        </cos>
                        <mul>
                          <sub>
                            <cos>
                              <time />
                            </cos>
                            <lrf />
                          </sub>
                          <add>
                            <mul>
                              <div>
                                <lrf />
                                <lrf />
                              </div>
                              <cos>
                                <segment_id />
                              </cos>
                            </mul>
                            <sub>
                              <mul>
                                <lrf />
                                <adf />
                              </mul>
                              <sub>
                                <time />
                                <time />
                              </sub>
                            </sub>
                          </add>
                        </mul>
                      </mul>
                      <mul>
                        <div>
                          <adf />
                          <adf />
                        </div>
                        <sin>
                          <segment_id />
                        </sin>
                      </mul>
                    </sub>
                  </cos>
                </add>
              </mul>
            </add>
          </mul>
        </sub>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="7" fitness="71.21644924017167" generation="0" index="122" scene="corridor" terrain="smooth" map_seed="1" trial_seeds="8404142831738243175">
    <genome version="2">
      <lrf orientation="83" range="106" threshold="73" />
      <horizontal>
        <add>
          <cos>
            <sub>
              <segment_id />
              <time />
            </sub>
          </cos>
          <mul>
            <lrf />
            <div>
              <time />
              <sin>
                <add>
                  <time />
                  <const value="0.8106876771495242" />
                </add>
              </sin>
            </div>
          </mul>
        </add>
      </horizontal>
      <vertical>
        <sub>
          <div>
            <adf />
            <sub>
              <sub>
                <time />
                <const value="1.2447563321708182" />
              </sub>
              <sin>
                <mul>
                  <add>
                    <sin>
                      <add>
                        <mul>
                          <cos>
                            <time />
                          </cos>
                          <sub>
                            <time />
                            <const value="1.2447563321708182" />
                          </sub>
                        </mul>
                        <sub>
                          <sin>
                            <time />
                          </sin>
                          <sub>
                            <sub>
                              <time />
                              <const value="1.2447563321708182" />
                            </sub>
                            <sin>
                              <sub>
                                <sin>
                                  <add>
                                    <sub>
                                      <const value="0.347924966299646" />
                                      <time />
                                    </sub>
                                    <pi />
                                  </add>
                                </sin>
                                <adf />
                              </sub>
                            </sin>
                          </sub>
                        </sub>
                      </add>
                    </sin>
                    <sub>
                      <add>
                        <sin>
                          <pi />
                        </sin>
                        <pi />
                      </add>
                      <sub>
                        <add>
                          <sin>
                            <pi />
                          </sin>
                          <sin>
                            <pi />
                          </sin>
                        </add>
                        <mul>
                          <add>
                            <adf />
                            <time />
                          </add>
                          <add>
                            <sub>
                              <sin>
                                <time />
                              </sin>
                              <sub>
                                <sub>
                                  <time />
                                  <const value="1.2447563321708182" />
                                </sub>
                                <sin>
                                  <sub>
                                    <sin>
                                      <add>
                                        <sub>
                                          <const value="0.347924966299646" />
                                          <time />
                                        </sub>
                                        <pi />
                                      </add>
                                    </sin>
                                    <adf />
                                  </sub>
                                </sin>
                              </sub>
                            </sub>
                            <sin>
                              <pi />
                            </sin>
                          </add>
                        </mul>
                      </sub>
                    </sub>
                  </add>
                  <sub>
                    <sub>
                      <time />
                      <const value="1.2447563321708182" />
                    </sub>
                    <cos>
                      <time />
                    </cos>
                  </sub>
                </mul>
              </sin>
            </sub>
          </div>
          <mul>
            <lrf />
            <mul>
              <add>
                <segment_id />
                <time />
              </add>
              <sub>
                <lrf />
                <mul>
                  <div>
                    <const value="1.9919467291225121" />
                    <pi />
                  </div>
                  <cos>
                    <div>
                      <mul>
                        <cos>
                          <div>
                            <add>
                              <sin>
                                <const value="0.2124065944333049" />
                              </sin>
                              <add>
                                <pi />
                                <adf />
                              </add>
                            </add>
                            <div>
                              <cos>
                                <segment_id />
                              </cos>
                              <div>
                                <div>
                                  <segment_id />
                                  <time />
                                </div>
                                <cos>
                                  <mul>
                                    <cos>
                                      <sub>
                                        <add>
                                          <time />
                                          <lrf />
                                        </add>
                                        <const value="1.8418933937958126" />
                                      </sub>
                                    </cos>
                                    <lrf />
                                  </mul>
                                </cos>
                              </div>
                            </div>
                          </div>
                        </cos>
                        <div>
                          <mul>
                            <cos>
                              <lrf />
                            </cos>
                            <adf />
                          </mul>
                          <add>
                            <sub>
                              <cos>
                                <time />
                              </cos>
                              <cos>
                                <adf />
                              </cos>
                            </sub>
                            <add>
                              <sub>
                                <lrf />
                                <pi />
                              </sub>
                              <div>
                                <div>
                                  <cos>
                                    <pi />
                                  </cos>
                                  <mul>
                                    <div>
                                      <pi />
                                      <adf />
                                    </div>
                                    <cos>
                                      <div>
                                        <cos>
                                          <sub>
                                            <add>
                                              <lrf />
                                              <pi />
                                            </add>
                                            <adf />
                                          </sub>
                                        </cos>
                                        <time />
                                      </div>
                                    </cos>
                                  </mul>
                                </div>
                                <cos>
                                  <lrf />
                                </cos>
                              </div>
                            </add>
                          </add>
                        </div>
                      </mul>
                      <mul>
                        <mul>
                          <lrf />
                          <adf />
                        </mul>
                        <sin>
                          <adf />
                        </sin>
                      </mul>
                    </div>
                  </cos>
                </mul>
              </sub>
            </mul>
          </mul>
        </sub>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="8" fitness="67.40584054376441" generation="0" index="44" scene="corridor" terrain="smooth" map_seed="1" trial_seeds="8404142831738243175">
    <genome version="2">
      <lrf orientation="196" range="56" threshold="222" />
      <horizontal>
        <add>
          <cos>
            <sub>
              <segment_id />
              <time />
            </sub>
          </cos>
          <mul>
            <lrf />
            <div>
              <sub>
                <const value="1.454945511228561" />
                <time />
              </sub>
              <sin>
                <div>
                  <lrf />
                  <pi />
                </div>
              </sin>
            </div>
          </mul>
        </add>
      </horizontal>
      <vertical>
        <add>
          <div>
            <adf />
            <sub>
              <sub>
                <time />
                <const value="1.2447563321708182" />
              </sub>
              <sin>
                <mul>
                  <add>
                    <sin>
                      <add>
                        <mul>
                          <cos>
                            <time />
                          </cos>
                          <sub>
                            <time />
                            <const value="1.2447563321708182" />
                          </sub>
                        </mul>
                        <sub>
                          <sin>
                            <time />
                          </sin>
                          <sub>
                            <sub>
                              <time />
                              <const value="1.2447563321708182" />
                            </sub>
                            <sin>
                              <sub>
                                <sin>
                                  <add>
                                    <sub>
                                      <const value="0.347924966299646" />
                                      <time />
                                    </sub>
                                    <pi />
                                  </add>
                                </sin>
                                <adf />
                              </sub>
                            </sin>
                          </sub>
                        </sub>
                      </add>
                    </sin>
                    <sub>
                      <add>
                        <sin>
                          <pi />
                        </sin>
                        <pi />
                      </add>
                      <sub>
                        <add>
                          <sin>
                            <pi />
                          </sin>
                          <sin>
                            <pi />
                          </sin>
                        </add>
                        <mul>
                          <add>
                            <adf />
                            <time />
                          </add>
                          <add>
                            <sub>
                              <sin>
                                <time />
                              </sin>
                              <sub>
                                <sub>
                                  <time />
                                  <const value="1.2447563321708182" />
                                </sub>
                                <sin>
                                  <sub>
                                    <sin>
                                      <add>
                                        <sub>
                                          <const value="0.347924966299646" />
                                          <time />
                                        </sub>
                                        <pi />
                                      </add>
                                    </sin>
                                    <adf />
                                  </sub>
                                </sin>
                              </sub>
                            </sub>
                            <sin>
                              <pi />
                            </sin>
                          </add>
                        </mul>
                      </sub>
                    </sub>
                  </add>
                  <sub>
                    <sub>
                      <time />
                      <const value="1.2447563321708182" />
                    </sub>
                    <cos>
                      <time />
                    </cos>
                  </sub>
                </mul>
              </sin>
            </sub>
          </div>
          <mul>
            <lrf />
            <div>
              <const value="1.2971723508740853" />
              <sub>
                <segment_id />
                <mul>
                  <mul>
                    <adf />
                    <pi />
                  </mul>
                  <cos>
                    <add>
                      <mul>
                        <cos>
                          <mul>
                            <add>
                              <sin>
                                <adf />
                              </sin>
                              <mul>
                                <lrf />
                                <adf />
                              </mul>
                            </add>
                            <div>
                              <cos>
                                <pi />
                              </cos>
                              <div>
                                <add>
                                  <lrf />
                                  <time />
                                </add>
                                <cos>
                                  <mul>
                                    <cos>
                                      <mul>
                                        <add>
                                          <segment_id />
                                          <lrf />
                                        </add>
                                        <const value="1.8000403852017886" />
                                      </mul>
                                    </cos>
                                    <lrf />
                                  </mul>
                                </cos>
                              </div>
                            </div>
                          </mul>
                        </cos>
                        <mul>
                          <mul>
                            <cos>
                              <adf />
                            </cos>
                            <lrf />
                          </mul>
                          <mul>
                            <sub>
                              <cos>
                                <segment_id />
                              </cos>
                              <cos>
                                <lrf />
                              </cos>
                            </sub>
                            <add>
                              <mul>
                                <segment_id />
                                <pi />
                              </mul>
                              <mul>
                                <div>
                                  <cos>
                                    <pi />
                                  </cos>
                                  <div>
                                    <mul>
                                      <lrf />
                                      <adf />
                                    </mul>
                                    <cos>
                                      <add>
                                        <cos>
                                          <sub>
                                            <mul>
                                              <lrf />
                                              <const value="1.9414978521753932" />
                                            </mul>
                                            <adf />
                                          </sub>
                                        </cos>
                                        <lrf />
                                      </add>
                                    </cos>
                                  </div>
                                </div>
                                <cos>
                                  <lrf />
                                </cos>
                              </mul>
                            </add>
                          </mul>
                        </mul>
                      </mul>
                      <mul>
                        <div>
                          <const value="1.1421024972612133" />
                          <time />
                        </div>
                        <sin>
                          <pi />
                        </sin>
                      </mul>
                    </add>
                  </cos>
                </mul>
              </sub>
            </div>
          </mul>
        </add>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="9" fitness="66.84639431998151" generation="0" index="49" scene="corridor" terrain="smooth" map_seed="1" trial_seeds="8404142831738243175">
    <genome version="2">
      <lrf orientation="12" range="101" threshold="233" />
      <horizontal>
        <add>
          <cos>
            <sub>
              <segment_id />
              <time />
            </sub>
          </cos>
          <mul>
            <lrf />
            <add>
              <add>
                <pi />
                <pi />
              </add>
              <sin>
                <add>
                  <pi />
                  <lrf />
                </add>
              </sin>
            </add>
          </mul>
        </add>
      </horizontal>
      <vertical>
        <sub>
          <div>
            <adf />
            <sub>
              <sub>
                <time />
                <const value="1.2447563321708182" />
              </sub>
              <sin>
                <mul>
                  <add>
                    <sin>
                      <add>
                        <sub>
                          <sub>
                            <add>
                              <const value="0.15602294901484592" />
                              <adf />
                            </add>
                            <add>
                              <adf />
                              <const value="0.9004776457067611" />
                            </add>
                          </sub>
                          <add>
                            <adf />
                            <const value="0.9004776457067611" />
                          </add>
                        </sub>
                        <sub>
                          <sin>
                            <time />
                          </sin>
                          <sub>
                            <sub>
                              <time />
                              <const value="1.2447563321708182" />
                            </sub>
                            <sub>
                              <add>
                                <sin>
                                  <pi />
                                </sin>
                                <pi />
                              </add>
                              <sub>
                                <add>
                                  <sin>
                                    <pi />
                                  </sin>
                                  <sin>
                                    <pi />
                                  </sin>
                                </add>
                                <mul>
                                  <add>
                                    <adf />
                                    <time />
                                  </add>
                                  <sin>
                                    <segment_id />
                                  </sin>
                                </mul>
                              </sub>
                            </sub>
                          </sub>
                        </sub>
                      </add>
                    </sin>
                    <sub>
                      <add>
                        <sin>
                          <pi />
                        </sin>
                        <pi />
                      </add>
                      <const value="0.347924966299646" />
                    </sub>
                  </add>
                  <sub>
                    <sub>
                      <time />
                      <const value="1.2447563321708182" />
                    </sub>
                    <cos>
                      <time />
                    </cos>
                  </sub>
                </mul>
              </sin>
            </sub>
          </div>
          <mul>
            <lrf />
            <div>
              <adf />
              <sub>
                <pi />
                <div>
                  <mul>
                    <pi />
                    <pi />
                  </mul>
                  <cos>
                    <add>
                      <div>
                        <cos>
                          <mul>
                            <add>
                              <mul>
                                <mul>
                                  <lrf />
                                  <time />
                                </mul>
                                <sub>
                                  <time />
                                  <segment_id />
                                </sub>
                              </mul>
                              <mul>
                                <const value="1.8587648660011937" />
                                <adf />
                              </mul>
                            </add>
                            <add>
                              <cos>
                                <const value="0.3782090941433587" />
                              </cos>
                              <mul>
                                <div>
                                  <segment_id />
                                  <time />
                                </div>
                                <mul>
                                  <div>
                                    <cos>
                                      <time />
                                    </cos>
                                    <segment_id />
                                  </div>
                                  <mul>
                                    <div>
                                      <cos>
                                        <const value="0.4524657570484587" />
                                      </cos>
                                      <cos>
                                        <segment_id />
                                      </cos>
                                    </div>
                                    <div>
                                      <mul>
                                        <segment_id />
                                        <const value="1.744975551394394" />
                                      </mul>
                                      <cos>
                                        <time />
                                      </cos>
                                    </div>
                                  </mul>
                                </mul>
                              </mul>
                            </add>
                          </mul>
                        </cos>
                        <add>
                          <mul>
                            <cos>
                              <time />
                            </cos>
                            <lrf />
                          </mul>
                          <pi />
                        </add>
                      </div>
                      <mul>
                        <mul>
                          <lrf />
                          <adf />
                        </mul>
                        <sin>
                          <adf />
                        </sin>
                      </mul>
                    </add>
                  </cos>
                </div>
              </sub>
            </div>
          </mul>
        </sub>
      </vertical>
    </genome>
  </entry>
</hall_of_fame>
