<?xml version="1.0" encoding="UTF-8"?>
<hall_of_fame version="1" size="10" aggregate="mean">
  <entry stage="1" rank="0" fitness="158.32469456076942" generation="21" index="158" scene="plain" terrain="smooth" map_seed="1" trial_seeds="3486153579699676276">
    <genome version="2">
      <lrf orientation="183" range="171" threshold="81" />
      <horizontal>
        <sin>
          <cos>
            <add>
              <segment_id />
              <time />
            </add>
          </cos>
        </sin>
      </horizontal>
      <vertical>
        <adf />
      </vertical>
    </genome>
  </entry>
  <entry stage="1" rank="1" fitness="122.95845541428848" generation="30" index="0" scene="plain" terrain="smooth" map_seed="1" trial_seeds="17471295717590457250">
    <genome version="2">
      <lrf orientation="50" range="22" threshold="45" />
      <horizontal>
        <sin>
          <sub>
            <sub>
              <sin>
                <add>
                  <segment_id />
                  <time />
                </add>
              </sin>
              <cos>
                <add>
                  <segment_id />
                  <time />
                </add>
              </cos>
            </sub>
            <sin>
              <pi />
            </sin>
          </sub>
        </sin>
      </horizontal>
      <vertical>
        <mul>
          <div>
            <adf />
            <mul>
              <time />
              <const value="0.7119504542987476" />
            </mul>
          </div>
          <const value="0.7119504542987476" />
        </mul>
      </vertical>
    </genome>
  </entry>
  <entry stage="1" rank="2" fitness="116.38657573210618" generation="38" index="0" scene="plain" terrain="smooth" map_seed="1" trial_seeds="8474294030049854294">
    <genome version="2">
      <lrf orientation="50" range="22" threshold="45" />
      <horizontal>
        <sin>
          <sub>
            <sub>
              <sin>
                <add>
                  <segment_id />
                  <time />
                </add>
              </sin>
              <cos>
                <add>
                  <segment_id />
                  <time />
                </add>
              </cos>
            </sub>
            <sin>
              <pi />
            </sin>
          </sub>
        </sin>
      </horizontal>
      <vertical>
        <div>
          <adf />
          <time />
        </div>
      </vertical>
    </genome>
  </entry>
  <entry stage="1" rank="3" fitness="110.38957746716346" generation="39" index="1" scene="plain" terrain="smooth" map_seed="1" trial_seeds="10391171077272838432">
    <genome version="2">
      <lrf orientation="183" range="171" threshold="81" />
      <horizontal>
        <sin>
          <sub>
            <sub>
              <sin>
                <add>
                  <segment_id />
                  <time />
                </add>
              </sin>
              <cos>
                <add>
                  <segment_id />
                  <time />
                </add>
              </cos>
            </sub>
            <sin>
              <pi />
            </sin>
          </sub>
        </sin>
      </horizontal>
      <vertical>
        <div>
          <adf />
          <add>
            <time />
            <segment_id />
          </add>
        </div>
      </vertical>
    </genome>
  </entry>
  <entry stage="1" rank="4" fitness="101.17815993404577" generation="38" index="1" scene="plain" terrain="smooth" map_seed="1" trial_seeds="8474294030049854294">
    <genome version="2">
      <lrf orientation="50" range="22" threshold="45" />
      <horizontal>
        <sin>
          <sub>
            <sub>
              <sin>
                <add>
                  <segment_id />
                  <time />
                </add>
              </sin>
              <cos>
                <add>
                  <segment_id />
                  <time />
                </add>
              </cos>
            </sub>
            <sin>
              <pi />
            </sin>
          </sub>
        </sin>
      </horizontal>
      <vertical>
        <mul>
          <div>
            <adf />
            <div>
              <adf />
              <div>
                <adf />
                <time />
              </div>
            </div>
          </div>
          <const value="0.7119504542987476" />
        </mul>
      </vertical>
    </genome>
  </entry>
  <entry stage="1" rank="5" fitness="100.90939067406094" generation="19" index="0" scene="plain" terrain="smooth" map_seed="1" trial_seeds="13160708407431944777">
    <genome version="2">
      <lrf orientation="183" range="171" threshold="81" />
      <horizontal>
        <sin>
          <cos>
            <add>
              <segment_id />
              <time />
            </add>
          </cos>
        </sin>
      </horizontal>
      <vertical>
        <div>
          <adf />
          <mul>
            <time />
            <const value="0.7119504542987476" />
          </mul>
        </div>
      </vertical>
    </genome>
  </entry>
  <entry stage="1" rank="6" fitness="99.74003924535972" generation="8" index="0" scene="plain" terrain="smooth" map_seed="1" trial_seeds="6203810424253914309">
    <genome version="2">
      <lrf orientation="183" range="171" threshold="81" />
      <horizontal>
        <sin>
          <cos>
            <add>
              <segment_id />
              <time />
            </add>
          </cos>
        </sin>
      </horizontal>
      <vertical>
        <sub>
          <div>
            <sub>
              <add>
                <sin>
                  <time />
                </sin>
                <div>
                  <segment_id />
                  <adf />
                </div>
              </add>
              <mul>
                <const value="0.6707273258073376" />
                <pi />
              </mul>
            </sub>
            <sub>
              <sub>
                <div>
                  <pi />
                  <segment_id />
                </div>
                <div>
                  <adf />
                  <mul>
                    <time />
                    <const value="0.7119504542987476" />
                  </mul>
                </div>
              </sub>
              <sin>
                <add>
                  <const value="0.12091052620647735" />
                  <time />
                </add>
              </sin>
            </sub>
          </div>
          <mul>
            <mul>
              <div>
                <sin>
                  <const value="1.9279701172729187" />
                </sin>
                <div>
                  <segment_id />
                  <segment_id />
                </div>
              </div>
              <sub>
                <mul>
                  <pi />
                  <time />
                </mul>
                <div>
                  <const value="0.02540093822176548" />
                  <pi />
                </div>
              </sub>
            </mul>
            <mul>
              <sub>
                <add>
                  <time />
                  <time />
                </add>
                <cos>
                  <time />
                </cos>
              </sub>
              <sub>
                <sub>
                  <segment_id />
                  <pi />
                </sub>
                <div>
                  <const value="1.5732174780892645" />
                  <adf />
                </div>
              </sub>
            </mul>
          </mul>
        </sub>
      </vertical>
    </genome>
  </entry>
  <entry stage="1" rank="7" fitness="99.36405846243109" generation="39" index="95" scene="plain" terrain="smooth" map_seed="1" trial_seeds="10391171077272838432">
    <genome version="2">
      <lrf orientation="183" range="171" threshold="81" />
      <horizontal>
        <sin>
          <sub>
            <sub>
              <sin>
                <add>
                  <segment_id />
                  <time />
                </add>
              </sin>
              <cos>
                <add>
                  <segment_id />
                  <time />
                </add>
              </cos>
            </sub>
            <sin>
              <pi />
            </sin>
          </sub>
        </sin>
      </horizontal>
      <vertical>
        <div>
          <adf />
          <add>
            <time />
            <div>
              <adf />
              <time />
            </div>
          </add>
        </div>
      </vertical>
    </genome>
  </entry>
  <entry stage="1" rank="8" fitness="99.24543642998138" generation="32" index="183" scene="plain" terrain="smooth" map_seed="1" trial_seeds="4739638060213889704">
    <genome version="2">
      <lrf orientation="50" range="22" threshold="45" />
      <horizontal>
        <cos>
          <add>
            <segment_id />
            <time />
          </add>
        </cos>
      </horizontal>
      <vertical>
        <div>
          <adf />
          <div>
            <adf />
            <div>
              <adf />
              <add>
                <mul>
                  <time />
                  <const value="0.7119504542987476" />
                </mul>
                <mul>
                  <div>
                    <adf />
                    <mul>
                      <time />
                      <const value="0.7119504542987476" />
                    </mul>
                  </div>
                  <const value="0.7119504542987476" />
                </mul>
              </add>
            </div>
          </div>
        </div>
      </vertical>
    </genome>
  </entry>
  <entry stage="1" rank="9" fitness="96.40836842816672" generation="29" index="123" scene="plain" terrain="smooth" map_seed="1" trial_seeds="1953554561210184716">
    <genome version="2">
      <lrf orientation="50" range="22" threshold="45" />
      <horizontal>
        <sin>
          <sub>
            <sub>
              <sin>
                <cos>
                  <sin>
                    <cos>
                      <add>
                        <segment_id />
                        <div>
                          <time />
                          <segment_id />
                        </div>
                      </add>
                    </cos>
                  </sin>
                </cos>
              </sin>
              <cos>
                <add>
                  <segment_id />
                  <time />
                </add>
              </cos>
            </sub>
            <div>
              <mul>
                <pi />
                <const value="0.13538106444027798" />
              </mul>
              <div>
                <cos>
                  <time />
                </cos>
                <div>
                  <segment_id />
                  <time />
                </div>
              </div>
            </div>
          </sub>
        </sin>
      </horizontal>
      <vertical>
        <div>
          <adf />
          <cos>
            <mul>
              <pi />
              <const value="1.057955060192495" />
            </mul>
          </cos>
        </div>
      </vertical>
    </genome>
  </entry>
</hall_of_fame>
