<?xml version="1.0" encoding="UTF-8"?>
<genomes version="2">
  <genome version="2" fitness="77.44563179770313" recorded_fitness="92.04022567033729" label="stage 1 generation 32; fitness: mean of 1 trials on the plain, trial seeds 12933899246322441857">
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
  <genome version="2" fitness="68.19666831525988" recorded_fitness="106.23664617369802" label="stage 1 generation 33; fitness: mean of 1 trials on the plain, trial seeds 12933899246322441857">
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
  <genome version="2" fitness="66.43970556126942" recorded_fitness="122.29990603637174" label="stage 1 generation 39; fitness: mean of 1 trials on the plain, trial seeds 12933899246322441857">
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
  <genome version="2" fitness="63.22282442427123" recorded_fitness="101.53032937175097" label="stage 1 generation 33; fitness: mean of 1 trials on the plain, trial seeds 12933899246322441857">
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
  <genome version="2" fitness="33.90454894652061" recorded_fitness="134.1544593540668" label="stage 1 generation 36; fitness: mean of 1 trials on the plain, trial seeds 12933899246322441857">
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
  <genome version="2" fitness="16.555491918978777" recorded_fitness="148.23536522106713" label="stage 1 generation 38; fitness: mean of 1 trials on the plain, trial seeds 12933899246322441857">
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
</genomes>
