<?xml version="1.0" encoding="UTF-8"?>
<hall_of_fame version="1" size="10" aggregate="mean">
  <entry stage="2" rank="0" fitness="120" generation="35" index="60" scene="corridor" terrain="rough" map_seed="5084699089702378065" trial_seeds="14611265174583319467">
    <genome version="2">
      <lrf orientation="107" range="5" threshold="90" />
      <horizontal>
        <div>
          <sin>
            <sub>
              <sub>
                <sub>
                  <div>
                    <segment_id />
                    <segment_id />
                  </div>
                  <mul>
                    <pi />
                    <const value="1.6496385681756727" />
                  </mul>
                </sub>
                <add>
                  <segment_id />
                  <time />
                </add>
              </sub>
              <sub>
                <div>
                  <segment_id />
                  <segment_id />
                </div>
                <div>
                  <segment_id />
                  <segment_id />
                </div>
              </sub>
            </sub>
          </sin>
          <sin>
            <cos>
              <mul>
                <pi />
                <const value="0.6242178845214479" />
              </mul>
            </cos>
          </sin>
        </div>
      </horizontal>
      <vertical>
        <mul>
          <adf />
          <const value="1.5364835558544794" />
        </mul>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="1" fitness="120" generation="35" index="125" scene="corridor" terrain="rough" map_seed="5084699089702378065" trial_seeds="14611265174583319467">
    <genome version="2">
      <lrf orientation="107" range="5" threshold="76" />
      <horizontal>
        <div>
          <sin>
            <sub>
              <sub>
                <sub>
                  <div>
                    <segment_id />
                    <segment_id />
                  </div>
                  <mul>
                    <pi />
                    <const value="1.6496385681756727" />
                  </mul>
                </sub>
                <add>
                  <segment_id />
                  <time />
                </add>
              </sub>
              <sub>
                <div>
                  <segment_id />
                  <segment_id />
                </div>
                <div>
                  <segment_id />
                  <segment_id />
                </div>
              </sub>
            </sub>
          </sin>
          <sin>
            <cos>
              <mul>
                <pi />
                <const value="0.6242178845214479" />
              </mul>
            </cos>
          </sin>
        </div>
      </horizontal>
      <vertical>
        <mul>
          <adf />
          <const value="1.5364835558544794" />
        </mul>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="2" fitness="84.30033347363401" generation="25" index="116" scene="corridor" terrain="rough" map_seed="7055298334204874836" trial_seeds="16148668329066849045">
    <genome version="2">
      <lrf orientation="107" range="5" threshold="76" />
      <horizontal>
        <div>
          <sin>
            <sub>
              <add>
                <segment_id />
                <time />
              </add>
              <sub>
                <div>
                  <segment_id />
                  <segment_id />
                </div>
                <mul>
                  <mul>
                    <pi />
                    <const value="0.6242178845214479" />
                  </mul>
                  <mul>
                    <pi />
                    <pi />
                  </mul>
                </mul>
              </sub>
            </sub>
          </sin>
          <sin>
            <cos>
              <mul>
                <mul>
                  <pi />
                  <const value="0.6242178845214479" />
                </mul>
                <mul>
                  <pi />
                  <pi />
                </mul>
              </mul>
            </cos>
          </sin>
        </div>
      </horizontal>
      <vertical>
        <add>
          <sub>
            <add>
              <mul>
                <adf />
                <const value="1.5364835558544794" />
              </mul>
              <sin>
                <cos>
                  <time />
                </cos>
              </sin>
            </add>
            <cos>
              <adf />
            </cos>
          </sub>
          <mul>
            <add>
              <lrf />
              <pi />
            </add>
            <sin>
              <adf />
            </sin>
          </mul>
        </add>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="3" fitness="81.07154865888982" generation="33" index="142" scene="corridor" terrain="rough" map_seed="6532092338187537416" trial_seeds="13920557074143861631">
    <genome version="2">
      <lrf orientation="107" range="5" threshold="76" />
      <horizontal>
        <div>
          <sin>
            <sub>
              <add>
                <segment_id />
                <time />
              </add>
              <sub>
                <mul>
                  <pi />
                  <const value="1.6496385681756727" />
                </mul>
                <mul>
                  <mul>
                    <pi />
                    <const value="1.6496385681756727" />
                  </mul>
                  <const value="1.6496385681756727" />
                </mul>
              </sub>
            </sub>
          </sin>
          <sin>
            <cos>
              <mul>
                <mul>
                  <pi />
                  <const value="0.6242178845214479" />
                </mul>
                <add>
                  <segment_id />
                  <time />
                </add>
              </mul>
            </cos>
          </sin>
        </div>
      </horizontal>
      <vertical>
        <mul>
          <adf />
          <add>
            <add>
              <mul>
                <lrf />
                <segment_id />
              </mul>
              <mul>
                <lrf />
                <sin>
                  <adf />
                </sin>
              </mul>
            </add>
            <sub>
              <segment_id />
              <time />
            </sub>
          </add>
        </mul>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="4" fitness="80.42717106693853" generation="20" index="128" scene="corridor" terrain="rough" map_seed="2936233560538813533" trial_seeds="14965981142706030504">
    <genome version="2">
      <lrf orientation="107" range="5" threshold="76" />
      <horizontal>
        <div>
          <sin>
            <sub>
              <add>
                <segment_id />
                <time />
              </add>
              <sub>
                <div>
                  <segment_id />
                  <segment_id />
                </div>
                <mul>
                  <pi />
                  <const value="1.6496385681756727" />
                </mul>
              </sub>
            </sub>
          </sin>
          <sin>
            <cos>
              <mul>
                <mul>
                  <pi />
                  <const value="0.6242178845214479" />
                </mul>
                <mul>
                  <pi />
                  <pi />
                </mul>
              </mul>
            </cos>
          </sin>
        </div>
      </horizontal>
      <vertical>
        <add>
          <sub>
            <add>
              <mul>
                <adf />
                <const value="1.5364835558544794" />
              </mul>
              <sin>
                <cos>
                  <time />
                </cos>
              </sin>
            </add>
            <cos>
              <adf />
            </cos>
          </sub>
          <mul>
            <add>
              <lrf />
              <pi />
            </add>
            <sin>
              <adf />
            </sin>
          </mul>
        </add>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="5" fitness="78.21805085570415" generation="35" index="155" scene="corridor" terrain="rough" map_seed="5084699089702378065" trial_seeds="14611265174583319467">
    <genome version="2">
      <lrf orientation="107" range="5" threshold="76" />
      <horizontal>
        <div>
          <sin>
            <sub>
              <add>
                <segment_id />
                <time />
              </add>
              <sub>
                <div>
                  <segment_id />
                  <segment_id />
                </div>
                <mul>
                  <mul>
                    <pi />
                    <const value="1.6496385681756727" />
                  </mul>
                  <const value="1.6496385681756727" />
                </mul>
              </sub>
            </sub>
          </sin>
          <sin>
            <cos>
              <mul>
                <mul>
                  <pi />
                  <const value="0.6242178845214479" />
                </mul>
                <add>
                  <segment_id />
                  <time />
                </add>
              </mul>
            </cos>
          </sin>
        </div>
      </horizontal>
      <vertical>
        <mul>
          <adf />
          <add>
            <div>
              <mul>
                <sub>
                  <const value="0.9491582231942024" />
                  <const value="0.8957155407231614" />
                </sub>
                <sin>
                  <const value="1.6710716280217393" />
                </sin>
              </mul>
              <sub>
                <sub>
                  <sin>
                    <adf />
                  </sin>
                  <sin>
                    <const value="1.6710716280217393" />
                  </sin>
                </sub>
                <div>
                  <pi />
                  <time />
                </div>
              </sub>
            </div>
            <sub>
              <segment_id />
              <time />
            </sub>
          </add>
        </mul>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="6" fitness="74.73511244379448" generation="32" index="2" scene="corridor" terrain="rough" map_seed="3652195028710380531" trial_seeds="629905008201009815">
    <genome version="2">
      <lrf orientation="107" range="5" threshold="76" />
      <horizontal>
        <div>
          <sin>
            <sub>
              <add>
                <segment_id />
                <time />
              </add>
              <sub>
                <mul>
                  <pi />
                  <const value="1.6496385681756727" />
                </mul>
                <mul>
                  <mul>
                    <pi />
                    <const value="1.6496385681756727" />
                  </mul>
                  <const value="1.6496385681756727" />
                </mul>
              </sub>
            </sub>
          </sin>
          <sin>
            <cos>
              <mul>
                <mul>
                  <pi />
                  <const value="0.6242178845214479" />
                </mul>
                <add>
                  <segment_id />
                  <time />
                </add>
              </mul>
            </cos>
          </sin>
        </div>
      </horizontal>
      <vertical>
        <mul>
          <adf />
          <add>
            <div>
              <mul>
                <sub>
                  <const value="0.9491582231942024" />
                  <const value="0.8957155407231614" />
                </sub>
                <sin>
                  <const value="1.6710716280217393" />
                </sin>
              </mul>
              <sub>
                <sin>
                  <lrf />
                </sin>
                <div>
                  <pi />
                  <time />
                </div>
              </sub>
            </div>
            <sub>
              <segment_id />
              <time />
            </sub>
          </add>
        </mul>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="7" fitness="73.37269743788781" generation="33" index="131" scene="corridor" terrain="rough" map_seed="6532092338187537416" trial_seeds="13920557074143861631">
    <genome version="2">
      <lrf orientation="107" range="5" threshold="76" />
      <horizontal>
        <div>
          <sin>
            <sub>
              <add>
                <segment_id />
                <time />
              </add>
              <sub>
                <div>
                  <segment_id />
                  <segment_id />
                </div>
                <mul>
                  <mul>
                    <pi />
                    <const value="1.6496385681756727" />
                  </mul>
                  <const value="1.6496385681756727" />
                </mul>
              </sub>
            </sub>
          </sin>
          <sin>
            <cos>
              <mul>
                <mul>
                  <pi />
                  <const value="0.6242178845214479" />
                </mul>
                <add>
                  <segment_id />
                  <time />
                </add>
              </mul>
            </cos>
          </sin>
        </div>
      </horizontal>
      <vertical>
        <mul>
          <adf />
          <add>
            <div>
              <mul>
                <sub>
                  <const value="0.9491582231942024" />
                  <const value="0.8957155407231614" />
                </sub>
                <sin>
                  <const value="1.6710716280217393" />
                </sin>
              </mul>
              <sub>
                <sin>
                  <lrf />
                </sin>
                <div>
                  <pi />
                  <time />
                </div>
              </sub>
            </div>
            <sub>
              <segment_id />
              <time />
            </sub>
          </add>
        </mul>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="8" fitness="72.63343575953799" generation="34" index="7" scene="corridor" terrain="rough" map_seed="1107615666016994402" trial_seeds="17754266371472930403">
    <genome version="2">
      <lrf orientation="107" range="5" threshold="76" />
      <horizontal>
        <div>
          <sin>
            <sub>
              <add>
                <segment_id />
                <time />
              </add>
              <sub>
                <mul>
                  <pi />
                  <const value="1.6496385681756727" />
                </mul>
                <div>
                  <segment_id />
                  <segment_id />
                </div>
              </sub>
            </sub>
          </sin>
          <mul>
            <pi />
            <const value="1.6496385681756727" />
          </mul>
        </div>
      </horizontal>
      <vertical>
        <mul>
          <adf />
          <add>
            <div>
              <mul>
                <sub>
                  <const value="0.9491582231942024" />
                  <const value="0.8957155407231614" />
                </sub>
                <sin>
                  <const value="1.6710716280217393" />
                </sin>
              </mul>
              <sub>
                <sin>
                  <lrf />
                </sin>
                <div>
                  <pi />
                  <time />
                </div>
              </sub>
            </div>
            <sub>
              <segment_id />
              <time />
            </sub>
          </add>
        </mul>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="9" fitness="72.60073798412553" generation="34" index="51" scene="corridor" terrain="rough" map_seed="1107615666016994402" trial_seeds="17754266371472930403">
    <genome version="2">
      <lrf orientation="107" range="107" threshold="76" />
      <horizontal>
        <div>
          <sin>
            <sub>
              <add>
                <segment_id />
                <time />
              </add>
              <cos>
                <mul>
                  <mul>
                    <pi />
                    <const value="0.6242178845214479" />
                  </mul>
                  <mul>
                    <const value="0.622409099659956" />
                    <pi />
                  </mul>
                </mul>
              </cos>
            </sub>
          </sin>
          <sin>
            <cos>
              <mul>
                <mul>
                  <pi />
                  <const value="0.6242178845214479" />
                </mul>
                <add>
                  <segment_id />
                  <time />
                </add>
              </mul>
            </cos>
          </sin>
        </div>
      </horizontal>
      <vertical>
        <mul>
          <adf />
          <add>
            <div>
              <mul>
                <sub>
                  <const value="0.9491582231942024" />
                  <const value="0.8957155407231614" />
                </sub>
                <sin>
                  <const value="1.6710716280217393" />
                </sin>
              </mul>
              <sub>
                <sin>
                  <lrf />
                </sin>
                <div>
                  <pi />
                  <time />
                </div>
              </sub>
            </div>
            <sub>
              <segment_id />
              <time />
            </sub>
          </add>
        </mul>
      </vertical>
    </genome>
  </entry>
</hall_of_fame>
