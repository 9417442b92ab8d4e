<?xml version="1.0" encoding="UTF-8"?>
<hall_of_fame version="1" size="10" aggregate="mean">
  <entry stage="2" rank="0" fitness="75.34313229641525" generation="8" index="36" scene="corridor" terrain="smooth" map_seed="1" trial_seeds="4316964361558183037">
    <genome version="2">
      <lrf orientation="75" range="250" threshold="172" />
      <horizontal>
        <sin>
          <add>
            <add>
              <add>
                <sub>
                  <segment_id />
                  <lrf />
                </sub>
                <add>
                  <pi />
                  <time />
                </add>
              </add>
              <add>
                <add>
                  <time />
                  <segment_id />
                </add>
                <sub>
                  <const value="0.17344067083281178" />
                  <segment_id />
                </sub>
              </add>
            </add>
            <add>
              <mul>
                <lrf />
                <lrf />
              </mul>
              <sin>
                <mul>
                  <const value="1.9720282309151966" />
                  <pi />
                </mul>
              </sin>
            </add>
          </add>
        </sin>
      </horizontal>
      <vertical>
        <mul>
          <mul>
            <mul>
              <sub>
                <add>
                  <const value="0.06978940603652695" />
                  <segment_id />
                </add>
                <div>
                  <segment_id />
                  <adf />
                </div>
              </sub>
              <add>
                <add>
                  <lrf />
                  <time />
                </add>
                <sin>
                  <const value="0.055084004416045884" />
                </sin>
              </add>
            </mul>
            <sin>
              <mul>
                <sub>
                  <segment_id />
                  <const value="1.542459579132176" />
                </sub>
                <div>
                  <segment_id />
                  <pi />
                </div>
              </mul>
            </sin>
          </mul>
          <sub>
            <add>
              <cos>
                <mul>
                  <segment_id />
                  <pi />
                </mul>
              </cos>
              <sub>
                <sub>
                  <segment_id />
                  <time />
                </sub>
                <sub>
                  <lrf />
                  <adf />
                </sub>
              </sub>
            </add>
            <sub>
              <add>
                <adf />
                <const value="1.0083237331691002" />
              </add>
              <mul>
                <pi />
                <segment_id />
              </mul>
            </sub>
          </sub>
        </mul>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="1" fitness="75.33791912255334" generation="39" index="46" scene="corridor" terrain="rough" map_seed="7212457419471701747" trial_seeds="8187875402708776613">
    <genome version="2">
      <lrf orientation="75" range="120" threshold="172" />
      <horizontal>
        <sin>
          <add>
            <add>
              <add>
                <sub>
                  <segment_id />
                  <lrf />
                </sub>
                <add>
                  <pi />
                  <time />
                </add>
              </add>
              <add>
                <add>
                  <time />
                  <segment_id />
                </add>
                <sub>
                  <const value="0.17344067083281178" />
                  <segment_id />
                </sub>
              </add>
            </add>
            <add>
              <mul>
                <lrf />
                <lrf />
              </mul>
              <sin>
                <mul>
                  <const value="1.9720282309151966" />
                  <pi />
                </mul>
              </sin>
            </add>
          </add>
        </sin>
      </horizontal>
      <vertical>
        <mul>
          <segment_id />
          <sub>
            <lrf />
            <adf />
          </sub>
        </mul>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="2" fitness="53.500069661585606" generation="39" index="8" scene="corridor" terrain="rough" map_seed="7212457419471701747" trial_seeds="8187875402708776613">
    <genome version="2">
      <lrf orientation="75" range="120" threshold="172" />
      <horizontal>
        <sin>
          <add>
            <add>
              <add>
                <sub>
                  <segment_id />
                  <lrf />
                </sub>
                <add>
                  <pi />
                  <time />
                </add>
              </add>
              <mul>
                <lrf />
                <lrf />
              </mul>
            </add>
            <time />
          </add>
        </sin>
      </horizontal>
      <vertical>
        <mul>
          <mul>
            <sin>
              <mul>
                <sub>
                  <sub>
                    <add>
                      <const value="0.06978940603652695" />
                      <segment_id />
                    </add>
                    <mul>
                      <pi />
                      <segment_id />
                    </mul>
                  </sub>
                  <const value="1.542459579132176" />
                </sub>
                <add>
                  <const value="0.06978940603652695" />
                  <segment_id />
                </add>
              </mul>
            </sin>
            <sin>
              <mul>
                <sub>
                  <segment_id />
                  <const value="1.542459579132176" />
                </sub>
                <segment_id />
              </mul>
            </sin>
          </mul>
          <sub>
            <lrf />
            <adf />
          </sub>
        </mul>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="3" fitness="52.84384031344531" generation="38" index="0" scene="corridor" terrain="rough" map_seed="7664744104629405632" trial_seeds="473177905228205459">
    <genome version="2">
      <lrf orientation="75" range="120" threshold="172" />
      <horizontal>
        <sin>
          <add>
            <add>
              <add>
                <sub>
                  <segment_id />
                  <lrf />
                </sub>
                <add>
                  <pi />
                  <time />
                </add>
              </add>
              <add>
                <add>
                  <time />
                  <segment_id />
                </add>
                <sub>
                  <const value="0.17344067083281178" />
                  <segment_id />
                </sub>
              </add>
            </add>
            <add>
              <mul>
                <lrf />
                <lrf />
              </mul>
              <sin>
                <mul>
                  <const value="1.9720282309151966" />
                  <pi />
                </mul>
              </sin>
            </add>
          </add>
        </sin>
      </horizontal>
      <vertical>
        <mul>
          <mul>
            <mul>
              <sub>
                <add>
                  <const value="0.06978940603652695" />
                  <sin>
                    <mul>
                      <sub>
                        <sub>
                          <add>
                            <const value="0.06978940603652695" />
                            <segment_id />
                          </add>
                          <mul>
                            <pi />
                            <segment_id />
                          </mul>
                        </sub>
                        <const value="1.542459579132176" />
                      </sub>
                      <add>
                        <const value="0.06978940603652695" />
                        <segment_id />
                      </add>
                    </mul>
                  </sin>
                </add>
                <div>
                  <segment_id />
                  <adf />
                </div>
              </sub>
              <add>
                <add>
                  <lrf />
                  <time />
                </add>
                <sin>
                  <const value="0.055084004416045884" />
                </sin>
              </add>
            </mul>
            <sin>
              <mul>
                <sub>
                  <segment_id />
                  <const value="1.542459579132176" />
                </sub>
                <div>
                  <sub>
                    <add>
                      <const value="0.06978940603652695" />
                      <segment_id />
                    </add>
                    <mul>
                      <pi />
                      <segment_id />
                    </mul>
                  </sub>
                  <pi />
                </div>
              </mul>
            </sin>
          </mul>
          <sub>
            <lrf />
            <adf />
          </sub>
        </mul>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="4" fitness="50.148213611069515" generation="39" index="24" scene="corridor" terrain="rough" map_seed="7212457419471701747" trial_seeds="8187875402708776613">
    <genome version="2">
      <lrf orientation="75" range="120" threshold="172" />
      <horizontal>
        <sin>
          <add>
            <add>
              <add>
                <sub>
                  <segment_id />
                  <lrf />
                </sub>
                <add>
                  <pi />
                  <time />
                </add>
              </add>
              <add>
                <add>
                  <time />
                  <segment_id />
                </add>
                <sub>
                  <const value="0.17344067083281178" />
                  <segment_id />
                </sub>
              </add>
            </add>
            <add>
              <mul>
                <lrf />
                <lrf />
              </mul>
              <sin>
                <add>
                  <mul>
                    <lrf />
                    <lrf />
                  </mul>
                  <sin>
                    <mul>
                      <const value="1.9720282309151966" />
                      <pi />
                    </mul>
                  </sin>
                </add>
              </sin>
            </add>
          </add>
        </sin>
      </horizontal>
      <vertical>
        <mul>
          <mul>
            <mul>
              <sub>
                <add>
                  <const value="0.06978940603652695" />
                  <sin>
                    <mul>
                      <sub>
                        <sub>
                          <add>
                            <const value="0.06978940603652695" />
                            <segment_id />
                          </add>
                          <mul>
                            <pi />
                            <segment_id />
                          </mul>
                        </sub>
                        <const value="1.542459579132176" />
                      </sub>
                      <add>
                        <const value="0.06978940603652695" />
                        <segment_id />
                      </add>
                    </mul>
                  </sin>
                </add>
                <div>
                  <segment_id />
                  <adf />
                </div>
              </sub>
              <add>
                <add>
                  <lrf />
                  <time />
                </add>
                <sin>
                  <const value="0.055084004416045884" />
                </sin>
              </add>
            </mul>
            <sin>
              <mul>
                <sub>
                  <segment_id />
                  <const value="1.542459579132176" />
                </sub>
                <div>
                  <sub>
                    <add>
                      <const value="0.06978940603652695" />
                      <segment_id />
                    </add>
                    <mul>
                      <pi />
                      <segment_id />
                    </mul>
                  </sub>
                  <pi />
                </div>
              </mul>
            </sin>
          </mul>
          <sub>
            <lrf />
            <adf />
          </sub>
        </mul>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="5" fitness="49.34093464963603" generation="11" index="0" scene="corridor" terrain="rough" map_seed="431769507723554001" trial_seeds="6660871016976109195">
    <genome version="2">
      <lrf orientation="75" range="120" threshold="172" />
      <horizontal>
        <sin>
          <add>
            <add>
              <add>
                <sub>
                  <segment_id />
                  <lrf />
                </sub>
                <add>
                  <pi />
                  <time />
                </add>
              </add>
              <add>
                <add>
                  <time />
                  <segment_id />
                </add>
                <sub>
                  <const value="0.17344067083281178" />
                  <segment_id />
                </sub>
              </add>
            </add>
            <add>
              <mul>
                <lrf />
                <lrf />
              </mul>
              <sin>
                <mul>
                  <const value="1.9720282309151966" />
                  <pi />
                </mul>
              </sin>
            </add>
          </add>
        </sin>
      </horizontal>
      <vertical>
        <mul>
          <mul>
            <mul>
              <sub>
                <add>
                  <const value="0.06978940603652695" />
                  <segment_id />
                </add>
                <div>
                  <segment_id />
                  <adf />
                </div>
              </sub>
              <add>
                <add>
                  <lrf />
                  <time />
                </add>
                <sin>
                  <const value="0.055084004416045884" />
                </sin>
              </add>
            </mul>
            <sin>
              <mul>
                <sub>
                  <segment_id />
                  <const value="1.542459579132176" />
                </sub>
                <div>
                  <segment_id />
                  <pi />
                </div>
              </mul>
            </sin>
          </mul>
          <sub>
            <add>
              <cos>
                <mul>
                  <segment_id />
                  <pi />
                </mul>
              </cos>
              <sub>
                <sub>
                  <segment_id />
                  <time />
                </sub>
                <sub>
                  <lrf />
                  <adf />
                </sub>
              </sub>
            </add>
            <sub>
              <add>
                <adf />
                <const value="1.0083237331691002" />
              </add>
              <mul>
                <pi />
                <segment_id />
              </mul>
            </sub>
          </sub>
        </mul>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="6" fitness="49.009448747346255" generation="36" index="37" scene="corridor" terrain="rough" map_seed="3167938912228490932" trial_seeds="16539751804739953103">
    <genome version="2">
      <lrf orientation="75" range="120" threshold="172" />
      <horizontal>
        <sin>
          <add>
            <add>
              <add>
                <sub>
                  <segment_id />
                  <lrf />
                </sub>
                <add>
                  <pi />
                  <time />
                </add>
              </add>
              <add>
                <add>
                  <time />
                  <segment_id />
                </add>
                <sub>
                  <const value="0.17344067083281178" />
                  <segment_id />
                </sub>
              </add>
            </add>
            <add>
              <mul>
                <lrf />
                <lrf />
              </mul>
              <sin>
                <mul>
                  <const value="1.9720282309151966" />
                  <pi />
                </mul>
              </sin>
            </add>
          </add>
        </sin>
      </horizontal>
      <vertical>
        <mul>
          <mul>
            <mul>
              <sub>
                <add>
                  <const value="0.06978940603652695" />
                  <sin>
                    <mul>
                      <sub>
                        <sub>
                          <add>
                            <const value="0.06978940603652695" />
                            <segment_id />
                          </add>
                          <mul>
                            <pi />
                            <segment_id />
                          </mul>
                        </sub>
                        <const value="1.542459579132176" />
                      </sub>
                      <add>
                        <sub>
                          <lrf />
                          <adf />
                        </sub>
                        <segment_id />
                      </add>
                    </mul>
                  </sin>
                </add>
                <div>
                  <segment_id />
                  <adf />
                </div>
              </sub>
              <add>
                <add>
                  <lrf />
                  <time />
                </add>
                <sin>
                  <const value="0.055084004416045884" />
                </sin>
              </add>
            </mul>
            <sin>
              <mul>
                <sub>
                  <segment_id />
                  <const value="1.542459579132176" />
                </sub>
                <div>
                  <sub>
                    <add>
                      <const value="0.06978940603652695" />
                      <segment_id />
                    </add>
                    <mul>
                      <pi />
                      <segment_id />
                    </mul>
                  </sub>
                  <pi />
                </div>
              </mul>
            </sin>
          </mul>
          <sub>
            <lrf />
            <adf />
          </sub>
        </mul>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="7" fitness="47.91023833474088" generation="38" index="41" scene="corridor" terrain="rough" map_seed="7664744104629405632" trial_seeds="473177905228205459">
    <genome version="2">
      <lrf orientation="75" range="120" threshold="172" />
      <horizontal>
        <sin>
          <add>
            <add>
              <add>
                <sub>
                  <segment_id />
                  <lrf />
                </sub>
                <add>
                  <pi />
                  <time />
                </add>
              </add>
              <add>
                <add>
                  <time />
                  <segment_id />
                </add>
                <sub>
                  <const value="0.17344067083281178" />
                  <segment_id />
                </sub>
              </add>
            </add>
            <add>
              <mul>
                <lrf />
                <lrf />
              </mul>
              <sin>
                <mul>
                  <const value="1.9720282309151966" />
                  <pi />
                </mul>
              </sin>
            </add>
          </add>
        </sin>
      </horizontal>
      <vertical>
        <mul>
          <mul>
            <mul>
              <sub>
                <add>
                  <const value="0.06978940603652695" />
                  <sin>
                    <mul>
                      <sub>
                        <sub>
                          <mul>
                            <mul>
                              <sub>
                                <add>
                                  <const value="0.06978940603652695" />
                                  <sub>
                                    <sub>
                                      <add>
                                        <const value="0.06978940603652695" />
                                        <segment_id />
                                      </add>
                                      <mul>
                                        <pi />
                                        <segment_id />
                                      </mul>
                                    </sub>
                                    <const value="1.542459579132176" />
                                  </sub>
                                </add>
                                <div>
                                  <segment_id />
                                  <adf />
                                </div>
                              </sub>
                              <add>
                                <add>
                                  <lrf />
                                  <time />
                                </add>
                                <sin>
                                  <const value="0.055084004416045884" />
                                </sin>
                              </add>
                            </mul>
                            <sin>
                              <mul>
                                <sub>
                                  <segment_id />
                                  <const value="1.542459579132176" />
                                </sub>
                                <div>
                                  <sub>
                                    <add>
                                      <const value="0.06978940603652695" />
                                      <segment_id />
                                    </add>
                                    <mul>
                                      <pi />
                                      <segment_id />
                                    </mul>
                                  </sub>
                                  <pi />
                                </div>
                              </mul>
                            </sin>
                          </mul>
                          <mul>
                            <pi />
                            <segment_id />
                          </mul>
                        </sub>
                        <const value="1.542459579132176" />
                      </sub>
                      <add>
                        <sub>
                          <lrf />
                          <adf />
                        </sub>
                        <segment_id />
                      </add>
                    </mul>
                  </sin>
                </add>
                <div>
                  <segment_id />
                  <adf />
                </div>
              </sub>
              <add>
                <add>
                  <lrf />
                  <time />
                </add>
                <sin>
                  <const value="0.055084004416045884" />
                </sin>
              </add>
            </mul>
            <sin>
              <mul>
                <sub>
                  <segment_id />
                  <const value="1.542459579132176" />
                </sub>
                <div>
                  <sub>
                    <add>
                      <const value="0.06978940603652695" />
                      <segment_id />
                    </add>
                    <mul>
                      <pi />
                      <segment_id />
                    </mul>
                  </sub>
                  <pi />
                </div>
              </mul>
            </sin>
          </mul>
          <sub>
            <lrf />
            <adf />
          </sub>
        </mul>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="8" fitness="47.836352167220085" generation="35" index="8" scene="corridor" terrain="rough" map_seed="2409559627606211397" trial_seeds="4569393266684979971">
    <genome version="2">
      <lrf orientation="75" range="120" threshold="172" />
      <horizontal>
        <sin>
          <add>
            <add>
              <add>
                <sub>
                  <segment_id />
                  <lrf />
                </sub>
                <add>
                  <pi />
                  <time />
                </add>
              </add>
              <add>
                <add>
                  <time />
                  <segment_id />
                </add>
                <sub>
                  <const value="0.17344067083281178" />
                  <segment_id />
                </sub>
              </add>
            </add>
            <add>
              <mul>
                <lrf />
                <lrf />
              </mul>
              <pi />
            </add>
          </add>
        </sin>
      </horizontal>
      <vertical>
        <mul>
          <mul>
            <mul>
              <sub>
                <add>
                  <const value="0.06978940603652695" />
                  <sin>
                    <mul>
                      <sub>
                        <sub>
                          <add>
                            <const value="0.06978940603652695" />
                            <segment_id />
                          </add>
                          <mul>
                            <pi />
                            <segment_id />
                          </mul>
                        </sub>
                        <const value="1.542459579132176" />
                      </sub>
                      <add>
                        <const value="0.06978940603652695" />
                        <segment_id />
                      </add>
                    </mul>
                  </sin>
                </add>
                <div>
                  <segment_id />
                  <adf />
                </div>
              </sub>
              <add>
                <add>
                  <lrf />
                  <time />
                </add>
                <sin>
                  <const value="0.055084004416045884" />
                </sin>
              </add>
            </mul>
            <sin>
              <mul>
                <sub>
                  <segment_id />
                  <const value="1.542459579132176" />
                </sub>
                <div>
                  <sub>
                    <add>
                      <const value="0.06978940603652695" />
                      <segment_id />
                    </add>
                    <mul>
                      <pi />
                      <segment_id />
                    </mul>
                  </sub>
                  <pi />
                </div>
              </mul>
            </sin>
          </mul>
          <sub>
            <lrf />
            <adf />
          </sub>
        </mul>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="9" fitness="46.79945959052536" generation="29" index="12" scene="corridor" terrain="rough" map_seed="7702573872472858282" trial_seeds="7671804096774930687">
    <genome version="2">
      <lrf orientation="75" range="120" threshold="172" />
      <horizontal>
        <sin>
          <add>
            <add>
              <add>
                <sub>
                  <segment_id />
                  <lrf />
                </sub>
                <add>
                  <pi />
                  <time />
                </add>
              </add>
              <add>
                <add>
                  <time />
                  <segment_id />
                </add>
                <sub>
                  <const value="0.17344067083281178" />
                  <segment_id />
                </sub>
              </add>
            </add>
            <add>
              <mul>
                <lrf />
                <lrf />
              </mul>
              <sin>
                <mul>
                  <const value="1.9720282309151966" />
                  <pi />
                </mul>
              </sin>
            </add>
          </add>
        </sin>
      </horizontal>
      <vertical>
        <mul>
          <mul>
            <mul>
              <sub>
                <add>
                  <const value="0.06978940603652695" />
                  <sin>
                    <mul>
                      <sub>
                        <segment_id />
                        <const value="1.542459579132176" />
                      </sub>
                      <add>
                        <const value="0.06978940603652695" />
                        <segment_id />
                      </add>
                    </mul>
                  </sin>
                </add>
                <div>
                  <segment_id />
                  <adf />
                </div>
              </sub>
              <add>
                <add>
                  <lrf />
                  <time />
                </add>
                <sin>
                  <const value="0.055084004416045884" />
                </sin>
              </add>
            </mul>
            <sin>
              <mul>
                <sub>
                  <segment_id />
                  <const value="1.542459579132176" />
                </sub>
                <div>
                  <sub>
                    <add>
                      <const value="0.06978940603652695" />
                      <segment_id />
                    </add>
                    <mul>
                      <pi />
                      <segment_id />
                    </mul>
                  </sub>
                  <pi />
                </div>
              </mul>
            </sin>
          </mul>
          <sub>
            <lrf />
            <adf />
          </sub>
        </mul>
      </vertical>
    </genome>
  </entry>
</hall_of_fame>
