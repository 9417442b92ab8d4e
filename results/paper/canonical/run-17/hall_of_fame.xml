<?xml version="1.0" encoding="UTF-8"?>
<hall_of_fame version="1" size="10" aggregate="mean">
  <entry stage="2" rank="0" fitness="120" generation="17" index="119" scene="corridor" terrain="rough" map_seed="4175594405220652492" trial_seeds="7264924396572433944">
    <genome version="2">
      <lrf orientation="137" range="20" threshold="248" />
      <horizontal>
        <cos>
          <sub>
            <segment_id />
            <time />
          </sub>
        </cos>
      </horizontal>
      <vertical>
        <add>
          <add>
            <lrf />
            <time />
          </add>
          <sub>
            <adf />
            <time />
          </sub>
        </add>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="1" fitness="90.70978096737127" generation="12" index="67" scene="corridor" terrain="rough" map_seed="3068948536476658451" trial_seeds="13898059885827845230">
    <genome version="2">
      <lrf orientation="137" range="20" threshold="46" />
      <horizontal>
        <cos>
          <sub>
            <segment_id />
            <time />
          </sub>
        </cos>
      </horizontal>
      <vertical>
        <add>
          <add>
            <mul>
              <lrf />
              <adf />
            </mul>
            <time />
          </add>
          <sub>
            <adf />
            <time />
          </sub>
        </add>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="2" fitness="90.61042040778582" generation="12" index="0" scene="corridor" terrain="rough" map_seed="3068948536476658451" trial_seeds="13898059885827845230">
    <genome version="2">
      <lrf orientation="137" range="20" threshold="252" />
      <horizontal>
        <cos>
          <sub>
            <segment_id />
            <time />
          </sub>
        </cos>
      </horizontal>
      <vertical>
        <add>
          <add>
            <mul>
              <lrf />
              <adf />
            </mul>
            <time />
          </add>
          <sub>
            <adf />
            <time />
          </sub>
        </add>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="3" fitness="80.48935508200108" generation="16" index="114" scene="corridor" terrain="rough" map_seed="1764525473108662295" trial_seeds="9953366867590543661">
    <genome version="2">
      <lrf orientation="137" range="20" threshold="248" />
      <horizontal>
        <cos>
          <sub>
            <segment_id />
            <time />
          </sub>
        </cos>
      </horizontal>
      <vertical>
        <add>
          <add>
            <mul>
              <lrf />
              <adf />
            </mul>
            <time />
          </add>
          <sub>
            <adf />
            <time />
          </sub>
        </add>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="4" fitness="79.96019052182734" generation="6" index="1" scene="corridor" terrain="rough" map_seed="2171657168449566136" trial_seeds="2189816783862763172">
    <genome version="2">
      <lrf orientation="137" range="20" threshold="233" />
      <horizontal>
        <cos>
          <sub>
            <segment_id />
            <time />
          </sub>
        </cos>
      </horizontal>
      <vertical>
        <add>
          <add>
            <adf />
            <time />
          </add>
          <sub>
            <adf />
            <time />
          </sub>
        </add>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="5" fitness="79.96019052182734" generation="6" index="2" scene="corridor" terrain="rough" map_seed="2171657168449566136" trial_seeds="2189816783862763172">
    <genome version="2">
      <lrf orientation="137" range="113" threshold="85" />
      <horizontal>
        <cos>
          <sub>
            <segment_id />
            <time />
          </sub>
        </cos>
      </horizontal>
      <vertical>
        <add>
          <add>
            <adf />
            <time />
          </add>
          <sub>
            <adf />
            <time />
          </sub>
        </add>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="6" fitness="79.96019052182734" generation="6" index="35" scene="corridor" terrain="rough" map_seed="2171657168449566136" trial_seeds="2189816783862763172">
    <genome version="2">
      <lrf orientation="137" range="156" threshold="172" />
      <horizontal>
        <cos>
          <sub>
            <segment_id />
            <time />
          </sub>
        </cos>
      </horizontal>
      <vertical>
        <add>
          <add>
            <adf />
            <time />
          </add>
          <sub>
            <adf />
            <time />
          </sub>
        </add>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="7" fitness="79.96019052182734" generation="6" index="71" scene="corridor" terrain="rough" map_seed="2171657168449566136" trial_seeds="2189816783862763172">
    <genome version="2">
      <lrf orientation="137" range="234" threshold="57" />
      <horizontal>
        <cos>
          <sub>
            <segment_id />
            <time />
          </sub>
        </cos>
      </horizontal>
      <vertical>
        <add>
          <add>
            <adf />
            <time />
          </add>
          <sub>
            <adf />
            <time />
          </sub>
        </add>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="8" fitness="72.85732035621385" generation="14" index="168" scene="corridor" terrain="rough" map_seed="5065525810449437002" trial_seeds="6727849280513349542">
    <genome version="2">
      <lrf orientation="137" range="20" threshold="247" />
      <horizontal>
        <cos>
          <sub>
            <segment_id />
            <time />
          </sub>
        </cos>
      </horizontal>
      <vertical>
        <add>
          <add>
            <mul>
              <lrf />
              <adf />
            </mul>
            <time />
          </add>
          <sub>
            <adf />
            <time />
          </sub>
        </add>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="9" fitness="72.55164792126133" generation="12" index="48" scene="corridor" terrain="rough" map_seed="3068948536476658451" trial_seeds="13898059885827845230">
    <genome version="2">
      <lrf orientation="230" range="196" threshold="170" />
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
        <add>
          <sin>
            <adf />
          </sin>
          <lrf />
        </add>
      </vertical>
    </genome>
  </entry>
</hall_of_fame>
