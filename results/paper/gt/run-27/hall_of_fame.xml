<?xml version="1.0" encoding="UTF-8"?>
<hall_of_fame version="1" size="10" aggregate="mean">
  <entry stage="2" rank="0" fitness="120" generation="0" index="195" scene="corridor" terrain="smooth" map_seed="1" trial_seeds="7084076636076780311">
    <genome version="2">
      <lrf orientation="69" range="118" threshold="5" />
      <horizontal>
        <add>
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
          <mul>
            <lrf />
            <div>
              <div>
                <pi />
                <segment_id />
              </div>
              <add>
                <div>
                  <sin>
                    <sub>
                      <lrf />
                      <const value="1.3707750206865938" />
                    </sub>
                  </sin>
                  <const value="1.6540033840999944" />
                </div>
                <sin>
                  <mul>
                    <sin>
                      <div>
                        <segment_id />
                        <segment_id />
                      </div>
                    </sin>
                    <div>
                      <pi />
                      <lrf />
                    </div>
                  </mul>
                </sin>
              </add>
            </div>
          </mul>
        </add>
      </horizontal>
      <vertical>
        <add>
          <adf />
          <mul>
            <lrf />
            <div>
              <sin>
                <const value="0.04572661536496758" />
              </sin>
              <time />
            </div>
          </mul>
        </add>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="1" fitness="116.86455095534147" generation="0" index="40" scene="corridor" terrain="smooth" map_seed="1" trial_seeds="7084076636076780311">
    <genome version="2">
      <lrf orientation="241" range="182" threshold="7" />
      <horizontal>
        <add>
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
          <mul>
            <lrf />
            <add>
              <const value="1.0674797064009758" />
              <mul>
                <add>
                  <sin>
                    <sub>
                      <lrf />
                      <time />
                    </sub>
                  </sin>
                  <segment_id />
                </add>
                <sin>
                  <sub>
                    <mul>
                      <sub>
                        <segment_id />
                        <time />
                      </sub>
                      <sin>
                        <pi />
                      </sin>
                    </mul>
                    <sub>
                      <lrf />
                      <segment_id />
                    </sub>
                  </sub>
                </sin>
              </mul>
            </add>
          </mul>
        </add>
      </horizontal>
      <vertical>
        <add>
          <div>
            <adf />
            <const value="1.9076688942968367" />
          </div>
          <mul>
            <lrf />
            <div>
              <segment_id />
              <add>
                <segment_id />
                <lrf />
              </add>
            </div>
          </mul>
        </add>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="2" fitness="105.89535469052755" generation="0" index="183" scene="corridor" terrain="smooth" map_seed="1" trial_seeds="7084076636076780311">
    <genome version="2">
      <lrf orientation="148" range="70" threshold="143" />
      <horizontal>
        <sub>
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
          <mul>
            <lrf />
            <add>
              <time />
              <div>
                <add>
                  <sin>
                    <sub>
                      <pi />
                      <time />
                    </sub>
                  </sin>
                  <lrf />
                </add>
                <sin>
                  <sub>
                    <sin>
                      <div>
                        <time />
                        <lrf />
                      </div>
                    </sin>
                    <sub>
                      <time />
                      <time />
                    </sub>
                  </sub>
                </sin>
              </div>
            </add>
          </mul>
        </sub>
      </horizontal>
      <vertical>
        <add>
          <adf />
          <mul>
            <lrf />
            <add>
              <pi />
              <lrf />
            </add>
          </mul>
        </add>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="3" fitness="90.47481191606059" generation="0" index="82" scene="corridor" terrain="smooth" map_seed="1" trial_seeds="7084076636076780311">
    <genome version="2">
      <lrf orientation="22" range="150" threshold="62" />
      <horizontal>
        <sub>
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
          <mul>
            <lrf />
            <div>
              <add>
                <segment_id />
                <segment_id />
              </add>
              <add>
                <add>
                  <sin>
                    <div>
                      <pi />
                      <time />
                    </div>
                  </sin>
                  <lrf />
                </add>
                <sin>
                  <add>
                    <mul>
                      <sub>
                        <segment_id />
                        <time />
                      </sub>
                      <sin>
                        <pi />
                      </sin>
                    </mul>
                    <div>
                      <lrf />
                      <const value="1.0238809376647646" />
                    </div>
                  </add>
                </sin>
              </add>
            </div>
          </mul>
        </sub>
      </horizontal>
      <vertical>
        <sub>
          <div>
            <adf />
            <const value="1.9076688942968367" />
          </div>
          <mul>
            <lrf />
            <mul>
              <div>
                <segment_id />
                <pi />
              </div>
              <sub>
                <segment_id />
                <lrf />
              </sub>
            </mul>
          </mul>
        </sub>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="4" fitness="83.81623511483264" generation="0" index="190" scene="corridor" terrain="smooth" map_seed="1" trial_seeds="7084076636076780311">
    <genome version="2">
      <lrf orientation="134" range="12" threshold="72" />
      <horizontal>
        <add>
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
          <mul>
            <lrf />
            <div>
              <time />
              <mul>
                <div>
                  <sin>
                    <mul>
                      <lrf />
                      <pi />
                    </mul>
                  </sin>
                  <lrf />
                </div>
                <sin>
                  <mul>
                    <mul>
                      <mul>
                        <segment_id />
                        <lrf />
                      </mul>
                      <sin>
                        <const value="1.6167731772353684" />
                      </sin>
                    </mul>
                    <div>
                      <lrf />
                      <const value="1.023759510431693" />
                    </div>
                  </mul>
                </sin>
              </mul>
            </div>
          </mul>
        </add>
      </horizontal>
      <vertical>
        <add>
          <div>
            <adf />
            <const value="1.9076688942968367" />
          </div>
          <mul>
            <lrf />
            <mul>
              <time />
              <mul>
                <time />
                <pi />
              </mul>
            </mul>
          </mul>
        </add>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="5" fitness="83.0966122883686" generation="0" index="166" scene="corridor" terrain="smooth" map_seed="1" trial_seeds="7084076636076780311">
    <genome version="2">
      <lrf orientation="114" range="234" threshold="26" />
      <horizontal>
        <sub>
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
          <mul>
            <lrf />
            <add>
              <sin>
                <time />
              </sin>
              <add>
                <div>
                  <sin>
                    <mul>
                      <pi />
                      <time />
                    </mul>
                  </sin>
                  <pi />
                </div>
                <sin>
                  <add>
                    <sub>
                      <mul>
                        <lrf />
                        <lrf />
                      </mul>
                      <sin>
                        <segment_id />
                      </sin>
                    </sub>
                    <mul>
                      <pi />
                      <segment_id />
                    </mul>
                  </add>
                </sin>
              </add>
            </add>
          </mul>
        </sub>
      </horizontal>
      <vertical>
        <add>
          <div>
            <adf />
            <const value="1.9076688942968367" />
          </div>
          <mul>
            <lrf />
            <div>
              <div>
                <time />
                <lrf />
              </div>
              <add>
                <segment_id />
                <pi />
              </add>
            </div>
          </mul>
        </add>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="6" fitness="81.35752216063767" generation="0" index="134" scene="corridor" terrain="smooth" map_seed="1" trial_seeds="7084076636076780311">
    <genome version="2">
      <lrf orientation="80" range="226" threshold="112" />
      <horizontal>
        <sub>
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
          <mul>
            <lrf />
            <add>
              <lrf />
              <mul>
                <div>
                  <sin>
                    <mul>
                      <lrf />
                      <lrf />
                    </mul>
                  </sin>
                  <segment_id />
                </div>
                <sin>
                  <mul>
                    <add>
                      <mul>
                        <time />
                        <time />
                      </mul>
                      <sin>
                        <pi />
                      </sin>
                    </add>
                    <mul>
                      <time />
                      <lrf />
                    </mul>
                  </mul>
                </sin>
              </mul>
            </add>
          </mul>
        </sub>
      </horizontal>
      <vertical>
        <sub>
          <mul>
            <sin>
              <time />
            </sin>
            <pi />
          </mul>
          <mul>
            <lrf />
            <mul>
              <mul>
                <adf />
                <segment_id />
              </mul>
              <div>
                <cos>
                  <pi />
                </cos>
                <const value="0.20223393163905" />
              </div>
            </mul>
          </mul>
        </sub>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="7" fitness="76.4389143204305" generation="0" index="180" scene="corridor" terrain="smooth" map_seed="1" trial_seeds="7084076636076780311">
    <genome version="2">
      <lrf orientation="135" range="155" threshold="238" />
      <horizontal>
        <sub>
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
          <mul>
            <lrf />
            <sub>
              <pi />
              <add>
                <div>
                  <sin>
                    <div>
                      <lrf />
                      <pi />
                    </div>
                  </sin>
                  <pi />
                </div>
                <sin>
                  <mul>
                    <sin>
                      <pi />
                    </sin>
                    <sub>
                      <const value="0.8196664880588747" />
                      <lrf />
                    </sub>
                  </mul>
                </sin>
              </add>
            </sub>
          </mul>
        </sub>
      </horizontal>
      <vertical>
        <sub>
          <sin>
            <add>
              <time />
              <segment_id />
            </add>
          </sin>
          <mul>
            <lrf />
            <sub>
              <sin>
                <const value="0.3003505849116703" />
              </sin>
              <cos>
                <mul>
                  <segment_id />
                  <const value="0.4874772331772179" />
                </mul>
              </cos>
            </sub>
          </mul>
        </sub>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="8" fitness="76.21807507725835" generation="0" index="61" scene="corridor" terrain="smooth" map_seed="1" trial_seeds="7084076636076780311">
    <genome version="2">
      <lrf orientation="58" range="56" threshold="201" />
      <horizontal>
        <add>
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
          <mul>
            <lrf />
            <sub>
              <add>
                <time />
                <lrf />
              </add>
              <div>
                <sub>
                  <sin>
                    <sub>
                      <pi />
                      <time />
                    </sub>
                  </sin>
                  <lrf />
                </sub>
                <sin>
                  <sub>
                    <mul>
                      <sub>
                        <pi />
                        <time />
                      </sub>
                      <sin>
                        <pi />
                      </sin>
                    </mul>
                    <mul>
                      <const value="1.0167309774024544" />
                      <const value="1.5794074738260382" />
                    </mul>
                  </sub>
                </sin>
              </div>
            </sub>
          </mul>
        </add>
      </horizontal>
      <vertical>
        <add>
          <add>
            <sin>
              <time />
            </sin>
            <div>
              <adf />
              <const value="1.9076688942968367" />
            </div>
          </add>
          <mul>
            <lrf />
            <sub>
              <sin>
                <segment_id />
              </sin>
              <sub>
                <cos>
                  <pi />
                </cos>
                <mul>
                  <pi />
                  <segment_id />
                </mul>
              </sub>
            </sub>
          </mul>
        </add>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="9" fitness="75.25425114423015" generation="0" index="129" scene="corridor" terrain="smooth" map_seed="1" trial_seeds="7084076636076780311">
    <genome version="2">
      <lrf orientation="212" range="250" threshold="213" />
      <horizontal>
        <sub>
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
          <mul>
            <lrf />
            <sub>
              <mul>
                <lrf />
                <segment_id />
              </mul>
              <add>
                <div>
                  <sin>
                    <sub>
                      <lrf />
                      <time />
                    </sub>
                  </sin>
                  <lrf />
                </div>
                <sin>
                  <mul>
                    <sin>
                      <add>
                        <time />
                        <lrf />
                      </add>
                    </sin>
                    <sub>
                      <const value="0.4314499653118349" />
                      <lrf />
                    </sub>
                  </mul>
                </sin>
              </add>
            </sub>
          </mul>
        </sub>
      </horizontal>
      <vertical>
        <sub>
          <adf />
          <mul>
            <lrf />
            <div>
              <sub>
                <time />
                <time />
              </sub>
              <lrf />
            </div>
          </mul>
        </sub>
      </vertical>
    </genome>
  </entry>
</hall_of_fame>
