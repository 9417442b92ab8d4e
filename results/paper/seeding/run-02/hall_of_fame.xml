<?xml version="1.0" encoding="UTF-8"?>
<hall_of_fame version="1" size="10" aggregate="mean">
  <entry stage="2" rank="0" fitness="120" generation="16" index="125" scene="corridor" terrain="rough" map_seed="3790771118267254641" trial_seeds="3945339147904961865">
    <genome version="2">
      <lrf orientation="137" range="233" threshold="47" />
      <horizontal>
        <add>
          <mul>
            <mul>
              <add>
                <pi />
                <pi />
              </add>
              <mul>
                <sub>
                  <pi />
                  <lrf />
                </sub>
                <cos>
                  <add>
                    <segment_id />
                    <time />
                  </add>
                </cos>
              </mul>
            </mul>
            <add>
              <const value="1.8938456212396384" />
              <segment_id />
            </add>
          </mul>
          <cos>
            <sin>
              <cos>
                <cos>
                  <sin>
                    <cos>
                      <time />
                    </cos>
                  </sin>
                </cos>
              </cos>
            </sin>
          </cos>
        </add>
      </horizontal>
      <vertical>
        <mul>
          <mul>
            <sub>
              <sin>
                <const value="0.2001997976004779" />
              </sin>
              <div>
                <lrf />
                <add>
                  <time />
                  <pi />
                </add>
              </div>
            </sub>
            <sub>
              <add>
                <pi />
                <segment_id />
              </add>
              <sub>
                <pi />
                <segment_id />
              </sub>
            </sub>
          </mul>
          <add>
            <adf />
            <const value="0.5609795736283048" />
          </add>
        </mul>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="1" fitness="100.56070101003536" generation="10" index="189" scene="corridor" terrain="smooth" map_seed="1" trial_seeds="3265862700494112894">
    <genome version="2">
      <lrf orientation="137" range="40" threshold="104" />
      <horizontal>
        <add>
          <mul>
            <mul>
              <add>
                <pi />
                <pi />
              </add>
              <mul>
                <sub>
                  <pi />
                  <lrf />
                </sub>
                <cos>
                  <add>
                    <segment_id />
                    <time />
                  </add>
                </cos>
              </mul>
            </mul>
            <add>
              <const value="1.8938456212396384" />
              <segment_id />
            </add>
          </mul>
          <cos>
            <sin>
              <cos>
                <time />
              </cos>
            </sin>
          </cos>
        </add>
      </horizontal>
      <vertical>
        <div>
          <adf />
          <segment_id />
        </div>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="2" fitness="80.52335580361728" generation="16" index="21" scene="corridor" terrain="rough" map_seed="3790771118267254641" trial_seeds="3945339147904961865">
    <genome version="2">
      <lrf orientation="137" range="96" threshold="189" />
      <horizontal>
        <add>
          <mul>
            <mul>
              <add>
                <pi />
                <pi />
              </add>
              <mul>
                <sub>
                  <pi />
                  <lrf />
                </sub>
                <cos>
                  <add>
                    <segment_id />
                    <time />
                  </add>
                </cos>
              </mul>
            </mul>
            <add>
              <const value="1.8938456212396384" />
              <segment_id />
            </add>
          </mul>
          <cos>
            <sin>
              <cos>
                <time />
              </cos>
            </sin>
          </cos>
        </add>
      </horizontal>
      <vertical>
        <div>
          <mul>
            <cos>
              <pi />
            </cos>
            <add>
              <adf />
              <const value="0.5609795736283048" />
            </add>
          </mul>
          <segment_id />
        </div>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="3" fitness="78.93102064367609" generation="16" index="73" scene="corridor" terrain="rough" map_seed="3790771118267254641" trial_seeds="3945339147904961865">
    <genome version="2">
      <lrf orientation="137" range="28" threshold="155" />
      <horizontal>
        <add>
          <mul>
            <mul>
              <add>
                <pi />
                <pi />
              </add>
              <mul>
                <sub>
                  <pi />
                  <lrf />
                </sub>
                <cos>
                  <add>
                    <segment_id />
                    <time />
                  </add>
                </cos>
              </mul>
            </mul>
            <add>
              <const value="1.8938456212396384" />
              <segment_id />
            </add>
          </mul>
          <cos>
            <sin>
              <cos>
                <time />
              </cos>
            </sin>
          </cos>
        </add>
      </horizontal>
      <vertical>
        <div>
          <adf />
          <segment_id />
        </div>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="4" fitness="76.7029295030509" generation="15" index="1" scene="corridor" terrain="rough" map_seed="3625236574975214040" trial_seeds="12512350974206187394">
    <genome version="2">
      <lrf orientation="137" range="40" threshold="47" />
      <horizontal>
        <add>
          <mul>
            <mul>
              <add>
                <pi />
                <pi />
              </add>
              <mul>
                <sub>
                  <pi />
                  <lrf />
                </sub>
                <cos>
                  <add>
                    <segment_id />
                    <time />
                  </add>
                </cos>
              </mul>
            </mul>
            <add>
              <const value="1.8938456212396384" />
              <segment_id />
            </add>
          </mul>
          <cos>
            <sin>
              <cos>
                <time />
              </cos>
            </sin>
          </cos>
        </add>
      </horizontal>
      <vertical>
        <div>
          <adf />
          <segment_id />
        </div>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="5" fitness="76.7029295030509" generation="15" index="191" scene="corridor" terrain="rough" map_seed="3625236574975214040" trial_seeds="12512350974206187394">
    <genome version="2">
      <lrf orientation="137" range="40" threshold="155" />
      <horizontal>
        <add>
          <mul>
            <mul>
              <add>
                <pi />
                <pi />
              </add>
              <mul>
                <sub>
                  <pi />
                  <lrf />
                </sub>
                <cos>
                  <add>
                    <segment_id />
                    <time />
                  </add>
                </cos>
              </mul>
            </mul>
            <add>
              <const value="1.8938456212396384" />
              <segment_id />
            </add>
          </mul>
          <cos>
            <sin>
              <cos>
                <time />
              </cos>
            </sin>
          </cos>
        </add>
      </horizontal>
      <vertical>
        <div>
          <adf />
          <segment_id />
        </div>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="6" fitness="70.52148912535846" generation="13" index="37" scene="corridor" terrain="rough" map_seed="8356657123350835248" trial_seeds="533475613349900111">
    <genome version="2">
      <lrf orientation="137" range="40" threshold="220" />
      <horizontal>
        <add>
          <mul>
            <mul>
              <add>
                <pi />
                <pi />
              </add>
              <mul>
                <sub>
                  <pi />
                  <lrf />
                </sub>
                <cos>
                  <add>
                    <segment_id />
                    <time />
                  </add>
                </cos>
              </mul>
            </mul>
            <add>
              <const value="1.8938456212396384" />
              <segment_id />
            </add>
          </mul>
          <cos>
            <sin>
              <cos>
                <time />
              </cos>
            </sin>
          </cos>
        </add>
      </horizontal>
      <vertical>
        <add>
          <adf />
          <const value="0.5609795736283048" />
        </add>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="7" fitness="68.5349423397772" generation="16" index="16" scene="corridor" terrain="rough" map_seed="3790771118267254641" trial_seeds="3945339147904961865">
    <genome version="2">
      <lrf orientation="137" range="217" threshold="36" />
      <horizontal>
        <add>
          <mul>
            <mul>
              <add>
                <pi />
                <pi />
              </add>
              <mul>
                <sub>
                  <pi />
                  <lrf />
                </sub>
                <cos>
                  <add>
                    <segment_id />
                    <time />
                  </add>
                </cos>
              </mul>
            </mul>
            <add>
              <const value="1.8938456212396384" />
              <segment_id />
            </add>
          </mul>
          <cos>
            <sin>
              <cos>
                <time />
              </cos>
            </sin>
          </cos>
        </add>
      </horizontal>
      <vertical>
        <div>
          <adf />
          <segment_id />
        </div>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="8" fitness="68.5349423397772" generation="16" index="100" scene="corridor" terrain="rough" map_seed="3790771118267254641" trial_seeds="3945339147904961865">
    <genome version="2">
      <lrf orientation="137" range="217" threshold="38" />
      <horizontal>
        <add>
          <mul>
            <mul>
              <add>
                <pi />
                <pi />
              </add>
              <mul>
                <sub>
                  <pi />
                  <lrf />
                </sub>
                <cos>
                  <add>
                    <segment_id />
                    <time />
                  </add>
                </cos>
              </mul>
            </mul>
            <add>
              <const value="1.8938456212396384" />
              <segment_id />
            </add>
          </mul>
          <cos>
            <sin>
              <cos>
                <time />
              </cos>
            </sin>
          </cos>
        </add>
      </horizontal>
      <vertical>
        <div>
          <adf />
          <segment_id />
        </div>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="9" fitness="67.22357263260723" generation="15" index="127" scene="corridor" terrain="rough" map_seed="3625236574975214040" trial_seeds="12512350974206187394">
    <genome version="2">
      <lrf orientation="83" range="7" threshold="155" />
      <horizontal>
        <sin>
          <add>
            <div>
              <const value="1.566356298211913" />
              <lrf />
            </div>
            <sub>
              <time />
              <segment_id />
            </sub>
          </add>
        </sin>
      </horizontal>
      <vertical>
        <mul>
          <sin>
            <sub>
              <sub>
                <mul>
                  <pi />
                  <lrf />
                </mul>
                <sub>
                  <pi />
                  <adf />
                </sub>
              </sub>
              <sin>
                <mul>
                  <time />
                  <sin>
                    <sin>
                      <mul>
                        <sub>
                          <sin>
                            <const value="0.2001997976004779" />
                          </sin>
                          <div>
                            <lrf />
                            <add>
                              <time />
                              <pi />
                            </add>
                          </div>
                        </sub>
                        <sub>
                          <add>
                            <pi />
                            <segment_id />
                          </add>
                          <sub>
                            <pi />
                            <segment_id />
                          </sub>
                        </sub>
                      </mul>
                    </sin>
                  </sin>
                </mul>
              </sin>
            </sub>
          </sin>
          <cos>
            <cos>
              <mul>
                <cos>
                  <time />
                </cos>
                <add>
                  <adf />
                  <const value="0.5609795736283048" />
                </add>
              </mul>
            </cos>
          </cos>
        </mul>
      </vertical>
    </genome>
  </entry>
</hall_of_fame>
