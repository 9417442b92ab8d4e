<?xml version="1.0" encoding="UTF-8"?>
<hall_of_fame version="1" size="10" aggregate="mean">
  <entry stage="2" rank="0" fitness="120" generation="15" index="49" scene="corridor" terrain="rough" map_seed="8731362946120316777" trial_seeds="5312958321128209841">
    <genome version="2">
      <lrf orientation="36" range="255" threshold="232" />
      <horizontal>
        <sub>
          <sub>
            <sub>
              <const value="0.7900914601368167" />
              <mul>
                <time />
                <sin>
                  <add>
                    <segment_id />
                    <time />
                  </add>
                </sin>
              </mul>
            </sub>
            <const value="0.48770518743735414" />
          </sub>
          <mul>
            <segment_id />
            <lrf />
          </mul>
        </sub>
      </horizontal>
      <vertical>
        <mul>
          <sub>
            <cos>
              <time />
            </cos>
            <pi />
          </sub>
          <adf />
        </mul>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="1" fitness="117.13734168071801" generation="0" index="3" scene="corridor" terrain="smooth" map_seed="1" trial_seeds="18335684536381200754">
    <genome version="2">
      <lrf orientation="36" range="255" threshold="121" />
      <horizontal>
        <sub>
          <sub>
            <const value="0.7900914601368167" />
            <mul>
              <time />
              <sin>
                <add>
                  <segment_id />
                  <time />
                </add>
              </sin>
            </mul>
          </sub>
          <const value="0.48770518743735414" />
        </sub>
      </horizontal>
      <vertical>
        <mul>
          <sub>
            <cos>
              <adf />
            </cos>
            <add>
              <add>
                <pi />
                <time />
              </add>
              <time />
            </add>
          </sub>
          <adf />
        </mul>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="2" fitness="115.02764433544326" generation="2" index="18" scene="corridor" terrain="rough" map_seed="5656735666776075474" trial_seeds="618044638641194420">
    <genome version="2">
      <lrf orientation="36" range="255" threshold="121" />
      <horizontal>
        <sub>
          <sub>
            <const value="0.7900914601368167" />
            <mul>
              <time />
              <sin>
                <add>
                  <segment_id />
                  <time />
                </add>
              </sin>
            </mul>
          </sub>
          <sub>
            <pi />
            <segment_id />
          </sub>
        </sub>
      </horizontal>
      <vertical>
        <mul>
          <sub>
            <cos>
              <adf />
            </cos>
            <pi />
          </sub>
          <adf />
        </mul>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="3" fitness="113.03578944883914" generation="9" index="140" scene="corridor" terrain="rough" map_seed="1468842383615297335" trial_seeds="3396356087658981099">
    <genome version="2">
      <lrf orientation="36" range="132" threshold="33" />
      <horizontal>
        <sub>
          <sub>
            <const value="0.7900914601368167" />
            <mul>
              <time />
              <sin>
                <add>
                  <segment_id />
                  <time />
                </add>
              </sin>
            </mul>
          </sub>
          <sub>
            <pi />
            <segment_id />
          </sub>
        </sub>
      </horizontal>
      <vertical>
        <mul>
          <sub>
            <const value="0.3179415823517511" />
            <time />
          </sub>
          <adf />
        </mul>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="4" fitness="107.15341125895736" generation="8" index="20" scene="corridor" terrain="rough" map_seed="55153811175010926" trial_seeds="8653589898207513768">
    <genome version="2">
      <lrf orientation="36" range="255" threshold="70" />
      <horizontal>
        <sub>
          <sub>
            <const value="0.7900914601368167" />
            <mul>
              <time />
              <sin>
                <add>
                  <segment_id />
                  <time />
                </add>
              </sin>
            </mul>
          </sub>
          <const value="0.48770518743735414" />
        </sub>
      </horizontal>
      <vertical>
        <mul>
          <sub>
            <adf />
            <add>
              <add>
                <pi />
                <time />
              </add>
              <time />
            </add>
          </sub>
          <adf />
        </mul>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="5" fitness="104.86598183837269" generation="0" index="5" scene="corridor" terrain="smooth" map_seed="1" trial_seeds="18335684536381200754">
    <genome version="2">
      <lrf orientation="36" range="255" threshold="121" />
      <horizontal>
        <sub>
          <sub>
            <const value="0.7900914601368167" />
            <mul>
              <time />
              <sin>
                <add>
                  <segment_id />
                  <time />
                </add>
              </sin>
            </mul>
          </sub>
          <const value="0.48770518743735414" />
        </sub>
      </horizontal>
      <vertical>
        <mul>
          <sub>
            <cos>
              <adf />
            </cos>
            <pi />
          </sub>
          <adf />
        </mul>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="6" fitness="104.86353692417102" generation="8" index="166" scene="corridor" terrain="rough" map_seed="55153811175010926" trial_seeds="8653589898207513768">
    <genome version="2">
      <lrf orientation="36" range="255" threshold="23" />
      <horizontal>
        <mul>
          <time />
          <sin>
            <add>
              <segment_id />
              <time />
            </add>
          </sin>
        </mul>
      </horizontal>
      <vertical>
        <mul>
          <sub>
            <sub>
              <const value="0.3179415823517511" />
              <time />
            </sub>
            <pi />
          </sub>
          <adf />
        </mul>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="7" fitness="104.27468141299207" generation="12" index="8" scene="corridor" terrain="rough" map_seed="6829814707112934551" trial_seeds="7228836197162354751">
    <genome version="2">
      <lrf orientation="36" range="181" threshold="26" />
      <horizontal>
        <sub>
          <sub>
            <const value="0.7900914601368167" />
            <sub>
              <sub>
                <const value="0.7900914601368167" />
                <mul>
                  <time />
                  <sin>
                    <sin>
                      <add>
                        <segment_id />
                        <time />
                      </add>
                    </sin>
                  </sin>
                </mul>
              </sub>
              <const value="0.48770518743735414" />
            </sub>
          </sub>
          <const value="0.48770518743735414" />
        </sub>
      </horizontal>
      <vertical>
        <mul>
          <pi />
          <adf />
        </mul>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="8" fitness="99.48414931075182" generation="13" index="124" scene="corridor" terrain="rough" map_seed="4967594538383572154" trial_seeds="5129939372592026325">
    <genome version="2">
      <lrf orientation="36" range="255" threshold="159" />
      <horizontal>
        <sub>
          <sub>
            <const value="0.7900914601368167" />
            <mul>
              <time />
              <sin>
                <add>
                  <segment_id />
                  <time />
                </add>
              </sin>
            </mul>
          </sub>
          <sub>
            <pi />
            <segment_id />
          </sub>
        </sub>
      </horizontal>
      <vertical>
        <mul>
          <pi />
          <adf />
        </mul>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="9" fitness="99.06218622403352" generation="11" index="74" scene="corridor" terrain="rough" map_seed="3357003877305211734" trial_seeds="5604567158774755053">
    <genome version="2">
      <lrf orientation="36" range="255" threshold="159" />
      <horizontal>
        <sub>
          <sub>
            <const value="0.7900914601368167" />
            <mul>
              <time />
              <sin>
                <add>
                  <segment_id />
                  <time />
                </add>
              </sin>
            </mul>
          </sub>
          <sin>
            <div>
              <segment_id />
              <segment_id />
            </div>
          </sin>
        </sub>
      </horizontal>
      <vertical>
        <mul>
          <sub>
            <cos>
              <segment_id />
            </cos>
            <pi />
          </sub>
          <adf />
        </mul>
      </vertical>
    </genome>
  </entry>
</hall_of_fame>
