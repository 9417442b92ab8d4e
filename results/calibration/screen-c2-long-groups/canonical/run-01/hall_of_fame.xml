<?xml version="1.0" encoding="UTF-8"?>
<hall_of_fame version="1" size="10" aggregate="mean">
  <entry stage="2" rank="0" fitness="49.32972451945476" generation="30" index="0" scene="corridor" terrain="smooth" map_seed="1" trial_seeds="11662506546839080046">
    <genome version="2">
      <lrf orientation="190" range="175" threshold="59" />
      <horizontal>
        <cos>
          <time />
        </cos>
      </horizontal>
      <vertical>
        <add>
          <adf />
          <lrf />
        </add>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="1" fitness="48.98991672489629" generation="23" index="9" scene="corridor" terrain="smooth" map_seed="1" trial_seeds="900924185656751100">
    <genome version="2">
      <lrf orientation="190" range="175" threshold="59" />
      <horizontal>
        <cos>
          <time />
        </cos>
      </horizontal>
      <vertical>
        <sin>
          <add>
            <sin>
              <lrf />
            </sin>
            <lrf />
          </add>
        </sin>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="2" fitness="47.17573884927213" generation="36" index="47" scene="corridor" terrain="smooth" map_seed="1" trial_seeds="15622829197375777845">
    <genome version="2">
      <lrf orientation="190" range="175" threshold="59" />
      <horizontal>
        <cos>
          <time />
        </cos>
      </horizontal>
      <vertical>
        <sin>
          <sin>
            <mul>
              <add>
                <adf />
                <lrf />
              </add>
              <sin>
                <add>
                  <adf />
                  <lrf />
                </add>
              </sin>
            </mul>
          </sin>
        </sin>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="3" fitness="45.37323392587081" generation="0" index="20" scene="corridor" terrain="smooth" map_seed="1" trial_seeds="5836790462948544677">
    <genome version="2">
      <lrf orientation="39" range="108" threshold="138" />
      <horizontal>
        <sin>
          <time />
        </sin>
      </horizontal>
      <vertical>
        <sub>
          <pi />
          <segment_id />
        </sub>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="4" fitness="44.83897682210613" generation="19" index="4" scene="corridor" terrain="smooth" map_seed="1" trial_seeds="3357831985827426034">
    <genome version="2">
      <lrf orientation="190" range="175" threshold="61" />
      <horizontal>
        <cos>
          <time />
        </cos>
      </horizontal>
      <vertical>
        <cos>
          <div>
            <add>
              <adf />
              <lrf />
            </add>
            <sin>
              <mul>
                <add>
                  <adf />
                  <lrf />
                </add>
                <sin>
                  <add>
                    <sin>
                      <segment_id />
                    </sin>
                    <div>
                      <time />
                      <pi />
                    </div>
                  </add>
                </sin>
              </mul>
            </sin>
          </div>
        </cos>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="5" fitness="43.323837936044235" generation="24" index="6" scene="corridor" terrain="smooth" map_seed="1" trial_seeds="10838828891784109924">
    <genome version="2">
      <lrf orientation="190" range="175" threshold="61" />
      <horizontal>
        <cos>
          <time />
        </cos>
      </horizontal>
      <vertical>
        <add>
          <adf />
          <lrf />
        </add>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="6" fitness="42.539605928245976" generation="34" index="30" scene="corridor" terrain="smooth" map_seed="1" trial_seeds="11054365598441393749">
    <genome version="2">
      <lrf orientation="190" range="175" threshold="59" />
      <horizontal>
        <cos>
          <time />
        </cos>
      </horizontal>
      <vertical>
        <sin>
          <sin>
            <lrf />
          </sin>
        </sin>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="7" fitness="42.52902868084724" generation="31" index="34" scene="corridor" terrain="smooth" map_seed="1" trial_seeds="10973421478017170652">
    <genome version="2">
      <lrf orientation="190" range="175" threshold="59" />
      <horizontal>
        <cos>
          <time />
        </cos>
      </horizontal>
      <vertical>
        <sin>
          <sin>
            <mul>
              <add>
                <adf />
                <lrf />
              </add>
              <sin>
                <add>
                  <sin>
                    <segment_id />
                  </sin>
                  <div>
                    <sin>
                      <add>
                        <sin>
                          <add>
                            <sin>
                              <lrf />
                            </sin>
                            <lrf />
                          </add>
                        </sin>
                        <lrf />
                      </add>
                    </sin>
                    <pi />
                  </div>
                </add>
              </sin>
            </mul>
          </sin>
        </sin>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="8" fitness="42.26846680151756" generation="7" index="26" scene="corridor" terrain="smooth" map_seed="1" trial_seeds="94057803649776564">
    <genome version="2">
      <lrf orientation="226" range="113" threshold="59" />
      <horizontal>
        <sub>
          <div>
            <sin>
              <div>
                <cos>
                  <time />
                </cos>
                <mul>
                  <const value="0.928737500809282" />
                  <pi />
                </mul>
              </div>
            </sin>
            <cos>
              <sin>
                <add>
                  <segment_id />
                  <segment_id />
                </add>
              </sin>
            </cos>
          </div>
          <cos>
            <mul>
              <const value="0.8526783715476183" />
              <mul>
                <const value="1.4183523712169568" />
                <sub>
                  <mul>
                    <pi />
                    <lrf />
                  </mul>
                  <cos>
                    <lrf />
                  </cos>
                </sub>
              </mul>
            </mul>
          </cos>
        </sub>
      </horizontal>
      <vertical>
        <cos>
          <div>
            <sub>
              <add>
                <mul>
                  <add>
                    <adf />
                    <mul>
                      <segment_id />
                      <const value="0.8832800084877857" />
                    </mul>
                  </add>
                  <lrf />
                </mul>
                <div>
                  <pi />
                  <segment_id />
                </div>
              </add>
              <lrf />
            </sub>
            <sin>
              <mul>
                <cos>
                  <pi />
                </cos>
                <sin>
                  <time />
                </sin>
              </mul>
            </sin>
          </div>
        </cos>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="9" fitness="41.80099939123004" generation="31" index="27" scene="corridor" terrain="smooth" map_seed="1" trial_seeds="10973421478017170652">
    <genome version="2">
      <lrf orientation="190" range="175" threshold="59" />
      <horizontal>
        <cos>
          <time />
        </cos>
      </horizontal>
      <vertical>
        <sin>
          <lrf />
        </sin>
      </vertical>
    </genome>
  </entry>
</hall_of_fame>
