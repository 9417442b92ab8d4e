<?xml version="1.0" encoding="UTF-8"?>
<hall_of_fame version="1" size="10" aggregate="mean">
  <entry stage="1" rank="0" fitness="134.8335999325777" generation="16" index="188" scene="plain" terrain="smooth" map_seed="1" trial_seeds="10323548817461899734">
    <genome version="2">
      <lrf orientation="105" range="236" threshold="27" />
      <horizontal>
        <sub>
          <sin>
            <sub>
              <sin>
                <sin>
                  <pi />
                </sin>
              </sin>
              <sub>
                <const value="0.07974833322920238" />
                <sin>
                  <pi />
                </sin>
              </sub>
            </sub>
          </sin>
          <sub>
            <const value="0.07974833322920238" />
            <sin>
              <pi />
            </sin>
          </sub>
        </sub>
      </horizontal>
      <vertical>
        <cos>
          <add>
            <sub>
              <segment_id />
              <time />
            </sub>
            <sin>
              <cos>
                <cos>
                  <add>
                    <sub>
                      <segment_id />
                      <time />
                    </sub>
                    <sin>
                      <cos>
                        <sub>
                          <div>
                            <const value="1.0136879112092456" />
                            <time />
                          </div>
                          <sub>
                            <cos>
                              <cos>
                                <segment_id />
                              </cos>
                            </cos>
                            <div>
                              <cos>
                                <cos>
                                  <segment_id />
                                </cos>
                              </cos>
                              <time />
                            </div>
                          </sub>
                        </sub>
                      </cos>
                    </sin>
                  </add>
                </cos>
              </cos>
            </sin>
          </add>
        </cos>
      </vertical>
    </genome>
  </entry>
  <entry stage="1" rank="1" fitness="125.513977813286" generation="21" index="22" scene="plain" terrain="smooth" map_seed="1" trial_seeds="16084842378213469597">
    <genome version="2">
      <lrf orientation="105" range="236" threshold="27" />
      <horizontal>
        <sub>
          <sin>
            <sin>
              <pi />
            </sin>
          </sin>
          <sub>
            <const value="0.07974833322920238" />
            <sin>
              <mul>
                <const value="1.9549580980563315" />
                <pi />
              </mul>
            </sin>
          </sub>
        </sub>
      </horizontal>
      <vertical>
        <cos>
          <add>
            <sub>
              <segment_id />
              <time />
            </sub>
            <sin>
              <cos>
                <add>
                  <add>
                    <sin>
                      <add>
                        <add>
                          <cos>
                            <cos>
                              <cos>
                                <pi />
                              </cos>
                            </cos>
                          </cos>
                          <add>
                            <pi />
                            <segment_id />
                          </add>
                        </add>
                        <sub>
                          <segment_id />
                          <segment_id />
                        </sub>
                      </add>
                    </sin>
                    <sin>
                      <const value="1.090193895282214" />
                    </sin>
                  </add>
                  <sub>
                    <add>
                      <div>
                        <const value="0.48470086053435524" />
                        <segment_id />
                      </div>
                      <cos>
                        <pi />
                      </cos>
                    </add>
                    <mul>
                      <cos>
                        <sub>
                          <segment_id />
                          <time />
                        </sub>
                      </cos>
                      <cos>
                        <add>
                          <sub>
                            <segment_id />
                            <time />
                          </sub>
                          <sin>
                            <cos>
                              <sub>
                                <sub>
                                  <pi />
                                  <time />
                                </sub>
                                <sub>
                                  <cos>
                                    <cos>
                                      <segment_id />
                                    </cos>
                                  </cos>
                                  <sin>
                                    <adf />
                                  </sin>
                                </sub>
                              </sub>
                            </cos>
                          </sin>
                        </add>
                      </cos>
                    </mul>
                  </sub>
                </add>
              </cos>
            </sin>
          </add>
        </cos>
      </vertical>
    </genome>
  </entry>
  <entry stage="1" rank="2" fitness="112.82080789172123" generation="16" index="124" scene="plain" terrain="smooth" map_seed="1" trial_seeds="10323548817461899734">
    <genome version="2">
      <lrf orientation="105" range="236" threshold="27" />
      <horizontal>
        <sub>
          <sin>
            <sub>
              <sin>
                <sin>
                  <pi />
                </sin>
              </sin>
              <sub>
                <const value="0.07974833322920238" />
                <sin>
                  <pi />
                </sin>
              </sub>
            </sub>
          </sin>
          <sub>
            <const value="0.07974833322920238" />
            <sin>
              <pi />
            </sin>
          </sub>
        </sub>
      </horizontal>
      <vertical>
        <cos>
          <add>
            <sub>
              <segment_id />
              <time />
            </sub>
            <sin>
              <cos>
                <add>
                  <cos>
                    <sin>
                      <const value="1.6575713505952008" />
                    </sin>
                  </cos>
                  <sin>
                    <adf />
                  </sin>
                </add>
              </cos>
            </sin>
          </add>
        </cos>
      </vertical>
    </genome>
  </entry>
  <entry stage="1" rank="3" fitness="104.47549628248187" generation="19" index="173" scene="plain" terrain="smooth" map_seed="1" trial_seeds="11280758082774910068">
    <genome version="2">
      <lrf orientation="105" range="236" threshold="27" />
      <horizontal>
        <sub>
          <sin>
            <pi />
          </sin>
          <sub>
            <const value="0.07974833322920238" />
            <sub>
              <sin>
                <sin>
                  <pi />
                </sin>
              </sin>
              <sub>
                <const value="0.07974833322920238" />
                <sin>
                  <pi />
                </sin>
              </sub>
            </sub>
          </sub>
        </sub>
      </horizontal>
      <vertical>
        <cos>
          <add>
            <sub>
              <segment_id />
              <time />
            </sub>
            <sin>
              <cos>
                <sub>
                  <div>
                    <const value="1.0136879112092456" />
                    <time />
                  </div>
                  <sin>
                    <cos>
                      <sub>
                        <div>
                          <const value="1.0136879112092456" />
                          <time />
                        </div>
                        <sin>
                          <cos>
                            <cos>
                              <segment_id />
                            </cos>
                          </cos>
                        </sin>
                      </sub>
                    </cos>
                  </sin>
                </sub>
              </cos>
            </sin>
          </add>
        </cos>
      </vertical>
    </genome>
  </entry>
  <entry stage="1" rank="4" fitness="101.18240931583242" generation="21" index="0" scene="plain" terrain="smooth" map_seed="1" trial_seeds="16084842378213469597">
    <genome version="2">
      <lrf orientation="105" range="236" threshold="27" />
      <horizontal>
        <sub>
          <sin>
            <sin>
              <pi />
            </sin>
          </sin>
          <sub>
            <const value="0.07974833322920238" />
            <sin>
              <sin>
                <pi />
              </sin>
            </sin>
          </sub>
        </sub>
      </horizontal>
      <vertical>
        <cos>
          <add>
            <sub>
              <segment_id />
              <time />
            </sub>
            <sin>
              <cos>
                <add>
                  <add>
                    <sin>
                      <add>
                        <add>
                          <cos>
                            <cos>
                              <cos>
                                <pi />
                              </cos>
                            </cos>
                          </cos>
                          <add>
                            <pi />
                            <segment_id />
                          </add>
                        </add>
                        <sub>
                          <segment_id />
                          <segment_id />
                        </sub>
                      </add>
                    </sin>
                    <sin>
                      <const value="1.090193895282214" />
                    </sin>
                  </add>
                  <sub>
                    <add>
                      <div>
                        <const value="0.48470086053435524" />
                        <segment_id />
                      </div>
                      <cos>
                        <pi />
                      </cos>
                    </add>
                    <mul>
                      <div>
                        <pi />
                        <time />
                      </div>
                      <sub>
                        <segment_id />
                        <segment_id />
                      </sub>
                    </mul>
                  </sub>
                </add>
              </cos>
            </sin>
          </add>
        </cos>
      </vertical>
    </genome>
  </entry>
  <entry stage="1" rank="5" fitness="100.12594241217596" generation="39" index="159" scene="plain" terrain="smooth" map_seed="1" trial_seeds="7649755485706464378">
    <genome version="2">
      <lrf orientation="105" range="236" threshold="27" />
      <horizontal>
        <sub>
          <sin>
            <sub>
              <sub>
                <const value="0.07974833322920238" />
                <sin>
                  <pi />
                </sin>
              </sub>
              <sub>
                <const value="0.07974833322920238" />
                <sin>
                  <pi />
                </sin>
              </sub>
            </sub>
          </sin>
          <sub>
            <const value="0.07974833322920238" />
            <mul>
              <sub>
                <sin>
                  <pi />
                </sin>
                <sin>
                  <pi />
                </sin>
              </sub>
              <cos>
                <const value="1.4409441717328786" />
              </cos>
            </mul>
          </sub>
        </sub>
      </horizontal>
      <vertical>
        <cos>
          <add>
            <sub>
              <segment_id />
              <time />
            </sub>
            <sin>
              <cos>
                <cos>
                  <add>
                    <segment_id />
                    <sin>
                      <cos>
                        <segment_id />
                      </cos>
                    </sin>
                  </add>
                </cos>
              </cos>
            </sin>
          </add>
        </cos>
      </vertical>
    </genome>
  </entry>
  <entry stage="1" rank="6" fitness="97.3854585234721" generation="31" index="66" scene="plain" terrain="smooth" map_seed="1" trial_seeds="13942577365063058018">
    <genome version="2">
      <lrf orientation="105" range="236" threshold="27" />
      <horizontal>
        <sub>
          <sin>
            <pi />
          </sin>
          <sub>
            <const value="0.07974833322920238" />
            <sin>
              <pi />
            </sin>
          </sub>
        </sub>
      </horizontal>
      <vertical>
        <cos>
          <add>
            <sub>
              <segment_id />
              <time />
            </sub>
            <sin>
              <cos>
                <cos>
                  <segment_id />
                </cos>
              </cos>
            </sin>
          </add>
        </cos>
      </vertical>
    </genome>
  </entry>
  <entry stage="1" rank="7" fitness="93.62873621948617" generation="30" index="165" scene="plain" terrain="smooth" map_seed="1" trial_seeds="4074691788766639747">
    <genome version="2">
      <lrf orientation="105" range="236" threshold="27" />
      <horizontal>
        <sub>
          <sin>
            <sub>
              <sub>
                <const value="0.07974833322920238" />
                <sub>
                  <const value="0.07974833322920238" />
                  <sin>
                    <pi />
                  </sin>
                </sub>
              </sub>
              <sub>
                <const value="0.07974833322920238" />
                <sin>
                  <pi />
                </sin>
              </sub>
            </sub>
          </sin>
          <sin>
            <pi />
          </sin>
        </sub>
      </horizontal>
      <vertical>
        <cos>
          <add>
            <sub>
              <segment_id />
              <time />
            </sub>
            <sin>
              <cos>
                <cos>
                  <add>
                    <segment_id />
                    <sin>
                      <cos>
                        <sub>
                          <div>
                            <const value="1.0136879112092456" />
                            <sin>
                              <add>
                                <add>
                                  <cos>
                                    <cos>
                                      <cos>
                                        <pi />
                                      </cos>
                                    </cos>
                                  </cos>
                                  <add>
                                    <pi />
                                    <segment_id />
                                  </add>
                                </add>
                                <sub>
                                  <segment_id />
                                  <segment_id />
                                </sub>
                              </add>
                            </sin>
                          </div>
                          <sub>
                            <cos>
                              <cos>
                                <segment_id />
                              </cos>
                            </cos>
                            <add>
                              <div>
                                <time />
                                <time />
                              </div>
                              <cos>
                                <segment_id />
                              </cos>
                            </add>
                          </sub>
                        </sub>
                      </cos>
                    </sin>
                  </add>
                </cos>
              </cos>
            </sin>
          </add>
        </cos>
      </vertical>
    </genome>
  </entry>
  <entry stage="1" rank="8" fitness="92.49207395583393" generation="29" index="173" scene="plain" terrain="smooth" map_seed="1" trial_seeds="6205273123918453878">
    <genome version="2">
      <lrf orientation="105" range="236" threshold="27" />
      <horizontal>
        <sub>
          <sin>
            <sub>
              <sub>
                <const value="0.07974833322920238" />
                <sin>
                  <pi />
                </sin>
              </sub>
              <sub>
                <const value="0.07974833322920238" />
                <sin>
                  <pi />
                </sin>
              </sub>
            </sub>
          </sin>
          <sub>
            <const value="0.07974833322920238" />
            <mul>
              <sub>
                <sin>
                  <sub>
                    <const value="0.07974833322920238" />
                    <sin>
                      <sin>
                        <pi />
                      </sin>
                    </sin>
                  </sub>
                </sin>
                <sin>
                  <pi />
                </sin>
              </sub>
              <cos>
                <const value="1.4409441717328786" />
              </cos>
            </mul>
          </sub>
        </sub>
      </horizontal>
      <vertical>
        <cos>
          <add>
            <sub>
              <segment_id />
              <time />
            </sub>
            <sin>
              <cos>
                <cos>
                  <add>
                    <cos>
                      <div>
                        <const value="0.48470086053435524" />
                        <segment_id />
                      </div>
                    </cos>
                    <sin>
                      <cos>
                        <segment_id />
                      </cos>
                    </sin>
                  </add>
                </cos>
              </cos>
            </sin>
          </add>
        </cos>
      </vertical>
    </genome>
  </entry>
  <entry stage="1" rank="9" fitness="92.27291038315528" generation="27" index="194" scene="plain" terrain="smooth" map_seed="1" trial_seeds="2155059248177394733">
    <genome version="2">
      <lrf orientation="105" range="236" threshold="27" />
      <horizontal>
        <sub>
          <sin>
            <div>
              <const value="0.28653460565073563" />
              <div>
                <const value="0.28653460565073563" />
                <pi />
              </div>
            </div>
          </sin>
          <sub>
            <const value="0.07974833322920238" />
            <sin>
              <pi />
            </sin>
          </sub>
        </sub>
      </horizontal>
      <vertical>
        <cos>
          <add>
            <sub>
              <segment_id />
              <time />
            </sub>
            <sin>
              <cos>
                <sub>
                  <add>
                    <cos>
                      <sin>
                        <mul>
                          <pi />
                          <const value="0.9916080990292635" />
                        </mul>
                      </sin>
                    </cos>
                    <sin>
                      <cos>
                        <div>
                          <const value="0.48470086053435524" />
                          <segment_id />
                        </div>
                      </cos>
                    </sin>
                  </add>
                  <sub>
                    <segment_id />
                    <segment_id />
                  </sub>
                </sub>
              </cos>
            </sin>
          </add>
        </cos>
      </vertical>
    </genome>
  </entry>
</hall_of_fame>
