<?xml version="1.0" encoding="UTF-8"?>
<hall_of_fame version="1" size="10" aggregate="mean">
  <entry stage="2" rank="0" fitness="57.518945196075826" generation="20" index="69" scene="corridor" terrain="smooth" map_seed="1" trial_seeds="2786045550727541573">
    <genome version="2">
      <lrf orientation="204" range="213" threshold="116" />
      <horizontal>
        <add>
          <add>
            <mul>
              <sin>
                <pi />
              </sin>
              <sin>
                <pi />
              </sin>
            </mul>
            <sin>
              <sin>
                <pi />
              </sin>
            </sin>
          </add>
          <sin>
            <sub>
              <div>
                <segment_id />
                <segment_id />
              </div>
              <mul>
                <time />
                <pi />
              </mul>
            </sub>
          </sin>
        </add>
      </horizontal>
      <vertical>
        <sin>
          <add>
            <cos>
              <mul>
                <sin>
                  <mul>
                    <sin>
                      <sub>
                        <div>
                          <mul>
                            <adf />
                            <segment_id />
                          </mul>
                          <sub>
                            <sin>
                              <sub>
                                <sin>
                                  <segment_id />
                                </sin>
                                <cos>
                                  <const value="1.7147724723729347" />
                                </cos>
                              </sub>
                            </sin>
                            <segment_id />
                          </sub>
                        </div>
                        <pi />
                      </sub>
                    </sin>
                    <cos>
                      <const value="0.8550916375732995" />
                    </cos>
                  </mul>
                </sin>
                <cos>
                  <const value="0.8550916375732995" />
                </cos>
              </mul>
            </cos>
            <mul>
              <pi />
              <time />
            </mul>
          </add>
        </sin>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="1" fitness="55.6908412508161" generation="34" index="86" scene="corridor" terrain="smooth" map_seed="1" trial_seeds="14715360663427268261">
    <genome version="2">
      <lrf orientation="204" range="213" threshold="195" />
      <horizontal>
        <add>
          <add>
            <mul>
              <sin>
                <sin>
                  <sin>
                    <sin>
                      <add>
                        <time />
                        <sin>
                          <add>
                            <mul>
                              <sin>
                                <mul>
                                  <add>
                                    <mul>
                                      <sin>
                                        <mul>
                                          <sin>
                                            <mul>
                                              <segment_id />
                                              <pi />
                                            </mul>
                                          </sin>
                                          <sin>
                                            <pi />
                                          </sin>
                                        </mul>
                                      </sin>
                                      <sin>
                                        <pi />
                                      </sin>
                                    </mul>
                                    <sin>
                                      <sin>
                                        <pi />
                                      </sin>
                                    </sin>
                                  </add>
                                  <sin>
                                    <pi />
                                  </sin>
                                </mul>
                              </sin>
                              <sin>
                                <pi />
                              </sin>
                            </mul>
                            <sin>
                              <sin>
                                <pi />
                              </sin>
                            </sin>
                          </add>
                        </sin>
                      </add>
                    </sin>
                  </sin>
                </sin>
              </sin>
              <sin>
                <pi />
              </sin>
            </mul>
            <sin>
              <add>
                <segment_id />
                <time />
              </add>
            </sin>
          </add>
          <sin>
            <sin>
              <pi />
            </sin>
          </sin>
        </add>
      </horizontal>
      <vertical>
        <sin>
          <add>
            <cos>
              <mul>
                <sin>
                  <add>
                    <cos>
                      <mul>
                        <sin>
                          <sub>
                            <div>
                              <mul>
                                <adf />
                                <segment_id />
                              </mul>
                              <cos>
                                <add>
                                  <cos>
                                    <const value="1.6061746172299527" />
                                  </cos>
                                  <sin>
                                    <add>
                                      <cos>
                                        <sub>
                                          <sin>
                                            <mul>
                                              <pi />
                                              <time />
                                            </mul>
                                          </sin>
                                          <segment_id />
                                        </sub>
                                      </cos>
                                      <mul>
                                        <pi />
                                        <time />
                                      </mul>
                                    </add>
                                  </sin>
                                </add>
                              </cos>
                            </div>
                            <pi />
                          </sub>
                        </sin>
                        <cos>
                          <const value="0.8550916375732995" />
                        </cos>
                      </mul>
                    </cos>
                    <pi />
                  </add>
                </sin>
                <sin>
                  <sub>
                    <mul>
                      <time />
                      <adf />
                    </mul>
                    <time />
                  </sub>
                </sin>
              </mul>
            </cos>
            <mul>
              <pi />
              <time />
            </mul>
          </add>
        </sin>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="2" fitness="55.46310636419066" generation="39" index="112" scene="corridor" terrain="smooth" map_seed="1" trial_seeds="11752506269423894219">
    <genome version="2">
      <lrf orientation="204" range="130" threshold="150" />
      <horizontal>
        <add>
          <add>
            <mul>
              <sin>
                <add>
                  <sin>
                    <div>
                      <segment_id />
                      <segment_id />
                    </div>
                  </sin>
                  <lrf />
                </add>
              </sin>
              <sin>
                <pi />
              </sin>
            </mul>
            <sin>
              <sin>
                <sin>
                  <sin>
                    <sin>
                      <mul>
                        <time />
                        <sin>
                          <pi />
                        </sin>
                      </mul>
                    </sin>
                  </sin>
                </sin>
              </sin>
            </sin>
          </add>
          <sin>
            <sub>
              <div>
                <segment_id />
                <segment_id />
              </div>
              <mul>
                <time />
                <pi />
              </mul>
            </sub>
          </sin>
        </add>
      </horizontal>
      <vertical>
        <sin>
          <add>
            <cos>
              <mul>
                <sin>
                  <sub>
                    <div>
                      <mul>
                        <sub>
                          <div>
                            <mul>
                              <adf />
                              <segment_id />
                            </mul>
                            <mul>
                              <adf />
                              <sub>
                                <sin>
                                  <segment_id />
                                </sin>
                                <segment_id />
                              </sub>
                            </mul>
                          </div>
                          <pi />
                        </sub>
                        <segment_id />
                      </mul>
                      <mul>
                        <adf />
                        <add>
                          <cos>
                            <mul>
                              <sin>
                                <sub>
                                  <cos>
                                    <lrf />
                                  </cos>
                                  <time />
                                </sub>
                              </sin>
                              <sin>
                                <sub>
                                  <cos>
                                    <lrf />
                                  </cos>
                                  <time />
                                </sub>
                              </sin>
                            </mul>
                          </cos>
                          <sin>
                            <segment_id />
                          </sin>
                        </add>
                      </mul>
                    </div>
                    <pi />
                  </sub>
                </sin>
                <cos>
                  <const value="0.8550916375732995" />
                </cos>
              </mul>
            </cos>
            <mul>
              <pi />
              <time />
            </mul>
          </add>
        </sin>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="3" fitness="55.398161262506" generation="10" index="68" scene="corridor" terrain="smooth" map_seed="1" trial_seeds="2529527632891528512">
    <genome version="2">
      <lrf orientation="107" range="65" threshold="195" />
      <horizontal>
        <mul>
          <sin>
            <sin>
              <add>
                <time />
                <pi />
              </add>
            </sin>
          </sin>
          <time />
        </mul>
      </horizontal>
      <vertical>
        <add>
          <div>
            <sin>
              <cos>
                <const value="1.6061746172299527" />
              </cos>
            </sin>
            <cos>
              <add>
                <sin>
                  <lrf />
                </sin>
                <segment_id />
              </add>
            </cos>
          </div>
          <div>
            <sub>
              <mul>
                <sin>
                  <lrf />
                </sin>
                <div>
                  <const value="1.0913320576878913" />
                  <pi />
                </div>
              </mul>
              <add>
                <sin>
                  <add>
                    <cos>
                      <const value="1.6061746172299527" />
                    </cos>
                    <mul>
                      <pi />
                      <time />
                    </mul>
                  </add>
                </sin>
                <div>
                  <sub>
                    <cos>
                      <mul>
                        <time />
                        <adf />
                      </mul>
                    </cos>
                    <sin>
                      <const value="0.2676354918287376" />
                    </sin>
                  </sub>
                  <cos>
                    <mul>
                      <const value="1.541756155793621" />
                      <adf />
                    </mul>
                  </cos>
                </div>
              </add>
            </sub>
            <sin>
              <segment_id />
            </sin>
          </div>
        </add>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="4" fitness="55.04038310605831" generation="25" index="89" scene="corridor" terrain="smooth" map_seed="1" trial_seeds="16551160223579195167">
    <genome version="2">
      <lrf orientation="204" range="99" threshold="166" />
      <horizontal>
        <add>
          <add>
            <mul>
              <mul>
                <sin>
                  <sin>
                    <add>
                      <add>
                        <mul>
                          <sin>
                            <sub>
                              <div>
                                <segment_id />
                                <segment_id />
                              </div>
                              <mul>
                                <time />
                                <pi />
                              </mul>
                            </sub>
                          </sin>
                          <sin>
                            <pi />
                          </sin>
                        </mul>
                        <sin>
                          <sin>
                            <pi />
                          </sin>
                        </sin>
                      </add>
                      <sin>
                        <sub>
                          <div>
                            <segment_id />
                            <add>
                              <time />
                              <sub>
                                <div>
                                  <segment_id />
                                  <segment_id />
                                </div>
                                <mul>
                                  <time />
                                  <pi />
                                </mul>
                              </sub>
                            </add>
                          </div>
                          <mul>
                            <time />
                            <pi />
                          </mul>
                        </sub>
                      </sin>
                    </add>
                  </sin>
                </sin>
                <sin>
                  <pi />
                </sin>
              </mul>
              <sin>
                <pi />
              </sin>
            </mul>
            <sin>
              <sin>
                <pi />
              </sin>
            </sin>
          </add>
          <sin>
            <sub>
              <div>
                <segment_id />
                <segment_id />
              </div>
              <mul>
                <time />
                <pi />
              </mul>
            </sub>
          </sin>
        </add>
      </horizontal>
      <vertical>
        <sin>
          <add>
            <mul>
              <pi />
              <time />
            </mul>
            <cos>
              <segment_id />
            </cos>
          </add>
        </sin>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="5" fitness="54.872229742111486" generation="27" index="107" scene="corridor" terrain="smooth" map_seed="1" trial_seeds="17510476377115859154">
    <genome version="2">
      <lrf orientation="204" range="28" threshold="195" />
      <horizontal>
        <add>
          <add>
            <mul>
              <sin>
                <add>
                  <sin>
                    <sub>
                      <time />
                      <const value="0.5183394683522133" />
                    </sub>
                  </sin>
                  <lrf />
                </add>
              </sin>
              <sin>
                <pi />
              </sin>
            </mul>
            <sin>
              <sin>
                <sin>
                  <sin>
                    <sin>
                      <sin>
                        <pi />
                      </sin>
                    </sin>
                  </sin>
                </sin>
              </sin>
            </sin>
          </add>
          <sin>
            <sub>
              <div>
                <segment_id />
                <segment_id />
              </div>
              <mul>
                <time />
                <pi />
              </mul>
            </sub>
          </sin>
        </add>
      </horizontal>
      <vertical>
        <sin>
          <add>
            <cos>
              <mul>
                <sin>
                  <sub>
                    <div>
                      <mul>
                        <sub>
                          <div>
                            <mul>
                              <adf />
                              <segment_id />
                            </mul>
                            <mul>
                              <adf />
                              <sub>
                                <sin>
                                  <segment_id />
                                </sin>
                                <segment_id />
                              </sub>
                            </mul>
                          </div>
                          <pi />
                        </sub>
                        <segment_id />
                      </mul>
                      <mul>
                        <adf />
                        <sub>
                          <sin>
                            <segment_id />
                          </sin>
                          <segment_id />
                        </sub>
                      </mul>
                    </div>
                    <pi />
                  </sub>
                </sin>
                <cos>
                  <const value="0.8550916375732995" />
                </cos>
              </mul>
            </cos>
            <mul>
              <pi />
              <time />
            </mul>
          </add>
        </sin>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="6" fitness="54.76942342703621" generation="24" index="29" scene="corridor" terrain="smooth" map_seed="1" trial_seeds="18367850652215187339">
    <genome version="2">
      <lrf orientation="204" range="65" threshold="166" />
      <horizontal>
        <add>
          <add>
            <mul>
              <div>
                <sin>
                  <sin>
                    <pi />
                  </sin>
                </sin>
                <const value="1.8731989313020059" />
              </div>
              <sin>
                <pi />
              </sin>
            </mul>
            <sin>
              <cos>
                <add>
                  <pi />
                  <mul>
                    <segment_id />
                    <pi />
                  </mul>
                </add>
              </cos>
            </sin>
          </add>
          <sin>
            <sub>
              <div>
                <segment_id />
                <segment_id />
              </div>
              <mul>
                <time />
                <pi />
              </mul>
            </sub>
          </sin>
        </add>
      </horizontal>
      <vertical>
        <sin>
          <add>
            <add>
              <const value="0.6404255644206258" />
              <segment_id />
            </add>
            <mul>
              <pi />
              <time />
            </mul>
          </add>
        </sin>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="7" fitness="54.23610276234293" generation="29" index="0" scene="corridor" terrain="smooth" map_seed="1" trial_seeds="8307567308790967101">
    <genome version="2">
      <lrf orientation="204" range="130" threshold="195" />
      <horizontal>
        <add>
          <add>
            <mul>
              <sin>
                <add>
                  <time />
                  <sin>
                    <sin>
                      <add>
                        <time />
                        <pi />
                      </add>
                    </sin>
                  </sin>
                </add>
              </sin>
              <sin>
                <pi />
              </sin>
            </mul>
            <sin>
              <sin>
                <pi />
              </sin>
            </sin>
          </add>
          <sin>
            <sub>
              <div>
                <segment_id />
                <segment_id />
              </div>
              <mul>
                <time />
                <pi />
              </mul>
            </sub>
          </sin>
        </add>
      </horizontal>
      <vertical>
        <sin>
          <add>
            <cos>
              <mul>
                <sin>
                  <cos>
                    <mul>
                      <sin>
                        <sub>
                          <div>
                            <sin>
                              <add>
                                <cos>
                                  <const value="0.009070339730427701" />
                                </cos>
                                <mul>
                                  <pi />
                                  <time />
                                </mul>
                              </add>
                            </sin>
                            <mul>
                              <sin>
                                <add>
                                  <cos>
                                    <mul>
                                      <sin>
                                        <mul>
                                          <sin>
                                            <sub>
                                              <div>
                                                <mul>
                                                  <adf />
                                                  <segment_id />
                                                </mul>
                                                <mul>
                                                  <adf />
                                                  <sub>
                                                    <sin>
                                                      <segment_id />
                                                    </sin>
                                                    <segment_id />
                                                  </sub>
                                                </mul>
                                              </div>
                                              <pi />
                                            </sub>
                                          </sin>
                                          <adf />
                                        </mul>
                                      </sin>
                                      <cos>
                                        <const value="0.8550916375732995" />
                                      </cos>
                                    </mul>
                                  </cos>
                                  <mul>
                                    <pi />
                                    <sin>
                                      <segment_id />
                                    </sin>
                                  </mul>
                                </add>
                              </sin>
                              <sub>
                                <sin>
                                  <segment_id />
                                </sin>
                                <segment_id />
                              </sub>
                            </mul>
                          </div>
                          <pi />
                        </sub>
                      </sin>
                      <sin>
                        <sub>
                          <cos>
                            <lrf />
                          </cos>
                          <time />
                        </sub>
                      </sin>
                    </mul>
                  </cos>
                </sin>
                <cos>
                  <const value="0.8550916375732995" />
                </cos>
              </mul>
            </cos>
            <mul>
              <pi />
              <time />
            </mul>
          </add>
        </sin>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="8" fitness="54.088097123363255" generation="31" index="28" scene="corridor" terrain="smooth" map_seed="1" trial_seeds="5351964974713085525">
    <genome version="2">
      <lrf orientation="204" range="65" threshold="116" />
      <horizontal>
        <add>
          <add>
            <mul>
              <sin>
                <sin>
                  <sin>
                    <sin>
                      <sub>
                        <div>
                          <segment_id />
                          <segment_id />
                        </div>
                        <mul>
                          <time />
                          <pi />
                        </mul>
                      </sub>
                    </sin>
                  </sin>
                </sin>
              </sin>
              <sin>
                <pi />
              </sin>
            </mul>
            <sin>
              <pi />
            </sin>
          </add>
          <sin>
            <sub>
              <div>
                <segment_id />
                <segment_id />
              </div>
              <mul>
                <time />
                <pi />
              </mul>
            </sub>
          </sin>
        </add>
      </horizontal>
      <vertical>
        <sin>
          <add>
            <cos>
              <mul>
                <sin>
                  <sub>
                    <div>
                      <mul>
                        <adf />
                        <segment_id />
                      </mul>
                      <sin>
                        <mul>
                          <pi />
                          <pi />
                        </mul>
                      </sin>
                    </div>
                    <pi />
                  </sub>
                </sin>
                <sin>
                  <sub>
                    <sin>
                      <segment_id />
                    </sin>
                    <cos>
                      <const value="1.7147724723729347" />
                    </cos>
                  </sub>
                </sin>
              </mul>
            </cos>
            <mul>
              <pi />
              <time />
            </mul>
          </add>
        </sin>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="9" fitness="53.84309309813343" generation="22" index="3" scene="corridor" terrain="smooth" map_seed="1" trial_seeds="1704943537241942539">
    <genome version="2">
      <lrf orientation="204" range="65" threshold="116" />
      <horizontal>
        <add>
          <add>
            <mul>
              <sin>
                <sin>
                  <sin>
                    <sin>
                      <sin>
                        <add>
                          <time />
                          <pi />
                        </add>
                      </sin>
                    </sin>
                  </sin>
                </sin>
              </sin>
              <sin>
                <sub>
                  <div>
                    <segment_id />
                    <segment_id />
                  </div>
                  <mul>
                    <time />
                    <pi />
                  </mul>
                </sub>
              </sin>
            </mul>
            <sin>
              <sin>
                <pi />
              </sin>
            </sin>
          </add>
          <sin>
            <sub>
              <div>
                <segment_id />
                <segment_id />
              </div>
              <mul>
                <time />
                <pi />
              </mul>
            </sub>
          </sin>
        </add>
      </horizontal>
      <vertical>
        <sin>
          <add>
            <cos>
              <mul>
                <sin>
                  <sub>
                    <div>
                      <sin>
                        <add>
                          <cos>
                            <const value="0.009070339730427701" />
                          </cos>
                          <mul>
                            <pi />
                            <time />
                          </mul>
                        </add>
                      </sin>
                      <mul>
                        <adf />
                        <sub>
                          <sin>
                            <mul>
                              <pi />
                              <time />
                            </mul>
                          </sin>
                          <segment_id />
                        </sub>
                      </mul>
                    </div>
                    <pi />
                  </sub>
                </sin>
                <sin>
                  <sub>
                    <cos>
                      <lrf />
                    </cos>
                    <time />
                  </sub>
                </sin>
              </mul>
            </cos>
            <mul>
              <pi />
              <time />
            </mul>
          </add>
        </sin>
      </vertical>
    </genome>
  </entry>
</hall_of_fame>
