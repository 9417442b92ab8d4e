<?xml version="1.0" encoding="UTF-8"?>
<genomes version="2">
  <genome version="2" fitness="228.25747744178187" recorded_fitness="210.8265079898445" label="from /work/main/results/paper/stage1/run-07/pool.xml: stage 1 generation 24; fitness: mean of 1 trials on the plain, trial seeds 12256825434407466727">
    <lrf orientation="201" range="112" threshold="83" />
    <horizontal>
      <sin>
        <sub>
          <sub>
            <segment_id />
            <time />
          </sub>
          <cos>
            <cos>
              <pi />
            </cos>
          </cos>
        </sub>
      </sin>
    </horizontal>
    <vertical>
      <div>
        <sin>
          <adf />
        </sin>
        <mul>
          <const value="1.7435128283206762" />
          <pi />
        </mul>
      </div>
    </vertical>
  </genome>
  <genome version="2" fitness="186.00129940464095" recorded_fitness="198.1972355533055" label="from /work/main/results/paper/stage1/run-07/pool.xml: stage 1 generation 35; fitness: mean of 1 trials on the plain, trial seeds 12256825434407466727">
    <lrf orientation="143" range="241" threshold="225" />
    <horizontal>
      <sin>
        <sub>
          <sub>
            <segment_id />
            <time />
          </sub>
          <sub>
            <pi />
            <cos>
              <sin>
                <sub>
                  <sin>
                    <mul>
                      <const value="1.4018315591148758" />
                      <pi />
                    </mul>
                  </sin>
                  <sin>
                    <div>
                      <time />
                      <time />
                    </div>
                  </sin>
                </sub>
              </sin>
            </cos>
          </sub>
        </sub>
      </sin>
    </horizontal>
    <vertical>
      <sub>
        <div>
          <div>
            <sin>
              <div>
                <pi />
                <mul>
                  <const value="1.7435128283206762" />
                  <pi />
                </mul>
              </div>
            </sin>
            <mul>
              <time />
              <adf />
            </mul>
          </div>
          <pi />
        </div>
        <sin>
          <sin>
            <adf />
          </sin>
        </sin>
      </sub>
    </vertical>
  </genome>
  <genome version="2" fitness="96.46184031697467" recorded_fitness="209.07652617018158" label="from /work/main/results/paper/stage1/run-07/pool.xml: stage 1 generation 34; fitness: mean of 1 trials on the plain, trial seeds 12256825434407466727">
    <lrf orientation="143" range="241" threshold="225" />
    <horizontal>
      <sin>
        <sub>
          <sub>
            <segment_id />
            <time />
          </sub>
          <mul>
            <const value="1.4018315591148758" />
            <pi />
          </mul>
        </sub>
      </sin>
    </horizontal>
    <vertical>
      <sub>
        <div>
          <div>
            <sin>
              <div>
                <pi />
                <mul>
                  <const value="1.7435128283206762" />
                  <pi />
                </mul>
              </div>
            </sin>
            <mul>
              <time />
              <adf />
            </mul>
          </div>
          <pi />
        </div>
        <sin>
          <sin>
            <adf />
          </sin>
        </sin>
      </sub>
    </vertical>
  </genome>
  <genome version="2" fitness="64.02922461562707" recorded_fitness="155.30507505663297" label="from /work/main/results/paper/stage1/run-07/pool.xml: stage 1 generation 37; fitness: mean of 1 trials on the plain, trial seeds 12256825434407466727">
    <lrf orientation="143" range="241" threshold="225" />
    <horizontal>
      <sin>
        <sub>
          <sub>
            <segment_id />
            <time />
          </sub>
          <sub>
            <pi />
            <cos>
              <sin>
                <add>
                  <cos>
                    <sin>
                      <time />
                    </sin>
                  </cos>
                  <sin>
                    <sin>
                      <sub>
                        <sub>
                          <segment_id />
                          <time />
                        </sub>
                        <sub>
                          <pi />
                          <pi />
                        </sub>
                      </sub>
                    </sin>
                  </sin>
                </add>
              </sin>
            </cos>
          </sub>
        </sub>
      </sin>
    </horizontal>
    <vertical>
      <sub>
        <div>
          <adf />
          <time />
        </div>
        <sin>
          <sin>
            <adf />
          </sin>
        </sin>
      </sub>
    </vertical>
  </genome>
  <genome version="2" fitness="29.358438449874452" recorded_fitness="162.05789880029783" label="from /work/main/results/paper/stage1/run-07/pool.xml: stage 1 generation 36; fitness: mean of 1 trials on the plain, trial seeds 12256825434407466727">
    <lrf orientation="143" range="241" threshold="225" />
    <horizontal>
      <sin>
        <sub>
          <sub>
            <segment_id />
            <time />
          </sub>
          <sub>
            <pi />
            <cos>
              <sin>
                <sin>
                  <sub>
                    <cos>
                      <pi />
                    </cos>
                    <sin>
                      <sin>
                        <add>
                          <cos>
                            <cos>
                              <time />
                            </cos>
                          </cos>
                          <add>
                            <sin>
                              <sin>
                                <div>
                                  <sin>
                                    <sub>
                                      <const value="0.59388951995595" />
                                      <pi />
                                    </sub>
                                  </sin>
                                  <sin>
                                    <div>
                                      <pi />
                                      <time />
                                    </div>
                                  </sin>
                                </div>
                              </sin>
                            </sin>
                            <sin>
                              <time />
                            </sin>
                          </add>
                        </add>
                      </sin>
                    </sin>
                  </sub>
                </sin>
              </sin>
            </cos>
          </sub>
        </sub>
      </sin>
    </horizontal>
    <vertical>
      <sub>
        <div>
          <adf />
          <time />
        </div>
        <sin>
          <sin>
            <adf />
          </sin>
        </sin>
      </sub>
    </vertical>
  </genome>
  <genome version="2" fitness="22.45830623370336" recorded_fitness="212.3197682600961" label="from /work/main/results/paper/stage1/run-07/pool.xml: stage 1 generation 36; fitness: mean of 1 trials on the plain, trial seeds 12256825434407466727">
    <lrf orientation="143" range="241" threshold="225" />
    <horizontal>
      <sin>
        <sub>
          <sub>
            <segment_id />
            <time />
          </sub>
          <sub>
            <pi />
            <cos>
              <sin>
                <sub>
                  <sub>
                    <segment_id />
                    <pi />
                  </sub>
                  <add>
                    <time />
                    <segment_id />
                  </add>
                </sub>
              </sin>
            </cos>
          </sub>
        </sub>
      </sin>
    </horizontal>
    <vertical>
      <sub>
        <div>
          <sin>
            <adf />
          </sin>
          <pi />
        </div>
        <sin>
          <div>
            <sin>
              <mul>
                <time />
                <adf />
              </mul>
            </sin>
            <mul>
              <time />
              <adf />
            </mul>
          </div>
        </sin>
      </sub>
    </vertical>
  </genome>
</genomes>
