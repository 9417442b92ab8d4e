<?xml version="1.0" encoding="UTF-8"?>
<hall_of_fame version="1" size="10" aggregate="mean">
  <entry stage="2" rank="0" fitness="120" generation="21" index="139" scene="corridor" terrain="rough" map_seed="7383464132295317400" trial_seeds="13734247063779131279">
    <genome version="2">
      <lrf orientation="112" range="131" threshold="253" />
      <horizontal>
        <div>
          <mul>
            <cos>
              <add>
                <add>
                  <segment_id />
                  <time />
                </add>
                <div>
                  <pi />
                  <div>
                    <time />
                    <lrf />
                  </div>
                </div>
              </add>
            </cos>
            <sub>
              <cos>
                <time />
              </cos>
              <mul>
                <time />
                <div>
                  <time />
                  <lrf />
                </div>
              </mul>
            </sub>
          </mul>
          <div>
            <add>
              <sin>
                <mul>
                  <time />
                  <segment_id />
                </mul>
              </sin>
              <mul>
                <add>
                  <segment_id />
                  <segment_id />
                </add>
                <sub>
                  <time />
                  <segment_id />
                </sub>
              </mul>
            </add>
            <mul>
              <div>
                <div>
                  <lrf />
                  <time />
                </div>
                <div>
                  <pi />
                  <const value="1.9337916513494198" />
                </div>
              </div>
              <sub>
                <lrf />
                <time />
              </sub>
            </mul>
          </div>
        </div>
      </horizontal>
      <vertical>
        <sub>
          <cos>
            <time />
          </cos>
          <sub>
            <cos>
              <sub>
                <sin>
                  <sub>
                    <add>
                      <cos>
                        <sub>
                          <sin>
                            <const value="1.7197806348817661" />
                          </sin>
                          <mul>
                            <time />
                            <lrf />
                          </mul>
                        </sub>
                      </cos>
                      <const value="0.9651012368133376" />
                    </add>
                    <mul>
                      <sub>
                        <lrf />
                        <adf />
                      </sub>
                      <pi />
                    </mul>
                  </sub>
                </sin>
                <sub>
                  <lrf />
                  <adf />
                </sub>
              </sub>
            </cos>
            <mul>
              <sub>
                <lrf />
                <adf />
              </sub>
              <pi />
            </mul>
          </sub>
        </sub>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="1" fitness="108.7197866727072" generation="18" index="192" scene="corridor" terrain="rough" map_seed="4845464101756972602" trial_seeds="14092877170186609967">
    <genome version="2">
      <lrf orientation="112" range="109" threshold="253" />
      <horizontal>
        <div>
          <mul>
            <cos>
              <add>
                <add>
                  <segment_id />
                  <time />
                </add>
                <div>
                  <pi />
                  <lrf />
                </div>
              </add>
            </cos>
            <sub>
              <div>
                <sin>
                  <lrf />
                </sin>
                <pi />
              </div>
              <mul>
                <time />
                <add>
                  <segment_id />
                  <time />
                </add>
              </mul>
            </sub>
          </mul>
          <div>
            <add>
              <sin>
                <mul>
                  <time />
                  <segment_id />
                </mul>
              </sin>
              <mul>
                <add>
                  <segment_id />
                  <segment_id />
                </add>
                <sub>
                  <time />
                  <segment_id />
                </sub>
              </mul>
            </add>
            <mul>
              <div>
                <div>
                  <lrf />
                  <time />
                </div>
                <div>
                  <pi />
                  <const value="1.9337916513494198" />
                </div>
              </div>
              <div>
                <sin>
                  <lrf />
                </sin>
                <cos>
                  <const value="1.3821716366301018" />
                </cos>
              </div>
            </mul>
          </div>
        </div>
      </horizontal>
      <vertical>
        <sub>
          <cos>
            <sub>
              <sub>
                <pi />
                <time />
              </sub>
              <sin>
                <time />
              </sin>
            </sub>
          </cos>
          <sub>
            <sub>
              <div>
                <mul>
                  <segment_id />
                  <segment_id />
                </mul>
                <sin>
                  <adf />
                </sin>
              </div>
              <cos>
                <cos>
                  <sin>
                    <time />
                  </sin>
                </cos>
              </cos>
            </sub>
            <mul>
              <sub>
                <lrf />
                <adf />
              </sub>
              <pi />
            </mul>
          </sub>
        </sub>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="2" fitness="103.64742948766333" generation="19" index="57" scene="corridor" terrain="rough" map_seed="8587324062667408100" trial_seeds="9052216494244926425">
    <genome version="2">
      <lrf orientation="112" range="109" threshold="228" />
      <horizontal>
        <div>
          <mul>
            <cos>
              <add>
                <segment_id />
                <time />
              </add>
            </cos>
            <sub>
              <div>
                <sin>
                  <lrf />
                </sin>
                <pi />
              </div>
              <mul>
                <time />
                <div>
                  <time />
                  <lrf />
                </div>
              </mul>
            </sub>
          </mul>
          <div>
            <add>
              <cos>
                <add>
                  <add>
                    <segment_id />
                    <time />
                  </add>
                  <div>
                    <pi />
                    <lrf />
                  </div>
                </add>
              </cos>
              <mul>
                <add>
                  <segment_id />
                  <segment_id />
                </add>
                <sub>
                  <time />
                  <segment_id />
                </sub>
              </mul>
            </add>
            <mul>
              <div>
                <div>
                  <lrf />
                  <time />
                </div>
                <div>
                  <pi />
                  <const value="1.9337916513494198" />
                </div>
              </div>
              <div>
                <sin>
                  <lrf />
                </sin>
                <cos>
                  <const value="1.3821716366301018" />
                </cos>
              </div>
            </mul>
          </div>
        </div>
      </horizontal>
      <vertical>
        <sub>
          <cos>
            <sub>
              <sub>
                <pi />
                <time />
              </sub>
              <sin>
                <time />
              </sin>
            </sub>
          </cos>
          <sub>
            <sub>
              <div>
                <mul>
                  <segment_id />
                  <segment_id />
                </mul>
                <sin>
                  <adf />
                </sin>
              </div>
              <cos>
                <cos>
                  <sin>
                    <time />
                  </sin>
                </cos>
              </cos>
            </sub>
            <mul>
              <sub>
                <lrf />
                <adf />
              </sub>
              <pi />
            </mul>
          </sub>
        </sub>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="3" fitness="101.25824749584125" generation="21" index="59" scene="corridor" terrain="rough" map_seed="7383464132295317400" trial_seeds="13734247063779131279">
    <genome version="2">
      <lrf orientation="112" range="131" threshold="228" />
      <horizontal>
        <div>
          <mul>
            <cos>
              <add>
                <add>
                  <segment_id />
                  <time />
                </add>
                <div>
                  <pi />
                  <lrf />
                </div>
              </add>
            </cos>
            <sub>
              <cos>
                <time />
              </cos>
              <mul>
                <time />
                <div>
                  <time />
                  <lrf />
                </div>
              </mul>
            </sub>
          </mul>
          <div>
            <add>
              <sin>
                <mul>
                  <time />
                  <segment_id />
                </mul>
              </sin>
              <div>
                <sin>
                  <lrf />
                </sin>
                <cos>
                  <const value="1.3821716366301018" />
                </cos>
              </div>
            </add>
            <mul>
              <div>
                <div>
                  <lrf />
                  <time />
                </div>
                <div>
                  <pi />
                  <const value="1.9337916513494198" />
                </div>
              </div>
              <sub>
                <lrf />
                <time />
              </sub>
            </mul>
          </div>
        </div>
      </horizontal>
      <vertical>
        <sub>
          <cos>
            <time />
          </cos>
          <sub>
            <cos>
              <sub>
                <sin>
                  <sub>
                    <add>
                      <cos>
                        <sub>
                          <sin>
                            <const value="1.7197806348817661" />
                          </sin>
                          <mul>
                            <time />
                            <lrf />
                          </mul>
                        </sub>
                      </cos>
                      <const value="0.9651012368133376" />
                    </add>
                    <mul>
                      <sub>
                        <lrf />
                        <adf />
                      </sub>
                      <pi />
                    </mul>
                  </sub>
                </sin>
                <sub>
                  <lrf />
                  <adf />
                </sub>
              </sub>
            </cos>
            <mul>
              <sub>
                <lrf />
                <adf />
              </sub>
              <pi />
            </mul>
          </sub>
        </sub>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="4" fitness="100.85852655952628" generation="18" index="140" scene="corridor" terrain="rough" map_seed="4845464101756972602" trial_seeds="14092877170186609967">
    <genome version="2">
      <lrf orientation="112" range="56" threshold="228" />
      <horizontal>
        <div>
          <mul>
            <cos>
              <add>
                <add>
                  <segment_id />
                  <time />
                </add>
                <div>
                  <pi />
                  <lrf />
                </div>
              </add>
            </cos>
            <sub>
              <div>
                <add>
                  <segment_id />
                  <segment_id />
                </add>
                <pi />
              </div>
              <mul>
                <time />
                <div>
                  <time />
                  <lrf />
                </div>
              </mul>
            </sub>
          </mul>
          <div>
            <add>
              <sin>
                <mul>
                  <time />
                  <segment_id />
                </mul>
              </sin>
              <mul>
                <add>
                  <segment_id />
                  <segment_id />
                </add>
                <sub>
                  <cos>
                    <pi />
                  </cos>
                  <mul>
                    <pi />
                    <time />
                  </mul>
                </sub>
              </mul>
            </add>
            <mul>
              <div>
                <div>
                  <lrf />
                  <time />
                </div>
                <div>
                  <pi />
                  <const value="1.9337916513494198" />
                </div>
              </div>
              <div>
                <sin>
                  <lrf />
                </sin>
                <cos>
                  <const value="1.3821716366301018" />
                </cos>
              </div>
            </mul>
          </div>
        </div>
      </horizontal>
      <vertical>
        <sub>
          <cos>
            <sub>
              <sin>
                <add>
                  <time />
                  <pi />
                </add>
              </sin>
              <sin>
                <sin>
                  <segment_id />
                </sin>
              </sin>
            </sub>
          </cos>
          <sub>
            <sub>
              <div>
                <mul>
                  <segment_id />
                  <segment_id />
                </mul>
                <sin>
                  <adf />
                </sin>
              </div>
              <sub>
                <div>
                  <mul>
                    <segment_id />
                    <segment_id />
                  </mul>
                  <sin>
                    <adf />
                  </sin>
                </div>
                <div>
                  <pi />
                  <const value="1.2625594021661388" />
                </div>
              </sub>
            </sub>
            <mul>
              <sub>
                <lrf />
                <adf />
              </sub>
              <pi />
            </mul>
          </sub>
        </sub>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="5" fitness="98.23347847963129" generation="11" index="186" scene="corridor" terrain="rough" map_seed="7918272216408442331" trial_seeds="1389544528805434602">
    <genome version="2">
      <lrf orientation="112" range="109" threshold="228" />
      <horizontal>
        <div>
          <mul>
            <cos>
              <add>
                <add>
                  <segment_id />
                  <time />
                </add>
                <div>
                  <pi />
                  <lrf />
                </div>
              </add>
            </cos>
            <sub>
              <div>
                <sin>
                  <lrf />
                </sin>
                <pi />
              </div>
              <mul>
                <time />
                <sin>
                  <cos>
                    <mul>
                      <lrf />
                      <segment_id />
                    </mul>
                  </cos>
                </sin>
              </mul>
            </sub>
          </mul>
          <div>
            <add>
              <sin>
                <mul>
                  <time />
                  <segment_id />
                </mul>
              </sin>
              <mul>
                <add>
                  <segment_id />
                  <segment_id />
                </add>
                <sub>
                  <time />
                  <segment_id />
                </sub>
              </mul>
            </add>
            <mul>
              <div>
                <div>
                  <lrf />
                  <time />
                </div>
                <div>
                  <pi />
                  <const value="1.9337916513494198" />
                </div>
              </div>
              <div>
                <sin>
                  <lrf />
                </sin>
                <cos>
                  <const value="1.3821716366301018" />
                </cos>
              </div>
            </mul>
          </div>
        </div>
      </horizontal>
      <vertical>
        <sub>
          <cos>
            <sub>
              <sin>
                <time />
              </sin>
              <mul>
                <cos>
                  <time />
                </cos>
                <mul>
                  <segment_id />
                  <segment_id />
                </mul>
              </mul>
            </sub>
          </cos>
          <sub>
            <sub>
              <div>
                <mul>
                  <segment_id />
                  <segment_id />
                </mul>
                <sin>
                  <adf />
                </sin>
              </div>
              <cos>
                <div>
                  <pi />
                  <pi />
                </div>
              </cos>
            </sub>
            <mul>
              <sub>
                <lrf />
                <adf />
              </sub>
              <pi />
            </mul>
          </sub>
        </sub>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="6" fitness="97.2746399225885" generation="16" index="167" scene="corridor" terrain="rough" map_seed="7826962430256961010" trial_seeds="2503821522391894185">
    <genome version="2">
      <lrf orientation="112" range="109" threshold="253" />
      <horizontal>
        <div>
          <mul>
            <cos>
              <add>
                <add>
                  <segment_id />
                  <time />
                </add>
                <div>
                  <pi />
                  <lrf />
                </div>
              </add>
            </cos>
            <sub>
              <div>
                <sin>
                  <lrf />
                </sin>
                <pi />
              </div>
              <segment_id />
            </sub>
          </mul>
          <sub>
            <div>
              <sin>
                <lrf />
              </sin>
              <cos>
                <const value="1.3821716366301018" />
              </cos>
            </div>
            <mul>
              <sub>
                <sub>
                  <lrf />
                  <const value="0.6518069820705421" />
                </sub>
                <mul>
                  <segment_id />
                  <lrf />
                </mul>
              </sub>
              <div>
                <time />
                <lrf />
              </div>
            </mul>
          </sub>
        </div>
      </horizontal>
      <vertical>
        <sub>
          <cos>
            <sin>
              <const value="1.7197806348817661" />
            </sin>
          </cos>
          <sub>
            <add>
              <cos>
                <sub>
                  <sin>
                    <const value="1.7197806348817661" />
                  </sin>
                  <mul>
                    <time />
                    <lrf />
                  </mul>
                </sub>
              </cos>
              <const value="0.9651012368133376" />
            </add>
            <mul>
              <sub>
                <lrf />
                <adf />
              </sub>
              <pi />
            </mul>
          </sub>
        </sub>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="7" fitness="96.57427606111938" generation="21" index="29" scene="corridor" terrain="rough" map_seed="7383464132295317400" trial_seeds="13734247063779131279">
    <genome version="2">
      <lrf orientation="112" range="109" threshold="228" />
      <horizontal>
        <div>
          <mul>
            <cos>
              <add>
                <add>
                  <segment_id />
                  <time />
                </add>
                <div>
                  <pi />
                  <lrf />
                </div>
              </add>
            </cos>
            <sub>
              <div>
                <sin>
                  <lrf />
                </sin>
                <pi />
              </div>
              <time />
            </sub>
          </mul>
          <div>
            <add>
              <cos>
                <const value="1.3821716366301018" />
              </cos>
              <mul>
                <add>
                  <segment_id />
                  <segment_id />
                </add>
                <sub>
                  <time />
                  <segment_id />
                </sub>
              </mul>
            </add>
            <mul>
              <div>
                <div>
                  <lrf />
                  <time />
                </div>
                <sin>
                  <sin>
                    <mul>
                      <time />
                      <segment_id />
                    </mul>
                  </sin>
                </sin>
              </div>
              <div>
                <div>
                  <div>
                    <lrf />
                    <time />
                  </div>
                  <sub>
                    <mul>
                      <pi />
                      <pi />
                    </mul>
                    <cos>
                      <time />
                    </cos>
                  </sub>
                </div>
                <cos>
                  <const value="1.3821716366301018" />
                </cos>
              </div>
            </mul>
          </div>
        </div>
      </horizontal>
      <vertical>
        <sub>
          <cos>
            <sub>
              <sin>
                <time />
              </sin>
              <mul>
                <cos>
                  <time />
                </cos>
                <mul>
                  <segment_id />
                  <segment_id />
                </mul>
              </mul>
            </sub>
          </cos>
          <sub>
            <sub>
              <mul>
                <mul>
                  <sin>
                    <const value="0.05699358603429583" />
                  </sin>
                  <sin>
                    <const value="1.7197806348817661" />
                  </sin>
                </mul>
                <sub>
                  <add>
                    <adf />
                    <const value="0.48066323251539456" />
                  </add>
                  <sin>
                    <time />
                  </sin>
                </sub>
              </mul>
              <cos>
                <div>
                  <pi />
                  <pi />
                </div>
              </cos>
            </sub>
            <mul>
              <sub>
                <lrf />
                <adf />
              </sub>
              <pi />
            </mul>
          </sub>
        </sub>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="8" fitness="94.98561662946958" generation="6" index="87" scene="corridor" terrain="rough" map_seed="4744302753740119930" trial_seeds="16994478332767990264">
    <genome version="2">
      <lrf orientation="112" range="56" threshold="253" />
      <horizontal>
        <div>
          <mul>
            <cos>
              <add>
                <add>
                  <segment_id />
                  <time />
                </add>
                <div>
                  <pi />
                  <lrf />
                </div>
              </add>
            </cos>
            <sub>
              <div>
                <sin>
                  <lrf />
                </sin>
                <cos>
                  <const value="1.3821716366301018" />
                </cos>
              </div>
              <mul>
                <sub>
                  <time />
                  <lrf />
                </sub>
                <div>
                  <time />
                  <lrf />
                </div>
              </mul>
            </sub>
          </mul>
          <div>
            <add>
              <sin>
                <mul>
                  <time />
                  <segment_id />
                </mul>
              </sin>
              <mul>
                <add>
                  <segment_id />
                  <segment_id />
                </add>
                <sub>
                  <time />
                  <segment_id />
                </sub>
              </mul>
            </add>
            <mul>
              <div>
                <div>
                  <lrf />
                  <cos>
                    <time />
                  </cos>
                </div>
                <div>
                  <pi />
                  <const value="1.9337916513494198" />
                </div>
              </div>
              <sin>
                <cos>
                  <time />
                </cos>
              </sin>
            </mul>
          </div>
        </div>
      </horizontal>
      <vertical>
        <sub>
          <sin>
            <sub>
              <sub>
                <pi />
                <time />
              </sub>
              <sin>
                <time />
              </sin>
            </sub>
          </sin>
          <add>
            <cos>
              <pi />
            </cos>
            <add>
              <sub>
                <segment_id />
                <time />
              </sub>
              <add>
                <time />
                <adf />
              </add>
            </add>
          </add>
        </sub>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="9" fitness="89.54945569018638" generation="20" index="1" scene="corridor" terrain="rough" map_seed="5766571873343225992" trial_seeds="3061365597089692499">
    <genome version="2">
      <lrf orientation="112" range="109" threshold="228" />
      <horizontal>
        <div>
          <mul>
            <cos>
              <add>
                <add>
                  <segment_id />
                  <time />
                </add>
                <div>
                  <pi />
                  <lrf />
                </div>
              </add>
            </cos>
            <sub>
              <div>
                <sin>
                  <cos>
                    <const value="1.3821716366301018" />
                  </cos>
                </sin>
                <cos>
                  <const value="1.3821716366301018" />
                </cos>
              </div>
              <mul>
                <time />
                <div>
                  <time />
                  <lrf />
                </div>
              </mul>
            </sub>
          </mul>
          <div>
            <add>
              <sin>
                <pi />
              </sin>
              <mul>
                <add>
                  <segment_id />
                  <segment_id />
                </add>
                <sub>
                  <time />
                  <segment_id />
                </sub>
              </mul>
            </add>
            <mul>
              <div>
                <div>
                  <lrf />
                  <time />
                </div>
                <div>
                  <pi />
                  <const value="1.9337916513494198" />
                </div>
              </div>
              <div>
                <sin>
                  <lrf />
                </sin>
                <cos>
                  <const value="1.3821716366301018" />
                </cos>
              </div>
            </mul>
          </div>
        </div>
      </horizontal>
      <vertical>
        <sub>
          <mul>
            <sub>
              <lrf />
              <adf />
            </sub>
            <pi />
          </mul>
          <sub>
            <sub>
              <div>
                <mul>
                  <segment_id />
                  <segment_id />
                </mul>
                <sin>
                  <adf />
                </sin>
              </div>
              <cos>
                <div>
                  <pi />
                  <pi />
                </div>
              </cos>
            </sub>
            <mul>
              <sub>
                <lrf />
                <adf />
              </sub>
              <pi />
            </mul>
          </sub>
        </sub>
      </vertical>
    </genome>
  </entry>
</hall_of_fame>
