<?xml version="1.0" encoding="UTF-8"?>
<hall_of_fame version="1" size="10" aggregate="mean">
  <entry stage="2" rank="0" fitness="119.49241872965567" generation="46" index="194" scene="corridor" terrain="rough" map_seed="994753204786291342" trial_seeds="10568955799878810666">
    <genome version="2">
      <lrf orientation="168" range="56" threshold="56" />
      <horizontal>
        <sin>
          <sin>
            <add>
              <time />
              <segment_id />
            </add>
          </sin>
        </sin>
      </horizontal>
      <vertical>
        <sin>
          <add>
            <add>
              <time />
              <segment_id />
            </add>
            <cos>
              <const value="1.5875364232722602" />
            </cos>
          </add>
        </sin>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="1" fitness="106.42551408784453" generation="79" index="0" scene="corridor" terrain="rough" map_seed="3506372805968674396" trial_seeds="5878921750859112552">
    <genome version="2">
      <lrf orientation="4" range="56" threshold="191" />
      <horizontal>
        <sin>
          <sin>
            <add>
              <time />
              <segment_id />
            </add>
          </sin>
        </sin>
      </horizontal>
      <vertical>
        <sin>
          <add>
            <sin>
              <cos>
                <sin>
                  <add>
                    <div>
                      <time />
                      <add>
                        <time />
                        <sin>
                          <pi />
                        </sin>
                      </add>
                    </div>
                    <sin>
                      <add>
                        <div>
                          <div>
                            <add>
                              <sin>
                                <add>
                                  <time />
                                  <segment_id />
                                </add>
                              </sin>
                              <add>
                                <add>
                                  <time />
                                  <segment_id />
                                </add>
                                <add>
                                  <time />
                                  <segment_id />
                                </add>
                              </add>
                            </add>
                            <time />
                          </div>
                          <time />
                        </div>
                        <add>
                          <add>
                            <time />
                            <segment_id />
                          </add>
                          <add>
                            <time />
                            <segment_id />
                          </add>
                        </add>
                      </add>
                    </sin>
                  </add>
                </sin>
              </cos>
            </sin>
            <add>
              <add>
                <time />
                <segment_id />
              </add>
              <add>
                <time />
                <segment_id />
              </add>
            </add>
          </add>
        </sin>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="2" fitness="106.42551408784453" generation="79" index="26" scene="corridor" terrain="rough" map_seed="3506372805968674396" trial_seeds="5878921750859112552">
    <genome version="2">
      <lrf orientation="4" range="56" threshold="130" />
      <horizontal>
        <sin>
          <sin>
            <add>
              <time />
              <segment_id />
            </add>
          </sin>
        </sin>
      </horizontal>
      <vertical>
        <sin>
          <add>
            <sin>
              <cos>
                <sin>
                  <add>
                    <div>
                      <time />
                      <add>
                        <time />
                        <sin>
                          <pi />
                        </sin>
                      </add>
                    </div>
                    <sin>
                      <add>
                        <div>
                          <div>
                            <add>
                              <sin>
                                <add>
                                  <time />
                                  <segment_id />
                                </add>
                              </sin>
                              <add>
                                <add>
                                  <time />
                                  <segment_id />
                                </add>
                                <add>
                                  <time />
                                  <segment_id />
                                </add>
                              </add>
                            </add>
                            <time />
                          </div>
                          <time />
                        </div>
                        <add>
                          <add>
                            <time />
                            <segment_id />
                          </add>
                          <add>
                            <time />
                            <segment_id />
                          </add>
                        </add>
                      </add>
                    </sin>
                  </add>
                </sin>
              </cos>
            </sin>
            <add>
              <add>
                <time />
                <segment_id />
              </add>
              <add>
                <time />
                <segment_id />
              </add>
            </add>
          </add>
        </sin>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="3" fitness="104.73185205788941" generation="48" index="44" scene="corridor" terrain="rough" map_seed="8383239398637791505" trial_seeds="10483034903364586763">
    <genome version="2">
      <lrf orientation="4" range="157" threshold="208" />
      <horizontal>
        <sin>
          <sin>
            <add>
              <time />
              <segment_id />
            </add>
          </sin>
        </sin>
      </horizontal>
      <vertical>
        <sin>
          <add>
            <sin>
              <div>
                <cos>
                  <const value="1.5875364232722602" />
                </cos>
                <sub>
                  <pi />
                  <time />
                </sub>
              </div>
            </sin>
            <add>
              <time />
              <segment_id />
            </add>
          </add>
        </sin>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="4" fitness="99.8473084073787" generation="37" index="22" scene="corridor" terrain="rough" map_seed="2284937815489394356" trial_seeds="3979671316882862645">
    <genome version="2">
      <lrf orientation="4" range="56" threshold="161" />
      <horizontal>
        <sin>
          <sin>
            <add>
              <time />
              <segment_id />
            </add>
          </sin>
        </sin>
      </horizontal>
      <vertical>
        <sin>
          <add>
            <sin>
              <cos>
                <sin>
                  <add>
                    <div>
                      <time />
                      <add>
                        <time />
                        <segment_id />
                      </add>
                    </div>
                    <sub>
                      <add>
                        <sin>
                          <time />
                        </sin>
                        <add>
                          <add>
                            <time />
                            <segment_id />
                          </add>
                          <add>
                            <time />
                            <segment_id />
                          </add>
                        </add>
                      </add>
                      <segment_id />
                    </sub>
                  </add>
                </sin>
              </cos>
            </sin>
            <add>
              <add>
                <time />
                <segment_id />
              </add>
              <add>
                <time />
                <segment_id />
              </add>
            </add>
          </add>
        </sin>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="5" fitness="99.62597709179627" generation="79" index="25" scene="corridor" terrain="rough" map_seed="3506372805968674396" trial_seeds="5878921750859112552">
    <genome version="2">
      <lrf orientation="4" range="56" threshold="161" />
      <horizontal>
        <sin>
          <sin>
            <add>
              <time />
              <segment_id />
            </add>
          </sin>
        </sin>
      </horizontal>
      <vertical>
        <sin>
          <add>
            <sin>
              <cos>
                <sin>
                  <div>
                    <add>
                      <sin>
                        <add>
                          <sub>
                            <sin>
                              <lrf />
                            </sin>
                            <add>
                              <add>
                                <add>
                                  <time />
                                  <segment_id />
                                </add>
                                <add>
                                  <time />
                                  <segment_id />
                                </add>
                              </add>
                              <add>
                                <add>
                                  <time />
                                  <segment_id />
                                </add>
                                <add>
                                  <time />
                                  <segment_id />
                                </add>
                              </add>
                            </add>
                          </sub>
                          <segment_id />
                        </add>
                      </sin>
                      <add>
                        <div>
                          <add>
                            <sin>
                              <add>
                                <time />
                                <segment_id />
                              </add>
                            </sin>
                            <add>
                              <add>
                                <time />
                                <segment_id />
                              </add>
                              <add>
                                <time />
                                <segment_id />
                              </add>
                            </add>
                          </add>
                          <time />
                        </div>
                        <add>
                          <time />
                          <segment_id />
                        </add>
                      </add>
                    </add>
                    <time />
                  </div>
                </sin>
              </cos>
            </sin>
            <add>
              <add>
                <time />
                <segment_id />
              </add>
              <add>
                <time />
                <segment_id />
              </add>
            </add>
          </add>
        </sin>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="6" fitness="99.17498999255014" generation="48" index="9" scene="corridor" terrain="rough" map_seed="8383239398637791505" trial_seeds="10483034903364586763">
    <genome version="2">
      <lrf orientation="4" range="254" threshold="56" />
      <horizontal>
        <sin>
          <sin>
            <add>
              <time />
              <segment_id />
            </add>
          </sin>
        </sin>
      </horizontal>
      <vertical>
        <sin>
          <add>
            <sin>
              <sin>
                <pi />
              </sin>
            </sin>
            <add>
              <sin>
                <div>
                  <cos>
                    <const value="1.5875364232722602" />
                  </cos>
                  <sub>
                    <pi />
                    <time />
                  </sub>
                </div>
              </sin>
              <add>
                <time />
                <segment_id />
              </add>
            </add>
          </add>
        </sin>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="7" fitness="99.09081224438323" generation="66" index="160" scene="corridor" terrain="rough" map_seed="1419586671299701557" trial_seeds="13452076907095498239">
    <genome version="2">
      <lrf orientation="4" range="254" threshold="56" />
      <horizontal>
        <sin>
          <add>
            <time />
            <segment_id />
          </add>
        </sin>
      </horizontal>
      <vertical>
        <sin>
          <add>
            <time />
            <segment_id />
          </add>
        </sin>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="8" fitness="98.96887589594387" generation="52" index="82" scene="corridor" terrain="rough" map_seed="4427517798479642393" trial_seeds="12796191000448708058">
    <genome version="2">
      <lrf orientation="4" range="56" threshold="56" />
      <horizontal>
        <sin>
          <sin>
            <add>
              <time />
              <segment_id />
            </add>
          </sin>
        </sin>
      </horizontal>
      <vertical>
        <sin>
          <add>
            <time />
            <segment_id />
          </add>
        </sin>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="9" fitness="96.39083995958705" generation="57" index="35" scene="corridor" terrain="rough" map_seed="3849480466499737343" trial_seeds="4470599655464920384">
    <genome version="2">
      <lrf orientation="4" range="56" threshold="56" />
      <horizontal>
        <sin>
          <add>
            <time />
            <segment_id />
          </add>
        </sin>
      </horizontal>
      <vertical>
        <sin>
          <add>
            <sin>
              <div>
                <add>
                  <sin>
                    <add>
                      <time />
                      <add>
                        <add>
                          <add>
                            <time />
                            <segment_id />
                          </add>
                          <add>
                            <time />
                            <segment_id />
                          </add>
                        </add>
                        <div>
                          <time />
                          <time />
                        </div>
                      </add>
                    </add>
                  </sin>
                  <add>
                    <add>
                      <time />
                      <segment_id />
                    </add>
                    <add>
                      <time />
                      <segment_id />
                    </add>
                  </add>
                </add>
                <time />
              </div>
            </sin>
            <add>
              <add>
                <time />
                <segment_id />
              </add>
              <add>
                <time />
                <segment_id />
              </add>
            </add>
          </add>
        </sin>
      </vertical>
    </genome>
  </entry>
</hall_of_fame>
