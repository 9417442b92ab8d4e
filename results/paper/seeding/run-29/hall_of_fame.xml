<?xml version="1.0" encoding="UTF-8"?>
<hall_of_fame version="1" size="10" aggregate="mean">
  <entry stage="2" rank="0" fitness="113.33299118248355" generation="33" index="9" scene="corridor" terrain="rough" map_seed="8627822640495109181" trial_seeds="1341011376975728193">
    <genome version="2">
      <lrf orientation="114" range="234" threshold="103" />
      <horizontal>
        <cos>
          <sub>
            <time />
            <segment_id />
          </sub>
        </cos>
      </horizontal>
      <vertical>
        <div>
          <sin>
            <add>
              <pi />
              <adf />
            </add>
          </sin>
          <div>
            <div>
              <segment_id />
              <pi />
            </div>
            <div>
              <segment_id />
              <pi />
            </div>
          </div>
        </div>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="1" fitness="113.33299118248355" generation="33" index="20" scene="corridor" terrain="rough" map_seed="8627822640495109181" trial_seeds="1341011376975728193">
    <genome version="2">
      <lrf orientation="114" range="31" threshold="48" />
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
          <add>
            <pi />
            <adf />
          </add>
        </sin>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="2" fitness="113.33299118248355" generation="33" index="91" scene="corridor" terrain="rough" map_seed="8627822640495109181" trial_seeds="1341011376975728193">
    <genome version="2">
      <lrf orientation="114" range="234" threshold="6" />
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
          <add>
            <pi />
            <adf />
          </add>
        </sin>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="3" fitness="113.33299118248355" generation="33" index="156" scene="corridor" terrain="rough" map_seed="8627822640495109181" trial_seeds="1341011376975728193">
    <genome version="2">
      <lrf orientation="114" range="124" threshold="48" />
      <horizontal>
        <cos>
          <sub>
            <time />
            <segment_id />
          </sub>
        </cos>
      </horizontal>
      <vertical>
        <div>
          <sin>
            <add>
              <pi />
              <adf />
            </add>
          </sin>
          <div>
            <div>
              <segment_id />
              <pi />
            </div>
            <div>
              <segment_id />
              <pi />
            </div>
          </div>
        </div>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="4" fitness="113.33299118248355" generation="33" index="186" scene="corridor" terrain="rough" map_seed="8627822640495109181" trial_seeds="1341011376975728193">
    <genome version="2">
      <lrf orientation="114" range="124" threshold="103" />
      <horizontal>
        <cos>
          <sub>
            <time />
            <segment_id />
          </sub>
        </cos>
      </horizontal>
      <vertical>
        <div>
          <sin>
            <add>
              <pi />
              <adf />
            </add>
          </sin>
          <div>
            <div>
              <segment_id />
              <pi />
            </div>
            <div>
              <segment_id />
              <pi />
            </div>
          </div>
        </div>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="5" fitness="106.68018907516667" generation="18" index="1" scene="corridor" terrain="rough" map_seed="6362930170518694901" trial_seeds="9499869136151738867">
    <genome version="2">
      <lrf orientation="114" range="25" threshold="108" />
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
          <add>
            <pi />
            <adf />
          </add>
        </sin>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="6" fitness="106.68018907516667" generation="18" index="98" scene="corridor" terrain="rough" map_seed="6362930170518694901" trial_seeds="9499869136151738867">
    <genome version="2">
      <lrf orientation="114" range="124" threshold="60" />
      <horizontal>
        <cos>
          <sub>
            <time />
            <segment_id />
          </sub>
        </cos>
      </horizontal>
      <vertical>
        <div>
          <sin>
            <add>
              <pi />
              <adf />
            </add>
          </sin>
          <div>
            <adf />
            <adf />
          </div>
        </div>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="7" fitness="106.28778866612822" generation="37" index="0" scene="corridor" terrain="rough" map_seed="3436368582172112275" trial_seeds="5790074607767577793">
    <genome version="2">
      <lrf orientation="5" range="31" threshold="6" />
      <horizontal>
        <div>
          <pi />
          <div>
            <pi />
            <cos>
              <sub>
                <time />
                <segment_id />
              </sub>
            </cos>
          </div>
        </div>
      </horizontal>
      <vertical>
        <sin>
          <add>
            <pi />
            <add>
              <pi />
              <adf />
            </add>
          </add>
        </sin>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="8" fitness="106.28778866612822" generation="37" index="103" scene="corridor" terrain="rough" map_seed="3436368582172112275" trial_seeds="5790074607767577793">
    <genome version="2">
      <lrf orientation="5" range="31" threshold="48" />
      <horizontal>
        <div>
          <pi />
          <div>
            <pi />
            <cos>
              <sub>
                <time />
                <segment_id />
              </sub>
            </cos>
          </div>
        </div>
      </horizontal>
      <vertical>
        <sin>
          <add>
            <pi />
            <add>
              <pi />
              <adf />
            </add>
          </add>
        </sin>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="9" fitness="100.70899588735209" generation="26" index="166" scene="corridor" terrain="rough" map_seed="4394053055925011739" trial_seeds="12613441640144974685">
    <genome version="2">
      <lrf orientation="114" range="124" threshold="108" />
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
          <add>
            <pi />
            <adf />
          </add>
        </sin>
      </vertical>
    </genome>
  </entry>
</hall_of_fame>
