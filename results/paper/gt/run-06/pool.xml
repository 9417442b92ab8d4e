<?xml version="1.0" encoding="UTF-8"?>
<genomes version="2">
  <genome version="2" fitness="216.1683133499886" recorded_fitness="288.1908661988995" label="from /work/main/results/paper/stage1/run-06/pool.xml: stage 1 generation 31; fitness: mean of 1 trials on the plain, trial seeds 18228283759677197417">
    <lrf orientation="187" range="228" threshold="170" />
    <horizontal>
      <div>
        <sin>
          <sub>
            <segment_id />
            <time />
          </sub>
        </sin>
        <sin>
          <const value="0.7873451913972782" />
        </sin>
      </div>
    </horizontal>
    <vertical>
      <sin>
        <sub>
          <const value="0.01023457760407176" />
          <adf />
        </sub>
      </sin>
    </vertical>
  </genome>
  <genome version="2" fitness="140.12194162972344" recorded_fitness="203.98366663019928" label="from /work/main/results/paper/stage1/run-06/pool.xml: stage 1 generation 34; fitness: mean of 1 trials on the plain, trial seeds 18228283759677197417">
    <lrf orientation="205" range="1" threshold="157" />
    <horizontal>
      <div>
        <sub>
          <cos>
            <sin>
              <time />
            </sin>
          </cos>
          <time />
        </sub>
        <div>
          <sin>
            <sub>
              <segment_id />
              <time />
            </sub>
          </sin>
          <mul>
            <segment_id />
            <time />
          </mul>
        </div>
      </div>
    </horizontal>
    <vertical>
      <adf />
    </vertical>
  </genome>
  <genome version="2" fitness="121.77673795012595" recorded_fitness="226.57639752753255" label="from /work/main/results/paper/stage1/run-06/pool.xml: stage 1 generation 39; fitness: mean of 1 trials on the plain, trial seeds 18228283759677197417">
    <lrf orientation="205" range="1" threshold="157" />
    <horizontal>
      <sin>
        <sub>
          <segment_id />
          <time />
        </sub>
      </sin>
    </horizontal>
    <vertical>
      <sin>
        <adf />
      </sin>
    </vertical>
  </genome>
  <genome version="2" fitness="67.78487921271822" recorded_fitness="263.8235574084295" label="from /work/main/results/paper/stage1/run-06/pool.xml: stage 1 generation 38; fitness: mean of 1 trials on the plain, trial seeds 18228283759677197417">
    <lrf orientation="94" range="14" threshold="115" />
    <horizontal>
      <sin>
        <sub>
          <segment_id />
          <time />
        </sub>
      </sin>
    </horizontal>
    <vertical>
      <sub>
        <const value="0.01023457760407176" />
        <adf />
      </sub>
    </vertical>
  </genome>
  <genome version="2" fitness="0" recorded_fitness="319.7754176925266" label="from /work/main/results/paper/stage1/run-06/pool.xml: stage 1 generation 20; fitness: mean of 1 trials on the plain, trial seeds 18228283759677197417">
    <lrf orientation="171" range="237" threshold="122" />
    <horizontal>
      <sin>
        <sub>
          <segment_id />
          <time />
        </sub>
      </sin>
    </horizontal>
    <vertical>
      <sin>
        <sub>
          <const value="0.01023457760407176" />
          <adf />
        </sub>
      </sin>
    </vertical>
  </genome>
  <genome version="2" fitness="0" recorded_fitness="292.1870322551952" label="from /work/main/results/paper/stage1/run-06/pool.xml: stage 1 generation 18; fitness: mean of 1 trials on the plain, trial seeds 18228283759677197417">
    <lrf orientation="53" range="195" threshold="92" />
    <horizontal>
      <sin>
        <sub>
          <segment_id />
          <time />
        </sub>
      </sin>
    </horizontal>
    <vertical>
      <sin>
        <sub>
          <const value="0.01023457760407176" />
          <adf />
        </sub>
      </sin>
    </vertical>
  </genome>
</genomes>
