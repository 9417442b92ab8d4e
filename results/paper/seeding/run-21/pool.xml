<?xml version="1.0" encoding="UTF-8"?>
<genomes version="2">
  <genome version="2" fitness="96.38201330363668" recorded_fitness="93.62873621948617" label="from /work/main/results/paper/stage1/run-21/pool.xml: stage 1 generation 30; fitness: mean of 1 trials on the plain, trial seeds 10967688407242175272">
    <lrf orientation="105" range="236" threshold="27" />
    <horizontal>
      <sub>
        <sin>
          <sub>
            <sub>
              <const value="0.07974833322920238" />
              <sub>
                <const value="0.07974833322920238" />
                <sin>
                  <pi />
                </sin>
              </sub>
            </sub>
            <sub>
              <const value="0.07974833322920238" />
              <sin>
                <pi />
              </sin>
            </sub>
          </sub>
        </sin>
        <sin>
          <pi />
        </sin>
      </sub>
    </horizontal>
    <vertical>
      <cos>
        <add>
          <sub>
            <segment_id />
            <time />
          </sub>
          <sin>
            <cos>
              <cos>
                <add>
                  <segment_id />
                  <sin>
                    <cos>
                      <sub>
                        <div>
                          <const value="1.0136879112092456" />
                          <sin>
                            <add>
                              <add>
                                <cos>
                                  <cos>
                                    <cos>
                                      <pi />
                                    </cos>
                                  </cos>
                                </cos>
                                <add>
                                  <pi />
                                  <segment_id />
                                </add>
                              </add>
                              <sub>
                                <segment_id />
                                <segment_id />
                              </sub>
                            </add>
                          </sin>
                        </div>
                        <sub>
                          <cos>
                            <cos>
                              <segment_id />
                            </cos>
                          </cos>
                          <add>
                            <div>
                              <time />
                              <time />
                            </div>
                            <cos>
                              <segment_id />
                            </cos>
                          </add>
                        </sub>
                      </sub>
                    </cos>
                  </sin>
                </add>
              </cos>
            </cos>
          </sin>
        </add>
      </cos>
    </vertical>
  </genome>
  <genome version="2" fitness="59.19351506886481" recorded_fitness="92.49207395583393" label="from /work/main/results/paper/stage1/run-21/pool.xml: stage 1 generation 29; fitness: mean of 1 trials on the plain, trial seeds 10967688407242175272">
    <lrf orientation="105" range="236" threshold="27" />
    <horizontal>
      <sub>
        <sin>
          <sub>
            <sub>
              <const value="0.07974833322920238" />
              <sin>
                <pi />
              </sin>
            </sub>
            <sub>
              <const value="0.07974833322920238" />
              <sin>
                <pi />
              </sin>
            </sub>
          </sub>
        </sin>
        <sub>
          <const value="0.07974833322920238" />
          <mul>
            <sub>
              <sin>
                <sub>
                  <const value="0.07974833322920238" />
                  <sin>
                    <sin>
                      <pi />
                    </sin>
                  </sin>
                </sub>
              </sin>
              <sin>
                <pi />
              </sin>
            </sub>
            <cos>
              <const value="1.4409441717328786" />
            </cos>
          </mul>
        </sub>
      </sub>
    </horizontal>
    <vertical>
      <cos>
        <add>
          <sub>
            <segment_id />
            <time />
          </sub>
          <sin>
            <cos>
              <cos>
                <add>
                  <cos>
                    <div>
                      <const value="0.48470086053435524" />
                      <segment_id />
                    </div>
                  </cos>
                  <sin>
                    <cos>
                      <segment_id />
                    </cos>
                  </sin>
                </add>
              </cos>
            </cos>
          </sin>
        </add>
      </cos>
    </vertical>
  </genome>
  <genome version="2" fitness="53.9716330920902" recorded_fitness="92.27291038315528" label="from /work/main/results/paper/stage1/run-21/pool.xml: stage 1 generation 27; fitness: mean of 1 trials on the plain, trial seeds 10967688407242175272">
    <lrf orientation="105" range="236" threshold="27" />
    <horizontal>
      <sub>
        <sin>
          <div>
            <const value="0.28653460565073563" />
            <div>
              <const value="0.28653460565073563" />
              <pi />
            </div>
          </div>
        </sin>
        <sub>
          <const value="0.07974833322920238" />
          <sin>
            <pi />
          </sin>
        </sub>
      </sub>
    </horizontal>
    <vertical>
      <cos>
        <add>
          <sub>
            <segment_id />
            <time />
          </sub>
          <sin>
            <cos>
              <sub>
                <add>
                  <cos>
                    <sin>
                      <mul>
                        <pi />
                        <const value="0.9916080990292635" />
                      </mul>
                    </sin>
                  </cos>
                  <sin>
                    <cos>
                      <div>
                        <const value="0.48470086053435524" />
                        <segment_id />
                      </div>
                    </cos>
                  </sin>
                </add>
                <sub>
                  <segment_id />
                  <segment_id />
                </sub>
              </sub>
            </cos>
          </sin>
        </add>
      </cos>
    </vertical>
  </genome>
  <genome version="2" fitness="27.593310516931062" recorded_fitness="97.3854585234721" label="from /work/main/results/paper/stage1/run-21/pool.xml: stage 1 generation 31; fitness: mean of 1 trials on the plain, trial seeds 10967688407242175272">
    <lrf orientation="105" range="236" threshold="27" />
    <horizontal>
      <sub>
        <sin>
          <pi />
        </sin>
        <sub>
          <const value="0.07974833322920238" />
          <sin>
            <pi />
          </sin>
        </sub>
      </sub>
    </horizontal>
    <vertical>
      <cos>
        <add>
          <sub>
            <segment_id />
            <time />
          </sub>
          <sin>
            <cos>
              <cos>
                <segment_id />
              </cos>
            </cos>
          </sin>
        </add>
      </cos>
    </vertical>
  </genome>
  <genome version="2" fitness="0.04633824139742026" recorded_fitness="100.12594241217596" label="from /work/main/results/paper/stage1/run-21/pool.xml: stage 1 generation 39; fitness: mean of 1 trials on the plain, trial seeds 10967688407242175272">
    <lrf orientation="105" range="236" threshold="27" />
    <horizontal>
      <sub>
        <sin>
          <sub>
            <sub>
              <const value="0.07974833322920238" />
              <sin>
                <pi />
              </sin>
            </sub>
            <sub>
              <const value="0.07974833322920238" />
              <sin>
                <pi />
              </sin>
            </sub>
          </sub>
        </sin>
        <sub>
          <const value="0.07974833322920238" />
          <mul>
            <sub>
              <sin>
                <pi />
              </sin>
              <sin>
                <pi />
              </sin>
            </sub>
            <cos>
              <const value="1.4409441717328786" />
            </cos>
          </mul>
        </sub>
      </sub>
    </horizontal>
    <vertical>
      <cos>
        <add>
          <sub>
            <segment_id />
            <time />
          </sub>
          <sin>
            <cos>
              <cos>
                <add>
                  <segment_id />
                  <sin>
                    <cos>
                      <segment_id />
                    </cos>
                  </sin>
                </add>
              </cos>
            </cos>
          </sin>
        </add>
      </cos>
    </vertical>
  </genome>
  <genome version="2" fitness="0" recorded_fitness="134.8335999325777" label="from /work/main/results/paper/stage1/run-21/pool.xml: stage 1 generation 16; fitness: mean of 1 trials on the plain, trial seeds 10967688407242175272">
    <lrf orientation="105" range="236" threshold="27" />
    <horizontal>
      <sub>
        <sin>
          <sub>
            <sin>
              <sin>
                <pi />
              </sin>
            </sin>
            <sub>
              <const value="0.07974833322920238" />
              <sin>
                <pi />
              </sin>
            </sub>
          </sub>
        </sin>
        <sub>
          <const value="0.07974833322920238" />
          <sin>
            <pi />
          </sin>
        </sub>
      </sub>
    </horizontal>
    <vertical>
      <cos>
        <add>
          <sub>
            <segment_id />
            <time />
          </sub>
          <sin>
            <cos>
              <cos>
                <add>
                  <sub>
                    <segment_id />
                    <time />
                  </sub>
                  <sin>
                    <cos>
                      <sub>
                        <div>
                          <const value="1.0136879112092456" />
                          <time />
                        </div>
                        <sub>
                          <cos>
                            <cos>
                              <segment_id />
                            </cos>
                          </cos>
                          <div>
                            <cos>
                              <cos>
                                <segment_id />
                              </cos>
                            </cos>
                            <time />
                          </div>
                        </sub>
                      </sub>
                    </cos>
                  </sin>
                </add>
              </cos>
            </cos>
          </sin>
        </add>
      </cos>
    </vertical>
  </genome>
</genomes>
