<?xml version="1.0" encoding="UTF-8"?>
<hall_of_fame version="1" size="10" aggregate="mean">
  <entry stage="1" rank="0" fitness="227.74381678120142" generation="33" index="143" scene="plain" terrain="smooth" map_seed="1" trial_seeds="18262364299516975385">
    <genome version="2">
      <lrf orientation="2" range="79" threshold="217" />
      <horizontal>
        <sub>
          <mul>
            <cos>
              <add>
                <time />
                <segment_id />
              </add>
            </cos>
            <time />
          </mul>
          <cos>
            <div>
              <div>
                <add>
                  <const value="0.2764240452381286" />
                  <segment_id />
                </add>
                <cos>
                  <time />
                </cos>
              </div>
              <add>
                <segment_id />
                <pi />
              </add>
            </div>
          </cos>
        </sub>
      </horizontal>
      <vertical>
        <div>
          <adf />
          <const value="1.9076688942968367" />
        </div>
      </vertical>
    </genome>
  </entry>
  <entry stage="1" rank="1" fitness="141.44665542068452" generation="28" index="45" scene="plain" terrain="smooth" map_seed="1" trial_seeds="1581426085294578944">
    <genome version="2">
      <lrf orientation="2" range="79" threshold="217" />
      <horizontal>
        <sub>
          <mul>
            <cos>
              <add>
                <time />
                <segment_id />
              </add>
            </cos>
            <time />
          </mul>
          <cos>
            <div>
              <div>
                <add>
                  <const value="0.2764240452381286" />
                  <segment_id />
                </add>
                <cos>
                  <time />
                </cos>
              </div>
              <add>
                <segment_id />
                <pi />
              </add>
            </div>
          </cos>
        </sub>
      </horizontal>
      <vertical>
        <adf />
      </vertical>
    </genome>
  </entry>
  <entry stage="1" rank="2" fitness="117.25041574017608" generation="30" index="0" scene="plain" terrain="smooth" map_seed="1" trial_seeds="2728707922829797872">
    <genome version="2">
      <lrf orientation="2" range="79" threshold="217" />
      <horizontal>
        <sub>
          <mul>
            <cos>
              <add>
                <time />
                <segment_id />
              </add>
            </cos>
            <time />
          </mul>
          <cos>
            <div>
              <cos>
                <mul>
                  <const value="1.1685895000172986" />
                  <const value="0.49084762122563386" />
                </mul>
              </cos>
              <add>
                <segment_id />
                <pi />
              </add>
            </div>
          </cos>
        </sub>
      </horizontal>
      <vertical>
        <adf />
      </vertical>
    </genome>
  </entry>
  <entry stage="1" rank="3" fitness="94.32210942086454" generation="22" index="197" scene="plain" terrain="smooth" map_seed="1" trial_seeds="3049415529012027930">
    <genome version="2">
      <lrf orientation="87" range="239" threshold="3" />
      <horizontal>
        <sub>
          <cos>
            <cos>
              <div>
                <const value="1.8097945712044794" />
                <sin>
                  <div>
                    <const value="1.8097945712044794" />
                    <const value="1.313726755811059" />
                  </div>
                </sin>
              </div>
            </cos>
          </cos>
          <div>
            <pi />
            <pi />
          </div>
        </sub>
      </horizontal>
      <vertical>
        <div>
          <add>
            <segment_id />
            <cos>
              <sub>
                <segment_id />
                <time />
              </sub>
            </cos>
          </add>
          <cos>
            <sub>
              <segment_id />
              <time />
            </sub>
          </cos>
        </div>
      </vertical>
    </genome>
  </entry>
  <entry stage="1" rank="4" fitness="84.75356420319773" generation="33" index="33" scene="plain" terrain="smooth" map_seed="1" trial_seeds="18262364299516975385">
    <genome version="2">
      <lrf orientation="2" range="79" threshold="217" />
      <horizontal>
        <sub>
          <mul>
            <cos>
              <add>
                <time />
                <segment_id />
              </add>
            </cos>
            <time />
          </mul>
          <cos>
            <div>
              <div>
                <add>
                  <const value="0.2764240452381286" />
                  <segment_id />
                </add>
                <cos>
                  <time />
                </cos>
              </div>
              <add>
                <pi />
                <pi />
              </add>
            </div>
          </cos>
        </sub>
      </horizontal>
      <vertical>
        <add>
          <sin>
            <time />
          </sin>
          <div>
            <adf />
            <const value="1.9076688942968367" />
          </div>
        </add>
      </vertical>
    </genome>
  </entry>
  <entry stage="1" rank="5" fitness="80.66158208948352" generation="30" index="75" scene="plain" terrain="smooth" map_seed="1" trial_seeds="2728707922829797872">
    <genome version="2">
      <lrf orientation="2" range="79" threshold="217" />
      <horizontal>
        <sub>
          <mul>
            <cos>
              <add>
                <time />
                <segment_id />
              </add>
            </cos>
            <time />
          </mul>
          <cos>
            <div>
              <cos>
                <time />
              </cos>
              <add>
                <segment_id />
                <pi />
              </add>
            </div>
          </cos>
        </sub>
      </horizontal>
      <vertical>
        <sin>
          <add>
            <time />
            <segment_id />
          </add>
        </sin>
      </vertical>
    </genome>
  </entry>
  <entry stage="1" rank="6" fitness="71.6072746910025" generation="23" index="196" scene="plain" terrain="smooth" map_seed="1" trial_seeds="18236392889175388183">
    <genome version="2">
      <lrf orientation="52" range="14" threshold="168" />
      <horizontal>
        <mul>
          <cos>
            <sub>
              <time />
              <segment_id />
            </sub>
          </cos>
          <cos>
            <pi />
          </cos>
        </mul>
      </horizontal>
      <vertical>
        <sin>
          <mul>
            <sub>
              <time />
              <segment_id />
            </sub>
            <sin>
              <mul>
                <adf />
                <const value="0.7643060688906875" />
              </mul>
            </sin>
          </mul>
        </sin>
      </vertical>
    </genome>
  </entry>
  <entry stage="1" rank="7" fitness="65.57143538862806" generation="38" index="105" scene="plain" terrain="smooth" map_seed="1" trial_seeds="620437582933079939">
    <genome version="2">
      <lrf orientation="2" range="79" threshold="217" />
      <horizontal>
        <sub>
          <mul>
            <cos>
              <add>
                <time />
                <segment_id />
              </add>
            </cos>
            <time />
          </mul>
          <cos>
            <div>
              <div>
                <add>
                  <const value="0.2764240452381286" />
                  <segment_id />
                </add>
                <const value="0.49084762122563386" />
              </div>
              <add>
                <pi />
                <pi />
              </add>
            </div>
          </cos>
        </sub>
      </horizontal>
      <vertical>
        <add>
          <cos>
            <const value="0.22553820620488896" />
          </cos>
          <div>
            <adf />
            <const value="1.9076688942968367" />
          </div>
        </add>
      </vertical>
    </genome>
  </entry>
  <entry stage="1" rank="8" fitness="61.901075766821286" generation="21" index="2" scene="plain" terrain="smooth" map_seed="1" trial_seeds="12246261171086053045">
    <genome version="2">
      <lrf orientation="52" range="14" threshold="168" />
      <horizontal>
        <mul>
          <cos>
            <sub>
              <time />
              <segment_id />
            </sub>
          </cos>
          <cos>
            <sin>
              <const value="0.6765165067966727" />
            </sin>
          </cos>
        </mul>
      </horizontal>
      <vertical>
        <sin>
          <mul>
            <sub>
              <time />
              <segment_id />
            </sub>
            <sin>
              <add>
                <sub>
                  <add>
                    <const value="1.0242988355239557" />
                    <segment_id />
                  </add>
                  <sub>
                    <time />
                    <adf />
                  </sub>
                </sub>
                <cos>
                  <sub>
                    <time />
                    <sub>
                      <time />
                      <segment_id />
                    </sub>
                  </sub>
                </cos>
              </add>
            </sin>
          </mul>
        </sin>
      </vertical>
    </genome>
  </entry>
  <entry stage="1" rank="9" fitness="59.815214390351365" generation="25" index="127" scene="plain" terrain="smooth" map_seed="1" trial_seeds="1420766675430814264">
    <genome version="2">
      <lrf orientation="2" range="79" threshold="217" />
      <horizontal>
        <sub>
          <mul>
            <cos>
              <add>
                <time />
                <segment_id />
              </add>
            </cos>
            <time />
          </mul>
          <cos>
            <div>
              <div>
                <add>
                  <const value="0.2764240452381286" />
                  <segment_id />
                </add>
                <cos>
                  <time />
                </cos>
              </div>
              <add>
                <segment_id />
                <pi />
              </add>
            </div>
          </cos>
        </sub>
      </horizontal>
      <vertical>
        <mul>
          <sin>
            <time />
          </sin>
          <pi />
        </mul>
      </vertical>
    </genome>
  </entry>
</hall_of_fame>
