<?xml version="1.0" encoding="UTF-8"?>
<genomes version="2">
  <genome version="2" fitness="270.0810573030204" recorded_fitness="133.51433941716118" label="from /work/main/results/paper/stage1/run-36/pool.xml: stage 1 generation 37; fitness: mean of 1 trials on the plain, trial seeds 14489701978610175761">
    <lrf orientation="121" range="216" threshold="34" />
    <horizontal>
      <sub>
        <sub>
          <const value="0.7900914601368167" />
          <mul>
            <time />
            <sin>
              <add>
                <segment_id />
                <time />
              </add>
            </sin>
          </mul>
        </sub>
        <const value="0.48770518743735414" />
      </sub>
    </horizontal>
    <vertical>
      <sub>
        <pi />
        <add>
          <sub>
            <add>
              <div>
                <cos>
                  <add>
                    <sub>
                      <pi />
                      <segment_id />
                    </sub>
                    <time />
                  </add>
                </cos>
                <add>
                  <pi />
                  <const value="0.9515327894960022" />
                </add>
              </div>
              <sin>
                <sub>
                  <sub>
                    <add>
                      <pi />
                      <const value="0.9515327894960022" />
                    </add>
                    <add>
                      <add>
                        <pi />
                        <time />
                      </add>
                      <time />
                    </add>
                  </sub>
                  <add>
                    <pi />
                    <const value="0.9515327894960022" />
                  </add>
                </sub>
              </sin>
            </add>
            <sin>
              <segment_id />
            </sin>
          </sub>
          <adf />
        </add>
      </sub>
    </vertical>
  </genome>
  <genome version="2" fitness="212.94488432853072" recorded_fitness="211.1300999742906" label="from /work/main/results/paper/stage1/run-36/pool.xml: stage 1 generation 31; fitness: mean of 1 trials on the plain, trial seeds 14489701978610175761">
    <lrf orientation="121" range="216" threshold="34" />
    <horizontal>
      <sub>
        <mul>
          <time />
          <sin>
            <add>
              <segment_id />
              <time />
            </add>
          </sin>
        </mul>
        <pi />
      </sub>
    </horizontal>
    <vertical>
      <sub>
        <pi />
        <add>
          <sub>
            <const value="0.6666871516941242" />
            <cos>
              <cos>
                <sub>
                  <cos>
                    <adf />
                  </cos>
                  <add>
                    <add>
                      <pi />
                      <time />
                    </add>
                    <time />
                  </add>
                </sub>
              </cos>
            </cos>
          </sub>
          <adf />
        </add>
      </sub>
    </vertical>
  </genome>
  <genome version="2" fitness="68.21210651235398" recorded_fitness="132.54446738106174" label="from /work/main/results/paper/stage1/run-36/pool.xml: stage 1 generation 39; fitness: mean of 1 trials on the plain, trial seeds 14489701978610175761">
    <lrf orientation="121" range="216" threshold="34" />
    <horizontal>
      <sub>
        <sub>
          <const value="0.7900914601368167" />
          <mul>
            <time />
            <sin>
              <add>
                <segment_id />
                <time />
              </add>
            </sin>
          </mul>
        </sub>
        <const value="0.48770518743735414" />
      </sub>
    </horizontal>
    <vertical>
      <sub>
        <pi />
        <add>
          <sub>
            <add>
              <div>
                <cos>
                  <add>
                    <sub>
                      <pi />
                      <segment_id />
                    </sub>
                    <time />
                  </add>
                </cos>
                <pi />
              </div>
              <const value="0.9515327894960022" />
            </add>
            <sin>
              <segment_id />
            </sin>
          </sub>
          <adf />
        </add>
      </sub>
    </vertical>
  </genome>
  <genome version="2" fitness="50.2423892975888" recorded_fitness="267.8172247162984" label="from /work/main/results/paper/stage1/run-36/pool.xml: stage 1 generation 39; fitness: mean of 1 trials on the plain, trial seeds 14489701978610175761">
    <lrf orientation="36" range="255" threshold="121" />
    <horizontal>
      <sub>
        <sub>
          <const value="0.7900914601368167" />
          <mul>
            <time />
            <sin>
              <add>
                <segment_id />
                <time />
              </add>
            </sin>
          </mul>
        </sub>
        <const value="0.48770518743735414" />
      </sub>
    </horizontal>
    <vertical>
      <mul>
        <sub>
          <cos>
            <adf />
          </cos>
          <add>
            <add>
              <pi />
              <time />
            </add>
            <time />
          </add>
        </sub>
        <adf />
      </mul>
    </vertical>
  </genome>
  <genome version="2" fitness="47.11256114615349" recorded_fitness="168.7708199915059" label="from /work/main/results/paper/stage1/run-36/pool.xml: stage 1 generation 28; fitness: mean of 1 trials on the plain, trial seeds 14489701978610175761">
    <lrf orientation="36" range="255" threshold="121" />
    <horizontal>
      <sub>
        <sub>
          <const value="0.7900914601368167" />
          <mul>
            <time />
            <sin>
              <add>
                <segment_id />
                <time />
              </add>
            </sin>
          </mul>
        </sub>
        <const value="0.48770518743735414" />
      </sub>
    </horizontal>
    <vertical>
      <mul>
        <sub>
          <cos>
            <time />
          </cos>
          <pi />
        </sub>
        <adf />
      </mul>
    </vertical>
  </genome>
  <genome version="2" fitness="42.742214377843965" recorded_fitness="186.63414928972642" label="from /work/main/results/paper/stage1/run-36/pool.xml: stage 1 generation 30; fitness: mean of 1 trials on the plain, trial seeds 14489701978610175761">
    <lrf orientation="36" range="255" threshold="121" />
    <horizontal>
      <sub>
        <sub>
          <const value="0.7900914601368167" />
          <mul>
            <time />
            <sin>
              <add>
                <segment_id />
                <time />
              </add>
            </sin>
          </mul>
        </sub>
        <const value="0.48770518743735414" />
      </sub>
    </horizontal>
    <vertical>
      <mul>
        <sub>
          <cos>
            <adf />
          </cos>
          <pi />
        </sub>
        <adf />
      </mul>
    </vertical>
  </genome>
</genomes>
