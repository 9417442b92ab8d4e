<?xml version="1.0" encoding="UTF-8"?>
<hall_of_fame version="1" size="10" aggregate="mean">
  <entry stage="2" rank="0" fitness="100.85071612103224" generation="19" index="34" scene="corridor" terrain="rough" map_seed="1318801463247330215" trial_seeds="16160098550238346931">
    <genome version="2">
      <lrf orientation="173" range="33" threshold="56" />
      <horizontal>
        <sub>
          <div>
            <sin>
              <time />
            </sin>
            <sub>
              <sin>
                <add>
                  <cos>
                    <add>
                      <cos>
                        <segment_id />
                      </cos>
                      <sin>
                        <time />
                      </sin>
                    </add>
                  </cos>
                  <cos>
                    <const value="1.5802147427347484" />
                  </cos>
                </add>
              </sin>
              <div>
                <sin>
                  <segment_id />
                </sin>
                <cos>
                  <const value="1.598750241797609" />
                </cos>
              </div>
            </sub>
          </div>
          <mul>
            <lrf />
            <add>
              <lrf />
              <mul>
                <cos>
                  <lrf />
                </cos>
                <sin>
                  <segment_id />
                </sin>
              </mul>
            </add>
          </mul>
        </sub>
      </horizontal>
      <vertical>
        <sub>
          <cos>
            <sub>
              <add>
                <add>
                  <time />
                  <segment_id />
                </add>
                <cos>
                  <const value="0.9026762387436846" />
                </cos>
              </add>
              <cos>
                <cos>
                  <sub>
                    <add>
                      <add>
                        <time />
                        <segment_id />
                      </add>
                      <cos>
                        <const value="0.9026762387436846" />
                      </cos>
                    </add>
                    <cos>
                      <cos>
                        <sub>
                          <add>
                            <add>
                              <time />
                              <time />
                            </add>
                            <cos>
                              <const value="0.9026762387436846" />
                            </cos>
                          </add>
                          <cos>
                            <sin>
                              <pi />
                            </sin>
                          </cos>
                        </sub>
                      </cos>
                    </cos>
                  </sub>
                </cos>
              </cos>
            </sub>
          </cos>
          <mul>
            <lrf />
            <mul>
              <lrf />
              <sin>
                <div>
                  <sub>
                    <mul>
                      <pi />
                      <time />
                    </mul>
                    <div>
                      <sub>
                        <mul>
                          <pi />
                          <time />
                        </mul>
                        <sin>
                          <lrf />
                        </sin>
                      </sub>
                      <sin>
                        <sin>
                          <add>
                            <sin>
                              <pi />
                            </sin>
                            <sin>
                              <add>
                                <time />
                                <segment_id />
                              </add>
                            </sin>
                          </add>
                        </sin>
                      </sin>
                    </div>
                  </sub>
                  <sin>
                    <sin>
                      <add>
                        <mul>
                          <add>
                            <add>
                              <time />
                              <segment_id />
                            </add>
                            <cos>
                              <const value="0.9026762387436846" />
                            </cos>
                          </add>
                          <sin>
                            <lrf />
                          </sin>
                        </mul>
                        <sin>
                          <sin>
                            <div>
                              <mul>
                                <div>
                                  <segment_id />
                                  <const value="1.8262988290324806" />
                                </div>
                                <sin>
                                  <add>
                                    <time />
                                    <segment_id />
                                  </add>
                                </sin>
                              </mul>
                              <sin>
                                <cos>
                                  <segment_id />
                                </cos>
                              </sin>
                            </div>
                          </sin>
                        </sin>
                      </add>
                    </sin>
                  </sin>
                </div>
              </sin>
            </mul>
          </mul>
        </sub>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="1" fitness="90.8607743781303" generation="14" index="4" scene="corridor" terrain="rough" map_seed="8958398127669281045" trial_seeds="13288183883961164337">
    <genome version="2">
      <lrf orientation="173" range="183" threshold="189" />
      <horizontal>
        <sub>
          <sub>
            <div>
              <sin>
                <time />
              </sin>
              <sub>
                <sin>
                  <div>
                    <div>
                      <cos>
                        <sub>
                          <cos>
                            <pi />
                          </cos>
                          <sin>
                            <pi />
                          </sin>
                        </sub>
                      </cos>
                      <mul>
                        <cos>
                          <const value="1.5802147427347484" />
                        </cos>
                        <sin>
                          <pi />
                        </sin>
                      </mul>
                    </div>
                    <cos>
                      <const value="1.598750241797609" />
                    </cos>
                  </div>
                </sin>
                <div>
                  <sin>
                    <segment_id />
                  </sin>
                  <cos>
                    <const value="1.598750241797609" />
                  </cos>
                </div>
              </sub>
            </div>
            <mul>
              <lrf />
              <div>
                <lrf />
                <mul>
                  <cos>
                    <lrf />
                  </cos>
                  <add>
                    <cos>
                      <add>
                        <sub>
                          <sin>
                            <time />
                          </sin>
                          <div>
                            <sin>
                              <segment_id />
                            </sin>
                            <cos>
                              <const value="1.598750241797609" />
                            </cos>
                          </div>
                        </sub>
                        <sin>
                          <time />
                        </sin>
                      </add>
                    </cos>
                    <mul>
                      <cos>
                        <lrf />
                      </cos>
                      <sin>
                        <lrf />
                      </sin>
                    </mul>
                  </add>
                </mul>
              </div>
            </mul>
          </sub>
          <mul>
            <lrf />
            <add>
              <lrf />
              <mul>
                <cos>
                  <lrf />
                </cos>
                <div>
                  <cos>
                    <cos>
                      <const value="1.4247010285738682" />
                    </cos>
                  </cos>
                  <sub>
                    <cos>
                      <const value="0.5774417528400764" />
                    </cos>
                    <sin>
                      <time />
                    </sin>
                  </sub>
                </div>
              </mul>
            </add>
          </mul>
        </sub>
      </horizontal>
      <vertical>
        <sub>
          <cos>
            <sub>
              <add>
                <add>
                  <time />
                  <segment_id />
                </add>
                <cos>
                  <const value="0.9026762387436846" />
                </cos>
              </add>
              <cos>
                <cos>
                  <sub>
                    <add>
                      <add>
                        <time />
                        <segment_id />
                      </add>
                      <cos>
                        <const value="0.9026762387436846" />
                      </cos>
                    </add>
                    <cos>
                      <cos>
                        <sub>
                          <add>
                            <add>
                              <time />
                              <time />
                            </add>
                            <cos>
                              <const value="0.9026762387436846" />
                            </cos>
                          </add>
                          <cos>
                            <sin>
                              <pi />
                            </sin>
                          </cos>
                        </sub>
                      </cos>
                    </cos>
                  </sub>
                </cos>
              </cos>
            </sub>
          </cos>
          <mul>
            <lrf />
            <mul>
              <lrf />
              <sin>
                <div>
                  <sub>
                    <mul>
                      <pi />
                      <time />
                    </mul>
                    <sin>
                      <mul>
                        <sin>
                          <pi />
                        </sin>
                        <const value="1.7431371285049166" />
                      </mul>
                    </sin>
                  </sub>
                  <sin>
                    <sin>
                      <add>
                        <mul>
                          <div>
                            <const value="1.9400186994603288" />
                            <adf />
                          </div>
                          <sin>
                            <lrf />
                          </sin>
                        </mul>
                        <sin>
                          <sin>
                            <div>
                              <mul>
                                <div>
                                  <div>
                                    <segment_id />
                                    <const value="1.8262988290324806" />
                                  </div>
                                  <const value="1.8262988290324806" />
                                </div>
                                <sin>
                                  <pi />
                                </sin>
                              </mul>
                              <sin>
                                <cos>
                                  <segment_id />
                                </cos>
                              </sin>
                            </div>
                          </sin>
                        </sin>
                      </add>
                    </sin>
                  </sin>
                </div>
              </sin>
            </mul>
          </mul>
        </sub>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="2" fitness="88.12430551573858" generation="14" index="18" scene="corridor" terrain="rough" map_seed="8958398127669281045" trial_seeds="13288183883961164337">
    <genome version="2">
      <lrf orientation="173" range="183" threshold="189" />
      <horizontal>
        <sub>
          <div>
            <sin>
              <time />
            </sin>
            <sub>
              <sin>
                <add>
                  <cos>
                    <add>
                      <cos>
                        <segment_id />
                      </cos>
                      <sin>
                        <time />
                      </sin>
                    </add>
                  </cos>
                  <mul>
                    <cos>
                      <lrf />
                    </cos>
                    <sin>
                      <lrf />
                    </sin>
                  </mul>
                </add>
              </sin>
              <div>
                <sin>
                  <segment_id />
                </sin>
                <cos>
                  <const value="1.598750241797609" />
                </cos>
              </div>
            </sub>
          </div>
          <mul>
            <lrf />
            <add>
              <lrf />
              <mul>
                <cos>
                  <lrf />
                </cos>
                <sin>
                  <segment_id />
                </sin>
              </mul>
            </add>
          </mul>
        </sub>
      </horizontal>
      <vertical>
        <sub>
          <cos>
            <sub>
              <add>
                <add>
                  <time />
                  <segment_id />
                </add>
                <cos>
                  <const value="0.9026762387436846" />
                </cos>
              </add>
              <cos>
                <cos>
                  <sub>
                    <add>
                      <add>
                        <time />
                        <segment_id />
                      </add>
                      <cos>
                        <const value="0.9026762387436846" />
                      </cos>
                    </add>
                    <cos>
                      <cos>
                        <sub>
                          <add>
                            <add>
                              <time />
                              <time />
                            </add>
                            <cos>
                              <const value="0.9026762387436846" />
                            </cos>
                          </add>
                          <cos>
                            <sin>
                              <pi />
                            </sin>
                          </cos>
                        </sub>
                      </cos>
                    </cos>
                  </sub>
                </cos>
              </cos>
            </sub>
          </cos>
          <mul>
            <lrf />
            <mul>
              <lrf />
              <sin>
                <div>
                  <sub>
                    <mul>
                      <pi />
                      <time />
                    </mul>
                    <sin>
                      <lrf />
                    </sin>
                  </sub>
                  <sin>
                    <sin>
                      <add>
                        <mul>
                          <div>
                            <const value="1.9400186994603288" />
                            <adf />
                          </div>
                          <sin>
                            <lrf />
                          </sin>
                        </mul>
                        <sin>
                          <sin>
                            <div>
                              <mul>
                                <div>
                                  <segment_id />
                                  <const value="1.8262988290324806" />
                                </div>
                                <sin>
                                  <add>
                                    <time />
                                    <segment_id />
                                  </add>
                                </sin>
                              </mul>
                              <sin>
                                <cos>
                                  <segment_id />
                                </cos>
                              </sin>
                            </div>
                          </sin>
                        </sin>
                      </add>
                    </sin>
                  </sin>
                </div>
              </sin>
            </mul>
          </mul>
        </sub>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="3" fitness="88.12430551573858" generation="14" index="47" scene="corridor" terrain="rough" map_seed="8958398127669281045" trial_seeds="13288183883961164337">
    <genome version="2">
      <lrf orientation="173" range="183" threshold="189" />
      <horizontal>
        <sub>
          <div>
            <sin>
              <time />
            </sin>
            <sub>
              <sin>
                <add>
                  <cos>
                    <add>
                      <cos>
                        <segment_id />
                      </cos>
                      <sin>
                        <time />
                      </sin>
                    </add>
                  </cos>
                  <mul>
                    <cos>
                      <lrf />
                    </cos>
                    <sin>
                      <lrf />
                    </sin>
                  </mul>
                </add>
              </sin>
              <div>
                <sin>
                  <segment_id />
                </sin>
                <cos>
                  <const value="1.598750241797609" />
                </cos>
              </div>
            </sub>
          </div>
          <mul>
            <lrf />
            <sin>
              <div>
                <div>
                  <cos>
                    <sub>
                      <cos>
                        <pi />
                      </cos>
                      <sin>
                        <pi />
                      </sin>
                    </sub>
                  </cos>
                  <mul>
                    <cos>
                      <const value="1.5802147427347484" />
                    </cos>
                    <sin>
                      <pi />
                    </sin>
                  </mul>
                </div>
                <cos>
                  <const value="1.598750241797609" />
                </cos>
              </div>
            </sin>
          </mul>
        </sub>
      </horizontal>
      <vertical>
        <sub>
          <cos>
            <sub>
              <add>
                <add>
                  <time />
                  <segment_id />
                </add>
                <cos>
                  <const value="0.9026762387436846" />
                </cos>
              </add>
              <cos>
                <cos>
                  <sub>
                    <add>
                      <add>
                        <time />
                        <segment_id />
                      </add>
                      <cos>
                        <const value="0.9026762387436846" />
                      </cos>
                    </add>
                    <cos>
                      <cos>
                        <sub>
                          <add>
                            <add>
                              <time />
                              <time />
                            </add>
                            <cos>
                              <const value="0.9026762387436846" />
                            </cos>
                          </add>
                          <cos>
                            <sin>
                              <pi />
                            </sin>
                          </cos>
                        </sub>
                      </cos>
                    </cos>
                  </sub>
                </cos>
              </cos>
            </sub>
          </cos>
          <mul>
            <lrf />
            <mul>
              <lrf />
              <sin>
                <div>
                  <sub>
                    <mul>
                      <pi />
                      <time />
                    </mul>
                    <sin>
                      <lrf />
                    </sin>
                  </sub>
                  <sin>
                    <sin>
                      <add>
                        <mul>
                          <div>
                            <const value="1.9400186994603288" />
                            <adf />
                          </div>
                          <sin>
                            <lrf />
                          </sin>
                        </mul>
                        <sin>
                          <sin>
                            <div>
                              <mul>
                                <div>
                                  <segment_id />
                                  <const value="1.8262988290324806" />
                                </div>
                                <sin>
                                  <add>
                                    <time />
                                    <segment_id />
                                  </add>
                                </sin>
                              </mul>
                              <sin>
                                <cos>
                                  <segment_id />
                                </cos>
                              </sin>
                            </div>
                          </sin>
                        </sin>
                      </add>
                    </sin>
                  </sin>
                </div>
              </sin>
            </mul>
          </mul>
        </sub>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="4" fitness="86.61597162267292" generation="19" index="27" scene="corridor" terrain="rough" map_seed="1318801463247330215" trial_seeds="16160098550238346931">
    <genome version="2">
      <lrf orientation="173" range="10" threshold="56" />
      <horizontal>
        <sub>
          <sub>
            <div>
              <sin>
                <time />
              </sin>
              <sub>
                <sin>
                  <div>
                    <div>
                      <cos>
                        <sub>
                          <cos>
                            <pi />
                          </cos>
                          <sin>
                            <pi />
                          </sin>
                        </sub>
                      </cos>
                      <mul>
                        <cos>
                          <const value="1.5802147427347484" />
                        </cos>
                        <sin>
                          <pi />
                        </sin>
                      </mul>
                    </div>
                    <cos>
                      <const value="1.598750241797609" />
                    </cos>
                  </div>
                </sin>
                <div>
                  <sin>
                    <segment_id />
                  </sin>
                  <cos>
                    <const value="1.598750241797609" />
                  </cos>
                </div>
              </sub>
            </div>
            <mul>
              <lrf />
              <div>
                <lrf />
                <mul>
                  <cos>
                    <lrf />
                  </cos>
                  <add>
                    <cos>
                      <add>
                        <sub>
                          <sin>
                            <time />
                          </sin>
                          <div>
                            <sin>
                              <segment_id />
                            </sin>
                            <cos>
                              <const value="1.598750241797609" />
                            </cos>
                          </div>
                        </sub>
                        <sin>
                          <time />
                        </sin>
                      </add>
                    </cos>
                    <mul>
                      <cos>
                        <lrf />
                      </cos>
                      <sin>
                        <lrf />
                      </sin>
                    </mul>
                  </add>
                </mul>
              </div>
            </mul>
          </sub>
          <mul>
            <lrf />
            <add>
              <lrf />
              <time />
            </add>
          </mul>
        </sub>
      </horizontal>
      <vertical>
        <sub>
          <cos>
            <sub>
              <add>
                <add>
                  <time />
                  <segment_id />
                </add>
                <cos>
                  <const value="0.9026762387436846" />
                </cos>
              </add>
              <cos>
                <cos>
                  <sub>
                    <add>
                      <add>
                        <time />
                        <segment_id />
                      </add>
                      <cos>
                        <const value="0.9026762387436846" />
                      </cos>
                    </add>
                    <cos>
                      <cos>
                        <sub>
                          <add>
                            <add>
                              <time />
                              <time />
                            </add>
                            <add>
                              <add>
                                <time />
                                <time />
                              </add>
                              <cos>
                                <const value="0.9026762387436846" />
                              </cos>
                            </add>
                          </add>
                          <cos>
                            <sin>
                              <pi />
                            </sin>
                          </cos>
                        </sub>
                      </cos>
                    </cos>
                  </sub>
                </cos>
              </cos>
            </sub>
          </cos>
          <mul>
            <lrf />
            <add>
              <add>
                <time />
                <segment_id />
              </add>
              <cos>
                <const value="0.9026762387436846" />
              </cos>
            </add>
          </mul>
        </sub>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="5" fitness="84.72067548624631" generation="10" index="0" scene="corridor" terrain="rough" map_seed="3416726959269123803" trial_seeds="10643187879690451274">
    <genome version="2">
      <lrf orientation="173" range="33" threshold="54" />
      <horizontal>
        <sub>
          <div>
            <sin>
              <time />
            </sin>
            <sub>
              <sin>
                <add>
                  <cos>
                    <add>
                      <cos>
                        <segment_id />
                      </cos>
                      <sin>
                        <time />
                      </sin>
                    </add>
                  </cos>
                  <mul>
                    <cos>
                      <lrf />
                    </cos>
                    <sin>
                      <lrf />
                    </sin>
                  </mul>
                </add>
              </sin>
              <div>
                <sin>
                  <segment_id />
                </sin>
                <cos>
                  <const value="1.598750241797609" />
                </cos>
              </div>
            </sub>
          </div>
          <mul>
            <lrf />
            <add>
              <lrf />
              <mul>
                <cos>
                  <lrf />
                </cos>
                <sin>
                  <segment_id />
                </sin>
              </mul>
            </add>
          </mul>
        </sub>
      </horizontal>
      <vertical>
        <sub>
          <cos>
            <sub>
              <add>
                <add>
                  <time />
                  <segment_id />
                </add>
                <cos>
                  <const value="0.9026762387436846" />
                </cos>
              </add>
              <cos>
                <cos>
                  <sub>
                    <add>
                      <add>
                        <time />
                        <segment_id />
                      </add>
                      <cos>
                        <const value="0.9026762387436846" />
                      </cos>
                    </add>
                    <cos>
                      <cos>
                        <sub>
                          <add>
                            <add>
                              <time />
                              <time />
                            </add>
                            <cos>
                              <const value="0.9026762387436846" />
                            </cos>
                          </add>
                          <cos>
                            <sin>
                              <pi />
                            </sin>
                          </cos>
                        </sub>
                      </cos>
                    </cos>
                  </sub>
                </cos>
              </cos>
            </sub>
          </cos>
          <mul>
            <lrf />
            <mul>
              <lrf />
              <sin>
                <div>
                  <sub>
                    <mul>
                      <pi />
                      <time />
                    </mul>
                    <sin>
                      <lrf />
                    </sin>
                  </sub>
                  <sin>
                    <sin>
                      <add>
                        <mul>
                          <div>
                            <const value="1.9400186994603288" />
                            <adf />
                          </div>
                          <sin>
                            <lrf />
                          </sin>
                        </mul>
                        <sin>
                          <sin>
                            <div>
                              <mul>
                                <div>
                                  <segment_id />
                                  <const value="1.8262988290324806" />
                                </div>
                                <sin>
                                  <add>
                                    <time />
                                    <segment_id />
                                  </add>
                                </sin>
                              </mul>
                              <sin>
                                <cos>
                                  <segment_id />
                                </cos>
                              </sin>
                            </div>
                          </sin>
                        </sin>
                      </add>
                    </sin>
                  </sin>
                </div>
              </sin>
            </mul>
          </mul>
        </sub>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="6" fitness="84.38606076890738" generation="18" index="34" scene="corridor" terrain="rough" map_seed="4758096201824358267" trial_seeds="5510181699313694943">
    <genome version="2">
      <lrf orientation="173" range="183" threshold="189" />
      <horizontal>
        <sub>
          <sub>
            <div>
              <sin>
                <time />
              </sin>
              <sub>
                <sin>
                  <add>
                    <cos>
                      <add>
                        <cos>
                          <segment_id />
                        </cos>
                        <sin>
                          <time />
                        </sin>
                      </add>
                    </cos>
                    <mul>
                      <cos>
                        <lrf />
                      </cos>
                      <sin>
                        <lrf />
                      </sin>
                    </mul>
                  </add>
                </sin>
                <div>
                  <sin>
                    <segment_id />
                  </sin>
                  <cos>
                    <const value="1.598750241797609" />
                  </cos>
                </div>
              </sub>
            </div>
            <mul>
              <lrf />
              <add>
                <lrf />
                <mul>
                  <cos>
                    <lrf />
                  </cos>
                  <sin>
                    <segment_id />
                  </sin>
                </mul>
              </add>
            </mul>
          </sub>
          <mul>
            <lrf />
            <add>
              <lrf />
              <mul>
                <cos>
                  <lrf />
                </cos>
                <div>
                  <cos>
                    <cos>
                      <const value="1.4247010285738682" />
                    </cos>
                  </cos>
                  <sub>
                    <cos>
                      <const value="0.5774417528400764" />
                    </cos>
                    <sin>
                      <time />
                    </sin>
                  </sub>
                </div>
              </mul>
            </add>
          </mul>
        </sub>
      </horizontal>
      <vertical>
        <sub>
          <cos>
            <sub>
              <add>
                <add>
                  <time />
                  <segment_id />
                </add>
                <cos>
                  <const value="0.9026762387436846" />
                </cos>
              </add>
              <cos>
                <cos>
                  <sub>
                    <add>
                      <add>
                        <sin>
                          <pi />
                        </sin>
                        <segment_id />
                      </add>
                      <cos>
                        <const value="0.9026762387436846" />
                      </cos>
                    </add>
                    <cos>
                      <cos>
                        <sub>
                          <add>
                            <add>
                              <time />
                              <time />
                            </add>
                            <cos>
                              <const value="0.9026762387436846" />
                            </cos>
                          </add>
                          <pi />
                        </sub>
                      </cos>
                    </cos>
                  </sub>
                </cos>
              </cos>
            </sub>
          </cos>
          <mul>
            <lrf />
            <mul>
              <lrf />
              <sin>
                <div>
                  <sub>
                    <mul>
                      <pi />
                      <time />
                    </mul>
                    <sin>
                      <lrf />
                    </sin>
                  </sub>
                  <sin>
                    <sin>
                      <add>
                        <mul>
                          <div>
                            <const value="1.9400186994603288" />
                            <adf />
                          </div>
                          <sin>
                            <lrf />
                          </sin>
                        </mul>
                        <sin>
                          <sin>
                            <div>
                              <mul>
                                <div>
                                  <segment_id />
                                  <const value="1.8262988290324806" />
                                </div>
                                <sin>
                                  <pi />
                                </sin>
                              </mul>
                              <sin>
                                <cos>
                                  <segment_id />
                                </cos>
                              </sin>
                            </div>
                          </sin>
                        </sin>
                      </add>
                    </sin>
                  </sin>
                </div>
              </sin>
            </mul>
          </mul>
        </sub>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="7" fitness="84.17842441507331" generation="11" index="43" scene="corridor" terrain="rough" map_seed="2249324700263833979" trial_seeds="8049932054154382023">
    <genome version="2">
      <lrf orientation="173" range="33" threshold="56" />
      <horizontal>
        <sub>
          <div>
            <sin>
              <time />
            </sin>
            <sub>
              <sin>
                <add>
                  <cos>
                    <add>
                      <cos>
                        <segment_id />
                      </cos>
                      <sin>
                        <time />
                      </sin>
                    </add>
                  </cos>
                  <mul>
                    <cos>
                      <lrf />
                    </cos>
                    <sin>
                      <lrf />
                    </sin>
                  </mul>
                </add>
              </sin>
              <div>
                <sin>
                  <segment_id />
                </sin>
                <cos>
                  <const value="1.598750241797609" />
                </cos>
              </div>
            </sub>
          </div>
          <mul>
            <lrf />
            <add>
              <lrf />
              <mul>
                <cos>
                  <lrf />
                </cos>
                <sin>
                  <segment_id />
                </sin>
              </mul>
            </add>
          </mul>
        </sub>
      </horizontal>
      <vertical>
        <sub>
          <cos>
            <sub>
              <add>
                <add>
                  <time />
                  <segment_id />
                </add>
                <cos>
                  <const value="0.9026762387436846" />
                </cos>
              </add>
              <cos>
                <cos>
                  <sub>
                    <add>
                      <add>
                        <time />
                        <segment_id />
                      </add>
                      <cos>
                        <const value="0.9026762387436846" />
                      </cos>
                    </add>
                    <cos>
                      <cos>
                        <sub>
                          <add>
                            <add>
                              <time />
                              <time />
                            </add>
                            <cos>
                              <const value="0.9026762387436846" />
                            </cos>
                          </add>
                          <cos>
                            <sin>
                              <pi />
                            </sin>
                          </cos>
                        </sub>
                      </cos>
                    </cos>
                  </sub>
                </cos>
              </cos>
            </sub>
          </cos>
          <mul>
            <lrf />
            <mul>
              <lrf />
              <sin>
                <div>
                  <sub>
                    <mul>
                      <pi />
                      <time />
                    </mul>
                    <sin>
                      <lrf />
                    </sin>
                  </sub>
                  <sin>
                    <sin>
                      <add>
                        <mul>
                          <div>
                            <const value="1.9400186994603288" />
                            <adf />
                          </div>
                          <sin>
                            <lrf />
                          </sin>
                        </mul>
                        <sin>
                          <sin>
                            <div>
                              <mul>
                                <div>
                                  <segment_id />
                                  <const value="1.8262988290324806" />
                                </div>
                                <sin>
                                  <add>
                                    <time />
                                    <segment_id />
                                  </add>
                                </sin>
                              </mul>
                              <sin>
                                <cos>
                                  <segment_id />
                                </cos>
                              </sin>
                            </div>
                          </sin>
                        </sin>
                      </add>
                    </sin>
                  </sin>
                </div>
              </sin>
            </mul>
          </mul>
        </sub>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="8" fitness="83.38904836128731" generation="14" index="23" scene="corridor" terrain="rough" map_seed="8958398127669281045" trial_seeds="13288183883961164337">
    <genome version="2">
      <lrf orientation="173" range="33" threshold="54" />
      <horizontal>
        <sub>
          <div>
            <sin>
              <time />
            </sin>
            <sub>
              <sin>
                <add>
                  <cos>
                    <add>
                      <cos>
                        <segment_id />
                      </cos>
                      <sin>
                        <time />
                      </sin>
                    </add>
                  </cos>
                  <mul>
                    <add>
                      <lrf />
                      <mul>
                        <sin>
                          <pi />
                        </sin>
                        <sin>
                          <segment_id />
                        </sin>
                      </mul>
                    </add>
                    <sin>
                      <lrf />
                    </sin>
                  </mul>
                </add>
              </sin>
              <div>
                <sin>
                  <segment_id />
                </sin>
                <cos>
                  <const value="1.598750241797609" />
                </cos>
              </div>
            </sub>
          </div>
          <mul>
            <lrf />
            <add>
              <lrf />
              <mul>
                <cos>
                  <lrf />
                </cos>
                <sin>
                  <segment_id />
                </sin>
              </mul>
            </add>
          </mul>
        </sub>
      </horizontal>
      <vertical>
        <sub>
          <cos>
            <sub>
              <add>
                <add>
                  <time />
                  <segment_id />
                </add>
                <cos>
                  <const value="0.9026762387436846" />
                </cos>
              </add>
              <cos>
                <cos>
                  <sub>
                    <add>
                      <add>
                        <time />
                        <segment_id />
                      </add>
                      <cos>
                        <const value="0.9026762387436846" />
                      </cos>
                    </add>
                    <cos>
                      <cos>
                        <sub>
                          <add>
                            <add>
                              <time />
                              <time />
                            </add>
                            <cos>
                              <const value="0.9026762387436846" />
                            </cos>
                          </add>
                          <cos>
                            <sin>
                              <pi />
                            </sin>
                          </cos>
                        </sub>
                      </cos>
                    </cos>
                  </sub>
                </cos>
              </cos>
            </sub>
          </cos>
          <mul>
            <lrf />
            <mul>
              <lrf />
              <sin>
                <div>
                  <sub>
                    <mul>
                      <pi />
                      <time />
                    </mul>
                    <sin>
                      <lrf />
                    </sin>
                  </sub>
                  <sin>
                    <sin>
                      <add>
                        <mul>
                          <div>
                            <const value="1.9400186994603288" />
                            <adf />
                          </div>
                          <sin>
                            <lrf />
                          </sin>
                        </mul>
                        <sin>
                          <sin>
                            <div>
                              <mul>
                                <div>
                                  <segment_id />
                                  <const value="1.8262988290324806" />
                                </div>
                                <sin>
                                  <add>
                                    <time />
                                    <segment_id />
                                  </add>
                                </sin>
                              </mul>
                              <sin>
                                <cos>
                                  <segment_id />
                                </cos>
                              </sin>
                            </div>
                          </sin>
                        </sin>
                      </add>
                    </sin>
                  </sin>
                </div>
              </sin>
            </mul>
          </mul>
        </sub>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="9" fitness="82.448854635419" generation="10" index="9" scene="corridor" terrain="rough" map_seed="3416726959269123803" trial_seeds="10643187879690451274">
    <genome version="2">
      <lrf orientation="173" range="183" threshold="189" />
      <horizontal>
        <sub>
          <sub>
            <div>
              <sin>
                <time />
              </sin>
              <sub>
                <sin>
                  <div>
                    <div>
                      <cos>
                        <sub>
                          <cos>
                            <pi />
                          </cos>
                          <sin>
                            <pi />
                          </sin>
                        </sub>
                      </cos>
                      <mul>
                        <cos>
                          <const value="1.5802147427347484" />
                        </cos>
                        <sin>
                          <pi />
                        </sin>
                      </mul>
                    </div>
                    <cos>
                      <const value="1.598750241797609" />
                    </cos>
                  </div>
                </sin>
                <div>
                  <sin>
                    <segment_id />
                  </sin>
                  <cos>
                    <const value="1.598750241797609" />
                  </cos>
                </div>
              </sub>
            </div>
            <mul>
              <lrf />
              <div>
                <lrf />
                <mul>
                  <cos>
                    <lrf />
                  </cos>
                  <add>
                    <cos>
                      <add>
                        <cos>
                          <segment_id />
                        </cos>
                        <sin>
                          <time />
                        </sin>
                      </add>
                    </cos>
                    <mul>
                      <cos>
                        <lrf />
                      </cos>
                      <sin>
                        <lrf />
                      </sin>
                    </mul>
                  </add>
                </mul>
              </div>
            </mul>
          </sub>
          <mul>
            <lrf />
            <add>
              <lrf />
              <mul>
                <cos>
                  <lrf />
                </cos>
                <div>
                  <cos>
                    <cos>
                      <const value="1.4247010285738682" />
                    </cos>
                  </cos>
                  <sub>
                    <cos>
                      <const value="0.5774417528400764" />
                    </cos>
                    <sin>
                      <time />
                    </sin>
                  </sub>
                </div>
              </mul>
            </add>
          </mul>
        </sub>
      </horizontal>
      <vertical>
        <sub>
          <cos>
            <sub>
              <add>
                <add>
                  <time />
                  <segment_id />
                </add>
                <cos>
                  <const value="0.9026762387436846" />
                </cos>
              </add>
              <cos>
                <cos>
                  <sub>
                    <add>
                      <add>
                        <sin>
                          <pi />
                        </sin>
                        <segment_id />
                      </add>
                      <cos>
                        <const value="0.9026762387436846" />
                      </cos>
                    </add>
                    <cos>
                      <cos>
                        <sub>
                          <add>
                            <add>
                              <time />
                              <time />
                            </add>
                            <cos>
                              <const value="0.9026762387436846" />
                            </cos>
                          </add>
                          <cos>
                            <sin>
                              <pi />
                            </sin>
                          </cos>
                        </sub>
                      </cos>
                    </cos>
                  </sub>
                </cos>
              </cos>
            </sub>
          </cos>
          <mul>
            <lrf />
            <mul>
              <lrf />
              <sin>
                <div>
                  <sub>
                    <mul>
                      <pi />
                      <time />
                    </mul>
                    <sin>
                      <lrf />
                    </sin>
                  </sub>
                  <sin>
                    <sin>
                      <add>
                        <mul>
                          <div>
                            <const value="1.9400186994603288" />
                            <adf />
                          </div>
                          <sin>
                            <lrf />
                          </sin>
                        </mul>
                        <sin>
                          <sin>
                            <div>
                              <mul>
                                <div>
                                  <segment_id />
                                  <const value="1.8262988290324806" />
                                </div>
                                <sin>
                                  <pi />
                                </sin>
                              </mul>
                              <sin>
                                <cos>
                                  <segment_id />
                                </cos>
                              </sin>
                            </div>
                          </sin>
                        </sin>
                      </add>
                    </sin>
                  </sin>
                </div>
              </sin>
            </mul>
          </mul>
        </sub>
      </vertical>
    </genome>
  </entry>
</hall_of_fame>
