<?xml version="1.0" encoding="UTF-8"?>
<hall_of_fame version="1" size="10" aggregate="mean">
  <entry stage="1" rank="0" fitness="93.47731316541778" generation="10" index="0" scene="plain" terrain="smooth" map_seed="1" trial_seeds="12641235598290663843">
    <genome version="2">
      <lrf orientation="124" range="168" threshold="103" />
      <horizontal>
        <sin>
          <add>
            <mul>
              <time />
              <pi />
            </mul>
            <sub>
              <const value="0.2492721112752907" />
              <pi />
            </sub>
          </add>
        </sin>
      </horizontal>
      <vertical>
        <div>
          <sin>
            <adf />
          </sin>
          <segment_id />
        </div>
      </vertical>
    </genome>
  </entry>
  <entry stage="1" rank="1" fitness="59.222294908841235" generation="24" index="184" scene="plain" terrain="smooth" map_seed="1" trial_seeds="15163304689938093302">
    <genome version="2">
      <lrf orientation="159" range="48" threshold="192" />
      <horizontal>
        <mul>
          <mul>
            <div>
              <mul>
                <const value="0.44872444603711115" />
                <const value="1.1974470383181384" />
              </mul>
              <sub>
                <sub>
                  <pi />
                  <const value="0.8016678614465318" />
                </sub>
                <cos>
                  <const value="1.918721153384039" />
                </cos>
              </sub>
            </div>
            <add>
              <sin>
                <sin>
                  <pi />
                </sin>
              </sin>
              <add>
                <cos>
                  <const value="0.42198461312562463" />
                </cos>
                <sin>
                  <segment_id />
                </sin>
              </add>
            </add>
          </mul>
          <add>
            <mul>
              <add>
                <cos>
                  <pi />
                </cos>
                <sin>
                  <sub>
                    <time />
                    <pi />
                  </sub>
                </sin>
              </add>
              <sin>
                <add>
                  <pi />
                  <pi />
                </add>
              </sin>
            </mul>
            <sin>
              <add>
                <mul>
                  <time />
                  <pi />
                </mul>
                <sub>
                  <const value="0.2492721112752907" />
                  <pi />
                </sub>
              </add>
            </sin>
          </add>
        </mul>
      </horizontal>
      <vertical>
        <div>
          <const value="0.7556598198701641" />
          <adf />
        </div>
      </vertical>
    </genome>
  </entry>
  <entry stage="1" rank="2" fitness="54.905290103206525" generation="15" index="160" scene="plain" terrain="smooth" map_seed="1" trial_seeds="13387617783514793376">
    <genome version="2">
      <lrf orientation="129" range="117" threshold="56" />
      <horizontal>
        <sin>
          <add>
            <mul>
              <time />
              <pi />
            </mul>
            <add>
              <time />
              <segment_id />
            </add>
          </add>
        </sin>
      </horizontal>
      <vertical>
        <sub>
          <sin>
            <adf />
          </sin>
          <div>
            <sub>
              <pi />
              <const value="1.3406584567007367" />
            </sub>
            <sin>
              <adf />
            </sin>
          </div>
        </sub>
      </vertical>
    </genome>
  </entry>
  <entry stage="1" rank="3" fitness="51.09245745787447" generation="38" index="195" scene="plain" terrain="smooth" map_seed="1" trial_seeds="9074783811268213671">
    <genome version="2">
      <lrf orientation="124" range="168" threshold="103" />
      <horizontal>
        <sin>
          <add>
            <const value="0.2492721112752907" />
            <add>
              <mul>
                <cos>
                  <const value="1.40770742195705" />
                </cos>
                <sub>
                  <sin>
                    <add>
                      <mul>
                        <sub>
                          <time />
                          <pi />
                        </sub>
                        <add>
                          <div>
                            <add>
                              <sin>
                                <add>
                                  <const value="0.2492721112752907" />
                                  <time />
                                </add>
                              </sin>
                              <const value="0.18306408851615918" />
                            </add>
                            <time />
                          </div>
                          <mul>
                            <const value="1.2383776077630908" />
                            <add>
                              <time />
                              <pi />
                            </add>
                          </mul>
                        </add>
                      </mul>
                      <sub>
                        <const value="0.2492721112752907" />
                        <pi />
                      </sub>
                    </add>
                  </sin>
                  <sin>
                    <add>
                      <mul>
                        <time />
                        <pi />
                      </mul>
                      <add>
                        <time />
                        <segment_id />
                      </add>
                    </add>
                  </sin>
                </sub>
              </mul>
              <sub>
                <add>
                  <add>
                    <div>
                      <add>
                        <time />
                        <segment_id />
                      </add>
                      <time />
                    </div>
                    <div>
                      <sub>
                        <cos>
                          <const value="0.42198461312562463" />
                        </cos>
                        <cos>
                          <const value="1.40770742195705" />
                        </cos>
                      </sub>
                      <time />
                    </div>
                  </add>
                  <add>
                    <sin>
                      <sin>
                        <segment_id />
                      </sin>
                    </sin>
                    <segment_id />
                  </add>
                </add>
                <sub>
                  <const value="1.3487581999108198" />
                  <time />
                </sub>
              </sub>
            </add>
          </add>
        </sin>
      </horizontal>
      <vertical>
        <sub>
          <mul>
            <mul>
              <adf />
              <div>
                <time />
                <time />
              </div>
            </mul>
            <sin>
              <mul>
                <adf />
                <time />
              </mul>
            </sin>
          </mul>
          <sub>
            <mul>
              <adf />
              <div>
                <segment_id />
                <pi />
              </div>
            </mul>
            <add>
              <sin>
                <time />
              </sin>
              <div>
                <cos>
                  <time />
                </cos>
                <pi />
              </div>
            </add>
          </sub>
        </sub>
      </vertical>
    </genome>
  </entry>
  <entry stage="1" rank="4" fitness="47.573959311942225" generation="11" index="149" scene="plain" terrain="smooth" map_seed="1" trial_seeds="952076999627182315">
    <genome version="2">
      <lrf orientation="233" range="53" threshold="48" />
      <horizontal>
        <sin>
          <add>
            <mul>
              <time />
              <pi />
            </mul>
            <mul>
              <const value="0.44872444603711115" />
              <const value="1.1974470383181384" />
            </mul>
          </add>
        </sin>
      </horizontal>
      <vertical>
        <adf />
      </vertical>
    </genome>
  </entry>
  <entry stage="1" rank="5" fitness="47.394970291719446" generation="37" index="128" scene="plain" terrain="smooth" map_seed="1" trial_seeds="3866046980601039447">
    <genome version="2">
      <lrf orientation="124" range="168" threshold="103" />
      <horizontal>
        <cos>
          <time />
        </cos>
      </horizontal>
      <vertical>
        <sub>
          <sin>
            <mul>
              <adf />
              <time />
            </mul>
          </sin>
          <sub>
            <mul>
              <adf />
              <segment_id />
            </mul>
            <sub>
              <adf />
              <const value="1.4163994241214555" />
            </sub>
          </sub>
        </sub>
      </vertical>
    </genome>
  </entry>
  <entry stage="1" rank="6" fitness="46.37361924591991" generation="32" index="85" scene="plain" terrain="smooth" map_seed="1" trial_seeds="9176673035487689894">
    <genome version="2">
      <lrf orientation="161" range="40" threshold="40" />
      <horizontal>
        <sin>
          <sub>
            <sub>
              <const value="0.9055898217543668" />
              <sin>
                <sub>
                  <time />
                  <pi />
                </sub>
              </sin>
            </sub>
            <sin>
              <segment_id />
            </sin>
          </sub>
        </sin>
      </horizontal>
      <vertical>
        <div>
          <sub>
            <sub>
              <adf />
              <segment_id />
            </sub>
            <add>
              <mul>
                <adf />
                <time />
              </mul>
              <pi />
            </add>
          </sub>
          <sub>
            <mul>
              <const value="1.0369233534710594" />
              <sin>
                <sin>
                  <time />
                </sin>
              </sin>
            </mul>
            <sub>
              <pi />
              <const value="1.3406584567007367" />
            </sub>
          </sub>
        </div>
      </vertical>
    </genome>
  </entry>
  <entry stage="1" rank="7" fitness="45.387725374096995" generation="9" index="103" scene="plain" terrain="smooth" map_seed="1" trial_seeds="1103302647315927941">
    <genome version="2">
      <lrf orientation="159" range="48" threshold="192" />
      <horizontal>
        <mul>
          <mul>
            <div>
              <add>
                <sin>
                  <const value="1.9298553318265697" />
                </sin>
                <add>
                  <segment_id />
                  <segment_id />
                </add>
              </add>
              <sub>
                <sub>
                  <pi />
                  <const value="0.8016678614465318" />
                </sub>
                <cos>
                  <const value="1.918721153384039" />
                </cos>
              </sub>
            </div>
            <sub>
              <pi />
              <div>
                <time />
                <segment_id />
              </div>
            </sub>
          </mul>
          <add>
            <mul>
              <add>
                <div>
                  <add>
                    <pi />
                    <const value="1.4622923215076802" />
                  </add>
                  <add>
                    <time />
                    <time />
                  </add>
                </div>
                <sin>
                  <time />
                </sin>
              </add>
              <sin>
                <add>
                  <pi />
                  <pi />
                </add>
              </sin>
            </mul>
            <add>
              <sin>
                <sin>
                  <segment_id />
                </sin>
              </sin>
              <div>
                <sub>
                  <const value="0.9055898217543668" />
                  <const value="0.21124912169853505" />
                </sub>
                <cos>
                  <time />
                </cos>
              </div>
            </add>
          </add>
        </mul>
      </horizontal>
      <vertical>
        <sub>
          <sin>
            <mul>
              <time />
              <const value="0.7055774362721701" />
            </mul>
          </sin>
          <div>
            <add>
              <adf />
              <pi />
            </add>
            <sub>
              <adf />
              <time />
            </sub>
          </div>
        </sub>
      </vertical>
    </genome>
  </entry>
  <entry stage="1" rank="8" fitness="45.26528797103077" generation="37" index="62" scene="plain" terrain="smooth" map_seed="1" trial_seeds="3866046980601039447">
    <genome version="2">
      <lrf orientation="124" range="168" threshold="103" />
      <horizontal>
        <sin>
          <sin>
            <add>
              <sin>
                <segment_id />
              </sin>
              <add>
                <time />
                <segment_id />
              </add>
            </add>
          </sin>
        </sin>
      </horizontal>
      <vertical>
        <div>
          <mul>
            <time />
            <const value="1.0369233534710594" />
          </mul>
          <sub>
            <div>
              <const value="1.4163994241214555" />
              <mul>
                <const value="1.423178796043373" />
                <time />
              </mul>
            </div>
            <sin>
              <adf />
            </sin>
          </sub>
        </div>
      </vertical>
    </genome>
  </entry>
  <entry stage="1" rank="9" fitness="44.64215811032162" generation="39" index="64" scene="plain" terrain="smooth" map_seed="1" trial_seeds="14896380512197909274">
    <genome version="2">
      <lrf orientation="223" range="208" threshold="164" />
      <horizontal>
        <sub>
          <sin>
            <add>
              <div>
                <add>
                  <cos>
                    <segment_id />
                  </cos>
                  <add>
                    <add>
                      <pi />
                      <pi />
                    </add>
                    <sin>
                      <time />
                    </sin>
                  </add>
                </add>
                <time />
              </div>
              <add>
                <cos>
                  <time />
                </cos>
                <segment_id />
              </add>
            </add>
          </sin>
          <add>
            <sin>
              <add>
                <pi />
                <time />
              </add>
            </sin>
            <sin>
              <segment_id />
            </sin>
          </add>
        </sub>
      </horizontal>
      <vertical>
        <sub>
          <const value="0.1912165094678706" />
          <adf />
        </sub>
      </vertical>
    </genome>
  </entry>
</hall_of_fame>
