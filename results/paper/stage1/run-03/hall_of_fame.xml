<?xml version="1.0" encoding="UTF-8"?>
<hall_of_fame version="1" size="10" aggregate="mean">
  <entry stage="1" rank="0" fitness="215.03640939562098" generation="23" index="3" scene="plain" terrain="smooth" map_seed="1" trial_seeds="1098527730723795003">
    <genome version="2">
      <lrf orientation="234" range="74" threshold="248" />
      <horizontal>
        <div>
          <div>
            <cos>
              <pi />
            </cos>
            <cos>
              <add>
                <segment_id />
                <time />
              </add>
            </cos>
          </div>
          <cos>
            <cos>
              <add>
                <segment_id />
                <time />
              </add>
            </cos>
          </cos>
        </div>
      </horizontal>
      <vertical>
        <sub>
          <time />
          <div>
            <mul>
              <segment_id />
              <adf />
            </mul>
            <div>
              <const value="0.1885788787623892" />
              <sub>
                <time />
                <const value="0.6616856005222089" />
              </sub>
            </div>
          </div>
        </sub>
      </vertical>
    </genome>
  </entry>
  <entry stage="1" rank="1" fitness="215.03640939562098" generation="23" index="93" scene="plain" terrain="smooth" map_seed="1" trial_seeds="1098527730723795003">
    <genome version="2">
      <lrf orientation="234" range="74" threshold="248" />
      <horizontal>
        <div>
          <div>
            <cos>
              <pi />
            </cos>
            <cos>
              <add>
                <segment_id />
                <time />
              </add>
            </cos>
          </div>
          <cos>
            <cos>
              <add>
                <sub>
                  <cos>
                    <cos>
                      <add>
                        <segment_id />
                        <pi />
                      </add>
                    </cos>
                  </cos>
                  <pi />
                </sub>
                <time />
              </add>
            </cos>
          </cos>
        </div>
      </horizontal>
      <vertical>
        <sub>
          <time />
          <div>
            <mul>
              <segment_id />
              <adf />
            </mul>
            <div>
              <const value="0.1885788787623892" />
              <sub>
                <time />
                <const value="0.6616856005222089" />
              </sub>
            </div>
          </div>
        </sub>
      </vertical>
    </genome>
  </entry>
  <entry stage="1" rank="2" fitness="187.74390949872148" generation="27" index="58" scene="plain" terrain="smooth" map_seed="1" trial_seeds="3541969135880788829">
    <genome version="2">
      <lrf orientation="234" range="74" threshold="248" />
      <horizontal>
        <div>
          <div>
            <mul>
              <mul>
                <div>
                  <sub>
                    <const value="0.3630153686511739" />
                    <const value="0.8244911919508833" />
                  </sub>
                  <cos>
                    <cos>
                      <add>
                        <segment_id />
                        <time />
                      </add>
                    </cos>
                  </cos>
                </div>
                <const value="1.1196661463586197" />
              </mul>
              <add>
                <segment_id />
                <time />
              </add>
            </mul>
            <cos>
              <add>
                <segment_id />
                <time />
              </add>
            </cos>
          </div>
          <cos>
            <cos>
              <add>
                <segment_id />
                <time />
              </add>
            </cos>
          </cos>
        </div>
      </horizontal>
      <vertical>
        <sub>
          <time />
          <div>
            <mul>
              <segment_id />
              <adf />
            </mul>
            <div>
              <const value="0.1885788787623892" />
              <add>
                <add>
                  <pi />
                  <cos>
                    <adf />
                  </cos>
                </add>
                <const value="0.6616856005222089" />
              </add>
            </div>
          </div>
        </sub>
      </vertical>
    </genome>
  </entry>
  <entry stage="1" rank="3" fitness="178.1789015646229" generation="31" index="0" scene="plain" terrain="smooth" map_seed="1" trial_seeds="11373524981490066604">
    <genome version="2">
      <lrf orientation="44" range="107" threshold="176" />
      <horizontal>
        <mul>
          <div>
            <time />
            <div>
              <add>
                <segment_id />
                <time />
              </add>
              <cos>
                <add>
                  <segment_id />
                  <time />
                </add>
              </cos>
            </div>
          </div>
          <time />
        </mul>
      </horizontal>
      <vertical>
        <div>
          <mul>
            <segment_id />
            <adf />
          </mul>
          <sub>
            <const value="0.8615967077599305" />
            <pi />
          </sub>
        </div>
      </vertical>
    </genome>
  </entry>
  <entry stage="1" rank="4" fitness="139.4597833944464" generation="4" index="97" scene="plain" terrain="smooth" map_seed="1" trial_seeds="7212768069673749735">
    <genome version="2">
      <lrf orientation="231" range="228" threshold="197" />
      <horizontal>
        <cos>
          <add>
            <segment_id />
            <time />
          </add>
        </cos>
      </horizontal>
      <vertical>
        <adf />
      </vertical>
    </genome>
  </entry>
  <entry stage="1" rank="5" fitness="111.22287277412235" generation="10" index="50" scene="plain" terrain="smooth" map_seed="1" trial_seeds="17670996754469622551">
    <genome version="2">
      <lrf orientation="168" range="70" threshold="151" />
      <horizontal>
        <sub>
          <mul>
            <sin>
              <segment_id />
            </sin>
            <sub>
              <const value="1.665224157822755" />
              <const value="0.9534097646019266" />
            </sub>
          </mul>
          <div>
            <sub>
              <add>
                <mul>
                  <const value="0.28993816316016363" />
                  <time />
                </mul>
                <cos>
                  <time />
                </cos>
              </add>
              <add>
                <sin>
                  <div>
                    <segment_id />
                    <time />
                  </div>
                </sin>
                <cos>
                  <time />
                </cos>
              </add>
            </sub>
            <cos>
              <add>
                <segment_id />
                <time />
              </add>
            </cos>
          </div>
        </sub>
      </horizontal>
      <vertical>
        <sin>
          <div>
            <const value="0.1885788787623892" />
            <sub>
              <const value="0.35288521233130443" />
              <adf />
            </sub>
          </div>
        </sin>
      </vertical>
    </genome>
  </entry>
  <entry stage="1" rank="6" fitness="83.19353144579738" generation="30" index="140" scene="plain" terrain="smooth" map_seed="1" trial_seeds="4606281048074035487">
    <genome version="2">
      <lrf orientation="234" range="74" threshold="248" />
      <horizontal>
        <div>
          <div>
            <mul>
              <const value="0.28993816316016363" />
              <add>
                <segment_id />
                <time />
              </add>
            </mul>
            <cos>
              <add>
                <segment_id />
                <time />
              </add>
            </cos>
          </div>
          <cos>
            <cos>
              <add>
                <segment_id />
                <sub>
                  <const value="0.8244911919508833" />
                  <sub>
                    <time />
                    <segment_id />
                  </sub>
                </sub>
              </add>
            </cos>
          </cos>
        </div>
      </horizontal>
      <vertical>
        <sub>
          <time />
          <div>
            <mul>
              <segment_id />
              <adf />
            </mul>
            <div>
              <const value="0.1885788787623892" />
              <sub>
                <time />
                <const value="0.6616856005222089" />
              </sub>
            </div>
          </div>
        </sub>
      </vertical>
    </genome>
  </entry>
  <entry stage="1" rank="7" fitness="82.59875940199147" generation="20" index="33" scene="plain" terrain="smooth" map_seed="1" trial_seeds="8999788446183257343">
    <genome version="2">
      <lrf orientation="1" range="65" threshold="17" />
      <horizontal>
        <add>
          <sub>
            <const value="1.665224157822755" />
            <const value="0.9534097646019266" />
          </sub>
          <cos>
            <add>
              <segment_id />
              <time />
            </add>
          </cos>
        </add>
      </horizontal>
      <vertical>
        <const value="0.1885788787623892" />
      </vertical>
    </genome>
  </entry>
  <entry stage="1" rank="8" fitness="81.89929279062525" generation="36" index="1" scene="plain" terrain="smooth" map_seed="1" trial_seeds="4008124431813511361">
    <genome version="2">
      <lrf orientation="234" range="74" threshold="248" />
      <horizontal>
        <div>
          <div>
            <mul>
              <const value="0.28993816316016363" />
              <segment_id />
            </mul>
            <cos>
              <add>
                <segment_id />
                <time />
              </add>
            </cos>
          </div>
          <cos>
            <cos>
              <cos>
                <pi />
              </cos>
            </cos>
          </cos>
        </div>
      </horizontal>
      <vertical>
        <sub>
          <time />
          <div>
            <mul>
              <segment_id />
              <adf />
            </mul>
            <div>
              <const value="0.1885788787623892" />
              <sub>
                <time />
                <const value="0.6616856005222089" />
              </sub>
            </div>
          </div>
        </sub>
      </vertical>
    </genome>
  </entry>
  <entry stage="1" rank="9" fitness="77.45959451886667" generation="28" index="2" scene="plain" terrain="smooth" map_seed="1" trial_seeds="10358919982827453187">
    <genome version="2">
      <lrf orientation="234" range="74" threshold="248" />
      <horizontal>
        <div>
          <div>
            <mul>
              <const value="0.28993816316016363" />
              <add>
                <segment_id />
                <time />
              </add>
            </mul>
            <cos>
              <add>
                <segment_id />
                <time />
              </add>
            </cos>
          </div>
          <cos>
            <cos>
              <add>
                <segment_id />
                <time />
              </add>
            </cos>
          </cos>
        </div>
      </horizontal>
      <vertical>
        <sub>
          <time />
          <div>
            <mul>
              <segment_id />
              <adf />
            </mul>
            <div>
              <const value="0.1885788787623892" />
              <sub>
                <time />
                <const value="0.6616856005222089" />
              </sub>
            </div>
          </div>
        </sub>
      </vertical>
    </genome>
  </entry>
</hall_of_fame>
