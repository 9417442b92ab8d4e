<?xml version="1.0" encoding="UTF-8"?>
<genomes version="2">
  <genome version="2" fitness="124.51667511699773" recorded_fitness="143.29660752883498" label="from /work/main/results/paper/stage1/run-18/pool.xml: stage 1 generation 34; fitness: mean of 1 trials on the plain, trial seeds 2541830061330713579">
    <lrf orientation="5" range="236" threshold="196" />
    <horizontal>
      <sub>
        <sin>
          <mul>
            <div>
              <add>
                <const value="1.0400291692733785" />
                <time />
              </add>
              <cos>
                <const value="0.33953226983518103" />
              </cos>
            </div>
            <const value="0.5024262449811996" />
          </mul>
        </sin>
        <mul>
          <div>
            <div>
              <time />
              <const value="0.6582540347145609" />
            </div>
            <sub>
              <const value="0.13108540419115533" />
              <segment_id />
            </sub>
          </div>
          <sub>
            <mul>
              <segment_id />
              <segment_id />
            </mul>
            <mul>
              <mul>
                <time />
                <pi />
              </mul>
              <cos>
                <add>
                  <sub>
                    <time />
                    <segment_id />
                  </sub>
                  <pi />
                </add>
              </cos>
            </mul>
          </sub>
        </mul>
      </sub>
    </horizontal>
    <vertical>
      <adf />
    </vertical>
  </genome>
  <genome version="2" fitness="112.98002619939987" recorded_fitness="167.3655202161846" label="from /work/main/results/paper/stage1/run-18/pool.xml: stage 1 generation 31; fitness: mean of 1 trials on the plain, trial seeds 2541830061330713579">
    <lrf orientation="5" range="236" threshold="196" />
    <horizontal>
      <sub>
        <div>
          <cos>
            <div>
              <time />
              <const value="0.6582540347145609" />
            </div>
          </cos>
          <cos>
            <pi />
          </cos>
        </div>
        <mul>
          <div>
            <div>
              <time />
              <const value="0.6582540347145609" />
            </div>
            <cos>
              <const value="0.33953226983518103" />
            </cos>
          </div>
          <sub>
            <mul>
              <segment_id />
              <segment_id />
            </mul>
            <mul>
              <mul>
                <time />
                <pi />
              </mul>
              <cos>
                <add>
                  <sub>
                    <time />
                    <segment_id />
                  </sub>
                  <pi />
                </add>
              </cos>
            </mul>
          </sub>
        </mul>
      </sub>
    </horizontal>
    <vertical>
      <adf />
    </vertical>
  </genome>
  <genome version="2" fitness="38.44144304827867" recorded_fitness="91.10296972964035" label="from /work/main/results/paper/stage1/run-18/pool.xml: stage 1 generation 28; fitness: mean of 1 trials on the plain, trial seeds 2541830061330713579">
    <lrf orientation="5" range="236" threshold="196" />
    <horizontal>
      <sub>
        <div>
          <cos>
            <div>
              <time />
              <const value="0.6582540347145609" />
            </div>
          </cos>
          <cos>
            <pi />
          </cos>
        </div>
        <mul>
          <div>
            <add>
              <const value="1.0400291692733785" />
              <time />
            </add>
            <cos>
              <const value="0.33953226983518103" />
            </cos>
          </div>
          <sub>
            <mul>
              <segment_id />
              <segment_id />
            </mul>
            <mul>
              <mul>
                <time />
                <pi />
              </mul>
              <cos>
                <add>
                  <sub>
                    <time />
                    <segment_id />
                  </sub>
                  <pi />
                </add>
              </cos>
            </mul>
          </sub>
        </mul>
      </sub>
    </horizontal>
    <vertical>
      <adf />
    </vertical>
  </genome>
  <genome version="2" fitness="35.74126499607138" recorded_fitness="72.4509874376314" label="from /work/main/results/paper/stage1/run-18/pool.xml: stage 1 generation 22; fitness: mean of 1 trials on the plain, trial seeds 2541830061330713579">
    <lrf orientation="5" range="236" threshold="196" />
    <horizontal>
      <sub>
        <div>
          <cos>
            <mul>
              <sin>
                <sin>
                  <mul>
                    <cos>
                      <sub>
                        <cos>
                          <pi />
                        </cos>
                        <sin>
                          <pi />
                        </sin>
                      </sub>
                    </cos>
                    <const value="0.5024262449811996" />
                  </mul>
                </sin>
              </sin>
              <sin>
                <segment_id />
              </sin>
            </mul>
          </cos>
          <cos>
            <add>
              <sub>
                <time />
                <segment_id />
              </sub>
              <pi />
            </add>
          </cos>
        </div>
        <sub>
          <sin>
            <const value="0.9411584748983959" />
          </sin>
          <sub>
            <const value="1.3178597951928739" />
            <const value="1.607637039230218" />
          </sub>
        </sub>
      </sub>
    </horizontal>
    <vertical>
      <add>
        <cos>
          <mul>
            <segment_id />
            <pi />
          </mul>
        </cos>
        <cos>
          <mul>
            <mul>
              <const value="1.0002808313119305" />
              <cos>
                <sin>
                  <sin>
                    <div>
                      <const value="0.7940235277324417" />
                      <adf />
                    </div>
                  </sin>
                </sin>
              </cos>
            </mul>
            <segment_id />
          </mul>
        </cos>
      </add>
    </vertical>
  </genome>
  <genome version="2" fitness="25.735562718266397" recorded_fitness="102.66123819621245" label="from /work/main/results/paper/stage1/run-18/pool.xml: stage 1 generation 33; fitness: mean of 1 trials on the plain, trial seeds 2541830061330713579">
    <lrf orientation="5" range="236" threshold="196" />
    <horizontal>
      <sub>
        <cos>
          <div>
            <time />
            <add>
              <sin>
                <const value="1.5414627113636576" />
              </sin>
              <mul>
                <cos>
                  <mul>
                    <mul>
                      <const value="1.573574625594506" />
                      <add>
                        <const value="1.1588188651821005" />
                        <pi />
                      </add>
                    </mul>
                    <const value="1.0400291692733785" />
                  </mul>
                </cos>
                <pi />
              </mul>
            </add>
          </div>
        </cos>
        <mul>
          <div>
            <div>
              <time />
              <const value="0.6582540347145609" />
            </div>
            <cos>
              <const value="0.33953226983518103" />
            </cos>
          </div>
          <sub>
            <mul>
              <segment_id />
              <segment_id />
            </mul>
            <mul>
              <mul>
                <time />
                <pi />
              </mul>
              <cos>
                <add>
                  <sub>
                    <time />
                    <segment_id />
                  </sub>
                  <pi />
                </add>
              </cos>
            </mul>
          </sub>
        </mul>
      </sub>
    </horizontal>
    <vertical>
      <adf />
    </vertical>
  </genome>
  <genome version="2" fitness="0" recorded_fitness="151.021954008928" label="from /work/main/results/paper/stage1/run-18/pool.xml: stage 1 generation 33; fitness: mean of 1 trials on the plain, trial seeds 2541830061330713579">
    <lrf orientation="5" range="236" threshold="196" />
    <horizontal>
      <sub>
        <sin>
          <mul>
            <div>
              <add>
                <const value="1.0400291692733785" />
                <time />
              </add>
              <cos>
                <const value="0.33953226983518103" />
              </cos>
            </div>
            <const value="0.5024262449811996" />
          </mul>
        </sin>
        <mul>
          <const value="0.6582540347145609" />
          <sub>
            <mul>
              <segment_id />
              <segment_id />
            </mul>
            <mul>
              <mul>
                <time />
                <pi />
              </mul>
              <cos>
                <add>
                  <sub>
                    <time />
                    <segment_id />
                  </sub>
                  <pi />
                </add>
              </cos>
            </mul>
          </sub>
        </mul>
      </sub>
    </horizontal>
    <vertical>
      <adf />
    </vertical>
  </genome>
</genomes>
