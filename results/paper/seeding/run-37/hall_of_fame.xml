<?xml version="1.0" encoding="UTF-8"?>
<hall_of_fame version="1" size="10" aggregate="mean">
  <entry stage="2" rank="0" fitness="120" generation="0" index="5" scene="corridor" terrain="smooth" map_seed="1" trial_seeds="10499149401029978072">
    <genome version="2">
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
  </entry>
  <entry stage="2" rank="1" fitness="72.59342957045281" generation="0" index="3" scene="corridor" terrain="smooth" map_seed="1" trial_seeds="10499149401029978072">
    <genome version="2">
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
  </entry>
  <entry stage="2" rank="2" fitness="46.172171870783245" generation="0" index="2" scene="corridor" terrain="smooth" map_seed="1" trial_seeds="10499149401029978072">
    <genome version="2">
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
  </entry>
  <entry stage="2" rank="3" fitness="42.03842221297076" generation="0" index="4" scene="corridor" terrain="smooth" map_seed="1" trial_seeds="10499149401029978072">
    <genome version="2">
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
  </entry>
  <entry stage="2" rank="4" fitness="27.057453063452776" generation="0" index="31" scene="corridor" terrain="smooth" map_seed="1" trial_seeds="10499149401029978072">
    <genome version="2">
      <lrf orientation="32" range="125" threshold="31" />
      <horizontal>
        <div>
          <add>
            <pi />
            <time />
          </add>
          <mul>
            <const value="0.9510878122855511" />
            <time />
          </mul>
        </div>
      </horizontal>
      <vertical>
        <div>
          <cos>
            <time />
          </cos>
          <div>
            <lrf />
            <segment_id />
          </div>
        </div>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="5" fitness="26.31951498555486" generation="0" index="71" scene="corridor" terrain="smooth" map_seed="1" trial_seeds="10499149401029978072">
    <genome version="2">
      <lrf orientation="246" range="59" threshold="149" />
      <horizontal>
        <cos>
          <sin>
            <segment_id />
          </sin>
        </cos>
      </horizontal>
      <vertical>
        <sin>
          <sub>
            <time />
            <segment_id />
          </sub>
        </sin>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="6" fitness="23.977370603021328" generation="0" index="24" scene="corridor" terrain="smooth" map_seed="1" trial_seeds="10499149401029978072">
    <genome version="2">
      <lrf orientation="254" range="81" threshold="123" />
      <horizontal>
        <sin>
          <add>
            <sin>
              <cos>
                <add>
                  <pi />
                  <segment_id />
                </add>
              </cos>
            </sin>
            <div>
              <div>
                <sin>
                  <segment_id />
                </sin>
                <mul>
                  <lrf />
                  <segment_id />
                </mul>
              </div>
              <div>
                <sin>
                  <segment_id />
                </sin>
                <cos>
                  <time />
                </cos>
              </div>
            </div>
          </add>
        </sin>
      </horizontal>
      <vertical>
        <sin>
          <sin>
            <div>
              <div>
                <sin>
                  <adf />
                </sin>
                <sub>
                  <pi />
                  <pi />
                </sub>
              </div>
              <div>
                <sin>
                  <const value="1.2583966879233794" />
                </sin>
                <sin>
                  <time />
                </sin>
              </div>
            </div>
          </sin>
        </sin>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="7" fitness="21.349557773463353" generation="0" index="12" scene="corridor" terrain="smooth" map_seed="1" trial_seeds="10499149401029978072">
    <genome version="2">
      <lrf orientation="14" range="248" threshold="158" />
      <horizontal>
        <sub>
          <cos>
            <mul>
              <segment_id />
              <lrf />
            </mul>
          </cos>
          <div>
            <div>
              <const value="1.4115629321700915" />
              <time />
            </div>
            <sub>
              <pi />
              <const value="1.9690830212784938" />
            </sub>
          </div>
        </sub>
      </horizontal>
      <vertical>
        <div>
          <sin>
            <div>
              <adf />
              <const value="0.17003842731856844" />
            </div>
          </sin>
          <sub>
            <cos>
              <const value="0.0989469405329062" />
            </cos>
            <cos>
              <lrf />
            </cos>
          </sub>
        </div>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="8" fitness="17.982421146202892" generation="0" index="88" scene="corridor" terrain="smooth" map_seed="1" trial_seeds="10499149401029978072">
    <genome version="2">
      <lrf orientation="190" range="202" threshold="177" />
      <horizontal>
        <div>
          <pi />
          <lrf />
        </div>
      </horizontal>
      <vertical>
        <sin>
          <time />
        </sin>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="9" fitness="16.68689413830459" generation="0" index="183" scene="corridor" terrain="smooth" map_seed="1" trial_seeds="10499149401029978072">
    <genome version="2">
      <lrf orientation="11" range="216" threshold="183" />
      <horizontal>
        <mul>
          <add>
            <cos>
              <div>
                <const value="1.2271664697271962" />
                <pi />
              </div>
            </cos>
            <add>
              <sub>
                <time />
                <lrf />
              </sub>
              <div>
                <lrf />
                <time />
              </div>
            </add>
          </add>
          <sub>
            <mul>
              <div>
                <segment_id />
                <const value="1.4170131336223883" />
              </div>
              <div>
                <lrf />
                <const value="1.653722103754218" />
              </div>
            </mul>
            <div>
              <sin>
                <lrf />
              </sin>
              <sub>
                <pi />
                <segment_id />
              </sub>
            </div>
          </sub>
        </mul>
      </horizontal>
      <vertical>
        <sin>
          <sin>
            <sub>
              <cos>
                <const value="1.3602516043947053" />
              </cos>
              <sub>
                <time />
                <const value="0.9638645607041805" />
              </sub>
            </sub>
          </sin>
        </sin>
      </vertical>
    </genome>
  </entry>
</hall_of_fame>
