<?xml version="1.0" encoding="UTF-8"?>
<hall_of_fame version="1" size="10" aggregate="mean">
  <entry stage="2" rank="0" fitness="120" generation="43" index="130" scene="corridor" terrain="rough" map_seed="7388988723211244209" trial_seeds="4279547769678505751">
    <genome version="2">
      <lrf orientation="38" range="219" threshold="73" />
      <horizontal>
        <mul>
          <sub>
            <div>
              <sub>
                <div>
                  <add>
                    <const value="0.3124295732843507" />
                    <time />
                  </add>
                  <pi />
                </div>
                <add>
                  <const value="0.3124295732843507" />
                  <time />
                </add>
              </sub>
              <sin>
                <segment_id />
              </sin>
            </div>
            <sub>
              <sin>
                <sin>
                  <div>
                    <sin>
                      <div>
                        <sub>
                          <segment_id />
                          <time />
                        </sub>
                        <sin>
                          <const value="1.0509372057258253" />
                        </sin>
                      </div>
                    </sin>
                    <sin>
                      <const value="1.0509372057258253" />
                    </sin>
                  </div>
                </sin>
              </sin>
              <mul>
                <mul>
                  <pi />
                  <pi />
                </mul>
                <add>
                  <time />
                  <lrf />
                </add>
              </mul>
            </sub>
          </sub>
          <sin>
            <sub>
              <add>
                <segment_id />
                <pi />
              </add>
              <add>
                <const value="0.3124295732843507" />
                <time />
              </add>
            </sub>
          </sin>
        </mul>
      </horizontal>
      <vertical>
        <div>
          <mul>
            <add>
              <adf />
              <cos>
                <sub>
                  <const value="0.2323500564161547" />
                  <segment_id />
                </sub>
              </cos>
            </add>
            <const value="0.11339827633000099" />
          </mul>
          <const value="0.11339827633000099" />
        </div>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="1" fitness="113.5522630074406" generation="13" index="40" scene="corridor" terrain="smooth" map_seed="1" trial_seeds="2765841521041984178">
    <genome version="2">
      <lrf orientation="102" range="188" threshold="67" />
      <horizontal>
        <sin>
          <div>
            <sub>
              <segment_id />
              <time />
            </sub>
            <sin>
              <const value="1.0509372057258253" />
            </sin>
          </div>
        </sin>
      </horizontal>
      <vertical>
        <sin>
          <adf />
        </sin>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="2" fitness="113.5522630074406" generation="13" index="115" scene="corridor" terrain="smooth" map_seed="1" trial_seeds="2765841521041984178">
    <genome version="2">
      <lrf orientation="102" range="143" threshold="67" />
      <horizontal>
        <sin>
          <div>
            <sub>
              <segment_id />
              <time />
            </sub>
            <sin>
              <const value="1.0509372057258253" />
            </sin>
          </div>
        </sin>
      </horizontal>
      <vertical>
        <sin>
          <adf />
        </sin>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="3" fitness="110.40523491723198" generation="40" index="62" scene="corridor" terrain="rough" map_seed="4554880874028206760" trial_seeds="2361114307610418913">
    <genome version="2">
      <lrf orientation="38" range="143" threshold="30" />
      <horizontal>
        <mul>
          <sub>
            <div>
              <sub>
                <div>
                  <sub>
                    <segment_id />
                    <time />
                  </sub>
                  <add>
                    <time />
                    <add>
                      <time />
                      <const value="0.8052155560531467" />
                    </add>
                  </add>
                </div>
                <sin>
                  <const value="1.0509372057258253" />
                </sin>
              </sub>
              <sin>
                <segment_id />
              </sin>
            </div>
            <sub>
              <sin>
                <div>
                  <sub>
                    <segment_id />
                    <sin>
                      <mul>
                        <segment_id />
                        <mul>
                          <cos>
                            <pi />
                          </cos>
                          <div>
                            <sub>
                              <segment_id />
                              <time />
                            </sub>
                            <sin>
                              <const value="1.0509372057258253" />
                            </sin>
                          </div>
                        </mul>
                      </mul>
                    </sin>
                  </sub>
                  <sin>
                    <const value="1.0509372057258253" />
                  </sin>
                </div>
              </sin>
              <mul>
                <mul>
                  <pi />
                  <pi />
                </mul>
                <add>
                  <time />
                  <lrf />
                </add>
              </mul>
            </sub>
          </sub>
          <sin>
            <sub>
              <add>
                <segment_id />
                <pi />
              </add>
              <add>
                <const value="0.3124295732843507" />
                <time />
              </add>
            </sub>
          </sin>
        </mul>
      </horizontal>
      <vertical>
        <div>
          <mul>
            <add>
              <adf />
              <cos>
                <cos>
                  <sub>
                    <const value="0.2323500564161547" />
                    <add>
                      <time />
                      <segment_id />
                    </add>
                  </sub>
                </cos>
              </cos>
            </add>
            <sub>
              <sin>
                <cos>
                  <time />
                </cos>
              </sin>
              <time />
            </sub>
          </mul>
          <const value="0.11339827633000099" />
        </div>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="4" fitness="107.39274432932454" generation="43" index="78" scene="corridor" terrain="rough" map_seed="7388988723211244209" trial_seeds="4279547769678505751">
    <genome version="2">
      <lrf orientation="38" range="219" threshold="71" />
      <horizontal>
        <mul>
          <sub>
            <div>
              <sin>
                <sub>
                  <segment_id />
                  <time />
                </sub>
              </sin>
              <div>
                <segment_id />
                <lrf />
              </div>
            </div>
            <sub>
              <sub>
                <segment_id />
                <mul>
                  <const value="1.6709147411733072" />
                  <sin>
                    <add>
                      <time />
                      <sin>
                        <add>
                          <pi />
                          <add>
                            <segment_id />
                            <mul>
                              <sin>
                                <const value="1.0846272273213655" />
                              </sin>
                              <sub>
                                <div>
                                  <segment_id />
                                  <lrf />
                                </div>
                                <sub>
                                  <const value="0.7510978088245308" />
                                  <const value="0.7807963792314065" />
                                </sub>
                              </sub>
                            </mul>
                          </add>
                        </add>
                      </sin>
                    </add>
                  </sin>
                </mul>
              </sub>
              <mul>
                <mul>
                  <pi />
                  <pi />
                </mul>
                <add>
                  <time />
                  <lrf />
                </add>
              </mul>
            </sub>
          </sub>
          <sin>
            <sub>
              <add>
                <segment_id />
                <pi />
              </add>
              <add>
                <const value="0.3124295732843507" />
                <time />
              </add>
            </sub>
          </sin>
        </mul>
      </horizontal>
      <vertical>
        <add>
          <adf />
          <cos>
            <sub>
              <const value="0.2323500564161547" />
              <segment_id />
            </sub>
          </cos>
        </add>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="5" fitness="107.0857449384454" generation="36" index="161" scene="corridor" terrain="rough" map_seed="5884111052449785686" trial_seeds="4443161680786847244">
    <genome version="2">
      <lrf orientation="38" range="143" threshold="73" />
      <horizontal>
        <mul>
          <sub>
            <div>
              <sub>
                <div>
                  <lrf />
                  <pi />
                </div>
                <add>
                  <const value="0.3124295732843507" />
                  <time />
                </add>
              </sub>
              <sin>
                <segment_id />
              </sin>
            </div>
            <sub>
              <sin>
                <div>
                  <sub>
                    <segment_id />
                    <time />
                  </sub>
                  <sin>
                    <const value="1.0509372057258253" />
                  </sin>
                </div>
              </sin>
              <mul>
                <mul>
                  <pi />
                  <pi />
                </mul>
                <add>
                  <time />
                  <lrf />
                </add>
              </mul>
            </sub>
          </sub>
          <sin>
            <sub>
              <add>
                <segment_id />
                <pi />
              </add>
              <add>
                <const value="0.3124295732843507" />
                <time />
              </add>
            </sub>
          </sin>
        </mul>
      </horizontal>
      <vertical>
        <div>
          <mul>
            <add>
              <adf />
              <cos>
                <cos>
                  <sub>
                    <const value="0.2323500564161547" />
                    <const value="0.11339827633000099" />
                  </sub>
                </cos>
              </cos>
            </add>
            <sub>
              <sin>
                <add>
                  <adf />
                  <adf />
                </add>
              </sin>
              <time />
            </sub>
          </mul>
          <const value="0.11339827633000099" />
        </div>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="6" fitness="104.20042842734048" generation="41" index="195" scene="corridor" terrain="rough" map_seed="2961684773211001222" trial_seeds="16523190632290649701">
    <genome version="2">
      <lrf orientation="38" range="219" threshold="30" />
      <horizontal>
        <mul>
          <sub>
            <div>
              <sub>
                <div>
                  <sub>
                    <segment_id />
                    <time />
                  </sub>
                  <add>
                    <time />
                    <add>
                      <time />
                      <const value="0.8052155560531467" />
                    </add>
                  </add>
                </div>
                <sin>
                  <const value="1.0509372057258253" />
                </sin>
              </sub>
              <sin>
                <segment_id />
              </sin>
            </div>
            <sub>
              <sin>
                <div>
                  <sub>
                    <segment_id />
                    <time />
                  </sub>
                  <sin>
                    <const value="1.0509372057258253" />
                  </sin>
                </div>
              </sin>
              <mul>
                <mul>
                  <pi />
                  <pi />
                </mul>
                <add>
                  <time />
                  <lrf />
                </add>
              </mul>
            </sub>
          </sub>
          <sin>
            <sub>
              <add>
                <segment_id />
                <pi />
              </add>
              <add>
                <const value="0.3124295732843507" />
                <time />
              </add>
            </sub>
          </sin>
        </mul>
      </horizontal>
      <vertical>
        <div>
          <mul>
            <adf />
            <sub>
              <sin>
                <cos>
                  <time />
                </cos>
              </sin>
              <time />
            </sub>
          </mul>
          <const value="0.11339827633000099" />
        </div>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="7" fitness="103.81065857866335" generation="43" index="62" scene="corridor" terrain="rough" map_seed="7388988723211244209" trial_seeds="4279547769678505751">
    <genome version="2">
      <lrf orientation="38" range="143" threshold="30" />
      <horizontal>
        <mul>
          <sub>
            <div>
              <sub>
                <div>
                  <lrf />
                  <pi />
                </div>
                <add>
                  <const value="0.3124295732843507" />
                  <time />
                </add>
              </sub>
              <sin>
                <segment_id />
              </sin>
            </div>
            <sub>
              <sin>
                <sub>
                  <sub>
                    <segment_id />
                    <time />
                  </sub>
                  <time />
                </sub>
              </sin>
              <mul>
                <mul>
                  <pi />
                  <pi />
                </mul>
                <add>
                  <time />
                  <lrf />
                </add>
              </mul>
            </sub>
          </sub>
          <sin>
            <sub>
              <add>
                <segment_id />
                <pi />
              </add>
              <add>
                <const value="0.3124295732843507" />
                <time />
              </add>
            </sub>
          </sin>
        </mul>
      </horizontal>
      <vertical>
        <mul>
          <add>
            <adf />
            <cos>
              <sub>
                <const value="0.2323500564161547" />
                <div>
                  <mul>
                    <add>
                      <adf />
                      <cos>
                        <sin>
                          <adf />
                        </sin>
                      </cos>
                    </add>
                    <sub>
                      <sin>
                        <cos>
                          <time />
                        </cos>
                      </sin>
                      <time />
                    </sub>
                  </mul>
                  <const value="0.11339827633000099" />
                </div>
              </sub>
            </cos>
          </add>
          <sub>
            <sin>
              <sin>
                <sin>
                  <adf />
                </sin>
              </sin>
            </sin>
            <time />
          </sub>
        </mul>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="8" fitness="101.83230453978392" generation="37" index="82" scene="corridor" terrain="rough" map_seed="6731891469652121015" trial_seeds="10044182529293108287">
    <genome version="2">
      <lrf orientation="38" range="51" threshold="30" />
      <horizontal>
        <mul>
          <sub>
            <div>
              <sub>
                <div>
                  <lrf />
                  <pi />
                </div>
                <add>
                  <const value="0.3124295732843507" />
                  <time />
                </add>
              </sub>
              <sin>
                <segment_id />
              </sin>
            </div>
            <sub>
              <sin>
                <div>
                  <sub>
                    <segment_id />
                    <time />
                  </sub>
                  <sin>
                    <const value="1.0509372057258253" />
                  </sin>
                </div>
              </sin>
              <mul>
                <mul>
                  <pi />
                  <pi />
                </mul>
                <add>
                  <time />
                  <lrf />
                </add>
              </mul>
            </sub>
          </sub>
          <sin>
            <sub>
              <add>
                <segment_id />
                <pi />
              </add>
              <add>
                <const value="0.3124295732843507" />
                <time />
              </add>
            </sub>
          </sin>
        </mul>
      </horizontal>
      <vertical>
        <div>
          <mul>
            <add>
              <adf />
              <cos>
                <cos>
                  <sin>
                    <adf />
                  </sin>
                </cos>
              </cos>
            </add>
            <sub>
              <sin>
                <cos>
                  <time />
                </cos>
              </sin>
              <time />
            </sub>
          </mul>
          <const value="0.11339827633000099" />
        </div>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="9" fitness="101.82924534849627" generation="42" index="131" scene="corridor" terrain="rough" map_seed="5158706891402421414" trial_seeds="4869953215423920238">
    <genome version="2">
      <lrf orientation="38" range="138" threshold="30" />
      <horizontal>
        <mul>
          <sub>
            <div>
              <sub>
                <div>
                  <lrf />
                  <pi />
                </div>
                <add>
                  <const value="0.3124295732843507" />
                  <time />
                </add>
              </sub>
              <sin>
                <segment_id />
              </sin>
            </div>
            <sub>
              <sin>
                <div>
                  <sub>
                    <segment_id />
                    <time />
                  </sub>
                  <sin>
                    <const value="1.0509372057258253" />
                  </sin>
                </div>
              </sin>
              <mul>
                <mul>
                  <pi />
                  <pi />
                </mul>
                <add>
                  <time />
                  <lrf />
                </add>
              </mul>
            </sub>
          </sub>
          <sin>
            <sub>
              <add>
                <segment_id />
                <pi />
              </add>
              <add>
                <const value="0.3124295732843507" />
                <time />
              </add>
            </sub>
          </sin>
        </mul>
      </horizontal>
      <vertical>
        <div>
          <mul>
            <add>
              <adf />
              <adf />
            </add>
            <sub>
              <sin>
                <adf />
              </sin>
              <time />
            </sub>
          </mul>
          <const value="0.11339827633000099" />
        </div>
      </vertical>
    </genome>
  </entry>
</hall_of_fame>
