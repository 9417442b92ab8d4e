<?xml version="1.0" encoding="UTF-8"?>
<genomes version="2">
  <genome version="2" fitness="75.05786656685363" recorded_fitness="83.77686923801915" label="from /work/main/results/paper/stage1/run-35/pool.xml: stage 1 generation 35; fitness: mean of 1 trials on the plain, trial seeds 10823866616628124766">
    <lrf orientation="68" range="97" threshold="31" />
    <horizontal>
      <div>
        <sin>
          <time />
        </sin>
        <add>
          <sub>
            <pi />
            <const value="1.2663569656059397" />
          </sub>
          <pi />
        </add>
      </div>
    </horizontal>
    <vertical>
      <sin>
        <sub>
          <div>
            <pi />
            <segment_id />
          </div>
          <sub>
            <mul>
              <segment_id />
              <segment_id />
            </mul>
            <sub>
              <div>
                <const value="0.2828921675629146" />
                <segment_id />
              </div>
              <add>
                <pi />
                <time />
              </add>
            </sub>
          </sub>
        </sub>
      </sin>
    </vertical>
  </genome>
  <genome version="2" fitness="65.04333191197519" recorded_fitness="77.98303586096634" label="from /work/main/results/paper/stage1/run-35/pool.xml: stage 1 generation 15; fitness: mean of 1 trials on the plain, trial seeds 10823866616628124766">
    <lrf orientation="68" range="97" threshold="31" />
    <horizontal>
      <div>
        <sin>
          <sin>
            <time />
          </sin>
        </sin>
        <add>
          <segment_id />
          <const value="1.7939984005330571" />
        </add>
      </div>
    </horizontal>
    <vertical>
      <sin>
        <sub>
          <div>
            <pi />
            <segment_id />
          </div>
          <sub>
            <mul>
              <segment_id />
              <segment_id />
            </mul>
            <sub>
              <div>
                <const value="0.2828921675629146" />
                <segment_id />
              </div>
              <add>
                <pi />
                <time />
              </add>
            </sub>
          </sub>
        </sub>
      </sin>
    </vertical>
  </genome>
  <genome version="2" fitness="63.336572713925726" recorded_fitness="95.54023949755103" label="from /work/main/results/paper/stage1/run-35/pool.xml: stage 1 generation 27; fitness: mean of 1 trials on the plain, trial seeds 10823866616628124766">
    <lrf orientation="68" range="97" threshold="31" />
    <horizontal>
      <div>
        <sin>
          <sub>
            <sin>
              <time />
            </sin>
            <sin>
              <div>
                <sin>
                  <cos>
                    <segment_id />
                  </cos>
                </sin>
                <add>
                  <add>
                    <pi />
                    <sub>
                      <sin>
                        <time />
                      </sin>
                      <add>
                        <cos>
                          <sin>
                            <segment_id />
                          </sin>
                        </cos>
                        <pi />
                      </add>
                    </sub>
                  </add>
                  <sub>
                    <pi />
                    <const value="1.2663569656059397" />
                  </sub>
                </add>
              </div>
            </sin>
          </sub>
        </sin>
        <add>
          <segment_id />
          <const value="1.7939984005330571" />
        </add>
      </div>
    </horizontal>
    <vertical>
      <sin>
        <sub>
          <div>
            <pi />
            <segment_id />
          </div>
          <sub>
            <mul>
              <segment_id />
              <segment_id />
            </mul>
            <sub>
              <div>
                <const value="0.2828921675629146" />
                <segment_id />
              </div>
              <add>
                <pi />
                <time />
              </add>
            </sub>
          </sub>
        </sub>
      </sin>
    </vertical>
  </genome>
  <genome version="2" fitness="63.27338375511612" recorded_fitness="79.52841440386523" label="from /work/main/results/paper/stage1/run-35/pool.xml: stage 1 generation 36; fitness: mean of 1 trials on the plain, trial seeds 10823866616628124766">
    <lrf orientation="68" range="97" threshold="31" />
    <horizontal>
      <div>
        <sin>
          <time />
        </sin>
        <add>
          <cos>
            <div>
              <sin>
                <time />
              </sin>
              <add>
                <segment_id />
                <const value="1.7939984005330571" />
              </add>
            </div>
          </cos>
          <pi />
        </add>
      </div>
    </horizontal>
    <vertical>
      <sin>
        <sub>
          <div>
            <pi />
            <segment_id />
          </div>
          <sub>
            <mul>
              <segment_id />
              <segment_id />
            </mul>
            <sub>
              <div>
                <const value="0.2828921675629146" />
                <segment_id />
              </div>
              <add>
                <pi />
                <time />
              </add>
            </sub>
          </sub>
        </sub>
      </sin>
    </vertical>
  </genome>
  <genome version="2" fitness="61.322813901004594" recorded_fitness="83.24001679626747" label="from /work/main/results/paper/stage1/run-35/pool.xml: stage 1 generation 39; fitness: mean of 1 trials on the plain, trial seeds 10823866616628124766">
    <lrf orientation="68" range="97" threshold="31" />
    <horizontal>
      <div>
        <sin>
          <time />
        </sin>
        <add>
          <cos>
            <div>
              <cos>
                <cos>
                  <add>
                    <segment_id />
                    <mul>
                      <add>
                        <segment_id />
                        <const value="1.3528707370608162" />
                      </add>
                      <mul>
                        <pi />
                        <time />
                      </mul>
                    </mul>
                  </add>
                </cos>
              </cos>
              <add>
                <segment_id />
                <const value="1.7939984005330571" />
              </add>
            </div>
          </cos>
          <pi />
        </add>
      </div>
    </horizontal>
    <vertical>
      <sin>
        <sub>
          <div>
            <pi />
            <segment_id />
          </div>
          <sub>
            <mul>
              <segment_id />
              <segment_id />
            </mul>
            <sub>
              <div>
                <const value="0.2828921675629146" />
                <segment_id />
              </div>
              <add>
                <pi />
                <time />
              </add>
            </sub>
          </sub>
        </sub>
      </sin>
    </vertical>
  </genome>
  <genome version="2" fitness="56.732976262332635" recorded_fitness="86.02988991372108" label="from /work/main/results/paper/stage1/run-35/pool.xml: stage 1 generation 38; fitness: mean of 1 trials on the plain, trial seeds 10823866616628124766">
    <lrf orientation="68" range="97" threshold="31" />
    <horizontal>
      <div>
        <sin>
          <time />
        </sin>
        <add>
          <segment_id />
          <pi />
        </add>
      </div>
    </horizontal>
    <vertical>
      <sin>
        <sub>
          <div>
            <pi />
            <segment_id />
          </div>
          <sub>
            <mul>
              <segment_id />
              <segment_id />
            </mul>
            <sub>
              <div>
                <const value="0.2828921675629146" />
                <segment_id />
              </div>
              <add>
                <pi />
                <time />
              </add>
            </sub>
          </sub>
        </sub>
      </sin>
    </vertical>
  </genome>
</genomes>
