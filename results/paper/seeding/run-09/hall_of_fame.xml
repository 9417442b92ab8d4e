<?xml version="1.0" encoding="UTF-8"?>
<hall_of_fame version="1" size="10" aggregate="mean">
  <entry stage="2" rank="0" fitness="120" generation="18" index="33" scene="corridor" terrain="rough" map_seed="1522613155839759123" trial_seeds="14159836157033563567">
    <genome version="2">
      <lrf orientation="123" range="44" threshold="169" />
      <horizontal>
        <mul>
          <add>
            <add>
              <add>
                <time />
                <add>
                  <pi />
                  <time />
                </add>
              </add>
              <add>
                <div>
                  <pi />
                  <mul>
                    <pi />
                    <time />
                  </mul>
                </div>
                <segment_id />
              </add>
            </add>
            <div>
              <add>
                <div>
                  <lrf />
                  <const value="1.0536315057051462" />
                </div>
                <time />
              </add>
              <add>
                <cos>
                  <sin>
                    <pi />
                  </sin>
                </cos>
                <div>
                  <add>
                    <lrf />
                    <pi />
                  </add>
                  <lrf />
                </div>
              </add>
            </div>
          </add>
          <sub>
            <div>
              <pi />
              <mul>
                <pi />
                <time />
              </mul>
            </div>
            <cos>
              <add>
                <segment_id />
                <time />
              </add>
            </cos>
          </sub>
        </mul>
      </horizontal>
      <vertical>
        <add>
          <sub>
            <sin>
              <const value="1.140512820091212" />
            </sin>
            <add>
              <sin>
                <const value="1.9214779572197362" />
              </sin>
              <adf />
            </add>
          </sub>
          <mul>
            <mul>
              <div>
                <const value="0.41301224198186515" />
                <segment_id />
              </div>
              <cos>
                <sub>
                  <const value="1.6133416409268935" />
                  <const value="0.6949605665262237" />
                </sub>
              </cos>
            </mul>
            <mul>
              <cos>
                <sin>
                  <pi />
                </sin>
              </cos>
              <sin>
                <mul>
                  <time />
                  <segment_id />
                </mul>
              </sin>
            </mul>
          </mul>
        </add>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="1" fitness="112.8999148477462" generation="16" index="117" scene="corridor" terrain="rough" map_seed="1138015981157816539" trial_seeds="9691414933337122542">
    <genome version="2">
      <lrf orientation="123" range="44" threshold="8" />
      <horizontal>
        <mul>
          <add>
            <add>
              <mul>
                <pi />
                <time />
              </mul>
              <cos>
                <add>
                  <const value="1.8011350851691954" />
                  <lrf />
                </add>
              </cos>
            </add>
            <div>
              <cos>
                <pi />
              </cos>
              <cos>
                <const value="0.8013237754656153" />
              </cos>
            </div>
          </add>
          <mul>
            <add>
              <add>
                <add>
                  <time />
                  <add>
                    <const value="1.2945939166713716" />
                    <cos>
                      <time />
                    </cos>
                  </add>
                </add>
                <sub>
                  <sin>
                    <time />
                  </sin>
                  <cos>
                    <add>
                      <pi />
                      <time />
                    </add>
                  </cos>
                </sub>
              </add>
              <div>
                <const value="0.8411007903657961" />
                <const value="0.3566657228727421" />
              </div>
            </add>
            <sub>
              <div>
                <pi />
                <mul>
                  <pi />
                  <time />
                </mul>
              </div>
              <cos>
                <add>
                  <segment_id />
                  <time />
                </add>
              </cos>
            </sub>
          </mul>
        </mul>
      </horizontal>
      <vertical>
        <add>
          <cos>
            <div>
              <time />
              <lrf />
            </div>
          </cos>
          <sub>
            <sin>
              <const value="1.140512820091212" />
            </sin>
            <add>
              <segment_id />
              <adf />
            </add>
          </sub>
        </add>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="2" fitness="109.65212285498171" generation="0" index="1" scene="corridor" terrain="smooth" map_seed="1" trial_seeds="5232437090636931737">
    <genome version="2">
      <lrf orientation="123" range="44" threshold="248" />
      <horizontal>
        <mul>
          <add>
            <add>
              <add>
                <time />
                <add>
                  <pi />
                  <time />
                </add>
              </add>
              <add>
                <sub>
                  <time />
                  <pi />
                </sub>
                <segment_id />
              </add>
            </add>
            <div>
              <cos>
                <pi />
              </cos>
              <add>
                <pi />
                <time />
              </add>
            </div>
          </add>
          <sub>
            <div>
              <pi />
              <mul>
                <pi />
                <time />
              </mul>
            </div>
            <cos>
              <add>
                <segment_id />
                <time />
              </add>
            </cos>
          </sub>
        </mul>
      </horizontal>
      <vertical>
        <sub>
          <mul>
            <const value="1.140512820091212" />
            <cos>
              <div>
                <time />
                <pi />
              </div>
            </cos>
          </mul>
          <add>
            <segment_id />
            <mul>
              <segment_id />
              <adf />
            </mul>
          </add>
        </sub>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="3" fitness="106.77375279811258" generation="18" index="156" scene="corridor" terrain="rough" map_seed="1522613155839759123" trial_seeds="14159836157033563567">
    <genome version="2">
      <lrf orientation="123" range="202" threshold="148" />
      <horizontal>
        <mul>
          <add>
            <add>
              <sub>
                <mul>
                  <const value="0.0965059298298585" />
                  <time />
                </mul>
                <sub>
                  <pi />
                  <time />
                </sub>
              </sub>
              <sub>
                <sub>
                  <div>
                    <pi />
                    <mul>
                      <pi />
                      <sub>
                        <mul>
                          <const value="0.0965059298298585" />
                          <time />
                        </mul>
                        <sub>
                          <pi />
                          <time />
                        </sub>
                      </sub>
                    </mul>
                  </div>
                  <cos>
                    <add>
                      <segment_id />
                      <time />
                    </add>
                  </cos>
                </sub>
                <cos>
                  <div>
                    <const value="0.8411007903657961" />
                    <const value="0.3566657228727421" />
                  </div>
                </cos>
              </sub>
            </add>
            <div>
              <cos>
                <pi />
              </cos>
              <add>
                <pi />
                <time />
              </add>
            </div>
          </add>
          <sub>
            <div>
              <pi />
              <mul>
                <pi />
                <time />
              </mul>
            </div>
            <cos>
              <add>
                <segment_id />
                <time />
              </add>
            </cos>
          </sub>
        </mul>
      </horizontal>
      <vertical>
        <add>
          <sub>
            <sub>
              <mul>
                <const value="1.381080503489661" />
                <segment_id />
              </mul>
              <mul>
                <segment_id />
                <div>
                  <const value="1.3556151135910368" />
                  <lrf />
                </div>
              </mul>
            </sub>
            <add>
              <sin>
                <const value="1.9214779572197362" />
              </sin>
              <adf />
            </add>
          </sub>
          <div>
            <const value="0.41301224198186515" />
            <segment_id />
          </div>
        </add>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="4" fitness="106.19644262260205" generation="12" index="118" scene="corridor" terrain="rough" map_seed="3363569608034027279" trial_seeds="11882002433239512218">
    <genome version="2">
      <lrf orientation="123" range="44" threshold="8" />
      <horizontal>
        <mul>
          <add>
            <add>
              <mul>
                <pi />
                <time />
              </mul>
              <cos>
                <add>
                  <const value="1.8011350851691954" />
                  <lrf />
                </add>
              </cos>
            </add>
            <div>
              <cos>
                <pi />
              </cos>
              <cos>
                <const value="0.8013237754656153" />
              </cos>
            </div>
          </add>
          <sub>
            <div>
              <pi />
              <mul>
                <pi />
                <time />
              </mul>
            </div>
            <cos>
              <add>
                <segment_id />
                <time />
              </add>
            </cos>
          </sub>
        </mul>
      </horizontal>
      <vertical>
        <add>
          <sub>
            <cos>
              <time />
            </cos>
            <add>
              <sin>
                <segment_id />
              </sin>
              <adf />
            </add>
          </sub>
          <div>
            <const value="0.41301224198186515" />
            <segment_id />
          </div>
        </add>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="5" fitness="105.09673944188881" generation="3" index="155" scene="corridor" terrain="rough" map_seed="894053205456963299" trial_seeds="13166797150219384077">
    <genome version="2">
      <lrf orientation="123" range="6" threshold="198" />
      <horizontal>
        <mul>
          <add>
            <add>
              <mul>
                <pi />
                <time />
              </mul>
              <sub>
                <sin>
                  <time />
                </sin>
                <cos>
                  <div>
                    <const value="0.8411007903657961" />
                    <const value="0.3566657228727421" />
                  </div>
                </cos>
              </sub>
            </add>
            <div>
              <cos>
                <pi />
              </cos>
              <add>
                <pi />
                <time />
              </add>
            </div>
          </add>
          <sub>
            <div>
              <pi />
              <mul>
                <pi />
                <time />
              </mul>
            </div>
            <cos>
              <add>
                <segment_id />
                <time />
              </add>
            </cos>
          </sub>
        </mul>
      </horizontal>
      <vertical>
        <adf />
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="6" fitness="102.80726479967767" generation="10" index="159" scene="corridor" terrain="rough" map_seed="4503319348860954543" trial_seeds="15122981593328948726">
    <genome version="2">
      <lrf orientation="123" range="157" threshold="162" />
      <horizontal>
        <mul>
          <add>
            <add>
              <segment_id />
              <add>
                <sub>
                  <time />
                  <pi />
                </sub>
                <segment_id />
              </add>
            </add>
            <div>
              <add>
                <div>
                  <lrf />
                  <const value="1.0536315057051462" />
                </div>
                <time />
              </add>
              <add>
                <pi />
                <time />
              </add>
            </div>
          </add>
          <sub>
            <div>
              <pi />
              <mul>
                <add>
                  <add>
                    <segment_id />
                    <add>
                      <sub>
                        <time />
                        <pi />
                      </sub>
                      <segment_id />
                    </add>
                  </add>
                  <div>
                    <add>
                      <div>
                        <lrf />
                        <const value="1.0536315057051462" />
                      </div>
                      <time />
                    </add>
                    <add>
                      <pi />
                      <time />
                    </add>
                  </div>
                </add>
                <sub>
                  <div>
                    <pi />
                    <mul>
                      <pi />
                      <time />
                    </mul>
                  </div>
                  <cos>
                    <add>
                      <segment_id />
                      <time />
                    </add>
                  </cos>
                </sub>
              </mul>
            </div>
            <cos>
              <add>
                <segment_id />
                <time />
              </add>
            </cos>
          </sub>
        </mul>
      </horizontal>
      <vertical>
        <add>
          <sub>
            <sub>
              <cos>
                <segment_id />
              </cos>
              <mul>
                <pi />
                <pi />
              </mul>
            </sub>
            <add>
              <div>
                <const value="0.41301224198186515" />
                <segment_id />
              </div>
              <adf />
            </add>
          </sub>
          <div>
            <const value="0.41301224198186515" />
            <segment_id />
          </div>
        </add>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="7" fitness="102.72129642411198" generation="17" index="48" scene="corridor" terrain="rough" map_seed="1811898627946504845" trial_seeds="9349261801541738280">
    <genome version="2">
      <lrf orientation="123" range="165" threshold="8" />
      <horizontal>
        <mul>
          <add>
            <add>
              <add>
                <time />
                <sub>
                  <time />
                  <segment_id />
                </sub>
              </add>
              <add>
                <sub>
                  <time />
                  <pi />
                </sub>
                <segment_id />
              </add>
            </add>
            <div>
              <add>
                <sub>
                  <time />
                  <pi />
                </sub>
                <segment_id />
              </add>
              <add>
                <pi />
                <time />
              </add>
            </div>
          </add>
          <sub>
            <div>
              <pi />
              <mul>
                <pi />
                <time />
              </mul>
            </div>
            <cos>
              <add>
                <segment_id />
                <time />
              </add>
            </cos>
          </sub>
        </mul>
      </horizontal>
      <vertical>
        <sub>
          <mul>
            <pi />
            <lrf />
          </mul>
          <add>
            <segment_id />
            <mul>
              <sub>
                <cos>
                  <div>
                    <sin>
                      <time />
                    </sin>
                    <div>
                      <sub>
                        <div>
                          <sin>
                            <lrf />
                          </sin>
                          <sin>
                            <pi />
                          </sin>
                        </div>
                        <sub>
                          <cos>
                            <pi />
                          </cos>
                          <div>
                            <lrf />
                            <const value="1.2465018290828074" />
                          </div>
                        </sub>
                      </sub>
                      <const value="0.2736605877215914" />
                    </div>
                  </div>
                </cos>
                <sub>
                  <div>
                    <sin>
                      <lrf />
                    </sin>
                    <sin>
                      <pi />
                    </sin>
                  </div>
                  <sub>
                    <cos>
                      <pi />
                    </cos>
                    <div>
                      <lrf />
                      <const value="1.2465018290828074" />
                    </div>
                  </sub>
                </sub>
              </sub>
              <adf />
            </mul>
          </add>
        </sub>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="8" fitness="102.24290106086157" generation="11" index="178" scene="corridor" terrain="rough" map_seed="3745119338475233345" trial_seeds="14870957939726804092">
    <genome version="2">
      <lrf orientation="123" range="202" threshold="159" />
      <horizontal>
        <mul>
          <add>
            <add>
              <add>
                <time />
                <add>
                  <segment_id />
                  <time />
                </add>
              </add>
              <add>
                <sub>
                  <time />
                  <pi />
                </sub>
                <segment_id />
              </add>
            </add>
            <div>
              <add>
                <div>
                  <lrf />
                  <const value="1.0536315057051462" />
                </div>
                <time />
              </add>
              <add>
                <pi />
                <time />
              </add>
            </div>
          </add>
          <sub>
            <div>
              <pi />
              <mul>
                <pi />
                <time />
              </mul>
            </div>
            <cos>
              <add>
                <segment_id />
                <time />
              </add>
            </cos>
          </sub>
        </mul>
      </horizontal>
      <vertical>
        <add>
          <sub>
            <sub>
              <cos>
                <segment_id />
              </cos>
              <mul>
                <pi />
                <pi />
              </mul>
            </sub>
            <add>
              <sin>
                <const value="1.9214779572197362" />
              </sin>
              <adf />
            </add>
          </sub>
          <div>
            <const value="0.41301224198186515" />
            <segment_id />
          </div>
        </add>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="9" fitness="99.81204114207888" generation="16" index="64" scene="corridor" terrain="rough" map_seed="1138015981157816539" trial_seeds="9691414933337122542">
    <genome version="2">
      <lrf orientation="123" range="44" threshold="248" />
      <horizontal>
        <mul>
          <add>
            <add>
              <add>
                <time />
                <sub>
                  <time />
                  <segment_id />
                </sub>
              </add>
              <add>
                <add>
                  <div>
                    <lrf />
                    <const value="1.0536315057051462" />
                  </div>
                  <time />
                </add>
                <segment_id />
              </add>
            </add>
            <div>
              <add>
                <sub>
                  <time />
                  <pi />
                </sub>
                <segment_id />
              </add>
              <add>
                <pi />
                <div>
                  <pi />
                  <mul>
                    <pi />
                    <time />
                  </mul>
                </div>
              </add>
            </div>
          </add>
          <sub>
            <div>
              <pi />
              <mul>
                <pi />
                <time />
              </mul>
            </div>
            <cos>
              <add>
                <segment_id />
                <time />
              </add>
            </cos>
          </sub>
        </mul>
      </horizontal>
      <vertical>
        <sub>
          <mul>
            <pi />
            <lrf />
          </mul>
          <add>
            <segment_id />
            <mul>
              <sub>
                <cos>
                  <div>
                    <sin>
                      <time />
                    </sin>
                    <div>
                      <add>
                        <add>
                          <const value="1.967949621965668" />
                          <time />
                        </add>
                        <adf />
                      </add>
                      <const value="0.2736605877215914" />
                    </div>
                  </div>
                </cos>
                <sub>
                  <div>
                    <sin>
                      <lrf />
                    </sin>
                    <sin>
                      <pi />
                    </sin>
                  </div>
                  <sub>
                    <cos>
                      <pi />
                    </cos>
                    <div>
                      <lrf />
                      <const value="1.2465018290828074" />
                    </div>
                  </sub>
                </sub>
              </sub>
              <adf />
            </mul>
          </add>
        </sub>
      </vertical>
    </genome>
  </entry>
</hall_of_fame>
