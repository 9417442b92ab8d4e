<?xml version="1.0" encoding="UTF-8"?>
<genomes version="2">
  <genome version="2" fitness="73.77222637374344" recorded_fitness="64.67795956764641" label="from /work/main/results/paper/stage1/run-34/pool.xml: stage 1 generation 39; fitness: mean of 1 trials on the plain, trial seeds 13157907217398112912">
    <lrf orientation="250" range="129" threshold="121" />
    <horizontal>
      <div>
        <add>
          <sub>
            <const value="1.6765915792240664" />
            <const value="1.9424479360474383" />
          </sub>
          <add>
            <mul>
              <add>
                <cos>
                  <div>
                    <add>
                      <add>
                        <cos>
                          <div>
                            <pi />
                            <pi />
                          </div>
                        </cos>
                        <cos>
                          <sin>
                            <time />
                          </sin>
                        </cos>
                      </add>
                      <add>
                        <cos>
                          <sub>
                            <segment_id />
                            <time />
                          </sub>
                        </cos>
                        <sin>
                          <sub>
                            <const value="1.6765915792240664" />
                            <const value="1.9424479360474383" />
                          </sub>
                        </sin>
                      </add>
                    </add>
                    <sin>
                      <sin>
                        <sub>
                          <cos>
                            <segment_id />
                          </cos>
                          <cos>
                            <segment_id />
                          </cos>
                        </sub>
                      </sin>
                    </sin>
                  </div>
                </cos>
                <const value="1.9934843089088616" />
              </add>
              <segment_id />
            </mul>
            <sin>
              <div>
                <pi />
                <pi />
              </div>
            </sin>
          </add>
        </add>
        <sin>
          <sin>
            <sub>
              <sub>
                <pi />
                <time />
              </sub>
              <cos>
                <segment_id />
              </cos>
            </sub>
          </sin>
        </sin>
      </div>
    </horizontal>
    <vertical>
      <mul>
        <mul>
          <const value="0.25644496282140494" />
          <add>
            <const value="0.9215955278768995" />
            <add>
              <pi />
              <adf />
            </add>
          </add>
        </mul>
        <sub>
          <mul>
            <sin>
              <pi />
            </sin>
            <sin>
              <div>
                <pi />
                <time />
              </div>
            </sin>
          </mul>
          <const value="0.9215955278768995" />
        </sub>
      </mul>
    </vertical>
  </genome>
  <genome version="2" fitness="6.156668619686771" recorded_fitness="60.44594661053101" label="from /work/main/results/paper/stage1/run-34/pool.xml: stage 1 generation 37; fitness: mean of 1 trials on the plain, trial seeds 13157907217398112912">
    <lrf orientation="250" range="129" threshold="121" />
    <horizontal>
      <div>
        <add>
          <sub>
            <const value="1.6765915792240664" />
            <const value="1.9424479360474383" />
          </sub>
          <add>
            <mul>
              <add>
                <cos>
                  <div>
                    <add>
                      <add>
                        <cos>
                          <div>
                            <pi />
                            <pi />
                          </div>
                        </cos>
                        <cos>
                          <sin>
                            <time />
                          </sin>
                        </cos>
                      </add>
                      <add>
                        <cos>
                          <sub>
                            <segment_id />
                            <time />
                          </sub>
                        </cos>
                        <sin>
                          <sub>
                            <const value="1.6765915792240664" />
                            <const value="1.9424479360474383" />
                          </sub>
                        </sin>
                      </add>
                    </add>
                    <sin>
                      <sin>
                        <sub>
                          <cos>
                            <segment_id />
                          </cos>
                          <cos>
                            <segment_id />
                          </cos>
                        </sub>
                      </sin>
                    </sin>
                  </div>
                </cos>
                <const value="1.9934843089088616" />
              </add>
              <segment_id />
            </mul>
            <sin>
              <sub>
                <const value="1.6765915792240664" />
                <const value="1.9424479360474383" />
              </sub>
            </sin>
          </add>
        </add>
        <sin>
          <sin>
            <sub>
              <sub>
                <pi />
                <time />
              </sub>
              <cos>
                <segment_id />
              </cos>
            </sub>
          </sin>
        </sin>
      </div>
    </horizontal>
    <vertical>
      <mul>
        <mul>
          <const value="0.25644496282140494" />
          <add>
            <const value="0.9215955278768995" />
            <add>
              <pi />
              <adf />
            </add>
          </add>
        </mul>
        <sub>
          <mul>
            <sin>
              <segment_id />
            </sin>
            <sin>
              <div>
                <pi />
                <time />
              </div>
            </sin>
          </mul>
          <const value="0.9215955278768995" />
        </sub>
      </mul>
    </vertical>
  </genome>
  <genome version="2" fitness="6.156668619686771" recorded_fitness="60.44594661053101" label="from /work/main/results/paper/stage1/run-34/pool.xml: stage 1 generation 37; fitness: mean of 1 trials on the plain, trial seeds 13157907217398112912">
    <lrf orientation="250" range="129" threshold="121" />
    <horizontal>
      <div>
        <add>
          <sub>
            <const value="1.6765915792240664" />
            <const value="1.9424479360474383" />
          </sub>
          <add>
            <mul>
              <add>
                <cos>
                  <div>
                    <add>
                      <add>
                        <const value="1.1873282585773914" />
                        <pi />
                      </add>
                      <add>
                        <cos>
                          <sub>
                            <segment_id />
                            <time />
                          </sub>
                        </cos>
                        <sin>
                          <sub>
                            <const value="1.6765915792240664" />
                            <const value="1.9424479360474383" />
                          </sub>
                        </sin>
                      </add>
                    </add>
                    <sin>
                      <sin>
                        <sub>
                          <cos>
                            <segment_id />
                          </cos>
                          <cos>
                            <segment_id />
                          </cos>
                        </sub>
                      </sin>
                    </sin>
                  </div>
                </cos>
                <const value="1.9934843089088616" />
              </add>
              <segment_id />
            </mul>
            <sin>
              <sub>
                <const value="1.6765915792240664" />
                <const value="1.9424479360474383" />
              </sub>
            </sin>
          </add>
        </add>
        <sin>
          <sin>
            <sub>
              <sub>
                <pi />
                <time />
              </sub>
              <cos>
                <segment_id />
              </cos>
            </sub>
          </sin>
        </sin>
      </div>
    </horizontal>
    <vertical>
      <mul>
        <mul>
          <const value="0.25644496282140494" />
          <add>
            <const value="0.9215955278768995" />
            <add>
              <pi />
              <adf />
            </add>
          </add>
        </mul>
        <sub>
          <mul>
            <sin>
              <segment_id />
            </sin>
            <sin>
              <div>
                <pi />
                <time />
              </div>
            </sin>
          </mul>
          <const value="0.9215955278768995" />
        </sub>
      </mul>
    </vertical>
  </genome>
  <genome version="2" fitness="1.3346625684409141" recorded_fitness="79.4929678711073" label="from /work/main/results/paper/stage1/run-34/pool.xml: stage 1 generation 26; fitness: mean of 1 trials on the plain, trial seeds 13157907217398112912">
    <lrf orientation="250" range="129" threshold="121" />
    <horizontal>
      <div>
        <add>
          <time />
          <add>
            <div>
              <pi />
              <pi />
            </div>
            <sin>
              <sub>
                <const value="1.6765915792240664" />
                <const value="1.9424479360474383" />
              </sub>
            </sin>
          </add>
        </add>
        <sin>
          <sin>
            <sub>
              <sub>
                <time />
                <segment_id />
              </sub>
              <cos>
                <segment_id />
              </cos>
            </sub>
          </sin>
        </sin>
      </div>
    </horizontal>
    <vertical>
      <add>
        <cos>
          <mul>
            <time />
            <pi />
          </mul>
        </cos>
        <add>
          <pi />
          <adf />
        </add>
      </add>
    </vertical>
  </genome>
  <genome version="2" fitness="0" recorded_fitness="162.45904125074676" label="from /work/main/results/paper/stage1/run-34/pool.xml: stage 1 generation 29; fitness: mean of 1 trials on the plain, trial seeds 13157907217398112912">
    <lrf orientation="70" range="158" threshold="172" />
    <horizontal>
      <sub>
        <sub>
          <time />
          <time />
        </sub>
        <sub>
          <segment_id />
          <sub>
            <segment_id />
            <cos>
              <sub>
                <sin>
                  <const value="1.8059646603445423" />
                </sin>
                <add>
                  <add>
                    <time />
                    <sin>
                      <const value="1.8059646603445423" />
                    </sin>
                  </add>
                  <sub>
                    <segment_id />
                    <cos>
                      <sin>
                        <time />
                      </sin>
                    </cos>
                  </sub>
                </add>
              </sub>
            </cos>
          </sub>
        </sub>
      </sub>
    </horizontal>
    <vertical>
      <adf />
    </vertical>
  </genome>
  <genome version="2" fitness="0" recorded_fitness="106.86774115293964" label="from /work/main/results/paper/stage1/run-34/pool.xml: stage 1 generation 9; fitness: mean of 1 trials on the plain, trial seeds 13157907217398112912">
    <lrf orientation="243" range="198" threshold="111" />
    <horizontal>
      <add>
        <cos>
          <sub>
            <segment_id />
            <time />
          </sub>
        </cos>
        <sin>
          <sub>
            <const value="1.6765915792240664" />
            <const value="1.9424479360474383" />
          </sub>
        </sin>
      </add>
    </horizontal>
    <vertical>
      <sub>
        <add>
          <adf />
          <adf />
        </add>
        <div>
          <cos>
            <const value="0.4253110946681289" />
          </cos>
          <sub>
            <time />
            <segment_id />
          </sub>
        </div>
      </sub>
    </vertical>
  </genome>
</genomes>
