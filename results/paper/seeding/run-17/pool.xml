<?xml version="1.0" encoding="UTF-8"?>
<genomes version="2">
  <genome version="2" fitness="126.21629020645574" recorded_fitness="133.450378861277" label="from /work/main/results/paper/stage1/run-17/pool.xml: stage 1 generation 31; fitness: mean of 1 trials on the plain, trial seeds 990587551570579975">
    <lrf orientation="79" range="153" threshold="243" />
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
        <adf />
        <sub>
          <sub>
            <time />
            <const value="1.2447563321708182" />
          </sub>
          <sin>
            <mul>
              <add>
                <sin>
                  <add>
                    <cos>
                      <add>
                        <const value="1.2447563321708182" />
                        <cos>
                          <time />
                        </cos>
                      </add>
                    </cos>
                    <sub>
                      <sin>
                        <time />
                      </sin>
                      <sub>
                        <sub>
                          <time />
                          <const value="1.2447563321708182" />
                        </sub>
                        <div>
                          <adf />
                          <pi />
                        </div>
                      </sub>
                    </sub>
                  </add>
                </sin>
                <sub>
                  <add>
                    <sin>
                      <pi />
                    </sin>
                    <pi />
                  </add>
                  <sub>
                    <add>
                      <add>
                        <adf />
                        <pi />
                      </add>
                      <sin>
                        <pi />
                      </sin>
                    </add>
                    <mul>
                      <add>
                        <adf />
                        <time />
                      </add>
                      <add>
                        <adf />
                        <pi />
                      </add>
                    </mul>
                  </sub>
                </sub>
              </add>
              <sub>
                <sub>
                  <time />
                  <const value="1.2447563321708182" />
                </sub>
                <cos>
                  <time />
                </cos>
              </sub>
            </mul>
          </sin>
        </sub>
      </div>
    </vertical>
  </genome>
  <genome version="2" fitness="123.68667930848665" recorded_fitness="131.1016806914306" label="from /work/main/results/paper/stage1/run-17/pool.xml: stage 1 generation 31; fitness: mean of 1 trials on the plain, trial seeds 990587551570579975">
    <lrf orientation="79" range="153" threshold="243" />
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
        <adf />
        <sub>
          <sub>
            <time />
            <const value="1.2447563321708182" />
          </sub>
          <sin>
            <mul>
              <add>
                <sin>
                  <add>
                    <sub>
                      <sub>
                        <add>
                          <const value="0.15602294901484592" />
                          <adf />
                        </add>
                        <add>
                          <adf />
                          <const value="0.9004776457067611" />
                        </add>
                      </sub>
                      <add>
                        <adf />
                        <const value="0.9004776457067611" />
                      </add>
                    </sub>
                    <sub>
                      <sin>
                        <time />
                      </sin>
                      <sub>
                        <sub>
                          <time />
                          <const value="1.2447563321708182" />
                        </sub>
                        <sub>
                          <add>
                            <sin>
                              <pi />
                            </sin>
                            <pi />
                          </add>
                          <sub>
                            <add>
                              <sin>
                                <pi />
                              </sin>
                              <sin>
                                <pi />
                              </sin>
                            </add>
                            <mul>
                              <add>
                                <adf />
                                <time />
                              </add>
                              <sin>
                                <segment_id />
                              </sin>
                            </mul>
                          </sub>
                        </sub>
                      </sub>
                    </sub>
                  </add>
                </sin>
                <sub>
                  <add>
                    <sin>
                      <pi />
                    </sin>
                    <pi />
                  </add>
                  <const value="0.347924966299646" />
                </sub>
              </add>
              <sub>
                <sub>
                  <time />
                  <const value="1.2447563321708182" />
                </sub>
                <cos>
                  <time />
                </cos>
              </sub>
            </mul>
          </sin>
        </sub>
      </div>
    </vertical>
  </genome>
  <genome version="2" fitness="123.50221336915826" recorded_fitness="127.72841235134304" label="from /work/main/results/paper/stage1/run-17/pool.xml: stage 1 generation 28; fitness: mean of 1 trials on the plain, trial seeds 990587551570579975">
    <lrf orientation="79" range="153" threshold="243" />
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
        <adf />
        <sub>
          <sub>
            <time />
            <const value="1.2447563321708182" />
          </sub>
          <sin>
            <mul>
              <add>
                <sin>
                  <add>
                    <mul>
                      <cos>
                        <time />
                      </cos>
                      <sub>
                        <time />
                        <const value="1.2447563321708182" />
                      </sub>
                    </mul>
                    <sub>
                      <sin>
                        <time />
                      </sin>
                      <sub>
                        <sub>
                          <time />
                          <const value="1.2447563321708182" />
                        </sub>
                        <sin>
                          <sub>
                            <sin>
                              <add>
                                <sub>
                                  <const value="0.347924966299646" />
                                  <time />
                                </sub>
                                <pi />
                              </add>
                            </sin>
                            <adf />
                          </sub>
                        </sin>
                      </sub>
                    </sub>
                  </add>
                </sin>
                <sub>
                  <add>
                    <sin>
                      <pi />
                    </sin>
                    <pi />
                  </add>
                  <sub>
                    <add>
                      <sin>
                        <pi />
                      </sin>
                      <sin>
                        <pi />
                      </sin>
                    </add>
                    <mul>
                      <add>
                        <adf />
                        <time />
                      </add>
                      <add>
                        <sub>
                          <sin>
                            <time />
                          </sin>
                          <sub>
                            <sub>
                              <time />
                              <const value="1.2447563321708182" />
                            </sub>
                            <sin>
                              <sub>
                                <sin>
                                  <add>
                                    <sub>
                                      <const value="0.347924966299646" />
                                      <time />
                                    </sub>
                                    <pi />
                                  </add>
                                </sin>
                                <adf />
                              </sub>
                            </sin>
                          </sub>
                        </sub>
                        <sin>
                          <pi />
                        </sin>
                      </add>
                    </mul>
                  </sub>
                </sub>
              </add>
              <sub>
                <sub>
                  <time />
                  <const value="1.2447563321708182" />
                </sub>
                <cos>
                  <time />
                </cos>
              </sub>
            </mul>
          </sin>
        </sub>
      </div>
    </vertical>
  </genome>
  <genome version="2" fitness="121.85370375751374" recorded_fitness="126.52288872341067" label="from /work/main/results/paper/stage1/run-17/pool.xml: stage 1 generation 26; fitness: mean of 1 trials on the plain, trial seeds 990587551570579975">
    <lrf orientation="79" range="153" threshold="243" />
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
        <adf />
        <sub>
          <sub>
            <time />
            <const value="1.2447563321708182" />
          </sub>
          <sin>
            <mul>
              <add>
                <sin>
                  <add>
                    <sub>
                      <sub>
                        <add>
                          <const value="0.15602294901484592" />
                          <adf />
                        </add>
                        <add>
                          <adf />
                          <const value="0.9004776457067611" />
                        </add>
                      </sub>
                      <add>
                        <adf />
                        <const value="0.9004776457067611" />
                      </add>
                    </sub>
                    <sub>
                      <sin>
                        <time />
                      </sin>
                      <sub>
                        <div>
                          <adf />
                          <pi />
                        </div>
                        <sub>
                          <sub>
                            <sub>
                              <time />
                              <const value="0.9016426818594103" />
                            </sub>
                            <mul>
                              <cos>
                                <time />
                              </cos>
                              <time />
                            </mul>
                          </sub>
                          <add>
                            <adf />
                            <const value="0.9004776457067611" />
                          </add>
                        </sub>
                      </sub>
                    </sub>
                  </add>
                </sin>
                <sub>
                  <add>
                    <sin>
                      <pi />
                    </sin>
                    <pi />
                  </add>
                  <sub>
                    <add>
                      <add>
                        <adf />
                        <pi />
                      </add>
                      <sin>
                        <pi />
                      </sin>
                    </add>
                    <time />
                  </sub>
                </sub>
              </add>
              <sub>
                <sub>
                  <time />
                  <const value="1.2447563321708182" />
                </sub>
                <cos>
                  <time />
                </cos>
              </sub>
            </mul>
          </sin>
        </sub>
      </div>
    </vertical>
  </genome>
  <genome version="2" fitness="117.66073460224567" recorded_fitness="129.46900399476468" label="from /work/main/results/paper/stage1/run-17/pool.xml: stage 1 generation 30; fitness: mean of 1 trials on the plain, trial seeds 990587551570579975">
    <lrf orientation="79" range="153" threshold="243" />
    <horizontal>
      <sin>
        <sub>
          <segment_id />
          <time />
        </sub>
      </sin>
    </horizontal>
    <vertical>
      <div>
        <adf />
        <sub>
          <sub>
            <time />
            <const value="1.2447563321708182" />
          </sub>
          <sin>
            <cos>
              <cos>
                <cos>
                  <time />
                </cos>
              </cos>
            </cos>
          </sin>
        </sub>
      </div>
    </vertical>
  </genome>
  <genome version="2" fitness="116.50105142481048" recorded_fitness="135.00090437974728" label="from /work/main/results/paper/stage1/run-17/pool.xml: stage 1 generation 31; fitness: mean of 1 trials on the plain, trial seeds 990587551570579975">
    <lrf orientation="79" range="153" threshold="243" />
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
        <adf />
        <sub>
          <sub>
            <time />
            <const value="1.2447563321708182" />
          </sub>
          <sin>
            <mul>
              <add>
                <add>
                  <const value="0.15602294901484592" />
                  <adf />
                </add>
                <add>
                  <sub>
                    <const value="0.347924966299646" />
                    <time />
                  </sub>
                  <pi />
                </add>
              </add>
              <sub>
                <sub>
                  <time />
                  <const value="1.2447563321708182" />
                </sub>
                <cos>
                  <time />
                </cos>
              </sub>
            </mul>
          </sin>
        </sub>
      </div>
    </vertical>
  </genome>
</genomes>
