<?xml version="1.0" encoding="UTF-8"?>
<hall_of_fame version="1" size="10" aggregate="mean">
  <entry stage="2" rank="0" fitness="120" generation="3" index="140" scene="corridor" terrain="rough" map_seed="2372872916582895268" trial_seeds="6092686247937664384">
    <genome version="2">
      <lrf orientation="244" range="69" threshold="241" />
      <horizontal>
        <sub>
          <div>
            <sub>
              <time />
              <pi />
            </sub>
            <add>
              <mul>
                <pi />
                <sub>
                  <time />
                  <time />
                </sub>
              </mul>
              <sin>
                <sin>
                  <add>
                    <time />
                    <segment_id />
                  </add>
                </sin>
              </sin>
            </add>
          </div>
          <sin>
            <mul>
              <sin>
                <sin>
                  <mul>
                    <sin>
                      <sin>
                        <const value="1.8941799392873973" />
                      </sin>
                    </sin>
                    <pi />
                  </mul>
                </sin>
              </sin>
              <pi />
            </mul>
          </sin>
        </sub>
      </horizontal>
      <vertical>
        <add>
          <sin>
            <cos>
              <mul>
                <time />
                <cos>
                  <adf />
                </cos>
              </mul>
            </cos>
          </sin>
          <sub>
            <pi />
            <mul>
              <mul>
                <pi />
                <time />
              </mul>
              <adf />
            </mul>
          </sub>
        </add>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="1" fitness="101.76082049826833" generation="1" index="1" scene="corridor" terrain="rough" map_seed="2461323070971026237" trial_seeds="14356653177369936579">
    <genome version="2">
      <lrf orientation="244" range="117" threshold="133" />
      <horizontal>
        <sub>
          <div>
            <sub>
              <cos>
                <sin>
                  <pi />
                </sin>
              </cos>
              <add>
                <div>
                  <pi />
                  <time />
                </div>
                <sub>
                  <time />
                  <time />
                </sub>
              </add>
            </sub>
            <add>
              <mul>
                <pi />
                <mul>
                  <const value="0.1300914512330409" />
                  <div>
                    <pi />
                    <time />
                  </div>
                </mul>
              </mul>
              <sin>
                <add>
                  <time />
                  <segment_id />
                </add>
              </sin>
            </add>
          </div>
          <sin>
            <mul>
              <sin>
                <div>
                  <pi />
                  <time />
                </div>
              </sin>
              <pi />
            </mul>
          </sin>
        </sub>
      </horizontal>
      <vertical>
        <sub>
          <mul>
            <pi />
            <adf />
          </mul>
          <mul>
            <mul>
              <pi />
              <adf />
            </mul>
            <const value="1.8727200614514812" />
          </mul>
        </sub>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="2" fitness="98.70142495058151" generation="0" index="0" scene="corridor" terrain="smooth" map_seed="1" trial_seeds="9368884748487329986">
    <genome version="2">
      <lrf orientation="244" range="117" threshold="133" />
      <horizontal>
        <sub>
          <div>
            <sub>
              <time />
              <pi />
            </sub>
            <add>
              <mul>
                <pi />
                <sub>
                  <time />
                  <time />
                </sub>
              </mul>
              <sin>
                <add>
                  <time />
                  <segment_id />
                </add>
              </sin>
            </add>
          </div>
          <sin>
            <mul>
              <sin>
                <div>
                  <pi />
                  <time />
                </div>
              </sin>
              <pi />
            </mul>
          </sin>
        </sub>
      </horizontal>
      <vertical>
        <add>
          <sin>
            <add>
              <time />
              <const value="1.6413578442987233" />
            </add>
          </sin>
          <sub>
            <pi />
            <mul>
              <const value="1.01191906137353" />
              <adf />
            </mul>
          </sub>
        </add>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="3" fitness="80.8879381904739" generation="1" index="107" scene="corridor" terrain="rough" map_seed="2461323070971026237" trial_seeds="14356653177369936579">
    <genome version="2">
      <lrf orientation="244" range="117" threshold="133" />
      <horizontal>
        <sub>
          <div>
            <sub>
              <time />
              <pi />
            </sub>
            <add>
              <mul>
                <pi />
                <sub>
                  <time />
                  <time />
                </sub>
              </mul>
              <sin>
                <sin>
                  <add>
                    <time />
                    <segment_id />
                  </add>
                </sin>
              </sin>
            </add>
          </div>
          <mul>
            <mul>
              <lrf />
              <time />
            </mul>
            <sin>
              <const value="0.8884314860130929" />
            </sin>
          </mul>
        </sub>
      </horizontal>
      <vertical>
        <add>
          <sin>
            <cos>
              <mul>
                <time />
                <cos>
                  <adf />
                </cos>
              </mul>
            </cos>
          </sin>
          <sub>
            <pi />
            <mul>
              <mul>
                <pi />
                <time />
              </mul>
              <adf />
            </mul>
          </sub>
        </add>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="4" fitness="73.51436030968657" generation="1" index="29" scene="corridor" terrain="rough" map_seed="2461323070971026237" trial_seeds="14356653177369936579">
    <genome version="2">
      <lrf orientation="193" range="91" threshold="193" />
      <horizontal>
        <sub>
          <sin>
            <mul>
              <div>
                <time />
                <time />
              </div>
              <div>
                <lrf />
                <pi />
              </div>
            </mul>
          </sin>
          <sin>
            <add>
              <add>
                <const value="1.4070172332800384" />
                <time />
              </add>
              <add>
                <const value="1.2998119005363271" />
                <segment_id />
              </add>
            </add>
          </sin>
        </sub>
      </horizontal>
      <vertical>
        <sin>
          <add>
            <div>
              <cos>
                <lrf />
              </cos>
              <add>
                <adf />
                <adf />
              </add>
            </div>
            <mul>
              <add>
                <lrf />
                <const value="1.4579049503960815" />
              </add>
              <div>
                <pi />
                <const value="1.3556253859546992" />
              </div>
            </mul>
          </add>
        </sin>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="5" fitness="65.95525693262441" generation="1" index="149" scene="corridor" terrain="rough" map_seed="2461323070971026237" trial_seeds="14356653177369936579">
    <genome version="2">
      <lrf orientation="244" range="117" threshold="133" />
      <horizontal>
        <sub>
          <div>
            <sub>
              <time />
              <pi />
            </sub>
            <add>
              <mul>
                <pi />
                <sub>
                  <time />
                  <time />
                </sub>
              </mul>
              <sin>
                <sin>
                  <add>
                    <time />
                    <segment_id />
                  </add>
                </sin>
              </sin>
            </add>
          </div>
          <sin>
            <mul>
              <sin>
                <sin>
                  <mul>
                    <sin>
                      <sin>
                        <const value="1.8941799392873973" />
                      </sin>
                    </sin>
                    <pi />
                  </mul>
                </sin>
              </sin>
              <pi />
            </mul>
          </sin>
        </sub>
      </horizontal>
      <vertical>
        <add>
          <sin>
            <cos>
              <mul>
                <time />
                <cos>
                  <adf />
                </cos>
              </mul>
            </cos>
          </sin>
          <sub>
            <pi />
            <mul>
              <mul>
                <pi />
                <time />
              </mul>
              <adf />
            </mul>
          </sub>
        </add>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="6" fitness="65.31740052048742" generation="3" index="160" scene="corridor" terrain="rough" map_seed="2372872916582895268" trial_seeds="6092686247937664384">
    <genome version="2">
      <lrf orientation="244" range="117" threshold="133" />
      <horizontal>
        <sub>
          <div>
            <sub>
              <cos>
                <sin>
                  <pi />
                </sin>
              </cos>
              <add>
                <div>
                  <pi />
                  <time />
                </div>
                <sub>
                  <time />
                  <time />
                </sub>
              </add>
            </sub>
            <add>
              <mul>
                <pi />
                <mul>
                  <const value="0.1300914512330409" />
                  <div>
                    <pi />
                    <time />
                  </div>
                </mul>
              </mul>
              <sin>
                <add>
                  <time />
                  <segment_id />
                </add>
              </sin>
            </add>
          </div>
          <sin>
            <mul>
              <sin>
                <div>
                  <pi />
                  <time />
                </div>
              </sin>
              <pi />
            </mul>
          </sin>
        </sub>
      </horizontal>
      <vertical>
        <add>
          <sin>
            <sin>
              <segment_id />
            </sin>
          </sin>
          <sub>
            <pi />
            <mul>
              <mul>
                <pi />
                <time />
              </mul>
              <adf />
            </mul>
          </sub>
        </add>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="7" fitness="63.87955260676713" generation="3" index="186" scene="corridor" terrain="rough" map_seed="2372872916582895268" trial_seeds="6092686247937664384">
    <genome version="2">
      <lrf orientation="244" range="132" threshold="151" />
      <horizontal>
        <sub>
          <div>
            <sub>
              <cos>
                <sin>
                  <pi />
                </sin>
              </cos>
              <add>
                <div>
                  <pi />
                  <time />
                </div>
                <sub>
                  <time />
                  <time />
                </sub>
              </add>
            </sub>
            <add>
              <mul>
                <pi />
                <mul>
                  <const value="0.1300914512330409" />
                  <div>
                    <pi />
                    <time />
                  </div>
                </mul>
              </mul>
              <sin>
                <add>
                  <time />
                  <segment_id />
                </add>
              </sin>
            </add>
          </div>
          <sin>
            <mul>
              <sin>
                <div>
                  <pi />
                  <time />
                </div>
              </sin>
              <pi />
            </mul>
          </sin>
        </sub>
      </horizontal>
      <vertical>
        <add>
          <sin>
            <mul>
              <sin>
                <mul>
                  <sub>
                    <const value="0.5281533995869916" />
                    <segment_id />
                  </sub>
                  <sin>
                    <lrf />
                  </sin>
                </mul>
              </sin>
              <const value="1.6413578442987233" />
            </mul>
          </sin>
          <sub>
            <pi />
            <mul>
              <mul>
                <pi />
                <time />
              </mul>
              <adf />
            </mul>
          </sub>
        </add>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="8" fitness="60.9648198131021" generation="3" index="38" scene="corridor" terrain="rough" map_seed="2372872916582895268" trial_seeds="6092686247937664384">
    <genome version="2">
      <lrf orientation="244" range="24" threshold="95" />
      <horizontal>
        <sub>
          <div>
            <sub>
              <cos>
                <sin>
                  <pi />
                </sin>
              </cos>
              <add>
                <div>
                  <pi />
                  <time />
                </div>
                <sub>
                  <time />
                  <time />
                </sub>
              </add>
            </sub>
            <add>
              <mul>
                <pi />
                <mul>
                  <const value="0.1300914512330409" />
                  <div>
                    <pi />
                    <time />
                  </div>
                </mul>
              </mul>
              <sin>
                <add>
                  <time />
                  <segment_id />
                </add>
              </sin>
            </add>
          </div>
          <sin>
            <mul>
              <sin>
                <div>
                  <pi />
                  <time />
                </div>
              </sin>
              <pi />
            </mul>
          </sin>
        </sub>
      </horizontal>
      <vertical>
        <add>
          <sin>
            <mul>
              <pi />
              <const value="1.6413578442987233" />
            </mul>
          </sin>
          <sub>
            <pi />
            <mul>
              <mul>
                <pi />
                <time />
              </mul>
              <adf />
            </mul>
          </sub>
        </add>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="9" fitness="60.9648198131021" generation="3" index="162" scene="corridor" terrain="rough" map_seed="2372872916582895268" trial_seeds="6092686247937664384">
    <genome version="2">
      <lrf orientation="244" range="105" threshold="112" />
      <horizontal>
        <sub>
          <div>
            <sub>
              <cos>
                <sin>
                  <pi />
                </sin>
              </cos>
              <add>
                <div>
                  <pi />
                  <time />
                </div>
                <sub>
                  <time />
                  <time />
                </sub>
              </add>
            </sub>
            <add>
              <mul>
                <pi />
                <mul>
                  <const value="0.1300914512330409" />
                  <div>
                    <pi />
                    <time />
                  </div>
                </mul>
              </mul>
              <sin>
                <add>
                  <time />
                  <segment_id />
                </add>
              </sin>
            </add>
          </div>
          <sin>
            <mul>
              <sin>
                <div>
                  <pi />
                  <time />
                </div>
              </sin>
              <pi />
            </mul>
          </sin>
        </sub>
      </horizontal>
      <vertical>
        <add>
          <sin>
            <mul>
              <pi />
              <const value="1.6413578442987233" />
            </mul>
          </sin>
          <sub>
            <pi />
            <mul>
              <mul>
                <pi />
                <time />
              </mul>
              <adf />
            </mul>
          </sub>
        </add>
      </vertical>
    </genome>
  </entry>
</hall_of_fame>
