<?xml version="1.0" encoding="UTF-8"?>
<hall_of_fame version="1" size="10" aggregate="mean">
  <entry stage="2" rank="0" fitness="105.57967376312324" generation="0" index="76" scene="corridor" terrain="smooth" map_seed="1" trial_seeds="7892607338577904414">
    <genome version="2">
      <lrf orientation="135" range="80" threshold="130" />
      <horizontal>
        <add>
          <sub>
            <div>
              <cos>
                <segment_id />
              </cos>
              <sub>
                <time />
                <time />
              </sub>
            </div>
            <cos>
              <sub>
                <add>
                  <time />
                  <segment_id />
                </add>
                <add>
                  <cos>
                    <sub>
                      <div>
                        <pi />
                        <time />
                      </div>
                      <const value="1.5347993655475771" />
                    </sub>
                  </cos>
                  <const value="1.242810387412864" />
                </add>
              </sub>
            </cos>
          </sub>
          <mul>
            <lrf />
            <div>
              <segment_id />
              <div>
                <add>
                  <sin>
                    <const value="0.7107701559053476" />
                  </sin>
                  <div>
                    <const value="1.5511149854215829" />
                    <const value="1.3165985813732437" />
                  </div>
                </add>
                <sin>
                  <div>
                    <sub>
                      <const value="1.4149879592661574" />
                      <pi />
                    </sub>
                    <mul>
                      <sin>
                        <div>
                          <sub>
                            <time />
                            <segment_id />
                          </sub>
                          <pi />
                        </div>
                      </sin>
                      <lrf />
                    </mul>
                  </div>
                </sin>
              </div>
            </div>
          </mul>
        </add>
      </horizontal>
      <vertical>
        <add>
          <add>
            <mul>
              <add>
                <mul>
                  <div>
                    <time />
                    <sub>
                      <sin>
                        <adf />
                      </sin>
                      <sub>
                        <const value="0.6419850480282434" />
                        <adf />
                      </sub>
                    </sub>
                  </div>
                  <time />
                </mul>
                <const value="0.08437475161815611" />
              </add>
              <const value="0.15904949521476253" />
            </mul>
            <sub>
              <time />
              <mul>
                <const value="0.7506606145915233" />
                <const value="1.0281030798804773" />
              </mul>
            </sub>
          </add>
          <mul>
            <lrf />
            <div>
              <lrf />
              <sub>
                <div>
                  <sub>
                    <add>
                      <sub>
                        <adf />
                        <mul>
                          <cos>
                            <const value="1.9066128309795094" />
                          </cos>
                          <add>
                            <adf />
                            <segment_id />
                          </add>
                        </mul>
                      </sub>
                      <pi />
                    </add>
                    <segment_id />
                  </sub>
                  <pi />
                </div>
                <div>
                  <lrf />
                  <div>
                    <pi />
                    <lrf />
                  </div>
                </div>
              </sub>
            </div>
          </mul>
        </add>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="1" fitness="101.23184025627471" generation="0" index="26" scene="corridor" terrain="smooth" map_seed="1" trial_seeds="7892607338577904414">
    <genome version="2">
      <lrf orientation="175" range="247" threshold="239" />
      <horizontal>
        <sub>
          <sub>
            <div>
              <cos>
                <segment_id />
              </cos>
              <sub>
                <time />
                <time />
              </sub>
            </div>
            <cos>
              <sub>
                <add>
                  <time />
                  <segment_id />
                </add>
                <add>
                  <cos>
                    <sub>
                      <div>
                        <pi />
                        <time />
                      </div>
                      <const value="1.5347993655475771" />
                    </sub>
                  </cos>
                  <const value="1.242810387412864" />
                </add>
              </sub>
            </cos>
          </sub>
          <mul>
            <lrf />
            <sub>
              <lrf />
              <mul>
                <mul>
                  <sin>
                    <time />
                  </sin>
                  <add>
                    <lrf />
                    <const value="0.6457924427356603" />
                  </add>
                </mul>
                <sin>
                  <mul>
                    <sub>
                      <const value="1.5537269559251563" />
                      <lrf />
                    </sub>
                    <mul>
                      <sin>
                        <mul>
                          <sub>
                            <const value="0.05267787183428285" />
                            <lrf />
                          </sub>
                          <time />
                        </mul>
                      </sin>
                      <segment_id />
                    </mul>
                  </mul>
                </sin>
              </mul>
            </sub>
          </mul>
        </sub>
      </horizontal>
      <vertical>
        <add>
          <add>
            <mul>
              <add>
                <mul>
                  <div>
                    <time />
                    <sub>
                      <sin>
                        <adf />
                      </sin>
                      <sub>
                        <const value="0.6419850480282434" />
                        <adf />
                      </sub>
                    </sub>
                  </div>
                  <time />
                </mul>
                <const value="0.08437475161815611" />
              </add>
              <const value="0.15904949521476253" />
            </mul>
            <sub>
              <time />
              <div>
                <time />
                <time />
              </div>
            </sub>
          </add>
          <mul>
            <lrf />
            <div>
              <adf />
              <sub>
                <div>
                  <div>
                    <add>
                      <mul>
                        <lrf />
                        <div>
                          <cos>
                            <pi />
                          </cos>
                          <div>
                            <adf />
                            <lrf />
                          </div>
                        </div>
                      </mul>
                      <lrf />
                    </add>
                    <lrf />
                  </div>
                  <time />
                </div>
                <add>
                  <pi />
                  <add>
                    <segment_id />
                    <lrf />
                  </add>
                </add>
              </sub>
            </div>
          </mul>
        </add>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="2" fitness="100.48220657102165" generation="32" index="11" scene="corridor" terrain="rough" map_seed="1636672685515331980" trial_seeds="12232191296377395702">
    <genome version="2">
      <lrf orientation="4" range="10" threshold="125" />
      <horizontal>
        <sub>
          <sub>
            <div>
              <cos>
                <segment_id />
              </cos>
              <sub>
                <time />
                <time />
              </sub>
            </div>
            <cos>
              <sub>
                <add>
                  <time />
                  <segment_id />
                </add>
                <sub>
                  <time />
                  <time />
                </sub>
              </sub>
            </cos>
          </sub>
          <mul>
            <lrf />
            <div>
              <const value="0.7159671275348856" />
              <div>
                <add>
                  <sin>
                    <lrf />
                  </sin>
                  <add>
                    <segment_id />
                    <const value="1.3292501590172643" />
                  </add>
                </add>
                <sin>
                  <mul>
                    <sub>
                      <time />
                      <time />
                    </sub>
                    <mul>
                      <sin>
                        <div>
                          <add>
                            <sin>
                              <time />
                            </sin>
                            <mul>
                              <const value="0.13322374610237686" />
                              <pi />
                            </mul>
                          </add>
                          <add>
                            <const value="1.7166857437126946" />
                            <time />
                          </add>
                        </div>
                      </sin>
                      <time />
                    </mul>
                  </mul>
                </sin>
              </div>
            </div>
          </mul>
        </sub>
      </horizontal>
      <vertical>
        <add>
          <add>
            <mul>
              <add>
                <mul>
                  <div>
                    <time />
                    <sub>
                      <sin>
                        <adf />
                      </sin>
                      <sub>
                        <const value="0.6419850480282434" />
                        <adf />
                      </sub>
                    </sub>
                  </div>
                  <time />
                </mul>
                <const value="0.08437475161815611" />
              </add>
              <const value="0.15904949521476253" />
            </mul>
            <sub>
              <time />
              <mul>
                <const value="0.7506606145915233" />
                <const value="1.0281030798804773" />
              </mul>
            </sub>
          </add>
          <mul>
            <lrf />
            <div>
              <adf />
              <div>
                <div>
                  <mul>
                    <div>
                      <lrf />
                      <add>
                        <div>
                          <adf />
                          <segment_id />
                        </div>
                        <segment_id />
                      </add>
                    </div>
                    <add>
                      <sub>
                        <pi />
                        <sub>
                          <sub>
                            <sin>
                              <adf />
                            </sin>
                            <div>
                              <time />
                              <sub>
                                <sin>
                                  <adf />
                                </sin>
                                <sub>
                                  <const value="0.6419850480282434" />
                                  <adf />
                                </sub>
                              </sub>
                            </div>
                          </sub>
                          <sub>
                            <const value="0.6419850480282434" />
                            <adf />
                          </sub>
                        </sub>
                      </sub>
                      <const value="0.6739456758394384" />
                    </add>
                  </mul>
                  <sub>
                    <div>
                      <sub>
                        <sub>
                          <mul>
                            <mul>
                              <sub>
                                <sub>
                                  <lrf />
                                  <adf />
                                </sub>
                                <mul>
                                  <sub>
                                    <lrf />
                                    <adf />
                                  </sub>
                                  <mul>
                                    <lrf />
                                    <add>
                                      <lrf />
                                      <segment_id />
                                    </add>
                                  </mul>
                                </mul>
                              </sub>
                              <time />
                            </mul>
                            <mul>
                              <lrf />
                              <adf />
                            </mul>
                          </mul>
                          <sub>
                            <sin>
                              <adf />
                            </sin>
                            <sub>
                              <const value="0.6419850480282434" />
                              <adf />
                            </sub>
                          </sub>
                        </sub>
                        <mul>
                          <mul>
                            <add>
                              <lrf />
                              <segment_id />
                            </add>
                            <add>
                              <time />
                              <pi />
                            </add>
                          </mul>
                          <cos>
                            <sin>
                              <adf />
                            </sin>
                          </cos>
                        </mul>
                      </sub>
                      <time />
                    </div>
                    <mul>
                      <sub>
                        <mul>
                          <mul>
                            <const value="0.7506606145915233" />
                            <const value="1.0281030798804773" />
                          </mul>
                          <pi />
                        </mul>
                        <lrf />
                      </sub>
                      <div>
                        <pi />
                        <sub>
                          <mul>
                            <add>
                              <sub>
                                <time />
                                <mul>
                                  <const value="0.7506606145915233" />
                                  <const value="1.0281030798804773" />
                                </mul>
                              </sub>
                              <const value="0.6739456758394384" />
                            </add>
                            <pi />
                          </mul>
                          <lrf />
                        </sub>
                      </div>
                    </mul>
                  </sub>
                </div>
                <div>
                  <lrf />
                  <sub>
                    <adf />
                    <adf />
                  </sub>
                </div>
              </div>
            </div>
          </mul>
        </add>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="3" fitness="98.26968130430791" generation="37" index="184" scene="corridor" terrain="rough" map_seed="3647910666133570054" trial_seeds="4708547622931945945">
    <genome version="2">
      <lrf orientation="4" range="163" threshold="31" />
      <horizontal>
        <sub>
          <sub>
            <cos>
              <sub>
                <sub>
                  <const value="0.7517165453411532" />
                  <sub>
                    <time />
                    <time />
                  </sub>
                </sub>
                <const value="1.5347993655475771" />
              </sub>
            </cos>
            <cos>
              <sub>
                <add>
                  <time />
                  <segment_id />
                </add>
                <add>
                  <cos>
                    <sub>
                      <div>
                        <pi />
                        <time />
                      </div>
                      <mul>
                        <pi />
                        <pi />
                      </mul>
                    </sub>
                  </cos>
                  <const value="1.242810387412864" />
                </add>
              </sub>
            </cos>
          </sub>
          <mul>
            <lrf />
            <sub>
              <lrf />
              <const value="1.0721418110522223" />
            </sub>
          </mul>
        </sub>
      </horizontal>
      <vertical>
        <add>
          <add>
            <mul>
              <add>
                <mul>
                  <div>
                    <time />
                    <sub>
                      <sin>
                        <adf />
                      </sin>
                      <sub>
                        <const value="0.6419850480282434" />
                        <adf />
                      </sub>
                    </sub>
                  </div>
                  <time />
                </mul>
                <const value="0.08437475161815611" />
              </add>
              <const value="0.15904949521476253" />
            </mul>
            <sub>
              <time />
              <mul>
                <const value="0.7506606145915233" />
                <const value="1.0281030798804773" />
              </mul>
            </sub>
          </add>
          <mul>
            <lrf />
            <div>
              <adf />
              <div>
                <div>
                  <mul>
                    <add>
                      <mul>
                        <lrf />
                        <add>
                          <cos>
                            <lrf />
                          </cos>
                          <add>
                            <adf />
                            <pi />
                          </add>
                        </add>
                      </mul>
                      <segment_id />
                    </add>
                    <pi />
                  </mul>
                  <add>
                    <mul>
                      <div>
                        <time />
                        <sub>
                          <sin>
                            <adf />
                          </sin>
                          <sub>
                            <const value="0.6419850480282434" />
                            <adf />
                          </sub>
                        </sub>
                      </div>
                      <time />
                    </mul>
                    <const value="0.08437475161815611" />
                  </add>
                </div>
                <sin>
                  <adf />
                </sin>
              </div>
            </div>
          </mul>
        </add>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="4" fitness="95.4558655160529" generation="20" index="118" scene="corridor" terrain="rough" map_seed="8846735579225233734" trial_seeds="1044532684998936354">
    <genome version="2">
      <lrf orientation="151" range="2" threshold="250" />
      <horizontal>
        <sub>
          <sub>
            <const value="0.7517165453411532" />
            <add>
              <add>
                <sin>
                  <lrf />
                </sin>
                <mul>
                  <lrf />
                  <lrf />
                </mul>
              </add>
              <cos>
                <sub>
                  <add>
                    <time />
                    <segment_id />
                  </add>
                  <add>
                    <cos>
                      <pi />
                    </cos>
                    <const value="1.242810387412864" />
                  </add>
                </sub>
              </cos>
            </add>
          </sub>
          <mul>
            <lrf />
            <mul>
              <mul>
                <const value="0.34880062784218313" />
                <lrf />
              </mul>
              <div>
                <add>
                  <sin>
                    <time />
                  </sin>
                  <div>
                    <segment_id />
                    <const value="0.15262589510170632" />
                  </div>
                </add>
                <sin>
                  <add>
                    <sin>
                      <add>
                        <add>
                          <pi />
                          <const value="1.2466823549990733" />
                        </add>
                        <sub>
                          <lrf />
                          <const value="1.5591528058057254" />
                        </sub>
                      </add>
                    </sin>
                    <cos>
                      <sub>
                        <add>
                          <mul>
                            <lrf />
                            <pi />
                          </mul>
                          <cos>
                            <sub>
                              <add>
                                <time />
                                <segment_id />
                              </add>
                              <add>
                                <cos>
                                  <sub>
                                    <div>
                                      <pi />
                                      <time />
                                    </div>
                                    <mul>
                                      <pi />
                                      <pi />
                                    </mul>
                                  </sub>
                                </cos>
                                <const value="1.242810387412864" />
                              </add>
                            </sub>
                          </cos>
                        </add>
                        <sub>
                          <div>
                            <pi />
                            <time />
                          </div>
                          <const value="1.5347993655475771" />
                        </sub>
                      </sub>
                    </cos>
                  </add>
                </sin>
              </div>
            </mul>
          </mul>
        </sub>
      </horizontal>
      <vertical>
        <sub>
          <add>
            <mul>
              <add>
                <mul>
                  <div>
                    <time />
                    <sub>
                      <sin>
                        <adf />
                      </sin>
                      <sub>
                        <const value="0.6419850480282434" />
                        <adf />
                      </sub>
                    </sub>
                  </div>
                  <time />
                </mul>
                <const value="0.08437475161815611" />
              </add>
              <const value="0.15904949521476253" />
            </mul>
            <sub>
              <time />
              <mul>
                <const value="0.7506606145915233" />
                <const value="1.0281030798804773" />
              </mul>
            </sub>
          </add>
          <mul>
            <lrf />
            <sub>
              <sub>
                <lrf />
                <adf />
              </sub>
              <mul>
                <add>
                  <mul>
                    <time />
                    <const value="1.8171222596298344" />
                  </mul>
                  <div>
                    <time />
                    <time />
                  </div>
                </add>
                <div>
                  <pi />
                  <add>
                    <pi />
                    <pi />
                  </add>
                </div>
              </mul>
            </sub>
          </mul>
        </sub>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="5" fitness="91.98170511149583" generation="35" index="32" scene="corridor" terrain="rough" map_seed="2314864009654619999" trial_seeds="13621082066841828848">
    <genome version="2">
      <lrf orientation="153" range="10" threshold="253" />
      <horizontal>
        <sub>
          <sub>
            <div>
              <cos>
                <segment_id />
              </cos>
              <sub>
                <time />
                <time />
              </sub>
            </div>
            <cos>
              <sub>
                <add>
                  <time />
                  <segment_id />
                </add>
                <add>
                  <cos>
                    <sub>
                      <sub>
                        <sub>
                          <time />
                          <time />
                        </sub>
                        <cos>
                          <mul>
                            <lrf />
                            <pi />
                          </mul>
                        </cos>
                      </sub>
                      <mul>
                        <lrf />
                        <div>
                          <cos>
                            <pi />
                          </cos>
                          <mul>
                            <mul>
                              <sin>
                                <lrf />
                              </sin>
                              <mul>
                                <pi />
                                <segment_id />
                              </mul>
                            </mul>
                            <sin>
                              <mul>
                                <mul>
                                  <lrf />
                                  <mul>
                                    <mul>
                                      <const value="0.34880062784218313" />
                                      <cos>
                                        <segment_id />
                                      </cos>
                                    </mul>
                                    <div>
                                      <add>
                                        <sin>
                                          <time />
                                        </sin>
                                        <div>
                                          <segment_id />
                                          <const value="0.15262589510170632" />
                                        </div>
                                      </add>
                                      <sin>
                                        <add>
                                          <mul>
                                            <lrf />
                                            <pi />
                                          </mul>
                                          <cos>
                                            <sub>
                                              <sub>
                                                <sin>
                                                  <const value="0.4245869133191018" />
                                                </sin>
                                                <div>
                                                  <const value="0.8301667889055799" />
                                                  <pi />
                                                </div>
                                              </sub>
                                              <add>
                                                <sub>
                                                  <time />
                                                  <time />
                                                </sub>
                                                <segment_id />
                                              </add>
                                            </sub>
                                          </cos>
                                        </add>
                                      </sin>
                                    </div>
                                  </mul>
                                </mul>
                                <div>
                                  <sin>
                                    <cos>
                                      <segment_id />
                                    </cos>
                                  </sin>
                                  <pi />
                                </div>
                              </mul>
                            </sin>
                          </mul>
                        </div>
                      </mul>
                    </sub>
                  </cos>
                  <const value="1.242810387412864" />
                </add>
              </sub>
            </cos>
          </sub>
          <mul>
            <lrf />
            <sub>
              <sin>
                <lrf />
              </sin>
              <add>
                <cos>
                  <sub>
                    <div>
                      <pi />
                      <time />
                    </div>
                    <const value="1.5347993655475771" />
                  </sub>
                </cos>
                <const value="1.242810387412864" />
              </add>
            </sub>
          </mul>
        </sub>
      </horizontal>
      <vertical>
        <sub>
          <add>
            <mul>
              <add>
                <mul>
                  <div>
                    <time />
                    <sub>
                      <sin>
                        <adf />
                      </sin>
                      <sub>
                        <const value="0.6419850480282434" />
                        <adf />
                      </sub>
                    </sub>
                  </div>
                  <time />
                </mul>
                <const value="0.08437475161815611" />
              </add>
              <const value="0.15904949521476253" />
            </mul>
            <sub>
              <time />
              <div>
                <time />
                <sub>
                  <sin>
                    <adf />
                  </sin>
                  <sub>
                    <const value="0.6419850480282434" />
                    <adf />
                  </sub>
                </sub>
              </div>
            </sub>
          </add>
          <mul>
            <lrf />
            <div>
              <segment_id />
              <mul>
                <div>
                  <div>
                    <div>
                      <add>
                        <const value="1.3355381671079105" />
                        <div>
                          <cos>
                            <const value="0.2925837095253565" />
                          </cos>
                          <mul>
                            <add>
                              <mul>
                                <div>
                                  <time />
                                  <sub>
                                    <sin>
                                      <adf />
                                    </sin>
                                    <sub>
                                      <const value="0.6419850480282434" />
                                      <adf />
                                    </sub>
                                  </sub>
                                </div>
                                <time />
                              </mul>
                              <const value="0.08437475161815611" />
                            </add>
                            <const value="0.15904949521476253" />
                          </mul>
                        </div>
                      </add>
                      <segment_id />
                    </div>
                    <pi />
                  </div>
                  <segment_id />
                </div>
                <sub>
                  <add>
                    <mul>
                      <add>
                        <mul>
                          <div>
                            <cos>
                              <pi />
                            </cos>
                            <div>
                              <segment_id />
                              <const value="1.585152343379483" />
                            </div>
                          </div>
                          <time />
                        </mul>
                        <const value="0.08437475161815611" />
                      </add>
                      <const value="0.15904949521476253" />
                    </mul>
                    <sub>
                      <time />
                      <mul>
                        <const value="0.7506606145915233" />
                        <const value="1.0281030798804773" />
                      </mul>
                    </sub>
                  </add>
                  <sub>
                    <const value="0.6419850480282434" />
                    <adf />
                  </sub>
                </sub>
              </mul>
            </div>
          </mul>
        </sub>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="6" fitness="88.84778086218417" generation="39" index="149" scene="corridor" terrain="rough" map_seed="8060992551885152455" trial_seeds="16671501356785301283">
    <genome version="2">
      <lrf orientation="151" range="163" threshold="253" />
      <horizontal>
        <sub>
          <cos>
            <sub>
              <add>
                <time />
                <segment_id />
              </add>
              <add>
                <sub>
                  <time />
                  <time />
                </sub>
                <const value="1.242810387412864" />
              </add>
            </sub>
          </cos>
          <mul>
            <lrf />
            <mul>
              <mul>
                <const value="0.34880062784218313" />
                <lrf />
              </mul>
              <sub>
                <div>
                  <add>
                    <time />
                    <lrf />
                  </add>
                  <sub>
                    <time />
                    <time />
                  </sub>
                </div>
                <sub>
                  <lrf />
                  <const value="1.0721418110522223" />
                </sub>
              </sub>
            </mul>
          </mul>
        </sub>
      </horizontal>
      <vertical>
        <sub>
          <sin>
            <adf />
          </sin>
          <mul>
            <lrf />
            <sub>
              <sub>
                <lrf />
                <adf />
              </sub>
              <mul>
                <sub>
                  <mul>
                    <add>
                      <sub>
                        <pi />
                        <sub>
                          <sub>
                            <mul>
                              <lrf />
                              <mul>
                                <time />
                                <const value="1.8171222596298344" />
                              </mul>
                            </mul>
                            <mul>
                              <mul>
                                <sub>
                                  <sub>
                                    <sub>
                                      <const value="0.6419850480282434" />
                                      <adf />
                                    </sub>
                                    <pi />
                                  </sub>
                                  <adf />
                                </sub>
                                <add>
                                  <div>
                                    <time />
                                    <time />
                                  </div>
                                  <div>
                                    <pi />
                                    <pi />
                                  </div>
                                </add>
                              </mul>
                              <add>
                                <add>
                                  <lrf />
                                  <segment_id />
                                </add>
                                <div>
                                  <pi />
                                  <pi />
                                </div>
                              </add>
                            </mul>
                          </sub>
                          <sub>
                            <const value="0.6419850480282434" />
                            <adf />
                          </sub>
                        </sub>
                      </sub>
                      <sin>
                        <adf />
                      </sin>
                    </add>
                    <pi />
                  </mul>
                  <lrf />
                </sub>
                <div>
                  <pi />
                  <sub>
                    <lrf />
                    <adf />
                  </sub>
                </div>
              </mul>
            </sub>
          </mul>
        </sub>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="7" fitness="88.46569304125806" generation="9" index="162" scene="corridor" terrain="rough" map_seed="515134278977038926" trial_seeds="9333973326781589087">
    <genome version="2">
      <lrf orientation="151" range="202" threshold="207" />
      <horizontal>
        <sub>
          <sub>
            <div>
              <cos>
                <segment_id />
              </cos>
              <sub>
                <time />
                <time />
              </sub>
            </div>
            <cos>
              <sub>
                <add>
                  <time />
                  <segment_id />
                </add>
                <add>
                  <sub>
                    <time />
                    <time />
                  </sub>
                  <const value="1.242810387412864" />
                </add>
              </sub>
            </cos>
          </sub>
          <mul>
            <lrf />
            <mul>
              <mul>
                <const value="0.34880062784218313" />
                <lrf />
              </mul>
              <sub>
                <div>
                  <add>
                    <time />
                    <lrf />
                  </add>
                  <sub>
                    <time />
                    <time />
                  </sub>
                </div>
                <cos>
                  <sub>
                    <add>
                      <time />
                      <mul>
                        <cos>
                          <const value="1.069508795285318" />
                        </cos>
                        <add>
                          <pi />
                          <const value="1.2466823549990733" />
                        </add>
                      </mul>
                    </add>
                    <add>
                      <cos>
                        <sub>
                          <div>
                            <pi />
                            <time />
                          </div>
                          <const value="1.5347993655475771" />
                        </sub>
                      </cos>
                      <const value="1.242810387412864" />
                    </add>
                  </sub>
                </cos>
              </sub>
            </mul>
          </mul>
        </sub>
      </horizontal>
      <vertical>
        <sub>
          <add>
            <mul>
              <add>
                <mul>
                  <div>
                    <time />
                    <sub>
                      <sin>
                        <adf />
                      </sin>
                      <sub>
                        <const value="0.6419850480282434" />
                        <adf />
                      </sub>
                    </sub>
                  </div>
                  <time />
                </mul>
                <const value="0.08437475161815611" />
              </add>
              <const value="0.15904949521476253" />
            </mul>
            <sub>
              <time />
              <mul>
                <const value="0.7506606145915233" />
                <const value="1.0281030798804773" />
              </mul>
            </sub>
          </add>
          <mul>
            <lrf />
            <sub>
              <sub>
                <lrf />
                <adf />
              </sub>
              <mul>
                <sub>
                  <mul>
                    <add>
                      <sub>
                        <pi />
                        <div>
                          <cos>
                            <pi />
                          </cos>
                          <div>
                            <segment_id />
                            <const value="1.585152343379483" />
                          </div>
                        </div>
                      </sub>
                      <const value="0.6739456758394384" />
                    </add>
                    <pi />
                  </mul>
                  <lrf />
                </sub>
                <div>
                  <pi />
                  <add>
                    <pi />
                    <pi />
                  </add>
                </div>
              </mul>
            </sub>
          </mul>
        </sub>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="8" fitness="85.1521780961653" generation="39" index="70" scene="corridor" terrain="rough" map_seed="8060992551885152455" trial_seeds="16671501356785301283">
    <genome version="2">
      <lrf orientation="153" range="10" threshold="250" />
      <horizontal>
        <sub>
          <sub>
            <div>
              <cos>
                <segment_id />
              </cos>
              <sub>
                <time />
                <time />
              </sub>
            </div>
            <cos>
              <sub>
                <add>
                  <time />
                  <segment_id />
                </add>
                <add>
                  <cos>
                    <sub>
                      <sub>
                        <sub>
                          <time />
                          <time />
                        </sub>
                        <mul>
                          <pi />
                          <pi />
                        </mul>
                      </sub>
                      <mul>
                        <lrf />
                        <div>
                          <cos>
                            <pi />
                          </cos>
                          <mul>
                            <mul>
                              <sin>
                                <lrf />
                              </sin>
                              <mul>
                                <pi />
                                <segment_id />
                              </mul>
                            </mul>
                            <sin>
                              <mul>
                                <mul>
                                  <lrf />
                                  <mul>
                                    <mul>
                                      <const value="0.34880062784218313" />
                                      <cos>
                                        <segment_id />
                                      </cos>
                                    </mul>
                                    <div>
                                      <add>
                                        <sin>
                                          <time />
                                        </sin>
                                        <div>
                                          <segment_id />
                                          <const value="0.15262589510170632" />
                                        </div>
                                      </add>
                                      <sin>
                                        <add>
                                          <mul>
                                            <lrf />
                                            <pi />
                                          </mul>
                                          <cos>
                                            <sub>
                                              <sub>
                                                <sin>
                                                  <const value="0.4245869133191018" />
                                                </sin>
                                                <div>
                                                  <const value="0.8301667889055799" />
                                                  <pi />
                                                </div>
                                              </sub>
                                              <add>
                                                <sub>
                                                  <time />
                                                  <time />
                                                </sub>
                                                <segment_id />
                                              </add>
                                            </sub>
                                          </cos>
                                        </add>
                                      </sin>
                                    </div>
                                  </mul>
                                </mul>
                                <div>
                                  <sin>
                                    <cos>
                                      <segment_id />
                                    </cos>
                                  </sin>
                                  <pi />
                                </div>
                              </mul>
                            </sin>
                          </mul>
                        </div>
                      </mul>
                    </sub>
                  </cos>
                  <const value="1.242810387412864" />
                </add>
              </sub>
            </cos>
          </sub>
          <mul>
            <lrf />
            <sub>
              <sin>
                <lrf />
              </sin>
              <add>
                <cos>
                  <sub>
                    <div>
                      <pi />
                      <time />
                    </div>
                    <const value="1.5347993655475771" />
                  </sub>
                </cos>
                <const value="1.242810387412864" />
              </add>
            </sub>
          </mul>
        </sub>
      </horizontal>
      <vertical>
        <sub>
          <add>
            <mul>
              <add>
                <mul>
                  <div>
                    <time />
                    <sub>
                      <sin>
                        <adf />
                      </sin>
                      <sub>
                        <const value="0.6419850480282434" />
                        <adf />
                      </sub>
                    </sub>
                  </div>
                  <time />
                </mul>
                <const value="0.08437475161815611" />
              </add>
              <const value="0.15904949521476253" />
            </mul>
            <sub>
              <time />
              <div>
                <time />
                <sub>
                  <sin>
                    <adf />
                  </sin>
                  <sub>
                    <const value="0.6419850480282434" />
                    <adf />
                  </sub>
                </sub>
              </div>
            </sub>
          </add>
          <mul>
            <lrf />
            <div>
              <segment_id />
              <mul>
                <div>
                  <div>
                    <div>
                      <add>
                        <const value="1.3355381671079105" />
                        <div>
                          <cos>
                            <const value="0.2925837095253565" />
                          </cos>
                          <mul>
                            <add>
                              <mul>
                                <div>
                                  <time />
                                  <sub>
                                    <sin>
                                      <adf />
                                    </sin>
                                    <sub>
                                      <const value="0.6419850480282434" />
                                      <adf />
                                    </sub>
                                  </sub>
                                </div>
                                <time />
                              </mul>
                              <const value="0.08437475161815611" />
                            </add>
                            <const value="0.15904949521476253" />
                          </mul>
                        </div>
                      </add>
                      <segment_id />
                    </div>
                    <pi />
                  </div>
                  <segment_id />
                </div>
                <sub>
                  <add>
                    <sub>
                      <sin>
                        <adf />
                      </sin>
                      <sub>
                        <const value="0.6419850480282434" />
                        <adf />
                      </sub>
                    </sub>
                    <sub>
                      <time />
                      <mul>
                        <const value="0.7506606145915233" />
                        <const value="1.0281030798804773" />
                      </mul>
                    </sub>
                  </add>
                  <sub>
                    <const value="0.6419850480282434" />
                    <adf />
                  </sub>
                </sub>
              </mul>
            </div>
          </mul>
        </sub>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="9" fitness="82.94625046088304" generation="0" index="199" scene="corridor" terrain="smooth" map_seed="1" trial_seeds="7892607338577904414">
    <genome version="2">
      <lrf orientation="112" range="217" threshold="175" />
      <horizontal>
        <add>
          <sub>
            <div>
              <const value="0.5327627655734497" />
              <time />
            </div>
            <cos>
              <sub>
                <add>
                  <time />
                  <segment_id />
                </add>
                <add>
                  <cos>
                    <sub>
                      <div>
                        <pi />
                        <time />
                      </div>
                      <mul>
                        <pi />
                        <pi />
                      </mul>
                    </sub>
                  </cos>
                  <const value="1.242810387412864" />
                </add>
              </sub>
            </cos>
          </sub>
          <mul>
            <lrf />
            <add>
              <sub>
                <lrf />
                <segment_id />
              </sub>
              <add>
                <sub>
                  <lrf />
                  <const value="0.3750772100484756" />
                </sub>
                <sin>
                  <div>
                    <div>
                      <pi />
                      <lrf />
                    </div>
                    <mul>
                      <sin>
                        <div>
                          <mul>
                            <segment_id />
                            <segment_id />
                          </mul>
                          <add>
                            <lrf />
                            <time />
                          </add>
                        </div>
                      </sin>
                      <time />
                    </mul>
                  </div>
                </sin>
              </add>
            </add>
          </mul>
        </add>
      </horizontal>
      <vertical>
        <sub>
          <div>
            <div>
              <sub>
                <sin>
                  <adf />
                </sin>
                <sub>
                  <segment_id />
                  <time />
                </sub>
              </sub>
              <add>
                <mul>
                  <time />
                  <const value="1.8171222596298344" />
                </mul>
                <sub>
                  <time />
                  <segment_id />
                </sub>
              </add>
            </div>
            <div>
              <add>
                <div>
                  <const value="0.827154489295693" />
                  <const value="0.8245498253941335" />
                </div>
                <sub>
                  <const value="1.0192708616452322" />
                  <adf />
                </sub>
              </add>
              <sin>
                <cos>
                  <const value="1.9130373977774102" />
                </cos>
              </sin>
            </div>
          </div>
          <mul>
            <lrf />
            <add>
              <lrf />
              <mul>
                <sub>
                  <div>
                    <cos>
                      <lrf />
                    </cos>
                    <add>
                      <adf />
                      <adf />
                    </add>
                  </div>
                  <mul>
                    <div>
                      <lrf />
                      <segment_id />
                    </div>
                    <mul>
                      <segment_id />
                      <adf />
                    </mul>
                  </mul>
                </sub>
                <add>
                  <mul>
                    <add>
                      <pi />
                      <pi />
                    </add>
                    <add>
                      <lrf />
                      <const value="1.5325659829331457" />
                    </add>
                  </mul>
                  <cos>
                    <sin>
                      <lrf />
                    </sin>
                  </cos>
                </add>
              </mul>
            </add>
          </mul>
        </sub>
      </vertical>
    </genome>
  </entry>
</hall_of_fame>
