<?xml version="1.0" encoding="UTF-8"?>
<genomes version="2">
  <genome version="2" fitness="46.0075482030915" recorded_fitness="48.401264885355594" label="from /work/main/results/paper/stage1/run-28/pool.xml: stage 1 generation 33; fitness: mean of 1 trials on the plain, trial seeds 12695579071448607303">
    <lrf orientation="247" range="253" threshold="130" />
    <horizontal>
      <sin>
        <sub>
          <mul>
            <cos>
              <const value="0.9579491319817655" />
            </cos>
            <sub>
              <mul>
                <pi />
                <add>
                  <time />
                  <segment_id />
                </add>
              </mul>
              <segment_id />
            </sub>
          </mul>
          <sub>
            <div>
              <pi />
              <pi />
            </div>
            <segment_id />
          </sub>
        </sub>
      </sin>
    </horizontal>
    <vertical>
      <sub>
        <cos>
          <segment_id />
        </cos>
        <div>
          <cos>
            <segment_id />
          </cos>
          <mul>
            <const value="1.3624732976259573" />
            <segment_id />
          </mul>
        </div>
      </sub>
    </vertical>
  </genome>
  <genome version="2" fitness="44.56691171014199" recorded_fitness="49.05176196326692" label="from /work/main/results/paper/stage1/run-28/pool.xml: stage 1 generation 29; fitness: mean of 1 trials on the plain, trial seeds 12695579071448607303">
    <lrf orientation="247" range="253" threshold="130" />
    <horizontal>
      <sin>
        <sub>
          <mul>
            <cos>
              <const value="0.9579491319817655" />
            </cos>
            <sub>
              <mul>
                <pi />
                <add>
                  <time />
                  <segment_id />
                </add>
              </mul>
              <segment_id />
            </sub>
          </mul>
          <sub>
            <const value="0.21093635957810508" />
            <segment_id />
          </sub>
        </sub>
      </sin>
    </horizontal>
    <vertical>
      <sub>
        <cos>
          <segment_id />
        </cos>
        <div>
          <cos>
            <segment_id />
          </cos>
          <mul>
            <const value="1.3624732976259573" />
            <segment_id />
          </mul>
        </div>
      </sub>
    </vertical>
  </genome>
  <genome version="2" fitness="42.07160302294997" recorded_fitness="41.21529961972911" label="from /work/main/results/paper/stage1/run-28/pool.xml: stage 1 generation 11; fitness: mean of 1 trials on the plain, trial seeds 12695579071448607303">
    <lrf orientation="3" range="216" threshold="190" />
    <horizontal>
      <add>
        <div>
          <sub>
            <const value="0.07435162098342363" />
            <segment_id />
          </sub>
          <div>
            <const value="1.726709204572889" />
            <const value="1.5007986565136957" />
          </div>
        </div>
        <cos>
          <cos>
            <time />
          </cos>
        </cos>
      </add>
    </horizontal>
    <vertical>
      <mul>
        <sin>
          <sin>
            <sub>
              <segment_id />
              <const value="0.3991716983041975" />
            </sub>
          </sin>
        </sin>
        <adf />
      </mul>
    </vertical>
  </genome>
  <genome version="2" fitness="18.704438711060014" recorded_fitness="48.126957174814144" label="from /work/main/results/paper/stage1/run-28/pool.xml: stage 1 generation 18; fitness: mean of 1 trials on the plain, trial seeds 12695579071448607303">
    <lrf orientation="122" range="242" threshold="166" />
    <horizontal>
      <div>
        <sin>
          <div>
            <segment_id />
            <add>
              <cos>
                <pi />
              </cos>
              <cos>
                <const value="0.9579491319817655" />
              </cos>
            </add>
          </div>
        </sin>
        <cos>
          <cos>
            <time />
          </cos>
        </cos>
      </div>
    </horizontal>
    <vertical>
      <sub>
        <cos>
          <adf />
        </cos>
        <sin>
          <pi />
        </sin>
      </sub>
    </vertical>
  </genome>
  <genome version="2" fitness="8.62762466330325" recorded_fitness="46.24958675040591" label="from /work/main/results/paper/stage1/run-28/pool.xml: stage 1 generation 8; fitness: mean of 1 trials on the plain, trial seeds 12695579071448607303">
    <lrf orientation="122" range="242" threshold="166" />
    <horizontal>
      <cos>
        <time />
      </cos>
    </horizontal>
    <vertical>
      <sub>
        <cos>
          <sub>
            <time />
            <mul>
              <adf />
              <segment_id />
            </mul>
          </sub>
        </cos>
        <mul>
          <sin>
            <pi />
          </sin>
          <time />
        </mul>
      </sub>
    </vertical>
  </genome>
  <genome version="2" fitness="0" recorded_fitness="54.14577748969062" label="from /work/main/results/paper/stage1/run-28/pool.xml: stage 1 generation 5; fitness: mean of 1 trials on the plain, trial seeds 12695579071448607303">
    <lrf orientation="3" range="216" threshold="190" />
    <horizontal>
      <cos>
        <add>
          <time />
          <segment_id />
        </add>
      </cos>
    </horizontal>
    <vertical>
      <mul>
        <sin>
          <sin>
            <sub>
              <segment_id />
              <const value="0.3991716983041975" />
            </sub>
          </sin>
        </sin>
        <sin>
          <add>
            <cos>
              <pi />
            </cos>
            <add>
              <const value="0.20513702391663124" />
              <segment_id />
            </add>
          </add>
        </sin>
      </mul>
    </vertical>
  </genome>
</genomes>
