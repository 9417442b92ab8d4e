<?xml version="1.0" encoding="UTF-8"?>
<genomes version="2">
  <genome version="2" fitness="116.64630035820575" recorded_fitness="80.66158208948352" label="from /work/main/results/paper/stage1/run-27/pool.xml: stage 1 generation 30; fitness: mean of 1 trials on the plain, trial seeds 14648834356466769929">
    <lrf orientation="2" range="79" threshold="217" />
    <horizontal>
      <sub>
        <mul>
          <cos>
            <add>
              <time />
              <segment_id />
            </add>
          </cos>
          <time />
        </mul>
        <cos>
          <div>
            <cos>
              <time />
            </cos>
            <add>
              <segment_id />
              <pi />
            </add>
          </div>
        </cos>
      </sub>
    </horizontal>
    <vertical>
      <sin>
        <add>
          <time />
          <segment_id />
        </add>
      </sin>
    </vertical>
  </genome>
  <genome version="2" fitness="22.884591907787865" recorded_fitness="84.75356420319773" label="from /work/main/results/paper/stage1/run-27/pool.xml: stage 1 generation 33; fitness: mean of 1 trials on the plain, trial seeds 14648834356466769929">
    <lrf orientation="2" range="79" threshold="217" />
    <horizontal>
      <sub>
        <mul>
          <cos>
            <add>
              <time />
              <segment_id />
            </add>
          </cos>
          <time />
        </mul>
        <cos>
          <div>
            <div>
              <add>
                <const value="0.2764240452381286" />
                <segment_id />
              </add>
              <cos>
                <time />
              </cos>
            </div>
            <add>
              <pi />
              <pi />
            </add>
          </div>
        </cos>
      </sub>
    </horizontal>
    <vertical>
      <add>
        <sin>
          <time />
        </sin>
        <div>
          <adf />
          <const value="1.9076688942968367" />
        </div>
      </add>
    </vertical>
  </genome>
  <genome version="2" fitness="16.409213287245333" recorded_fitness="59.815214390351365" label="from /work/main/results/paper/stage1/run-27/pool.xml: stage 1 generation 25; fitness: mean of 1 trials on the plain, trial seeds 14648834356466769929">
    <lrf orientation="2" range="79" threshold="217" />
    <horizontal>
      <sub>
        <mul>
          <cos>
            <add>
              <time />
              <segment_id />
            </add>
          </cos>
          <time />
        </mul>
        <cos>
          <div>
            <div>
              <add>
                <const value="0.2764240452381286" />
                <segment_id />
              </add>
              <cos>
                <time />
              </cos>
            </div>
            <add>
              <segment_id />
              <pi />
            </add>
          </div>
        </cos>
      </sub>
    </horizontal>
    <vertical>
      <mul>
        <sin>
          <time />
        </sin>
        <pi />
      </mul>
    </vertical>
  </genome>
  <genome version="2" fitness="15.998578422711091" recorded_fitness="117.25041574017608" label="from /work/main/results/paper/stage1/run-27/pool.xml: stage 1 generation 30; fitness: mean of 1 trials on the plain, trial seeds 14648834356466769929">
    <lrf orientation="2" range="79" threshold="217" />
    <horizontal>
      <sub>
        <mul>
          <cos>
            <add>
              <time />
              <segment_id />
            </add>
          </cos>
          <time />
        </mul>
        <cos>
          <div>
            <cos>
              <mul>
                <const value="1.1685895000172986" />
                <const value="0.49084762122563386" />
              </mul>
            </cos>
            <add>
              <segment_id />
              <pi />
            </add>
          </div>
        </cos>
      </sub>
    </horizontal>
    <vertical>
      <adf />
    </vertical>
  </genome>
  <genome version="2" fitness="14.150847762846166" recorded_fitness="227.74381678120142" label="from /work/main/results/paper/stage1/run-27/pool.xml: stage 1 generation 33; fitness: mean of 1 trials on the plain, trial seeds 14648834356466769929">
    <lrf orientation="2" range="79" threshold="217" />
    <horizontal>
      <sub>
        <mul>
          <cos>
            <add>
              <time />
              <segment_id />
            </add>
          </cos>
          <time />
        </mul>
        <cos>
          <div>
            <div>
              <add>
                <const value="0.2764240452381286" />
                <segment_id />
              </add>
              <cos>
                <time />
              </cos>
            </div>
            <add>
              <segment_id />
              <pi />
            </add>
          </div>
        </cos>
      </sub>
    </horizontal>
    <vertical>
      <div>
        <adf />
        <const value="1.9076688942968367" />
      </div>
    </vertical>
  </genome>
  <genome version="2" fitness="11.43884942547218" recorded_fitness="71.6072746910025" label="from /work/main/results/paper/stage1/run-27/pool.xml: stage 1 generation 23; fitness: mean of 1 trials on the plain, trial seeds 14648834356466769929">
    <lrf orientation="52" range="14" threshold="168" />
    <horizontal>
      <mul>
        <cos>
          <sub>
            <time />
            <segment_id />
          </sub>
        </cos>
        <cos>
          <pi />
        </cos>
      </mul>
    </horizontal>
    <vertical>
      <sin>
        <mul>
          <sub>
            <time />
            <segment_id />
          </sub>
          <sin>
            <mul>
              <adf />
              <const value="0.7643060688906875" />
            </mul>
          </sin>
        </mul>
      </sin>
    </vertical>
  </genome>
</genomes>
