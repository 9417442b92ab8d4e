<?xml version="1.0" encoding="UTF-8"?>
<hall_of_fame version="1" size="10" aggregate="mean">
  <entry stage="1" rank="0" fitness="319.1010763525389" generation="27" index="48" scene="plain" terrain="smooth" map_seed="1" trial_seeds="12888213246698678835">
    <genome version="2">
      <lrf orientation="252" range="224" threshold="240" />
      <horizontal>
        <cos>
          <sub>
            <time />
            <segment_id />
          </sub>
        </cos>
      </horizontal>
      <vertical>
        <sin>
          <adf />
        </sin>
      </vertical>
    </genome>
  </entry>
  <entry stage="1" rank="1" fitness="133.88638267843115" generation="15" index="21" scene="plain" terrain="smooth" map_seed="1" trial_seeds="5599307143754245472">
    <genome version="2">
      <lrf orientation="53" range="56" threshold="244" />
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
          <add>
            <mul>
              <add>
                <adf />
                <segment_id />
              </add>
              <sin>
                <sub>
                  <div>
                    <sin>
                      <sub>
                        <const value="0.88499768794733" />
                        <adf />
                      </sub>
                    </sin>
                    <const value="0.88499768794733" />
                  </div>
                  <adf />
                </sub>
              </sin>
            </mul>
            <add>
              <pi />
              <adf />
            </add>
          </add>
          <time />
        </div>
      </vertical>
    </genome>
  </entry>
  <entry stage="1" rank="2" fitness="122.99027551192776" generation="24" index="2" scene="plain" terrain="smooth" map_seed="1" trial_seeds="3686102272836177766">
    <genome version="2">
      <lrf orientation="53" range="56" threshold="244" />
      <horizontal>
        <sin>
          <sub>
            <time />
            <segment_id />
          </sub>
        </sin>
      </horizontal>
      <vertical>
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
      </vertical>
    </genome>
  </entry>
  <entry stage="1" rank="3" fitness="122.0686163762061" generation="14" index="7" scene="plain" terrain="smooth" map_seed="1" trial_seeds="3589082512789928176">
    <genome version="2">
      <lrf orientation="53" range="56" threshold="244" />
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
      </vertical>
    </genome>
  </entry>
  <entry stage="1" rank="4" fitness="104.49099135812129" generation="29" index="1" scene="plain" terrain="smooth" map_seed="1" trial_seeds="1409845165499335059">
    <genome version="2">
      <lrf orientation="223" range="200" threshold="187" />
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
          <sub>
            <mul>
              <adf />
              <time />
            </mul>
            <const value="1.0115374171330598" />
          </sub>
          <sub>
            <sin>
              <add>
                <pi />
                <adf />
              </add>
            </sin>
            <sin>
              <segment_id />
            </sin>
          </sub>
        </add>
      </vertical>
    </genome>
  </entry>
  <entry stage="1" rank="5" fitness="102.43897325192334" generation="25" index="2" scene="plain" terrain="smooth" map_seed="1" trial_seeds="8954286360338229132">
    <genome version="2">
      <lrf orientation="53" range="56" threshold="244" />
      <horizontal>
        <sin>
          <sub>
            <time />
            <segment_id />
          </sub>
        </sin>
      </horizontal>
      <vertical>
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
      </vertical>
    </genome>
  </entry>
  <entry stage="1" rank="6" fitness="100.41035289945219" generation="17" index="162" scene="plain" terrain="smooth" map_seed="1" trial_seeds="1741545962550222962">
    <genome version="2">
      <lrf orientation="53" range="56" threshold="244" />
      <horizontal>
        <sin>
          <sub>
            <time />
            <segment_id />
          </sub>
        </sin>
      </horizontal>
      <vertical>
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
              <time />
            </mul>
            <sin>
              <const value="0.6798321592618213" />
            </sin>
          </mul>
        </mul>
      </vertical>
    </genome>
  </entry>
  <entry stage="1" rank="7" fitness="98.53160165413247" generation="12" index="172" scene="plain" terrain="smooth" map_seed="1" trial_seeds="18377262100891201385">
    <genome version="2">
      <lrf orientation="53" range="56" threshold="244" />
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
            <cos>
              <sub>
                <sin>
                  <time />
                </sin>
                <pi />
              </sub>
            </cos>
          </add>
          <time />
        </div>
      </vertical>
    </genome>
  </entry>
  <entry stage="1" rank="8" fitness="81.99376996115113" generation="18" index="26" scene="plain" terrain="smooth" map_seed="1" trial_seeds="2220884894495750411">
    <genome version="2">
      <lrf orientation="53" range="56" threshold="244" />
      <horizontal>
        <sin>
          <sub>
            <time />
            <segment_id />
          </sub>
        </sin>
      </horizontal>
      <vertical>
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
              <time />
            </mul>
            <sub>
              <const value="0.9274413716233674" />
              <pi />
            </sub>
          </mul>
        </mul>
      </vertical>
    </genome>
  </entry>
  <entry stage="1" rank="9" fitness="79.16768683219053" generation="21" index="94" scene="plain" terrain="smooth" map_seed="1" trial_seeds="15001737147524464122">
    <genome version="2">
      <lrf orientation="53" range="56" threshold="244" />
      <horizontal>
        <sin>
          <sub>
            <time />
            <segment_id />
          </sub>
        </sin>
      </horizontal>
      <vertical>
        <mul>
          <mul>
            <adf />
            <time />
          </mul>
          <sin>
            <const value="0.6798321592618213" />
          </sin>
        </mul>
      </vertical>
    </genome>
  </entry>
</hall_of_fame>
