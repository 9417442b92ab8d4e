<?xml version="1.0" encoding="UTF-8"?>
<hall_of_fame version="1" size="10" aggregate="mean">
  <entry stage="2" rank="0" fitness="120" generation="41" index="0" scene="corridor" terrain="rough" map_seed="3565043947353755329" trial_seeds="7343645078367972828">
    <genome version="2">
      <lrf orientation="64" range="80" threshold="83" />
      <horizontal>
        <cos>
          <sub>
            <segment_id />
            <time />
          </sub>
        </cos>
      </horizontal>
      <vertical>
        <sin>
          <sub>
            <sin>
              <pi />
            </sin>
            <sin>
              <adf />
            </sin>
          </sub>
        </sin>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="1" fitness="120" generation="41" index="1" scene="corridor" terrain="rough" map_seed="3565043947353755329" trial_seeds="7343645078367972828">
    <genome version="2">
      <lrf orientation="64" range="85" threshold="45" />
      <horizontal>
        <cos>
          <sub>
            <segment_id />
            <time />
          </sub>
        </cos>
      </horizontal>
      <vertical>
        <sin>
          <sub>
            <sin>
              <pi />
            </sin>
            <sin>
              <adf />
            </sin>
          </sub>
        </sin>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="2" fitness="120" generation="41" index="80" scene="corridor" terrain="rough" map_seed="3565043947353755329" trial_seeds="7343645078367972828">
    <genome version="2">
      <lrf orientation="64" range="80" threshold="89" />
      <horizontal>
        <cos>
          <sub>
            <segment_id />
            <time />
          </sub>
        </cos>
      </horizontal>
      <vertical>
        <sin>
          <sub>
            <sin>
              <pi />
            </sin>
            <sin>
              <adf />
            </sin>
          </sub>
        </sin>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="3" fitness="120" generation="41" index="173" scene="corridor" terrain="rough" map_seed="3565043947353755329" trial_seeds="7343645078367972828">
    <genome version="2">
      <lrf orientation="64" range="80" threshold="20" />
      <horizontal>
        <cos>
          <sub>
            <segment_id />
            <time />
          </sub>
        </cos>
      </horizontal>
      <vertical>
        <sin>
          <sub>
            <sin>
              <pi />
            </sin>
            <sin>
              <adf />
            </sin>
          </sub>
        </sin>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="4" fitness="118.60977558534944" generation="5" index="2" scene="corridor" terrain="smooth" map_seed="1" trial_seeds="15662911320747434221">
    <genome version="2">
      <lrf orientation="16" range="240" threshold="218" />
      <horizontal>
        <cos>
          <sub>
            <segment_id />
            <time />
          </sub>
        </cos>
      </horizontal>
      <vertical>
        <sin>
          <add>
            <cos>
              <add>
                <pi />
                <lrf />
              </add>
            </cos>
            <sub>
              <cos>
                <adf />
              </cos>
              <sub>
                <adf />
                <lrf />
              </sub>
            </sub>
          </add>
        </sin>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="5" fitness="88.32829740778533" generation="41" index="158" scene="corridor" terrain="rough" map_seed="3565043947353755329" trial_seeds="7343645078367972828">
    <genome version="2">
      <lrf orientation="64" range="137" threshold="222" />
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
          <sin>
            <sin>
              <div>
                <sub>
                  <sin>
                    <pi />
                  </sin>
                  <sin>
                    <pi />
                  </sin>
                </sub>
                <div>
                  <mul>
                    <segment_id />
                    <const value="0.27046440570490393" />
                  </mul>
                  <mul>
                    <pi />
                    <lrf />
                  </mul>
                </div>
              </div>
            </sin>
          </sin>
          <sub>
            <sin>
              <pi />
            </sin>
            <sub>
              <adf />
              <lrf />
            </sub>
          </sub>
        </sub>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="6" fitness="82.41563535426843" generation="39" index="68" scene="corridor" terrain="rough" map_seed="5257962442281074728" trial_seeds="13798202613098123362">
    <genome version="2">
      <lrf orientation="64" range="73" threshold="20" />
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
        <sub>
          <sin>
            <pi />
          </sin>
          <sin>
            <adf />
          </sin>
        </sub>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="7" fitness="82.40031044597004" generation="33" index="118" scene="corridor" terrain="rough" map_seed="2040207311415449796" trial_seeds="3288399805565836480">
    <genome version="2">
      <lrf orientation="64" range="85" threshold="176" />
      <horizontal>
        <cos>
          <sub>
            <segment_id />
            <time />
          </sub>
        </cos>
      </horizontal>
      <vertical>
        <sin>
          <add>
            <mul>
              <cos>
                <add>
                  <cos>
                    <time />
                  </cos>
                  <sin>
                    <div>
                      <sub>
                        <sin>
                          <pi />
                        </sin>
                        <sub>
                          <adf />
                          <lrf />
                        </sub>
                      </sub>
                      <div>
                        <mul>
                          <segment_id />
                          <const value="0.27046440570490393" />
                        </mul>
                        <sin>
                          <sin>
                            <segment_id />
                          </sin>
                        </sin>
                      </div>
                    </div>
                  </sin>
                </add>
              </cos>
              <cos>
                <sin>
                  <time />
                </sin>
              </cos>
            </mul>
            <div>
              <div>
                <sin>
                  <time />
                </sin>
                <div>
                  <lrf />
                  <time />
                </div>
              </div>
              <sub>
                <sin>
                  <pi />
                </sin>
                <sin>
                  <adf />
                </sin>
              </sub>
            </div>
          </add>
        </sin>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="8" fitness="81.17897454451615" generation="40" index="98" scene="corridor" terrain="rough" map_seed="5258586868751993107" trial_seeds="10218081609466271392">
    <genome version="2">
      <lrf orientation="64" range="73" threshold="45" />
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
        <sub>
          <sin>
            <pi />
          </sin>
          <sin>
            <adf />
          </sin>
        </sub>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="9" fitness="80.69278236033645" generation="28" index="76" scene="corridor" terrain="rough" map_seed="288981445436707420" trial_seeds="8722564720107083338">
    <genome version="2">
      <lrf orientation="64" range="74" threshold="161" />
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
          <sin>
            <pi />
          </sin>
          <sin>
            <adf />
          </sin>
        </sub>
      </vertical>
    </genome>
  </entry>
</hall_of_fame>
