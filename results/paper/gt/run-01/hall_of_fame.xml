<?xml version="1.0" encoding="UTF-8"?>
<hall_of_fame version="1" size="10" aggregate="mean">
  <entry stage="2" rank="0" fitness="120" generation="0" index="2" scene="corridor" terrain="smooth" map_seed="1" trial_seeds="12431507848694835653">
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
  <entry stage="2" rank="1" fitness="119.22496622595192" generation="0" index="89" scene="corridor" terrain="smooth" map_seed="1" trial_seeds="12431507848694835653">
    <genome version="2">
      <lrf orientation="89" range="42" threshold="254" />
      <horizontal>
        <add>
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
          <mul>
            <lrf />
            <sub>
              <div>
                <segment_id />
                <time />
              </div>
              <cos>
                <add>
                  <sub>
                    <mul>
                      <cos>
                        <sub>
                          <add>
                            <div>
                              <lrf />
                              <time />
                            </div>
                            <pi />
                          </add>
                          <lrf />
                        </sub>
                      </cos>
                      <sin>
                        <mul>
                          <segment_id />
                          <segment_id />
                        </mul>
                      </sin>
                    </mul>
                    <mul>
                      <cos>
                        <const value="0.006302624174617577" />
                      </cos>
                      <div>
                        <const value="0.7014801412850091" />
                        <const value="0.21345712066856248" />
                      </div>
                    </mul>
                  </sub>
                  <add>
                    <sin>
                      <sub>
                        <mul>
                          <sin>
                            <segment_id />
                          </sin>
                          <div>
                            <cos>
                              <sub>
                                <sub>
                                  <time />
                                  <lrf />
                                </sub>
                                <div>
                                  <segment_id />
                                  <mul>
                                    <pi />
                                    <pi />
                                  </mul>
                                </div>
                              </sub>
                            </cos>
                            <sin>
                              <div>
                                <mul>
                                  <mul>
                                    <segment_id />
                                    <pi />
                                  </mul>
                                  <segment_id />
                                </mul>
                                <sub>
                                  <const value="1.5591533591037432" />
                                  <time />
                                </sub>
                              </div>
                            </sin>
                          </div>
                        </mul>
                        <div>
                          <mul>
                            <segment_id />
                            <time />
                          </mul>
                          <sub>
                            <lrf />
                            <time />
                          </sub>
                        </div>
                      </sub>
                    </sin>
                    <div>
                      <sub>
                        <pi />
                        <time />
                      </sub>
                      <sub>
                        <segment_id />
                        <pi />
                      </sub>
                    </div>
                  </add>
                </add>
              </cos>
            </sub>
          </mul>
        </add>
      </horizontal>
      <vertical>
        <sub>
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
          <mul>
            <lrf />
            <mul>
              <time />
              <cos>
                <add>
                  <div>
                    <sin>
                      <adf />
                    </sin>
                    <add>
                      <add>
                        <cos>
                          <sin>
                            <mul>
                              <lrf />
                              <add>
                                <sin>
                                  <time />
                                </sin>
                                <adf />
                              </add>
                            </mul>
                          </sin>
                        </cos>
                        <sin>
                          <sub>
                            <time />
                            <lrf />
                          </sub>
                        </sin>
                      </add>
                      <time />
                    </add>
                  </div>
                  <sin>
                    <segment_id />
                  </sin>
                </add>
              </cos>
            </mul>
          </mul>
        </sub>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="2" fitness="101.98168630042942" generation="0" index="61" scene="corridor" terrain="smooth" map_seed="1" trial_seeds="12431507848694835653">
    <genome version="2">
      <lrf orientation="102" range="123" threshold="197" />
      <horizontal>
        <sub>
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
          <mul>
            <lrf />
            <sub>
              <add>
                <lrf />
                <time />
              </add>
              <div>
                <sin>
                  <time />
                </sin>
                <add>
                  <cos>
                    <mul>
                      <const value="0.9014189965117505" />
                      <lrf />
                    </mul>
                  </cos>
                  <sin>
                    <sub>
                      <sin>
                        <time />
                      </sin>
                      <div>
                        <cos>
                          <segment_id />
                        </cos>
                        <div>
                          <lrf />
                          <const value="0.9684027024822652" />
                        </div>
                      </div>
                    </sub>
                  </sin>
                </add>
              </div>
            </sub>
          </mul>
        </sub>
      </horizontal>
      <vertical>
        <sub>
          <add>
            <sin>
              <pi />
            </sin>
            <adf />
          </add>
          <mul>
            <lrf />
            <div>
              <const value="0.923557019046167" />
              <mul>
                <cos>
                  <adf />
                </cos>
                <segment_id />
              </mul>
            </div>
          </mul>
        </sub>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="3" fitness="94.79501739929599" generation="0" index="161" scene="corridor" terrain="smooth" map_seed="1" trial_seeds="12431507848694835653">
    <genome version="2">
      <lrf orientation="11" range="27" threshold="191" />
      <horizontal>
        <sub>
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
          <mul>
            <lrf />
            <sub>
              <const value="1.2003206067862715" />
              <cos>
                <add>
                  <div>
                    <add>
                      <cos>
                        <mul>
                          <div>
                            <div>
                              <segment_id />
                              <const value="1.4844604952533902" />
                            </div>
                            <segment_id />
                          </div>
                          <segment_id />
                        </mul>
                      </cos>
                      <sin>
                        <mul>
                          <time />
                          <lrf />
                        </mul>
                      </sin>
                    </add>
                    <add>
                      <cos>
                        <lrf />
                      </cos>
                      <mul>
                        <lrf />
                        <segment_id />
                      </mul>
                    </add>
                  </div>
                  <mul>
                    <sin>
                      <mul>
                        <div>
                          <sin>
                            <time />
                          </sin>
                          <mul>
                            <cos>
                              <add>
                                <mul>
                                  <time />
                                  <segment_id />
                                </mul>
                                <div>
                                  <const value="1.2626145547549246" />
                                  <sub>
                                    <lrf />
                                    <segment_id />
                                  </sub>
                                </div>
                              </add>
                            </cos>
                            <sin>
                              <sub>
                                <mul>
                                  <mul>
                                    <time />
                                    <segment_id />
                                  </mul>
                                  <segment_id />
                                </mul>
                                <div>
                                  <const value="0.6543904252635795" />
                                  <pi />
                                </div>
                              </sub>
                            </sin>
                          </mul>
                        </div>
                        <mul>
                          <add>
                            <segment_id />
                            <time />
                          </add>
                          <add>
                            <const value="0.7953097625741656" />
                            <lrf />
                          </add>
                        </mul>
                      </mul>
                    </sin>
                    <mul>
                      <sub>
                        <segment_id />
                        <pi />
                      </sub>
                      <div>
                        <time />
                        <const value="0.8264743392514209" />
                      </div>
                    </mul>
                  </mul>
                </add>
              </cos>
            </sub>
          </mul>
        </sub>
      </horizontal>
      <vertical>
        <add>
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
          <mul>
            <lrf />
            <mul>
              <const value="1.037661958702407" />
              <cos>
                <div>
                  <add>
                    <sin>
                      <lrf />
                    </sin>
                    <mul>
                      <add>
                        <cos>
                          <sin>
                            <sub>
                              <lrf />
                              <mul>
                                <sin>
                                  <lrf />
                                </sin>
                                <adf />
                              </mul>
                            </sub>
                          </sin>
                        </cos>
                        <sin>
                          <sub>
                            <lrf />
                            <lrf />
                          </sub>
                        </sin>
                      </add>
                      <segment_id />
                    </mul>
                  </add>
                  <sin>
                    <time />
                  </sin>
                </div>
              </cos>
            </mul>
          </mul>
        </add>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="4" fitness="85.15768230025128" generation="0" index="127" scene="corridor" terrain="smooth" map_seed="1" trial_seeds="12431507848694835653">
    <genome version="2">
      <lrf orientation="230" range="90" threshold="156" />
      <horizontal>
        <add>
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
          <mul>
            <lrf />
            <mul>
              <pi />
              <div>
                <sin>
                  <time />
                </sin>
                <div>
                  <cos>
                    <mul>
                      <segment_id />
                      <const value="1.2615179714116118" />
                    </mul>
                  </cos>
                  <sin>
                    <sub>
                      <sin>
                        <lrf />
                      </sin>
                      <div>
                        <cos>
                          <const value="0.8090872709038028" />
                        </cos>
                        <sub>
                          <pi />
                          <lrf />
                        </sub>
                      </div>
                    </sub>
                  </sin>
                </div>
              </div>
            </mul>
          </mul>
        </add>
      </horizontal>
      <vertical>
        <add>
          <add>
            <sin>
              <pi />
            </sin>
            <adf />
          </add>
          <mul>
            <lrf />
            <sub>
              <lrf />
              <sub>
                <cos>
                  <time />
                </cos>
                <pi />
              </sub>
            </sub>
          </mul>
        </add>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="5" fitness="82.4713441707436" generation="0" index="14" scene="corridor" terrain="smooth" map_seed="1" trial_seeds="12431507848694835653">
    <genome version="2">
      <lrf orientation="107" range="175" threshold="220" />
      <horizontal>
        <add>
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
          <mul>
            <lrf />
            <add>
              <lrf />
              <cos>
                <mul>
                  <sub>
                    <div>
                      <cos>
                        <mul>
                          <mul>
                            <sub>
                              <time />
                              <time />
                            </sub>
                            <pi />
                          </mul>
                          <segment_id />
                        </mul>
                      </cos>
                      <sin>
                        <div>
                          <const value="0.2356922211101513" />
                          <lrf />
                        </div>
                      </sin>
                    </div>
                    <mul>
                      <cos>
                        <const value="1.729864064719015" />
                      </cos>
                      <div>
                        <const value="0.6647277862363365" />
                        <const value="1.9613552397988454" />
                      </div>
                    </mul>
                  </sub>
                  <sub>
                    <sin>
                      <mul>
                        <add>
                          <sin>
                            <lrf />
                          </sin>
                          <add>
                            <cos>
                              <mul>
                                <sub>
                                  <const value="0.10771198712403907" />
                                  <pi />
                                </sub>
                                <div>
                                  <time />
                                  <div>
                                    <time />
                                    <lrf />
                                  </div>
                                </div>
                              </mul>
                            </cos>
                            <sin>
                              <cos>
                                <pi />
                              </cos>
                            </sin>
                          </add>
                        </add>
                        <div>
                          <add>
                            <time />
                            <time />
                          </add>
                          <div>
                            <const value="1.3051226749802214" />
                            <segment_id />
                          </div>
                        </div>
                      </mul>
                    </sin>
                    <div>
                      <lrf />
                      <segment_id />
                    </div>
                  </sub>
                </mul>
              </cos>
            </add>
          </mul>
        </add>
      </horizontal>
      <vertical>
        <add>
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
          <mul>
            <lrf />
            <mul>
              <sub>
                <time />
                <adf />
              </sub>
              <cos>
                <mul>
                  <add>
                    <time />
                    <mul>
                      <sub>
                        <cos>
                          <sin>
                            <mul>
                              <adf />
                              <mul>
                                <sin>
                                  <time />
                                </sin>
                                <adf />
                              </mul>
                            </mul>
                          </sin>
                        </cos>
                        <sin>
                          <add>
                            <cos>
                              <cos>
                                <add>
                                  <div>
                                    <div>
                                      <lrf />
                                      <adf />
                                    </div>
                                    <segment_id />
                                  </div>
                                  <sin>
                                    <const value="0.18990895617874193" />
                                  </sin>
                                </add>
                              </cos>
                            </cos>
                            <segment_id />
                          </add>
                        </sin>
                      </sub>
                      <time />
                    </mul>
                  </add>
                  <cos>
                    <sub>
                      <segment_id />
                      <adf />
                    </sub>
                  </cos>
                </mul>
              </cos>
            </mul>
          </mul>
        </add>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="6" fitness="81.82493173775335" generation="0" index="71" scene="corridor" terrain="smooth" map_seed="1" trial_seeds="12431507848694835653">
    <genome version="2">
      <lrf orientation="142" range="153" threshold="176" />
      <horizontal>
        <add>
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
          <mul>
            <lrf />
            <mul>
              <cos>
                <lrf />
              </cos>
              <cos>
                <add>
                  <div>
                    <mul>
                      <cos>
                        <sub>
                          <mul>
                            <div>
                              <pi />
                              <segment_id />
                            </div>
                            <pi />
                          </mul>
                          <lrf />
                        </sub>
                      </cos>
                      <sin>
                        <sub>
                          <time />
                          <pi />
                        </sub>
                      </sin>
                    </mul>
                    <add>
                      <cos>
                        <const value="1.8333484274564027" />
                      </cos>
                      <div>
                        <lrf />
                        <segment_id />
                      </div>
                    </add>
                  </div>
                  <add>
                    <sin>
                      <div>
                        <div>
                          <sin>
                            <time />
                          </sin>
                          <mul>
                            <cos>
                              <add>
                                <mul>
                                  <time />
                                  <pi />
                                </mul>
                                <mul>
                                  <time />
                                  <mul>
                                    <pi />
                                    <lrf />
                                  </mul>
                                </mul>
                              </add>
                            </cos>
                            <sin>
                              <sub>
                                <div>
                                  <sub>
                                    <pi />
                                    <segment_id />
                                  </sub>
                                  <pi />
                                </div>
                                <div>
                                  <const value="0.09239364991903787" />
                                  <time />
                                </div>
                              </sub>
                            </sin>
                          </mul>
                        </div>
                        <div>
                          <mul>
                            <segment_id />
                            <const value="0.33348628087222654" />
                          </mul>
                          <add>
                            <time />
                            <segment_id />
                          </add>
                        </div>
                      </div>
                    </sin>
                    <mul>
                      <div>
                        <pi />
                        <segment_id />
                      </div>
                      <div>
                        <const value="1.7646789444476074" />
                        <time />
                      </div>
                    </mul>
                  </add>
                </add>
              </cos>
            </mul>
          </mul>
        </add>
      </horizontal>
      <vertical>
        <add>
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
          <mul>
            <lrf />
            <mul>
              <adf />
              <cos>
                <div>
                  <div>
                    <sin>
                      <adf />
                    </sin>
                    <div>
                      <add>
                        <cos>
                          <sin>
                            <mul>
                              <segment_id />
                              <mul>
                                <sin>
                                  <time />
                                </sin>
                                <time />
                              </mul>
                            </mul>
                          </sin>
                        </cos>
                        <sin>
                          <div>
                            <const value="0.6203481287632573" />
                            <adf />
                          </div>
                        </sin>
                      </add>
                      <time />
                    </div>
                  </div>
                  <sin>
                    <const value="1.9610569671600373" />
                  </sin>
                </div>
              </cos>
            </mul>
          </mul>
        </add>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="7" fitness="78.48798970563927" generation="0" index="159" scene="corridor" terrain="smooth" map_seed="1" trial_seeds="12431507848694835653">
    <genome version="2">
      <lrf orientation="131" range="66" threshold="66" />
      <horizontal>
        <add>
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
          <mul>
            <lrf />
            <div>
              <div>
                <const value="0.09510529560554448" />
                <pi />
              </div>
              <cos>
                <add>
                  <div>
                    <sin>
                      <pi />
                    </sin>
                    <mul>
                      <cos>
                        <lrf />
                      </cos>
                      <div>
                        <time />
                        <segment_id />
                      </div>
                    </mul>
                  </div>
                  <add>
                    <sin>
                      <sub>
                        <div>
                          <sin>
                            <segment_id />
                          </sin>
                          <add>
                            <cos>
                              <sub>
                                <sub>
                                  <time />
                                  <pi />
                                </sub>
                                <mul>
                                  <segment_id />
                                  <time />
                                </mul>
                              </sub>
                            </cos>
                            <sin>
                              <div>
                                <sin>
                                  <pi />
                                </sin>
                                <mul>
                                  <cos>
                                    <lrf />
                                  </cos>
                                  <mul>
                                    <pi />
                                    <pi />
                                  </mul>
                                </mul>
                              </div>
                            </sin>
                          </add>
                        </div>
                        <div>
                          <sub>
                            <segment_id />
                            <segment_id />
                          </sub>
                          <add>
                            <time />
                            <pi />
                          </add>
                        </div>
                      </sub>
                    </sin>
                    <add>
                      <sub>
                        <lrf />
                        <lrf />
                      </sub>
                      <sub>
                        <lrf />
                        <time />
                      </sub>
                    </add>
                  </add>
                </add>
              </cos>
            </div>
          </mul>
        </add>
      </horizontal>
      <vertical>
        <sub>
          <cos>
            <div>
              <pi />
              <const value="0.6970208790524262" />
            </div>
          </cos>
          <mul>
            <lrf />
            <mul>
              <sin>
                <adf />
              </sin>
              <sin>
                <sub>
                  <segment_id />
                  <time />
                </sub>
              </sin>
            </mul>
          </mul>
        </sub>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="8" fitness="78.40850231228059" generation="0" index="158" scene="corridor" terrain="smooth" map_seed="1" trial_seeds="12431507848694835653">
    <genome version="2">
      <lrf orientation="102" range="213" threshold="190" />
      <horizontal>
        <sub>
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
          <mul>
            <lrf />
            <mul>
              <const value="0.3494239316578769" />
              <cos>
                <div>
                  <mul>
                    <add>
                      <cos>
                        <sub>
                          <mul>
                            <div>
                              <time />
                              <lrf />
                            </div>
                            <lrf />
                          </mul>
                          <lrf />
                        </sub>
                      </cos>
                      <sin>
                        <div>
                          <lrf />
                          <pi />
                        </div>
                      </sin>
                    </add>
                    <add>
                      <cos>
                        <const value="1.0605602709624857" />
                      </cos>
                      <div>
                        <const value="1.884327381808056" />
                        <const value="0.6459576557085354" />
                      </div>
                    </add>
                  </mul>
                  <add>
                    <sin>
                      <mul>
                        <add>
                          <sin>
                            <segment_id />
                          </sin>
                          <div>
                            <cos>
                              <add>
                                <mul>
                                  <time />
                                  <segment_id />
                                </mul>
                                <div>
                                  <time />
                                  <div>
                                    <pi />
                                    <lrf />
                                  </div>
                                </div>
                              </add>
                            </cos>
                            <sin>
                              <cos>
                                <lrf />
                              </cos>
                            </sin>
                          </div>
                        </add>
                        <add>
                          <sub>
                            <time />
                            <lrf />
                          </sub>
                          <add>
                            <const value="1.7142927747817513" />
                            <lrf />
                          </add>
                        </add>
                      </mul>
                    </sin>
                    <div>
                      <lrf />
                      <lrf />
                    </div>
                  </add>
                </div>
              </cos>
            </mul>
          </mul>
        </sub>
      </horizontal>
      <vertical>
        <add>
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
          <mul>
            <lrf />
            <div>
              <adf />
              <cos>
                <mul>
                  <mul>
                    <adf />
                    <div>
                      <sub>
                        <cos>
                          <sin>
                            <mul>
                              <segment_id />
                              <mul>
                                <sin>
                                  <const value="0.8996457536495224" />
                                </sin>
                                <segment_id />
                              </mul>
                            </mul>
                          </sin>
                        </cos>
                        <sin>
                          <sub>
                            <cos>
                              <cos>
                                <sub>
                                  <add>
                                    <div>
                                      <pi />
                                      <time />
                                    </div>
                                    <pi />
                                  </add>
                                  <sin>
                                    <segment_id />
                                  </sin>
                                </sub>
                              </cos>
                            </cos>
                            <adf />
                          </sub>
                        </sin>
                      </sub>
                      <const value="1.2061695897243503" />
                    </div>
                  </mul>
                  <cos>
                    <add>
                      <time />
                      <lrf />
                    </add>
                  </cos>
                </mul>
              </cos>
            </div>
          </mul>
        </add>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="9" fitness="77.38011307821449" generation="0" index="143" scene="corridor" terrain="smooth" map_seed="1" trial_seeds="12431507848694835653">
    <genome version="2">
      <lrf orientation="118" range="252" threshold="82" />
      <horizontal>
        <add>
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
          <mul>
            <lrf />
            <sub>
              <const value="0.22844353232912162" />
              <cos>
                <add>
                  <mul>
                    <add>
                      <cos>
                        <sub>
                          <div>
                            <sub>
                              <time />
                              <segment_id />
                            </sub>
                            <time />
                          </div>
                          <segment_id />
                        </sub>
                      </cos>
                      <sin>
                        <add>
                          <lrf />
                          <pi />
                        </add>
                      </sin>
                    </add>
                    <div>
                      <cos>
                        <time />
                      </cos>
                      <mul>
                        <pi />
                        <lrf />
                      </mul>
                    </div>
                  </mul>
                  <mul>
                    <sin>
                      <mul>
                        <mul>
                          <sin>
                            <time />
                          </sin>
                          <add>
                            <cos>
                              <mul>
                                <sub>
                                  <lrf />
                                  <segment_id />
                                </sub>
                                <mul>
                                  <time />
                                  <sub>
                                    <segment_id />
                                    <segment_id />
                                  </sub>
                                </mul>
                              </mul>
                            </cos>
                            <sin>
                              <div>
                                <add>
                                  <mul>
                                    <time />
                                    <time />
                                  </mul>
                                  <pi />
                                </add>
                                <mul>
                                  <lrf />
                                  <time />
                                </mul>
                              </div>
                            </sin>
                          </add>
                        </mul>
                        <div>
                          <add>
                            <time />
                            <const value="0.5423005552786941" />
                          </add>
                          <div>
                            <const value="1.200610132938547" />
                            <lrf />
                          </div>
                        </div>
                      </mul>
                    </sin>
                    <div>
                      <div>
                        <segment_id />
                        <lrf />
                      </div>
                      <div>
                        <const value="0.8064128351052882" />
                        <lrf />
                      </div>
                    </div>
                  </mul>
                </add>
              </cos>
            </sub>
          </mul>
        </add>
      </horizontal>
      <vertical>
        <add>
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
          <mul>
            <lrf />
            <mul>
              <sin>
                <const value="0.7132451818328724" />
              </sin>
              <cos>
                <add>
                  <div>
                    <sin>
                      <segment_id />
                    </sin>
                    <mul>
                      <div>
                        <cos>
                          <sin>
                            <sub>
                              <const value="0.038316399235562404" />
                              <add>
                                <sin>
                                  <lrf />
                                </sin>
                                <time />
                              </add>
                            </sub>
                          </sin>
                        </cos>
                        <sin>
                          <div>
                            <pi />
                            <adf />
                          </div>
                        </sin>
                      </div>
                      <segment_id />
                    </mul>
                  </div>
                  <sin>
                    <const value="0.5657273193850452" />
                  </sin>
                </add>
              </cos>
            </mul>
          </mul>
        </add>
      </vertical>
    </genome>
  </entry>
</hall_of_fame>
