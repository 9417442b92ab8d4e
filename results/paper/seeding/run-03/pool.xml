<?xml version="1.0" encoding="UTF-8"?>
<genomes version="2">
  <genome version="2" fitness="90.46887895399064" recorded_fitness="215.03640939562098" label="from /work/main/results/paper/stage1/run-03/pool.xml: stage 1 generation 23; fitness: mean of 1 trials on the plain, trial seeds 13830091456965818682">
    <lrf orientation="234" range="74" threshold="248" />
    <horizontal>
      <div>
        <div>
          <cos>
            <pi />
          </cos>
          <cos>
            <add>
              <segment_id />
              <time />
            </add>
          </cos>
        </div>
        <cos>
          <cos>
            <add>
              <segment_id />
              <time />
            </add>
          </cos>
        </cos>
      </div>
    </horizontal>
    <vertical>
      <sub>
        <time />
        <div>
          <mul>
            <segment_id />
            <adf />
          </mul>
          <div>
            <const value="0.1885788787623892" />
            <sub>
              <time />
              <const value="0.6616856005222089" />
            </sub>
          </div>
        </div>
      </sub>
    </vertical>
  </genome>
  <genome version="2" fitness="90.46887895399064" recorded_fitness="215.03640939562098" label="from /work/main/results/paper/stage1/run-03/pool.xml: stage 1 generation 23; fitness: mean of 1 trials on the plain, trial seeds 13830091456965818682">
    <lrf orientation="234" range="74" threshold="248" />
    <horizontal>
      <div>
        <div>
          <cos>
            <pi />
          </cos>
          <cos>
            <add>
              <segment_id />
              <time />
            </add>
          </cos>
        </div>
        <cos>
          <cos>
            <add>
              <sub>
                <cos>
                  <cos>
                    <add>
                      <segment_id />
                      <pi />
                    </add>
                  </cos>
                </cos>
                <pi />
              </sub>
              <time />
            </add>
          </cos>
        </cos>
      </div>
    </horizontal>
    <vertical>
      <sub>
        <time />
        <div>
          <mul>
            <segment_id />
            <adf />
          </mul>
          <div>
            <const value="0.1885788787623892" />
            <sub>
              <time />
              <const value="0.6616856005222089" />
            </sub>
          </div>
        </div>
      </sub>
    </vertical>
  </genome>
  <genome version="2" fitness="62.412449112055754" recorded_fitness="82.59875940199147" label="from /work/main/results/paper/stage1/run-03/pool.xml: stage 1 generation 20; fitness: mean of 1 trials on the plain, trial seeds 13830091456965818682">
    <lrf orientation="1" range="65" threshold="17" />
    <horizontal>
      <add>
        <sub>
          <const value="1.665224157822755" />
          <const value="0.9534097646019266" />
        </sub>
        <cos>
          <add>
            <segment_id />
            <time />
          </add>
        </cos>
      </add>
    </horizontal>
    <vertical>
      <const value="0.1885788787623892" />
    </vertical>
  </genome>
  <genome version="2" fitness="32.15254250860144" recorded_fitness="77.45959451886667" label="from /work/main/results/paper/stage1/run-03/pool.xml: stage 1 generation 28; fitness: mean of 1 trials on the plain, trial seeds 13830091456965818682">
    <lrf orientation="234" range="74" threshold="248" />
    <horizontal>
      <div>
        <div>
          <mul>
            <const value="0.28993816316016363" />
            <add>
              <segment_id />
              <time />
            </add>
          </mul>
          <cos>
            <add>
              <segment_id />
              <time />
            </add>
          </cos>
        </div>
        <cos>
          <cos>
            <add>
              <segment_id />
              <time />
            </add>
          </cos>
        </cos>
      </div>
    </horizontal>
    <vertical>
      <sub>
        <time />
        <div>
          <mul>
            <segment_id />
            <adf />
          </mul>
          <div>
            <const value="0.1885788787623892" />
            <sub>
              <time />
              <const value="0.6616856005222089" />
            </sub>
          </div>
        </div>
      </sub>
    </vertical>
  </genome>
  <genome version="2" fitness="7.8026995976984335" recorded_fitness="139.4597833944464" label="from /work/main/results/paper/stage1/run-03/pool.xml: stage 1 generation 4; fitness: mean of 1 trials on the plain, trial seeds 13830091456965818682">
    <lrf orientation="231" range="228" threshold="197" />
    <horizontal>
      <cos>
        <add>
          <segment_id />
          <time />
        </add>
      </cos>
    </horizontal>
    <vertical>
      <adf />
    </vertical>
  </genome>
  <genome version="2" fitness="0" recorded_fitness="187.74390949872148" label="from /work/main/results/paper/stage1/run-03/pool.xml: stage 1 generation 27; fitness: mean of 1 trials on the plain, trial seeds 13830091456965818682">
    <lrf orientation="234" range="74" threshold="248" />
    <horizontal>
      <div>
        <div>
          <mul>
            <mul>
              <div>
                <sub>
                  <const value="0.3630153686511739" />
                  <const value="0.8244911919508833" />
                </sub>
                <cos>
                  <cos>
                    <add>
                      <segment_id />
                      <time />
                    </add>
                  </cos>
                </cos>
              </div>
              <const value="1.1196661463586197" />
            </mul>
            <add>
              <segment_id />
              <time />
            </add>
          </mul>
          <cos>
            <add>
              <segment_id />
              <time />
            </add>
          </cos>
        </div>
        <cos>
          <cos>
            <add>
              <segment_id />
              <time />
            </add>
          </cos>
        </cos>
      </div>
    </horizontal>
    <vertical>
      <sub>
        <time />
        <div>
          <mul>
            <segment_id />
            <adf />
          </mul>
          <div>
            <const value="0.1885788787623892" />
            <add>
              <add>
                <pi />
                <cos>
                  <adf />
                </cos>
              </add>
              <const value="0.6616856005222089" />
            </add>
          </div>
        </div>
      </sub>
    </vertical>
  </genome>
</genomes>
