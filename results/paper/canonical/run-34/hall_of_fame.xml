<?xml version="1.0" encoding="UTF-8"?>
<hall_of_fame version="1" size="10" aggregate="mean">
  <entry stage="2" rank="0" fitness="120" generation="39" index="0" scene="corridor" terrain="rough" map_seed="8630763895673620323" trial_seeds="10818000722703284727">
    <genome version="2">
      <lrf orientation="152" range="242" threshold="143" />
      <horizontal>
        <sin>
          <sin>
            <sin>
              <cos>
                <add>
                  <time />
                  <segment_id />
                </add>
              </cos>
            </sin>
          </sin>
        </sin>
      </horizontal>
      <vertical>
        <sin>
          <sub>
            <adf />
            <pi />
          </sub>
        </sin>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="1" fitness="95.22764802005389" generation="33" index="79" scene="corridor" terrain="rough" map_seed="2080605785423273128" trial_seeds="5717592224272076736">
    <genome version="2">
      <lrf orientation="152" range="76" threshold="222" />
      <horizontal>
        <sin>
          <sin>
            <sub>
              <time />
              <segment_id />
            </sub>
          </sin>
        </sin>
      </horizontal>
      <vertical>
        <sin>
          <sub>
            <sin>
              <sin>
                <sub>
                  <segment_id />
                  <time />
                </sub>
              </sin>
            </sin>
            <pi />
          </sub>
        </sin>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="2" fitness="94.59998922967527" generation="34" index="75" scene="corridor" terrain="rough" map_seed="8942781331258717010" trial_seeds="18241257556112184134">
    <genome version="2">
      <lrf orientation="152" range="76" threshold="143" />
      <horizontal>
        <sin>
          <sin>
            <sin>
              <sin>
                <sin>
                  <sub>
                    <time />
                    <segment_id />
                  </sub>
                </sin>
              </sin>
            </sin>
          </sin>
        </sin>
      </horizontal>
      <vertical>
        <sin>
          <sub>
            <adf />
            <pi />
          </sub>
        </sin>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="3" fitness="94.59998922967527" generation="34" index="155" scene="corridor" terrain="rough" map_seed="8942781331258717010" trial_seeds="18241257556112184134">
    <genome version="2">
      <lrf orientation="152" range="242" threshold="222" />
      <horizontal>
        <sin>
          <sin>
            <sin>
              <sin>
                <sin>
                  <sub>
                    <time />
                    <segment_id />
                  </sub>
                </sin>
              </sin>
            </sin>
          </sin>
        </sin>
      </horizontal>
      <vertical>
        <sin>
          <sub>
            <adf />
            <pi />
          </sub>
        </sin>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="4" fitness="88.85665279053941" generation="39" index="102" scene="corridor" terrain="rough" map_seed="8630763895673620323" trial_seeds="10818000722703284727">
    <genome version="2">
      <lrf orientation="152" range="63" threshold="222" />
      <horizontal>
        <sin>
          <sin>
            <sin>
              <sin>
                <sub>
                  <time />
                  <segment_id />
                </sub>
              </sin>
            </sin>
          </sin>
        </sin>
      </horizontal>
      <vertical>
        <sin>
          <sin>
            <sub>
              <adf />
              <pi />
            </sub>
          </sin>
        </sin>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="5" fitness="88.85665279053941" generation="39" index="110" scene="corridor" terrain="rough" map_seed="8630763895673620323" trial_seeds="10818000722703284727">
    <genome version="2">
      <lrf orientation="152" range="242" threshold="222" />
      <horizontal>
        <sin>
          <sin>
            <sin>
              <sin>
                <sub>
                  <time />
                  <segment_id />
                </sub>
              </sin>
            </sin>
          </sin>
        </sin>
      </horizontal>
      <vertical>
        <sin>
          <sin>
            <sub>
              <adf />
              <pi />
            </sub>
          </sin>
        </sin>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="6" fitness="88.35362626856582" generation="31" index="167" scene="corridor" terrain="rough" map_seed="7844860669139448083" trial_seeds="1595380001970447839">
    <genome version="2">
      <lrf orientation="152" range="234" threshold="222" />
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
          <sub>
            <adf />
            <pi />
          </sub>
        </sin>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="7" fitness="87.37174254400712" generation="36" index="166" scene="corridor" terrain="rough" map_seed="2711542443877222423" trial_seeds="13687237767473551689">
    <genome version="2">
      <lrf orientation="152" range="110" threshold="222" />
      <horizontal>
        <sin>
          <sin>
            <sin>
              <sin>
                <cos>
                  <add>
                    <time />
                    <segment_id />
                  </add>
                </cos>
              </sin>
            </sin>
          </sin>
        </sin>
      </horizontal>
      <vertical>
        <sin>
          <sub>
            <adf />
            <pi />
          </sub>
        </sin>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="8" fitness="85.10213167692409" generation="35" index="140" scene="corridor" terrain="rough" map_seed="7122880373031031351" trial_seeds="9368290596667092089">
    <genome version="2">
      <lrf orientation="152" range="233" threshold="210" />
      <horizontal>
        <sin>
          <sin>
            <sub>
              <time />
              <segment_id />
            </sub>
          </sin>
        </sin>
      </horizontal>
      <vertical>
        <sin>
          <add>
            <mul>
              <adf />
              <lrf />
            </mul>
            <sub>
              <adf />
              <pi />
            </sub>
          </add>
        </sin>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="9" fitness="84.6579965825682" generation="26" index="96" scene="corridor" terrain="rough" map_seed="8147041359109956069" trial_seeds="18101567327651801010">
    <genome version="2">
      <lrf orientation="152" range="234" threshold="210" />
      <horizontal>
        <sin>
          <sin>
            <cos>
              <sub>
                <time />
                <segment_id />
              </sub>
            </cos>
          </sin>
        </sin>
      </horizontal>
      <vertical>
        <sin>
          <sub>
            <sub>
              <adf />
              <pi />
            </sub>
            <pi />
          </sub>
        </sin>
      </vertical>
    </genome>
  </entry>
</hall_of_fame>
