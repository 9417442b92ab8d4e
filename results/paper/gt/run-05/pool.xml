<?xml version="1.0" encoding="UTF-8"?>
<genomes version="2">
  <genome version="2" fitness="61.4445766192509" recorded_fitness="69.0815169948577" label="from /work/main/results/paper/stage1/run-05/pool.xml: stage 1 generation 34; fitness: mean of 1 trials on the plain, trial seeds 4466770770180672343">
    <lrf orientation="204" range="65" threshold="116" />
    <horizontal>
      <add>
        <add>
          <mul>
            <mul>
              <time />
              <pi />
            </mul>
            <sin>
              <pi />
            </sin>
          </mul>
          <sin>
            <sin>
              <pi />
            </sin>
          </sin>
        </add>
        <sin>
          <sub>
            <div>
              <segment_id />
              <segment_id />
            </div>
            <mul>
              <time />
              <pi />
            </mul>
          </sub>
        </sin>
      </add>
    </horizontal>
    <vertical>
      <sin>
        <add>
          <cos>
            <mul>
              <sin>
                <sub>
                  <div>
                    <mul>
                      <adf />
                      <segment_id />
                    </mul>
                    <mul>
                      <adf />
                      <time />
                    </mul>
                  </div>
                  <pi />
                </sub>
              </sin>
              <cos>
                <const value="0.8550916375732995" />
              </cos>
            </mul>
          </cos>
          <mul>
            <pi />
            <time />
          </mul>
        </add>
      </sin>
    </vertical>
  </genome>
  <genome version="2" fitness="58.18141897285496" recorded_fitness="72.3801060988949" label="from /work/main/results/paper/stage1/run-05/pool.xml: stage 1 generation 38; fitness: mean of 1 trials on the plain, trial seeds 4466770770180672343">
    <lrf orientation="204" range="65" threshold="116" />
    <horizontal>
      <add>
        <add>
          <mul>
            <sin>
              <pi />
            </sin>
            <sin>
              <pi />
            </sin>
          </mul>
          <sin>
            <sin>
              <pi />
            </sin>
          </sin>
        </add>
        <sin>
          <sub>
            <div>
              <segment_id />
              <segment_id />
            </div>
            <mul>
              <time />
              <pi />
            </mul>
          </sub>
        </sin>
      </add>
    </horizontal>
    <vertical>
      <sin>
        <add>
          <cos>
            <const value="1.6061746172299527" />
          </cos>
          <mul>
            <pi />
            <time />
          </mul>
        </add>
      </sin>
    </vertical>
  </genome>
  <genome version="2" fitness="55.74618990519119" recorded_fitness="48.87268517172547" label="from /work/main/results/paper/stage1/run-05/pool.xml: stage 1 generation 39; fitness: mean of 1 trials on the plain, trial seeds 4466770770180672343">
    <lrf orientation="204" range="65" threshold="116" />
    <horizontal>
      <div>
        <div>
          <div>
            <sin>
              <pi />
            </sin>
            <sin>
              <const value="0.2870582746281052" />
            </sin>
          </div>
          <cos>
            <div>
              <div>
                <add>
                  <time />
                  <pi />
                </add>
                <sin>
                  <add>
                    <time />
                    <pi />
                  </add>
                </sin>
              </div>
              <sin>
                <pi />
              </sin>
            </div>
          </cos>
        </div>
        <time />
      </div>
    </horizontal>
    <vertical>
      <mul>
        <sin>
          <cos>
            <mul>
              <sub>
                <cos>
                  <time />
                </cos>
                <const value="1.5684168799527944" />
              </sub>
              <mul>
                <sin>
                  <add>
                    <pi />
                    <time />
                  </add>
                </sin>
                <cos>
                  <add>
                    <cos>
                      <const value="1.6061746172299527" />
                    </cos>
                    <div>
                      <time />
                      <add>
                        <mul>
                          <adf />
                          <segment_id />
                        </mul>
                        <sin>
                          <sub>
                            <adf />
                            <time />
                          </sub>
                        </sin>
                      </add>
                    </div>
                  </add>
                </cos>
              </mul>
            </mul>
          </cos>
        </sin>
        <mul>
          <div>
            <adf />
            <const value="0.009070339730427701" />
          </div>
          <cos>
            <add>
              <cos>
                <cos>
                  <time />
                </cos>
              </cos>
              <add>
                <pi />
                <time />
              </add>
            </add>
          </cos>
        </mul>
      </mul>
    </vertical>
  </genome>
  <genome version="2" fitness="53.4041020649423" recorded_fitness="48.8033637100237" label="from /work/main/results/paper/stage1/run-05/pool.xml: stage 1 generation 34; fitness: mean of 1 trials on the plain, trial seeds 4466770770180672343">
    <lrf orientation="204" range="65" threshold="116" />
    <horizontal>
      <cos>
        <add>
          <pi />
          <mul>
            <segment_id />
            <pi />
          </mul>
        </add>
      </cos>
    </horizontal>
    <vertical>
      <mul>
        <sin>
          <cos>
            <mul>
              <sub>
                <cos>
                  <time />
                </cos>
                <const value="1.5684168799527944" />
              </sub>
              <mul>
                <sin>
                  <sin>
                    <add>
                      <cos>
                        <const value="1.6061746172299527" />
                      </cos>
                      <mul>
                        <sin>
                          <cos>
                            <mul>
                              <add>
                                <const value="0.6404255644206258" />
                                <segment_id />
                              </add>
                              <mul>
                                <sin>
                                  <sin>
                                    <mul>
                                      <pi />
                                      <pi />
                                    </mul>
                                  </sin>
                                </sin>
                                <cos>
                                  <add>
                                    <cos>
                                      <const value="1.6061746172299527" />
                                    </cos>
                                    <add>
                                      <pi />
                                      <time />
                                    </add>
                                  </add>
                                </cos>
                              </mul>
                            </mul>
                          </cos>
                        </sin>
                        <mul>
                          <div>
                            <adf />
                            <const value="0.009070339730427701" />
                          </div>
                          <mul>
                            <sub>
                              <const value="0.4831204630878696" />
                              <const value="0.5585924919385081" />
                            </sub>
                            <adf />
                          </mul>
                        </mul>
                      </mul>
                    </add>
                  </sin>
                </sin>
                <cos>
                  <add>
                    <cos>
                      <const value="1.6061746172299527" />
                    </cos>
                    <div>
                      <time />
                      <add>
                        <mul>
                          <adf />
                          <segment_id />
                        </mul>
                        <sin>
                          <sub>
                            <adf />
                            <time />
                          </sub>
                        </sin>
                      </add>
                    </div>
                  </add>
                </cos>
              </mul>
            </mul>
          </cos>
        </sin>
        <mul>
          <div>
            <adf />
            <const value="0.009070339730427701" />
          </div>
          <cos>
            <add>
              <cos>
                <cos>
                  <time />
                </cos>
              </cos>
              <add>
                <pi />
                <time />
              </add>
            </add>
          </cos>
        </mul>
      </mul>
    </vertical>
  </genome>
  <genome version="2" fitness="51.057285432993766" recorded_fitness="68.7533808331515" label="from /work/main/results/paper/stage1/run-05/pool.xml: stage 1 generation 38; fitness: mean of 1 trials on the plain, trial seeds 4466770770180672343">
    <lrf orientation="204" range="65" threshold="116" />
    <horizontal>
      <add>
        <add>
          <mul>
            <mul>
              <time />
              <pi />
            </mul>
            <sin>
              <pi />
            </sin>
          </mul>
          <sin>
            <sin>
              <pi />
            </sin>
          </sin>
        </add>
        <sin>
          <sub>
            <div>
              <segment_id />
              <segment_id />
            </div>
            <mul>
              <time />
              <pi />
            </mul>
          </sub>
        </sin>
      </add>
    </horizontal>
    <vertical>
      <sin>
        <add>
          <cos>
            <const value="1.6061746172299527" />
          </cos>
          <mul>
            <pi />
            <time />
          </mul>
        </add>
      </sin>
    </vertical>
  </genome>
  <genome version="2" fitness="34.01811199576341" recorded_fitness="50.264279231534964" label="from /work/main/results/paper/stage1/run-05/pool.xml: stage 1 generation 29; fitness: mean of 1 trials on the plain, trial seeds 4466770770180672343">
    <lrf orientation="204" range="65" threshold="116" />
    <horizontal>
      <const value="0.2870582746281052" />
    </horizontal>
    <vertical>
      <mul>
        <sin>
          <cos>
            <mul>
              <sub>
                <cos>
                  <time />
                </cos>
                <const value="1.5684168799527944" />
              </sub>
              <mul>
                <sin>
                  <sub>
                    <sub>
                      <time />
                      <pi />
                    </sub>
                    <sin>
                      <segment_id />
                    </sin>
                  </sub>
                </sin>
                <cos>
                  <add>
                    <cos>
                      <const value="1.6061746172299527" />
                    </cos>
                    <mul>
                      <sin>
                        <cos>
                          <mul>
                            <cos>
                              <add>
                                <cos>
                                  <const value="1.6061746172299527" />
                                </cos>
                                <div>
                                  <time />
                                  <sin>
                                    <const value="1.85440523025402" />
                                  </sin>
                                </div>
                              </add>
                            </cos>
                            <mul>
                              <sin>
                                <sin>
                                  <mul>
                                    <pi />
                                    <pi />
                                  </mul>
                                </sin>
                              </sin>
                              <cos>
                                <add>
                                  <cos>
                                    <const value="1.6061746172299527" />
                                  </cos>
                                  <add>
                                    <pi />
                                    <time />
                                  </add>
                                </add>
                              </cos>
                            </mul>
                          </mul>
                        </cos>
                      </sin>
                      <mul>
                        <div>
                          <adf />
                          <const value="0.009070339730427701" />
                        </div>
                        <cos>
                          <add>
                            <cos>
                              <cos>
                                <time />
                              </cos>
                            </cos>
                            <pi />
                          </add>
                        </cos>
                      </mul>
                    </mul>
                  </add>
                </cos>
              </mul>
            </mul>
          </cos>
        </sin>
        <mul>
          <div>
            <adf />
            <const value="0.009070339730427701" />
          </div>
          <cos>
            <add>
              <cos>
                <cos>
                  <time />
                </cos>
              </cos>
              <add>
                <pi />
                <time />
              </add>
            </add>
          </cos>
        </mul>
      </mul>
    </vertical>
  </genome>
</genomes>
