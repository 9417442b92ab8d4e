<?xml version="1.0" encoding="UTF-8"?>
<hall_of_fame version="1" size="10" aggregate="mean">
  <entry stage="2" rank="0" fitness="120" generation="79" index="124" scene="corridor" terrain="rough" map_seed="7800513742766923789" trial_seeds="17000260691538913865">
    <genome version="2">
      <lrf orientation="193" range="251" threshold="7" />
      <horizontal>
        <sin>
          <cos>
            <add>
              <time />
              <segment_id />
            </add>
          </cos>
        </sin>
      </horizontal>
      <vertical>
        <cos>
          <add>
            <add>
              <mul>
                <sub>
                  <sin>
                    <sin>
                      <add>
                        <time />
                        <sub>
                          <add>
                            <cos>
                              <const value="0.6296820692058951" />
                            </cos>
                            <sin>
                              <add>
                                <cos>
                                  <const value="0.6296820692058951" />
                                </cos>
                                <segment_id />
                              </add>
                            </sin>
                          </add>
                          <mul>
                            <pi />
                            <adf />
                          </mul>
                        </sub>
                      </add>
                    </sin>
                  </sin>
                  <add>
                    <div>
                      <lrf />
                      <const value="0.16280230112822447" />
                    </div>
                    <time />
                  </add>
                </sub>
                <sin>
                  <pi />
                </sin>
              </mul>
              <segment_id />
            </add>
            <time />
          </add>
        </cos>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="1" fitness="111.55687326217343" generation="75" index="57" scene="corridor" terrain="rough" map_seed="1477120457249988582" trial_seeds="4373695556398309376">
    <genome version="2">
      <lrf orientation="196" range="180" threshold="0" />
      <horizontal>
        <sin>
          <add>
            <time />
            <segment_id />
          </add>
        </sin>
      </horizontal>
      <vertical>
        <sin>
          <add>
            <add>
              <mul>
                <sub>
                  <add>
                    <segment_id />
                    <time />
                  </add>
                  <cos>
                    <mul>
                      <sin>
                        <lrf />
                      </sin>
                      <adf />
                    </mul>
                  </cos>
                </sub>
                <mul>
                  <add>
                    <cos>
                      <const value="0.6296820692058951" />
                    </cos>
                    <segment_id />
                  </add>
                  <sin>
                    <pi />
                  </sin>
                </mul>
              </mul>
              <segment_id />
            </add>
            <time />
          </add>
        </sin>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="2" fitness="101.81439830257332" generation="75" index="3" scene="corridor" terrain="rough" map_seed="1477120457249988582" trial_seeds="4373695556398309376">
    <genome version="2">
      <lrf orientation="196" range="251" threshold="54" />
      <horizontal>
        <sin>
          <sin>
            <add>
              <time />
              <segment_id />
            </add>
          </sin>
        </sin>
      </horizontal>
      <vertical>
        <sin>
          <add>
            <add>
              <add>
                <add>
                  <cos>
                    <const value="0.6296820692058951" />
                  </cos>
                  <segment_id />
                </add>
                <time />
              </add>
              <segment_id />
            </add>
            <time />
          </add>
        </sin>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="3" fitness="101.81439830257332" generation="75" index="23" scene="corridor" terrain="rough" map_seed="1477120457249988582" trial_seeds="4373695556398309376">
    <genome version="2">
      <lrf orientation="196" range="251" threshold="12" />
      <horizontal>
        <sin>
          <sin>
            <add>
              <time />
              <segment_id />
            </add>
          </sin>
        </sin>
      </horizontal>
      <vertical>
        <sin>
          <add>
            <add>
              <add>
                <add>
                  <cos>
                    <const value="0.6296820692058951" />
                  </cos>
                  <segment_id />
                </add>
                <time />
              </add>
              <segment_id />
            </add>
            <time />
          </add>
        </sin>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="4" fitness="101.81439830257332" generation="75" index="58" scene="corridor" terrain="rough" map_seed="1477120457249988582" trial_seeds="4373695556398309376">
    <genome version="2">
      <lrf orientation="196" range="180" threshold="7" />
      <horizontal>
        <sin>
          <sin>
            <add>
              <time />
              <segment_id />
            </add>
          </sin>
        </sin>
      </horizontal>
      <vertical>
        <sin>
          <add>
            <add>
              <add>
                <add>
                  <cos>
                    <const value="0.6296820692058951" />
                  </cos>
                  <segment_id />
                </add>
                <time />
              </add>
              <segment_id />
            </add>
            <time />
          </add>
        </sin>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="5" fitness="101.81439830257332" generation="75" index="157" scene="corridor" terrain="rough" map_seed="1477120457249988582" trial_seeds="4373695556398309376">
    <genome version="2">
      <lrf orientation="196" range="180" threshold="0" />
      <horizontal>
        <sin>
          <sin>
            <add>
              <time />
              <segment_id />
            </add>
          </sin>
        </sin>
      </horizontal>
      <vertical>
        <sin>
          <add>
            <add>
              <add>
                <add>
                  <cos>
                    <const value="0.6296820692058951" />
                  </cos>
                  <segment_id />
                </add>
                <time />
              </add>
              <segment_id />
            </add>
            <time />
          </add>
        </sin>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="6" fitness="90.85496123883391" generation="67" index="28" scene="corridor" terrain="rough" map_seed="7094025469839383194" trial_seeds="7476081778379816696">
    <genome version="2">
      <lrf orientation="196" range="251" threshold="12" />
      <horizontal>
        <sin>
          <sin>
            <add>
              <time />
              <segment_id />
            </add>
          </sin>
        </sin>
      </horizontal>
      <vertical>
        <sin>
          <add>
            <add>
              <sin>
                <pi />
              </sin>
              <segment_id />
            </add>
            <add>
              <pi />
              <time />
            </add>
          </add>
        </sin>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="7" fitness="90.43041478932267" generation="76" index="115" scene="corridor" terrain="rough" map_seed="482453147277614949" trial_seeds="5173642544856523257">
    <genome version="2">
      <lrf orientation="196" range="180" threshold="7" />
      <horizontal>
        <sin>
          <sin>
            <add>
              <time />
              <segment_id />
            </add>
          </sin>
        </sin>
      </horizontal>
      <vertical>
        <sin>
          <add>
            <add>
              <add>
                <add>
                  <cos>
                    <const value="0.6296820692058951" />
                  </cos>
                  <segment_id />
                </add>
                <time />
              </add>
              <time />
            </add>
            <segment_id />
          </add>
        </sin>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="8" fitness="88.4638386013795" generation="77" index="90" scene="corridor" terrain="rough" map_seed="8406437176780643777" trial_seeds="11278373023093444641">
    <genome version="2">
      <lrf orientation="196" range="251" threshold="12" />
      <horizontal>
        <cos>
          <add>
            <time />
            <segment_id />
          </add>
        </cos>
      </horizontal>
      <vertical>
        <sin>
          <add>
            <add>
              <add>
                <add>
                  <cos>
                    <const value="0.6296820692058951" />
                  </cos>
                  <segment_id />
                </add>
                <time />
              </add>
              <time />
            </add>
            <segment_id />
          </add>
        </sin>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="9" fitness="88.3875422080101" generation="76" index="55" scene="corridor" terrain="rough" map_seed="482453147277614949" trial_seeds="5173642544856523257">
    <genome version="2">
      <lrf orientation="196" range="251" threshold="54" />
      <horizontal>
        <sin>
          <sin>
            <sin>
              <sub>
                <lrf />
                <sub>
                  <lrf />
                  <add>
                    <time />
                    <segment_id />
                  </add>
                </sub>
              </sub>
            </sin>
          </sin>
        </sin>
      </horizontal>
      <vertical>
        <sin>
          <add>
            <add>
              <add>
                <add>
                  <cos>
                    <const value="0.6296820692058951" />
                  </cos>
                  <segment_id />
                </add>
                <time />
              </add>
              <segment_id />
            </add>
            <time />
          </add>
        </sin>
      </vertical>
    </genome>
  </entry>
</hall_of_fame>
