<?xml version="1.0" encoding="UTF-8"?>
<hall_of_fame version="1" size="10" aggregate="mean">
  <entry stage="2" rank="0" fitness="74.00779656679478" generation="11" index="28" scene="corridor" terrain="smooth" map_seed="1" trial_seeds="17463969580988268995">
    <genome version="2">
      <lrf orientation="202" range="32" threshold="43" />
      <horizontal>
        <add>
          <cos>
            <const value="1.6081493556906106" />
          </cos>
          <sub>
            <time />
            <time />
          </sub>
        </add>
      </horizontal>
      <vertical>
        <mul>
          <sin>
            <mul>
              <cos>
                <cos>
                  <adf />
                </cos>
              </cos>
              <add>
                <add>
                  <lrf />
                  <adf />
                </add>
                <add>
                  <segment_id />
                  <time />
                </add>
              </add>
            </mul>
          </sin>
          <sub>
            <cos>
              <add>
                <sin>
                  <time />
                </sin>
                <sin>
                  <lrf />
                </sin>
              </add>
            </cos>
            <div>
              <cos>
                <const value="0.6591221846824817" />
              </cos>
              <time />
            </div>
          </sub>
        </mul>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="1" fitness="54.10467063164334" generation="37" index="103" scene="corridor" terrain="rough" map_seed="1692865808640483501" trial_seeds="17039965949450600736">
    <genome version="2">
      <lrf orientation="12" range="223" threshold="44" />
      <horizontal>
        <sin>
          <time />
        </sin>
      </horizontal>
      <vertical>
        <mul>
          <sin>
            <mul>
              <cos>
                <cos>
                  <adf />
                </cos>
              </cos>
              <add>
                <add>
                  <lrf />
                  <adf />
                </add>
                <add>
                  <segment_id />
                  <time />
                </add>
              </add>
            </mul>
          </sin>
          <sub>
            <cos>
              <add>
                <sin>
                  <div>
                    <const value="0.06423519791310395" />
                    <time />
                  </div>
                </sin>
                <sin>
                  <lrf />
                </sin>
              </add>
            </cos>
            <sin>
              <time />
            </sin>
          </sub>
        </mul>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="2" fitness="53.85596134667841" generation="37" index="81" scene="corridor" terrain="rough" map_seed="1692865808640483501" trial_seeds="17039965949450600736">
    <genome version="2">
      <lrf orientation="12" range="223" threshold="224" />
      <horizontal>
        <cos>
          <sub>
            <div>
              <segment_id />
              <const value="1.5933656238235934" />
            </div>
            <add>
              <pi />
              <time />
            </add>
          </sub>
        </cos>
      </horizontal>
      <vertical>
        <mul>
          <sin>
            <sin>
              <sin>
                <time />
              </sin>
            </sin>
          </sin>
          <sub>
            <div>
              <div>
                <segment_id />
                <lrf />
              </div>
              <sub>
                <cos>
                  <add>
                    <sin>
                      <time />
                    </sin>
                    <time />
                  </add>
                </cos>
                <sub>
                  <segment_id />
                  <segment_id />
                </sub>
              </sub>
            </div>
            <mul>
              <sin>
                <mul>
                  <cos>
                    <pi />
                  </cos>
                  <add>
                    <sub>
                      <sin>
                        <lrf />
                      </sin>
                      <segment_id />
                    </sub>
                    <lrf />
                  </add>
                </mul>
              </sin>
              <sub>
                <cos>
                  <add>
                    <sin>
                      <div>
                        <const value="0.06423519791310395" />
                        <time />
                      </div>
                    </sin>
                    <sin>
                      <lrf />
                    </sin>
                  </add>
                </cos>
                <sin>
                  <lrf />
                </sin>
              </sub>
            </mul>
          </sub>
        </mul>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="3" fitness="52.6763763971763" generation="5" index="42" scene="corridor" terrain="smooth" map_seed="1" trial_seeds="18193256620641239045">
    <genome version="2">
      <lrf orientation="12" range="32" threshold="187" />
      <horizontal>
        <mul>
          <mul>
            <add>
              <pi />
              <time />
            </add>
            <sin>
              <add>
                <add>
                  <time />
                  <time />
                </add>
                <sub>
                  <const value="1.533000910709153" />
                  <time />
                </sub>
              </add>
            </sin>
          </mul>
          <mul>
            <mul>
              <cos>
                <lrf />
              </cos>
              <cos>
                <sin>
                  <pi />
                </sin>
              </cos>
            </mul>
            <div>
              <pi />
              <sin>
                <div>
                  <time />
                  <add>
                    <pi />
                    <lrf />
                  </add>
                </div>
              </sin>
            </div>
          </mul>
        </mul>
      </horizontal>
      <vertical>
        <mul>
          <sin>
            <mul>
              <cos>
                <cos>
                  <adf />
                </cos>
              </cos>
              <add>
                <add>
                  <lrf />
                  <adf />
                </add>
                <add>
                  <segment_id />
                  <time />
                </add>
              </add>
            </mul>
          </sin>
          <sub>
            <cos>
              <add>
                <sin>
                  <time />
                </sin>
                <sin>
                  <lrf />
                </sin>
              </add>
            </cos>
            <sub>
              <sin>
                <cos>
                  <adf />
                </cos>
              </sin>
              <div>
                <cos>
                  <pi />
                </cos>
                <sub>
                  <segment_id />
                  <segment_id />
                </sub>
              </div>
            </sub>
          </sub>
        </mul>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="4" fitness="47.0586469195335" generation="37" index="163" scene="corridor" terrain="rough" map_seed="1692865808640483501" trial_seeds="17039965949450600736">
    <genome version="2">
      <lrf orientation="12" range="236" threshold="18" />
      <horizontal>
        <mul>
          <sub>
            <const value="1.533000910709153" />
            <time />
          </sub>
          <cos>
            <sub>
              <div>
                <segment_id />
                <const value="1.5933656238235934" />
              </div>
              <add>
                <pi />
                <time />
              </add>
            </sub>
          </cos>
        </mul>
      </horizontal>
      <vertical>
        <mul>
          <sin>
            <mul>
              <cos>
                <add>
                  <adf />
                  <pi />
                </add>
              </cos>
              <add>
                <add>
                  <lrf />
                  <adf />
                </add>
                <add>
                  <segment_id />
                  <time />
                </add>
              </add>
            </mul>
          </sin>
          <sub>
            <cos>
              <add>
                <cos>
                  <pi />
                </cos>
                <sin>
                  <lrf />
                </sin>
              </add>
            </cos>
            <sin>
              <time />
            </sin>
          </sub>
        </mul>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="5" fitness="45.689205987578255" generation="30" index="52" scene="corridor" terrain="rough" map_seed="5275591796874171053" trial_seeds="8470723814019909746">
    <genome version="2">
      <lrf orientation="12" range="236" threshold="187" />
      <horizontal>
        <cos>
          <sub>
            <div>
              <segment_id />
              <const value="1.5933656238235934" />
            </div>
            <add>
              <pi />
              <time />
            </add>
          </sub>
        </cos>
      </horizontal>
      <vertical>
        <mul>
          <sin>
            <sin>
              <sin>
                <time />
              </sin>
            </sin>
          </sin>
          <sub>
            <cos>
              <cos>
                <pi />
              </cos>
            </cos>
            <sin>
              <sin>
                <mul>
                  <adf />
                  <cos>
                    <pi />
                  </cos>
                </mul>
              </sin>
            </sin>
          </sub>
        </mul>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="6" fitness="45.689205987578255" generation="30" index="99" scene="corridor" terrain="rough" map_seed="5275591796874171053" trial_seeds="8470723814019909746">
    <genome version="2">
      <lrf orientation="12" range="232" threshold="44" />
      <horizontal>
        <cos>
          <sub>
            <div>
              <segment_id />
              <const value="1.5933656238235934" />
            </div>
            <add>
              <pi />
              <time />
            </add>
          </sub>
        </cos>
      </horizontal>
      <vertical>
        <mul>
          <sin>
            <sin>
              <sin>
                <time />
              </sin>
            </sin>
          </sin>
          <sub>
            <cos>
              <cos>
                <pi />
              </cos>
            </cos>
            <sin>
              <sin>
                <mul>
                  <adf />
                  <cos>
                    <pi />
                  </cos>
                </mul>
              </sin>
            </sin>
          </sub>
        </mul>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="7" fitness="45.689205987578255" generation="30" index="137" scene="corridor" terrain="rough" map_seed="5275591796874171053" trial_seeds="8470723814019909746">
    <genome version="2">
      <lrf orientation="12" range="232" threshold="86" />
      <horizontal>
        <cos>
          <sub>
            <div>
              <segment_id />
              <const value="1.5933656238235934" />
            </div>
            <add>
              <pi />
              <time />
            </add>
          </sub>
        </cos>
      </horizontal>
      <vertical>
        <mul>
          <sin>
            <sin>
              <sin>
                <time />
              </sin>
            </sin>
          </sin>
          <sub>
            <cos>
              <cos>
                <pi />
              </cos>
            </cos>
            <sin>
              <sin>
                <mul>
                  <adf />
                  <cos>
                    <pi />
                  </cos>
                </mul>
              </sin>
            </sin>
          </sub>
        </mul>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="8" fitness="45.29911708159841" generation="7" index="146" scene="corridor" terrain="smooth" map_seed="1" trial_seeds="11292016770427433402">
    <genome version="2">
      <lrf orientation="67" range="174" threshold="166" />
      <horizontal>
        <cos>
          <add>
            <time />
            <sin>
              <mul>
                <add>
                  <time />
                  <const value="0.8430145804256968" />
                </add>
                <add>
                  <cos>
                    <const value="1.6081493556906106" />
                  </cos>
                  <sub>
                    <time />
                    <time />
                  </sub>
                </add>
              </mul>
            </sin>
          </add>
        </cos>
      </horizontal>
      <vertical>
        <div>
          <sub>
            <adf />
            <lrf />
          </sub>
          <sub>
            <const value="1.35847511852421" />
            <segment_id />
          </sub>
        </div>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="9" fitness="44.70700167949361" generation="38" index="108" scene="corridor" terrain="rough" map_seed="1311345353123159297" trial_seeds="10339994882199925460">
    <genome version="2">
      <lrf orientation="12" range="236" threshold="224" />
      <horizontal>
        <mul>
          <sub>
            <const value="1.533000910709153" />
            <time />
          </sub>
          <mul>
            <mul>
              <sin>
                <const value="1.4213008414864214" />
              </sin>
              <time />
            </mul>
            <sin>
              <time />
            </sin>
          </mul>
        </mul>
      </horizontal>
      <vertical>
        <mul>
          <sin>
            <segment_id />
          </sin>
          <sub>
            <cos>
              <add>
                <mul>
                  <pi />
                  <segment_id />
                </mul>
                <sin>
                  <lrf />
                </sin>
              </add>
            </cos>
            <add>
              <time />
              <adf />
            </add>
          </sub>
        </mul>
      </vertical>
    </genome>
  </entry>
</hall_of_fame>
