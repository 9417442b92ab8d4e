<?xml version="1.0" encoding="UTF-8"?>
<genomes version="2">
  <genome version="2" fitness="50.399319406329546" recorded_fitness="53.66722276671867" label="from /work/main/results/paper/stage1/run-11/pool.xml: stage 1 generation 16; fitness: mean of 1 trials on the plain, trial seeds 11813674707179123679">
    <lrf orientation="93" range="162" threshold="31" />
    <horizontal>
      <sin>
        <add>
          <add>
            <pi />
            <const value="1.9649746517762425" />
          </add>
          <cos>
            <sub>
              <cos>
                <cos>
                  <div>
                    <mul>
                      <segment_id />
                      <time />
                    </mul>
                    <segment_id />
                  </div>
                </cos>
              </cos>
              <add>
                <sin>
                  <time />
                </sin>
                <sin>
                  <time />
                </sin>
              </add>
            </sub>
          </cos>
        </add>
      </sin>
    </horizontal>
    <vertical>
      <sin>
        <div>
          <cos>
            <sin>
              <add>
                <pi />
                <segment_id />
              </add>
            </sin>
          </cos>
          <sin>
            <segment_id />
          </sin>
        </div>
      </sin>
    </vertical>
  </genome>
  <genome version="2" fitness="42.48421154895555" recorded_fitness="51.88385452667731" label="from /work/main/results/paper/stage1/run-11/pool.xml: stage 1 generation 3; fitness: mean of 1 trials on the plain, trial seeds 11813674707179123679">
    <lrf orientation="93" range="162" threshold="31" />
    <horizontal>
      <cos>
        <mul>
          <sub>
            <sin>
              <time />
            </sin>
            <pi />
          </sub>
          <cos>
            <pi />
          </cos>
        </mul>
      </cos>
    </horizontal>
    <vertical>
      <sin>
        <div>
          <cos>
            <sin>
              <add>
                <pi />
                <segment_id />
              </add>
            </sin>
          </cos>
          <sin>
            <segment_id />
          </sin>
        </div>
      </sin>
    </vertical>
  </genome>
  <genome version="2" fitness="31.67262887547688" recorded_fitness="46.62137238475972" label="from /work/main/results/paper/stage1/run-11/pool.xml: stage 1 generation 34; fitness: mean of 1 trials on the plain, trial seeds 11813674707179123679">
    <lrf orientation="93" range="162" threshold="31" />
    <horizontal>
      <sin>
        <add>
          <add>
            <pi />
            <const value="1.9649746517762425" />
          </add>
          <cos>
            <sub>
              <cos>
                <time />
              </cos>
              <add>
                <sin>
                  <time />
                </sin>
                <cos>
                  <cos>
                    <mul>
                      <time />
                      <sin>
                        <time />
                      </sin>
                    </mul>
                  </cos>
                </cos>
              </add>
            </sub>
          </cos>
        </add>
      </sin>
    </horizontal>
    <vertical>
      <cos>
        <sub>
          <div>
            <sub>
              <sub>
                <segment_id />
                <time />
              </sub>
              <sin>
                <adf />
              </sin>
            </sub>
            <cos>
              <div>
                <pi />
                <cos>
                  <pi />
                </cos>
              </div>
            </cos>
          </div>
          <mul>
            <div>
              <const value="1.3387787672191174" />
              <const value="1.7261248841128085" />
            </div>
            <const value="1.19580268550161" />
          </mul>
        </sub>
      </cos>
    </vertical>
  </genome>
  <genome version="2" fitness="26.611803323119208" recorded_fitness="46.45073845533169" label="from /work/main/results/paper/stage1/run-11/pool.xml: stage 1 generation 34; fitness: mean of 1 trials on the plain, trial seeds 11813674707179123679">
    <lrf orientation="69" range="192" threshold="227" />
    <horizontal>
      <div>
        <cos>
          <cos>
            <time />
          </cos>
        </cos>
        <cos>
          <pi />
        </cos>
      </div>
    </horizontal>
    <vertical>
      <sub>
        <cos>
          <sin>
            <cos>
              <const value="0.3728064636377262" />
            </cos>
          </sin>
        </cos>
        <mul>
          <mul>
            <div>
              <adf />
              <sin>
                <segment_id />
              </sin>
            </div>
            <sin>
              <mul>
                <sin>
                  <time />
                </sin>
                <sin>
                  <sin>
                    <segment_id />
                  </sin>
                </sin>
              </mul>
            </sin>
          </mul>
          <segment_id />
        </mul>
      </sub>
    </vertical>
  </genome>
  <genome version="2" fitness="22.30236902039336" recorded_fitness="46.88063327516609" label="from /work/main/results/paper/stage1/run-11/pool.xml: stage 1 generation 8; fitness: mean of 1 trials on the plain, trial seeds 11813674707179123679">
    <lrf orientation="190" range="43" threshold="223" />
    <horizontal>
      <sub>
        <cos>
          <const value="1.5262092784916452" />
        </cos>
        <add>
          <sin>
            <time />
          </sin>
          <sin>
            <segment_id />
          </sin>
        </add>
      </sub>
    </horizontal>
    <vertical>
      <sub>
        <sub>
          <sin>
            <segment_id />
          </sin>
          <div>
            <segment_id />
            <segment_id />
          </div>
        </sub>
        <sub>
          <mul>
            <adf />
            <pi />
          </mul>
          <div>
            <adf />
            <segment_id />
          </div>
        </sub>
      </sub>
    </vertical>
  </genome>
  <genome version="2" fitness="21.16153195043685" recorded_fitness="61.313964604671554" label="from /work/main/results/paper/stage1/run-11/pool.xml: stage 1 generation 14; fitness: mean of 1 trials on the plain, trial seeds 11813674707179123679">
    <lrf orientation="248" range="181" threshold="44" />
    <horizontal>
      <cos>
        <div>
          <sub>
            <mul>
              <segment_id />
              <time />
            </mul>
            <pi />
          </sub>
          <cos>
            <time />
          </cos>
        </div>
      </cos>
    </horizontal>
    <vertical>
      <div>
        <sin>
          <sin>
            <sin>
              <adf />
            </sin>
          </sin>
        </sin>
        <pi />
      </div>
    </vertical>
  </genome>
</genomes>
