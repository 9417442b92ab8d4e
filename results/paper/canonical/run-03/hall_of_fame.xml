<?xml version="1.0" encoding="UTF-8"?>
<hall_of_fame version="1" size="10" aggregate="mean">
  <entry stage="2" rank="0" fitness="120" generation="45" index="28" scene="corridor" terrain="rough" map_seed="2086242032304101739" trial_seeds="7421789866488007781">
    <genome version="2">
      <lrf orientation="110" range="5" threshold="6" />
      <horizontal>
        <cos>
          <sub>
            <time />
            <segment_id />
          </sub>
        </cos>
      </horizontal>
      <vertical>
        <sub>
          <adf />
          <lrf />
        </sub>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="1" fitness="120" generation="45" index="44" scene="corridor" terrain="rough" map_seed="2086242032304101739" trial_seeds="7421789866488007781">
    <genome version="2">
      <lrf orientation="110" range="5" threshold="13" />
      <horizontal>
        <cos>
          <sub>
            <time />
            <segment_id />
          </sub>
        </cos>
      </horizontal>
      <vertical>
        <sub>
          <adf />
          <lrf />
        </sub>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="2" fitness="101.66595103937196" generation="31" index="185" scene="corridor" terrain="rough" map_seed="8808117216383475728" trial_seeds="215468606938086945">
    <genome version="2">
      <lrf orientation="110" range="144" threshold="6" />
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
  <entry stage="2" rank="3" fitness="96.23094253517075" generation="27" index="155" scene="corridor" terrain="rough" map_seed="1424855493289410470" trial_seeds="15584576373743501706">
    <genome version="2">
      <lrf orientation="110" range="229" threshold="6" />
      <horizontal>
        <cos>
          <add>
            <sub>
              <time />
              <segment_id />
            </sub>
            <cos>
              <pi />
            </cos>
          </add>
        </cos>
      </horizontal>
      <vertical>
        <adf />
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="4" fitness="96.23094253517075" generation="27" index="177" scene="corridor" terrain="rough" map_seed="1424855493289410470" trial_seeds="15584576373743501706">
    <genome version="2">
      <lrf orientation="110" range="229" threshold="13" />
      <horizontal>
        <cos>
          <add>
            <sub>
              <time />
              <segment_id />
            </sub>
            <cos>
              <pi />
            </cos>
          </add>
        </cos>
      </horizontal>
      <vertical>
        <adf />
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="5" fitness="95.70014616248525" generation="20" index="195" scene="corridor" terrain="rough" map_seed="4111634768940098727" trial_seeds="10402780553437743535">
    <genome version="2">
      <lrf orientation="73" range="144" threshold="12" />
      <horizontal>
        <mul>
          <const value="1.5186257340588971" />
          <cos>
            <add>
              <sub>
                <time />
                <segment_id />
              </sub>
              <cos>
                <pi />
              </cos>
            </add>
          </cos>
        </mul>
      </horizontal>
      <vertical>
        <adf />
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="6" fitness="91.0393052219678" generation="35" index="0" scene="corridor" terrain="rough" map_seed="6681148299660396763" trial_seeds="10788879285775333050">
    <genome version="2">
      <lrf orientation="110" range="144" threshold="13" />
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
          <time />
          <div>
            <time />
            <adf />
          </div>
        </div>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="7" fitness="91.0393052219678" generation="35" index="1" scene="corridor" terrain="rough" map_seed="6681148299660396763" trial_seeds="10788879285775333050">
    <genome version="2">
      <lrf orientation="60" range="144" threshold="13" />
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
          <time />
          <div>
            <time />
            <adf />
          </div>
        </div>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="8" fitness="91.0393052219678" generation="35" index="86" scene="corridor" terrain="rough" map_seed="6681148299660396763" trial_seeds="10788879285775333050">
    <genome version="2">
      <lrf orientation="110" range="5" threshold="13" />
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
          <time />
          <div>
            <time />
            <adf />
          </div>
        </div>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="9" fitness="91.0393052219678" generation="35" index="168" scene="corridor" terrain="rough" map_seed="6681148299660396763" trial_seeds="10788879285775333050">
    <genome version="2">
      <lrf orientation="110" range="5" threshold="6" />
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
          <time />
          <div>
            <time />
            <adf />
          </div>
        </div>
      </vertical>
    </genome>
  </entry>
</hall_of_fame>
