<?xml version="1.0" encoding="UTF-8"?>
<hall_of_fame version="1" size="10" aggregate="mean">
  <entry stage="2" rank="0" fitness="120" generation="41" index="87" scene="corridor" terrain="rough" map_seed="2054966742425137264" trial_seeds="3666345538382066521">
    <genome version="2">
      <lrf orientation="13" range="100" threshold="220" />
      <horizontal>
        <div>
          <mul>
            <add>
              <add>
                <mul>
                  <segment_id />
                  <lrf />
                </mul>
                <mul>
                  <segment_id />
                  <lrf />
                </mul>
              </add>
              <time />
            </add>
            <pi />
          </mul>
          <cos>
            <sub>
              <sub>
                <const value="1.6502897605311568" />
                <segment_id />
              </sub>
              <sub>
                <const value="1.5539239278663535" />
                <time />
              </sub>
            </sub>
          </cos>
        </div>
      </horizontal>
      <vertical>
        <add>
          <add>
            <mul>
              <pi />
              <segment_id />
            </mul>
            <cos>
              <adf />
            </cos>
          </add>
          <add>
            <segment_id />
            <add>
              <adf />
              <time />
            </add>
          </add>
        </add>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="1" fitness="110.37014033222414" generation="28" index="44" scene="corridor" terrain="rough" map_seed="3552385464734450587" trial_seeds="11397554488500731914">
    <genome version="2">
      <lrf orientation="13" range="100" threshold="220" />
      <horizontal>
        <div>
          <mul>
            <add>
              <mul>
                <time />
                <segment_id />
              </mul>
              <time />
            </add>
            <pi />
          </mul>
          <cos>
            <sub>
              <sub>
                <const value="1.6502897605311568" />
                <segment_id />
              </sub>
              <sub>
                <const value="1.5539239278663535" />
                <time />
              </sub>
            </sub>
          </cos>
        </div>
      </horizontal>
      <vertical>
        <add>
          <cos>
            <lrf />
          </cos>
          <add>
            <segment_id />
            <add>
              <adf />
              <time />
            </add>
          </add>
        </add>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="2" fitness="105.37786062725357" generation="36" index="98" scene="corridor" terrain="rough" map_seed="8082849948682596763" trial_seeds="11753857013370449488">
    <genome version="2">
      <lrf orientation="13" range="100" threshold="220" />
      <horizontal>
        <div>
          <mul>
            <add>
              <add>
                <mul>
                  <sin>
                    <cos>
                      <pi />
                    </cos>
                  </sin>
                  <segment_id />
                </mul>
                <mul>
                  <segment_id />
                  <lrf />
                </mul>
              </add>
              <time />
            </add>
            <pi />
          </mul>
          <cos>
            <sub>
              <sub>
                <const value="1.6502897605311568" />
                <segment_id />
              </sub>
              <sub>
                <const value="1.5539239278663535" />
                <time />
              </sub>
            </sub>
          </cos>
        </div>
      </horizontal>
      <vertical>
        <add>
          <add>
            <mul>
              <pi />
              <segment_id />
            </mul>
            <cos>
              <adf />
            </cos>
          </add>
          <add>
            <segment_id />
            <add>
              <adf />
              <adf />
            </add>
          </add>
        </add>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="3" fitness="101.80348328803986" generation="38" index="116" scene="corridor" terrain="rough" map_seed="7633443272709600706" trial_seeds="6284010191146836301">
    <genome version="2">
      <lrf orientation="13" range="76" threshold="220" />
      <horizontal>
        <div>
          <mul>
            <add>
              <add>
                <mul>
                  <sin>
                    <sub>
                      <const value="1.5539239278663535" />
                      <time />
                    </sub>
                  </sin>
                  <segment_id />
                </mul>
                <mul>
                  <segment_id />
                  <lrf />
                </mul>
              </add>
              <time />
            </add>
            <pi />
          </mul>
          <cos>
            <sub>
              <sub>
                <const value="1.6502897605311568" />
                <segment_id />
              </sub>
              <sub>
                <const value="1.5539239278663535" />
                <time />
              </sub>
            </sub>
          </cos>
        </div>
      </horizontal>
      <vertical>
        <add>
          <cos>
            <lrf />
          </cos>
          <add>
            <segment_id />
            <add>
              <adf />
              <time />
            </add>
          </add>
        </add>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="4" fitness="96.69964225087296" generation="40" index="196" scene="corridor" terrain="rough" map_seed="7521422350412506100" trial_seeds="11868146987447565929">
    <genome version="2">
      <lrf orientation="13" range="76" threshold="171" />
      <horizontal>
        <div>
          <mul>
            <add>
              <mul>
                <cos>
                  <mul>
                    <mul>
                      <div>
                        <pi />
                        <pi />
                      </div>
                      <mul>
                        <div>
                          <div>
                            <segment_id />
                            <pi />
                          </div>
                          <cos>
                            <time />
                          </cos>
                        </div>
                        <add>
                          <cos>
                            <pi />
                          </cos>
                          <mul>
                            <segment_id />
                            <lrf />
                          </mul>
                        </add>
                      </mul>
                    </mul>
                    <cos>
                      <sub>
                        <const value="1.6502897605311568" />
                        <segment_id />
                      </sub>
                    </cos>
                  </mul>
                </cos>
                <segment_id />
              </mul>
              <time />
            </add>
            <pi />
          </mul>
          <cos>
            <sub>
              <sub>
                <const value="1.6502897605311568" />
                <segment_id />
              </sub>
              <sub>
                <const value="1.5539239278663535" />
                <time />
              </sub>
            </sub>
          </cos>
        </div>
      </horizontal>
      <vertical>
        <div>
          <adf />
          <div>
            <const value="1.6405647463711612" />
            <segment_id />
          </div>
        </div>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="5" fitness="87.26574844891567" generation="38" index="101" scene="corridor" terrain="rough" map_seed="7633443272709600706" trial_seeds="6284010191146836301">
    <genome version="2">
      <lrf orientation="13" range="251" threshold="220" />
      <horizontal>
        <div>
          <mul>
            <add>
              <sin>
                <time />
              </sin>
              <time />
            </add>
            <pi />
          </mul>
          <cos>
            <sub>
              <sub>
                <const value="1.6502897605311568" />
                <segment_id />
              </sub>
              <sub>
                <const value="1.5539239278663535" />
                <time />
              </sub>
            </sub>
          </cos>
        </div>
      </horizontal>
      <vertical>
        <add>
          <cos>
            <lrf />
          </cos>
          <add>
            <adf />
            <adf />
          </add>
        </add>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="6" fitness="87.16867084830687" generation="39" index="79" scene="corridor" terrain="rough" map_seed="5590097599589189375" trial_seeds="10244260033114956956">
    <genome version="2">
      <lrf orientation="13" range="100" threshold="171" />
      <horizontal>
        <div>
          <mul>
            <add>
              <add>
                <mul>
                  <sin>
                    <cos>
                      <sub>
                        <sub>
                          <const value="1.6502897605311568" />
                          <segment_id />
                        </sub>
                        <sub>
                          <const value="1.5539239278663535" />
                          <time />
                        </sub>
                      </sub>
                    </cos>
                  </sin>
                  <segment_id />
                </mul>
                <mul>
                  <segment_id />
                  <cos>
                    <div>
                      <pi />
                      <pi />
                    </div>
                  </cos>
                </mul>
              </add>
              <time />
            </add>
            <pi />
          </mul>
          <cos>
            <sub>
              <sub>
                <const value="1.6502897605311568" />
                <segment_id />
              </sub>
              <sub>
                <const value="1.5539239278663535" />
                <time />
              </sub>
            </sub>
          </cos>
        </div>
      </horizontal>
      <vertical>
        <add>
          <div>
            <mul>
              <mul>
                <cos>
                  <sub>
                    <lrf />
                    <div>
                      <const value="1.886180038385375" />
                      <const value="0.8058466214181104" />
                    </div>
                  </sub>
                </cos>
                <mul>
                  <time />
                  <time />
                </mul>
              </mul>
              <adf />
            </mul>
            <sub>
              <add>
                <pi />
                <const value="0.2602203262987801" />
              </add>
              <lrf />
            </sub>
          </div>
          <add>
            <segment_id />
            <add>
              <adf />
              <time />
            </add>
          </add>
        </add>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="7" fitness="86.04971426535465" generation="38" index="197" scene="corridor" terrain="rough" map_seed="7633443272709600706" trial_seeds="6284010191146836301">
    <genome version="2">
      <lrf orientation="13" range="100" threshold="69" />
      <horizontal>
        <div>
          <mul>
            <add>
              <add>
                <mul>
                  <segment_id />
                  <lrf />
                </mul>
                <mul>
                  <segment_id />
                  <lrf />
                </mul>
              </add>
              <time />
            </add>
            <pi />
          </mul>
          <cos>
            <sub>
              <sub>
                <const value="1.6502897605311568" />
                <segment_id />
              </sub>
              <sub>
                <const value="1.5539239278663535" />
                <time />
              </sub>
            </sub>
          </cos>
        </div>
      </horizontal>
      <vertical>
        <add>
          <add>
            <mul>
              <pi />
              <segment_id />
            </mul>
            <cos>
              <adf />
            </cos>
          </add>
          <add>
            <segment_id />
            <add>
              <adf />
              <adf />
            </add>
          </add>
        </add>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="8" fitness="85.05311831288105" generation="39" index="23" scene="corridor" terrain="rough" map_seed="5590097599589189375" trial_seeds="10244260033114956956">
    <genome version="2">
      <lrf orientation="13" range="100" threshold="28" />
      <horizontal>
        <div>
          <mul>
            <add>
              <add>
                <sub>
                  <sub>
                    <const value="1.6502897605311568" />
                    <segment_id />
                  </sub>
                  <cos>
                    <sub>
                      <sub>
                        <const value="1.6502897605311568" />
                        <segment_id />
                      </sub>
                      <sub>
                        <const value="1.5539239278663535" />
                        <time />
                      </sub>
                    </sub>
                  </cos>
                </sub>
                <mul>
                  <segment_id />
                  <lrf />
                </mul>
              </add>
              <time />
            </add>
            <pi />
          </mul>
          <cos>
            <sub>
              <sub>
                <const value="1.6502897605311568" />
                <segment_id />
              </sub>
              <sub>
                <const value="1.5539239278663535" />
                <time />
              </sub>
            </sub>
          </cos>
        </div>
      </horizontal>
      <vertical>
        <add>
          <cos>
            <lrf />
          </cos>
          <add>
            <segment_id />
            <add>
              <adf />
              <time />
            </add>
          </add>
        </add>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="9" fitness="83.8409255317536" generation="33" index="114" scene="corridor" terrain="rough" map_seed="2508833309615567702" trial_seeds="12753118878731641431">
    <genome version="2">
      <lrf orientation="13" range="100" threshold="136" />
      <horizontal>
        <div>
          <mul>
            <add>
              <add>
                <mul>
                  <sin>
                    <mul>
                      <add>
                        <cos>
                          <cos>
                            <time />
                          </cos>
                        </cos>
                        <time />
                      </add>
                      <pi />
                    </mul>
                  </sin>
                  <segment_id />
                </mul>
                <mul>
                  <segment_id />
                  <lrf />
                </mul>
              </add>
              <time />
            </add>
            <pi />
          </mul>
          <cos>
            <sub>
              <sub>
                <const value="1.6502897605311568" />
                <segment_id />
              </sub>
              <sub>
                <const value="1.5539239278663535" />
                <time />
              </sub>
            </sub>
          </cos>
        </div>
      </horizontal>
      <vertical>
        <add>
          <cos>
            <lrf />
          </cos>
          <add>
            <segment_id />
            <add>
              <adf />
              <time />
            </add>
          </add>
        </add>
      </vertical>
    </genome>
  </entry>
</hall_of_fame>
