<?xml version="1.0" encoding="UTF-8"?>
<hall_of_fame version="1" size="10" aggregate="mean">
  <entry stage="2" rank="0" fitness="120" generation="42" index="87" scene="corridor" terrain="rough" map_seed="7874253825315559613" trial_seeds="9280901357863485033">
    <genome version="2">
      <lrf orientation="231" range="70" threshold="240" />
      <horizontal>
        <add>
          <lrf />
          <sin>
            <add>
              <time />
              <segment_id />
            </add>
          </sin>
        </add>
      </horizontal>
      <vertical>
        <adf />
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="1" fitness="104.05379963680723" generation="37" index="187" scene="corridor" terrain="rough" map_seed="4447651676726875381" trial_seeds="3517661050000053275">
    <genome version="2">
      <lrf orientation="45" range="70" threshold="47" />
      <horizontal>
        <cos>
          <add>
            <lrf />
            <add>
              <time />
              <segment_id />
            </add>
          </add>
        </cos>
      </horizontal>
      <vertical>
        <sin>
          <adf />
        </sin>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="2" fitness="97.78472238170343" generation="32" index="55" scene="corridor" terrain="rough" map_seed="3134736658750937451" trial_seeds="1842021674202617310">
    <genome version="2">
      <lrf orientation="219" range="70" threshold="178" />
      <horizontal>
        <cos>
          <add>
            <lrf />
            <add>
              <time />
              <segment_id />
            </add>
          </add>
        </cos>
      </horizontal>
      <vertical>
        <sin>
          <adf />
        </sin>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="3" fitness="94.8422457275432" generation="42" index="114" scene="corridor" terrain="rough" map_seed="7874253825315559613" trial_seeds="9280901357863485033">
    <genome version="2">
      <lrf orientation="219" range="70" threshold="178" />
      <horizontal>
        <cos>
          <add>
            <lrf />
            <add>
              <time />
              <segment_id />
            </add>
          </add>
        </cos>
      </horizontal>
      <vertical>
        <adf />
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="4" fitness="91.893687776702" generation="38" index="30" scene="corridor" terrain="rough" map_seed="6487172502674785600" trial_seeds="13005099456821037979">
    <genome version="2">
      <lrf orientation="219" range="70" threshold="163" />
      <horizontal>
        <cos>
          <add>
            <lrf />
            <add>
              <time />
              <segment_id />
            </add>
          </add>
        </cos>
      </horizontal>
      <vertical>
        <sin>
          <adf />
        </sin>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="5" fitness="85.24419319402219" generation="36" index="87" scene="corridor" terrain="rough" map_seed="7512567045386665940" trial_seeds="13212093878793784731">
    <genome version="2">
      <lrf orientation="219" range="93" threshold="56" />
      <horizontal>
        <cos>
          <add>
            <lrf />
            <add>
              <time />
              <segment_id />
            </add>
          </add>
        </cos>
      </horizontal>
      <vertical>
        <sin>
          <adf />
        </sin>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="6" fitness="84.72369598550607" generation="39" index="33" scene="corridor" terrain="rough" map_seed="3706753693316586922" trial_seeds="2567422315255558327">
    <genome version="2">
      <lrf orientation="231" range="163" threshold="26" />
      <horizontal>
        <cos>
          <add>
            <time />
            <segment_id />
          </add>
        </cos>
      </horizontal>
      <vertical>
        <adf />
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="7" fitness="84.72369598550607" generation="39" index="36" scene="corridor" terrain="rough" map_seed="3706753693316586922" trial_seeds="2567422315255558327">
    <genome version="2">
      <lrf orientation="219" range="70" threshold="79" />
      <horizontal>
        <cos>
          <add>
            <time />
            <segment_id />
          </add>
        </cos>
      </horizontal>
      <vertical>
        <adf />
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="8" fitness="84.72369598550607" generation="39" index="58" scene="corridor" terrain="rough" map_seed="3706753693316586922" trial_seeds="2567422315255558327">
    <genome version="2">
      <lrf orientation="231" range="70" threshold="26" />
      <horizontal>
        <cos>
          <add>
            <time />
            <segment_id />
          </add>
        </cos>
      </horizontal>
      <vertical>
        <adf />
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="9" fitness="84.72369598550607" generation="39" index="75" scene="corridor" terrain="rough" map_seed="3706753693316586922" trial_seeds="2567422315255558327">
    <genome version="2">
      <lrf orientation="231" range="70" threshold="240" />
      <horizontal>
        <cos>
          <add>
            <time />
            <segment_id />
          </add>
        </cos>
      </horizontal>
      <vertical>
        <adf />
      </vertical>
    </genome>
  </entry>
</hall_of_fame>
