<?xml version="1.0" encoding="UTF-8"?>
<hall_of_fame version="1" size="10" aggregate="mean">
  <entry stage="1" rank="0" fitness="288.96800597228355" generation="28" index="0" scene="plain" terrain="smooth" map_seed="1" trial_seeds="15619027227792459084">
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
  <entry stage="1" rank="1" fitness="222.59786588071353" generation="28" index="96" scene="plain" terrain="smooth" map_seed="1" trial_seeds="15619027227792459084">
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
        <mul>
          <pi />
          <adf />
        </mul>
      </vertical>
    </genome>
  </entry>
  <entry stage="1" rank="2" fitness="219.14018288564446" generation="22" index="0" scene="plain" terrain="smooth" map_seed="1" trial_seeds="8223447570672094534">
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
  <entry stage="1" rank="3" fitness="196.00563287671096" generation="31" index="122" scene="plain" terrain="smooth" map_seed="1" trial_seeds="17027251083039610195">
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
  <entry stage="1" rank="4" fitness="193.29451850629286" generation="33" index="12" scene="plain" terrain="smooth" map_seed="1" trial_seeds="4510872841760943921">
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
          <add>
            <cos>
              <div>
                <sin>
                  <time />
                </sin>
                <sin>
                  <add>
                    <cos>
                      <add>
                        <time />
                        <const value="1.6413578442987233" />
                      </add>
                    </cos>
                    <const value="1.6413578442987233" />
                  </add>
                </sin>
              </div>
            </cos>
            <sub>
              <pi />
              <sin>
                <const value="1.393996894248552" />
              </sin>
            </sub>
          </add>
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
  <entry stage="1" rank="5" fitness="178.8230315784361" generation="22" index="15" scene="plain" terrain="smooth" map_seed="1" trial_seeds="8223447570672094534">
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
  <entry stage="1" rank="6" fitness="167.30797966838725" generation="33" index="1" scene="plain" terrain="smooth" map_seed="1" trial_seeds="4510872841760943921">
    <genome version="2">
      <lrf orientation="244" range="117" threshold="133" />
      <horizontal>
        <sub>
          <div>
            <sub>
              <pi />
              <add>
                <div>
                  <pi />
                  <time />
                </div>
                <mul>
                  <time />
                  <const value="0.01650218602098308" />
                </mul>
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
  <entry stage="1" rank="7" fitness="159.8423191355446" generation="30" index="152" scene="plain" terrain="smooth" map_seed="1" trial_seeds="2742884965555898805">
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
                      <div>
                        <pi />
                        <time />
                      </div>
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
  <entry stage="1" rank="8" fitness="158.8258058345032" generation="33" index="114" scene="plain" terrain="smooth" map_seed="1" trial_seeds="4510872841760943921">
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
                      <div>
                        <pi />
                        <time />
                      </div>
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
        <mul>
          <mul>
            <pi />
            <adf />
          </mul>
          <const value="1.8727200614514812" />
        </mul>
      </vertical>
    </genome>
  </entry>
  <entry stage="1" rank="9" fitness="152.61966666433707" generation="36" index="22" scene="plain" terrain="smooth" map_seed="1" trial_seeds="16483464551127240869">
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
</hall_of_fame>
