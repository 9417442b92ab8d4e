<?xml version="1.0" encoding="UTF-8"?>
<hall_of_fame version="1" size="10" aggregate="mean">
  <entry stage="1" rank="0" fitness="102.09009834115636" generation="32" index="164" scene="plain" terrain="smooth" map_seed="1" trial_seeds="3292718639964113541">
    <genome version="2">
      <lrf orientation="32" range="28" threshold="23" />
      <horizontal>
        <cos>
          <add>
            <mul>
              <sin>
                <const value="1.7493525323197006" />
              </sin>
              <add>
                <segment_id />
                <time />
              </add>
            </mul>
            <cos>
              <pi />
            </cos>
          </add>
        </cos>
      </horizontal>
      <vertical>
        <mul>
          <time />
          <adf />
        </mul>
      </vertical>
    </genome>
  </entry>
  <entry stage="1" rank="1" fitness="98.32218657996967" generation="5" index="116" scene="plain" terrain="smooth" map_seed="1" trial_seeds="902556010047998452">
    <genome version="2">
      <lrf orientation="224" range="150" threshold="182" />
      <horizontal>
        <cos>
          <sub>
            <add>
              <time />
              <segment_id />
            </add>
            <pi />
          </sub>
        </cos>
      </horizontal>
      <vertical>
        <sin>
          <adf />
        </sin>
      </vertical>
    </genome>
  </entry>
  <entry stage="1" rank="2" fitness="87.43347008132353" generation="30" index="2" scene="plain" terrain="smooth" map_seed="1" trial_seeds="6177496260607555897">
    <genome version="2">
      <lrf orientation="32" range="28" threshold="23" />
      <horizontal>
        <cos>
          <add>
            <add>
              <time />
              <segment_id />
            </add>
            <cos>
              <pi />
            </cos>
          </add>
        </cos>
      </horizontal>
      <vertical>
        <mul>
          <time />
          <adf />
        </mul>
      </vertical>
    </genome>
  </entry>
  <entry stage="1" rank="3" fitness="72.54863156753353" generation="21" index="130" scene="plain" terrain="smooth" map_seed="1" trial_seeds="9877313723583273864">
    <genome version="2">
      <lrf orientation="32" range="28" threshold="23" />
      <horizontal>
        <cos>
          <add>
            <sub>
              <segment_id />
              <sub>
                <cos>
                  <segment_id />
                </cos>
                <div>
                  <sub>
                    <div>
                      <time />
                      <time />
                    </div>
                    <const value="1.1604444411841404" />
                  </sub>
                  <div>
                    <time />
                    <segment_id />
                  </div>
                </div>
              </sub>
            </sub>
            <add>
              <segment_id />
              <time />
            </add>
          </add>
        </cos>
      </horizontal>
      <vertical>
        <mul>
          <cos>
            <sub>
              <mul>
                <div>
                  <pi />
                  <const value="1.2417996425489828" />
                </div>
                <cos>
                  <pi />
                </cos>
              </mul>
              <add>
                <segment_id />
                <const value="0.5224724971387649" />
              </add>
            </sub>
          </cos>
          <adf />
        </mul>
      </vertical>
    </genome>
  </entry>
  <entry stage="1" rank="4" fitness="71.107371292423" generation="13" index="12" scene="plain" terrain="smooth" map_seed="1" trial_seeds="192704668476460802">
    <genome version="2">
      <lrf orientation="119" range="48" threshold="93" />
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
            <time />
            <add>
              <time />
              <sub>
                <sub>
                  <time />
                  <const value="1.9419125887965882" />
                </sub>
                <pi />
              </sub>
            </add>
          </sub>
          <div>
            <cos>
              <pi />
            </cos>
            <sin>
              <time />
            </sin>
          </div>
        </div>
      </vertical>
    </genome>
  </entry>
  <entry stage="1" rank="5" fitness="67.64496428021644" generation="12" index="119" scene="plain" terrain="smooth" map_seed="1" trial_seeds="10903918357742886269">
    <genome version="2">
      <lrf orientation="165" range="29" threshold="171" />
      <horizontal>
        <div>
          <cos>
            <sub>
              <pi />
              <const value="1.9513976562603284" />
            </sub>
          </cos>
          <cos>
            <sub>
              <const value="0.3246541786798156" />
              <add>
                <time />
                <segment_id />
              </add>
            </sub>
          </cos>
        </div>
      </horizontal>
      <vertical>
        <add>
          <pi />
          <add>
            <add>
              <cos>
                <pi />
              </cos>
              <add>
                <pi />
                <pi />
              </add>
            </add>
            <div>
              <add>
                <sub>
                  <time />
                  <segment_id />
                </sub>
                <add>
                  <sub>
                    <sin>
                      <const value="0.5837865382019582" />
                    </sin>
                    <add>
                      <time />
                      <segment_id />
                    </add>
                  </sub>
                  <mul>
                    <add>
                      <time />
                      <time />
                    </add>
                    <add>
                      <time />
                      <time />
                    </add>
                  </mul>
                </add>
              </add>
              <sin>
                <sub>
                  <time />
                  <const value="1.9419125887965882" />
                </sub>
              </sin>
            </div>
          </add>
        </add>
      </vertical>
    </genome>
  </entry>
  <entry stage="1" rank="6" fitness="66.2131401219679" generation="35" index="76" scene="plain" terrain="smooth" map_seed="1" trial_seeds="9273724682585186007">
    <genome version="2">
      <lrf orientation="18" range="242" threshold="125" />
      <horizontal>
        <div>
          <cos>
            <sub>
              <segment_id />
              <time />
            </sub>
          </cos>
          <sub>
            <sin>
              <time />
            </sin>
            <const value="1.1604444411841404" />
          </sub>
        </div>
      </horizontal>
      <vertical>
        <cos>
          <sub>
            <mul>
              <sub>
                <add>
                  <pi />
                  <pi />
                </add>
                <mul>
                  <time />
                  <cos>
                    <cos>
                      <time />
                    </cos>
                  </cos>
                </mul>
              </sub>
              <mul>
                <add>
                  <pi />
                  <time />
                </add>
                <cos>
                  <time />
                </cos>
              </mul>
            </mul>
            <cos>
              <pi />
            </cos>
          </sub>
        </cos>
      </vertical>
    </genome>
  </entry>
  <entry stage="1" rank="7" fitness="62.97976359387742" generation="29" index="131" scene="plain" terrain="smooth" map_seed="1" trial_seeds="7893234859639914557">
    <genome version="2">
      <lrf orientation="32" range="28" threshold="23" />
      <horizontal>
        <cos>
          <add>
            <add>
              <time />
              <segment_id />
            </add>
            <cos>
              <pi />
            </cos>
          </add>
        </cos>
      </horizontal>
      <vertical>
        <div>
          <cos>
            <pi />
          </cos>
          <sin>
            <time />
          </sin>
        </div>
      </vertical>
    </genome>
  </entry>
  <entry stage="1" rank="8" fitness="61.73592559461417" generation="11" index="75" scene="plain" terrain="smooth" map_seed="1" trial_seeds="12342770014206461073">
    <genome version="2">
      <lrf orientation="81" range="82" threshold="35" />
      <horizontal>
        <cos>
          <sub>
            <const value="0.3246541786798156" />
            <add>
              <time />
              <segment_id />
            </add>
          </sub>
        </cos>
      </horizontal>
      <vertical>
        <cos>
          <sub>
            <mul>
              <sub>
                <time />
                <div>
                  <segment_id />
                  <time />
                </div>
              </sub>
              <adf />
            </mul>
            <adf />
          </sub>
        </cos>
      </vertical>
    </genome>
  </entry>
  <entry stage="1" rank="9" fitness="60.953538580859636" generation="2" index="2" scene="plain" terrain="smooth" map_seed="1" trial_seeds="13175609415640306124">
    <genome version="2">
      <lrf orientation="224" range="150" threshold="182" />
      <horizontal>
        <cos>
          <sub>
            <const value="0.3246541786798156" />
            <add>
              <time />
              <segment_id />
            </add>
          </sub>
        </cos>
      </horizontal>
      <vertical>
        <sin>
          <adf />
        </sin>
      </vertical>
    </genome>
  </entry>
</hall_of_fame>
