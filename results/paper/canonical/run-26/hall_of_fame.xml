<?xml version="1.0" encoding="UTF-8"?>
<hall_of_fame version="1" size="10" aggregate="mean">
  <entry stage="2" rank="0" fitness="120" generation="24" index="2" scene="corridor" terrain="rough" map_seed="4638589271104479960" trial_seeds="12957880067713236970">
    <genome version="2">
      <lrf orientation="250" range="1" threshold="236" />
      <horizontal>
        <cos>
          <sub>
            <segment_id />
            <time />
          </sub>
        </cos>
      </horizontal>
      <vertical>
        <sin>
          <mul>
            <adf />
            <sin>
              <const value="1.4931826978003657" />
            </sin>
          </mul>
        </sin>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="1" fitness="120" generation="24" index="3" scene="corridor" terrain="rough" map_seed="4638589271104479960" trial_seeds="12957880067713236970">
    <genome version="2">
      <lrf orientation="250" range="90" threshold="83" />
      <horizontal>
        <cos>
          <sub>
            <segment_id />
            <time />
          </sub>
        </cos>
      </horizontal>
      <vertical>
        <sin>
          <mul>
            <adf />
            <sin>
              <const value="1.4931826978003657" />
            </sin>
          </mul>
        </sin>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="2" fitness="107.01712310922227" generation="23" index="2" scene="corridor" terrain="rough" map_seed="8561011182195557386" trial_seeds="12403520633007153473">
    <genome version="2">
      <lrf orientation="80" range="24" threshold="86" />
      <horizontal>
        <cos>
          <sub>
            <segment_id />
            <time />
          </sub>
        </cos>
      </horizontal>
      <vertical>
        <mul>
          <adf />
          <sin>
            <const value="1.4931826978003657" />
          </sin>
        </mul>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="3" fitness="107.01712310922227" generation="23" index="116" scene="corridor" terrain="rough" map_seed="8561011182195557386" trial_seeds="12403520633007153473">
    <genome version="2">
      <lrf orientation="80" range="143" threshold="166" />
      <horizontal>
        <cos>
          <sub>
            <segment_id />
            <time />
          </sub>
        </cos>
      </horizontal>
      <vertical>
        <mul>
          <adf />
          <sin>
            <const value="1.4931826978003657" />
          </sin>
        </mul>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="4" fitness="87.34495687039113" generation="9" index="121" scene="corridor" terrain="rough" map_seed="4665536229884816537" trial_seeds="1886028456992279561">
    <genome version="2">
      <lrf orientation="250" range="165" threshold="236" />
      <horizontal>
        <sin>
          <add>
            <cos>
              <sub>
                <segment_id />
                <time />
              </sub>
            </cos>
            <lrf />
          </add>
        </sin>
      </horizontal>
      <vertical>
        <div>
          <sin>
            <sin>
              <mul>
                <adf />
                <sin>
                  <const value="1.4931826978003657" />
                </sin>
              </mul>
            </sin>
          </sin>
          <add>
            <sin>
              <adf />
            </sin>
            <cos>
              <mul>
                <sin>
                  <lrf />
                </sin>
                <add>
                  <pi />
                  <lrf />
                </add>
              </mul>
            </cos>
          </add>
        </div>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="5" fitness="71.75947369261313" generation="6" index="193" scene="corridor" terrain="smooth" map_seed="1" trial_seeds="14007285695612128188">
    <genome version="2">
      <lrf orientation="168" range="192" threshold="83" />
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
          <cos>
            <div>
              <sub>
                <adf />
                <cos>
                  <const value="0.7242970175125607" />
                </cos>
              </sub>
              <add>
                <pi />
                <const value="1.2393099627862774" />
              </add>
            </div>
          </cos>
          <cos>
            <div>
              <sin>
                <const value="1.4931826978003657" />
              </sin>
              <cos>
                <const value="1.1018787849680505" />
              </cos>
            </div>
          </cos>
        </add>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="6" fitness="71.29463483111718" generation="22" index="39" scene="corridor" terrain="rough" map_seed="6998439623924519650" trial_seeds="80598730567708734">
    <genome version="2">
      <lrf orientation="250" range="1" threshold="236" />
      <horizontal>
        <sin>
          <cos>
            <sub>
              <segment_id />
              <time />
            </sub>
          </cos>
        </sin>
      </horizontal>
      <vertical>
        <sin>
          <mul>
            <adf />
            <sin>
              <const value="1.4931826978003657" />
            </sin>
          </mul>
        </sin>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="7" fitness="69.62345728561151" generation="19" index="138" scene="corridor" terrain="rough" map_seed="5693227558769071545" trial_seeds="14365759668683839231">
    <genome version="2">
      <lrf orientation="250" range="1" threshold="231" />
      <horizontal>
        <mul>
          <div>
            <add>
              <add>
                <lrf />
                <time />
              </add>
              <sub>
                <time />
                <pi />
              </sub>
            </add>
            <sub>
              <cos>
                <add>
                  <cos>
                    <sub>
                      <segment_id />
                      <time />
                    </sub>
                  </cos>
                  <lrf />
                </add>
              </cos>
              <time />
            </sub>
          </div>
          <add>
            <cos>
              <sub>
                <segment_id />
                <time />
              </sub>
            </cos>
            <lrf />
          </add>
        </mul>
      </horizontal>
      <vertical>
        <add>
          <sin>
            <adf />
          </sin>
          <sin>
            <lrf />
          </sin>
        </add>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="8" fitness="69.34798243718448" generation="24" index="11" scene="corridor" terrain="rough" map_seed="4638589271104479960" trial_seeds="12957880067713236970">
    <genome version="2">
      <lrf orientation="250" range="90" threshold="161" />
      <horizontal>
        <sin>
          <sub>
            <segment_id />
            <time />
          </sub>
        </sin>
      </horizontal>
      <vertical>
        <div>
          <sin>
            <sin>
              <mul>
                <adf />
                <sin>
                  <const value="1.4931826978003657" />
                </sin>
              </mul>
            </sin>
          </sin>
          <add>
            <sin>
              <lrf />
            </sin>
            <cos>
              <mul>
                <sin>
                  <lrf />
                </sin>
                <add>
                  <pi />
                  <lrf />
                </add>
              </mul>
            </cos>
          </add>
        </div>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="9" fitness="66.6753567263902" generation="6" index="176" scene="corridor" terrain="smooth" map_seed="1" trial_seeds="14007285695612128188">
    <genome version="2">
      <lrf orientation="250" range="1" threshold="231" />
      <horizontal>
        <sin>
          <add>
            <cos>
              <sub>
                <segment_id />
                <time />
              </sub>
            </cos>
            <lrf />
          </add>
        </sin>
      </horizontal>
      <vertical>
        <div>
          <sin>
            <sin>
              <div>
                <div>
                  <adf />
                  <lrf />
                </div>
                <sin>
                  <const value="0.2786028121176878" />
                </sin>
              </div>
            </sin>
          </sin>
          <add>
            <sin>
              <div>
                <mul>
                  <pi />
                  <const value="1.9939655207306533" />
                </mul>
                <mul>
                  <const value="1.9501260607691027" />
                  <pi />
                </mul>
              </div>
            </sin>
            <cos>
              <mul>
                <sin>
                  <lrf />
                </sin>
                <add>
                  <pi />
                  <lrf />
                </add>
              </mul>
            </cos>
          </add>
        </div>
      </vertical>
    </genome>
  </entry>
</hall_of_fame>
