<?xml version="1.0" encoding="UTF-8"?>
<genomes version="2">
  <genome version="2" fitness="118.49268953980877" recorded_fitness="119.57364391378024" label="from /work/main/results/paper/stage1/run-15/pool.xml: stage 1 generation 36; fitness: mean of 1 trials on the plain, trial seeds 3994064012206648101">
    <lrf orientation="139" range="112" threshold="85" />
    <horizontal>
      <sin>
        <sub>
          <sub>
            <time />
            <pi />
          </sub>
          <sub>
            <cos>
              <const value="0.6299028815123939" />
            </cos>
            <add>
              <div>
                <sin>
                  <sin>
                    <mul>
                      <cos>
                        <segment_id />
                      </cos>
                      <div>
                        <time />
                        <time />
                      </div>
                    </mul>
                  </sin>
                </sin>
                <sub>
                  <sub>
                    <sin>
                      <sub>
                        <time />
                        <sub>
                          <add>
                            <time />
                            <const value="0.6299028815123939" />
                          </add>
                          <cos>
                            <add>
                              <segment_id />
                              <segment_id />
                            </add>
                          </cos>
                        </sub>
                      </sub>
                    </sin>
                    <div>
                      <segment_id />
                      <sin>
                        <sin>
                          <div>
                            <const value="0.5217497401831357" />
                            <time />
                          </div>
                        </sin>
                      </sin>
                    </div>
                  </sub>
                  <sub>
                    <div>
                      <segment_id />
                      <sin>
                        <cos>
                          <const value="0.15120957784209943" />
                        </cos>
                      </sin>
                    </div>
                    <div>
                      <const value="0.5217497401831357" />
                      <time />
                    </div>
                  </sub>
                </sub>
              </div>
              <sub>
                <sub>
                  <cos>
                    <const value="0.6299028815123939" />
                  </cos>
                  <add>
                    <div>
                      <sin>
                        <sub>
                          <mul>
                            <sin>
                              <div>
                                <mul>
                                  <time />
                                  <sin>
                                    <sin>
                                      <pi />
                                    </sin>
                                  </sin>
                                </mul>
                                <cos>
                                  <cos>
                                    <segment_id />
                                  </cos>
                                </cos>
                              </div>
                            </sin>
                            <mul>
                              <segment_id />
                              <time />
                            </mul>
                          </mul>
                          <const value="1.936106521194348" />
                        </sub>
                      </sin>
                      <mul>
                        <mul>
                          <time />
                          <pi />
                        </mul>
                        <time />
                      </mul>
                    </div>
                    <add>
                      <time />
                      <pi />
                    </add>
                  </add>
                </sub>
                <cos>
                  <sub>
                    <segment_id />
                    <time />
                  </sub>
                </cos>
              </sub>
            </add>
          </sub>
        </sub>
      </sin>
    </horizontal>
    <vertical>
      <div>
        <adf />
        <time />
      </div>
    </vertical>
  </genome>
  <genome version="2" fitness="115.26029346372358" recorded_fitness="119.60767779329895" label="from /work/main/results/paper/stage1/run-15/pool.xml: stage 1 generation 39; fitness: mean of 1 trials on the plain, trial seeds 3994064012206648101">
    <lrf orientation="139" range="112" threshold="85" />
    <horizontal>
      <sin>
        <sub>
          <sub>
            <time />
            <pi />
          </sub>
          <sub>
            <cos>
              <const value="0.6299028815123939" />
            </cos>
            <add>
              <div>
                <sin>
                  <sin>
                    <mul>
                      <cos>
                        <segment_id />
                      </cos>
                      <div>
                        <time />
                        <time />
                      </div>
                    </mul>
                  </sin>
                </sin>
                <sub>
                  <sub>
                    <sin>
                      <sub>
                        <time />
                        <sub>
                          <add>
                            <time />
                            <const value="0.6299028815123939" />
                          </add>
                          <cos>
                            <add>
                              <segment_id />
                              <segment_id />
                            </add>
                          </cos>
                        </sub>
                      </sub>
                    </sin>
                    <div>
                      <segment_id />
                      <sin>
                        <sin>
                          <div>
                            <const value="0.5217497401831357" />
                            <time />
                          </div>
                        </sin>
                      </sin>
                    </div>
                  </sub>
                  <sub>
                    <mul>
                      <mul>
                        <segment_id />
                        <time />
                      </mul>
                      <cos>
                        <time />
                      </cos>
                    </mul>
                    <div>
                      <const value="0.5217497401831357" />
                      <time />
                    </div>
                  </sub>
                </sub>
              </div>
              <sub>
                <sub>
                  <cos>
                    <const value="0.6299028815123939" />
                  </cos>
                  <add>
                    <div>
                      <sin>
                        <sub>
                          <mul>
                            <sin>
                              <div>
                                <mul>
                                  <time />
                                  <sin>
                                    <sin>
                                      <pi />
                                    </sin>
                                  </sin>
                                </mul>
                                <cos>
                                  <cos>
                                    <segment_id />
                                  </cos>
                                </cos>
                              </div>
                            </sin>
                            <mul>
                              <segment_id />
                              <time />
                            </mul>
                          </mul>
                          <const value="1.936106521194348" />
                        </sub>
                      </sin>
                      <mul>
                        <mul>
                          <time />
                          <pi />
                        </mul>
                        <time />
                      </mul>
                    </div>
                    <add>
                      <time />
                      <pi />
                    </add>
                  </add>
                </sub>
                <cos>
                  <sub>
                    <segment_id />
                    <time />
                  </sub>
                </cos>
              </sub>
            </add>
          </sub>
        </sub>
      </sin>
    </horizontal>
    <vertical>
      <div>
        <adf />
        <time />
      </div>
    </vertical>
  </genome>
  <genome version="2" fitness="113.29140303118224" recorded_fitness="120.51538359810557" label="from /work/main/results/paper/stage1/run-15/pool.xml: stage 1 generation 34; fitness: mean of 1 trials on the plain, trial seeds 3994064012206648101">
    <lrf orientation="139" range="112" threshold="85" />
    <horizontal>
      <sin>
        <sub>
          <sub>
            <time />
            <pi />
          </sub>
          <sub>
            <cos>
              <const value="0.6299028815123939" />
            </cos>
            <add>
              <div>
                <sin>
                  <sin>
                    <mul>
                      <cos>
                        <segment_id />
                      </cos>
                      <div>
                        <time />
                        <time />
                      </div>
                    </mul>
                  </sin>
                </sin>
                <sub>
                  <sub>
                    <sin>
                      <sub>
                        <time />
                        <sub>
                          <add>
                            <time />
                            <const value="0.6299028815123939" />
                          </add>
                          <cos>
                            <add>
                              <segment_id />
                              <segment_id />
                            </add>
                          </cos>
                        </sub>
                      </sub>
                    </sin>
                    <div>
                      <segment_id />
                      <sin>
                        <sin>
                          <div>
                            <const value="0.5217497401831357" />
                            <time />
                          </div>
                        </sin>
                      </sin>
                    </div>
                  </sub>
                  <sub>
                    <div>
                      <segment_id />
                      <sin>
                        <sin>
                          <div>
                            <const value="0.5217497401831357" />
                            <time />
                          </div>
                        </sin>
                      </sin>
                    </div>
                    <div>
                      <const value="0.5217497401831357" />
                      <time />
                    </div>
                  </sub>
                </sub>
              </div>
              <sub>
                <sub>
                  <cos>
                    <const value="0.6299028815123939" />
                  </cos>
                  <add>
                    <div>
                      <sin>
                        <sub>
                          <mul>
                            <sin>
                              <div>
                                <mul>
                                  <time />
                                  <sin>
                                    <sin>
                                      <pi />
                                    </sin>
                                  </sin>
                                </mul>
                                <cos>
                                  <cos>
                                    <segment_id />
                                  </cos>
                                </cos>
                              </div>
                            </sin>
                            <mul>
                              <segment_id />
                              <time />
                            </mul>
                          </mul>
                          <const value="1.936106521194348" />
                        </sub>
                      </sin>
                      <mul>
                        <mul>
                          <time />
                          <pi />
                        </mul>
                        <time />
                      </mul>
                    </div>
                    <add>
                      <time />
                      <pi />
                    </add>
                  </add>
                </sub>
                <cos>
                  <sub>
                    <segment_id />
                    <time />
                  </sub>
                </cos>
              </sub>
            </add>
          </sub>
        </sub>
      </sin>
    </horizontal>
    <vertical>
      <div>
        <adf />
        <time />
      </div>
    </vertical>
  </genome>
  <genome version="2" fitness="98.79272798666726" recorded_fitness="123.6418385066054" label="from /work/main/results/paper/stage1/run-15/pool.xml: stage 1 generation 34; fitness: mean of 1 trials on the plain, trial seeds 3994064012206648101">
    <lrf orientation="139" range="112" threshold="85" />
    <horizontal>
      <sin>
        <sub>
          <sub>
            <time />
            <pi />
          </sub>
          <sub>
            <cos>
              <const value="0.6299028815123939" />
            </cos>
            <add>
              <div>
                <sin>
                  <sin>
                    <mul>
                      <cos>
                        <segment_id />
                      </cos>
                      <div>
                        <time />
                        <time />
                      </div>
                    </mul>
                  </sin>
                </sin>
                <sub>
                  <sub>
                    <sin>
                      <sub>
                        <time />
                        <sub>
                          <add>
                            <time />
                            <const value="0.6299028815123939" />
                          </add>
                          <cos>
                            <add>
                              <segment_id />
                              <segment_id />
                            </add>
                          </cos>
                        </sub>
                      </sub>
                    </sin>
                    <div>
                      <segment_id />
                      <sin>
                        <sin>
                          <div>
                            <const value="0.5217497401831357" />
                            <time />
                          </div>
                        </sin>
                      </sin>
                    </div>
                  </sub>
                  <sub>
                    <div>
                      <segment_id />
                      <sin>
                        <sin>
                          <div>
                            <const value="0.5217497401831357" />
                            <time />
                          </div>
                        </sin>
                      </sin>
                    </div>
                    <div>
                      <const value="0.5217497401831357" />
                      <time />
                    </div>
                  </sub>
                </sub>
              </div>
              <sub>
                <sub>
                  <cos>
                    <const value="0.6299028815123939" />
                  </cos>
                  <add>
                    <div>
                      <sin>
                        <sub>
                          <mul>
                            <sin>
                              <div>
                                <sub>
                                  <pi />
                                  <segment_id />
                                </sub>
                                <cos>
                                  <cos>
                                    <segment_id />
                                  </cos>
                                </cos>
                              </div>
                            </sin>
                            <mul>
                              <segment_id />
                              <time />
                            </mul>
                          </mul>
                          <const value="1.936106521194348" />
                        </sub>
                      </sin>
                      <mul>
                        <mul>
                          <time />
                          <pi />
                        </mul>
                        <time />
                      </mul>
                    </div>
                    <add>
                      <time />
                      <pi />
                    </add>
                  </add>
                </sub>
                <cos>
                  <sub>
                    <segment_id />
                    <time />
                  </sub>
                </cos>
              </sub>
            </add>
          </sub>
        </sub>
      </sin>
    </horizontal>
    <vertical>
      <div>
        <adf />
        <time />
      </div>
    </vertical>
  </genome>
  <genome version="2" fitness="96.95840198667506" recorded_fitness="118.38987725788495" label="from /work/main/results/paper/stage1/run-15/pool.xml: stage 1 generation 33; fitness: mean of 1 trials on the plain, trial seeds 3994064012206648101">
    <lrf orientation="139" range="112" threshold="85" />
    <horizontal>
      <sin>
        <sub>
          <sub>
            <time />
            <pi />
          </sub>
          <sub>
            <cos>
              <const value="0.6299028815123939" />
            </cos>
            <add>
              <div>
                <sin>
                  <sin>
                    <mul>
                      <time />
                      <div>
                        <time />
                        <time />
                      </div>
                    </mul>
                  </sin>
                </sin>
                <sub>
                  <sub>
                    <sin>
                      <sub>
                        <time />
                        <sub>
                          <add>
                            <time />
                            <const value="0.6299028815123939" />
                          </add>
                          <cos>
                            <add>
                              <segment_id />
                              <segment_id />
                            </add>
                          </cos>
                        </sub>
                      </sub>
                    </sin>
                    <div>
                      <segment_id />
                      <sin>
                        <sin>
                          <div>
                            <const value="0.5217497401831357" />
                            <time />
                          </div>
                        </sin>
                      </sin>
                    </div>
                  </sub>
                  <sub>
                    <mul>
                      <sub>
                        <mul>
                          <mul>
                            <time />
                            <add>
                              <sin>
                                <time />
                              </sin>
                              <sin>
                                <time />
                              </sin>
                            </add>
                          </mul>
                          <div>
                            <segment_id />
                            <const value="1.3297899273054892" />
                          </div>
                        </mul>
                        <mul>
                          <mul>
                            <mul>
                              <time />
                              <div>
                                <time />
                                <time />
                              </div>
                            </mul>
                            <sub>
                              <time />
                              <pi />
                            </sub>
                          </mul>
                          <mul>
                            <segment_id />
                            <div>
                              <time />
                              <time />
                            </div>
                          </mul>
                        </mul>
                      </sub>
                      <segment_id />
                    </mul>
                    <div>
                      <const value="0.5217497401831357" />
                      <time />
                    </div>
                  </sub>
                </sub>
              </div>
              <sub>
                <sub>
                  <cos>
                    <const value="0.6299028815123939" />
                  </cos>
                  <add>
                    <div>
                      <sin>
                        <sub>
                          <mul>
                            <cos>
                              <const value="0.6299028815123939" />
                            </cos>
                            <mul>
                              <segment_id />
                              <time />
                            </mul>
                          </mul>
                          <const value="1.936106521194348" />
                        </sub>
                      </sin>
                      <mul>
                        <mul>
                          <time />
                          <pi />
                        </mul>
                        <time />
                      </mul>
                    </div>
                    <add>
                      <time />
                      <pi />
                    </add>
                  </add>
                </sub>
                <cos>
                  <sub>
                    <segment_id />
                    <time />
                  </sub>
                </cos>
              </sub>
            </add>
          </sub>
        </sub>
      </sin>
    </horizontal>
    <vertical>
      <div>
        <adf />
        <add>
          <time />
          <mul>
            <div>
              <adf />
              <time />
            </div>
            <div>
              <mul>
                <segment_id />
                <segment_id />
              </mul>
              <cos>
                <sub>
                  <add>
                    <adf />
                    <pi />
                  </add>
                  <add>
                    <adf />
                    <segment_id />
                  </add>
                </sub>
              </cos>
            </div>
          </mul>
        </add>
      </div>
    </vertical>
  </genome>
  <genome version="2" fitness="90.40809442957071" recorded_fitness="121.28587907583636" label="from /work/main/results/paper/stage1/run-15/pool.xml: stage 1 generation 39; fitness: mean of 1 trials on the plain, trial seeds 3994064012206648101">
    <lrf orientation="139" range="112" threshold="85" />
    <horizontal>
      <sin>
        <sub>
          <sub>
            <time />
            <pi />
          </sub>
          <sub>
            <cos>
              <const value="0.6299028815123939" />
            </cos>
            <add>
              <div>
                <sin>
                  <sin>
                    <mul>
                      <cos>
                        <segment_id />
                      </cos>
                      <div>
                        <time />
                        <time />
                      </div>
                    </mul>
                  </sin>
                </sin>
                <sub>
                  <sub>
                    <sin>
                      <sin>
                        <mul>
                          <cos>
                            <const value="0.6299028815123939" />
                          </cos>
                          <div>
                            <time />
                            <time />
                          </div>
                        </mul>
                      </sin>
                    </sin>
                    <div>
                      <segment_id />
                      <sin>
                        <sin>
                          <div>
                            <const value="0.5217497401831357" />
                            <time />
                          </div>
                        </sin>
                      </sin>
                    </div>
                  </sub>
                  <sub>
                    <div>
                      <segment_id />
                      <sin>
                        <sin>
                          <div>
                            <const value="0.5217497401831357" />
                            <time />
                          </div>
                        </sin>
                      </sin>
                    </div>
                    <div>
                      <const value="0.5217497401831357" />
                      <time />
                    </div>
                  </sub>
                </sub>
              </div>
              <sub>
                <sub>
                  <cos>
                    <const value="0.6299028815123939" />
                  </cos>
                  <add>
                    <div>
                      <sin>
                        <sub>
                          <mul>
                            <sin>
                              <div>
                                <mul>
                                  <time />
                                  <sin>
                                    <sin>
                                      <pi />
                                    </sin>
                                  </sin>
                                </mul>
                                <cos>
                                  <cos>
                                    <segment_id />
                                  </cos>
                                </cos>
                              </div>
                            </sin>
                            <cos>
                              <const value="0.6299028815123939" />
                            </cos>
                          </mul>
                          <const value="1.936106521194348" />
                        </sub>
                      </sin>
                      <mul>
                        <mul>
                          <time />
                          <pi />
                        </mul>
                        <time />
                      </mul>
                    </div>
                    <add>
                      <time />
                      <pi />
                    </add>
                  </add>
                </sub>
                <cos>
                  <sub>
                    <segment_id />
                    <time />
                  </sub>
                </cos>
              </sub>
            </add>
          </sub>
        </sub>
      </sin>
    </horizontal>
    <vertical>
      <div>
        <adf />
        <time />
      </div>
    </vertical>
  </genome>
</genomes>
