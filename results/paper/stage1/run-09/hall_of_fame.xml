<?xml version="1.0" encoding="UTF-8"?>
<hall_of_fame version="1" size="10" aggregate="mean">
  <entry stage="1" rank="0" fitness="317.651540847209" generation="26" index="0" scene="plain" terrain="smooth" map_seed="1" trial_seeds="2368286927199773007">
    <genome version="2">
      <lrf orientation="123" range="44" threshold="248" />
      <horizontal>
        <mul>
          <add>
            <add>
              <add>
                <time />
                <add>
                  <pi />
                  <time />
                </add>
              </add>
              <add>
                <sub>
                  <time />
                  <pi />
                </sub>
                <segment_id />
              </add>
            </add>
            <div>
              <cos>
                <pi />
              </cos>
              <add>
                <pi />
                <time />
              </add>
            </div>
          </add>
          <sub>
            <div>
              <pi />
              <mul>
                <pi />
                <time />
              </mul>
            </div>
            <cos>
              <add>
                <segment_id />
                <time />
              </add>
            </cos>
          </sub>
        </mul>
      </horizontal>
      <vertical>
        <sub>
          <mul>
            <const value="1.140512820091212" />
            <cos>
              <div>
                <time />
                <pi />
              </div>
            </cos>
          </mul>
          <add>
            <segment_id />
            <mul>
              <segment_id />
              <adf />
            </mul>
          </add>
        </sub>
      </vertical>
    </genome>
  </entry>
  <entry stage="1" rank="1" fitness="281.0259904975559" generation="13" index="77" scene="plain" terrain="smooth" map_seed="1" trial_seeds="17336448492562178890">
    <genome version="2">
      <lrf orientation="123" range="44" threshold="248" />
      <horizontal>
        <mul>
          <add>
            <add>
              <add>
                <time />
                <add>
                  <const value="1.2945939166713716" />
                  <cos>
                    <time />
                  </cos>
                </add>
              </add>
              <sub>
                <sin>
                  <time />
                </sin>
                <cos>
                  <div>
                    <const value="0.8411007903657961" />
                    <const value="0.3566657228727421" />
                  </div>
                </cos>
              </sub>
            </add>
            <div>
              <cos>
                <pi />
              </cos>
              <add>
                <pi />
                <time />
              </add>
            </div>
          </add>
          <sub>
            <div>
              <pi />
              <mul>
                <pi />
                <time />
              </mul>
            </div>
            <cos>
              <add>
                <segment_id />
                <time />
              </add>
            </cos>
          </sub>
        </mul>
      </horizontal>
      <vertical>
        <adf />
      </vertical>
    </genome>
  </entry>
  <entry stage="1" rank="2" fitness="264.02245748709373" generation="28" index="176" scene="plain" terrain="smooth" map_seed="1" trial_seeds="6899734198171670649">
    <genome version="2">
      <lrf orientation="123" range="44" threshold="248" />
      <horizontal>
        <mul>
          <add>
            <add>
              <add>
                <time />
                <sin>
                  <mul>
                    <pi />
                    <add>
                      <cos>
                        <sub>
                          <div>
                            <pi />
                            <div>
                              <sin>
                                <cos>
                                  <time />
                                </cos>
                              </sin>
                              <add>
                                <const value="1.1157194769599839" />
                                <segment_id />
                              </add>
                            </div>
                          </div>
                          <cos>
                            <pi />
                          </cos>
                        </sub>
                      </cos>
                      <add>
                        <div>
                          <segment_id />
                          <segment_id />
                        </div>
                        <mul>
                          <cos>
                            <add>
                              <segment_id />
                              <time />
                            </add>
                          </cos>
                          <time />
                        </mul>
                      </add>
                    </add>
                  </mul>
                </sin>
              </add>
              <add>
                <sub>
                  <time />
                  <pi />
                </sub>
                <segment_id />
              </add>
            </add>
            <div>
              <cos>
                <pi />
              </cos>
              <add>
                <pi />
                <time />
              </add>
            </div>
          </add>
          <sub>
            <div>
              <pi />
              <mul>
                <pi />
                <time />
              </mul>
            </div>
            <cos>
              <add>
                <segment_id />
                <time />
              </add>
            </cos>
          </sub>
        </mul>
      </horizontal>
      <vertical>
        <sub>
          <mul>
            <const value="1.140512820091212" />
            <cos>
              <div>
                <time />
                <pi />
              </div>
            </cos>
          </mul>
          <add>
            <segment_id />
            <mul>
              <segment_id />
              <adf />
            </mul>
          </add>
        </sub>
      </vertical>
    </genome>
  </entry>
  <entry stage="1" rank="3" fitness="229.74609146565203" generation="19" index="38" scene="plain" terrain="smooth" map_seed="1" trial_seeds="403383123675023640">
    <genome version="2">
      <lrf orientation="187" range="108" threshold="137" />
      <horizontal>
        <div>
          <mul>
            <pi />
            <time />
          </mul>
          <cos>
            <add>
              <segment_id />
              <time />
            </add>
          </cos>
        </div>
      </horizontal>
      <vertical>
        <sub>
          <sub>
            <sin>
              <const value="1.140512820091212" />
            </sin>
            <add>
              <segment_id />
              <adf />
            </add>
          </sub>
          <add>
            <segment_id />
            <segment_id />
          </add>
        </sub>
      </vertical>
    </genome>
  </entry>
  <entry stage="1" rank="4" fitness="212.0064888092642" generation="28" index="108" scene="plain" terrain="smooth" map_seed="1" trial_seeds="6899734198171670649">
    <genome version="2">
      <lrf orientation="123" range="44" threshold="248" />
      <horizontal>
        <mul>
          <add>
            <add>
              <add>
                <time />
                <cos>
                  <time />
                </cos>
              </add>
              <add>
                <sub>
                  <time />
                  <pi />
                </sub>
                <segment_id />
              </add>
            </add>
            <div>
              <cos>
                <pi />
              </cos>
              <add>
                <pi />
                <time />
              </add>
            </div>
          </add>
          <sub>
            <div>
              <pi />
              <mul>
                <pi />
                <time />
              </mul>
            </div>
            <cos>
              <add>
                <segment_id />
                <time />
              </add>
            </cos>
          </sub>
        </mul>
      </horizontal>
      <vertical>
        <sub>
          <mul>
            <const value="1.140512820091212" />
            <cos>
              <div>
                <time />
                <pi />
              </div>
            </cos>
          </mul>
          <add>
            <segment_id />
            <mul>
              <segment_id />
              <adf />
            </mul>
          </add>
        </sub>
      </vertical>
    </genome>
  </entry>
  <entry stage="1" rank="5" fitness="205.67245261434718" generation="15" index="144" scene="plain" terrain="smooth" map_seed="1" trial_seeds="5381778715968380003">
    <genome version="2">
      <lrf orientation="123" range="44" threshold="248" />
      <horizontal>
        <mul>
          <add>
            <add>
              <sin>
                <div>
                  <sin>
                    <time />
                  </sin>
                  <cos>
                    <cos>
                      <add>
                        <mul>
                          <time />
                          <const value="0.4319712916873879" />
                        </mul>
                        <sin>
                          <time />
                        </sin>
                      </add>
                    </cos>
                  </cos>
                </div>
              </sin>
              <sub>
                <sin>
                  <time />
                </sin>
                <add>
                  <time />
                  <segment_id />
                </add>
              </sub>
            </add>
            <div>
              <cos>
                <pi />
              </cos>
              <add>
                <pi />
                <time />
              </add>
            </div>
          </add>
          <sub>
            <div>
              <pi />
              <mul>
                <pi />
                <time />
              </mul>
            </div>
            <cos>
              <add>
                <segment_id />
                <time />
              </add>
            </cos>
          </sub>
        </mul>
      </horizontal>
      <vertical>
        <add>
          <segment_id />
          <adf />
        </add>
      </vertical>
    </genome>
  </entry>
  <entry stage="1" rank="6" fitness="190.38238871236706" generation="27" index="54" scene="plain" terrain="smooth" map_seed="1" trial_seeds="2075448071768516172">
    <genome version="2">
      <lrf orientation="123" range="44" threshold="248" />
      <horizontal>
        <mul>
          <add>
            <add>
              <add>
                <time />
                <div>
                  <segment_id />
                  <segment_id />
                </div>
              </add>
              <add>
                <sub>
                  <time />
                  <pi />
                </sub>
                <segment_id />
              </add>
            </add>
            <div>
              <cos>
                <pi />
              </cos>
              <add>
                <pi />
                <time />
              </add>
            </div>
          </add>
          <sub>
            <div>
              <pi />
              <mul>
                <pi />
                <time />
              </mul>
            </div>
            <cos>
              <add>
                <segment_id />
                <time />
              </add>
            </cos>
          </sub>
        </mul>
      </horizontal>
      <vertical>
        <add>
          <sub>
            <sub>
              <mul>
                <const value="1.381080503489661" />
                <segment_id />
              </mul>
              <mul>
                <pi />
                <pi />
              </mul>
            </sub>
            <add>
              <sin>
                <const value="1.9214779572197362" />
              </sin>
              <adf />
            </add>
          </sub>
          <add>
            <segment_id />
            <add>
              <segment_id />
              <cos>
                <div>
                  <cos>
                    <div>
                      <const value="0.41301224198186515" />
                      <segment_id />
                    </div>
                  </cos>
                  <segment_id />
                </div>
              </cos>
            </add>
          </add>
        </add>
      </vertical>
    </genome>
  </entry>
  <entry stage="1" rank="7" fitness="176.50955927593057" generation="26" index="79" scene="plain" terrain="smooth" map_seed="1" trial_seeds="2368286927199773007">
    <genome version="2">
      <lrf orientation="123" range="44" threshold="248" />
      <horizontal>
        <mul>
          <add>
            <add>
              <add>
                <time />
                <add>
                  <pi />
                  <time />
                </add>
              </add>
              <div>
                <segment_id />
                <segment_id />
              </div>
            </add>
            <div>
              <cos>
                <pi />
              </cos>
              <add>
                <pi />
                <time />
              </add>
            </div>
          </add>
          <sub>
            <div>
              <pi />
              <mul>
                <pi />
                <time />
              </mul>
            </div>
            <cos>
              <add>
                <segment_id />
                <time />
              </add>
            </cos>
          </sub>
        </mul>
      </horizontal>
      <vertical>
        <sub>
          <mul>
            <const value="1.140512820091212" />
            <cos>
              <div>
                <time />
                <pi />
              </div>
            </cos>
          </mul>
          <add>
            <segment_id />
            <mul>
              <segment_id />
              <adf />
            </mul>
          </add>
        </sub>
      </vertical>
    </genome>
  </entry>
  <entry stage="1" rank="8" fitness="168.6949470549817" generation="28" index="134" scene="plain" terrain="smooth" map_seed="1" trial_seeds="6899734198171670649">
    <genome version="2">
      <lrf orientation="123" range="44" threshold="248" />
      <horizontal>
        <mul>
          <add>
            <add>
              <add>
                <time />
                <add>
                  <pi />
                  <time />
                </add>
              </add>
              <add>
                <sub>
                  <time />
                  <pi />
                </sub>
                <segment_id />
              </add>
            </add>
            <div>
              <add>
                <segment_id />
                <time />
              </add>
              <add>
                <pi />
                <time />
              </add>
            </div>
          </add>
          <sub>
            <div>
              <pi />
              <mul>
                <pi />
                <time />
              </mul>
            </div>
            <cos>
              <add>
                <segment_id />
                <time />
              </add>
            </cos>
          </sub>
        </mul>
      </horizontal>
      <vertical>
        <add>
          <sub>
            <sub>
              <mul>
                <const value="1.381080503489661" />
                <segment_id />
              </mul>
              <mul>
                <pi />
                <pi />
              </mul>
            </sub>
            <add>
              <sin>
                <const value="1.9214779572197362" />
              </sin>
              <adf />
            </add>
          </sub>
          <div>
            <const value="0.41301224198186515" />
            <segment_id />
          </div>
        </add>
      </vertical>
    </genome>
  </entry>
  <entry stage="1" rank="9" fitness="166.30818061675572" generation="28" index="101" scene="plain" terrain="smooth" map_seed="1" trial_seeds="6899734198171670649">
    <genome version="2">
      <lrf orientation="123" range="44" threshold="248" />
      <horizontal>
        <mul>
          <add>
            <add>
              <add>
                <time />
                <sin>
                  <add>
                    <time />
                    <add>
                      <segment_id />
                      <segment_id />
                    </add>
                  </add>
                </sin>
              </add>
              <add>
                <sub>
                  <time />
                  <pi />
                </sub>
                <segment_id />
              </add>
            </add>
            <div>
              <cos>
                <pi />
              </cos>
              <add>
                <pi />
                <time />
              </add>
            </div>
          </add>
          <sub>
            <div>
              <pi />
              <mul>
                <pi />
                <time />
              </mul>
            </div>
            <cos>
              <add>
                <segment_id />
                <time />
              </add>
            </cos>
          </sub>
        </mul>
      </horizontal>
      <vertical>
        <sub>
          <mul>
            <const value="1.140512820091212" />
            <cos>
              <div>
                <time />
                <pi />
              </div>
            </cos>
          </mul>
          <add>
            <segment_id />
            <mul>
              <segment_id />
              <adf />
            </mul>
          </add>
        </sub>
      </vertical>
    </genome>
  </entry>
</hall_of_fame>
