<?xml version="1.0" encoding="UTF-8"?>
<genomes version="2">
  <genome version="2" fitness="39.50578567116747" recorded_fitness="46.58493003366005" label="from /work/main/results/paper/stage1/run-02/pool.xml: stage 1 generation 15; fitness: mean of 1 trials on the plain, trial seeds 16814589087500766132">
    <lrf orientation="230" range="135" threshold="193" />
    <horizontal>
      <sin>
        <sin>
          <sub>
            <time />
            <const value="1.3146930961206857" />
          </sub>
        </sin>
      </sin>
    </horizontal>
    <vertical>
      <cos>
        <div>
          <segment_id />
          <sin>
            <segment_id />
          </sin>
        </div>
      </cos>
    </vertical>
  </genome>
  <genome version="2" fitness="38.671787676911585" recorded_fitness="40.492289562743785" label="from /work/main/results/paper/stage1/run-02/pool.xml: stage 1 generation 6; fitness: mean of 1 trials on the plain, trial seeds 16814589087500766132">
    <lrf orientation="244" range="96" threshold="189" />
    <horizontal>
      <sub>
        <cos>
          <sin>
            <sin>
              <segment_id />
            </sin>
          </sin>
        </cos>
        <cos>
          <sin>
            <cos>
              <cos>
                <add>
                  <div>
                    <cos>
                      <const value="0.10198904027448763" />
                    </cos>
                    <add>
                      <add>
                        <const value="1.5804305996828174" />
                        <pi />
                      </add>
                      <time />
                    </add>
                  </div>
                  <add>
                    <time />
                    <time />
                  </add>
                </add>
              </cos>
            </cos>
          </sin>
        </cos>
      </sub>
    </horizontal>
    <vertical>
      <div>
        <sin>
          <sin>
            <mul>
              <pi />
              <pi />
            </mul>
          </sin>
        </sin>
        <sin>
          <sub>
            <add>
              <time />
              <adf />
            </add>
            <sub>
              <time />
              <adf />
            </sub>
          </sub>
        </sin>
      </div>
    </vertical>
  </genome>
  <genome version="2" fitness="32.85232501502987" recorded_fitness="42.47868133092522" label="from /work/main/results/paper/stage1/run-02/pool.xml: stage 1 generation 16; fitness: mean of 1 trials on the plain, trial seeds 16814589087500766132">
    <lrf orientation="230" range="135" threshold="193" />
    <horizontal>
      <sin>
        <add>
          <sin>
            <add>
              <add>
                <mul>
                  <const value="0.6193375210121428" />
                  <const value="0.4845838018833801" />
                </mul>
                <mul>
                  <segment_id />
                  <const value="1.9425997709254856" />
                </mul>
              </add>
              <div>
                <div>
                  <segment_id />
                  <cos>
                    <const value="1.8708974576383783" />
                  </cos>
                </div>
                <mul>
                  <time />
                  <const value="0.474745739168702" />
                </mul>
              </div>
            </add>
          </sin>
          <sub>
            <pi />
            <time />
          </sub>
        </add>
      </sin>
    </horizontal>
    <vertical>
      <div>
        <sin>
          <time />
        </sin>
        <div>
          <div>
            <sub>
              <const value="0.8781106794907514" />
              <segment_id />
            </sub>
            <div>
              <sin>
                <segment_id />
              </sin>
              <add>
                <const value="0.0652758100479065" />
                <time />
              </add>
            </div>
          </div>
          <div>
            <pi />
            <mul>
              <add>
                <sub>
                  <sin>
                    <sin>
                      <mul>
                        <pi />
                        <pi />
                      </mul>
                    </sin>
                  </sin>
                  <cos>
                    <cos>
                      <sin>
                        <time />
                      </sin>
                    </cos>
                  </cos>
                </sub>
                <sin>
                  <div>
                    <pi />
                    <time />
                  </div>
                </sin>
              </add>
              <cos>
                <time />
              </cos>
            </mul>
          </div>
        </div>
      </div>
    </vertical>
  </genome>
  <genome version="2" fitness="29.14496385856741" recorded_fitness="46.12046971503398" label="from /work/main/results/paper/stage1/run-02/pool.xml: stage 1 generation 13; fitness: mean of 1 trials on the plain, trial seeds 16814589087500766132">
    <lrf orientation="230" range="135" threshold="193" />
    <horizontal>
      <sin>
        <cos>
          <time />
        </cos>
      </sin>
    </horizontal>
    <vertical>
      <div>
        <sin>
          <time />
        </sin>
        <div>
          <div>
            <sub>
              <const value="0.8781106794907514" />
              <segment_id />
            </sub>
            <div>
              <time />
              <time />
            </div>
          </div>
          <add>
            <const value="0.0652758100479065" />
            <time />
          </add>
        </div>
      </div>
    </vertical>
  </genome>
  <genome version="2" fitness="28.769926052703035" recorded_fitness="41.327481076593784" label="from /work/main/results/paper/stage1/run-02/pool.xml: stage 1 generation 19; fitness: mean of 1 trials on the plain, trial seeds 16814589087500766132">
    <lrf orientation="231" range="102" threshold="123" />
    <horizontal>
      <cos>
        <time />
      </cos>
    </horizontal>
    <vertical>
      <sub>
        <mul>
          <add>
            <sub>
              <sin>
                <time />
              </sin>
              <sin>
                <const value="0.5160189901395684" />
              </sin>
            </sub>
            <sin>
              <div>
                <pi />
                <time />
              </div>
            </sin>
          </add>
          <div>
            <cos>
              <mul>
                <pi />
                <pi />
              </mul>
            </cos>
            <add>
              <mul>
                <const value="1.8245130231597129" />
                <sin>
                  <div>
                    <pi />
                    <time />
                  </div>
                </sin>
              </mul>
              <time />
            </add>
          </div>
        </mul>
        <cos>
          <time />
        </cos>
      </sub>
    </vertical>
  </genome>
  <genome version="2" fitness="24.18856878597425" recorded_fitness="61.37609892129797" label="from /work/main/results/paper/stage1/run-02/pool.xml: stage 1 generation 26; fitness: mean of 1 trials on the plain, trial seeds 16814589087500766132">
    <lrf orientation="231" range="102" threshold="123" />
    <horizontal>
      <sub>
        <sub>
          <pi />
          <segment_id />
        </sub>
        <sin>
          <sub>
            <pi />
            <segment_id />
          </sub>
        </sin>
      </sub>
    </horizontal>
    <vertical>
      <sub>
        <mul>
          <sin>
            <time />
          </sin>
          <div>
            <cos>
              <cos>
                <time />
              </cos>
            </cos>
            <mul>
              <const value="0.848452301565771" />
              <mul>
                <pi />
                <pi />
              </mul>
            </mul>
          </div>
        </mul>
        <cos>
          <time />
        </cos>
      </sub>
    </vertical>
  </genome>
</genomes>
