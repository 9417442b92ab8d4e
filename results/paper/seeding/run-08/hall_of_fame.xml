<?xml version="1.0" encoding="UTF-8"?>
<hall_of_fame version="1" size="10" aggregate="mean">
  <entry stage="2" rank="0" fitness="120" generation="20" index="106" scene="corridor" terrain="rough" map_seed="357768711112488152" trial_seeds="1860195361567879515">
    <genome version="2">
      <lrf orientation="58" range="19" threshold="31" />
      <horizontal>
        <sin>
          <sub>
            <time />
            <segment_id />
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
  <entry stage="2" rank="1" fitness="116.02855277745114" generation="0" index="2" scene="corridor" terrain="smooth" map_seed="1" trial_seeds="6293558902632411588">
    <genome version="2">
      <lrf orientation="32" range="212" threshold="31" />
      <horizontal>
        <sin>
          <add>
            <time />
            <segment_id />
          </add>
        </sin>
      </horizontal>
      <vertical>
        <div>
          <adf />
          <mul>
            <cos>
              <const value="1.8547841075177847" />
            </cos>
            <div>
              <segment_id />
              <pi />
            </div>
          </mul>
        </div>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="2" fitness="86.69784965234416" generation="0" index="1" scene="corridor" terrain="smooth" map_seed="1" trial_seeds="6293558902632411588">
    <genome version="2">
      <lrf orientation="32" range="212" threshold="31" />
      <horizontal>
        <sin>
          <add>
            <time />
            <segment_id />
          </add>
        </sin>
      </horizontal>
      <vertical>
        <div>
          <adf />
          <sub>
            <mul>
              <const value="0.28012461003483424" />
              <sin>
                <cos>
                  <add>
                    <adf />
                    <const value="1.8570932130315354" />
                  </add>
                </cos>
              </sin>
            </mul>
            <add>
              <mul>
                <add>
                  <add>
                    <pi />
                    <adf />
                  </add>
                  <sin>
                    <time />
                  </sin>
                </add>
                <sin>
                  <cos>
                    <const value="1.8547841075177847" />
                  </cos>
                </sin>
              </mul>
              <segment_id />
            </add>
          </sub>
        </div>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="3" fitness="82.84738183576998" generation="18" index="54" scene="corridor" terrain="rough" map_seed="7783283474792797621" trial_seeds="17972488656772898789">
    <genome version="2">
      <lrf orientation="125" range="121" threshold="168" />
      <horizontal>
        <div>
          <div>
            <div>
              <mul>
                <segment_id />
                <segment_id />
              </mul>
              <sin>
                <time />
              </sin>
            </div>
            <mul>
              <sin>
                <pi />
              </sin>
              <mul>
                <segment_id />
                <lrf />
              </mul>
            </mul>
          </div>
          <cos>
            <add>
              <sub>
                <segment_id />
                <time />
              </sub>
              <add>
                <const value="0.3982570657009896" />
                <pi />
              </add>
            </add>
          </cos>
        </div>
      </horizontal>
      <vertical>
        <mul>
          <div>
            <time />
            <segment_id />
          </div>
          <mul>
            <sub>
              <const value="0.4208792364069869" />
              <const value="0.9791484525193546" />
            </sub>
            <mul>
              <const value="1.3834521524755325" />
              <adf />
            </mul>
          </mul>
        </mul>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="4" fitness="74.54856097957351" generation="19" index="173" scene="corridor" terrain="rough" map_seed="1265725780556111322" trial_seeds="1399936257145705796">
    <genome version="2">
      <lrf orientation="58" range="251" threshold="202" />
      <horizontal>
        <cos>
          <sub>
            <time />
            <segment_id />
          </sub>
        </cos>
      </horizontal>
      <vertical>
        <add>
          <add>
            <add>
              <sub>
                <segment_id />
                <time />
              </sub>
              <mul>
                <time />
                <lrf />
              </mul>
            </add>
            <sin>
              <sin>
                <time />
              </sin>
            </sin>
          </add>
          <div>
            <time />
            <div>
              <adf />
              <pi />
            </div>
          </div>
        </add>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="5" fitness="74.49287491599792" generation="18" index="163" scene="corridor" terrain="rough" map_seed="7783283474792797621" trial_seeds="17972488656772898789">
    <genome version="2">
      <lrf orientation="58" range="251" threshold="27" />
      <horizontal>
        <cos>
          <sub>
            <time />
            <segment_id />
          </sub>
        </cos>
      </horizontal>
      <vertical>
        <add>
          <add>
            <add>
              <sub>
                <segment_id />
                <time />
              </sub>
              <mul>
                <time />
                <lrf />
              </mul>
            </add>
            <sin>
              <sin>
                <time />
              </sin>
            </sin>
          </add>
          <div>
            <time />
            <div>
              <adf />
              <pi />
            </div>
          </div>
        </add>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="6" fitness="72.56182507446029" generation="0" index="0" scene="corridor" terrain="smooth" map_seed="1" trial_seeds="6293558902632411588">
    <genome version="2">
      <lrf orientation="32" range="212" threshold="31" />
      <horizontal>
        <sin>
          <add>
            <time />
            <segment_id />
          </add>
        </sin>
      </horizontal>
      <vertical>
        <div>
          <adf />
          <sub>
            <mul>
              <const value="0.28012461003483424" />
              <cos>
                <const value="1.8547841075177847" />
              </cos>
            </mul>
            <sin>
              <const value="0.8589021330268731" />
            </sin>
          </sub>
        </div>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="7" fitness="69.40508973342244" generation="15" index="29" scene="corridor" terrain="rough" map_seed="4811230653781344008" trial_seeds="13021570539417538697">
    <genome version="2">
      <lrf orientation="58" range="19" threshold="168" />
      <horizontal>
        <sin>
          <sub>
            <time />
            <segment_id />
          </sub>
        </sin>
      </horizontal>
      <vertical>
        <adf />
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="8" fitness="68.79953632905969" generation="12" index="2" scene="corridor" terrain="rough" map_seed="5731758173026248582" trial_seeds="5025993327130035267">
    <genome version="2">
      <lrf orientation="58" range="121" threshold="168" />
      <horizontal>
        <add>
          <lrf />
          <mul>
            <cos>
              <sub>
                <time />
                <segment_id />
              </sub>
            </cos>
            <const value="1.8836967252191121" />
          </mul>
        </add>
      </horizontal>
      <vertical>
        <mul>
          <sub>
            <const value="0.4208792364069869" />
            <const value="0.9791484525193546" />
          </sub>
          <mul>
            <const value="1.3834521524755325" />
            <adf />
          </mul>
        </mul>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="9" fitness="67.33944583747818" generation="15" index="104" scene="corridor" terrain="rough" map_seed="4811230653781344008" trial_seeds="13021570539417538697">
    <genome version="2">
      <lrf orientation="125" range="212" threshold="27" />
      <horizontal>
        <sin>
          <sub>
            <time />
            <segment_id />
          </sub>
        </sin>
      </horizontal>
      <vertical>
        <div>
          <time />
          <div>
            <adf />
            <pi />
          </div>
        </div>
      </vertical>
    </genome>
  </entry>
</hall_of_fame>
