<?xml version="1.0" encoding="UTF-8"?>
<hall_of_fame version="1" size="10" aggregate="mean">
  <entry stage="2" rank="0" fitness="120" generation="50" index="45" scene="corridor" terrain="rough" map_seed="4367541448894834412" trial_seeds="6275922498569329372">
    <genome version="2">
      <lrf orientation="151" range="150" threshold="166" />
      <horizontal>
        <sin>
          <sub>
            <add>
              <mul>
                <segment_id />
                <const value="1.1342240486240522" />
              </mul>
              <sub>
                <cos>
                  <const value="1.4228600613707059" />
                </cos>
                <sub>
                  <cos>
                    <const value="1.4228600613707059" />
                  </cos>
                  <cos>
                    <const value="1.4228600613707059" />
                  </cos>
                </sub>
              </sub>
            </add>
            <time />
          </sub>
        </sin>
      </horizontal>
      <vertical>
        <sin>
          <sin>
            <sin>
              <adf />
            </sin>
          </sin>
        </sin>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="1" fitness="106.08653151793885" generation="46" index="0" scene="corridor" terrain="rough" map_seed="8481704300223243948" trial_seeds="10729331775614965129">
    <genome version="2">
      <lrf orientation="151" range="135" threshold="166" />
      <horizontal>
        <sin>
          <sub>
            <add>
              <mul>
                <segment_id />
                <const value="1.1342240486240522" />
              </mul>
              <sub>
                <cos>
                  <const value="1.4228600613707059" />
                </cos>
                <sub>
                  <cos>
                    <const value="1.4228600613707059" />
                  </cos>
                  <cos>
                    <const value="1.4228600613707059" />
                  </cos>
                </sub>
              </sub>
            </add>
            <time />
          </sub>
        </sin>
      </horizontal>
      <vertical>
        <adf />
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="2" fitness="106.08653151793885" generation="46" index="52" scene="corridor" terrain="rough" map_seed="8481704300223243948" trial_seeds="10729331775614965129">
    <genome version="2">
      <lrf orientation="151" range="135" threshold="29" />
      <horizontal>
        <sin>
          <sub>
            <add>
              <mul>
                <segment_id />
                <const value="1.1342240486240522" />
              </mul>
              <sub>
                <cos>
                  <const value="1.4228600613707059" />
                </cos>
                <sub>
                  <cos>
                    <const value="1.4228600613707059" />
                  </cos>
                  <cos>
                    <const value="1.4228600613707059" />
                  </cos>
                </sub>
              </sub>
            </add>
            <time />
          </sub>
        </sin>
      </horizontal>
      <vertical>
        <adf />
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="3" fitness="98.55603442122641" generation="28" index="125" scene="corridor" terrain="rough" map_seed="80123238947156980" trial_seeds="13705132677141125009">
    <genome version="2">
      <lrf orientation="1" range="135" threshold="29" />
      <horizontal>
        <sin>
          <sub>
            <add>
              <mul>
                <segment_id />
                <const value="1.1342240486240522" />
              </mul>
              <sub>
                <cos>
                  <const value="1.4228600613707059" />
                </cos>
                <cos>
                  <const value="1.4228600613707059" />
                </cos>
              </sub>
            </add>
            <time />
          </sub>
        </sin>
      </horizontal>
      <vertical>
        <sin>
          <sin>
            <sub>
              <segment_id />
              <time />
            </sub>
          </sin>
        </sin>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="4" fitness="93.21467355315781" generation="46" index="59" scene="corridor" terrain="rough" map_seed="8481704300223243948" trial_seeds="10729331775614965129">
    <genome version="2">
      <lrf orientation="151" range="150" threshold="16" />
      <horizontal>
        <sin>
          <sub>
            <add>
              <mul>
                <segment_id />
                <const value="1.1342240486240522" />
              </mul>
              <cos>
                <const value="1.4228600613707059" />
              </cos>
            </add>
            <time />
          </sub>
        </sin>
      </horizontal>
      <vertical>
        <sin>
          <sin>
            <sin>
              <sub>
                <adf />
                <sin>
                  <sin>
                    <sin>
                      <sub>
                        <adf />
                        <sin>
                          <sub>
                            <segment_id />
                            <time />
                          </sub>
                        </sin>
                      </sub>
                    </sin>
                  </sin>
                </sin>
              </sub>
            </sin>
          </sin>
        </sin>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="5" fitness="84.32706787841862" generation="44" index="101" scene="corridor" terrain="rough" map_seed="3179729649159340928" trial_seeds="3309301646075529168">
    <genome version="2">
      <lrf orientation="151" range="150" threshold="46" />
      <horizontal>
        <sin>
          <sub>
            <add>
              <mul>
                <segment_id />
                <const value="1.1342240486240522" />
              </mul>
              <sub>
                <sin>
                  <cos>
                    <const value="1.4228600613707059" />
                  </cos>
                </sin>
                <cos>
                  <const value="1.4228600613707059" />
                </cos>
              </sub>
            </add>
            <time />
          </sub>
        </sin>
      </horizontal>
      <vertical>
        <sin>
          <sub>
            <segment_id />
            <time />
          </sub>
        </sin>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="6" fitness="81.00024955024972" generation="38" index="0" scene="corridor" terrain="rough" map_seed="4191088992984488289" trial_seeds="9250993952090761569">
    <genome version="2">
      <lrf orientation="151" range="135" threshold="29" />
      <horizontal>
        <sin>
          <sub>
            <mul>
              <segment_id />
              <const value="1.1342240486240522" />
            </mul>
            <time />
          </sub>
        </sin>
      </horizontal>
      <vertical>
        <sin>
          <sub>
            <segment_id />
            <time />
          </sub>
        </sin>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="7" fitness="81.00024955024972" generation="38" index="1" scene="corridor" terrain="rough" map_seed="4191088992984488289" trial_seeds="9250993952090761569">
    <genome version="2">
      <lrf orientation="151" range="135" threshold="166" />
      <horizontal>
        <sin>
          <sub>
            <add>
              <mul>
                <segment_id />
                <const value="1.1342240486240522" />
              </mul>
              <sub>
                <cos>
                  <const value="1.4228600613707059" />
                </cos>
                <cos>
                  <const value="1.4228600613707059" />
                </cos>
              </sub>
            </add>
            <time />
          </sub>
        </sin>
      </horizontal>
      <vertical>
        <sin>
          <sub>
            <segment_id />
            <time />
          </sub>
        </sin>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="8" fitness="81.00024955024972" generation="38" index="2" scene="corridor" terrain="rough" map_seed="4191088992984488289" trial_seeds="9250993952090761569">
    <genome version="2">
      <lrf orientation="151" range="135" threshold="241" />
      <horizontal>
        <sin>
          <sub>
            <mul>
              <segment_id />
              <const value="1.1342240486240522" />
            </mul>
            <time />
          </sub>
        </sin>
      </horizontal>
      <vertical>
        <sin>
          <sub>
            <segment_id />
            <time />
          </sub>
        </sin>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="9" fitness="81.00024955024972" generation="38" index="11" scene="corridor" terrain="rough" map_seed="4191088992984488289" trial_seeds="9250993952090761569">
    <genome version="2">
      <lrf orientation="151" range="135" threshold="16" />
      <horizontal>
        <sin>
          <sub>
            <add>
              <mul>
                <segment_id />
                <const value="1.1342240486240522" />
              </mul>
              <sub>
                <cos>
                  <const value="1.4228600613707059" />
                </cos>
                <cos>
                  <const value="1.4228600613707059" />
                </cos>
              </sub>
            </add>
            <time />
          </sub>
        </sin>
      </horizontal>
      <vertical>
        <sin>
          <sub>
            <segment_id />
            <time />
          </sub>
        </sin>
      </vertical>
    </genome>
  </entry>
</hall_of_fame>
