<?xml version="1.0" encoding="UTF-8"?>
<hall_of_fame version="1" size="10" aggregate="mean">
  <entry stage="2" rank="0" fitness="38.780408842077456" generation="0" index="7" scene="corridor" terrain="smooth" map_seed="1" trial_seeds="8916988993113161155">
    <genome version="2">
      <lrf orientation="215" range="77" threshold="39" />
      <horizontal>
        <mul>
          <lrf />
          <segment_id />
        </mul>
      </horizontal>
      <vertical>
        <sub>
          <lrf />
          <mul>
            <div>
              <time />
              <lrf />
            </div>
            <sin>
              <time />
            </sin>
          </mul>
        </sub>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="1" fitness="26.25117898535625" generation="0" index="12" scene="corridor" terrain="smooth" map_seed="1" trial_seeds="8916988993113161155">
    <genome version="2">
      <lrf orientation="94" range="161" threshold="243" />
      <horizontal>
        <cos>
          <sub>
            <sub>
              <segment_id />
              <time />
            </sub>
            <mul>
              <const value="0.9578373969785232" />
              <time />
            </mul>
          </sub>
        </cos>
      </horizontal>
      <vertical>
        <div>
          <cos>
            <add>
              <lrf />
              <segment_id />
            </add>
          </cos>
          <cos>
            <sub>
              <lrf />
              <time />
            </sub>
          </cos>
        </div>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="2" fitness="25.251262650598818" generation="0" index="0" scene="corridor" terrain="smooth" map_seed="1" trial_seeds="8916988993113161155">
    <genome version="2">
      <lrf orientation="216" range="30" threshold="196" />
      <horizontal>
        <sub>
          <mul>
            <sub>
              <sub>
                <sub>
                  <time />
                  <pi />
                </sub>
                <div>
                  <add>
                    <sub>
                      <cos>
                        <sin>
                          <div>
                            <sin>
                              <sub>
                                <cos>
                                  <sub>
                                    <time />
                                    <pi />
                                  </sub>
                                </cos>
                                <sub>
                                  <cos>
                                    <sub>
                                      <time />
                                      <pi />
                                    </sub>
                                  </cos>
                                  <sin>
                                    <time />
                                  </sin>
                                </sub>
                              </sub>
                            </sin>
                            <sin>
                              <div>
                                <pi />
                                <const value="0.3767654177804076" />
                              </div>
                            </sin>
                          </div>
                        </sin>
                      </cos>
                      <segment_id />
                    </sub>
                    <sub>
                      <const value="1.6421767264871894" />
                      <pi />
                    </sub>
                  </add>
                  <time />
                </div>
              </sub>
              <add>
                <segment_id />
                <time />
              </add>
            </sub>
            <cos>
              <div>
                <sin>
                  <add>
                    <cos>
                      <pi />
                    </cos>
                    <add>
                      <mul>
                        <segment_id />
                        <const value="1.7830065849355397" />
                      </mul>
                      <const value="1.0617270563257335" />
                    </add>
                  </add>
                </sin>
                <cos>
                  <cos>
                    <segment_id />
                  </cos>
                </cos>
              </div>
            </cos>
          </mul>
          <segment_id />
        </sub>
      </horizontal>
      <vertical>
        <cos>
          <mul>
            <cos>
              <time />
            </cos>
            <const value="1.3600173107653069" />
          </mul>
        </cos>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="3" fitness="24.20624614730204" generation="0" index="3" scene="corridor" terrain="smooth" map_seed="1" trial_seeds="8916988993113161155">
    <genome version="2">
      <lrf orientation="216" range="30" threshold="196" />
      <horizontal>
        <sub>
          <mul>
            <sub>
              <add>
                <segment_id />
                <const value="0.3767654177804076" />
              </add>
              <add>
                <sub>
                  <const value="1.6421767264871894" />
                  <pi />
                </sub>
                <time />
              </add>
            </sub>
            <cos>
              <div>
                <mul>
                  <sub>
                    <add>
                      <cos>
                        <add>
                          <add>
                            <time />
                            <const value="1.7127061437411215" />
                          </add>
                          <const value="0.46729554473587886" />
                        </add>
                      </cos>
                      <const value="0.3767654177804076" />
                    </add>
                    <const value="1.4147198127897056" />
                  </sub>
                  <cos>
                    <cos>
                      <segment_id />
                    </cos>
                  </cos>
                </mul>
                <cos>
                  <cos>
                    <sub>
                      <time />
                      <pi />
                    </sub>
                  </cos>
                </cos>
              </div>
            </cos>
          </mul>
          <segment_id />
        </sub>
      </horizontal>
      <vertical>
        <sin>
          <mul>
            <sin>
              <sub>
                <sin>
                  <cos>
                    <cos>
                      <mul>
                        <sin>
                          <time />
                        </sin>
                        <const value="1.3600173107653069" />
                      </mul>
                    </cos>
                  </cos>
                </sin>
                <time />
              </sub>
            </sin>
            <sub>
              <pi />
              <const value="1.57524260422538" />
            </sub>
          </mul>
        </sin>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="4" fitness="22.99619897118374" generation="0" index="133" scene="corridor" terrain="smooth" map_seed="1" trial_seeds="8916988993113161155">
    <genome version="2">
      <lrf orientation="13" range="181" threshold="0" />
      <horizontal>
        <sin>
          <sin>
            <mul>
              <sin>
                <segment_id />
              </sin>
              <div>
                <segment_id />
                <lrf />
              </div>
            </mul>
          </sin>
        </sin>
      </horizontal>
      <vertical>
        <div>
          <sub>
            <cos>
              <div>
                <segment_id />
                <lrf />
              </div>
            </cos>
            <div>
              <div>
                <adf />
                <time />
              </div>
              <cos>
                <adf />
              </cos>
            </div>
          </sub>
          <sin>
            <mul>
              <mul>
                <adf />
                <time />
              </mul>
              <mul>
                <time />
                <lrf />
              </mul>
            </mul>
          </sin>
        </div>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="5" fitness="22.51134848947785" generation="0" index="162" scene="corridor" terrain="smooth" map_seed="1" trial_seeds="8916988993113161155">
    <genome version="2">
      <lrf orientation="46" range="218" threshold="189" />
      <horizontal>
        <sub>
          <mul>
            <cos>
              <lrf />
            </cos>
            <sin>
              <time />
            </sin>
          </mul>
          <sin>
            <sin>
              <segment_id />
            </sin>
          </sin>
        </sub>
      </horizontal>
      <vertical>
        <mul>
          <sub>
            <sub>
              <time />
              <const value="0.6738415729426603" />
            </sub>
            <mul>
              <adf />
              <segment_id />
            </mul>
          </sub>
          <add>
            <mul>
              <pi />
              <pi />
            </mul>
            <div>
              <time />
              <adf />
            </div>
          </add>
        </mul>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="6" fitness="22.198654704302804" generation="0" index="63" scene="corridor" terrain="smooth" map_seed="1" trial_seeds="8916988993113161155">
    <genome version="2">
      <lrf orientation="237" range="28" threshold="126" />
      <horizontal>
        <cos>
          <cos>
            <sub>
              <add>
                <const value="1.9994359503501118" />
                <const value="0.08817418023197021" />
              </add>
              <cos>
                <time />
              </cos>
            </sub>
          </cos>
        </cos>
      </horizontal>
      <vertical>
        <sin>
          <add>
            <cos>
              <sub>
                <time />
                <const value="0.958673041956692" />
              </sub>
            </cos>
            <div>
              <sub>
                <segment_id />
                <pi />
              </sub>
              <cos>
                <pi />
              </cos>
            </div>
          </add>
        </sin>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="7" fitness="21.75202499335089" generation="0" index="4" scene="corridor" terrain="smooth" map_seed="1" trial_seeds="8916988993113161155">
    <genome version="2">
      <lrf orientation="198" range="109" threshold="0" />
      <horizontal>
        <add>
          <div>
            <time />
            <cos>
              <sub>
                <sin>
                  <div>
                    <sin>
                      <sub>
                        <cos>
                          <sub>
                            <time />
                            <cos>
                              <segment_id />
                            </cos>
                          </sub>
                        </cos>
                        <sub>
                          <cos>
                            <sub>
                              <time />
                              <pi />
                            </sub>
                          </cos>
                          <div>
                            <sin>
                              <sub>
                                <cos>
                                  <add>
                                    <const value="1.4147198127897056" />
                                    <segment_id />
                                  </add>
                                </cos>
                                <sin>
                                  <add>
                                    <const value="1.4147198127897056" />
                                    <segment_id />
                                  </add>
                                </sin>
                              </sub>
                            </sin>
                            <sin>
                              <div>
                                <pi />
                                <const value="0.3767654177804076" />
                              </div>
                            </sin>
                          </div>
                        </sub>
                      </sub>
                    </sin>
                    <sin>
                      <div>
                        <pi />
                        <const value="0.3767654177804076" />
                      </div>
                    </sin>
                  </div>
                </sin>
                <time />
              </sub>
            </cos>
          </div>
          <add>
            <sub>
              <div>
                <sin>
                  <sub>
                    <cos>
                      <sub>
                        <time />
                        <pi />
                      </sub>
                    </cos>
                    <sub>
                      <cos>
                        <sub>
                          <time />
                          <pi />
                        </sub>
                      </cos>
                      <sin>
                        <time />
                      </sin>
                    </sub>
                  </sub>
                </sin>
                <sin>
                  <div>
                    <pi />
                    <const value="0.3767654177804076" />
                  </div>
                </sin>
              </div>
              <segment_id />
            </sub>
            <sub>
              <const value="1.6421767264871894" />
              <pi />
            </sub>
          </add>
        </add>
      </horizontal>
      <vertical>
        <mul>
          <sin>
            <sin>
              <cos>
                <sin>
                  <sin>
                    <time />
                  </sin>
                </sin>
              </cos>
            </sin>
          </sin>
          <const value="1.3600173107653069" />
        </mul>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="8" fitness="21.264927427358213" generation="0" index="191" scene="corridor" terrain="smooth" map_seed="1" trial_seeds="8916988993113161155">
    <genome version="2">
      <lrf orientation="125" range="129" threshold="234" />
      <horizontal>
        <mul>
          <cos>
            <time />
          </cos>
          <sub>
            <time />
            <pi />
          </sub>
        </mul>
      </horizontal>
      <vertical>
        <add>
          <sub>
            <adf />
            <lrf />
          </sub>
          <cos>
            <adf />
          </cos>
        </add>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="9" fitness="20.914802648281217" generation="0" index="173" scene="corridor" terrain="smooth" map_seed="1" trial_seeds="8916988993113161155">
    <genome version="2">
      <lrf orientation="77" range="200" threshold="115" />
      <horizontal>
        <cos>
          <mul>
            <sub>
              <sin>
                <time />
              </sin>
              <sin>
                <pi />
              </sin>
            </sub>
            <add>
              <sub>
                <time />
                <pi />
              </sub>
              <div>
                <lrf />
                <pi />
              </div>
            </add>
          </mul>
        </cos>
      </horizontal>
      <vertical>
        <add>
          <sub>
            <cos>
              <sin>
                <adf />
              </sin>
            </cos>
            <cos>
              <sin>
                <pi />
              </sin>
            </cos>
          </sub>
          <div>
            <add>
              <mul>
                <const value="0.5363190337788515" />
                <const value="1.63463277270666" />
              </mul>
              <mul>
                <adf />
                <lrf />
              </mul>
            </add>
            <div>
              <div>
                <segment_id />
                <adf />
              </div>
              <cos>
                <lrf />
              </cos>
            </div>
          </div>
        </add>
      </vertical>
    </genome>
  </entry>
  <entry stage="1" rank="0" fitness="71.44640104040326" generation="8" index="2" scene="plain" terrain="smooth" map_seed="1" trial_seeds="11816785190637457350">
    <genome version="2">
      <lrf orientation="59" range="145" threshold="90" />
      <horizontal>
        <sin>
          <sin>
            <add>
              <segment_id />
              <time />
            </add>
          </sin>
        </sin>
      </horizontal>
      <vertical>
        <mul>
          <sub>
            <sub>
              <div>
                <cos>
                  <segment_id />
                </cos>
                <mul>
                  <const value="1.4913350271280195" />
                  <pi />
                </mul>
              </div>
              <div>
                <sub>
                  <segment_id />
                  <time />
                </sub>
                <sin>
                  <adf />
                </sin>
              </div>
            </sub>
            <mul>
              <sin>
                <cos>
                  <time />
                </cos>
              </sin>
              <cos>
                <sin>
                  <time />
                </sin>
              </cos>
            </mul>
          </sub>
          <div>
            <sin>
              <add>
                <sub>
                  <segment_id />
                  <adf />
                </sub>
                <div>
                  <adf />
                  <segment_id />
                </div>
              </add>
            </sin>
            <add>
              <cos>
                <sub>
                  <pi />
                  <const value="1.57524260422538" />
                </sub>
              </cos>
              <cos>
                <mul>
                  <pi />
                  <time />
                </mul>
              </cos>
            </add>
          </div>
        </mul>
      </vertical>
    </genome>
  </entry>
  <entry stage="1" rank="1" fitness="63.76766746198509" generation="14" index="0" scene="plain" terrain="smooth" map_seed="1" trial_seeds="4900090978991094320">
    <genome version="2">
      <lrf orientation="59" range="145" threshold="90" />
      <horizontal>
        <sin>
          <sin>
            <sub>
              <segment_id />
              <time />
            </sub>
          </sin>
        </sin>
      </horizontal>
      <vertical>
        <mul>
          <sub>
            <sub>
              <div>
                <cos>
                  <segment_id />
                </cos>
                <mul>
                  <const value="1.4913350271280195" />
                  <pi />
                </mul>
              </div>
              <cos>
                <add>
                  <mul>
                    <cos>
                      <const value="1.3600173107653069" />
                    </cos>
                    <mul>
                      <cos>
                        <segment_id />
                      </cos>
                      <cos>
                        <pi />
                      </cos>
                    </mul>
                  </mul>
                  <mul>
                    <mul>
                      <time />
                      <pi />
                    </mul>
                    <cos>
                      <adf />
                    </cos>
                  </mul>
                </add>
              </cos>
            </sub>
            <mul>
              <sin>
                <cos>
                  <time />
                </cos>
              </sin>
              <sin>
                <adf />
              </sin>
            </mul>
          </sub>
          <div>
            <sin>
              <add>
                <sub>
                  <segment_id />
                  <adf />
                </sub>
                <div>
                  <adf />
                  <segment_id />
                </div>
              </add>
            </sin>
            <add>
              <cos>
                <sub>
                  <pi />
                  <adf />
                </sub>
              </cos>
              <cos>
                <mul>
                  <pi />
                  <time />
                </mul>
              </cos>
            </add>
          </div>
        </mul>
      </vertical>
    </genome>
  </entry>
  <entry stage="1" rank="2" fitness="55.643767620740064" generation="10" index="77" scene="plain" terrain="smooth" map_seed="1" trial_seeds="97035171296451173">
    <genome version="2">
      <lrf orientation="59" range="145" threshold="90" />
      <horizontal>
        <sin>
          <sub>
            <segment_id />
            <time />
          </sub>
        </sin>
      </horizontal>
      <vertical>
        <mul>
          <sub>
            <sub>
              <div>
                <cos>
                  <segment_id />
                </cos>
                <mul>
                  <const value="1.4913350271280195" />
                  <pi />
                </mul>
              </div>
              <div>
                <sub>
                  <segment_id />
                  <time />
                </sub>
                <sin>
                  <adf />
                </sin>
              </div>
            </sub>
            <mul>
              <sin>
                <cos>
                  <time />
                </cos>
              </sin>
              <cos>
                <sin>
                  <time />
                </sin>
              </cos>
            </mul>
          </sub>
          <div>
            <sin>
              <add>
                <sub>
                  <segment_id />
                  <adf />
                </sub>
                <div>
                  <adf />
                  <segment_id />
                </div>
              </add>
            </sin>
            <add>
              <cos>
                <sub>
                  <pi />
                  <const value="1.57524260422538" />
                </sub>
              </cos>
              <mul>
                <add>
                  <adf />
                  <adf />
                </add>
                <div>
                  <const value="1.971211968582261" />
                  <pi />
                </div>
              </mul>
            </add>
          </div>
        </mul>
      </vertical>
    </genome>
  </entry>
  <entry stage="1" rank="3" fitness="55.58271772370879" generation="12" index="39" scene="plain" terrain="smooth" map_seed="1" trial_seeds="8618145068632560752">
    <genome version="2">
      <lrf orientation="59" range="145" threshold="90" />
      <horizontal>
        <sin>
          <sin>
            <add>
              <segment_id />
              <time />
            </add>
          </sin>
        </sin>
      </horizontal>
      <vertical>
        <mul>
          <sub>
            <sub>
              <div>
                <cos>
                  <mul>
                    <div>
                      <div>
                        <sub>
                          <pi />
                          <const value="1.57524260422538" />
                        </sub>
                        <add>
                          <cos>
                            <cos>
                              <time />
                            </cos>
                          </cos>
                          <cos>
                            <mul>
                              <pi />
                              <time />
                            </mul>
                          </cos>
                        </add>
                      </div>
                      <adf />
                    </div>
                    <cos>
                      <pi />
                    </cos>
                  </mul>
                </cos>
                <mul>
                  <const value="1.4913350271280195" />
                  <pi />
                </mul>
              </div>
              <div>
                <sub>
                  <segment_id />
                  <time />
                </sub>
                <sin>
                  <adf />
                </sin>
              </div>
            </sub>
            <mul>
              <sin>
                <cos>
                  <add>
                    <adf />
                    <const value="1.2812074346550058" />
                  </add>
                </cos>
              </sin>
              <cos>
                <sin>
                  <time />
                </sin>
              </cos>
            </mul>
          </sub>
          <div>
            <sin>
              <add>
                <sub>
                  <segment_id />
                  <adf />
                </sub>
                <div>
                  <adf />
                  <segment_id />
                </div>
              </add>
            </sin>
            <add>
              <cos>
                <sub>
                  <pi />
                  <const value="1.57524260422538" />
                </sub>
              </cos>
              <cos>
                <mul>
                  <pi />
                  <time />
                </mul>
              </cos>
            </add>
          </div>
        </mul>
      </vertical>
    </genome>
  </entry>
  <entry stage="1" rank="4" fitness="54.80884799385648" generation="30" index="196" scene="plain" terrain="smooth" map_seed="1" trial_seeds="14935000713939613180">
    <genome version="2">
      <lrf orientation="198" range="109" threshold="0" />
      <horizontal>
        <add>
          <div>
            <div>
              <sin>
                <div>
                  <pi />
                  <const value="0.16058921010539273" />
                </div>
              </sin>
              <mul>
                <sub>
                  <mul>
                    <sub>
                      <add>
                        <segment_id />
                        <const value="0.3767654177804076" />
                      </add>
                      <add>
                        <segment_id />
                        <time />
                      </add>
                    </sub>
                    <cos>
                      <cos>
                        <segment_id />
                      </cos>
                    </cos>
                  </mul>
                  <segment_id />
                </sub>
                <pi />
              </mul>
            </div>
            <cos>
              <sub>
                <mul>
                  <const value="1.302429825061492" />
                  <pi />
                </mul>
                <sin>
                  <sub>
                    <cos>
                      <segment_id />
                    </cos>
                    <div>
                      <segment_id />
                      <time />
                    </div>
                  </sub>
                </sin>
              </sub>
            </cos>
          </div>
          <mul>
            <sub>
              <const value="1.6421767264871894" />
              <pi />
            </sub>
            <sub>
              <sin>
                <sub>
                  <time />
                  <segment_id />
                </sub>
              </sin>
              <cos>
                <add>
                  <pi />
                  <const value="0.5248961281699602" />
                </add>
              </cos>
            </sub>
          </mul>
        </add>
      </horizontal>
      <vertical>
        <cos>
          <mul>
            <mul>
              <cos>
                <segment_id />
              </cos>
              <cos>
                <sin>
                  <add>
                    <div>
                      <div>
                        <div>
                          <time />
                          <pi />
                        </div>
                        <add>
                          <add>
                            <cos>
                              <div>
                                <sin>
                                  <time />
                                </sin>
                                <const value="0.2214324532999663" />
                              </div>
                            </cos>
                            <cos>
                              <mul>
                                <pi />
                                <time />
                              </mul>
                            </cos>
                          </add>
                          <cos>
                            <mul>
                              <pi />
                              <time />
                            </mul>
                          </cos>
                        </add>
                      </div>
                      <adf />
                    </div>
                    <const value="1.038337336138166" />
                  </add>
                </sin>
              </cos>
            </mul>
            <div>
              <sin>
                <cos>
                  <mul>
                    <pi />
                    <time />
                  </mul>
                </cos>
              </sin>
              <cos>
                <sub>
                  <segment_id />
                  <time />
                </sub>
              </cos>
            </div>
          </mul>
        </cos>
      </vertical>
    </genome>
  </entry>
  <entry stage="1" rank="5" fitness="47.56211057781401" generation="10" index="1" scene="plain" terrain="smooth" map_seed="1" trial_seeds="97035171296451173">
    <genome version="2">
      <lrf orientation="198" range="109" threshold="0" />
      <horizontal>
        <add>
          <div>
            <div>
              <sin>
                <div>
                  <pi />
                  <const value="0.16058921010539273" />
                </div>
              </sin>
              <mul>
                <mul>
                  <add>
                    <pi />
                    <pi />
                  </add>
                  <cos>
                    <time />
                  </cos>
                </mul>
                <pi />
              </mul>
            </div>
            <cos>
              <sub>
                <mul>
                  <const value="1.302429825061492" />
                  <pi />
                </mul>
                <sin>
                  <time />
                </sin>
              </sub>
            </cos>
          </div>
          <mul>
            <sin>
              <cos>
                <add>
                  <pi />
                  <const value="0.5248961281699602" />
                </add>
              </cos>
            </sin>
            <sub>
              <sin>
                <sub>
                  <time />
                  <pi />
                </sub>
              </sin>
              <div>
                <cos>
                  <pi />
                </cos>
                <cos>
                  <time />
                </cos>
              </div>
            </sub>
          </mul>
        </add>
      </horizontal>
      <vertical>
        <sin>
          <cos>
            <sub>
              <sub>
                <pi />
                <adf />
              </sub>
              <segment_id />
            </sub>
          </cos>
        </sin>
      </vertical>
    </genome>
  </entry>
  <entry stage="1" rank="6" fitness="47.09403690450809" generation="9" index="97" scene="plain" terrain="smooth" map_seed="1" trial_seeds="1348955433176824951">
    <genome version="2">
      <lrf orientation="235" range="168" threshold="119" />
      <horizontal>
        <sin>
          <sin>
            <add>
              <segment_id />
              <time />
            </add>
          </sin>
        </sin>
      </horizontal>
      <vertical>
        <cos>
          <mul>
            <div>
              <time />
              <const value="0.8106422089845069" />
            </div>
            <const value="1.687918258353236" />
          </mul>
        </cos>
      </vertical>
    </genome>
  </entry>
  <entry stage="1" rank="7" fitness="43.42146915392302" generation="7" index="103" scene="plain" terrain="smooth" map_seed="1" trial_seeds="10633863276256421349">
    <genome version="2">
      <lrf orientation="235" range="168" threshold="119" />
      <horizontal>
        <mul>
          <sin>
            <add>
              <pi />
              <const value="0.1832664623970397" />
            </add>
          </sin>
          <sub>
            <const value="1.3850448084123845" />
            <const value="1.9683770248273433" />
          </sub>
        </mul>
      </horizontal>
      <vertical>
        <cos>
          <add>
            <mul>
              <cos>
                <const value="1.3600173107653069" />
              </cos>
              <mul>
                <cos>
                  <segment_id />
                </cos>
                <cos>
                  <pi />
                </cos>
              </mul>
            </mul>
            <mul>
              <mul>
                <time />
                <pi />
              </mul>
              <cos>
                <adf />
              </cos>
            </mul>
          </add>
        </cos>
      </vertical>
    </genome>
  </entry>
  <entry stage="1" rank="8" fitness="42.416140820632286" generation="32" index="103" scene="plain" terrain="smooth" map_seed="1" trial_seeds="7534188295583471400">
    <genome version="2">
      <lrf orientation="198" range="109" threshold="0" />
      <horizontal>
        <cos>
          <segment_id />
        </cos>
      </horizontal>
      <vertical>
        <cos>
          <mul>
            <mul>
              <sin>
                <time />
              </sin>
              <const value="1.3600173107653069" />
            </mul>
            <const value="1.687918258353236" />
          </mul>
        </cos>
      </vertical>
    </genome>
  </entry>
  <entry stage="1" rank="9" fitness="42.26406118065761" generation="14" index="134" scene="plain" terrain="smooth" map_seed="1" trial_seeds="4900090978991094320">
    <genome version="2">
      <lrf orientation="59" range="145" threshold="90" />
      <horizontal>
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
      </horizontal>
      <vertical>
        <mul>
          <sub>
            <sub>
              <div>
                <cos>
                  <segment_id />
                </cos>
                <mul>
                  <const value="1.4913350271280195" />
                  <pi />
                </mul>
              </div>
              <div>
                <sub>
                  <segment_id />
                  <time />
                </sub>
                <sin>
                  <adf />
                </sin>
              </div>
            </sub>
            <mul>
              <sin>
                <cos>
                  <time />
                </cos>
              </sin>
              <cos>
                <sin>
                  <time />
                </sin>
              </cos>
            </mul>
          </sub>
          <div>
            <sin>
              <sub>
                <pi />
                <time />
              </sub>
            </sin>
            <add>
              <cos>
                <sub>
                  <pi />
                  <const value="1.57524260422538" />
                </sub>
              </cos>
              <cos>
                <mul>
                  <pi />
                  <time />
                </mul>
              </cos>
            </add>
          </div>
        </mul>
      </vertical>
    </genome>
  </entry>
</hall_of_fame>
