<?xml version="1.0" encoding="UTF-8"?>
<hall_of_fame version="1" size="10" aggregate="mean">
  <entry stage="2" rank="0" fitness="120" generation="50" index="19" scene="corridor" terrain="rough" map_seed="4918475144227318150" trial_seeds="3072897277696000552">
    <genome version="2">
      <lrf orientation="169" range="165" threshold="39" />
      <horizontal>
        <mul>
          <sin>
            <sub>
              <segment_id />
              <time />
            </sub>
          </sin>
          <sub>
            <mul>
              <sin>
                <sub>
                  <segment_id />
                  <time />
                </sub>
              </sin>
              <sin>
                <sin>
                  <sub>
                    <segment_id />
                    <time />
                  </sub>
                </sin>
              </sin>
            </mul>
            <sub>
              <sub>
                <div>
                  <pi />
                  <pi />
                </div>
                <sub>
                  <segment_id />
                  <time />
                </sub>
              </sub>
              <sub>
                <segment_id />
                <time />
              </sub>
            </sub>
          </sub>
        </mul>
      </horizontal>
      <vertical>
        <add>
          <cos>
            <mul>
              <add>
                <mul>
                  <adf />
                  <time />
                </mul>
                <cos>
                  <div>
                    <cos>
                      <cos>
                        <adf />
                      </cos>
                    </cos>
                    <mul>
                      <adf />
                      <time />
                    </mul>
                  </div>
                </cos>
              </add>
              <mul>
                <adf />
                <time />
              </mul>
            </mul>
          </cos>
          <mul>
            <adf />
            <time />
          </mul>
        </add>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="1" fitness="112.13591676437076" generation="28" index="147" scene="corridor" terrain="rough" map_seed="510775528296287287" trial_seeds="10726038344162244838">
    <genome version="2">
      <lrf orientation="72" range="219" threshold="39" />
      <horizontal>
        <mul>
          <sin>
            <sin>
              <sub>
                <segment_id />
                <time />
              </sub>
            </sin>
          </sin>
          <div>
            <time />
            <cos>
              <sin>
                <sub>
                  <segment_id />
                  <time />
                </sub>
              </sin>
            </cos>
          </div>
        </mul>
      </horizontal>
      <vertical>
        <add>
          <mul>
            <adf />
            <time />
          </mul>
          <cos>
            <lrf />
          </cos>
        </add>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="2" fitness="108.25070105520427" generation="50" index="67" scene="corridor" terrain="rough" map_seed="4918475144227318150" trial_seeds="3072897277696000552">
    <genome version="2">
      <lrf orientation="169" range="247" threshold="30" />
      <horizontal>
        <mul>
          <sin>
            <sub>
              <segment_id />
              <time />
            </sub>
          </sin>
          <sub>
            <mul>
              <sub>
                <segment_id />
                <time />
              </sub>
              <div>
                <sub>
                  <const value="0.34774638165377625" />
                  <pi />
                </sub>
                <sub>
                  <lrf />
                  <pi />
                </sub>
              </div>
            </mul>
            <sub>
              <sub>
                <div>
                  <pi />
                  <pi />
                </div>
                <sin>
                  <sub>
                    <segment_id />
                    <time />
                  </sub>
                </sin>
              </sub>
              <sub>
                <segment_id />
                <time />
              </sub>
            </sub>
          </sub>
        </mul>
      </horizontal>
      <vertical>
        <add>
          <mul>
            <adf />
            <time />
          </mul>
          <cos>
            <div>
              <lrf />
              <mul>
                <sub>
                  <add>
                    <cos>
                      <mul>
                        <const value="0.8177259349647292" />
                        <segment_id />
                      </mul>
                    </cos>
                    <mul>
                      <cos>
                        <mul>
                          <div>
                            <lrf />
                            <add>
                              <lrf />
                              <pi />
                            </add>
                          </div>
                          <sin>
                            <mul>
                              <adf />
                              <time />
                            </mul>
                          </sin>
                        </mul>
                      </cos>
                      <mul>
                        <adf />
                        <time />
                      </mul>
                    </mul>
                  </add>
                  <sin>
                    <add>
                      <mul>
                        <pi />
                        <adf />
                      </mul>
                      <cos>
                        <adf />
                      </cos>
                    </add>
                  </sin>
                </sub>
                <time />
              </mul>
            </div>
          </cos>
        </add>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="3" fitness="103.69357292668995" generation="44" index="124" scene="corridor" terrain="rough" map_seed="2700079953164282935" trial_seeds="7474210703912208059">
    <genome version="2">
      <lrf orientation="169" range="165" threshold="39" />
      <horizontal>
        <mul>
          <sin>
            <sub>
              <segment_id />
              <time />
            </sub>
          </sin>
          <sub>
            <sin>
              <sin>
                <sub>
                  <sub>
                    <segment_id />
                    <time />
                  </sub>
                  <time />
                </sub>
              </sin>
            </sin>
            <sub>
              <sub>
                <div>
                  <pi />
                  <pi />
                </div>
                <add>
                  <pi />
                  <segment_id />
                </add>
              </sub>
              <sub>
                <segment_id />
                <time />
              </sub>
            </sub>
          </sub>
        </mul>
      </horizontal>
      <vertical>
        <add>
          <add>
            <time />
            <sub>
              <mul>
                <pi />
                <pi />
              </mul>
              <mul>
                <adf />
                <time />
              </mul>
            </sub>
          </add>
          <sin>
            <cos>
              <mul>
                <adf />
                <time />
              </mul>
            </cos>
          </sin>
        </add>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="4" fitness="101.99394228308488" generation="44" index="149" scene="corridor" terrain="rough" map_seed="2700079953164282935" trial_seeds="7474210703912208059">
    <genome version="2">
      <lrf orientation="169" range="165" threshold="39" />
      <horizontal>
        <mul>
          <sin>
            <sub>
              <segment_id />
              <time />
            </sub>
          </sin>
          <sub>
            <sin>
              <sin>
                <sub>
                  <sub>
                    <segment_id />
                    <time />
                  </sub>
                  <time />
                </sub>
              </sin>
            </sin>
            <sub>
              <sub>
                <div>
                  <pi />
                  <pi />
                </div>
                <add>
                  <pi />
                  <segment_id />
                </add>
              </sub>
              <sub>
                <segment_id />
                <time />
              </sub>
            </sub>
          </sub>
        </mul>
      </horizontal>
      <vertical>
        <add>
          <mul>
            <sub>
              <const value="1.0068976513753345" />
              <adf />
            </sub>
            <time />
          </mul>
          <sin>
            <cos>
              <mul>
                <adf />
                <time />
              </mul>
            </cos>
          </sin>
        </add>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="5" fitness="97.35327016788452" generation="39" index="30" scene="corridor" terrain="rough" map_seed="3233916300280280206" trial_seeds="11004166641716780103">
    <genome version="2">
      <lrf orientation="169" range="165" threshold="85" />
      <horizontal>
        <mul>
          <sin>
            <sub>
              <segment_id />
              <time />
            </sub>
          </sin>
          <sub>
            <mul>
              <sin>
                <sub>
                  <segment_id />
                  <time />
                </sub>
              </sin>
              <div>
                <sub>
                  <const value="0.34774638165377625" />
                  <pi />
                </sub>
                <time />
              </div>
            </mul>
            <sub>
              <sub>
                <div>
                  <pi />
                  <pi />
                </div>
                <add>
                  <pi />
                  <segment_id />
                </add>
              </sub>
              <sub>
                <segment_id />
                <time />
              </sub>
            </sub>
          </sub>
        </mul>
      </horizontal>
      <vertical>
        <adf />
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="6" fitness="95.96349293462454" generation="48" index="53" scene="corridor" terrain="rough" map_seed="6826538551490661882" trial_seeds="9285402903058225341">
    <genome version="2">
      <lrf orientation="169" range="219" threshold="39" />
      <horizontal>
        <mul>
          <sin>
            <sub>
              <segment_id />
              <time />
            </sub>
          </sin>
          <sub>
            <mul>
              <sin>
                <sub>
                  <segment_id />
                  <time />
                </sub>
              </sin>
              <sin>
                <sin>
                  <sub>
                    <segment_id />
                    <time />
                  </sub>
                </sin>
              </sin>
            </mul>
            <sub>
              <sub>
                <div>
                  <pi />
                  <pi />
                </div>
                <sub>
                  <segment_id />
                  <time />
                </sub>
              </sub>
              <sub>
                <segment_id />
                <time />
              </sub>
            </sub>
          </sub>
        </mul>
      </horizontal>
      <vertical>
        <add>
          <mul>
            <adf />
            <time />
          </mul>
          <mul>
            <adf />
            <time />
          </mul>
        </add>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="7" fitness="95.96349293462454" generation="48" index="125" scene="corridor" terrain="rough" map_seed="6826538551490661882" trial_seeds="9285402903058225341">
    <genome version="2">
      <lrf orientation="169" range="247" threshold="39" />
      <horizontal>
        <mul>
          <sin>
            <sub>
              <segment_id />
              <time />
            </sub>
          </sin>
          <sub>
            <mul>
              <sin>
                <sub>
                  <segment_id />
                  <time />
                </sub>
              </sin>
              <sin>
                <sin>
                  <sub>
                    <segment_id />
                    <time />
                  </sub>
                </sin>
              </sin>
            </mul>
            <sub>
              <sub>
                <div>
                  <pi />
                  <pi />
                </div>
                <sub>
                  <segment_id />
                  <time />
                </sub>
              </sub>
              <sub>
                <segment_id />
                <time />
              </sub>
            </sub>
          </sub>
        </mul>
      </horizontal>
      <vertical>
        <add>
          <mul>
            <adf />
            <time />
          </mul>
          <mul>
            <adf />
            <time />
          </mul>
        </add>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="8" fitness="95.96349293462454" generation="48" index="165" scene="corridor" terrain="rough" map_seed="6826538551490661882" trial_seeds="9285402903058225341">
    <genome version="2">
      <lrf orientation="169" range="165" threshold="39" />
      <horizontal>
        <mul>
          <sin>
            <sub>
              <segment_id />
              <time />
            </sub>
          </sin>
          <sub>
            <mul>
              <sin>
                <sub>
                  <segment_id />
                  <time />
                </sub>
              </sin>
              <sin>
                <sin>
                  <sub>
                    <segment_id />
                    <time />
                  </sub>
                </sin>
              </sin>
            </mul>
            <sub>
              <sub>
                <div>
                  <pi />
                  <pi />
                </div>
                <sub>
                  <segment_id />
                  <time />
                </sub>
              </sub>
              <sub>
                <segment_id />
                <time />
              </sub>
            </sub>
          </sub>
        </mul>
      </horizontal>
      <vertical>
        <add>
          <mul>
            <adf />
            <time />
          </mul>
          <mul>
            <adf />
            <time />
          </mul>
        </add>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="9" fitness="95.44468381459667" generation="37" index="75" scene="corridor" terrain="rough" map_seed="4157433295943292669" trial_seeds="17693680544213089159">
    <genome version="2">
      <lrf orientation="169" range="165" threshold="117" />
      <horizontal>
        <mul>
          <sin>
            <sub>
              <segment_id />
              <time />
            </sub>
          </sin>
          <sub>
            <mul>
              <sin>
                <sub>
                  <segment_id />
                  <time />
                </sub>
              </sin>
              <div>
                <sub>
                  <const value="0.34774638165377625" />
                  <pi />
                </sub>
                <sub>
                  <lrf />
                  <pi />
                </sub>
              </div>
            </mul>
            <sub>
              <sub>
                <div>
                  <pi />
                  <pi />
                </div>
                <add>
                  <pi />
                  <segment_id />
                </add>
              </sub>
              <sub>
                <segment_id />
                <time />
              </sub>
            </sub>
          </sub>
        </mul>
      </horizontal>
      <vertical>
        <add>
          <mul>
            <adf />
            <time />
          </mul>
          <cos>
            <div>
              <lrf />
              <mul>
                <adf />
                <time />
              </mul>
            </div>
          </cos>
        </add>
      </vertical>
    </genome>
  </entry>
</hall_of_fame>
