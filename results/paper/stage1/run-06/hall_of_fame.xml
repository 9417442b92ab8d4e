<?xml version="1.0" encoding="UTF-8"?>
<hall_of_fame version="1" size="10" aggregate="mean">
  <entry stage="1" rank="0" fitness="319.7754176925266" generation="20" index="53" scene="plain" terrain="smooth" map_seed="1" trial_seeds="14257771410963835112">
    <genome version="2">
      <lrf orientation="171" range="237" threshold="122" />
      <horizontal>
        <sin>
          <sub>
            <segment_id />
            <time />
          </sub>
        </sin>
      </horizontal>
      <vertical>
        <sin>
          <sub>
            <const value="0.01023457760407176" />
            <adf />
          </sub>
        </sin>
      </vertical>
    </genome>
  </entry>
  <entry stage="1" rank="1" fitness="292.1870322551952" generation="18" index="142" scene="plain" terrain="smooth" map_seed="1" trial_seeds="16226536626388197604">
    <genome version="2">
      <lrf orientation="53" range="195" threshold="92" />
      <horizontal>
        <sin>
          <sub>
            <segment_id />
            <time />
          </sub>
        </sin>
      </horizontal>
      <vertical>
        <sin>
          <sub>
            <const value="0.01023457760407176" />
            <adf />
          </sub>
        </sin>
      </vertical>
    </genome>
  </entry>
  <entry stage="1" rank="2" fitness="288.1908661988995" generation="31" index="0" scene="plain" terrain="smooth" map_seed="1" trial_seeds="5593048043911879765">
    <genome version="2">
      <lrf orientation="187" range="228" threshold="170" />
      <horizontal>
        <div>
          <sin>
            <sub>
              <segment_id />
              <time />
            </sub>
          </sin>
          <sin>
            <const value="0.7873451913972782" />
          </sin>
        </div>
      </horizontal>
      <vertical>
        <sin>
          <sub>
            <const value="0.01023457760407176" />
            <adf />
          </sub>
        </sin>
      </vertical>
    </genome>
  </entry>
  <entry stage="1" rank="3" fitness="277.10352512524423" generation="35" index="3" scene="plain" terrain="smooth" map_seed="1" trial_seeds="9447519558673345451">
    <genome version="2">
      <lrf orientation="205" range="1" threshold="157" />
      <horizontal>
        <div>
          <sub>
            <cos>
              <sin>
                <time />
              </sin>
            </cos>
            <time />
          </sub>
          <div>
            <sin>
              <sub>
                <segment_id />
                <time />
              </sub>
            </sin>
            <add>
              <sin>
                <div>
                  <cos>
                    <sin>
                      <segment_id />
                    </sin>
                  </cos>
                  <const value="0.7873451913972782" />
                </div>
              </sin>
              <sub>
                <segment_id />
                <time />
              </sub>
            </add>
          </div>
        </div>
      </horizontal>
      <vertical>
        <sub>
          <sub>
            <cos>
              <sub>
                <const value="0.01023457760407176" />
                <adf />
              </sub>
            </cos>
            <sub>
              <const value="0.01023457760407176" />
              <adf />
            </sub>
          </sub>
          <pi />
        </sub>
      </vertical>
    </genome>
  </entry>
  <entry stage="1" rank="4" fitness="263.8235574084295" generation="38" index="128" scene="plain" terrain="smooth" map_seed="1" trial_seeds="15650008770862654359">
    <genome version="2">
      <lrf orientation="94" range="14" threshold="115" />
      <horizontal>
        <sin>
          <sub>
            <segment_id />
            <time />
          </sub>
        </sin>
      </horizontal>
      <vertical>
        <sub>
          <const value="0.01023457760407176" />
          <adf />
        </sub>
      </vertical>
    </genome>
  </entry>
  <entry stage="1" rank="5" fitness="247.12790416720347" generation="24" index="148" scene="plain" terrain="smooth" map_seed="1" trial_seeds="7760259611842534507">
    <genome version="2">
      <lrf orientation="187" range="228" threshold="170" />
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
        <sin>
          <sub>
            <const value="0.01023457760407176" />
            <adf />
          </sub>
        </sin>
      </vertical>
    </genome>
  </entry>
  <entry stage="1" rank="6" fitness="226.8747293232686" generation="29" index="126" scene="plain" terrain="smooth" map_seed="1" trial_seeds="11956052870423780026">
    <genome version="2">
      <lrf orientation="187" range="228" threshold="170" />
      <horizontal>
        <mul>
          <const value="1.1602832251717623" />
          <sin>
            <sub>
              <segment_id />
              <time />
            </sub>
          </sin>
        </mul>
      </horizontal>
      <vertical>
        <sin>
          <sub>
            <const value="0.01023457760407176" />
            <adf />
          </sub>
        </sin>
      </vertical>
    </genome>
  </entry>
  <entry stage="1" rank="7" fitness="226.57639752753255" generation="39" index="185" scene="plain" terrain="smooth" map_seed="1" trial_seeds="3180738242800615333">
    <genome version="2">
      <lrf orientation="205" range="1" threshold="157" />
      <horizontal>
        <sin>
          <sub>
            <segment_id />
            <time />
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
  <entry stage="1" rank="8" fitness="215.9836412558083" generation="22" index="50" scene="plain" terrain="smooth" map_seed="1" trial_seeds="3988889576559370972">
    <genome version="2">
      <lrf orientation="53" range="195" threshold="92" />
      <horizontal>
        <div>
          <sin>
            <div>
              <pi />
              <segment_id />
            </div>
          </sin>
          <sin>
            <sin>
              <sub>
                <segment_id />
                <time />
              </sub>
            </sin>
          </sin>
        </div>
      </horizontal>
      <vertical>
        <adf />
      </vertical>
    </genome>
  </entry>
  <entry stage="1" rank="9" fitness="203.98366663019928" generation="34" index="86" scene="plain" terrain="smooth" map_seed="1" trial_seeds="13077522191478095206">
    <genome version="2">
      <lrf orientation="205" range="1" threshold="157" />
      <horizontal>
        <div>
          <sub>
            <cos>
              <sin>
                <time />
              </sin>
            </cos>
            <time />
          </sub>
          <div>
            <sin>
              <sub>
                <segment_id />
                <time />
              </sub>
            </sin>
            <mul>
              <segment_id />
              <time />
            </mul>
          </div>
        </div>
      </horizontal>
      <vertical>
        <adf />
      </vertical>
    </genome>
  </entry>
</hall_of_fame>
