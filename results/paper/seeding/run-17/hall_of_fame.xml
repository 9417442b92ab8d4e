<?xml version="1.0" encoding="UTF-8"?>
<hall_of_fame version="1" size="10" aggregate="mean">
  <entry stage="2" rank="0" fitness="110.98011369139283" generation="16" index="48" scene="corridor" terrain="rough" map_seed="766466754883933478" trial_seeds="12859902912209328289">
    <genome version="2">
      <lrf orientation="79" range="9" threshold="122" />
      <horizontal>
        <sin>
          <cos>
            <sub>
              <time />
              <segment_id />
            </sub>
          </cos>
        </sin>
      </horizontal>
      <vertical>
        <div>
          <adf />
          <sin>
            <add>
              <mul>
                <sin>
                  <lrf />
                </sin>
                <cos>
                  <lrf />
                </cos>
              </mul>
              <cos>
                <sub>
                  <pi />
                  <lrf />
                </sub>
              </cos>
            </add>
          </sin>
        </div>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="1" fitness="109.86778896977285" generation="14" index="142" scene="corridor" terrain="rough" map_seed="6518922691286102872" trial_seeds="15852041608312092228">
    <genome version="2">
      <lrf orientation="79" range="153" threshold="243" />
      <horizontal>
        <sin>
          <cos>
            <sub>
              <time />
              <segment_id />
            </sub>
          </cos>
        </sin>
      </horizontal>
      <vertical>
        <div>
          <adf />
          <div>
            <segment_id />
            <div>
              <lrf />
              <const value="0.3126370830118459" />
            </div>
          </div>
        </div>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="2" fitness="108.12321894012989" generation="20" index="86" scene="corridor" terrain="rough" map_seed="8629500267884088536" trial_seeds="8402372205036558090">
    <genome version="2">
      <lrf orientation="79" range="9" threshold="155" />
      <horizontal>
        <sin>
          <sub>
            <time />
            <segment_id />
          </sub>
        </sin>
      </horizontal>
      <vertical>
        <div>
          <adf />
          <sin>
            <add>
              <mul>
                <sin>
                  <lrf />
                </sin>
                <cos>
                  <lrf />
                </cos>
              </mul>
              <cos>
                <sub>
                  <pi />
                  <lrf />
                </sub>
              </cos>
            </add>
          </sin>
        </div>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="3" fitness="108.08327343875183" generation="34" index="104" scene="corridor" terrain="rough" map_seed="2432383676421456918" trial_seeds="16350610703586168140">
    <genome version="2">
      <lrf orientation="79" range="124" threshold="200" />
      <horizontal>
        <sin>
          <sin>
            <sub>
              <pi />
              <sub>
                <time />
                <segment_id />
              </sub>
            </sub>
          </sin>
        </sin>
      </horizontal>
      <vertical>
        <div>
          <adf />
          <sub>
            <sub>
              <time />
              <const value="1.2447563321708182" />
            </sub>
            <sub>
              <time />
              <add>
                <mul>
                  <const value="1.212999338239105" />
                  <const value="0.24528556102992471" />
                </mul>
                <sin>
                  <div>
                    <adf />
                    <sin>
                      <add>
                        <mul>
                          <sin>
                            <div>
                              <adf />
                              <sub>
                                <sub>
                                  <time />
                                  <const value="1.2447563321708182" />
                                </sub>
                                <sub>
                                  <time />
                                  <add>
                                    <mul>
                                      <const value="1.212999338239105" />
                                      <const value="0.24528556102992471" />
                                    </mul>
                                    <sin>
                                      <div>
                                        <adf />
                                        <mul>
                                          <const value="1.212999338239105" />
                                          <const value="0.24528556102992471" />
                                        </mul>
                                      </div>
                                    </sin>
                                  </add>
                                </sub>
                              </sub>
                            </div>
                          </sin>
                          <add>
                            <segment_id />
                            <adf />
                          </add>
                        </mul>
                        <cos>
                          <sub>
                            <pi />
                            <pi />
                          </sub>
                        </cos>
                      </add>
                    </sin>
                  </div>
                </sin>
              </add>
            </sub>
          </sub>
        </div>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="4" fitness="108.04873829961922" generation="10" index="1" scene="corridor" terrain="rough" map_seed="503106863695094135" trial_seeds="1302536929138388758">
    <genome version="2">
      <lrf orientation="79" range="84" threshold="127" />
      <horizontal>
        <sin>
          <cos>
            <sub>
              <time />
              <segment_id />
            </sub>
          </cos>
        </sin>
      </horizontal>
      <vertical>
        <div>
          <adf />
          <cos>
            <sub>
              <pi />
              <lrf />
            </sub>
          </cos>
        </div>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="5" fitness="106.6737608579759" generation="38" index="132" scene="corridor" terrain="rough" map_seed="1531505782116526198" trial_seeds="11224803962899777220">
    <genome version="2">
      <lrf orientation="79" range="9" threshold="122" />
      <horizontal>
        <sin>
          <sub>
            <time />
            <segment_id />
          </sub>
        </sin>
      </horizontal>
      <vertical>
        <div>
          <adf />
          <sin>
            <add>
              <mul>
                <sub>
                  <sub>
                    <time />
                    <const value="1.2447563321708182" />
                  </sub>
                  <sub>
                    <time />
                    <add>
                      <mul>
                        <const value="1.212999338239105" />
                        <const value="0.24528556102992471" />
                      </mul>
                      <sin>
                        <div>
                          <adf />
                          <sin>
                            <add>
                              <mul>
                                <add>
                                  <mul>
                                    <const value="1.212999338239105" />
                                    <const value="0.24528556102992471" />
                                  </mul>
                                  <sin>
                                    <div>
                                      <sub>
                                        <pi />
                                        <lrf />
                                      </sub>
                                      <segment_id />
                                    </div>
                                  </sin>
                                </add>
                                <add>
                                  <segment_id />
                                  <adf />
                                </add>
                              </mul>
                              <cos>
                                <sub>
                                  <pi />
                                  <pi />
                                </sub>
                              </cos>
                            </add>
                          </sin>
                        </div>
                      </sin>
                    </add>
                  </sub>
                </sub>
                <sin>
                  <cos>
                    <sin>
                      <div>
                        <adf />
                        <sin>
                          <add>
                            <mul>
                              <sin>
                                <cos>
                                  <sub>
                                    <time />
                                    <div>
                                      <adf />
                                      <sin>
                                        <add>
                                          <mul>
                                            <sin>
                                              <mul>
                                                <cos>
                                                  <mul>
                                                    <time />
                                                    <segment_id />
                                                  </mul>
                                                </cos>
                                                <mul>
                                                  <const value="1.212999338239105" />
                                                  <cos>
                                                    <lrf />
                                                  </cos>
                                                </mul>
                                              </mul>
                                            </sin>
                                            <add>
                                              <segment_id />
                                              <adf />
                                            </add>
                                          </mul>
                                          <cos>
                                            <sub>
                                              <pi />
                                              <pi />
                                            </sub>
                                          </cos>
                                        </add>
                                      </sin>
                                    </div>
                                  </sub>
                                </cos>
                              </sin>
                              <add>
                                <segment_id />
                                <adf />
                              </add>
                            </mul>
                            <cos>
                              <sub>
                                <pi />
                                <pi />
                              </sub>
                            </cos>
                          </add>
                        </sin>
                      </div>
                    </sin>
                  </cos>
                </sin>
              </mul>
              <cos>
                <sub>
                  <pi />
                  <lrf />
                </sub>
              </cos>
            </add>
          </sin>
        </div>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="6" fitness="105.72368054620436" generation="36" index="117" scene="corridor" terrain="rough" map_seed="5462462456019089991" trial_seeds="7797107951745591021">
    <genome version="2">
      <lrf orientation="79" range="9" threshold="122" />
      <horizontal>
        <sin>
          <sub>
            <time />
            <segment_id />
          </sub>
        </sin>
      </horizontal>
      <vertical>
        <div>
          <adf />
          <sin>
            <add>
              <sin>
                <div>
                  <adf />
                  <sin>
                    <lrf />
                  </sin>
                </div>
              </sin>
              <cos>
                <sub>
                  <pi />
                  <pi />
                </sub>
              </cos>
            </add>
          </sin>
        </div>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="7" fitness="104.96658525592312" generation="32" index="144" scene="corridor" terrain="rough" map_seed="7695373879362874350" trial_seeds="9470023593242748346">
    <genome version="2">
      <lrf orientation="79" range="9" threshold="122" />
      <horizontal>
        <sin>
          <sub>
            <pi />
            <sub>
              <pi />
              <sub>
                <time />
                <segment_id />
              </sub>
            </sub>
          </sub>
        </sin>
      </horizontal>
      <vertical>
        <div>
          <adf />
          <sub>
            <sub>
              <time />
              <const value="1.2447563321708182" />
            </sub>
            <sub>
              <time />
              <add>
                <mul>
                  <const value="1.212999338239105" />
                  <const value="0.24528556102992471" />
                </mul>
                <sin>
                  <div>
                    <adf />
                    <sin>
                      <add>
                        <mul>
                          <sin>
                            <sin>
                              <add>
                                <mul>
                                  <sin>
                                    <lrf />
                                  </sin>
                                  <cos>
                                    <lrf />
                                  </cos>
                                </mul>
                                <cos>
                                  <div>
                                    <adf />
                                    <segment_id />
                                  </div>
                                </cos>
                              </add>
                            </sin>
                          </sin>
                          <add>
                            <segment_id />
                            <adf />
                          </add>
                        </mul>
                        <cos>
                          <div>
                            <adf />
                            <div>
                              <sub>
                                <pi />
                                <lrf />
                              </sub>
                              <segment_id />
                            </div>
                          </div>
                        </cos>
                      </add>
                    </sin>
                  </div>
                </sin>
              </add>
            </sub>
          </sub>
        </div>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="8" fitness="101.91674407083109" generation="36" index="67" scene="corridor" terrain="rough" map_seed="5462462456019089991" trial_seeds="7797107951745591021">
    <genome version="2">
      <lrf orientation="79" range="9" threshold="122" />
      <horizontal>
        <sin>
          <sin>
            <sub>
              <pi />
              <sub>
                <time />
                <segment_id />
              </sub>
            </sub>
          </sin>
        </sin>
      </horizontal>
      <vertical>
        <sin>
          <adf />
        </sin>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="9" fitness="98.8543239599384" generation="26" index="190" scene="corridor" terrain="rough" map_seed="3307952809196304994" trial_seeds="3284781846602034177">
    <genome version="2">
      <lrf orientation="79" range="33" threshold="200" />
      <horizontal>
        <sin>
          <sin>
            <cos>
              <sub>
                <time />
                <segment_id />
              </sub>
            </cos>
          </sin>
        </sin>
      </horizontal>
      <vertical>
        <div>
          <adf />
          <sin>
            <add>
              <mul>
                <sin>
                  <lrf />
                </sin>
                <div>
                  <adf />
                  <sin>
                    <add>
                      <mul>
                        <sin>
                          <lrf />
                        </sin>
                        <cos>
                          <lrf />
                        </cos>
                      </mul>
                      <cos>
                        <lrf />
                      </cos>
                    </add>
                  </sin>
                </div>
              </mul>
              <cos>
                <sub>
                  <pi />
                  <pi />
                </sub>
              </cos>
            </add>
          </sin>
        </div>
      </vertical>
    </genome>
  </entry>
</hall_of_fame>
