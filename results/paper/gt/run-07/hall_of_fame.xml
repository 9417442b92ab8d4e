<?xml version="1.0" encoding="UTF-8"?>
<hall_of_fame version="1" size="10" aggregate="mean">
  <entry stage="2" rank="0" fitness="120" generation="0" index="16" scene="corridor" terrain="smooth" map_seed="1" trial_seeds="4111534174084416893">
    <genome version="2">
      <lrf orientation="35" range="125" threshold="231" />
      <horizontal>
        <add>
          <sin>
            <sub>
              <sub>
                <segment_id />
                <time />
              </sub>
              <sub>
                <pi />
                <cos>
                  <sin>
                    <sin>
                      <sub>
                        <cos>
                          <pi />
                        </cos>
                        <sin>
                          <sin>
                            <add>
                              <cos>
                                <cos>
                                  <time />
                                </cos>
                              </cos>
                              <add>
                                <sin>
                                  <sin>
                                    <div>
                                      <sin>
                                        <sub>
                                          <const value="0.59388951995595" />
                                          <pi />
                                        </sub>
                                      </sin>
                                      <sin>
                                        <div>
                                          <pi />
                                          <time />
                                        </div>
                                      </sin>
                                    </div>
                                  </sin>
                                </sin>
                                <sin>
                                  <time />
                                </sin>
                              </add>
                            </add>
                          </sin>
                        </sin>
                      </sub>
                    </sin>
                  </sin>
                </cos>
              </sub>
            </sub>
          </sin>
          <mul>
            <lrf />
            <add>
              <cos>
                <const value="0.4031420834648827" />
              </cos>
              <cos>
                <mul>
                  <div>
                    <const value="1.933019122675133" />
                    <segment_id />
                  </div>
                  <div>
                    <lrf />
                    <sin>
                      <cos>
                        <cos>
                          <div>
                            <sin>
                              <lrf />
                            </sin>
                            <cos>
                              <cos>
                                <mul>
                                  <sin>
                                    <sin>
                                      <segment_id />
                                    </sin>
                                  </sin>
                                  <mul>
                                    <cos>
                                      <cos>
                                        <sub>
                                          <cos>
                                            <add>
                                              <lrf />
                                              <lrf />
                                            </add>
                                          </cos>
                                          <cos>
                                            <sub>
                                              <segment_id />
                                              <const value="1.826059064055732" />
                                            </sub>
                                          </cos>
                                        </sub>
                                      </cos>
                                    </cos>
                                    <cos>
                                      <pi />
                                    </cos>
                                  </mul>
                                </mul>
                              </cos>
                            </cos>
                          </div>
                        </cos>
                      </cos>
                    </sin>
                  </div>
                </mul>
              </cos>
            </add>
          </mul>
        </add>
      </horizontal>
      <vertical>
        <add>
          <sub>
            <div>
              <adf />
              <time />
            </div>
            <sin>
              <sin>
                <adf />
              </sin>
            </sin>
          </sub>
          <mul>
            <lrf />
            <add>
              <sub>
                <lrf />
                <time />
              </sub>
              <mul>
                <mul>
                  <lrf />
                  <pi />
                </mul>
                <cos>
                  <cos>
                    <const value="0.32913456108456085" />
                  </cos>
                </cos>
              </mul>
            </add>
          </mul>
        </add>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="1" fitness="120" generation="0" index="59" scene="corridor" terrain="smooth" map_seed="1" trial_seeds="4111534174084416893">
    <genome version="2">
      <lrf orientation="9" range="228" threshold="249" />
      <horizontal>
        <sub>
          <sin>
            <sub>
              <sub>
                <segment_id />
                <time />
              </sub>
              <sub>
                <pi />
                <cos>
                  <sin>
                    <sub>
                      <sub>
                        <segment_id />
                        <pi />
                      </sub>
                      <add>
                        <time />
                        <segment_id />
                      </add>
                    </sub>
                  </sin>
                </cos>
              </sub>
            </sub>
          </sin>
          <mul>
            <lrf />
            <add>
              <time />
              <cos>
                <add>
                  <div>
                    <const value="0.025564569904421797" />
                    <pi />
                  </div>
                  <mul>
                    <const value="1.2962012337159994" />
                    <sin>
                      <cos>
                        <mul>
                          <div>
                            <pi />
                            <time />
                          </div>
                          <sub>
                            <segment_id />
                            <time />
                          </sub>
                        </mul>
                      </cos>
                    </sin>
                  </mul>
                </add>
              </cos>
            </add>
          </mul>
        </sub>
      </horizontal>
      <vertical>
        <sub>
          <sub>
            <div>
              <sin>
                <adf />
              </sin>
              <pi />
            </div>
            <sin>
              <div>
                <sin>
                  <mul>
                    <time />
                    <adf />
                  </mul>
                </sin>
                <mul>
                  <time />
                  <adf />
                </mul>
              </div>
            </sin>
          </sub>
          <mul>
            <lrf />
            <sub>
              <pi />
              <add>
                <sub>
                  <cos>
                    <segment_id />
                  </cos>
                  <adf />
                </sub>
                <cos>
                  <add>
                    <cos>
                      <div>
                        <adf />
                        <lrf />
                      </div>
                    </cos>
                    <add>
                      <segment_id />
                      <const value="1.1963978074061958" />
                    </add>
                  </add>
                </cos>
              </add>
            </sub>
          </mul>
        </sub>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="2" fitness="120" generation="0" index="81" scene="corridor" terrain="smooth" map_seed="1" trial_seeds="4111534174084416893">
    <genome version="2">
      <lrf orientation="215" range="123" threshold="195" />
      <horizontal>
        <add>
          <sin>
            <sub>
              <sub>
                <segment_id />
                <time />
              </sub>
              <sub>
                <pi />
                <cos>
                  <sin>
                    <add>
                      <cos>
                        <sin>
                          <time />
                        </sin>
                      </cos>
                      <sin>
                        <sin>
                          <sub>
                            <sub>
                              <segment_id />
                              <time />
                            </sub>
                            <sub>
                              <pi />
                              <pi />
                            </sub>
                          </sub>
                        </sin>
                      </sin>
                    </add>
                  </sin>
                </cos>
              </sub>
            </sub>
          </sin>
          <mul>
            <lrf />
            <div>
              <const value="1.472435515522011" />
              <cos>
                <div>
                  <div>
                    <const value="0.8910119678828201" />
                    <const value="1.2851234116189314" />
                  </div>
                  <div>
                    <const value="1.5962535372901423" />
                    <sin>
                      <cos>
                        <sub>
                          <sin>
                            <cos>
                              <lrf />
                            </cos>
                          </sin>
                          <cos>
                            <cos>
                              <add>
                                <div>
                                  <pi />
                                  <const value="1.444798063586606" />
                                </div>
                                <mul>
                                  <time />
                                  <lrf />
                                </mul>
                              </add>
                            </cos>
                          </cos>
                        </sub>
                      </cos>
                    </sin>
                  </div>
                </div>
              </cos>
            </div>
          </mul>
        </add>
      </horizontal>
      <vertical>
        <add>
          <sub>
            <div>
              <adf />
              <time />
            </div>
            <sin>
              <sin>
                <adf />
              </sin>
            </sin>
          </sub>
          <mul>
            <lrf />
            <div>
              <segment_id />
              <div>
                <add>
                  <time />
                  <pi />
                </add>
                <cos>
                  <cos>
                    <pi />
                  </cos>
                </cos>
              </div>
            </div>
          </mul>
        </add>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="3" fitness="112.13398903204131" generation="0" index="106" scene="corridor" terrain="smooth" map_seed="1" trial_seeds="4111534174084416893">
    <genome version="2">
      <lrf orientation="112" range="81" threshold="243" />
      <horizontal>
        <add>
          <sin>
            <sub>
              <sub>
                <segment_id />
                <time />
              </sub>
              <sub>
                <pi />
                <cos>
                  <sin>
                    <sin>
                      <sub>
                        <cos>
                          <pi />
                        </cos>
                        <sin>
                          <sin>
                            <add>
                              <cos>
                                <cos>
                                  <time />
                                </cos>
                              </cos>
                              <add>
                                <sin>
                                  <sin>
                                    <div>
                                      <sin>
                                        <sub>
                                          <const value="0.59388951995595" />
                                          <pi />
                                        </sub>
                                      </sin>
                                      <sin>
                                        <div>
                                          <pi />
                                          <time />
                                        </div>
                                      </sin>
                                    </div>
                                  </sin>
                                </sin>
                                <sin>
                                  <time />
                                </sin>
                              </add>
                            </add>
                          </sin>
                        </sin>
                      </sub>
                    </sin>
                  </sin>
                </cos>
              </sub>
            </sub>
          </sin>
          <mul>
            <lrf />
            <sub>
              <add>
                <pi />
                <time />
              </add>
              <cos>
                <add>
                  <div>
                    <lrf />
                    <segment_id />
                  </div>
                  <add>
                    <lrf />
                    <sin>
                      <cos>
                        <cos>
                          <div>
                            <sin>
                              <time />
                            </sin>
                            <cos>
                              <cos>
                                <div>
                                  <sin>
                                    <sin>
                                      <segment_id />
                                    </sin>
                                  </sin>
                                  <mul>
                                    <cos>
                                      <cos>
                                        <sub>
                                          <cos>
                                            <mul>
                                              <segment_id />
                                              <time />
                                            </mul>
                                          </cos>
                                          <cos>
                                            <add>
                                              <const value="1.4646686110860392" />
                                              <lrf />
                                            </add>
                                          </cos>
                                        </sub>
                                      </cos>
                                    </cos>
                                    <cos>
                                      <const value="0.6533841992716956" />
                                    </cos>
                                  </mul>
                                </div>
                              </cos>
                            </cos>
                          </div>
                        </cos>
                      </cos>
                    </sin>
                  </add>
                </add>
              </cos>
            </sub>
          </mul>
        </add>
      </horizontal>
      <vertical>
        <add>
          <sub>
            <div>
              <adf />
              <time />
            </div>
            <sin>
              <sin>
                <adf />
              </sin>
            </sin>
          </sub>
          <mul>
            <lrf />
            <add>
              <segment_id />
              <mul>
                <mul>
                  <time />
                  <lrf />
                </mul>
                <cos>
                  <cos>
                    <segment_id />
                  </cos>
                </cos>
              </mul>
            </add>
          </mul>
        </add>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="4" fitness="100.88219212529329" generation="0" index="49" scene="corridor" terrain="smooth" map_seed="1" trial_seeds="4111534174084416893">
    <genome version="2">
      <lrf orientation="149" range="49" threshold="247" />
      <horizontal>
        <sub>
          <sin>
            <sub>
              <sub>
                <segment_id />
                <time />
              </sub>
              <sub>
                <pi />
                <cos>
                  <sin>
                    <sub>
                      <sin>
                        <mul>
                          <const value="1.4018315591148758" />
                          <pi />
                        </mul>
                      </sin>
                      <sin>
                        <div>
                          <time />
                          <time />
                        </div>
                      </sin>
                    </sub>
                  </sin>
                </cos>
              </sub>
            </sub>
          </sin>
          <mul>
            <lrf />
            <mul>
              <sub>
                <lrf />
                <lrf />
              </sub>
              <cos>
                <mul>
                  <mul>
                    <time />
                    <const value="0.4791171228480027" />
                  </mul>
                  <mul>
                    <const value="1.5887724497027498" />
                    <sin>
                      <cos>
                        <mul>
                          <cos>
                            <sub>
                              <time />
                              <time />
                            </sub>
                          </cos>
                          <cos>
                            <mul>
                              <lrf />
                              <const value="0.509314650938592" />
                            </mul>
                          </cos>
                        </mul>
                      </cos>
                    </sin>
                  </mul>
                </mul>
              </cos>
            </mul>
          </mul>
        </sub>
      </horizontal>
      <vertical>
        <sub>
          <sub>
            <div>
              <div>
                <sin>
                  <div>
                    <pi />
                    <mul>
                      <const value="1.7435128283206762" />
                      <pi />
                    </mul>
                  </div>
                </sin>
                <mul>
                  <time />
                  <adf />
                </mul>
              </div>
              <pi />
            </div>
            <sin>
              <sin>
                <adf />
              </sin>
            </sin>
          </sub>
          <mul>
            <lrf />
            <div>
              <segment_id />
              <div>
                <mul>
                  <add>
                    <cos>
                      <mul>
                        <segment_id />
                        <sub>
                          <lrf />
                          <adf />
                        </sub>
                      </mul>
                    </cos>
                    <sub>
                      <segment_id />
                      <segment_id />
                    </sub>
                  </add>
                  <lrf />
                </mul>
                <cos>
                  <cos>
                    <time />
                  </cos>
                </cos>
              </div>
            </div>
          </mul>
        </sub>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="5" fitness="100.57072281873637" generation="0" index="157" scene="corridor" terrain="smooth" map_seed="1" trial_seeds="4111534174084416893">
    <genome version="2">
      <lrf orientation="247" range="228" threshold="214" />
      <horizontal>
        <sub>
          <sin>
            <sub>
              <sub>
                <segment_id />
                <time />
              </sub>
              <sub>
                <pi />
                <cos>
                  <sin>
                    <sub>
                      <sin>
                        <mul>
                          <const value="1.4018315591148758" />
                          <pi />
                        </mul>
                      </sin>
                      <sin>
                        <div>
                          <time />
                          <time />
                        </div>
                      </sin>
                    </sub>
                  </sin>
                </cos>
              </sub>
            </sub>
          </sin>
          <mul>
            <lrf />
            <sub>
              <segment_id />
              <cos>
                <div>
                  <div>
                    <const value="0.9895255804387824" />
                    <lrf />
                  </div>
                  <mul>
                    <lrf />
                    <sin>
                      <cos>
                        <mul>
                          <cos>
                            <div>
                              <pi />
                              <time />
                            </div>
                          </cos>
                          <cos>
                            <sub>
                              <lrf />
                              <lrf />
                            </sub>
                          </cos>
                        </mul>
                      </cos>
                    </sin>
                  </mul>
                </div>
              </cos>
            </sub>
          </mul>
        </sub>
      </horizontal>
      <vertical>
        <sub>
          <sub>
            <div>
              <div>
                <sin>
                  <div>
                    <pi />
                    <mul>
                      <const value="1.7435128283206762" />
                      <pi />
                    </mul>
                  </div>
                </sin>
                <mul>
                  <time />
                  <adf />
                </mul>
              </div>
              <pi />
            </div>
            <sin>
              <sin>
                <adf />
              </sin>
            </sin>
          </sub>
          <mul>
            <lrf />
            <mul>
              <sin>
                <segment_id />
              </sin>
              <div>
                <sub>
                  <sub>
                    <cos>
                      <sub>
                        <lrf />
                        <div>
                          <time />
                          <segment_id />
                        </div>
                      </sub>
                    </cos>
                    <add>
                      <segment_id />
                      <time />
                    </add>
                  </sub>
                  <segment_id />
                </sub>
                <cos>
                  <cos>
                    <const value="0.02145706263155822" />
                  </cos>
                </cos>
              </div>
            </mul>
          </mul>
        </sub>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="6" fitness="97.79371038948312" generation="0" index="170" scene="corridor" terrain="smooth" map_seed="1" trial_seeds="4111534174084416893">
    <genome version="2">
      <lrf orientation="139" range="245" threshold="59" />
      <horizontal>
        <sub>
          <sin>
            <sub>
              <sub>
                <segment_id />
                <time />
              </sub>
              <mul>
                <const value="1.4018315591148758" />
                <pi />
              </mul>
            </sub>
          </sin>
          <mul>
            <lrf />
            <mul>
              <lrf />
              <cos>
                <add>
                  <add>
                    <lrf />
                    <lrf />
                  </add>
                  <sub>
                    <segment_id />
                    <const value="0.9000966749091257" />
                  </sub>
                </add>
              </cos>
            </mul>
          </mul>
        </sub>
      </horizontal>
      <vertical>
        <sub>
          <sub>
            <div>
              <div>
                <sin>
                  <div>
                    <pi />
                    <mul>
                      <const value="1.7435128283206762" />
                      <pi />
                    </mul>
                  </div>
                </sin>
                <mul>
                  <time />
                  <adf />
                </mul>
              </div>
              <pi />
            </div>
            <sin>
              <sin>
                <adf />
              </sin>
            </sin>
          </sub>
          <mul>
            <lrf />
            <add>
              <lrf />
              <mul>
                <mul>
                  <mul>
                    <cos>
                      <mul>
                        <const value="1.0673239886284953" />
                        <div>
                          <segment_id />
                          <segment_id />
                        </div>
                      </mul>
                    </cos>
                    <sub>
                      <const value="1.6579721576577622" />
                      <pi />
                    </sub>
                  </mul>
                  <adf />
                </mul>
                <cos>
                  <cos>
                    <segment_id />
                  </cos>
                </cos>
              </mul>
            </add>
          </mul>
        </sub>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="7" fitness="96.54708401256549" generation="0" index="174" scene="corridor" terrain="smooth" map_seed="1" trial_seeds="4111534174084416893">
    <genome version="2">
      <lrf orientation="153" range="0" threshold="96" />
      <horizontal>
        <sub>
          <sin>
            <sub>
              <sub>
                <segment_id />
                <time />
              </sub>
              <cos>
                <cos>
                  <pi />
                </cos>
              </cos>
            </sub>
          </sin>
          <mul>
            <lrf />
            <div>
              <mul>
                <const value="1.1084459461820355" />
                <pi />
              </mul>
              <cos>
                <mul>
                  <mul>
                    <const value="0.18317578711589544" />
                    <lrf />
                  </mul>
                  <sin>
                    <sin>
                      <const value="1.481314057249489" />
                    </sin>
                  </sin>
                </mul>
              </cos>
            </div>
          </mul>
        </sub>
      </horizontal>
      <vertical>
        <sub>
          <div>
            <sin>
              <adf />
            </sin>
            <mul>
              <const value="1.7435128283206762" />
              <pi />
            </mul>
          </div>
          <mul>
            <lrf />
            <mul>
              <const value="1.7824881641778325" />
              <mul>
                <cos>
                  <segment_id />
                </cos>
                <div>
                  <pi />
                  <lrf />
                </div>
              </mul>
            </mul>
          </mul>
        </sub>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="8" fitness="94.89263472508362" generation="0" index="47" scene="corridor" terrain="smooth" map_seed="1" trial_seeds="4111534174084416893">
    <genome version="2">
      <lrf orientation="128" range="161" threshold="44" />
      <horizontal>
        <add>
          <sin>
            <sub>
              <sub>
                <segment_id />
                <time />
              </sub>
              <sub>
                <pi />
                <cos>
                  <sin>
                    <sub>
                      <sub>
                        <segment_id />
                        <pi />
                      </sub>
                      <add>
                        <time />
                        <segment_id />
                      </add>
                    </sub>
                  </sin>
                </cos>
              </sub>
            </sub>
          </sin>
          <mul>
            <lrf />
            <sub>
              <cos>
                <segment_id />
              </cos>
              <cos>
                <mul>
                  <div>
                    <lrf />
                    <pi />
                  </div>
                  <div>
                    <segment_id />
                    <sin>
                      <cos>
                        <add>
                          <div>
                            <pi />
                            <segment_id />
                          </div>
                          <sub>
                            <const value="0.8707482422092108" />
                            <time />
                          </sub>
                        </add>
                      </cos>
                    </sin>
                  </div>
                </mul>
              </cos>
            </sub>
          </mul>
        </add>
      </horizontal>
      <vertical>
        <add>
          <sub>
            <div>
              <sin>
                <adf />
              </sin>
              <pi />
            </div>
            <sin>
              <div>
                <sin>
                  <mul>
                    <time />
                    <adf />
                  </mul>
                </sin>
                <mul>
                  <time />
                  <adf />
                </mul>
              </div>
            </sin>
          </sub>
          <mul>
            <lrf />
            <mul>
              <pi />
              <mul>
                <sub>
                  <cos>
                    <const value="1.3529711976109573" />
                  </cos>
                  <time />
                </sub>
                <cos>
                  <add>
                    <cos>
                      <add>
                        <pi />
                        <pi />
                      </add>
                    </cos>
                    <add>
                      <segment_id />
                      <time />
                    </add>
                  </add>
                </cos>
              </mul>
            </mul>
          </mul>
        </add>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="9" fitness="90.43053314054546" generation="0" index="62" scene="corridor" terrain="smooth" map_seed="1" trial_seeds="4111534174084416893">
    <genome version="2">
      <lrf orientation="62" range="61" threshold="81" />
      <horizontal>
        <add>
          <sin>
            <sub>
              <sub>
                <segment_id />
                <time />
              </sub>
              <mul>
                <const value="1.4018315591148758" />
                <pi />
              </mul>
            </sub>
          </sin>
          <mul>
            <lrf />
            <mul>
              <const value="0.9800355633181015" />
              <cos>
                <div>
                  <mul>
                    <lrf />
                    <segment_id />
                  </mul>
                  <add>
                    <lrf />
                    <lrf />
                  </add>
                </div>
              </cos>
            </mul>
          </mul>
        </add>
      </horizontal>
      <vertical>
        <add>
          <sub>
            <div>
              <div>
                <sin>
                  <div>
                    <pi />
                    <mul>
                      <const value="1.7435128283206762" />
                      <pi />
                    </mul>
                  </div>
                </sin>
                <mul>
                  <time />
                  <adf />
                </mul>
              </div>
              <pi />
            </div>
            <sin>
              <sin>
                <adf />
              </sin>
            </sin>
          </sub>
          <mul>
            <lrf />
            <mul>
              <adf />
              <add>
                <sub>
                  <add>
                    <cos>
                      <sub>
                        <lrf />
                        <sub>
                          <segment_id />
                          <time />
                        </sub>
                      </sub>
                    </cos>
                    <add>
                      <segment_id />
                      <segment_id />
                    </add>
                  </add>
                  <adf />
                </sub>
                <cos>
                  <cos>
                    <time />
                  </cos>
                </cos>
              </add>
            </mul>
          </mul>
        </add>
      </vertical>
    </genome>
  </entry>
</hall_of_fame>
