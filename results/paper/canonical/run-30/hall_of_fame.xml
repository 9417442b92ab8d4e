<?xml version="1.0" encoding="UTF-8"?>
<hall_of_fame version="1" size="10" aggregate="mean">
  <entry stage="2" rank="0" fitness="120" generation="34" index="108" scene="corridor" terrain="rough" map_seed="2129267340717131579" trial_seeds="9677594066581726974">
    <genome version="2">
      <lrf orientation="132" range="51" threshold="117" />
      <horizontal>
        <sin>
          <add>
            <sub>
              <sub>
                <cos>
                  <sin>
                    <div>
                      <sin>
                        <add>
                          <sub>
                            <sub>
                              <lrf />
                              <lrf />
                            </sub>
                            <sub>
                              <pi />
                              <pi />
                            </sub>
                          </sub>
                          <add>
                            <sub>
                              <segment_id />
                              <time />
                            </sub>
                            <add>
                              <lrf />
                              <lrf />
                            </add>
                          </add>
                        </add>
                      </sin>
                      <segment_id />
                    </div>
                  </sin>
                </cos>
                <lrf />
              </sub>
              <sub>
                <pi />
                <pi />
              </sub>
            </sub>
            <add>
              <sub>
                <segment_id />
                <time />
              </sub>
              <add>
                <lrf />
                <lrf />
              </add>
            </add>
          </add>
        </sin>
      </horizontal>
      <vertical>
        <sin>
          <add>
            <adf />
            <pi />
          </add>
        </sin>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="1" fitness="117.55669438862301" generation="26" index="163" scene="corridor" terrain="rough" map_seed="315332919643471921" trial_seeds="14103006031818625393">
    <genome version="2">
      <lrf orientation="66" range="236" threshold="180" />
      <horizontal>
        <sin>
          <add>
            <cos>
              <sin>
                <add>
                  <time />
                  <const value="0.1279975557571167" />
                </add>
              </sin>
            </cos>
            <add>
              <sub>
                <segment_id />
                <time />
              </sub>
              <sin>
                <add>
                  <sub>
                    <sub>
                      <lrf />
                      <lrf />
                    </sub>
                    <sub>
                      <pi />
                      <pi />
                    </sub>
                  </sub>
                  <add>
                    <sub>
                      <segment_id />
                      <time />
                    </sub>
                    <add>
                      <lrf />
                      <sub>
                        <segment_id />
                        <time />
                      </sub>
                    </add>
                  </add>
                </add>
              </sin>
            </add>
          </add>
        </sin>
      </horizontal>
      <vertical>
        <sin>
          <adf />
        </sin>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="2" fitness="83.23024853271096" generation="9" index="45" scene="corridor" terrain="rough" map_seed="8246182672617650348" trial_seeds="6942278856945092161">
    <genome version="2">
      <lrf orientation="23" range="7" threshold="180" />
      <horizontal>
        <sin>
          <add>
            <sub>
              <sub>
                <lrf />
                <lrf />
              </sub>
              <sub>
                <pi />
                <pi />
              </sub>
            </sub>
            <add>
              <sub>
                <segment_id />
                <time />
              </sub>
              <add>
                <lrf />
                <lrf />
              </add>
            </add>
          </add>
        </sin>
      </horizontal>
      <vertical>
        <add>
          <mul>
            <lrf />
            <const value="1.6144023607155331" />
          </mul>
          <sin>
            <adf />
          </sin>
        </add>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="3" fitness="79.92696436738619" generation="29" index="16" scene="corridor" terrain="rough" map_seed="7826899750407168910" trial_seeds="6570539930693787706">
    <genome version="2">
      <lrf orientation="66" range="51" threshold="76" />
      <horizontal>
        <sin>
          <sub>
            <add>
              <add>
                <lrf />
                <lrf />
              </add>
              <sub>
                <add>
                  <segment_id />
                  <time />
                </add>
                <cos>
                  <pi />
                </cos>
              </sub>
            </add>
            <cos>
              <sin>
                <sub>
                  <sub>
                    <const value="1.664006092582894" />
                    <add>
                      <sub>
                        <lrf />
                        <lrf />
                      </sub>
                      <sin>
                        <sub>
                          <const value="1.4776484678360837" />
                          <const value="1.6264825196352755" />
                        </sub>
                      </sin>
                    </add>
                  </sub>
                  <sub>
                    <segment_id />
                    <time />
                  </sub>
                </sub>
              </sin>
            </cos>
          </sub>
        </sin>
      </horizontal>
      <vertical>
        <sin>
          <adf />
        </sin>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="4" fitness="68.90054598707181" generation="30" index="91" scene="corridor" terrain="rough" map_seed="4007817996766056938" trial_seeds="13971949860775225524">
    <genome version="2">
      <lrf orientation="23" range="7" threshold="117" />
      <horizontal>
        <sin>
          <add>
            <sub>
              <add>
                <lrf />
                <lrf />
              </add>
              <sub>
                <pi />
                <pi />
              </sub>
            </sub>
            <add>
              <sub>
                <segment_id />
                <time />
              </sub>
              <add>
                <lrf />
                <lrf />
              </add>
            </add>
          </add>
        </sin>
      </horizontal>
      <vertical>
        <add>
          <sin>
            <mul>
              <segment_id />
              <sub>
                <sin>
                  <div>
                    <pi />
                    <time />
                  </div>
                </sin>
                <pi />
              </sub>
            </mul>
          </sin>
          <sin>
            <adf />
          </sin>
        </add>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="5" fitness="68.53094260061411" generation="10" index="66" scene="corridor" terrain="rough" map_seed="2565577290709059780" trial_seeds="15387992231364943043">
    <genome version="2">
      <lrf orientation="23" range="7" threshold="120" />
      <horizontal>
        <sin>
          <add>
            <sub>
              <sub>
                <lrf />
                <lrf />
              </sub>
              <sub>
                <pi />
                <pi />
              </sub>
            </sub>
            <add>
              <sub>
                <segment_id />
                <time />
              </sub>
              <add>
                <lrf />
                <lrf />
              </add>
            </add>
          </add>
        </sin>
      </horizontal>
      <vertical>
        <add>
          <div>
            <cos>
              <pi />
            </cos>
            <sin>
              <adf />
            </sin>
          </div>
          <sin>
            <adf />
          </sin>
        </add>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="6" fitness="67.69832749653021" generation="33" index="109" scene="corridor" terrain="rough" map_seed="2444795343014112452" trial_seeds="4819633540923242669">
    <genome version="2">
      <lrf orientation="23" range="77" threshold="8" />
      <horizontal>
        <sin>
          <add>
            <sub>
              <cos>
                <sin>
                  <sin>
                    <lrf />
                  </sin>
                </sin>
              </cos>
              <lrf />
            </sub>
            <add>
              <sub>
                <segment_id />
                <time />
              </sub>
              <add>
                <lrf />
                <lrf />
              </add>
            </add>
          </add>
        </sin>
      </horizontal>
      <vertical>
        <add>
          <add>
            <sin>
              <adf />
            </sin>
            <sin>
              <sin>
                <div>
                  <time />
                  <lrf />
                </div>
              </sin>
            </sin>
          </add>
          <sin>
            <adf />
          </sin>
        </add>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="7" fitness="67.17929251522082" generation="25" index="19" scene="corridor" terrain="rough" map_seed="564328224411788664" trial_seeds="1578208147450211299">
    <genome version="2">
      <lrf orientation="23" range="77" threshold="84" />
      <horizontal>
        <sin>
          <add>
            <sub>
              <sub>
                <lrf />
                <lrf />
              </sub>
              <sub>
                <pi />
                <pi />
              </sub>
            </sub>
            <add>
              <segment_id />
              <time />
            </add>
          </add>
        </sin>
      </horizontal>
      <vertical>
        <add>
          <add>
            <adf />
            <sub>
              <div>
                <time />
                <adf />
              </div>
              <sin>
                <mul>
                  <segment_id />
                  <sub>
                    <sin>
                      <div>
                        <pi />
                        <time />
                      </div>
                    </sin>
                    <pi />
                  </sub>
                </mul>
              </sin>
            </sub>
          </add>
          <sin>
            <adf />
          </sin>
        </add>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="8" fitness="63.16732028465162" generation="30" index="73" scene="corridor" terrain="rough" map_seed="4007817996766056938" trial_seeds="13971949860775225524">
    <genome version="2">
      <lrf orientation="23" range="51" threshold="180" />
      <horizontal>
        <sin>
          <add>
            <sub>
              <sub>
                <cos>
                  <sin>
                    <lrf />
                  </sin>
                </cos>
                <lrf />
              </sub>
              <sub>
                <pi />
                <pi />
              </sub>
            </sub>
            <add>
              <sub>
                <segment_id />
                <time />
              </sub>
              <add>
                <lrf />
                <lrf />
              </add>
            </add>
          </add>
        </sin>
      </horizontal>
      <vertical>
        <add>
          <add>
            <adf />
            <sub>
              <sub>
                <cos>
                  <time />
                </cos>
                <pi />
              </sub>
              <div>
                <time />
                <adf />
              </div>
            </sub>
          </add>
          <div>
            <time />
            <add>
              <adf />
              <pi />
            </add>
          </div>
        </add>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="9" fitness="62.65054280165378" generation="33" index="50" scene="corridor" terrain="rough" map_seed="2444795343014112452" trial_seeds="4819633540923242669">
    <genome version="2">
      <lrf orientation="218" range="172" threshold="76" />
      <horizontal>
        <add>
          <sin>
            <add>
              <sin>
                <sub>
                  <const value="1.664006092582894" />
                  <const value="1.1052329469778348" />
                </sub>
              </sin>
              <sub>
                <lrf />
                <lrf />
              </sub>
            </add>
          </sin>
          <sin>
            <add>
              <sin>
                <sub>
                  <const value="1.664006092582894" />
                  <sin>
                    <add>
                      <segment_id />
                      <pi />
                    </add>
                  </sin>
                </sub>
              </sin>
              <add>
                <sub>
                  <segment_id />
                  <sub>
                    <segment_id />
                    <time />
                  </sub>
                </sub>
                <segment_id />
              </add>
            </add>
          </sin>
        </add>
      </horizontal>
      <vertical>
        <mul>
          <cos>
            <add>
              <sub>
                <lrf />
                <segment_id />
              </sub>
              <add>
                <adf />
                <pi />
              </add>
            </add>
          </cos>
          <sin>
            <sin>
              <sin>
                <time />
              </sin>
            </sin>
          </sin>
        </mul>
      </vertical>
    </genome>
  </entry>
</hall_of_fame>
