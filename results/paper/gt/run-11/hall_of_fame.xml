<?xml version="1.0" encoding="UTF-8"?>
<hall_of_fame version="1" size="10" aggregate="mean">
  <entry stage="2" rank="0" fitness="72.05779450428453" generation="6" index="163" scene="corridor" terrain="smooth" map_seed="1" trial_seeds="3706220668046221670">
    <genome version="2">
      <lrf orientation="128" range="8" threshold="84" />
      <horizontal>
        <add>
          <sin>
            <add>
              <add>
                <pi />
                <const value="1.9649746517762425" />
              </add>
              <cos>
                <lrf />
              </cos>
            </add>
          </sin>
          <mul>
            <lrf />
            <sub>
              <mul>
                <lrf />
                <pi />
              </mul>
              <cos>
                <div>
                  <mul>
                    <segment_id />
                    <pi />
                  </mul>
                  <cos>
                    <sub>
                      <sub>
                        <lrf />
                        <segment_id />
                      </sub>
                      <sin>
                        <add>
                          <sin>
                            <sin>
                              <mul>
                                <sub>
                                  <lrf />
                                  <segment_id />
                                </sub>
                                <const value="0.022933337778462626" />
                              </mul>
                            </sin>
                          </sin>
                          <sub>
                            <cos>
                              <segment_id />
                            </cos>
                            <cos>
                              <lrf />
                            </cos>
                          </sub>
                        </add>
                      </sin>
                    </sub>
                  </cos>
                </div>
              </cos>
            </sub>
          </mul>
        </add>
      </horizontal>
      <vertical>
        <sub>
          <cos>
            <sub>
              <div>
                <sub>
                  <sub>
                    <segment_id />
                    <time />
                  </sub>
                  <sin>
                    <adf />
                  </sin>
                </sub>
                <cos>
                  <div>
                    <pi />
                    <cos>
                      <pi />
                    </cos>
                  </div>
                </cos>
              </div>
              <mul>
                <div>
                  <const value="1.3387787672191174" />
                  <const value="1.7261248841128085" />
                </div>
                <const value="1.19580268550161" />
              </mul>
            </sub>
          </cos>
          <mul>
            <lrf />
            <mul>
              <adf />
              <pi />
            </mul>
          </mul>
        </sub>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="1" fitness="70.23208837277359" generation="6" index="161" scene="corridor" terrain="smooth" map_seed="1" trial_seeds="3706220668046221670">
    <genome version="2">
      <lrf orientation="53" range="20" threshold="82" />
      <horizontal>
        <sub>
          <sin>
            <sin>
              <sub>
                <pi />
                <cos>
                  <const value="1.5162456651747838" />
                </cos>
              </sub>
            </sin>
          </sin>
          <mul>
            <lrf />
            <add>
              <add>
                <pi />
                <time />
              </add>
              <cos>
                <sub>
                  <div>
                    <time />
                    <pi />
                  </div>
                  <sin>
                    <div>
                      <sin>
                        <lrf />
                      </sin>
                      <sub>
                        <cos>
                          <cos>
                            <time />
                          </cos>
                        </cos>
                        <sin>
                          <sin>
                            <div>
                              <const value="1.6170951580192368" />
                              <cos>
                                <pi />
                              </cos>
                            </div>
                          </sin>
                        </sin>
                      </sub>
                    </div>
                  </sin>
                </sub>
              </cos>
            </add>
          </mul>
        </sub>
      </horizontal>
      <vertical>
        <add>
          <cos>
            <sub>
              <div>
                <sub>
                  <sub>
                    <segment_id />
                    <time />
                  </sub>
                  <sin>
                    <adf />
                  </sin>
                </sub>
                <cos>
                  <div>
                    <pi />
                    <cos>
                      <pi />
                    </cos>
                  </div>
                </cos>
              </div>
              <mul>
                <div>
                  <const value="1.3387787672191174" />
                  <const value="1.7261248841128085" />
                </div>
                <const value="1.19580268550161" />
              </mul>
            </sub>
          </cos>
          <mul>
            <lrf />
            <sub>
              <lrf />
              <sin>
                <mul>
                  <adf />
                  <pi />
                </mul>
              </sin>
            </sub>
          </mul>
        </add>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="2" fitness="65.97622766162975" generation="35" index="108" scene="corridor" terrain="rough" map_seed="2196984910229601099" trial_seeds="5859322311925351061">
    <genome version="2">
      <lrf orientation="128" range="8" threshold="115" />
      <horizontal>
        <add>
          <sin>
            <add>
              <time />
              <sin>
                <const value="1.1105249640506905" />
              </sin>
            </add>
          </sin>
          <mul>
            <lrf />
            <sub>
              <mul>
                <lrf />
                <pi />
              </mul>
              <cos>
                <div>
                  <mul>
                    <segment_id />
                    <pi />
                  </mul>
                  <sub>
                    <sin>
                      <segment_id />
                    </sin>
                    <sub>
                      <mul>
                        <sin>
                          <add>
                            <add>
                              <pi />
                              <const value="1.9649746517762425" />
                            </add>
                            <cos>
                              <lrf />
                            </cos>
                          </add>
                        </sin>
                        <time />
                      </mul>
                      <pi />
                    </sub>
                  </sub>
                </div>
              </cos>
            </sub>
          </mul>
        </add>
      </horizontal>
      <vertical>
        <sub>
          <cos>
            <sub>
              <div>
                <sub>
                  <sub>
                    <segment_id />
                    <time />
                  </sub>
                  <sin>
                    <adf />
                  </sin>
                </sub>
                <cos>
                  <mul>
                    <lrf />
                    <div>
                      <sin>
                        <sin>
                          <sin>
                            <sin>
                              <adf />
                            </sin>
                          </sin>
                        </sin>
                      </sin>
                      <pi />
                    </div>
                  </mul>
                </cos>
              </div>
              <mul>
                <div>
                  <div>
                    <sin>
                      <sin>
                        <sin>
                          <adf />
                        </sin>
                      </sin>
                    </sin>
                    <pi />
                  </div>
                  <const value="1.7261248841128085" />
                </div>
                <const value="1.19580268550161" />
              </mul>
            </sub>
          </cos>
          <mul>
            <lrf />
            <sub>
              <div>
                <segment_id />
                <adf />
              </div>
              <sin>
                <pi />
              </sin>
            </sub>
          </mul>
        </sub>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="3" fitness="55.03066473054772" generation="10" index="108" scene="corridor" terrain="rough" map_seed="4751573680534788345" trial_seeds="8278166251695384996">
    <genome version="2">
      <lrf orientation="128" range="13" threshold="115" />
      <horizontal>
        <add>
          <sin>
            <add>
              <add>
                <pi />
                <const value="1.9649746517762425" />
              </add>
              <cos>
                <lrf />
              </cos>
            </add>
          </sin>
          <mul>
            <lrf />
            <sub>
              <mul>
                <lrf />
                <pi />
              </mul>
              <cos>
                <div>
                  <mul>
                    <segment_id />
                    <pi />
                  </mul>
                  <cos>
                    <sub>
                      <sub>
                        <lrf />
                        <segment_id />
                      </sub>
                      <sin>
                        <add>
                          <sin>
                            <sin>
                              <mul>
                                <sub>
                                  <lrf />
                                  <segment_id />
                                </sub>
                                <const value="0.022933337778462626" />
                              </mul>
                            </sin>
                          </sin>
                          <sub>
                            <cos>
                              <segment_id />
                            </cos>
                            <cos>
                              <lrf />
                            </cos>
                          </sub>
                        </add>
                      </sin>
                    </sub>
                  </cos>
                </div>
              </cos>
            </sub>
          </mul>
        </add>
      </horizontal>
      <vertical>
        <sub>
          <cos>
            <sub>
              <div>
                <sub>
                  <sub>
                    <segment_id />
                    <time />
                  </sub>
                  <div>
                    <cos>
                      <lrf />
                    </cos>
                    <add>
                      <const value="1.8130472066126073" />
                      <time />
                    </add>
                  </div>
                </sub>
                <cos>
                  <div>
                    <pi />
                    <cos>
                      <pi />
                    </cos>
                  </div>
                </cos>
              </div>
              <mul>
                <div>
                  <const value="1.3387787672191174" />
                  <const value="1.7261248841128085" />
                </div>
                <const value="1.19580268550161" />
              </mul>
            </sub>
          </cos>
          <mul>
            <lrf />
            <mul>
              <adf />
              <pi />
            </mul>
          </mul>
        </sub>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="4" fitness="52.9515458030748" generation="19" index="141" scene="corridor" terrain="rough" map_seed="1250015691417334087" trial_seeds="2178684409407776707">
    <genome version="2">
      <lrf orientation="128" range="13" threshold="250" />
      <horizontal>
        <add>
          <sin>
            <add>
              <add>
                <pi />
                <const value="1.9649746517762425" />
              </add>
              <cos>
                <lrf />
              </cos>
            </add>
          </sin>
          <mul>
            <lrf />
            <sub>
              <mul>
                <lrf />
                <pi />
              </mul>
              <cos>
                <div>
                  <mul>
                    <segment_id />
                    <pi />
                  </mul>
                  <add>
                    <mul>
                      <cos>
                        <time />
                      </cos>
                      <lrf />
                    </mul>
                    <add>
                      <sin>
                        <add>
                          <add>
                            <pi />
                            <const value="1.9649746517762425" />
                          </add>
                          <cos>
                            <lrf />
                          </cos>
                        </add>
                      </sin>
                      <mul>
                        <lrf />
                        <sub>
                          <mul>
                            <lrf />
                            <sub>
                              <div>
                                <segment_id />
                                <time />
                              </div>
                              <sin>
                                <add>
                                  <sin>
                                    <pi />
                                  </sin>
                                  <sub>
                                    <cos>
                                      <lrf />
                                    </cos>
                                    <sin>
                                      <sin>
                                        <sub>
                                          <lrf />
                                          <cos>
                                            <lrf />
                                          </cos>
                                        </sub>
                                      </sin>
                                    </sin>
                                  </sub>
                                </add>
                              </sin>
                            </sub>
                          </mul>
                          <cos>
                            <pi />
                          </cos>
                        </sub>
                      </mul>
                    </add>
                  </add>
                </div>
              </cos>
            </sub>
          </mul>
        </add>
      </horizontal>
      <vertical>
        <sub>
          <cos>
            <sub>
              <div>
                <sub>
                  <sub>
                    <segment_id />
                    <time />
                  </sub>
                  <sin>
                    <adf />
                  </sin>
                </sub>
                <cos>
                  <div>
                    <pi />
                    <cos>
                      <pi />
                    </cos>
                  </div>
                </cos>
              </div>
              <mul>
                <div>
                  <const value="1.3387787672191174" />
                  <const value="1.7261248841128085" />
                </div>
                <const value="1.19580268550161" />
              </mul>
            </sub>
          </cos>
          <mul>
            <lrf />
            <sub>
              <div>
                <segment_id />
                <adf />
              </div>
              <sin>
                <pi />
              </sin>
            </sub>
          </mul>
        </sub>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="5" fitness="52.34435455913357" generation="0" index="40" scene="corridor" terrain="smooth" map_seed="1" trial_seeds="14489395732677425824">
    <genome version="2">
      <lrf orientation="109" range="245" threshold="83" />
      <horizontal>
        <sub>
          <sub>
            <cos>
              <const value="1.5262092784916452" />
            </cos>
            <add>
              <sin>
                <time />
              </sin>
              <sin>
                <segment_id />
              </sin>
            </add>
          </sub>
          <mul>
            <lrf />
            <sub>
              <pi />
              <div>
                <sin>
                  <lrf />
                </sin>
                <div>
                  <cos>
                    <lrf />
                  </cos>
                  <cos>
                    <const value="0.8314240905038841" />
                  </cos>
                </div>
              </div>
            </sub>
          </mul>
        </sub>
      </horizontal>
      <vertical>
        <add>
          <sub>
            <sub>
              <sin>
                <segment_id />
              </sin>
              <div>
                <segment_id />
                <segment_id />
              </div>
            </sub>
            <sub>
              <mul>
                <adf />
                <pi />
              </mul>
              <div>
                <adf />
                <segment_id />
              </div>
            </sub>
          </sub>
          <mul>
            <lrf />
            <sub>
              <sub>
                <const value="1.139381650628729" />
                <time />
              </sub>
              <add>
                <add>
                  <cos>
                    <lrf />
                  </cos>
                  <mul>
                    <adf />
                    <adf />
                  </mul>
                </add>
                <div>
                  <add>
                    <const value="1.1373367084329493" />
                    <lrf />
                  </add>
                  <mul>
                    <segment_id />
                    <lrf />
                  </mul>
                </div>
              </add>
            </sub>
          </mul>
        </add>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="6" fitness="51.1649362752697" generation="4" index="185" scene="corridor" terrain="smooth" map_seed="1" trial_seeds="15236114866017467364">
    <genome version="2">
      <lrf orientation="103" range="247" threshold="253" />
      <horizontal>
        <sub>
          <sub>
            <cos>
              <const value="1.5262092784916452" />
            </cos>
            <add>
              <sin>
                <time />
              </sin>
              <sin>
                <segment_id />
              </sin>
            </add>
          </sub>
          <mul>
            <lrf />
            <sub>
              <pi />
              <add>
                <sin>
                  <lrf />
                </sin>
                <mul>
                  <sin>
                    <time />
                  </sin>
                  <div>
                    <sin>
                      <time />
                    </sin>
                    <mul>
                      <cos>
                        <lrf />
                      </cos>
                      <cos>
                        <time />
                      </cos>
                    </mul>
                  </div>
                </mul>
              </add>
            </sub>
          </mul>
        </sub>
      </horizontal>
      <vertical>
        <add>
          <div>
            <sin>
              <sin>
                <sin>
                  <adf />
                </sin>
              </sin>
            </sin>
            <pi />
          </div>
          <mul>
            <lrf />
            <div>
              <div>
                <const value="1.2315661800219067" />
                <segment_id />
              </div>
              <sub>
                <cos>
                  <cos>
                    <cos>
                      <pi />
                    </cos>
                  </cos>
                </cos>
                <adf />
              </sub>
            </div>
          </mul>
        </add>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="7" fitness="48.98895875392123" generation="16" index="186" scene="corridor" terrain="rough" map_seed="5969328520058289644" trial_seeds="8443446616240956367">
    <genome version="2">
      <lrf orientation="128" range="13" threshold="250" />
      <horizontal>
        <add>
          <sin>
            <add>
              <add>
                <pi />
                <const value="1.9649746517762425" />
              </add>
              <cos>
                <lrf />
              </cos>
            </add>
          </sin>
          <mul>
            <lrf />
            <sin>
              <sin>
                <mul>
                  <segment_id />
                  <pi />
                </mul>
              </sin>
            </sin>
          </mul>
        </add>
      </horizontal>
      <vertical>
        <sub>
          <cos>
            <sub>
              <div>
                <sub>
                  <sub>
                    <segment_id />
                    <time />
                  </sub>
                  <sin>
                    <adf />
                  </sin>
                </sub>
                <cos>
                  <sin>
                    <adf />
                  </sin>
                </cos>
              </div>
              <mul>
                <div>
                  <const value="1.3387787672191174" />
                  <const value="1.7261248841128085" />
                </div>
                <const value="1.19580268550161" />
              </mul>
            </sub>
          </cos>
          <mul>
            <lrf />
            <mul>
              <adf />
              <pi />
            </mul>
          </mul>
        </sub>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="8" fitness="47.732123185695485" generation="2" index="98" scene="corridor" terrain="smooth" map_seed="1" trial_seeds="12624323817554243906">
    <genome version="2">
      <lrf orientation="210" range="28" threshold="17" />
      <horizontal>
        <add>
          <sin>
            <add>
              <add>
                <pi />
                <const value="1.9649746517762425" />
              </add>
              <cos>
                <sub>
                  <cos>
                    <time />
                  </cos>
                  <add>
                    <sin>
                      <time />
                    </sin>
                    <cos>
                      <cos>
                        <mul>
                          <time />
                          <sin>
                            <time />
                          </sin>
                        </mul>
                      </cos>
                    </cos>
                  </add>
                </sub>
              </cos>
            </add>
          </sin>
          <mul>
            <lrf />
            <sub>
              <add>
                <segment_id />
                <segment_id />
              </add>
              <cos>
                <sub>
                  <div>
                    <segment_id />
                    <time />
                  </div>
                  <sin>
                    <add>
                      <sin>
                        <pi />
                      </sin>
                      <sub>
                        <cos>
                          <lrf />
                        </cos>
                        <sin>
                          <sin>
                            <sub>
                              <lrf />
                              <cos>
                                <lrf />
                              </cos>
                            </sub>
                          </sin>
                        </sin>
                      </sub>
                    </add>
                  </sin>
                </sub>
              </cos>
            </sub>
          </mul>
        </add>
      </horizontal>
      <vertical>
        <add>
          <cos>
            <sub>
              <div>
                <sub>
                  <sub>
                    <segment_id />
                    <time />
                  </sub>
                  <sin>
                    <adf />
                  </sin>
                </sub>
                <cos>
                  <div>
                    <pi />
                    <cos>
                      <pi />
                    </cos>
                  </div>
                </cos>
              </div>
              <mul>
                <div>
                  <const value="1.3387787672191174" />
                  <const value="1.7261248841128085" />
                </div>
                <const value="1.19580268550161" />
              </mul>
            </sub>
          </cos>
          <mul>
            <lrf />
            <div>
              <lrf />
              <sin>
                <div>
                  <sub>
                    <mul>
                      <mul>
                        <lrf />
                        <lrf />
                      </mul>
                      <cos>
                        <pi />
                      </cos>
                    </mul>
                    <sin>
                      <mul>
                        <lrf />
                        <sin>
                          <const value="1.1736656586812275" />
                        </sin>
                      </mul>
                    </sin>
                  </sub>
                  <div>
                    <sub>
                      <adf />
                      <lrf />
                    </sub>
                    <time />
                  </div>
                </div>
              </sin>
            </div>
          </mul>
        </add>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="9" fitness="47.63908820432313" generation="5" index="3" scene="corridor" terrain="smooth" map_seed="1" trial_seeds="3678548757793204713">
    <genome version="2">
      <lrf orientation="128" range="146" threshold="80" />
      <horizontal>
        <add>
          <sin>
            <add>
              <add>
                <pi />
                <const value="1.9649746517762425" />
              </add>
              <cos>
                <lrf />
              </cos>
            </add>
          </sin>
          <mul>
            <lrf />
            <sub>
              <mul>
                <lrf />
                <pi />
              </mul>
              <cos>
                <div>
                  <mul>
                    <segment_id />
                    <pi />
                  </mul>
                  <cos>
                    <sub>
                      <sub>
                        <lrf />
                        <segment_id />
                      </sub>
                      <sin>
                        <add>
                          <sin>
                            <sin>
                              <mul>
                                <sub>
                                  <lrf />
                                  <segment_id />
                                </sub>
                                <const value="0.022933337778462626" />
                              </mul>
                            </sin>
                          </sin>
                          <sub>
                            <cos>
                              <segment_id />
                            </cos>
                            <cos>
                              <lrf />
                            </cos>
                          </sub>
                        </add>
                      </sin>
                    </sub>
                  </cos>
                </div>
              </cos>
            </sub>
          </mul>
        </add>
      </horizontal>
      <vertical>
        <sub>
          <cos>
            <sub>
              <div>
                <sub>
                  <sub>
                    <segment_id />
                    <time />
                  </sub>
                  <sin>
                    <adf />
                  </sin>
                </sub>
                <cos>
                  <div>
                    <pi />
                    <cos>
                      <pi />
                    </cos>
                  </div>
                </cos>
              </div>
              <mul>
                <div>
                  <const value="1.3387787672191174" />
                  <const value="1.7261248841128085" />
                </div>
                <const value="1.19580268550161" />
              </mul>
            </sub>
          </cos>
          <mul>
            <lrf />
            <sub>
              <div>
                <sub>
                  <sub>
                    <pi />
                    <pi />
                  </sub>
                  <lrf />
                </sub>
                <adf />
              </div>
              <sin>
                <div>
                  <sub>
                    <mul>
                      <div>
                        <pi />
                        <const value="1.348845317035365" />
                      </div>
                      <cos>
                        <const value="0.6911573747370539" />
                      </cos>
                    </mul>
                    <sin>
                      <mul>
                        <lrf />
                        <sin>
                          <time />
                        </sin>
                      </mul>
                    </sin>
                  </sub>
                  <add>
                    <mul>
                      <time />
                      <segment_id />
                    </mul>
                    <lrf />
                  </add>
                </div>
              </sin>
            </sub>
          </mul>
        </sub>
      </vertical>
    </genome>
  </entry>
</hall_of_fame>
