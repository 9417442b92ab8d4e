<?xml version="1.0" encoding="UTF-8"?>
<hall_of_fame version="1" size="10" aggregate="mean">
  <entry stage="2" rank="0" fitness="93.62892105318015" generation="68" index="173" scene="corridor" terrain="rough" map_seed="7138817748851166058" trial_seeds="12153259856876313635">
    <genome version="2">
      <lrf orientation="224" range="77" threshold="241" />
      <horizontal>
        <sub>
          <add>
            <mul>
              <div>
                <sin>
                  <lrf />
                </sin>
                <cos>
                  <const value="0.21265677143385386" />
                </cos>
              </div>
              <div>
                <div>
                  <pi />
                  <const value="0.8933151729737607" />
                </div>
                <add>
                  <time />
                  <time />
                </add>
              </div>
            </mul>
            <sin>
              <add>
                <add>
                  <time />
                  <const value="0.8789312598342607" />
                </add>
                <add>
                  <time />
                  <segment_id />
                </add>
              </add>
            </sin>
          </add>
          <div>
            <div>
              <mul>
                <lrf />
                <time />
              </mul>
              <sub>
                <mul>
                  <lrf />
                  <pi />
                </mul>
                <mul>
                  <time />
                  <time />
                </mul>
              </sub>
            </div>
            <add>
              <add>
                <const value="1.2806040761517004" />
                <sin>
                  <cos>
                    <add>
                      <mul>
                        <pi />
                        <time />
                      </mul>
                      <mul>
                        <div>
                          <sub>
                            <const value="1.916258168657139" />
                            <pi />
                          </sub>
                          <cos>
                            <cos>
                              <time />
                            </cos>
                          </cos>
                        </div>
                        <div>
                          <div>
                            <pi />
                            <const value="0.8933151729737607" />
                          </div>
                          <add>
                            <pi />
                            <mul>
                              <lrf />
                              <add>
                                <time />
                                <time />
                              </add>
                            </mul>
                          </add>
                        </div>
                      </mul>
                    </add>
                  </cos>
                </sin>
              </add>
              <add>
                <mul>
                  <pi />
                  <time />
                </mul>
                <mul>
                  <mul>
                    <lrf />
                    <time />
                  </mul>
                  <div>
                    <mul>
                      <lrf />
                      <time />
                    </mul>
                    <add>
                      <pi />
                      <mul>
                        <lrf />
                        <time />
                      </mul>
                    </add>
                  </div>
                </mul>
              </add>
            </add>
          </div>
        </sub>
      </horizontal>
      <vertical>
        <mul>
          <adf />
          <cos>
            <sin>
              <mul>
                <adf />
                <mul>
                  <adf />
                  <segment_id />
                </mul>
              </mul>
            </sin>
          </cos>
        </mul>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="1" fitness="92.1551438077062" generation="50" index="60" scene="corridor" terrain="rough" map_seed="7334617439002919787" trial_seeds="8391086560481493102">
    <genome version="2">
      <lrf orientation="224" range="77" threshold="241" />
      <horizontal>
        <sub>
          <add>
            <mul>
              <div>
                <sin>
                  <lrf />
                </sin>
                <cos>
                  <const value="0.21265677143385386" />
                </cos>
              </div>
              <div>
                <div>
                  <pi />
                  <const value="0.8933151729737607" />
                </div>
                <add>
                  <time />
                  <time />
                </add>
              </div>
            </mul>
            <sin>
              <add>
                <add>
                  <time />
                  <const value="0.8789312598342607" />
                </add>
                <add>
                  <time />
                  <segment_id />
                </add>
              </add>
            </sin>
          </add>
          <div>
            <div>
              <mul>
                <lrf />
                <time />
              </mul>
              <sub>
                <mul>
                  <lrf />
                  <pi />
                </mul>
                <mul>
                  <time />
                  <time />
                </mul>
              </sub>
            </div>
            <add>
              <add>
                <mul>
                  <lrf />
                  <const value="1.6127485701107063" />
                </mul>
                <add>
                  <time />
                  <time />
                </add>
              </add>
              <cos>
                <const value="0.21265677143385386" />
              </cos>
            </add>
          </div>
        </sub>
      </horizontal>
      <vertical>
        <mul>
          <mul>
            <adf />
            <segment_id />
          </mul>
          <segment_id />
        </mul>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="2" fitness="91.70863614102214" generation="70" index="116" scene="corridor" terrain="rough" map_seed="2302030600194455989" trial_seeds="9203183816240690598">
    <genome version="2">
      <lrf orientation="224" range="77" threshold="241" />
      <horizontal>
        <sub>
          <add>
            <mul>
              <div>
                <sin>
                  <lrf />
                </sin>
                <cos>
                  <const value="0.21265677143385386" />
                </cos>
              </div>
              <div>
                <div>
                  <pi />
                  <const value="0.8933151729737607" />
                </div>
                <add>
                  <time />
                  <time />
                </add>
              </div>
            </mul>
            <sin>
              <add>
                <add>
                  <time />
                  <const value="0.8789312598342607" />
                </add>
                <add>
                  <time />
                  <segment_id />
                </add>
              </add>
            </sin>
          </add>
          <div>
            <div>
              <mul>
                <lrf />
                <time />
              </mul>
              <sub>
                <pi />
                <add>
                  <mul>
                    <lrf />
                    <const value="1.6127485701107063" />
                  </mul>
                  <sin>
                    <cos>
                      <add>
                        <add>
                          <add>
                            <mul>
                              <lrf />
                              <const value="1.6127485701107063" />
                            </mul>
                            <sin>
                              <cos>
                                <add>
                                  <sub>
                                    <add>
                                      <mul>
                                        <div>
                                          <sin>
                                            <const value="1.4109281478796665" />
                                          </sin>
                                          <cos>
                                            <const value="0.21265677143385386" />
                                          </cos>
                                        </div>
                                        <div>
                                          <div>
                                            <pi />
                                            <const value="0.8933151729737607" />
                                          </div>
                                          <add>
                                            <time />
                                            <time />
                                          </add>
                                        </div>
                                      </mul>
                                      <sin>
                                        <add>
                                          <add>
                                            <time />
                                            <const value="0.8789312598342607" />
                                          </add>
                                          <add>
                                            <time />
                                            <segment_id />
                                          </add>
                                        </add>
                                      </sin>
                                    </add>
                                    <div>
                                      <div>
                                        <mul>
                                          <lrf />
                                          <time />
                                        </mul>
                                        <sub>
                                          <add>
                                            <time />
                                            <add>
                                              <time />
                                              <time />
                                            </add>
                                          </add>
                                          <mul>
                                            <time />
                                            <time />
                                          </mul>
                                        </sub>
                                      </div>
                                      <add>
                                        <add>
                                          <mul>
                                            <lrf />
                                            <const value="1.6127485701107063" />
                                          </mul>
                                          <add>
                                            <time />
                                            <time />
                                          </add>
                                        </add>
                                        <cos>
                                          <const value="0.21265677143385386" />
                                        </cos>
                                      </add>
                                    </div>
                                  </sub>
                                  <mul>
                                    <div>
                                      <sub>
                                        <const value="1.916258168657139" />
                                        <pi />
                                      </sub>
                                      <cos>
                                        <const value="0.21265677143385386" />
                                      </cos>
                                    </div>
                                    <div>
                                      <div>
                                        <pi />
                                        <const value="0.8933151729737607" />
                                      </div>
                                      <add>
                                        <pi />
                                        <mul>
                                          <lrf />
                                          <time />
                                        </mul>
                                      </add>
                                    </div>
                                  </mul>
                                </add>
                              </cos>
                            </sin>
                          </add>
                          <cos>
                            <const value="0.21265677143385386" />
                          </cos>
                        </add>
                        <mul>
                          <div>
                            <sub>
                              <const value="1.916258168657139" />
                              <pi />
                            </sub>
                            <cos>
                              <const value="0.21265677143385386" />
                            </cos>
                          </div>
                          <div>
                            <div>
                              <mul>
                                <lrf />
                                <time />
                              </mul>
                              <sub>
                                <mul>
                                  <lrf />
                                  <pi />
                                </mul>
                                <mul>
                                  <time />
                                  <time />
                                </mul>
                              </sub>
                            </div>
                            <add>
                              <add>
                                <mul>
                                  <lrf />
                                  <const value="1.6127485701107063" />
                                </mul>
                                <sin>
                                  <cos>
                                    <add>
                                      <mul>
                                        <pi />
                                        <time />
                                      </mul>
                                      <time />
                                    </add>
                                  </cos>
                                </sin>
                              </add>
                              <cos>
                                <const value="0.21265677143385386" />
                              </cos>
                            </add>
                          </div>
                        </mul>
                      </add>
                    </cos>
                  </sin>
                </add>
              </sub>
            </div>
            <add>
              <add>
                <mul>
                  <lrf />
                  <const value="1.6127485701107063" />
                </mul>
                <sin>
                  <cos>
                    <sub>
                      <add>
                        <mul>
                          <div>
                            <sin>
                              <lrf />
                            </sin>
                            <cos>
                              <const value="0.21265677143385386" />
                            </cos>
                          </div>
                          <div>
                            <div>
                              <pi />
                              <const value="0.8933151729737607" />
                            </div>
                            <add>
                              <time />
                              <time />
                            </add>
                          </div>
                        </mul>
                        <sin>
                          <add>
                            <add>
                              <time />
                              <const value="0.8789312598342607" />
                            </add>
                            <add>
                              <time />
                              <segment_id />
                            </add>
                          </add>
                        </sin>
                      </add>
                      <div>
                        <div>
                          <mul>
                            <lrf />
                            <time />
                          </mul>
                          <sub>
                            <mul>
                              <lrf />
                              <pi />
                            </mul>
                            <mul>
                              <time />
                              <time />
                            </mul>
                          </sub>
                        </div>
                        <add>
                          <add>
                            <add>
                              <time />
                              <const value="0.8789312598342607" />
                            </add>
                            <add>
                              <time />
                              <segment_id />
                            </add>
                          </add>
                          <cos>
                            <const value="0.21265677143385386" />
                          </cos>
                        </add>
                      </div>
                    </sub>
                  </cos>
                </sin>
              </add>
              <cos>
                <const value="0.21265677143385386" />
              </cos>
            </add>
          </div>
        </sub>
      </horizontal>
      <vertical>
        <adf />
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="3" fitness="89.31532108532961" generation="67" index="144" scene="corridor" terrain="rough" map_seed="955844246287879694" trial_seeds="8220318273354334345">
    <genome version="2">
      <lrf orientation="224" range="77" threshold="241" />
      <horizontal>
        <sub>
          <add>
            <mul>
              <div>
                <sin>
                  <lrf />
                </sin>
                <cos>
                  <const value="0.21265677143385386" />
                </cos>
              </div>
              <div>
                <div>
                  <pi />
                  <const value="0.8933151729737607" />
                </div>
                <add>
                  <time />
                  <time />
                </add>
              </div>
            </mul>
            <sin>
              <add>
                <add>
                  <time />
                  <const value="0.8789312598342607" />
                </add>
                <add>
                  <time />
                  <segment_id />
                </add>
              </add>
            </sin>
          </add>
          <div>
            <div>
              <mul>
                <lrf />
                <time />
              </mul>
              <sub>
                <mul>
                  <lrf />
                  <pi />
                </mul>
                <mul>
                  <time />
                  <time />
                </mul>
              </sub>
            </div>
            <add>
              <time />
              <segment_id />
            </add>
          </div>
        </sub>
      </horizontal>
      <vertical>
        <mul>
          <div>
            <adf />
            <cos>
              <add>
                <adf />
                <lrf />
              </add>
            </cos>
          </div>
          <const value="0.44362633316626265" />
        </mul>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="4" fitness="88.31463588411788" generation="71" index="140" scene="corridor" terrain="rough" map_seed="6212549979284593244" trial_seeds="2689665775818717251">
    <genome version="2">
      <lrf orientation="224" range="77" threshold="241" />
      <horizontal>
        <sub>
          <add>
            <mul>
              <div>
                <sin>
                  <lrf />
                </sin>
                <cos>
                  <const value="0.21265677143385386" />
                </cos>
              </div>
              <div>
                <div>
                  <pi />
                  <const value="0.8933151729737607" />
                </div>
                <add>
                  <time />
                  <time />
                </add>
              </div>
            </mul>
            <sin>
              <add>
                <add>
                  <time />
                  <const value="0.8789312598342607" />
                </add>
                <add>
                  <time />
                  <segment_id />
                </add>
              </add>
            </sin>
          </add>
          <div>
            <div>
              <mul>
                <lrf />
                <time />
              </mul>
              <sub>
                <mul>
                  <lrf />
                  <pi />
                </mul>
                <mul>
                  <time />
                  <time />
                </mul>
              </sub>
            </div>
            <mul>
              <time />
              <time />
            </mul>
          </div>
        </sub>
      </horizontal>
      <vertical>
        <mul>
          <adf />
          <cos>
            <adf />
          </cos>
        </mul>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="5" fitness="88.25719644654666" generation="71" index="131" scene="corridor" terrain="rough" map_seed="6212549979284593244" trial_seeds="2689665775818717251">
    <genome version="2">
      <lrf orientation="224" range="77" threshold="241" />
      <horizontal>
        <sub>
          <add>
            <mul>
              <div>
                <sin>
                  <lrf />
                </sin>
                <cos>
                  <const value="0.21265677143385386" />
                </cos>
              </div>
              <div>
                <div>
                  <pi />
                  <const value="0.8933151729737607" />
                </div>
                <add>
                  <time />
                  <time />
                </add>
              </div>
            </mul>
            <sin>
              <add>
                <add>
                  <time />
                  <const value="0.8789312598342607" />
                </add>
                <add>
                  <time />
                  <segment_id />
                </add>
              </add>
            </sin>
          </add>
          <div>
            <div>
              <mul>
                <lrf />
                <time />
              </mul>
              <add>
                <time />
                <segment_id />
              </add>
            </div>
            <add>
              <add>
                <const value="1.2806040761517004" />
                <sin>
                  <add>
                    <add>
                      <const value="1.2806040761517004" />
                      <const value="1.6179132360563997" />
                    </add>
                    <sin>
                      <cos>
                        <add>
                          <mul>
                            <pi />
                            <time />
                          </mul>
                          <mul>
                            <cos>
                              <cos>
                                <time />
                              </cos>
                            </cos>
                            <div>
                              <div>
                                <pi />
                                <const value="0.8933151729737607" />
                              </div>
                              <add>
                                <pi />
                                <mul>
                                  <lrf />
                                  <time />
                                </mul>
                              </add>
                            </div>
                          </mul>
                        </add>
                      </cos>
                    </sin>
                  </add>
                </sin>
              </add>
              <add>
                <mul>
                  <pi />
                  <time />
                </mul>
                <mul>
                  <mul>
                    <lrf />
                    <time />
                  </mul>
                  <div>
                    <mul>
                      <lrf />
                      <time />
                    </mul>
                    <sin>
                      <lrf />
                    </sin>
                  </div>
                </mul>
              </add>
            </add>
          </div>
        </sub>
      </horizontal>
      <vertical>
        <mul>
          <adf />
          <cos>
            <sin>
              <mul>
                <mul>
                  <adf />
                  <cos>
                    <mul>
                      <adf />
                      <segment_id />
                    </mul>
                  </cos>
                </mul>
                <mul>
                  <pi />
                  <segment_id />
                </mul>
              </mul>
            </sin>
          </cos>
        </mul>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="6" fitness="88.00644251531416" generation="74" index="5" scene="corridor" terrain="rough" map_seed="9167813561453661809" trial_seeds="3057984828512486501">
    <genome version="2">
      <lrf orientation="224" range="77" threshold="241" />
      <horizontal>
        <sub>
          <add>
            <mul>
              <div>
                <sin>
                  <lrf />
                </sin>
                <cos>
                  <const value="0.21265677143385386" />
                </cos>
              </div>
              <div>
                <div>
                  <pi />
                  <const value="0.8933151729737607" />
                </div>
                <add>
                  <time />
                  <time />
                </add>
              </div>
            </mul>
            <sin>
              <add>
                <add>
                  <time />
                  <const value="0.8789312598342607" />
                </add>
                <add>
                  <time />
                  <segment_id />
                </add>
              </add>
            </sin>
          </add>
          <div>
            <div>
              <mul>
                <lrf />
                <time />
              </mul>
              <add>
                <time />
                <segment_id />
              </add>
            </div>
            <add>
              <add>
                <const value="1.2806040761517004" />
                <sin>
                  <add>
                    <add>
                      <const value="1.2806040761517004" />
                      <const value="1.6179132360563997" />
                    </add>
                    <sin>
                      <cos>
                        <add>
                          <mul>
                            <div>
                              <sin>
                                <lrf />
                              </sin>
                              <cos>
                                <const value="0.21265677143385386" />
                              </cos>
                            </div>
                            <div>
                              <div>
                                <const value="1.6127485701107063" />
                                <const value="0.8933151729737607" />
                              </div>
                              <add>
                                <time />
                                <time />
                              </add>
                            </div>
                          </mul>
                          <mul>
                            <cos>
                              <cos>
                                <time />
                              </cos>
                            </cos>
                            <div>
                              <div>
                                <pi />
                                <const value="0.8933151729737607" />
                              </div>
                              <add>
                                <pi />
                                <mul>
                                  <lrf />
                                  <time />
                                </mul>
                              </add>
                            </div>
                          </mul>
                        </add>
                      </cos>
                    </sin>
                  </add>
                </sin>
              </add>
              <add>
                <mul>
                  <pi />
                  <time />
                </mul>
                <mul>
                  <mul>
                    <lrf />
                    <time />
                  </mul>
                  <div>
                    <mul>
                      <lrf />
                      <time />
                    </mul>
                    <sin>
                      <lrf />
                    </sin>
                  </div>
                </mul>
              </add>
            </add>
          </div>
        </sub>
      </horizontal>
      <vertical>
        <mul>
          <adf />
          <cos>
            <sin>
              <mul>
                <mul>
                  <adf />
                  <cos>
                    <mul>
                      <adf />
                      <segment_id />
                    </mul>
                  </cos>
                </mul>
                <mul>
                  <pi />
                  <segment_id />
                </mul>
              </mul>
            </sin>
          </cos>
        </mul>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="7" fitness="87.78852611120516" generation="68" index="195" scene="corridor" terrain="rough" map_seed="7138817748851166058" trial_seeds="12153259856876313635">
    <genome version="2">
      <lrf orientation="224" range="77" threshold="241" />
      <horizontal>
        <sub>
          <add>
            <mul>
              <div>
                <sin>
                  <lrf />
                </sin>
                <cos>
                  <const value="0.21265677143385386" />
                </cos>
              </div>
              <div>
                <div>
                  <pi />
                  <const value="0.8933151729737607" />
                </div>
                <add>
                  <time />
                  <time />
                </add>
              </div>
            </mul>
            <sin>
              <add>
                <add>
                  <time />
                  <const value="0.8789312598342607" />
                </add>
                <add>
                  <time />
                  <segment_id />
                </add>
              </add>
            </sin>
          </add>
          <div>
            <div>
              <mul>
                <lrf />
                <time />
              </mul>
              <sub>
                <mul>
                  <lrf />
                  <pi />
                </mul>
                <mul>
                  <time />
                  <time />
                </mul>
              </sub>
            </div>
            <add>
              <add>
                <const value="1.2806040761517004" />
                <sin>
                  <cos>
                    <add>
                      <mul>
                        <pi />
                        <time />
                      </mul>
                      <mul>
                        <div>
                          <sub>
                            <const value="1.916258168657139" />
                            <pi />
                          </sub>
                          <cos>
                            <cos>
                              <time />
                            </cos>
                          </cos>
                        </div>
                        <div>
                          <div>
                            <pi />
                            <const value="0.8933151729737607" />
                          </div>
                          <add>
                            <pi />
                            <mul>
                              <lrf />
                              <time />
                            </mul>
                          </add>
                        </div>
                      </mul>
                    </add>
                  </cos>
                </sin>
              </add>
              <add>
                <mul>
                  <pi />
                  <time />
                </mul>
                <mul>
                  <mul>
                    <lrf />
                    <time />
                  </mul>
                  <div>
                    <mul>
                      <lrf />
                      <time />
                    </mul>
                    <add>
                      <pi />
                      <mul>
                        <lrf />
                        <time />
                      </mul>
                    </add>
                  </div>
                </mul>
              </add>
            </add>
          </div>
        </sub>
      </horizontal>
      <vertical>
        <mul>
          <adf />
          <cos>
            <sin>
              <mul>
                <adf />
                <mul>
                  <adf />
                  <segment_id />
                </mul>
              </mul>
            </sin>
          </cos>
        </mul>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="8" fitness="87.66808013714511" generation="67" index="2" scene="corridor" terrain="rough" map_seed="955844246287879694" trial_seeds="8220318273354334345">
    <genome version="2">
      <lrf orientation="224" range="77" threshold="77" />
      <horizontal>
        <sub>
          <add>
            <sin>
              <add>
                <add>
                  <time />
                  <const value="0.8789312598342607" />
                </add>
                <add>
                  <time />
                  <segment_id />
                </add>
              </add>
            </sin>
            <sin>
              <add>
                <time />
                <add>
                  <time />
                  <segment_id />
                </add>
              </add>
            </sin>
          </add>
          <div>
            <div>
              <mul>
                <lrf />
                <time />
              </mul>
              <sub>
                <mul>
                  <lrf />
                  <pi />
                </mul>
                <mul>
                  <time />
                  <time />
                </mul>
              </sub>
            </div>
            <add>
              <add>
                <mul>
                  <lrf />
                  <const value="1.6127485701107063" />
                </mul>
                <add>
                  <time />
                  <time />
                </add>
              </add>
              <mul>
                <time />
                <time />
              </mul>
            </add>
          </div>
        </sub>
      </horizontal>
      <vertical>
        <mul>
          <cos>
            <cos>
              <sin>
                <adf />
              </sin>
            </cos>
          </cos>
          <mul>
            <adf />
            <const value="0.44362633316626265" />
          </mul>
        </mul>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="9" fitness="87.28945778232512" generation="59" index="85" scene="corridor" terrain="rough" map_seed="365895960557115857" trial_seeds="6424692287248609414">
    <genome version="2">
      <lrf orientation="224" range="77" threshold="241" />
      <horizontal>
        <sub>
          <add>
            <mul>
              <div>
                <sin>
                  <lrf />
                </sin>
                <sub>
                  <mul>
                    <lrf />
                    <pi />
                  </mul>
                  <mul>
                    <div>
                      <sub>
                        <const value="1.916258168657139" />
                        <pi />
                      </sub>
                      <sub>
                        <div>
                          <pi />
                          <const value="0.8933151729737607" />
                        </div>
                        <lrf />
                      </sub>
                    </div>
                    <div>
                      <div>
                        <pi />
                        <const value="0.8933151729737607" />
                      </div>
                      <cos>
                        <time />
                      </cos>
                    </div>
                  </mul>
                </sub>
              </div>
              <div>
                <div>
                  <sin>
                    <lrf />
                  </sin>
                  <cos>
                    <const value="0.21265677143385386" />
                  </cos>
                </div>
                <add>
                  <time />
                  <time />
                </add>
              </div>
            </mul>
            <sin>
              <add>
                <add>
                  <time />
                  <const value="0.8789312598342607" />
                </add>
                <add>
                  <time />
                  <segment_id />
                </add>
              </add>
            </sin>
          </add>
          <div>
            <div>
              <mul>
                <lrf />
                <time />
              </mul>
              <sub>
                <mul>
                  <lrf />
                  <pi />
                </mul>
                <mul>
                  <time />
                  <time />
                </mul>
              </sub>
            </div>
            <add>
              <add>
                <mul>
                  <lrf />
                  <const value="1.6127485701107063" />
                </mul>
                <sin>
                  <cos>
                    <add>
                      <mul>
                        <lrf />
                        <const value="1.6127485701107063" />
                      </mul>
                      <sin>
                        <cos>
                          <add>
                            <mul>
                              <pi />
                              <time />
                            </mul>
                            <mul>
                              <div>
                                <sub>
                                  <const value="1.916258168657139" />
                                  <pi />
                                </sub>
                                <cos>
                                  <const value="0.21265677143385386" />
                                </cos>
                              </div>
                              <div>
                                <div>
                                  <pi />
                                  <const value="0.8933151729737607" />
                                </div>
                                <add>
                                  <pi />
                                  <div>
                                    <pi />
                                    <const value="0.8933151729737607" />
                                  </div>
                                </add>
                              </div>
                            </mul>
                          </add>
                        </cos>
                      </sin>
                    </add>
                  </cos>
                </sin>
              </add>
              <cos>
                <const value="0.21265677143385386" />
              </cos>
            </add>
          </div>
        </sub>
      </horizontal>
      <vertical>
        <add>
          <adf />
          <lrf />
        </add>
      </vertical>
    </genome>
  </entry>
</hall_of_fame>
