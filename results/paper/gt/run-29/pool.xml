<?xml version="1.0" encoding="UTF-8"?>
<genomes version="2">
  <genome version="2" fitness="45.44626703614906" recorded_fitness="59.17078198679701" label="from /work/main/results/paper/stage1/run-29/pool.xml: stage 1 generation 9; fitness: mean of 1 trials on the plain, trial seeds 6621456098174144015">
    <lrf orientation="66" range="99" threshold="34" />
    <horizontal>
      <mul>
        <cos>
          <div>
            <div>
              <segment_id />
              <pi />
            </div>
            <div>
              <time />
              <segment_id />
            </div>
          </div>
        </cos>
        <sin>
          <cos>
            <time />
          </cos>
        </sin>
      </mul>
    </horizontal>
    <vertical>
      <cos>
        <time />
      </cos>
    </vertical>
  </genome>
  <genome version="2" fitness="44.63616814911656" recorded_fitness="60.41358421963399" label="from /work/main/results/paper/stage1/run-29/pool.xml: stage 1 generation 4; fitness: mean of 1 trials on the plain, trial seeds 6621456098174144015">
    <lrf orientation="109" range="217" threshold="8" />
    <horizontal>
      <div>
        <div>
          <segment_id />
          <pi />
        </div>
        <segment_id />
      </div>
    </horizontal>
    <vertical>
      <sub>
        <sin>
          <sub>
            <mul>
              <const value="0.40654648620382106" />
              <pi />
            </mul>
            <sub>
              <time />
              <segment_id />
            </sub>
          </sub>
        </sin>
        <mul>
          <adf />
          <pi />
        </mul>
      </sub>
    </vertical>
  </genome>
  <genome version="2" fitness="22.752261166162985" recorded_fitness="50.27391110551027" label="from /work/main/results/paper/stage1/run-29/pool.xml: stage 1 generation 3; fitness: mean of 1 trials on the plain, trial seeds 6621456098174144015">
    <lrf orientation="126" range="216" threshold="190" />
    <horizontal>
      <sin>
        <cos>
          <mul>
            <segment_id />
            <time />
          </mul>
        </cos>
      </sin>
    </horizontal>
    <vertical>
      <div>
        <div>
          <cos>
            <pi />
          </cos>
          <div>
            <adf />
            <time />
          </div>
        </div>
        <time />
      </div>
    </vertical>
  </genome>
  <genome version="2" fitness="21.996816458756165" recorded_fitness="44.15811723455026" label="from /work/main/results/paper/stage1/run-29/pool.xml: stage 1 generation 11; fitness: mean of 1 trials on the plain, trial seeds 6621456098174144015">
    <lrf orientation="164" range="69" threshold="173" />
    <horizontal>
      <sub>
        <div>
          <sin>
            <sin>
              <sub>
                <add>
                  <pi />
                  <pi />
                </add>
                <sin>
                  <time />
                </sin>
              </sub>
            </sin>
          </sin>
          <mul>
            <sub>
              <const value="1.7606873292016907" />
              <div>
                <segment_id />
                <sin>
                  <const value="1.3333070152826314" />
                </sin>
              </div>
            </sub>
            <cos>
              <cos>
                <time />
              </cos>
            </cos>
          </mul>
        </div>
        <segment_id />
      </sub>
    </horizontal>
    <vertical>
      <cos>
        <time />
      </cos>
    </vertical>
  </genome>
  <genome version="2" fitness="17.088019271764246" recorded_fitness="48.93121342312008" label="from /work/main/results/paper/stage1/run-29/pool.xml: stage 1 generation 31; fitness: mean of 1 trials on the plain, trial seeds 6621456098174144015">
    <lrf orientation="5" range="124" threshold="165" />
    <horizontal>
      <div>
        <pi />
        <mul>
          <cos>
            <time />
          </cos>
          <add>
            <const value="0.8485102465153838" />
            <sub>
              <div>
                <pi />
                <segment_id />
              </div>
              <segment_id />
            </sub>
          </add>
        </mul>
      </div>
    </horizontal>
    <vertical>
      <sub>
        <cos>
          <mul>
            <mul>
              <add>
                <div>
                  <time />
                  <div>
                    <mul>
                      <cos>
                        <time />
                      </cos>
                      <mul>
                        <div>
                          <time />
                          <add>
                            <sub>
                              <const value="1.8241918735786786" />
                              <const value="0.02819782189450515" />
                            </sub>
                            <div>
                              <segment_id />
                              <adf />
                            </div>
                          </add>
                        </div>
                        <sub>
                          <time />
                          <pi />
                        </sub>
                      </mul>
                    </mul>
                    <cos>
                      <sin>
                        <add>
                          <time />
                          <adf />
                        </add>
                      </sin>
                    </cos>
                  </div>
                </div>
                <div>
                  <adf />
                  <adf />
                </div>
              </add>
              <add>
                <segment_id />
                <pi />
              </add>
            </mul>
            <mul>
              <adf />
              <pi />
            </mul>
          </mul>
        </cos>
        <mul>
          <adf />
          <pi />
        </mul>
      </sub>
    </vertical>
  </genome>
  <genome version="2" fitness="13.194918167690227" recorded_fitness="54.03294542591979" label="from /work/main/results/paper/stage1/run-29/pool.xml: stage 1 generation 8; fitness: mean of 1 trials on the plain, trial seeds 6621456098174144015">
    <lrf orientation="222" range="238" threshold="202" />
    <horizontal>
      <sub>
        <sin>
          <mul>
            <sin>
              <segment_id />
            </sin>
            <sin>
              <sin>
                <time />
              </sin>
            </sin>
          </mul>
        </sin>
        <sin>
          <sin>
            <cos>
              <time />
            </cos>
          </sin>
        </sin>
      </sub>
    </horizontal>
    <vertical>
      <div>
        <sub>
          <add>
            <cos>
              <div>
                <const value="0.5141899814918274" />
                <adf />
              </div>
            </cos>
            <div>
              <add>
                <segment_id />
                <adf />
              </add>
              <div>
                <segment_id />
                <pi />
              </div>
            </div>
          </add>
          <sin>
            <sin>
              <add>
                <const value="0.8140498095912627" />
                <segment_id />
              </add>
            </sin>
          </sin>
        </sub>
        <add>
          <div>
            <div>
              <sub>
                <cos>
                  <sin>
                    <sin>
                      <mul>
                        <adf />
                        <const value="1.1515926314360818" />
                      </mul>
                    </sin>
                  </sin>
                </cos>
                <add>
                  <add>
                    <mul>
                      <sin>
                        <add>
                          <time />
                          <adf />
                        </add>
                      </sin>
                      <sub>
                        <segment_id />
                        <pi />
                      </sub>
                    </mul>
                    <div>
                      <mul>
                        <pi />
                        <adf />
                      </mul>
                      <mul>
                        <time />
                        <time />
                      </mul>
                    </div>
                  </add>
                  <sin>
                    <div>
                      <sin>
                        <pi />
                      </sin>
                      <mul>
                        <const value="1.3304236084840217" />
                        <adf />
                      </mul>
                    </div>
                  </sin>
                </add>
              </sub>
              <mul>
                <segment_id />
                <const value="1.073913374729988" />
              </mul>
            </div>
            <cos>
              <mul>
                <const value="1.3335281194081394" />
                <time />
              </mul>
            </cos>
          </div>
          <div>
            <div>
              <add>
                <segment_id />
                <adf />
              </add>
              <mul>
                <pi />
                <adf />
              </mul>
            </div>
            <cos>
              <div>
                <segment_id />
                <adf />
              </div>
            </cos>
          </div>
        </add>
      </div>
    </vertical>
  </genome>
</genomes>
