<?xml version="1.0" encoding="UTF-8"?>
<hall_of_fame version="1" size="10" aggregate="mean">
  <entry stage="2" rank="0" fitness="92.1391579676019" generation="33" index="55" scene="corridor" terrain="rough" map_seed="2340220882304327655" trial_seeds="601269786721383048">
    <genome version="2">
      <lrf orientation="62" range="56" threshold="240" />
      <horizontal>
        <add>
          <sin>
            <sub>
              <mul>
                <sin>
                  <const value="1.2897205175756503" />
                </sin>
                <sub>
                  <mul>
                    <pi />
                    <add>
                      <time />
                      <segment_id />
                    </add>
                  </mul>
                  <segment_id />
                </sub>
              </mul>
              <add>
                <time />
                <segment_id />
              </add>
            </sub>
          </sin>
          <mul>
            <lrf />
            <sub>
              <cos>
                <const value="0.9579491319817655" />
              </cos>
              <sin>
                <mul>
                  <cos>
                    <sub>
                      <pi />
                      <sub>
                        <sin>
                          <const value="1.2897205175756503" />
                        </sin>
                        <sin>
                          <pi />
                        </sin>
                      </sub>
                    </sub>
                  </cos>
                  <pi />
                </mul>
              </sin>
            </sub>
          </mul>
        </add>
      </horizontal>
      <vertical>
        <add>
          <sub>
            <cos>
              <segment_id />
            </cos>
            <mul>
              <sin>
                <sin>
                  <const value="0.9633951450620302" />
                </sin>
              </sin>
              <segment_id />
            </mul>
          </sub>
          <sub>
            <mul>
              <sin>
                <const value="0.9633951450620302" />
              </sin>
              <div>
                <time />
                <adf />
              </div>
            </mul>
            <sin>
              <const value="0.033616240437514655" />
            </sin>
          </sub>
        </add>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="1" fitness="91.94776147912118" generation="32" index="83" scene="corridor" terrain="rough" map_seed="4013356597431494948" trial_seeds="7824224307361434474">
    <genome version="2">
      <lrf orientation="62" range="56" threshold="226" />
      <horizontal>
        <add>
          <sin>
            <sub>
              <mul>
                <cos>
                  <const value="0.9579491319817655" />
                </cos>
                <sub>
                  <mul>
                    <pi />
                    <add>
                      <time />
                      <segment_id />
                    </add>
                  </mul>
                  <segment_id />
                </sub>
              </mul>
              <sub>
                <lrf />
                <div>
                  <pi />
                  <time />
                </div>
              </sub>
            </sub>
          </sin>
          <mul>
            <lrf />
            <div>
              <cos>
                <segment_id />
              </cos>
              <cos>
                <add>
                  <div>
                    <lrf />
                    <mul>
                      <cos>
                        <mul>
                          <lrf />
                          <div>
                            <cos>
                              <segment_id />
                            </cos>
                            <cos>
                              <add>
                                <div>
                                  <lrf />
                                  <mul>
                                    <cos>
                                      <sub>
                                        <pi />
                                        <sub>
                                          <sin>
                                            <const value="1.2897205175756503" />
                                          </sin>
                                          <sin>
                                            <pi />
                                          </sin>
                                        </sub>
                                      </sub>
                                    </cos>
                                    <sin>
                                      <sin>
                                        <segment_id />
                                      </sin>
                                    </sin>
                                  </mul>
                                </div>
                                <mul>
                                  <segment_id />
                                  <pi />
                                </mul>
                              </add>
                            </cos>
                          </div>
                        </mul>
                      </cos>
                      <sin>
                        <mul>
                          <cos>
                            <segment_id />
                          </cos>
                          <lrf />
                        </mul>
                      </sin>
                    </mul>
                  </div>
                  <mul>
                    <mul>
                      <lrf />
                      <pi />
                    </mul>
                    <pi />
                  </mul>
                </add>
              </cos>
            </div>
          </mul>
        </add>
      </horizontal>
      <vertical>
        <add>
          <sub>
            <cos>
              <segment_id />
            </cos>
            <sin>
              <mul>
                <const value="1.2066654038299376" />
                <segment_id />
              </mul>
            </sin>
          </sub>
          <mul>
            <time />
            <div>
              <time />
              <adf />
            </div>
          </mul>
        </add>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="2" fitness="89.9401054662403" generation="27" index="76" scene="corridor" terrain="rough" map_seed="8960287336751606542" trial_seeds="7818740737622214444">
    <genome version="2">
      <lrf orientation="62" range="76" threshold="240" />
      <horizontal>
        <add>
          <sin>
            <sub>
              <mul>
                <sin>
                  <const value="1.2897205175756503" />
                </sin>
                <sub>
                  <mul>
                    <pi />
                    <add>
                      <time />
                      <segment_id />
                    </add>
                  </mul>
                  <segment_id />
                </sub>
              </mul>
              <add>
                <time />
                <segment_id />
              </add>
            </sub>
          </sin>
          <mul>
            <lrf />
            <sub>
              <cos>
                <const value="0.9579491319817655" />
              </cos>
              <sin>
                <mul>
                  <sub>
                    <lrf />
                    <div>
                      <pi />
                      <const value="0.2866339547674326" />
                    </div>
                  </sub>
                  <lrf />
                </mul>
              </sin>
            </sub>
          </mul>
        </add>
      </horizontal>
      <vertical>
        <add>
          <sub>
            <cos>
              <segment_id />
            </cos>
            <div>
              <cos>
                <segment_id />
              </cos>
              <adf />
            </div>
          </sub>
          <sub>
            <mul>
              <sin>
                <const value="0.9633951450620302" />
              </sin>
              <div>
                <time />
                <adf />
              </div>
            </mul>
            <sin>
              <const value="0.033616240437514655" />
            </sin>
          </sub>
        </add>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="3" fitness="89.87561418408218" generation="32" index="68" scene="corridor" terrain="rough" map_seed="4013356597431494948" trial_seeds="7824224307361434474">
    <genome version="2">
      <lrf orientation="62" range="56" threshold="226" />
      <horizontal>
        <add>
          <sin>
            <sub>
              <mul>
                <sin>
                  <const value="1.2897205175756503" />
                </sin>
                <sub>
                  <mul>
                    <pi />
                    <add>
                      <time />
                      <segment_id />
                    </add>
                  </mul>
                  <segment_id />
                </sub>
              </mul>
              <add>
                <time />
                <segment_id />
              </add>
            </sub>
          </sin>
          <mul>
            <lrf />
            <sub>
              <cos>
                <const value="0.9579491319817655" />
              </cos>
              <sin>
                <mul>
                  <sub>
                    <lrf />
                    <div>
                      <pi />
                      <const value="0.2866339547674326" />
                    </div>
                  </sub>
                  <lrf />
                </mul>
              </sin>
            </sub>
          </mul>
        </add>
      </horizontal>
      <vertical>
        <add>
          <sub>
            <cos>
              <segment_id />
            </cos>
            <div>
              <cos>
                <segment_id />
              </cos>
              <mul>
                <adf />
                <div>
                  <time />
                  <adf />
                </div>
              </mul>
            </div>
          </sub>
          <sub>
            <mul>
              <sin>
                <const value="0.9633951450620302" />
              </sin>
              <div>
                <time />
                <adf />
              </div>
            </mul>
            <sin>
              <const value="0.033616240437514655" />
            </sin>
          </sub>
        </add>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="4" fitness="88.4422297554488" generation="31" index="61" scene="corridor" terrain="rough" map_seed="8498896244621671543" trial_seeds="4749425071339663232">
    <genome version="2">
      <lrf orientation="62" range="76" threshold="226" />
      <horizontal>
        <add>
          <sin>
            <sub>
              <mul>
                <sin>
                  <const value="1.2897205175756503" />
                </sin>
                <sub>
                  <mul>
                    <pi />
                    <add>
                      <time />
                      <segment_id />
                    </add>
                  </mul>
                  <segment_id />
                </sub>
              </mul>
              <add>
                <time />
                <segment_id />
              </add>
            </sub>
          </sin>
          <mul>
            <lrf />
            <sub>
              <cos>
                <const value="0.9579491319817655" />
              </cos>
              <sin>
                <mul>
                  <sub>
                    <lrf />
                    <div>
                      <pi />
                      <const value="0.2866339547674326" />
                    </div>
                  </sub>
                  <lrf />
                </mul>
              </sin>
            </sub>
          </mul>
        </add>
      </horizontal>
      <vertical>
        <add>
          <sub>
            <cos>
              <segment_id />
            </cos>
            <div>
              <cos>
                <segment_id />
              </cos>
              <adf />
            </div>
          </sub>
          <sub>
            <cos>
              <segment_id />
            </cos>
            <add>
              <lrf />
              <mul>
                <time />
                <div>
                  <time />
                  <adf />
                </div>
              </mul>
            </add>
          </sub>
        </add>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="5" fitness="86.99031090820934" generation="32" index="9" scene="corridor" terrain="rough" map_seed="4013356597431494948" trial_seeds="7824224307361434474">
    <genome version="2">
      <lrf orientation="62" range="17" threshold="240" />
      <horizontal>
        <add>
          <sin>
            <sub>
              <mul>
                <cos>
                  <const value="0.9579491319817655" />
                </cos>
                <sub>
                  <mul>
                    <pi />
                    <add>
                      <time />
                      <segment_id />
                    </add>
                  </mul>
                  <segment_id />
                </sub>
              </mul>
              <const value="1.2415510410897135" />
            </sub>
          </sin>
          <mul>
            <lrf />
            <div>
              <cos>
                <segment_id />
              </cos>
              <cos>
                <sub>
                  <sub>
                    <lrf />
                    <div>
                      <pi />
                      <time />
                    </div>
                  </sub>
                  <segment_id />
                </sub>
              </cos>
            </div>
          </mul>
        </add>
      </horizontal>
      <vertical>
        <add>
          <sub>
            <sub>
              <cos>
                <segment_id />
              </cos>
              <div>
                <cos>
                  <segment_id />
                </cos>
                <mul>
                  <const value="1.3624732976259573" />
                  <segment_id />
                </mul>
              </div>
            </sub>
            <div>
              <div>
                <sub>
                  <cos>
                    <segment_id />
                  </cos>
                  <div>
                    <cos>
                      <segment_id />
                    </cos>
                    <mul>
                      <const value="1.3624732976259573" />
                      <segment_id />
                    </mul>
                  </div>
                </sub>
                <cos>
                  <segment_id />
                </cos>
              </div>
              <sin>
                <mul>
                  <const value="1.2066654038299376" />
                  <segment_id />
                </mul>
              </sin>
            </div>
          </sub>
          <mul>
            <sin>
              <const value="0.9633951450620302" />
            </sin>
            <div>
              <time />
              <adf />
            </div>
          </mul>
        </add>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="6" fitness="84.99934737968128" generation="33" index="43" scene="corridor" terrain="rough" map_seed="2340220882304327655" trial_seeds="601269786721383048">
    <genome version="2">
      <lrf orientation="62" range="56" threshold="240" />
      <horizontal>
        <add>
          <sin>
            <sub>
              <mul>
                <sin>
                  <const value="1.2897205175756503" />
                </sin>
                <sub>
                  <mul>
                    <pi />
                    <add>
                      <time />
                      <segment_id />
                    </add>
                  </mul>
                  <segment_id />
                </sub>
              </mul>
              <add>
                <time />
                <segment_id />
              </add>
            </sub>
          </sin>
          <mul>
            <lrf />
            <sub>
              <sin>
                <sin>
                  <segment_id />
                </sin>
              </sin>
              <sub>
                <sin>
                  <const value="1.2897205175756503" />
                </sin>
                <sin>
                  <pi />
                </sin>
              </sub>
            </sub>
          </mul>
        </add>
      </horizontal>
      <vertical>
        <add>
          <sub>
            <cos>
              <segment_id />
            </cos>
            <sin>
              <mul>
                <const value="1.2066654038299376" />
                <segment_id />
              </mul>
            </sin>
          </sub>
          <mul>
            <sin>
              <const value="0.9633951450620302" />
            </sin>
            <div>
              <time />
              <adf />
            </div>
          </mul>
        </add>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="7" fitness="84.99934737968128" generation="33" index="75" scene="corridor" terrain="rough" map_seed="2340220882304327655" trial_seeds="601269786721383048">
    <genome version="2">
      <lrf orientation="62" range="76" threshold="240" />
      <horizontal>
        <add>
          <sin>
            <sub>
              <mul>
                <sin>
                  <const value="1.2897205175756503" />
                </sin>
                <sub>
                  <mul>
                    <pi />
                    <add>
                      <time />
                      <segment_id />
                    </add>
                  </mul>
                  <segment_id />
                </sub>
              </mul>
              <add>
                <time />
                <segment_id />
              </add>
            </sub>
          </sin>
          <mul>
            <lrf />
            <sub>
              <sin>
                <sin>
                  <segment_id />
                </sin>
              </sin>
              <sub>
                <sin>
                  <const value="1.2897205175756503" />
                </sin>
                <sin>
                  <pi />
                </sin>
              </sub>
            </sub>
          </mul>
        </add>
      </horizontal>
      <vertical>
        <add>
          <sub>
            <cos>
              <segment_id />
            </cos>
            <sin>
              <mul>
                <const value="1.2066654038299376" />
                <segment_id />
              </mul>
            </sin>
          </sub>
          <mul>
            <sin>
              <const value="0.9633951450620302" />
            </sin>
            <div>
              <time />
              <adf />
            </div>
          </mul>
        </add>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="8" fitness="83.62688731142195" generation="23" index="124" scene="corridor" terrain="rough" map_seed="910373488889299083" trial_seeds="3758217739432862153">
    <genome version="2">
      <lrf orientation="62" range="81" threshold="230" />
      <horizontal>
        <add>
          <sin>
            <sub>
              <mul>
                <sin>
                  <const value="1.2897205175756503" />
                </sin>
                <sub>
                  <mul>
                    <pi />
                    <add>
                      <time />
                      <segment_id />
                    </add>
                  </mul>
                  <segment_id />
                </sub>
              </mul>
              <add>
                <time />
                <segment_id />
              </add>
            </sub>
          </sin>
          <mul>
            <lrf />
            <sub>
              <cos>
                <cos>
                  <segment_id />
                </cos>
              </cos>
              <sub>
                <sin>
                  <const value="1.2897205175756503" />
                </sin>
                <sin>
                  <pi />
                </sin>
              </sub>
            </sub>
          </mul>
        </add>
      </horizontal>
      <vertical>
        <add>
          <sub>
            <cos>
              <segment_id />
            </cos>
            <div>
              <cos>
                <segment_id />
              </cos>
              <mul>
                <const value="1.3624732976259573" />
                <segment_id />
              </mul>
            </div>
          </sub>
          <sub>
            <mul>
              <sin>
                <const value="0.9633951450620302" />
              </sin>
              <div>
                <time />
                <adf />
              </div>
            </mul>
            <sin>
              <const value="0.033616240437514655" />
            </sin>
          </sub>
        </add>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="9" fitness="82.49298611087401" generation="33" index="126" scene="corridor" terrain="rough" map_seed="2340220882304327655" trial_seeds="601269786721383048">
    <genome version="2">
      <lrf orientation="62" range="56" threshold="226" />
      <horizontal>
        <add>
          <sin>
            <sub>
              <mul>
                <cos>
                  <const value="0.9579491319817655" />
                </cos>
                <sub>
                  <mul>
                    <pi />
                    <add>
                      <time />
                      <segment_id />
                    </add>
                  </mul>
                  <segment_id />
                </sub>
              </mul>
              <sub>
                <lrf />
                <div>
                  <pi />
                  <time />
                </div>
              </sub>
            </sub>
          </sin>
          <mul>
            <lrf />
            <sin>
              <sub>
                <mul>
                  <sin>
                    <const value="1.2897205175756503" />
                  </sin>
                  <sub>
                    <mul>
                      <pi />
                      <add>
                        <time />
                        <segment_id />
                      </add>
                    </mul>
                    <segment_id />
                  </sub>
                </mul>
                <mul>
                  <cos>
                    <const value="0.9579491319817655" />
                  </cos>
                  <sub>
                    <mul>
                      <pi />
                      <add>
                        <time />
                        <segment_id />
                      </add>
                    </mul>
                    <segment_id />
                  </sub>
                </mul>
              </sub>
            </sin>
          </mul>
        </add>
      </horizontal>
      <vertical>
        <add>
          <sub>
            <cos>
              <segment_id />
            </cos>
            <sin>
              <mul>
                <const value="1.2066654038299376" />
                <segment_id />
              </mul>
            </sin>
          </sub>
          <mul>
            <sin>
              <const value="0.9633951450620302" />
            </sin>
            <div>
              <time />
              <adf />
            </div>
          </mul>
        </add>
      </vertical>
    </genome>
  </entry>
</hall_of_fame>
