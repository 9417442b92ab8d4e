<?xml version="1.0" encoding="UTF-8"?>
<hall_of_fame version="1" size="10" aggregate="mean">
  <entry stage="2" rank="0" fitness="58.013363093439764" generation="11" index="14" scene="corridor" terrain="smooth" map_seed="1" trial_seeds="12953417708417601978">
    <genome version="2">
      <lrf orientation="89" range="237" threshold="76" />
      <horizontal>
        <sub>
          <cos>
            <add>
              <cos>
                <pi />
              </cos>
              <sin>
                <time />
              </sin>
            </add>
          </cos>
          <div>
            <sin>
              <cos>
                <pi />
              </cos>
            </sin>
            <sin>
              <cos>
                <time />
              </cos>
            </sin>
          </div>
        </sub>
      </horizontal>
      <vertical>
        <div>
          <sub>
            <mul>
              <lrf />
              <pi />
            </mul>
            <adf />
          </sub>
          <div>
            <div>
              <pi />
              <lrf />
            </div>
            <sin>
              <segment_id />
            </sin>
          </div>
        </div>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="1" fitness="56.03402344283633" generation="9" index="2" scene="corridor" terrain="smooth" map_seed="1" trial_seeds="8579718510537191486">
    <genome version="2">
      <lrf orientation="139" range="122" threshold="198" />
      <horizontal>
        <sin>
          <time />
        </sin>
      </horizontal>
      <vertical>
        <add>
          <lrf />
          <add>
            <sin>
              <mul>
                <lrf />
                <segment_id />
              </mul>
            </sin>
            <adf />
          </add>
        </add>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="2" fitness="48.997114693561" generation="11" index="38" scene="corridor" terrain="smooth" map_seed="1" trial_seeds="12953417708417601978">
    <genome version="2">
      <lrf orientation="89" range="122" threshold="229" />
      <horizontal>
        <sub>
          <sin>
            <time />
          </sin>
          <div>
            <sin>
              <cos>
                <pi />
              </cos>
            </sin>
            <sin>
              <cos>
                <time />
              </cos>
            </sin>
          </div>
        </sub>
      </horizontal>
      <vertical>
        <div>
          <sub>
            <const value="0.9303275161388707" />
            <adf />
          </sub>
          <sub>
            <div>
              <sub>
                <div>
                  <cos>
                    <time />
                  </cos>
                  <mul>
                    <lrf />
                    <pi />
                  </mul>
                </div>
                <div>
                  <div>
                    <pi />
                    <time />
                  </div>
                  <cos>
                    <lrf />
                  </cos>
                </div>
              </sub>
              <segment_id />
            </div>
            <div>
              <div>
                <pi />
                <time />
              </div>
              <sin>
                <segment_id />
              </sin>
            </div>
          </sub>
        </div>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="3" fitness="48.305932862790996" generation="11" index="10" scene="corridor" terrain="smooth" map_seed="1" trial_seeds="12953417708417601978">
    <genome version="2">
      <lrf orientation="89" range="237" threshold="110" />
      <horizontal>
        <sub>
          <cos>
            <add>
              <cos>
                <pi />
              </cos>
              <sin>
                <time />
              </sin>
            </add>
          </cos>
          <div>
            <sin>
              <cos>
                <pi />
              </cos>
            </sin>
            <sin>
              <time />
            </sin>
          </div>
        </sub>
      </horizontal>
      <vertical>
        <div>
          <sub>
            <const value="0.9303275161388707" />
            <adf />
          </sub>
          <sub>
            <div>
              <sin>
                <mul>
                  <lrf />
                  <segment_id />
                </mul>
              </sin>
              <mul>
                <lrf />
                <pi />
              </mul>
            </div>
            <div>
              <sin>
                <add>
                  <lrf />
                  <add>
                    <sin>
                      <mul>
                        <lrf />
                        <segment_id />
                      </mul>
                    </sin>
                    <adf />
                  </add>
                </add>
              </sin>
              <cos>
                <lrf />
              </cos>
            </div>
          </sub>
        </div>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="4" fitness="47.810831457481974" generation="27" index="30" scene="corridor" terrain="smooth" map_seed="1" trial_seeds="11152460893746864469">
    <genome version="2">
      <lrf orientation="89" range="122" threshold="76" />
      <horizontal>
        <add>
          <cos>
            <time />
          </cos>
          <sin>
            <time />
          </sin>
        </add>
      </horizontal>
      <vertical>
        <div>
          <sub>
            <mul>
              <lrf />
              <segment_id />
            </mul>
            <adf />
          </sub>
          <div>
            <adf />
            <adf />
          </div>
        </div>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="5" fitness="47.79500781397521" generation="7" index="34" scene="corridor" terrain="smooth" map_seed="1" trial_seeds="2339241903040223539">
    <genome version="2">
      <lrf orientation="89" range="122" threshold="198" />
      <horizontal>
        <sub>
          <cos>
            <add>
              <cos>
                <pi />
              </cos>
              <sin>
                <time />
              </sin>
            </add>
          </cos>
          <div>
            <sin>
              <cos>
                <pi />
              </cos>
            </sin>
            <sin>
              <sin>
                <time />
              </sin>
            </sin>
          </div>
        </sub>
      </horizontal>
      <vertical>
        <div>
          <sub>
            <const value="0.9303275161388707" />
            <adf />
          </sub>
          <sub>
            <div>
              <sin>
                <mul>
                  <lrf />
                  <segment_id />
                </mul>
              </sin>
              <mul>
                <lrf />
                <pi />
              </mul>
            </div>
            <div>
              <div>
                <pi />
                <time />
              </div>
              <cos>
                <lrf />
              </cos>
            </div>
          </sub>
        </div>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="6" fitness="47.39488016140027" generation="35" index="0" scene="corridor" terrain="smooth" map_seed="1" trial_seeds="3995195723495634023">
    <genome version="2">
      <lrf orientation="89" range="122" threshold="229" />
      <horizontal>
        <sub>
          <cos>
            <cos>
              <time />
            </cos>
          </cos>
          <div>
            <sin>
              <add>
                <sin>
                  <add>
                    <cos>
                      <pi />
                    </cos>
                    <sin>
                      <time />
                    </sin>
                  </add>
                </sin>
                <add>
                  <sin>
                    <add>
                      <cos>
                        <pi />
                      </cos>
                      <sin>
                        <time />
                      </sin>
                    </add>
                  </sin>
                  <sin>
                    <time />
                  </sin>
                </add>
              </add>
            </sin>
            <sin>
              <cos>
                <time />
              </cos>
            </sin>
          </div>
        </sub>
      </horizontal>
      <vertical>
        <sub>
          <div>
            <sub>
              <mul>
                <lrf />
                <adf />
              </mul>
              <adf />
            </sub>
            <div>
              <adf />
              <adf />
            </div>
          </div>
          <adf />
        </sub>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="7" fitness="46.887487738499935" generation="14" index="35" scene="corridor" terrain="smooth" map_seed="1" trial_seeds="9899706905300286259">
    <genome version="2">
      <lrf orientation="89" range="237" threshold="76" />
      <horizontal>
        <sub>
          <cos>
            <add>
              <cos>
                <pi />
              </cos>
              <sin>
                <time />
              </sin>
            </add>
          </cos>
          <div>
            <sin>
              <add>
                <cos>
                  <pi />
                </cos>
                <cos>
                  <time />
                </cos>
              </add>
            </sin>
            <sin>
              <cos>
                <time />
              </cos>
            </sin>
          </div>
        </sub>
      </horizontal>
      <vertical>
        <div>
          <sub>
            <mul>
              <lrf />
              <segment_id />
            </mul>
            <adf />
          </sub>
          <div>
            <div>
              <pi />
              <lrf />
            </div>
            <sin>
              <segment_id />
            </sin>
          </div>
        </div>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="8" fitness="46.519451291586286" generation="10" index="36" scene="corridor" terrain="smooth" map_seed="1" trial_seeds="2356612391913582235">
    <genome version="2">
      <lrf orientation="89" range="122" threshold="198" />
      <horizontal>
        <sub>
          <cos>
            <add>
              <cos>
                <pi />
              </cos>
              <sin>
                <time />
              </sin>
            </add>
          </cos>
          <div>
            <sin>
              <cos>
                <pi />
              </cos>
            </sin>
            <sin>
              <cos>
                <time />
              </cos>
            </sin>
          </div>
        </sub>
      </horizontal>
      <vertical>
        <div>
          <sub>
            <const value="0.9303275161388707" />
            <adf />
          </sub>
          <sub>
            <div>
              <div>
                <div>
                  <div>
                    <div>
                      <lrf />
                      <pi />
                    </div>
                    <mul>
                      <const value="1.6179564452990995" />
                      <time />
                    </mul>
                  </div>
                  <segment_id />
                </div>
                <mul>
                  <const value="1.6179564452990995" />
                  <time />
                </mul>
              </div>
              <segment_id />
            </div>
            <div>
              <div>
                <pi />
                <time />
              </div>
              <sin>
                <segment_id />
              </sin>
            </div>
          </sub>
        </div>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="9" fitness="45.921352722586214" generation="24" index="44" scene="corridor" terrain="smooth" map_seed="1" trial_seeds="5114799012608638998">
    <genome version="2">
      <lrf orientation="211" range="122" threshold="76" />
      <horizontal>
        <cos>
          <time />
        </cos>
      </horizontal>
      <vertical>
        <div>
          <sub>
            <mul>
              <lrf />
              <segment_id />
            </mul>
            <adf />
          </sub>
          <div>
            <div>
              <div>
                <sub>
                  <sin>
                    <segment_id />
                  </sin>
                  <adf />
                </sub>
                <div>
                  <div>
                    <pi />
                    <lrf />
                  </div>
                  <sin>
                    <segment_id />
                  </sin>
                </div>
              </div>
              <lrf />
            </div>
            <sin>
              <segment_id />
            </sin>
          </div>
        </div>
      </vertical>
    </genome>
  </entry>
</hall_of_fame>
