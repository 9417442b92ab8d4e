<?xml version="1.0" encoding="UTF-8"?>
<hall_of_fame version="1" size="10" aggregate="mean">
  <entry stage="2" rank="0" fitness="120" generation="39" index="49" scene="corridor" terrain="rough" map_seed="5831152032784803602" trial_seeds="12922868827440313150">
    <genome version="2">
      <lrf orientation="234" range="194" threshold="180" />
      <horizontal>
        <cos>
          <sub>
            <add>
              <time />
              <segment_id />
            </add>
            <cos>
              <div>
                <div>
                  <cos>
                    <sub>
                      <cos>
                        <sub>
                          <add>
                            <time />
                            <segment_id />
                          </add>
                          <div>
                            <sin>
                              <time />
                            </sin>
                            <div>
                              <sin>
                                <sub>
                                  <add>
                                    <time />
                                    <segment_id />
                                  </add>
                                  <cos>
                                    <div>
                                      <lrf />
                                      <segment_id />
                                    </div>
                                  </cos>
                                </sub>
                              </sin>
                              <sub>
                                <cos>
                                  <sub>
                                    <add>
                                      <time />
                                      <segment_id />
                                    </add>
                                    <cos>
                                      <sin>
                                        <time />
                                      </sin>
                                    </cos>
                                  </sub>
                                </cos>
                                <mul>
                                  <pi />
                                  <time />
                                </mul>
                              </sub>
                            </div>
                          </div>
                        </sub>
                      </cos>
                      <cos>
                        <div>
                          <cos>
                            <time />
                          </cos>
                          <segment_id />
                        </div>
                      </cos>
                    </sub>
                  </cos>
                  <cos>
                    <lrf />
                  </cos>
                </div>
                <segment_id />
              </div>
            </cos>
          </sub>
        </cos>
      </horizontal>
      <vertical>
        <adf />
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="1" fitness="113.32785797058675" generation="31" index="111" scene="corridor" terrain="rough" map_seed="157162274430822661" trial_seeds="6136215514432177541">
    <genome version="2">
      <lrf orientation="234" range="108" threshold="180" />
      <horizontal>
        <cos>
          <sub>
            <sub>
              <add>
                <time />
                <segment_id />
              </add>
              <cos>
                <div>
                  <segment_id />
                  <segment_id />
                </div>
              </cos>
            </sub>
            <cos>
              <div>
                <segment_id />
                <segment_id />
              </div>
            </cos>
          </sub>
        </cos>
      </horizontal>
      <vertical>
        <div>
          <add>
            <mul>
              <time />
              <adf />
            </mul>
            <sin>
              <time />
            </sin>
          </add>
          <sub>
            <add>
              <time />
              <const value="0.04082816922512955" />
            </add>
            <add>
              <add>
                <mul>
                  <lrf />
                  <time />
                </mul>
                <sub>
                  <segment_id />
                  <adf />
                </sub>
              </add>
              <div>
                <sub>
                  <lrf />
                  <pi />
                </sub>
                <mul>
                  <segment_id />
                  <segment_id />
                </mul>
              </div>
            </add>
          </sub>
        </div>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="2" fitness="109.90461505067559" generation="39" index="26" scene="corridor" terrain="rough" map_seed="5831152032784803602" trial_seeds="12922868827440313150">
    <genome version="2">
      <lrf orientation="234" range="72" threshold="109" />
      <horizontal>
        <cos>
          <sub>
            <sub>
              <add>
                <time />
                <segment_id />
              </add>
              <cos>
                <sin>
                  <time />
                </sin>
              </cos>
            </sub>
            <div>
              <segment_id />
              <segment_id />
            </div>
          </sub>
        </cos>
      </horizontal>
      <vertical>
        <adf />
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="3" fitness="107.65380183547272" generation="34" index="0" scene="corridor" terrain="rough" map_seed="7215367058464764472" trial_seeds="16859851091776166700">
    <genome version="2">
      <lrf orientation="234" range="72" threshold="13" />
      <horizontal>
        <cos>
          <sub>
            <add>
              <time />
              <segment_id />
            </add>
            <cos>
              <sin>
                <time />
              </sin>
            </cos>
          </sub>
        </cos>
      </horizontal>
      <vertical>
        <adf />
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="4" fitness="107.65380183547272" generation="34" index="2" scene="corridor" terrain="rough" map_seed="7215367058464764472" trial_seeds="16859851091776166700">
    <genome version="2">
      <lrf orientation="234" range="78" threshold="109" />
      <horizontal>
        <cos>
          <sub>
            <add>
              <time />
              <segment_id />
            </add>
            <cos>
              <sin>
                <time />
              </sin>
            </cos>
          </sub>
        </cos>
      </horizontal>
      <vertical>
        <adf />
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="5" fitness="107.65380183547272" generation="34" index="3" scene="corridor" terrain="rough" map_seed="7215367058464764472" trial_seeds="16859851091776166700">
    <genome version="2">
      <lrf orientation="234" range="138" threshold="109" />
      <horizontal>
        <cos>
          <sub>
            <add>
              <time />
              <segment_id />
            </add>
            <cos>
              <sin>
                <time />
              </sin>
            </cos>
          </sub>
        </cos>
      </horizontal>
      <vertical>
        <adf />
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="6" fitness="107.65380183547272" generation="34" index="25" scene="corridor" terrain="rough" map_seed="7215367058464764472" trial_seeds="16859851091776166700">
    <genome version="2">
      <lrf orientation="234" range="72" threshold="180" />
      <horizontal>
        <cos>
          <sub>
            <add>
              <time />
              <segment_id />
            </add>
            <cos>
              <sin>
                <time />
              </sin>
            </cos>
          </sub>
        </cos>
      </horizontal>
      <vertical>
        <adf />
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="7" fitness="107.65380183547272" generation="34" index="109" scene="corridor" terrain="rough" map_seed="7215367058464764472" trial_seeds="16859851091776166700">
    <genome version="2">
      <lrf orientation="234" range="72" threshold="210" />
      <horizontal>
        <cos>
          <sub>
            <add>
              <time />
              <segment_id />
            </add>
            <cos>
              <sin>
                <time />
              </sin>
            </cos>
          </sub>
        </cos>
      </horizontal>
      <vertical>
        <adf />
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="8" fitness="107.65380183547272" generation="34" index="124" scene="corridor" terrain="rough" map_seed="7215367058464764472" trial_seeds="16859851091776166700">
    <genome version="2">
      <lrf orientation="234" range="198" threshold="13" />
      <horizontal>
        <cos>
          <sub>
            <add>
              <time />
              <segment_id />
            </add>
            <cos>
              <sin>
                <time />
              </sin>
            </cos>
          </sub>
        </cos>
      </horizontal>
      <vertical>
        <adf />
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="9" fitness="107.65380183547272" generation="34" index="144" scene="corridor" terrain="rough" map_seed="7215367058464764472" trial_seeds="16859851091776166700">
    <genome version="2">
      <lrf orientation="234" range="212" threshold="75" />
      <horizontal>
        <cos>
          <sub>
            <add>
              <time />
              <segment_id />
            </add>
            <cos>
              <sin>
                <time />
              </sin>
            </cos>
          </sub>
        </cos>
      </horizontal>
      <vertical>
        <adf />
      </vertical>
    </genome>
  </entry>
</hall_of_fame>
