<?xml version="1.0" encoding="UTF-8"?>
<genomes version="2">
  <genome version="2" fitness="87.34232550355759" recorded_fitness="59.222294908841235" label="from /work/main/results/paper/stage1/run-19/pool.xml: stage 1 generation 24; fitness: mean of 1 trials on the plain, trial seeds 11793584992670245124">
    <lrf orientation="159" range="48" threshold="192" />
    <horizontal>
      <mul>
        <mul>
          <div>
            <mul>
              <const value="0.44872444603711115" />
              <const value="1.1974470383181384" />
            </mul>
            <sub>
              <sub>
                <pi />
                <const value="0.8016678614465318" />
              </sub>
              <cos>
                <const value="1.918721153384039" />
              </cos>
            </sub>
          </div>
          <add>
            <sin>
              <sin>
                <pi />
              </sin>
            </sin>
            <add>
              <cos>
                <const value="0.42198461312562463" />
              </cos>
              <sin>
                <segment_id />
              </sin>
            </add>
          </add>
        </mul>
        <add>
          <mul>
            <add>
              <cos>
                <pi />
              </cos>
              <sin>
                <sub>
                  <time />
                  <pi />
                </sub>
              </sin>
            </add>
            <sin>
              <add>
                <pi />
                <pi />
              </add>
            </sin>
          </mul>
          <sin>
            <add>
              <mul>
                <time />
                <pi />
              </mul>
              <sub>
                <const value="0.2492721112752907" />
                <pi />
              </sub>
            </add>
          </sin>
        </add>
      </mul>
    </horizontal>
    <vertical>
      <div>
        <const value="0.7556598198701641" />
        <adf />
      </div>
    </vertical>
  </genome>
  <genome version="2" fitness="76.33063080457815" recorded_fitness="54.905290103206525" label="from /work/main/results/paper/stage1/run-19/pool.xml: stage 1 generation 15; fitness: mean of 1 trials on the plain, trial seeds 11793584992670245124">
    <lrf orientation="129" range="117" threshold="56" />
    <horizontal>
      <sin>
        <add>
          <mul>
            <time />
            <pi />
          </mul>
          <add>
            <time />
            <segment_id />
          </add>
        </add>
      </sin>
    </horizontal>
    <vertical>
      <sub>
        <sin>
          <adf />
        </sin>
        <div>
          <sub>
            <pi />
            <const value="1.3406584567007367" />
          </sub>
          <sin>
            <adf />
          </sin>
        </div>
      </sub>
    </vertical>
  </genome>
  <genome version="2" fitness="32.94667111779433" recorded_fitness="47.573959311942225" label="from /work/main/results/paper/stage1/run-19/pool.xml: stage 1 generation 11; fitness: mean of 1 trials on the plain, trial seeds 11793584992670245124">
    <lrf orientation="233" range="53" threshold="48" />
    <horizontal>
      <sin>
        <add>
          <mul>
            <time />
            <pi />
          </mul>
          <mul>
            <const value="0.44872444603711115" />
            <const value="1.1974470383181384" />
          </mul>
        </add>
      </sin>
    </horizontal>
    <vertical>
      <adf />
    </vertical>
  </genome>
  <genome version="2" fitness="20.782536660913348" recorded_fitness="45.387725374096995" label="from /work/main/results/paper/stage1/run-19/pool.xml: stage 1 generation 9; fitness: mean of 1 trials on the plain, trial seeds 11793584992670245124">
    <lrf orientation="159" range="48" threshold="192" />
    <horizontal>
      <mul>
        <mul>
          <div>
            <add>
              <sin>
                <const value="1.9298553318265697" />
              </sin>
              <add>
                <segment_id />
                <segment_id />
              </add>
            </add>
            <sub>
              <sub>
                <pi />
                <const value="0.8016678614465318" />
              </sub>
              <cos>
                <const value="1.918721153384039" />
              </cos>
            </sub>
          </div>
          <sub>
            <pi />
            <div>
              <time />
              <segment_id />
            </div>
          </sub>
        </mul>
        <add>
          <mul>
            <add>
              <div>
                <add>
                  <pi />
                  <const value="1.4622923215076802" />
                </add>
                <add>
                  <time />
                  <time />
                </add>
              </div>
              <sin>
                <time />
              </sin>
            </add>
            <sin>
              <add>
                <pi />
                <pi />
              </add>
            </sin>
          </mul>
          <add>
            <sin>
              <sin>
                <segment_id />
              </sin>
            </sin>
            <div>
              <sub>
                <const value="0.9055898217543668" />
                <const value="0.21124912169853505" />
              </sub>
              <cos>
                <time />
              </cos>
            </div>
          </add>
        </add>
      </mul>
    </horizontal>
    <vertical>
      <sub>
        <sin>
          <mul>
            <time />
            <const value="0.7055774362721701" />
          </mul>
        </sin>
        <div>
          <add>
            <adf />
            <pi />
          </add>
          <sub>
            <adf />
            <time />
          </sub>
        </div>
      </sub>
    </vertical>
  </genome>
  <genome version="2" fitness="20.73170638590004" recorded_fitness="46.37361924591991" label="from /work/main/results/paper/stage1/run-19/pool.xml: stage 1 generation 32; fitness: mean of 1 trials on the plain, trial seeds 11793584992670245124">
    <lrf orientation="161" range="40" threshold="40" />
    <horizontal>
      <sin>
        <sub>
          <sub>
            <const value="0.9055898217543668" />
            <sin>
              <sub>
                <time />
                <pi />
              </sub>
            </sin>
          </sub>
          <sin>
            <segment_id />
          </sin>
        </sub>
      </sin>
    </horizontal>
    <vertical>
      <div>
        <sub>
          <sub>
            <adf />
            <segment_id />
          </sub>
          <add>
            <mul>
              <adf />
              <time />
            </mul>
            <pi />
          </add>
        </sub>
        <sub>
          <mul>
            <const value="1.0369233534710594" />
            <sin>
              <sin>
                <time />
              </sin>
            </sin>
          </mul>
          <sub>
            <pi />
            <const value="1.3406584567007367" />
          </sub>
        </sub>
      </div>
    </vertical>
  </genome>
  <genome version="2" fitness="14.370242920954876" recorded_fitness="51.09245745787447" label="from /work/main/results/paper/stage1/run-19/pool.xml: stage 1 generation 38; fitness: mean of 1 trials on the plain, trial seeds 11793584992670245124">
    <lrf orientation="124" range="168" threshold="103" />
    <horizontal>
      <sin>
        <add>
          <const value="0.2492721112752907" />
          <add>
            <mul>
              <cos>
                <const value="1.40770742195705" />
              </cos>
              <sub>
                <sin>
                  <add>
                    <mul>
                      <sub>
                        <time />
                        <pi />
                      </sub>
                      <add>
                        <div>
                          <add>
                            <sin>
                              <add>
                                <const value="0.2492721112752907" />
                                <time />
                              </add>
                            </sin>
                            <const value="0.18306408851615918" />
                          </add>
                          <time />
                        </div>
                        <mul>
                          <const value="1.2383776077630908" />
                          <add>
                            <time />
                            <pi />
                          </add>
                        </mul>
                      </add>
                    </mul>
                    <sub>
                      <const value="0.2492721112752907" />
                      <pi />
                    </sub>
                  </add>
                </sin>
                <sin>
                  <add>
                    <mul>
                      <time />
                      <pi />
                    </mul>
                    <add>
                      <time />
                      <segment_id />
                    </add>
                  </add>
                </sin>
              </sub>
            </mul>
            <sub>
              <add>
                <add>
                  <div>
                    <add>
                      <time />
                      <segment_id />
                    </add>
                    <time />
                  </div>
                  <div>
                    <sub>
                      <cos>
                        <const value="0.42198461312562463" />
                      </cos>
                      <cos>
                        <const value="1.40770742195705" />
                      </cos>
                    </sub>
                    <time />
                  </div>
                </add>
                <add>
                  <sin>
                    <sin>
                      <segment_id />
                    </sin>
                  </sin>
                  <segment_id />
                </add>
              </add>
              <sub>
                <const value="1.3487581999108198" />
                <time />
              </sub>
            </sub>
          </add>
        </add>
      </sin>
    </horizontal>
    <vertical>
      <sub>
        <mul>
          <mul>
            <adf />
            <div>
              <time />
              <time />
            </div>
          </mul>
          <sin>
            <mul>
              <adf />
              <time />
            </mul>
          </sin>
        </mul>
        <sub>
          <mul>
            <adf />
            <div>
              <segment_id />
              <pi />
            </div>
          </mul>
          <add>
            <sin>
              <time />
            </sin>
            <div>
              <cos>
                <time />
              </cos>
              <pi />
            </div>
          </add>
        </sub>
      </sub>
    </vertical>
  </genome>
</genomes>
