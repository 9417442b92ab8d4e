<?xml version="1.0" encoding="UTF-8"?>
<hall_of_fame version="1" size="10" aggregate="mean">
  <entry stage="2" rank="0" fitness="120" generation="23" index="196" scene="corridor" terrain="rough" map_seed="4547450397037158145" trial_seeds="2295365958075406573">
    <genome version="2">
      <lrf orientation="35" range="113" threshold="250" />
      <horizontal>
        <div>
          <cos>
            <div>
              <sub>
                <time />
                <segment_id />
              </sub>
              <cos>
                <pi />
              </cos>
            </div>
          </cos>
          <cos>
            <cos>
              <cos>
                <mul>
                  <div>
                    <lrf />
                    <add>
                      <lrf />
                      <const value="0.8666037506893314" />
                    </add>
                  </div>
                  <const value="0.6041209279578854" />
                </mul>
              </cos>
            </cos>
          </cos>
        </div>
      </horizontal>
      <vertical>
        <add>
          <adf />
          <const value="0.017993797101497844" />
        </add>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="1" fitness="98.40653106140937" generation="20" index="1" scene="corridor" terrain="rough" map_seed="1803512440862661457" trial_seeds="8288288289302553204">
    <genome version="2">
      <lrf orientation="35" range="245" threshold="11" />
      <horizontal>
        <div>
          <cos>
            <div>
              <sub>
                <time />
                <segment_id />
              </sub>
              <cos>
                <pi />
              </cos>
            </div>
          </cos>
          <cos>
            <cos>
              <cos>
                <mul>
                  <div>
                    <lrf />
                    <add>
                      <lrf />
                      <const value="0.8666037506893314" />
                    </add>
                  </div>
                  <const value="0.6041209279578854" />
                </mul>
              </cos>
            </cos>
          </cos>
        </div>
      </horizontal>
      <vertical>
        <sin>
          <add>
            <adf />
            <const value="0.017993797101497844" />
          </add>
        </sin>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="2" fitness="96.43256766314639" generation="1" index="1" scene="corridor" terrain="smooth" map_seed="1" trial_seeds="18259815884376010106">
    <genome version="2">
      <lrf orientation="99" range="203" threshold="52" />
      <horizontal>
        <sin>
          <cos>
            <sub>
              <time />
              <segment_id />
            </sub>
          </cos>
        </sin>
      </horizontal>
      <vertical>
        <sub>
          <mul>
            <sin>
              <const value="0.2887678296043079" />
            </sin>
            <add>
              <const value="0.6067239322661584" />
              <adf />
            </add>
          </mul>
          <cos>
            <add>
              <adf />
              <adf />
            </add>
          </cos>
        </sub>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="3" fitness="95.6132056133537" generation="21" index="29" scene="corridor" terrain="rough" map_seed="8003005680306406048" trial_seeds="2320986284653409900">
    <genome version="2">
      <lrf orientation="35" range="117" threshold="11" />
      <horizontal>
        <div>
          <cos>
            <div>
              <sub>
                <time />
                <segment_id />
              </sub>
              <cos>
                <pi />
              </cos>
            </div>
          </cos>
          <cos>
            <cos>
              <cos>
                <mul>
                  <div>
                    <lrf />
                    <add>
                      <lrf />
                      <const value="0.8666037506893314" />
                    </add>
                  </div>
                  <const value="0.6041209279578854" />
                </mul>
              </cos>
            </cos>
          </cos>
        </div>
      </horizontal>
      <vertical>
        <sin>
          <add>
            <adf />
            <const value="0.017993797101497844" />
          </add>
        </sin>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="4" fitness="88.64677418591307" generation="22" index="2" scene="corridor" terrain="rough" map_seed="6420613695432209649" trial_seeds="8309294619413121004">
    <genome version="2">
      <lrf orientation="35" range="245" threshold="11" />
      <horizontal>
        <div>
          <cos>
            <div>
              <sub>
                <time />
                <segment_id />
              </sub>
              <cos>
                <pi />
              </cos>
            </div>
          </cos>
          <cos>
            <cos>
              <cos>
                <mul>
                  <segment_id />
                  <segment_id />
                </mul>
              </cos>
            </cos>
          </cos>
        </div>
      </horizontal>
      <vertical>
        <sin>
          <add>
            <adf />
            <const value="0.017993797101497844" />
          </add>
        </sin>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="5" fitness="88.64677418591307" generation="22" index="3" scene="corridor" terrain="rough" map_seed="6420613695432209649" trial_seeds="8309294619413121004">
    <genome version="2">
      <lrf orientation="35" range="245" threshold="82" />
      <horizontal>
        <div>
          <cos>
            <div>
              <sub>
                <time />
                <segment_id />
              </sub>
              <cos>
                <pi />
              </cos>
            </div>
          </cos>
          <cos>
            <cos>
              <cos>
                <mul>
                  <segment_id />
                  <segment_id />
                </mul>
              </cos>
            </cos>
          </cos>
        </div>
      </horizontal>
      <vertical>
        <sin>
          <add>
            <adf />
            <const value="0.017993797101497844" />
          </add>
        </sin>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="6" fitness="81.0379424799384" generation="22" index="10" scene="corridor" terrain="rough" map_seed="6420613695432209649" trial_seeds="8309294619413121004">
    <genome version="2">
      <lrf orientation="35" range="245" threshold="11" />
      <horizontal>
        <div>
          <cos>
            <div>
              <sub>
                <time />
                <segment_id />
              </sub>
              <cos>
                <pi />
              </cos>
            </div>
          </cos>
          <cos>
            <cos>
              <cos>
                <mul>
                  <div>
                    <lrf />
                    <add>
                      <lrf />
                      <const value="0.8666037506893314" />
                    </add>
                  </div>
                  <const value="0.6041209279578854" />
                </mul>
              </cos>
            </cos>
          </cos>
        </div>
      </horizontal>
      <vertical>
        <sin>
          <sin>
            <add>
              <adf />
              <const value="0.017993797101497844" />
            </add>
          </sin>
        </sin>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="7" fitness="79.66508719872215" generation="6" index="0" scene="corridor" terrain="rough" map_seed="6530366110299787857" trial_seeds="9389511135439210689">
    <genome version="2">
      <lrf orientation="193" range="216" threshold="173" />
      <horizontal>
        <mul>
          <div>
            <add>
              <lrf />
              <const value="0.8666037506893314" />
            </add>
            <sub>
              <pi />
              <lrf />
            </sub>
          </div>
          <add>
            <div>
              <pi />
              <segment_id />
            </div>
            <cos>
              <pi />
            </cos>
          </add>
        </mul>
      </horizontal>
      <vertical>
        <cos>
          <sub>
            <const value="1.8332356334902797" />
            <add>
              <time />
              <segment_id />
            </add>
          </sub>
        </cos>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="8" fitness="73.15698994291817" generation="17" index="12" scene="corridor" terrain="rough" map_seed="6710749019053875138" trial_seeds="4061573572907927701">
    <genome version="2">
      <lrf orientation="193" range="245" threshold="11" />
      <horizontal>
        <mul>
          <div>
            <add>
              <cos>
                <segment_id />
              </cos>
              <cos>
                <pi />
              </cos>
            </add>
            <sub>
              <pi />
              <lrf />
            </sub>
          </div>
          <mul>
            <lrf />
            <cos>
              <pi />
            </cos>
          </mul>
        </mul>
      </horizontal>
      <vertical>
        <cos>
          <sub>
            <const value="1.8332356334902797" />
            <add>
              <time />
              <segment_id />
            </add>
          </sub>
        </cos>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="9" fitness="71.5622832394552" generation="20" index="66" scene="corridor" terrain="rough" map_seed="1803512440862661457" trial_seeds="8288288289302553204">
    <genome version="2">
      <lrf orientation="35" range="117" threshold="11" />
      <horizontal>
        <sin>
          <add>
            <sub>
              <lrf />
              <pi />
            </sub>
            <add>
              <segment_id />
              <time />
            </add>
          </add>
        </sin>
      </horizontal>
      <vertical>
        <sin>
          <add>
            <adf />
            <const value="0.017993797101497844" />
          </add>
        </sin>
      </vertical>
    </genome>
  </entry>
</hall_of_fame>
