<?xml version="1.0" encoding="UTF-8"?>
<hall_of_fame version="1" size="10" aggregate="mean">
  <entry stage="2" rank="0" fitness="94.72848685856647" generation="30" index="22" scene="corridor" terrain="rough" map_seed="6599613205288421798" trial_seeds="4720454539975166750">
    <genome version="2">
      <lrf orientation="75" range="175" threshold="248" />
      <horizontal>
        <sin>
          <add>
            <add>
              <add>
                <sub>
                  <segment_id />
                  <lrf />
                </sub>
                <add>
                  <pi />
                  <time />
                </add>
              </add>
              <add>
                <add>
                  <time />
                  <segment_id />
                </add>
                <sub>
                  <const value="0.17344067083281178" />
                  <segment_id />
                </sub>
              </add>
            </add>
            <add>
              <add>
                <div>
                  <div>
                    <mul>
                      <div>
                        <add>
                          <add>
                            <div>
                              <div>
                                <mul>
                                  <div>
                                    <div>
                                      <add>
                                        <segment_id />
                                        <time />
                                      </add>
                                      <div>
                                        <lrf />
                                        <const value="1.497942716100176" />
                                      </div>
                                    </div>
                                    <add>
                                      <mul>
                                        <segment_id />
                                        <lrf />
                                      </mul>
                                      <div>
                                        <time />
                                        <const value="0.35117238308607646" />
                                      </div>
                                    </add>
                                  </div>
                                  <lrf />
                                </mul>
                                <div>
                                  <lrf />
                                  <const value="1.497942716100176" />
                                </div>
                              </div>
                              <mul>
                                <lrf />
                                <lrf />
                              </mul>
                            </div>
                            <mul>
                              <lrf />
                              <lrf />
                            </mul>
                          </add>
                          <sin>
                            <mul>
                              <const value="1.9720282309151966" />
                              <pi />
                            </mul>
                          </sin>
                        </add>
                        <add>
                          <sub>
                            <const value="0.17344067083281178" />
                            <segment_id />
                          </sub>
                          <const value="1.497942716100176" />
                        </add>
                      </div>
                      <lrf />
                    </mul>
                    <div>
                      <lrf />
                      <const value="1.497942716100176" />
                    </div>
                  </div>
                  <mul>
                    <lrf />
                    <lrf />
                  </mul>
                </div>
                <mul>
                  <lrf />
                  <lrf />
                </mul>
              </add>
              <sin>
                <mul>
                  <const value="1.9720282309151966" />
                  <pi />
                </mul>
              </sin>
            </add>
          </add>
        </sin>
      </horizontal>
      <vertical>
        <mul>
          <div>
            <segment_id />
            <adf />
          </div>
          <sub>
            <add>
              <lrf />
              <time />
            </add>
            <sub>
              <div>
                <time />
                <lrf />
              </div>
              <add>
                <cos>
                  <lrf />
                </cos>
                <sub>
                  <sub>
                    <segment_id />
                    <time />
                  </sub>
                  <add>
                    <lrf />
                    <time />
                  </add>
                </sub>
              </add>
            </sub>
          </sub>
        </mul>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="1" fitness="83.82037977456226" generation="33" index="43" scene="corridor" terrain="rough" map_seed="3315816497918866720" trial_seeds="13628402062806489236">
    <genome version="2">
      <lrf orientation="75" range="175" threshold="248" />
      <horizontal>
        <sin>
          <add>
            <add>
              <add>
                <segment_id />
                <time />
              </add>
              <add>
                <add>
                  <time />
                  <segment_id />
                </add>
                <sub>
                  <const value="0.17344067083281178" />
                  <segment_id />
                </sub>
              </add>
            </add>
            <mul>
              <div>
                <div>
                  <add>
                    <segment_id />
                    <time />
                  </add>
                  <div>
                    <lrf />
                    <const value="1.497942716100176" />
                  </div>
                </div>
                <add>
                  <mul>
                    <div>
                      <add>
                        <segment_id />
                        <time />
                      </add>
                      <div>
                        <lrf />
                        <const value="1.497942716100176" />
                      </div>
                    </div>
                    <lrf />
                  </mul>
                  <sin>
                    <add>
                      <add>
                        <add>
                          <sub>
                            <segment_id />
                            <lrf />
                          </sub>
                          <add>
                            <pi />
                            <time />
                          </add>
                        </add>
                        <add>
                          <add>
                            <time />
                            <segment_id />
                          </add>
                          <sub>
                            <const value="0.17344067083281178" />
                            <segment_id />
                          </sub>
                        </add>
                      </add>
                      <add>
                        <div>
                          <add>
                            <segment_id />
                            <time />
                          </add>
                          <div>
                            <lrf />
                            <div>
                              <add>
                                <segment_id />
                                <time />
                              </add>
                              <div>
                                <lrf />
                                <const value="1.497942716100176" />
                              </div>
                            </div>
                          </div>
                        </div>
                        <sin>
                          <mul>
                            <const value="1.9720282309151966" />
                            <pi />
                          </mul>
                        </sin>
                      </add>
                    </add>
                  </sin>
                </add>
              </div>
              <lrf />
            </mul>
          </add>
        </sin>
      </horizontal>
      <vertical>
        <mul>
          <div>
            <segment_id />
            <adf />
          </div>
          <sub>
            <add>
              <lrf />
              <time />
            </add>
            <sub>
              <add>
                <cos>
                  <lrf />
                </cos>
                <sub>
                  <sub>
                    <segment_id />
                    <time />
                  </sub>
                  <cos>
                    <lrf />
                  </cos>
                </sub>
              </add>
              <sub>
                <add>
                  <adf />
                  <const value="1.0083237331691002" />
                </add>
                <div>
                  <segment_id />
                  <pi />
                </div>
              </sub>
            </sub>
          </sub>
        </mul>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="2" fitness="79.62634779232165" generation="7" index="0" scene="corridor" terrain="smooth" map_seed="1" trial_seeds="4677092525107792816">
    <genome version="2">
      <lrf orientation="75" range="175" threshold="248" />
      <horizontal>
        <sin>
          <add>
            <add>
              <add>
                <sub>
                  <segment_id />
                  <lrf />
                </sub>
                <add>
                  <pi />
                  <time />
                </add>
              </add>
              <add>
                <add>
                  <time />
                  <segment_id />
                </add>
                <sub>
                  <const value="0.17344067083281178" />
                  <segment_id />
                </sub>
              </add>
            </add>
            <add>
              <add>
                <div>
                  <div>
                    <add>
                      <segment_id />
                      <time />
                    </add>
                    <div>
                      <lrf />
                      <const value="1.497942716100176" />
                    </div>
                  </div>
                  <add>
                    <mul>
                      <segment_id />
                      <lrf />
                    </mul>
                    <div>
                      <time />
                      <const value="0.35117238308607646" />
                    </div>
                  </add>
                </div>
                <mul>
                  <lrf />
                  <lrf />
                </mul>
              </add>
              <sin>
                <mul>
                  <const value="1.9720282309151966" />
                  <pi />
                </mul>
              </sin>
            </add>
          </add>
        </sin>
      </horizontal>
      <vertical>
        <mul>
          <mul>
            <mul>
              <sub>
                <div>
                  <time />
                  <lrf />
                </div>
                <div>
                  <segment_id />
                  <adf />
                </div>
              </sub>
              <sub>
                <pi />
                <segment_id />
              </sub>
            </mul>
            <sin>
              <mul>
                <sub>
                  <segment_id />
                  <const value="1.542459579132176" />
                </sub>
                <div>
                  <segment_id />
                  <pi />
                </div>
              </mul>
            </sin>
          </mul>
          <sub>
            <add>
              <cos>
                <mul>
                  <segment_id />
                  <pi />
                </mul>
              </cos>
              <sub>
                <sub>
                  <segment_id />
                  <time />
                </sub>
                <cos>
                  <lrf />
                </cos>
              </sub>
            </add>
            <sub>
              <add>
                <adf />
                <const value="1.0083237331691002" />
              </add>
              <mul>
                <pi />
                <segment_id />
              </mul>
            </sub>
          </sub>
        </mul>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="3" fitness="73.84067217328166" generation="37" index="3" scene="corridor" terrain="rough" map_seed="8040408352885260663" trial_seeds="8093828787071921554">
    <genome version="2">
      <lrf orientation="75" range="175" threshold="248" />
      <horizontal>
        <sin>
          <add>
            <add>
              <add>
                <segment_id />
                <time />
              </add>
              <add>
                <add>
                  <time />
                  <segment_id />
                </add>
                <sub>
                  <const value="0.17344067083281178" />
                  <segment_id />
                </sub>
              </add>
            </add>
            <mul>
              <div>
                <div>
                  <add>
                    <segment_id />
                    <time />
                  </add>
                  <div>
                    <lrf />
                    <const value="1.497942716100176" />
                  </div>
                </div>
                <add>
                  <mul>
                    <div>
                      <add>
                        <segment_id />
                        <time />
                      </add>
                      <div>
                        <lrf />
                        <const value="1.497942716100176" />
                      </div>
                    </div>
                    <lrf />
                  </mul>
                  <div>
                    <time />
                    <const value="0.35117238308607646" />
                  </div>
                </add>
              </div>
              <lrf />
            </mul>
          </add>
        </sin>
      </horizontal>
      <vertical>
        <mul>
          <div>
            <segment_id />
            <adf />
          </div>
          <sub>
            <add>
              <lrf />
              <sub>
                <add>
                  <cos>
                    <lrf />
                  </cos>
                  <sub>
                    <sub>
                      <segment_id />
                      <sub>
                        <segment_id />
                        <time />
                      </sub>
                    </sub>
                    <cos>
                      <lrf />
                    </cos>
                  </sub>
                </add>
                <sub>
                  <add>
                    <adf />
                    <const value="1.0083237331691002" />
                  </add>
                  <div>
                    <segment_id />
                    <pi />
                  </div>
                </sub>
              </sub>
            </add>
            <sub>
              <add>
                <cos>
                  <lrf />
                </cos>
                <sub>
                  <sub>
                    <segment_id />
                    <time />
                  </sub>
                  <cos>
                    <lrf />
                  </cos>
                </sub>
              </add>
              <sub>
                <add>
                  <add>
                    <adf />
                    <const value="1.0083237331691002" />
                  </add>
                  <const value="1.0083237331691002" />
                </add>
                <mul>
                  <pi />
                  <segment_id />
                </mul>
              </sub>
            </sub>
          </sub>
        </mul>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="4" fitness="71.7446446985338" generation="36" index="47" scene="corridor" terrain="rough" map_seed="3167938912228490932" trial_seeds="16539751804739953103">
    <genome version="2">
      <lrf orientation="75" range="175" threshold="248" />
      <horizontal>
        <sin>
          <add>
            <add>
              <add>
                <segment_id />
                <time />
              </add>
              <add>
                <add>
                  <time />
                  <segment_id />
                </add>
                <sub>
                  <const value="0.17344067083281178" />
                  <segment_id />
                </sub>
              </add>
            </add>
            <mul>
              <div>
                <div>
                  <add>
                    <segment_id />
                    <time />
                  </add>
                  <div>
                    <lrf />
                    <const value="1.497942716100176" />
                  </div>
                </div>
                <add>
                  <mul>
                    <div>
                      <div>
                        <div>
                          <add>
                            <segment_id />
                            <time />
                          </add>
                          <div>
                            <add>
                              <segment_id />
                              <time />
                            </add>
                            <add>
                              <sub>
                                <segment_id />
                                <lrf />
                              </sub>
                              <add>
                                <pi />
                                <time />
                              </add>
                            </add>
                          </div>
                        </div>
                        <add>
                          <mul>
                            <segment_id />
                            <lrf />
                          </mul>
                          <div>
                            <time />
                            <const value="0.35117238308607646" />
                          </div>
                        </add>
                      </div>
                      <div>
                        <lrf />
                        <const value="1.497942716100176" />
                      </div>
                    </div>
                    <lrf />
                  </mul>
                  <sin>
                    <add>
                      <add>
                        <add>
                          <sub>
                            <segment_id />
                            <lrf />
                          </sub>
                          <add>
                            <pi />
                            <time />
                          </add>
                        </add>
                        <add>
                          <add>
                            <time />
                            <segment_id />
                          </add>
                          <sub>
                            <const value="0.17344067083281178" />
                            <segment_id />
                          </sub>
                        </add>
                      </add>
                      <add>
                        <div>
                          <add>
                            <segment_id />
                            <time />
                          </add>
                          <div>
                            <lrf />
                            <div>
                              <add>
                                <segment_id />
                                <time />
                              </add>
                              <div>
                                <lrf />
                                <const value="1.497942716100176" />
                              </div>
                            </div>
                          </div>
                        </div>
                        <sin>
                          <mul>
                            <const value="1.9720282309151966" />
                            <pi />
                          </mul>
                        </sin>
                      </add>
                    </add>
                  </sin>
                </add>
              </div>
              <lrf />
            </mul>
          </add>
        </sin>
      </horizontal>
      <vertical>
        <mul>
          <div>
            <segment_id />
            <adf />
          </div>
          <sub>
            <add>
              <adf />
              <const value="1.0083237331691002" />
            </add>
            <sub>
              <add>
                <cos>
                  <lrf />
                </cos>
                <sub>
                  <sub>
                    <segment_id />
                    <time />
                  </sub>
                  <cos>
                    <lrf />
                  </cos>
                </sub>
              </add>
              <sub>
                <add>
                  <adf />
                  <const value="1.0083237331691002" />
                </add>
                <div>
                  <segment_id />
                  <pi />
                </div>
              </sub>
            </sub>
          </sub>
        </mul>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="5" fitness="71.24782314155256" generation="36" index="28" scene="corridor" terrain="rough" map_seed="3167938912228490932" trial_seeds="16539751804739953103">
    <genome version="2">
      <lrf orientation="75" range="175" threshold="248" />
      <horizontal>
        <sin>
          <add>
            <add>
              <add>
                <segment_id />
                <time />
              </add>
              <add>
                <add>
                  <time />
                  <segment_id />
                </add>
                <sub>
                  <const value="0.17344067083281178" />
                  <segment_id />
                </sub>
              </add>
            </add>
            <mul>
              <div>
                <div>
                  <add>
                    <segment_id />
                    <time />
                  </add>
                  <div>
                    <lrf />
                    <const value="1.497942716100176" />
                  </div>
                </div>
                <add>
                  <mul>
                    <div>
                      <add>
                        <segment_id />
                        <time />
                      </add>
                      <div>
                        <lrf />
                        <const value="1.497942716100176" />
                      </div>
                    </div>
                    <lrf />
                  </mul>
                  <div>
                    <time />
                    <const value="0.35117238308607646" />
                  </div>
                </add>
              </div>
              <const value="0.35117238308607646" />
            </mul>
          </add>
        </sin>
      </horizontal>
      <vertical>
        <mul>
          <div>
            <segment_id />
            <adf />
          </div>
          <sub>
            <add>
              <lrf />
              <sub>
                <add>
                  <cos>
                    <lrf />
                  </cos>
                  <sub>
                    <sub>
                      <segment_id />
                      <time />
                    </sub>
                    <cos>
                      <lrf />
                    </cos>
                  </sub>
                </add>
                <sub>
                  <add>
                    <adf />
                    <const value="1.0083237331691002" />
                  </add>
                  <div>
                    <segment_id />
                    <pi />
                  </div>
                </sub>
              </sub>
            </add>
            <sub>
              <add>
                <cos>
                  <lrf />
                </cos>
                <sub>
                  <sub>
                    <segment_id />
                    <time />
                  </sub>
                  <cos>
                    <lrf />
                  </cos>
                </sub>
              </add>
              <sub>
                <add>
                  <add>
                    <adf />
                    <const value="1.0083237331691002" />
                  </add>
                  <const value="1.0083237331691002" />
                </add>
                <mul>
                  <pi />
                  <segment_id />
                </mul>
              </sub>
            </sub>
          </sub>
        </mul>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="6" fitness="71.19124807080435" generation="35" index="21" scene="corridor" terrain="rough" map_seed="2409559627606211397" trial_seeds="4569393266684979971">
    <genome version="2">
      <lrf orientation="75" range="175" threshold="248" />
      <horizontal>
        <sin>
          <add>
            <add>
              <add>
                <segment_id />
                <time />
              </add>
              <add>
                <add>
                  <time />
                  <segment_id />
                </add>
                <sub>
                  <const value="0.17344067083281178" />
                  <segment_id />
                </sub>
              </add>
            </add>
            <mul>
              <div>
                <div>
                  <add>
                    <segment_id />
                    <time />
                  </add>
                  <div>
                    <lrf />
                    <const value="1.497942716100176" />
                  </div>
                </div>
                <add>
                  <mul>
                    <div>
                      <add>
                        <segment_id />
                        <time />
                      </add>
                      <div>
                        <lrf />
                        <const value="1.497942716100176" />
                      </div>
                    </div>
                    <lrf />
                  </mul>
                  <sin>
                    <add>
                      <add>
                        <add>
                          <sub>
                            <segment_id />
                            <lrf />
                          </sub>
                          <add>
                            <pi />
                            <time />
                          </add>
                        </add>
                        <add>
                          <add>
                            <time />
                            <segment_id />
                          </add>
                          <sub>
                            <const value="0.17344067083281178" />
                            <segment_id />
                          </sub>
                        </add>
                      </add>
                      <add>
                        <div>
                          <add>
                            <segment_id />
                            <time />
                          </add>
                          <div>
                            <lrf />
                            <div>
                              <add>
                                <segment_id />
                                <time />
                              </add>
                              <div>
                                <lrf />
                                <const value="1.497942716100176" />
                              </div>
                            </div>
                          </div>
                        </div>
                        <sin>
                          <mul>
                            <const value="1.9720282309151966" />
                            <pi />
                          </mul>
                        </sin>
                      </add>
                    </add>
                  </sin>
                </add>
              </div>
              <lrf />
            </mul>
          </add>
        </sin>
      </horizontal>
      <vertical>
        <mul>
          <div>
            <segment_id />
            <adf />
          </div>
          <sub>
            <add>
              <adf />
              <const value="1.0083237331691002" />
            </add>
            <sub>
              <add>
                <cos>
                  <lrf />
                </cos>
                <sub>
                  <sub>
                    <segment_id />
                    <time />
                  </sub>
                  <cos>
                    <lrf />
                  </cos>
                </sub>
              </add>
              <sub>
                <add>
                  <adf />
                  <const value="1.0083237331691002" />
                </add>
                <sub>
                  <pi />
                  <segment_id />
                </sub>
              </sub>
            </sub>
          </sub>
        </mul>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="7" fitness="68.45238116928311" generation="31" index="23" scene="corridor" terrain="rough" map_seed="1786513065142388076" trial_seeds="3511489891819412582">
    <genome version="2">
      <lrf orientation="75" range="175" threshold="248" />
      <horizontal>
        <sin>
          <add>
            <add>
              <add>
                <segment_id />
                <time />
              </add>
              <add>
                <add>
                  <time />
                  <segment_id />
                </add>
                <sub>
                  <const value="0.17344067083281178" />
                  <segment_id />
                </sub>
              </add>
            </add>
            <mul>
              <div>
                <div>
                  <add>
                    <segment_id />
                    <time />
                  </add>
                  <div>
                    <lrf />
                    <const value="1.497942716100176" />
                  </div>
                </div>
                <add>
                  <mul>
                    <div>
                      <add>
                        <segment_id />
                        <time />
                      </add>
                      <div>
                        <lrf />
                        <const value="1.497942716100176" />
                      </div>
                    </div>
                    <lrf />
                  </mul>
                  <div>
                    <time />
                    <const value="0.35117238308607646" />
                  </div>
                </add>
              </div>
              <lrf />
            </mul>
          </add>
        </sin>
      </horizontal>
      <vertical>
        <mul>
          <div>
            <segment_id />
            <adf />
          </div>
          <sub>
            <add>
              <lrf />
              <time />
            </add>
            <sub>
              <add>
                <cos>
                  <lrf />
                </cos>
                <sub>
                  <sub>
                    <segment_id />
                    <time />
                  </sub>
                  <cos>
                    <lrf />
                  </cos>
                </sub>
              </add>
              <sub>
                <add>
                  <adf />
                  <const value="1.0083237331691002" />
                </add>
                <div>
                  <segment_id />
                  <pi />
                </div>
              </sub>
            </sub>
          </sub>
        </mul>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="8" fitness="66.26418329211492" generation="29" index="17" scene="corridor" terrain="rough" map_seed="7702573872472858282" trial_seeds="7671804096774930687">
    <genome version="2">
      <lrf orientation="75" range="175" threshold="248" />
      <horizontal>
        <sin>
          <add>
            <add>
              <add>
                <segment_id />
                <time />
              </add>
              <add>
                <add>
                  <time />
                  <segment_id />
                </add>
                <sub>
                  <const value="0.17344067083281178" />
                  <segment_id />
                </sub>
              </add>
            </add>
            <add>
              <div>
                <add>
                  <segment_id />
                  <time />
                </add>
                <div>
                  <lrf />
                  <div>
                    <add>
                      <segment_id />
                      <time />
                    </add>
                    <div>
                      <lrf />
                      <const value="1.497942716100176" />
                    </div>
                  </div>
                </div>
              </div>
              <sin>
                <mul>
                  <const value="1.9720282309151966" />
                  <pi />
                </mul>
              </sin>
            </add>
          </add>
        </sin>
      </horizontal>
      <vertical>
        <mul>
          <div>
            <segment_id />
            <adf />
          </div>
          <sub>
            <add>
              <lrf />
              <time />
            </add>
            <sub>
              <add>
                <cos>
                  <lrf />
                </cos>
                <sub>
                  <sub>
                    <segment_id />
                    <time />
                  </sub>
                  <cos>
                    <lrf />
                  </cos>
                </sub>
              </add>
              <sub>
                <add>
                  <adf />
                  <const value="1.0083237331691002" />
                </add>
                <div>
                  <segment_id />
                  <pi />
                </div>
              </sub>
            </sub>
          </sub>
        </mul>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="9" fitness="65.23404494050556" generation="26" index="2" scene="corridor" terrain="rough" map_seed="6349592666955868035" trial_seeds="8829037424598761285">
    <genome version="2">
      <lrf orientation="75" range="175" threshold="248" />
      <horizontal>
        <sin>
          <add>
            <add>
              <add>
                <sub>
                  <segment_id />
                  <lrf />
                </sub>
                <add>
                  <pi />
                  <time />
                </add>
              </add>
              <add>
                <add>
                  <time />
                  <segment_id />
                </add>
                <sub>
                  <const value="0.17344067083281178" />
                  <segment_id />
                </sub>
              </add>
            </add>
            <add>
              <add>
                <div>
                  <div>
                    <add>
                      <segment_id />
                      <time />
                    </add>
                    <div>
                      <lrf />
                      <div>
                        <add>
                          <segment_id />
                          <time />
                        </add>
                        <div>
                          <lrf />
                          <const value="1.497942716100176" />
                        </div>
                      </div>
                    </div>
                  </div>
                  <add>
                    <mul>
                      <segment_id />
                      <lrf />
                    </mul>
                    <div>
                      <time />
                      <const value="0.35117238308607646" />
                    </div>
                  </add>
                </div>
                <mul>
                  <div>
                    <div>
                      <add>
                        <segment_id />
                        <time />
                      </add>
                      <div>
                        <add>
                          <segment_id />
                          <time />
                        </add>
                        <add>
                          <sub>
                            <segment_id />
                            <lrf />
                          </sub>
                          <add>
                            <pi />
                            <time />
                          </add>
                        </add>
                      </div>
                    </div>
                    <add>
                      <mul>
                        <segment_id />
                        <lrf />
                      </mul>
                      <div>
                        <time />
                        <const value="0.35117238308607646" />
                      </div>
                    </add>
                  </div>
                  <lrf />
                </mul>
              </add>
              <sin>
                <sin>
                  <mul>
                    <const value="1.9720282309151966" />
                    <pi />
                  </mul>
                </sin>
              </sin>
            </add>
          </add>
        </sin>
      </horizontal>
      <vertical>
        <mul>
          <mul>
            <mul>
              <sub>
                <div>
                  <time />
                  <lrf />
                </div>
                <div>
                  <segment_id />
                  <adf />
                </div>
              </sub>
              <sub>
                <pi />
                <segment_id />
              </sub>
            </mul>
            <sin>
              <mul>
                <mul>
                  <pi />
                  <segment_id />
                </mul>
                <div>
                  <segment_id />
                  <pi />
                </div>
              </mul>
            </sin>
          </mul>
          <sub>
            <add>
              <cos>
                <lrf />
              </cos>
              <sub>
                <sub>
                  <segment_id />
                  <time />
                </sub>
                <cos>
                  <lrf />
                </cos>
              </sub>
            </add>
            <sub>
              <add>
                <adf />
                <const value="1.0083237331691002" />
              </add>
              <mul>
                <pi />
                <segment_id />
              </mul>
            </sub>
          </sub>
        </mul>
      </vertical>
    </genome>
  </entry>
</hall_of_fame>
