<?xml version="1.0" encoding="UTF-8"?>
<hall_of_fame version="1" size="10" aggregate="mean">
  <entry stage="2" rank="0" fitness="120" generation="14" index="0" scene="corridor" terrain="rough" map_seed="5317788784848616887" trial_seeds="12196172465498506837">
    <genome version="2">
      <lrf orientation="139" range="245" threshold="106" />
      <horizontal>
        <sin>
          <sub>
            <sub>
              <time />
              <pi />
            </sub>
            <sub>
              <cos>
                <const value="0.6299028815123939" />
              </cos>
              <add>
                <div>
                  <sin>
                    <sin>
                      <mul>
                        <cos>
                          <segment_id />
                        </cos>
                        <div>
                          <time />
                          <time />
                        </div>
                      </mul>
                    </sin>
                  </sin>
                  <sub>
                    <sub>
                      <sin>
                        <sub>
                          <time />
                          <sub>
                            <add>
                              <time />
                              <const value="0.6299028815123939" />
                            </add>
                            <cos>
                              <add>
                                <segment_id />
                                <segment_id />
                              </add>
                            </cos>
                          </sub>
                        </sub>
                      </sin>
                      <div>
                        <segment_id />
                        <sin>
                          <sin>
                            <add>
                              <segment_id />
                              <lrf />
                            </add>
                          </sin>
                        </sin>
                      </div>
                    </sub>
                    <sub>
                      <mul>
                        <mul>
                          <segment_id />
                          <time />
                        </mul>
                        <cos>
                          <time />
                        </cos>
                      </mul>
                      <div>
                        <const value="0.5217497401831357" />
                        <time />
                      </div>
                    </sub>
                  </sub>
                </div>
                <sub>
                  <sub>
                    <cos>
                      <const value="0.6299028815123939" />
                    </cos>
                    <add>
                      <div>
                        <div>
                          <const value="0.5217497401831357" />
                          <time />
                        </div>
                        <mul>
                          <mul>
                            <time />
                            <pi />
                          </mul>
                          <time />
                        </mul>
                      </div>
                      <add>
                        <time />
                        <pi />
                      </add>
                    </add>
                  </sub>
                  <cos>
                    <sub>
                      <segment_id />
                      <time />
                    </sub>
                  </cos>
                </sub>
              </add>
            </sub>
          </sub>
        </sin>
      </horizontal>
      <vertical>
        <sin>
          <sin>
            <adf />
          </sin>
        </sin>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="1" fitness="120" generation="14" index="21" scene="corridor" terrain="rough" map_seed="5317788784848616887" trial_seeds="12196172465498506837">
    <genome version="2">
      <lrf orientation="139" range="57" threshold="106" />
      <horizontal>
        <sin>
          <sub>
            <sub>
              <time />
              <pi />
            </sub>
            <sub>
              <cos>
                <const value="0.6299028815123939" />
              </cos>
              <add>
                <div>
                  <sin>
                    <sin>
                      <mul>
                        <cos>
                          <segment_id />
                        </cos>
                        <div>
                          <time />
                          <time />
                        </div>
                      </mul>
                    </sin>
                  </sin>
                  <sub>
                    <sub>
                      <sin>
                        <sub>
                          <time />
                          <sub>
                            <sin>
                              <time />
                            </sin>
                            <cos>
                              <div>
                                <const value="0.5217497401831357" />
                                <time />
                              </div>
                            </cos>
                          </sub>
                        </sub>
                      </sin>
                      <div>
                        <segment_id />
                        <sin>
                          <sin>
                            <add>
                              <div>
                                <div>
                                  <const value="0.5117653472838457" />
                                  <const value="0.6326156252201309" />
                                </div>
                                <add>
                                  <pi />
                                  <segment_id />
                                </add>
                              </div>
                              <div>
                                <mul>
                                  <const value="1.0865722229681536" />
                                  <const value="0.3749676252236738" />
                                </mul>
                                <add>
                                  <pi />
                                  <const value="0.3070878152766592" />
                                </add>
                              </div>
                            </add>
                          </sin>
                        </sin>
                      </div>
                    </sub>
                    <sub>
                      <div>
                        <segment_id />
                        <sin>
                          <sin>
                            <div>
                              <const value="0.5217497401831357" />
                              <time />
                            </div>
                          </sin>
                        </sin>
                      </div>
                      <div>
                        <const value="0.5217497401831357" />
                        <time />
                      </div>
                    </sub>
                  </sub>
                </div>
                <sub>
                  <sub>
                    <cos>
                      <const value="0.6299028815123939" />
                    </cos>
                    <add>
                      <div>
                        <sin>
                          <sub>
                            <mul>
                              <sin>
                                <div>
                                  <sub>
                                    <pi />
                                    <segment_id />
                                  </sub>
                                  <cos>
                                    <cos>
                                      <segment_id />
                                    </cos>
                                  </cos>
                                </div>
                              </sin>
                              <mul>
                                <segment_id />
                                <time />
                              </mul>
                            </mul>
                            <const value="1.936106521194348" />
                          </sub>
                        </sin>
                        <mul>
                          <mul>
                            <time />
                            <pi />
                          </mul>
                          <time />
                        </mul>
                      </div>
                      <add>
                        <time />
                        <pi />
                      </add>
                    </add>
                  </sub>
                  <cos>
                    <sub>
                      <segment_id />
                      <time />
                    </sub>
                  </cos>
                </sub>
              </add>
            </sub>
          </sub>
        </sin>
      </horizontal>
      <vertical>
        <sin>
          <adf />
        </sin>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="2" fitness="103.74154769443406" generation="14" index="73" scene="corridor" terrain="rough" map_seed="5317788784848616887" trial_seeds="12196172465498506837">
    <genome version="2">
      <lrf orientation="139" range="29" threshold="104" />
      <horizontal>
        <sin>
          <sub>
            <sub>
              <time />
              <pi />
            </sub>
            <sub>
              <cos>
                <const value="0.6299028815123939" />
              </cos>
              <add>
                <div>
                  <sin>
                    <sin>
                      <sin>
                        <div>
                          <const value="0.5217497401831357" />
                          <time />
                        </div>
                      </sin>
                    </sin>
                  </sin>
                  <sub>
                    <sub>
                      <sin>
                        <sub>
                          <time />
                          <sub>
                            <add>
                              <time />
                              <const value="0.6299028815123939" />
                            </add>
                            <cos>
                              <add>
                                <segment_id />
                                <segment_id />
                              </add>
                            </cos>
                          </sub>
                        </sub>
                      </sin>
                      <div>
                        <segment_id />
                        <sin>
                          <sin>
                            <div>
                              <const value="0.5217497401831357" />
                              <time />
                            </div>
                          </sin>
                        </sin>
                      </div>
                    </sub>
                    <sub>
                      <mul>
                        <mul>
                          <segment_id />
                          <time />
                        </mul>
                        <cos>
                          <time />
                        </cos>
                      </mul>
                      <div>
                        <const value="0.5217497401831357" />
                        <time />
                      </div>
                    </sub>
                  </sub>
                </div>
                <sub>
                  <sub>
                    <cos>
                      <const value="0.6299028815123939" />
                    </cos>
                    <add>
                      <div>
                        <div>
                          <const value="0.5217497401831357" />
                          <time />
                        </div>
                        <mul>
                          <mul>
                            <time />
                            <pi />
                          </mul>
                          <time />
                        </mul>
                      </div>
                      <add>
                        <time />
                        <pi />
                      </add>
                    </add>
                  </sub>
                  <cos>
                    <sub>
                      <segment_id />
                      <time />
                    </sub>
                  </cos>
                </sub>
              </add>
            </sub>
          </sub>
        </sin>
      </horizontal>
      <vertical>
        <sin>
          <adf />
        </sin>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="3" fitness="98.15390700508766" generation="7" index="40" scene="corridor" terrain="rough" map_seed="3880761262621412968" trial_seeds="16587766300535803884">
    <genome version="2">
      <lrf orientation="139" range="112" threshold="83" />
      <horizontal>
        <sin>
          <sub>
            <sub>
              <time />
              <pi />
            </sub>
            <sub>
              <cos>
                <const value="0.6299028815123939" />
              </cos>
              <add>
                <div>
                  <sin>
                    <sin>
                      <mul>
                        <cos>
                          <segment_id />
                        </cos>
                        <div>
                          <time />
                          <time />
                        </div>
                      </mul>
                    </sin>
                  </sin>
                  <sub>
                    <sub>
                      <sin>
                        <sub>
                          <time />
                          <sub>
                            <add>
                              <time />
                              <const value="0.6299028815123939" />
                            </add>
                            <cos>
                              <add>
                                <segment_id />
                                <segment_id />
                              </add>
                            </cos>
                          </sub>
                        </sub>
                      </sin>
                      <div>
                        <segment_id />
                        <sin>
                          <sin>
                            <add>
                              <segment_id />
                              <lrf />
                            </add>
                          </sin>
                        </sin>
                      </div>
                    </sub>
                    <sub>
                      <mul>
                        <mul>
                          <segment_id />
                          <time />
                        </mul>
                        <cos>
                          <time />
                        </cos>
                      </mul>
                      <div>
                        <const value="0.5217497401831357" />
                        <time />
                      </div>
                    </sub>
                  </sub>
                </div>
                <sub>
                  <sub>
                    <cos>
                      <const value="0.6299028815123939" />
                    </cos>
                    <add>
                      <div>
                        <div>
                          <const value="0.5217497401831357" />
                          <time />
                        </div>
                        <mul>
                          <mul>
                            <time />
                            <pi />
                          </mul>
                          <time />
                        </mul>
                      </div>
                      <add>
                        <time />
                        <pi />
                      </add>
                    </add>
                  </sub>
                  <cos>
                    <sub>
                      <segment_id />
                      <time />
                    </sub>
                  </cos>
                </sub>
              </add>
            </sub>
          </sub>
        </sin>
      </horizontal>
      <vertical>
        <sin>
          <adf />
        </sin>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="4" fitness="96.69319148270819" generation="9" index="1" scene="corridor" terrain="rough" map_seed="4117287630039536824" trial_seeds="7719387918572982599">
    <genome version="2">
      <lrf orientation="139" range="29" threshold="104" />
      <horizontal>
        <sin>
          <sub>
            <sub>
              <time />
              <pi />
            </sub>
            <sub>
              <cos>
                <const value="0.6299028815123939" />
              </cos>
              <add>
                <div>
                  <sin>
                    <sin>
                      <mul>
                        <cos>
                          <segment_id />
                        </cos>
                        <div>
                          <time />
                          <time />
                        </div>
                      </mul>
                    </sin>
                  </sin>
                  <sub>
                    <sub>
                      <sin>
                        <sub>
                          <time />
                          <sub>
                            <add>
                              <time />
                              <const value="0.6299028815123939" />
                            </add>
                            <cos>
                              <add>
                                <segment_id />
                                <segment_id />
                              </add>
                            </cos>
                          </sub>
                        </sub>
                      </sin>
                      <div>
                        <segment_id />
                        <sin>
                          <sin>
                            <div>
                              <const value="0.5217497401831357" />
                              <time />
                            </div>
                          </sin>
                        </sin>
                      </div>
                    </sub>
                    <sub>
                      <mul>
                        <mul>
                          <segment_id />
                          <time />
                        </mul>
                        <cos>
                          <time />
                        </cos>
                      </mul>
                      <div>
                        <const value="0.5217497401831357" />
                        <time />
                      </div>
                    </sub>
                  </sub>
                </div>
                <sub>
                  <sub>
                    <cos>
                      <const value="0.6299028815123939" />
                    </cos>
                    <add>
                      <div>
                        <div>
                          <const value="0.5217497401831357" />
                          <time />
                        </div>
                        <mul>
                          <mul>
                            <time />
                            <pi />
                          </mul>
                          <time />
                        </mul>
                      </div>
                      <add>
                        <time />
                        <pi />
                      </add>
                    </add>
                  </sub>
                  <cos>
                    <sub>
                      <segment_id />
                      <time />
                    </sub>
                  </cos>
                </sub>
              </add>
            </sub>
          </sub>
        </sin>
      </horizontal>
      <vertical>
        <mul>
          <adf />
          <const value="1.1797931822650747" />
        </mul>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="5" fitness="93.0104768397489" generation="7" index="71" scene="corridor" terrain="rough" map_seed="3880761262621412968" trial_seeds="16587766300535803884">
    <genome version="2">
      <lrf orientation="124" range="112" threshold="8" />
      <horizontal>
        <sin>
          <add>
            <time />
            <segment_id />
          </add>
        </sin>
      </horizontal>
      <vertical>
        <adf />
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="6" fitness="91.14788552162888" generation="10" index="80" scene="corridor" terrain="rough" map_seed="2190923637330696839" trial_seeds="13837315234778330186">
    <genome version="2">
      <lrf orientation="139" range="105" threshold="106" />
      <horizontal>
        <sin>
          <sub>
            <sub>
              <time />
              <pi />
            </sub>
            <sub>
              <cos>
                <const value="0.6299028815123939" />
              </cos>
              <add>
                <div>
                  <sin>
                    <sin>
                      <mul>
                        <cos>
                          <segment_id />
                        </cos>
                        <div>
                          <time />
                          <time />
                        </div>
                      </mul>
                    </sin>
                  </sin>
                  <sub>
                    <sub>
                      <sin>
                        <sub>
                          <time />
                          <sub>
                            <add>
                              <time />
                              <add>
                                <time />
                                <const value="0.6299028815123939" />
                              </add>
                            </add>
                            <cos>
                              <add>
                                <segment_id />
                                <segment_id />
                              </add>
                            </cos>
                          </sub>
                        </sub>
                      </sin>
                      <div>
                        <segment_id />
                        <sin>
                          <sin>
                            <div>
                              <const value="0.5217497401831357" />
                              <time />
                            </div>
                          </sin>
                        </sin>
                      </div>
                    </sub>
                    <sub>
                      <div>
                        <segment_id />
                        <sin>
                          <sin>
                            <div>
                              <const value="0.5217497401831357" />
                              <time />
                            </div>
                          </sin>
                        </sin>
                      </div>
                      <div>
                        <const value="0.5217497401831357" />
                        <time />
                      </div>
                    </sub>
                  </sub>
                </div>
                <sub>
                  <sub>
                    <cos>
                      <const value="0.6299028815123939" />
                    </cos>
                    <add>
                      <div>
                        <sin>
                          <sub>
                            <mul>
                              <sin>
                                <div>
                                  <sub>
                                    <pi />
                                    <segment_id />
                                  </sub>
                                  <cos>
                                    <div>
                                      <const value="0.5217497401831357" />
                                      <time />
                                    </div>
                                  </cos>
                                </div>
                              </sin>
                              <mul>
                                <segment_id />
                                <time />
                              </mul>
                            </mul>
                            <const value="1.936106521194348" />
                          </sub>
                        </sin>
                        <mul>
                          <mul>
                            <time />
                            <pi />
                          </mul>
                          <time />
                        </mul>
                      </div>
                      <add>
                        <time />
                        <pi />
                      </add>
                    </add>
                  </sub>
                  <cos>
                    <sub>
                      <segment_id />
                      <time />
                    </sub>
                  </cos>
                </sub>
              </add>
            </sub>
          </sub>
        </sin>
      </horizontal>
      <vertical>
        <sin>
          <adf />
        </sin>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="7" fitness="89.80184227979213" generation="10" index="136" scene="corridor" terrain="rough" map_seed="2190923637330696839" trial_seeds="13837315234778330186">
    <genome version="2">
      <lrf orientation="139" range="112" threshold="156" />
      <horizontal>
        <sin>
          <sub>
            <sub>
              <time />
              <pi />
            </sub>
            <sub>
              <cos>
                <const value="0.6299028815123939" />
              </cos>
              <add>
                <div>
                  <sin>
                    <sin>
                      <mul>
                        <cos>
                          <segment_id />
                        </cos>
                        <div>
                          <time />
                          <time />
                        </div>
                      </mul>
                    </sin>
                  </sin>
                  <sub>
                    <sub>
                      <sin>
                        <sub>
                          <time />
                          <sub>
                            <add>
                              <time />
                              <const value="0.6299028815123939" />
                            </add>
                            <cos>
                              <div>
                                <sin>
                                  <pi />
                                </sin>
                                <mul>
                                  <segment_id />
                                  <pi />
                                </mul>
                              </div>
                            </cos>
                          </sub>
                        </sub>
                      </sin>
                      <div>
                        <segment_id />
                        <sin>
                          <sub>
                            <time />
                            <pi />
                          </sub>
                        </sin>
                      </div>
                    </sub>
                    <sub>
                      <div>
                        <segment_id />
                        <sin>
                          <sin>
                            <div>
                              <const value="0.5217497401831357" />
                              <time />
                            </div>
                          </sin>
                        </sin>
                      </div>
                      <div>
                        <const value="0.5217497401831357" />
                        <time />
                      </div>
                    </sub>
                  </sub>
                </div>
                <sub>
                  <sub>
                    <cos>
                      <const value="0.6299028815123939" />
                    </cos>
                    <add>
                      <div>
                        <sin>
                          <sub>
                            <mul>
                              <sin>
                                <div>
                                  <sub>
                                    <pi />
                                    <segment_id />
                                  </sub>
                                  <cos>
                                    <cos>
                                      <segment_id />
                                    </cos>
                                  </cos>
                                </div>
                              </sin>
                              <mul>
                                <segment_id />
                                <time />
                              </mul>
                            </mul>
                            <const value="1.936106521194348" />
                          </sub>
                        </sin>
                        <mul>
                          <mul>
                            <time />
                            <pi />
                          </mul>
                          <time />
                        </mul>
                      </div>
                      <add>
                        <time />
                        <pi />
                      </add>
                    </add>
                  </sub>
                  <cos>
                    <sub>
                      <segment_id />
                      <time />
                    </sub>
                  </cos>
                </sub>
              </add>
            </sub>
          </sub>
        </sin>
      </horizontal>
      <vertical>
        <sin>
          <adf />
        </sin>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="8" fitness="89.80184227979213" generation="10" index="172" scene="corridor" terrain="rough" map_seed="2190923637330696839" trial_seeds="13837315234778330186">
    <genome version="2">
      <lrf orientation="139" range="112" threshold="56" />
      <horizontal>
        <sin>
          <sub>
            <sub>
              <time />
              <pi />
            </sub>
            <sub>
              <cos>
                <const value="0.6299028815123939" />
              </cos>
              <add>
                <div>
                  <sin>
                    <sin>
                      <mul>
                        <cos>
                          <segment_id />
                        </cos>
                        <div>
                          <time />
                          <time />
                        </div>
                      </mul>
                    </sin>
                  </sin>
                  <sub>
                    <sub>
                      <sin>
                        <sub>
                          <time />
                          <sub>
                            <add>
                              <time />
                              <const value="0.6299028815123939" />
                            </add>
                            <cos>
                              <div>
                                <sin>
                                  <pi />
                                </sin>
                                <mul>
                                  <segment_id />
                                  <pi />
                                </mul>
                              </div>
                            </cos>
                          </sub>
                        </sub>
                      </sin>
                      <div>
                        <segment_id />
                        <sin>
                          <sub>
                            <time />
                            <pi />
                          </sub>
                        </sin>
                      </div>
                    </sub>
                    <sub>
                      <div>
                        <segment_id />
                        <sin>
                          <sin>
                            <div>
                              <const value="0.5217497401831357" />
                              <time />
                            </div>
                          </sin>
                        </sin>
                      </div>
                      <div>
                        <const value="0.5217497401831357" />
                        <time />
                      </div>
                    </sub>
                  </sub>
                </div>
                <sub>
                  <sub>
                    <cos>
                      <const value="0.6299028815123939" />
                    </cos>
                    <add>
                      <div>
                        <sin>
                          <sub>
                            <mul>
                              <sin>
                                <div>
                                  <sub>
                                    <pi />
                                    <segment_id />
                                  </sub>
                                  <cos>
                                    <cos>
                                      <segment_id />
                                    </cos>
                                  </cos>
                                </div>
                              </sin>
                              <mul>
                                <segment_id />
                                <time />
                              </mul>
                            </mul>
                            <const value="1.936106521194348" />
                          </sub>
                        </sin>
                        <mul>
                          <mul>
                            <time />
                            <pi />
                          </mul>
                          <time />
                        </mul>
                      </div>
                      <add>
                        <time />
                        <pi />
                      </add>
                    </add>
                  </sub>
                  <cos>
                    <sub>
                      <segment_id />
                      <time />
                    </sub>
                  </cos>
                </sub>
              </add>
            </sub>
          </sub>
        </sin>
      </horizontal>
      <vertical>
        <sin>
          <adf />
        </sin>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="9" fitness="82.28740433585483" generation="8" index="8" scene="corridor" terrain="rough" map_seed="6085748270775237407" trial_seeds="2829378546931998713">
    <genome version="2">
      <lrf orientation="124" range="201" threshold="62" />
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
          <sin>
            <lrf />
          </sin>
          <adf />
        </sub>
      </vertical>
    </genome>
  </entry>
</hall_of_fame>
