<?xml version="1.0" encoding="UTF-8"?>
<genomes version="2">
  <genome version="2" fitness="247.88870659169154" recorded_fitness="224.42913605967885" label="from /work/main/results/paper/stage1/run-13/pool.xml: stage 1 generation 37; fitness: mean of 1 trials on the plain, trial seeds 12447250266895928976">
    <lrf orientation="158" range="103" threshold="248" />
    <horizontal>
      <div>
        <div>
          <add>
            <cos>
              <cos>
                <pi />
              </cos>
            </cos>
            <cos>
              <sin>
                <pi />
              </sin>
            </cos>
          </add>
          <sin>
            <sub>
              <segment_id />
              <time />
            </sub>
          </sin>
        </div>
        <sub>
          <div>
            <add>
              <mul>
                <cos>
                  <sin>
                    <sub>
                      <const value="1.880808765254049" />
                      <cos>
                        <time />
                      </cos>
                    </sub>
                  </sin>
                </cos>
                <const value="1.0093823025956392" />
              </mul>
              <sin>
                <div>
                  <sub>
                    <add>
                      <div>
                        <segment_id />
                        <pi />
                      </div>
                      <time />
                    </add>
                    <pi />
                  </sub>
                  <mul>
                    <time />
                    <pi />
                  </mul>
                </div>
              </sin>
            </add>
            <mul>
              <time />
              <sin>
                <pi />
              </sin>
            </mul>
          </div>
          <sin>
            <time />
          </sin>
        </sub>
      </div>
    </horizontal>
    <vertical>
      <sub>
        <cos>
          <cos>
            <mul>
              <pi />
              <adf />
            </mul>
          </cos>
        </cos>
        <add>
          <mul>
            <div>
              <const value="0.41920551084618163" />
              <time />
            </div>
            <add>
              <sin>
                <segment_id />
              </sin>
              <mul>
                <cos>
                  <cos>
                    <add>
                      <div>
                        <cos>
                          <add>
                            <cos>
                              <div>
                                <const value="1.0983411724406495" />
                                <const value="0.47286652082908964" />
                              </div>
                            </cos>
                            <adf />
                          </add>
                        </cos>
                        <mul>
                          <div>
                            <const value="0.41920551084618163" />
                            <time />
                          </div>
                          <cos>
                            <cos>
                              <mul>
                                <cos>
                                  <div>
                                    <cos>
                                      <segment_id />
                                    </cos>
                                    <const value="0.47286652082908964" />
                                  </div>
                                </cos>
                                <adf />
                              </mul>
                            </cos>
                          </cos>
                        </mul>
                      </div>
                      <adf />
                    </add>
                  </cos>
                </cos>
                <pi />
              </mul>
            </add>
          </mul>
          <adf />
        </add>
      </sub>
    </vertical>
  </genome>
  <genome version="2" fitness="155.56112664547328" recorded_fitness="154.67139029386453" label="from /work/main/results/paper/stage1/run-13/pool.xml: stage 1 generation 25; fitness: mean of 1 trials on the plain, trial seeds 12447250266895928976">
    <lrf orientation="26" range="7" threshold="137" />
    <horizontal>
      <div>
        <add>
          <cos>
            <sin>
              <time />
            </sin>
          </cos>
          <cos>
            <sin>
              <pi />
            </sin>
          </cos>
        </add>
        <sin>
          <sub>
            <segment_id />
            <time />
          </sub>
        </sin>
      </div>
    </horizontal>
    <vertical>
      <div>
        <sub>
          <cos>
            <cos>
              <add>
                <cos>
                  <cos>
                    <segment_id />
                  </cos>
                </cos>
                <adf />
              </add>
            </cos>
          </cos>
          <add>
            <cos>
              <div>
                <const value="1.0983411724406495" />
                <const value="0.47286652082908964" />
              </div>
            </cos>
            <adf />
          </add>
        </sub>
        <mul>
          <mul>
            <time />
            <const value="1.1467369973387256" />
          </mul>
          <const value="1.4321734535214679" />
        </mul>
      </div>
    </vertical>
  </genome>
  <genome version="2" fitness="101.89731880391005" recorded_fitness="189.9759504327835" label="from /work/main/results/paper/stage1/run-13/pool.xml: stage 1 generation 37; fitness: mean of 1 trials on the plain, trial seeds 12447250266895928976">
    <lrf orientation="158" range="103" threshold="248" />
    <horizontal>
      <div>
        <div>
          <add>
            <cos>
              <cos>
                <pi />
              </cos>
            </cos>
            <cos>
              <sin>
                <pi />
              </sin>
            </cos>
          </add>
          <sin>
            <sub>
              <segment_id />
              <time />
            </sub>
          </sin>
        </div>
        <sub>
          <div>
            <add>
              <mul>
                <cos>
                  <cos>
                    <add>
                      <mul>
                        <const value="0.9624887692161197" />
                        <time />
                      </mul>
                      <time />
                    </add>
                  </cos>
                </cos>
                <const value="1.0093823025956392" />
              </mul>
              <sin>
                <div>
                  <sub>
                    <sin>
                      <pi />
                    </sin>
                    <sub>
                      <mul>
                        <const value="1.9248152553252997" />
                        <pi />
                      </mul>
                      <add>
                        <mul>
                          <const value="1.244081166069848" />
                          <const value="1.0093823025956392" />
                        </mul>
                        <cos>
                          <time />
                        </cos>
                      </add>
                    </sub>
                  </sub>
                  <mul>
                    <time />
                    <pi />
                  </mul>
                </div>
              </sin>
            </add>
            <mul>
              <time />
              <sin>
                <pi />
              </sin>
            </mul>
          </div>
          <sin>
            <time />
          </sin>
        </sub>
      </div>
    </horizontal>
    <vertical>
      <sub>
        <cos>
          <cos>
            <cos>
              <div>
                <const value="1.0983411724406495" />
                <const value="0.47286652082908964" />
              </div>
            </cos>
          </cos>
        </cos>
        <add>
          <mul>
            <div>
              <const value="0.41920551084618163" />
              <time />
            </div>
            <add>
              <div>
                <const value="1.0983411724406495" />
                <const value="0.47286652082908964" />
              </div>
              <mul>
                <div>
                  <adf />
                  <adf />
                </div>
                <add>
                  <const value="1.0384221520210837" />
                  <adf />
                </add>
              </mul>
            </add>
          </mul>
          <adf />
        </add>
      </sub>
    </vertical>
  </genome>
  <genome version="2" fitness="100.0352975869809" recorded_fitness="204.75031808300437" label="from /work/main/results/paper/stage1/run-13/pool.xml: stage 1 generation 30; fitness: mean of 1 trials on the plain, trial seeds 12447250266895928976">
    <lrf orientation="158" range="103" threshold="248" />
    <horizontal>
      <div>
        <div>
          <add>
            <cos>
              <mul>
                <time />
                <sin>
                  <pi />
                </sin>
              </mul>
            </cos>
            <cos>
              <sin>
                <pi />
              </sin>
            </cos>
          </add>
          <sin>
            <sub>
              <segment_id />
              <time />
            </sub>
          </sin>
        </div>
        <sub>
          <div>
            <add>
              <mul>
                <const value="1.244081166069848" />
                <const value="1.0093823025956392" />
              </mul>
              <sin>
                <div>
                  <sub>
                    <add>
                      <mul>
                        <const value="1.244081166069848" />
                        <const value="1.0093823025956392" />
                      </mul>
                      <div>
                        <pi />
                        <sub>
                          <sub>
                            <const value="1.880808765254049" />
                            <cos>
                              <time />
                            </cos>
                          </sub>
                          <mul>
                            <const value="1.9248152553252997" />
                            <pi />
                          </mul>
                        </sub>
                      </div>
                    </add>
                    <pi />
                  </sub>
                  <mul>
                    <time />
                    <pi />
                  </mul>
                </div>
              </sin>
            </add>
            <mul>
              <time />
              <sin>
                <pi />
              </sin>
            </mul>
          </div>
          <mul>
            <cos>
              <pi />
            </cos>
            <pi />
          </mul>
        </sub>
      </div>
    </horizontal>
    <vertical>
      <sub>
        <cos>
          <cos>
            <mul>
              <pi />
              <sub>
                <const value="1.0983411724406495" />
                <add>
                  <const value="1.0384221520210837" />
                  <adf />
                </add>
              </sub>
            </mul>
          </cos>
        </cos>
        <add>
          <div>
            <const value="0.7851741506774221" />
            <const value="0.9175827305883995" />
          </div>
          <adf />
        </add>
      </sub>
    </vertical>
  </genome>
  <genome version="2" fitness="92.50953711734898" recorded_fitness="182.2188130484507" label="from /work/main/results/paper/stage1/run-13/pool.xml: stage 1 generation 32; fitness: mean of 1 trials on the plain, trial seeds 12447250266895928976">
    <lrf orientation="158" range="103" threshold="248" />
    <horizontal>
      <div>
        <div>
          <add>
            <cos>
              <mul>
                <time />
                <sin>
                  <pi />
                </sin>
              </mul>
            </cos>
            <cos>
              <sin>
                <pi />
              </sin>
            </cos>
          </add>
          <sin>
            <sub>
              <segment_id />
              <time />
            </sub>
          </sin>
        </div>
        <sub>
          <div>
            <add>
              <mul>
                <const value="1.244081166069848" />
                <const value="1.0093823025956392" />
              </mul>
              <sin>
                <div>
                  <sub>
                    <add>
                      <mul>
                        <const value="1.244081166069848" />
                        <const value="1.0093823025956392" />
                      </mul>
                      <div>
                        <pi />
                        <sub>
                          <sub>
                            <const value="1.880808765254049" />
                            <cos>
                              <cos>
                                <add>
                                  <mul>
                                    <const value="1.244081166069848" />
                                    <const value="1.0093823025956392" />
                                  </mul>
                                  <sin>
                                    <const value="1.0093823025956392" />
                                  </sin>
                                </add>
                              </cos>
                            </cos>
                          </sub>
                          <mul>
                            <const value="1.9248152553252997" />
                            <pi />
                          </mul>
                        </sub>
                      </div>
                    </add>
                    <pi />
                  </sub>
                  <mul>
                    <time />
                    <pi />
                  </mul>
                </div>
              </sin>
            </add>
            <mul>
              <time />
              <sin>
                <pi />
              </sin>
            </mul>
          </div>
          <mul>
            <cos>
              <pi />
            </cos>
            <pi />
          </mul>
        </sub>
      </div>
    </horizontal>
    <vertical>
      <sub>
        <cos>
          <cos>
            <div>
              <div>
                <const value="1.0983411724406495" />
                <const value="0.47286652082908964" />
              </div>
              <const value="1.304364549311001" />
            </div>
          </cos>
        </cos>
        <add>
          <div>
            <const value="0.7851741506774221" />
            <const value="0.9175827305883995" />
          </div>
          <adf />
        </add>
      </sub>
    </vertical>
  </genome>
  <genome version="2" fitness="83.98199894438535" recorded_fitness="191.81867350749295" label="from /work/main/results/paper/stage1/run-13/pool.xml: stage 1 generation 37; fitness: mean of 1 trials on the plain, trial seeds 12447250266895928976">
    <lrf orientation="158" range="103" threshold="248" />
    <horizontal>
      <div>
        <div>
          <add>
            <cos>
              <cos>
                <pi />
              </cos>
            </cos>
            <cos>
              <sin>
                <pi />
              </sin>
            </cos>
          </add>
          <sin>
            <sub>
              <segment_id />
              <time />
            </sub>
          </sin>
        </div>
        <sub>
          <div>
            <add>
              <mul>
                <cos>
                  <cos>
                    <add>
                      <mul>
                        <const value="0.9624887692161197" />
                        <time />
                      </mul>
                      <time />
                    </add>
                  </cos>
                </cos>
                <const value="1.0093823025956392" />
              </mul>
              <sin>
                <div>
                  <add>
                    <time />
                    <time />
                  </add>
                  <mul>
                    <time />
                    <pi />
                  </mul>
                </div>
              </sin>
            </add>
            <mul>
              <time />
              <sin>
                <pi />
              </sin>
            </mul>
          </div>
          <sin>
            <time />
          </sin>
        </sub>
      </div>
    </horizontal>
    <vertical>
      <sub>
        <cos>
          <cos>
            <mul>
              <pi />
              <adf />
            </mul>
          </cos>
        </cos>
        <add>
          <mul>
            <div>
              <const value="0.41920551084618163" />
              <time />
            </div>
            <add>
              <sin>
                <segment_id />
              </sin>
              <mul>
                <cos>
                  <cos>
                    <add>
                      <div>
                        <cos>
                          <add>
                            <mul>
                              <pi />
                              <adf />
                            </mul>
                            <adf />
                          </add>
                        </cos>
                        <mul>
                          <div>
                            <const value="0.41920551084618163" />
                            <time />
                          </div>
                          <add>
                            <const value="0.9175827305883995" />
                            <mul>
                              <div>
                                <adf />
                                <adf />
                              </div>
                              <pi />
                            </mul>
                          </add>
                        </mul>
                      </div>
                      <adf />
                    </add>
                  </cos>
                </cos>
                <pi />
              </mul>
            </add>
          </mul>
          <adf />
        </add>
      </sub>
    </vertical>
  </genome>
</genomes>
