<?xml version="1.0" encoding="UTF-8"?>
<hall_of_fame version="1" size="10" aggregate="mean">
  <entry stage="2" rank="0" fitness="120" generation="15" index="2" scene="corridor" terrain="rough" map_seed="8663750611741641520" trial_seeds="16094504257336072936">
    <genome version="2">
      <lrf orientation="111" range="168" threshold="18" />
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
          <mul>
            <sub>
              <const value="1.7659376371759838" />
              <lrf />
            </sub>
            <sin>
              <adf />
            </sin>
          </mul>
        </sin>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="1" fitness="109.09815374448569" generation="13" index="168" scene="corridor" terrain="rough" map_seed="2834773422711273896" trial_seeds="8484180048197700211">
    <genome version="2">
      <lrf orientation="121" range="54" threshold="18" />
      <horizontal>
        <cos>
          <sub>
            <add>
              <segment_id />
              <time />
            </add>
            <sin>
              <sin>
                <const value="1.8716686566112428" />
              </sin>
            </sin>
          </sub>
        </cos>
      </horizontal>
      <vertical>
        <adf />
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="2" fitness="100.2745538211903" generation="1" index="1" scene="corridor" terrain="smooth" map_seed="1" trial_seeds="11913350350199632431">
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
  <entry stage="2" rank="3" fitness="95.9992604495984" generation="15" index="119" scene="corridor" terrain="rough" map_seed="8663750611741641520" trial_seeds="16094504257336072936">
    <genome version="2">
      <lrf orientation="183" range="171" threshold="22" />
      <horizontal>
        <sin>
          <add>
            <segment_id />
            <time />
          </add>
        </sin>
      </horizontal>
      <vertical>
        <mul>
          <mul>
            <sin>
              <adf />
            </sin>
            <mul>
              <adf />
              <pi />
            </mul>
          </mul>
          <sin>
            <adf />
          </sin>
        </mul>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="4" fitness="91.03804321279281" generation="14" index="14" scene="corridor" terrain="rough" map_seed="4011258514326563407" trial_seeds="561817795795253135">
    <genome version="2">
      <lrf orientation="121" range="208" threshold="22" />
      <horizontal>
        <cos>
          <sub>
            <add>
              <segment_id />
              <time />
            </add>
            <sin>
              <sin>
                <const value="1.8716686566112428" />
              </sin>
            </sin>
          </sub>
        </cos>
      </horizontal>
      <vertical>
        <adf />
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="5" fitness="89.96357845105912" generation="15" index="118" scene="corridor" terrain="rough" map_seed="8663750611741641520" trial_seeds="16094504257336072936">
    <genome version="2">
      <lrf orientation="183" range="168" threshold="81" />
      <horizontal>
        <cos>
          <sub>
            <pi />
            <sub>
              <add>
                <segment_id />
                <time />
              </add>
              <div>
                <time />
                <time />
              </div>
            </sub>
          </sub>
        </cos>
      </horizontal>
      <vertical>
        <mul>
          <sub>
            <const value="1.7659376371759838" />
            <lrf />
          </sub>
          <sin>
            <adf />
          </sin>
        </mul>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="6" fitness="82.10494124607845" generation="9" index="9" scene="corridor" terrain="rough" map_seed="1048178068188167746" trial_seeds="15887674375812454580">
    <genome version="2">
      <lrf orientation="183" range="168" threshold="81" />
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
        <mul>
          <sub>
            <const value="1.7659376371759838" />
            <lrf />
          </sub>
          <sin>
            <adf />
          </sin>
        </mul>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="7" fitness="81.19387036816637" generation="7" index="75" scene="corridor" terrain="rough" map_seed="1223771842456763942" trial_seeds="5537958756899530122">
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
        <sin>
          <adf />
        </sin>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="8" fitness="79.91246167404077" generation="14" index="172" scene="corridor" terrain="rough" map_seed="4011258514326563407" trial_seeds="561817795795253135">
    <genome version="2">
      <lrf orientation="183" range="208" threshold="49" />
      <horizontal>
        <sin>
          <add>
            <segment_id />
            <time />
          </add>
        </sin>
      </horizontal>
      <vertical>
        <mul>
          <sub>
            <const value="1.7659376371759838" />
            <lrf />
          </sub>
          <adf />
        </mul>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="9" fitness="77.66445660839133" generation="4" index="98" scene="corridor" terrain="rough" map_seed="753404837242897485" trial_seeds="11920816679795753031">
    <genome version="2">
      <lrf orientation="227" range="190" threshold="22" />
      <horizontal>
        <cos>
          <add>
            <segment_id />
            <time />
          </add>
        </cos>
      </horizontal>
      <vertical>
        <sin>
          <sin>
            <mul>
              <adf />
              <cos>
                <lrf />
              </cos>
            </mul>
          </sin>
        </sin>
      </vertical>
    </genome>
  </entry>
</hall_of_fame>
