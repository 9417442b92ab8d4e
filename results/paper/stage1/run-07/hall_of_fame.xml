<?xml version="1.0" encoding="UTF-8"?>
<hall_of_fame version="1" size="10" aggregate="mean">
  <entry stage="1" rank="0" fitness="326.97063843583805" generation="32" index="9" scene="plain" terrain="smooth" map_seed="1" trial_seeds="1821259420018304342">
    <genome version="2">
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
                  <cos>
                    <pi />
                  </cos>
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
              <cos>
                <const value="1.738638923662041" />
              </cos>
              <mul>
                <time />
                <adf />
              </mul>
            </div>
            <pi />
          </div>
          <sin>
            <adf />
          </sin>
        </sub>
      </vertical>
    </genome>
  </entry>
  <entry stage="1" rank="1" fitness="212.3197682600961" generation="36" index="177" scene="plain" terrain="smooth" map_seed="1" trial_seeds="3819427448313478418">
    <genome version="2">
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
  </entry>
  <entry stage="1" rank="2" fitness="210.8265079898445" generation="24" index="21" scene="plain" terrain="smooth" map_seed="1" trial_seeds="13428247246242108152">
    <genome version="2">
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
  </entry>
  <entry stage="1" rank="3" fitness="209.07652617018158" generation="34" index="148" scene="plain" terrain="smooth" map_seed="1" trial_seeds="6383948540683488414">
    <genome version="2">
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
  </entry>
  <entry stage="1" rank="4" fitness="198.1972355533055" generation="35" index="82" scene="plain" terrain="smooth" map_seed="1" trial_seeds="8969649982042381737">
    <genome version="2">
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
  </entry>
  <entry stage="1" rank="5" fitness="175.94880346358116" generation="30" index="192" scene="plain" terrain="smooth" map_seed="1" trial_seeds="10183883954060016803">
    <genome version="2">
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
                    <cos>
                      <time />
                    </cos>
                    <sin>
                      <sin>
                        <div>
                          <segment_id />
                          <const value="0.37637454951292915" />
                        </div>
                      </sin>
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
  </entry>
  <entry stage="1" rank="6" fitness="162.05789880029783" generation="36" index="90" scene="plain" terrain="smooth" map_seed="1" trial_seeds="3819427448313478418">
    <genome version="2">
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
  </entry>
  <entry stage="1" rank="7" fitness="158.24758724950328" generation="32" index="1" scene="plain" terrain="smooth" map_seed="1" trial_seeds="1821259420018304342">
    <genome version="2">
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
                      <cos>
                        <const value="0.4977731697663914" />
                      </cos>
                    </sub>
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
  </entry>
  <entry stage="1" rank="8" fitness="155.30507505663297" generation="37" index="48" scene="plain" terrain="smooth" map_seed="1" trial_seeds="7935015066711921962">
    <genome version="2">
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
  </entry>
  <entry stage="1" rank="9" fitness="143.82156465824755" generation="30" index="0" scene="plain" terrain="smooth" map_seed="1" trial_seeds="10183883954060016803">
    <genome version="2">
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
                  <cos>
                    <pi />
                  </cos>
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
  </entry>
</hall_of_fame>
