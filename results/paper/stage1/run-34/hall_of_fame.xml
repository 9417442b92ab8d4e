<?xml version="1.0" encoding="UTF-8"?>
<hall_of_fame version="1" size="10" aggregate="mean">
  <entry stage="1" rank="0" fitness="162.45904125074676" generation="29" index="172" scene="plain" terrain="smooth" map_seed="1" trial_seeds="4198782379397495189">
    <genome version="2">
      <lrf orientation="70" range="158" threshold="172" />
      <horizontal>
        <sub>
          <sub>
            <time />
            <time />
          </sub>
          <sub>
            <segment_id />
            <sub>
              <segment_id />
              <cos>
                <sub>
                  <sin>
                    <const value="1.8059646603445423" />
                  </sin>
                  <add>
                    <add>
                      <time />
                      <sin>
                        <const value="1.8059646603445423" />
                      </sin>
                    </add>
                    <sub>
                      <segment_id />
                      <cos>
                        <sin>
                          <time />
                        </sin>
                      </cos>
                    </sub>
                  </add>
                </sub>
              </cos>
            </sub>
          </sub>
        </sub>
      </horizontal>
      <vertical>
        <adf />
      </vertical>
    </genome>
  </entry>
  <entry stage="1" rank="1" fitness="106.86774115293964" generation="9" index="189" scene="plain" terrain="smooth" map_seed="1" trial_seeds="2303568350371742281">
    <genome version="2">
      <lrf orientation="243" range="198" threshold="111" />
      <horizontal>
        <add>
          <cos>
            <sub>
              <segment_id />
              <time />
            </sub>
          </cos>
          <sin>
            <sub>
              <const value="1.6765915792240664" />
              <const value="1.9424479360474383" />
            </sub>
          </sin>
        </add>
      </horizontal>
      <vertical>
        <sub>
          <add>
            <adf />
            <adf />
          </add>
          <div>
            <cos>
              <const value="0.4253110946681289" />
            </cos>
            <sub>
              <time />
              <segment_id />
            </sub>
          </div>
        </sub>
      </vertical>
    </genome>
  </entry>
  <entry stage="1" rank="2" fitness="81.13580471442417" generation="13" index="158" scene="plain" terrain="smooth" map_seed="1" trial_seeds="17894369351851185921">
    <genome version="2">
      <lrf orientation="243" range="198" threshold="111" />
      <horizontal>
        <add>
          <cos>
            <sub>
              <segment_id />
              <time />
            </sub>
          </cos>
          <sin>
            <sub>
              <sin>
                <pi />
              </sin>
              <const value="1.9424479360474383" />
            </sub>
          </sin>
        </add>
      </horizontal>
      <vertical>
        <adf />
      </vertical>
    </genome>
  </entry>
  <entry stage="1" rank="3" fitness="79.4929678711073" generation="26" index="2" scene="plain" terrain="smooth" map_seed="1" trial_seeds="7648545653266825442">
    <genome version="2">
      <lrf orientation="250" range="129" threshold="121" />
      <horizontal>
        <div>
          <add>
            <time />
            <add>
              <div>
                <pi />
                <pi />
              </div>
              <sin>
                <sub>
                  <const value="1.6765915792240664" />
                  <const value="1.9424479360474383" />
                </sub>
              </sin>
            </add>
          </add>
          <sin>
            <sin>
              <sub>
                <sub>
                  <time />
                  <segment_id />
                </sub>
                <cos>
                  <segment_id />
                </cos>
              </sub>
            </sin>
          </sin>
        </div>
      </horizontal>
      <vertical>
        <add>
          <cos>
            <mul>
              <time />
              <pi />
            </mul>
          </cos>
          <add>
            <pi />
            <adf />
          </add>
        </add>
      </vertical>
    </genome>
  </entry>
  <entry stage="1" rank="4" fitness="70.68013371203611" generation="9" index="48" scene="plain" terrain="smooth" map_seed="1" trial_seeds="2303568350371742281">
    <genome version="2">
      <lrf orientation="250" range="129" threshold="121" />
      <horizontal>
        <div>
          <add>
            <add>
              <sub>
                <const value="1.242389140239074" />
                <const value="0.6849498771165958" />
              </sub>
              <cos>
                <sin>
                  <time />
                </sin>
              </cos>
            </add>
            <add>
              <sub>
                <mul>
                  <const value="1.3190707418282595" />
                  <const value="0.9538257874385527" />
                </mul>
                <add>
                  <time />
                  <segment_id />
                </add>
              </sub>
              <cos>
                <sub>
                  <segment_id />
                  <const value="0.6250216640612776" />
                </sub>
              </cos>
            </add>
          </add>
          <sin>
            <sin>
              <div>
                <mul>
                  <div>
                    <pi />
                    <sub>
                      <time />
                      <segment_id />
                    </sub>
                  </div>
                  <div>
                    <const value="1.922391699199607" />
                    <const value="1.024840560011157" />
                  </div>
                </mul>
                <sin>
                  <sub>
                    <time />
                    <segment_id />
                  </sub>
                </sin>
              </div>
            </sin>
          </sin>
        </div>
      </horizontal>
      <vertical>
        <mul>
          <add>
            <cos>
              <sub>
                <mul>
                  <const value="0.25644496282140494" />
                  <const value="0.9335818461074143" />
                </mul>
                <add>
                  <const value="0.49339834298621654" />
                  <adf />
                </add>
              </sub>
            </cos>
            <cos>
              <sin>
                <sin>
                  <sub>
                    <time />
                    <adf />
                  </sub>
                </sin>
              </sin>
            </cos>
          </add>
          <sub>
            <mul>
              <sub>
                <add>
                  <segment_id />
                  <const value="0.5665229796003965" />
                </add>
                <add>
                  <const value="0.9215955278768995" />
                  <add>
                    <pi />
                    <adf />
                  </add>
                </add>
              </sub>
              <sin>
                <div>
                  <pi />
                  <const value="1.3659764409291268" />
                </div>
              </sin>
            </mul>
            <cos>
              <add>
                <sin>
                  <adf />
                </sin>
                <add>
                  <adf />
                  <adf />
                </add>
              </add>
            </cos>
          </sub>
        </mul>
      </vertical>
    </genome>
  </entry>
  <entry stage="1" rank="5" fitness="64.67795956764641" generation="39" index="155" scene="plain" terrain="smooth" map_seed="1" trial_seeds="15612093485910082507">
    <genome version="2">
      <lrf orientation="250" range="129" threshold="121" />
      <horizontal>
        <div>
          <add>
            <sub>
              <const value="1.6765915792240664" />
              <const value="1.9424479360474383" />
            </sub>
            <add>
              <mul>
                <add>
                  <cos>
                    <div>
                      <add>
                        <add>
                          <cos>
                            <div>
                              <pi />
                              <pi />
                            </div>
                          </cos>
                          <cos>
                            <sin>
                              <time />
                            </sin>
                          </cos>
                        </add>
                        <add>
                          <cos>
                            <sub>
                              <segment_id />
                              <time />
                            </sub>
                          </cos>
                          <sin>
                            <sub>
                              <const value="1.6765915792240664" />
                              <const value="1.9424479360474383" />
                            </sub>
                          </sin>
                        </add>
                      </add>
                      <sin>
                        <sin>
                          <sub>
                            <cos>
                              <segment_id />
                            </cos>
                            <cos>
                              <segment_id />
                            </cos>
                          </sub>
                        </sin>
                      </sin>
                    </div>
                  </cos>
                  <const value="1.9934843089088616" />
                </add>
                <segment_id />
              </mul>
              <sin>
                <div>
                  <pi />
                  <pi />
                </div>
              </sin>
            </add>
          </add>
          <sin>
            <sin>
              <sub>
                <sub>
                  <pi />
                  <time />
                </sub>
                <cos>
                  <segment_id />
                </cos>
              </sub>
            </sin>
          </sin>
        </div>
      </horizontal>
      <vertical>
        <mul>
          <mul>
            <const value="0.25644496282140494" />
            <add>
              <const value="0.9215955278768995" />
              <add>
                <pi />
                <adf />
              </add>
            </add>
          </mul>
          <sub>
            <mul>
              <sin>
                <pi />
              </sin>
              <sin>
                <div>
                  <pi />
                  <time />
                </div>
              </sin>
            </mul>
            <const value="0.9215955278768995" />
          </sub>
        </mul>
      </vertical>
    </genome>
  </entry>
  <entry stage="1" rank="6" fitness="63.002435738414704" generation="16" index="11" scene="plain" terrain="smooth" map_seed="1" trial_seeds="2510835215577245367">
    <genome version="2">
      <lrf orientation="250" range="129" threshold="121" />
      <horizontal>
        <div>
          <add>
            <add>
              <cos>
                <add>
                  <pi />
                  <time />
                </add>
              </cos>
              <cos>
                <sin>
                  <time />
                </sin>
              </cos>
            </add>
            <add>
              <mul>
                <add>
                  <cos>
                    <div>
                      <add>
                        <add>
                          <cos>
                            <div>
                              <pi />
                              <pi />
                            </div>
                          </cos>
                          <cos>
                            <sin>
                              <time />
                            </sin>
                          </cos>
                        </add>
                        <add>
                          <cos>
                            <sub>
                              <segment_id />
                              <time />
                            </sub>
                          </cos>
                          <sin>
                            <sub>
                              <const value="1.6765915792240664" />
                              <const value="1.9424479360474383" />
                            </sub>
                          </sin>
                        </add>
                      </add>
                      <sin>
                        <sin>
                          <sub>
                            <sub>
                              <time />
                              <segment_id />
                            </sub>
                            <cos>
                              <segment_id />
                            </cos>
                          </sub>
                        </sin>
                      </sin>
                    </div>
                  </cos>
                  <const value="1.9934843089088616" />
                </add>
                <segment_id />
              </mul>
              <sin>
                <sub>
                  <const value="1.6765915792240664" />
                  <const value="1.9424479360474383" />
                </sub>
              </sin>
            </add>
          </add>
          <sin>
            <sin>
              <sub>
                <sub>
                  <pi />
                  <time />
                </sub>
                <cos>
                  <segment_id />
                </cos>
              </sub>
            </sin>
          </sin>
        </div>
      </horizontal>
      <vertical>
        <mul>
          <add>
            <cos>
              <sub>
                <mul>
                  <sub>
                    <add>
                      <segment_id />
                      <const value="0.5665229796003965" />
                    </add>
                    <add>
                      <const value="0.9215955278768995" />
                      <add>
                        <pi />
                        <adf />
                      </add>
                    </add>
                  </sub>
                  <sin>
                    <div>
                      <pi />
                      <const value="1.3659764409291268" />
                    </div>
                  </sin>
                </mul>
                <cos>
                  <add>
                    <sin>
                      <adf />
                    </sin>
                    <add>
                      <adf />
                      <cos>
                        <sin>
                          <sin>
                            <sub>
                              <time />
                              <adf />
                            </sub>
                          </sin>
                        </sin>
                      </cos>
                    </add>
                  </add>
                </cos>
              </sub>
            </cos>
            <cos>
              <sin>
                <mul>
                  <adf />
                  <adf />
                </mul>
              </sin>
            </cos>
          </add>
          <sub>
            <mul>
              <sin>
                <segment_id />
              </sin>
              <sin>
                <div>
                  <pi />
                  <const value="1.3659764409291268" />
                </div>
              </sin>
            </mul>
            <sub>
              <const value="0.4972265161355629" />
              <const value="1.0754022923027997" />
            </sub>
          </sub>
        </mul>
      </vertical>
    </genome>
  </entry>
  <entry stage="1" rank="7" fitness="61.92318341482105" generation="27" index="173" scene="plain" terrain="smooth" map_seed="1" trial_seeds="17870639420550370781">
    <genome version="2">
      <lrf orientation="250" range="129" threshold="121" />
      <horizontal>
        <div>
          <add>
            <sub>
              <const value="1.6765915792240664" />
              <const value="1.9424479360474383" />
            </sub>
            <add>
              <mul>
                <add>
                  <cos>
                    <div>
                      <add>
                        <add>
                          <cos>
                            <pi />
                          </cos>
                          <cos>
                            <sin>
                              <time />
                            </sin>
                          </cos>
                        </add>
                        <add>
                          <cos>
                            <sub>
                              <segment_id />
                              <time />
                            </sub>
                          </cos>
                          <sin>
                            <sub>
                              <const value="1.6765915792240664" />
                              <const value="1.9424479360474383" />
                            </sub>
                          </sin>
                        </add>
                      </add>
                      <sin>
                        <sin>
                          <sub>
                            <sub>
                              <time />
                              <segment_id />
                            </sub>
                            <cos>
                              <segment_id />
                            </cos>
                          </sub>
                        </sin>
                      </sin>
                    </div>
                  </cos>
                  <const value="1.9934843089088616" />
                </add>
                <segment_id />
              </mul>
              <sin>
                <sub>
                  <const value="1.6765915792240664" />
                  <const value="1.9424479360474383" />
                </sub>
              </sin>
            </add>
          </add>
          <sin>
            <sin>
              <sub>
                <sub>
                  <pi />
                  <time />
                </sub>
                <cos>
                  <segment_id />
                </cos>
              </sub>
            </sin>
          </sin>
        </div>
      </horizontal>
      <vertical>
        <mul>
          <add>
            <add>
              <sin>
                <time />
              </sin>
              <add>
                <pi />
                <adf />
              </add>
            </add>
            <cos>
              <sin>
                <mul>
                  <adf />
                  <adf />
                </mul>
              </sin>
            </cos>
          </add>
          <sub>
            <mul>
              <sin>
                <segment_id />
              </sin>
              <sin>
                <div>
                  <pi />
                  <add>
                    <sub>
                      <time />
                      <adf />
                    </sub>
                    <sin>
                      <time />
                    </sin>
                  </add>
                </div>
              </sin>
            </mul>
            <const value="0.9215955278768995" />
          </sub>
        </mul>
      </vertical>
    </genome>
  </entry>
  <entry stage="1" rank="8" fitness="60.44594661053101" generation="37" index="2" scene="plain" terrain="smooth" map_seed="1" trial_seeds="16034993676405741279">
    <genome version="2">
      <lrf orientation="250" range="129" threshold="121" />
      <horizontal>
        <div>
          <add>
            <sub>
              <const value="1.6765915792240664" />
              <const value="1.9424479360474383" />
            </sub>
            <add>
              <mul>
                <add>
                  <cos>
                    <div>
                      <add>
                        <add>
                          <cos>
                            <div>
                              <pi />
                              <pi />
                            </div>
                          </cos>
                          <cos>
                            <sin>
                              <time />
                            </sin>
                          </cos>
                        </add>
                        <add>
                          <cos>
                            <sub>
                              <segment_id />
                              <time />
                            </sub>
                          </cos>
                          <sin>
                            <sub>
                              <const value="1.6765915792240664" />
                              <const value="1.9424479360474383" />
                            </sub>
                          </sin>
                        </add>
                      </add>
                      <sin>
                        <sin>
                          <sub>
                            <cos>
                              <segment_id />
                            </cos>
                            <cos>
                              <segment_id />
                            </cos>
                          </sub>
                        </sin>
                      </sin>
                    </div>
                  </cos>
                  <const value="1.9934843089088616" />
                </add>
                <segment_id />
              </mul>
              <sin>
                <sub>
                  <const value="1.6765915792240664" />
                  <const value="1.9424479360474383" />
                </sub>
              </sin>
            </add>
          </add>
          <sin>
            <sin>
              <sub>
                <sub>
                  <pi />
                  <time />
                </sub>
                <cos>
                  <segment_id />
                </cos>
              </sub>
            </sin>
          </sin>
        </div>
      </horizontal>
      <vertical>
        <mul>
          <mul>
            <const value="0.25644496282140494" />
            <add>
              <const value="0.9215955278768995" />
              <add>
                <pi />
                <adf />
              </add>
            </add>
          </mul>
          <sub>
            <mul>
              <sin>
                <segment_id />
              </sin>
              <sin>
                <div>
                  <pi />
                  <time />
                </div>
              </sin>
            </mul>
            <const value="0.9215955278768995" />
          </sub>
        </mul>
      </vertical>
    </genome>
  </entry>
  <entry stage="1" rank="9" fitness="60.44594661053101" generation="37" index="3" scene="plain" terrain="smooth" map_seed="1" trial_seeds="16034993676405741279">
    <genome version="2">
      <lrf orientation="250" range="129" threshold="121" />
      <horizontal>
        <div>
          <add>
            <sub>
              <const value="1.6765915792240664" />
              <const value="1.9424479360474383" />
            </sub>
            <add>
              <mul>
                <add>
                  <cos>
                    <div>
                      <add>
                        <add>
                          <const value="1.1873282585773914" />
                          <pi />
                        </add>
                        <add>
                          <cos>
                            <sub>
                              <segment_id />
                              <time />
                            </sub>
                          </cos>
                          <sin>
                            <sub>
                              <const value="1.6765915792240664" />
                              <const value="1.9424479360474383" />
                            </sub>
                          </sin>
                        </add>
                      </add>
                      <sin>
                        <sin>
                          <sub>
                            <cos>
                              <segment_id />
                            </cos>
                            <cos>
                              <segment_id />
                            </cos>
                          </sub>
                        </sin>
                      </sin>
                    </div>
                  </cos>
                  <const value="1.9934843089088616" />
                </add>
                <segment_id />
              </mul>
              <sin>
                <sub>
                  <const value="1.6765915792240664" />
                  <const value="1.9424479360474383" />
                </sub>
              </sin>
            </add>
          </add>
          <sin>
            <sin>
              <sub>
                <sub>
                  <pi />
                  <time />
                </sub>
                <cos>
                  <segment_id />
                </cos>
              </sub>
            </sin>
          </sin>
        </div>
      </horizontal>
      <vertical>
        <mul>
          <mul>
            <const value="0.25644496282140494" />
            <add>
              <const value="0.9215955278768995" />
              <add>
                <pi />
                <adf />
              </add>
            </add>
          </mul>
          <sub>
            <mul>
              <sin>
                <segment_id />
              </sin>
              <sin>
                <div>
                  <pi />
                  <time />
                </div>
              </sin>
            </mul>
            <const value="0.9215955278768995" />
          </sub>
        </mul>
      </vertical>
    </genome>
  </entry>
</hall_of_fame>
