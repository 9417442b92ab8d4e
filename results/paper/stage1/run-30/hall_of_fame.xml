<?xml version="1.0" encoding="UTF-8"?>
<hall_of_fame version="1" size="10" aggregate="mean">
  <entry stage="1" rank="0" fitness="179.6121899133708" generation="35" index="135" scene="plain" terrain="smooth" map_seed="1" trial_seeds="10026132465443906571">
    <genome version="2">
      <lrf orientation="144" range="68" threshold="238" />
      <horizontal>
        <sub>
          <div>
            <cos>
              <segment_id />
            </cos>
            <sub>
              <time />
              <time />
            </sub>
          </div>
          <cos>
            <sub>
              <add>
                <time />
                <segment_id />
              </add>
              <add>
                <cos>
                  <sub>
                    <div>
                      <pi />
                      <time />
                    </div>
                    <const value="1.5347993655475771" />
                  </sub>
                </cos>
                <const value="1.242810387412864" />
              </add>
            </sub>
          </cos>
        </sub>
      </horizontal>
      <vertical>
        <add>
          <mul>
            <add>
              <mul>
                <div>
                  <time />
                  <sub>
                    <sin>
                      <adf />
                    </sin>
                    <sub>
                      <const value="0.6419850480282434" />
                      <adf />
                    </sub>
                  </sub>
                </div>
                <time />
              </mul>
              <const value="0.08437475161815611" />
            </add>
            <const value="0.15904949521476253" />
          </mul>
          <sub>
            <time />
            <mul>
              <const value="0.7506606145915233" />
              <const value="1.0281030798804773" />
            </mul>
          </sub>
        </add>
      </vertical>
    </genome>
  </entry>
  <entry stage="1" rank="1" fitness="136.93289496655657" generation="38" index="163" scene="plain" terrain="smooth" map_seed="1" trial_seeds="2186501260229227731">
    <genome version="2">
      <lrf orientation="144" range="68" threshold="238" />
      <horizontal>
        <sub>
          <div>
            <cos>
              <segment_id />
            </cos>
            <sub>
              <time />
              <time />
            </sub>
          </div>
          <cos>
            <sub>
              <add>
                <time />
                <segment_id />
              </add>
              <add>
                <cos>
                  <sub>
                    <div>
                      <pi />
                      <time />
                    </div>
                    <cos>
                      <sub>
                        <div>
                          <segment_id />
                          <pi />
                        </div>
                        <mul>
                          <time />
                          <pi />
                        </mul>
                      </sub>
                    </cos>
                  </sub>
                </cos>
                <const value="1.242810387412864" />
              </add>
            </sub>
          </cos>
        </sub>
      </horizontal>
      <vertical>
        <add>
          <mul>
            <add>
              <mul>
                <div>
                  <time />
                  <sub>
                    <sin>
                      <adf />
                    </sin>
                    <sub>
                      <const value="0.6419850480282434" />
                      <adf />
                    </sub>
                  </sub>
                </div>
                <time />
              </mul>
              <const value="0.08437475161815611" />
            </add>
            <const value="0.15904949521476253" />
          </mul>
          <sub>
            <time />
            <mul>
              <const value="0.7506606145915233" />
              <const value="1.0281030798804773" />
            </mul>
          </sub>
        </add>
      </vertical>
    </genome>
  </entry>
  <entry stage="1" rank="2" fitness="123.81330349234858" generation="39" index="5" scene="plain" terrain="smooth" map_seed="1" trial_seeds="12174540742828431697">
    <genome version="2">
      <lrf orientation="144" range="68" threshold="238" />
      <horizontal>
        <sub>
          <div>
            <cos>
              <segment_id />
            </cos>
            <sub>
              <time />
              <time />
            </sub>
          </div>
          <cos>
            <sub>
              <add>
                <time />
                <segment_id />
              </add>
              <add>
                <cos>
                  <sub>
                    <div>
                      <pi />
                      <time />
                    </div>
                    <cos>
                      <div>
                        <pi />
                        <pi />
                      </div>
                    </cos>
                  </sub>
                </cos>
                <const value="1.242810387412864" />
              </add>
            </sub>
          </cos>
        </sub>
      </horizontal>
      <vertical>
        <add>
          <mul>
            <add>
              <mul>
                <div>
                  <time />
                  <sub>
                    <sin>
                      <adf />
                    </sin>
                    <sub>
                      <const value="0.6419850480282434" />
                      <adf />
                    </sub>
                  </sub>
                </div>
                <time />
              </mul>
              <const value="0.08437475161815611" />
            </add>
            <const value="0.15904949521476253" />
          </mul>
          <sub>
            <time />
            <mul>
              <const value="0.7506606145915233" />
              <const value="1.0281030798804773" />
            </mul>
          </sub>
        </add>
      </vertical>
    </genome>
  </entry>
  <entry stage="1" rank="3" fitness="113.380153865122" generation="36" index="3" scene="plain" terrain="smooth" map_seed="1" trial_seeds="10520323744998063189">
    <genome version="2">
      <lrf orientation="144" range="68" threshold="238" />
      <horizontal>
        <sub>
          <div>
            <cos>
              <segment_id />
            </cos>
            <sub>
              <time />
              <time />
            </sub>
          </div>
          <cos>
            <sub>
              <add>
                <time />
                <segment_id />
              </add>
              <add>
                <cos>
                  <sub>
                    <div>
                      <pi />
                      <time />
                    </div>
                    <mul>
                      <pi />
                      <pi />
                    </mul>
                  </sub>
                </cos>
                <const value="1.242810387412864" />
              </add>
            </sub>
          </cos>
        </sub>
      </horizontal>
      <vertical>
        <add>
          <mul>
            <add>
              <mul>
                <div>
                  <time />
                  <sub>
                    <sin>
                      <adf />
                    </sin>
                    <sub>
                      <const value="0.6419850480282434" />
                      <adf />
                    </sub>
                  </sub>
                </div>
                <time />
              </mul>
              <const value="0.08437475161815611" />
            </add>
            <const value="0.15904949521476253" />
          </mul>
          <sub>
            <time />
            <mul>
              <const value="0.7506606145915233" />
              <const value="1.0281030798804773" />
            </mul>
          </sub>
        </add>
      </vertical>
    </genome>
  </entry>
  <entry stage="1" rank="4" fitness="108.27903563750324" generation="39" index="175" scene="plain" terrain="smooth" map_seed="1" trial_seeds="12174540742828431697">
    <genome version="2">
      <lrf orientation="144" range="68" threshold="238" />
      <horizontal>
        <sub>
          <div>
            <cos>
              <segment_id />
            </cos>
            <sub>
              <time />
              <time />
            </sub>
          </div>
          <cos>
            <sub>
              <add>
                <time />
                <segment_id />
              </add>
              <add>
                <cos>
                  <sub>
                    <div>
                      <pi />
                      <time />
                    </div>
                    <const value="1.5347993655475771" />
                  </sub>
                </cos>
                <const value="1.242810387412864" />
              </add>
            </sub>
          </cos>
        </sub>
      </horizontal>
      <vertical>
        <add>
          <mul>
            <add>
              <mul>
                <div>
                  <time />
                  <sub>
                    <sin>
                      <adf />
                    </sin>
                    <sub>
                      <const value="0.6419850480282434" />
                      <adf />
                    </sub>
                  </sub>
                </div>
                <time />
              </mul>
              <const value="0.08437475161815611" />
            </add>
            <const value="0.15904949521476253" />
          </mul>
          <sub>
            <time />
            <div>
              <time />
              <time />
            </div>
          </sub>
        </add>
      </vertical>
    </genome>
  </entry>
  <entry stage="1" rank="5" fitness="87.35660099577007" generation="4" index="127" scene="plain" terrain="smooth" map_seed="1" trial_seeds="2695118792099026433">
    <genome version="2">
      <lrf orientation="6" range="208" threshold="177" />
      <horizontal>
        <sub>
          <div>
            <const value="0.5327627655734497" />
            <time />
          </div>
          <cos>
            <sub>
              <add>
                <time />
                <segment_id />
              </add>
              <add>
                <cos>
                  <sub>
                    <div>
                      <pi />
                      <time />
                    </div>
                    <mul>
                      <pi />
                      <pi />
                    </mul>
                  </sub>
                </cos>
                <const value="1.242810387412864" />
              </add>
            </sub>
          </cos>
        </sub>
      </horizontal>
      <vertical>
        <div>
          <div>
            <sub>
              <sin>
                <adf />
              </sin>
              <sub>
                <segment_id />
                <time />
              </sub>
            </sub>
            <add>
              <mul>
                <time />
                <const value="1.8171222596298344" />
              </mul>
              <sub>
                <time />
                <segment_id />
              </sub>
            </add>
          </div>
          <div>
            <add>
              <div>
                <const value="0.827154489295693" />
                <const value="0.8245498253941335" />
              </div>
              <sub>
                <const value="1.0192708616452322" />
                <adf />
              </sub>
            </add>
            <sin>
              <cos>
                <const value="1.9130373977774102" />
              </cos>
            </sin>
          </div>
        </div>
      </vertical>
    </genome>
  </entry>
  <entry stage="1" rank="6" fitness="81.24645503676584" generation="27" index="30" scene="plain" terrain="smooth" map_seed="1" trial_seeds="7523180246531515448">
    <genome version="2">
      <lrf orientation="144" range="68" threshold="238" />
      <horizontal>
        <sub>
          <cos>
            <div>
              <div>
                <time />
                <pi />
              </div>
              <segment_id />
            </div>
          </cos>
          <cos>
            <sub>
              <add>
                <time />
                <segment_id />
              </add>
              <add>
                <cos>
                  <sub>
                    <div>
                      <pi />
                      <time />
                    </div>
                    <mul>
                      <pi />
                      <pi />
                    </mul>
                  </sub>
                </cos>
                <const value="1.242810387412864" />
              </add>
            </sub>
          </cos>
        </sub>
      </horizontal>
      <vertical>
        <add>
          <mul>
            <add>
              <mul>
                <div>
                  <time />
                  <sub>
                    <sin>
                      <adf />
                    </sin>
                    <div>
                      <div>
                        <time />
                        <sub>
                          <time />
                          <sin>
                            <const value="1.158438273688394" />
                          </sin>
                        </sub>
                      </div>
                      <sub>
                        <sin>
                          <adf />
                        </sin>
                        <div>
                          <time />
                          <time />
                        </div>
                      </sub>
                    </div>
                  </sub>
                </div>
                <time />
              </mul>
              <const value="0.08437475161815611" />
            </add>
            <const value="0.15904949521476253" />
          </mul>
          <sub>
            <time />
            <mul>
              <const value="0.7506606145915233" />
              <const value="1.0281030798804773" />
            </mul>
          </sub>
        </add>
      </vertical>
    </genome>
  </entry>
  <entry stage="1" rank="7" fitness="66.60801425755687" generation="16" index="42" scene="plain" terrain="smooth" map_seed="1" trial_seeds="8881599525246317220">
    <genome version="2">
      <lrf orientation="144" range="68" threshold="238" />
      <horizontal>
        <sub>
          <cos>
            <div>
              <div>
                <time />
                <pi />
              </div>
              <sub>
                <const value="1.1374047061517945" />
                <pi />
              </sub>
            </div>
          </cos>
          <cos>
            <sub>
              <add>
                <time />
                <segment_id />
              </add>
              <add>
                <cos>
                  <sub>
                    <div>
                      <pi />
                      <time />
                    </div>
                    <mul>
                      <pi />
                      <pi />
                    </mul>
                  </sub>
                </cos>
                <const value="1.242810387412864" />
              </add>
            </sub>
          </cos>
        </sub>
      </horizontal>
      <vertical>
        <add>
          <mul>
            <add>
              <mul>
                <div>
                  <time />
                  <sub>
                    <sin>
                      <adf />
                    </sin>
                    <div>
                      <div>
                        <sin>
                          <div>
                            <time />
                            <time />
                          </div>
                        </sin>
                        <sub>
                          <mul>
                            <mul>
                              <const value="1.3977509352871136" />
                              <time />
                            </mul>
                            <div>
                              <time />
                              <segment_id />
                            </div>
                          </mul>
                          <sin>
                            <const value="1.158438273688394" />
                          </sin>
                        </sub>
                      </div>
                      <sub>
                        <sin>
                          <adf />
                        </sin>
                        <div>
                          <time />
                          <time />
                        </div>
                      </sub>
                    </div>
                  </sub>
                </div>
                <time />
              </mul>
              <const value="0.08437475161815611" />
            </add>
            <cos>
              <adf />
            </cos>
          </mul>
          <sub>
            <time />
            <mul>
              <const value="0.7506606145915233" />
              <const value="1.0281030798804773" />
            </mul>
          </sub>
        </add>
      </vertical>
    </genome>
  </entry>
  <entry stage="1" rank="8" fitness="65.03827343238775" generation="36" index="153" scene="plain" terrain="smooth" map_seed="1" trial_seeds="10520323744998063189">
    <genome version="2">
      <lrf orientation="144" range="68" threshold="238" />
      <horizontal>
        <sub>
          <div>
            <cos>
              <segment_id />
            </cos>
            <sub>
              <time />
              <time />
            </sub>
          </div>
          <cos>
            <sub>
              <add>
                <time />
                <segment_id />
              </add>
              <add>
                <cos>
                  <sub>
                    <div>
                      <pi />
                      <time />
                    </div>
                    <mul>
                      <pi />
                      <pi />
                    </mul>
                  </sub>
                </cos>
                <const value="1.242810387412864" />
              </add>
            </sub>
          </cos>
        </sub>
      </horizontal>
      <vertical>
        <sub>
          <sin>
            <adf />
          </sin>
          <adf />
        </sub>
      </vertical>
    </genome>
  </entry>
  <entry stage="1" rank="9" fitness="64.61295426179709" generation="24" index="3" scene="plain" terrain="smooth" map_seed="1" trial_seeds="7431860520972269197">
    <genome version="2">
      <lrf orientation="144" range="68" threshold="238" />
      <horizontal>
        <sub>
          <cos>
            <div>
              <div>
                <time />
                <pi />
              </div>
              <segment_id />
            </div>
          </cos>
          <cos>
            <sub>
              <add>
                <time />
                <segment_id />
              </add>
              <add>
                <cos>
                  <sub>
                    <div>
                      <pi />
                      <time />
                    </div>
                    <mul>
                      <pi />
                      <pi />
                    </mul>
                  </sub>
                </cos>
                <const value="1.242810387412864" />
              </add>
            </sub>
          </cos>
        </sub>
      </horizontal>
      <vertical>
        <add>
          <mul>
            <add>
              <mul>
                <div>
                  <time />
                  <sub>
                    <sin>
                      <adf />
                    </sin>
                    <div>
                      <div>
                        <sin>
                          <mul>
                            <segment_id />
                            <adf />
                          </mul>
                        </sin>
                        <sub>
                          <time />
                          <sin>
                            <const value="1.158438273688394" />
                          </sin>
                        </sub>
                      </div>
                      <sub>
                        <sin>
                          <adf />
                        </sin>
                        <div>
                          <time />
                          <time />
                        </div>
                      </sub>
                    </div>
                  </sub>
                </div>
                <time />
              </mul>
              <const value="0.08437475161815611" />
            </add>
            <const value="0.15904949521476253" />
          </mul>
          <sub>
            <time />
            <mul>
              <const value="0.7506606145915233" />
              <const value="1.0281030798804773" />
            </mul>
          </sub>
        </add>
      </vertical>
    </genome>
  </entry>
</hall_of_fame>
