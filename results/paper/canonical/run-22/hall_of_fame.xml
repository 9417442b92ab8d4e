<?xml version="1.0" encoding="UTF-8"?>
<hall_of_fame version="1" size="10" aggregate="mean">
  <entry stage="2" rank="0" fitness="120" generation="50" index="88" scene="corridor" terrain="rough" map_seed="3107635851044230351" trial_seeds="4851574459714676273">
    <genome version="2">
      <lrf orientation="214" range="180" threshold="101" />
      <horizontal>
        <sin>
          <add>
            <segment_id />
            <time />
          </add>
        </sin>
      </horizontal>
      <vertical>
        <sub>
          <sub>
            <sub>
              <cos>
                <time />
              </cos>
              <adf />
            </sub>
            <sin>
              <mul>
                <add>
                  <add>
                    <sub>
                      <sub>
                        <lrf />
                        <adf />
                      </sub>
                      <mul>
                        <cos>
                          <lrf />
                        </cos>
                        <time />
                      </mul>
                    </sub>
                    <time />
                  </add>
                  <mul>
                    <cos>
                      <sin>
                        <cos>
                          <time />
                        </cos>
                      </sin>
                    </cos>
                    <mul>
                      <cos>
                        <div>
                          <cos>
                            <pi />
                          </cos>
                          <cos>
                            <lrf />
                          </cos>
                        </div>
                      </cos>
                      <sin>
                        <mul>
                          <add>
                            <add>
                              <sin>
                                <mul>
                                  <lrf />
                                  <pi />
                                </mul>
                              </sin>
                              <sub>
                                <mul>
                                  <pi />
                                  <lrf />
                                </mul>
                                <mul>
                                  <segment_id />
                                  <mul>
                                    <lrf />
                                    <pi />
                                  </mul>
                                </mul>
                              </sub>
                            </add>
                            <sub>
                              <lrf />
                              <adf />
                            </sub>
                          </add>
                          <sub>
                            <sub>
                              <cos>
                                <time />
                              </cos>
                              <sin>
                                <add>
                                  <time />
                                  <adf />
                                </add>
                              </sin>
                            </sub>
                            <segment_id />
                          </sub>
                        </mul>
                      </sin>
                    </mul>
                  </mul>
                </add>
                <mul>
                  <sub>
                    <cos>
                      <lrf />
                    </cos>
                    <segment_id />
                  </sub>
                  <mul>
                    <lrf />
                    <segment_id />
                  </mul>
                </mul>
              </mul>
            </sin>
          </sub>
          <cos>
            <time />
          </cos>
        </sub>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="1" fitness="105.32991058162214" generation="40" index="0" scene="corridor" terrain="rough" map_seed="5268789250703396217" trial_seeds="3339818404429693589">
    <genome version="2">
      <lrf orientation="214" range="222" threshold="101" />
      <horizontal>
        <sin>
          <add>
            <sin>
              <add>
                <segment_id />
                <time />
              </add>
            </sin>
            <cos>
              <add>
                <segment_id />
                <time />
              </add>
            </cos>
          </add>
        </sin>
      </horizontal>
      <vertical>
        <sub>
          <sub>
            <sub>
              <cos>
                <time />
              </cos>
              <adf />
            </sub>
            <sin>
              <mul>
                <add>
                  <add>
                    <sub>
                      <sub>
                        <lrf />
                        <adf />
                      </sub>
                      <sin>
                        <sin>
                          <mul>
                            <lrf />
                            <pi />
                          </mul>
                        </sin>
                      </sin>
                    </sub>
                    <time />
                  </add>
                  <sub>
                    <lrf />
                    <adf />
                  </sub>
                </add>
                <mul>
                  <sub>
                    <cos>
                      <lrf />
                    </cos>
                    <segment_id />
                  </sub>
                  <mul>
                    <lrf />
                    <segment_id />
                  </mul>
                </mul>
              </mul>
            </sin>
          </sub>
          <cos>
            <time />
          </cos>
        </sub>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="2" fitness="102.38902711256713" generation="44" index="162" scene="corridor" terrain="rough" map_seed="5122790248693869543" trial_seeds="11934282550135433984">
    <genome version="2">
      <lrf orientation="214" range="222" threshold="101" />
      <horizontal>
        <sin>
          <add>
            <sin>
              <add>
                <segment_id />
                <time />
              </add>
            </sin>
            <sin>
              <add>
                <segment_id />
                <time />
              </add>
            </sin>
          </add>
        </sin>
      </horizontal>
      <vertical>
        <sub>
          <sub>
            <sub>
              <cos>
                <time />
              </cos>
              <adf />
            </sub>
            <sin>
              <lrf />
            </sin>
          </sub>
          <cos>
            <time />
          </cos>
        </sub>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="3" fitness="100.34825895303119" generation="28" index="122" scene="corridor" terrain="rough" map_seed="8470506156164329508" trial_seeds="5819729721726898991">
    <genome version="2">
      <lrf orientation="145" range="222" threshold="252" />
      <horizontal>
        <sin>
          <sin>
            <add>
              <sin>
                <add>
                  <segment_id />
                  <time />
                </add>
              </sin>
              <cos>
                <add>
                  <segment_id />
                  <time />
                </add>
              </cos>
            </add>
          </sin>
        </sin>
      </horizontal>
      <vertical>
        <div>
          <adf />
          <div>
            <cos>
              <add>
                <const value="0.5869196729089214" />
                <adf />
              </add>
            </cos>
            <div>
              <adf />
              <lrf />
            </div>
          </div>
        </div>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="4" fitness="99.7691548738146" generation="44" index="129" scene="corridor" terrain="rough" map_seed="5122790248693869543" trial_seeds="11934282550135433984">
    <genome version="2">
      <lrf orientation="177" range="222" threshold="101" />
      <horizontal>
        <mul>
          <cos>
            <sin>
              <sin>
                <time />
              </sin>
            </sin>
          </cos>
          <mul>
            <sin>
              <add>
                <segment_id />
                <time />
              </add>
            </sin>
            <mul>
              <div>
                <time />
                <lrf />
              </div>
              <add>
                <time />
                <sub>
                  <cos>
                    <div>
                      <time />
                      <time />
                    </div>
                  </cos>
                  <sub>
                    <time />
                    <pi />
                  </sub>
                </sub>
              </add>
            </mul>
          </mul>
        </mul>
      </horizontal>
      <vertical>
        <sub>
          <sin>
            <cos>
              <sin>
                <cos>
                  <time />
                </cos>
              </sin>
            </cos>
          </sin>
          <adf />
        </sub>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="5" fitness="95.00964900565693" generation="48" index="6" scene="corridor" terrain="rough" map_seed="6303182617575247012" trial_seeds="12713322027581963832">
    <genome version="2">
      <lrf orientation="214" range="222" threshold="101" />
      <horizontal>
        <sin>
          <add>
            <sin>
              <sin>
                <add>
                  <segment_id />
                  <time />
                </add>
              </sin>
            </sin>
            <cos>
              <add>
                <segment_id />
                <time />
              </add>
            </cos>
          </add>
        </sin>
      </horizontal>
      <vertical>
        <sub>
          <sub>
            <sub>
              <cos>
                <time />
              </cos>
              <adf />
            </sub>
            <sin>
              <mul>
                <add>
                  <sub>
                    <cos>
                      <lrf />
                    </cos>
                    <segment_id />
                  </sub>
                  <sub>
                    <lrf />
                    <adf />
                  </sub>
                </add>
                <mul>
                  <sub>
                    <cos>
                      <lrf />
                    </cos>
                    <segment_id />
                  </sub>
                  <mul>
                    <lrf />
                    <segment_id />
                  </mul>
                </mul>
              </mul>
            </sin>
          </sub>
          <cos>
            <time />
          </cos>
        </sub>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="6" fitness="94.70902928580583" generation="48" index="8" scene="corridor" terrain="rough" map_seed="6303182617575247012" trial_seeds="12713322027581963832">
    <genome version="2">
      <lrf orientation="214" range="215" threshold="61" />
      <horizontal>
        <sin>
          <add>
            <sin>
              <sin>
                <add>
                  <sin>
                    <add>
                      <segment_id />
                      <time />
                    </add>
                  </sin>
                  <cos>
                    <add>
                      <segment_id />
                      <time />
                    </add>
                  </cos>
                </add>
              </sin>
            </sin>
            <cos>
              <add>
                <segment_id />
                <time />
              </add>
            </cos>
          </add>
        </sin>
      </horizontal>
      <vertical>
        <sub>
          <sub>
            <sub>
              <cos>
                <time />
              </cos>
              <adf />
            </sub>
            <adf />
          </sub>
          <cos>
            <time />
          </cos>
        </sub>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="7" fitness="92.70368555328801" generation="49" index="102" scene="corridor" terrain="rough" map_seed="8709291425825306645" trial_seeds="16806653470061464531">
    <genome version="2">
      <lrf orientation="214" range="222" threshold="61" />
      <horizontal>
        <sin>
          <add>
            <sin>
              <add>
                <segment_id />
                <time />
              </add>
            </sin>
            <sin>
              <add>
                <segment_id />
                <time />
              </add>
            </sin>
          </add>
        </sin>
      </horizontal>
      <vertical>
        <sub>
          <sub>
            <sub>
              <cos>
                <time />
              </cos>
              <adf />
            </sub>
            <sin>
              <mul>
                <add>
                  <sub>
                    <cos>
                      <lrf />
                    </cos>
                    <segment_id />
                  </sub>
                  <sub>
                    <lrf />
                    <adf />
                  </sub>
                </add>
                <mul>
                  <mul>
                    <lrf />
                    <segment_id />
                  </mul>
                  <mul>
                    <lrf />
                    <segment_id />
                  </mul>
                </mul>
              </mul>
            </sin>
          </sub>
          <cos>
            <time />
          </cos>
        </sub>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="8" fitness="87.88603914351026" generation="45" index="41" scene="corridor" terrain="rough" map_seed="3308902354239138273" trial_seeds="7861544717080285763">
    <genome version="2">
      <lrf orientation="214" range="222" threshold="101" />
      <horizontal>
        <sin>
          <add>
            <sin>
              <sin>
                <add>
                  <segment_id />
                  <time />
                </add>
              </sin>
            </sin>
            <cos>
              <add>
                <segment_id />
                <time />
              </add>
            </cos>
          </add>
        </sin>
      </horizontal>
      <vertical>
        <sub>
          <sub>
            <sub>
              <cos>
                <time />
              </cos>
              <adf />
            </sub>
            <sin>
              <mul>
                <add>
                  <add>
                    <sub>
                      <cos>
                        <time />
                      </cos>
                      <sin>
                        <add>
                          <time />
                          <adf />
                        </add>
                      </sin>
                    </sub>
                    <time />
                  </add>
                  <sub>
                    <lrf />
                    <adf />
                  </sub>
                </add>
                <sin>
                  <lrf />
                </sin>
              </mul>
            </sin>
          </sub>
          <cos>
            <time />
          </cos>
        </sub>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="9" fitness="87.4338428847349" generation="49" index="19" scene="corridor" terrain="rough" map_seed="8709291425825306645" trial_seeds="16806653470061464531">
    <genome version="2">
      <lrf orientation="214" range="180" threshold="101" />
      <horizontal>
        <sin>
          <sin>
            <add>
              <segment_id />
              <time />
            </add>
          </sin>
        </sin>
      </horizontal>
      <vertical>
        <sub>
          <sub>
            <sub>
              <cos>
                <time />
              </cos>
              <adf />
            </sub>
            <sin>
              <mul>
                <add>
                  <add>
                    <sub>
                      <sub>
                        <cos>
                          <time />
                        </cos>
                        <adf />
                      </sub>
                      <sin>
                        <sub>
                          <sub>
                            <cos>
                              <time />
                            </cos>
                            <adf />
                          </sub>
                          <sub>
                            <sub>
                              <sub>
                                <cos>
                                  <time />
                                </cos>
                                <sub>
                                  <sin>
                                    <time />
                                  </sin>
                                  <adf />
                                </sub>
                              </sub>
                              <sin>
                                <sub>
                                  <sub>
                                    <lrf />
                                    <adf />
                                  </sub>
                                  <sin>
                                    <sin>
                                      <mul>
                                        <lrf />
                                        <pi />
                                      </mul>
                                    </sin>
                                  </sin>
                                </sub>
                              </sin>
                            </sub>
                            <cos>
                              <time />
                            </cos>
                          </sub>
                        </sub>
                      </sin>
                    </sub>
                    <time />
                  </add>
                  <sub>
                    <lrf />
                    <adf />
                  </sub>
                </add>
                <mul>
                  <sub>
                    <cos>
                      <lrf />
                    </cos>
                    <segment_id />
                  </sub>
                  <mul>
                    <lrf />
                    <segment_id />
                  </mul>
                </mul>
              </mul>
            </sin>
          </sub>
          <cos>
            <time />
          </cos>
        </sub>
      </vertical>
    </genome>
  </entry>
</hall_of_fame>
