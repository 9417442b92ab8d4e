<?xml version="1.0" encoding="UTF-8"?>
<hall_of_fame version="1" size="10" aggregate="mean">
  <entry stage="2" rank="0" fitness="120" generation="39" index="23" scene="corridor" terrain="rough" map_seed="6604924027829760770" trial_seeds="5418433869220583513">
    <genome version="2">
      <lrf orientation="156" range="0" threshold="120" />
      <horizontal>
        <add>
          <mul>
            <cos>
              <sub>
                <segment_id />
                <time />
              </sub>
            </cos>
            <sin>
              <lrf />
            </sin>
          </mul>
          <cos>
            <sub>
              <segment_id />
              <time />
            </sub>
          </cos>
        </add>
      </horizontal>
      <vertical>
        <adf />
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="1" fitness="96.61298268299251" generation="32" index="78" scene="corridor" terrain="rough" map_seed="6633173859218826327" trial_seeds="5489501655099616105">
    <genome version="2">
      <lrf orientation="156" range="86" threshold="108" />
      <horizontal>
        <add>
          <cos>
            <cos>
              <sub>
                <const value="1.1384031459798911" />
                <time />
              </sub>
            </cos>
          </cos>
          <cos>
            <sub>
              <segment_id />
              <time />
            </sub>
          </cos>
        </add>
      </horizontal>
      <vertical>
        <sub>
          <cos>
            <const value="1.4890870048355291" />
          </cos>
          <div>
            <adf />
            <const value="1.8245595390776608" />
          </div>
        </sub>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="2" fitness="95.73347867117765" generation="24" index="56" scene="corridor" terrain="rough" map_seed="1375584821740187693" trial_seeds="15407244862807147732">
    <genome version="2">
      <lrf orientation="156" range="227" threshold="149" />
      <horizontal>
        <add>
          <mul>
            <mul>
              <const value="0.20580770807073856" />
              <segment_id />
            </mul>
            <sin>
              <lrf />
            </sin>
          </mul>
          <cos>
            <sub>
              <segment_id />
              <time />
            </sub>
          </cos>
        </add>
      </horizontal>
      <vertical>
        <cos>
          <sub>
            <time />
            <segment_id />
          </sub>
        </cos>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="3" fitness="86.19676848008835" generation="29" index="2" scene="corridor" terrain="rough" map_seed="5926640634284257362" trial_seeds="11545514987835477487">
    <genome version="2">
      <lrf orientation="156" range="227" threshold="108" />
      <horizontal>
        <add>
          <mul>
            <mul>
              <const value="0.20580770807073856" />
              <segment_id />
            </mul>
            <sin>
              <lrf />
            </sin>
          </mul>
          <cos>
            <sub>
              <segment_id />
              <time />
            </sub>
          </cos>
        </add>
      </horizontal>
      <vertical>
        <cos>
          <sub>
            <time />
            <segment_id />
          </sub>
        </cos>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="4" fitness="85.08459082228366" generation="36" index="177" scene="corridor" terrain="rough" map_seed="5368273222172691291" trial_seeds="10561706706167763929">
    <genome version="2">
      <lrf orientation="156" range="37" threshold="105" />
      <horizontal>
        <add>
          <mul>
            <cos>
              <lrf />
            </cos>
            <sin>
              <sub>
                <segment_id />
                <time />
              </sub>
            </sin>
          </mul>
          <cos>
            <sub>
              <segment_id />
              <time />
            </sub>
          </cos>
        </add>
      </horizontal>
      <vertical>
        <div>
          <adf />
          <const value="1.8245595390776608" />
        </div>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="5" fitness="83.62800235526758" generation="24" index="190" scene="corridor" terrain="rough" map_seed="1375584821740187693" trial_seeds="15407244862807147732">
    <genome version="2">
      <lrf orientation="156" range="37" threshold="82" />
      <horizontal>
        <add>
          <cos>
            <sin>
              <time />
            </sin>
          </cos>
          <cos>
            <sub>
              <segment_id />
              <time />
            </sub>
          </cos>
        </add>
      </horizontal>
      <vertical>
        <div>
          <adf />
          <const value="1.8245595390776608" />
        </div>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="6" fitness="80.13591797070366" generation="37" index="199" scene="corridor" terrain="rough" map_seed="3032598240012230456" trial_seeds="13266061666422987030">
    <genome version="2">
      <lrf orientation="156" range="86" threshold="108" />
      <horizontal>
        <add>
          <mul>
            <mul>
              <const value="0.20580770807073856" />
              <segment_id />
            </mul>
            <cos>
              <add>
                <cos>
                  <sub>
                    <segment_id />
                    <time />
                  </sub>
                </cos>
                <div>
                  <mul>
                    <segment_id />
                    <sub>
                      <segment_id />
                      <time />
                    </sub>
                  </mul>
                  <sin>
                    <add>
                      <time />
                      <cos>
                        <div>
                          <sin>
                            <add>
                              <time />
                              <time />
                            </add>
                          </sin>
                          <cos>
                            <div>
                              <time />
                              <sin>
                                <time />
                              </sin>
                            </div>
                          </cos>
                        </div>
                      </cos>
                    </add>
                  </sin>
                </div>
              </add>
            </cos>
          </mul>
          <cos>
            <sub>
              <segment_id />
              <time />
            </sub>
          </cos>
        </add>
      </horizontal>
      <vertical>
        <cos>
          <sub>
            <time />
            <segment_id />
          </sub>
        </cos>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="7" fitness="79.04392677762002" generation="36" index="25" scene="corridor" terrain="rough" map_seed="5368273222172691291" trial_seeds="10561706706167763929">
    <genome version="2">
      <lrf orientation="156" range="227" threshold="120" />
      <horizontal>
        <add>
          <cos>
            <sub>
              <segment_id />
              <time />
            </sub>
          </cos>
          <cos>
            <sub>
              <segment_id />
              <time />
            </sub>
          </cos>
        </add>
      </horizontal>
      <vertical>
        <adf />
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="8" fitness="78.54985733420705" generation="29" index="1" scene="corridor" terrain="rough" map_seed="5926640634284257362" trial_seeds="11545514987835477487">
    <genome version="2">
      <lrf orientation="156" range="227" threshold="9" />
      <horizontal>
        <add>
          <mul>
            <cos>
              <sub>
                <segment_id />
                <time />
              </sub>
            </cos>
            <sin>
              <lrf />
            </sin>
          </mul>
          <cos>
            <sub>
              <segment_id />
              <time />
            </sub>
          </cos>
        </add>
      </horizontal>
      <vertical>
        <cos>
          <sub>
            <time />
            <segment_id />
          </sub>
        </cos>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="9" fitness="78.15929557494907" generation="21" index="32" scene="corridor" terrain="rough" map_seed="12367235128153446" trial_seeds="15324467280674607097">
    <genome version="2">
      <lrf orientation="156" range="37" threshold="116" />
      <horizontal>
        <add>
          <cos>
            <cos>
              <add>
                <sub>
                  <cos>
                    <time />
                  </cos>
                  <lrf />
                </sub>
                <div>
                  <mul>
                    <mul>
                      <const value="0.20580770807073856" />
                      <segment_id />
                    </mul>
                    <sin>
                      <lrf />
                    </sin>
                  </mul>
                  <sin>
                    <sub>
                      <lrf />
                      <segment_id />
                    </sub>
                  </sin>
                </div>
              </add>
            </cos>
          </cos>
          <cos>
            <sub>
              <segment_id />
              <time />
            </sub>
          </cos>
        </add>
      </horizontal>
      <vertical>
        <cos>
          <add>
            <const value="1.9651046233352274" />
            <adf />
          </add>
        </cos>
      </vertical>
    </genome>
  </entry>
</hall_of_fame>
