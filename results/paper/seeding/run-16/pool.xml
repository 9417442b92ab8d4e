<?xml version="1.0" encoding="UTF-8"?>
<genomes version="2">
  <genome version="2" fitness="270.3397219147508" recorded_fitness="309.6665193899388" label="from /work/main/results/paper/stage1/run-16/pool.xml: stage 1 generation 36; fitness: mean of 1 trials on the plain, trial seeds 2632800663733344547">
    <lrf orientation="24" range="216" threshold="135" />
    <horizontal>
      <div>
        <div>
          <const value="1.5358506041071123" />
          <cos>
            <sub>
              <time />
              <segment_id />
            </sub>
          </cos>
        </div>
        <const value="1.5165439300947425" />
      </div>
    </horizontal>
    <vertical>
      <div>
        <add>
          <add>
            <sub>
              <const value="0.3204355007671409" />
              <pi />
            </sub>
            <pi />
          </add>
          <sin>
            <pi />
          </sin>
        </add>
        <cos>
          <sub>
            <time />
            <segment_id />
          </sub>
        </cos>
      </div>
    </vertical>
  </genome>
  <genome version="2" fitness="99.47977565020867" recorded_fitness="98.3266925153682" label="from /work/main/results/paper/stage1/run-16/pool.xml: stage 1 generation 7; fitness: mean of 1 trials on the plain, trial seeds 2632800663733344547">
    <lrf orientation="9" range="26" threshold="213" />
    <horizontal>
      <cos>
        <add>
          <time />
          <segment_id />
        </add>
      </cos>
    </horizontal>
    <vertical>
      <div>
        <mul>
          <pi />
          <adf />
        </mul>
        <add>
          <mul>
            <sub>
              <time />
              <adf />
            </sub>
            <const value="1.529697578540868" />
          </mul>
          <cos>
            <mul>
              <const value="0.7228177291793496" />
              <const value="0.8980952154128867" />
            </mul>
          </cos>
        </add>
      </div>
    </vertical>
  </genome>
  <genome version="2" fitness="98.57779178683589" recorded_fitness="118.23761930905656" label="from /work/main/results/paper/stage1/run-16/pool.xml: stage 1 generation 33; fitness: mean of 1 trials on the plain, trial seeds 2632800663733344547">
    <lrf orientation="24" range="216" threshold="135" />
    <horizontal>
      <div>
        <div>
          <const value="1.5358506041071123" />
          <cos>
            <sub>
              <time />
              <segment_id />
            </sub>
          </cos>
        </div>
        <const value="1.5165439300947425" />
      </div>
    </horizontal>
    <vertical>
      <div>
        <add>
          <add>
            <sub>
              <const value="0.3204355007671409" />
              <pi />
            </sub>
            <pi />
          </add>
          <sub>
            <time />
            <segment_id />
          </sub>
        </add>
        <cos>
          <sub>
            <time />
            <segment_id />
          </sub>
        </cos>
      </div>
    </vertical>
  </genome>
  <genome version="2" fitness="52.38586608756106" recorded_fitness="81.43939772348011" label="from /work/main/results/paper/stage1/run-16/pool.xml: stage 1 generation 30; fitness: mean of 1 trials on the plain, trial seeds 2632800663733344547">
    <lrf orientation="24" range="216" threshold="135" />
    <horizontal>
      <sin>
        <sub>
          <cos>
            <div>
              <segment_id />
              <pi />
            </div>
          </cos>
          <add>
            <add>
              <sin>
                <div>
                  <segment_id />
                  <pi />
                </div>
              </sin>
              <add>
                <sub>
                  <pi />
                  <time />
                </sub>
                <cos>
                  <sub>
                    <div>
                      <const value="0.27871069186882047" />
                      <segment_id />
                    </div>
                    <sin>
                      <segment_id />
                    </sin>
                  </sub>
                </cos>
              </add>
            </add>
            <sub>
              <mul>
                <time />
                <const value="0.38736151246649175" />
              </mul>
              <sub>
                <time />
                <segment_id />
              </sub>
            </sub>
          </add>
        </sub>
      </sin>
    </horizontal>
    <vertical>
      <div>
        <add>
          <const value="1.2305819813213068" />
          <adf />
        </add>
        <add>
          <mul>
            <sub>
              <time />
              <cos>
                <mul>
                  <sub>
                    <sub>
                      <cos>
                        <sub>
                          <time />
                          <segment_id />
                        </sub>
                      </cos>
                      <const value="1.523880594955518" />
                    </sub>
                    <pi />
                  </sub>
                  <const value="1.529697578540868" />
                </mul>
              </cos>
            </sub>
            <const value="1.529697578540868" />
          </mul>
          <sin>
            <segment_id />
          </sin>
        </add>
      </div>
    </vertical>
  </genome>
  <genome version="2" fitness="45.91279664132098" recorded_fitness="75.91040667229363" label="from /work/main/results/paper/stage1/run-16/pool.xml: stage 1 generation 31; fitness: mean of 1 trials on the plain, trial seeds 2632800663733344547">
    <lrf orientation="24" range="216" threshold="135" />
    <horizontal>
      <sin>
        <sub>
          <cos>
            <div>
              <segment_id />
              <pi />
            </div>
          </cos>
          <add>
            <add>
              <sin>
                <div>
                  <segment_id />
                  <pi />
                </div>
              </sin>
              <add>
                <sub>
                  <pi />
                  <time />
                </sub>
                <cos>
                  <sub>
                    <div>
                      <const value="0.27871069186882047" />
                      <segment_id />
                    </div>
                    <sin>
                      <segment_id />
                    </sin>
                  </sub>
                </cos>
              </add>
            </add>
            <sub>
              <mul>
                <time />
                <const value="0.38736151246649175" />
              </mul>
              <sub>
                <time />
                <segment_id />
              </sub>
            </sub>
          </add>
        </sub>
      </sin>
    </horizontal>
    <vertical>
      <div>
        <add>
          <const value="1.2305819813213068" />
          <adf />
        </add>
        <add>
          <mul>
            <sub>
              <time />
              <cos>
                <mul>
                  <sub>
                    <cos>
                      <const value="1.3959227677206296" />
                    </cos>
                    <pi />
                  </sub>
                  <const value="1.529697578540868" />
                </mul>
              </cos>
            </sub>
            <const value="1.529697578540868" />
          </mul>
          <sin>
            <segment_id />
          </sin>
        </add>
      </div>
    </vertical>
  </genome>
  <genome version="2" fitness="2.387102865900704" recorded_fitness="77.23698860740977" label="from /work/main/results/paper/stage1/run-16/pool.xml: stage 1 generation 24; fitness: mean of 1 trials on the plain, trial seeds 2632800663733344547">
    <lrf orientation="24" range="216" threshold="135" />
    <horizontal>
      <sin>
        <sub>
          <cos>
            <cos>
              <pi />
            </cos>
          </cos>
          <add>
            <add>
              <cos>
                <time />
              </cos>
              <add>
                <sub>
                  <pi />
                  <time />
                </sub>
                <cos>
                  <sub>
                    <div>
                      <const value="0.27871069186882047" />
                      <segment_id />
                    </div>
                    <sin>
                      <segment_id />
                    </sin>
                  </sub>
                </cos>
              </add>
            </add>
            <sub>
              <mul>
                <time />
                <const value="0.38736151246649175" />
              </mul>
              <sub>
                <time />
                <segment_id />
              </sub>
            </sub>
          </add>
        </sub>
      </sin>
    </horizontal>
    <vertical>
      <div>
        <mul>
          <time />
          <adf />
        </mul>
        <add>
          <mul>
            <sub>
              <time />
              <cos>
                <sub>
                  <sub>
                    <pi />
                    <sub>
                      <adf />
                      <const value="1.5186092642092057" />
                    </sub>
                  </sub>
                  <adf />
                </sub>
              </cos>
            </sub>
            <const value="1.529697578540868" />
          </mul>
          <div>
            <adf />
            <mul>
              <segment_id />
              <time />
            </mul>
          </div>
        </add>
      </div>
    </vertical>
  </genome>
</genomes>
