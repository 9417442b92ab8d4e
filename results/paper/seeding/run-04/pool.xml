<?xml version="1.0" encoding="UTF-8"?>
<genomes version="2">
  <genome version="2" fitness="151.91981272901282" recorded_fitness="169.03458746529458" label="from /work/main/results/paper/stage1/run-04/pool.xml: stage 1 generation 39; fitness: mean of 1 trials on the plain, trial seeds 974796446580745346">
    <lrf orientation="44" range="10" threshold="169" />
    <horizontal>
      <div>
        <sub>
          <sub>
            <sin>
              <time />
            </sin>
            <pi />
          </sub>
          <sin>
            <div>
              <time />
              <time />
            </div>
          </sin>
        </sub>
        <cos>
          <sub>
            <time />
            <segment_id />
          </sub>
        </cos>
      </div>
    </horizontal>
    <vertical>
      <sub>
        <div>
          <adf />
          <pi />
        </div>
        <adf />
      </sub>
    </vertical>
  </genome>
  <genome version="2" fitness="151.91981272901282" recorded_fitness="169.03458746529458" label="from /work/main/results/paper/stage1/run-04/pool.xml: stage 1 generation 39; fitness: mean of 1 trials on the plain, trial seeds 974796446580745346">
    <lrf orientation="44" range="10" threshold="169" />
    <horizontal>
      <div>
        <sub>
          <sub>
            <sin>
              <time />
            </sin>
            <pi />
          </sub>
          <sin>
            <segment_id />
          </sin>
        </sub>
        <cos>
          <sub>
            <time />
            <segment_id />
          </sub>
        </cos>
      </div>
    </horizontal>
    <vertical>
      <sub>
        <div>
          <adf />
          <pi />
        </div>
        <adf />
      </sub>
    </vertical>
  </genome>
  <genome version="2" fitness="98.21205854379923" recorded_fitness="252.02311972308027" label="from /work/main/results/paper/stage1/run-04/pool.xml: stage 1 generation 31; fitness: mean of 1 trials on the plain, trial seeds 974796446580745346">
    <lrf orientation="238" range="190" threshold="59" />
    <horizontal>
      <sub>
        <sub>
          <div>
            <sub>
              <const value="0.13593812838864183" />
              <mul>
                <time />
                <time />
              </mul>
            </sub>
            <cos>
              <sub>
                <time />
                <segment_id />
              </sub>
            </cos>
          </div>
          <const value="0.13593812838864183" />
        </sub>
        <segment_id />
      </sub>
    </horizontal>
    <vertical>
      <sub>
        <const value="1.558948664689171" />
        <adf />
      </sub>
    </vertical>
  </genome>
  <genome version="2" fitness="84.63637618265918" recorded_fitness="242.7298723803375" label="from /work/main/results/paper/stage1/run-04/pool.xml: stage 1 generation 21; fitness: mean of 1 trials on the plain, trial seeds 974796446580745346">
    <lrf orientation="41" range="107" threshold="193" />
    <horizontal>
      <sub>
        <div>
          <sub>
            <const value="0.13593812838864183" />
            <mul>
              <time />
              <time />
            </mul>
          </sub>
          <cos>
            <sub>
              <time />
              <segment_id />
            </sub>
          </cos>
        </div>
        <sin>
          <cos>
            <segment_id />
          </cos>
        </sin>
      </sub>
    </horizontal>
    <vertical>
      <sub>
        <sub>
          <add>
            <div>
              <sub>
                <mul>
                  <adf />
                  <mul>
                    <const value="0.5666762406368626" />
                    <pi />
                  </mul>
                </mul>
                <add>
                  <pi />
                  <segment_id />
                </add>
              </sub>
              <div>
                <pi />
                <time />
              </div>
            </div>
            <adf />
          </add>
          <adf />
        </sub>
        <add>
          <pi />
          <segment_id />
        </add>
      </sub>
    </vertical>
  </genome>
  <genome version="2" fitness="66.33946810802449" recorded_fitness="182.79553018454627" label="from /work/main/results/paper/stage1/run-04/pool.xml: stage 1 generation 33; fitness: mean of 1 trials on the plain, trial seeds 974796446580745346">
    <lrf orientation="44" range="10" threshold="169" />
    <horizontal>
      <sub>
        <mul>
          <add>
            <div>
              <div>
                <time />
                <pi />
              </div>
              <cos>
                <sub>
                  <time />
                  <segment_id />
                </sub>
              </cos>
            </div>
            <segment_id />
          </add>
          <div>
            <time />
            <pi />
          </div>
        </mul>
        <cos>
          <pi />
        </cos>
      </sub>
    </horizontal>
    <vertical>
      <sub>
        <mul>
          <adf />
          <mul>
            <const value="0.5666762406368626" />
            <pi />
          </mul>
        </mul>
        <cos>
          <mul>
            <cos>
              <adf />
            </cos>
            <sub>
              <pi />
              <add>
                <pi />
                <segment_id />
              </add>
            </sub>
          </mul>
        </cos>
      </sub>
    </vertical>
  </genome>
  <genome version="2" fitness="23.73077639208848" recorded_fitness="168.98803785962966" label="from /work/main/results/paper/stage1/run-04/pool.xml: stage 1 generation 26; fitness: mean of 1 trials on the plain, trial seeds 974796446580745346">
    <lrf orientation="238" range="190" threshold="59" />
    <horizontal>
      <sub>
        <sub>
          <div>
            <sub>
              <const value="0.13593812838864183" />
              <mul>
                <time />
                <time />
              </mul>
            </sub>
            <cos>
              <sub>
                <time />
                <segment_id />
              </sub>
            </cos>
          </div>
          <sin>
            <cos>
              <segment_id />
            </cos>
          </sin>
        </sub>
        <segment_id />
      </sub>
    </horizontal>
    <vertical>
      <sub>
        <pi />
        <sub>
          <sub>
            <sin>
              <sub>
                <sub>
                  <cos>
                    <adf />
                  </cos>
                  <adf />
                </sub>
                <div>
                  <segment_id />
                  <time />
                </div>
              </sub>
            </sin>
            <sub>
              <add>
                <add>
                  <time />
                  <sub>
                    <time />
                    <const value="0.6460236420545871" />
                  </sub>
                </add>
                <adf />
              </add>
              <cos>
                <sin>
                  <time />
                </sin>
              </cos>
            </sub>
          </sub>
          <add>
            <cos>
              <sub>
                <pi />
                <cos>
                  <segment_id />
                </cos>
              </sub>
            </cos>
            <segment_id />
          </add>
        </sub>
      </sub>
    </vertical>
  </genome>
</genomes>
