<?xml version="1.0" encoding="UTF-8"?>
<genomes version="2">
  <genome version="2" fitness="306.13856298973263" recorded_fitness="277.50214782396466" label="from /work/main/results/paper/stage1/run-37/pool.xml: stage 1 generation 31; fitness: mean of 1 trials on the plain, trial seeds 14598425860813359153">
    <lrf orientation="42" range="243" threshold="226" />
    <horizontal>
      <mul>
        <sin>
          <sub>
            <add>
              <const value="1.9271332243561041" />
              <segment_id />
            </add>
            <time />
          </sub>
        </sin>
        <add>
          <sub>
            <mul>
              <time />
              <const value="1.9271332243561041" />
            </mul>
            <sin>
              <time />
            </sin>
          </sub>
          <div>
            <sin>
              <const value="0.565645962632372" />
            </sin>
            <add>
              <const value="1.9271332243561041" />
              <sub>
                <add>
                  <const value="1.9271332243561041" />
                  <segment_id />
                </add>
                <time />
              </sub>
            </add>
          </div>
        </add>
      </mul>
    </horizontal>
    <vertical>
      <add>
        <add>
          <mul>
            <sin>
              <sub>
                <segment_id />
                <adf />
              </sub>
            </sin>
            <segment_id />
          </mul>
          <div>
            <adf />
            <pi />
          </div>
        </add>
        <sin>
          <sub>
            <mul>
              <time />
              <cos>
                <add>
                  <segment_id />
                  <const value="0.7212968503968635" />
                </add>
              </cos>
            </mul>
            <cos>
              <segment_id />
            </cos>
          </sub>
        </sin>
      </add>
    </vertical>
  </genome>
  <genome version="2" fitness="107.98267164663413" recorded_fitness="182.21596309648257" label="from /work/main/results/paper/stage1/run-37/pool.xml: stage 1 generation 33; fitness: mean of 1 trials on the plain, trial seeds 14598425860813359153">
    <lrf orientation="42" range="243" threshold="226" />
    <horizontal>
      <mul>
        <sin>
          <sub>
            <add>
              <const value="1.9271332243561041" />
              <segment_id />
            </add>
            <time />
          </sub>
        </sin>
        <add>
          <sub>
            <mul>
              <time />
              <const value="1.9271332243561041" />
            </mul>
            <sin>
              <time />
            </sin>
          </sub>
          <div>
            <add>
              <const value="1.9271332243561041" />
              <add>
                <add>
                  <sin>
                    <add>
                      <cos>
                        <add>
                          <const value="1.9271332243561041" />
                          <segment_id />
                        </add>
                      </cos>
                      <cos>
                        <const value="1.4990782989791227" />
                      </cos>
                    </add>
                  </sin>
                  <time />
                </add>
                <add>
                  <cos>
                    <segment_id />
                  </cos>
                  <add>
                    <sin>
                      <div>
                        <pi />
                        <time />
                      </div>
                    </sin>
                    <add>
                      <time />
                      <pi />
                    </add>
                  </add>
                </add>
              </add>
            </add>
            <add>
              <const value="1.9271332243561041" />
              <sub>
                <add>
                  <const value="1.9271332243561041" />
                  <segment_id />
                </add>
                <time />
              </sub>
            </add>
          </div>
        </add>
      </mul>
    </horizontal>
    <vertical>
      <add>
        <add>
          <mul>
            <sin>
              <div>
                <pi />
                <adf />
              </div>
            </sin>
            <segment_id />
          </mul>
          <div>
            <adf />
            <pi />
          </div>
        </add>
        <sin>
          <sub>
            <mul>
              <time />
              <cos>
                <add>
                  <segment_id />
                  <const value="0.7212968503968635" />
                </add>
              </cos>
            </mul>
            <cos>
              <segment_id />
            </cos>
          </sub>
        </sin>
      </add>
    </vertical>
  </genome>
  <genome version="2" fitness="94.03332371804983" recorded_fitness="261.9254761365603" label="from /work/main/results/paper/stage1/run-37/pool.xml: stage 1 generation 30; fitness: mean of 1 trials on the plain, trial seeds 14598425860813359153">
    <lrf orientation="42" range="243" threshold="226" />
    <horizontal>
      <mul>
        <sin>
          <sub>
            <add>
              <const value="1.9271332243561041" />
              <segment_id />
            </add>
            <time />
          </sub>
        </sin>
        <add>
          <sub>
            <mul>
              <time />
              <const value="1.7030839226057064" />
            </mul>
            <sin>
              <time />
            </sin>
          </sub>
          <div>
            <mul>
              <sin>
                <sub>
                  <add>
                    <const value="1.9271332243561041" />
                    <segment_id />
                  </add>
                  <time />
                </sub>
              </sin>
              <add>
                <sub>
                  <mul>
                    <time />
                    <const value="1.7030839226057064" />
                  </mul>
                  <sin>
                    <time />
                  </sin>
                </sub>
                <div>
                  <pi />
                  <sub>
                    <cos>
                      <div>
                        <segment_id />
                        <pi />
                      </div>
                    </cos>
                    <time />
                  </sub>
                </div>
              </add>
            </mul>
            <sub>
              <cos>
                <div>
                  <segment_id />
                  <pi />
                </div>
              </cos>
              <time />
            </sub>
          </div>
        </add>
      </mul>
    </horizontal>
    <vertical>
      <add>
        <add>
          <add>
            <add>
              <mul>
                <adf />
                <segment_id />
              </mul>
              <div>
                <adf />
                <pi />
              </div>
            </add>
            <sin>
              <sub>
                <mul>
                  <time />
                  <sin>
                    <mul>
                      <div>
                        <const value="1.6256104344129014" />
                        <segment_id />
                      </div>
                      <sub>
                        <time />
                        <segment_id />
                      </sub>
                    </mul>
                  </sin>
                </mul>
                <cos>
                  <segment_id />
                </cos>
              </sub>
            </sin>
          </add>
          <div>
            <adf />
            <pi />
          </div>
        </add>
        <mul>
          <adf />
          <segment_id />
        </mul>
      </add>
    </vertical>
  </genome>
  <genome version="2" fitness="66.50806551354435" recorded_fitness="183.9064810700582" label="from /work/main/results/paper/stage1/run-37/pool.xml: stage 1 generation 20; fitness: mean of 1 trials on the plain, trial seeds 14598425860813359153">
    <lrf orientation="42" range="243" threshold="226" />
    <horizontal>
      <mul>
        <sin>
          <sub>
            <add>
              <const value="1.9271332243561041" />
              <segment_id />
            </add>
            <time />
          </sub>
        </sin>
        <add>
          <sub>
            <mul>
              <time />
              <const value="1.7030839226057064" />
            </mul>
            <sin>
              <time />
            </sin>
          </sub>
          <div>
            <sin>
              <const value="0.565645962632372" />
            </sin>
            <sub>
              <div>
                <time />
                <time />
              </div>
              <time />
            </sub>
          </div>
        </add>
      </mul>
    </horizontal>
    <vertical>
      <add>
        <add>
          <mul>
            <adf />
            <segment_id />
          </mul>
          <div>
            <adf />
            <pi />
          </div>
        </add>
        <div>
          <adf />
          <pi />
        </div>
      </add>
    </vertical>
  </genome>
  <genome version="2" fitness="45.30064491654694" recorded_fitness="212.7291986214712" label="from /work/main/results/paper/stage1/run-37/pool.xml: stage 1 generation 37; fitness: mean of 1 trials on the plain, trial seeds 14598425860813359153">
    <lrf orientation="42" range="243" threshold="226" />
    <horizontal>
      <mul>
        <sin>
          <sub>
            <add>
              <const value="1.9271332243561041" />
              <segment_id />
            </add>
            <time />
          </sub>
        </sin>
        <add>
          <cos>
            <time />
          </cos>
          <time />
        </add>
      </mul>
    </horizontal>
    <vertical>
      <add>
        <add>
          <add>
            <sin>
              <sub>
                <pi />
                <adf />
              </sub>
            </sin>
            <div>
              <adf />
              <pi />
            </div>
          </add>
          <sin>
            <sub>
              <mul>
                <time />
                <sin>
                  <mul>
                    <div>
                      <const value="1.6256104344129014" />
                      <segment_id />
                    </div>
                    <cos>
                      <div>
                        <const value="1.6256104344129014" />
                        <sub>
                          <sin>
                            <sub>
                              <sub>
                                <segment_id />
                                <adf />
                              </sub>
                              <sub>
                                <segment_id />
                                <time />
                              </sub>
                            </sub>
                          </sin>
                          <adf />
                        </sub>
                      </div>
                    </cos>
                  </mul>
                </sin>
              </mul>
              <cos>
                <segment_id />
              </cos>
            </sub>
          </sin>
        </add>
        <sin>
          <sub>
            <mul>
              <time />
              <segment_id />
            </mul>
            <cos>
              <segment_id />
            </cos>
          </sub>
        </sin>
      </add>
    </vertical>
  </genome>
  <genome version="2" fitness="7.27822116584314" recorded_fitness="188.98601121532286" label="from /work/main/results/paper/stage1/run-37/pool.xml: stage 1 generation 32; fitness: mean of 1 trials on the plain, trial seeds 14598425860813359153">
    <lrf orientation="42" range="243" threshold="226" />
    <horizontal>
      <mul>
        <sin>
          <sub>
            <add>
              <const value="1.9271332243561041" />
              <segment_id />
            </add>
            <time />
          </sub>
        </sin>
        <add>
          <sub>
            <mul>
              <time />
              <const value="1.7030839226057064" />
            </mul>
            <sin>
              <time />
            </sin>
          </sub>
          <div>
            <sin>
              <const value="0.565645962632372" />
            </sin>
            <add>
              <add>
                <cos>
                  <cos>
                    <add>
                      <const value="1.9271332243561041" />
                      <segment_id />
                    </add>
                  </cos>
                </cos>
                <cos>
                  <const value="1.4990782989791227" />
                </cos>
              </add>
              <sub>
                <add>
                  <const value="1.9271332243561041" />
                  <segment_id />
                </add>
                <time />
              </sub>
            </add>
          </div>
        </add>
      </mul>
    </horizontal>
    <vertical>
      <add>
        <add>
          <mul>
            <sin>
              <div>
                <pi />
                <adf />
              </div>
            </sin>
            <segment_id />
          </mul>
          <div>
            <adf />
            <pi />
          </div>
        </add>
        <sin>
          <sub>
            <mul>
              <time />
              <cos>
                <add>
                  <segment_id />
                  <const value="0.7212968503968635" />
                </add>
              </cos>
            </mul>
            <cos>
              <segment_id />
            </cos>
          </sub>
        </sin>
      </add>
    </vertical>
  </genome>
</genomes>
