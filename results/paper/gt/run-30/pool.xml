<?xml version="1.0" encoding="UTF-8"?>
<genomes version="2">
  <genome version="2" fitness="81.506904250001" recorded_fitness="113.380153865122" label="from /work/main/results/paper/stage1/run-30/pool.xml: stage 1 generation 36; fitness: mean of 1 trials on the plain, trial seeds 15125909633241671957">
    <lrf orientation="144" range="68" threshold="238" />
    <horizontal>
      <sub>
        <div>
          <cos>
            <segment_id />
          </cos>
          <sub>
            <time />
            <time />
          </sub>
        </div>
        <cos>
          <sub>
            <add>
              <time />
              <segment_id />
            </add>
            <add>
              <cos>
                <sub>
                  <div>
                    <pi />
                    <time />
                  </div>
                  <mul>
                    <pi />
                    <pi />
                  </mul>
                </sub>
              </cos>
              <const value="1.242810387412864" />
            </add>
          </sub>
        </cos>
      </sub>
    </horizontal>
    <vertical>
      <add>
        <mul>
          <add>
            <mul>
              <div>
                <time />
                <sub>
                  <sin>
                    <adf />
                  </sin>
                  <sub>
                    <const value="0.6419850480282434" />
                    <adf />
                  </sub>
                </sub>
              </div>
              <time />
            </mul>
            <const value="0.08437475161815611" />
          </add>
          <const value="0.15904949521476253" />
        </mul>
        <sub>
          <time />
          <mul>
            <const value="0.7506606145915233" />
            <const value="1.0281030798804773" />
          </mul>
        </sub>
      </add>
    </vertical>
  </genome>
  <genome version="2" fitness="66.28979868609254" recorded_fitness="87.35660099577007" label="from /work/main/results/paper/stage1/run-30/pool.xml: stage 1 generation 4; fitness: mean of 1 trials on the plain, trial seeds 15125909633241671957">
    <lrf orientation="6" range="208" threshold="177" />
    <horizontal>
      <sub>
        <div>
          <const value="0.5327627655734497" />
          <time />
        </div>
        <cos>
          <sub>
            <add>
              <time />
              <segment_id />
            </add>
            <add>
              <cos>
                <sub>
                  <div>
                    <pi />
                    <time />
                  </div>
                  <mul>
                    <pi />
                    <pi />
                  </mul>
                </sub>
              </cos>
              <const value="1.242810387412864" />
            </add>
          </sub>
        </cos>
      </sub>
    </horizontal>
    <vertical>
      <div>
        <div>
          <sub>
            <sin>
              <adf />
            </sin>
            <sub>
              <segment_id />
              <time />
            </sub>
          </sub>
          <add>
            <mul>
              <time />
              <const value="1.8171222596298344" />
            </mul>
            <sub>
              <time />
              <segment_id />
            </sub>
          </add>
        </div>
        <div>
          <add>
            <div>
              <const value="0.827154489295693" />
              <const value="0.8245498253941335" />
            </div>
            <sub>
              <const value="1.0192708616452322" />
              <adf />
            </sub>
          </add>
          <sin>
            <cos>
              <const value="1.9130373977774102" />
            </cos>
          </sin>
        </div>
      </div>
    </vertical>
  </genome>
  <genome version="2" fitness="52.522916825235136" recorded_fitness="108.27903563750324" label="from /work/main/results/paper/stage1/run-30/pool.xml: stage 1 generation 39; fitness: mean of 1 trials on the plain, trial seeds 15125909633241671957">
    <lrf orientation="144" range="68" threshold="238" />
    <horizontal>
      <sub>
        <div>
          <cos>
            <segment_id />
          </cos>
          <sub>
            <time />
            <time />
          </sub>
        </div>
        <cos>
          <sub>
            <add>
              <time />
              <segment_id />
            </add>
            <add>
              <cos>
                <sub>
                  <div>
                    <pi />
                    <time />
                  </div>
                  <const value="1.5347993655475771" />
                </sub>
              </cos>
              <const value="1.242810387412864" />
            </add>
          </sub>
        </cos>
      </sub>
    </horizontal>
    <vertical>
      <add>
        <mul>
          <add>
            <mul>
              <div>
                <time />
                <sub>
                  <sin>
                    <adf />
                  </sin>
                  <sub>
                    <const value="0.6419850480282434" />
                    <adf />
                  </sub>
                </sub>
              </div>
              <time />
            </mul>
            <const value="0.08437475161815611" />
          </add>
          <const value="0.15904949521476253" />
        </mul>
        <sub>
          <time />
          <div>
            <time />
            <time />
          </div>
        </sub>
      </add>
    </vertical>
  </genome>
  <genome version="2" fitness="38.36760652960307" recorded_fitness="136.93289496655657" label="from /work/main/results/paper/stage1/run-30/pool.xml: stage 1 generation 38; fitness: mean of 1 trials on the plain, trial seeds 15125909633241671957">
    <lrf orientation="144" range="68" threshold="238" />
    <horizontal>
      <sub>
        <div>
          <cos>
            <segment_id />
          </cos>
          <sub>
            <time />
            <time />
          </sub>
        </div>
        <cos>
          <sub>
            <add>
              <time />
              <segment_id />
            </add>
            <add>
              <cos>
                <sub>
                  <div>
                    <pi />
                    <time />
                  </div>
                  <cos>
                    <sub>
                      <div>
                        <segment_id />
                        <pi />
                      </div>
                      <mul>
                        <time />
                        <pi />
                      </mul>
                    </sub>
                  </cos>
                </sub>
              </cos>
              <const value="1.242810387412864" />
            </add>
          </sub>
        </cos>
      </sub>
    </horizontal>
    <vertical>
      <add>
        <mul>
          <add>
            <mul>
              <div>
                <time />
                <sub>
                  <sin>
                    <adf />
                  </sin>
                  <sub>
                    <const value="0.6419850480282434" />
                    <adf />
                  </sub>
                </sub>
              </div>
              <time />
            </mul>
            <const value="0.08437475161815611" />
          </add>
          <const value="0.15904949521476253" />
        </mul>
        <sub>
          <time />
          <mul>
            <const value="0.7506606145915233" />
            <const value="1.0281030798804773" />
          </mul>
        </sub>
      </add>
    </vertical>
  </genome>
  <genome version="2" fitness="34.944887976409724" recorded_fitness="179.6121899133708" label="from /work/main/results/paper/stage1/run-30/pool.xml: stage 1 generation 35; fitness: mean of 1 trials on the plain, trial seeds 15125909633241671957">
    <lrf orientation="144" range="68" threshold="238" />
    <horizontal>
      <sub>
        <div>
          <cos>
            <segment_id />
          </cos>
          <sub>
            <time />
            <time />
          </sub>
        </div>
        <cos>
          <sub>
            <add>
              <time />
              <segment_id />
            </add>
            <add>
              <cos>
                <sub>
                  <div>
                    <pi />
                    <time />
                  </div>
                  <const value="1.5347993655475771" />
                </sub>
              </cos>
              <const value="1.242810387412864" />
            </add>
          </sub>
        </cos>
      </sub>
    </horizontal>
    <vertical>
      <add>
        <mul>
          <add>
            <mul>
              <div>
                <time />
                <sub>
                  <sin>
                    <adf />
                  </sin>
                  <sub>
                    <const value="0.6419850480282434" />
                    <adf />
                  </sub>
                </sub>
              </div>
              <time />
            </mul>
            <const value="0.08437475161815611" />
          </add>
          <const value="0.15904949521476253" />
        </mul>
        <sub>
          <time />
          <mul>
            <const value="0.7506606145915233" />
            <const value="1.0281030798804773" />
          </mul>
        </sub>
      </add>
    </vertical>
  </genome>
  <genome version="2" fitness="21.88585460324967" recorded_fitness="64.61295426179709" label="from /work/main/results/paper/stage1/run-30/pool.xml: stage 1 generation 24; fitness: mean of 1 trials on the plain, trial seeds 15125909633241671957">
    <lrf orientation="144" range="68" threshold="238" />
    <horizontal>
      <sub>
        <cos>
          <div>
            <div>
              <time />
              <pi />
            </div>
            <segment_id />
          </div>
        </cos>
        <cos>
          <sub>
            <add>
              <time />
              <segment_id />
            </add>
            <add>
              <cos>
                <sub>
                  <div>
                    <pi />
                    <time />
                  </div>
                  <mul>
                    <pi />
                    <pi />
                  </mul>
                </sub>
              </cos>
              <const value="1.242810387412864" />
            </add>
          </sub>
        </cos>
      </sub>
    </horizontal>
    <vertical>
      <add>
        <mul>
          <add>
            <mul>
              <div>
                <time />
                <sub>
                  <sin>
                    <adf />
                  </sin>
                  <div>
                    <div>
                      <sin>
                        <mul>
                          <segment_id />
                          <adf />
                        </mul>
                      </sin>
                      <sub>
                        <time />
                        <sin>
                          <const value="1.158438273688394" />
                        </sin>
                      </sub>
                    </div>
                    <sub>
                      <sin>
                        <adf />
                      </sin>
                      <div>
                        <time />
                        <time />
                      </div>
                    </sub>
                  </div>
                </sub>
              </div>
              <time />
            </mul>
            <const value="0.08437475161815611" />
          </add>
          <const value="0.15904949521476253" />
        </mul>
        <sub>
          <time />
          <mul>
            <const value="0.7506606145915233" />
            <const value="1.0281030798804773" />
          </mul>
        </sub>
      </add>
    </vertical>
  </genome>
</genomes>
