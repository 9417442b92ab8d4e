<?xml version="1.0" encoding="UTF-8"?>
<hall_of_fame version="1" size="10" aggregate="mean">
  <entry stage="2" rank="0" fitness="120" generation="10" index="27" scene="corridor" terrain="rough" map_seed="4533911187659352655" trial_seeds="1634637812550992868">
    <genome version="2">
      <lrf orientation="205" range="223" threshold="68" />
      <horizontal>
        <sin>
          <sin>
            <sub>
              <segment_id />
              <time />
            </sub>
          </sin>
        </sin>
      </horizontal>
      <vertical>
        <adf />
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="1" fitness="120" generation="10" index="57" scene="corridor" terrain="rough" map_seed="4533911187659352655" trial_seeds="1634637812550992868">
    <genome version="2">
      <lrf orientation="21" range="239" threshold="23" />
      <horizontal>
        <sin>
          <sin>
            <sub>
              <segment_id />
              <time />
            </sub>
          </sin>
        </sin>
      </horizontal>
      <vertical>
        <adf />
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="2" fitness="120" generation="10" index="148" scene="corridor" terrain="rough" map_seed="4533911187659352655" trial_seeds="1634637812550992868">
    <genome version="2">
      <lrf orientation="247" range="14" threshold="66" />
      <horizontal>
        <sin>
          <sin>
            <sub>
              <segment_id />
              <time />
            </sub>
          </sin>
        </sin>
      </horizontal>
      <vertical>
        <adf />
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="3" fitness="120" generation="10" index="170" scene="corridor" terrain="rough" map_seed="4533911187659352655" trial_seeds="1634637812550992868">
    <genome version="2">
      <lrf orientation="205" range="1" threshold="157" />
      <horizontal>
        <div>
          <sub>
            <cos>
              <sin>
                <time />
              </sin>
            </cos>
            <time />
          </sub>
          <div>
            <sin>
              <sub>
                <segment_id />
                <time />
              </sub>
            </sin>
            <mul>
              <segment_id />
              <time />
            </mul>
          </div>
        </div>
      </horizontal>
      <vertical>
        <add>
          <sin>
            <add>
              <pi />
              <mul>
                <sub>
                  <const value="0.7613721702407301" />
                  <segment_id />
                </sub>
                <div>
                  <mul>
                    <sub>
                      <adf />
                      <time />
                    </sub>
                    <div>
                      <adf />
                      <time />
                    </div>
                  </mul>
                  <add>
                    <adf />
                    <cos>
                      <lrf />
                    </cos>
                  </add>
                </div>
              </mul>
            </add>
          </sin>
          <adf />
        </add>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="4" fitness="91.75332829321869" generation="6" index="91" scene="corridor" terrain="rough" map_seed="2443827325646310360" trial_seeds="15720249890924344298">
    <genome version="2">
      <lrf orientation="205" range="1" threshold="86" />
      <horizontal>
        <div>
          <sub>
            <cos>
              <sin>
                <time />
              </sin>
            </cos>
            <time />
          </sub>
          <div>
            <sin>
              <sub>
                <segment_id />
                <time />
              </sub>
            </sin>
            <mul>
              <segment_id />
              <time />
            </mul>
          </div>
        </div>
      </horizontal>
      <vertical>
        <mul>
          <adf />
          <pi />
        </mul>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="5" fitness="90.01771855094012" generation="8" index="2" scene="corridor" terrain="rough" map_seed="2592524790659893714" trial_seeds="6103221790667974404">
    <genome version="2">
      <lrf orientation="205" range="34" threshold="187" />
      <horizontal>
        <div>
          <sub>
            <cos>
              <sin>
                <time />
              </sin>
            </cos>
            <time />
          </sub>
          <div>
            <sin>
              <sub>
                <segment_id />
                <time />
              </sub>
            </sin>
            <add>
              <time />
              <lrf />
            </add>
          </div>
        </div>
      </horizontal>
      <vertical>
        <adf />
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="6" fitness="87.9313041790001" generation="7" index="143" scene="corridor" terrain="rough" map_seed="698201764797402878" trial_seeds="2706661024488716244">
    <genome version="2">
      <lrf orientation="205" range="1" threshold="157" />
      <horizontal>
        <div>
          <sub>
            <cos>
              <cos>
                <sin>
                  <time />
                </sin>
              </cos>
            </cos>
            <time />
          </sub>
          <div>
            <sin>
              <sub>
                <segment_id />
                <time />
              </sub>
            </sin>
            <mul>
              <segment_id />
              <time />
            </mul>
          </div>
        </div>
      </horizontal>
      <vertical>
        <add>
          <sin>
            <add>
              <pi />
              <mul>
                <sub>
                  <mul>
                    <sin>
                      <pi />
                    </sin>
                    <div>
                      <const value="0.9355706272699194" />
                      <const value="0.15788084867051677" />
                    </div>
                  </mul>
                  <add>
                    <sin>
                      <adf />
                    </sin>
                    <cos>
                      <lrf />
                    </cos>
                  </add>
                </sub>
                <div>
                  <adf />
                  <add>
                    <add>
                      <const value="0.45223555587407205" />
                      <const value="1.8959226745772326" />
                    </add>
                    <cos>
                      <lrf />
                    </cos>
                  </add>
                </div>
              </mul>
            </add>
          </sin>
          <adf />
        </add>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="7" fitness="86.43614952832574" generation="2" index="0" scene="corridor" terrain="rough" map_seed="6471496322548707211" trial_seeds="3540451052556157244">
    <genome version="2">
      <lrf orientation="205" range="1" threshold="157" />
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
          <adf />
        </sin>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="8" fitness="86.43614952832574" generation="2" index="1" scene="corridor" terrain="rough" map_seed="6471496322548707211" trial_seeds="3540451052556157244">
    <genome version="2">
      <lrf orientation="205" range="1" threshold="61" />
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
          <adf />
        </sin>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="9" fitness="84.93008109252848" generation="8" index="109" scene="corridor" terrain="rough" map_seed="2592524790659893714" trial_seeds="6103221790667974404">
    <genome version="2">
      <lrf orientation="205" range="1" threshold="157" />
      <horizontal>
        <div>
          <sub>
            <segment_id />
            <time />
          </sub>
          <div>
            <sin>
              <sub>
                <segment_id />
                <time />
              </sub>
            </sin>
            <sub>
              <segment_id />
              <time />
            </sub>
          </div>
        </div>
      </horizontal>
      <vertical>
        <add>
          <const value="0.6166391669910043" />
          <adf />
        </add>
      </vertical>
    </genome>
  </entry>
</hall_of_fame>
