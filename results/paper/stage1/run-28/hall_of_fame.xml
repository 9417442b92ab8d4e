<?xml version="1.0" encoding="UTF-8"?>
<hall_of_fame version="1" size="10" aggregate="mean">
  <entry stage="1" rank="0" fitness="54.14577748969062" generation="5" index="94" scene="plain" terrain="smooth" map_seed="1" trial_seeds="13014817482453157078">
    <genome version="2">
      <lrf orientation="3" range="216" threshold="190" />
      <horizontal>
        <cos>
          <add>
            <time />
            <segment_id />
          </add>
        </cos>
      </horizontal>
      <vertical>
        <mul>
          <sin>
            <sin>
              <sub>
                <segment_id />
                <const value="0.3991716983041975" />
              </sub>
            </sin>
          </sin>
          <sin>
            <add>
              <cos>
                <pi />
              </cos>
              <add>
                <const value="0.20513702391663124" />
                <segment_id />
              </add>
            </add>
          </sin>
        </mul>
      </vertical>
    </genome>
  </entry>
  <entry stage="1" rank="1" fitness="49.05176196326692" generation="29" index="0" scene="plain" terrain="smooth" map_seed="1" trial_seeds="10164301990602205101">
    <genome version="2">
      <lrf orientation="247" range="253" threshold="130" />
      <horizontal>
        <sin>
          <sub>
            <mul>
              <cos>
                <const value="0.9579491319817655" />
              </cos>
              <sub>
                <mul>
                  <pi />
                  <add>
                    <time />
                    <segment_id />
                  </add>
                </mul>
                <segment_id />
              </sub>
            </mul>
            <sub>
              <const value="0.21093635957810508" />
              <segment_id />
            </sub>
          </sub>
        </sin>
      </horizontal>
      <vertical>
        <sub>
          <cos>
            <segment_id />
          </cos>
          <div>
            <cos>
              <segment_id />
            </cos>
            <mul>
              <const value="1.3624732976259573" />
              <segment_id />
            </mul>
          </div>
        </sub>
      </vertical>
    </genome>
  </entry>
  <entry stage="1" rank="2" fitness="48.89523416636288" generation="33" index="121" scene="plain" terrain="smooth" map_seed="1" trial_seeds="8827749842377223493">
    <genome version="2">
      <lrf orientation="132" range="179" threshold="58" />
      <horizontal>
        <mul>
          <sin>
            <add>
              <time />
              <segment_id />
            </add>
          </sin>
          <sub>
            <cos>
              <sub>
                <div>
                  <sub>
                    <const value="0.6391572317201786" />
                    <time />
                  </sub>
                  <const value="0.6618483700749587" />
                </div>
                <segment_id />
              </sub>
            </cos>
            <add>
              <sub>
                <const value="0.21093635957810508" />
                <segment_id />
              </sub>
              <cos>
                <const value="0.9579491319817655" />
              </cos>
            </add>
          </sub>
        </mul>
      </horizontal>
      <vertical>
        <div>
          <div>
            <sin>
              <mul>
                <const value="1.3624732976259573" />
                <segment_id />
              </mul>
            </sin>
            <mul>
              <const value="1.3624732976259573" />
              <segment_id />
            </mul>
          </div>
          <sub>
            <sub>
              <mul>
                <pi />
                <const value="0.3716048507151646" />
              </mul>
              <div>
                <sin>
                  <mul>
                    <const value="1.3624732976259573" />
                    <segment_id />
                  </mul>
                </sin>
                <mul>
                  <const value="1.3624732976259573" />
                  <segment_id />
                </mul>
              </div>
            </sub>
            <adf />
          </sub>
        </div>
      </vertical>
    </genome>
  </entry>
  <entry stage="1" rank="3" fitness="48.401264885355594" generation="33" index="0" scene="plain" terrain="smooth" map_seed="1" trial_seeds="8827749842377223493">
    <genome version="2">
      <lrf orientation="247" range="253" threshold="130" />
      <horizontal>
        <sin>
          <sub>
            <mul>
              <cos>
                <const value="0.9579491319817655" />
              </cos>
              <sub>
                <mul>
                  <pi />
                  <add>
                    <time />
                    <segment_id />
                  </add>
                </mul>
                <segment_id />
              </sub>
            </mul>
            <sub>
              <div>
                <pi />
                <pi />
              </div>
              <segment_id />
            </sub>
          </sub>
        </sin>
      </horizontal>
      <vertical>
        <sub>
          <cos>
            <segment_id />
          </cos>
          <div>
            <cos>
              <segment_id />
            </cos>
            <mul>
              <const value="1.3624732976259573" />
              <segment_id />
            </mul>
          </div>
        </sub>
      </vertical>
    </genome>
  </entry>
  <entry stage="1" rank="4" fitness="48.126957174814144" generation="18" index="1" scene="plain" terrain="smooth" map_seed="1" trial_seeds="196916944318913039">
    <genome version="2">
      <lrf orientation="122" range="242" threshold="166" />
      <horizontal>
        <div>
          <sin>
            <div>
              <segment_id />
              <add>
                <cos>
                  <pi />
                </cos>
                <cos>
                  <const value="0.9579491319817655" />
                </cos>
              </add>
            </div>
          </sin>
          <cos>
            <cos>
              <time />
            </cos>
          </cos>
        </div>
      </horizontal>
      <vertical>
        <sub>
          <cos>
            <adf />
          </cos>
          <sin>
            <pi />
          </sin>
        </sub>
      </vertical>
    </genome>
  </entry>
  <entry stage="1" rank="5" fitness="46.24958675040591" generation="8" index="19" scene="plain" terrain="smooth" map_seed="1" trial_seeds="9139533920103989127">
    <genome version="2">
      <lrf orientation="122" range="242" threshold="166" />
      <horizontal>
        <cos>
          <time />
        </cos>
      </horizontal>
      <vertical>
        <sub>
          <cos>
            <sub>
              <time />
              <mul>
                <adf />
                <segment_id />
              </mul>
            </sub>
          </cos>
          <mul>
            <sin>
              <pi />
            </sin>
            <time />
          </mul>
        </sub>
      </vertical>
    </genome>
  </entry>
  <entry stage="1" rank="6" fitness="45.86368320382652" generation="1" index="179" scene="plain" terrain="smooth" map_seed="1" trial_seeds="11470374055427473241">
    <genome version="2">
      <lrf orientation="120" range="147" threshold="119" />
      <horizontal>
        <mul>
          <sin>
            <pi />
          </sin>
          <mul>
            <segment_id />
            <segment_id />
          </mul>
        </mul>
      </horizontal>
      <vertical>
        <sin>
          <div>
            <adf />
            <sin>
              <time />
            </sin>
          </div>
        </sin>
      </vertical>
    </genome>
  </entry>
  <entry stage="1" rank="7" fitness="41.21529961972911" generation="11" index="7" scene="plain" terrain="smooth" map_seed="1" trial_seeds="5350198711382214945">
    <genome version="2">
      <lrf orientation="3" range="216" threshold="190" />
      <horizontal>
        <add>
          <div>
            <sub>
              <const value="0.07435162098342363" />
              <segment_id />
            </sub>
            <div>
              <const value="1.726709204572889" />
              <const value="1.5007986565136957" />
            </div>
          </div>
          <cos>
            <cos>
              <time />
            </cos>
          </cos>
        </add>
      </horizontal>
      <vertical>
        <mul>
          <sin>
            <sin>
              <sub>
                <segment_id />
                <const value="0.3991716983041975" />
              </sub>
            </sin>
          </sin>
          <adf />
        </mul>
      </vertical>
    </genome>
  </entry>
  <entry stage="1" rank="8" fitness="37.955457015487156" generation="9" index="59" scene="plain" terrain="smooth" map_seed="1" trial_seeds="8979610743241754472">
    <genome version="2">
      <lrf orientation="28" range="134" threshold="168" />
      <horizontal>
        <sin>
          <cos>
            <time />
          </cos>
        </sin>
      </horizontal>
      <vertical>
        <sin>
          <add>
            <segment_id />
            <adf />
          </add>
        </sin>
      </vertical>
    </genome>
  </entry>
  <entry stage="1" rank="9" fitness="37.571793774442845" generation="6" index="14" scene="plain" terrain="smooth" map_seed="1" trial_seeds="812843781717789927">
    <genome version="2">
      <lrf orientation="122" range="242" threshold="166" />
      <horizontal>
        <div>
          <sin>
            <sub>
              <segment_id />
              <add>
                <const value="1.429237884177218" />
                <cos>
                  <sin>
                    <time />
                  </sin>
                </cos>
              </add>
            </sub>
          </sin>
          <sin>
            <const value="1.5948264016660756" />
          </sin>
        </div>
      </horizontal>
      <vertical>
        <sub>
          <cos>
            <sub>
              <time />
              <mul>
                <adf />
                <segment_id />
              </mul>
            </sub>
          </cos>
          <mul>
            <sin>
              <pi />
            </sin>
            <cos>
              <adf />
            </cos>
          </mul>
        </sub>
      </vertical>
    </genome>
  </entry>
</hall_of_fame>
