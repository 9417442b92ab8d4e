<?xml version="1.0" encoding="UTF-8"?>
<hall_of_fame version="1" size="10" aggregate="mean">
  <entry stage="2" rank="0" fitness="109.11507822380788" generation="31" index="68" scene="corridor" terrain="rough" map_seed="7728718787699363125" trial_seeds="10373066135841634029">
    <genome version="2">
      <lrf orientation="11" range="28" threshold="121" />
      <horizontal>
        <sin>
          <sub>
            <segment_id />
            <time />
          </sub>
        </sin>
      </horizontal>
      <vertical>
        <sin>
          <add>
            <lrf />
            <adf />
          </add>
        </sin>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="1" fitness="108.55511123511549" generation="25" index="42" scene="corridor" terrain="rough" map_seed="2464650317528966740" trial_seeds="7344204680384497786">
    <genome version="2">
      <lrf orientation="11" range="79" threshold="121" />
      <horizontal>
        <sin>
          <sin>
            <sin>
              <sin>
                <sub>
                  <segment_id />
                  <time />
                </sub>
              </sin>
            </sin>
          </sin>
        </sin>
      </horizontal>
      <vertical>
        <adf />
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="2" fitness="108.55511123511549" generation="25" index="73" scene="corridor" terrain="rough" map_seed="2464650317528966740" trial_seeds="7344204680384497786">
    <genome version="2">
      <lrf orientation="11" range="79" threshold="202" />
      <horizontal>
        <sin>
          <sin>
            <sin>
              <sin>
                <sub>
                  <segment_id />
                  <time />
                </sub>
              </sin>
            </sin>
          </sin>
        </sin>
      </horizontal>
      <vertical>
        <adf />
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="3" fitness="108.55511123511549" generation="25" index="155" scene="corridor" terrain="rough" map_seed="2464650317528966740" trial_seeds="7344204680384497786">
    <genome version="2">
      <lrf orientation="11" range="79" threshold="9" />
      <horizontal>
        <sin>
          <sin>
            <sin>
              <sin>
                <sub>
                  <segment_id />
                  <time />
                </sub>
              </sin>
            </sin>
          </sin>
        </sin>
      </horizontal>
      <vertical>
        <adf />
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="4" fitness="108.55511123511549" generation="25" index="198" scene="corridor" terrain="rough" map_seed="2464650317528966740" trial_seeds="7344204680384497786">
    <genome version="2">
      <lrf orientation="11" range="79" threshold="183" />
      <horizontal>
        <sin>
          <sin>
            <sin>
              <sin>
                <sub>
                  <segment_id />
                  <time />
                </sub>
              </sin>
            </sin>
          </sin>
        </sin>
      </horizontal>
      <vertical>
        <adf />
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="5" fitness="108.55511123511549" generation="25" index="199" scene="corridor" terrain="rough" map_seed="2464650317528966740" trial_seeds="7344204680384497786">
    <genome version="2">
      <lrf orientation="11" range="28" threshold="9" />
      <horizontal>
        <sin>
          <sin>
            <sin>
              <sin>
                <sub>
                  <segment_id />
                  <time />
                </sub>
              </sin>
            </sin>
          </sin>
        </sin>
      </horizontal>
      <vertical>
        <adf />
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="6" fitness="104.45345618974115" generation="30" index="156" scene="corridor" terrain="rough" map_seed="4494109580447670850" trial_seeds="11048964222667490375">
    <genome version="2">
      <lrf orientation="11" range="79" threshold="183" />
      <horizontal>
        <sin>
          <sub>
            <segment_id />
            <time />
          </sub>
        </sin>
      </horizontal>
      <vertical>
        <mul>
          <adf />
          <cos>
            <add>
              <mul>
                <adf />
                <cos>
                  <add>
                    <div>
                      <pi />
                      <const value="1.2417996425489828" />
                    </div>
                    <lrf />
                  </add>
                </cos>
              </mul>
              <lrf />
            </add>
          </cos>
        </mul>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="7" fitness="104.14585994910797" generation="34" index="146" scene="corridor" terrain="rough" map_seed="3201993328795895927" trial_seeds="12010562627374386662">
    <genome version="2">
      <lrf orientation="11" range="79" threshold="183" />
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
        <add>
          <adf />
          <lrf />
        </add>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="8" fitness="100.83725716111867" generation="31" index="22" scene="corridor" terrain="rough" map_seed="7728718787699363125" trial_seeds="10373066135841634029">
    <genome version="2">
      <lrf orientation="11" range="79" threshold="202" />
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
  <entry stage="2" rank="9" fitness="99.17362320865855" generation="20" index="98" scene="corridor" terrain="rough" map_seed="2256786536556644337" trial_seeds="10185731647965348124">
    <genome version="2">
      <lrf orientation="230" range="79" threshold="183" />
      <horizontal>
        <sin>
          <sub>
            <segment_id />
            <time />
          </sub>
        </sin>
      </horizontal>
      <vertical>
        <sin>
          <sin>
            <add>
              <lrf />
              <adf />
            </add>
          </sin>
        </sin>
      </vertical>
    </genome>
  </entry>
</hall_of_fame>
