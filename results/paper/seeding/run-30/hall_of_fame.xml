<?xml version="1.0" encoding="UTF-8"?>
<hall_of_fame version="1" size="10" aggregate="mean">
  <entry stage="2" rank="0" fitness="120" generation="33" index="14" scene="corridor" terrain="rough" map_seed="2766645872531778520" trial_seeds="14921066008084555487">
    <genome version="2">
      <lrf orientation="144" range="191" threshold="196" />
      <horizontal>
        <sub>
          <sub>
            <time />
            <time />
          </sub>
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
                    <cos>
                      <sub>
                        <sub>
                          <cos>
                            <sub>
                              <add>
                                <time />
                                <segment_id />
                              </add>
                              <add>
                                <cos>
                                  <sub>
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
                                              <cos>
                                                <cos>
                                                  <sub>
                                                    <div>
                                                      <pi />
                                                      <time />
                                                    </div>
                                                    <const value="1.5347993655475771" />
                                                  </sub>
                                                </cos>
                                              </cos>
                                            </sub>
                                          </cos>
                                          <const value="1.242810387412864" />
                                        </add>
                                      </sub>
                                    </cos>
                                    <const value="1.5347993655475771" />
                                  </sub>
                                </cos>
                                <const value="1.242810387412864" />
                              </add>
                            </sub>
                          </cos>
                          <cos>
                            <sub>
                              <div>
                                <pi />
                                <time />
                              </div>
                              <const value="1.5347993655475771" />
                            </sub>
                          </cos>
                        </sub>
                        <mul>
                          <time />
                          <pi />
                        </mul>
                      </sub>
                    </cos>
                  </sub>
                </cos>
                <const value="1.242810387412864" />
              </add>
            </sub>
          </cos>
        </sub>
      </horizontal>
      <vertical>
        <sin>
          <adf />
        </sin>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="1" fitness="99.19388475357667" generation="27" index="57" scene="corridor" terrain="rough" map_seed="6825838697375696092" trial_seeds="13650593509201139847">
    <genome version="2">
      <lrf orientation="144" range="191" threshold="124" />
      <horizontal>
        <sub>
          <div>
            <const value="1.5347993655475771" />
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
                      <cos>
                        <div>
                          <cos>
                            <segment_id />
                          </cos>
                          <sub>
                            <time />
                            <time />
                          </sub>
                        </div>
                      </cos>
                    </sub>
                  </cos>
                  <const value="1.242810387412864" />
                </add>
              </sub>
            </cos>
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
      </horizontal>
      <vertical>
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
            <sin>
              <adf />
            </sin>
          </sub>
        </add>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="2" fitness="82.98502148525442" generation="16" index="52" scene="corridor" terrain="rough" map_seed="8790096367532861481" trial_seeds="3318025304382946723">
    <genome version="2">
      <lrf orientation="239" range="68" threshold="238" />
      <horizontal>
        <sin>
          <add>
            <add>
              <time />
              <segment_id />
            </add>
            <mul>
              <mul>
                <div>
                  <time />
                  <lrf />
                </div>
                <cos>
                  <sub>
                    <div>
                      <pi />
                      <time />
                    </div>
                    <const value="1.5347993655475771" />
                  </sub>
                </cos>
              </mul>
              <cos>
                <div>
                  <segment_id />
                  <segment_id />
                </div>
              </cos>
            </mul>
          </add>
        </sin>
      </horizontal>
      <vertical>
        <div>
          <mul>
            <div>
              <time />
              <sub>
                <sin>
                  <adf />
                </sin>
                <add>
                  <adf />
                  <adf />
                </add>
              </sub>
            </div>
            <time />
          </mul>
          <add>
            <sin>
              <adf />
            </sin>
            <sub>
              <time />
              <sub>
                <time />
                <pi />
              </sub>
            </sub>
          </add>
        </div>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="3" fitness="82.54941787019101" generation="28" index="4" scene="corridor" terrain="rough" map_seed="2032402326988735825" trial_seeds="15006048117888541899">
    <genome version="2">
      <lrf orientation="144" range="223" threshold="230" />
      <horizontal>
        <sub>
          <div>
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
                <mul>
                  <add>
                    <const value="1.8963356685804489" />
                    <cos>
                      <segment_id />
                    </cos>
                  </add>
                  <div>
                    <pi />
                    <time />
                  </div>
                </mul>
                <const value="1.242810387412864" />
              </add>
            </sub>
          </cos>
        </sub>
      </horizontal>
      <vertical>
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
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="4" fitness="80.56811463306654" generation="32" index="29" scene="corridor" terrain="rough" map_seed="3898689423710358095" trial_seeds="12879103565360731932">
    <genome version="2">
      <lrf orientation="144" range="68" threshold="249" />
      <horizontal>
        <sub>
          <div>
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
                      <div>
                        <cos>
                          <segment_id />
                        </cos>
                        <add>
                          <time />
                          <segment_id />
                        </add>
                      </div>
                      <cos>
                        <sub>
                          <add>
                            <time />
                            <segment_id />
                          </add>
                          <add>
                            <div>
                              <pi />
                              <time />
                            </div>
                            <const value="1.242810387412864" />
                          </add>
                        </sub>
                      </cos>
                    </sub>
                    <const value="1.242810387412864" />
                  </add>
                </sub>
              </cos>
            </sub>
            <div>
              <mul>
                <time />
                <pi />
              </mul>
              <cos>
                <sub>
                  <add>
                    <cos>
                      <sub>
                        <sin>
                          <time />
                        </sin>
                        <const value="1.5347993655475771" />
                      </sub>
                    </cos>
                    <const value="1.242810387412864" />
                  </add>
                  <const value="1.5347993655475771" />
                </sub>
              </cos>
            </div>
          </div>
          <cos>
            <sub>
              <add>
                <time />
                <segment_id />
              </add>
              <add>
                <cos>
                  <add>
                    <time />
                    <segment_id />
                  </add>
                </cos>
                <const value="1.242810387412864" />
              </add>
            </sub>
          </cos>
        </sub>
      </horizontal>
      <vertical>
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
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="5" fitness="78.71443776917697" generation="0" index="1" scene="corridor" terrain="smooth" map_seed="1" trial_seeds="11647543216157476190">
    <genome version="2">
      <lrf orientation="6" range="208" threshold="177" />
      <horizontal>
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
      </horizontal>
      <vertical>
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
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="6" fitness="77.47285790115382" generation="32" index="85" scene="corridor" terrain="rough" map_seed="3898689423710358095" trial_seeds="12879103565360731932">
    <genome version="2">
      <lrf orientation="144" range="223" threshold="230" />
      <horizontal>
        <sub>
          <div>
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
                <mul>
                  <add>
                    <time />
                    <segment_id />
                  </add>
                  <div>
                    <pi />
                    <time />
                  </div>
                </mul>
                <const value="1.242810387412864" />
              </add>
            </sub>
          </cos>
        </sub>
      </horizontal>
      <vertical>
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
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="7" fitness="77.4651797127539" generation="13" index="167" scene="corridor" terrain="rough" map_seed="2332917180489504990" trial_seeds="5751786741024329796">
    <genome version="2">
      <lrf orientation="144" range="220" threshold="230" />
      <horizontal>
        <sub>
          <sub>
            <time />
            <time />
          </sub>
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
                    <cos>
                      <sub>
                        <div>
                          <segment_id />
                          <pi />
                        </div>
                        <mul>
                          <time />
                          <pi />
                        </mul>
                      </sub>
                    </cos>
                  </sub>
                </cos>
                <const value="1.242810387412864" />
              </add>
            </sub>
          </cos>
        </sub>
      </horizontal>
      <vertical>
        <add>
          <mul>
            <add>
              <mul>
                <div>
                  <time />
                  <sub>
                    <cos>
                      <sin>
                        <time />
                      </sin>
                    </cos>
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
            <cos>
              <time />
            </cos>
          </sub>
        </add>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="8" fitness="76.92703487513675" generation="10" index="3" scene="corridor" terrain="rough" map_seed="8398320355064741358" trial_seeds="16853966722992305407">
    <genome version="2">
      <lrf orientation="144" range="169" threshold="171" />
      <horizontal>
        <sub>
          <div>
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
                    <mul>
                      <add>
                        <const value="1.8963356685804489" />
                        <cos>
                          <segment_id />
                        </cos>
                      </add>
                      <sin>
                        <time />
                      </sin>
                    </mul>
                    <const value="1.242810387412864" />
                  </add>
                </sub>
              </cos>
            </sub>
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
                    <cos>
                      <div>
                        <cos>
                          <segment_id />
                        </cos>
                        <sub>
                          <time />
                          <time />
                        </sub>
                      </div>
                    </cos>
                  </sub>
                </cos>
                <const value="1.242810387412864" />
              </add>
            </sub>
          </cos>
        </sub>
      </horizontal>
      <vertical>
        <add>
          <mul>
            <mul>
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
              <time />
            </mul>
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
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="9" fitness="76.92703487513675" generation="10" index="158" scene="corridor" terrain="rough" map_seed="8398320355064741358" trial_seeds="16853966722992305407">
    <genome version="2">
      <lrf orientation="144" range="68" threshold="196" />
      <horizontal>
        <sub>
          <div>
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
                    <mul>
                      <add>
                        <const value="1.8963356685804489" />
                        <cos>
                          <segment_id />
                        </cos>
                      </add>
                      <sin>
                        <time />
                      </sin>
                    </mul>
                    <const value="1.242810387412864" />
                  </add>
                </sub>
              </cos>
            </sub>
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
                    <cos>
                      <div>
                        <cos>
                          <segment_id />
                        </cos>
                        <sub>
                          <time />
                          <time />
                        </sub>
                      </div>
                    </cos>
                  </sub>
                </cos>
                <const value="1.242810387412864" />
              </add>
            </sub>
          </cos>
        </sub>
      </horizontal>
      <vertical>
        <add>
          <mul>
            <mul>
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
              <time />
            </mul>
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
      </vertical>
    </genome>
  </entry>
</hall_of_fame>
