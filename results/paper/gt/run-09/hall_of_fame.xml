<?xml version="1.0" encoding="UTF-8"?>
<hall_of_fame version="1" size="10" aggregate="mean">
  <entry stage="2" rank="0" fitness="120" generation="0" index="46" scene="corridor" terrain="smooth" map_seed="1" trial_seeds="6517985375237189248">
    <genome version="2">
      <lrf orientation="162" range="182" threshold="150" />
      <horizontal>
        <sub>
          <mul>
            <add>
              <add>
                <add>
                  <time />
                  <add>
                    <const value="1.2945939166713716" />
                    <cos>
                      <time />
                    </cos>
                  </add>
                </add>
                <sub>
                  <sin>
                    <time />
                  </sin>
                  <cos>
                    <div>
                      <const value="0.8411007903657961" />
                      <const value="0.3566657228727421" />
                    </div>
                  </cos>
                </sub>
              </add>
              <div>
                <cos>
                  <pi />
                </cos>
                <add>
                  <pi />
                  <time />
                </add>
              </div>
            </add>
            <sub>
              <div>
                <pi />
                <mul>
                  <pi />
                  <time />
                </mul>
              </div>
              <cos>
                <add>
                  <segment_id />
                  <time />
                </add>
              </cos>
            </sub>
          </mul>
          <mul>
            <lrf />
            <mul>
              <sub>
                <time />
                <time />
              </sub>
              <add>
                <mul>
                  <div>
                    <mul>
                      <segment_id />
                      <div>
                        <segment_id />
                        <sin>
                          <segment_id />
                        </sin>
                      </div>
                    </mul>
                    <mul>
                      <cos>
                        <const value="1.5864151112679046" />
                      </cos>
                      <sin>
                        <add>
                          <lrf />
                          <segment_id />
                        </add>
                      </sin>
                    </mul>
                  </div>
                  <mul>
                    <sin>
                      <const value="0.6132644579544275" />
                    </sin>
                    <sub>
                      <time />
                      <lrf />
                    </sub>
                  </mul>
                </mul>
                <div>
                  <sub>
                    <segment_id />
                    <add>
                      <lrf />
                      <segment_id />
                    </add>
                  </sub>
                  <sin>
                    <div>
                      <const value="1.0998616269753327" />
                      <const value="0.6088340571960884" />
                    </div>
                  </sin>
                </div>
              </add>
            </mul>
          </mul>
        </sub>
      </horizontal>
      <vertical>
        <add>
          <adf />
          <mul>
            <lrf />
            <div>
              <adf />
              <time />
            </div>
          </mul>
        </add>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="1" fitness="120" generation="0" index="48" scene="corridor" terrain="smooth" map_seed="1" trial_seeds="6517985375237189248">
    <genome version="2">
      <lrf orientation="56" range="51" threshold="249" />
      <horizontal>
        <add>
          <mul>
            <add>
              <add>
                <add>
                  <time />
                  <add>
                    <pi />
                    <time />
                  </add>
                </add>
                <add>
                  <sub>
                    <time />
                    <pi />
                  </sub>
                  <segment_id />
                </add>
              </add>
              <div>
                <add>
                  <segment_id />
                  <time />
                </add>
                <add>
                  <pi />
                  <time />
                </add>
              </div>
            </add>
            <sub>
              <div>
                <pi />
                <mul>
                  <pi />
                  <time />
                </mul>
              </div>
              <cos>
                <add>
                  <segment_id />
                  <time />
                </add>
              </cos>
            </sub>
          </mul>
          <mul>
            <lrf />
            <mul>
              <const value="0.2996027763594584" />
              <div>
                <mul>
                  <mul>
                    <div>
                      <const value="1.1185577557419752" />
                      <div>
                        <time />
                        <lrf />
                      </div>
                    </div>
                    <sub>
                      <add>
                        <const value="1.1854031920091195" />
                        <time />
                      </add>
                      <lrf />
                    </sub>
                  </mul>
                  <mul>
                    <sub>
                      <time />
                      <const value="1.9508970567471897" />
                    </sub>
                    <sub>
                      <time />
                      <const value="1.977849614150605" />
                    </sub>
                  </mul>
                </mul>
                <add>
                  <mul>
                    <lrf />
                    <add>
                      <time />
                      <lrf />
                    </add>
                  </mul>
                  <sin>
                    <sub>
                      <const value="0.6917758750516105" />
                      <segment_id />
                    </sub>
                  </sin>
                </add>
              </div>
            </mul>
          </mul>
        </add>
      </horizontal>
      <vertical>
        <sub>
          <add>
            <sub>
              <sub>
                <mul>
                  <const value="1.381080503489661" />
                  <segment_id />
                </mul>
                <mul>
                  <pi />
                  <pi />
                </mul>
              </sub>
              <add>
                <sin>
                  <const value="1.9214779572197362" />
                </sin>
                <adf />
              </add>
            </sub>
            <div>
              <const value="0.41301224198186515" />
              <segment_id />
            </div>
          </add>
          <mul>
            <lrf />
            <sub>
              <lrf />
              <div>
                <div>
                  <add>
                    <sub>
                      <adf />
                      <pi />
                    </sub>
                    <add>
                      <lrf />
                      <lrf />
                    </add>
                  </add>
                  <mul>
                    <cos>
                      <adf />
                    </cos>
                    <pi />
                  </mul>
                </div>
                <sub>
                  <adf />
                  <adf />
                </sub>
              </div>
            </sub>
          </mul>
        </sub>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="2" fitness="120" generation="0" index="52" scene="corridor" terrain="smooth" map_seed="1" trial_seeds="6517985375237189248">
    <genome version="2">
      <lrf orientation="112" range="42" threshold="138" />
      <horizontal>
        <sub>
          <mul>
            <add>
              <add>
                <add>
                  <time />
                  <add>
                    <const value="1.2945939166713716" />
                    <cos>
                      <time />
                    </cos>
                  </add>
                </add>
                <sub>
                  <sin>
                    <time />
                  </sin>
                  <cos>
                    <div>
                      <const value="0.8411007903657961" />
                      <const value="0.3566657228727421" />
                    </div>
                  </cos>
                </sub>
              </add>
              <div>
                <cos>
                  <pi />
                </cos>
                <add>
                  <pi />
                  <time />
                </add>
              </div>
            </add>
            <sub>
              <div>
                <pi />
                <mul>
                  <pi />
                  <time />
                </mul>
              </div>
              <cos>
                <add>
                  <segment_id />
                  <time />
                </add>
              </cos>
            </sub>
          </mul>
          <mul>
            <lrf />
            <add>
              <segment_id />
              <add>
                <mul>
                  <sub>
                    <mul>
                      <segment_id />
                      <sub>
                        <pi />
                        <sin>
                          <const value="0.3117996333224007" />
                        </sin>
                      </sub>
                    </mul>
                    <mul>
                      <cos>
                        <segment_id />
                      </cos>
                      <sin>
                        <sub>
                          <lrf />
                          <time />
                        </sub>
                      </sin>
                    </mul>
                  </sub>
                  <sub>
                    <sin>
                      <time />
                    </sin>
                    <sub>
                      <const value="0.3328965171714602" />
                      <lrf />
                    </sub>
                  </sub>
                </mul>
                <div>
                  <add>
                    <const value="0.21951419985575749" />
                    <sub>
                      <lrf />
                      <pi />
                    </sub>
                  </add>
                  <sin>
                    <sub>
                      <const value="1.446004106981125" />
                      <pi />
                    </sub>
                  </sin>
                </div>
              </add>
            </add>
          </mul>
        </sub>
      </horizontal>
      <vertical>
        <sub>
          <adf />
          <mul>
            <lrf />
            <add>
              <sin>
                <pi />
              </sin>
              <lrf />
            </add>
          </mul>
        </sub>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="3" fitness="120" generation="0" index="59" scene="corridor" terrain="smooth" map_seed="1" trial_seeds="6517985375237189248">
    <genome version="2">
      <lrf orientation="35" range="231" threshold="220" />
      <horizontal>
        <add>
          <div>
            <mul>
              <pi />
              <time />
            </mul>
            <cos>
              <add>
                <segment_id />
                <time />
              </add>
            </cos>
          </div>
          <mul>
            <lrf />
            <mul>
              <lrf />
              <mul>
                <div>
                  <segment_id />
                  <pi />
                </div>
                <sin>
                  <sub>
                    <pi />
                    <pi />
                  </sub>
                </sin>
              </mul>
            </mul>
          </mul>
        </add>
      </horizontal>
      <vertical>
        <sub>
          <sub>
            <sub>
              <sin>
                <const value="1.140512820091212" />
              </sin>
              <add>
                <segment_id />
                <adf />
              </add>
            </sub>
            <add>
              <segment_id />
              <segment_id />
            </add>
          </sub>
          <mul>
            <lrf />
            <add>
              <mul>
                <segment_id />
                <adf />
              </mul>
              <mul>
                <mul>
                  <cos>
                    <segment_id />
                  </cos>
                  <div>
                    <time />
                    <lrf />
                  </div>
                </mul>
                <div>
                  <pi />
                  <lrf />
                </div>
              </mul>
            </add>
          </mul>
        </sub>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="4" fitness="120" generation="0" index="66" scene="corridor" terrain="smooth" map_seed="1" trial_seeds="6517985375237189248">
    <genome version="2">
      <lrf orientation="91" range="104" threshold="5" />
      <horizontal>
        <add>
          <mul>
            <add>
              <add>
                <add>
                  <time />
                  <add>
                    <pi />
                    <time />
                  </add>
                </add>
                <add>
                  <sub>
                    <time />
                    <pi />
                  </sub>
                  <segment_id />
                </add>
              </add>
              <div>
                <add>
                  <segment_id />
                  <time />
                </add>
                <add>
                  <pi />
                  <time />
                </add>
              </div>
            </add>
            <sub>
              <div>
                <pi />
                <mul>
                  <pi />
                  <time />
                </mul>
              </div>
              <cos>
                <add>
                  <segment_id />
                  <time />
                </add>
              </cos>
            </sub>
          </mul>
          <mul>
            <lrf />
            <div>
              <add>
                <lrf />
                <pi />
              </add>
              <div>
                <sub>
                  <mul>
                    <div>
                      <lrf />
                      <mul>
                        <segment_id />
                        <segment_id />
                      </mul>
                    </div>
                    <sub>
                      <add>
                        <segment_id />
                        <lrf />
                      </add>
                      <pi />
                    </sub>
                  </mul>
                  <sub>
                    <div>
                      <const value="0.5443775931272172" />
                      <pi />
                    </div>
                    <div>
                      <time />
                      <const value="0.5070014629175352" />
                    </div>
                  </sub>
                </sub>
                <mul>
                  <mul>
                    <const value="0.4331731502756144" />
                    <sub>
                      <time />
                      <pi />
                    </sub>
                  </mul>
                  <sin>
                    <mul>
                      <time />
                      <const value="1.5864942272522229" />
                    </mul>
                  </sin>
                </mul>
              </div>
            </div>
          </mul>
        </add>
      </horizontal>
      <vertical>
        <add>
          <add>
            <sub>
              <sub>
                <mul>
                  <const value="1.381080503489661" />
                  <segment_id />
                </mul>
                <mul>
                  <pi />
                  <pi />
                </mul>
              </sub>
              <add>
                <sin>
                  <const value="1.9214779572197362" />
                </sin>
                <adf />
              </add>
            </sub>
            <div>
              <const value="0.41301224198186515" />
              <segment_id />
            </div>
          </add>
          <mul>
            <lrf />
            <div>
              <time />
              <mul>
                <div>
                  <div>
                    <div>
                      <segment_id />
                      <lrf />
                    </div>
                    <add>
                      <const value="0.413490143018886" />
                      <segment_id />
                    </add>
                  </div>
                  <mul>
                    <cos>
                      <adf />
                    </cos>
                    <pi />
                  </mul>
                </div>
                <sub>
                  <segment_id />
                  <adf />
                </sub>
              </mul>
            </div>
          </mul>
        </add>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="5" fitness="120" generation="0" index="71" scene="corridor" terrain="smooth" map_seed="1" trial_seeds="6517985375237189248">
    <genome version="2">
      <lrf orientation="117" range="4" threshold="64" />
      <horizontal>
        <sub>
          <div>
            <mul>
              <pi />
              <time />
            </mul>
            <cos>
              <add>
                <segment_id />
                <time />
              </add>
            </cos>
          </div>
          <mul>
            <lrf />
            <mul>
              <pi />
              <add>
                <sub>
                  <lrf />
                  <pi />
                </sub>
                <sin>
                  <sub>
                    <time />
                    <const value="0.30112633772763586" />
                  </sub>
                </sin>
              </add>
            </mul>
          </mul>
        </sub>
      </horizontal>
      <vertical>
        <add>
          <sub>
            <sub>
              <sin>
                <const value="1.140512820091212" />
              </sin>
              <add>
                <segment_id />
                <adf />
              </add>
            </sub>
            <add>
              <segment_id />
              <segment_id />
            </add>
          </sub>
          <mul>
            <lrf />
            <add>
              <time />
              <mul>
                <add>
                  <cos>
                    <lrf />
                  </cos>
                  <mul>
                    <adf />
                    <lrf />
                  </mul>
                </add>
                <sub>
                  <pi />
                  <adf />
                </sub>
              </mul>
            </add>
          </mul>
        </add>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="6" fitness="120" generation="0" index="113" scene="corridor" terrain="smooth" map_seed="1" trial_seeds="6517985375237189248">
    <genome version="2">
      <lrf orientation="198" range="189" threshold="31" />
      <horizontal>
        <sub>
          <div>
            <mul>
              <pi />
              <time />
            </mul>
            <cos>
              <add>
                <segment_id />
                <time />
              </add>
            </cos>
          </div>
          <mul>
            <lrf />
            <sub>
              <sub>
                <segment_id />
                <pi />
              </sub>
              <mul>
                <add>
                  <const value="0.2615127067359899" />
                  <const value="0.5417944005225754" />
                </add>
                <sin>
                  <sub>
                    <lrf />
                    <segment_id />
                  </sub>
                </sin>
              </mul>
            </sub>
          </mul>
        </sub>
      </horizontal>
      <vertical>
        <sub>
          <sub>
            <sub>
              <sin>
                <const value="1.140512820091212" />
              </sin>
              <add>
                <segment_id />
                <adf />
              </add>
            </sub>
            <add>
              <segment_id />
              <segment_id />
            </add>
          </sub>
          <mul>
            <lrf />
            <div>
              <adf />
              <mul>
                <add>
                  <cos>
                    <time />
                  </cos>
                  <mul>
                    <pi />
                    <pi />
                  </mul>
                </add>
                <sub>
                  <adf />
                  <time />
                </sub>
              </mul>
            </div>
          </mul>
        </sub>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="7" fitness="120" generation="0" index="138" scene="corridor" terrain="smooth" map_seed="1" trial_seeds="6517985375237189248">
    <genome version="2">
      <lrf orientation="165" range="224" threshold="174" />
      <horizontal>
        <sub>
          <mul>
            <add>
              <add>
                <add>
                  <time />
                  <add>
                    <pi />
                    <time />
                  </add>
                </add>
                <add>
                  <sub>
                    <time />
                    <pi />
                  </sub>
                  <segment_id />
                </add>
              </add>
              <div>
                <add>
                  <segment_id />
                  <time />
                </add>
                <add>
                  <pi />
                  <time />
                </add>
              </div>
            </add>
            <sub>
              <div>
                <pi />
                <mul>
                  <pi />
                  <time />
                </mul>
              </div>
              <cos>
                <add>
                  <segment_id />
                  <time />
                </add>
              </cos>
            </sub>
          </mul>
          <mul>
            <lrf />
            <add>
              <lrf />
              <div>
                <mul>
                  <div>
                    <div>
                      <segment_id />
                      <mul>
                        <time />
                        <const value="1.1925212416386288" />
                      </mul>
                    </div>
                    <sub>
                      <div>
                        <pi />
                        <segment_id />
                      </div>
                      <time />
                    </sub>
                  </div>
                  <mul>
                    <sub>
                      <time />
                      <const value="0.7700563546529069" />
                    </sub>
                    <div>
                      <lrf />
                      <const value="0.5228697403079592" />
                    </div>
                  </mul>
                </mul>
                <mul>
                  <add>
                    <segment_id />
                    <sub>
                      <lrf />
                      <pi />
                    </sub>
                  </add>
                  <sin>
                    <mul>
                      <lrf />
                      <lrf />
                    </mul>
                  </sin>
                </mul>
              </div>
            </add>
          </mul>
        </sub>
      </horizontal>
      <vertical>
        <sub>
          <add>
            <sub>
              <sub>
                <mul>
                  <const value="1.381080503489661" />
                  <segment_id />
                </mul>
                <mul>
                  <pi />
                  <pi />
                </mul>
              </sub>
              <add>
                <sin>
                  <const value="1.9214779572197362" />
                </sin>
                <adf />
              </add>
            </sub>
            <div>
              <const value="0.41301224198186515" />
              <segment_id />
            </div>
          </add>
          <mul>
            <lrf />
            <div>
              <time />
              <div>
                <add>
                  <add>
                    <div>
                      <segment_id />
                      <adf />
                    </div>
                    <add>
                      <adf />
                      <lrf />
                    </add>
                  </add>
                  <mul>
                    <cos>
                      <lrf />
                    </cos>
                    <segment_id />
                  </mul>
                </add>
                <sub>
                  <time />
                  <time />
                </sub>
              </div>
            </div>
          </mul>
        </sub>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="8" fitness="120" generation="0" index="144" scene="corridor" terrain="smooth" map_seed="1" trial_seeds="6517985375237189248">
    <genome version="2">
      <lrf orientation="136" range="115" threshold="238" />
      <horizontal>
        <sub>
          <mul>
            <add>
              <add>
                <add>
                  <time />
                  <add>
                    <pi />
                    <time />
                  </add>
                </add>
                <add>
                  <sub>
                    <time />
                    <pi />
                  </sub>
                  <segment_id />
                </add>
              </add>
              <div>
                <add>
                  <segment_id />
                  <time />
                </add>
                <add>
                  <pi />
                  <time />
                </add>
              </div>
            </add>
            <sub>
              <div>
                <pi />
                <mul>
                  <pi />
                  <time />
                </mul>
              </div>
              <cos>
                <add>
                  <segment_id />
                  <time />
                </add>
              </cos>
            </sub>
          </mul>
          <mul>
            <lrf />
            <mul>
              <mul>
                <const value="0.3566421541791873" />
                <segment_id />
              </mul>
              <add>
                <div>
                  <sub>
                    <mul>
                      <segment_id />
                      <sub>
                        <time />
                        <segment_id />
                      </sub>
                    </mul>
                    <mul>
                      <mul>
                        <const value="1.9069616410267" />
                        <lrf />
                      </mul>
                      <const value="1.2656231542892484" />
                    </mul>
                  </sub>
                  <mul>
                    <div>
                      <pi />
                      <const value="1.970824929970708" />
                    </div>
                    <div>
                      <const value="0.8080292160188856" />
                      <pi />
                    </div>
                  </mul>
                </div>
                <mul>
                  <sub>
                    <const value="1.1105575237096572" />
                    <div>
                      <time />
                      <lrf />
                    </div>
                  </sub>
                  <sin>
                    <mul>
                      <lrf />
                      <pi />
                    </mul>
                  </sin>
                </mul>
              </add>
            </mul>
          </mul>
        </sub>
      </horizontal>
      <vertical>
        <add>
          <add>
            <sub>
              <sub>
                <mul>
                  <const value="1.381080503489661" />
                  <segment_id />
                </mul>
                <mul>
                  <pi />
                  <pi />
                </mul>
              </sub>
              <add>
                <sin>
                  <const value="1.9214779572197362" />
                </sin>
                <adf />
              </add>
            </sub>
            <div>
              <const value="0.41301224198186515" />
              <segment_id />
            </div>
          </add>
          <mul>
            <lrf />
            <div>
              <segment_id />
              <mul>
                <div>
                  <add>
                    <sub>
                      <pi />
                      <lrf />
                    </sub>
                    <add>
                      <segment_id />
                      <adf />
                    </add>
                  </add>
                  <div>
                    <cos>
                      <lrf />
                    </cos>
                    <segment_id />
                  </div>
                </div>
                <add>
                  <time />
                  <time />
                </add>
              </mul>
            </div>
          </mul>
        </add>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="9" fitness="120" generation="0" index="198" scene="corridor" terrain="smooth" map_seed="1" trial_seeds="6517985375237189248">
    <genome version="2">
      <lrf orientation="237" range="41" threshold="90" />
      <horizontal>
        <add>
          <mul>
            <add>
              <add>
                <add>
                  <time />
                  <add>
                    <pi />
                    <time />
                  </add>
                </add>
                <add>
                  <sub>
                    <time />
                    <pi />
                  </sub>
                  <segment_id />
                </add>
              </add>
              <div>
                <add>
                  <segment_id />
                  <time />
                </add>
                <add>
                  <pi />
                  <time />
                </add>
              </div>
            </add>
            <sub>
              <div>
                <pi />
                <mul>
                  <pi />
                  <time />
                </mul>
              </div>
              <cos>
                <add>
                  <segment_id />
                  <time />
                </add>
              </cos>
            </sub>
          </mul>
          <mul>
            <lrf />
            <div>
              <segment_id />
              <add>
                <div>
                  <mul>
                    <div>
                      <const value="0.08774079258093614" />
                      <div>
                        <segment_id />
                        <lrf />
                      </div>
                    </div>
                    <div>
                      <div>
                        <pi />
                        <time />
                      </div>
                      <const value="0.24000942616469478" />
                    </div>
                  </mul>
                  <add>
                    <mul>
                      <const value="0.6039448484301151" />
                      <const value="0.6941304750404371" />
                    </mul>
                    <div>
                      <const value="0.5952730650350473" />
                      <segment_id />
                    </div>
                  </add>
                </div>
                <mul>
                  <sub>
                    <time />
                    <sub>
                      <segment_id />
                      <const value="0.8027998399167471" />
                    </sub>
                  </sub>
                  <sin>
                    <div>
                      <time />
                      <const value="1.8111249851459854" />
                    </div>
                  </sin>
                </mul>
              </add>
            </div>
          </mul>
        </add>
      </horizontal>
      <vertical>
        <add>
          <add>
            <sub>
              <sub>
                <mul>
                  <const value="1.381080503489661" />
                  <segment_id />
                </mul>
                <mul>
                  <pi />
                  <pi />
                </mul>
              </sub>
              <add>
                <sin>
                  <const value="1.9214779572197362" />
                </sin>
                <adf />
              </add>
            </sub>
            <div>
              <const value="0.41301224198186515" />
              <segment_id />
            </div>
          </add>
          <mul>
            <lrf />
            <sub>
              <sin>
                <pi />
              </sin>
              <div>
                <mul>
                  <div>
                    <div>
                      <pi />
                      <const value="1.616542375396683" />
                    </div>
                    <add>
                      <lrf />
                      <lrf />
                    </add>
                  </div>
                  <sub>
                    <cos>
                      <adf />
                    </cos>
                    <time />
                  </sub>
                </mul>
                <add>
                  <segment_id />
                  <lrf />
                </add>
              </div>
            </sub>
          </mul>
        </add>
      </vertical>
    </genome>
  </entry>
</hall_of_fame>
