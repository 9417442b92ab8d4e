<?xml version="1.0" encoding="UTF-8"?>
<hall_of_fame version="1" size="10" aggregate="mean">
  <entry stage="2" rank="0" fitness="120" generation="20" index="2" scene="corridor" terrain="rough" map_seed="1760444621295632228" trial_seeds="18197605988353690759">
    <genome version="2">
      <lrf orientation="50" range="244" threshold="239" />
      <horizontal>
        <mul>
          <cos>
            <sub>
              <div>
                <div>
                  <mul>
                    <time />
                    <pi />
                  </mul>
                  <mul>
                    <time />
                    <time />
                  </mul>
                </div>
                <mul>
                  <time />
                  <time />
                </mul>
              </div>
              <add>
                <add>
                  <time />
                  <segment_id />
                </add>
                <div>
                  <pi />
                  <time />
                </div>
              </add>
            </sub>
          </cos>
          <mul>
            <time />
            <pi />
          </mul>
        </mul>
      </horizontal>
      <vertical>
        <mul>
          <adf />
          <sin>
            <cos>
              <cos>
                <time />
              </cos>
            </cos>
          </sin>
        </mul>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="1" fitness="120" generation="20" index="3" scene="corridor" terrain="rough" map_seed="1760444621295632228" trial_seeds="18197605988353690759">
    <genome version="2">
      <lrf orientation="50" range="244" threshold="23" />
      <horizontal>
        <mul>
          <cos>
            <sub>
              <div>
                <div>
                  <mul>
                    <time />
                    <pi />
                  </mul>
                  <mul>
                    <time />
                    <time />
                  </mul>
                </div>
                <mul>
                  <time />
                  <time />
                </mul>
              </div>
              <add>
                <add>
                  <time />
                  <segment_id />
                </add>
                <div>
                  <pi />
                  <time />
                </div>
              </add>
            </sub>
          </cos>
          <mul>
            <time />
            <pi />
          </mul>
        </mul>
      </horizontal>
      <vertical>
        <mul>
          <adf />
          <sin>
            <cos>
              <cos>
                <time />
              </cos>
            </cos>
          </sin>
        </mul>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="2" fitness="120" generation="20" index="21" scene="corridor" terrain="rough" map_seed="1760444621295632228" trial_seeds="18197605988353690759">
    <genome version="2">
      <lrf orientation="50" range="173" threshold="37" />
      <horizontal>
        <mul>
          <cos>
            <sub>
              <div>
                <div>
                  <mul>
                    <time />
                    <pi />
                  </mul>
                  <mul>
                    <time />
                    <time />
                  </mul>
                </div>
                <mul>
                  <time />
                  <time />
                </mul>
              </div>
              <add>
                <add>
                  <time />
                  <segment_id />
                </add>
                <div>
                  <pi />
                  <time />
                </div>
              </add>
            </sub>
          </cos>
          <mul>
            <time />
            <pi />
          </mul>
        </mul>
      </horizontal>
      <vertical>
        <mul>
          <adf />
          <sin>
            <cos>
              <cos>
                <time />
              </cos>
            </cos>
          </sin>
        </mul>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="3" fitness="120" generation="20" index="193" scene="corridor" terrain="rough" map_seed="1760444621295632228" trial_seeds="18197605988353690759">
    <genome version="2">
      <lrf orientation="50" range="173" threshold="178" />
      <horizontal>
        <mul>
          <cos>
            <sub>
              <div>
                <div>
                  <mul>
                    <time />
                    <pi />
                  </mul>
                  <mul>
                    <time />
                    <time />
                  </mul>
                </div>
                <mul>
                  <time />
                  <time />
                </mul>
              </div>
              <add>
                <add>
                  <time />
                  <segment_id />
                </add>
                <div>
                  <pi />
                  <time />
                </div>
              </add>
            </sub>
          </cos>
          <mul>
            <time />
            <pi />
          </mul>
        </mul>
      </horizontal>
      <vertical>
        <mul>
          <adf />
          <sin>
            <cos>
              <cos>
                <time />
              </cos>
            </cos>
          </sin>
        </mul>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="4" fitness="101.27132183589525" generation="20" index="8" scene="corridor" terrain="rough" map_seed="1760444621295632228" trial_seeds="18197605988353690759">
    <genome version="2">
      <lrf orientation="50" range="153" threshold="178" />
      <horizontal>
        <mul>
          <cos>
            <sub>
              <div>
                <cos>
                  <div>
                    <lrf />
                    <time />
                  </div>
                </cos>
                <mul>
                  <time />
                  <time />
                </mul>
              </div>
              <add>
                <add>
                  <time />
                  <segment_id />
                </add>
                <sin>
                  <const value="1.3248983591928156" />
                </sin>
              </add>
            </sub>
          </cos>
          <mul>
            <time />
            <pi />
          </mul>
        </mul>
      </horizontal>
      <vertical>
        <add>
          <sub>
            <add>
              <sin>
                <sub>
                  <adf />
                  <pi />
                </sub>
              </sin>
              <add>
                <cos>
                  <adf />
                </cos>
                <cos>
                  <lrf />
                </cos>
              </add>
            </add>
            <add>
              <div>
                <add>
                  <add>
                    <adf />
                    <pi />
                  </add>
                  <pi />
                </add>
                <sub>
                  <segment_id />
                  <const value="0.31863870585200194" />
                </sub>
              </div>
              <div>
                <mul>
                  <segment_id />
                  <time />
                </mul>
                <mul>
                  <adf />
                  <pi />
                </mul>
              </div>
            </add>
          </sub>
          <sub>
            <mul>
              <cos>
                <sub>
                  <adf />
                  <pi />
                </sub>
              </cos>
              <mul>
                <const value="0.31863870585200194" />
                <div>
                  <pi />
                  <adf />
                </div>
              </mul>
            </mul>
            <cos>
              <sub>
                <adf />
                <pi />
              </sub>
            </cos>
          </sub>
        </add>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="5" fitness="101.27132183589525" generation="20" index="65" scene="corridor" terrain="rough" map_seed="1760444621295632228" trial_seeds="18197605988353690759">
    <genome version="2">
      <lrf orientation="50" range="153" threshold="229" />
      <horizontal>
        <mul>
          <cos>
            <sub>
              <div>
                <cos>
                  <div>
                    <lrf />
                    <time />
                  </div>
                </cos>
                <mul>
                  <time />
                  <time />
                </mul>
              </div>
              <add>
                <add>
                  <time />
                  <segment_id />
                </add>
                <sin>
                  <const value="1.3248983591928156" />
                </sin>
              </add>
            </sub>
          </cos>
          <mul>
            <time />
            <pi />
          </mul>
        </mul>
      </horizontal>
      <vertical>
        <add>
          <sub>
            <add>
              <sin>
                <sub>
                  <adf />
                  <pi />
                </sub>
              </sin>
              <add>
                <cos>
                  <adf />
                </cos>
                <cos>
                  <lrf />
                </cos>
              </add>
            </add>
            <add>
              <div>
                <add>
                  <add>
                    <adf />
                    <pi />
                  </add>
                  <pi />
                </add>
                <sub>
                  <segment_id />
                  <const value="0.31863870585200194" />
                </sub>
              </div>
              <div>
                <mul>
                  <segment_id />
                  <time />
                </mul>
                <mul>
                  <adf />
                  <pi />
                </mul>
              </div>
            </add>
          </sub>
          <sub>
            <mul>
              <cos>
                <sub>
                  <adf />
                  <pi />
                </sub>
              </cos>
              <mul>
                <const value="0.31863870585200194" />
                <div>
                  <pi />
                  <adf />
                </div>
              </mul>
            </mul>
            <cos>
              <sub>
                <adf />
                <pi />
              </sub>
            </cos>
          </sub>
        </add>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="6" fitness="99.9242202838357" generation="18" index="144" scene="corridor" terrain="rough" map_seed="3707424504760200565" trial_seeds="910583605444505914">
    <genome version="2">
      <lrf orientation="50" range="173" threshold="178" />
      <horizontal>
        <mul>
          <cos>
            <sub>
              <div>
                <cos>
                  <div>
                    <pi />
                    <segment_id />
                  </div>
                </cos>
                <mul>
                  <time />
                  <time />
                </mul>
              </div>
              <add>
                <add>
                  <time />
                  <segment_id />
                </add>
                <sin>
                  <const value="1.3248983591928156" />
                </sin>
              </add>
            </sub>
          </cos>
          <mul>
            <time />
            <pi />
          </mul>
        </mul>
      </horizontal>
      <vertical>
        <add>
          <sub>
            <add>
              <sin>
                <sub>
                  <adf />
                  <pi />
                </sub>
              </sin>
              <add>
                <cos>
                  <adf />
                </cos>
                <cos>
                  <lrf />
                </cos>
              </add>
            </add>
            <add>
              <div>
                <add>
                  <add>
                    <adf />
                    <pi />
                  </add>
                  <pi />
                </add>
                <sub>
                  <segment_id />
                  <const value="0.31863870585200194" />
                </sub>
              </div>
              <div>
                <mul>
                  <segment_id />
                  <time />
                </mul>
                <mul>
                  <adf />
                  <pi />
                </mul>
              </div>
            </add>
          </sub>
          <sub>
            <mul>
              <cos>
                <sub>
                  <adf />
                  <pi />
                </sub>
              </cos>
              <mul>
                <cos>
                  <adf />
                </cos>
                <div>
                  <cos>
                    <pi />
                  </cos>
                  <mul>
                    <lrf />
                    <pi />
                  </mul>
                </div>
              </mul>
            </mul>
            <cos>
              <sub>
                <adf />
                <pi />
              </sub>
            </cos>
          </sub>
        </add>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="7" fitness="97.79470994416451" generation="18" index="53" scene="corridor" terrain="rough" map_seed="3707424504760200565" trial_seeds="910583605444505914">
    <genome version="2">
      <lrf orientation="50" range="173" threshold="35" />
      <horizontal>
        <mul>
          <cos>
            <sub>
              <div>
                <cos>
                  <div>
                    <pi />
                    <segment_id />
                  </div>
                </cos>
                <mul>
                  <time />
                  <time />
                </mul>
              </div>
              <add>
                <add>
                  <time />
                  <segment_id />
                </add>
                <sin>
                  <const value="1.3248983591928156" />
                </sin>
              </add>
            </sub>
          </cos>
          <mul>
            <time />
            <pi />
          </mul>
        </mul>
      </horizontal>
      <vertical>
        <add>
          <sub>
            <add>
              <sin>
                <sub>
                  <adf />
                  <pi />
                </sub>
              </sin>
              <add>
                <div>
                  <segment_id />
                  <adf />
                </div>
                <cos>
                  <lrf />
                </cos>
              </add>
            </add>
            <add>
              <div>
                <add>
                  <add>
                    <adf />
                    <pi />
                  </add>
                  <pi />
                </add>
                <sub>
                  <segment_id />
                  <const value="0.31863870585200194" />
                </sub>
              </div>
              <div>
                <mul>
                  <segment_id />
                  <time />
                </mul>
                <mul>
                  <adf />
                  <pi />
                </mul>
              </div>
            </add>
          </sub>
          <sub>
            <mul>
              <cos>
                <sub>
                  <adf />
                  <pi />
                </sub>
              </cos>
              <mul>
                <lrf />
                <pi />
              </mul>
            </mul>
            <cos>
              <sub>
                <adf />
                <pi />
              </sub>
            </cos>
          </sub>
        </add>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="8" fitness="92.9096910724979" generation="12" index="18" scene="corridor" terrain="rough" map_seed="979289311359001587" trial_seeds="2608316666170428309">
    <genome version="2">
      <lrf orientation="50" range="244" threshold="178" />
      <horizontal>
        <mul>
          <cos>
            <sub>
              <div>
                <cos>
                  <div>
                    <lrf />
                    <time />
                  </div>
                </cos>
                <mul>
                  <time />
                  <time />
                </mul>
              </div>
              <add>
                <add>
                  <time />
                  <segment_id />
                </add>
                <div>
                  <pi />
                  <time />
                </div>
              </add>
            </sub>
          </cos>
          <mul>
            <time />
            <pi />
          </mul>
        </mul>
      </horizontal>
      <vertical>
        <mul>
          <adf />
          <sin>
            <cos>
              <cos>
                <time />
              </cos>
            </cos>
          </sin>
        </mul>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="9" fitness="92.9096910724979" generation="12" index="150" scene="corridor" terrain="rough" map_seed="979289311359001587" trial_seeds="2608316666170428309">
    <genome version="2">
      <lrf orientation="50" range="244" threshold="186" />
      <horizontal>
        <mul>
          <cos>
            <sub>
              <div>
                <cos>
                  <div>
                    <lrf />
                    <time />
                  </div>
                </cos>
                <mul>
                  <time />
                  <time />
                </mul>
              </div>
              <add>
                <add>
                  <time />
                  <segment_id />
                </add>
                <div>
                  <pi />
                  <time />
                </div>
              </add>
            </sub>
          </cos>
          <mul>
            <time />
            <pi />
          </mul>
        </mul>
      </horizontal>
      <vertical>
        <mul>
          <adf />
          <sin>
            <cos>
              <cos>
                <time />
              </cos>
            </cos>
          </sin>
        </mul>
      </vertical>
    </genome>
  </entry>
</hall_of_fame>
