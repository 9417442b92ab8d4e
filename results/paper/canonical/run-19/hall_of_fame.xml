<?xml version="1.0" encoding="UTF-8"?>
<hall_of_fame version="1" size="10" aggregate="mean">
  <entry stage="2" rank="0" fitness="120" generation="16" index="16" scene="corridor" terrain="rough" map_seed="5086849067461672423" trial_seeds="12178773103267170620">
    <genome version="2">
      <lrf orientation="128" range="215" threshold="56" />
      <horizontal>
        <cos>
          <add>
            <segment_id />
            <time />
          </add>
        </cos>
      </horizontal>
      <vertical>
        <sub>
          <sub>
            <sub>
              <lrf />
              <adf />
            </sub>
            <sin>
              <pi />
            </sin>
          </sub>
          <sin>
            <lrf />
          </sin>
        </sub>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="1" fitness="89.30403386372612" generation="14" index="16" scene="corridor" terrain="rough" map_seed="2948152774869852277" trial_seeds="13297585516197004509">
    <genome version="2">
      <lrf orientation="217" range="118" threshold="216" />
      <horizontal>
        <sin>
          <add>
            <segment_id />
            <time />
          </add>
        </sin>
      </horizontal>
      <vertical>
        <sin>
          <sub>
            <sub>
              <lrf />
              <adf />
            </sub>
            <sin>
              <pi />
            </sin>
          </sub>
        </sin>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="2" fitness="81.9797234035309" generation="14" index="18" scene="corridor" terrain="rough" map_seed="2948152774869852277" trial_seeds="13297585516197004509">
    <genome version="2">
      <lrf orientation="208" range="62" threshold="12" />
      <horizontal>
        <cos>
          <add>
            <segment_id />
            <time />
          </add>
        </cos>
      </horizontal>
      <vertical>
        <mul>
          <sub>
            <sub>
              <add>
                <sub>
                  <segment_id />
                  <const value="0.02649328771346582" />
                </sub>
                <div>
                  <lrf />
                  <adf />
                </div>
              </add>
              <div>
                <sub>
                  <sub>
                    <lrf />
                    <adf />
                  </sub>
                  <sin>
                    <pi />
                  </sin>
                </sub>
                <mul>
                  <adf />
                  <pi />
                </mul>
              </div>
            </sub>
            <sub>
              <mul>
                <cos>
                  <segment_id />
                </cos>
                <sin>
                  <pi />
                </sin>
              </mul>
              <sub>
                <cos>
                  <const value="1.7940358995845602" />
                </cos>
                <sin>
                  <pi />
                </sin>
              </sub>
            </sub>
          </sub>
          <sin>
            <sub>
              <sub>
                <mul>
                  <lrf />
                  <const value="0.02575202990689851" />
                </mul>
                <add>
                  <adf />
                  <adf />
                </add>
              </sub>
              <mul>
                <cos>
                  <const value="1.8216568456655646" />
                </cos>
                <mul>
                  <const value="0.6571290031605519" />
                  <lrf />
                </mul>
              </mul>
            </sub>
          </sin>
        </mul>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="3" fitness="81.64965125216044" generation="13" index="2" scene="corridor" terrain="rough" map_seed="5051112749079337696" trial_seeds="5925391437742575915">
    <genome version="2">
      <lrf orientation="217" range="255" threshold="225" />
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
          <sub>
            <sub>
              <lrf />
              <adf />
            </sub>
            <sin>
              <pi />
            </sin>
          </sub>
        </sin>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="4" fitness="80.97846592419435" generation="0" index="56" scene="corridor" terrain="smooth" map_seed="1" trial_seeds="4518501961229543455">
    <genome version="2">
      <lrf orientation="217" range="102" threshold="12" />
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
          <time />
        </mul>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="5" fitness="65.7800087020014" generation="8" index="28" scene="corridor" terrain="rough" map_seed="2925923096575144698" trial_seeds="5346371014851878763">
    <genome version="2">
      <lrf orientation="217" range="102" threshold="118" />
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
          <sub>
            <sub>
              <lrf />
              <adf />
            </sub>
            <sin>
              <pi />
            </sin>
          </sub>
        </sin>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="6" fitness="65.72485032301195" generation="16" index="126" scene="corridor" terrain="rough" map_seed="5086849067461672423" trial_seeds="12178773103267170620">
    <genome version="2">
      <lrf orientation="217" range="50" threshold="59" />
      <horizontal>
        <sin>
          <add>
            <segment_id />
            <time />
          </add>
        </sin>
      </horizontal>
      <vertical>
        <sin>
          <sub>
            <sub>
              <lrf />
              <adf />
            </sub>
            <sin>
              <pi />
            </sin>
          </sub>
        </sin>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="7" fitness="64.08492401338323" generation="14" index="151" scene="corridor" terrain="rough" map_seed="2948152774869852277" trial_seeds="13297585516197004509">
    <genome version="2">
      <lrf orientation="128" range="215" threshold="118" />
      <horizontal>
        <cos>
          <add>
            <segment_id />
            <time />
          </add>
        </cos>
      </horizontal>
      <vertical>
        <sub>
          <sub>
            <lrf />
            <adf />
          </sub>
          <sin>
            <pi />
          </sin>
        </sub>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="8" fitness="61.752531778836115" generation="12" index="23" scene="corridor" terrain="rough" map_seed="2893687170375096617" trial_seeds="13867120063051150720">
    <genome version="2">
      <lrf orientation="217" range="255" threshold="102" />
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
          <sub>
            <sub>
              <lrf />
              <adf />
            </sub>
            <sin>
              <pi />
            </sin>
          </sub>
        </sin>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="9" fitness="60.010918710558755" generation="10" index="17" scene="corridor" terrain="rough" map_seed="8417475295575829277" trial_seeds="11552175674213833342">
    <genome version="2">
      <lrf orientation="208" range="6" threshold="56" />
      <horizontal>
        <cos>
          <add>
            <segment_id />
            <time />
          </add>
        </cos>
      </horizontal>
      <vertical>
        <mul>
          <sub>
            <sub>
              <add>
                <sub>
                  <segment_id />
                  <const value="0.02649328771346582" />
                </sub>
                <div>
                  <lrf />
                  <adf />
                </div>
              </add>
              <div>
                <mul>
                  <const value="0.7640200626938163" />
                  <lrf />
                </mul>
                <mul>
                  <adf />
                  <pi />
                </mul>
              </div>
            </sub>
            <sub>
              <mul>
                <cos>
                  <segment_id />
                </cos>
                <sin>
                  <pi />
                </sin>
              </mul>
              <sub>
                <cos>
                  <const value="1.7940358995845602" />
                </cos>
                <sin>
                  <pi />
                </sin>
              </sub>
            </sub>
          </sub>
          <sin>
            <sub>
              <sub>
                <mul>
                  <lrf />
                  <const value="0.02575202990689851" />
                </mul>
                <add>
                  <adf />
                  <adf />
                </add>
              </sub>
              <mul>
                <add>
                  <time />
                  <const value="1.4903459143794586" />
                </add>
                <mul>
                  <const value="0.6571290031605519" />
                  <lrf />
                </mul>
              </mul>
            </sub>
          </sin>
        </mul>
      </vertical>
    </genome>
  </entry>
</hall_of_fame>
