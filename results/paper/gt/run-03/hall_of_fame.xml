<?xml version="1.0" encoding="UTF-8"?>
<hall_of_fame version="1" size="10" aggregate="mean">
  <entry stage="2" rank="0" fitness="120" generation="0" index="17" scene="corridor" terrain="smooth" map_seed="1" trial_seeds="11651584689850092121">
    <genome version="2">
      <lrf orientation="81" range="223" threshold="244" />
      <horizontal>
        <sub>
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
          <mul>
            <lrf />
            <mul>
              <lrf />
              <mul>
                <sub>
                  <sub>
                    <sub>
                      <mul>
                        <mul>
                          <pi />
                          <pi />
                        </mul>
                        <sin>
                          <sin>
                            <div>
                              <lrf />
                              <const value="1.195165055054863" />
                            </div>
                          </sin>
                        </sin>
                      </mul>
                      <pi />
                    </sub>
                    <sub>
                      <lrf />
                      <pi />
                    </sub>
                  </sub>
                  <sin>
                    <mul>
                      <pi />
                      <segment_id />
                    </mul>
                  </sin>
                </sub>
                <sin>
                  <sin>
                    <mul>
                      <const value="1.1484465819942924" />
                      <lrf />
                    </mul>
                  </sin>
                </sin>
              </mul>
            </mul>
          </mul>
        </sub>
      </horizontal>
      <vertical>
        <add>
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
          <mul>
            <lrf />
            <mul>
              <mul>
                <lrf />
                <pi />
              </mul>
              <add>
                <adf />
                <add>
                  <add>
                    <lrf />
                    <pi />
                  </add>
                  <sub>
                    <adf />
                    <sub>
                      <mul>
                        <segment_id />
                        <sin>
                          <time />
                        </sin>
                      </mul>
                      <time />
                    </sub>
                  </sub>
                </add>
              </add>
            </mul>
          </mul>
        </add>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="1" fitness="120" generation="0" index="28" scene="corridor" terrain="smooth" map_seed="1" trial_seeds="11651584689850092121">
    <genome version="2">
      <lrf orientation="144" range="57" threshold="88" />
      <horizontal>
        <sub>
          <cos>
            <add>
              <segment_id />
              <time />
            </add>
          </cos>
          <mul>
            <lrf />
            <div>
              <segment_id />
              <sin>
                <sub>
                  <pi />
                  <lrf />
                </sub>
              </sin>
            </div>
          </mul>
        </sub>
      </horizontal>
      <vertical>
        <sub>
          <adf />
          <mul>
            <lrf />
            <mul>
              <cos>
                <lrf />
              </cos>
              <lrf />
            </mul>
          </mul>
        </sub>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="2" fitness="120" generation="0" index="39" scene="corridor" terrain="smooth" map_seed="1" trial_seeds="11651584689850092121">
    <genome version="2">
      <lrf orientation="51" range="249" threshold="187" />
      <horizontal>
        <sub>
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
          <mul>
            <lrf />
            <add>
              <lrf />
              <sub>
                <sub>
                  <div>
                    <segment_id />
                    <div>
                      <lrf />
                      <const value="1.3901098900843587" />
                    </div>
                  </div>
                  <sin>
                    <div>
                      <time />
                      <const value="1.5789779207347754" />
                    </div>
                  </sin>
                </sub>
                <sin>
                  <sin>
                    <mul>
                      <time />
                      <segment_id />
                    </mul>
                  </sin>
                </sin>
              </sub>
            </add>
          </mul>
        </sub>
      </horizontal>
      <vertical>
        <add>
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
          <mul>
            <lrf />
            <add>
              <mul>
                <lrf />
                <adf />
              </mul>
              <div>
                <lrf />
                <sub>
                  <div>
                    <lrf />
                    <pi />
                  </div>
                  <mul>
                    <time />
                    <div>
                      <lrf />
                      <time />
                    </div>
                  </mul>
                </sub>
              </div>
            </add>
          </mul>
        </add>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="3" fitness="120" generation="0" index="52" scene="corridor" terrain="smooth" map_seed="1" trial_seeds="11651584689850092121">
    <genome version="2">
      <lrf orientation="149" range="132" threshold="227" />
      <horizontal>
        <sub>
          <cos>
            <add>
              <segment_id />
              <time />
            </add>
          </cos>
          <mul>
            <lrf />
            <div>
              <add>
                <lrf />
                <pi />
              </add>
              <sin>
                <sub>
                  <pi />
                  <lrf />
                </sub>
              </sin>
            </div>
          </mul>
        </sub>
      </horizontal>
      <vertical>
        <add>
          <adf />
          <mul>
            <lrf />
            <add>
              <cos>
                <adf />
              </cos>
              <lrf />
            </add>
          </mul>
        </add>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="4" fitness="120" generation="0" index="59" scene="corridor" terrain="smooth" map_seed="1" trial_seeds="11651584689850092121">
    <genome version="2">
      <lrf orientation="246" range="227" threshold="140" />
      <horizontal>
        <sub>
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
          <mul>
            <lrf />
            <add>
              <add>
                <const value="0.20372113993219165" />
                <time />
              </add>
              <add>
                <mul>
                  <div>
                    <div>
                      <mul>
                        <div>
                          <pi />
                          <segment_id />
                        </div>
                        <sin>
                          <sin>
                            <mul>
                              <lrf />
                              <const value="1.9460881771337433" />
                            </mul>
                          </sin>
                        </sin>
                      </mul>
                      <time />
                    </div>
                    <mul>
                      <lrf />
                      <const value="0.28015013708274417" />
                    </mul>
                  </div>
                  <sin>
                    <div>
                      <const value="1.7214008975431676" />
                      <const value="1.6511276358763678" />
                    </div>
                  </sin>
                </mul>
                <sin>
                  <sin>
                    <mul>
                      <lrf />
                      <pi />
                    </mul>
                  </sin>
                </sin>
              </add>
            </add>
          </mul>
        </sub>
      </horizontal>
      <vertical>
        <add>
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
          <mul>
            <lrf />
            <sub>
              <pi />
              <div>
                <const value="1.0248139491076005" />
                <add>
                  <div>
                    <lrf />
                    <const value="1.6807156744819494" />
                  </div>
                  <mul>
                    <adf />
                    <div>
                      <sub>
                        <time />
                        <sin>
                          <segment_id />
                        </sin>
                      </sub>
                      <time />
                    </div>
                  </mul>
                </add>
              </div>
            </sub>
          </mul>
        </add>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="5" fitness="120" generation="0" index="69" scene="corridor" terrain="smooth" map_seed="1" trial_seeds="11651584689850092121">
    <genome version="2">
      <lrf orientation="221" range="86" threshold="121" />
      <horizontal>
        <add>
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
          <mul>
            <lrf />
            <div>
              <sin>
                <segment_id />
              </sin>
              <mul>
                <sub>
                  <sub>
                    <segment_id />
                    <div>
                      <const value="0.83916123809742" />
                      <segment_id />
                    </div>
                  </sub>
                  <sin>
                    <div>
                      <lrf />
                      <const value="1.1936956792889" />
                    </div>
                  </sin>
                </sub>
                <sin>
                  <sin>
                    <mul>
                      <pi />
                      <pi />
                    </mul>
                  </sin>
                </sin>
              </mul>
            </div>
          </mul>
        </add>
      </horizontal>
      <vertical>
        <add>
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
          <mul>
            <lrf />
            <add>
              <time />
              <div>
                <adf />
                <sub>
                  <add>
                    <lrf />
                    <time />
                  </add>
                  <sub>
                    <adf />
                    <div>
                      <pi />
                      <segment_id />
                    </div>
                  </sub>
                </sub>
              </div>
            </add>
          </mul>
        </add>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="6" fitness="120" generation="0" index="125" scene="corridor" terrain="smooth" map_seed="1" trial_seeds="11651584689850092121">
    <genome version="2">
      <lrf orientation="48" range="181" threshold="25" />
      <horizontal>
        <add>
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
          <mul>
            <lrf />
            <div>
              <sub>
                <pi />
                <lrf />
              </sub>
              <sub>
                <add>
                  <add>
                    <add>
                      <mul>
                        <mul>
                          <time />
                          <pi />
                        </mul>
                        <sin>
                          <sin>
                            <mul>
                              <time />
                              <lrf />
                            </mul>
                          </sin>
                        </sin>
                      </mul>
                      <pi />
                    </add>
                    <mul>
                      <lrf />
                      <pi />
                    </mul>
                  </add>
                  <sin>
                    <sub>
                      <pi />
                      <const value="0.4461732454554923" />
                    </sub>
                  </sin>
                </add>
                <sin>
                  <sin>
                    <div>
                      <lrf />
                      <segment_id />
                    </div>
                  </sin>
                </sin>
              </sub>
            </div>
          </mul>
        </add>
      </horizontal>
      <vertical>
        <add>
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
          <mul>
            <lrf />
            <add>
              <mul>
                <segment_id />
                <adf />
              </mul>
              <mul>
                <const value="1.5539759576462273" />
                <mul>
                  <add>
                    <adf />
                    <const value="1.9261951908357902" />
                  </add>
                  <sub>
                    <lrf />
                    <mul>
                      <sub>
                        <const value="1.7641555755016247" />
                        <sin>
                          <const value="0.36600992480800554" />
                        </sin>
                      </sub>
                      <pi />
                    </mul>
                  </sub>
                </mul>
              </mul>
            </add>
          </mul>
        </add>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="7" fitness="120" generation="0" index="127" scene="corridor" terrain="smooth" map_seed="1" trial_seeds="11651584689850092121">
    <genome version="2">
      <lrf orientation="68" range="149" threshold="148" />
      <horizontal>
        <sub>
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
          <mul>
            <lrf />
            <add>
              <pi />
              <add>
                <sub>
                  <sin>
                    <time />
                  </sin>
                  <sin>
                    <mul>
                      <const value="0.4431034419080644" />
                      <segment_id />
                    </mul>
                  </sin>
                </sub>
                <sin>
                  <sin>
                    <mul>
                      <div>
                        <sin>
                          <sin>
                            <mul>
                              <time />
                              <const value="1.6844868676570142" />
                            </mul>
                          </sin>
                        </sin>
                        <segment_id />
                      </div>
                      <const value="1.7275379281895926" />
                    </mul>
                  </sin>
                </sin>
              </add>
            </add>
          </mul>
        </sub>
      </horizontal>
      <vertical>
        <add>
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
          <mul>
            <lrf />
            <sub>
              <const value="1.3474484464523597" />
              <mul>
                <pi />
                <add>
                  <sub>
                    <time />
                    <const value="1.5305823912722014" />
                  </sub>
                  <sub>
                    <segment_id />
                    <add>
                      <lrf />
                      <adf />
                    </add>
                  </sub>
                </add>
              </mul>
            </sub>
          </mul>
        </add>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="8" fitness="109.74720479654728" generation="0" index="0" scene="corridor" terrain="smooth" map_seed="1" trial_seeds="11651584689850092121">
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
  <entry stage="2" rank="9" fitness="109.74720479654728" generation="0" index="1" scene="corridor" terrain="smooth" map_seed="1" trial_seeds="11651584689850092121">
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
</hall_of_fame>
