<?xml version="1.0" encoding="UTF-8"?>
<hall_of_fame version="1" size="10" aggregate="mean">
  <entry stage="2" rank="0" fitness="108.00843104183295" generation="17" index="40" scene="corridor" terrain="rough" map_seed="2443990558155658490" trial_seeds="8911255838608013800">
    <genome version="2">
      <lrf orientation="89" range="10" threshold="164" />
      <horizontal>
        <div>
          <sin>
            <time />
          </sin>
          <sub>
            <sin>
              <sin>
                <const value="0.6571425456583861" />
              </sin>
            </sin>
            <div>
              <sin>
                <segment_id />
              </sin>
              <cos>
                <const value="1.598750241797609" />
              </cos>
            </div>
          </sub>
        </div>
      </horizontal>
      <vertical>
        <cos>
          <sub>
            <add>
              <add>
                <time />
                <segment_id />
              </add>
              <cos>
                <const value="0.9026762387436846" />
              </cos>
            </add>
            <cos>
              <cos>
                <sub>
                  <add>
                    <add>
                      <time />
                      <segment_id />
                    </add>
                    <cos>
                      <const value="0.9026762387436846" />
                    </cos>
                  </add>
                  <cos>
                    <cos>
                      <sub>
                        <add>
                          <add>
                            <time />
                            <segment_id />
                          </add>
                          <cos>
                            <const value="0.9026762387436846" />
                          </cos>
                        </add>
                        <cos>
                          <cos>
                            <sub>
                              <add>
                                <add>
                                  <time />
                                  <time />
                                </add>
                                <cos>
                                  <const value="0.9026762387436846" />
                                </cos>
                              </add>
                              <cos>
                                <sin>
                                  <pi />
                                </sin>
                              </cos>
                            </sub>
                          </cos>
                        </cos>
                      </sub>
                    </cos>
                  </cos>
                </sub>
              </cos>
            </cos>
          </sub>
        </cos>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="1" fitness="108.00843104183295" generation="17" index="44" scene="corridor" terrain="rough" map_seed="2443990558155658490" trial_seeds="8911255838608013800">
    <genome version="2">
      <lrf orientation="89" range="10" threshold="28" />
      <horizontal>
        <div>
          <sin>
            <time />
          </sin>
          <sub>
            <sin>
              <sin>
                <const value="0.6571425456583861" />
              </sin>
            </sin>
            <div>
              <sin>
                <segment_id />
              </sin>
              <cos>
                <const value="1.598750241797609" />
              </cos>
            </div>
          </sub>
        </div>
      </horizontal>
      <vertical>
        <cos>
          <sub>
            <add>
              <add>
                <time />
                <segment_id />
              </add>
              <cos>
                <const value="0.9026762387436846" />
              </cos>
            </add>
            <cos>
              <cos>
                <sub>
                  <add>
                    <add>
                      <time />
                      <segment_id />
                    </add>
                    <cos>
                      <const value="0.9026762387436846" />
                    </cos>
                  </add>
                  <cos>
                    <cos>
                      <sub>
                        <add>
                          <add>
                            <time />
                            <segment_id />
                          </add>
                          <cos>
                            <const value="0.9026762387436846" />
                          </cos>
                        </add>
                        <cos>
                          <cos>
                            <sub>
                              <add>
                                <add>
                                  <time />
                                  <time />
                                </add>
                                <cos>
                                  <const value="0.9026762387436846" />
                                </cos>
                              </add>
                              <cos>
                                <sin>
                                  <pi />
                                </sin>
                              </cos>
                            </sub>
                          </cos>
                        </cos>
                      </sub>
                    </cos>
                  </cos>
                </sub>
              </cos>
            </cos>
          </sub>
        </cos>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="2" fitness="97.22323821987924" generation="10" index="1" scene="corridor" terrain="rough" map_seed="712923820138941232" trial_seeds="14070685512574246168">
    <genome version="2">
      <lrf orientation="89" range="10" threshold="56" />
      <horizontal>
        <div>
          <sin>
            <sin>
              <segment_id />
            </sin>
          </sin>
          <sub>
            <sin>
              <div>
                <cos>
                  <const value="1.598750241797609" />
                </cos>
                <cos>
                  <const value="1.598750241797609" />
                </cos>
              </div>
            </sin>
            <div>
              <sin>
                <div>
                  <sin>
                    <const value="0.6571425456583861" />
                  </sin>
                  <cos>
                    <const value="1.598750241797609" />
                  </cos>
                </div>
              </sin>
              <cos>
                <const value="1.598750241797609" />
              </cos>
            </div>
          </sub>
        </div>
      </horizontal>
      <vertical>
        <cos>
          <sub>
            <add>
              <add>
                <time />
                <segment_id />
              </add>
              <cos>
                <const value="0.9026762387436846" />
              </cos>
            </add>
            <cos>
              <cos>
                <sub>
                  <add>
                    <add>
                      <time />
                      <segment_id />
                    </add>
                    <cos>
                      <const value="0.9026762387436846" />
                    </cos>
                  </add>
                  <add>
                    <time />
                    <segment_id />
                  </add>
                </sub>
              </cos>
            </cos>
          </sub>
        </cos>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="3" fitness="97.22323821987924" generation="10" index="39" scene="corridor" terrain="rough" map_seed="712923820138941232" trial_seeds="14070685512574246168">
    <genome version="2">
      <lrf orientation="89" range="67" threshold="28" />
      <horizontal>
        <div>
          <sin>
            <sin>
              <segment_id />
            </sin>
          </sin>
          <sub>
            <sin>
              <div>
                <cos>
                  <const value="1.598750241797609" />
                </cos>
                <cos>
                  <const value="1.598750241797609" />
                </cos>
              </div>
            </sin>
            <div>
              <sin>
                <div>
                  <sin>
                    <const value="0.6571425456583861" />
                  </sin>
                  <cos>
                    <const value="1.598750241797609" />
                  </cos>
                </div>
              </sin>
              <cos>
                <const value="1.598750241797609" />
              </cos>
            </div>
          </sub>
        </div>
      </horizontal>
      <vertical>
        <cos>
          <sub>
            <add>
              <add>
                <time />
                <segment_id />
              </add>
              <cos>
                <const value="0.9026762387436846" />
              </cos>
            </add>
            <cos>
              <cos>
                <sub>
                  <add>
                    <add>
                      <time />
                      <segment_id />
                    </add>
                    <cos>
                      <const value="0.9026762387436846" />
                    </cos>
                  </add>
                  <add>
                    <time />
                    <segment_id />
                  </add>
                </sub>
              </cos>
            </cos>
          </sub>
        </cos>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="4" fitness="86.3781407418841" generation="14" index="26" scene="corridor" terrain="rough" map_seed="3938698823813157980" trial_seeds="10169194000740653419">
    <genome version="2">
      <lrf orientation="89" range="67" threshold="56" />
      <horizontal>
        <div>
          <sin>
            <sin>
              <segment_id />
            </sin>
          </sin>
          <sub>
            <sin>
              <div>
                <cos>
                  <const value="1.598750241797609" />
                </cos>
                <cos>
                  <const value="1.598750241797609" />
                </cos>
              </div>
            </sin>
            <div>
              <sin>
                <div>
                  <sin>
                    <const value="0.6571425456583861" />
                  </sin>
                  <cos>
                    <const value="1.598750241797609" />
                  </cos>
                </div>
              </sin>
              <cos>
                <const value="1.598750241797609" />
              </cos>
            </div>
          </sub>
        </div>
      </horizontal>
      <vertical>
        <cos>
          <sub>
            <add>
              <add>
                <time />
                <segment_id />
              </add>
              <cos>
                <const value="0.9026762387436846" />
              </cos>
            </add>
            <cos>
              <cos>
                <cos>
                  <sub>
                    <add>
                      <cos>
                        <sin>
                          <pi />
                        </sin>
                      </cos>
                      <cos>
                        <const value="0.9026762387436846" />
                      </cos>
                    </add>
                    <cos>
                      <sin>
                        <add>
                          <time />
                          <segment_id />
                        </add>
                      </sin>
                    </cos>
                  </sub>
                </cos>
              </cos>
            </cos>
          </sub>
        </cos>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="5" fitness="86.3781407418841" generation="14" index="41" scene="corridor" terrain="rough" map_seed="3938698823813157980" trial_seeds="10169194000740653419">
    <genome version="2">
      <lrf orientation="89" range="67" threshold="28" />
      <horizontal>
        <div>
          <sin>
            <sin>
              <segment_id />
            </sin>
          </sin>
          <sub>
            <sin>
              <div>
                <cos>
                  <const value="1.598750241797609" />
                </cos>
                <cos>
                  <const value="1.598750241797609" />
                </cos>
              </div>
            </sin>
            <div>
              <sin>
                <div>
                  <sin>
                    <const value="0.6571425456583861" />
                  </sin>
                  <cos>
                    <const value="1.598750241797609" />
                  </cos>
                </div>
              </sin>
              <cos>
                <const value="1.598750241797609" />
              </cos>
            </div>
          </sub>
        </div>
      </horizontal>
      <vertical>
        <cos>
          <sub>
            <add>
              <add>
                <time />
                <segment_id />
              </add>
              <cos>
                <const value="0.9026762387436846" />
              </cos>
            </add>
            <cos>
              <cos>
                <cos>
                  <sub>
                    <add>
                      <cos>
                        <sin>
                          <pi />
                        </sin>
                      </cos>
                      <cos>
                        <const value="0.9026762387436846" />
                      </cos>
                    </add>
                    <cos>
                      <sin>
                        <add>
                          <time />
                          <segment_id />
                        </add>
                      </sin>
                    </cos>
                  </sub>
                </cos>
              </cos>
            </cos>
          </sub>
        </cos>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="6" fitness="85.79518643743891" generation="12" index="0" scene="corridor" terrain="rough" map_seed="8547861217734472280" trial_seeds="10914586705260423786">
    <genome version="2">
      <lrf orientation="89" range="67" threshold="28" />
      <horizontal>
        <div>
          <sin>
            <sin>
              <segment_id />
            </sin>
          </sin>
          <sub>
            <sin>
              <div>
                <cos>
                  <const value="1.598750241797609" />
                </cos>
                <cos>
                  <const value="1.598750241797609" />
                </cos>
              </div>
            </sin>
            <div>
              <sin>
                <div>
                  <sin>
                    <const value="0.6571425456583861" />
                  </sin>
                  <cos>
                    <const value="1.598750241797609" />
                  </cos>
                </div>
              </sin>
              <cos>
                <const value="1.598750241797609" />
              </cos>
            </div>
          </sub>
        </div>
      </horizontal>
      <vertical>
        <cos>
          <sub>
            <add>
              <add>
                <time />
                <segment_id />
              </add>
              <cos>
                <const value="0.9026762387436846" />
              </cos>
            </add>
            <cos>
              <cos>
                <cos>
                  <sub>
                    <add>
                      <add>
                        <time />
                        <time />
                      </add>
                      <cos>
                        <const value="0.9026762387436846" />
                      </cos>
                    </add>
                    <cos>
                      <sin>
                        <add>
                          <time />
                          <segment_id />
                        </add>
                      </sin>
                    </cos>
                  </sub>
                </cos>
              </cos>
            </cos>
          </sub>
        </cos>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="7" fitness="85.79518643743891" generation="12" index="7" scene="corridor" terrain="rough" map_seed="8547861217734472280" trial_seeds="10914586705260423786">
    <genome version="2">
      <lrf orientation="89" range="67" threshold="164" />
      <horizontal>
        <div>
          <sin>
            <sin>
              <segment_id />
            </sin>
          </sin>
          <sub>
            <sin>
              <div>
                <cos>
                  <const value="1.598750241797609" />
                </cos>
                <cos>
                  <const value="1.598750241797609" />
                </cos>
              </div>
            </sin>
            <div>
              <sin>
                <div>
                  <sin>
                    <const value="0.6571425456583861" />
                  </sin>
                  <cos>
                    <const value="1.598750241797609" />
                  </cos>
                </div>
              </sin>
              <cos>
                <const value="1.598750241797609" />
              </cos>
            </div>
          </sub>
        </div>
      </horizontal>
      <vertical>
        <cos>
          <sub>
            <add>
              <add>
                <time />
                <segment_id />
              </add>
              <cos>
                <const value="0.9026762387436846" />
              </cos>
            </add>
            <cos>
              <cos>
                <cos>
                  <sub>
                    <add>
                      <add>
                        <time />
                        <time />
                      </add>
                      <cos>
                        <const value="0.9026762387436846" />
                      </cos>
                    </add>
                    <cos>
                      <sin>
                        <add>
                          <time />
                          <segment_id />
                        </add>
                      </sin>
                    </cos>
                  </sub>
                </cos>
              </cos>
            </cos>
          </sub>
        </cos>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="8" fitness="85.79518643743891" generation="12" index="39" scene="corridor" terrain="rough" map_seed="8547861217734472280" trial_seeds="10914586705260423786">
    <genome version="2">
      <lrf orientation="89" range="67" threshold="56" />
      <horizontal>
        <div>
          <sin>
            <sin>
              <segment_id />
            </sin>
          </sin>
          <sub>
            <sin>
              <div>
                <cos>
                  <const value="1.598750241797609" />
                </cos>
                <cos>
                  <const value="1.598750241797609" />
                </cos>
              </div>
            </sin>
            <div>
              <sin>
                <div>
                  <sin>
                    <const value="0.6571425456583861" />
                  </sin>
                  <cos>
                    <const value="1.598750241797609" />
                  </cos>
                </div>
              </sin>
              <cos>
                <const value="1.598750241797609" />
              </cos>
            </div>
          </sub>
        </div>
      </horizontal>
      <vertical>
        <cos>
          <sub>
            <add>
              <add>
                <time />
                <segment_id />
              </add>
              <cos>
                <const value="0.9026762387436846" />
              </cos>
            </add>
            <cos>
              <cos>
                <cos>
                  <sub>
                    <add>
                      <add>
                        <time />
                        <time />
                      </add>
                      <cos>
                        <const value="0.9026762387436846" />
                      </cos>
                    </add>
                    <cos>
                      <sin>
                        <add>
                          <time />
                          <segment_id />
                        </add>
                      </sin>
                    </cos>
                  </sub>
                </cos>
              </cos>
            </cos>
          </sub>
        </cos>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="9" fitness="83.35606783247609" generation="13" index="30" scene="corridor" terrain="rough" map_seed="5479299164822671388" trial_seeds="6651031778109468433">
    <genome version="2">
      <lrf orientation="89" range="10" threshold="56" />
      <horizontal>
        <div>
          <sin>
            <time />
          </sin>
          <sub>
            <sin>
              <div>
                <sin>
                  <const value="0.6571425456583861" />
                </sin>
                <sin>
                  <const value="0.6571425456583861" />
                </sin>
              </div>
            </sin>
            <div>
              <sin>
                <segment_id />
              </sin>
              <cos>
                <const value="1.598750241797609" />
              </cos>
            </div>
          </sub>
        </div>
      </horizontal>
      <vertical>
        <cos>
          <sub>
            <add>
              <add>
                <time />
                <segment_id />
              </add>
              <cos>
                <const value="0.9026762387436846" />
              </cos>
            </add>
            <cos>
              <cos>
                <sub>
                  <add>
                    <add>
                      <time />
                      <segment_id />
                    </add>
                    <add>
                      <time />
                      <time />
                    </add>
                  </add>
                  <cos>
                    <cos>
                      <sub>
                        <add>
                          <add>
                            <time />
                            <time />
                          </add>
                          <cos>
                            <const value="0.9026762387436846" />
                          </cos>
                        </add>
                        <cos>
                          <sin>
                            <pi />
                          </sin>
                        </cos>
                      </sub>
                    </cos>
                  </cos>
                </sub>
              </cos>
            </cos>
          </sub>
        </cos>
      </vertical>
    </genome>
  </entry>
</hall_of_fame>
