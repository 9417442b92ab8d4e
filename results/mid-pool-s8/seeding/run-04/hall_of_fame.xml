<?xml version="1.0" encoding="UTF-8"?>
<hall_of_fame version="1" size="10" aggregate="mean">
  <entry stage="2" rank="0" fitness="128.77894536205088" generation="15" index="45" scene="corridor" terrain="rough" map_seed="4100172303548623394" trial_seeds="3658561584833710780">
    <genome version="2">
      <lrf orientation="89" range="178" threshold="56" />
      <horizontal>
        <div>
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
                        <cos>
                          <const value="1.598750241797609" />
                        </cos>
                      </sin>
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
                    </div>
                  </sub>
                </div>
              </div>
            </sub>
          </div>
          <sub>
            <sin>
              <const value="1.598750241797609" />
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
                  <cos>
                    <cos>
                      <cos>
                        <sub>
                          <add>
                            <add>
                              <time />
                              <time />
                            </add>
                            <cos>
                              <sin>
                                <pi />
                              </sin>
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
                  </cos>
                </sub>
              </cos>
            </cos>
          </sub>
        </cos>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="1" fitness="100.48634095830873" generation="15" index="9" scene="corridor" terrain="rough" map_seed="4100172303548623394" trial_seeds="3658561584833710780">
    <genome version="2">
      <lrf orientation="89" range="178" threshold="112" />
      <horizontal>
        <div>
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
                        <cos>
                          <const value="1.598750241797609" />
                        </cos>
                      </sin>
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
                    </div>
                  </sub>
                </div>
              </div>
            </sub>
          </div>
          <sub>
            <sin>
              <const value="1.598750241797609" />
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
                  <cos>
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
                  </cos>
                </sub>
              </cos>
            </cos>
          </sub>
        </cos>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="2" fitness="100.48634095830873" generation="15" index="26" scene="corridor" terrain="rough" map_seed="4100172303548623394" trial_seeds="3658561584833710780">
    <genome version="2">
      <lrf orientation="89" range="178" threshold="56" />
      <horizontal>
        <div>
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
                        <cos>
                          <const value="1.598750241797609" />
                        </cos>
                      </sin>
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
                    </div>
                  </sub>
                </div>
              </div>
            </sub>
          </div>
          <sub>
            <sin>
              <const value="1.598750241797609" />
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
                  <cos>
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
                  </cos>
                </sub>
              </cos>
            </cos>
          </sub>
        </cos>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="3" fitness="86.9067194459899" generation="11" index="33" scene="corridor" terrain="rough" map_seed="3295557719563428265" trial_seeds="13118736088158680132">
    <genome version="2">
      <lrf orientation="89" range="10" threshold="112" />
      <horizontal>
        <div>
          <sin>
            <time />
          </sin>
          <sub>
            <sin>
              <div>
                <sin>
                  <div>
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
                        <sin>
                          <time />
                        </sin>
                      </sub>
                    </div>
                    <cos>
                      <const value="1.598750241797609" />
                    </cos>
                  </div>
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
                  <cos>
                    <cos>
                      <sub>
                        <add>
                          <cos>
                            <const value="0.9026762387436846" />
                          </cos>
                          <cos>
                            <const value="0.9026762387436846" />
                          </cos>
                        </add>
                        <add>
                          <time />
                          <segment_id />
                        </add>
                      </sub>
                    </cos>
                  </cos>
                </sub>
              </cos>
            </cos>
          </sub>
        </cos>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="4" fitness="82.17059778512247" generation="4" index="32" scene="corridor" terrain="smooth" map_seed="1" trial_seeds="14433591582995607707">
    <genome version="2">
      <lrf orientation="89" range="46" threshold="169" />
      <horizontal>
        <div>
          <sin>
            <time />
          </sin>
          <sub>
            <add>
              <segment_id />
              <lrf />
            </add>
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
                    <mul>
                      <sin>
                        <segment_id />
                      </sin>
                      <mul>
                        <sin>
                          <pi />
                        </sin>
                        <const value="1.7431371285049166" />
                      </mul>
                    </mul>
                    <cos>
                      <const value="0.9026762387436846" />
                    </cos>
                  </add>
                  <sin>
                    <add>
                      <segment_id />
                      <adf />
                    </add>
                  </sin>
                </sub>
              </cos>
            </cos>
          </sub>
        </cos>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="5" fitness="80.17320668092549" generation="12" index="2" scene="corridor" terrain="rough" map_seed="3956678170666468155" trial_seeds="10539931522863118508">
    <genome version="2">
      <lrf orientation="89" range="178" threshold="56" />
      <horizontal>
        <div>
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
                        <cos>
                          <const value="1.598750241797609" />
                        </cos>
                      </sin>
                      <cos>
                        <const value="1.598750241797609" />
                      </cos>
                    </div>
                  </sub>
                </div>
              </div>
            </sub>
          </div>
          <sub>
            <sin>
              <const value="1.598750241797609" />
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
                  <cos>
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
                  </cos>
                </sub>
              </cos>
            </cos>
          </sub>
        </cos>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="6" fitness="80.15165661638034" generation="9" index="14" scene="corridor" terrain="rough" map_seed="8150095246306634219" trial_seeds="12841873910577902170">
    <genome version="2">
      <lrf orientation="89" range="10" threshold="112" />
      <horizontal>
        <div>
          <sin>
            <time />
          </sin>
          <sub>
            <sin>
              <div>
                <sin>
                  <cos>
                    <const value="1.071346512267626" />
                  </cos>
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
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="7" fitness="79.99207921855624" generation="11" index="16" scene="corridor" terrain="rough" map_seed="3295557719563428265" trial_seeds="13118736088158680132">
    <genome version="2">
      <lrf orientation="89" range="10" threshold="112" />
      <horizontal>
        <div>
          <sin>
            <time />
          </sin>
          <sub>
            <sin>
              <div>
                <sin>
                  <cos>
                    <const value="1.071346512267626" />
                  </cos>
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
                  <cos>
                    <cos>
                      <sub>
                        <add>
                          <cos>
                            <sin>
                              <pi />
                            </sin>
                          </cos>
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
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="8" fitness="78.06615040693212" generation="7" index="37" scene="corridor" terrain="rough" map_seed="1239221582146244300" trial_seeds="17092087390378534875">
    <genome version="2">
      <lrf orientation="89" range="10" threshold="158" />
      <horizontal>
        <div>
          <sin>
            <time />
          </sin>
          <sub>
            <sin>
              <div>
                <cos>
                  <time />
                </cos>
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
                <const value="0.9026762387436846" />
              </cos>
            </cos>
          </sub>
        </cos>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="9" fitness="77.94966237093917" generation="9" index="36" scene="corridor" terrain="rough" map_seed="8150095246306634219" trial_seeds="12841873910577902170">
    <genome version="2">
      <lrf orientation="89" range="10" threshold="112" />
      <horizontal>
        <div>
          <sin>
            <time />
          </sin>
          <sub>
            <sin>
              <div>
                <sin>
                  <div>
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
                        <sin>
                          <time />
                        </sin>
                      </sub>
                    </div>
                    <cos>
                      <const value="1.598750241797609" />
                    </cos>
                  </div>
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
      </vertical>
    </genome>
  </entry>
</hall_of_fame>
