<?xml version="1.0" encoding="UTF-8"?>
<genomes version="2">
  <genome version="2" fitness="95.6807485915496" recorded_fitness="102.34109415072975" label="from /work/main/results/paper/stage1/run-10/pool.xml: stage 1 generation 35; fitness: mean of 1 trials on the plain, trial seeds 1812888091407226831">
    <lrf orientation="112" range="131" threshold="26" />
    <horizontal>
      <sin>
        <cos>
          <sub>
            <segment_id />
            <time />
          </sub>
        </cos>
      </sin>
    </horizontal>
    <vertical>
      <div>
        <adf />
        <time />
      </div>
    </vertical>
  </genome>
  <genome version="2" fitness="72.02619404528429" recorded_fitness="240.1245937105627" label="from /work/main/results/paper/stage1/run-10/pool.xml: stage 1 generation 38; fitness: mean of 1 trials on the plain, trial seeds 1812888091407226831">
    <lrf orientation="112" range="131" threshold="26" />
    <horizontal>
      <sin>
        <sin>
          <sin>
            <cos>
              <sub>
                <segment_id />
                <time />
              </sub>
            </cos>
          </sin>
        </sin>
      </sin>
    </horizontal>
    <vertical>
      <adf />
    </vertical>
  </genome>
  <genome version="2" fitness="68.80648896399046" recorded_fitness="71.13573885201112" label="from /work/main/results/paper/stage1/run-10/pool.xml: stage 1 generation 36; fitness: mean of 1 trials on the plain, trial seeds 1812888091407226831">
    <lrf orientation="112" range="131" threshold="26" />
    <horizontal>
      <sin>
        <sin>
          <sin>
            <cos>
              <sub>
                <segment_id />
                <time />
              </sub>
            </cos>
          </sin>
        </sin>
      </sin>
    </horizontal>
    <vertical>
      <div>
        <adf />
        <time />
      </div>
    </vertical>
  </genome>
  <genome version="2" fitness="17.14111841803978" recorded_fitness="57.12870681576392" label="from /work/main/results/paper/stage1/run-10/pool.xml: stage 1 generation 29; fitness: mean of 1 trials on the plain, trial seeds 1812888091407226831">
    <lrf orientation="187" range="111" threshold="120" />
    <horizontal>
      <sub>
        <sin>
          <sub>
            <const value="0.1001865707318137" />
            <sin>
              <sin>
                <add>
                  <time />
                  <mul>
                    <const value="1.8468223882575006" />
                    <pi />
                  </mul>
                </add>
              </sin>
            </sin>
          </sub>
        </sin>
        <cos>
          <time />
        </cos>
      </sub>
    </horizontal>
    <vertical>
      <sub>
        <div>
          <sub>
            <div>
              <div>
                <adf />
                <time />
              </div>
              <segment_id />
            </div>
            <mul>
              <div>
                <mul>
                  <const value="1.6831698540401558" />
                  <adf />
                </mul>
                <sub>
                  <adf />
                  <sub>
                    <time />
                    <adf />
                  </sub>
                </sub>
              </div>
              <sin>
                <div>
                  <mul>
                    <mul>
                      <adf />
                      <pi />
                    </mul>
                    <adf />
                  </mul>
                  <div>
                    <time />
                    <const value="0.3718771344530565" />
                  </div>
                </div>
              </sin>
            </mul>
          </sub>
          <sub>
            <time />
            <adf />
          </sub>
        </div>
        <adf />
      </sub>
    </vertical>
  </genome>
  <genome version="2" fitness="14.765782144731357" recorded_fitness="59.34138421953491" label="from /work/main/results/paper/stage1/run-10/pool.xml: stage 1 generation 14; fitness: mean of 1 trials on the plain, trial seeds 1812888091407226831">
    <lrf orientation="36" range="11" threshold="198" />
    <horizontal>
      <div>
        <sub>
          <sub>
            <const value="0.1001865707318137" />
            <sin>
              <sin>
                <add>
                  <sin>
                    <const value="0.36769571838129433" />
                  </sin>
                  <div>
                    <segment_id />
                    <time />
                  </div>
                </add>
              </sin>
            </sin>
          </sub>
          <mul>
            <const value="1.8468223882575006" />
            <pi />
          </mul>
        </sub>
        <mul>
          <const value="0.9398788184590969" />
          <sin>
            <time />
          </sin>
        </mul>
      </div>
    </horizontal>
    <vertical>
      <div>
        <pi />
        <adf />
      </div>
    </vertical>
  </genome>
  <genome version="2" fitness="0" recorded_fitness="109.58207468184881" label="from /work/main/results/paper/stage1/run-10/pool.xml: stage 1 generation 20; fitness: mean of 1 trials on the plain, trial seeds 1812888091407226831">
    <lrf orientation="51" range="154" threshold="158" />
    <horizontal>
      <cos>
        <sub>
          <sub>
            <time />
            <sub>
              <const value="1.431019327032203" />
              <segment_id />
            </sub>
          </sub>
          <sin>
            <sin>
              <add>
                <sin>
                  <const value="0.36769571838129433" />
                </sin>
                <div>
                  <segment_id />
                  <time />
                </div>
              </add>
            </sin>
          </sin>
        </sub>
      </cos>
    </horizontal>
    <vertical>
      <sin>
        <mul>
          <sub>
            <segment_id />
            <sub>
              <adf />
              <segment_id />
            </sub>
          </sub>
          <div>
            <adf />
            <sub>
              <time />
              <adf />
            </sub>
          </div>
        </mul>
      </sin>
    </vertical>
  </genome>
</genomes>
