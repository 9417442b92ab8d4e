<?xml version="1.0" encoding="UTF-8"?>
<genomes version="2">
  <genome version="2" fitness="286.83309286935196" recorded_fitness="178.8230315784361" label="from /work/main/results/paper/stage1/run-26/pool.xml: stage 1 generation 22; fitness: mean of 1 trials on the plain, trial seeds 15782567784035150861">
    <lrf orientation="244" range="117" threshold="133" />
    <horizontal>
      <sub>
        <div>
          <sub>
            <time />
            <pi />
          </sub>
          <add>
            <mul>
              <pi />
              <sub>
                <time />
                <time />
              </sub>
            </mul>
            <sin>
              <add>
                <time />
                <segment_id />
              </add>
            </sin>
          </add>
        </div>
        <sin>
          <mul>
            <sin>
              <div>
                <pi />
                <time />
              </div>
            </sin>
            <pi />
          </mul>
        </sin>
      </sub>
    </horizontal>
    <vertical>
      <add>
        <sin>
          <add>
            <time />
            <const value="1.6413578442987233" />
          </add>
        </sin>
        <sub>
          <pi />
          <mul>
            <const value="1.01191906137353" />
            <adf />
          </mul>
        </sub>
      </add>
    </vertical>
  </genome>
  <genome version="2" fitness="246.41847293253406" recorded_fitness="159.8423191355446" label="from /work/main/results/paper/stage1/run-26/pool.xml: stage 1 generation 30; fitness: mean of 1 trials on the plain, trial seeds 15782567784035150861">
    <lrf orientation="244" range="117" threshold="133" />
    <horizontal>
      <sub>
        <div>
          <sub>
            <time />
            <pi />
          </sub>
          <add>
            <mul>
              <pi />
              <sub>
                <time />
                <time />
              </sub>
            </mul>
            <sin>
              <sin>
                <add>
                  <time />
                  <segment_id />
                </add>
              </sin>
            </sin>
          </add>
        </div>
        <sin>
          <mul>
            <sin>
              <sin>
                <mul>
                  <sin>
                    <div>
                      <pi />
                      <time />
                    </div>
                  </sin>
                  <pi />
                </mul>
              </sin>
            </sin>
            <pi />
          </mul>
        </sin>
      </sub>
    </horizontal>
    <vertical>
      <add>
        <sin>
          <cos>
            <mul>
              <time />
              <cos>
                <adf />
              </cos>
            </mul>
          </cos>
        </sin>
        <sub>
          <pi />
          <mul>
            <mul>
              <pi />
              <time />
            </mul>
            <adf />
          </mul>
        </sub>
      </add>
    </vertical>
  </genome>
  <genome version="2" fitness="210.12103204060622" recorded_fitness="196.00563287671096" label="from /work/main/results/paper/stage1/run-26/pool.xml: stage 1 generation 31; fitness: mean of 1 trials on the plain, trial seeds 15782567784035150861">
    <lrf orientation="244" range="117" threshold="133" />
    <horizontal>
      <sub>
        <div>
          <sub>
            <cos>
              <sin>
                <pi />
              </sin>
            </cos>
            <add>
              <div>
                <pi />
                <time />
              </div>
              <sub>
                <time />
                <time />
              </sub>
            </add>
          </sub>
          <add>
            <mul>
              <pi />
              <mul>
                <const value="0.1300914512330409" />
                <div>
                  <pi />
                  <time />
                </div>
              </mul>
            </mul>
            <sin>
              <add>
                <time />
                <segment_id />
              </add>
            </sin>
          </add>
        </div>
        <sin>
          <mul>
            <sin>
              <div>
                <pi />
                <time />
              </div>
            </sin>
            <pi />
          </mul>
        </sin>
      </sub>
    </horizontal>
    <vertical>
      <add>
        <sin>
          <mul>
            <pi />
            <const value="1.6413578442987233" />
          </mul>
        </sin>
        <sub>
          <pi />
          <mul>
            <mul>
              <pi />
              <time />
            </mul>
            <adf />
          </mul>
        </sub>
      </add>
    </vertical>
  </genome>
  <genome version="2" fitness="200.54199509748307" recorded_fitness="167.30797966838725" label="from /work/main/results/paper/stage1/run-26/pool.xml: stage 1 generation 33; fitness: mean of 1 trials on the plain, trial seeds 15782567784035150861">
    <lrf orientation="244" range="117" threshold="133" />
    <horizontal>
      <sub>
        <div>
          <sub>
            <pi />
            <add>
              <div>
                <pi />
                <time />
              </div>
              <mul>
                <time />
                <const value="0.01650218602098308" />
              </mul>
            </add>
          </sub>
          <add>
            <mul>
              <pi />
              <mul>
                <const value="0.1300914512330409" />
                <div>
                  <pi />
                  <time />
                </div>
              </mul>
            </mul>
            <sin>
              <add>
                <time />
                <segment_id />
              </add>
            </sin>
          </add>
        </div>
        <sin>
          <mul>
            <sin>
              <div>
                <pi />
                <time />
              </div>
            </sin>
            <pi />
          </mul>
        </sin>
      </sub>
    </horizontal>
    <vertical>
      <add>
        <sin>
          <cos>
            <mul>
              <time />
              <cos>
                <adf />
              </cos>
            </mul>
          </cos>
        </sin>
        <sub>
          <pi />
          <mul>
            <mul>
              <pi />
              <time />
            </mul>
            <adf />
          </mul>
        </sub>
      </add>
    </vertical>
  </genome>
  <genome version="2" fitness="120.35438083184589" recorded_fitness="158.8258058345032" label="from /work/main/results/paper/stage1/run-26/pool.xml: stage 1 generation 33; fitness: mean of 1 trials on the plain, trial seeds 15782567784035150861">
    <lrf orientation="244" range="117" threshold="133" />
    <horizontal>
      <sub>
        <div>
          <sub>
            <time />
            <pi />
          </sub>
          <add>
            <mul>
              <pi />
              <sub>
                <time />
                <time />
              </sub>
            </mul>
            <sin>
              <sin>
                <add>
                  <time />
                  <segment_id />
                </add>
              </sin>
            </sin>
          </add>
        </div>
        <sin>
          <mul>
            <sin>
              <sin>
                <mul>
                  <sin>
                    <div>
                      <pi />
                      <time />
                    </div>
                  </sin>
                  <pi />
                </mul>
              </sin>
            </sin>
            <pi />
          </mul>
        </sin>
      </sub>
    </horizontal>
    <vertical>
      <mul>
        <mul>
          <pi />
          <adf />
        </mul>
        <const value="1.8727200614514812" />
      </mul>
    </vertical>
  </genome>
  <genome version="2" fitness="91.18181834340368" recorded_fitness="152.61966666433707" label="from /work/main/results/paper/stage1/run-26/pool.xml: stage 1 generation 36; fitness: mean of 1 trials on the plain, trial seeds 15782567784035150861">
    <lrf orientation="244" range="117" threshold="133" />
    <horizontal>
      <sub>
        <div>
          <sub>
            <cos>
              <sin>
                <pi />
              </sin>
            </cos>
            <add>
              <div>
                <pi />
                <time />
              </div>
              <sub>
                <time />
                <time />
              </sub>
            </add>
          </sub>
          <add>
            <mul>
              <pi />
              <mul>
                <const value="0.1300914512330409" />
                <div>
                  <pi />
                  <time />
                </div>
              </mul>
            </mul>
            <sin>
              <add>
                <time />
                <segment_id />
              </add>
            </sin>
          </add>
        </div>
        <sin>
          <mul>
            <sin>
              <div>
                <pi />
                <time />
              </div>
            </sin>
            <pi />
          </mul>
        </sin>
      </sub>
    </horizontal>
    <vertical>
      <sub>
        <mul>
          <pi />
          <adf />
        </mul>
        <mul>
          <mul>
            <pi />
            <adf />
          </mul>
          <const value="1.8727200614514812" />
        </mul>
      </sub>
    </vertical>
  </genome>
</genomes>
