<?xml version="1.0" encoding="UTF-8"?>
<hall_of_fame version="1" size="10" aggregate="mean">
  <entry stage="2" rank="0" fitness="120" generation="1" index="161" scene="corridor" terrain="smooth" map_seed="1" trial_seeds="12142734844695989571">
    <genome version="2">
      <lrf orientation="164" range="24" threshold="138" />
      <horizontal>
        <sin>
          <sub>
            <add>
              <sub>
                <sin>
                  <div>
                    <sub>
                      <mul>
                        <const value="0.3449907616631849" />
                        <pi />
                      </mul>
                      <const value="1.9135103223181849" />
                    </sub>
                    <const value="0.11627548395982257" />
                  </div>
                </sin>
                <cos>
                  <div>
                    <const value="1.1091318395633398" />
                    <const value="1.0459947488053019" />
                  </div>
                </cos>
              </sub>
              <sub>
                <sin>
                  <pi />
                </sin>
                <add>
                  <segment_id />
                  <time />
                </add>
              </sub>
            </add>
            <div>
              <add>
                <pi />
                <segment_id />
              </add>
              <sub>
                <mul>
                  <time />
                  <const value="0.9030028439326192" />
                </mul>
                <add>
                  <pi />
                  <segment_id />
                </add>
              </sub>
            </div>
          </sub>
        </sin>
      </horizontal>
      <vertical>
        <sin>
          <sub>
            <sub>
              <cos>
                <pi />
              </cos>
              <sub>
                <mul>
                  <sin>
                    <cos>
                      <div>
                        <pi />
                        <div>
                          <cos>
                            <segment_id />
                          </cos>
                          <pi />
                        </div>
                      </div>
                    </cos>
                  </sin>
                  <cos>
                    <mul>
                      <adf />
                      <pi />
                    </mul>
                  </cos>
                </mul>
                <adf />
              </sub>
            </sub>
            <cos>
              <pi />
            </cos>
          </sub>
        </sin>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="1" fitness="81.80904022558026" generation="1" index="2" scene="corridor" terrain="smooth" map_seed="1" trial_seeds="12142734844695989571">
    <genome version="2">
      <lrf orientation="125" range="17" threshold="207" />
      <horizontal>
        <sub>
          <cos>
            <const value="1.655539333850772" />
          </cos>
          <sub>
            <sin>
              <div>
                <pi />
                <segment_id />
              </div>
            </sin>
            <cos>
              <add>
                <cos>
                  <const value="1.655539333850772" />
                </cos>
                <sub>
                  <sin>
                    <pi />
                  </sin>
                  <add>
                    <segment_id />
                    <time />
                  </add>
                </sub>
              </add>
            </cos>
          </sub>
        </sub>
      </horizontal>
      <vertical>
        <add>
          <sin>
            <pi />
          </sin>
          <adf />
        </add>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="2" fitness="81.80904022558026" generation="1" index="137" scene="corridor" terrain="smooth" map_seed="1" trial_seeds="12142734844695989571">
    <genome version="2">
      <lrf orientation="125" range="17" threshold="72" />
      <horizontal>
        <sub>
          <cos>
            <const value="1.655539333850772" />
          </cos>
          <sub>
            <sin>
              <div>
                <pi />
                <segment_id />
              </div>
            </sin>
            <cos>
              <add>
                <cos>
                  <const value="1.655539333850772" />
                </cos>
                <sub>
                  <sin>
                    <pi />
                  </sin>
                  <add>
                    <segment_id />
                    <time />
                  </add>
                </sub>
              </add>
            </cos>
          </sub>
        </sub>
      </horizontal>
      <vertical>
        <add>
          <sin>
            <pi />
          </sin>
          <adf />
        </add>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="3" fitness="80.42135181010072" generation="1" index="63" scene="corridor" terrain="smooth" map_seed="1" trial_seeds="12142734844695989571">
    <genome version="2">
      <lrf orientation="164" range="24" threshold="138" />
      <horizontal>
        <sin>
          <sub>
            <add>
              <sub>
                <sin>
                  <div>
                    <sub>
                      <mul>
                        <const value="0.3449907616631849" />
                        <pi />
                      </mul>
                      <const value="1.9135103223181849" />
                    </sub>
                    <const value="0.11627548395982257" />
                  </div>
                </sin>
                <cos>
                  <mul>
                    <pi />
                    <const value="0.35883468422241616" />
                  </mul>
                </cos>
              </sub>
              <sub>
                <sin>
                  <pi />
                </sin>
                <add>
                  <segment_id />
                  <time />
                </add>
              </sub>
            </add>
            <div>
              <cos>
                <add>
                  <sub>
                    <cos>
                      <const value="1.655539333850772" />
                    </cos>
                    <sub>
                      <sin>
                        <div>
                          <div>
                            <pi />
                            <const value="0.16341257465681025" />
                          </div>
                          <sub>
                            <pi />
                            <add>
                              <const value="1.001692278389472" />
                              <const value="0.6079170419909803" />
                            </add>
                          </sub>
                        </div>
                      </sin>
                      <cos>
                        <sin>
                          <const value="0.5653699804066188" />
                        </sin>
                      </cos>
                    </sub>
                  </sub>
                  <sub>
                    <div>
                      <pi />
                      <pi />
                    </div>
                    <mul>
                      <pi />
                      <const value="0.6279134879915615" />
                    </mul>
                  </sub>
                </add>
              </cos>
              <mul>
                <pi />
                <const value="0.6279134879915615" />
              </mul>
            </div>
          </sub>
        </sin>
      </horizontal>
      <vertical>
        <sub>
          <mul>
            <sin>
              <cos>
                <div>
                  <pi />
                  <div>
                    <cos>
                      <segment_id />
                    </cos>
                    <pi />
                  </div>
                </div>
              </cos>
            </sin>
            <cos>
              <mul>
                <sin>
                  <sin>
                    <mul>
                      <mul>
                        <add>
                          <adf />
                          <segment_id />
                        </add>
                        <time />
                      </mul>
                      <cos>
                        <pi />
                      </cos>
                    </mul>
                  </sin>
                </sin>
                <pi />
              </mul>
            </cos>
          </mul>
          <adf />
        </sub>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="4" fitness="55.96767735162607" generation="0" index="5" scene="corridor" terrain="smooth" map_seed="1" trial_seeds="10283408661659171813">
    <genome version="2">
      <lrf orientation="164" range="24" threshold="138" />
      <horizontal>
        <sin>
          <sub>
            <add>
              <sub>
                <sin>
                  <div>
                    <sub>
                      <mul>
                        <const value="0.3449907616631849" />
                        <pi />
                      </mul>
                      <const value="1.9135103223181849" />
                    </sub>
                    <const value="0.11627548395982257" />
                  </div>
                </sin>
                <cos>
                  <div>
                    <const value="1.1091318395633398" />
                    <const value="1.0459947488053019" />
                  </div>
                </cos>
              </sub>
              <sub>
                <sin>
                  <pi />
                </sin>
                <add>
                  <segment_id />
                  <time />
                </add>
              </sub>
            </add>
            <div>
              <cos>
                <add>
                  <sub>
                    <cos>
                      <const value="1.655539333850772" />
                    </cos>
                    <sub>
                      <sin>
                        <div>
                          <div>
                            <pi />
                            <const value="0.16341257465681025" />
                          </div>
                          <sub>
                            <pi />
                            <add>
                              <const value="1.001692278389472" />
                              <const value="0.6079170419909803" />
                            </add>
                          </sub>
                        </div>
                      </sin>
                      <cos>
                        <add>
                          <sub>
                            <add>
                              <const value="1.001692278389472" />
                              <const value="0.6079170419909803" />
                            </add>
                            <const value="0.926537007372193" />
                          </sub>
                          <add>
                            <pi />
                            <segment_id />
                          </add>
                        </add>
                      </cos>
                    </sub>
                  </sub>
                  <sub>
                    <div>
                      <pi />
                      <pi />
                    </div>
                    <mul>
                      <pi />
                      <const value="0.6279134879915615" />
                    </mul>
                  </sub>
                </add>
              </cos>
              <sub>
                <mul>
                  <time />
                  <const value="0.9030028439326192" />
                </mul>
                <add>
                  <pi />
                  <segment_id />
                </add>
              </sub>
            </div>
          </sub>
        </sin>
      </horizontal>
      <vertical>
        <sin>
          <sub>
            <sub>
              <cos>
                <pi />
              </cos>
              <sub>
                <mul>
                  <sin>
                    <cos>
                      <div>
                        <pi />
                        <div>
                          <cos>
                            <segment_id />
                          </cos>
                          <pi />
                        </div>
                      </div>
                    </cos>
                  </sin>
                  <cos>
                    <mul>
                      <adf />
                      <pi />
                    </mul>
                  </cos>
                </mul>
                <adf />
              </sub>
            </sub>
            <cos>
              <pi />
            </cos>
          </sub>
        </sin>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="5" fitness="40.98463256874431" generation="0" index="0" scene="corridor" terrain="smooth" map_seed="1" trial_seeds="10283408661659171813">
    <genome version="2">
      <lrf orientation="164" range="24" threshold="138" />
      <horizontal>
        <sin>
          <sub>
            <add>
              <mul>
                <add>
                  <const value="1.5179513392046657" />
                  <segment_id />
                </add>
                <sin>
                  <const value="0.5653699804066188" />
                </sin>
              </mul>
              <sub>
                <sin>
                  <pi />
                </sin>
                <add>
                  <segment_id />
                  <time />
                </add>
              </sub>
            </add>
            <div>
              <cos>
                <add>
                  <sub>
                    <cos>
                      <const value="1.655539333850772" />
                    </cos>
                    <sub>
                      <sin>
                        <div>
                          <mul>
                            <pi />
                            <time />
                          </mul>
                          <sub>
                            <sub>
                              <cos>
                                <const value="1.655539333850772" />
                              </cos>
                              <sub>
                                <sub>
                                  <time />
                                  <div>
                                    <pi />
                                    <const value="0.16341257465681025" />
                                  </div>
                                </sub>
                                <cos>
                                  <add>
                                    <const value="1.001692278389472" />
                                    <const value="0.6079170419909803" />
                                  </add>
                                </cos>
                              </sub>
                            </sub>
                            <add>
                              <segment_id />
                              <time />
                            </add>
                          </sub>
                        </div>
                      </sin>
                      <mul>
                        <pi />
                        <const value="0.6279134879915615" />
                      </mul>
                    </sub>
                  </sub>
                  <sub>
                    <div>
                      <pi />
                      <pi />
                    </div>
                    <div>
                      <const value="1.1091318395633398" />
                      <const value="1.0459947488053019" />
                    </div>
                  </sub>
                </add>
              </cos>
              <sub>
                <mul>
                  <time />
                  <const value="0.9030028439326192" />
                </mul>
                <add>
                  <pi />
                  <segment_id />
                </add>
              </sub>
            </div>
          </sub>
        </sin>
      </horizontal>
      <vertical>
        <div>
          <adf />
          <pi />
        </div>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="6" fitness="32.14358170331789" generation="0" index="103" scene="corridor" terrain="smooth" map_seed="1" trial_seeds="10283408661659171813">
    <genome version="2">
      <lrf orientation="48" range="165" threshold="185" />
      <horizontal>
        <mul>
          <div>
            <div>
              <cos>
                <const value="0.25203861525670046" />
              </cos>
              <mul>
                <lrf />
                <const value="1.2144272102928688" />
              </mul>
            </div>
            <mul>
              <sin>
                <time />
              </sin>
              <cos>
                <pi />
              </cos>
            </mul>
          </div>
          <sin>
            <sin>
              <div>
                <segment_id />
                <segment_id />
              </div>
            </sin>
          </sin>
        </mul>
      </horizontal>
      <vertical>
        <sub>
          <cos>
            <add>
              <add>
                <time />
                <const value="0.8828301524744118" />
              </add>
              <sub>
                <lrf />
                <segment_id />
              </sub>
            </add>
          </cos>
          <mul>
            <div>
              <cos>
                <adf />
              </cos>
              <sin>
                <lrf />
              </sin>
            </div>
            <sin>
              <add>
                <segment_id />
                <time />
              </add>
            </sin>
          </mul>
        </sub>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="7" fitness="32.055191399176806" generation="0" index="148" scene="corridor" terrain="smooth" map_seed="1" trial_seeds="10283408661659171813">
    <genome version="2">
      <lrf orientation="219" range="93" threshold="252" />
      <horizontal>
        <cos>
          <div>
            <div>
              <add>
                <lrf />
                <time />
              </add>
              <mul>
                <time />
                <const value="0.023814787937436188" />
              </mul>
            </div>
            <segment_id />
          </div>
        </cos>
      </horizontal>
      <vertical>
        <add>
          <cos>
            <mul>
              <const value="1.5869674035644332" />
              <segment_id />
            </mul>
          </cos>
          <sin>
            <time />
          </sin>
        </add>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="8" fitness="29.66651775694891" generation="1" index="191" scene="corridor" terrain="smooth" map_seed="1" trial_seeds="12142734844695989571">
    <genome version="2">
      <lrf orientation="183" range="130" threshold="33" />
      <horizontal>
        <add>
          <sub>
            <sin>
              <lrf />
            </sin>
            <mul>
              <lrf />
              <time />
            </mul>
          </sub>
          <add>
            <lrf />
            <pi />
          </add>
        </add>
      </horizontal>
      <vertical>
        <add>
          <div>
            <adf />
            <lrf />
          </div>
          <div>
            <time />
            <pi />
          </div>
        </add>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="9" fitness="28.163210248496366" generation="0" index="152" scene="corridor" terrain="smooth" map_seed="1" trial_seeds="10283408661659171813">
    <genome version="2">
      <lrf orientation="92" range="221" threshold="64" />
      <horizontal>
        <cos>
          <sub>
            <mul>
              <lrf />
              <time />
            </mul>
            <mul>
              <segment_id />
              <lrf />
            </mul>
          </sub>
        </cos>
      </horizontal>
      <vertical>
        <sub>
          <add>
            <mul>
              <segment_id />
              <segment_id />
            </mul>
            <add>
              <const value="0.40793771548502256" />
              <time />
            </add>
          </add>
          <sin>
            <sin>
              <pi />
            </sin>
          </sin>
        </sub>
      </vertical>
    </genome>
  </entry>
</hall_of_fame>
