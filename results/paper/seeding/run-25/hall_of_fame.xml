<?xml version="1.0" encoding="UTF-8"?>
<hall_of_fame version="1" size="10" aggregate="mean">
  <entry stage="2" rank="0" fitness="120" generation="9" index="2" scene="corridor" terrain="rough" map_seed="3232780708445784113" trial_seeds="14514041110081923649">
    <genome version="2">
      <lrf orientation="247" range="49" threshold="218" />
      <horizontal>
        <cos>
          <sub>
            <sub>
              <add>
                <segment_id />
                <const value="1.3494788778532478" />
              </add>
              <add>
                <time />
                <const value="0.14722239729410602" />
              </add>
            </sub>
            <sub>
              <add>
                <const value="0.8824258038188026" />
                <const value="1.2875397266270878" />
              </add>
              <sin>
                <const value="1.6736099521759045" />
              </sin>
            </sub>
          </sub>
        </cos>
      </horizontal>
      <vertical>
        <adf />
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="1" fitness="83.57523169704895" generation="0" index="2" scene="corridor" terrain="smooth" map_seed="1" trial_seeds="7166675327087712511">
    <genome version="2">
      <lrf orientation="53" range="56" threshold="244" />
      <horizontal>
        <sin>
          <sub>
            <time />
            <segment_id />
          </sub>
        </sin>
      </horizontal>
      <vertical>
        <mul>
          <add>
            <div>
              <const value="0.8933165294695695" />
              <adf />
            </div>
            <add>
              <time />
              <adf />
            </add>
          </add>
          <adf />
        </mul>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="2" fitness="78.17356301628863" generation="4" index="0" scene="corridor" terrain="rough" map_seed="3687062202438109523" trial_seeds="15955149130600581703">
    <genome version="2">
      <lrf orientation="252" range="74" threshold="169" />
      <horizontal>
        <cos>
          <sub>
            <time />
            <segment_id />
          </sub>
        </cos>
      </horizontal>
      <vertical>
        <sin>
          <adf />
        </sin>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="3" fitness="78.17356301628863" generation="4" index="1" scene="corridor" terrain="rough" map_seed="3687062202438109523" trial_seeds="15955149130600581703">
    <genome version="2">
      <lrf orientation="252" range="224" threshold="169" />
      <horizontal>
        <cos>
          <sub>
            <time />
            <segment_id />
          </sub>
        </cos>
      </horizontal>
      <vertical>
        <sin>
          <adf />
        </sin>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="4" fitness="78.17356301628863" generation="4" index="2" scene="corridor" terrain="rough" map_seed="3687062202438109523" trial_seeds="15955149130600581703">
    <genome version="2">
      <lrf orientation="252" range="224" threshold="138" />
      <horizontal>
        <cos>
          <sub>
            <time />
            <segment_id />
          </sub>
        </cos>
      </horizontal>
      <vertical>
        <sin>
          <adf />
        </sin>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="5" fitness="78.17356301628863" generation="4" index="3" scene="corridor" terrain="rough" map_seed="3687062202438109523" trial_seeds="15955149130600581703">
    <genome version="2">
      <lrf orientation="252" range="224" threshold="184" />
      <horizontal>
        <cos>
          <sub>
            <time />
            <segment_id />
          </sub>
        </cos>
      </horizontal>
      <vertical>
        <sin>
          <adf />
        </sin>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="6" fitness="78.17356301628863" generation="4" index="41" scene="corridor" terrain="rough" map_seed="3687062202438109523" trial_seeds="15955149130600581703">
    <genome version="2">
      <lrf orientation="252" range="33" threshold="237" />
      <horizontal>
        <cos>
          <sub>
            <time />
            <segment_id />
          </sub>
        </cos>
      </horizontal>
      <vertical>
        <sin>
          <adf />
        </sin>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="7" fitness="75.90847009636173" generation="8" index="60" scene="corridor" terrain="rough" map_seed="3583625788725156308" trial_seeds="7064147676040412815">
    <genome version="2">
      <lrf orientation="252" range="139" threshold="56" />
      <horizontal>
        <cos>
          <sub>
            <time />
            <segment_id />
          </sub>
        </cos>
      </horizontal>
      <vertical>
        <adf />
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="8" fitness="75.90847009636173" generation="8" index="166" scene="corridor" terrain="rough" map_seed="3583625788725156308" trial_seeds="7064147676040412815">
    <genome version="2">
      <lrf orientation="252" range="224" threshold="184" />
      <horizontal>
        <cos>
          <sub>
            <time />
            <segment_id />
          </sub>
        </cos>
      </horizontal>
      <vertical>
        <adf />
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="9" fitness="72.83719621549979" generation="7" index="133" scene="corridor" terrain="rough" map_seed="6876837702162543795" trial_seeds="15837121503699732573">
    <genome version="2">
      <lrf orientation="53" range="33" threshold="56" />
      <horizontal>
        <sin>
          <sub>
            <time />
            <segment_id />
          </sub>
        </sin>
      </horizontal>
      <vertical>
        <mul>
          <add>
            <div>
              <const value="0.8933165294695695" />
              <adf />
            </div>
            <add>
              <time />
              <adf />
            </add>
          </add>
          <adf />
        </mul>
      </vertical>
    </genome>
  </entry>
</hall_of_fame>
