<?xml version="1.0" encoding="UTF-8"?>
<hall_of_fame version="1" size="10" aggregate="mean">
  <entry stage="1" rank="0" fitness="285.8969883225457" generation="26" index="63" scene="plain" terrain="smooth" map_seed="1" trial_seeds="13428122107875502266">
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
      </vertical>
    </genome>
  </entry>
  <entry stage="1" rank="1" fitness="277.50214782396466" generation="31" index="46" scene="plain" terrain="smooth" map_seed="1" trial_seeds="15481349890824865899">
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
  </entry>
  <entry stage="1" rank="2" fitness="261.9254761365603" generation="30" index="81" scene="plain" terrain="smooth" map_seed="1" trial_seeds="8105610370940891227">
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
  <entry stage="1" rank="3" fitness="226.87830148823073" generation="33" index="199" scene="plain" terrain="smooth" map_seed="1" trial_seeds="9962155067443461523">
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
        <sub>
          <sub>
            <cos>
              <add>
                <sin>
                  <add>
                    <segment_id />
                    <const value="0.7212968503968635" />
                  </add>
                </sin>
                <const value="0.7212968503968635" />
              </add>
            </cos>
            <sub>
              <mul>
                <time />
                <sub>
                  <mul>
                    <div>
                      <const value="1.6256104344129014" />
                      <sin>
                        <segment_id />
                      </sin>
                    </div>
                    <add>
                      <segment_id />
                      <const value="0.7212968503968635" />
                    </add>
                  </mul>
                  <add>
                    <add>
                      <add>
                        <mul>
                          <sub>
                            <pi />
                            <adf />
                          </sub>
                          <segment_id />
                        </mul>
                        <div>
                          <adf />
                          <pi />
                        </div>
                      </add>
                      <div>
                        <adf />
                        <div>
                          <adf />
                          <pi />
                        </div>
                      </div>
                    </add>
                    <sin>
                      <sub>
                        <segment_id />
                        <time />
                      </sub>
                    </sin>
                  </add>
                </sub>
              </mul>
              <cos>
                <segment_id />
              </cos>
            </sub>
          </sub>
          <add>
            <div>
              <segment_id />
              <segment_id />
            </div>
            <sin>
              <adf />
            </sin>
          </add>
        </sub>
      </vertical>
    </genome>
  </entry>
  <entry stage="1" rank="4" fitness="212.7291986214712" generation="37" index="74" scene="plain" terrain="smooth" map_seed="1" trial_seeds="6505337228613403887">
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
  <entry stage="1" rank="5" fitness="191.89446126298745" generation="31" index="190" scene="plain" terrain="smooth" map_seed="1" trial_seeds="15481349890824865899">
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
            <time />
          </add>
        </mul>
      </horizontal>
      <vertical>
        <add>
          <add>
            <add>
              <sin>
                <segment_id />
              </sin>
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
                  <add>
                    <mul>
                      <adf />
                      <segment_id />
                    </mul>
                    <div>
                      <const value="1.6326851388985677" />
                      <pi />
                    </div>
                  </add>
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
  <entry stage="1" rank="6" fitness="191.66085140319694" generation="27" index="125" scene="plain" terrain="smooth" map_seed="1" trial_seeds="4896404949465148839">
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
        <sub>
          <sub>
            <sin>
              <cos>
                <add>
                  <segment_id />
                  <const value="0.7212968503968635" />
                </add>
              </cos>
            </sin>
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
                <div>
                  <adf />
                  <pi />
                </div>
              </add>
              <sin>
                <sub>
                  <segment_id />
                  <time />
                </sub>
              </sin>
            </add>
          </sub>
          <add>
            <div>
              <adf />
              <pi />
            </div>
            <div>
              <adf />
              <pi />
            </div>
          </add>
        </sub>
      </vertical>
    </genome>
  </entry>
  <entry stage="1" rank="7" fitness="188.98601121532286" generation="32" index="61" scene="plain" terrain="smooth" map_seed="1" trial_seeds="10084468169578426568">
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
  <entry stage="1" rank="8" fitness="183.9064810700582" generation="20" index="0" scene="plain" terrain="smooth" map_seed="1" trial_seeds="9230256660587762019">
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
  <entry stage="1" rank="9" fitness="182.21596309648257" generation="33" index="12" scene="plain" terrain="smooth" map_seed="1" trial_seeds="9962155067443461523">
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
  </entry>
</hall_of_fame>
