<?xml version="1.0" encoding="UTF-8"?>
<hall_of_fame version="1" size="10" aggregate="mean">
  <entry stage="2" rank="0" fitness="84.64438802874186" generation="14" index="0" scene="corridor" terrain="rough" map_seed="5602537982805675386" trial_seeds="16517687798542515891">
    <genome version="2">
      <lrf orientation="97" range="13" threshold="118" />
      <horizontal>
        <sub>
          <div>
            <div>
              <segment_id />
              <pi />
            </div>
            <segment_id />
          </div>
          <sin>
            <sin>
              <lrf />
            </sin>
          </sin>
        </sub>
      </horizontal>
      <vertical>
        <sub>
          <sub>
            <sin>
              <sub>
                <mul>
                  <const value="0.40654648620382106" />
                  <pi />
                </mul>
                <sub>
                  <time />
                  <segment_id />
                </sub>
              </sub>
            </sin>
            <mul>
              <adf />
              <pi />
            </mul>
          </sub>
          <sin>
            <sub>
              <lrf />
              <adf />
            </sub>
          </sin>
        </sub>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="1" fitness="79.19330159650913" generation="1" index="91" scene="corridor" terrain="smooth" map_seed="1" trial_seeds="2528553172579475396">
    <genome version="2">
      <lrf orientation="97" range="13" threshold="225" />
      <horizontal>
        <sub>
          <div>
            <div>
              <segment_id />
              <pi />
            </div>
            <segment_id />
          </div>
          <mul>
            <lrf />
            <div>
              <segment_id />
              <add>
                <mul>
                  <pi />
                  <segment_id />
                </mul>
                <lrf />
              </add>
            </div>
          </mul>
        </sub>
      </horizontal>
      <vertical>
        <sub>
          <sub>
            <sin>
              <sub>
                <mul>
                  <const value="0.40654648620382106" />
                  <pi />
                </mul>
                <sub>
                  <time />
                  <segment_id />
                </sub>
              </sub>
            </sin>
            <mul>
              <adf />
              <pi />
            </mul>
          </sub>
          <mul>
            <lrf />
            <mul>
              <adf />
              <div>
                <cos>
                  <mul>
                    <add>
                      <time />
                      <lrf />
                    </add>
                    <div>
                      <pi />
                      <pi />
                    </div>
                  </mul>
                </cos>
                <div>
                  <const value="0.3931623759090248" />
                  <adf />
                </div>
              </div>
            </mul>
          </mul>
        </sub>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="2" fitness="66.70003631063956" generation="23" index="198" scene="corridor" terrain="rough" map_seed="5203063226604962475" trial_seeds="10627634077846180711">
    <genome version="2">
      <lrf orientation="113" range="132" threshold="71" />
      <horizontal>
        <sub>
          <div>
            <pi />
            <mul>
              <cos>
                <time />
              </cos>
              <add>
                <const value="0.8485102465153838" />
                <sub>
                  <div>
                    <segment_id />
                    <div>
                      <segment_id />
                      <div>
                        <sub>
                          <const value="1.7762287924985014" />
                          <lrf />
                        </sub>
                        <const value="0.7526030930771082" />
                      </div>
                    </div>
                  </div>
                  <segment_id />
                </sub>
              </add>
            </mul>
          </div>
          <sub>
            <sub>
              <sin>
                <cos>
                  <time />
                </cos>
              </sin>
              <sin>
                <sin>
                  <cos>
                    <time />
                  </cos>
                </sin>
              </sin>
            </sub>
            <cos>
              <time />
            </cos>
          </sub>
        </sub>
      </horizontal>
      <vertical>
        <add>
          <sub>
            <cos>
              <mul>
                <mul>
                  <add>
                    <div>
                      <time />
                      <div>
                        <mul>
                          <cos>
                            <time />
                          </cos>
                          <mul>
                            <div>
                              <time />
                              <add>
                                <sub>
                                  <const value="1.8241918735786786" />
                                  <const value="0.02819782189450515" />
                                </sub>
                                <div>
                                  <segment_id />
                                  <adf />
                                </div>
                              </add>
                            </div>
                            <sub>
                              <time />
                              <pi />
                            </sub>
                          </mul>
                        </mul>
                        <div>
                          <sin>
                            <sub>
                              <div>
                                <sub>
                                  <mul>
                                    <const value="0.012037718130248898" />
                                    <sub>
                                      <add>
                                        <sin>
                                          <lrf />
                                        </sin>
                                        <sub>
                                          <sub>
                                            <segment_id />
                                            <sub>
                                              <add>
                                                <segment_id />
                                                <lrf />
                                              </add>
                                              <mul>
                                                <pi />
                                                <time />
                                              </mul>
                                            </sub>
                                          </sub>
                                          <add>
                                            <lrf />
                                            <adf />
                                          </add>
                                        </sub>
                                      </add>
                                      <sin>
                                        <cos>
                                          <sin>
                                            <add>
                                              <const value="0.8140498095912627" />
                                              <segment_id />
                                            </add>
                                          </sin>
                                        </cos>
                                      </sin>
                                    </sub>
                                  </mul>
                                  <mul>
                                    <time />
                                    <segment_id />
                                  </mul>
                                </sub>
                                <sub>
                                  <const value="0.7870556313335031" />
                                  <lrf />
                                </sub>
                              </div>
                              <div>
                                <time />
                                <const value="0.03851828083178033" />
                              </div>
                            </sub>
                          </sin>
                          <add>
                            <time />
                            <adf />
                          </add>
                        </div>
                      </div>
                    </div>
                    <div>
                      <adf />
                      <adf />
                    </div>
                  </add>
                  <add>
                    <segment_id />
                    <pi />
                  </add>
                </mul>
                <mul>
                  <adf />
                  <pi />
                </mul>
              </mul>
            </cos>
            <mul>
              <adf />
              <pi />
            </mul>
          </sub>
          <mul>
            <lrf />
            <add>
              <add>
                <lrf />
                <lrf />
              </add>
              <mul>
                <sin>
                  <add>
                    <div>
                      <div>
                        <add>
                          <pi />
                          <mul>
                            <mul>
                              <lrf />
                              <add>
                                <add>
                                  <lrf />
                                  <lrf />
                                </add>
                                <mul>
                                  <sin>
                                    <add>
                                      <div>
                                        <div>
                                          <add>
                                            <pi />
                                            <mul>
                                              <sub>
                                                <sin>
                                                  <pi />
                                                </sin>
                                                <cos>
                                                  <time />
                                                </cos>
                                              </sub>
                                              <sin>
                                                <cos>
                                                  <sub>
                                                    <lrf />
                                                    <const value="0.5546098187519117" />
                                                  </sub>
                                                </cos>
                                              </sin>
                                            </mul>
                                          </add>
                                          <mul>
                                            <time />
                                            <time />
                                          </mul>
                                        </div>
                                        <sub>
                                          <adf />
                                          <segment_id />
                                        </sub>
                                      </div>
                                      <sub>
                                        <pi />
                                        <lrf />
                                      </sub>
                                    </add>
                                  </sin>
                                  <sub>
                                    <lrf />
                                    <adf />
                                  </sub>
                                </mul>
                              </add>
                            </mul>
                            <sin>
                              <cos>
                                <sub>
                                  <lrf />
                                  <const value="0.5546098187519117" />
                                </sub>
                              </cos>
                            </sin>
                          </mul>
                        </add>
                        <mul>
                          <time />
                          <time />
                        </mul>
                      </div>
                      <sub>
                        <adf />
                        <segment_id />
                      </sub>
                    </div>
                    <sub>
                      <pi />
                      <lrf />
                    </sub>
                  </add>
                </sin>
                <sub>
                  <lrf />
                  <adf />
                </sub>
              </mul>
            </add>
          </mul>
        </add>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="3" fitness="58.91288686549938" generation="1" index="121" scene="corridor" terrain="smooth" map_seed="1" trial_seeds="2528553172579475396">
    <genome version="2">
      <lrf orientation="109" range="217" threshold="227" />
      <horizontal>
        <div>
          <div>
            <segment_id />
            <pi />
          </div>
          <segment_id />
        </div>
      </horizontal>
      <vertical>
        <sub>
          <sin>
            <sub>
              <mul>
                <const value="0.40654648620382106" />
                <pi />
              </mul>
              <sub>
                <time />
                <segment_id />
              </sub>
            </sub>
          </sin>
          <mul>
            <adf />
            <pi />
          </mul>
        </sub>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="4" fitness="55.598643484052" generation="8" index="1" scene="corridor" terrain="rough" map_seed="209177815766447901" trial_seeds="13864994156260738925">
    <genome version="2">
      <lrf orientation="97" range="13" threshold="225" />
      <horizontal>
        <sub>
          <div>
            <div>
              <segment_id />
              <pi />
            </div>
            <segment_id />
          </div>
          <sin>
            <sin>
              <lrf />
            </sin>
          </sin>
        </sub>
      </horizontal>
      <vertical>
        <sub>
          <sub>
            <sin>
              <sub>
                <mul>
                  <const value="0.40654648620382106" />
                  <pi />
                </mul>
                <sub>
                  <time />
                  <segment_id />
                </sub>
              </sub>
            </sin>
            <mul>
              <adf />
              <pi />
            </mul>
          </sub>
          <sin>
            <sub>
              <lrf />
              <adf />
            </sub>
          </sin>
        </sub>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="5" fitness="54.902230958642654" generation="3" index="14" scene="corridor" terrain="rough" map_seed="2320059737314925508" trial_seeds="15510787589051575248">
    <genome version="2">
      <lrf orientation="112" range="50" threshold="174" />
      <horizontal>
        <sub>
          <div>
            <pi />
            <mul>
              <cos>
                <time />
              </cos>
              <add>
                <const value="0.8485102465153838" />
                <sub>
                  <div>
                    <pi />
                    <segment_id />
                  </div>
                  <segment_id />
                </sub>
              </add>
            </mul>
          </div>
          <mul>
            <lrf />
            <add>
              <lrf />
              <sub>
                <time />
                <sub>
                  <sin>
                    <pi />
                  </sin>
                  <div>
                    <pi />
                    <add>
                      <mul>
                        <const value="1.5588584177061067" />
                        <pi />
                      </mul>
                      <time />
                    </add>
                  </div>
                </sub>
              </sub>
            </add>
          </mul>
        </sub>
      </horizontal>
      <vertical>
        <sub>
          <sub>
            <cos>
              <mul>
                <mul>
                  <add>
                    <div>
                      <time />
                      <div>
                        <mul>
                          <cos>
                            <time />
                          </cos>
                          <mul>
                            <div>
                              <time />
                              <add>
                                <sub>
                                  <const value="1.8241918735786786" />
                                  <const value="0.02819782189450515" />
                                </sub>
                                <div>
                                  <segment_id />
                                  <adf />
                                </div>
                              </add>
                            </div>
                            <sub>
                              <time />
                              <pi />
                            </sub>
                          </mul>
                        </mul>
                        <cos>
                          <sin>
                            <add>
                              <time />
                              <adf />
                            </add>
                          </sin>
                        </cos>
                      </div>
                    </div>
                    <div>
                      <adf />
                      <adf />
                    </div>
                  </add>
                  <add>
                    <segment_id />
                    <pi />
                  </add>
                </mul>
                <mul>
                  <adf />
                  <pi />
                </mul>
              </mul>
            </cos>
            <mul>
              <adf />
              <pi />
            </mul>
          </sub>
          <mul>
            <lrf />
            <add>
              <pi />
              <div>
                <sin>
                  <add>
                    <div>
                      <mul>
                        <sub>
                          <const value="1.2244446098441852" />
                          <add>
                            <sub>
                              <sin>
                                <lrf />
                              </sin>
                              <sub>
                                <mul>
                                  <lrf />
                                  <div>
                                    <mul>
                                      <adf />
                                      <adf />
                                    </mul>
                                    <sub>
                                      <const value="0.8724271344440293" />
                                      <segment_id />
                                    </sub>
                                  </div>
                                </mul>
                                <div>
                                  <adf />
                                  <lrf />
                                </div>
                              </sub>
                            </sub>
                            <sin>
                              <cos>
                                <sub>
                                  <const value="1.2849745711070089" />
                                  <const value="0.3897115656760959" />
                                </sub>
                              </cos>
                            </sin>
                          </add>
                        </sub>
                        <add>
                          <segment_id />
                          <const value="0.8457598166110656" />
                        </add>
                      </mul>
                      <sub>
                        <pi />
                        <const value="1.3539208805630885" />
                      </sub>
                    </div>
                    <add>
                      <time />
                      <time />
                    </add>
                  </add>
                </sin>
                <div>
                  <lrf />
                  <adf />
                </div>
              </div>
            </add>
          </mul>
        </sub>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="6" fitness="54.715089520835136" generation="1" index="5" scene="corridor" terrain="smooth" map_seed="1" trial_seeds="2528553172579475396">
    <genome version="2">
      <lrf orientation="143" range="125" threshold="238" />
      <horizontal>
        <add>
          <div>
            <div>
              <segment_id />
              <pi />
            </div>
            <segment_id />
          </div>
          <mul>
            <lrf />
            <div>
              <sin>
                <const value="0.8304290992993493" />
              </sin>
              <mul>
                <mul>
                  <const value="0.0174927059927541" />
                  <const value="0.028773095893337874" />
                </mul>
                <lrf />
              </mul>
            </div>
          </mul>
        </add>
      </horizontal>
      <vertical>
        <sub>
          <sub>
            <sin>
              <sub>
                <mul>
                  <const value="0.40654648620382106" />
                  <pi />
                </mul>
                <sub>
                  <time />
                  <segment_id />
                </sub>
              </sub>
            </sin>
            <mul>
              <adf />
              <pi />
            </mul>
          </sub>
          <mul>
            <lrf />
            <add>
              <div>
                <lrf />
                <lrf />
              </div>
              <mul>
                <cos>
                  <add>
                    <div>
                      <pi />
                      <const value="1.955145218741412" />
                    </div>
                    <div>
                      <lrf />
                      <pi />
                    </div>
                  </add>
                </cos>
                <add>
                  <segment_id />
                  <lrf />
                </add>
              </mul>
            </add>
          </mul>
        </sub>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="7" fitness="54.715089520835136" generation="1" index="152" scene="corridor" terrain="smooth" map_seed="1" trial_seeds="2528553172579475396">
    <genome version="2">
      <lrf orientation="250" range="82" threshold="227" />
      <horizontal>
        <add>
          <div>
            <div>
              <segment_id />
              <pi />
            </div>
            <segment_id />
          </div>
          <mul>
            <lrf />
            <add>
              <pi />
              <mul>
                <add>
                  <const value="1.7649170766504823" />
                  <time />
                </add>
                <time />
              </mul>
            </add>
          </mul>
        </add>
      </horizontal>
      <vertical>
        <add>
          <sub>
            <sin>
              <sub>
                <mul>
                  <const value="0.40654648620382106" />
                  <pi />
                </mul>
                <sub>
                  <time />
                  <segment_id />
                </sub>
              </sub>
            </sin>
            <mul>
              <adf />
              <pi />
            </mul>
          </sub>
          <mul>
            <lrf />
            <div>
              <sin>
                <lrf />
              </sin>
              <mul>
                <cos>
                  <add>
                    <div>
                      <pi />
                      <segment_id />
                    </div>
                    <mul>
                      <pi />
                      <pi />
                    </mul>
                  </add>
                </cos>
                <add>
                  <time />
                  <lrf />
                </add>
              </mul>
            </div>
          </mul>
        </add>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="8" fitness="54.30303224175515" generation="38" index="54" scene="corridor" terrain="rough" map_seed="2685703810044188772" trial_seeds="17615963845329266678">
    <genome version="2">
      <lrf orientation="113" range="132" threshold="71" />
      <horizontal>
        <sub>
          <div>
            <pi />
            <mul>
              <mul>
                <lrf />
                <mul>
                  <add>
                    <segment_id />
                    <pi />
                  </add>
                  <sub>
                    <lrf />
                    <sub>
                      <mul>
                        <lrf />
                        <sub>
                          <sub>
                            <lrf />
                            <const value="1.9327451977355723" />
                          </sub>
                          <add>
                            <add>
                              <sin>
                                <lrf />
                              </sin>
                              <mul>
                                <segment_id />
                                <div>
                                  <segment_id />
                                  <add>
                                    <div>
                                      <pi />
                                      <mul>
                                        <cos>
                                          <time />
                                        </cos>
                                        <add>
                                          <const value="0.8485102465153838" />
                                          <sub>
                                            <div>
                                              <pi />
                                              <segment_id />
                                            </div>
                                            <segment_id />
                                          </sub>
                                        </add>
                                      </mul>
                                    </div>
                                    <sub>
                                      <sub>
                                        <lrf />
                                        <mul>
                                          <lrf />
                                          <div>
                                            <lrf />
                                            <sin>
                                              <mul>
                                                <sin>
                                                  <segment_id />
                                                </sin>
                                                <sin>
                                                  <sin>
                                                    <time />
                                                  </sin>
                                                </sin>
                                              </mul>
                                            </sin>
                                          </div>
                                        </mul>
                                      </sub>
                                      <sin>
                                        <sin>
                                          <lrf />
                                        </sin>
                                      </sin>
                                    </sub>
                                  </add>
                                </div>
                              </mul>
                            </add>
                            <lrf />
                          </add>
                        </sub>
                      </mul>
                      <div>
                        <pi />
                        <segment_id />
                      </div>
                    </sub>
                  </sub>
                </mul>
              </mul>
              <add>
                <const value="0.8485102465153838" />
                <sub>
                  <div>
                    <pi />
                    <segment_id />
                  </div>
                  <segment_id />
                </sub>
              </add>
            </mul>
          </div>
          <sub>
            <sub>
              <sin>
                <segment_id />
              </sin>
              <sub>
                <mul>
                  <sub>
                    <time />
                    <div>
                      <segment_id />
                      <pi />
                    </div>
                  </sub>
                  <sin>
                    <cos>
                      <time />
                    </cos>
                  </sin>
                </mul>
                <mul>
                  <lrf />
                  <add>
                    <const value="1.340871946576995" />
                    <add>
                      <sin>
                        <add>
                          <mul>
                            <const value="1.3151127152255009" />
                            <lrf />
                          </mul>
                          <cos>
                            <time />
                          </cos>
                        </add>
                      </sin>
                      <cos>
                        <sin>
                          <sin>
                            <segment_id />
                          </sin>
                        </sin>
                      </cos>
                    </add>
                  </add>
                </mul>
              </sub>
            </sub>
            <cos>
              <time />
            </cos>
          </sub>
        </sub>
      </horizontal>
      <vertical>
        <add>
          <sub>
            <cos>
              <mul>
                <mul>
                  <add>
                    <div>
                      <time />
                      <div>
                        <mul>
                          <cos>
                            <time />
                          </cos>
                          <mul>
                            <sub>
                              <const value="0.9927650742113994" />
                              <segment_id />
                            </sub>
                            <sub>
                              <time />
                              <pi />
                            </sub>
                          </mul>
                        </mul>
                        <cos>
                          <sin>
                            <add>
                              <time />
                              <adf />
                            </add>
                          </sin>
                        </cos>
                      </div>
                    </div>
                    <div>
                      <adf />
                      <adf />
                    </div>
                  </add>
                  <add>
                    <segment_id />
                    <pi />
                  </add>
                </mul>
                <mul>
                  <adf />
                  <pi />
                </mul>
              </mul>
            </cos>
            <mul>
              <adf />
              <pi />
            </mul>
          </sub>
          <mul>
            <lrf />
            <add>
              <add>
                <lrf />
                <lrf />
              </add>
              <mul>
                <sin>
                  <add>
                    <div>
                      <div>
                        <add>
                          <pi />
                          <mul>
                            <sub>
                              <sin>
                                <pi />
                              </sin>
                              <cos>
                                <time />
                              </cos>
                            </sub>
                            <mul>
                              <mul>
                                <add>
                                  <div>
                                    <time />
                                    <div>
                                      <mul>
                                        <cos>
                                          <time />
                                        </cos>
                                        <mul>
                                          <div>
                                            <time />
                                            <add>
                                              <sub>
                                                <const value="1.8241918735786786" />
                                                <const value="0.02819782189450515" />
                                              </sub>
                                              <div>
                                                <div>
                                                  <segment_id />
                                                  <adf />
                                                </div>
                                                <adf />
                                              </div>
                                            </add>
                                          </div>
                                          <sub>
                                            <time />
                                            <pi />
                                          </sub>
                                        </mul>
                                      </mul>
                                      <cos>
                                        <sin>
                                          <add>
                                            <time />
                                            <adf />
                                          </add>
                                        </sin>
                                      </cos>
                                    </div>
                                  </div>
                                  <sub>
                                    <cos>
                                      <mul>
                                        <mul>
                                          <add>
                                            <div>
                                              <time />
                                              <div>
                                                <add>
                                                  <segment_id />
                                                  <time />
                                                </add>
                                                <cos>
                                                  <sin>
                                                    <add>
                                                      <time />
                                                      <adf />
                                                    </add>
                                                  </sin>
                                                </cos>
                                              </div>
                                            </div>
                                            <div>
                                              <adf />
                                              <adf />
                                            </div>
                                          </add>
                                          <add>
                                            <segment_id />
                                            <pi />
                                          </add>
                                        </mul>
                                        <mul>
                                          <adf />
                                          <pi />
                                        </mul>
                                      </mul>
                                    </cos>
                                    <mul>
                                      <adf />
                                      <pi />
                                    </mul>
                                  </sub>
                                </add>
                                <add>
                                  <segment_id />
                                  <pi />
                                </add>
                              </mul>
                              <mul>
                                <adf />
                                <pi />
                              </mul>
                            </mul>
                          </mul>
                        </add>
                        <sub>
                          <segment_id />
                          <const value="0.7638275979463778" />
                        </sub>
                      </div>
                      <sin>
                        <adf />
                      </sin>
                    </div>
                    <sub>
                      <pi />
                      <sin>
                        <adf />
                      </sin>
                    </sub>
                  </add>
                </sin>
                <sub>
                  <cos>
                    <mul>
                      <div>
                        <add>
                          <segment_id />
                          <adf />
                        </add>
                        <add>
                          <time />
                          <adf />
                        </add>
                      </div>
                      <sin>
                        <adf />
                      </sin>
                    </mul>
                  </cos>
                  <adf />
                </sub>
              </mul>
            </add>
          </mul>
        </add>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="9" fitness="53.38924480952713" generation="22" index="39" scene="corridor" terrain="rough" map_seed="3508648399545568194" trial_seeds="8967564840784241663">
    <genome version="2">
      <lrf orientation="28" range="199" threshold="174" />
      <horizontal>
        <add>
          <div>
            <pi />
            <mul>
              <cos>
                <time />
              </cos>
              <add>
                <const value="0.8485102465153838" />
                <sub>
                  <div>
                    <pi />
                    <segment_id />
                  </div>
                  <segment_id />
                </sub>
              </add>
            </mul>
          </div>
          <mul>
            <lrf />
            <sin>
              <mul>
                <sin>
                  <segment_id />
                </sin>
                <sin>
                  <cos>
                    <time />
                  </cos>
                </sin>
              </mul>
            </sin>
          </mul>
        </add>
      </horizontal>
      <vertical>
        <sub>
          <sub>
            <cos>
              <mul>
                <mul>
                  <add>
                    <div>
                      <time />
                      <div>
                        <cos>
                          <time />
                        </cos>
                        <cos>
                          <sin>
                            <add>
                              <time />
                              <adf />
                            </add>
                          </sin>
                        </cos>
                      </div>
                    </div>
                    <cos>
                      <div>
                        <const value="0.5141899814918274" />
                        <adf />
                      </div>
                    </cos>
                  </add>
                  <add>
                    <segment_id />
                    <pi />
                  </add>
                </mul>
                <mul>
                  <adf />
                  <pi />
                </mul>
              </mul>
            </cos>
            <mul>
              <adf />
              <pi />
            </mul>
          </sub>
          <mul>
            <lrf />
            <add>
              <mul>
                <adf />
                <time />
              </mul>
              <mul>
                <sin>
                  <div>
                    <div>
                      <mul>
                        <sin>
                          <sub>
                            <mul>
                              <const value="0.40654648620382106" />
                              <pi />
                            </mul>
                            <sub>
                              <time />
                              <segment_id />
                            </sub>
                          </sub>
                        </sin>
                        <mul>
                          <lrf />
                          <segment_id />
                        </mul>
                      </mul>
                      <sub>
                        <const value="1.9014387522094973" />
                        <adf />
                      </sub>
                    </div>
                    <mul>
                      <adf />
                      <pi />
                    </mul>
                  </div>
                </sin>
                <add>
                  <segment_id />
                  <time />
                </add>
              </mul>
            </add>
          </mul>
        </sub>
      </vertical>
    </genome>
  </entry>
</hall_of_fame>
