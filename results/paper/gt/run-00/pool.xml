<?xml version="1.0" encoding="UTF-8"?>
<genomes version="2">
  <genome version="2" fitness="117.74852316725114" recorded_fitness="136.97488593451678" label="from /work/main/results/paper/stage1/run-00/pool.xml: stage 1 generation 24; fitness: mean of 1 trials on the plain, trial seeds 10206823920926493952">
    <lrf orientation="250" range="210" threshold="87" />
    <horizontal>
      <mul>
        <cos>
          <sub>
            <segment_id />
            <add>
              <add>
                <time />
                <segment_id />
              </add>
              <sub>
                <time />
                <segment_id />
              </sub>
            </add>
          </sub>
        </cos>
        <cos>
          <cos>
            <pi />
          </cos>
        </cos>
      </mul>
    </horizontal>
    <vertical>
      <div>
        <add>
          <sin>
            <div>
              <sub>
                <pi />
                <segment_id />
              </sub>
              <cos>
                <adf />
              </cos>
            </div>
          </sin>
          <add>
            <cos>
              <div>
                <const value="0.891049841827839" />
                <segment_id />
              </div>
            </cos>
            <div>
              <const value="0.891049841827839" />
              <segment_id />
            </div>
          </add>
        </add>
        <sub>
          <add>
            <mul>
              <div>
                <const value="0.8347427652319301" />
                <adf />
              </div>
              <div>
                <time />
                <const value="1.0215462407416234" />
              </div>
            </mul>
            <add>
              <mul>
                <sub>
                  <const value="0.46991416316986134" />
                  <const value="1.641543423818939" />
                </sub>
                <div>
                  <const value="0.8347427652319301" />
                  <adf />
                </div>
              </mul>
              <const value="1.3736258310852223" />
            </add>
          </add>
          <sub>
            <add>
              <cos>
                <adf />
              </cos>
              <sin>
                <time />
              </sin>
            </add>
            <div>
              <cos>
                <const value="1.9043220189197292" />
              </cos>
              <sub>
                <pi />
                <const value="0.8003095504899964" />
              </sub>
            </div>
          </sub>
        </sub>
      </div>
    </vertical>
  </genome>
  <genome version="2" fitness="117.56386625039801" recorded_fitness="136.68358552818782" label="from /work/main/results/paper/stage1/run-00/pool.xml: stage 1 generation 24; fitness: mean of 1 trials on the plain, trial seeds 10206823920926493952">
    <lrf orientation="250" range="210" threshold="87" />
    <horizontal>
      <mul>
        <cos>
          <sub>
            <segment_id />
            <add>
              <add>
                <time />
                <segment_id />
              </add>
              <sub>
                <time />
                <segment_id />
              </sub>
            </add>
          </sub>
        </cos>
        <cos>
          <sub>
            <cos>
              <const value="0.2468232346318595" />
            </cos>
            <const value="0.131090261166235" />
          </sub>
        </cos>
      </mul>
    </horizontal>
    <vertical>
      <div>
        <add>
          <sin>
            <div>
              <sub>
                <pi />
                <segment_id />
              </sub>
              <cos>
                <adf />
              </cos>
            </div>
          </sin>
          <add>
            <cos>
              <div>
                <const value="0.891049841827839" />
                <segment_id />
              </div>
            </cos>
            <div>
              <const value="0.891049841827839" />
              <segment_id />
            </div>
          </add>
        </add>
        <sub>
          <add>
            <mul>
              <div>
                <const value="0.8347427652319301" />
                <adf />
              </div>
              <div>
                <time />
                <const value="1.0215462407416234" />
              </div>
            </mul>
            <mul>
              <div>
                <const value="0.8347427652319301" />
                <adf />
              </div>
              <div>
                <time />
                <const value="1.0215462407416234" />
              </div>
            </mul>
          </add>
          <sub>
            <add>
              <cos>
                <adf />
              </cos>
              <sin>
                <time />
              </sin>
            </add>
            <div>
              <cos>
                <const value="1.9043220189197292" />
              </cos>
              <sub>
                <pi />
                <const value="0.8003095504899964" />
              </sub>
            </div>
          </sub>
        </sub>
      </div>
    </vertical>
  </genome>
  <genome version="2" fitness="100.13906790708624" recorded_fitness="150.24021858971884" label="from /work/main/results/paper/stage1/run-00/pool.xml: stage 1 generation 24; fitness: mean of 1 trials on the plain, trial seeds 10206823920926493952">
    <lrf orientation="250" range="210" threshold="87" />
    <horizontal>
      <mul>
        <cos>
          <sub>
            <segment_id />
            <add>
              <add>
                <time />
                <segment_id />
              </add>
              <sub>
                <time />
                <segment_id />
              </sub>
            </add>
          </sub>
        </cos>
        <cos>
          <sub>
            <cos>
              <const value="0.2468232346318595" />
            </cos>
            <const value="0.131090261166235" />
          </sub>
        </cos>
      </mul>
    </horizontal>
    <vertical>
      <div>
        <add>
          <sin>
            <div>
              <sub>
                <pi />
                <segment_id />
              </sub>
              <cos>
                <adf />
              </cos>
            </div>
          </sin>
          <add>
            <cos>
              <div>
                <const value="0.891049841827839" />
                <segment_id />
              </div>
            </cos>
            <div>
              <const value="0.891049841827839" />
              <segment_id />
            </div>
          </add>
        </add>
        <sub>
          <add>
            <mul>
              <div>
                <const value="0.8347427652319301" />
                <adf />
              </div>
              <div>
                <time />
                <const value="1.0215462407416234" />
              </div>
            </mul>
            <add>
              <mul>
                <sub>
                  <const value="0.46991416316986134" />
                  <const value="1.641543423818939" />
                </sub>
                <div>
                  <const value="0.8347427652319301" />
                  <adf />
                </div>
              </mul>
              <const value="1.3736258310852223" />
            </add>
          </add>
          <sub>
            <add>
              <sin>
                <div>
                  <sub>
                    <pi />
                    <segment_id />
                  </sub>
                  <cos>
                    <adf />
                  </cos>
                </div>
              </sin>
              <add>
                <cos>
                  <div>
                    <const value="0.891049841827839" />
                    <segment_id />
                  </div>
                </cos>
                <div>
                  <const value="0.891049841827839" />
                  <segment_id />
                </div>
              </add>
            </add>
            <div>
              <cos>
                <const value="1.9043220189197292" />
              </cos>
              <sub>
                <pi />
                <const value="0.8003095504899964" />
              </sub>
            </div>
          </sub>
        </sub>
      </div>
    </vertical>
  </genome>
  <genome version="2" fitness="96.90799169966546" recorded_fitness="161.43689693602073" label="from /work/main/results/paper/stage1/run-00/pool.xml: stage 1 generation 24; fitness: mean of 1 trials on the plain, trial seeds 10206823920926493952">
    <lrf orientation="250" range="210" threshold="87" />
    <horizontal>
      <mul>
        <cos>
          <sub>
            <segment_id />
            <add>
              <add>
                <time />
                <segment_id />
              </add>
              <sub>
                <time />
                <segment_id />
              </sub>
            </add>
          </sub>
        </cos>
        <cos>
          <sub>
            <cos>
              <const value="0.2468232346318595" />
            </cos>
            <const value="0.131090261166235" />
          </sub>
        </cos>
      </mul>
    </horizontal>
    <vertical>
      <div>
        <add>
          <sin>
            <div>
              <sub>
                <pi />
                <segment_id />
              </sub>
              <cos>
                <adf />
              </cos>
            </div>
          </sin>
          <add>
            <cos>
              <div>
                <const value="0.891049841827839" />
                <add>
                  <add>
                    <mul>
                      <sub>
                        <time />
                        <adf />
                      </sub>
                      <sub>
                        <adf />
                        <adf />
                      </sub>
                    </mul>
                    <mul>
                      <sub>
                        <time />
                        <adf />
                      </sub>
                      <const value="0.46991416316986134" />
                    </mul>
                  </add>
                  <const value="1.3736258310852223" />
                </add>
              </div>
            </cos>
            <div>
              <const value="0.891049841827839" />
              <segment_id />
            </div>
          </add>
        </add>
        <sub>
          <add>
            <mul>
              <div>
                <const value="0.8347427652319301" />
                <adf />
              </div>
              <div>
                <time />
                <const value="1.0215462407416234" />
              </div>
            </mul>
            <add>
              <mul>
                <sub>
                  <const value="0.46991416316986134" />
                  <const value="1.641543423818939" />
                </sub>
                <div>
                  <const value="0.8347427652319301" />
                  <adf />
                </div>
              </mul>
              <const value="1.3736258310852223" />
            </add>
          </add>
          <sub>
            <add>
              <cos>
                <adf />
              </cos>
              <sin>
                <time />
              </sin>
            </add>
            <div>
              <cos>
                <const value="1.9043220189197292" />
              </cos>
              <sub>
                <pi />
                <const value="0.8003095504899964" />
              </sub>
            </div>
          </sub>
        </sub>
      </div>
    </vertical>
  </genome>
  <genome version="2" fitness="1.766364047520619" recorded_fitness="166.084868039857" label="from /work/main/results/paper/stage1/run-00/pool.xml: stage 1 generation 22; fitness: mean of 1 trials on the plain, trial seeds 10206823920926493952">
    <lrf orientation="250" range="210" threshold="87" />
    <horizontal>
      <mul>
        <cos>
          <sub>
            <segment_id />
            <add>
              <add>
                <time />
                <segment_id />
              </add>
              <sub>
                <time />
                <segment_id />
              </sub>
            </add>
          </sub>
        </cos>
        <cos>
          <sub>
            <cos>
              <const value="0.2468232346318595" />
            </cos>
            <const value="0.131090261166235" />
          </sub>
        </cos>
      </mul>
    </horizontal>
    <vertical>
      <div>
        <add>
          <sin>
            <div>
              <sub>
                <pi />
                <segment_id />
              </sub>
              <cos>
                <adf />
              </cos>
            </div>
          </sin>
          <add>
            <cos>
              <div>
                <const value="0.891049841827839" />
                <segment_id />
              </div>
            </cos>
            <div>
              <const value="0.891049841827839" />
              <segment_id />
            </div>
          </add>
        </add>
        <sub>
          <add>
            <mul>
              <div>
                <const value="0.8347427652319301" />
                <adf />
              </div>
              <div>
                <time />
                <const value="1.0215462407416234" />
              </div>
            </mul>
            <add>
              <mul>
                <sub>
                  <const value="0.46991416316986134" />
                  <const value="1.641543423818939" />
                </sub>
                <div>
                  <const value="0.8347427652319301" />
                  <adf />
                </div>
              </mul>
              <const value="1.3736258310852223" />
            </add>
          </add>
          <sub>
            <add>
              <cos>
                <adf />
              </cos>
              <sin>
                <time />
              </sin>
            </add>
            <div>
              <cos>
                <const value="1.9043220189197292" />
              </cos>
              <sub>
                <pi />
                <const value="0.8003095504899964" />
              </sub>
            </div>
          </sub>
        </sub>
      </div>
    </vertical>
  </genome>
  <genome version="2" fitness="0" recorded_fitness="153.48934653214323" label="from /work/main/results/paper/stage1/run-00/pool.xml: stage 1 generation 24; fitness: mean of 1 trials on the plain, trial seeds 10206823920926493952">
    <lrf orientation="250" range="210" threshold="87" />
    <horizontal>
      <mul>
        <cos>
          <sub>
            <segment_id />
            <add>
              <add>
                <time />
                <segment_id />
              </add>
              <sub>
                <time />
                <segment_id />
              </sub>
            </add>
          </sub>
        </cos>
        <cos>
          <cos>
            <sub>
              <cos>
                <const value="0.2468232346318595" />
              </cos>
              <cos>
                <sub>
                  <add>
                    <div>
                      <cos>
                        <sub>
                          <time />
                          <segment_id />
                        </sub>
                      </cos>
                      <cos>
                        <add>
                          <sub>
                            <segment_id />
                            <pi />
                          </sub>
                          <sub>
                            <segment_id />
                            <const value="0.5369228267375215" />
                          </sub>
                        </add>
                      </cos>
                    </div>
                    <div>
                      <const value="1.410092953944538" />
                      <const value="0.9341818280730736" />
                    </div>
                  </add>
                  <add>
                    <add>
                      <time />
                      <segment_id />
                    </add>
                    <sub>
                      <time />
                      <segment_id />
                    </sub>
                  </add>
                </sub>
              </cos>
            </sub>
          </cos>
        </cos>
      </mul>
    </horizontal>
    <vertical>
      <div>
        <add>
          <sin>
            <div>
              <sub>
                <pi />
                <segment_id />
              </sub>
              <cos>
                <adf />
              </cos>
            </div>
          </sin>
          <add>
            <cos>
              <div>
                <const value="0.891049841827839" />
                <segment_id />
              </div>
            </cos>
            <div>
              <const value="0.891049841827839" />
              <segment_id />
            </div>
          </add>
        </add>
        <sub>
          <add>
            <mul>
              <div>
                <const value="0.8347427652319301" />
                <adf />
              </div>
              <div>
                <time />
                <const value="1.0215462407416234" />
              </div>
            </mul>
            <add>
              <mul>
                <sub>
                  <const value="0.46991416316986134" />
                  <const value="1.641543423818939" />
                </sub>
                <div>
                  <const value="0.8347427652319301" />
                  <adf />
                </div>
              </mul>
              <const value="1.3736258310852223" />
            </add>
          </add>
          <sub>
            <add>
              <cos>
                <adf />
              </cos>
              <sin>
                <time />
              </sin>
            </add>
            <div>
              <cos>
                <const value="1.9043220189197292" />
              </cos>
              <sub>
                <pi />
                <const value="0.8003095504899964" />
              </sub>
            </div>
          </sub>
        </sub>
      </div>
    </vertical>
  </genome>
</genomes>
