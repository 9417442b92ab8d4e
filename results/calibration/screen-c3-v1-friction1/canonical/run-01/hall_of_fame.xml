<?xml version="1.0" encoding="UTF-8"?>
<hall_of_fame version="1" size="10" aggregate="mean">
  <entry stage="2" rank="0" fitness="61.23104810035159" generation="23" index="7" scene="corridor" terrain="smooth" map_seed="1" trial_seeds="900924185656751100">
    <genome version="2">
      <lrf orientation="39" range="222" threshold="61" />
      <horizontal>
        <sin>
          <time />
        </sin>
      </horizontal>
      <vertical>
        <mul>
          <mul>
            <cos>
              <mul>
                <add>
                  <sin>
                    <segment_id />
                  </sin>
                  <div>
                    <time />
                    <pi />
                  </div>
                </add>
                <sin>
                  <time />
                </sin>
              </mul>
            </cos>
            <sin>
              <time />
            </sin>
          </mul>
          <sin>
            <add>
              <sin>
                <segment_id />
              </sin>
              <div>
                <div>
                  <time />
                  <pi />
                </div>
                <pi />
              </div>
            </add>
          </sin>
        </mul>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="1" fitness="53.350793244315874" generation="18" index="43" scene="corridor" terrain="smooth" map_seed="1" trial_seeds="15069988004624344926">
    <genome version="2">
      <lrf orientation="190" range="113" threshold="61" />
      <horizontal>
        <sin>
          <time />
        </sin>
      </horizontal>
      <vertical>
        <sin>
          <mul>
            <segment_id />
            <sin>
              <mul>
                <cos>
                  <pi />
                </cos>
                <add>
                  <sin>
                    <segment_id />
                  </sin>
                  <div>
                    <time />
                    <pi />
                  </div>
                </add>
              </mul>
            </sin>
          </mul>
        </sin>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="2" fitness="52.763107573915974" generation="18" index="30" scene="corridor" terrain="smooth" map_seed="1" trial_seeds="15069988004624344926">
    <genome version="2">
      <lrf orientation="190" range="222" threshold="61" />
      <horizontal>
        <sin>
          <time />
        </sin>
      </horizontal>
      <vertical>
        <sin>
          <add>
            <add>
              <mul>
                <cos>
                  <pi />
                </cos>
                <add>
                  <mul>
                    <cos>
                      <pi />
                    </cos>
                    <add>
                      <sin>
                        <segment_id />
                      </sin>
                      <div>
                        <time />
                        <pi />
                      </div>
                    </add>
                  </mul>
                  <div>
                    <time />
                    <pi />
                  </div>
                </add>
              </mul>
              <sub>
                <pi />
                <segment_id />
              </sub>
            </add>
            <mul>
              <mul>
                <cos>
                  <pi />
                </cos>
                <sin>
                  <time />
                </sin>
              </mul>
              <add>
                <div>
                  <adf />
                  <pi />
                </div>
                <add>
                  <div>
                    <adf />
                    <pi />
                  </div>
                  <div>
                    <pi />
                    <segment_id />
                  </div>
                </add>
              </add>
            </mul>
          </add>
        </sin>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="3" fitness="48.96316680515528" generation="19" index="40" scene="corridor" terrain="smooth" map_seed="1" trial_seeds="3357831985827426034">
    <genome version="2">
      <lrf orientation="190" range="222" threshold="59" />
      <horizontal>
        <mul>
          <const value="0.8526783715476183" />
          <mul>
            <const value="1.4183523712169568" />
            <sin>
              <time />
            </sin>
          </mul>
        </mul>
      </horizontal>
      <vertical>
        <sin>
          <add>
            <add>
              <mul>
                <cos>
                  <pi />
                </cos>
                <add>
                  <sin>
                    <segment_id />
                  </sin>
                  <div>
                    <time />
                    <pi />
                  </div>
                </add>
              </mul>
              <sub>
                <pi />
                <segment_id />
              </sub>
            </add>
            <mul>
              <const value="1.0072206297673405" />
              <add>
                <div>
                  <adf />
                  <pi />
                </div>
                <add>
                  <div>
                    <adf />
                    <pi />
                  </div>
                  <div>
                    <pi />
                    <segment_id />
                  </div>
                </add>
              </add>
            </mul>
          </add>
        </sin>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="4" fitness="46.6136558728997" generation="16" index="4" scene="corridor" terrain="smooth" map_seed="1" trial_seeds="10679212406700345860">
    <genome version="2">
      <lrf orientation="190" range="222" threshold="61" />
      <horizontal>
        <sin>
          <time />
        </sin>
      </horizontal>
      <vertical>
        <sin>
          <add>
            <add>
              <mul>
                <cos>
                  <pi />
                </cos>
                <add>
                  <sin>
                    <segment_id />
                  </sin>
                  <div>
                    <time />
                    <pi />
                  </div>
                </add>
              </mul>
              <sub>
                <pi />
                <segment_id />
              </sub>
            </add>
            <mul>
              <const value="1.0072206297673405" />
              <add>
                <div>
                  <adf />
                  <pi />
                </div>
                <add>
                  <div>
                    <adf />
                    <pi />
                  </div>
                  <div>
                    <pi />
                    <segment_id />
                  </div>
                </add>
              </add>
            </mul>
          </add>
        </sin>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="5" fitness="46.6136558728997" generation="16" index="10" scene="corridor" terrain="smooth" map_seed="1" trial_seeds="10679212406700345860">
    <genome version="2">
      <lrf orientation="190" range="222" threshold="127" />
      <horizontal>
        <sin>
          <time />
        </sin>
      </horizontal>
      <vertical>
        <sin>
          <add>
            <add>
              <mul>
                <cos>
                  <pi />
                </cos>
                <add>
                  <sin>
                    <segment_id />
                  </sin>
                  <div>
                    <time />
                    <pi />
                  </div>
                </add>
              </mul>
              <sub>
                <pi />
                <segment_id />
              </sub>
            </add>
            <mul>
              <const value="1.0072206297673405" />
              <add>
                <div>
                  <adf />
                  <pi />
                </div>
                <add>
                  <div>
                    <adf />
                    <pi />
                  </div>
                  <div>
                    <pi />
                    <segment_id />
                  </div>
                </add>
              </add>
            </mul>
          </add>
        </sin>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="6" fitness="46.6136558728997" generation="16" index="18" scene="corridor" terrain="smooth" map_seed="1" trial_seeds="10679212406700345860">
    <genome version="2">
      <lrf orientation="190" range="222" threshold="59" />
      <horizontal>
        <sin>
          <time />
        </sin>
      </horizontal>
      <vertical>
        <sin>
          <add>
            <add>
              <mul>
                <cos>
                  <pi />
                </cos>
                <add>
                  <sin>
                    <segment_id />
                  </sin>
                  <div>
                    <time />
                    <pi />
                  </div>
                </add>
              </mul>
              <sub>
                <pi />
                <segment_id />
              </sub>
            </add>
            <mul>
              <const value="1.0072206297673405" />
              <add>
                <div>
                  <adf />
                  <pi />
                </div>
                <add>
                  <div>
                    <adf />
                    <pi />
                  </div>
                  <div>
                    <pi />
                    <segment_id />
                  </div>
                </add>
              </add>
            </mul>
          </add>
        </sin>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="7" fitness="45.31695824203667" generation="20" index="30" scene="corridor" terrain="smooth" map_seed="1" trial_seeds="14118897112724683164">
    <genome version="2">
      <lrf orientation="39" range="175" threshold="61" />
      <horizontal>
        <mul>
          <const value="1.4183523712169568" />
          <sin>
            <time />
          </sin>
        </mul>
      </horizontal>
      <vertical>
        <mul>
          <sin>
            <mul>
              <cos>
                <pi />
              </cos>
              <sin>
                <add>
                  <sub>
                    <add>
                      <adf />
                      <pi />
                    </add>
                    <cos>
                      <pi />
                    </cos>
                  </sub>
                  <div>
                    <sub>
                      <adf />
                      <lrf />
                    </sub>
                    <mul>
                      <cos>
                        <pi />
                      </cos>
                      <sin>
                        <time />
                      </sin>
                    </mul>
                  </div>
                </add>
              </sin>
            </mul>
          </sin>
          <sin>
            <sin>
              <mul>
                <segment_id />
                <sin>
                  <time />
                </sin>
              </mul>
            </sin>
          </sin>
        </mul>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="8" fitness="45.07422638690242" generation="0" index="20" scene="corridor" terrain="smooth" map_seed="1" trial_seeds="5836790462948544677">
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
  <entry stage="2" rank="9" fitness="44.70976686973285" generation="13" index="38" scene="corridor" terrain="smooth" map_seed="1" trial_seeds="7802383770565303132">
    <genome version="2">
      <lrf orientation="39" range="175" threshold="61" />
      <horizontal>
        <mul>
          <const value="0.8526783715476183" />
          <mul>
            <const value="0.8526783715476183" />
            <mul>
              <const value="0.8526783715476183" />
              <mul>
                <const value="1.4183523712169568" />
                <sin>
                  <time />
                </sin>
              </mul>
            </mul>
          </mul>
        </mul>
      </horizontal>
      <vertical>
        <mul>
          <mul>
            <cos>
              <pi />
            </cos>
            <sin>
              <time />
            </sin>
          </mul>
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
      </vertical>
    </genome>
  </entry>
</hall_of_fame>
