<?xml version="1.0" encoding="UTF-8"?>
<hall_of_fame version="1" size="10" aggregate="mean">
  <entry stage="2" rank="0" fitness="120" generation="10" index="180" scene="corridor" terrain="rough" map_seed="3790261491169670737" trial_seeds="4425789727762154535">
    <genome version="2">
      <lrf orientation="5" range="236" threshold="128" />
      <horizontal>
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
      </horizontal>
      <vertical>
        <div>
          <div>
            <cos>
              <pi />
            </cos>
            <div>
              <const value="1.0466865090349542" />
              <adf />
            </div>
          </div>
          <pi />
        </div>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="1" fitness="104.83682024471229" generation="8" index="2" scene="corridor" terrain="rough" map_seed="7936794620290395977" trial_seeds="3153136421472655416">
    <genome version="2">
      <lrf orientation="5" range="236" threshold="128" />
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
        <div>
          <adf />
          <pi />
        </div>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="2" fitness="104.78583745823443" generation="9" index="36" scene="corridor" terrain="rough" map_seed="3790974056985711481" trial_seeds="1933807997183676237">
    <genome version="2">
      <lrf orientation="5" range="93" threshold="180" />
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
              <sub>
                <lrf />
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
        <add>
          <sub>
            <adf />
            <time />
          </sub>
          <adf />
        </add>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="3" fitness="97.56385234380708" generation="3" index="1" scene="corridor" terrain="rough" map_seed="3845218701852278894" trial_seeds="10993741453748817083">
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
  <entry stage="2" rank="4" fitness="97.56385234380708" generation="3" index="2" scene="corridor" terrain="rough" map_seed="3845218701852278894" trial_seeds="10993741453748817083">
    <genome version="2">
      <lrf orientation="5" range="236" threshold="128" />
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
  <entry stage="2" rank="5" fitness="84.71093074736686" generation="7" index="97" scene="corridor" terrain="rough" map_seed="2775465358432433523" trial_seeds="12473799571663228226">
    <genome version="2">
      <lrf orientation="5" range="236" threshold="219" />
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
                  <sub>
                    <pi />
                    <time />
                  </sub>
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
  <entry stage="2" rank="6" fitness="84.71093074736686" generation="7" index="101" scene="corridor" terrain="rough" map_seed="2775465358432433523" trial_seeds="12473799571663228226">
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
                  <sub>
                    <pi />
                    <time />
                  </sub>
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
  <entry stage="2" rank="7" fitness="81.29233518548803" generation="9" index="192" scene="corridor" terrain="rough" map_seed="3790974056985711481" trial_seeds="1933807997183676237">
    <genome version="2">
      <lrf orientation="5" range="236" threshold="226" />
      <horizontal>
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
      </horizontal>
      <vertical>
        <div>
          <cos>
            <pi />
          </cos>
          <div>
            <const value="1.0466865090349542" />
            <adf />
          </div>
        </div>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="8" fitness="78.13036683282697" generation="0" index="5" scene="corridor" terrain="smooth" map_seed="1" trial_seeds="3705456263537529844">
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
  <entry stage="2" rank="9" fitness="74.51317037756654" generation="8" index="18" scene="corridor" terrain="rough" map_seed="7936794620290395977" trial_seeds="3153136421472655416">
    <genome version="2">
      <lrf orientation="44" range="129" threshold="11" />
      <horizontal>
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
      </horizontal>
      <vertical>
        <sub>
          <div>
            <adf />
            <pi />
          </div>
          <sin>
            <segment_id />
          </sin>
        </sub>
      </vertical>
    </genome>
  </entry>
</hall_of_fame>
