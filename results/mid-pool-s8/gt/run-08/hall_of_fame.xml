<?xml version="1.0" encoding="UTF-8"?>
<hall_of_fame version="1" size="10" aggregate="mean">
  <entry stage="2" rank="0" fitness="88.71769614629156" generation="10" index="18" scene="corridor" terrain="rough" map_seed="4505754594127602698" trial_seeds="7351180426827638843">
    <genome version="2">
      <lrf orientation="207" range="203" threshold="196" />
      <horizontal>
        <add>
          <div>
            <sin>
              <time />
            </sin>
            <sub>
              <sin>
                <sin>
                  <const value="0.6571425456583861" />
                </sin>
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
            <mul>
              <add>
                <cos>
                  <const value="1.335767414594849" />
                </cos>
                <div>
                  <cos>
                    <cos>
                      <pi />
                    </cos>
                  </cos>
                  <mul>
                    <cos>
                      <lrf />
                    </cos>
                    <sin>
                      <pi />
                    </sin>
                  </mul>
                </div>
              </add>
              <sub>
                <cos>
                  <segment_id />
                </cos>
                <mul>
                  <cos>
                    <cos>
                      <lrf />
                    </cos>
                  </cos>
                  <add>
                    <cos>
                      <lrf />
                    </cos>
                    <sin>
                      <time />
                    </sin>
                  </add>
                </mul>
              </sub>
            </mul>
          </mul>
        </add>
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
                <sin>
                  <mul>
                    <sin>
                      <div>
                        <div>
                          <mul>
                            <lrf />
                            <pi />
                          </mul>
                          <sin>
                            <lrf />
                          </sin>
                        </div>
                        <sin>
                          <sin>
                            <div>
                              <div>
                                <div>
                                  <const value="0.9373590018045683" />
                                  <segment_id />
                                </div>
                                <sin>
                                  <adf />
                                </sin>
                              </div>
                              <sin>
                                <cos>
                                  <lrf />
                                </cos>
                              </sin>
                            </div>
                          </sin>
                        </sin>
                      </div>
                    </sin>
                    <sin>
                      <sin>
                        <mul>
                          <mul>
                            <sub>
                              <adf />
                              <const value="0.053552248538048186" />
                            </sub>
                            <sin>
                              <segment_id />
                            </sin>
                          </mul>
                          <sin>
                            <mul>
                              <lrf />
                              <const value="1.1969795877438327" />
                            </mul>
                          </sin>
                        </mul>
                      </sin>
                    </sin>
                  </mul>
                </sin>
              </cos>
            </sub>
          </cos>
          <mul>
            <lrf />
            <sub>
              <div>
                <segment_id />
                <time />
              </div>
              <sin>
                <add>
                  <sub>
                    <sub>
                      <pi />
                      <const value="1.5154714308457857" />
                    </sub>
                    <sin>
                      <segment_id />
                    </sin>
                  </sub>
                  <sin>
                    <sin>
                      <mul>
                        <sin>
                          <div>
                            <div>
                              <mul>
                                <lrf />
                                <pi />
                              </mul>
                              <sin>
                                <lrf />
                              </sin>
                            </div>
                            <sin>
                              <sin>
                                <div>
                                  <add>
                                    <time />
                                    <time />
                                  </add>
                                  <sin>
                                    <cos>
                                      <lrf />
                                    </cos>
                                  </sin>
                                </div>
                              </sin>
                            </sin>
                          </div>
                        </sin>
                        <sin>
                          <sin>
                            <mul>
                              <mul>
                                <sub>
                                  <adf />
                                  <const value="0.053552248538048186" />
                                </sub>
                                <sin>
                                  <segment_id />
                                </sin>
                              </mul>
                              <sin>
                                <mul>
                                  <lrf />
                                  <const value="1.1969795877438327" />
                                </mul>
                              </sin>
                            </mul>
                          </sin>
                        </sin>
                      </mul>
                    </sin>
                  </sin>
                </add>
              </sin>
            </sub>
          </mul>
        </sub>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="1" fitness="86.49505106824223" generation="8" index="5" scene="corridor" terrain="rough" map_seed="234059772096588282" trial_seeds="16184887571429203987">
    <genome version="2">
      <lrf orientation="207" range="82" threshold="55" />
      <horizontal>
        <add>
          <div>
            <sin>
              <time />
            </sin>
            <sub>
              <sin>
                <sin>
                  <const value="0.6571425456583861" />
                </sin>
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
            <mul>
              <add>
                <cos>
                  <const value="1.335767414594849" />
                </cos>
                <div>
                  <cos>
                    <cos>
                      <pi />
                    </cos>
                  </cos>
                  <mul>
                    <cos>
                      <lrf />
                    </cos>
                    <sin>
                      <pi />
                    </sin>
                  </mul>
                </div>
              </add>
              <sub>
                <cos>
                  <segment_id />
                </cos>
                <mul>
                  <cos>
                    <cos>
                      <lrf />
                    </cos>
                  </cos>
                  <add>
                    <cos>
                      <lrf />
                    </cos>
                    <sin>
                      <time />
                    </sin>
                  </add>
                </mul>
              </sub>
            </mul>
          </mul>
        </add>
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
                            <sub>
                              <segment_id />
                              <time />
                            </sub>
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
            <sub>
              <div>
                <segment_id />
                <time />
              </div>
              <sin>
                <add>
                  <sub>
                    <sub>
                      <pi />
                      <const value="1.5154714308457857" />
                    </sub>
                    <sin>
                      <segment_id />
                    </sin>
                  </sub>
                  <sin>
                    <sin>
                      <mul>
                        <sin>
                          <div>
                            <div>
                              <mul>
                                <lrf />
                                <pi />
                              </mul>
                              <sin>
                                <lrf />
                              </sin>
                            </div>
                            <sin>
                              <sin>
                                <div>
                                  <div>
                                    <div>
                                      <const value="0.9373590018045683" />
                                      <segment_id />
                                    </div>
                                    <sin>
                                      <adf />
                                    </sin>
                                  </div>
                                  <sin>
                                    <cos>
                                      <lrf />
                                    </cos>
                                  </sin>
                                </div>
                              </sin>
                            </sin>
                          </div>
                        </sin>
                        <sin>
                          <sin>
                            <mul>
                              <mul>
                                <sub>
                                  <adf />
                                  <const value="0.053552248538048186" />
                                </sub>
                                <sin>
                                  <segment_id />
                                </sin>
                              </mul>
                              <sin>
                                <mul>
                                  <lrf />
                                  <const value="1.1969795877438327" />
                                </mul>
                              </sin>
                            </mul>
                          </sin>
                        </sin>
                      </mul>
                    </sin>
                  </sin>
                </add>
              </sin>
            </sub>
          </mul>
        </sub>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="2" fitness="85.20979723336049" generation="13" index="29" scene="corridor" terrain="rough" map_seed="5891901511440201591" trial_seeds="7516468842137689162">
    <genome version="2">
      <lrf orientation="166" range="82" threshold="55" />
      <horizontal>
        <add>
          <div>
            <sin>
              <time />
            </sin>
            <sub>
              <sin>
                <div>
                  <sin>
                    <const value="0.6571425456583861" />
                  </sin>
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
            <add>
              <cos>
                <segment_id />
              </cos>
              <add>
                <cos>
                  <const value="0.36703371933310014" />
                </cos>
                <div>
                  <cos>
                    <sub>
                      <cos>
                        <pi />
                      </cos>
                      <sin>
                        <add>
                          <cos>
                            <cos>
                              <pi />
                            </cos>
                          </cos>
                          <mul>
                            <cos>
                              <const value="0.03059052145197838" />
                            </cos>
                            <sin>
                              <pi />
                            </sin>
                          </mul>
                        </add>
                      </sin>
                    </sub>
                  </cos>
                  <cos>
                    <const value="1.598750241797609" />
                  </cos>
                </div>
              </add>
            </add>
          </mul>
        </add>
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
              <const value="0.9026762387436846" />
            </sub>
          </cos>
          <mul>
            <lrf />
            <mul>
              <adf />
              <sin>
                <add>
                  <mul>
                    <div>
                      <lrf />
                      <const value="0.3676022381705397" />
                    </div>
                    <sin>
                      <pi />
                    </sin>
                  </mul>
                  <sin>
                    <sin>
                      <div>
                        <div>
                          <mul>
                            <lrf />
                            <pi />
                          </mul>
                          <sin>
                            <lrf />
                          </sin>
                        </div>
                        <sin>
                          <sin>
                            <div>
                              <div>
                                <sin>
                                  <sin>
                                    <mul>
                                      <sin>
                                        <div>
                                          <div>
                                            <mul>
                                              <lrf />
                                              <pi />
                                            </mul>
                                            <sin>
                                              <lrf />
                                            </sin>
                                          </div>
                                          <sin>
                                            <sin>
                                              <div>
                                                <div>
                                                  <div>
                                                    <const value="0.9373590018045683" />
                                                    <segment_id />
                                                  </div>
                                                  <sin>
                                                    <adf />
                                                  </sin>
                                                </div>
                                                <sin>
                                                  <cos>
                                                    <lrf />
                                                  </cos>
                                                </sin>
                                              </div>
                                            </sin>
                                          </sin>
                                        </div>
                                      </sin>
                                      <sin>
                                        <sin>
                                          <mul>
                                            <mul>
                                              <sub>
                                                <adf />
                                                <const value="0.053552248538048186" />
                                              </sub>
                                              <sin>
                                                <segment_id />
                                              </sin>
                                            </mul>
                                            <sin>
                                              <mul>
                                                <lrf />
                                                <const value="1.1969795877438327" />
                                              </mul>
                                            </sin>
                                          </mul>
                                        </sin>
                                      </sin>
                                    </mul>
                                  </sin>
                                </sin>
                                <sin>
                                  <adf />
                                </sin>
                              </div>
                              <sin>
                                <cos>
                                  <lrf />
                                </cos>
                              </sin>
                            </div>
                          </sin>
                        </sin>
                      </div>
                    </sin>
                  </sin>
                </add>
              </sin>
            </mul>
          </mul>
        </sub>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="3" fitness="84.1265467896824" generation="1" index="24" scene="corridor" terrain="rough" map_seed="4946623859080937866" trial_seeds="12066985494330176377">
    <genome version="2">
      <lrf orientation="89" range="10" threshold="56" />
      <horizontal>
        <div>
          <sin>
            <time />
          </sin>
          <sub>
            <sin>
              <sin>
                <segment_id />
              </sin>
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
      </horizontal>
      <vertical>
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
                  <sin>
                    <mul>
                      <lrf />
                      <const value="1.7317684379384501" />
                    </mul>
                  </sin>
                </sub>
              </cos>
            </cos>
          </sub>
        </cos>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="4" fitness="83.30208763159602" generation="18" index="34" scene="corridor" terrain="rough" map_seed="1522133070940258036" trial_seeds="6035623443107415269">
    <genome version="2">
      <lrf orientation="166" range="82" threshold="55" />
      <horizontal>
        <add>
          <div>
            <sin>
              <time />
            </sin>
            <sub>
              <sin>
                <div>
                  <sin>
                    <const value="0.6571425456583861" />
                  </sin>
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
            <add>
              <cos>
                <segment_id />
              </cos>
              <add>
                <cos>
                  <const value="0.36703371933310014" />
                </cos>
                <div>
                  <cos>
                    <sub>
                      <cos>
                        <pi />
                      </cos>
                      <sin>
                        <add>
                          <cos>
                            <cos>
                              <pi />
                            </cos>
                          </cos>
                          <mul>
                            <cos>
                              <const value="0.03059052145197838" />
                            </cos>
                            <sin>
                              <pi />
                            </sin>
                          </mul>
                        </add>
                      </sin>
                    </sub>
                  </cos>
                  <cos>
                    <const value="1.598750241797609" />
                  </cos>
                </div>
              </add>
            </add>
          </mul>
        </add>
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
                    <add>
                      <add>
                        <time />
                        <time />
                      </add>
                      <cos>
                        <const value="0.9026762387436846" />
                      </cos>
                    </add>
                  </sub>
                </cos>
              </cos>
            </sub>
          </cos>
          <mul>
            <lrf />
            <mul>
              <adf />
              <sin>
                <add>
                  <mul>
                    <div>
                      <lrf />
                      <const value="0.3676022381705397" />
                    </div>
                    <sin>
                      <pi />
                    </sin>
                  </mul>
                  <sin>
                    <sin>
                      <div>
                        <div>
                          <mul>
                            <lrf />
                            <pi />
                          </mul>
                          <sin>
                            <lrf />
                          </sin>
                        </div>
                        <sin>
                          <sin>
                            <div>
                              <div>
                                <sin>
                                  <sin>
                                    <mul>
                                      <sin>
                                        <div>
                                          <sub>
                                            <segment_id />
                                            <time />
                                          </sub>
                                          <sin>
                                            <sin>
                                              <div>
                                                <div>
                                                  <div>
                                                    <const value="0.9373590018045683" />
                                                    <segment_id />
                                                  </div>
                                                  <sin>
                                                    <adf />
                                                  </sin>
                                                </div>
                                                <sin>
                                                  <cos>
                                                    <lrf />
                                                  </cos>
                                                </sin>
                                              </div>
                                            </sin>
                                          </sin>
                                        </div>
                                      </sin>
                                      <sin>
                                        <sin>
                                          <mul>
                                            <mul>
                                              <sub>
                                                <adf />
                                                <const value="0.053552248538048186" />
                                              </sub>
                                              <sin>
                                                <segment_id />
                                              </sin>
                                            </mul>
                                            <sin>
                                              <mul>
                                                <lrf />
                                                <const value="1.1969795877438327" />
                                              </mul>
                                            </sin>
                                          </mul>
                                        </sin>
                                      </sin>
                                    </mul>
                                  </sin>
                                </sin>
                                <sin>
                                  <adf />
                                </sin>
                              </div>
                              <sin>
                                <cos>
                                  <lrf />
                                </cos>
                              </sin>
                            </div>
                          </sin>
                        </sin>
                      </div>
                    </sin>
                  </sin>
                </add>
              </sin>
            </mul>
          </mul>
        </sub>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="5" fitness="82.48016046303484" generation="12" index="13" scene="corridor" terrain="rough" map_seed="6497335401951858439" trial_seeds="15993302924005229505">
    <genome version="2">
      <lrf orientation="207" range="203" threshold="196" />
      <horizontal>
        <add>
          <div>
            <sin>
              <time />
            </sin>
            <sub>
              <sin>
                <sin>
                  <const value="0.6571425456583861" />
                </sin>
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
            <mul>
              <add>
                <cos>
                  <const value="1.335767414594849" />
                </cos>
                <div>
                  <cos>
                    <cos>
                      <pi />
                    </cos>
                  </cos>
                  <mul>
                    <cos>
                      <lrf />
                    </cos>
                    <sin>
                      <pi />
                    </sin>
                  </mul>
                </div>
              </add>
              <sub>
                <cos>
                  <segment_id />
                </cos>
                <mul>
                  <cos>
                    <const value="0.5545266819155614" />
                  </cos>
                  <add>
                    <cos>
                      <lrf />
                    </cos>
                    <sin>
                      <time />
                    </sin>
                  </add>
                </mul>
              </sub>
            </mul>
          </mul>
        </add>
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
                        <time />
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
                            <sub>
                              <segment_id />
                              <time />
                            </sub>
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
            <sub>
              <div>
                <segment_id />
                <time />
              </div>
              <sin>
                <add>
                  <sub>
                    <sub>
                      <pi />
                      <const value="1.5154714308457857" />
                    </sub>
                    <mul>
                      <sin>
                        <div>
                          <div>
                            <mul>
                              <lrf />
                              <pi />
                            </mul>
                            <sin>
                              <lrf />
                            </sin>
                          </div>
                          <sin>
                            <sin>
                              <div>
                                <div>
                                  <div>
                                    <const value="0.9373590018045683" />
                                    <segment_id />
                                  </div>
                                  <sin>
                                    <adf />
                                  </sin>
                                </div>
                                <sin>
                                  <cos>
                                    <lrf />
                                  </cos>
                                </sin>
                              </div>
                            </sin>
                          </sin>
                        </div>
                      </sin>
                      <sin>
                        <sin>
                          <mul>
                            <mul>
                              <sub>
                                <adf />
                                <const value="0.053552248538048186" />
                              </sub>
                              <sin>
                                <segment_id />
                              </sin>
                            </mul>
                            <sin>
                              <mul>
                                <lrf />
                                <const value="1.1969795877438327" />
                              </mul>
                            </sin>
                          </mul>
                        </sin>
                      </sin>
                    </mul>
                  </sub>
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
                </add>
              </sin>
            </sub>
          </mul>
        </sub>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="6" fitness="81.59157260768723" generation="12" index="47" scene="corridor" terrain="rough" map_seed="6497335401951858439" trial_seeds="15993302924005229505">
    <genome version="2">
      <lrf orientation="166" range="82" threshold="55" />
      <horizontal>
        <add>
          <div>
            <sin>
              <time />
            </sin>
            <sub>
              <sin>
                <div>
                  <sin>
                    <const value="0.6571425456583861" />
                  </sin>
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
            <add>
              <cos>
                <segment_id />
              </cos>
              <add>
                <cos>
                  <const value="0.36703371933310014" />
                </cos>
                <div>
                  <cos>
                    <sub>
                      <cos>
                        <pi />
                      </cos>
                      <sin>
                        <add>
                          <cos>
                            <cos>
                              <pi />
                            </cos>
                          </cos>
                          <mul>
                            <cos>
                              <const value="0.03059052145197838" />
                            </cos>
                            <sin>
                              <pi />
                            </sin>
                          </mul>
                        </add>
                      </sin>
                    </sub>
                  </cos>
                  <cos>
                    <const value="1.598750241797609" />
                  </cos>
                </div>
              </add>
            </add>
          </mul>
        </add>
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
              <adf />
              <sin>
                <add>
                  <mul>
                    <div>
                      <lrf />
                      <const value="0.3676022381705397" />
                    </div>
                    <sin>
                      <pi />
                    </sin>
                  </mul>
                  <sin>
                    <sin>
                      <div>
                        <div>
                          <mul>
                            <lrf />
                            <pi />
                          </mul>
                          <sin>
                            <lrf />
                          </sin>
                        </div>
                        <sin>
                          <sin>
                            <div>
                              <div>
                                <sub>
                                  <adf />
                                  <pi />
                                </sub>
                                <sin>
                                  <adf />
                                </sin>
                              </div>
                              <sin>
                                <cos>
                                  <lrf />
                                </cos>
                              </sin>
                            </div>
                          </sin>
                        </sin>
                      </div>
                    </sin>
                  </sin>
                </add>
              </sin>
            </mul>
          </mul>
        </sub>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="7" fitness="80.82146412250447" generation="10" index="44" scene="corridor" terrain="rough" map_seed="4505754594127602698" trial_seeds="7351180426827638843">
    <genome version="2">
      <lrf orientation="207" range="203" threshold="196" />
      <horizontal>
        <add>
          <div>
            <sin>
              <time />
            </sin>
            <sub>
              <sin>
                <sin>
                  <const value="0.6571425456583861" />
                </sin>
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
            <mul>
              <add>
                <cos>
                  <const value="1.335767414594849" />
                </cos>
                <div>
                  <cos>
                    <cos>
                      <pi />
                    </cos>
                  </cos>
                  <mul>
                    <cos>
                      <lrf />
                    </cos>
                    <mul>
                      <lrf />
                      <add>
                        <time />
                        <sub>
                          <cos>
                            <pi />
                          </cos>
                          <sin>
                            <time />
                          </sin>
                        </sub>
                      </add>
                    </mul>
                  </mul>
                </div>
              </add>
              <sub>
                <cos>
                  <segment_id />
                </cos>
                <mul>
                  <cos>
                    <cos>
                      <lrf />
                    </cos>
                  </cos>
                  <add>
                    <cos>
                      <lrf />
                    </cos>
                    <sin>
                      <time />
                    </sin>
                  </add>
                </mul>
              </sub>
            </mul>
          </mul>
        </add>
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
                            <sub>
                              <segment_id />
                              <time />
                            </sub>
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
            <sub>
              <div>
                <segment_id />
                <time />
              </div>
              <sin>
                <add>
                  <sub>
                    <sub>
                      <pi />
                      <const value="1.5154714308457857" />
                    </sub>
                    <sin>
                      <segment_id />
                    </sin>
                  </sub>
                  <sin>
                    <sin>
                      <mul>
                        <sin>
                          <div>
                            <div>
                              <mul>
                                <lrf />
                                <pi />
                              </mul>
                              <sin>
                                <lrf />
                              </sin>
                            </div>
                            <sin>
                              <sin>
                                <div>
                                  <add>
                                    <time />
                                    <time />
                                  </add>
                                  <sin>
                                    <cos>
                                      <lrf />
                                    </cos>
                                  </sin>
                                </div>
                              </sin>
                            </sin>
                          </div>
                        </sin>
                        <sin>
                          <sin>
                            <mul>
                              <mul>
                                <sub>
                                  <adf />
                                  <const value="0.053552248538048186" />
                                </sub>
                                <sin>
                                  <segment_id />
                                </sin>
                              </mul>
                              <sin>
                                <mul>
                                  <lrf />
                                  <const value="1.1969795877438327" />
                                </mul>
                              </sin>
                            </mul>
                          </sin>
                        </sin>
                      </mul>
                    </sin>
                  </sin>
                </add>
              </sin>
            </sub>
          </mul>
        </sub>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="8" fitness="80.78094884139342" generation="17" index="19" scene="corridor" terrain="rough" map_seed="6490794030952317552" trial_seeds="17063889374556594728">
    <genome version="2">
      <lrf orientation="207" range="203" threshold="196" />
      <horizontal>
        <add>
          <div>
            <sin>
              <time />
            </sin>
            <sub>
              <sin>
                <sin>
                  <const value="0.6571425456583861" />
                </sin>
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
            <mul>
              <add>
                <cos>
                  <const value="1.335767414594849" />
                </cos>
                <div>
                  <cos>
                    <cos>
                      <pi />
                    </cos>
                  </cos>
                  <mul>
                    <cos>
                      <lrf />
                    </cos>
                    <sin>
                      <pi />
                    </sin>
                  </mul>
                </div>
              </add>
              <sub>
                <cos>
                  <segment_id />
                </cos>
                <mul>
                  <lrf />
                  <add>
                    <cos>
                      <segment_id />
                    </cos>
                    <add>
                      <cos>
                        <const value="0.36703371933310014" />
                      </cos>
                      <div>
                        <cos>
                          <sub>
                            <cos>
                              <pi />
                            </cos>
                            <sin>
                              <time />
                            </sin>
                          </sub>
                        </cos>
                        <cos>
                          <const value="1.598750241797609" />
                        </cos>
                      </div>
                    </add>
                  </add>
                </mul>
              </sub>
            </mul>
          </mul>
        </add>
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
                            <sub>
                              <segment_id />
                              <time />
                            </sub>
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
            <sub>
              <div>
                <segment_id />
                <time />
              </div>
              <sin>
                <add>
                  <sub>
                    <sub>
                      <pi />
                      <const value="1.5154714308457857" />
                    </sub>
                    <mul>
                      <sin>
                        <div>
                          <div>
                            <mul>
                              <lrf />
                              <pi />
                            </mul>
                            <sin>
                              <lrf />
                            </sin>
                          </div>
                          <sin>
                            <sin>
                              <div>
                                <div>
                                  <div>
                                    <const value="0.9373590018045683" />
                                    <segment_id />
                                  </div>
                                  <sin>
                                    <adf />
                                  </sin>
                                </div>
                                <sin>
                                  <cos>
                                    <lrf />
                                  </cos>
                                </sin>
                              </div>
                            </sin>
                          </sin>
                        </div>
                      </sin>
                      <sin>
                        <sin>
                          <mul>
                            <mul>
                              <sub>
                                <adf />
                                <const value="0.053552248538048186" />
                              </sub>
                              <sin>
                                <segment_id />
                              </sin>
                            </mul>
                            <sin>
                              <mul>
                                <lrf />
                                <const value="1.1969795877438327" />
                              </mul>
                            </sin>
                          </mul>
                        </sin>
                      </sin>
                    </mul>
                  </sub>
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
                </add>
              </sin>
            </sub>
          </mul>
        </sub>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="9" fitness="79.6598658607265" generation="18" index="14" scene="corridor" terrain="rough" map_seed="1522133070940258036" trial_seeds="6035623443107415269">
    <genome version="2">
      <lrf orientation="166" range="82" threshold="55" />
      <horizontal>
        <add>
          <div>
            <sin>
              <time />
            </sin>
            <sub>
              <sin>
                <div>
                  <sin>
                    <const value="0.6571425456583861" />
                  </sin>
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
            <add>
              <cos>
                <segment_id />
              </cos>
              <add>
                <cos>
                  <const value="0.36703371933310014" />
                </cos>
                <div>
                  <cos>
                    <sub>
                      <cos>
                        <pi />
                      </cos>
                      <sin>
                        <add>
                          <cos>
                            <cos>
                              <pi />
                            </cos>
                          </cos>
                          <mul>
                            <cos>
                              <const value="0.03059052145197838" />
                            </cos>
                            <sin>
                              <pi />
                            </sin>
                          </mul>
                        </add>
                      </sin>
                    </sub>
                  </cos>
                  <cos>
                    <const value="1.598750241797609" />
                  </cos>
                </div>
              </add>
            </add>
          </mul>
        </add>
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
                            <sin>
                              <mul>
                                <lrf />
                                <const value="1.1969795877438327" />
                              </mul>
                            </sin>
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
              <adf />
              <sin>
                <add>
                  <mul>
                    <div>
                      <lrf />
                      <const value="0.3676022381705397" />
                    </div>
                    <sin>
                      <pi />
                    </sin>
                  </mul>
                  <sin>
                    <sin>
                      <div>
                        <div>
                          <mul>
                            <lrf />
                            <pi />
                          </mul>
                          <sin>
                            <lrf />
                          </sin>
                        </div>
                        <sin>
                          <sin>
                            <div>
                              <div>
                                <sin>
                                  <sin>
                                    <mul>
                                      <sin>
                                        <div>
                                          <sub>
                                            <segment_id />
                                            <time />
                                          </sub>
                                          <sin>
                                            <sin>
                                              <div>
                                                <div>
                                                  <div>
                                                    <const value="0.9373590018045683" />
                                                    <segment_id />
                                                  </div>
                                                  <sin>
                                                    <adf />
                                                  </sin>
                                                </div>
                                                <sin>
                                                  <cos>
                                                    <lrf />
                                                  </cos>
                                                </sin>
                                              </div>
                                            </sin>
                                          </sin>
                                        </div>
                                      </sin>
                                      <sin>
                                        <sin>
                                          <mul>
                                            <mul>
                                              <sub>
                                                <adf />
                                                <const value="0.053552248538048186" />
                                              </sub>
                                              <sin>
                                                <segment_id />
                                              </sin>
                                            </mul>
                                            <sin>
                                              <mul>
                                                <lrf />
                                                <const value="1.1969795877438327" />
                                              </mul>
                                            </sin>
                                          </mul>
                                        </sin>
                                      </sin>
                                    </mul>
                                  </sin>
                                </sin>
                                <sin>
                                  <adf />
                                </sin>
                              </div>
                              <sin>
                                <cos>
                                  <lrf />
                                </cos>
                              </sin>
                            </div>
                          </sin>
                        </sin>
                      </div>
                    </sin>
                  </sin>
                </add>
              </sin>
            </mul>
          </mul>
        </sub>
      </vertical>
    </genome>
  </entry>
</hall_of_fame>
