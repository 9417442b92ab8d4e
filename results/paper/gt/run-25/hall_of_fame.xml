<?xml version="1.0" encoding="UTF-8"?>
<hall_of_fame version="1" size="10" aggregate="mean">
  <entry stage="2" rank="0" fitness="120" generation="13" index="76" scene="corridor" terrain="rough" map_seed="813766583817121775" trial_seeds="687131237035177719">
    <genome version="2">
      <lrf orientation="130" range="141" threshold="95" />
      <horizontal>
        <sub>
          <cos>
            <sub>
              <time />
              <segment_id />
            </sub>
          </cos>
          <mul>
            <lrf />
            <mul>
              <lrf />
              <sub>
                <div>
                  <sin>
                    <pi />
                  </sin>
                  <time />
                </div>
                <cos>
                  <add>
                    <const value="1.6884252308554704" />
                    <pi />
                  </add>
                </cos>
              </sub>
            </mul>
          </mul>
        </sub>
      </horizontal>
      <vertical>
        <add>
          <sin>
            <adf />
          </sin>
          <mul>
            <lrf />
            <sub>
              <sin>
                <adf />
              </sin>
              <mul>
                <lrf />
                <sub>
                  <sin>
                    <adf />
                  </sin>
                  <cos>
                    <segment_id />
                  </cos>
                </sub>
              </mul>
            </sub>
          </mul>
        </add>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="1" fitness="115.85751167552904" generation="0" index="22" scene="corridor" terrain="smooth" map_seed="1" trial_seeds="15035726955712458710">
    <genome version="2">
      <lrf orientation="238" range="226" threshold="6" />
      <horizontal>
        <sub>
          <sin>
            <sub>
              <time />
              <segment_id />
            </sub>
          </sin>
          <mul>
            <lrf />
            <add>
              <sin>
                <pi />
              </sin>
              <cos>
                <mul>
                  <segment_id />
                  <time />
                </mul>
              </cos>
            </add>
          </mul>
        </sub>
      </horizontal>
      <vertical>
        <add>
          <mul>
            <add>
              <div>
                <const value="0.8933165294695695" />
                <adf />
              </div>
              <add>
                <time />
                <adf />
              </add>
            </add>
            <mul>
              <mul>
                <adf />
                <sin>
                  <add>
                    <pi />
                    <const value="1.998093836059721" />
                  </add>
                </sin>
              </mul>
              <mul>
                <adf />
                <adf />
              </mul>
            </mul>
          </mul>
          <mul>
            <lrf />
            <div>
              <cos>
                <segment_id />
              </cos>
              <sub>
                <div>
                  <mul>
                    <adf />
                    <pi />
                  </mul>
                  <mul>
                    <adf />
                    <segment_id />
                  </mul>
                </div>
                <add>
                  <div>
                    <segment_id />
                    <cos>
                      <mul>
                        <segment_id />
                        <segment_id />
                      </mul>
                    </cos>
                  </div>
                  <add>
                    <time />
                    <lrf />
                  </add>
                </add>
              </sub>
            </div>
          </mul>
        </add>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="2" fitness="107.53985801842576" generation="9" index="110" scene="corridor" terrain="rough" map_seed="9029665558939674917" trial_seeds="13452208969401058534">
    <genome version="2">
      <lrf orientation="1" range="22" threshold="202" />
      <horizontal>
        <add>
          <sin>
            <sub>
              <time />
              <segment_id />
            </sub>
          </sin>
          <mul>
            <lrf />
            <sub>
              <sin>
                <pi />
              </sin>
              <cos>
                <div>
                  <lrf />
                  <lrf />
                </div>
              </cos>
            </sub>
          </mul>
        </add>
      </horizontal>
      <vertical>
        <sin>
          <adf />
        </sin>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="3" fitness="104.33921623074629" generation="0" index="170" scene="corridor" terrain="smooth" map_seed="1" trial_seeds="15035726955712458710">
    <genome version="2">
      <lrf orientation="191" range="9" threshold="192" />
      <horizontal>
        <add>
          <sin>
            <sub>
              <time />
              <segment_id />
            </sub>
          </sin>
          <mul>
            <lrf />
            <mul>
              <pi />
              <cos>
                <mul>
                  <segment_id />
                  <pi />
                </mul>
              </cos>
            </mul>
          </mul>
        </add>
      </horizontal>
      <vertical>
        <sub>
          <mul>
            <add>
              <div>
                <const value="0.8933165294695695" />
                <adf />
              </div>
              <add>
                <time />
                <adf />
              </add>
            </add>
            <adf />
          </mul>
          <mul>
            <lrf />
            <sub>
              <sin>
                <pi />
              </sin>
              <sub>
                <div>
                  <add>
                    <time />
                    <pi />
                  </add>
                  <sub>
                    <pi />
                    <lrf />
                  </sub>
                </div>
                <const value="0.47284729561657723" />
              </sub>
            </sub>
          </mul>
        </sub>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="4" fitness="104.11797146110787" generation="0" index="176" scene="corridor" terrain="smooth" map_seed="1" trial_seeds="15035726955712458710">
    <genome version="2">
      <lrf orientation="1" range="10" threshold="26" />
      <horizontal>
        <add>
          <sin>
            <sub>
              <time />
              <segment_id />
            </sub>
          </sin>
          <mul>
            <lrf />
            <sub>
              <sin>
                <pi />
              </sin>
              <cos>
                <div>
                  <lrf />
                  <lrf />
                </div>
              </cos>
            </sub>
          </mul>
        </add>
      </horizontal>
      <vertical>
        <sub>
          <mul>
            <add>
              <div>
                <const value="0.8933165294695695" />
                <adf />
              </div>
              <add>
                <time />
                <adf />
              </add>
            </add>
            <adf />
          </mul>
          <mul>
            <lrf />
            <div>
              <lrf />
              <sub>
                <div>
                  <add>
                    <time />
                    <const value="1.0400861485569597" />
                  </add>
                  <mul>
                    <const value="0.4516271225334896" />
                    <time />
                  </mul>
                </div>
                <segment_id />
              </sub>
            </div>
          </mul>
        </sub>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="5" fitness="100.798374028589" generation="11" index="73" scene="corridor" terrain="rough" map_seed="3103372029456441493" trial_seeds="16167244437823179191">
    <genome version="2">
      <lrf orientation="10" range="14" threshold="223" />
      <horizontal>
        <sub>
          <cos>
            <sub>
              <time />
              <segment_id />
            </sub>
          </cos>
          <mul>
            <lrf />
            <mul>
              <cos>
                <div>
                  <segment_id />
                  <const value="0.011304237936960781" />
                </div>
              </cos>
              <sin>
                <sin>
                  <sub>
                    <time />
                    <segment_id />
                  </sub>
                </sin>
              </sin>
            </mul>
          </mul>
        </sub>
      </horizontal>
      <vertical>
        <add>
          <sin>
            <adf />
          </sin>
          <mul>
            <lrf />
            <div>
              <cos>
                <adf />
              </cos>
              <mul>
                <adf />
                <lrf />
              </mul>
            </div>
          </mul>
        </add>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="6" fitness="97.31700483103982" generation="0" index="65" scene="corridor" terrain="smooth" map_seed="1" trial_seeds="15035726955712458710">
    <genome version="2">
      <lrf orientation="20" range="15" threshold="124" />
      <horizontal>
        <sub>
          <sin>
            <sub>
              <time />
              <segment_id />
            </sub>
          </sin>
          <mul>
            <lrf />
            <sub>
              <pi />
              <cos>
                <mul>
                  <lrf />
                  <const value="0.1286871641242786" />
                </mul>
              </cos>
            </sub>
          </mul>
        </sub>
      </horizontal>
      <vertical>
        <add>
          <div>
            <add>
              <mul>
                <add>
                  <adf />
                  <segment_id />
                </add>
                <sin>
                  <sub>
                    <cos>
                      <pi />
                    </cos>
                    <adf />
                  </sub>
                </sin>
              </mul>
              <sin>
                <pi />
              </sin>
            </add>
            <time />
          </div>
          <mul>
            <lrf />
            <add>
              <segment_id />
              <mul>
                <mul>
                  <add>
                    <sub>
                      <segment_id />
                      <const value="0.2781077307763473" />
                    </sub>
                    <cos>
                      <add>
                        <sin>
                          <segment_id />
                        </sin>
                        <pi />
                      </add>
                    </cos>
                  </add>
                  <cos>
                    <time />
                  </cos>
                </mul>
                <pi />
              </mul>
            </add>
          </mul>
        </add>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="7" fitness="96.8611902023272" generation="12" index="119" scene="corridor" terrain="rough" map_seed="1944569151257279471" trial_seeds="15993471631436623860">
    <genome version="2">
      <lrf orientation="10" range="14" threshold="62" />
      <horizontal>
        <sub>
          <cos>
            <sub>
              <time />
              <segment_id />
            </sub>
          </cos>
          <mul>
            <lrf />
            <mul>
              <cos>
                <div>
                  <segment_id />
                  <const value="0.011304237936960781" />
                </div>
              </cos>
              <sin>
                <sub>
                  <time />
                  <segment_id />
                </sub>
              </sin>
            </mul>
          </mul>
        </sub>
      </horizontal>
      <vertical>
        <add>
          <sin>
            <adf />
          </sin>
          <mul>
            <lrf />
            <div>
              <cos>
                <adf />
              </cos>
              <mul>
                <adf />
                <lrf />
              </mul>
            </div>
          </mul>
        </add>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="8" fitness="94.45133448824531" generation="10" index="65" scene="corridor" terrain="rough" map_seed="7291273498677865543" trial_seeds="6950391371994765240">
    <genome version="2">
      <lrf orientation="10" range="5" threshold="43" />
      <horizontal>
        <sin>
          <sub>
            <time />
            <segment_id />
          </sub>
        </sin>
      </horizontal>
      <vertical>
        <add>
          <sin>
            <adf />
          </sin>
          <mul>
            <lrf />
            <div>
              <cos>
                <adf />
              </cos>
              <time />
            </div>
          </mul>
        </add>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="9" fitness="93.36338674935155" generation="6" index="50" scene="corridor" terrain="rough" map_seed="4170412980147958430" trial_seeds="12588413020159153071">
    <genome version="2">
      <lrf orientation="130" range="22" threshold="36" />
      <horizontal>
        <sub>
          <cos>
            <sub>
              <time />
              <segment_id />
            </sub>
          </cos>
          <mul>
            <lrf />
            <sub>
              <sub>
                <pi />
                <segment_id />
              </sub>
              <sin>
                <div>
                  <pi />
                  <pi />
                </div>
              </sin>
            </sub>
          </mul>
        </sub>
      </horizontal>
      <vertical>
        <add>
          <sin>
            <adf />
          </sin>
          <mul>
            <lrf />
            <sub>
              <segment_id />
              <mul>
                <lrf />
                <sub>
                  <sin>
                    <lrf />
                  </sin>
                  <cos>
                    <segment_id />
                  </cos>
                </sub>
              </mul>
            </sub>
          </mul>
        </add>
      </vertical>
    </genome>
  </entry>
</hall_of_fame>
