<?xml version="1.0" encoding="UTF-8"?>
<hall_of_fame version="1" size="10" aggregate="mean">
  <entry stage="2" rank="0" fitness="120" generation="15" index="197" scene="corridor" terrain="rough" map_seed="2115378767582575733" trial_seeds="5295700780568069830">
    <genome version="2">
      <lrf orientation="155" range="82" threshold="46" />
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
          <sin>
            <adf />
          </sin>
        </sin>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="1" fitness="113.61903387763104" generation="0" index="1" scene="corridor" terrain="smooth" map_seed="1" trial_seeds="9635387492659455600">
    <genome version="2">
      <lrf orientation="2" range="79" threshold="217" />
      <horizontal>
        <sub>
          <mul>
            <cos>
              <add>
                <time />
                <segment_id />
              </add>
            </cos>
            <time />
          </mul>
          <cos>
            <div>
              <div>
                <add>
                  <const value="0.2764240452381286" />
                  <segment_id />
                </add>
                <cos>
                  <time />
                </cos>
              </div>
              <add>
                <pi />
                <pi />
              </add>
            </div>
          </cos>
        </sub>
      </horizontal>
      <vertical>
        <add>
          <sin>
            <time />
          </sin>
          <div>
            <adf />
            <const value="1.9076688942968367" />
          </div>
        </add>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="2" fitness="106.4991394177588" generation="0" index="4" scene="corridor" terrain="smooth" map_seed="1" trial_seeds="9635387492659455600">
    <genome version="2">
      <lrf orientation="2" range="79" threshold="217" />
      <horizontal>
        <sub>
          <mul>
            <cos>
              <add>
                <time />
                <segment_id />
              </add>
            </cos>
            <time />
          </mul>
          <cos>
            <div>
              <div>
                <add>
                  <const value="0.2764240452381286" />
                  <segment_id />
                </add>
                <cos>
                  <time />
                </cos>
              </div>
              <add>
                <segment_id />
                <pi />
              </add>
            </div>
          </cos>
        </sub>
      </horizontal>
      <vertical>
        <div>
          <adf />
          <const value="1.9076688942968367" />
        </div>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="3" fitness="87.40833983303729" generation="14" index="24" scene="corridor" terrain="rough" map_seed="3519145023061477209" trial_seeds="3839565241153815754">
    <genome version="2">
      <lrf orientation="155" range="79" threshold="12" />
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
  <entry stage="2" rank="4" fitness="86.42889477368367" generation="10" index="15" scene="corridor" terrain="rough" map_seed="6734187427194277283" trial_seeds="1668512615338283170">
    <genome version="2">
      <lrf orientation="155" range="98" threshold="12" />
      <horizontal>
        <mul>
          <cos>
            <add>
              <time />
              <segment_id />
            </add>
          </cos>
          <time />
        </mul>
      </horizontal>
      <vertical>
        <adf />
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="5" fitness="82.8317504973143" generation="15" index="149" scene="corridor" terrain="rough" map_seed="2115378767582575733" trial_seeds="5295700780568069830">
    <genome version="2">
      <lrf orientation="155" range="27" threshold="21" />
      <horizontal>
        <sin>
          <add>
            <time />
            <segment_id />
          </add>
        </sin>
      </horizontal>
      <vertical>
        <sin>
          <sin>
            <add>
              <time />
              <segment_id />
            </add>
          </sin>
        </sin>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="6" fitness="82.8317504973143" generation="15" index="163" scene="corridor" terrain="rough" map_seed="2115378767582575733" trial_seeds="5295700780568069830">
    <genome version="2">
      <lrf orientation="155" range="82" threshold="131" />
      <horizontal>
        <sin>
          <add>
            <time />
            <segment_id />
          </add>
        </sin>
      </horizontal>
      <vertical>
        <sin>
          <sin>
            <add>
              <time />
              <segment_id />
            </add>
          </sin>
        </sin>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="7" fitness="69.814984517088" generation="7" index="2" scene="corridor" terrain="rough" map_seed="6466906180405396876" trial_seeds="9643218539536040280">
    <genome version="2">
      <lrf orientation="155" range="251" threshold="115" />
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
  <entry stage="2" rank="8" fitness="69.814984517088" generation="7" index="3" scene="corridor" terrain="rough" map_seed="6466906180405396876" trial_seeds="9643218539536040280">
    <genome version="2">
      <lrf orientation="155" range="232" threshold="238" />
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
  <entry stage="2" rank="9" fitness="69.814984517088" generation="7" index="117" scene="corridor" terrain="rough" map_seed="6466906180405396876" trial_seeds="9643218539536040280">
    <genome version="2">
      <lrf orientation="155" range="251" threshold="253" />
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
</hall_of_fame>
