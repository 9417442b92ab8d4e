<?xml version="1.0" encoding="UTF-8"?>
<genomes version="2">
  <genome version="2" fitness="113.46907809314834" recorded_fitness="122.95845541428848" label="from /work/main/results/paper/stage1/run-33/pool.xml: stage 1 generation 30; fitness: mean of 1 trials on the plain, trial seeds 6192941389537715517">
    <lrf orientation="50" range="22" threshold="45" />
    <horizontal>
      <sin>
        <sub>
          <sub>
            <sin>
              <add>
                <segment_id />
                <time />
              </add>
            </sin>
            <cos>
              <add>
                <segment_id />
                <time />
              </add>
            </cos>
          </sub>
          <sin>
            <pi />
          </sin>
        </sub>
      </sin>
    </horizontal>
    <vertical>
      <mul>
        <div>
          <adf />
          <mul>
            <time />
            <const value="0.7119504542987476" />
          </mul>
        </div>
        <const value="0.7119504542987476" />
      </mul>
    </vertical>
  </genome>
  <genome version="2" fitness="88.21936414899757" recorded_fitness="101.17815993404577" label="from /work/main/results/paper/stage1/run-33/pool.xml: stage 1 generation 38; fitness: mean of 1 trials on the plain, trial seeds 6192941389537715517">
    <lrf orientation="50" range="22" threshold="45" />
    <horizontal>
      <sin>
        <sub>
          <sub>
            <sin>
              <add>
                <segment_id />
                <time />
              </add>
            </sin>
            <cos>
              <add>
                <segment_id />
                <time />
              </add>
            </cos>
          </sub>
          <sin>
            <pi />
          </sin>
        </sub>
      </sin>
    </horizontal>
    <vertical>
      <mul>
        <div>
          <adf />
          <div>
            <adf />
            <div>
              <adf />
              <time />
            </div>
          </div>
        </div>
        <const value="0.7119504542987476" />
      </mul>
    </vertical>
  </genome>
  <genome version="2" fitness="46.94957763961731" recorded_fitness="116.38657573210618" label="from /work/main/results/paper/stage1/run-33/pool.xml: stage 1 generation 38; fitness: mean of 1 trials on the plain, trial seeds 6192941389537715517">
    <lrf orientation="50" range="22" threshold="45" />
    <horizontal>
      <sin>
        <sub>
          <sub>
            <sin>
              <add>
                <segment_id />
                <time />
              </add>
            </sin>
            <cos>
              <add>
                <segment_id />
                <time />
              </add>
            </cos>
          </sub>
          <sin>
            <pi />
          </sin>
        </sub>
      </sin>
    </horizontal>
    <vertical>
      <div>
        <adf />
        <time />
      </div>
    </vertical>
  </genome>
  <genome version="2" fitness="45.7811442091683" recorded_fitness="110.38957746716346" label="from /work/main/results/paper/stage1/run-33/pool.xml: stage 1 generation 39; fitness: mean of 1 trials on the plain, trial seeds 6192941389537715517">
    <lrf orientation="183" range="171" threshold="81" />
    <horizontal>
      <sin>
        <sub>
          <sub>
            <sin>
              <add>
                <segment_id />
                <time />
              </add>
            </sin>
            <cos>
              <add>
                <segment_id />
                <time />
              </add>
            </cos>
          </sub>
          <sin>
            <pi />
          </sin>
        </sub>
      </sin>
    </horizontal>
    <vertical>
      <div>
        <adf />
        <add>
          <time />
          <segment_id />
        </add>
      </div>
    </vertical>
  </genome>
  <genome version="2" fitness="42.57318154285729" recorded_fitness="158.32469456076942" label="from /work/main/results/paper/stage1/run-33/pool.xml: stage 1 generation 21; fitness: mean of 1 trials on the plain, trial seeds 6192941389537715517">
    <lrf orientation="183" range="171" threshold="81" />
    <horizontal>
      <sin>
        <cos>
          <add>
            <segment_id />
            <time />
          </add>
        </cos>
      </sin>
    </horizontal>
    <vertical>
      <adf />
    </vertical>
  </genome>
  <genome version="2" fitness="41.34297853555088" recorded_fitness="100.90939067406094" label="from /work/main/results/paper/stage1/run-33/pool.xml: stage 1 generation 19; fitness: mean of 1 trials on the plain, trial seeds 6192941389537715517">
    <lrf orientation="183" range="171" threshold="81" />
    <horizontal>
      <sin>
        <cos>
          <add>
            <segment_id />
            <time />
          </add>
        </cos>
      </sin>
    </horizontal>
    <vertical>
      <div>
        <adf />
        <mul>
          <time />
          <const value="0.7119504542987476" />
        </mul>
      </div>
    </vertical>
  </genome>
</genomes>
