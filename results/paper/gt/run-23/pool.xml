<?xml version="1.0" encoding="UTF-8"?>
<genomes version="2">
  <genome version="2" fitness="84.8970000913847" recorded_fitness="86.40718865373154" label="from /work/main/results/paper/stage1/run-23/pool.xml: stage 1 generation 26; fitness: mean of 1 trials on the plain, trial seeds 16780328929913508818">
    <lrf orientation="36" range="28" threshold="105" />
    <horizontal>
      <cos>
        <sub>
          <segment_id />
          <sub>
            <time />
            <const value="1.6154319806467121" />
          </sub>
        </sub>
      </cos>
    </horizontal>
    <vertical>
      <div>
        <adf />
        <time />
      </div>
    </vertical>
  </genome>
  <genome version="2" fitness="66.72697028538403" recorded_fitness="73.69496581394307" label="from /work/main/results/paper/stage1/run-23/pool.xml: stage 1 generation 30; fitness: mean of 1 trials on the plain, trial seeds 16780328929913508818">
    <lrf orientation="36" range="28" threshold="105" />
    <horizontal>
      <cos>
        <mul>
          <add>
            <const value="1.4785240784675615" />
            <const value="1.5630150212263545" />
          </add>
          <sub>
            <sin>
              <cos>
                <add>
                  <sub>
                    <cos>
                      <time />
                    </cos>
                    <segment_id />
                  </sub>
                  <mul>
                    <const value="1.795442860041243" />
                    <const value="1.1742125008023665" />
                  </mul>
                </add>
              </cos>
            </sin>
            <sub>
              <time />
              <const value="1.6154319806467121" />
            </sub>
          </sub>
        </mul>
      </cos>
    </horizontal>
    <vertical>
      <sub>
        <mul>
          <div>
            <pi />
            <pi />
          </div>
          <add>
            <cos>
              <cos>
                <pi />
              </cos>
            </cos>
            <div>
              <adf />
              <time />
            </div>
          </add>
        </mul>
        <cos>
          <div>
            <pi />
            <pi />
          </div>
        </cos>
      </sub>
    </vertical>
  </genome>
  <genome version="2" fitness="37.51817028138027" recorded_fitness="85.31467084208167" label="from /work/main/results/paper/stage1/run-23/pool.xml: stage 1 generation 37; fitness: mean of 1 trials on the plain, trial seeds 16780328929913508818">
    <lrf orientation="36" range="28" threshold="105" />
    <horizontal>
      <cos>
        <mul>
          <add>
            <const value="1.4785240784675615" />
            <const value="1.5630150212263545" />
          </add>
          <sub>
            <sin>
              <cos>
                <add>
                  <sub>
                    <cos>
                      <time />
                    </cos>
                    <segment_id />
                  </sub>
                  <sub>
                    <time />
                    <time />
                  </sub>
                </add>
              </cos>
            </sin>
            <sub>
              <time />
              <const value="1.6154319806467121" />
            </sub>
          </sub>
        </mul>
      </cos>
    </horizontal>
    <vertical>
      <sub>
        <mul>
          <div>
            <pi />
            <pi />
          </div>
          <add>
            <cos>
              <cos>
                <pi />
              </cos>
            </cos>
            <div>
              <adf />
              <time />
            </div>
          </add>
        </mul>
        <cos>
          <div>
            <pi />
            <pi />
          </div>
        </cos>
      </sub>
    </vertical>
  </genome>
  <genome version="2" fitness="37.51817028138027" recorded_fitness="85.31467084208167" label="from /work/main/results/paper/stage1/run-23/pool.xml: stage 1 generation 37; fitness: mean of 1 trials on the plain, trial seeds 16780328929913508818">
    <lrf orientation="36" range="28" threshold="105" />
    <horizontal>
      <cos>
        <mul>
          <add>
            <const value="1.4785240784675615" />
            <const value="1.5630150212263545" />
          </add>
          <sub>
            <sin>
              <cos>
                <add>
                  <sub>
                    <cos>
                      <time />
                    </cos>
                    <segment_id />
                  </sub>
                  <sub>
                    <time />
                    <time />
                  </sub>
                </add>
              </cos>
            </sin>
            <sub>
              <time />
              <const value="1.6154319806467121" />
            </sub>
          </sub>
        </mul>
      </cos>
    </horizontal>
    <vertical>
      <sub>
        <mul>
          <div>
            <pi />
            <pi />
          </div>
          <mul>
            <div>
              <pi />
              <pi />
            </div>
            <add>
              <cos>
                <cos>
                  <pi />
                </cos>
              </cos>
              <div>
                <adf />
                <time />
              </div>
            </add>
          </mul>
        </mul>
        <cos>
          <div>
            <pi />
            <pi />
          </div>
        </cos>
      </sub>
    </vertical>
  </genome>
  <genome version="2" fitness="37.51817028138027" recorded_fitness="69.27865993116151" label="from /work/main/results/paper/stage1/run-23/pool.xml: stage 1 generation 32; fitness: mean of 1 trials on the plain, trial seeds 16780328929913508818">
    <lrf orientation="36" range="28" threshold="105" />
    <horizontal>
      <cos>
        <mul>
          <add>
            <const value="1.4785240784675615" />
            <const value="1.5630150212263545" />
          </add>
          <sub>
            <sin>
              <cos>
                <sub>
                  <cos>
                    <time />
                  </cos>
                  <segment_id />
                </sub>
              </cos>
            </sin>
            <sub>
              <time />
              <const value="1.6154319806467121" />
            </sub>
          </sub>
        </mul>
      </cos>
    </horizontal>
    <vertical>
      <sub>
        <mul>
          <div>
            <pi />
            <pi />
          </div>
          <add>
            <cos>
              <cos>
                <pi />
              </cos>
            </cos>
            <div>
              <adf />
              <time />
            </div>
          </add>
        </mul>
        <cos>
          <div>
            <pi />
            <pi />
          </div>
        </cos>
      </sub>
    </vertical>
  </genome>
  <genome version="2" fitness="37.51817028138027" recorded_fitness="63.77809175511322" label="from /work/main/results/paper/stage1/run-23/pool.xml: stage 1 generation 34; fitness: mean of 1 trials on the plain, trial seeds 16780328929913508818">
    <lrf orientation="36" range="28" threshold="105" />
    <horizontal>
      <cos>
        <mul>
          <add>
            <const value="1.4785240784675615" />
            <const value="1.5630150212263545" />
          </add>
          <sub>
            <sin>
              <cos>
                <add>
                  <sub>
                    <cos>
                      <time />
                    </cos>
                    <segment_id />
                  </sub>
                  <sub>
                    <time />
                    <time />
                  </sub>
                </add>
              </cos>
            </sin>
            <sub>
              <time />
              <const value="1.6154319806467121" />
            </sub>
          </sub>
        </mul>
      </cos>
    </horizontal>
    <vertical>
      <sub>
        <mul>
          <div>
            <pi />
            <pi />
          </div>
          <add>
            <cos>
              <cos>
                <pi />
              </cos>
            </cos>
            <div>
              <adf />
              <time />
            </div>
          </add>
        </mul>
        <cos>
          <div>
            <adf />
            <adf />
          </div>
        </cos>
      </sub>
    </vertical>
  </genome>
</genomes>
