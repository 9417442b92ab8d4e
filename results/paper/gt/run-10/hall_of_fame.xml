<?xml version="1.0" encoding="UTF-8"?>
<hall_of_fame version="1" size="10" aggregate="mean">
  <entry stage="2" rank="0" fitness="120" generation="0" index="121" scene="corridor" terrain="smooth" map_seed="1" trial_seeds="16337079147639408909">
    <genome version="2">
      <lrf orientation="93" range="185" threshold="146" />
      <horizontal>
        <add>
          <sin>
            <sin>
              <sin>
                <cos>
                  <sub>
                    <segment_id />
                    <time />
                  </sub>
                </cos>
              </sin>
            </sin>
          </sin>
          <mul>
            <lrf />
            <div>
              <time />
              <cos>
                <cos>
                  <cos>
                    <sin>
                      <add>
                        <time />
                        <segment_id />
                      </add>
                    </sin>
                  </cos>
                </cos>
              </cos>
            </div>
          </mul>
        </add>
      </horizontal>
      <vertical>
        <add>
          <adf />
          <mul>
            <lrf />
            <mul>
              <sin>
                <time />
              </sin>
              <const value="1.5333196661642734" />
            </mul>
          </mul>
        </add>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="1" fitness="99.89641645539523" generation="0" index="25" scene="corridor" terrain="smooth" map_seed="1" trial_seeds="16337079147639408909">
    <genome version="2">
      <lrf orientation="208" range="254" threshold="241" />
      <horizontal>
        <add>
          <sin>
            <sin>
              <sin>
                <cos>
                  <sub>
                    <segment_id />
                    <time />
                  </sub>
                </cos>
              </sin>
            </sin>
          </sin>
          <mul>
            <lrf />
            <mul>
              <pi />
              <cos>
                <cos>
                  <cos>
                    <sin>
                      <add>
                        <time />
                        <lrf />
                      </add>
                    </sin>
                  </cos>
                </cos>
              </cos>
            </mul>
          </mul>
        </add>
      </horizontal>
      <vertical>
        <add>
          <adf />
          <mul>
            <lrf />
            <add>
              <pi />
              <pi />
            </add>
          </mul>
        </add>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="2" fitness="84.10472371206669" generation="0" index="187" scene="corridor" terrain="smooth" map_seed="1" trial_seeds="16337079147639408909">
    <genome version="2">
      <lrf orientation="67" range="61" threshold="55" />
      <horizontal>
        <add>
          <sin>
            <sin>
              <sin>
                <cos>
                  <sub>
                    <segment_id />
                    <time />
                  </sub>
                </cos>
              </sin>
            </sin>
          </sin>
          <mul>
            <lrf />
            <div>
              <cos>
                <pi />
              </cos>
              <cos>
                <cos>
                  <cos>
                    <sin>
                      <add>
                        <lrf />
                        <const value="0.3598597033926705" />
                      </add>
                    </sin>
                  </cos>
                </cos>
              </cos>
            </div>
          </mul>
        </add>
      </horizontal>
      <vertical>
        <add>
          <adf />
          <mul>
            <lrf />
            <add>
              <adf />
              <segment_id />
            </add>
          </mul>
        </add>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="3" fitness="75.02005436131724" generation="0" index="127" scene="corridor" terrain="smooth" map_seed="1" trial_seeds="16337079147639408909">
    <genome version="2">
      <lrf orientation="232" range="10" threshold="156" />
      <horizontal>
        <add>
          <sin>
            <sin>
              <sin>
                <cos>
                  <sub>
                    <segment_id />
                    <time />
                  </sub>
                </cos>
              </sin>
            </sin>
          </sin>
          <mul>
            <lrf />
            <div>
              <sin>
                <time />
              </sin>
              <cos>
                <cos>
                  <cos>
                    <sin>
                      <div>
                        <lrf />
                        <pi />
                      </div>
                    </sin>
                  </cos>
                </cos>
              </cos>
            </div>
          </mul>
        </add>
      </horizontal>
      <vertical>
        <add>
          <adf />
          <mul>
            <lrf />
            <mul>
              <sub>
                <lrf />
                <segment_id />
              </sub>
              <pi />
            </mul>
          </mul>
        </add>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="4" fitness="74.32972358248757" generation="0" index="143" scene="corridor" terrain="smooth" map_seed="1" trial_seeds="16337079147639408909">
    <genome version="2">
      <lrf orientation="36" range="190" threshold="68" />
      <horizontal>
        <sub>
          <cos>
            <sub>
              <sub>
                <time />
                <sub>
                  <const value="1.431019327032203" />
                  <segment_id />
                </sub>
              </sub>
              <sin>
                <sin>
                  <add>
                    <sin>
                      <const value="0.36769571838129433" />
                    </sin>
                    <div>
                      <segment_id />
                      <time />
                    </div>
                  </add>
                </sin>
              </sin>
            </sub>
          </cos>
          <mul>
            <lrf />
            <sub>
              <sin>
                <lrf />
              </sin>
              <sin>
                <mul>
                  <mul>
                    <pi />
                    <div>
                      <time />
                      <const value="0.9168795259379765" />
                    </div>
                  </mul>
                  <cos>
                    <cos>
                      <div>
                        <cos>
                          <segment_id />
                        </cos>
                        <sub>
                          <const value="1.370971625156918" />
                          <lrf />
                        </sub>
                      </div>
                    </cos>
                  </cos>
                </mul>
              </sin>
            </sub>
          </mul>
        </sub>
      </horizontal>
      <vertical>
        <sub>
          <sin>
            <mul>
              <sub>
                <segment_id />
                <sub>
                  <adf />
                  <segment_id />
                </sub>
              </sub>
              <div>
                <adf />
                <sub>
                  <time />
                  <adf />
                </sub>
              </div>
            </mul>
          </sin>
          <mul>
            <lrf />
            <div>
              <const value="1.4046342552485986" />
              <cos>
                <div>
                  <add>
                    <time />
                    <mul>
                      <pi />
                      <time />
                    </mul>
                  </add>
                  <add>
                    <lrf />
                    <div>
                      <pi />
                      <lrf />
                    </div>
                  </add>
                </div>
              </cos>
            </div>
          </mul>
        </sub>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="5" fitness="73.59352924890707" generation="0" index="113" scene="corridor" terrain="smooth" map_seed="1" trial_seeds="16337079147639408909">
    <genome version="2">
      <lrf orientation="181" range="71" threshold="204" />
      <horizontal>
        <sub>
          <cos>
            <sub>
              <sub>
                <time />
                <sub>
                  <const value="1.431019327032203" />
                  <segment_id />
                </sub>
              </sub>
              <sin>
                <sin>
                  <add>
                    <sin>
                      <const value="0.36769571838129433" />
                    </sin>
                    <div>
                      <segment_id />
                      <time />
                    </div>
                  </add>
                </sin>
              </sin>
            </sub>
          </cos>
          <mul>
            <lrf />
            <sub>
              <pi />
              <sin>
                <div>
                  <div>
                    <lrf />
                    <div>
                      <time />
                      <pi />
                    </div>
                  </div>
                  <cos>
                    <cos>
                      <sub>
                        <cos>
                          <segment_id />
                        </cos>
                        <add>
                          <const value="1.853887571205748" />
                          <lrf />
                        </add>
                      </sub>
                    </cos>
                  </cos>
                </div>
              </sin>
            </sub>
          </mul>
        </sub>
      </horizontal>
      <vertical>
        <add>
          <sin>
            <mul>
              <sub>
                <segment_id />
                <sub>
                  <adf />
                  <segment_id />
                </sub>
              </sub>
              <div>
                <adf />
                <sub>
                  <time />
                  <adf />
                </sub>
              </div>
            </mul>
          </sin>
          <mul>
            <lrf />
            <mul>
              <cos>
                <lrf />
              </cos>
              <cos>
                <add>
                  <add>
                    <time />
                    <div>
                      <pi />
                      <adf />
                    </div>
                  </add>
                  <sub>
                    <lrf />
                    <mul>
                      <segment_id />
                      <pi />
                    </mul>
                  </sub>
                </add>
              </cos>
            </mul>
          </mul>
        </add>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="6" fitness="72.07356585448126" generation="0" index="67" scene="corridor" terrain="smooth" map_seed="1" trial_seeds="16337079147639408909">
    <genome version="2">
      <lrf orientation="4" range="62" threshold="84" />
      <horizontal>
        <add>
          <sin>
            <sin>
              <sin>
                <cos>
                  <sub>
                    <segment_id />
                    <time />
                  </sub>
                </cos>
              </sin>
            </sin>
          </sin>
          <mul>
            <lrf />
            <add>
              <const value="0.4649199781168951" />
              <cos>
                <cos>
                  <cos>
                    <sin>
                      <mul>
                        <pi />
                        <lrf />
                      </mul>
                    </sin>
                  </cos>
                </cos>
              </cos>
            </add>
          </mul>
        </add>
      </horizontal>
      <vertical>
        <add>
          <adf />
          <mul>
            <lrf />
            <sub>
              <add>
                <lrf />
                <const value="1.6418464031352902" />
              </add>
              <const value="1.382034797223226" />
            </sub>
          </mul>
        </add>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="7" fitness="71.4365053824065" generation="0" index="53" scene="corridor" terrain="smooth" map_seed="1" trial_seeds="16337079147639408909">
    <genome version="2">
      <lrf orientation="124" range="56" threshold="205" />
      <horizontal>
        <sub>
          <cos>
            <sub>
              <sub>
                <time />
                <sub>
                  <const value="1.431019327032203" />
                  <segment_id />
                </sub>
              </sub>
              <sin>
                <sin>
                  <add>
                    <sin>
                      <const value="0.36769571838129433" />
                    </sin>
                    <div>
                      <segment_id />
                      <time />
                    </div>
                  </add>
                </sin>
              </sin>
            </sub>
          </cos>
          <mul>
            <lrf />
            <sub>
              <lrf />
              <sin>
                <mul>
                  <mul>
                    <lrf />
                    <div>
                      <lrf />
                      <pi />
                    </div>
                  </mul>
                  <cos>
                    <cos>
                      <mul>
                        <cos>
                          <pi />
                        </cos>
                        <sub>
                          <const value="1.6976037162044555" />
                          <lrf />
                        </sub>
                      </mul>
                    </cos>
                  </cos>
                </mul>
              </sin>
            </sub>
          </mul>
        </sub>
      </horizontal>
      <vertical>
        <add>
          <sin>
            <mul>
              <sub>
                <segment_id />
                <sub>
                  <adf />
                  <segment_id />
                </sub>
              </sub>
              <div>
                <adf />
                <sub>
                  <time />
                  <adf />
                </sub>
              </div>
            </mul>
          </sin>
          <mul>
            <lrf />
            <div>
              <lrf />
              <cos>
                <sub>
                  <add>
                    <pi />
                    <add>
                      <lrf />
                      <time />
                    </add>
                  </add>
                  <add>
                    <lrf />
                    <mul>
                      <lrf />
                      <segment_id />
                    </mul>
                  </add>
                </sub>
              </cos>
            </div>
          </mul>
        </add>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="8" fitness="68.90699405054696" generation="0" index="185" scene="corridor" terrain="smooth" map_seed="1" trial_seeds="16337079147639408909">
    <genome version="2">
      <lrf orientation="149" range="228" threshold="232" />
      <horizontal>
        <sub>
          <cos>
            <sub>
              <sub>
                <time />
                <sub>
                  <const value="1.431019327032203" />
                  <segment_id />
                </sub>
              </sub>
              <sin>
                <sin>
                  <add>
                    <sin>
                      <const value="0.36769571838129433" />
                    </sin>
                    <div>
                      <segment_id />
                      <time />
                    </div>
                  </add>
                </sin>
              </sin>
            </sub>
          </cos>
          <mul>
            <lrf />
            <add>
              <time />
              <sin>
                <div>
                  <add>
                    <const value="1.513744081846383" />
                    <add>
                      <lrf />
                      <pi />
                    </add>
                  </add>
                  <cos>
                    <cos>
                      <div>
                        <cos>
                          <pi />
                        </cos>
                        <sub>
                          <const value="0.32470694986597093" />
                          <lrf />
                        </sub>
                      </div>
                    </cos>
                  </cos>
                </div>
              </sin>
            </add>
          </mul>
        </sub>
      </horizontal>
      <vertical>
        <sub>
          <sin>
            <mul>
              <sub>
                <segment_id />
                <sub>
                  <adf />
                  <segment_id />
                </sub>
              </sub>
              <div>
                <adf />
                <sub>
                  <time />
                  <adf />
                </sub>
              </div>
            </mul>
          </sin>
          <mul>
            <lrf />
            <mul>
              <sin>
                <const value="1.8410391537952766" />
              </sin>
              <cos>
                <add>
                  <mul>
                    <adf />
                    <mul>
                      <pi />
                      <lrf />
                    </mul>
                  </mul>
                  <add>
                    <segment_id />
                    <mul>
                      <const value="1.9897278955713271" />
                      <pi />
                    </mul>
                  </add>
                </add>
              </cos>
            </mul>
          </mul>
        </sub>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="9" fitness="68.79447447253094" generation="0" index="155" scene="corridor" terrain="smooth" map_seed="1" trial_seeds="16337079147639408909">
    <genome version="2">
      <lrf orientation="110" range="131" threshold="248" />
      <horizontal>
        <sub>
          <cos>
            <sub>
              <sub>
                <time />
                <sub>
                  <const value="1.431019327032203" />
                  <segment_id />
                </sub>
              </sub>
              <sin>
                <sin>
                  <add>
                    <sin>
                      <const value="0.36769571838129433" />
                    </sin>
                    <div>
                      <segment_id />
                      <time />
                    </div>
                  </add>
                </sin>
              </sin>
            </sub>
          </cos>
          <mul>
            <lrf />
            <div>
              <sub>
                <const value="0.7361569574217799" />
                <segment_id />
              </sub>
              <sin>
                <div>
                  <mul>
                    <segment_id />
                    <mul>
                      <pi />
                      <const value="1.9179435949959283" />
                    </mul>
                  </mul>
                  <cos>
                    <cos>
                      <sub>
                        <cos>
                          <time />
                        </cos>
                        <sub>
                          <lrf />
                          <pi />
                        </sub>
                      </sub>
                    </cos>
                  </cos>
                </div>
              </sin>
            </div>
          </mul>
        </sub>
      </horizontal>
      <vertical>
        <sub>
          <sin>
            <mul>
              <sub>
                <segment_id />
                <sub>
                  <adf />
                  <segment_id />
                </sub>
              </sub>
              <div>
                <adf />
                <sub>
                  <time />
                  <adf />
                </sub>
              </div>
            </mul>
          </sin>
          <mul>
            <lrf />
            <mul>
              <cos>
                <pi />
              </cos>
              <cos>
                <add>
                  <mul>
                    <adf />
                    <add>
                      <lrf />
                      <const value="0.08801783647391748" />
                    </add>
                  </mul>
                  <sub>
                    <segment_id />
                    <mul>
                      <lrf />
                      <time />
                    </mul>
                  </sub>
                </add>
              </cos>
            </mul>
          </mul>
        </sub>
      </vertical>
    </genome>
  </entry>
</hall_of_fame>
