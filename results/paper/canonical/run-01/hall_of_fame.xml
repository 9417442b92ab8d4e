<?xml version="1.0" encoding="UTF-8"?>
<hall_of_fame version="1" size="10" aggregate="mean">
  <entry stage="2" rank="0" fitness="120" generation="16" index="3" scene="corridor" terrain="rough" map_seed="7234236597876336419" trial_seeds="9392130323650031061">
    <genome version="2">
      <lrf orientation="150" range="145" threshold="82" />
      <horizontal>
        <sin>
          <cos>
            <sub>
              <segment_id />
              <time />
            </sub>
          </cos>
        </sin>
      </horizontal>
      <vertical>
        <adf />
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="1" fitness="76.9242287358791" generation="0" index="91" scene="corridor" terrain="smooth" map_seed="1" trial_seeds="6520411811128715280">
    <genome version="2">
      <lrf orientation="150" range="42" threshold="51" />
      <horizontal>
        <cos>
          <sub>
            <segment_id />
            <time />
          </sub>
        </cos>
      </horizontal>
      <vertical>
        <mul>
          <add>
            <const value="0.460349921364652" />
            <lrf />
          </add>
          <sub>
            <lrf />
            <adf />
          </sub>
        </mul>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="2" fitness="74.12605753316555" generation="15" index="3" scene="corridor" terrain="rough" map_seed="813242498611834592" trial_seeds="18342505312404450091">
    <genome version="2">
      <lrf orientation="167" range="179" threshold="55" />
      <horizontal>
        <mul>
          <div>
            <add>
              <cos>
                <sin>
                  <time />
                </sin>
              </cos>
              <lrf />
            </add>
            <cos>
              <cos>
                <mul>
                  <cos>
                    <time />
                  </cos>
                  <sub>
                    <const value="0.9808457620026494" />
                    <sub>
                      <segment_id />
                      <pi />
                    </sub>
                  </sub>
                </mul>
              </cos>
            </cos>
          </div>
          <sub>
            <div>
              <sin>
                <cos>
                  <const value="0.07321631060108857" />
                </cos>
              </sin>
              <sub>
                <add>
                  <pi />
                  <lrf />
                </add>
                <sub>
                  <pi />
                  <time />
                </sub>
              </sub>
            </div>
            <sin>
              <sub>
                <segment_id />
                <time />
              </sub>
            </sin>
          </sub>
        </mul>
      </horizontal>
      <vertical>
        <sin>
          <adf />
        </sin>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="3" fitness="61.36258029326124" generation="11" index="199" scene="corridor" terrain="rough" map_seed="4635042727351924795" trial_seeds="2144502688419166920">
    <genome version="2">
      <lrf orientation="150" range="179" threshold="14" />
      <horizontal>
        <cos>
          <sub>
            <segment_id />
            <time />
          </sub>
        </cos>
      </horizontal>
      <vertical>
        <mul>
          <add>
            <const value="0.460349921364652" />
            <lrf />
          </add>
          <div>
            <sub>
              <sub>
                <adf />
                <lrf />
              </sub>
              <sin>
                <const value="1.9822436071976584" />
              </sin>
            </sub>
            <mul>
              <time />
              <lrf />
            </mul>
          </div>
        </mul>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="4" fitness="60.00455457565916" generation="8" index="132" scene="corridor" terrain="rough" map_seed="7413560181072391222" trial_seeds="865564022344284472">
    <genome version="2">
      <lrf orientation="68" range="226" threshold="51" />
      <horizontal>
        <sub>
          <sin>
            <sub>
              <sub>
                <sub>
                  <lrf />
                  <lrf />
                </sub>
                <add>
                  <segment_id />
                  <time />
                </add>
              </sub>
              <sub>
                <sin>
                  <const value="1.8058725014164414" />
                </sin>
                <add>
                  <lrf />
                  <pi />
                </add>
              </sub>
            </sub>
          </sin>
          <sub>
            <sub>
              <cos>
                <time />
              </cos>
              <div>
                <add>
                  <pi />
                  <segment_id />
                </add>
                <sub>
                  <lrf />
                  <time />
                </sub>
              </div>
            </sub>
            <mul>
              <lrf />
              <const value="1.7266779245065855" />
            </mul>
          </sub>
        </sub>
      </horizontal>
      <vertical>
        <sub>
          <div>
            <sin>
              <time />
            </sin>
            <sub>
              <const value="1.2110955309963183" />
              <pi />
            </sub>
          </div>
          <add>
            <div>
              <const value="0.6689243473221291" />
              <pi />
            </div>
            <sin>
              <adf />
            </sin>
          </add>
        </sub>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="5" fitness="56.24518214041037" generation="12" index="137" scene="corridor" terrain="rough" map_seed="6733596961234733543" trial_seeds="16756227501910034478">
    <genome version="2">
      <lrf orientation="167" range="179" threshold="55" />
      <horizontal>
        <mul>
          <div>
            <add>
              <cos>
                <sin>
                  <time />
                </sin>
              </cos>
              <lrf />
            </add>
            <cos>
              <cos>
                <mul>
                  <cos>
                    <time />
                  </cos>
                  <sub>
                    <const value="0.9808457620026494" />
                    <sub>
                      <segment_id />
                      <pi />
                    </sub>
                  </sub>
                </mul>
              </cos>
            </cos>
          </div>
          <sub>
            <div>
              <sin>
                <cos>
                  <const value="0.07321631060108857" />
                </cos>
              </sin>
              <sub>
                <add>
                  <pi />
                  <lrf />
                </add>
                <sub>
                  <pi />
                  <time />
                </sub>
              </sub>
            </div>
            <sin>
              <cos>
                <sub>
                  <time />
                  <div>
                    <pi />
                    <segment_id />
                  </div>
                </sub>
              </cos>
            </sin>
          </sub>
        </mul>
      </horizontal>
      <vertical>
        <sin>
          <adf />
        </sin>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="6" fitness="53.08599336720955" generation="16" index="13" scene="corridor" terrain="rough" map_seed="7234236597876336419" trial_seeds="9392130323650031061">
    <genome version="2">
      <lrf orientation="150" range="179" threshold="208" />
      <horizontal>
        <cos>
          <sub>
            <segment_id />
            <time />
          </sub>
        </cos>
      </horizontal>
      <vertical>
        <div>
          <sub>
            <sub>
              <const value="1.2110955309963183" />
              <div>
                <add>
                  <const value="0.45779833864300157" />
                  <adf />
                </add>
                <sin>
                  <adf />
                </sin>
              </div>
            </sub>
            <sin>
              <const value="1.9822436071976584" />
            </sin>
          </sub>
          <div>
            <add>
              <const value="0.45779833864300157" />
              <adf />
            </add>
            <sin>
              <segment_id />
            </sin>
          </div>
        </div>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="7" fitness="52.45018457784632" generation="10" index="172" scene="corridor" terrain="rough" map_seed="6765390539258256087" trial_seeds="13934195294933341235">
    <genome version="2">
      <lrf orientation="150" range="235" threshold="72" />
      <horizontal>
        <cos>
          <sub>
            <segment_id />
            <time />
          </sub>
        </cos>
      </horizontal>
      <vertical>
        <mul>
          <add>
            <const value="0.460349921364652" />
            <lrf />
          </add>
          <div>
            <sub>
              <sub>
                <adf />
                <lrf />
              </sub>
              <sin>
                <const value="1.9822436071976584" />
              </sin>
            </sub>
            <mul>
              <time />
              <lrf />
            </mul>
          </div>
        </mul>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="8" fitness="48.77200381468956" generation="15" index="195" scene="corridor" terrain="rough" map_seed="813242498611834592" trial_seeds="18342505312404450091">
    <genome version="2">
      <lrf orientation="61" range="226" threshold="184" />
      <horizontal>
        <cos>
          <sub>
            <segment_id />
            <time />
          </sub>
        </cos>
      </horizontal>
      <vertical>
        <add>
          <sin>
            <time />
          </sin>
          <const value="0.3233976999661232" />
        </add>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="9" fitness="46.2477435194166" generation="12" index="34" scene="corridor" terrain="rough" map_seed="6733596961234733543" trial_seeds="16756227501910034478">
    <genome version="2">
      <lrf orientation="150" range="161" threshold="82" />
      <horizontal>
        <cos>
          <sub>
            <segment_id />
            <time />
          </sub>
        </cos>
      </horizontal>
      <vertical>
        <cos>
          <time />
        </cos>
      </vertical>
    </genome>
  </entry>
</hall_of_fame>
