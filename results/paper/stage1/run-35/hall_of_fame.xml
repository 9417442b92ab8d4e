<?xml version="1.0" encoding="UTF-8"?>
<hall_of_fame version="1" size="10" aggregate="mean">
  <entry stage="1" rank="0" fitness="95.54023949755103" generation="27" index="0" scene="plain" terrain="smooth" map_seed="1" trial_seeds="2442064813253034324">
    <genome version="2">
      <lrf orientation="68" range="97" threshold="31" />
      <horizontal>
        <div>
          <sin>
            <sub>
              <sin>
                <time />
              </sin>
              <sin>
                <div>
                  <sin>
                    <cos>
                      <segment_id />
                    </cos>
                  </sin>
                  <add>
                    <add>
                      <pi />
                      <sub>
                        <sin>
                          <time />
                        </sin>
                        <add>
                          <cos>
                            <sin>
                              <segment_id />
                            </sin>
                          </cos>
                          <pi />
                        </add>
                      </sub>
                    </add>
                    <sub>
                      <pi />
                      <const value="1.2663569656059397" />
                    </sub>
                  </add>
                </div>
              </sin>
            </sub>
          </sin>
          <add>
            <segment_id />
            <const value="1.7939984005330571" />
          </add>
        </div>
      </horizontal>
      <vertical>
        <sin>
          <sub>
            <div>
              <pi />
              <segment_id />
            </div>
            <sub>
              <mul>
                <segment_id />
                <segment_id />
              </mul>
              <sub>
                <div>
                  <const value="0.2828921675629146" />
                  <segment_id />
                </div>
                <add>
                  <pi />
                  <time />
                </add>
              </sub>
            </sub>
          </sub>
        </sin>
      </vertical>
    </genome>
  </entry>
  <entry stage="1" rank="1" fitness="87.9291658950407" generation="9" index="185" scene="plain" terrain="smooth" map_seed="1" trial_seeds="3631803817433883432">
    <genome version="2">
      <lrf orientation="68" range="97" threshold="31" />
      <horizontal>
        <div>
          <sin>
            <sin>
              <time />
            </sin>
          </sin>
          <add>
            <add>
              <pi />
              <sub>
                <sin>
                  <time />
                </sin>
                <cos>
                  <segment_id />
                </cos>
              </sub>
            </add>
            <sub>
              <pi />
              <const value="1.2663569656059397" />
            </sub>
          </add>
        </div>
      </horizontal>
      <vertical>
        <sin>
          <sub>
            <div>
              <pi />
              <segment_id />
            </div>
            <sub>
              <add>
                <adf />
                <segment_id />
              </add>
              <sub>
                <div>
                  <const value="0.2828921675629146" />
                  <segment_id />
                </div>
                <add>
                  <pi />
                  <time />
                </add>
              </sub>
            </sub>
          </sub>
        </sin>
      </vertical>
    </genome>
  </entry>
  <entry stage="1" rank="2" fitness="86.59263792563658" generation="31" index="0" scene="plain" terrain="smooth" map_seed="1" trial_seeds="3100316818940717381">
    <genome version="2">
      <lrf orientation="68" range="97" threshold="31" />
      <horizontal>
        <div>
          <sin>
            <time />
          </sin>
          <add>
            <segment_id />
            <const value="1.7939984005330571" />
          </add>
        </div>
      </horizontal>
      <vertical>
        <sin>
          <sub>
            <div>
              <pi />
              <segment_id />
            </div>
            <sub>
              <mul>
                <segment_id />
                <segment_id />
              </mul>
              <sub>
                <div>
                  <const value="0.2828921675629146" />
                  <segment_id />
                </div>
                <add>
                  <pi />
                  <time />
                </add>
              </sub>
            </sub>
          </sub>
        </sin>
      </vertical>
    </genome>
  </entry>
  <entry stage="1" rank="3" fitness="86.02988991372108" generation="38" index="177" scene="plain" terrain="smooth" map_seed="1" trial_seeds="5094473980695556611">
    <genome version="2">
      <lrf orientation="68" range="97" threshold="31" />
      <horizontal>
        <div>
          <sin>
            <time />
          </sin>
          <add>
            <segment_id />
            <pi />
          </add>
        </div>
      </horizontal>
      <vertical>
        <sin>
          <sub>
            <div>
              <pi />
              <segment_id />
            </div>
            <sub>
              <mul>
                <segment_id />
                <segment_id />
              </mul>
              <sub>
                <div>
                  <const value="0.2828921675629146" />
                  <segment_id />
                </div>
                <add>
                  <pi />
                  <time />
                </add>
              </sub>
            </sub>
          </sub>
        </sin>
      </vertical>
    </genome>
  </entry>
  <entry stage="1" rank="4" fitness="83.77686923801915" generation="35" index="58" scene="plain" terrain="smooth" map_seed="1" trial_seeds="16212978930177784659">
    <genome version="2">
      <lrf orientation="68" range="97" threshold="31" />
      <horizontal>
        <div>
          <sin>
            <time />
          </sin>
          <add>
            <sub>
              <pi />
              <const value="1.2663569656059397" />
            </sub>
            <pi />
          </add>
        </div>
      </horizontal>
      <vertical>
        <sin>
          <sub>
            <div>
              <pi />
              <segment_id />
            </div>
            <sub>
              <mul>
                <segment_id />
                <segment_id />
              </mul>
              <sub>
                <div>
                  <const value="0.2828921675629146" />
                  <segment_id />
                </div>
                <add>
                  <pi />
                  <time />
                </add>
              </sub>
            </sub>
          </sub>
        </sin>
      </vertical>
    </genome>
  </entry>
  <entry stage="1" rank="5" fitness="83.24001679626747" generation="39" index="1" scene="plain" terrain="smooth" map_seed="1" trial_seeds="716697910955900920">
    <genome version="2">
      <lrf orientation="68" range="97" threshold="31" />
      <horizontal>
        <div>
          <sin>
            <time />
          </sin>
          <add>
            <cos>
              <div>
                <cos>
                  <cos>
                    <add>
                      <segment_id />
                      <mul>
                        <add>
                          <segment_id />
                          <const value="1.3528707370608162" />
                        </add>
                        <mul>
                          <pi />
                          <time />
                        </mul>
                      </mul>
                    </add>
                  </cos>
                </cos>
                <add>
                  <segment_id />
                  <const value="1.7939984005330571" />
                </add>
              </div>
            </cos>
            <pi />
          </add>
        </div>
      </horizontal>
      <vertical>
        <sin>
          <sub>
            <div>
              <pi />
              <segment_id />
            </div>
            <sub>
              <mul>
                <segment_id />
                <segment_id />
              </mul>
              <sub>
                <div>
                  <const value="0.2828921675629146" />
                  <segment_id />
                </div>
                <add>
                  <pi />
                  <time />
                </add>
              </sub>
            </sub>
          </sub>
        </sin>
      </vertical>
    </genome>
  </entry>
  <entry stage="1" rank="6" fitness="81.8610800695546" generation="11" index="0" scene="plain" terrain="smooth" map_seed="1" trial_seeds="7704763805708238438">
    <genome version="2">
      <lrf orientation="68" range="97" threshold="31" />
      <horizontal>
        <div>
          <sin>
            <sin>
              <time />
            </sin>
          </sin>
          <add>
            <add>
              <pi />
              <sub>
                <sin>
                  <time />
                </sin>
                <cos>
                  <segment_id />
                </cos>
              </sub>
            </add>
            <sub>
              <pi />
              <const value="1.2663569656059397" />
            </sub>
          </add>
        </div>
      </horizontal>
      <vertical>
        <sin>
          <sub>
            <div>
              <pi />
              <segment_id />
            </div>
            <sub>
              <mul>
                <segment_id />
                <segment_id />
              </mul>
              <sub>
                <div>
                  <const value="0.2828921675629146" />
                  <segment_id />
                </div>
                <add>
                  <pi />
                  <time />
                </add>
              </sub>
            </sub>
          </sub>
        </sin>
      </vertical>
    </genome>
  </entry>
  <entry stage="1" rank="7" fitness="79.52841440386523" generation="36" index="3" scene="plain" terrain="smooth" map_seed="1" trial_seeds="8469125644594932040">
    <genome version="2">
      <lrf orientation="68" range="97" threshold="31" />
      <horizontal>
        <div>
          <sin>
            <time />
          </sin>
          <add>
            <cos>
              <div>
                <sin>
                  <time />
                </sin>
                <add>
                  <segment_id />
                  <const value="1.7939984005330571" />
                </add>
              </div>
            </cos>
            <pi />
          </add>
        </div>
      </horizontal>
      <vertical>
        <sin>
          <sub>
            <div>
              <pi />
              <segment_id />
            </div>
            <sub>
              <mul>
                <segment_id />
                <segment_id />
              </mul>
              <sub>
                <div>
                  <const value="0.2828921675629146" />
                  <segment_id />
                </div>
                <add>
                  <pi />
                  <time />
                </add>
              </sub>
            </sub>
          </sub>
        </sin>
      </vertical>
    </genome>
  </entry>
  <entry stage="1" rank="8" fitness="78.54372721503333" generation="34" index="0" scene="plain" terrain="smooth" map_seed="1" trial_seeds="10797238403267996307">
    <genome version="2">
      <lrf orientation="68" range="97" threshold="31" />
      <horizontal>
        <div>
          <sin>
            <time />
          </sin>
          <add>
            <cos>
              <sin>
                <segment_id />
              </sin>
            </cos>
            <pi />
          </add>
        </div>
      </horizontal>
      <vertical>
        <sin>
          <sub>
            <div>
              <pi />
              <segment_id />
            </div>
            <sub>
              <mul>
                <segment_id />
                <segment_id />
              </mul>
              <sub>
                <div>
                  <const value="0.2828921675629146" />
                  <segment_id />
                </div>
                <add>
                  <pi />
                  <time />
                </add>
              </sub>
            </sub>
          </sub>
        </sin>
      </vertical>
    </genome>
  </entry>
  <entry stage="1" rank="9" fitness="77.98303586096634" generation="15" index="2" scene="plain" terrain="smooth" map_seed="1" trial_seeds="12575161336955532587">
    <genome version="2">
      <lrf orientation="68" range="97" threshold="31" />
      <horizontal>
        <div>
          <sin>
            <sin>
              <time />
            </sin>
          </sin>
          <add>
            <segment_id />
            <const value="1.7939984005330571" />
          </add>
        </div>
      </horizontal>
      <vertical>
        <sin>
          <sub>
            <div>
              <pi />
              <segment_id />
            </div>
            <sub>
              <mul>
                <segment_id />
                <segment_id />
              </mul>
              <sub>
                <div>
                  <const value="0.2828921675629146" />
                  <segment_id />
                </div>
                <add>
                  <pi />
                  <time />
                </add>
              </sub>
            </sub>
          </sub>
        </sin>
      </vertical>
    </genome>
  </entry>
</hall_of_fame>
