<?xml version="1.0" encoding="UTF-8"?>
<genomes version="2">
  <genome version="2" fitness="161.9444533645636" recorded_fitness="319.1010763525389" label="from /work/main/results/paper/stage1/run-25/pool.xml: stage 1 generation 27; fitness: mean of 1 trials on the plain, trial seeds 6799261697363007734">
    <lrf orientation="252" range="224" threshold="240" />
    <horizontal>
      <cos>
        <sub>
          <time />
          <segment_id />
        </sub>
      </cos>
    </horizontal>
    <vertical>
      <sin>
        <adf />
      </sin>
    </vertical>
  </genome>
  <genome version="2" fitness="62.88245962904383" recorded_fitness="98.53160165413247" label="from /work/main/results/paper/stage1/run-25/pool.xml: stage 1 generation 12; fitness: mean of 1 trials on the plain, trial seeds 6799261697363007734">
    <lrf orientation="53" range="56" threshold="244" />
    <horizontal>
      <sin>
        <sub>
          <time />
          <segment_id />
        </sub>
      </sin>
    </horizontal>
    <vertical>
      <div>
        <add>
          <mul>
            <add>
              <adf />
              <segment_id />
            </add>
            <sin>
              <sub>
                <cos>
                  <pi />
                </cos>
                <adf />
              </sub>
            </sin>
          </mul>
          <cos>
            <sub>
              <sin>
                <time />
              </sin>
              <pi />
            </sub>
          </cos>
        </add>
        <time />
      </div>
    </vertical>
  </genome>
  <genome version="2" fitness="51.99468857809835" recorded_fitness="102.43897325192334" label="from /work/main/results/paper/stage1/run-25/pool.xml: stage 1 generation 25; fitness: mean of 1 trials on the plain, trial seeds 6799261697363007734">
    <lrf orientation="53" range="56" threshold="244" />
    <horizontal>
      <sin>
        <sub>
          <time />
          <segment_id />
        </sub>
      </sin>
    </horizontal>
    <vertical>
      <mul>
        <add>
          <div>
            <const value="0.8933165294695695" />
            <adf />
          </div>
          <add>
            <time />
            <adf />
          </add>
        </add>
        <adf />
      </mul>
    </vertical>
  </genome>
  <genome version="2" fitness="22.692127773854235" recorded_fitness="133.88638267843115" label="from /work/main/results/paper/stage1/run-25/pool.xml: stage 1 generation 15; fitness: mean of 1 trials on the plain, trial seeds 6799261697363007734">
    <lrf orientation="53" range="56" threshold="244" />
    <horizontal>
      <sin>
        <sub>
          <time />
          <segment_id />
        </sub>
      </sin>
    </horizontal>
    <vertical>
      <div>
        <add>
          <mul>
            <add>
              <adf />
              <segment_id />
            </add>
            <sin>
              <sub>
                <div>
                  <sin>
                    <sub>
                      <const value="0.88499768794733" />
                      <adf />
                    </sub>
                  </sin>
                  <const value="0.88499768794733" />
                </div>
                <adf />
              </sub>
            </sin>
          </mul>
          <add>
            <pi />
            <adf />
          </add>
        </add>
        <time />
      </div>
    </vertical>
  </genome>
  <genome version="2" fitness="0" recorded_fitness="122.99027551192776" label="from /work/main/results/paper/stage1/run-25/pool.xml: stage 1 generation 24; fitness: mean of 1 trials on the plain, trial seeds 6799261697363007734">
    <lrf orientation="53" range="56" threshold="244" />
    <horizontal>
      <sin>
        <sub>
          <time />
          <segment_id />
        </sub>
      </sin>
    </horizontal>
    <vertical>
      <mul>
        <add>
          <div>
            <const value="0.8933165294695695" />
            <adf />
          </div>
          <add>
            <time />
            <adf />
          </add>
        </add>
        <mul>
          <mul>
            <adf />
            <sin>
              <add>
                <pi />
                <const value="1.998093836059721" />
              </add>
            </sin>
          </mul>
          <mul>
            <adf />
            <adf />
          </mul>
        </mul>
      </mul>
    </vertical>
  </genome>
  <genome version="2" fitness="0" recorded_fitness="122.0686163762061" label="from /work/main/results/paper/stage1/run-25/pool.xml: stage 1 generation 14; fitness: mean of 1 trials on the plain, trial seeds 6799261697363007734">
    <lrf orientation="53" range="56" threshold="244" />
    <horizontal>
      <sin>
        <sub>
          <time />
          <segment_id />
        </sub>
      </sin>
    </horizontal>
    <vertical>
      <div>
        <add>
          <mul>
            <add>
              <adf />
              <segment_id />
            </add>
            <sin>
              <sub>
                <cos>
                  <pi />
                </cos>
                <adf />
              </sub>
            </sin>
          </mul>
          <sin>
            <pi />
          </sin>
        </add>
        <time />
      </div>
    </vertical>
  </genome>
</genomes>
