<?xml version="1.0" encoding="UTF-8"?>
<hall_of_fame version="1" size="10" aggregate="mean">
  <entry stage="2" rank="0" fitness="107.65144375295085" generation="0" index="2" scene="corridor" terrain="smooth" map_seed="1" trial_seeds="11914373513767360167">
    <genome version="2">
      <lrf orientation="49" range="237" threshold="188" />
      <horizontal>
        <div>
          <sin>
            <sub>
              <div>
                <sin>
                  <sub>
                    <div>
                      <div>
                        <add>
                          <pi />
                          <const value="1.5055822422672496" />
                        </add>
                        <add>
                          <time />
                          <segment_id />
                        </add>
                      </div>
                      <div>
                        <sub>
                          <pi />
                          <pi />
                        </sub>
                        <sub>
                          <const value="0.7817984849823265" />
                          <const value="0.8308781423624652" />
                        </sub>
                      </div>
                    </div>
                    <div>
                      <add>
                        <time />
                        <segment_id />
                      </add>
                      <mul>
                        <time />
                        <sub>
                          <pi />
                          <time />
                        </sub>
                      </mul>
                    </div>
                  </sub>
                </sin>
                <div>
                  <sub>
                    <pi />
                    <pi />
                  </sub>
                  <segment_id />
                </div>
              </div>
              <div>
                <sub>
                  <sub>
                    <pi />
                    <time />
                  </sub>
                  <cos>
                    <time />
                  </cos>
                </sub>
                <mul>
                  <time />
                  <sub>
                    <pi />
                    <time />
                  </sub>
                </mul>
              </div>
            </sub>
          </sin>
          <sin>
            <add>
              <sub>
                <pi />
                <segment_id />
              </sub>
              <add>
                <pi />
                <time />
              </add>
            </add>
          </sin>
        </div>
      </horizontal>
      <vertical>
        <sub>
          <sub>
            <sub>
              <sub>
                <const value="0.39004797758590337" />
                <sin>
                  <pi />
                </sin>
              </sub>
              <adf />
            </sub>
            <adf />
          </sub>
          <mul>
            <adf />
            <segment_id />
          </mul>
        </sub>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="1" fitness="96.78516032947219" generation="0" index="4" scene="corridor" terrain="smooth" map_seed="1" trial_seeds="11914373513767360167">
    <genome version="2">
      <lrf orientation="49" range="237" threshold="188" />
      <horizontal>
        <div>
          <sin>
            <sub>
              <div>
                <sin>
                  <sub>
                    <div>
                      <div>
                        <add>
                          <pi />
                          <const value="1.5055822422672496" />
                        </add>
                        <add>
                          <time />
                          <segment_id />
                        </add>
                      </div>
                      <div>
                        <sub>
                          <pi />
                          <pi />
                        </sub>
                        <sub>
                          <const value="0.7817984849823265" />
                          <const value="0.8308781423624652" />
                        </sub>
                      </div>
                    </div>
                    <div>
                      <sub>
                        <sub>
                          <pi />
                          <time />
                        </sub>
                        <cos>
                          <time />
                        </cos>
                      </sub>
                      <cos>
                        <sub>
                          <time />
                          <segment_id />
                        </sub>
                      </cos>
                    </div>
                  </sub>
                </sin>
                <div>
                  <sub>
                    <pi />
                    <pi />
                  </sub>
                  <segment_id />
                </div>
              </div>
              <div>
                <sub>
                  <sub>
                    <pi />
                    <time />
                  </sub>
                  <cos>
                    <time />
                  </cos>
                </sub>
                <mul>
                  <time />
                  <sub>
                    <pi />
                    <time />
                  </sub>
                </mul>
              </div>
            </sub>
          </sin>
          <sin>
            <add>
              <sub>
                <pi />
                <segment_id />
              </sub>
              <add>
                <pi />
                <time />
              </add>
            </add>
          </sin>
        </div>
      </horizontal>
      <vertical>
        <sub>
          <const value="0.39004797758590337" />
          <adf />
        </sub>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="2" fitness="74.93062700044001" generation="0" index="47" scene="corridor" terrain="smooth" map_seed="1" trial_seeds="11914373513767360167">
    <genome version="2">
      <lrf orientation="205" range="90" threshold="249" />
      <horizontal>
        <sub>
          <mul>
            <pi />
            <cos>
              <time />
            </cos>
          </mul>
          <sub>
            <segment_id />
            <const value="1.8566749855464022" />
          </sub>
        </sub>
      </horizontal>
      <vertical>
        <cos>
          <time />
        </cos>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="3" fitness="55.71936831967304" generation="0" index="5" scene="corridor" terrain="smooth" map_seed="1" trial_seeds="11914373513767360167">
    <genome version="2">
      <lrf orientation="49" range="237" threshold="188" />
      <horizontal>
        <div>
          <sin>
            <sub>
              <div>
                <sin>
                  <sub>
                    <div>
                      <div>
                        <add>
                          <pi />
                          <const value="1.5055822422672496" />
                        </add>
                        <add>
                          <time />
                          <segment_id />
                        </add>
                      </div>
                      <div>
                        <sub>
                          <pi />
                          <pi />
                        </sub>
                        <sub>
                          <const value="0.7817984849823265" />
                          <const value="0.8308781423624652" />
                        </sub>
                      </div>
                    </div>
                    <div>
                      <add>
                        <time />
                        <segment_id />
                      </add>
                      <mul>
                        <time />
                        <sub>
                          <pi />
                          <time />
                        </sub>
                      </mul>
                    </div>
                  </sub>
                </sin>
                <div>
                  <sub>
                    <pi />
                    <pi />
                  </sub>
                  <segment_id />
                </div>
              </div>
              <div>
                <sub>
                  <sub>
                    <pi />
                    <time />
                  </sub>
                  <cos>
                    <time />
                  </cos>
                </sub>
                <mul>
                  <time />
                  <sub>
                    <pi />
                    <time />
                  </sub>
                </mul>
              </div>
            </sub>
          </sin>
          <sin>
            <add>
              <sub>
                <pi />
                <segment_id />
              </sub>
              <add>
                <pi />
                <time />
              </add>
            </add>
          </sin>
        </div>
      </horizontal>
      <vertical>
        <sub>
          <sub>
            <sub>
              <sin>
                <sub>
                  <add>
                    <pi />
                    <sub>
                      <sub>
                        <sub>
                          <div>
                            <sub>
                              <const value="0.39004797758590337" />
                              <div>
                                <sub>
                                  <const value="0.9066863161419436" />
                                  <adf />
                                </sub>
                                <pi />
                              </div>
                            </sub>
                            <cos>
                              <sub>
                                <add>
                                  <pi />
                                  <cos>
                                    <sub>
                                      <sin>
                                        <adf />
                                      </sin>
                                      <adf />
                                    </sub>
                                  </cos>
                                </add>
                                <adf />
                              </sub>
                            </cos>
                          </div>
                          <adf />
                        </sub>
                        <adf />
                      </sub>
                      <mul>
                        <adf />
                        <segment_id />
                      </mul>
                    </sub>
                  </add>
                  <adf />
                </sub>
              </sin>
              <adf />
            </sub>
            <adf />
          </sub>
          <mul>
            <adf />
            <segment_id />
          </mul>
        </sub>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="4" fitness="28.82904941256193" generation="0" index="14" scene="corridor" terrain="smooth" map_seed="1" trial_seeds="11914373513767360167">
    <genome version="2">
      <lrf orientation="110" range="112" threshold="172" />
      <horizontal>
        <div>
          <mul>
            <add>
              <sin>
                <div>
                  <const value="1.337222459285854" />
                  <lrf />
                </div>
              </sin>
              <sin>
                <add>
                  <time />
                  <const value="1.4016052481272598" />
                </add>
              </sin>
            </add>
            <add>
              <sin>
                <div>
                  <time />
                  <segment_id />
                </div>
              </sin>
              <sub>
                <div>
                  <pi />
                  <const value="0.986406959891541" />
                </div>
                <add>
                  <time />
                  <const value="0.5848889486682525" />
                </add>
              </sub>
            </add>
          </mul>
          <cos>
            <sin>
              <add>
                <sub>
                  <time />
                  <time />
                </sub>
                <mul>
                  <const value="0.33798273063520967" />
                  <pi />
                </mul>
              </add>
            </sin>
          </cos>
        </div>
      </horizontal>
      <vertical>
        <sub>
          <add>
            <add>
              <sin>
                <mul>
                  <adf />
                  <time />
                </mul>
              </sin>
              <sub>
                <add>
                  <lrf />
                  <lrf />
                </add>
                <sin>
                  <pi />
                </sin>
              </sub>
            </add>
            <sub>
              <sin>
                <cos>
                  <adf />
                </cos>
              </sin>
              <sub>
                <sin>
                  <adf />
                </sin>
                <div>
                  <segment_id />
                  <lrf />
                </div>
              </sub>
            </sub>
          </add>
          <sin>
            <div>
              <mul>
                <sub>
                  <segment_id />
                  <segment_id />
                </sub>
                <sub>
                  <const value="0.025055832119514454" />
                  <time />
                </sub>
              </mul>
              <sin>
                <sin>
                  <segment_id />
                </sin>
              </sin>
            </div>
          </sin>
        </sub>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="5" fitness="26.46121692702688" generation="0" index="61" scene="corridor" terrain="smooth" map_seed="1" trial_seeds="11914373513767360167">
    <genome version="2">
      <lrf orientation="211" range="251" threshold="143" />
      <horizontal>
        <sin>
          <cos>
            <time />
          </cos>
        </sin>
      </horizontal>
      <vertical>
        <cos>
          <mul>
            <segment_id />
            <const value="0.6522093682245977" />
          </mul>
        </cos>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="6" fitness="25.0315046780636" generation="0" index="1" scene="corridor" terrain="smooth" map_seed="1" trial_seeds="11914373513767360167">
    <genome version="2">
      <lrf orientation="49" range="237" threshold="188" />
      <horizontal>
        <div>
          <sin>
            <sub>
              <div>
                <sin>
                  <sub>
                    <div>
                      <div>
                        <add>
                          <pi />
                          <const value="1.5055822422672496" />
                        </add>
                        <add>
                          <time />
                          <segment_id />
                        </add>
                      </div>
                      <div>
                        <sub>
                          <pi />
                          <pi />
                        </sub>
                        <sub>
                          <const value="0.7817984849823265" />
                          <const value="0.8308781423624652" />
                        </sub>
                      </div>
                    </div>
                    <div>
                      <sub>
                        <sub>
                          <pi />
                          <time />
                        </sub>
                        <cos>
                          <time />
                        </cos>
                      </sub>
                      <cos>
                        <sub>
                          <time />
                          <segment_id />
                        </sub>
                      </cos>
                    </div>
                  </sub>
                </sin>
                <div>
                  <sub>
                    <pi />
                    <pi />
                  </sub>
                  <segment_id />
                </div>
              </div>
              <div>
                <sub>
                  <sub>
                    <pi />
                    <time />
                  </sub>
                  <cos>
                    <time />
                  </cos>
                </sub>
                <mul>
                  <time />
                  <sub>
                    <pi />
                    <time />
                  </sub>
                </mul>
              </div>
            </sub>
          </sin>
          <sin>
            <add>
              <sub>
                <pi />
                <segment_id />
              </sub>
              <add>
                <pi />
                <time />
              </add>
            </add>
          </sin>
        </div>
      </horizontal>
      <vertical>
        <sub>
          <adf />
          <cos>
            <adf />
          </cos>
        </sub>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="7" fitness="24.746778467191426" generation="0" index="87" scene="corridor" terrain="smooth" map_seed="1" trial_seeds="11914373513767360167">
    <genome version="2">
      <lrf orientation="254" range="166" threshold="197" />
      <horizontal>
        <sin>
          <pi />
        </sin>
      </horizontal>
      <vertical>
        <div>
          <sin>
            <mul>
              <const value="0.7248930974196506" />
              <lrf />
            </mul>
          </sin>
          <time />
        </div>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="8" fitness="23.16660292775305" generation="0" index="182" scene="corridor" terrain="smooth" map_seed="1" trial_seeds="11914373513767360167">
    <genome version="2">
      <lrf orientation="68" range="174" threshold="249" />
      <horizontal>
        <div>
          <sin>
            <add>
              <segment_id />
              <lrf />
            </add>
          </sin>
          <sub>
            <sub>
              <const value="0.008946878258203173" />
              <lrf />
            </sub>
            <sin>
              <time />
            </sin>
          </sub>
        </div>
      </horizontal>
      <vertical>
        <sin>
          <div>
            <add>
              <segment_id />
              <segment_id />
            </add>
            <div>
              <time />
              <time />
            </div>
          </div>
        </sin>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="9" fitness="23.16244323013005" generation="0" index="181" scene="corridor" terrain="smooth" map_seed="1" trial_seeds="11914373513767360167">
    <genome version="2">
      <lrf orientation="96" range="107" threshold="233" />
      <horizontal>
        <mul>
          <sin>
            <time />
          </sin>
          <add>
            <const value="0.49821306272619004" />
            <pi />
          </add>
        </mul>
      </horizontal>
      <vertical>
        <cos>
          <div>
            <segment_id />
            <adf />
          </div>
        </cos>
      </vertical>
    </genome>
  </entry>
  <entry stage="1" rank="0" fitness="247.8352613247714" generation="28" index="57" scene="plain" terrain="smooth" map_seed="1" trial_seeds="4251325492010733969">
    <genome version="2">
      <lrf orientation="49" range="237" threshold="188" />
      <horizontal>
        <div>
          <cos>
            <sub>
              <pi />
              <pi />
            </sub>
          </cos>
          <sin>
            <add>
              <time />
              <segment_id />
            </add>
          </sin>
        </div>
      </horizontal>
      <vertical>
        <mul>
          <adf />
          <segment_id />
        </mul>
      </vertical>
    </genome>
  </entry>
  <entry stage="1" rank="1" fitness="238.23694104202696" generation="38" index="180" scene="plain" terrain="smooth" map_seed="1" trial_seeds="621460635261079151">
    <genome version="2">
      <lrf orientation="49" range="237" threshold="188" />
      <horizontal>
        <div>
          <sin>
            <sub>
              <div>
                <sin>
                  <sub>
                    <div>
                      <div>
                        <add>
                          <pi />
                          <const value="1.5055822422672496" />
                        </add>
                        <add>
                          <time />
                          <segment_id />
                        </add>
                      </div>
                      <div>
                        <sub>
                          <pi />
                          <pi />
                        </sub>
                        <sub>
                          <const value="0.7817984849823265" />
                          <const value="0.8308781423624652" />
                        </sub>
                      </div>
                    </div>
                    <div>
                      <sub>
                        <sub>
                          <pi />
                          <time />
                        </sub>
                        <cos>
                          <time />
                        </cos>
                      </sub>
                      <cos>
                        <sub>
                          <time />
                          <segment_id />
                        </sub>
                      </cos>
                    </div>
                  </sub>
                </sin>
                <div>
                  <sub>
                    <pi />
                    <pi />
                  </sub>
                  <segment_id />
                </div>
              </div>
              <div>
                <sub>
                  <sub>
                    <pi />
                    <time />
                  </sub>
                  <cos>
                    <time />
                  </cos>
                </sub>
                <mul>
                  <time />
                  <sub>
                    <pi />
                    <time />
                  </sub>
                </mul>
              </div>
            </sub>
          </sin>
          <sin>
            <add>
              <sub>
                <pi />
                <segment_id />
              </sub>
              <add>
                <pi />
                <time />
              </add>
            </add>
          </sin>
        </div>
      </horizontal>
      <vertical>
        <sub>
          <adf />
          <cos>
            <adf />
          </cos>
        </sub>
      </vertical>
    </genome>
  </entry>
  <entry stage="1" rank="2" fitness="230.17289963716158" generation="29" index="195" scene="plain" terrain="smooth" map_seed="1" trial_seeds="13471445969969769500">
    <genome version="2">
      <lrf orientation="49" range="237" threshold="188" />
      <horizontal>
        <div>
          <sub>
            <pi />
            <time />
          </sub>
          <sin>
            <add>
              <time />
              <segment_id />
            </add>
          </sin>
        </div>
      </horizontal>
      <vertical>
        <mul>
          <adf />
          <segment_id />
        </mul>
      </vertical>
    </genome>
  </entry>
  <entry stage="1" rank="3" fitness="228.7568579898901" generation="33" index="104" scene="plain" terrain="smooth" map_seed="1" trial_seeds="16572581457969066828">
    <genome version="2">
      <lrf orientation="49" range="237" threshold="188" />
      <horizontal>
        <div>
          <sin>
            <sub>
              <div>
                <sin>
                  <sub>
                    <div>
                      <div>
                        <add>
                          <pi />
                          <const value="1.5055822422672496" />
                        </add>
                        <add>
                          <time />
                          <segment_id />
                        </add>
                      </div>
                      <div>
                        <sub>
                          <pi />
                          <pi />
                        </sub>
                        <sub>
                          <const value="0.7817984849823265" />
                          <const value="0.8308781423624652" />
                        </sub>
                      </div>
                    </div>
                    <div>
                      <sub>
                        <sub>
                          <pi />
                          <time />
                        </sub>
                        <cos>
                          <time />
                        </cos>
                      </sub>
                      <cos>
                        <sub>
                          <time />
                          <segment_id />
                        </sub>
                      </cos>
                    </div>
                  </sub>
                </sin>
                <div>
                  <sub>
                    <pi />
                    <pi />
                  </sub>
                  <segment_id />
                </div>
              </div>
              <div>
                <sub>
                  <sub>
                    <pi />
                    <time />
                  </sub>
                  <cos>
                    <time />
                  </cos>
                </sub>
                <mul>
                  <time />
                  <sub>
                    <pi />
                    <time />
                  </sub>
                </mul>
              </div>
            </sub>
          </sin>
          <sin>
            <add>
              <sub>
                <pi />
                <segment_id />
              </sub>
              <add>
                <pi />
                <time />
              </add>
            </add>
          </sin>
        </div>
      </horizontal>
      <vertical>
        <add>
          <sin>
            <adf />
          </sin>
          <mul>
            <adf />
            <segment_id />
          </mul>
        </add>
      </vertical>
    </genome>
  </entry>
  <entry stage="1" rank="4" fitness="187.9272677622363" generation="37" index="176" scene="plain" terrain="smooth" map_seed="1" trial_seeds="7685608176827605150">
    <genome version="2">
      <lrf orientation="49" range="237" threshold="188" />
      <horizontal>
        <div>
          <sin>
            <sub>
              <div>
                <sin>
                  <sub>
                    <div>
                      <div>
                        <add>
                          <pi />
                          <const value="1.5055822422672496" />
                        </add>
                        <add>
                          <time />
                          <segment_id />
                        </add>
                      </div>
                      <div>
                        <sub>
                          <pi />
                          <pi />
                        </sub>
                        <sub>
                          <const value="0.7817984849823265" />
                          <const value="0.8308781423624652" />
                        </sub>
                      </div>
                    </div>
                    <div>
                      <sub>
                        <sub>
                          <pi />
                          <time />
                        </sub>
                        <cos>
                          <time />
                        </cos>
                      </sub>
                      <cos>
                        <sub>
                          <time />
                          <segment_id />
                        </sub>
                      </cos>
                    </div>
                  </sub>
                </sin>
                <div>
                  <sub>
                    <pi />
                    <pi />
                  </sub>
                  <segment_id />
                </div>
              </div>
              <div>
                <sub>
                  <sub>
                    <pi />
                    <time />
                  </sub>
                  <cos>
                    <time />
                  </cos>
                </sub>
                <mul>
                  <time />
                  <sub>
                    <pi />
                    <time />
                  </sub>
                </mul>
              </div>
            </sub>
          </sin>
          <sin>
            <add>
              <sub>
                <pi />
                <segment_id />
              </sub>
              <add>
                <pi />
                <time />
              </add>
            </add>
          </sin>
        </div>
      </horizontal>
      <vertical>
        <add>
          <sub>
            <sub>
              <sub>
                <sin>
                  <adf />
                </sin>
                <adf />
              </sub>
              <adf />
            </sub>
            <mul>
              <adf />
              <sub>
                <const value="0.39004797758590337" />
                <sin>
                  <pi />
                </sin>
              </sub>
            </mul>
          </sub>
          <cos>
            <sub>
              <add>
                <pi />
                <div>
                  <pi />
                  <add>
                    <sub>
                      <sin>
                        <sin>
                          <sub>
                            <adf />
                            <mul>
                              <adf />
                              <mul>
                                <adf />
                                <pi />
                              </mul>
                            </mul>
                          </sub>
                        </sin>
                      </sin>
                      <mul>
                        <sin>
                          <adf />
                        </sin>
                        <segment_id />
                      </mul>
                    </sub>
                    <mul>
                      <adf />
                      <segment_id />
                    </mul>
                  </add>
                </div>
              </add>
              <adf />
            </sub>
          </cos>
        </add>
      </vertical>
    </genome>
  </entry>
  <entry stage="1" rank="5" fitness="156.47339427977923" generation="36" index="135" scene="plain" terrain="smooth" map_seed="1" trial_seeds="15135859408548919631">
    <genome version="2">
      <lrf orientation="49" range="237" threshold="188" />
      <horizontal>
        <div>
          <sin>
            <sub>
              <div>
                <sin>
                  <sub>
                    <div>
                      <div>
                        <add>
                          <pi />
                          <const value="1.5055822422672496" />
                        </add>
                        <add>
                          <time />
                          <segment_id />
                        </add>
                      </div>
                      <div>
                        <sub>
                          <pi />
                          <pi />
                        </sub>
                        <sub>
                          <const value="0.7817984849823265" />
                          <const value="0.8308781423624652" />
                        </sub>
                      </div>
                    </div>
                    <div>
                      <sub>
                        <sub>
                          <pi />
                          <time />
                        </sub>
                        <cos>
                          <time />
                        </cos>
                      </sub>
                      <cos>
                        <sub>
                          <time />
                          <segment_id />
                        </sub>
                      </cos>
                    </div>
                  </sub>
                </sin>
                <div>
                  <sub>
                    <pi />
                    <pi />
                  </sub>
                  <segment_id />
                </div>
              </div>
              <div>
                <sub>
                  <sub>
                    <pi />
                    <time />
                  </sub>
                  <cos>
                    <time />
                  </cos>
                </sub>
                <mul>
                  <time />
                  <sub>
                    <pi />
                    <time />
                  </sub>
                </mul>
              </div>
            </sub>
          </sin>
          <sin>
            <add>
              <sub>
                <pi />
                <segment_id />
              </sub>
              <add>
                <pi />
                <time />
              </add>
            </add>
          </sin>
        </div>
      </horizontal>
      <vertical>
        <sub>
          <const value="0.39004797758590337" />
          <adf />
        </sub>
      </vertical>
    </genome>
  </entry>
  <entry stage="1" rank="6" fitness="151.89128656423543" generation="32" index="52" scene="plain" terrain="smooth" map_seed="1" trial_seeds="11292895948345296236">
    <genome version="2">
      <lrf orientation="49" range="237" threshold="188" />
      <horizontal>
        <div>
          <sub>
            <pi />
            <time />
          </sub>
          <sin>
            <add>
              <sub>
                <pi />
                <time />
              </sub>
              <segment_id />
            </add>
          </sin>
        </div>
      </horizontal>
      <vertical>
        <div>
          <pi />
          <adf />
        </div>
      </vertical>
    </genome>
  </entry>
  <entry stage="1" rank="7" fitness="146.12760871336505" generation="34" index="89" scene="plain" terrain="smooth" map_seed="1" trial_seeds="11234751132415884482">
    <genome version="2">
      <lrf orientation="49" range="237" threshold="188" />
      <horizontal>
        <div>
          <sin>
            <sub>
              <div>
                <sub>
                  <pi />
                  <time />
                </sub>
                <div>
                  <sub>
                    <pi />
                    <pi />
                  </sub>
                  <segment_id />
                </div>
              </div>
              <div>
                <sub>
                  <sub>
                    <pi />
                    <time />
                  </sub>
                  <cos>
                    <time />
                  </cos>
                </sub>
                <mul>
                  <time />
                  <sub>
                    <pi />
                    <time />
                  </sub>
                </mul>
              </div>
            </sub>
          </sin>
          <sin>
            <add>
              <sub>
                <pi />
                <segment_id />
              </sub>
              <add>
                <pi />
                <time />
              </add>
            </add>
          </sin>
        </div>
      </horizontal>
      <vertical>
        <add>
          <sin>
            <adf />
          </sin>
          <mul>
            <adf />
            <segment_id />
          </mul>
        </add>
      </vertical>
    </genome>
  </entry>
  <entry stage="1" rank="8" fitness="138.09138190418471" generation="39" index="185" scene="plain" terrain="smooth" map_seed="1" trial_seeds="7604415900986539585">
    <genome version="2">
      <lrf orientation="121" range="99" threshold="242" />
      <horizontal>
        <div>
          <mul>
            <mul>
              <time />
              <time />
            </mul>
            <cos>
              <add>
                <const value="0.9550111808726918" />
                <pi />
              </add>
            </cos>
          </mul>
          <mul>
            <cos>
              <sub>
                <add>
                  <add>
                    <time />
                    <segment_id />
                  </add>
                  <div>
                    <add>
                      <mul>
                        <time />
                        <sub>
                          <pi />
                          <time />
                        </sub>
                      </mul>
                      <add>
                        <pi />
                        <segment_id />
                      </add>
                    </add>
                    <mul>
                      <mul>
                        <time />
                        <time />
                      </mul>
                      <time />
                    </mul>
                  </div>
                </add>
                <mul>
                  <add>
                    <const value="0.9550111808726918" />
                    <pi />
                  </add>
                  <sin>
                    <pi />
                  </sin>
                </mul>
              </sub>
            </cos>
            <sub>
              <pi />
              <time />
            </sub>
          </mul>
        </div>
      </horizontal>
      <vertical>
        <sub>
          <sub>
            <adf />
            <adf />
          </sub>
          <adf />
        </sub>
      </vertical>
    </genome>
  </entry>
  <entry stage="1" rank="9" fitness="133.8897669652332" generation="36" index="89" scene="plain" terrain="smooth" map_seed="1" trial_seeds="15135859408548919631">
    <genome version="2">
      <lrf orientation="49" range="237" threshold="188" />
      <horizontal>
        <div>
          <sin>
            <sub>
              <div>
                <sin>
                  <sub>
                    <div>
                      <div>
                        <add>
                          <pi />
                          <const value="1.5055822422672496" />
                        </add>
                        <add>
                          <time />
                          <segment_id />
                        </add>
                      </div>
                      <div>
                        <sub>
                          <pi />
                          <pi />
                        </sub>
                        <sub>
                          <const value="0.7817984849823265" />
                          <const value="0.8308781423624652" />
                        </sub>
                      </div>
                    </div>
                    <div>
                      <add>
                        <time />
                        <segment_id />
                      </add>
                      <mul>
                        <time />
                        <sub>
                          <pi />
                          <time />
                        </sub>
                      </mul>
                    </div>
                  </sub>
                </sin>
                <div>
                  <sub>
                    <pi />
                    <pi />
                  </sub>
                  <segment_id />
                </div>
              </div>
              <div>
                <div>
                  <sub>
                    <sub>
                      <pi />
                      <time />
                    </sub>
                    <cos>
                      <time />
                    </cos>
                  </sub>
                  <mul>
                    <time />
                    <sub>
                      <pi />
                      <time />
                    </sub>
                  </mul>
                </div>
                <mul>
                  <time />
                  <sub>
                    <pi />
                    <time />
                  </sub>
                </mul>
              </div>
            </sub>
          </sin>
          <sin>
            <add>
              <sub>
                <pi />
                <segment_id />
              </sub>
              <add>
                <pi />
                <time />
              </add>
            </add>
          </sin>
        </div>
      </horizontal>
      <vertical>
        <sub>
          <cos>
            <sub>
              <adf />
              <sub>
                <mul>
                  <adf />
                  <mul>
                    <adf />
                    <segment_id />
                  </mul>
                </mul>
                <sin>
                  <pi />
                </sin>
              </sub>
            </sub>
          </cos>
          <mul>
            <adf />
            <segment_id />
          </mul>
        </sub>
      </vertical>
    </genome>
  </entry>
</hall_of_fame>
