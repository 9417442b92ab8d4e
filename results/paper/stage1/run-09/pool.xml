<?xml version="1.0" encoding="UTF-8"?>
<genomes version="2">
  <genome version="2" fitness="280.9916269070227" recorded_fitness="168.6949470549817" label="stage 1 generation 28; fitness: mean of 1 trials on the plain, trial seeds 7852891390102318003">
    <lrf orientation="123" range="44" threshold="248" />
    <horizontal>
      <mul>
        <add>
          <add>
            <add>
              <time />
              <add>
                <pi />
                <time />
              </add>
            </add>
            <add>
              <sub>
                <time />
                <pi />
              </sub>
              <segment_id />
            </add>
          </add>
          <div>
            <add>
              <segment_id />
              <time />
            </add>
            <add>
              <pi />
              <time />
            </add>
          </div>
        </add>
        <sub>
          <div>
            <pi />
            <mul>
              <pi />
              <time />
            </mul>
          </div>
          <cos>
            <add>
              <segment_id />
              <time />
            </add>
          </cos>
        </sub>
      </mul>
    </horizontal>
    <vertical>
      <add>
        <sub>
          <sub>
            <mul>
              <const value="1.381080503489661" />
              <segment_id />
            </mul>
            <mul>
              <pi />
              <pi />
            </mul>
          </sub>
          <add>
            <sin>
              <const value="1.9214779572197362" />
            </sin>
            <adf />
          </add>
        </sub>
        <div>
          <const value="0.41301224198186515" />
          <segment_id />
        </div>
      </add>
    </vertical>
  </genome>
  <genome version="2" fitness="172.04963772009512" recorded_fitness="317.651540847209" label="stage 1 generation 26; fitness: mean of 1 trials on the plain, trial seeds 7852891390102318003">
    <lrf orientation="123" range="44" threshold="248" />
    <horizontal>
      <mul>
        <add>
          <add>
            <add>
              <time />
              <add>
                <pi />
                <time />
              </add>
            </add>
            <add>
              <sub>
                <time />
                <pi />
              </sub>
              <segment_id />
            </add>
          </add>
          <div>
            <cos>
              <pi />
            </cos>
            <add>
              <pi />
              <time />
            </add>
          </div>
        </add>
        <sub>
          <div>
            <pi />
            <mul>
              <pi />
              <time />
            </mul>
          </div>
          <cos>
            <add>
              <segment_id />
              <time />
            </add>
          </cos>
        </sub>
      </mul>
    </horizontal>
    <vertical>
      <sub>
        <mul>
          <const value="1.140512820091212" />
          <cos>
            <div>
              <time />
              <pi />
            </div>
          </cos>
        </mul>
        <add>
          <segment_id />
          <mul>
            <segment_id />
            <adf />
          </mul>
        </add>
      </sub>
    </vertical>
  </genome>
  <genome version="2" fitness="141.0891740360603" recorded_fitness="190.38238871236706" label="stage 1 generation 27; fitness: mean of 1 trials on the plain, trial seeds 7852891390102318003">
    <lrf orientation="123" range="44" threshold="248" />
    <horizontal>
      <mul>
        <add>
          <add>
            <add>
              <time />
              <div>
                <segment_id />
                <segment_id />
              </div>
            </add>
            <add>
              <sub>
                <time />
                <pi />
              </sub>
              <segment_id />
            </add>
          </add>
          <div>
            <cos>
              <pi />
            </cos>
            <add>
              <pi />
              <time />
            </add>
          </div>
        </add>
        <sub>
          <div>
            <pi />
            <mul>
              <pi />
              <time />
            </mul>
          </div>
          <cos>
            <add>
              <segment_id />
              <time />
            </add>
          </cos>
        </sub>
      </mul>
    </horizontal>
    <vertical>
      <add>
        <sub>
          <sub>
            <mul>
              <const value="1.381080503489661" />
              <segment_id />
            </mul>
            <mul>
              <pi />
              <pi />
            </mul>
          </sub>
          <add>
            <sin>
              <const value="1.9214779572197362" />
            </sin>
            <adf />
          </add>
        </sub>
        <add>
          <segment_id />
          <add>
            <segment_id />
            <cos>
              <div>
                <cos>
                  <div>
                    <const value="0.41301224198186515" />
                    <segment_id />
                  </div>
                </cos>
                <segment_id />
              </div>
            </cos>
          </add>
        </add>
      </add>
    </vertical>
  </genome>
  <genome version="2" fitness="118.6812956067492" recorded_fitness="264.02245748709373" label="stage 1 generation 28; fitness: mean of 1 trials on the plain, trial seeds 7852891390102318003">
    <lrf orientation="123" range="44" threshold="248" />
    <horizontal>
      <mul>
        <add>
          <add>
            <add>
              <time />
              <sin>
                <mul>
                  <pi />
                  <add>
                    <cos>
                      <sub>
                        <div>
                          <pi />
                          <div>
                            <sin>
                              <cos>
                                <time />
                              </cos>
                            </sin>
                            <add>
                              <const value="1.1157194769599839" />
                              <segment_id />
                            </add>
                          </div>
                        </div>
                        <cos>
                          <pi />
                        </cos>
                      </sub>
                    </cos>
                    <add>
                      <div>
                        <segment_id />
                        <segment_id />
                      </div>
                      <mul>
                        <cos>
                          <add>
                            <segment_id />
                            <time />
                          </add>
                        </cos>
                        <time />
                      </mul>
                    </add>
                  </add>
                </mul>
              </sin>
            </add>
            <add>
              <sub>
                <time />
                <pi />
              </sub>
              <segment_id />
            </add>
          </add>
          <div>
            <cos>
              <pi />
            </cos>
            <add>
              <pi />
              <time />
            </add>
          </div>
        </add>
        <sub>
          <div>
            <pi />
            <mul>
              <pi />
              <time />
            </mul>
          </div>
          <cos>
            <add>
              <segment_id />
              <time />
            </add>
          </cos>
        </sub>
      </mul>
    </horizontal>
    <vertical>
      <sub>
        <mul>
          <const value="1.140512820091212" />
          <cos>
            <div>
              <time />
              <pi />
            </div>
          </cos>
        </mul>
        <add>
          <segment_id />
          <mul>
            <segment_id />
            <adf />
          </mul>
        </add>
      </sub>
    </vertical>
  </genome>
  <genome version="2" fitness="0" recorded_fitness="281.0259904975559" label="stage 1 generation 13; fitness: mean of 1 trials on the plain, trial seeds 7852891390102318003">
    <lrf orientation="123" range="44" threshold="248" />
    <horizontal>
      <mul>
        <add>
          <add>
            <add>
              <time />
              <add>
                <const value="1.2945939166713716" />
                <cos>
                  <time />
                </cos>
              </add>
            </add>
            <sub>
              <sin>
                <time />
              </sin>
              <cos>
                <div>
                  <const value="0.8411007903657961" />
                  <const value="0.3566657228727421" />
                </div>
              </cos>
            </sub>
          </add>
          <div>
            <cos>
              <pi />
            </cos>
            <add>
              <pi />
              <time />
            </add>
          </div>
        </add>
        <sub>
          <div>
            <pi />
            <mul>
              <pi />
              <time />
            </mul>
          </div>
          <cos>
            <add>
              <segment_id />
              <time />
            </add>
          </cos>
        </sub>
      </mul>
    </horizontal>
    <vertical>
      <adf />
    </vertical>
  </genome>
  <genome version="2" fitness="0" recorded_fitness="229.74609146565203" label="stage 1 generation 19; fitness: mean of 1 trials on the plain, trial seeds 7852891390102318003">
    <lrf orientation="187" range="108" threshold="137" />
    <horizontal>
      <div>
        <mul>
          <pi />
          <time />
        </mul>
        <cos>
          <add>
            <segment_id />
            <time />
          </add>
        </cos>
      </div>
    </horizontal>
    <vertical>
      <sub>
        <sub>
          <sin>
            <const value="1.140512820091212" />
          </sin>
          <add>
            <segment_id />
            <adf />
          </add>
        </sub>
        <add>
          <segment_id />
          <segment_id />
        </add>
      </sub>
    </vertical>
  </genome>
</genomes>
