<?xml version="1.0" encoding="UTF-8"?>
<hall_of_fame version="1" size="10" aggregate="mean">
  <entry stage="2" rank="0" fitness="120" generation="28" index="3" scene="corridor" terrain="rough" map_seed="2309942283997306254" trial_seeds="3276173598747052703">
    <genome version="2">
      <lrf orientation="68" range="159" threshold="162" />
      <horizontal>
        <add>
          <cos>
            <sub>
              <segment_id />
              <sub>
                <time />
                <const value="1.6154319806467121" />
              </sub>
            </sub>
          </cos>
          <mul>
            <lrf />
            <div>
              <sin>
                <pi />
              </sin>
              <lrf />
            </div>
          </mul>
        </add>
      </horizontal>
      <vertical>
        <mul>
          <time />
          <sin>
            <div>
              <adf />
              <time />
            </div>
          </sin>
        </mul>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="1" fitness="102.42262149101666" generation="24" index="195" scene="corridor" terrain="rough" map_seed="2248548074984837110" trial_seeds="16779693368006937110">
    <genome version="2">
      <lrf orientation="68" range="191" threshold="162" />
      <horizontal>
        <cos>
          <sub>
            <segment_id />
            <sub>
              <time />
              <const value="1.6154319806467121" />
            </sub>
          </sub>
        </cos>
      </horizontal>
      <vertical>
        <mul>
          <time />
          <sin>
            <div>
              <adf />
              <time />
            </div>
          </sin>
        </mul>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="2" fitness="91.25727450325549" generation="21" index="0" scene="corridor" terrain="rough" map_seed="4977481910030435354" trial_seeds="8403181507712480563">
    <genome version="2">
      <lrf orientation="68" range="159" threshold="80" />
      <horizontal>
        <add>
          <cos>
            <sub>
              <segment_id />
              <sub>
                <time />
                <const value="1.6154319806467121" />
              </sub>
            </sub>
          </cos>
          <mul>
            <lrf />
            <sub>
              <div>
                <div>
                  <segment_id />
                  <time />
                </div>
                <mul>
                  <cos>
                    <sub>
                      <sin>
                        <cos>
                          <time />
                        </cos>
                      </sin>
                      <sin>
                        <mul>
                          <mul>
                            <pi />
                            <add>
                              <lrf />
                              <lrf />
                            </add>
                          </mul>
                          <div>
                            <sub>
                              <time />
                              <const value="1.6154319806467121" />
                            </sub>
                            <segment_id />
                          </div>
                        </mul>
                      </sin>
                    </sub>
                  </cos>
                  <mul>
                    <segment_id />
                    <pi />
                  </mul>
                </mul>
              </div>
              <sin>
                <mul>
                  <mul>
                    <pi />
                    <add>
                      <lrf />
                      <lrf />
                    </add>
                  </mul>
                  <sub>
                    <time />
                    <time />
                  </sub>
                </mul>
              </sin>
            </sub>
          </mul>
        </add>
      </horizontal>
      <vertical>
        <mul>
          <time />
          <sin>
            <div>
              <adf />
              <time />
            </div>
          </sin>
        </mul>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="3" fitness="87.2660463950609" generation="21" index="13" scene="corridor" terrain="rough" map_seed="4977481910030435354" trial_seeds="8403181507712480563">
    <genome version="2">
      <lrf orientation="68" range="190" threshold="162" />
      <horizontal>
        <add>
          <cos>
            <sub>
              <segment_id />
              <sub>
                <time />
                <const value="1.6154319806467121" />
              </sub>
            </sub>
          </cos>
          <mul>
            <lrf />
            <sub>
              <sin>
                <const value="0.38103141220984527" />
              </sin>
              <sin>
                <mul>
                  <mul>
                    <pi />
                    <sub>
                      <segment_id />
                      <sub>
                        <time />
                        <const value="1.6154319806467121" />
                      </sub>
                    </sub>
                  </mul>
                  <div>
                    <segment_id />
                    <segment_id />
                  </div>
                </mul>
              </sin>
            </sub>
          </mul>
        </add>
      </horizontal>
      <vertical>
        <add>
          <mul>
            <lrf />
            <div>
              <adf />
              <time />
            </div>
          </mul>
          <add>
            <div>
              <adf />
              <div>
                <pi />
                <pi />
              </div>
            </div>
            <mul>
              <lrf />
              <div>
                <adf />
                <cos>
                  <cos>
                    <pi />
                  </cos>
                </cos>
              </div>
            </mul>
          </add>
        </add>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="4" fitness="84.38685119927781" generation="14" index="81" scene="corridor" terrain="rough" map_seed="7173396920725140390" trial_seeds="16320367025553847873">
    <genome version="2">
      <lrf orientation="68" range="159" threshold="162" />
      <horizontal>
        <add>
          <cos>
            <sub>
              <segment_id />
              <sub>
                <time />
                <const value="1.6154319806467121" />
              </sub>
            </sub>
          </cos>
          <mul>
            <lrf />
            <sub>
              <sin>
                <const value="0.38103141220984527" />
              </sin>
              <lrf />
            </sub>
          </mul>
        </add>
      </horizontal>
      <vertical>
        <add>
          <div>
            <adf />
            <div>
              <pi />
              <pi />
            </div>
          </div>
          <div>
            <adf />
            <time />
          </div>
        </add>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="5" fitness="80.50761269476165" generation="0" index="108" scene="corridor" terrain="smooth" map_seed="1" trial_seeds="755947007574429678">
    <genome version="2">
      <lrf orientation="68" range="190" threshold="107" />
      <horizontal>
        <add>
          <cos>
            <sub>
              <segment_id />
              <sub>
                <time />
                <const value="1.6154319806467121" />
              </sub>
            </sub>
          </cos>
          <mul>
            <lrf />
            <sub>
              <sin>
                <const value="0.38103141220984527" />
              </sin>
              <sin>
                <mul>
                  <time />
                  <div>
                    <segment_id />
                    <segment_id />
                  </div>
                </mul>
              </sin>
            </sub>
          </mul>
        </add>
      </horizontal>
      <vertical>
        <add>
          <div>
            <adf />
            <time />
          </div>
          <mul>
            <lrf />
            <mul>
              <pi />
              <sub>
                <pi />
                <segment_id />
              </sub>
            </mul>
          </mul>
        </add>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="6" fitness="78.80281523014789" generation="14" index="168" scene="corridor" terrain="rough" map_seed="7173396920725140390" trial_seeds="16320367025553847873">
    <genome version="2">
      <lrf orientation="68" range="190" threshold="162" />
      <horizontal>
        <add>
          <cos>
            <sub>
              <segment_id />
              <sub>
                <time />
                <const value="1.6154319806467121" />
              </sub>
            </sub>
          </cos>
          <mul>
            <lrf />
            <sub>
              <sin>
                <cos>
                  <time />
                </cos>
              </sin>
              <sin>
                <mul>
                  <mul>
                    <pi />
                    <add>
                      <lrf />
                      <lrf />
                    </add>
                  </mul>
                  <div>
                    <sub>
                      <time />
                      <const value="1.6154319806467121" />
                    </sub>
                    <segment_id />
                  </div>
                </mul>
              </sin>
            </sub>
          </mul>
        </add>
      </horizontal>
      <vertical>
        <add>
          <div>
            <adf />
            <time />
          </div>
          <sub>
            <lrf />
            <adf />
          </sub>
        </add>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="7" fitness="76.27255469829853" generation="28" index="189" scene="corridor" terrain="rough" map_seed="2309942283997306254" trial_seeds="3276173598747052703">
    <genome version="2">
      <lrf orientation="68" range="190" threshold="80" />
      <horizontal>
        <add>
          <cos>
            <sub>
              <segment_id />
              <sub>
                <time />
                <const value="1.6154319806467121" />
              </sub>
            </sub>
          </cos>
          <cos>
            <sub>
              <segment_id />
              <sub>
                <time />
                <const value="1.6154319806467121" />
              </sub>
            </sub>
          </cos>
        </add>
      </horizontal>
      <vertical>
        <add>
          <mul>
            <lrf />
            <mul>
              <lrf />
              <mul>
                <pi />
                <sub>
                  <pi />
                  <segment_id />
                </sub>
              </mul>
            </mul>
          </mul>
          <mul>
            <lrf />
            <add>
              <cos>
                <cos>
                  <pi />
                </cos>
              </cos>
              <div>
                <adf />
                <time />
              </div>
            </add>
          </mul>
        </add>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="8" fitness="74.82440224693838" generation="25" index="101" scene="corridor" terrain="rough" map_seed="5487596204388940344" trial_seeds="17891347025165652141">
    <genome version="2">
      <lrf orientation="68" range="190" threshold="162" />
      <horizontal>
        <add>
          <cos>
            <sub>
              <segment_id />
              <sub>
                <time />
                <const value="1.6154319806467121" />
              </sub>
            </sub>
          </cos>
          <mul>
            <lrf />
            <sin>
              <mul>
                <mul>
                  <pi />
                  <add>
                    <lrf />
                    <lrf />
                  </add>
                </mul>
                <div>
                  <segment_id />
                  <segment_id />
                </div>
              </mul>
            </sin>
          </mul>
        </add>
      </horizontal>
      <vertical>
        <add>
          <div>
            <adf />
            <div>
              <pi />
              <pi />
            </div>
          </div>
          <add>
            <add>
              <cos>
                <cos>
                  <pi />
                </cos>
              </cos>
              <div>
                <adf />
                <time />
              </div>
            </add>
            <mul>
              <lrf />
              <mul>
                <pi />
                <sub>
                  <pi />
                  <segment_id />
                </sub>
              </mul>
            </mul>
          </add>
        </add>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="9" fitness="72.04105091515865" generation="21" index="45" scene="corridor" terrain="rough" map_seed="4977481910030435354" trial_seeds="8403181507712480563">
    <genome version="2">
      <lrf orientation="68" range="159" threshold="80" />
      <horizontal>
        <add>
          <cos>
            <sub>
              <segment_id />
              <sub>
                <time />
                <const value="1.6154319806467121" />
              </sub>
            </sub>
          </cos>
          <mul>
            <lrf />
            <sub>
              <div>
                <div>
                  <segment_id />
                  <time />
                </div>
                <mul>
                  <cos>
                    <sub>
                      <sin>
                        <cos>
                          <time />
                        </cos>
                      </sin>
                      <sin>
                        <mul>
                          <mul>
                            <pi />
                            <add>
                              <lrf />
                              <lrf />
                            </add>
                          </mul>
                          <div>
                            <sub>
                              <time />
                              <const value="1.6154319806467121" />
                            </sub>
                            <segment_id />
                          </div>
                        </mul>
                      </sin>
                    </sub>
                  </cos>
                  <mul>
                    <segment_id />
                    <pi />
                  </mul>
                </mul>
              </div>
              <sin>
                <mul>
                  <mul>
                    <pi />
                    <add>
                      <lrf />
                      <lrf />
                    </add>
                  </mul>
                  <sub>
                    <time />
                    <time />
                  </sub>
                </mul>
              </sin>
            </sub>
          </mul>
        </add>
      </horizontal>
      <vertical>
        <sub>
          <lrf />
          <div>
            <adf />
            <time />
          </div>
        </sub>
      </vertical>
    </genome>
  </entry>
</hall_of_fame>
