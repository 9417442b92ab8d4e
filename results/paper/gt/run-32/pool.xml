<?xml version="1.0" encoding="UTF-8"?>
<genomes version="2">
  <genome version="2" fitness="156.14895535645164" recorded_fitness="158.18189580839052" label="from /work/main/results/paper/stage1/run-32/pool.xml: stage 1 generation 31; fitness: mean of 1 trials on the plain, trial seeds 6182648770047046962">
    <lrf orientation="10" range="165" threshold="250" />
    <horizontal>
      <div>
        <sin>
          <sin>
            <sub>
              <mul>
                <time />
                <segment_id />
              </mul>
              <mul>
                <sub>
                  <mul>
                    <time />
                    <segment_id />
                  </mul>
                  <add>
                    <div>
                      <pi />
                      <sin>
                        <sub>
                          <time />
                          <segment_id />
                        </sub>
                      </sin>
                    </div>
                    <cos>
                      <const value="0.004020694954545823" />
                    </cos>
                  </add>
                </sub>
                <time />
              </mul>
            </sub>
          </sin>
        </sin>
        <mul>
          <time />
          <time />
        </mul>
      </div>
    </horizontal>
    <vertical>
      <add>
        <mul>
          <cos>
            <pi />
          </cos>
          <div>
            <adf />
            <pi />
          </div>
        </mul>
        <sin>
          <pi />
        </sin>
      </add>
    </vertical>
  </genome>
  <genome version="2" fitness="139.08615179605633" recorded_fitness="157.51014532416107" label="from /work/main/results/paper/stage1/run-32/pool.xml: stage 1 generation 31; fitness: mean of 1 trials on the plain, trial seeds 6182648770047046962">
    <lrf orientation="10" range="165" threshold="250" />
    <horizontal>
      <sin>
        <div>
          <div>
            <const value="0.14787968599397838" />
            <mul>
              <time />
              <time />
            </mul>
          </div>
          <add>
            <div>
              <sin>
                <pi />
              </sin>
              <sin>
                <sin>
                  <sub>
                    <mul>
                      <time />
                      <segment_id />
                    </mul>
                    <add>
                      <div>
                        <pi />
                        <sin>
                          <mul>
                            <time />
                            <time />
                          </mul>
                        </sin>
                      </div>
                      <cos>
                        <cos>
                          <pi />
                        </cos>
                      </cos>
                    </add>
                  </sub>
                </sin>
              </sin>
            </div>
            <pi />
          </add>
        </div>
      </sin>
    </horizontal>
    <vertical>
      <sin>
        <sin>
          <sin>
            <add>
              <sin>
                <mul>
                  <sin>
                    <sin>
                      <sub>
                        <adf />
                        <pi />
                      </sub>
                    </sin>
                  </sin>
                  <div>
                    <adf />
                    <pi />
                  </div>
                </mul>
              </sin>
              <sin>
                <sin>
                  <sin>
                    <add>
                      <sin>
                        <add>
                          <div>
                            <adf />
                            <pi />
                          </div>
                          <sin>
                            <sin>
                              <sin>
                                <mul>
                                  <sub>
                                    <adf />
                                    <pi />
                                  </sub>
                                  <div>
                                    <adf />
                                    <pi />
                                  </div>
                                </mul>
                              </sin>
                            </sin>
                          </sin>
                        </add>
                      </sin>
                      <sin>
                        <sub>
                          <adf />
                          <pi />
                        </sub>
                      </sin>
                    </add>
                  </sin>
                </sin>
              </sin>
            </add>
          </sin>
        </sin>
      </sin>
    </vertical>
  </genome>
  <genome version="2" fitness="132.26586278947576" recorded_fitness="141.66726940930803" label="from /work/main/results/paper/stage1/run-32/pool.xml: stage 1 generation 29; fitness: mean of 1 trials on the plain, trial seeds 6182648770047046962">
    <lrf orientation="10" range="165" threshold="250" />
    <horizontal>
      <sin>
        <div>
          <div>
            <const value="0.14787968599397838" />
            <mul>
              <time />
              <time />
            </mul>
          </div>
          <add>
            <div>
              <sin>
                <sin>
                  <sub>
                    <const value="1.031041615491202" />
                    <segment_id />
                  </sub>
                </sin>
              </sin>
              <mul>
                <time />
                <time />
              </mul>
            </div>
            <pi />
          </add>
        </div>
      </sin>
    </horizontal>
    <vertical>
      <sin>
        <sub>
          <adf />
          <pi />
        </sub>
      </sin>
    </vertical>
  </genome>
  <genome version="2" fitness="127.31932073835075" recorded_fitness="172.62570821361476" label="from /work/main/results/paper/stage1/run-32/pool.xml: stage 1 generation 31; fitness: mean of 1 trials on the plain, trial seeds 6182648770047046962">
    <lrf orientation="10" range="165" threshold="250" />
    <horizontal>
      <sin>
        <div>
          <div>
            <const value="0.14787968599397838" />
            <mul>
              <time />
              <time />
            </mul>
          </div>
          <add>
            <div>
              <sin>
                <pi />
              </sin>
              <mul>
                <time />
                <time />
              </mul>
            </div>
            <pi />
          </add>
        </div>
      </sin>
    </horizontal>
    <vertical>
      <sin>
        <sub>
          <adf />
          <pi />
        </sub>
      </sin>
    </vertical>
  </genome>
  <genome version="2" fitness="122.64574920060255" recorded_fitness="145.79213928998698" label="from /work/main/results/paper/stage1/run-32/pool.xml: stage 1 generation 17; fitness: mean of 1 trials on the plain, trial seeds 6182648770047046962">
    <lrf orientation="10" range="165" threshold="250" />
    <horizontal>
      <div>
        <sin>
          <sin>
            <sub>
              <sub>
                <mul>
                  <time />
                  <segment_id />
                </mul>
                <cos>
                  <sub>
                    <time />
                    <segment_id />
                  </sub>
                </cos>
              </sub>
              <add>
                <div>
                  <pi />
                  <sin>
                    <sub>
                      <time />
                      <segment_id />
                    </sub>
                  </sin>
                </div>
                <cos>
                  <const value="0.004020694954545823" />
                </cos>
              </add>
            </sub>
          </sin>
        </sin>
        <mul>
          <time />
          <time />
        </mul>
      </div>
    </horizontal>
    <vertical>
      <add>
        <sin>
          <mul>
            <cos>
              <pi />
            </cos>
            <div>
              <adf />
              <pi />
            </div>
          </mul>
        </sin>
        <sin>
          <sin>
            <sub>
              <adf />
              <pi />
            </sub>
          </sin>
        </sin>
      </add>
    </vertical>
  </genome>
  <genome version="2" fitness="120.93740295069738" recorded_fitness="133.7188425927592" label="from /work/main/results/paper/stage1/run-32/pool.xml: stage 1 generation 23; fitness: mean of 1 trials on the plain, trial seeds 6182648770047046962">
    <lrf orientation="10" range="165" threshold="250" />
    <horizontal>
      <sin>
        <div>
          <div>
            <const value="0.14787968599397838" />
            <mul>
              <time />
              <time />
            </mul>
          </div>
          <add>
            <mul>
              <const value="0.14787968599397838" />
              <time />
            </mul>
            <pi />
          </add>
        </div>
      </sin>
    </horizontal>
    <vertical>
      <sin>
        <sub>
          <adf />
          <pi />
        </sub>
      </sin>
    </vertical>
  </genome>
</genomes>
