<?xml version="1.0" encoding="UTF-8"?>
<genomes version="2">
  <genome version="2" fitness="38.9626334955418" recorded_fitness="98.32218657996967" label="from /work/main/results/paper/stage1/run-31/pool.xml: stage 1 generation 5; fitness: mean of 1 trials on the plain, trial seeds 9767489174417219615">
    <lrf orientation="224" range="150" threshold="182" />
    <horizontal>
      <cos>
        <sub>
          <add>
            <time />
            <segment_id />
          </add>
          <pi />
        </sub>
      </cos>
    </horizontal>
    <vertical>
      <sin>
        <adf />
      </sin>
    </vertical>
  </genome>
  <genome version="2" fitness="29.194233869347084" recorded_fitness="71.107371292423" label="from /work/main/results/paper/stage1/run-31/pool.xml: stage 1 generation 13; fitness: mean of 1 trials on the plain, trial seeds 9767489174417219615">
    <lrf orientation="119" range="48" threshold="93" />
    <horizontal>
      <cos>
        <sub>
          <segment_id />
          <time />
        </sub>
      </cos>
    </horizontal>
    <vertical>
      <div>
        <sub>
          <time />
          <add>
            <time />
            <sub>
              <sub>
                <time />
                <const value="1.9419125887965882" />
              </sub>
              <pi />
            </sub>
          </add>
        </sub>
        <div>
          <cos>
            <pi />
          </cos>
          <sin>
            <time />
          </sin>
        </div>
      </div>
    </vertical>
  </genome>
  <genome version="2" fitness="14.521699534818529" recorded_fitness="87.43347008132353" label="from /work/main/results/paper/stage1/run-31/pool.xml: stage 1 generation 30; fitness: mean of 1 trials on the plain, trial seeds 9767489174417219615">
    <lrf orientation="32" range="28" threshold="23" />
    <horizontal>
      <cos>
        <add>
          <add>
            <time />
            <segment_id />
          </add>
          <cos>
            <pi />
          </cos>
        </add>
      </cos>
    </horizontal>
    <vertical>
      <mul>
        <time />
        <adf />
      </mul>
    </vertical>
  </genome>
  <genome version="2" fitness="7.363641015956554" recorded_fitness="66.2131401219679" label="from /work/main/results/paper/stage1/run-31/pool.xml: stage 1 generation 35; fitness: mean of 1 trials on the plain, trial seeds 9767489174417219615">
    <lrf orientation="18" range="242" threshold="125" />
    <horizontal>
      <div>
        <cos>
          <sub>
            <segment_id />
            <time />
          </sub>
        </cos>
        <sub>
          <sin>
            <time />
          </sin>
          <const value="1.1604444411841404" />
        </sub>
      </div>
    </horizontal>
    <vertical>
      <cos>
        <sub>
          <mul>
            <sub>
              <add>
                <pi />
                <pi />
              </add>
              <mul>
                <time />
                <cos>
                  <cos>
                    <time />
                  </cos>
                </cos>
              </mul>
            </sub>
            <mul>
              <add>
                <pi />
                <time />
              </add>
              <cos>
                <time />
              </cos>
            </mul>
          </mul>
          <cos>
            <pi />
          </cos>
        </sub>
      </cos>
    </vertical>
  </genome>
  <genome version="2" fitness="0" recorded_fitness="102.09009834115636" label="from /work/main/results/paper/stage1/run-31/pool.xml: stage 1 generation 32; fitness: mean of 1 trials on the plain, trial seeds 9767489174417219615">
    <lrf orientation="32" range="28" threshold="23" />
    <horizontal>
      <cos>
        <add>
          <mul>
            <sin>
              <const value="1.7493525323197006" />
            </sin>
            <add>
              <segment_id />
              <time />
            </add>
          </mul>
          <cos>
            <pi />
          </cos>
        </add>
      </cos>
    </horizontal>
    <vertical>
      <mul>
        <time />
        <adf />
      </mul>
    </vertical>
  </genome>
  <genome version="2" fitness="0" recorded_fitness="72.54863156753353" label="from /work/main/results/paper/stage1/run-31/pool.xml: stage 1 generation 21; fitness: mean of 1 trials on the plain, trial seeds 9767489174417219615">
    <lrf orientation="32" range="28" threshold="23" />
    <horizontal>
      <cos>
        <add>
          <sub>
            <segment_id />
            <sub>
              <cos>
                <segment_id />
              </cos>
              <div>
                <sub>
                  <div>
                    <time />
                    <time />
                  </div>
                  <const value="1.1604444411841404" />
                </sub>
                <div>
                  <time />
                  <segment_id />
                </div>
              </div>
            </sub>
          </sub>
          <add>
            <segment_id />
            <time />
          </add>
        </add>
      </cos>
    </horizontal>
    <vertical>
      <mul>
        <cos>
          <sub>
            <mul>
              <div>
                <pi />
                <const value="1.2417996425489828" />
              </div>
              <cos>
                <pi />
              </cos>
            </mul>
            <add>
              <segment_id />
              <const value="0.5224724971387649" />
            </add>
          </sub>
        </cos>
        <adf />
      </mul>
    </vertical>
  </genome>
</genomes>
