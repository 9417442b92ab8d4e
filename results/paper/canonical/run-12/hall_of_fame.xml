<?xml version="1.0" encoding="UTF-8"?>
<hall_of_fame version="1" size="10" aggregate="mean">
  <entry stage="2" rank="0" fitness="120" generation="22" index="129" scene="corridor" terrain="rough" map_seed="3048030395709067700" trial_seeds="10761326075786881729">
    <genome version="2">
      <lrf orientation="90" range="109" threshold="244" />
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
            <sin>
              <cos>
                <pi />
              </cos>
            </sin>
            <add>
              <mul>
                <adf />
                <const value="1.1140720050161836" />
              </mul>
              <cos>
                <lrf />
              </cos>
            </add>
          </add>
        </sin>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="1" fitness="96.65191758311761" generation="22" index="1" scene="corridor" terrain="rough" map_seed="3048030395709067700" trial_seeds="10761326075786881729">
    <genome version="2">
      <lrf orientation="90" range="102" threshold="122" />
      <horizontal>
        <sin>
          <sub>
            <segment_id />
            <time />
          </sub>
        </sin>
      </horizontal>
      <vertical>
        <add>
          <div>
            <sin>
              <sub>
                <add>
                  <const value="0.1636102481749182" />
                  <lrf />
                </add>
                <sin>
                  <pi />
                </sin>
              </sub>
            </sin>
            <div>
              <sub>
                <sub>
                  <adf />
                  <lrf />
                </sub>
                <add>
                  <time />
                  <pi />
                </add>
              </sub>
              <sin>
                <div>
                  <div>
                    <sin>
                      <cos>
                        <time />
                      </cos>
                    </sin>
                    <add>
                      <mul>
                        <pi />
                        <lrf />
                      </mul>
                      <sub>
                        <adf />
                        <segment_id />
                      </sub>
                    </add>
                  </div>
                  <add>
                    <sin>
                      <cos>
                        <pi />
                      </cos>
                    </sin>
                    <add>
                      <mul>
                        <adf />
                        <const value="1.1140720050161836" />
                      </mul>
                      <cos>
                        <lrf />
                      </cos>
                    </add>
                  </add>
                </div>
              </sin>
            </div>
          </div>
          <sin>
            <add>
              <sin>
                <cos>
                  <pi />
                </cos>
              </sin>
              <add>
                <mul>
                  <adf />
                  <const value="1.1140720050161836" />
                </mul>
                <cos>
                  <lrf />
                </cos>
              </add>
            </add>
          </sin>
        </add>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="2" fitness="95.30509896368497" generation="22" index="22" scene="corridor" terrain="rough" map_seed="3048030395709067700" trial_seeds="10761326075786881729">
    <genome version="2">
      <lrf orientation="90" range="102" threshold="45" />
      <horizontal>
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
      </horizontal>
      <vertical>
        <add>
          <div>
            <sin>
              <sub>
                <add>
                  <const value="0.1636102481749182" />
                  <lrf />
                </add>
                <sin>
                  <pi />
                </sin>
              </sub>
            </sin>
            <div>
              <sub>
                <sub>
                  <adf />
                  <lrf />
                </sub>
                <add>
                  <time />
                  <pi />
                </add>
              </sub>
              <sin>
                <div>
                  <div>
                    <sin>
                      <cos>
                        <time />
                      </cos>
                    </sin>
                    <add>
                      <mul>
                        <pi />
                        <lrf />
                      </mul>
                      <sub>
                        <adf />
                        <segment_id />
                      </sub>
                    </add>
                  </div>
                  <add>
                    <sin>
                      <cos>
                        <pi />
                      </cos>
                    </sin>
                    <add>
                      <sin>
                        <pi />
                      </sin>
                      <cos>
                        <lrf />
                      </cos>
                    </add>
                  </add>
                </div>
              </sin>
            </div>
          </div>
          <sin>
            <add>
              <sin>
                <cos>
                  <pi />
                </cos>
              </sin>
              <add>
                <mul>
                  <adf />
                  <const value="1.1140720050161836" />
                </mul>
                <cos>
                  <lrf />
                </cos>
              </add>
            </add>
          </sin>
        </add>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="3" fitness="80.16995329740534" generation="18" index="35" scene="corridor" terrain="rough" map_seed="3232672883770423923" trial_seeds="2301336273807126746">
    <genome version="2">
      <lrf orientation="90" range="102" threshold="32" />
      <horizontal>
        <sin>
          <sub>
            <segment_id />
            <time />
          </sub>
        </sin>
      </horizontal>
      <vertical>
        <add>
          <div>
            <sin>
              <sub>
                <add>
                  <const value="0.1636102481749182" />
                  <lrf />
                </add>
                <sin>
                  <pi />
                </sin>
              </sub>
            </sin>
            <div>
              <sub>
                <sub>
                  <adf />
                  <lrf />
                </sub>
                <add>
                  <time />
                  <pi />
                </add>
              </sub>
              <sin>
                <div>
                  <div>
                    <sin>
                      <cos>
                        <time />
                      </cos>
                    </sin>
                    <add>
                      <mul>
                        <pi />
                        <lrf />
                      </mul>
                      <sub>
                        <adf />
                        <segment_id />
                      </sub>
                    </add>
                  </div>
                  <add>
                    <sin>
                      <cos>
                        <pi />
                      </cos>
                    </sin>
                    <add>
                      <mul>
                        <adf />
                        <const value="1.1140720050161836" />
                      </mul>
                      <cos>
                        <lrf />
                      </cos>
                    </add>
                  </add>
                </div>
              </sin>
            </div>
          </div>
          <sin>
            <add>
              <sin>
                <cos>
                  <pi />
                </cos>
              </sin>
              <add>
                <mul>
                  <adf />
                  <const value="1.1140720050161836" />
                </mul>
                <cos>
                  <lrf />
                </cos>
              </add>
            </add>
          </sin>
        </add>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="4" fitness="76.11801180734766" generation="22" index="2" scene="corridor" terrain="rough" map_seed="3048030395709067700" trial_seeds="10761326075786881729">
    <genome version="2">
      <lrf orientation="90" range="109" threshold="179" />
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
            <adf />
          </sin>
        </sin>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="5" fitness="76.11801180734766" generation="22" index="3" scene="corridor" terrain="rough" map_seed="3048030395709067700" trial_seeds="10761326075786881729">
    <genome version="2">
      <lrf orientation="90" range="8" threshold="45" />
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
            <adf />
          </sin>
        </sin>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="6" fitness="76.11801180734766" generation="22" index="17" scene="corridor" terrain="rough" map_seed="3048030395709067700" trial_seeds="10761326075786881729">
    <genome version="2">
      <lrf orientation="90" range="109" threshold="122" />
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
            <adf />
          </sin>
        </sin>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="7" fitness="76.11801180734766" generation="22" index="44" scene="corridor" terrain="rough" map_seed="3048030395709067700" trial_seeds="10761326075786881729">
    <genome version="2">
      <lrf orientation="90" range="109" threshold="32" />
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
            <adf />
          </sin>
        </sin>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="8" fitness="76.11801180734766" generation="22" index="59" scene="corridor" terrain="rough" map_seed="3048030395709067700" trial_seeds="10761326075786881729">
    <genome version="2">
      <lrf orientation="90" range="109" threshold="45" />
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
            <adf />
          </sin>
        </sin>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="9" fitness="67.82993032280689" generation="18" index="106" scene="corridor" terrain="rough" map_seed="3232672883770423923" trial_seeds="2301336273807126746">
    <genome version="2">
      <lrf orientation="90" range="102" threshold="88" />
      <horizontal>
        <sin>
          <sub>
            <sub>
              <segment_id />
              <time />
            </sub>
            <time />
          </sub>
        </sin>
      </horizontal>
      <vertical>
        <add>
          <div>
            <sin>
              <sub>
                <add>
                  <const value="0.1636102481749182" />
                  <lrf />
                </add>
                <sin>
                  <pi />
                </sin>
              </sub>
            </sin>
            <div>
              <sub>
                <sub>
                  <adf />
                  <lrf />
                </sub>
                <add>
                  <time />
                  <pi />
                </add>
              </sub>
              <sin>
                <div>
                  <div>
                    <sin>
                      <cos>
                        <time />
                      </cos>
                    </sin>
                    <add>
                      <mul>
                        <pi />
                        <lrf />
                      </mul>
                      <sub>
                        <adf />
                        <segment_id />
                      </sub>
                    </add>
                  </div>
                  <add>
                    <sin>
                      <cos>
                        <pi />
                      </cos>
                    </sin>
                    <add>
                      <mul>
                        <adf />
                        <const value="1.1140720050161836" />
                      </mul>
                      <cos>
                        <lrf />
                      </cos>
                    </add>
                  </add>
                </div>
              </sin>
            </div>
          </div>
          <sin>
            <add>
              <sin>
                <cos>
                  <pi />
                </cos>
              </sin>
              <add>
                <mul>
                  <adf />
                  <const value="1.1140720050161836" />
                </mul>
                <cos>
                  <lrf />
                </cos>
              </add>
            </add>
          </sin>
        </add>
      </vertical>
    </genome>
  </entry>
</hall_of_fame>
