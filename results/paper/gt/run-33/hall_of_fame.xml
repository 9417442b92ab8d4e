<?xml version="1.0" encoding="UTF-8"?>
<hall_of_fame version="1" size="10" aggregate="mean">
  <entry stage="2" rank="0" fitness="120" generation="11" index="142" scene="corridor" terrain="rough" map_seed="5810196383021567385" trial_seeds="16695585765125913137">
    <genome version="2">
      <lrf orientation="210" range="39" threshold="241" />
      <horizontal>
        <add>
          <sin>
            <cos>
              <add>
                <segment_id />
                <time />
              </add>
            </cos>
          </sin>
          <mul>
            <lrf />
            <mul>
              <sub>
                <lrf />
                <segment_id />
              </sub>
              <cos>
                <sin>
                  <sub>
                    <lrf />
                    <segment_id />
                  </sub>
                </sin>
              </cos>
            </mul>
          </mul>
        </add>
      </horizontal>
      <vertical>
        <sub>
          <adf />
          <mul>
            <lrf />
            <adf />
          </mul>
        </sub>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="1" fitness="103.26454394964837" generation="7" index="150" scene="corridor" terrain="rough" map_seed="3435726968486283054" trial_seeds="11033434240103644543">
    <genome version="2">
      <lrf orientation="66" range="60" threshold="241" />
      <horizontal>
        <add>
          <sin>
            <cos>
              <add>
                <segment_id />
                <time />
              </add>
            </cos>
          </sin>
          <mul>
            <lrf />
            <add>
              <sin>
                <sub>
                  <sub>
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
                  </sub>
                  <sin>
                    <pi />
                  </sin>
                </sub>
              </sin>
              <sin>
                <sub>
                  <lrf />
                  <pi />
                </sub>
              </sin>
            </add>
          </mul>
        </add>
      </horizontal>
      <vertical>
        <add>
          <adf />
          <mul>
            <lrf />
            <adf />
          </mul>
        </add>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="2" fitness="102.05857099915201" generation="9" index="8" scene="corridor" terrain="rough" map_seed="4090594702109236896" trial_seeds="8558061040210699849">
    <genome version="2">
      <lrf orientation="17" range="13" threshold="236" />
      <horizontal>
        <sub>
          <sin>
            <cos>
              <add>
                <segment_id />
                <time />
              </add>
            </cos>
          </sin>
          <mul>
            <lrf />
            <div>
              <cos>
                <pi />
              </cos>
              <mul>
                <lrf />
                <add>
                  <add>
                    <time />
                    <lrf />
                  </add>
                  <cos>
                    <sin>
                      <sub>
                        <sub>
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
                        </sub>
                        <sin>
                          <pi />
                        </sin>
                      </sub>
                    </sin>
                  </cos>
                </add>
              </mul>
            </div>
          </mul>
        </sub>
      </horizontal>
      <vertical>
        <add>
          <adf />
          <mul>
            <lrf />
            <sub>
              <segment_id />
              <sub>
                <adf />
                <pi />
              </sub>
            </sub>
          </mul>
        </add>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="3" fitness="101.71469280717156" generation="10" index="187" scene="corridor" terrain="rough" map_seed="3946599490096615425" trial_seeds="8854770946075012395">
    <genome version="2">
      <lrf orientation="66" range="13" threshold="236" />
      <horizontal>
        <add>
          <sin>
            <cos>
              <add>
                <segment_id />
                <time />
              </add>
            </cos>
          </sin>
          <mul>
            <lrf />
            <add>
              <add>
                <time />
                <lrf />
              </add>
              <cos>
                <add>
                  <segment_id />
                  <time />
                </add>
              </cos>
            </add>
          </mul>
        </add>
      </horizontal>
      <vertical>
        <add>
          <adf />
          <mul>
            <lrf />
            <mul>
              <lrf />
              <add>
                <time />
                <lrf />
              </add>
            </mul>
          </mul>
        </add>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="4" fitness="91.87640683357692" generation="0" index="166" scene="corridor" terrain="smooth" map_seed="1" trial_seeds="12550218111169365066">
    <genome version="2">
      <lrf orientation="225" range="8" threshold="6" />
      <horizontal>
        <add>
          <sin>
            <cos>
              <add>
                <segment_id />
                <time />
              </add>
            </cos>
          </sin>
          <mul>
            <lrf />
            <add>
              <add>
                <time />
                <pi />
              </add>
              <cos>
                <sin>
                  <div>
                    <pi />
                    <segment_id />
                  </div>
                </sin>
              </cos>
            </add>
          </mul>
        </add>
      </horizontal>
      <vertical>
        <sub>
          <adf />
          <mul>
            <lrf />
            <add>
              <sub>
                <lrf />
                <time />
              </sub>
              <lrf />
            </add>
          </mul>
        </sub>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="5" fitness="86.02077649206947" generation="11" index="188" scene="corridor" terrain="rough" map_seed="5810196383021567385" trial_seeds="16695585765125913137">
    <genome version="2">
      <lrf orientation="19" range="65" threshold="241" />
      <horizontal>
        <add>
          <sin>
            <cos>
              <add>
                <segment_id />
                <time />
              </add>
            </cos>
          </sin>
          <mul>
            <lrf />
            <pi />
          </mul>
        </add>
      </horizontal>
      <vertical>
        <add>
          <adf />
          <mul>
            <lrf />
            <mul>
              <lrf />
              <add>
                <time />
                <lrf />
              </add>
            </mul>
          </mul>
        </add>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="6" fitness="85.50848738970184" generation="0" index="4" scene="corridor" terrain="smooth" map_seed="1" trial_seeds="12550218111169365066">
    <genome version="2">
      <lrf orientation="183" range="171" threshold="81" />
      <horizontal>
        <sin>
          <cos>
            <add>
              <segment_id />
              <time />
            </add>
          </cos>
        </sin>
      </horizontal>
      <vertical>
        <adf />
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="7" fitness="81.77582224869488" generation="7" index="46" scene="corridor" terrain="rough" map_seed="3435726968486283054" trial_seeds="11033434240103644543">
    <genome version="2">
      <lrf orientation="223" range="60" threshold="241" />
      <horizontal>
        <add>
          <sin>
            <cos>
              <add>
                <segment_id />
                <time />
              </add>
            </cos>
          </sin>
          <mul>
            <lrf />
            <add>
              <segment_id />
              <time />
            </add>
          </mul>
        </add>
      </horizontal>
      <vertical>
        <add>
          <adf />
          <mul>
            <lrf />
            <sub>
              <lrf />
              <time />
            </sub>
          </mul>
        </add>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="8" fitness="81.62844551179143" generation="11" index="75" scene="corridor" terrain="rough" map_seed="5810196383021567385" trial_seeds="16695585765125913137">
    <genome version="2">
      <lrf orientation="210" range="39" threshold="139" />
      <horizontal>
        <add>
          <sin>
            <cos>
              <add>
                <segment_id />
                <time />
              </add>
            </cos>
          </sin>
          <mul>
            <lrf />
            <mul>
              <sub>
                <lrf />
                <segment_id />
              </sub>
              <cos>
                <sin>
                  <sub>
                    <lrf />
                    <segment_id />
                  </sub>
                </sin>
              </cos>
            </mul>
          </mul>
        </add>
      </horizontal>
      <vertical>
        <sub>
          <adf />
          <mul>
            <lrf />
            <add>
              <adf />
              <mul>
                <lrf />
                <sub>
                  <lrf />
                  <time />
                </sub>
              </mul>
            </add>
          </mul>
        </sub>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="9" fitness="80.84791965863695" generation="3" index="18" scene="corridor" terrain="rough" map_seed="296664415897238978" trial_seeds="7238107710810053502">
    <genome version="2">
      <lrf orientation="21" range="152" threshold="245" />
      <horizontal>
        <sub>
          <sin>
            <cos>
              <add>
                <segment_id />
                <time />
              </add>
            </cos>
          </sin>
          <mul>
            <lrf />
            <div>
              <add>
                <segment_id />
                <lrf />
              </add>
              <cos>
                <sin>
                  <div>
                    <time />
                    <pi />
                  </div>
                </sin>
              </cos>
            </div>
          </mul>
        </sub>
      </horizontal>
      <vertical>
        <sub>
          <adf />
          <div>
            <sub>
              <mul>
                <div>
                  <adf />
                  <div>
                    <adf />
                    <div>
                      <adf />
                      <time />
                    </div>
                  </div>
                </div>
                <const value="0.7119504542987476" />
              </mul>
              <mul>
                <lrf />
                <add>
                  <cos>
                    <adf />
                  </cos>
                  <sub>
                    <mul>
                      <time />
                      <mul>
                        <const value="1.8104290467674076" />
                        <sub>
                          <segment_id />
                          <adf />
                        </sub>
                      </mul>
                    </mul>
                    <time />
                  </sub>
                </add>
              </mul>
            </sub>
            <add>
              <time />
              <segment_id />
            </add>
          </div>
        </sub>
      </vertical>
    </genome>
  </entry>
</hall_of_fame>
