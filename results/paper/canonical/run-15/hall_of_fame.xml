<?xml version="1.0" encoding="UTF-8"?>
<hall_of_fame version="1" size="10" aggregate="mean">
  <entry stage="2" rank="0" fitness="120" generation="45" index="186" scene="corridor" terrain="rough" map_seed="9599184939234911" trial_seeds="12379044289090895356">
    <genome version="2">
      <lrf orientation="149" range="15" threshold="252" />
      <horizontal>
        <mul>
          <cos>
            <sin>
              <add>
                <sin>
                  <segment_id />
                </sin>
                <time />
              </add>
            </sin>
          </cos>
          <mul>
            <cos>
              <mul>
                <mul>
                  <mul>
                    <lrf />
                    <sin>
                      <sin>
                        <sin>
                          <sub>
                            <sin>
                              <add>
                                <segment_id />
                                <time />
                              </add>
                            </sin>
                            <add>
                              <pi />
                              <segment_id />
                            </add>
                          </sub>
                        </sin>
                      </sin>
                    </sin>
                  </mul>
                  <sin>
                    <const value="0.976739786137232" />
                  </sin>
                </mul>
                <sin>
                  <sin>
                    <const value="0.976739786137232" />
                  </sin>
                </sin>
              </mul>
            </cos>
            <sin>
              <cos>
                <add>
                  <segment_id />
                  <time />
                </add>
              </cos>
            </sin>
          </mul>
        </mul>
      </horizontal>
      <vertical>
        <sub>
          <sub>
            <sin>
              <mul>
                <add>
                  <sub>
                    <sin>
                      <time />
                    </sin>
                    <sin>
                      <lrf />
                    </sin>
                  </sub>
                  <sin>
                    <pi />
                  </sin>
                </add>
                <sin>
                  <lrf />
                </sin>
              </mul>
            </sin>
            <sin>
              <pi />
            </sin>
          </sub>
          <adf />
        </sub>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="1" fitness="118.8427985418024" generation="45" index="2" scene="corridor" terrain="rough" map_seed="9599184939234911" trial_seeds="12379044289090895356">
    <genome version="2">
      <lrf orientation="149" range="72" threshold="164" />
      <horizontal>
        <mul>
          <cos>
            <sin>
              <add>
                <sin>
                  <segment_id />
                </sin>
                <time />
              </add>
            </sin>
          </cos>
          <mul>
            <cos>
              <mul>
                <mul>
                  <mul>
                    <lrf />
                    <sin>
                      <sin>
                        <cos>
                          <add>
                            <segment_id />
                            <time />
                          </add>
                        </cos>
                      </sin>
                    </sin>
                  </mul>
                  <sin>
                    <sin>
                      <sub>
                        <sub>
                          <const value="1.978871424704682" />
                          <time />
                        </sub>
                        <cos>
                          <sub>
                            <const value="1.978871424704682" />
                            <time />
                          </sub>
                        </cos>
                      </sub>
                    </sin>
                  </sin>
                </mul>
                <cos>
                  <add>
                    <segment_id />
                    <time />
                  </add>
                </cos>
              </mul>
            </cos>
            <sin>
              <cos>
                <add>
                  <segment_id />
                  <time />
                </add>
              </cos>
            </sin>
          </mul>
        </mul>
      </horizontal>
      <vertical>
        <sub>
          <sub>
            <sin>
              <mul>
                <mul>
                  <add>
                    <lrf />
                    <add>
                      <sub>
                        <sin>
                          <sin>
                            <time />
                          </sin>
                        </sin>
                        <sin>
                          <lrf />
                        </sin>
                      </sub>
                      <sin>
                        <pi />
                      </sin>
                    </add>
                  </add>
                  <lrf />
                </mul>
                <sin>
                  <segment_id />
                </sin>
              </mul>
            </sin>
            <sin>
              <pi />
            </sin>
          </sub>
          <adf />
        </sub>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="2" fitness="108.89488728981036" generation="45" index="80" scene="corridor" terrain="rough" map_seed="9599184939234911" trial_seeds="12379044289090895356">
    <genome version="2">
      <lrf orientation="149" range="15" threshold="252" />
      <horizontal>
        <mul>
          <cos>
            <sin>
              <sub>
                <mul>
                  <lrf />
                  <segment_id />
                </mul>
                <add>
                  <sin>
                    <segment_id />
                  </sin>
                  <time />
                </add>
              </sub>
            </sin>
          </cos>
          <mul>
            <cos>
              <mul>
                <mul>
                  <mul>
                    <lrf />
                    <sin>
                      <sin>
                        <add>
                          <segment_id />
                          <time />
                        </add>
                      </sin>
                    </sin>
                  </mul>
                  <sin>
                    <sin>
                      <sub>
                        <sub>
                          <const value="1.978871424704682" />
                          <time />
                        </sub>
                        <cos>
                          <mul>
                            <lrf />
                            <segment_id />
                          </mul>
                        </cos>
                      </sub>
                    </sin>
                  </sin>
                </mul>
                <cos>
                  <add>
                    <segment_id />
                    <time />
                  </add>
                </cos>
              </mul>
            </cos>
            <sin>
              <cos>
                <add>
                  <segment_id />
                  <time />
                </add>
              </cos>
            </sin>
          </mul>
        </mul>
      </horizontal>
      <vertical>
        <sub>
          <sub>
            <sin>
              <mul>
                <sub>
                  <sin>
                    <mul>
                      <mul>
                        <add>
                          <lrf />
                          <add>
                            <sub>
                              <sin>
                                <time />
                              </sin>
                              <sin>
                                <time />
                              </sin>
                            </sub>
                            <sin>
                              <pi />
                            </sin>
                          </add>
                        </add>
                        <mul>
                          <pi />
                          <lrf />
                        </mul>
                      </mul>
                      <sin>
                        <segment_id />
                      </sin>
                    </mul>
                  </sin>
                  <mul>
                    <pi />
                    <lrf />
                  </mul>
                </sub>
                <sin>
                  <segment_id />
                </sin>
              </mul>
            </sin>
            <sin>
              <pi />
            </sin>
          </sub>
          <adf />
        </sub>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="3" fitness="107.85889247533366" generation="45" index="51" scene="corridor" terrain="rough" map_seed="9599184939234911" trial_seeds="12379044289090895356">
    <genome version="2">
      <lrf orientation="224" range="15" threshold="252" />
      <horizontal>
        <div>
          <sin>
            <add>
              <segment_id />
              <time />
            </add>
          </sin>
          <add>
            <div>
              <cos>
                <mul>
                  <lrf />
                  <sin>
                    <sin>
                      <mul>
                        <const value="1.2408327672874562" />
                        <sin>
                          <add>
                            <mul>
                              <add>
                                <const value="0.5921806383420773" />
                                <mul>
                                  <lrf />
                                  <segment_id />
                                </mul>
                              </add>
                              <sin>
                                <add>
                                  <segment_id />
                                  <time />
                                </add>
                              </sin>
                            </mul>
                            <time />
                          </add>
                        </sin>
                      </mul>
                    </sin>
                  </sin>
                </mul>
              </cos>
              <cos>
                <mul>
                  <lrf />
                  <cos>
                    <add>
                      <segment_id />
                      <time />
                    </add>
                  </cos>
                </mul>
              </cos>
            </div>
            <sin>
              <sin>
                <sin>
                  <const value="0.976739786137232" />
                </sin>
              </sin>
            </sin>
          </add>
        </div>
      </horizontal>
      <vertical>
        <sub>
          <sub>
            <sin>
              <sin>
                <lrf />
              </sin>
            </sin>
            <sin>
              <lrf />
            </sin>
          </sub>
          <adf />
        </sub>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="4" fitness="107.13412599631344" generation="44" index="184" scene="corridor" terrain="rough" map_seed="6899280422173251696" trial_seeds="949542658239860118">
    <genome version="2">
      <lrf orientation="149" range="15" threshold="252" />
      <horizontal>
        <mul>
          <cos>
            <sin>
              <add>
                <sin>
                  <segment_id />
                </sin>
                <time />
              </add>
            </sin>
          </cos>
          <mul>
            <cos>
              <mul>
                <mul>
                  <mul>
                    <lrf />
                    <sin>
                      <sin>
                        <sin>
                          <sub>
                            <sin>
                              <add>
                                <segment_id />
                                <time />
                              </add>
                            </sin>
                            <add>
                              <pi />
                              <segment_id />
                            </add>
                          </sub>
                        </sin>
                      </sin>
                    </sin>
                  </mul>
                  <sin>
                    <sin>
                      <sub>
                        <sub>
                          <const value="1.978871424704682" />
                          <time />
                        </sub>
                        <cos>
                          <sub>
                            <const value="1.978871424704682" />
                            <time />
                          </sub>
                        </cos>
                      </sub>
                    </sin>
                  </sin>
                </mul>
                <sin>
                  <sin>
                    <const value="0.976739786137232" />
                  </sin>
                </sin>
              </mul>
            </cos>
            <sin>
              <cos>
                <add>
                  <segment_id />
                  <time />
                </add>
              </cos>
            </sin>
          </mul>
        </mul>
      </horizontal>
      <vertical>
        <sub>
          <sub>
            <sin>
              <mul>
                <sin>
                  <pi />
                </sin>
                <sin>
                  <segment_id />
                </sin>
              </mul>
            </sin>
            <sin>
              <pi />
            </sin>
          </sub>
          <adf />
        </sub>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="5" fitness="103.11826374730201" generation="40" index="93" scene="corridor" terrain="rough" map_seed="6023403670510731443" trial_seeds="9325376577675953900">
    <genome version="2">
      <lrf orientation="149" range="158" threshold="164" />
      <horizontal>
        <mul>
          <sub>
            <add>
              <pi />
              <time />
            </add>
            <add>
              <pi />
              <segment_id />
            </add>
          </sub>
          <mul>
            <cos>
              <sin>
                <segment_id />
              </sin>
            </cos>
            <sin>
              <add>
                <segment_id />
                <time />
              </add>
            </sin>
          </mul>
        </mul>
      </horizontal>
      <vertical>
        <sub>
          <sub>
            <sin>
              <mul>
                <sub>
                  <sin>
                    <time />
                  </sin>
                  <adf />
                </sub>
                <mul>
                  <pi />
                  <lrf />
                </mul>
              </mul>
            </sin>
            <sin>
              <pi />
            </sin>
          </sub>
          <adf />
        </sub>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="6" fitness="102.98555377125909" generation="40" index="78" scene="corridor" terrain="rough" map_seed="6023403670510731443" trial_seeds="9325376577675953900">
    <genome version="2">
      <lrf orientation="149" range="15" threshold="164" />
      <horizontal>
        <mul>
          <cos>
            <sin>
              <sub>
                <mul>
                  <lrf />
                  <segment_id />
                </mul>
                <add>
                  <sin>
                    <segment_id />
                  </sin>
                  <time />
                </add>
              </sub>
            </sin>
          </cos>
          <mul>
            <cos>
              <mul>
                <mul>
                  <mul>
                    <lrf />
                    <sin>
                      <sin>
                        <add>
                          <segment_id />
                          <time />
                        </add>
                      </sin>
                    </sin>
                  </mul>
                  <sin>
                    <sin>
                      <sub>
                        <sub>
                          <const value="1.978871424704682" />
                          <time />
                        </sub>
                        <cos>
                          <mul>
                            <lrf />
                            <segment_id />
                          </mul>
                        </cos>
                      </sub>
                    </sin>
                  </sin>
                </mul>
                <cos>
                  <add>
                    <segment_id />
                    <time />
                  </add>
                </cos>
              </mul>
            </cos>
            <sin>
              <cos>
                <add>
                  <segment_id />
                  <time />
                </add>
              </cos>
            </sin>
          </mul>
        </mul>
      </horizontal>
      <vertical>
        <sub>
          <sub>
            <sin>
              <mul>
                <mul>
                  <add>
                    <lrf />
                    <add>
                      <sin>
                        <mul>
                          <sub>
                            <sin>
                              <mul>
                                <sub>
                                  <sin>
                                    <time />
                                  </sin>
                                  <time />
                                </sub>
                                <sin>
                                  <segment_id />
                                </sin>
                              </mul>
                            </sin>
                            <sin>
                              <pi />
                            </sin>
                          </sub>
                          <mul>
                            <pi />
                            <lrf />
                          </mul>
                        </mul>
                      </sin>
                      <sin>
                        <pi />
                      </sin>
                    </add>
                  </add>
                  <add>
                    <sin>
                      <sin>
                        <time />
                      </sin>
                    </sin>
                    <add>
                      <cos>
                        <time />
                      </cos>
                      <sin>
                        <pi />
                      </sin>
                    </add>
                  </add>
                </mul>
                <sin>
                  <segment_id />
                </sin>
              </mul>
            </sin>
            <sin>
              <pi />
            </sin>
          </sub>
          <adf />
        </sub>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="7" fitness="101.79380571923525" generation="30" index="0" scene="corridor" terrain="rough" map_seed="3359300872536733329" trial_seeds="316889282312219894">
    <genome version="2">
      <lrf orientation="201" range="15" threshold="164" />
      <horizontal>
        <sin>
          <mul>
            <const value="1.2408327672874562" />
            <sin>
              <add>
                <segment_id />
                <time />
              </add>
            </sin>
          </mul>
        </sin>
      </horizontal>
      <vertical>
        <sub>
          <mul>
            <add>
              <lrf />
              <add>
                <cos>
                  <time />
                </cos>
                <sin>
                  <mul>
                    <add>
                      <time />
                      <lrf />
                    </add>
                    <sin>
                      <time />
                    </sin>
                  </mul>
                </sin>
              </add>
            </add>
            <lrf />
          </mul>
          <adf />
        </sub>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="8" fitness="101.45815532412914" generation="39" index="35" scene="corridor" terrain="rough" map_seed="2112030567828190671" trial_seeds="7456800651235419449">
    <genome version="2">
      <lrf orientation="84" range="158" threshold="252" />
      <horizontal>
        <div>
          <sin>
            <add>
              <segment_id />
              <time />
            </add>
          </sin>
          <add>
            <div>
              <cos>
                <mul>
                  <lrf />
                  <sin>
                    <sin>
                      <sin>
                        <add>
                          <segment_id />
                          <time />
                        </add>
                      </sin>
                    </sin>
                  </sin>
                </mul>
              </cos>
              <cos>
                <mul>
                  <cos>
                    <sub>
                      <pi />
                      <lrf />
                    </sub>
                  </cos>
                  <cos>
                    <add>
                      <segment_id />
                      <time />
                    </add>
                  </cos>
                </mul>
              </cos>
            </div>
            <sin>
              <sin>
                <sin>
                  <const value="0.976739786137232" />
                </sin>
              </sin>
            </sin>
          </add>
        </div>
      </horizontal>
      <vertical>
        <sub>
          <sub>
            <sub>
              <sin>
                <lrf />
              </sin>
              <sin>
                <lrf />
              </sin>
            </sub>
            <sin>
              <lrf />
            </sin>
          </sub>
          <adf />
        </sub>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="9" fitness="101.16028747346594" generation="39" index="109" scene="corridor" terrain="rough" map_seed="2112030567828190671" trial_seeds="7456800651235419449">
    <genome version="2">
      <lrf orientation="149" range="158" threshold="164" />
      <horizontal>
        <mul>
          <sub>
            <add>
              <pi />
              <time />
            </add>
            <add>
              <pi />
              <segment_id />
            </add>
          </sub>
          <mul>
            <cos>
              <sin>
                <segment_id />
              </sin>
            </cos>
            <sin>
              <add>
                <segment_id />
                <time />
              </add>
            </sin>
          </mul>
        </mul>
      </horizontal>
      <vertical>
        <sub>
          <sub>
            <pi />
            <sin>
              <pi />
            </sin>
          </sub>
          <adf />
        </sub>
      </vertical>
    </genome>
  </entry>
</hall_of_fame>
