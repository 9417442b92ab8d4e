<?xml version="1.0" encoding="UTF-8"?>
<hall_of_fame version="1" size="10" aggregate="mean">
  <entry stage="1" rank="0" fitness="167.3655202161846" generation="31" index="0" scene="plain" terrain="smooth" map_seed="1" trial_seeds="1694208769035951894">
    <genome version="2">
      <lrf orientation="5" range="236" threshold="196" />
      <horizontal>
        <sub>
          <div>
            <cos>
              <div>
                <time />
                <const value="0.6582540347145609" />
              </div>
            </cos>
            <cos>
              <pi />
            </cos>
          </div>
          <mul>
            <div>
              <div>
                <time />
                <const value="0.6582540347145609" />
              </div>
              <cos>
                <const value="0.33953226983518103" />
              </cos>
            </div>
            <sub>
              <mul>
                <segment_id />
                <segment_id />
              </mul>
              <mul>
                <mul>
                  <time />
                  <pi />
                </mul>
                <cos>
                  <add>
                    <sub>
                      <time />
                      <segment_id />
                    </sub>
                    <pi />
                  </add>
                </cos>
              </mul>
            </sub>
          </mul>
        </sub>
      </horizontal>
      <vertical>
        <adf />
      </vertical>
    </genome>
  </entry>
  <entry stage="1" rank="1" fitness="151.021954008928" generation="33" index="17" scene="plain" terrain="smooth" map_seed="1" trial_seeds="18100710269686270207">
    <genome version="2">
      <lrf orientation="5" range="236" threshold="196" />
      <horizontal>
        <sub>
          <sin>
            <mul>
              <div>
                <add>
                  <const value="1.0400291692733785" />
                  <time />
                </add>
                <cos>
                  <const value="0.33953226983518103" />
                </cos>
              </div>
              <const value="0.5024262449811996" />
            </mul>
          </sin>
          <mul>
            <const value="0.6582540347145609" />
            <sub>
              <mul>
                <segment_id />
                <segment_id />
              </mul>
              <mul>
                <mul>
                  <time />
                  <pi />
                </mul>
                <cos>
                  <add>
                    <sub>
                      <time />
                      <segment_id />
                    </sub>
                    <pi />
                  </add>
                </cos>
              </mul>
            </sub>
          </mul>
        </sub>
      </horizontal>
      <vertical>
        <adf />
      </vertical>
    </genome>
  </entry>
  <entry stage="1" rank="2" fitness="143.29660752883498" generation="34" index="2" scene="plain" terrain="smooth" map_seed="1" trial_seeds="5196030322111753775">
    <genome version="2">
      <lrf orientation="5" range="236" threshold="196" />
      <horizontal>
        <sub>
          <sin>
            <mul>
              <div>
                <add>
                  <const value="1.0400291692733785" />
                  <time />
                </add>
                <cos>
                  <const value="0.33953226983518103" />
                </cos>
              </div>
              <const value="0.5024262449811996" />
            </mul>
          </sin>
          <mul>
            <div>
              <div>
                <time />
                <const value="0.6582540347145609" />
              </div>
              <sub>
                <const value="0.13108540419115533" />
                <segment_id />
              </sub>
            </div>
            <sub>
              <mul>
                <segment_id />
                <segment_id />
              </mul>
              <mul>
                <mul>
                  <time />
                  <pi />
                </mul>
                <cos>
                  <add>
                    <sub>
                      <time />
                      <segment_id />
                    </sub>
                    <pi />
                  </add>
                </cos>
              </mul>
            </sub>
          </mul>
        </sub>
      </horizontal>
      <vertical>
        <adf />
      </vertical>
    </genome>
  </entry>
  <entry stage="1" rank="3" fitness="102.66123819621245" generation="33" index="116" scene="plain" terrain="smooth" map_seed="1" trial_seeds="18100710269686270207">
    <genome version="2">
      <lrf orientation="5" range="236" threshold="196" />
      <horizontal>
        <sub>
          <cos>
            <div>
              <time />
              <add>
                <sin>
                  <const value="1.5414627113636576" />
                </sin>
                <mul>
                  <cos>
                    <mul>
                      <mul>
                        <const value="1.573574625594506" />
                        <add>
                          <const value="1.1588188651821005" />
                          <pi />
                        </add>
                      </mul>
                      <const value="1.0400291692733785" />
                    </mul>
                  </cos>
                  <pi />
                </mul>
              </add>
            </div>
          </cos>
          <mul>
            <div>
              <div>
                <time />
                <const value="0.6582540347145609" />
              </div>
              <cos>
                <const value="0.33953226983518103" />
              </cos>
            </div>
            <sub>
              <mul>
                <segment_id />
                <segment_id />
              </mul>
              <mul>
                <mul>
                  <time />
                  <pi />
                </mul>
                <cos>
                  <add>
                    <sub>
                      <time />
                      <segment_id />
                    </sub>
                    <pi />
                  </add>
                </cos>
              </mul>
            </sub>
          </mul>
        </sub>
      </horizontal>
      <vertical>
        <adf />
      </vertical>
    </genome>
  </entry>
  <entry stage="1" rank="4" fitness="91.10296972964035" generation="28" index="0" scene="plain" terrain="smooth" map_seed="1" trial_seeds="3680707560925389095">
    <genome version="2">
      <lrf orientation="5" range="236" threshold="196" />
      <horizontal>
        <sub>
          <div>
            <cos>
              <div>
                <time />
                <const value="0.6582540347145609" />
              </div>
            </cos>
            <cos>
              <pi />
            </cos>
          </div>
          <mul>
            <div>
              <add>
                <const value="1.0400291692733785" />
                <time />
              </add>
              <cos>
                <const value="0.33953226983518103" />
              </cos>
            </div>
            <sub>
              <mul>
                <segment_id />
                <segment_id />
              </mul>
              <mul>
                <mul>
                  <time />
                  <pi />
                </mul>
                <cos>
                  <add>
                    <sub>
                      <time />
                      <segment_id />
                    </sub>
                    <pi />
                  </add>
                </cos>
              </mul>
            </sub>
          </mul>
        </sub>
      </horizontal>
      <vertical>
        <adf />
      </vertical>
    </genome>
  </entry>
  <entry stage="1" rank="5" fitness="72.4509874376314" generation="22" index="55" scene="plain" terrain="smooth" map_seed="1" trial_seeds="2423702184071849973">
    <genome version="2">
      <lrf orientation="5" range="236" threshold="196" />
      <horizontal>
        <sub>
          <div>
            <cos>
              <mul>
                <sin>
                  <sin>
                    <mul>
                      <cos>
                        <sub>
                          <cos>
                            <pi />
                          </cos>
                          <sin>
                            <pi />
                          </sin>
                        </sub>
                      </cos>
                      <const value="0.5024262449811996" />
                    </mul>
                  </sin>
                </sin>
                <sin>
                  <segment_id />
                </sin>
              </mul>
            </cos>
            <cos>
              <add>
                <sub>
                  <time />
                  <segment_id />
                </sub>
                <pi />
              </add>
            </cos>
          </div>
          <sub>
            <sin>
              <const value="0.9411584748983959" />
            </sin>
            <sub>
              <const value="1.3178597951928739" />
              <const value="1.607637039230218" />
            </sub>
          </sub>
        </sub>
      </horizontal>
      <vertical>
        <add>
          <cos>
            <mul>
              <segment_id />
              <pi />
            </mul>
          </cos>
          <cos>
            <mul>
              <mul>
                <const value="1.0002808313119305" />
                <cos>
                  <sin>
                    <sin>
                      <div>
                        <const value="0.7940235277324417" />
                        <adf />
                      </div>
                    </sin>
                  </sin>
                </cos>
              </mul>
              <segment_id />
            </mul>
          </cos>
        </add>
      </vertical>
    </genome>
  </entry>
  <entry stage="1" rank="6" fitness="49.15014331153084" generation="14" index="177" scene="plain" terrain="smooth" map_seed="1" trial_seeds="13133354214339821093">
    <genome version="2">
      <lrf orientation="5" range="236" threshold="196" />
      <horizontal>
        <sub>
          <div>
            <cos>
              <div>
                <time />
                <const value="0.6582540347145609" />
              </div>
            </cos>
            <cos>
              <add>
                <sub>
                  <time />
                  <segment_id />
                </sub>
                <pi />
              </add>
            </cos>
          </div>
          <sub>
            <sin>
              <const value="0.9411584748983959" />
            </sin>
            <sub>
              <const value="1.3178597951928739" />
              <const value="1.607637039230218" />
            </sub>
          </sub>
        </sub>
      </horizontal>
      <vertical>
        <add>
          <pi />
          <const value="0.6937501612789023" />
        </add>
      </vertical>
    </genome>
  </entry>
  <entry stage="1" rank="7" fitness="48.93874394665153" generation="8" index="71" scene="plain" terrain="smooth" map_seed="1" trial_seeds="4754351373785560508">
    <genome version="2">
      <lrf orientation="175" range="64" threshold="138" />
      <horizontal>
        <mul>
          <sub>
            <mul>
              <div>
                <segment_id />
                <time />
              </div>
              <mul>
                <time />
                <cos>
                  <div>
                    <time />
                    <const value="0.6582540347145609" />
                  </div>
                </cos>
              </mul>
            </mul>
            <add>
              <cos>
                <const value="0.012476873759587725" />
              </cos>
              <sub>
                <time />
                <segment_id />
              </sub>
            </add>
          </sub>
          <sin>
            <time />
          </sin>
        </mul>
      </horizontal>
      <vertical>
        <add>
          <adf />
          <cos>
            <const value="1.3423811973515074" />
          </cos>
        </add>
      </vertical>
    </genome>
  </entry>
  <entry stage="1" rank="8" fitness="40.57588438354042" generation="2" index="155" scene="plain" terrain="smooth" map_seed="1" trial_seeds="2403735998446244802">
    <genome version="2">
      <lrf orientation="116" range="76" threshold="247" />
      <horizontal>
        <sin>
          <time />
        </sin>
      </horizontal>
      <vertical>
        <cos>
          <add>
            <adf />
            <div>
              <segment_id />
              <const value="1.4278168432195013" />
            </div>
          </add>
        </cos>
      </vertical>
    </genome>
  </entry>
  <entry stage="1" rank="9" fitness="40.25524512912334" generation="6" index="35" scene="plain" terrain="smooth" map_seed="1" trial_seeds="10724847893126120897">
    <genome version="2">
      <lrf orientation="147" range="63" threshold="247" />
      <horizontal>
        <add>
          <add>
            <sub>
              <sin>
                <const value="0.9411584748983959" />
              </sin>
              <sub>
                <const value="1.3178597951928739" />
                <const value="1.607637039230218" />
              </sub>
            </sub>
            <sin>
              <sub>
                <sub>
                  <div>
                    <sin>
                      <time />
                    </sin>
                    <div>
                      <segment_id />
                      <time />
                    </div>
                  </div>
                  <cos>
                    <div>
                      <segment_id />
                      <const value="1.3790952554726505" />
                    </div>
                  </cos>
                </sub>
                <sin>
                  <mul>
                    <div>
                      <segment_id />
                      <time />
                    </div>
                    <sin>
                      <const value="0.25542628047046967" />
                    </sin>
                  </mul>
                </sin>
              </sub>
            </sin>
          </add>
          <div>
            <sin>
              <time />
            </sin>
            <sub>
              <mul>
                <time />
                <pi />
              </mul>
              <mul>
                <segment_id />
                <const value="0.30740316831562775" />
              </mul>
            </sub>
          </div>
        </add>
      </horizontal>
      <vertical>
        <sub>
          <cos>
            <time />
          </cos>
          <div>
            <mul>
              <div>
                <cos>
                  <pi />
                </cos>
                <segment_id />
              </div>
              <add>
                <pi />
                <const value="1.313657538863194" />
              </add>
            </mul>
            <sin>
              <pi />
            </sin>
          </div>
        </sub>
      </vertical>
    </genome>
  </entry>
</hall_of_fame>
