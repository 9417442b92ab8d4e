<?xml version="1.0" encoding="UTF-8"?>
<hall_of_fame version="1" size="10" aggregate="mean">
  <entry stage="1" rank="0" fitness="152.125400529896" generation="10" index="46" scene="plain" terrain="smooth" map_seed="1" trial_seeds="9734247535386758942">
    <genome version="2">
      <lrf orientation="12" range="16" threshold="218" />
      <horizontal>
        <mul>
          <mul>
            <time />
            <const value="1.4773333858456157" />
          </mul>
          <cos>
            <sub>
              <time />
              <segment_id />
            </sub>
          </cos>
        </mul>
      </horizontal>
      <vertical>
        <add>
          <const value="0.45693393383690983" />
          <adf />
        </add>
      </vertical>
    </genome>
  </entry>
  <entry stage="1" rank="1" fitness="86.40718865373154" generation="26" index="20" scene="plain" terrain="smooth" map_seed="1" trial_seeds="13743479100729855685">
    <genome version="2">
      <lrf orientation="36" range="28" threshold="105" />
      <horizontal>
        <cos>
          <sub>
            <segment_id />
            <sub>
              <time />
              <const value="1.6154319806467121" />
            </sub>
          </sub>
        </cos>
      </horizontal>
      <vertical>
        <div>
          <adf />
          <time />
        </div>
      </vertical>
    </genome>
  </entry>
  <entry stage="1" rank="2" fitness="85.31467084208167" generation="37" index="1" scene="plain" terrain="smooth" map_seed="1" trial_seeds="1375792130113784412">
    <genome version="2">
      <lrf orientation="36" range="28" threshold="105" />
      <horizontal>
        <cos>
          <mul>
            <add>
              <const value="1.4785240784675615" />
              <const value="1.5630150212263545" />
            </add>
            <sub>
              <sin>
                <cos>
                  <add>
                    <sub>
                      <cos>
                        <time />
                      </cos>
                      <segment_id />
                    </sub>
                    <sub>
                      <time />
                      <time />
                    </sub>
                  </add>
                </cos>
              </sin>
              <sub>
                <time />
                <const value="1.6154319806467121" />
              </sub>
            </sub>
          </mul>
        </cos>
      </horizontal>
      <vertical>
        <sub>
          <mul>
            <div>
              <pi />
              <pi />
            </div>
            <add>
              <cos>
                <cos>
                  <pi />
                </cos>
              </cos>
              <div>
                <adf />
                <time />
              </div>
            </add>
          </mul>
          <cos>
            <div>
              <pi />
              <pi />
            </div>
          </cos>
        </sub>
      </vertical>
    </genome>
  </entry>
  <entry stage="1" rank="3" fitness="85.31467084208167" generation="37" index="88" scene="plain" terrain="smooth" map_seed="1" trial_seeds="1375792130113784412">
    <genome version="2">
      <lrf orientation="36" range="28" threshold="105" />
      <horizontal>
        <cos>
          <mul>
            <add>
              <const value="1.4785240784675615" />
              <const value="1.5630150212263545" />
            </add>
            <sub>
              <sin>
                <cos>
                  <add>
                    <sub>
                      <cos>
                        <time />
                      </cos>
                      <segment_id />
                    </sub>
                    <sub>
                      <time />
                      <time />
                    </sub>
                  </add>
                </cos>
              </sin>
              <sub>
                <time />
                <const value="1.6154319806467121" />
              </sub>
            </sub>
          </mul>
        </cos>
      </horizontal>
      <vertical>
        <sub>
          <mul>
            <div>
              <pi />
              <pi />
            </div>
            <mul>
              <div>
                <pi />
                <pi />
              </div>
              <add>
                <cos>
                  <cos>
                    <pi />
                  </cos>
                </cos>
                <div>
                  <adf />
                  <time />
                </div>
              </add>
            </mul>
          </mul>
          <cos>
            <div>
              <pi />
              <pi />
            </div>
          </cos>
        </sub>
      </vertical>
    </genome>
  </entry>
  <entry stage="1" rank="4" fitness="76.25796392105876" generation="29" index="45" scene="plain" terrain="smooth" map_seed="1" trial_seeds="10540219206720135607">
    <genome version="2">
      <lrf orientation="36" range="28" threshold="105" />
      <horizontal>
        <cos>
          <mul>
            <add>
              <const value="1.4785240784675615" />
              <const value="1.5630150212263545" />
            </add>
            <sub>
              <sin>
                <cos>
                  <add>
                    <sub>
                      <cos>
                        <time />
                      </cos>
                      <segment_id />
                    </sub>
                    <sin>
                      <segment_id />
                    </sin>
                  </add>
                </cos>
              </sin>
              <sub>
                <time />
                <const value="1.6154319806467121" />
              </sub>
            </sub>
          </mul>
        </cos>
      </horizontal>
      <vertical>
        <sub>
          <mul>
            <div>
              <pi />
              <pi />
            </div>
            <add>
              <cos>
                <cos>
                  <pi />
                </cos>
              </cos>
              <div>
                <adf />
                <time />
              </div>
            </add>
          </mul>
          <cos>
            <div>
              <pi />
              <pi />
            </div>
          </cos>
        </sub>
      </vertical>
    </genome>
  </entry>
  <entry stage="1" rank="5" fitness="73.69496581394307" generation="30" index="77" scene="plain" terrain="smooth" map_seed="1" trial_seeds="7849123673811018755">
    <genome version="2">
      <lrf orientation="36" range="28" threshold="105" />
      <horizontal>
        <cos>
          <mul>
            <add>
              <const value="1.4785240784675615" />
              <const value="1.5630150212263545" />
            </add>
            <sub>
              <sin>
                <cos>
                  <add>
                    <sub>
                      <cos>
                        <time />
                      </cos>
                      <segment_id />
                    </sub>
                    <mul>
                      <const value="1.795442860041243" />
                      <const value="1.1742125008023665" />
                    </mul>
                  </add>
                </cos>
              </sin>
              <sub>
                <time />
                <const value="1.6154319806467121" />
              </sub>
            </sub>
          </mul>
        </cos>
      </horizontal>
      <vertical>
        <sub>
          <mul>
            <div>
              <pi />
              <pi />
            </div>
            <add>
              <cos>
                <cos>
                  <pi />
                </cos>
              </cos>
              <div>
                <adf />
                <time />
              </div>
            </add>
          </mul>
          <cos>
            <div>
              <pi />
              <pi />
            </div>
          </cos>
        </sub>
      </vertical>
    </genome>
  </entry>
  <entry stage="1" rank="6" fitness="69.27865993116151" generation="32" index="44" scene="plain" terrain="smooth" map_seed="1" trial_seeds="6929278156207049327">
    <genome version="2">
      <lrf orientation="36" range="28" threshold="105" />
      <horizontal>
        <cos>
          <mul>
            <add>
              <const value="1.4785240784675615" />
              <const value="1.5630150212263545" />
            </add>
            <sub>
              <sin>
                <cos>
                  <sub>
                    <cos>
                      <time />
                    </cos>
                    <segment_id />
                  </sub>
                </cos>
              </sin>
              <sub>
                <time />
                <const value="1.6154319806467121" />
              </sub>
            </sub>
          </mul>
        </cos>
      </horizontal>
      <vertical>
        <sub>
          <mul>
            <div>
              <pi />
              <pi />
            </div>
            <add>
              <cos>
                <cos>
                  <pi />
                </cos>
              </cos>
              <div>
                <adf />
                <time />
              </div>
            </add>
          </mul>
          <cos>
            <div>
              <pi />
              <pi />
            </div>
          </cos>
        </sub>
      </vertical>
    </genome>
  </entry>
  <entry stage="1" rank="7" fitness="68.74419364994995" generation="32" index="115" scene="plain" terrain="smooth" map_seed="1" trial_seeds="6929278156207049327">
    <genome version="2">
      <lrf orientation="58" range="67" threshold="173" />
      <horizontal>
        <cos>
          <mul>
            <add>
              <const value="1.4785240784675615" />
              <const value="1.5630150212263545" />
            </add>
            <sub>
              <sin>
                <cos>
                  <add>
                    <sub>
                      <cos>
                        <time />
                      </cos>
                      <segment_id />
                    </sub>
                    <sub>
                      <time />
                      <time />
                    </sub>
                  </add>
                </cos>
              </sin>
              <sub>
                <time />
                <const value="1.6154319806467121" />
              </sub>
            </sub>
          </mul>
        </cos>
      </horizontal>
      <vertical>
        <div>
          <adf />
          <time />
        </div>
      </vertical>
    </genome>
  </entry>
  <entry stage="1" rank="8" fitness="64.6676761382836" generation="12" index="199" scene="plain" terrain="smooth" map_seed="1" trial_seeds="9073038372051465352">
    <genome version="2">
      <lrf orientation="84" range="138" threshold="188" />
      <horizontal>
        <add>
          <mul>
            <sub>
              <sub>
                <time />
                <time />
              </sub>
              <sin>
                <time />
              </sin>
            </sub>
            <cos>
              <const value="0.27832710409161243" />
            </cos>
          </mul>
          <mul>
            <mul>
              <cos>
                <time />
              </cos>
              <sin>
                <segment_id />
              </sin>
            </mul>
            <sin>
              <mul>
                <const value="1.9974800221128903" />
                <mul>
                  <const value="1.795442860041243" />
                  <const value="1.1742125008023665" />
                </mul>
              </mul>
            </sin>
          </mul>
        </add>
      </horizontal>
      <vertical>
        <div>
          <cos>
            <time />
          </cos>
          <adf />
        </div>
      </vertical>
    </genome>
  </entry>
  <entry stage="1" rank="9" fitness="63.77809175511322" generation="34" index="98" scene="plain" terrain="smooth" map_seed="1" trial_seeds="7552737415125258394">
    <genome version="2">
      <lrf orientation="36" range="28" threshold="105" />
      <horizontal>
        <cos>
          <mul>
            <add>
              <const value="1.4785240784675615" />
              <const value="1.5630150212263545" />
            </add>
            <sub>
              <sin>
                <cos>
                  <add>
                    <sub>
                      <cos>
                        <time />
                      </cos>
                      <segment_id />
                    </sub>
                    <sub>
                      <time />
                      <time />
                    </sub>
                  </add>
                </cos>
              </sin>
              <sub>
                <time />
                <const value="1.6154319806467121" />
              </sub>
            </sub>
          </mul>
        </cos>
      </horizontal>
      <vertical>
        <sub>
          <mul>
            <div>
              <pi />
              <pi />
            </div>
            <add>
              <cos>
                <cos>
                  <pi />
                </cos>
              </cos>
              <div>
                <adf />
                <time />
              </div>
            </add>
          </mul>
          <cos>
            <div>
              <adf />
              <adf />
            </div>
          </cos>
        </sub>
      </vertical>
    </genome>
  </entry>
</hall_of_fame>
