<?xml version="1.0" encoding="UTF-8"?>
<genomes version="2">
  <genome version="2" fitness="36.22457239689939" recorded_fitness="47.689635431973585" label="from /work/main/results/paper/stage1/run-20/pool.xml: stage 1 generation 29; fitness: mean of 1 trials on the plain, trial seeds 7808020428313847420">
    <lrf orientation="240" range="190" threshold="224" />
    <horizontal>
      <div>
        <add>
          <sub>
            <time />
            <pi />
          </sub>
          <sub>
            <mul>
              <sin>
                <cos>
                  <pi />
                </cos>
              </sin>
              <add>
                <cos>
                  <mul>
                    <sub>
                      <pi />
                      <const value="0.5393149237872565" />
                    </sub>
                    <cos>
                      <sub>
                        <div>
                          <div>
                            <time />
                            <pi />
                          </div>
                          <time />
                        </div>
                        <div>
                          <mul>
                            <const value="0.20406079271332778" />
                            <const value="0.011937660323899202" />
                          </mul>
                          <cos>
                            <segment_id />
                          </cos>
                        </div>
                      </sub>
                    </cos>
                  </mul>
                </cos>
                <mul>
                  <pi />
                  <mul>
                    <sin>
                      <const value="0.17275934318196962" />
                    </sin>
                    <div>
                      <div>
                        <time />
                        <segment_id />
                      </div>
                      <div>
                        <div>
                          <time />
                          <segment_id />
                        </div>
                        <sub>
                          <time />
                          <segment_id />
                        </sub>
                      </div>
                    </div>
                  </mul>
                </mul>
              </add>
            </mul>
            <sub>
              <sin>
                <mul>
                  <cos>
                    <pi />
                  </cos>
                  <mul>
                    <sub>
                      <div>
                        <segment_id />
                        <cos>
                          <cos>
                            <sub>
                              <cos>
                                <pi />
                              </cos>
                              <sub>
                                <mul>
                                  <time />
                                  <segment_id />
                                </mul>
                                <cos>
                                  <pi />
                                </cos>
                              </sub>
                            </sub>
                          </cos>
                        </cos>
                      </div>
                      <sin>
                        <time />
                      </sin>
                    </sub>
                    <pi />
                  </mul>
                </mul>
              </sin>
              <mul>
                <sub>
                  <pi />
                  <const value="1.8354011301213806" />
                </sub>
                <sin>
                  <mul>
                    <cos>
                      <mul>
                        <div>
                          <sin>
                            <mul>
                              <pi />
                              <pi />
                            </mul>
                          </sin>
                          <sub>
                            <time />
                            <segment_id />
                          </sub>
                        </div>
                        <add>
                          <sub>
                            <pi />
                            <const value="0.5393149237872565" />
                          </sub>
                          <mul>
                            <time />
                            <segment_id />
                          </mul>
                        </add>
                      </mul>
                    </cos>
                    <mul>
                      <sin>
                        <mul>
                          <const value="0.37064293823356187" />
                          <time />
                        </mul>
                      </sin>
                      <sub>
                        <div>
                          <segment_id />
                          <pi />
                        </div>
                        <sin>
                          <cos>
                            <pi />
                          </cos>
                        </sin>
                      </sub>
                    </mul>
                  </mul>
                </sin>
              </mul>
            </sub>
          </sub>
        </add>
        <cos>
          <time />
        </cos>
      </div>
    </horizontal>
    <vertical>
      <sub>
        <div>
          <add>
            <time />
            <pi />
          </add>
          <add>
            <pi />
            <const value="0.5848296550763692" />
          </add>
        </div>
        <add>
          <adf />
          <cos>
            <time />
          </cos>
        </add>
      </sub>
    </vertical>
  </genome>
  <genome version="2" fitness="33.57201740332971" recorded_fitness="51.869664913919834" label="from /work/main/results/paper/stage1/run-20/pool.xml: stage 1 generation 33; fitness: mean of 1 trials on the plain, trial seeds 7808020428313847420">
    <lrf orientation="240" range="190" threshold="224" />
    <horizontal>
      <div>
        <add>
          <sub>
            <time />
            <pi />
          </sub>
          <sub>
            <mul>
              <sin>
                <cos>
                  <pi />
                </cos>
              </sin>
              <add>
                <cos>
                  <mul>
                    <sub>
                      <pi />
                      <const value="0.5393149237872565" />
                    </sub>
                    <cos>
                      <sub>
                        <div>
                          <div>
                            <time />
                            <pi />
                          </div>
                          <time />
                        </div>
                        <div>
                          <mul>
                            <const value="0.20406079271332778" />
                            <const value="0.011937660323899202" />
                          </mul>
                          <cos>
                            <segment_id />
                          </cos>
                        </div>
                      </sub>
                    </cos>
                  </mul>
                </cos>
                <mul>
                  <pi />
                  <mul>
                    <sin>
                      <const value="0.17275934318196962" />
                    </sin>
                    <div>
                      <div>
                        <time />
                        <segment_id />
                      </div>
                      <div>
                        <div>
                          <time />
                          <segment_id />
                        </div>
                        <sub>
                          <time />
                          <segment_id />
                        </sub>
                      </div>
                    </div>
                  </mul>
                </mul>
              </add>
            </mul>
            <sub>
              <sin>
                <mul>
                  <cos>
                    <pi />
                  </cos>
                  <mul>
                    <sub>
                      <mul>
                        <mul>
                          <const value="0.37064293823356187" />
                          <time />
                        </mul>
                        <sin>
                          <segment_id />
                        </sin>
                      </mul>
                      <sin>
                        <time />
                      </sin>
                    </sub>
                    <pi />
                  </mul>
                </mul>
              </sin>
              <mul>
                <sub>
                  <pi />
                  <cos>
                    <segment_id />
                  </cos>
                </sub>
                <cos>
                  <cos>
                    <time />
                  </cos>
                </cos>
              </mul>
            </sub>
          </sub>
        </add>
        <cos>
          <time />
        </cos>
      </div>
    </horizontal>
    <vertical>
      <sub>
        <div>
          <cos>
            <cos>
              <cos>
                <adf />
              </cos>
            </cos>
          </cos>
          <add>
            <pi />
            <const value="0.5848296550763692" />
          </add>
        </div>
        <add>
          <adf />
          <cos>
            <time />
          </cos>
        </add>
      </sub>
    </vertical>
  </genome>
  <genome version="2" fitness="30.20758203501787" recorded_fitness="46.881319058414654" label="from /work/main/results/paper/stage1/run-20/pool.xml: stage 1 generation 31; fitness: mean of 1 trials on the plain, trial seeds 7808020428313847420">
    <lrf orientation="240" range="190" threshold="224" />
    <horizontal>
      <div>
        <add>
          <sub>
            <time />
            <pi />
          </sub>
          <sub>
            <mul>
              <sin>
                <cos>
                  <cos>
                    <time />
                  </cos>
                </cos>
              </sin>
              <add>
                <cos>
                  <mul>
                    <sub>
                      <pi />
                      <const value="0.5393149237872565" />
                    </sub>
                    <cos>
                      <sub>
                        <div>
                          <div>
                            <time />
                            <pi />
                          </div>
                          <time />
                        </div>
                        <div>
                          <mul>
                            <const value="0.20406079271332778" />
                            <const value="0.011937660323899202" />
                          </mul>
                          <cos>
                            <segment_id />
                          </cos>
                        </div>
                      </sub>
                    </cos>
                  </mul>
                </cos>
                <mul>
                  <pi />
                  <mul>
                    <sin>
                      <const value="0.17275934318196962" />
                    </sin>
                    <div>
                      <div>
                        <time />
                        <segment_id />
                      </div>
                      <div>
                        <div>
                          <time />
                          <segment_id />
                        </div>
                        <sub>
                          <time />
                          <segment_id />
                        </sub>
                      </div>
                    </div>
                  </mul>
                </mul>
              </add>
            </mul>
            <sub>
              <sin>
                <mul>
                  <cos>
                    <pi />
                  </cos>
                  <mul>
                    <sub>
                      <div>
                        <segment_id />
                        <cos>
                          <cos>
                            <sub>
                              <cos>
                                <pi />
                              </cos>
                              <sub>
                                <mul>
                                  <time />
                                  <segment_id />
                                </mul>
                                <cos>
                                  <pi />
                                </cos>
                              </sub>
                            </sub>
                          </cos>
                        </cos>
                      </div>
                      <sin>
                        <time />
                      </sin>
                    </sub>
                    <pi />
                  </mul>
                </mul>
              </sin>
              <mul>
                <sub>
                  <pi />
                  <const value="1.8354011301213806" />
                </sub>
                <sin>
                  <mul>
                    <cos>
                      <mul>
                        <div>
                          <sin>
                            <mul>
                              <pi />
                              <pi />
                            </mul>
                          </sin>
                          <sub>
                            <time />
                            <segment_id />
                          </sub>
                        </div>
                        <add>
                          <sub>
                            <pi />
                            <const value="0.5393149237872565" />
                          </sub>
                          <mul>
                            <time />
                            <segment_id />
                          </mul>
                        </add>
                      </mul>
                    </cos>
                    <mul>
                      <sin>
                        <mul>
                          <const value="0.37064293823356187" />
                          <time />
                        </mul>
                      </sin>
                      <sub>
                        <div>
                          <segment_id />
                          <pi />
                        </div>
                        <sin>
                          <cos>
                            <pi />
                          </cos>
                        </sin>
                      </sub>
                    </mul>
                  </mul>
                </sin>
              </mul>
            </sub>
          </sub>
        </add>
        <cos>
          <time />
        </cos>
      </div>
    </horizontal>
    <vertical>
      <sub>
        <add>
          <const value="1.8393639965917967" />
          <time />
        </add>
        <add>
          <adf />
          <cos>
            <time />
          </cos>
        </add>
      </sub>
    </vertical>
  </genome>
  <genome version="2" fitness="17.90897056376597" recorded_fitness="51.194854323404165" label="from /work/main/results/paper/stage1/run-20/pool.xml: stage 1 generation 33; fitness: mean of 1 trials on the plain, trial seeds 7808020428313847420">
    <lrf orientation="240" range="190" threshold="224" />
    <horizontal>
      <div>
        <add>
          <div>
            <segment_id />
            <pi />
          </div>
          <time />
        </add>
        <cos>
          <time />
        </cos>
      </div>
    </horizontal>
    <vertical>
      <div>
        <div>
          <sub>
            <add>
              <adf />
              <time />
            </add>
            <sin>
              <pi />
            </sin>
          </sub>
          <div>
            <time />
            <pi />
          </div>
        </div>
        <div>
          <sub>
            <cos>
              <sin>
                <cos>
                  <sin>
                    <sub>
                      <pi />
                      <add>
                        <adf />
                        <time />
                      </add>
                    </sub>
                  </sin>
                </cos>
              </sin>
            </cos>
            <add>
              <adf />
              <cos>
                <time />
              </cos>
            </add>
          </sub>
          <adf />
        </div>
      </div>
    </vertical>
  </genome>
  <genome version="2" fitness="9.73014455633065" recorded_fitness="97.5693249006985" label="from /work/main/results/paper/stage1/run-20/pool.xml: stage 1 generation 22; fitness: mean of 1 trials on the plain, trial seeds 7808020428313847420">
    <lrf orientation="116" range="16" threshold="66" />
    <horizontal>
      <sin>
        <add>
          <segment_id />
          <time />
        </add>
      </sin>
    </horizontal>
    <vertical>
      <div>
        <mul>
          <adf />
          <cos>
            <pi />
          </cos>
        </mul>
        <sub>
          <pi />
          <div>
            <add>
              <adf />
              <time />
            </add>
            <sub>
              <sin>
                <sub>
                  <pi />
                  <add>
                    <adf />
                    <time />
                  </add>
                </sub>
              </sin>
              <sub>
                <cos>
                  <pi />
                </cos>
                <cos>
                  <adf />
                </cos>
              </sub>
            </sub>
          </div>
        </sub>
      </div>
    </vertical>
  </genome>
  <genome version="2" fitness="0" recorded_fitness="82.16406478441304" label="from /work/main/results/paper/stage1/run-20/pool.xml: stage 1 generation 2; fitness: mean of 1 trials on the plain, trial seeds 7808020428313847420">
    <lrf orientation="73" range="4" threshold="98" />
    <horizontal>
      <mul>
        <add>
          <cos>
            <time />
          </cos>
          <sub>
            <const value="0.2357185739691654" />
            <pi />
          </sub>
        </add>
        <cos>
          <add>
            <time />
            <segment_id />
          </add>
        </cos>
      </mul>
    </horizontal>
    <vertical>
      <div>
        <pi />
        <time />
      </div>
    </vertical>
  </genome>
</genomes>
