<?xml version="1.0" encoding="UTF-8"?>
<hall_of_fame version="1" size="10" aggregate="mean">
  <entry stage="1" rank="0" fitness="306.5952788436822" generation="38" index="132" scene="plain" terrain="smooth" map_seed="1" trial_seeds="2035237141122483831">
    <genome version="2">
      <lrf orientation="139" range="112" threshold="85" />
      <horizontal>
        <sin>
          <sub>
            <sub>
              <time />
              <pi />
            </sub>
            <sub>
              <cos>
                <const value="0.6299028815123939" />
              </cos>
              <add>
                <div>
                  <sin>
                    <sin>
                      <mul>
                        <cos>
                          <segment_id />
                        </cos>
                        <div>
                          <time />
                          <time />
                        </div>
                      </mul>
                    </sin>
                  </sin>
                  <sub>
                    <sub>
                      <sin>
                        <sub>
                          <time />
                          <sub>
                            <add>
                              <time />
                              <const value="0.6299028815123939" />
                            </add>
                            <cos>
                              <add>
                                <segment_id />
                                <segment_id />
                              </add>
                            </cos>
                          </sub>
                        </sub>
                      </sin>
                      <div>
                        <segment_id />
                        <sin>
                          <sin>
                            <div>
                              <const value="0.5217497401831357" />
                              <time />
                            </div>
                          </sin>
                        </sin>
                      </div>
                    </sub>
                    <sub>
                      <div>
                        <segment_id />
                        <sin>
                          <sin>
                            <div>
                              <const value="0.5217497401831357" />
                              <time />
                            </div>
                          </sin>
                        </sin>
                      </div>
                      <div>
                        <const value="0.5217497401831357" />
                        <time />
                      </div>
                    </sub>
                  </sub>
                </div>
                <sub>
                  <sub>
                    <cos>
                      <const value="0.6299028815123939" />
                    </cos>
                    <add>
                      <div>
                        <sin>
                          <sub>
                            <mul>
                              <sin>
                                <div>
                                  <sub>
                                    <pi />
                                    <segment_id />
                                  </sub>
                                  <cos>
                                    <cos>
                                      <segment_id />
                                    </cos>
                                  </cos>
                                </div>
                              </sin>
                              <mul>
                                <segment_id />
                                <time />
                              </mul>
                            </mul>
                            <const value="1.936106521194348" />
                          </sub>
                        </sin>
                        <mul>
                          <mul>
                            <time />
                            <pi />
                          </mul>
                          <time />
                        </mul>
                      </div>
                      <add>
                        <time />
                        <pi />
                      </add>
                    </add>
                  </sub>
                  <cos>
                    <sub>
                      <segment_id />
                      <time />
                    </sub>
                  </cos>
                </sub>
              </add>
            </sub>
          </sub>
        </sin>
      </horizontal>
      <vertical>
        <adf />
      </vertical>
    </genome>
  </entry>
  <entry stage="1" rank="1" fitness="202.9528001723694" generation="36" index="0" scene="plain" terrain="smooth" map_seed="1" trial_seeds="2424854862039599555">
    <genome version="2">
      <lrf orientation="139" range="112" threshold="85" />
      <horizontal>
        <sin>
          <sub>
            <sub>
              <time />
              <pi />
            </sub>
            <sub>
              <cos>
                <const value="0.6299028815123939" />
              </cos>
              <add>
                <div>
                  <sin>
                    <sin>
                      <mul>
                        <cos>
                          <segment_id />
                        </cos>
                        <div>
                          <time />
                          <time />
                        </div>
                      </mul>
                    </sin>
                  </sin>
                  <sub>
                    <sub>
                      <sin>
                        <sub>
                          <time />
                          <sub>
                            <add>
                              <time />
                              <const value="0.6299028815123939" />
                            </add>
                            <cos>
                              <add>
                                <segment_id />
                                <segment_id />
                              </add>
                            </cos>
                          </sub>
                        </sub>
                      </sin>
                      <div>
                        <segment_id />
                        <sin>
                          <sin>
                            <div>
                              <const value="0.5217497401831357" />
                              <time />
                            </div>
                          </sin>
                        </sin>
                      </div>
                    </sub>
                    <sub>
                      <div>
                        <segment_id />
                        <sin>
                          <sin>
                            <div>
                              <const value="0.5217497401831357" />
                              <time />
                            </div>
                          </sin>
                        </sin>
                      </div>
                      <div>
                        <const value="0.5217497401831357" />
                        <time />
                      </div>
                    </sub>
                  </sub>
                </div>
                <sub>
                  <sub>
                    <cos>
                      <const value="0.6299028815123939" />
                    </cos>
                    <add>
                      <div>
                        <sin>
                          <sub>
                            <mul>
                              <sin>
                                <div>
                                  <mul>
                                    <time />
                                    <sin>
                                      <sin>
                                        <pi />
                                      </sin>
                                    </sin>
                                  </mul>
                                  <cos>
                                    <cos>
                                      <segment_id />
                                    </cos>
                                  </cos>
                                </div>
                              </sin>
                              <mul>
                                <segment_id />
                                <time />
                              </mul>
                            </mul>
                            <const value="1.936106521194348" />
                          </sub>
                        </sin>
                        <mul>
                          <mul>
                            <time />
                            <pi />
                          </mul>
                          <time />
                        </mul>
                      </div>
                      <add>
                        <time />
                        <pi />
                      </add>
                    </add>
                  </sub>
                  <cos>
                    <sub>
                      <segment_id />
                      <time />
                    </sub>
                  </cos>
                </sub>
              </add>
            </sub>
          </sub>
        </sin>
      </horizontal>
      <vertical>
        <adf />
      </vertical>
    </genome>
  </entry>
  <entry stage="1" rank="2" fitness="194.70873874122043" generation="39" index="151" scene="plain" terrain="smooth" map_seed="1" trial_seeds="14791770929225179874">
    <genome version="2">
      <lrf orientation="139" range="112" threshold="85" />
      <horizontal>
        <sin>
          <sub>
            <sub>
              <time />
              <pi />
            </sub>
            <sub>
              <cos>
                <const value="0.6299028815123939" />
              </cos>
              <add>
                <div>
                  <sin>
                    <sin>
                      <mul>
                        <cos>
                          <segment_id />
                        </cos>
                        <div>
                          <time />
                          <time />
                        </div>
                      </mul>
                    </sin>
                  </sin>
                  <sub>
                    <sub>
                      <sin>
                        <sub>
                          <time />
                          <sub>
                            <add>
                              <time />
                              <const value="0.6299028815123939" />
                            </add>
                            <cos>
                              <add>
                                <segment_id />
                                <segment_id />
                              </add>
                            </cos>
                          </sub>
                        </sub>
                      </sin>
                      <div>
                        <segment_id />
                        <sin>
                          <sin>
                            <div>
                              <const value="0.5217497401831357" />
                              <time />
                            </div>
                          </sin>
                        </sin>
                      </div>
                    </sub>
                    <sub>
                      <div>
                        <segment_id />
                        <sin>
                          <sin>
                            <div>
                              <const value="0.5217497401831357" />
                              <time />
                            </div>
                          </sin>
                        </sin>
                      </div>
                      <div>
                        <const value="0.5217497401831357" />
                        <time />
                      </div>
                    </sub>
                  </sub>
                </div>
                <sub>
                  <sub>
                    <cos>
                      <const value="0.6299028815123939" />
                    </cos>
                    <add>
                      <div>
                        <sin>
                          <sub>
                            <mul>
                              <time />
                              <mul>
                                <segment_id />
                                <time />
                              </mul>
                            </mul>
                            <const value="1.936106521194348" />
                          </sub>
                        </sin>
                        <mul>
                          <mul>
                            <time />
                            <pi />
                          </mul>
                          <time />
                        </mul>
                      </div>
                      <add>
                        <time />
                        <pi />
                      </add>
                    </add>
                  </sub>
                  <cos>
                    <sub>
                      <segment_id />
                      <time />
                    </sub>
                  </cos>
                </sub>
              </add>
            </sub>
          </sub>
        </sin>
      </horizontal>
      <vertical>
        <adf />
      </vertical>
    </genome>
  </entry>
  <entry stage="1" rank="3" fitness="128.36564798398538" generation="31" index="151" scene="plain" terrain="smooth" map_seed="1" trial_seeds="12682976033003944242">
    <genome version="2">
      <lrf orientation="139" range="112" threshold="85" />
      <horizontal>
        <sin>
          <sub>
            <sub>
              <time />
              <pi />
            </sub>
            <sub>
              <cos>
                <const value="0.6299028815123939" />
              </cos>
              <add>
                <div>
                  <sin>
                    <sin>
                      <mul>
                        <time />
                        <div>
                          <time />
                          <time />
                        </div>
                      </mul>
                    </sin>
                  </sin>
                  <sub>
                    <sub>
                      <sin>
                        <sub>
                          <time />
                          <sub>
                            <add>
                              <time />
                              <const value="0.6299028815123939" />
                            </add>
                            <cos>
                              <add>
                                <segment_id />
                                <segment_id />
                              </add>
                            </cos>
                          </sub>
                        </sub>
                      </sin>
                      <div>
                        <segment_id />
                        <sin>
                          <sin>
                            <div>
                              <const value="0.5217497401831357" />
                              <time />
                            </div>
                          </sin>
                        </sin>
                      </div>
                    </sub>
                    <sub>
                      <div>
                        <segment_id />
                        <sin>
                          <mul>
                            <time />
                            <pi />
                          </mul>
                        </sin>
                      </div>
                      <div>
                        <const value="0.5217497401831357" />
                        <time />
                      </div>
                    </sub>
                  </sub>
                </div>
                <sub>
                  <sub>
                    <cos>
                      <const value="0.6299028815123939" />
                    </cos>
                    <add>
                      <div>
                        <sin>
                          <sub>
                            <mul>
                              <cos>
                                <const value="0.6299028815123939" />
                              </cos>
                              <mul>
                                <segment_id />
                                <time />
                              </mul>
                            </mul>
                            <const value="1.936106521194348" />
                          </sub>
                        </sin>
                        <mul>
                          <mul>
                            <time />
                            <pi />
                          </mul>
                          <time />
                        </mul>
                      </div>
                      <add>
                        <time />
                        <pi />
                      </add>
                    </add>
                  </sub>
                  <cos>
                    <sub>
                      <segment_id />
                      <time />
                    </sub>
                  </cos>
                </sub>
              </add>
            </sub>
          </sub>
        </sin>
      </horizontal>
      <vertical>
        <div>
          <adf />
          <add>
            <time />
            <mul>
              <div>
                <adf />
                <time />
              </div>
              <div>
                <mul>
                  <segment_id />
                  <segment_id />
                </mul>
                <cos>
                  <sub>
                    <add>
                      <adf />
                      <pi />
                    </add>
                    <add>
                      <adf />
                      <segment_id />
                    </add>
                  </sub>
                </cos>
              </div>
            </mul>
          </add>
        </div>
      </vertical>
    </genome>
  </entry>
  <entry stage="1" rank="4" fitness="123.6418385066054" generation="34" index="94" scene="plain" terrain="smooth" map_seed="1" trial_seeds="5416747294882900268">
    <genome version="2">
      <lrf orientation="139" range="112" threshold="85" />
      <horizontal>
        <sin>
          <sub>
            <sub>
              <time />
              <pi />
            </sub>
            <sub>
              <cos>
                <const value="0.6299028815123939" />
              </cos>
              <add>
                <div>
                  <sin>
                    <sin>
                      <mul>
                        <cos>
                          <segment_id />
                        </cos>
                        <div>
                          <time />
                          <time />
                        </div>
                      </mul>
                    </sin>
                  </sin>
                  <sub>
                    <sub>
                      <sin>
                        <sub>
                          <time />
                          <sub>
                            <add>
                              <time />
                              <const value="0.6299028815123939" />
                            </add>
                            <cos>
                              <add>
                                <segment_id />
                                <segment_id />
                              </add>
                            </cos>
                          </sub>
                        </sub>
                      </sin>
                      <div>
                        <segment_id />
                        <sin>
                          <sin>
                            <div>
                              <const value="0.5217497401831357" />
                              <time />
                            </div>
                          </sin>
                        </sin>
                      </div>
                    </sub>
                    <sub>
                      <div>
                        <segment_id />
                        <sin>
                          <sin>
                            <div>
                              <const value="0.5217497401831357" />
                              <time />
                            </div>
                          </sin>
                        </sin>
                      </div>
                      <div>
                        <const value="0.5217497401831357" />
                        <time />
                      </div>
                    </sub>
                  </sub>
                </div>
                <sub>
                  <sub>
                    <cos>
                      <const value="0.6299028815123939" />
                    </cos>
                    <add>
                      <div>
                        <sin>
                          <sub>
                            <mul>
                              <sin>
                                <div>
                                  <sub>
                                    <pi />
                                    <segment_id />
                                  </sub>
                                  <cos>
                                    <cos>
                                      <segment_id />
                                    </cos>
                                  </cos>
                                </div>
                              </sin>
                              <mul>
                                <segment_id />
                                <time />
                              </mul>
                            </mul>
                            <const value="1.936106521194348" />
                          </sub>
                        </sin>
                        <mul>
                          <mul>
                            <time />
                            <pi />
                          </mul>
                          <time />
                        </mul>
                      </div>
                      <add>
                        <time />
                        <pi />
                      </add>
                    </add>
                  </sub>
                  <cos>
                    <sub>
                      <segment_id />
                      <time />
                    </sub>
                  </cos>
                </sub>
              </add>
            </sub>
          </sub>
        </sin>
      </horizontal>
      <vertical>
        <div>
          <adf />
          <time />
        </div>
      </vertical>
    </genome>
  </entry>
  <entry stage="1" rank="5" fitness="121.28587907583636" generation="39" index="60" scene="plain" terrain="smooth" map_seed="1" trial_seeds="14791770929225179874">
    <genome version="2">
      <lrf orientation="139" range="112" threshold="85" />
      <horizontal>
        <sin>
          <sub>
            <sub>
              <time />
              <pi />
            </sub>
            <sub>
              <cos>
                <const value="0.6299028815123939" />
              </cos>
              <add>
                <div>
                  <sin>
                    <sin>
                      <mul>
                        <cos>
                          <segment_id />
                        </cos>
                        <div>
                          <time />
                          <time />
                        </div>
                      </mul>
                    </sin>
                  </sin>
                  <sub>
                    <sub>
                      <sin>
                        <sin>
                          <mul>
                            <cos>
                              <const value="0.6299028815123939" />
                            </cos>
                            <div>
                              <time />
                              <time />
                            </div>
                          </mul>
                        </sin>
                      </sin>
                      <div>
                        <segment_id />
                        <sin>
                          <sin>
                            <div>
                              <const value="0.5217497401831357" />
                              <time />
                            </div>
                          </sin>
                        </sin>
                      </div>
                    </sub>
                    <sub>
                      <div>
                        <segment_id />
                        <sin>
                          <sin>
                            <div>
                              <const value="0.5217497401831357" />
                              <time />
                            </div>
                          </sin>
                        </sin>
                      </div>
                      <div>
                        <const value="0.5217497401831357" />
                        <time />
                      </div>
                    </sub>
                  </sub>
                </div>
                <sub>
                  <sub>
                    <cos>
                      <const value="0.6299028815123939" />
                    </cos>
                    <add>
                      <div>
                        <sin>
                          <sub>
                            <mul>
                              <sin>
                                <div>
                                  <mul>
                                    <time />
                                    <sin>
                                      <sin>
                                        <pi />
                                      </sin>
                                    </sin>
                                  </mul>
                                  <cos>
                                    <cos>
                                      <segment_id />
                                    </cos>
                                  </cos>
                                </div>
                              </sin>
                              <cos>
                                <const value="0.6299028815123939" />
                              </cos>
                            </mul>
                            <const value="1.936106521194348" />
                          </sub>
                        </sin>
                        <mul>
                          <mul>
                            <time />
                            <pi />
                          </mul>
                          <time />
                        </mul>
                      </div>
                      <add>
                        <time />
                        <pi />
                      </add>
                    </add>
                  </sub>
                  <cos>
                    <sub>
                      <segment_id />
                      <time />
                    </sub>
                  </cos>
                </sub>
              </add>
            </sub>
          </sub>
        </sin>
      </horizontal>
      <vertical>
        <div>
          <adf />
          <time />
        </div>
      </vertical>
    </genome>
  </entry>
  <entry stage="1" rank="6" fitness="120.51538359810557" generation="34" index="1" scene="plain" terrain="smooth" map_seed="1" trial_seeds="5416747294882900268">
    <genome version="2">
      <lrf orientation="139" range="112" threshold="85" />
      <horizontal>
        <sin>
          <sub>
            <sub>
              <time />
              <pi />
            </sub>
            <sub>
              <cos>
                <const value="0.6299028815123939" />
              </cos>
              <add>
                <div>
                  <sin>
                    <sin>
                      <mul>
                        <cos>
                          <segment_id />
                        </cos>
                        <div>
                          <time />
                          <time />
                        </div>
                      </mul>
                    </sin>
                  </sin>
                  <sub>
                    <sub>
                      <sin>
                        <sub>
                          <time />
                          <sub>
                            <add>
                              <time />
                              <const value="0.6299028815123939" />
                            </add>
                            <cos>
                              <add>
                                <segment_id />
                                <segment_id />
                              </add>
                            </cos>
                          </sub>
                        </sub>
                      </sin>
                      <div>
                        <segment_id />
                        <sin>
                          <sin>
                            <div>
                              <const value="0.5217497401831357" />
                              <time />
                            </div>
                          </sin>
                        </sin>
                      </div>
                    </sub>
                    <sub>
                      <div>
                        <segment_id />
                        <sin>
                          <sin>
                            <div>
                              <const value="0.5217497401831357" />
                              <time />
                            </div>
                          </sin>
                        </sin>
                      </div>
                      <div>
                        <const value="0.5217497401831357" />
                        <time />
                      </div>
                    </sub>
                  </sub>
                </div>
                <sub>
                  <sub>
                    <cos>
                      <const value="0.6299028815123939" />
                    </cos>
                    <add>
                      <div>
                        <sin>
                          <sub>
                            <mul>
                              <sin>
                                <div>
                                  <mul>
                                    <time />
                                    <sin>
                                      <sin>
                                        <pi />
                                      </sin>
                                    </sin>
                                  </mul>
                                  <cos>
                                    <cos>
                                      <segment_id />
                                    </cos>
                                  </cos>
                                </div>
                              </sin>
                              <mul>
                                <segment_id />
                                <time />
                              </mul>
                            </mul>
                            <const value="1.936106521194348" />
                          </sub>
                        </sin>
                        <mul>
                          <mul>
                            <time />
                            <pi />
                          </mul>
                          <time />
                        </mul>
                      </div>
                      <add>
                        <time />
                        <pi />
                      </add>
                    </add>
                  </sub>
                  <cos>
                    <sub>
                      <segment_id />
                      <time />
                    </sub>
                  </cos>
                </sub>
              </add>
            </sub>
          </sub>
        </sin>
      </horizontal>
      <vertical>
        <div>
          <adf />
          <time />
        </div>
      </vertical>
    </genome>
  </entry>
  <entry stage="1" rank="7" fitness="119.60767779329895" generation="39" index="41" scene="plain" terrain="smooth" map_seed="1" trial_seeds="14791770929225179874">
    <genome version="2">
      <lrf orientation="139" range="112" threshold="85" />
      <horizontal>
        <sin>
          <sub>
            <sub>
              <time />
              <pi />
            </sub>
            <sub>
              <cos>
                <const value="0.6299028815123939" />
              </cos>
              <add>
                <div>
                  <sin>
                    <sin>
                      <mul>
                        <cos>
                          <segment_id />
                        </cos>
                        <div>
                          <time />
                          <time />
                        </div>
                      </mul>
                    </sin>
                  </sin>
                  <sub>
                    <sub>
                      <sin>
                        <sub>
                          <time />
                          <sub>
                            <add>
                              <time />
                              <const value="0.6299028815123939" />
                            </add>
                            <cos>
                              <add>
                                <segment_id />
                                <segment_id />
                              </add>
                            </cos>
                          </sub>
                        </sub>
                      </sin>
                      <div>
                        <segment_id />
                        <sin>
                          <sin>
                            <div>
                              <const value="0.5217497401831357" />
                              <time />
                            </div>
                          </sin>
                        </sin>
                      </div>
                    </sub>
                    <sub>
                      <mul>
                        <mul>
                          <segment_id />
                          <time />
                        </mul>
                        <cos>
                          <time />
                        </cos>
                      </mul>
                      <div>
                        <const value="0.5217497401831357" />
                        <time />
                      </div>
                    </sub>
                  </sub>
                </div>
                <sub>
                  <sub>
                    <cos>
                      <const value="0.6299028815123939" />
                    </cos>
                    <add>
                      <div>
                        <sin>
                          <sub>
                            <mul>
                              <sin>
                                <div>
                                  <mul>
                                    <time />
                                    <sin>
                                      <sin>
                                        <pi />
                                      </sin>
                                    </sin>
                                  </mul>
                                  <cos>
                                    <cos>
                                      <segment_id />
                                    </cos>
                                  </cos>
                                </div>
                              </sin>
                              <mul>
                                <segment_id />
                                <time />
                              </mul>
                            </mul>
                            <const value="1.936106521194348" />
                          </sub>
                        </sin>
                        <mul>
                          <mul>
                            <time />
                            <pi />
                          </mul>
                          <time />
                        </mul>
                      </div>
                      <add>
                        <time />
                        <pi />
                      </add>
                    </add>
                  </sub>
                  <cos>
                    <sub>
                      <segment_id />
                      <time />
                    </sub>
                  </cos>
                </sub>
              </add>
            </sub>
          </sub>
        </sin>
      </horizontal>
      <vertical>
        <div>
          <adf />
          <time />
        </div>
      </vertical>
    </genome>
  </entry>
  <entry stage="1" rank="8" fitness="119.57364391378024" generation="36" index="1" scene="plain" terrain="smooth" map_seed="1" trial_seeds="2424854862039599555">
    <genome version="2">
      <lrf orientation="139" range="112" threshold="85" />
      <horizontal>
        <sin>
          <sub>
            <sub>
              <time />
              <pi />
            </sub>
            <sub>
              <cos>
                <const value="0.6299028815123939" />
              </cos>
              <add>
                <div>
                  <sin>
                    <sin>
                      <mul>
                        <cos>
                          <segment_id />
                        </cos>
                        <div>
                          <time />
                          <time />
                        </div>
                      </mul>
                    </sin>
                  </sin>
                  <sub>
                    <sub>
                      <sin>
                        <sub>
                          <time />
                          <sub>
                            <add>
                              <time />
                              <const value="0.6299028815123939" />
                            </add>
                            <cos>
                              <add>
                                <segment_id />
                                <segment_id />
                              </add>
                            </cos>
                          </sub>
                        </sub>
                      </sin>
                      <div>
                        <segment_id />
                        <sin>
                          <sin>
                            <div>
                              <const value="0.5217497401831357" />
                              <time />
                            </div>
                          </sin>
                        </sin>
                      </div>
                    </sub>
                    <sub>
                      <div>
                        <segment_id />
                        <sin>
                          <cos>
                            <const value="0.15120957784209943" />
                          </cos>
                        </sin>
                      </div>
                      <div>
                        <const value="0.5217497401831357" />
                        <time />
                      </div>
                    </sub>
                  </sub>
                </div>
                <sub>
                  <sub>
                    <cos>
                      <const value="0.6299028815123939" />
                    </cos>
                    <add>
                      <div>
                        <sin>
                          <sub>
                            <mul>
                              <sin>
                                <div>
                                  <mul>
                                    <time />
                                    <sin>
                                      <sin>
                                        <pi />
                                      </sin>
                                    </sin>
                                  </mul>
                                  <cos>
                                    <cos>
                                      <segment_id />
                                    </cos>
                                  </cos>
                                </div>
                              </sin>
                              <mul>
                                <segment_id />
                                <time />
                              </mul>
                            </mul>
                            <const value="1.936106521194348" />
                          </sub>
                        </sin>
                        <mul>
                          <mul>
                            <time />
                            <pi />
                          </mul>
                          <time />
                        </mul>
                      </div>
                      <add>
                        <time />
                        <pi />
                      </add>
                    </add>
                  </sub>
                  <cos>
                    <sub>
                      <segment_id />
                      <time />
                    </sub>
                  </cos>
                </sub>
              </add>
            </sub>
          </sub>
        </sin>
      </horizontal>
      <vertical>
        <div>
          <adf />
          <time />
        </div>
      </vertical>
    </genome>
  </entry>
  <entry stage="1" rank="9" fitness="118.38987725788495" generation="33" index="144" scene="plain" terrain="smooth" map_seed="1" trial_seeds="17766966158224840165">
    <genome version="2">
      <lrf orientation="139" range="112" threshold="85" />
      <horizontal>
        <sin>
          <sub>
            <sub>
              <time />
              <pi />
            </sub>
            <sub>
              <cos>
                <const value="0.6299028815123939" />
              </cos>
              <add>
                <div>
                  <sin>
                    <sin>
                      <mul>
                        <time />
                        <div>
                          <time />
                          <time />
                        </div>
                      </mul>
                    </sin>
                  </sin>
                  <sub>
                    <sub>
                      <sin>
                        <sub>
                          <time />
                          <sub>
                            <add>
                              <time />
                              <const value="0.6299028815123939" />
                            </add>
                            <cos>
                              <add>
                                <segment_id />
                                <segment_id />
                              </add>
                            </cos>
                          </sub>
                        </sub>
                      </sin>
                      <div>
                        <segment_id />
                        <sin>
                          <sin>
                            <div>
                              <const value="0.5217497401831357" />
                              <time />
                            </div>
                          </sin>
                        </sin>
                      </div>
                    </sub>
                    <sub>
                      <mul>
                        <sub>
                          <mul>
                            <mul>
                              <time />
                              <add>
                                <sin>
                                  <time />
                                </sin>
                                <sin>
                                  <time />
                                </sin>
                              </add>
                            </mul>
                            <div>
                              <segment_id />
                              <const value="1.3297899273054892" />
                            </div>
                          </mul>
                          <mul>
                            <mul>
                              <mul>
                                <time />
                                <div>
                                  <time />
                                  <time />
                                </div>
                              </mul>
                              <sub>
                                <time />
                                <pi />
                              </sub>
                            </mul>
                            <mul>
                              <segment_id />
                              <div>
                                <time />
                                <time />
                              </div>
                            </mul>
                          </mul>
                        </sub>
                        <segment_id />
                      </mul>
                      <div>
                        <const value="0.5217497401831357" />
                        <time />
                      </div>
                    </sub>
                  </sub>
                </div>
                <sub>
                  <sub>
                    <cos>
                      <const value="0.6299028815123939" />
                    </cos>
                    <add>
                      <div>
                        <sin>
                          <sub>
                            <mul>
                              <cos>
                                <const value="0.6299028815123939" />
                              </cos>
                              <mul>
                                <segment_id />
                                <time />
                              </mul>
                            </mul>
                            <const value="1.936106521194348" />
                          </sub>
                        </sin>
                        <mul>
                          <mul>
                            <time />
                            <pi />
                          </mul>
                          <time />
                        </mul>
                      </div>
                      <add>
                        <time />
                        <pi />
                      </add>
                    </add>
                  </sub>
                  <cos>
                    <sub>
                      <segment_id />
                      <time />
                    </sub>
                  </cos>
                </sub>
              </add>
            </sub>
          </sub>
        </sin>
      </horizontal>
      <vertical>
        <div>
          <adf />
          <add>
            <time />
            <mul>
              <div>
                <adf />
                <time />
              </div>
              <div>
                <mul>
                  <segment_id />
                  <segment_id />
                </mul>
                <cos>
                  <sub>
                    <add>
                      <adf />
                      <pi />
                    </add>
                    <add>
                      <adf />
                      <segment_id />
                    </add>
                  </sub>
                </cos>
              </div>
            </mul>
          </add>
        </div>
      </vertical>
    </genome>
  </entry>
</hall_of_fame>
