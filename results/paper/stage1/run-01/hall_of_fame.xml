<?xml version="1.0" encoding="UTF-8"?>
<hall_of_fame version="1" size="10" aggregate="mean">
  <entry stage="1" rank="0" fitness="211.73882625169853" generation="32" index="100" scene="plain" terrain="smooth" map_seed="1" trial_seeds="8888732044363910719">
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
                          <add>
                            <sin>
                              <const value="0.5653699804066188" />
                            </sin>
                            <pi />
                          </add>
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
              <const value="0.6970208790524262" />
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
            <sin>
              <mul>
                <const value="1.4796326093955108" />
                <const value="0.3640736632309485" />
              </mul>
            </sin>
          </sub>
        </sin>
      </vertical>
    </genome>
  </entry>
  <entry stage="1" rank="1" fitness="148.23536522106713" generation="38" index="126" scene="plain" terrain="smooth" map_seed="1" trial_seeds="17979596582367588605">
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
  <entry stage="1" rank="2" fitness="134.1544593540668" generation="36" index="89" scene="plain" terrain="smooth" map_seed="1" trial_seeds="14217405329214783792">
    <genome version="2">
      <lrf orientation="125" range="17" threshold="207" />
      <horizontal>
        <sin>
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
                      <add>
                        <const value="1.001692278389472" />
                        <sin>
                          <sub>
                            <pi />
                            <add>
                              <const value="1.001692278389472" />
                              <const value="0.6079170419909803" />
                            </add>
                          </sub>
                        </sin>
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
                    </sub>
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
        </sin>
      </horizontal>
      <vertical>
        <sub>
          <mul>
            <sin>
              <mul>
                <cos>
                  <sin>
                    <time />
                  </sin>
                </cos>
                <mul>
                  <cos>
                    <pi />
                  </cos>
                  <sin>
                    <pi />
                  </sin>
                </mul>
              </mul>
            </sin>
            <cos>
              <mul>
                <sin>
                  <sub>
                    <mul>
                      <pi />
                      <time />
                    </mul>
                    <pi />
                  </sub>
                </sin>
                <time />
              </mul>
            </cos>
          </mul>
          <adf />
        </sub>
      </vertical>
    </genome>
  </entry>
  <entry stage="1" rank="3" fitness="122.29990603637174" generation="39" index="174" scene="plain" terrain="smooth" map_seed="1" trial_seeds="17565828606467323228">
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
        <sin>
          <sub>
            <sub>
              <const value="0.6970208790524262" />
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
            </sub>
            <sin>
              <mul>
                <const value="1.4796326093955108" />
                <const value="0.3640736632309485" />
              </mul>
            </sin>
          </sub>
        </sin>
      </vertical>
    </genome>
  </entry>
  <entry stage="1" rank="4" fitness="106.23664617369802" generation="33" index="34" scene="plain" terrain="smooth" map_seed="1" trial_seeds="1871064451499584938">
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
  <entry stage="1" rank="5" fitness="102.97939546828427" generation="37" index="174" scene="plain" terrain="smooth" map_seed="1" trial_seeds="17375458102708293200">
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
        <sin>
          <sub>
            <sub>
              <const value="0.6970208790524262" />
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
            <sin>
              <mul>
                <const value="1.4796326093955108" />
                <const value="0.3640736632309485" />
              </mul>
            </sin>
          </sub>
        </sin>
      </vertical>
    </genome>
  </entry>
  <entry stage="1" rank="6" fitness="101.53032937175097" generation="33" index="103" scene="plain" terrain="smooth" map_seed="1" trial_seeds="1871064451499584938">
    <genome version="2">
      <lrf orientation="164" range="24" threshold="138" />
      <horizontal>
        <sin>
          <sub>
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
                          <add>
                            <const value="1.5179513392046657" />
                            <segment_id />
                          </add>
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
        <cos>
          <div>
            <pi />
            <const value="0.6970208790524262" />
          </div>
        </cos>
      </vertical>
    </genome>
  </entry>
  <entry stage="1" rank="7" fitness="100.70625189437882" generation="38" index="158" scene="plain" terrain="smooth" map_seed="1" trial_seeds="17979596582367588605">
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
        <sin>
          <sub>
            <sub>
              <const value="0.6970208790524262" />
              <sub>
                <mul>
                  <const value="0.039588432306258525" />
                  <segment_id />
                </mul>
                <adf />
              </sub>
            </sub>
            <sin>
              <mul>
                <const value="1.4796326093955108" />
                <const value="0.3640736632309485" />
              </mul>
            </sin>
          </sub>
        </sin>
      </vertical>
    </genome>
  </entry>
  <entry stage="1" rank="8" fitness="94.50734244741072" generation="36" index="34" scene="plain" terrain="smooth" map_seed="1" trial_seeds="14217405329214783792">
    <genome version="2">
      <lrf orientation="125" range="17" threshold="207" />
      <horizontal>
        <cos>
          <sub>
            <sub>
              <add>
                <const value="1.655539333850772" />
                <time />
              </add>
              <mul>
                <time />
                <const value="0.9030028439326192" />
              </mul>
            </sub>
            <add>
              <segment_id />
              <time />
            </add>
          </sub>
        </cos>
      </horizontal>
      <vertical>
        <sub>
          <mul>
            <sin>
              <sub>
                <time />
                <mul>
                  <sin>
                    <sub>
                      <time />
                      <cos>
                        <pi />
                      </cos>
                    </sub>
                  </sin>
                  <sub>
                    <sub>
                      <cos>
                        <time />
                      </cos>
                      <sub>
                        <time />
                        <adf />
                      </sub>
                    </sub>
                    <adf />
                  </sub>
                </mul>
              </sub>
            </sin>
            <sub>
              <mul>
                <sin>
                  <sin>
                    <time />
                  </sin>
                </sin>
                <cos>
                  <mul>
                    <sin>
                      <sub>
                        <mul>
                          <pi />
                          <time />
                        </mul>
                        <pi />
                      </sub>
                    </sin>
                    <time />
                  </mul>
                </cos>
              </mul>
              <adf />
            </sub>
          </mul>
          <adf />
        </sub>
      </vertical>
    </genome>
  </entry>
  <entry stage="1" rank="9" fitness="92.04022567033729" generation="32" index="38" scene="plain" terrain="smooth" map_seed="1" trial_seeds="8888732044363910719">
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
</hall_of_fame>
