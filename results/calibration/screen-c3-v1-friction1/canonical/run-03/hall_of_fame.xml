<?xml version="1.0" encoding="UTF-8"?>
<hall_of_fame version="1" size="10" aggregate="mean">
  <entry stage="2" rank="0" fitness="100.24083533398455" generation="32" index="8" scene="corridor" terrain="rough" map_seed="9064726515401175422" trial_seeds="15143398164968754880">
    <genome version="2">
      <lrf orientation="75" range="250" threshold="172" />
      <horizontal>
        <sin>
          <add>
            <add>
              <add>
                <sub>
                  <segment_id />
                  <lrf />
                </sub>
                <add>
                  <pi />
                  <time />
                </add>
              </add>
              <add>
                <add>
                  <time />
                  <segment_id />
                </add>
                <sub>
                  <const value="0.17344067083281178" />
                  <segment_id />
                </sub>
              </add>
            </add>
            <add>
              <mul>
                <lrf />
                <lrf />
              </mul>
              <sin>
                <mul>
                  <const value="1.9720282309151966" />
                  <div>
                    <segment_id />
                    <time />
                  </div>
                </mul>
              </sin>
            </add>
          </add>
        </sin>
      </horizontal>
      <vertical>
        <mul>
          <mul>
            <mul>
              <sub>
                <add>
                  <cos>
                    <mul>
                      <segment_id />
                      <pi />
                    </mul>
                  </cos>
                  <sub>
                    <sub>
                      <sub>
                        <segment_id />
                        <time />
                      </sub>
                      <sub>
                        <lrf />
                        <adf />
                      </sub>
                    </sub>
                    <sub>
                      <lrf />
                      <adf />
                    </sub>
                  </sub>
                </add>
                <sub>
                  <sub>
                    <segment_id />
                    <time />
                  </sub>
                  <mul>
                    <pi />
                    <segment_id />
                  </mul>
                </sub>
              </sub>
              <add>
                <add>
                  <lrf />
                  <time />
                </add>
                <sin>
                  <const value="0.055084004416045884" />
                </sin>
              </add>
            </mul>
            <mul>
              <cos>
                <time />
              </cos>
              <adf />
            </mul>
          </mul>
          <sub>
            <add>
              <mul>
                <div>
                  <segment_id />
                  <pi />
                </div>
                <add>
                  <div>
                    <segment_id />
                    <pi />
                  </div>
                  <sin>
                    <const value="0.055084004416045884" />
                  </sin>
                </add>
              </mul>
              <sub>
                <sub>
                  <segment_id />
                  <time />
                </sub>
                <sub>
                  <lrf />
                  <adf />
                </sub>
              </sub>
            </add>
            <sub>
              <time />
              <sin>
                <const value="0.055084004416045884" />
              </sin>
            </sub>
          </sub>
        </mul>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="1" fitness="94.42657337491019" generation="38" index="13" scene="corridor" terrain="rough" map_seed="7664744104629405632" trial_seeds="473177905228205459">
    <genome version="2">
      <lrf orientation="75" range="250" threshold="172" />
      <horizontal>
        <sin>
          <add>
            <add>
              <add>
                <sub>
                  <segment_id />
                  <lrf />
                </sub>
                <add>
                  <mul>
                    <const value="1.9720282309151966" />
                    <div>
                      <segment_id />
                      <time />
                    </div>
                  </mul>
                  <time />
                </add>
              </add>
              <add>
                <mul>
                  <lrf />
                  <lrf />
                </mul>
                <sin>
                  <mul>
                    <const value="1.9720282309151966" />
                    <div>
                      <segment_id />
                      <segment_id />
                    </div>
                  </mul>
                </sin>
              </add>
            </add>
            <add>
              <mul>
                <lrf />
                <lrf />
              </mul>
              <sin>
                <mul>
                  <const value="1.9720282309151966" />
                  <div>
                    <segment_id />
                    <time />
                  </div>
                </mul>
              </sin>
            </add>
          </add>
        </sin>
      </horizontal>
      <vertical>
        <mul>
          <mul>
            <mul>
              <sub>
                <add>
                  <cos>
                    <mul>
                      <segment_id />
                      <pi />
                    </mul>
                  </cos>
                  <sub>
                    <sub>
                      <sub>
                        <segment_id />
                        <time />
                      </sub>
                      <sub>
                        <lrf />
                        <adf />
                      </sub>
                    </sub>
                    <sub>
                      <lrf />
                      <adf />
                    </sub>
                  </sub>
                </add>
                <sub>
                  <sub>
                    <segment_id />
                    <time />
                  </sub>
                  <mul>
                    <pi />
                    <segment_id />
                  </mul>
                </sub>
              </sub>
              <add>
                <cos>
                  <time />
                </cos>
                <sin>
                  <const value="0.055084004416045884" />
                </sin>
              </add>
            </mul>
            <mul>
              <cos>
                <time />
              </cos>
              <adf />
            </mul>
          </mul>
          <sub>
            <add>
              <mul>
                <cos>
                  <time />
                </cos>
                <adf />
              </mul>
              <sub>
                <sub>
                  <segment_id />
                  <time />
                </sub>
                <sub>
                  <lrf />
                  <adf />
                </sub>
              </sub>
            </add>
            <sub>
              <time />
              <sin>
                <const value="0.055084004416045884" />
              </sin>
            </sub>
          </sub>
        </mul>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="2" fitness="83.85136926636139" generation="28" index="12" scene="corridor" terrain="rough" map_seed="2344328177169891711" trial_seeds="15391333202045118467">
    <genome version="2">
      <lrf orientation="75" range="120" threshold="15" />
      <horizontal>
        <sin>
          <add>
            <add>
              <add>
                <sub>
                  <segment_id />
                  <lrf />
                </sub>
                <add>
                  <pi />
                  <time />
                </add>
              </add>
              <add>
                <add>
                  <time />
                  <segment_id />
                </add>
                <sub>
                  <const value="0.17344067083281178" />
                  <segment_id />
                </sub>
              </add>
            </add>
            <add>
              <mul>
                <lrf />
                <lrf />
              </mul>
              <sin>
                <mul>
                  <const value="1.9720282309151966" />
                  <div>
                    <segment_id />
                    <time />
                  </div>
                </mul>
              </sin>
            </add>
          </add>
        </sin>
      </horizontal>
      <vertical>
        <mul>
          <mul>
            <mul>
              <cos>
                <time />
              </cos>
              <add>
                <add>
                  <lrf />
                  <time />
                </add>
                <sin>
                  <const value="0.055084004416045884" />
                </sin>
              </add>
            </mul>
            <mul>
              <cos>
                <time />
              </cos>
              <adf />
            </mul>
          </mul>
          <sub>
            <add>
              <sub>
                <lrf />
                <adf />
              </sub>
              <sub>
                <sub>
                  <segment_id />
                  <time />
                </sub>
                <sub>
                  <lrf />
                  <adf />
                </sub>
              </sub>
            </add>
            <sub>
              <time />
              <mul>
                <pi />
                <segment_id />
              </mul>
            </sub>
          </sub>
        </mul>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="3" fitness="83.45811269219094" generation="32" index="33" scene="corridor" terrain="rough" map_seed="9064726515401175422" trial_seeds="15143398164968754880">
    <genome version="2">
      <lrf orientation="75" range="120" threshold="15" />
      <horizontal>
        <sin>
          <add>
            <add>
              <add>
                <sub>
                  <segment_id />
                  <lrf />
                </sub>
                <add>
                  <pi />
                  <time />
                </add>
              </add>
              <add>
                <add>
                  <time />
                  <segment_id />
                </add>
                <sub>
                  <const value="0.17344067083281178" />
                  <segment_id />
                </sub>
              </add>
            </add>
            <add>
              <mul>
                <lrf />
                <lrf />
              </mul>
              <sin>
                <mul>
                  <const value="1.9720282309151966" />
                  <div>
                    <segment_id />
                    <time />
                  </div>
                </mul>
              </sin>
            </add>
          </add>
        </sin>
      </horizontal>
      <vertical>
        <mul>
          <mul>
            <mul>
              <div>
                <segment_id />
                <pi />
              </div>
              <add>
                <add>
                  <lrf />
                  <time />
                </add>
                <sin>
                  <const value="0.055084004416045884" />
                </sin>
              </add>
            </mul>
            <mul>
              <cos>
                <time />
              </cos>
              <adf />
            </mul>
          </mul>
          <sub>
            <add>
              <mul>
                <div>
                  <segment_id />
                  <pi />
                </div>
                <add>
                  <div>
                    <segment_id />
                    <pi />
                  </div>
                  <sin>
                    <const value="0.055084004416045884" />
                  </sin>
                </add>
              </mul>
              <sub>
                <sub>
                  <segment_id />
                  <time />
                </sub>
                <sub>
                  <lrf />
                  <adf />
                </sub>
              </sub>
            </add>
            <sub>
              <time />
              <sin>
                <const value="0.055084004416045884" />
              </sin>
            </sub>
          </sub>
        </mul>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="4" fitness="79.06016764308407" generation="38" index="24" scene="corridor" terrain="rough" map_seed="7664744104629405632" trial_seeds="473177905228205459">
    <genome version="2">
      <lrf orientation="75" range="120" threshold="172" />
      <horizontal>
        <sin>
          <add>
            <add>
              <add>
                <sub>
                  <segment_id />
                  <lrf />
                </sub>
                <add>
                  <pi />
                  <time />
                </add>
              </add>
              <add>
                <add>
                  <time />
                  <segment_id />
                </add>
                <sub>
                  <const value="0.17344067083281178" />
                  <segment_id />
                </sub>
              </add>
            </add>
            <add>
              <mul>
                <lrf />
                <lrf />
              </mul>
              <lrf />
            </add>
          </add>
        </sin>
      </horizontal>
      <vertical>
        <mul>
          <mul>
            <mul>
              <div>
                <segment_id />
                <pi />
              </div>
              <mul>
                <div>
                  <segment_id />
                  <pi />
                </div>
                <add>
                  <add>
                    <lrf />
                    <time />
                  </add>
                  <sin>
                    <const value="0.055084004416045884" />
                  </sin>
                </add>
              </mul>
            </mul>
            <mul>
              <mul>
                <div>
                  <segment_id />
                  <pi />
                </div>
                <mul>
                  <div>
                    <segment_id />
                    <pi />
                  </div>
                  <add>
                    <add>
                      <lrf />
                      <time />
                    </add>
                    <sin>
                      <const value="0.055084004416045884" />
                    </sin>
                  </add>
                </mul>
              </mul>
              <adf />
            </mul>
          </mul>
          <const value="0.055084004416045884" />
        </mul>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="5" fitness="79.01982008011926" generation="37" index="14" scene="corridor" terrain="rough" map_seed="8040408352885260663" trial_seeds="8093828787071921554">
    <genome version="2">
      <lrf orientation="75" range="120" threshold="15" />
      <horizontal>
        <sin>
          <add>
            <add>
              <add>
                <sub>
                  <segment_id />
                  <lrf />
                </sub>
                <add>
                  <pi />
                  <time />
                </add>
              </add>
              <add>
                <add>
                  <time />
                  <segment_id />
                </add>
                <sub>
                  <const value="0.17344067083281178" />
                  <segment_id />
                </sub>
              </add>
            </add>
            <add>
              <mul>
                <lrf />
                <lrf />
              </mul>
              <lrf />
            </add>
          </add>
        </sin>
      </horizontal>
      <vertical>
        <mul>
          <mul>
            <mul>
              <div>
                <segment_id />
                <pi />
              </div>
              <mul>
                <div>
                  <segment_id />
                  <pi />
                </div>
                <add>
                  <add>
                    <lrf />
                    <time />
                  </add>
                  <sin>
                    <const value="0.055084004416045884" />
                  </sin>
                </add>
              </mul>
            </mul>
            <mul>
              <mul>
                <div>
                  <segment_id />
                  <pi />
                </div>
                <mul>
                  <div>
                    <segment_id />
                    <pi />
                  </div>
                  <add>
                    <add>
                      <lrf />
                      <time />
                    </add>
                    <sin>
                      <const value="0.055084004416045884" />
                    </sin>
                  </add>
                </mul>
              </mul>
              <adf />
            </mul>
          </mul>
          <const value="0.055084004416045884" />
        </mul>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="6" fitness="78.8796503825111" generation="39" index="2" scene="corridor" terrain="rough" map_seed="7212457419471701747" trial_seeds="8187875402708776613">
    <genome version="2">
      <lrf orientation="75" range="120" threshold="172" />
      <horizontal>
        <sin>
          <add>
            <add>
              <add>
                <sub>
                  <segment_id />
                  <lrf />
                </sub>
                <add>
                  <pi />
                  <time />
                </add>
              </add>
              <add>
                <add>
                  <time />
                  <segment_id />
                </add>
                <sub>
                  <const value="0.17344067083281178" />
                  <segment_id />
                </sub>
              </add>
            </add>
            <add>
              <mul>
                <lrf />
                <lrf />
              </mul>
              <lrf />
            </add>
          </add>
        </sin>
      </horizontal>
      <vertical>
        <mul>
          <mul>
            <mul>
              <div>
                <segment_id />
                <pi />
              </div>
              <mul>
                <div>
                  <segment_id />
                  <pi />
                </div>
                <add>
                  <add>
                    <lrf />
                    <time />
                  </add>
                  <sin>
                    <const value="0.055084004416045884" />
                  </sin>
                </add>
              </mul>
            </mul>
            <mul>
              <div>
                <segment_id />
                <pi />
              </div>
              <adf />
            </mul>
          </mul>
          <const value="0.055084004416045884" />
        </mul>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="7" fitness="78.84651003531941" generation="19" index="46" scene="corridor" terrain="rough" map_seed="5608979265025897391" trial_seeds="16483760995075730559">
    <genome version="2">
      <lrf orientation="75" range="120" threshold="172" />
      <horizontal>
        <sin>
          <add>
            <add>
              <add>
                <sub>
                  <segment_id />
                  <lrf />
                </sub>
                <add>
                  <pi />
                  <time />
                </add>
              </add>
              <add>
                <add>
                  <time />
                  <segment_id />
                </add>
                <sub>
                  <const value="0.17344067083281178" />
                  <segment_id />
                </sub>
              </add>
            </add>
            <add>
              <mul>
                <lrf />
                <lrf />
              </mul>
              <sin>
                <mul>
                  <const value="1.9720282309151966" />
                  <div>
                    <segment_id />
                    <time />
                  </div>
                </mul>
              </sin>
            </add>
          </add>
        </sin>
      </horizontal>
      <vertical>
        <mul>
          <mul>
            <mul>
              <div>
                <segment_id />
                <pi />
              </div>
              <add>
                <add>
                  <lrf />
                  <time />
                </add>
                <sin>
                  <const value="0.055084004416045884" />
                </sin>
              </add>
            </mul>
            <mul>
              <cos>
                <time />
              </cos>
              <adf />
            </mul>
          </mul>
          <sub>
            <add>
              <cos>
                <mul>
                  <segment_id />
                  <pi />
                </mul>
              </cos>
              <sub>
                <sub>
                  <segment_id />
                  <time />
                </sub>
                <sub>
                  <lrf />
                  <adf />
                </sub>
              </sub>
            </add>
            <sub>
              <time />
              <mul>
                <pi />
                <segment_id />
              </mul>
            </sub>
          </sub>
        </mul>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="8" fitness="78.03689484628705" generation="16" index="20" scene="corridor" terrain="rough" map_seed="1689868612693811823" trial_seeds="8925249878713807936">
    <genome version="2">
      <lrf orientation="75" range="120" threshold="15" />
      <horizontal>
        <sin>
          <add>
            <add>
              <add>
                <sub>
                  <segment_id />
                  <lrf />
                </sub>
                <add>
                  <pi />
                  <time />
                </add>
              </add>
              <add>
                <add>
                  <time />
                  <segment_id />
                </add>
                <sub>
                  <const value="0.17344067083281178" />
                  <segment_id />
                </sub>
              </add>
            </add>
            <add>
              <mul>
                <lrf />
                <lrf />
              </mul>
              <sin>
                <mul>
                  <const value="1.9720282309151966" />
                  <div>
                    <segment_id />
                    <time />
                  </div>
                </mul>
              </sin>
            </add>
          </add>
        </sin>
      </horizontal>
      <vertical>
        <mul>
          <mul>
            <mul>
              <div>
                <segment_id />
                <pi />
              </div>
              <add>
                <add>
                  <lrf />
                  <time />
                </add>
                <sin>
                  <const value="0.055084004416045884" />
                </sin>
              </add>
            </mul>
            <mul>
              <cos>
                <time />
              </cos>
              <adf />
            </mul>
          </mul>
          <sub>
            <add>
              <cos>
                <mul>
                  <segment_id />
                  <pi />
                </mul>
              </cos>
              <sub>
                <sub>
                  <segment_id />
                  <time />
                </sub>
                <sub>
                  <lrf />
                  <adf />
                </sub>
              </sub>
            </add>
            <sub>
              <add>
                <adf />
                <const value="1.0083237331691002" />
              </add>
              <mul>
                <pi />
                <segment_id />
              </mul>
            </sub>
          </sub>
        </mul>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="9" fitness="77.12669133256674" generation="36" index="3" scene="corridor" terrain="rough" map_seed="3167938912228490932" trial_seeds="16539751804739953103">
    <genome version="2">
      <lrf orientation="190" range="120" threshold="172" />
      <horizontal>
        <sin>
          <sin>
            <add>
              <add>
                <add>
                  <sub>
                    <const value="0.17344067083281178" />
                    <segment_id />
                  </sub>
                  <add>
                    <pi />
                    <time />
                  </add>
                </add>
                <add>
                  <add>
                    <time />
                    <segment_id />
                  </add>
                  <sub>
                    <const value="0.17344067083281178" />
                    <segment_id />
                  </sub>
                </add>
              </add>
              <add>
                <mul>
                  <lrf />
                  <lrf />
                </mul>
                <sin>
                  <mul>
                    <const value="1.9720282309151966" />
                    <div>
                      <segment_id />
                      <time />
                    </div>
                  </mul>
                </sin>
              </add>
            </add>
          </sin>
        </sin>
      </horizontal>
      <vertical>
        <mul>
          <mul>
            <mul>
              <div>
                <segment_id />
                <pi />
              </div>
              <add>
                <add>
                  <lrf />
                  <time />
                </add>
                <sin>
                  <const value="0.055084004416045884" />
                </sin>
              </add>
            </mul>
            <mul>
              <cos>
                <time />
              </cos>
              <adf />
            </mul>
          </mul>
          <sub>
            <add>
              <mul>
                <div>
                  <segment_id />
                  <pi />
                </div>
                <add>
                  <add>
                    <lrf />
                    <time />
                  </add>
                  <sin>
                    <cos>
                      <mul>
                        <segment_id />
                        <pi />
                      </mul>
                    </cos>
                  </sin>
                </add>
              </mul>
              <sub>
                <sub>
                  <lrf />
                  <adf />
                </sub>
                <sub>
                  <lrf />
                  <adf />
                </sub>
              </sub>
            </add>
            <sub>
              <add>
                <adf />
                <const value="1.0083237331691002" />
              </add>
              <add>
                <lrf />
                <time />
              </add>
            </sub>
          </sub>
        </mul>
      </vertical>
    </genome>
  </entry>
</hall_of_fame>
