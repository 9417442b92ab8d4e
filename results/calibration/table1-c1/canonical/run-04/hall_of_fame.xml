<?xml version="1.0" encoding="UTF-8"?>
<hall_of_fame version="1" size="10" aggregate="mean">
  <entry stage="2" rank="0" fitness="60.58782855983844" generation="5" index="127" scene="corridor" terrain="smooth" map_seed="1" trial_seeds="543866960647073421">
    <genome version="2">
      <lrf orientation="39" range="252" threshold="209" />
      <horizontal>
        <div>
          <segment_id />
          <add>
            <mul>
              <mul>
                <const value="1.9426099596743378" />
                <lrf />
              </mul>
              <mul>
                <time />
                <mul>
                  <time />
                  <mul>
                    <segment_id />
                    <segment_id />
                  </mul>
                </mul>
              </mul>
            </mul>
            <time />
          </add>
        </div>
      </horizontal>
      <vertical>
        <mul>
          <div>
            <add>
              <add>
                <sub>
                  <const value="0.24357452954587355" />
                  <const value="1.1071591343636826" />
                </sub>
                <add>
                  <pi />
                  <const value="0.6500427913518849" />
                </add>
              </add>
              <sub>
                <sub>
                  <lrf />
                  <lrf />
                </sub>
                <div>
                  <pi />
                  <lrf />
                </div>
              </sub>
            </add>
            <sin>
              <mul>
                <sub>
                  <adf />
                  <const value="1.7887312623943272" />
                </sub>
                <cos>
                  <pi />
                </cos>
              </mul>
            </sin>
          </div>
          <sin>
            <add>
              <mul>
                <sub>
                  <time />
                  <lrf />
                </sub>
                <add>
                  <pi />
                  <adf />
                </add>
              </mul>
              <mul>
                <sin>
                  <cos>
                    <mul>
                      <mul>
                        <time />
                        <lrf />
                      </mul>
                      <cos>
                        <const value="1.1110154886736707" />
                      </cos>
                    </mul>
                  </cos>
                </sin>
                <cos>
                  <lrf />
                </cos>
              </mul>
            </add>
          </sin>
        </mul>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="1" fitness="56.4258277107745" generation="4" index="0" scene="corridor" terrain="smooth" map_seed="1" trial_seeds="6346602133593152160">
    <genome version="2">
      <lrf orientation="39" range="252" threshold="184" />
      <horizontal>
        <div>
          <segment_id />
          <add>
            <mul>
              <mul>
                <const value="1.9426099596743378" />
                <lrf />
              </mul>
              <mul>
                <time />
                <mul>
                  <time />
                  <sin>
                    <pi />
                  </sin>
                </mul>
              </mul>
            </mul>
            <time />
          </add>
        </div>
      </horizontal>
      <vertical>
        <mul>
          <div>
            <add>
              <add>
                <sub>
                  <const value="0.24357452954587355" />
                  <const value="1.1071591343636826" />
                </sub>
                <add>
                  <pi />
                  <const value="0.6500427913518849" />
                </add>
              </add>
              <sub>
                <sub>
                  <lrf />
                  <lrf />
                </sub>
                <div>
                  <pi />
                  <lrf />
                </div>
              </sub>
            </add>
            <sin>
              <mul>
                <sub>
                  <adf />
                  <const value="1.7887312623943272" />
                </sub>
                <cos>
                  <pi />
                </cos>
              </mul>
            </sin>
          </div>
          <sin>
            <add>
              <mul>
                <sub>
                  <time />
                  <lrf />
                </sub>
                <add>
                  <pi />
                  <adf />
                </add>
              </mul>
              <mul>
                <add>
                  <adf />
                  <adf />
                </add>
                <cos>
                  <lrf />
                </cos>
              </mul>
            </add>
          </sin>
        </mul>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="2" fitness="52.731484365386464" generation="47" index="175" scene="corridor" terrain="rough" map_seed="5896229892971694753" trial_seeds="10893087333391799529">
    <genome version="2">
      <lrf orientation="39" range="252" threshold="197" />
      <horizontal>
        <div>
          <segment_id />
          <add>
            <mul>
              <mul>
                <time />
                <sub>
                  <pi />
                  <lrf />
                </sub>
              </mul>
              <mul>
                <time />
                <mul>
                  <mul>
                    <const value="1.9426099596743378" />
                    <lrf />
                  </mul>
                  <mul>
                    <mul>
                      <time />
                      <mul>
                        <time />
                        <mul>
                          <mul>
                            <const value="1.9426099596743378" />
                            <lrf />
                          </mul>
                          <mul>
                            <time />
                            <mul>
                              <time />
                              <mul>
                                <time />
                                <div>
                                  <segment_id />
                                  <pi />
                                </div>
                              </mul>
                            </mul>
                          </mul>
                        </mul>
                      </mul>
                    </mul>
                    <mul>
                      <mul>
                        <const value="1.9426099596743378" />
                        <lrf />
                      </mul>
                      <mul>
                        <time />
                        <mul>
                          <time />
                          <mul>
                            <mul>
                              <mul>
                                <const value="1.9426099596743378" />
                                <lrf />
                              </mul>
                              <lrf />
                            </mul>
                            <mul>
                              <mul>
                                <const value="1.9426099596743378" />
                                <lrf />
                              </mul>
                              <mul>
                                <add>
                                  <add>
                                    <const value="0.06079622148554287" />
                                    <time />
                                  </add>
                                  <time />
                                </add>
                                <time />
                              </mul>
                            </mul>
                          </mul>
                        </mul>
                      </mul>
                    </mul>
                  </mul>
                </mul>
              </mul>
            </mul>
            <time />
          </add>
        </div>
      </horizontal>
      <vertical>
        <mul>
          <cos>
            <lrf />
          </cos>
          <sin>
            <add>
              <mul>
                <sub>
                  <time />
                  <lrf />
                </sub>
                <mul>
                  <sub>
                    <adf />
                    <const value="1.7887312623943272" />
                  </sub>
                  <cos>
                    <adf />
                  </cos>
                </mul>
              </mul>
              <mul>
                <cos>
                  <lrf />
                </cos>
                <cos>
                  <lrf />
                </cos>
              </mul>
            </add>
          </sin>
        </mul>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="3" fitness="50.038523061667185" generation="4" index="1" scene="corridor" terrain="smooth" map_seed="1" trial_seeds="6346602133593152160">
    <genome version="2">
      <lrf orientation="39" range="252" threshold="184" />
      <horizontal>
        <div>
          <segment_id />
          <add>
            <mul>
              <mul>
                <const value="1.9426099596743378" />
                <lrf />
              </mul>
              <mul>
                <time />
                <mul>
                  <time />
                  <sin>
                    <pi />
                  </sin>
                </mul>
              </mul>
            </mul>
            <time />
          </add>
        </div>
      </horizontal>
      <vertical>
        <mul>
          <div>
            <add>
              <add>
                <sub>
                  <const value="0.24357452954587355" />
                  <const value="1.1071591343636826" />
                </sub>
                <add>
                  <pi />
                  <const value="0.6500427913518849" />
                </add>
              </add>
              <sub>
                <sub>
                  <lrf />
                  <lrf />
                </sub>
                <div>
                  <pi />
                  <lrf />
                </div>
              </sub>
            </add>
            <sin>
              <mul>
                <sub>
                  <adf />
                  <const value="1.7887312623943272" />
                </sub>
                <cos>
                  <pi />
                </cos>
              </mul>
            </sin>
          </div>
          <sin>
            <add>
              <mul>
                <sub>
                  <time />
                  <lrf />
                </sub>
                <add>
                  <pi />
                  <adf />
                </add>
              </mul>
              <mul>
                <add>
                  <adf />
                  <sin>
                    <sin>
                      <lrf />
                    </sin>
                  </sin>
                </add>
                <cos>
                  <lrf />
                </cos>
              </mul>
            </add>
          </sin>
        </mul>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="4" fitness="49.600608367344044" generation="41" index="45" scene="corridor" terrain="rough" map_seed="6334283999322264602" trial_seeds="16973644370034934968">
    <genome version="2">
      <lrf orientation="39" range="252" threshold="197" />
      <horizontal>
        <div>
          <segment_id />
          <add>
            <mul>
              <mul>
                <mul>
                  <time />
                  <sin>
                    <add>
                      <div>
                        <mul>
                          <time />
                          <mul>
                            <time />
                            <mul>
                              <const value="1.9426099596743378" />
                              <lrf />
                            </mul>
                          </mul>
                        </mul>
                        <sub>
                          <div>
                            <segment_id />
                            <sub>
                              <time />
                              <lrf />
                            </sub>
                          </div>
                          <mul>
                            <cos>
                              <lrf />
                            </cos>
                            <time />
                          </mul>
                        </sub>
                      </div>
                      <sin>
                        <div>
                          <pi />
                          <cos>
                            <sub>
                              <pi />
                              <time />
                            </sub>
                          </cos>
                        </div>
                      </sin>
                    </add>
                  </sin>
                </mul>
                <mul>
                  <mul>
                    <const value="1.9426099596743378" />
                    <lrf />
                  </mul>
                  <add>
                    <sin>
                      <mul>
                        <time />
                        <pi />
                      </mul>
                    </sin>
                    <mul>
                      <mul>
                        <time />
                        <mul>
                          <time />
                          <sub>
                            <pi />
                            <lrf />
                          </sub>
                        </mul>
                      </mul>
                      <lrf />
                    </mul>
                  </add>
                </mul>
              </mul>
              <mul>
                <mul>
                  <time />
                  <mul>
                    <time />
                    <div>
                      <segment_id />
                      <cos>
                        <sub>
                          <pi />
                          <time />
                        </sub>
                      </cos>
                    </div>
                  </mul>
                </mul>
                <mul>
                  <time />
                  <mul>
                    <mul>
                      <const value="1.9426099596743378" />
                      <lrf />
                    </mul>
                    <mul>
                      <time />
                      <mul>
                        <time />
                        <mul>
                          <time />
                          <div>
                            <segment_id />
                            <cos>
                              <sub>
                                <pi />
                                <time />
                              </sub>
                            </cos>
                          </div>
                        </mul>
                      </mul>
                    </mul>
                  </mul>
                </mul>
              </mul>
            </mul>
            <time />
          </add>
        </div>
      </horizontal>
      <vertical>
        <mul>
          <div>
            <add>
              <mul>
                <add>
                  <adf />
                  <sin>
                    <sin>
                      <sub>
                        <pi />
                        <const value="0.006811825807458982" />
                      </sub>
                    </sin>
                  </sin>
                </add>
                <cos>
                  <lrf />
                </cos>
              </mul>
              <sub>
                <sub>
                  <lrf />
                  <lrf />
                </sub>
                <div>
                  <pi />
                  <lrf />
                </div>
              </sub>
            </add>
            <sub>
              <adf />
              <const value="1.7887312623943272" />
            </sub>
          </div>
          <sin>
            <add>
              <mul>
                <sub>
                  <time />
                  <lrf />
                </sub>
                <add>
                  <pi />
                  <adf />
                </add>
              </mul>
              <mul>
                <add>
                  <adf />
                  <mul>
                    <sub>
                      <time />
                      <lrf />
                    </sub>
                    <cos>
                      <add>
                        <pi />
                        <adf />
                      </add>
                    </cos>
                  </mul>
                </add>
                <cos>
                  <lrf />
                </cos>
              </mul>
            </add>
          </sin>
        </mul>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="5" fitness="49.12568125966459" generation="57" index="118" scene="corridor" terrain="rough" map_seed="661451064527341872" trial_seeds="17889013086462528078">
    <genome version="2">
      <lrf orientation="39" range="252" threshold="191" />
      <horizontal>
        <div>
          <segment_id />
          <add>
            <mul>
              <mul>
                <const value="1.9426099596743378" />
                <lrf />
              </mul>
              <mul>
                <time />
                <mul>
                  <mul>
                    <mul>
                      <div>
                        <segment_id />
                        <add>
                          <div>
                            <segment_id />
                            <add>
                              <segment_id />
                              <time />
                            </add>
                          </div>
                          <time />
                        </add>
                      </div>
                      <mul>
                        <mul>
                          <const value="1.9426099596743378" />
                          <lrf />
                        </mul>
                        <add>
                          <sin>
                            <mul>
                              <time />
                              <pi />
                            </mul>
                          </sin>
                          <mul>
                            <mul>
                              <mul>
                                <sub>
                                  <sub>
                                    <pi />
                                    <lrf />
                                  </sub>
                                  <sin>
                                    <mul>
                                      <lrf />
                                      <const value="1.830853576536236" />
                                    </mul>
                                  </sin>
                                </sub>
                                <cos>
                                  <mul>
                                    <time />
                                    <mul>
                                      <mul>
                                        <const value="1.9426099596743378" />
                                        <lrf />
                                      </mul>
                                      <mul>
                                        <mul>
                                          <const value="1.9426099596743378" />
                                          <lrf />
                                        </mul>
                                        <mul>
                                          <mul>
                                            <const value="1.9426099596743378" />
                                            <lrf />
                                          </mul>
                                          <time />
                                        </mul>
                                      </mul>
                                    </mul>
                                  </mul>
                                </cos>
                              </mul>
                              <const value="1.9426099596743378" />
                            </mul>
                            <lrf />
                          </mul>
                        </add>
                      </mul>
                    </mul>
                    <mul>
                      <time />
                      <add>
                        <mul>
                          <mul>
                            <const value="1.9426099596743378" />
                            <lrf />
                          </mul>
                          <mul>
                            <time />
                            <mul>
                              <time />
                              <mul>
                                <time />
                                <mul>
                                  <time />
                                  <mul>
                                    <time />
                                    <mul>
                                      <time />
                                      <mul>
                                        <time />
                                        <add>
                                          <mul>
                                            <mul>
                                              <const value="1.9426099596743378" />
                                              <lrf />
                                            </mul>
                                            <mul>
                                              <time />
                                              <mul>
                                                <time />
                                                <mul>
                                                  <time />
                                                  <segment_id />
                                                </mul>
                                              </mul>
                                            </mul>
                                          </mul>
                                          <time />
                                        </add>
                                      </mul>
                                    </mul>
                                  </mul>
                                </mul>
                              </mul>
                            </mul>
                          </mul>
                        </mul>
                        <mul>
                          <time />
                          <mul>
                            <mul>
                              <time />
                              <div>
                                <pi />
                                <sub>
                                  <pi />
                                  <lrf />
                                </sub>
                              </div>
                            </mul>
                            <lrf />
                          </mul>
                        </mul>
                      </add>
                    </mul>
                  </mul>
                  <add>
                    <mul>
                      <cos>
                        <mul>
                          <pi />
                          <add>
                            <sin>
                              <add>
                                <mul>
                                  <const value="1.9426099596743378" />
                                  <lrf />
                                </mul>
                                <lrf />
                              </add>
                            </sin>
                            <time />
                          </add>
                        </mul>
                      </cos>
                      <mul>
                        <time />
                        <mul>
                          <time />
                          <sin>
                            <pi />
                          </sin>
                        </mul>
                      </mul>
                    </mul>
                    <time />
                  </add>
                </mul>
              </mul>
            </mul>
            <time />
          </add>
        </div>
      </horizontal>
      <vertical>
        <mul>
          <div>
            <sin>
              <add>
                <mul>
                  <mul>
                    <add>
                      <adf />
                      <sin>
                        <sin>
                          <lrf />
                        </sin>
                      </sin>
                    </add>
                    <add>
                      <mul>
                        <add>
                          <adf />
                          <sub>
                            <adf />
                            <const value="1.7887312623943272" />
                          </sub>
                        </add>
                        <cos>
                          <lrf />
                        </cos>
                      </mul>
                      <sin>
                        <sin>
                          <lrf />
                        </sin>
                      </sin>
                    </add>
                  </mul>
                  <cos>
                    <lrf />
                  </cos>
                </mul>
                <mul>
                  <add>
                    <mul>
                      <add>
                        <adf />
                        <pi />
                      </add>
                      <cos>
                        <lrf />
                      </cos>
                    </mul>
                    <adf />
                  </add>
                  <mul>
                    <sub>
                      <time />
                      <lrf />
                    </sub>
                    <sin>
                      <add>
                        <mul>
                          <cos>
                            <lrf />
                          </cos>
                          <add>
                            <pi />
                            <adf />
                          </add>
                        </mul>
                        <mul>
                          <add>
                            <adf />
                            <div>
                              <add>
                                <add>
                                  <adf />
                                  <adf />
                                </add>
                                <sub>
                                  <add>
                                    <mul>
                                      <sub>
                                        <time />
                                        <lrf />
                                      </sub>
                                      <add>
                                        <pi />
                                        <adf />
                                      </add>
                                    </mul>
                                    <mul>
                                      <add>
                                        <adf />
                                        <sin>
                                          <sub>
                                            <pi />
                                            <const value="0.006811825807458982" />
                                          </sub>
                                        </sin>
                                      </add>
                                      <cos>
                                        <lrf />
                                      </cos>
                                    </mul>
                                  </add>
                                  <div>
                                    <add>
                                      <mul>
                                        <sub>
                                          <time />
                                          <lrf />
                                        </sub>
                                        <add>
                                          <pi />
                                          <adf />
                                        </add>
                                      </mul>
                                      <add>
                                        <pi />
                                        <adf />
                                      </add>
                                    </add>
                                    <lrf />
                                  </div>
                                </sub>
                              </add>
                              <sin>
                                <pi />
                              </sin>
                            </div>
                          </add>
                          <cos>
                            <lrf />
                          </cos>
                        </mul>
                      </add>
                    </sin>
                  </mul>
                </mul>
              </add>
            </sin>
            <lrf />
          </div>
          <sin>
            <add>
              <mul>
                <sub>
                  <time />
                  <lrf />
                </sub>
                <add>
                  <pi />
                  <adf />
                </add>
              </mul>
              <mul>
                <add>
                  <adf />
                  <sub>
                    <adf />
                    <const value="1.7887312623943272" />
                  </sub>
                </add>
                <cos>
                  <lrf />
                </cos>
              </mul>
            </add>
          </sin>
        </mul>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="6" fitness="46.97935259228159" generation="64" index="181" scene="corridor" terrain="rough" map_seed="1113513174339154246" trial_seeds="8542179444969800689">
    <genome version="2">
      <lrf orientation="39" range="252" threshold="191" />
      <horizontal>
        <div>
          <segment_id />
          <add>
            <mul>
              <mul>
                <time />
                <mul>
                  <const value="1.9426099596743378" />
                  <lrf />
                </mul>
              </mul>
              <mul>
                <time />
                <mul>
                  <time />
                  <mul>
                    <mul>
                      <time />
                      <div>
                        <pi />
                        <sin>
                          <mul>
                            <sub>
                              <mul>
                                <mul>
                                  <time />
                                  <segment_id />
                                </mul>
                                <mul>
                                  <time />
                                  <pi />
                                </mul>
                              </mul>
                              <sin>
                                <sin>
                                  <pi />
                                </sin>
                              </sin>
                            </sub>
                            <time />
                          </mul>
                        </sin>
                      </div>
                    </mul>
                    <lrf />
                  </mul>
                </mul>
              </mul>
            </mul>
            <time />
          </add>
        </div>
      </horizontal>
      <vertical>
        <mul>
          <div>
            <add>
              <add>
                <adf />
                <adf />
              </add>
              <sub>
                <mul>
                  <sub>
                    <time />
                    <lrf />
                  </sub>
                  <pi />
                </mul>
                <div>
                  <add>
                    <sin>
                      <cos>
                        <lrf />
                      </cos>
                    </sin>
                    <add>
                      <pi />
                      <adf />
                    </add>
                  </add>
                  <lrf />
                </div>
              </sub>
            </add>
            <sin>
              <pi />
            </sin>
          </div>
          <sin>
            <add>
              <mul>
                <sub>
                  <time />
                  <lrf />
                </sub>
                <add>
                  <pi />
                  <adf />
                </add>
              </mul>
              <mul>
                <add>
                  <adf />
                  <cos>
                    <lrf />
                  </cos>
                </add>
                <cos>
                  <lrf />
                </cos>
              </mul>
            </add>
          </sin>
        </mul>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="7" fitness="46.52872487961517" generation="5" index="5" scene="corridor" terrain="smooth" map_seed="1" trial_seeds="543866960647073421">
    <genome version="2">
      <lrf orientation="39" range="252" threshold="158" />
      <horizontal>
        <div>
          <segment_id />
          <add>
            <mul>
              <mul>
                <const value="1.9426099596743378" />
                <lrf />
              </mul>
              <mul>
                <time />
                <mul>
                  <time />
                  <sin>
                    <pi />
                  </sin>
                </mul>
              </mul>
            </mul>
            <time />
          </add>
        </div>
      </horizontal>
      <vertical>
        <mul>
          <cos>
            <adf />
          </cos>
          <sin>
            <add>
              <mul>
                <sub>
                  <time />
                  <lrf />
                </sub>
                <add>
                  <pi />
                  <adf />
                </add>
              </mul>
              <mul>
                <add>
                  <adf />
                  <adf />
                </add>
                <cos>
                  <lrf />
                </cos>
              </mul>
            </add>
          </sin>
        </mul>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="8" fitness="46.38135585079436" generation="33" index="120" scene="corridor" terrain="rough" map_seed="6792577050565571645" trial_seeds="9716894982958006656">
    <genome version="2">
      <lrf orientation="39" range="252" threshold="209" />
      <horizontal>
        <div>
          <segment_id />
          <add>
            <mul>
              <mul>
                <time />
                <add>
                  <mul>
                    <time />
                    <sub>
                      <time />
                      <lrf />
                    </sub>
                  </mul>
                  <time />
                </add>
              </mul>
              <mul>
                <time />
                <mul>
                  <time />
                  <mul>
                    <mul>
                      <time />
                      <div>
                        <pi />
                        <sin>
                          <mul>
                            <sub>
                              <mul>
                                <mul>
                                  <segment_id />
                                  <time />
                                </mul>
                                <cos>
                                  <time />
                                </cos>
                              </mul>
                              <sin>
                                <sin>
                                  <pi />
                                </sin>
                              </sin>
                            </sub>
                            <sub>
                              <add>
                                <mul>
                                  <add>
                                    <mul>
                                      <cos>
                                        <mul>
                                          <cos>
                                            <lrf />
                                          </cos>
                                          <time />
                                        </mul>
                                      </cos>
                                      <div>
                                        <lrf />
                                        <lrf />
                                      </div>
                                    </mul>
                                    <time />
                                  </add>
                                  <mul>
                                    <time />
                                    <pi />
                                  </mul>
                                </mul>
                                <time />
                              </add>
                              <sin>
                                <sin>
                                  <pi />
                                </sin>
                              </sin>
                            </sub>
                          </mul>
                        </sin>
                      </div>
                    </mul>
                    <lrf />
                  </mul>
                </mul>
              </mul>
            </mul>
            <time />
          </add>
        </div>
      </horizontal>
      <vertical>
        <mul>
          <div>
            <add>
              <add>
                <time />
                <add>
                  <mul>
                    <add>
                      <adf />
                      <adf />
                    </add>
                    <sin>
                      <pi />
                    </sin>
                  </mul>
                  <adf />
                </add>
              </add>
              <sub>
                <mul>
                  <sub>
                    <time />
                    <lrf />
                  </sub>
                  <pi />
                </mul>
                <div>
                  <add>
                    <mul>
                      <sub>
                        <time />
                        <lrf />
                      </sub>
                      <add>
                        <pi />
                        <adf />
                      </add>
                    </mul>
                    <add>
                      <pi />
                      <adf />
                    </add>
                  </add>
                  <lrf />
                </div>
              </sub>
            </add>
            <sin>
              <pi />
            </sin>
          </div>
          <sin>
            <add>
              <mul>
                <sub>
                  <time />
                  <lrf />
                </sub>
                <add>
                  <pi />
                  <adf />
                </add>
              </mul>
              <mul>
                <add>
                  <adf />
                  <sin>
                    <sub>
                      <pi />
                      <const value="0.006811825807458982" />
                    </sub>
                  </sin>
                </add>
                <cos>
                  <lrf />
                </cos>
              </mul>
            </add>
          </sin>
        </mul>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="9" fitness="46.06838737692341" generation="36" index="17" scene="corridor" terrain="rough" map_seed="2191020275079099172" trial_seeds="15179641422097433196">
    <genome version="2">
      <lrf orientation="39" range="252" threshold="197" />
      <horizontal>
        <div>
          <segment_id />
          <add>
            <add>
              <sin>
                <add>
                  <div>
                    <mul>
                      <time />
                      <mul>
                        <time />
                        <mul>
                          <const value="1.9426099596743378" />
                          <lrf />
                        </mul>
                      </mul>
                    </mul>
                    <sub>
                      <sub>
                        <pi />
                        <lrf />
                      </sub>
                      <mul>
                        <cos>
                          <lrf />
                        </cos>
                        <time />
                      </mul>
                    </sub>
                  </div>
                  <sin>
                    <div>
                      <pi />
                      <cos>
                        <sub>
                          <pi />
                          <time />
                        </sub>
                      </cos>
                    </div>
                  </sin>
                </add>
              </sin>
              <mul>
                <mul>
                  <const value="1.9426099596743378" />
                  <lrf />
                </mul>
                <lrf />
              </mul>
            </add>
            <time />
          </add>
        </div>
      </horizontal>
      <vertical>
        <mul>
          <div>
            <add>
              <mul>
                <add>
                  <adf />
                  <sin>
                    <sin>
                      <lrf />
                    </sin>
                  </sin>
                </add>
                <cos>
                  <lrf />
                </cos>
              </mul>
              <sub>
                <sub>
                  <lrf />
                  <lrf />
                </sub>
                <div>
                  <pi />
                  <lrf />
                </div>
              </sub>
            </add>
            <sub>
              <adf />
              <const value="1.7887312623943272" />
            </sub>
          </div>
          <sin>
            <add>
              <mul>
                <sub>
                  <time />
                  <lrf />
                </sub>
                <add>
                  <pi />
                  <adf />
                </add>
              </mul>
              <mul>
                <add>
                  <adf />
                  <mul>
                    <add>
                      <adf />
                      <adf />
                    </add>
                    <cos>
                      <lrf />
                    </cos>
                  </mul>
                </add>
                <cos>
                  <lrf />
                </cos>
              </mul>
            </add>
          </sin>
        </mul>
      </vertical>
    </genome>
  </entry>
</hall_of_fame>
