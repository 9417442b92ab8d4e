<?xml version="1.0" encoding="UTF-8"?>
<hall_of_fame version="1" size="10" aggregate="mean">
  <entry stage="2" rank="0" fitness="70.69888627125172" generation="0" index="0" scene="corridor" terrain="smooth" map_seed="1" trial_seeds="10217505499919434068">
    <genome version="2">
      <lrf orientation="114" range="84" threshold="242" />
      <horizontal>
        <add>
          <sin>
            <sub>
              <time />
              <const value="1.5290495967184947" />
            </sub>
          </sin>
          <mul>
            <sub>
              <mul>
                <add>
                  <mul>
                    <time />
                    <cos>
                      <const value="0.3642556015385612" />
                    </cos>
                  </mul>
                  <sub>
                    <div>
                      <sub>
                        <time />
                        <const value="1.5290495967184947" />
                      </sub>
                      <time />
                    </div>
                    <add>
                      <mul>
                        <add>
                          <mul>
                            <time />
                            <cos>
                              <const value="0.3642556015385612" />
                            </cos>
                          </mul>
                          <sub>
                            <div>
                              <sub>
                                <const value="0.9491357557270206" />
                                <segment_id />
                              </sub>
                              <time />
                            </div>
                            <add>
                              <mul>
                                <add>
                                  <pi />
                                  <pi />
                                </add>
                                <sub>
                                  <segment_id />
                                  <time />
                                </sub>
                              </mul>
                              <mul>
                                <sub>
                                  <segment_id />
                                  <time />
                                </sub>
                                <div>
                                  <div>
                                    <pi />
                                    <pi />
                                  </div>
                                  <sin>
                                    <const value="0.387029351809961" />
                                  </sin>
                                </div>
                              </mul>
                            </add>
                          </sub>
                        </add>
                        <sub>
                          <segment_id />
                          <time />
                        </sub>
                      </mul>
                      <add>
                        <add>
                          <sin>
                            <sin>
                              <mul>
                                <div>
                                  <pi />
                                  <pi />
                                </div>
                                <add>
                                  <segment_id />
                                  <time />
                                </add>
                              </mul>
                            </sin>
                          </sin>
                          <sin>
                            <const value="1.3711158796280285" />
                          </sin>
                        </add>
                        <add>
                          <segment_id />
                          <sin>
                            <time />
                          </sin>
                        </add>
                      </add>
                    </add>
                  </sub>
                </add>
                <sub>
                  <time />
                  <const value="1.5290495967184947" />
                </sub>
              </mul>
              <sub>
                <mul>
                  <sin>
                    <const value="1.3711158796280285" />
                  </sin>
                  <sub>
                    <time />
                    <const value="1.5290495967184947" />
                  </sub>
                </mul>
                <mul>
                  <mul>
                    <div>
                      <const value="1.3463787191340486" />
                      <const value="1.354303545485959" />
                    </div>
                    <segment_id />
                  </mul>
                  <cos>
                    <pi />
                  </cos>
                </mul>
              </sub>
            </sub>
            <cos>
              <add>
                <sin>
                  <cos>
                    <sin>
                      <time />
                    </sin>
                  </cos>
                </sin>
                <sub>
                  <time />
                  <segment_id />
                </sub>
              </add>
            </cos>
          </mul>
        </add>
      </horizontal>
      <vertical>
        <add>
          <cos>
            <add>
              <cos>
                <div>
                  <time />
                  <mul>
                    <segment_id />
                    <pi />
                  </mul>
                </div>
              </cos>
              <sin>
                <add>
                  <add>
                    <segment_id />
                    <pi />
                  </add>
                  <const value="1.29310631449126" />
                </add>
              </sin>
            </add>
          </cos>
          <mul>
            <sub>
              <add>
                <sin>
                  <const value="1.231638586573929" />
                </sin>
                <mul>
                  <adf />
                  <pi />
                </mul>
              </add>
              <mul>
                <time />
                <sub>
                  <sin>
                    <sub>
                      <sub>
                        <sin>
                          <segment_id />
                        </sin>
                        <segment_id />
                      </sub>
                      <time />
                    </sub>
                  </sin>
                  <cos>
                    <cos>
                      <cos>
                        <cos>
                          <pi />
                        </cos>
                      </cos>
                    </cos>
                  </cos>
                </sub>
              </mul>
            </sub>
            <sub>
              <sin>
                <sub>
                  <sub>
                    <sin>
                      <segment_id />
                    </sin>
                    <segment_id />
                  </sub>
                  <time />
                </sub>
              </sin>
              <div>
                <mul>
                  <segment_id />
                  <pi />
                </mul>
                <cos>
                  <pi />
                </cos>
              </div>
            </sub>
          </mul>
        </add>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="1" fitness="52.43341738546541" generation="0" index="5" scene="corridor" terrain="smooth" map_seed="1" trial_seeds="10217505499919434068">
    <genome version="2">
      <lrf orientation="114" range="84" threshold="242" />
      <horizontal>
        <add>
          <sin>
            <sub>
              <sub>
                <time />
                <pi />
              </sub>
              <segment_id />
            </sub>
          </sin>
          <mul>
            <sub>
              <mul>
                <add>
                  <mul>
                    <time />
                    <cos>
                      <const value="0.3642556015385612" />
                    </cos>
                  </mul>
                  <sub>
                    <div>
                      <sin>
                        <const value="0.387029351809961" />
                      </sin>
                      <time />
                    </div>
                    <add>
                      <mul>
                        <add>
                          <mul>
                            <sub>
                              <const value="0.7682673773857054" />
                              <segment_id />
                            </sub>
                            <cos>
                              <const value="0.3642556015385612" />
                            </cos>
                          </mul>
                          <sub>
                            <time />
                            <add>
                              <mul>
                                <add>
                                  <pi />
                                  <pi />
                                </add>
                                <sub>
                                  <segment_id />
                                  <time />
                                </sub>
                              </mul>
                              <sin>
                                <pi />
                              </sin>
                            </add>
                          </sub>
                        </add>
                        <add>
                          <time />
                          <sin>
                            <time />
                          </sin>
                        </add>
                      </mul>
                      <add>
                        <sin>
                          <const value="0.33563683900089525" />
                        </sin>
                        <add>
                          <segment_id />
                          <sin>
                            <time />
                          </sin>
                        </add>
                      </add>
                    </add>
                  </sub>
                </add>
                <mul>
                  <segment_id />
                  <pi />
                </mul>
              </mul>
              <sub>
                <mul>
                  <sin>
                    <const value="1.3711158796280285" />
                  </sin>
                  <pi />
                </mul>
                <mul>
                  <mul>
                    <div>
                      <const value="1.3463787191340486" />
                      <const value="1.354303545485959" />
                    </div>
                    <segment_id />
                  </mul>
                  <cos>
                    <pi />
                  </cos>
                </mul>
              </sub>
            </sub>
            <cos>
              <add>
                <sin>
                  <cos>
                    <sin>
                      <time />
                    </sin>
                  </cos>
                </sin>
                <sub>
                  <time />
                  <segment_id />
                </sub>
              </add>
            </cos>
          </mul>
        </add>
      </horizontal>
      <vertical>
        <add>
          <sin>
            <segment_id />
          </sin>
          <sub>
            <time />
            <add>
              <adf />
              <adf />
            </add>
          </sub>
        </add>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="2" fitness="42.2978844398363" generation="0" index="4" scene="corridor" terrain="smooth" map_seed="1" trial_seeds="10217505499919434068">
    <genome version="2">
      <lrf orientation="114" range="84" threshold="242" />
      <horizontal>
        <add>
          <sin>
            <sin>
              <div>
                <time />
                <add>
                  <segment_id />
                  <pi />
                </add>
              </div>
            </sin>
          </sin>
          <mul>
            <sub>
              <mul>
                <add>
                  <mul>
                    <time />
                    <cos>
                      <const value="0.3642556015385612" />
                    </cos>
                  </mul>
                  <sub>
                    <div>
                      <sub>
                        <time />
                        <const value="1.5290495967184947" />
                      </sub>
                      <time />
                    </div>
                    <add>
                      <mul>
                        <add>
                          <mul>
                            <time />
                            <cos>
                              <const value="0.3642556015385612" />
                            </cos>
                          </mul>
                          <sub>
                            <div>
                              <sub>
                                <const value="0.9491357557270206" />
                                <segment_id />
                              </sub>
                              <time />
                            </div>
                            <sin>
                              <cos>
                                <sin>
                                  <const value="0.387029351809961" />
                                </sin>
                              </cos>
                            </sin>
                          </sub>
                        </add>
                        <sub>
                          <segment_id />
                          <time />
                        </sub>
                      </mul>
                      <add>
                        <sin>
                          <const value="0.33563683900089525" />
                        </sin>
                        <add>
                          <segment_id />
                          <sin>
                            <time />
                          </sin>
                        </add>
                      </add>
                    </add>
                  </sub>
                </add>
                <sub>
                  <time />
                  <const value="1.5290495967184947" />
                </sub>
              </mul>
              <sub>
                <mul>
                  <sin>
                    <const value="1.3711158796280285" />
                  </sin>
                  <sub>
                    <time />
                    <const value="1.5290495967184947" />
                  </sub>
                </mul>
                <mul>
                  <mul>
                    <div>
                      <const value="1.3463787191340486" />
                      <const value="1.354303545485959" />
                    </div>
                    <segment_id />
                  </mul>
                  <cos>
                    <pi />
                  </cos>
                </mul>
              </sub>
            </sub>
            <cos>
              <mul>
                <div>
                  <pi />
                  <pi />
                </div>
                <add>
                  <segment_id />
                  <time />
                </add>
              </mul>
            </cos>
          </mul>
        </add>
      </horizontal>
      <vertical>
        <add>
          <cos>
            <add>
              <cos>
                <mul>
                  <segment_id />
                  <pi />
                </mul>
              </cos>
              <sin>
                <add>
                  <add>
                    <segment_id />
                    <pi />
                  </add>
                  <const value="1.29310631449126" />
                </add>
              </sin>
            </add>
          </cos>
          <mul>
            <sub>
              <add>
                <sin>
                  <const value="1.231638586573929" />
                </sin>
                <mul>
                  <adf />
                  <pi />
                </mul>
              </add>
              <cos>
                <adf />
              </cos>
            </sub>
            <sub>
              <sin>
                <mul>
                  <segment_id />
                  <pi />
                </mul>
              </sin>
              <div>
                <mul>
                  <segment_id />
                  <pi />
                </mul>
                <cos>
                  <pi />
                </cos>
              </div>
            </sub>
          </mul>
        </add>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="3" fitness="38.43882047294192" generation="0" index="3" scene="corridor" terrain="smooth" map_seed="1" trial_seeds="10217505499919434068">
    <genome version="2">
      <lrf orientation="114" range="84" threshold="242" />
      <horizontal>
        <add>
          <sin>
            <sub>
              <const value="0.9491357557270206" />
              <cos>
                <time />
              </cos>
            </sub>
          </sin>
          <mul>
            <sub>
              <mul>
                <add>
                  <mul>
                    <time />
                    <cos>
                      <const value="0.3642556015385612" />
                    </cos>
                  </mul>
                  <sub>
                    <div>
                      <sin>
                        <const value="0.387029351809961" />
                      </sin>
                      <time />
                    </div>
                    <add>
                      <mul>
                        <add>
                          <mul>
                            <time />
                            <cos>
                              <const value="0.3642556015385612" />
                            </cos>
                          </mul>
                          <sub>
                            <time />
                            <add>
                              <mul>
                                <add>
                                  <pi />
                                  <pi />
                                </add>
                                <sub>
                                  <segment_id />
                                  <time />
                                </sub>
                              </mul>
                              <add>
                                <sin>
                                  <cos>
                                    <sin>
                                      <time />
                                    </sin>
                                  </cos>
                                </sin>
                                <sub>
                                  <time />
                                  <segment_id />
                                </sub>
                              </add>
                            </add>
                          </sub>
                        </add>
                        <add>
                          <time />
                          <div>
                            <cos>
                              <segment_id />
                            </cos>
                            <add>
                              <pi />
                              <const value="0.6945441630855085" />
                            </add>
                          </div>
                        </add>
                      </mul>
                      <add>
                        <sin>
                          <const value="0.33563683900089525" />
                        </sin>
                        <add>
                          <segment_id />
                          <sin>
                            <time />
                          </sin>
                        </add>
                      </add>
                    </add>
                  </sub>
                </add>
                <sub>
                  <time />
                  <const value="1.5290495967184947" />
                </sub>
              </mul>
              <sub>
                <mul>
                  <sin>
                    <const value="1.3711158796280285" />
                  </sin>
                  <sub>
                    <time />
                    <const value="1.5290495967184947" />
                  </sub>
                </mul>
                <mul>
                  <mul>
                    <div>
                      <const value="1.3463787191340486" />
                      <const value="1.354303545485959" />
                    </div>
                    <segment_id />
                  </mul>
                  <cos>
                    <pi />
                  </cos>
                </mul>
              </sub>
            </sub>
            <cos>
              <add>
                <sin>
                  <cos>
                    <sin>
                      <time />
                    </sin>
                  </cos>
                </sin>
                <sub>
                  <time />
                  <segment_id />
                </sub>
              </add>
            </cos>
          </mul>
        </add>
      </horizontal>
      <vertical>
        <sub>
          <sub>
            <mul>
              <segment_id />
              <pi />
            </mul>
            <segment_id />
          </sub>
          <add>
            <add>
              <div>
                <time />
                <const value="0.009115852658664103" />
              </div>
              <cos>
                <pi />
              </cos>
            </add>
            <add>
              <add>
                <time />
                <segment_id />
              </add>
              <mul>
                <adf />
                <segment_id />
              </mul>
            </add>
          </add>
        </sub>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="4" fitness="38.35212252683136" generation="0" index="2" scene="corridor" terrain="smooth" map_seed="1" trial_seeds="10217505499919434068">
    <genome version="2">
      <lrf orientation="114" range="84" threshold="242" />
      <horizontal>
        <add>
          <sin>
            <sub>
              <mul>
                <time />
                <cos>
                  <const value="0.3642556015385612" />
                </cos>
              </mul>
              <segment_id />
            </sub>
          </sin>
          <mul>
            <sub>
              <mul>
                <add>
                  <mul>
                    <time />
                    <cos>
                      <const value="0.3642556015385612" />
                    </cos>
                  </mul>
                  <sub>
                    <div>
                      <sub>
                        <time />
                        <const value="1.5290495967184947" />
                      </sub>
                      <time />
                    </div>
                    <add>
                      <mul>
                        <add>
                          <mul>
                            <time />
                            <cos>
                              <const value="0.3642556015385612" />
                            </cos>
                          </mul>
                          <sub>
                            <div>
                              <sub>
                                <const value="0.9491357557270206" />
                                <segment_id />
                              </sub>
                              <time />
                            </div>
                            <add>
                              <mul>
                                <mul>
                                  <sin>
                                    <mul>
                                      <sin>
                                        <pi />
                                      </sin>
                                      <segment_id />
                                    </mul>
                                  </sin>
                                  <sub>
                                    <time />
                                    <const value="1.5290495967184947" />
                                  </sub>
                                </mul>
                                <sub>
                                  <segment_id />
                                  <time />
                                </sub>
                              </mul>
                              <mul>
                                <sub>
                                  <segment_id />
                                  <time />
                                </sub>
                                <div>
                                  <div>
                                    <pi />
                                    <pi />
                                  </div>
                                  <sin>
                                    <const value="0.387029351809961" />
                                  </sin>
                                </div>
                              </mul>
                            </add>
                          </sub>
                        </add>
                        <sub>
                          <segment_id />
                          <time />
                        </sub>
                      </mul>
                      <add>
                        <sin>
                          <const value="0.33563683900089525" />
                        </sin>
                        <add>
                          <segment_id />
                          <sin>
                            <time />
                          </sin>
                        </add>
                      </add>
                    </add>
                  </sub>
                </add>
                <sub>
                  <time />
                  <const value="1.5290495967184947" />
                </sub>
              </mul>
              <sub>
                <mul>
                  <sin>
                    <const value="1.3711158796280285" />
                  </sin>
                  <sub>
                    <time />
                    <const value="1.5290495967184947" />
                  </sub>
                </mul>
                <mul>
                  <mul>
                    <div>
                      <const value="1.3463787191340486" />
                      <const value="1.354303545485959" />
                    </div>
                    <segment_id />
                  </mul>
                  <cos>
                    <pi />
                  </cos>
                </mul>
              </sub>
            </sub>
            <cos>
              <add>
                <sin>
                  <cos>
                    <sin>
                      <time />
                    </sin>
                  </cos>
                </sin>
                <sub>
                  <time />
                  <segment_id />
                </sub>
              </add>
            </cos>
          </mul>
        </add>
      </horizontal>
      <vertical>
        <add>
          <cos>
            <add>
              <cos>
                <div>
                  <time />
                  <mul>
                    <segment_id />
                    <pi />
                  </mul>
                </div>
              </cos>
              <sin>
                <add>
                  <add>
                    <segment_id />
                    <pi />
                  </add>
                  <const value="1.29310631449126" />
                </add>
              </sin>
            </add>
          </cos>
          <mul>
            <sub>
              <add>
                <sin>
                  <const value="1.231638586573929" />
                </sin>
                <mul>
                  <adf />
                  <pi />
                </mul>
              </add>
              <mul>
                <time />
                <cos>
                  <adf />
                </cos>
              </mul>
            </sub>
            <sub>
              <sin>
                <sub>
                  <sub>
                    <sin>
                      <segment_id />
                    </sin>
                    <segment_id />
                  </sub>
                  <time />
                </sub>
              </sin>
              <div>
                <mul>
                  <segment_id />
                  <pi />
                </mul>
                <segment_id />
              </div>
            </sub>
          </mul>
        </add>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="5" fitness="32.04277863655422" generation="0" index="198" scene="corridor" terrain="smooth" map_seed="1" trial_seeds="10217505499919434068">
    <genome version="2">
      <lrf orientation="85" range="37" threshold="50" />
      <horizontal>
        <sin>
          <sub>
            <segment_id />
            <time />
          </sub>
        </sin>
      </horizontal>
      <vertical>
        <div>
          <const value="1.9287655530942267" />
          <segment_id />
        </div>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="6" fitness="31.52567268153808" generation="0" index="108" scene="corridor" terrain="smooth" map_seed="1" trial_seeds="10217505499919434068">
    <genome version="2">
      <lrf orientation="178" range="6" threshold="18" />
      <horizontal>
        <sub>
          <cos>
            <div>
              <lrf />
              <mul>
                <lrf />
                <pi />
              </mul>
            </div>
          </cos>
          <cos>
            <sub>
              <time />
              <add>
                <const value="1.3270548374877102" />
                <pi />
              </add>
            </sub>
          </cos>
        </sub>
      </horizontal>
      <vertical>
        <div>
          <div>
            <div>
              <const value="0.8888710182517383" />
              <cos>
                <lrf />
              </cos>
            </div>
            <lrf />
          </div>
          <pi />
        </div>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="7" fitness="29.45849203409243" generation="0" index="34" scene="corridor" terrain="smooth" map_seed="1" trial_seeds="10217505499919434068">
    <genome version="2">
      <lrf orientation="85" range="144" threshold="80" />
      <horizontal>
        <div>
          <div>
            <div>
              <add>
                <mul>
                  <const value="0.7498011142173884" />
                  <time />
                </mul>
                <add>
                  <time />
                  <const value="0.2172882181461966" />
                </add>
              </add>
              <cos>
                <sub>
                  <const value="1.6070789283949425" />
                  <time />
                </sub>
              </cos>
            </div>
            <mul>
              <sin>
                <sin>
                  <segment_id />
                </sin>
              </sin>
              <mul>
                <cos>
                  <time />
                </cos>
                <add>
                  <pi />
                  <const value="1.9087435675297562" />
                </add>
              </mul>
            </mul>
          </div>
          <add>
            <sin>
              <add>
                <sub>
                  <pi />
                  <segment_id />
                </sub>
                <sub>
                  <lrf />
                  <const value="0.39504753934178316" />
                </sub>
              </add>
            </sin>
            <mul>
              <sin>
                <sin>
                  <segment_id />
                </sin>
              </sin>
              <cos>
                <sin>
                  <lrf />
                </sin>
              </cos>
            </mul>
          </add>
        </div>
      </horizontal>
      <vertical>
        <sin>
          <mul>
            <mul>
              <cos>
                <sub>
                  <const value="0.9017108654856749" />
                  <lrf />
                </sub>
              </cos>
              <add>
                <add>
                  <time />
                  <adf />
                </add>
                <mul>
                  <time />
                  <const value="0.11998767754139661" />
                </mul>
              </add>
            </mul>
            <cos>
              <cos>
                <cos>
                  <time />
                </cos>
              </cos>
            </cos>
          </mul>
        </sin>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="8" fitness="24.512224546470616" generation="0" index="87" scene="corridor" terrain="smooth" map_seed="1" trial_seeds="10217505499919434068">
    <genome version="2">
      <lrf orientation="15" range="75" threshold="139" />
      <horizontal>
        <cos>
          <time />
        </cos>
      </horizontal>
      <vertical>
        <div>
          <const value="0.5037401347433648" />
          <pi />
        </div>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="9" fitness="19.39232094203293" generation="0" index="115" scene="corridor" terrain="smooth" map_seed="1" trial_seeds="10217505499919434068">
    <genome version="2">
      <lrf orientation="15" range="22" threshold="161" />
      <horizontal>
        <div>
          <pi />
          <time />
        </div>
      </horizontal>
      <vertical>
        <sin>
          <time />
        </sin>
      </vertical>
    </genome>
  </entry>
  <entry stage="1" rank="0" fitness="306.95672335752613" generation="16" index="147" scene="plain" terrain="smooth" map_seed="1" trial_seeds="6103448386804125281">
    <genome version="2">
      <lrf orientation="240" range="207" threshold="118" />
      <horizontal>
        <mul>
          <time />
          <mul>
            <add>
              <time />
              <div>
                <cos>
                  <segment_id />
                </cos>
                <add>
                  <pi />
                  <const value="0.6945441630855085" />
                </add>
              </div>
            </add>
            <sin>
              <sub>
                <sub>
                  <time />
                  <pi />
                </sub>
                <segment_id />
              </sub>
            </sin>
          </mul>
        </mul>
      </horizontal>
      <vertical>
        <sub>
          <sub>
            <cos>
              <cos>
                <cos>
                  <mul>
                    <add>
                      <div>
                        <cos>
                          <adf />
                        </cos>
                        <add>
                          <sub>
                            <sub>
                              <sin>
                                <time />
                              </sin>
                              <mul>
                                <adf />
                                <cos>
                                  <time />
                                </cos>
                              </mul>
                            </sub>
                            <sin>
                              <time />
                            </sin>
                          </sub>
                          <sin>
                            <sub>
                              <time />
                              <time />
                            </sub>
                          </sin>
                        </add>
                      </div>
                      <sub>
                        <segment_id />
                        <const value="0.14334312846348052" />
                      </sub>
                    </add>
                    <sub>
                      <adf />
                      <const value="1.0956189756933588" />
                    </sub>
                  </mul>
                </cos>
              </cos>
            </cos>
            <segment_id />
          </sub>
          <add>
            <add>
              <cos>
                <pi />
              </cos>
              <pi />
            </add>
            <add>
              <add>
                <time />
                <segment_id />
              </add>
              <mul>
                <adf />
                <segment_id />
              </mul>
            </add>
          </add>
        </sub>
      </vertical>
    </genome>
  </entry>
  <entry stage="1" rank="1" fitness="295.12339856382516" generation="35" index="158" scene="plain" terrain="smooth" map_seed="1" trial_seeds="14375967387234962734">
    <genome version="2">
      <lrf orientation="114" range="84" threshold="242" />
      <horizontal>
        <add>
          <sin>
            <sub>
              <sub>
                <time />
                <pi />
              </sub>
              <segment_id />
            </sub>
          </sin>
          <mul>
            <sub>
              <mul>
                <add>
                  <mul>
                    <time />
                    <cos>
                      <const value="0.3642556015385612" />
                    </cos>
                  </mul>
                  <sub>
                    <div>
                      <cos>
                        <const value="0.3642556015385612" />
                      </cos>
                      <time />
                    </div>
                    <add>
                      <mul>
                        <add>
                          <mul>
                            <time />
                            <cos>
                              <const value="0.3642556015385612" />
                            </cos>
                          </mul>
                          <sub>
                            <time />
                            <add>
                              <mul>
                                <add>
                                  <pi />
                                  <pi />
                                </add>
                                <sub>
                                  <segment_id />
                                  <time />
                                </sub>
                              </mul>
                              <sin>
                                <pi />
                              </sin>
                            </add>
                          </sub>
                        </add>
                        <add>
                          <time />
                          <div>
                            <cos>
                              <segment_id />
                            </cos>
                            <add>
                              <pi />
                              <const value="0.6945441630855085" />
                            </add>
                          </div>
                        </add>
                      </mul>
                      <add>
                        <sin>
                          <const value="0.33563683900089525" />
                        </sin>
                        <add>
                          <segment_id />
                          <sin>
                            <time />
                          </sin>
                        </add>
                      </add>
                    </add>
                  </sub>
                </add>
                <sub>
                  <time />
                  <const value="1.5290495967184947" />
                </sub>
              </mul>
              <sub>
                <mul>
                  <sin>
                    <const value="1.3711158796280285" />
                  </sin>
                  <sub>
                    <time />
                    <const value="1.5290495967184947" />
                  </sub>
                </mul>
                <sub>
                  <segment_id />
                  <time />
                </sub>
              </sub>
            </sub>
            <cos>
              <add>
                <sin>
                  <cos>
                    <sin>
                      <time />
                    </sin>
                  </cos>
                </sin>
                <sub>
                  <time />
                  <segment_id />
                </sub>
              </add>
            </cos>
          </mul>
        </add>
      </horizontal>
      <vertical>
        <add>
          <sin>
            <segment_id />
          </sin>
          <mul>
            <sub>
              <add>
                <sin>
                  <const value="1.231638586573929" />
                </sin>
                <mul>
                  <adf />
                  <pi />
                </mul>
              </add>
              <mul>
                <time />
                <cos>
                  <add>
                    <mul>
                      <segment_id />
                      <pi />
                    </mul>
                    <sub>
                      <sub>
                        <sub>
                          <cos>
                            <cos>
                              <cos>
                                <pi />
                              </cos>
                            </cos>
                          </cos>
                          <sin>
                            <pi />
                          </sin>
                        </sub>
                        <segment_id />
                      </sub>
                      <div>
                        <time />
                        <const value="0.009115852658664103" />
                      </div>
                    </sub>
                  </add>
                </cos>
              </mul>
            </sub>
            <sub>
              <sin>
                <sin>
                  <segment_id />
                </sin>
              </sin>
              <div>
                <mul>
                  <segment_id />
                  <pi />
                </mul>
                <cos>
                  <pi />
                </cos>
              </div>
            </sub>
          </mul>
        </add>
      </vertical>
    </genome>
  </entry>
  <entry stage="1" rank="2" fitness="292.29191683715914" generation="31" index="128" scene="plain" terrain="smooth" map_seed="1" trial_seeds="4989002507101036921">
    <genome version="2">
      <lrf orientation="114" range="84" threshold="242" />
      <horizontal>
        <add>
          <sin>
            <sub>
              <sub>
                <time />
                <pi />
              </sub>
              <segment_id />
            </sub>
          </sin>
          <mul>
            <sub>
              <mul>
                <add>
                  <mul>
                    <time />
                    <cos>
                      <const value="0.3642556015385612" />
                    </cos>
                  </mul>
                  <sub>
                    <div>
                      <sin>
                        <const value="0.387029351809961" />
                      </sin>
                      <time />
                    </div>
                    <add>
                      <mul>
                        <add>
                          <mul>
                            <time />
                            <cos>
                              <const value="0.3642556015385612" />
                            </cos>
                          </mul>
                          <sub>
                            <time />
                            <add>
                              <mul>
                                <add>
                                  <pi />
                                  <pi />
                                </add>
                                <sub>
                                  <segment_id />
                                  <time />
                                </sub>
                              </mul>
                              <sin>
                                <pi />
                              </sin>
                            </add>
                          </sub>
                        </add>
                        <add>
                          <time />
                          <div>
                            <cos>
                              <segment_id />
                            </cos>
                            <add>
                              <pi />
                              <const value="0.6945441630855085" />
                            </add>
                          </div>
                        </add>
                      </mul>
                      <add>
                        <sin>
                          <const value="0.33563683900089525" />
                        </sin>
                        <add>
                          <segment_id />
                          <sin>
                            <time />
                          </sin>
                        </add>
                      </add>
                    </add>
                  </sub>
                </add>
                <sub>
                  <time />
                  <const value="1.5290495967184947" />
                </sub>
              </mul>
              <sub>
                <mul>
                  <sin>
                    <const value="1.3711158796280285" />
                  </sin>
                  <pi />
                </mul>
                <mul>
                  <mul>
                    <div>
                      <const value="1.3463787191340486" />
                      <const value="1.354303545485959" />
                    </div>
                    <segment_id />
                  </mul>
                  <cos>
                    <pi />
                  </cos>
                </mul>
              </sub>
            </sub>
            <cos>
              <add>
                <sin>
                  <cos>
                    <sin>
                      <time />
                    </sin>
                  </cos>
                </sin>
                <sub>
                  <time />
                  <segment_id />
                </sub>
              </add>
            </cos>
          </mul>
        </add>
      </horizontal>
      <vertical>
        <add>
          <sin>
            <segment_id />
          </sin>
          <mul>
            <sub>
              <add>
                <sin>
                  <const value="1.231638586573929" />
                </sin>
                <mul>
                  <adf />
                  <pi />
                </mul>
              </add>
              <mul>
                <time />
                <cos>
                  <adf />
                </cos>
              </mul>
            </sub>
            <sub>
              <sin>
                <sin>
                  <segment_id />
                </sin>
              </sin>
              <div>
                <mul>
                  <segment_id />
                  <pi />
                </mul>
                <cos>
                  <pi />
                </cos>
              </div>
            </sub>
          </mul>
        </add>
      </vertical>
    </genome>
  </entry>
  <entry stage="1" rank="3" fitness="282.52583130658104" generation="30" index="124" scene="plain" terrain="smooth" map_seed="1" trial_seeds="13859137697536163188">
    <genome version="2">
      <lrf orientation="114" range="84" threshold="242" />
      <horizontal>
        <add>
          <sin>
            <sub>
              <sub>
                <time />
                <pi />
              </sub>
              <segment_id />
            </sub>
          </sin>
          <mul>
            <sub>
              <mul>
                <add>
                  <mul>
                    <time />
                    <cos>
                      <const value="0.3642556015385612" />
                    </cos>
                  </mul>
                  <sub>
                    <div>
                      <sin>
                        <const value="0.387029351809961" />
                      </sin>
                      <time />
                    </div>
                    <add>
                      <mul>
                        <add>
                          <mul>
                            <time />
                            <cos>
                              <const value="0.3642556015385612" />
                            </cos>
                          </mul>
                          <sub>
                            <time />
                            <add>
                              <mul>
                                <add>
                                  <pi />
                                  <pi />
                                </add>
                                <sub>
                                  <segment_id />
                                  <time />
                                </sub>
                              </mul>
                              <sin>
                                <pi />
                              </sin>
                            </add>
                          </sub>
                        </add>
                        <add>
                          <time />
                          <div>
                            <cos>
                              <segment_id />
                            </cos>
                            <add>
                              <pi />
                              <const value="0.6945441630855085" />
                            </add>
                          </div>
                        </add>
                      </mul>
                      <add>
                        <sin>
                          <const value="0.33563683900089525" />
                        </sin>
                        <add>
                          <segment_id />
                          <sin>
                            <time />
                          </sin>
                        </add>
                      </add>
                    </add>
                  </sub>
                </add>
                <sub>
                  <time />
                  <const value="1.5290495967184947" />
                </sub>
              </mul>
              <sub>
                <mul>
                  <sin>
                    <const value="1.3711158796280285" />
                  </sin>
                  <sub>
                    <time />
                    <const value="1.5290495967184947" />
                  </sub>
                </mul>
                <mul>
                  <mul>
                    <div>
                      <const value="1.3463787191340486" />
                      <const value="1.354303545485959" />
                    </div>
                    <segment_id />
                  </mul>
                  <cos>
                    <pi />
                  </cos>
                </mul>
              </sub>
            </sub>
            <cos>
              <add>
                <sin>
                  <cos>
                    <sin>
                      <time />
                    </sin>
                  </cos>
                </sin>
                <sub>
                  <time />
                  <segment_id />
                </sub>
              </add>
            </cos>
          </mul>
        </add>
      </horizontal>
      <vertical>
        <add>
          <sin>
            <segment_id />
          </sin>
          <mul>
            <sub>
              <add>
                <sin>
                  <const value="1.231638586573929" />
                </sin>
                <mul>
                  <adf />
                  <pi />
                </mul>
              </add>
              <mul>
                <time />
                <cos>
                  <add>
                    <cos>
                      <div>
                        <time />
                        <const value="0.009115852658664103" />
                      </div>
                    </cos>
                    <sub>
                      <sin>
                        <sin>
                          <segment_id />
                        </sin>
                      </sin>
                      <adf />
                    </sub>
                  </add>
                </cos>
              </mul>
            </sub>
            <sub>
              <sin>
                <sin>
                  <segment_id />
                </sin>
              </sin>
              <div>
                <mul>
                  <segment_id />
                  <pi />
                </mul>
                <cos>
                  <pi />
                </cos>
              </div>
            </sub>
          </mul>
        </add>
      </vertical>
    </genome>
  </entry>
  <entry stage="1" rank="4" fitness="280.4471630793505" generation="27" index="164" scene="plain" terrain="smooth" map_seed="1" trial_seeds="5996262072079917482">
    <genome version="2">
      <lrf orientation="114" range="84" threshold="242" />
      <horizontal>
        <add>
          <sin>
            <sub>
              <sub>
                <time />
                <pi />
              </sub>
              <segment_id />
            </sub>
          </sin>
          <mul>
            <sub>
              <mul>
                <add>
                  <mul>
                    <time />
                    <cos>
                      <const value="0.3642556015385612" />
                    </cos>
                  </mul>
                  <sub>
                    <div>
                      <sin>
                        <const value="0.387029351809961" />
                      </sin>
                      <time />
                    </div>
                    <add>
                      <mul>
                        <add>
                          <mul>
                            <time />
                            <cos>
                              <const value="0.3642556015385612" />
                            </cos>
                          </mul>
                          <sub>
                            <time />
                            <add>
                              <mul>
                                <add>
                                  <pi />
                                  <pi />
                                </add>
                                <sub>
                                  <segment_id />
                                  <time />
                                </sub>
                              </mul>
                              <sin>
                                <pi />
                              </sin>
                            </add>
                          </sub>
                        </add>
                        <add>
                          <time />
                          <div>
                            <cos>
                              <segment_id />
                            </cos>
                            <add>
                              <pi />
                              <const value="0.6945441630855085" />
                            </add>
                          </div>
                        </add>
                      </mul>
                      <add>
                        <sin>
                          <const value="0.33563683900089525" />
                        </sin>
                        <add>
                          <segment_id />
                          <sin>
                            <time />
                          </sin>
                        </add>
                      </add>
                    </add>
                  </sub>
                </add>
                <sub>
                  <time />
                  <const value="1.5290495967184947" />
                </sub>
              </mul>
              <sub>
                <mul>
                  <sin>
                    <const value="1.3711158796280285" />
                  </sin>
                  <sub>
                    <time />
                    <const value="1.5290495967184947" />
                  </sub>
                </mul>
                <mul>
                  <mul>
                    <div>
                      <const value="1.3463787191340486" />
                      <const value="1.354303545485959" />
                    </div>
                    <segment_id />
                  </mul>
                  <cos>
                    <pi />
                  </cos>
                </mul>
              </sub>
            </sub>
            <cos>
              <add>
                <sin>
                  <cos>
                    <sin>
                      <time />
                    </sin>
                  </cos>
                </sin>
                <sub>
                  <time />
                  <segment_id />
                </sub>
              </add>
            </cos>
          </mul>
        </add>
      </horizontal>
      <vertical>
        <add>
          <sin>
            <segment_id />
          </sin>
          <mul>
            <sub>
              <add>
                <sin>
                  <const value="1.231638586573929" />
                </sin>
                <mul>
                  <adf />
                  <pi />
                </mul>
              </add>
              <mul>
                <time />
                <cos>
                  <adf />
                </cos>
              </mul>
            </sub>
            <sub>
              <sin>
                <sin>
                  <segment_id />
                </sin>
              </sin>
              <div>
                <mul>
                  <segment_id />
                  <pi />
                </mul>
                <cos>
                  <pi />
                </cos>
              </div>
            </sub>
          </mul>
        </add>
      </vertical>
    </genome>
  </entry>
  <entry stage="1" rank="5" fitness="274.5037113854338" generation="24" index="180" scene="plain" terrain="smooth" map_seed="1" trial_seeds="4351552486507445816">
    <genome version="2">
      <lrf orientation="114" range="84" threshold="242" />
      <horizontal>
        <add>
          <sin>
            <sub>
              <sub>
                <time />
                <pi />
              </sub>
              <segment_id />
            </sub>
          </sin>
          <mul>
            <sub>
              <mul>
                <add>
                  <mul>
                    <time />
                    <cos>
                      <const value="0.3642556015385612" />
                    </cos>
                  </mul>
                  <sub>
                    <div>
                      <sin>
                        <const value="0.387029351809961" />
                      </sin>
                      <time />
                    </div>
                    <add>
                      <mul>
                        <add>
                          <mul>
                            <time />
                            <cos>
                              <const value="0.3642556015385612" />
                            </cos>
                          </mul>
                          <sub>
                            <div>
                              <sub>
                                <const value="0.9491357557270206" />
                                <cos>
                                  <time />
                                </cos>
                              </sub>
                              <time />
                            </div>
                            <add>
                              <mul>
                                <add>
                                  <pi />
                                  <pi />
                                </add>
                                <sub>
                                  <segment_id />
                                  <time />
                                </sub>
                              </mul>
                              <sin>
                                <pi />
                              </sin>
                            </add>
                          </sub>
                        </add>
                        <add>
                          <time />
                          <div>
                            <cos>
                              <segment_id />
                            </cos>
                            <add>
                              <pi />
                              <const value="0.6945441630855085" />
                            </add>
                          </div>
                        </add>
                      </mul>
                      <add>
                        <sin>
                          <const value="0.33563683900089525" />
                        </sin>
                        <add>
                          <segment_id />
                          <sin>
                            <time />
                          </sin>
                        </add>
                      </add>
                    </add>
                  </sub>
                </add>
                <sub>
                  <time />
                  <const value="1.5290495967184947" />
                </sub>
              </mul>
              <sub>
                <mul>
                  <sin>
                    <const value="1.3711158796280285" />
                  </sin>
                  <sub>
                    <time />
                    <const value="1.5290495967184947" />
                  </sub>
                </mul>
                <mul>
                  <mul>
                    <div>
                      <const value="1.3463787191340486" />
                      <const value="1.354303545485959" />
                    </div>
                    <segment_id />
                  </mul>
                  <cos>
                    <pi />
                  </cos>
                </mul>
              </sub>
            </sub>
            <cos>
              <add>
                <sin>
                  <cos>
                    <sin>
                      <time />
                    </sin>
                  </cos>
                </sin>
                <sub>
                  <time />
                  <segment_id />
                </sub>
              </add>
            </cos>
          </mul>
        </add>
      </horizontal>
      <vertical>
        <add>
          <cos>
            <add>
              <cos>
                <div>
                  <time />
                  <mul>
                    <segment_id />
                    <pi />
                  </mul>
                </div>
              </cos>
              <sin>
                <add>
                  <add>
                    <segment_id />
                    <pi />
                  </add>
                  <const value="1.29310631449126" />
                </add>
              </sin>
            </add>
          </cos>
          <mul>
            <sub>
              <add>
                <sin>
                  <const value="1.231638586573929" />
                </sin>
                <mul>
                  <adf />
                  <pi />
                </mul>
              </add>
              <mul>
                <time />
                <cos>
                  <adf />
                </cos>
              </mul>
            </sub>
            <sub>
              <sin>
                <sin>
                  <segment_id />
                </sin>
              </sin>
              <div>
                <mul>
                  <segment_id />
                  <pi />
                </mul>
                <cos>
                  <pi />
                </cos>
              </div>
            </sub>
          </mul>
        </add>
      </vertical>
    </genome>
  </entry>
  <entry stage="1" rank="6" fitness="268.377001687549" generation="38" index="88" scene="plain" terrain="smooth" map_seed="1" trial_seeds="6203465308591675562">
    <genome version="2">
      <lrf orientation="114" range="84" threshold="242" />
      <horizontal>
        <add>
          <sin>
            <sub>
              <mul>
                <sin>
                  <pi />
                </sin>
                <add>
                  <segment_id />
                  <time />
                </add>
              </mul>
              <segment_id />
            </sub>
          </sin>
          <mul>
            <sub>
              <mul>
                <add>
                  <mul>
                    <time />
                    <cos>
                      <const value="0.3642556015385612" />
                    </cos>
                  </mul>
                  <sub>
                    <div>
                      <sin>
                        <const value="0.387029351809961" />
                      </sin>
                      <time />
                    </div>
                    <add>
                      <mul>
                        <add>
                          <mul>
                            <time />
                            <div>
                              <div>
                                <pi />
                                <pi />
                              </div>
                              <mul>
                                <segment_id />
                                <pi />
                              </mul>
                            </div>
                          </mul>
                          <sub>
                            <time />
                            <add>
                              <mul>
                                <add>
                                  <pi />
                                  <pi />
                                </add>
                                <sub>
                                  <segment_id />
                                  <time />
                                </sub>
                              </mul>
                              <sin>
                                <pi />
                              </sin>
                            </add>
                          </sub>
                        </add>
                        <add>
                          <time />
                          <div>
                            <cos>
                              <segment_id />
                            </cos>
                            <add>
                              <pi />
                              <const value="0.6945441630855085" />
                            </add>
                          </div>
                        </add>
                      </mul>
                      <add>
                        <sin>
                          <const value="0.33563683900089525" />
                        </sin>
                        <add>
                          <segment_id />
                          <sin>
                            <time />
                          </sin>
                        </add>
                      </add>
                    </add>
                  </sub>
                </add>
                <sub>
                  <time />
                  <const value="1.5290495967184947" />
                </sub>
              </mul>
              <sub>
                <mul>
                  <sin>
                    <const value="1.3711158796280285" />
                  </sin>
                  <sub>
                    <time />
                    <const value="1.5290495967184947" />
                  </sub>
                </mul>
                <mul>
                  <mul>
                    <div>
                      <const value="1.3463787191340486" />
                      <const value="1.354303545485959" />
                    </div>
                    <segment_id />
                  </mul>
                  <cos>
                    <pi />
                  </cos>
                </mul>
              </sub>
            </sub>
            <cos>
              <add>
                <sin>
                  <cos>
                    <sin>
                      <time />
                    </sin>
                  </cos>
                </sin>
                <sub>
                  <time />
                  <segment_id />
                </sub>
              </add>
            </cos>
          </mul>
        </add>
      </horizontal>
      <vertical>
        <add>
          <sin>
            <segment_id />
          </sin>
          <mul>
            <sub>
              <add>
                <sub>
                  <cos>
                    <pi />
                  </cos>
                  <time />
                </sub>
                <mul>
                  <adf />
                  <pi />
                </mul>
              </add>
              <mul>
                <time />
                <cos>
                  <adf />
                </cos>
              </mul>
            </sub>
            <sub>
              <sin>
                <sin>
                  <segment_id />
                </sin>
              </sin>
              <sub>
                <sin>
                  <segment_id />
                </sin>
                <segment_id />
              </sub>
            </sub>
          </mul>
        </add>
      </vertical>
    </genome>
  </entry>
  <entry stage="1" rank="7" fitness="265.0369856330727" generation="27" index="1" scene="plain" terrain="smooth" map_seed="1" trial_seeds="5996262072079917482">
    <genome version="2">
      <lrf orientation="114" range="84" threshold="242" />
      <horizontal>
        <add>
          <sin>
            <sub>
              <sub>
                <time />
                <pi />
              </sub>
              <segment_id />
            </sub>
          </sin>
          <mul>
            <sub>
              <mul>
                <add>
                  <mul>
                    <time />
                    <cos>
                      <const value="0.3642556015385612" />
                    </cos>
                  </mul>
                  <sub>
                    <div>
                      <sub>
                        <time />
                        <const value="1.5290495967184947" />
                      </sub>
                      <time />
                    </div>
                    <add>
                      <mul>
                        <add>
                          <mul>
                            <time />
                            <cos>
                              <const value="0.3642556015385612" />
                            </cos>
                          </mul>
                          <sub>
                            <div>
                              <sub>
                                <const value="0.9491357557270206" />
                                <segment_id />
                              </sub>
                              <time />
                            </div>
                            <add>
                              <mul>
                                <add>
                                  <pi />
                                  <pi />
                                </add>
                                <sub>
                                  <segment_id />
                                  <time />
                                </sub>
                              </mul>
                              <mul>
                                <sub>
                                  <mul>
                                    <pi />
                                    <pi />
                                  </mul>
                                  <mul>
                                    <segment_id />
                                    <segment_id />
                                  </mul>
                                </sub>
                                <div>
                                  <div>
                                    <pi />
                                    <pi />
                                  </div>
                                  <mul>
                                    <segment_id />
                                    <pi />
                                  </mul>
                                </div>
                              </mul>
                            </add>
                          </sub>
                        </add>
                        <sub>
                          <segment_id />
                          <time />
                        </sub>
                      </mul>
                      <add>
                        <sin>
                          <const value="0.33563683900089525" />
                        </sin>
                        <add>
                          <segment_id />
                          <sin>
                            <time />
                          </sin>
                        </add>
                      </add>
                    </add>
                  </sub>
                </add>
                <sub>
                  <time />
                  <const value="1.5290495967184947" />
                </sub>
              </mul>
              <sub>
                <mul>
                  <sin>
                    <const value="1.3711158796280285" />
                  </sin>
                  <sub>
                    <time />
                    <const value="1.5290495967184947" />
                  </sub>
                </mul>
                <mul>
                  <mul>
                    <div>
                      <const value="1.3463787191340486" />
                      <const value="1.354303545485959" />
                    </div>
                    <segment_id />
                  </mul>
                  <cos>
                    <pi />
                  </cos>
                </mul>
              </sub>
            </sub>
            <cos>
              <add>
                <sin>
                  <cos>
                    <sin>
                      <time />
                    </sin>
                  </cos>
                </sin>
                <sub>
                  <time />
                  <segment_id />
                </sub>
              </add>
            </cos>
          </mul>
        </add>
      </horizontal>
      <vertical>
        <add>
          <cos>
            <add>
              <cos>
                <div>
                  <time />
                  <mul>
                    <segment_id />
                    <pi />
                  </mul>
                </div>
              </cos>
              <sin>
                <add>
                  <add>
                    <segment_id />
                    <pi />
                  </add>
                  <const value="1.29310631449126" />
                </add>
              </sin>
            </add>
          </cos>
          <mul>
            <sub>
              <add>
                <sin>
                  <const value="1.231638586573929" />
                </sin>
                <mul>
                  <adf />
                  <pi />
                </mul>
              </add>
              <mul>
                <time />
                <cos>
                  <adf />
                </cos>
              </mul>
            </sub>
            <sub>
              <sin>
                <sub>
                  <sub>
                    <sin>
                      <segment_id />
                    </sin>
                    <segment_id />
                  </sub>
                  <time />
                </sub>
              </sin>
              <div>
                <mul>
                  <segment_id />
                  <pi />
                </mul>
                <cos>
                  <pi />
                </cos>
              </div>
            </sub>
          </mul>
        </add>
      </vertical>
    </genome>
  </entry>
  <entry stage="1" rank="8" fitness="264.6718886606992" generation="31" index="161" scene="plain" terrain="smooth" map_seed="1" trial_seeds="4989002507101036921">
    <genome version="2">
      <lrf orientation="114" range="84" threshold="242" />
      <horizontal>
        <add>
          <sin>
            <sub>
              <sub>
                <time />
                <pi />
              </sub>
              <segment_id />
            </sub>
          </sin>
          <mul>
            <sub>
              <mul>
                <add>
                  <mul>
                    <time />
                    <cos>
                      <const value="0.3642556015385612" />
                    </cos>
                  </mul>
                  <sub>
                    <div>
                      <sin>
                        <const value="0.387029351809961" />
                      </sin>
                      <time />
                    </div>
                    <add>
                      <mul>
                        <add>
                          <mul>
                            <time />
                            <cos>
                              <const value="0.3642556015385612" />
                            </cos>
                          </mul>
                          <sub>
                            <time />
                            <add>
                              <mul>
                                <add>
                                  <pi />
                                  <pi />
                                </add>
                                <sub>
                                  <segment_id />
                                  <time />
                                </sub>
                              </mul>
                              <sin>
                                <pi />
                              </sin>
                            </add>
                          </sub>
                        </add>
                        <add>
                          <time />
                          <div>
                            <cos>
                              <segment_id />
                            </cos>
                            <add>
                              <pi />
                              <const value="0.6945441630855085" />
                            </add>
                          </div>
                        </add>
                      </mul>
                      <add>
                        <sin>
                          <const value="0.33563683900089525" />
                        </sin>
                        <add>
                          <segment_id />
                          <sin>
                            <time />
                          </sin>
                        </add>
                      </add>
                    </add>
                  </sub>
                </add>
                <sub>
                  <time />
                  <const value="1.5290495967184947" />
                </sub>
              </mul>
              <sub>
                <mul>
                  <sin>
                    <const value="1.3711158796280285" />
                  </sin>
                  <sub>
                    <time />
                    <const value="1.5290495967184947" />
                  </sub>
                </mul>
                <sub>
                  <segment_id />
                  <time />
                </sub>
              </sub>
            </sub>
            <cos>
              <add>
                <sin>
                  <cos>
                    <sin>
                      <time />
                    </sin>
                  </cos>
                </sin>
                <sub>
                  <time />
                  <segment_id />
                </sub>
              </add>
            </cos>
          </mul>
        </add>
      </horizontal>
      <vertical>
        <add>
          <sin>
            <segment_id />
          </sin>
          <mul>
            <sub>
              <add>
                <sin>
                  <const value="1.231638586573929" />
                </sin>
                <mul>
                  <adf />
                  <pi />
                </mul>
              </add>
              <mul>
                <time />
                <cos>
                  <add>
                    <cos>
                      <div>
                        <time />
                        <const value="0.009115852658664103" />
                      </div>
                    </cos>
                    <sub>
                      <sin>
                        <sin>
                          <segment_id />
                        </sin>
                      </sin>
                      <adf />
                    </sub>
                  </add>
                </cos>
              </mul>
            </sub>
            <sub>
              <sin>
                <sin>
                  <segment_id />
                </sin>
              </sin>
              <div>
                <mul>
                  <segment_id />
                  <pi />
                </mul>
                <cos>
                  <pi />
                </cos>
              </div>
            </sub>
          </mul>
        </add>
      </vertical>
    </genome>
  </entry>
  <entry stage="1" rank="9" fitness="256.4117134107723" generation="38" index="3" scene="plain" terrain="smooth" map_seed="1" trial_seeds="6203465308591675562">
    <genome version="2">
      <lrf orientation="114" range="84" threshold="242" />
      <horizontal>
        <add>
          <sin>
            <sub>
              <mul>
                <sin>
                  <pi />
                </sin>
                <add>
                  <segment_id />
                  <time />
                </add>
              </mul>
              <segment_id />
            </sub>
          </sin>
          <mul>
            <sub>
              <mul>
                <add>
                  <mul>
                    <time />
                    <cos>
                      <const value="0.3642556015385612" />
                    </cos>
                  </mul>
                  <sub>
                    <div>
                      <sin>
                        <const value="0.387029351809961" />
                      </sin>
                      <time />
                    </div>
                    <add>
                      <mul>
                        <add>
                          <mul>
                            <time />
                            <cos>
                              <const value="0.3642556015385612" />
                            </cos>
                          </mul>
                          <sub>
                            <time />
                            <add>
                              <mul>
                                <sin>
                                  <mul>
                                    <sin>
                                      <pi />
                                    </sin>
                                    <add>
                                      <segment_id />
                                      <time />
                                    </add>
                                  </mul>
                                </sin>
                                <sub>
                                  <segment_id />
                                  <time />
                                </sub>
                              </mul>
                              <sin>
                                <pi />
                              </sin>
                            </add>
                          </sub>
                        </add>
                        <add>
                          <time />
                          <div>
                            <cos>
                              <segment_id />
                            </cos>
                            <add>
                              <pi />
                              <const value="0.6945441630855085" />
                            </add>
                          </div>
                        </add>
                      </mul>
                      <add>
                        <sin>
                          <const value="0.33563683900089525" />
                        </sin>
                        <add>
                          <segment_id />
                          <sin>
                            <time />
                          </sin>
                        </add>
                      </add>
                    </add>
                  </sub>
                </add>
                <sub>
                  <time />
                  <const value="1.5290495967184947" />
                </sub>
              </mul>
              <sub>
                <mul>
                  <sin>
                    <const value="1.3711158796280285" />
                  </sin>
                  <sub>
                    <time />
                    <const value="1.5290495967184947" />
                  </sub>
                </mul>
                <mul>
                  <mul>
                    <div>
                      <const value="1.3463787191340486" />
                      <const value="1.354303545485959" />
                    </div>
                    <segment_id />
                  </mul>
                  <cos>
                    <pi />
                  </cos>
                </mul>
              </sub>
            </sub>
            <cos>
              <add>
                <sin>
                  <cos>
                    <sin>
                      <time />
                    </sin>
                  </cos>
                </sin>
                <sub>
                  <time />
                  <segment_id />
                </sub>
              </add>
            </cos>
          </mul>
        </add>
      </horizontal>
      <vertical>
        <add>
          <sin>
            <segment_id />
          </sin>
          <mul>
            <sub>
              <add>
                <pi />
                <mul>
                  <adf />
                  <pi />
                </mul>
              </add>
              <mul>
                <time />
                <cos>
                  <adf />
                </cos>
              </mul>
            </sub>
            <sub>
              <sin>
                <sin>
                  <segment_id />
                </sin>
              </sin>
              <sub>
                <sin>
                  <segment_id />
                </sin>
                <segment_id />
              </sub>
            </sub>
          </mul>
        </add>
      </vertical>
    </genome>
  </entry>
</hall_of_fame>
