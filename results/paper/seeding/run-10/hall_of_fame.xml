<?xml version="1.0" encoding="UTF-8"?>
<hall_of_fame version="1" size="10" aggregate="mean">
  <entry stage="2" rank="0" fitness="120" generation="22" index="73" scene="corridor" terrain="rough" map_seed="5416358489144162176" trial_seeds="7719819892658447272">
    <genome version="2">
      <lrf orientation="193" range="157" threshold="15" />
      <horizontal>
        <mul>
          <cos>
            <sin>
              <sub>
                <segment_id />
                <time />
              </sub>
            </sin>
          </cos>
          <mul>
            <div>
              <cos>
                <lrf />
              </cos>
              <sin>
                <add>
                  <time />
                  <segment_id />
                </add>
              </sin>
            </div>
            <div>
              <add>
                <pi />
                <lrf />
              </add>
              <cos>
                <pi />
              </cos>
            </div>
          </mul>
        </mul>
      </horizontal>
      <vertical>
        <sub>
          <add>
            <adf />
            <cos>
              <sub>
                <add>
                  <sub>
                    <add>
                      <adf />
                      <adf />
                    </add>
                    <sin>
                      <cos>
                        <time />
                      </cos>
                    </sin>
                  </sub>
                  <cos>
                    <cos>
                      <sub>
                        <const value="1.0738955817864209" />
                        <segment_id />
                      </sub>
                    </cos>
                  </cos>
                </add>
                <mul>
                  <mul>
                    <lrf />
                    <const value="1.459275322598723" />
                  </mul>
                  <mul>
                    <segment_id />
                    <pi />
                  </mul>
                </mul>
              </sub>
            </cos>
          </add>
          <sin>
            <cos>
              <time />
            </cos>
          </sin>
        </sub>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="1" fitness="118.32868318293457" generation="20" index="127" scene="corridor" terrain="rough" map_seed="7934710904350628910" trial_seeds="7518748318156159670">
    <genome version="2">
      <lrf orientation="193" range="131" threshold="74" />
      <horizontal>
        <mul>
          <cos>
            <sin>
              <cos>
                <lrf />
              </cos>
            </sin>
          </cos>
          <mul>
            <div>
              <cos>
                <lrf />
              </cos>
              <sin>
                <add>
                  <time />
                  <segment_id />
                </add>
              </sin>
            </div>
            <div>
              <add>
                <pi />
                <lrf />
              </add>
              <cos>
                <pi />
              </cos>
            </div>
          </mul>
        </mul>
      </horizontal>
      <vertical>
        <sub>
          <lrf />
          <mul>
            <adf />
            <mul>
              <segment_id />
              <pi />
            </mul>
          </mul>
        </sub>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="2" fitness="113.33784168553873" generation="22" index="152" scene="corridor" terrain="rough" map_seed="5416358489144162176" trial_seeds="7719819892658447272">
    <genome version="2">
      <lrf orientation="193" range="157" threshold="34" />
      <horizontal>
        <mul>
          <cos>
            <sin>
              <mul>
                <cos>
                  <add>
                    <div>
                      <lrf />
                      <lrf />
                    </div>
                    <mul>
                      <div>
                        <cos>
                          <lrf />
                        </cos>
                        <sin>
                          <add>
                            <time />
                            <segment_id />
                          </add>
                        </sin>
                      </div>
                      <div>
                        <add>
                          <pi />
                          <lrf />
                        </add>
                        <cos>
                          <pi />
                        </cos>
                      </div>
                    </mul>
                  </add>
                </cos>
                <const value="1.604628004462903" />
              </mul>
            </sin>
          </cos>
          <mul>
            <div>
              <cos>
                <lrf />
              </cos>
              <sin>
                <add>
                  <time />
                  <segment_id />
                </add>
              </sin>
            </div>
            <add>
              <lrf />
              <cos>
                <sin>
                  <cos>
                    <sin>
                      <sin>
                        <add>
                          <time />
                          <segment_id />
                        </add>
                      </sin>
                    </sin>
                  </cos>
                </sin>
              </cos>
            </add>
          </mul>
        </mul>
      </horizontal>
      <vertical>
        <sub>
          <add>
            <adf />
            <cos>
              <cos>
                <add>
                  <div>
                    <pi />
                    <adf />
                  </div>
                  <adf />
                </add>
              </cos>
            </cos>
          </add>
          <const value="0.6185840170511991" />
        </sub>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="3" fitness="112.4783145669314" generation="3" index="153" scene="corridor" terrain="smooth" map_seed="1" trial_seeds="7478016887264016921">
    <genome version="2">
      <lrf orientation="112" range="131" threshold="177" />
      <horizontal>
        <sin>
          <sin>
            <sin>
              <cos>
                <sub>
                  <segment_id />
                  <time />
                </sub>
              </cos>
            </sin>
          </sin>
        </sin>
      </horizontal>
      <vertical>
        <div>
          <adf />
          <div>
            <const value="0.7672361695205046" />
            <time />
          </div>
        </div>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="4" fitness="99.93267865524913" generation="15" index="32" scene="corridor" terrain="rough" map_seed="8152025153093123356" trial_seeds="9336376035227545300">
    <genome version="2">
      <lrf orientation="193" range="157" threshold="15" />
      <horizontal>
        <mul>
          <cos>
            <sin>
              <cos>
                <lrf />
              </cos>
            </sin>
          </cos>
          <mul>
            <div>
              <cos>
                <lrf />
              </cos>
              <sin>
                <add>
                  <time />
                  <segment_id />
                </add>
              </sin>
            </div>
            <div>
              <add>
                <pi />
                <lrf />
              </add>
              <cos>
                <pi />
              </cos>
            </div>
          </mul>
        </mul>
      </horizontal>
      <vertical>
        <sub>
          <add>
            <adf />
            <cos>
              <cos>
                <sin>
                  <sub>
                    <adf />
                    <segment_id />
                  </sub>
                </sin>
              </cos>
            </cos>
          </add>
          <const value="0.6185840170511991" />
        </sub>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="5" fitness="99.93267865524913" generation="15" index="33" scene="corridor" terrain="rough" map_seed="8152025153093123356" trial_seeds="9336376035227545300">
    <genome version="2">
      <lrf orientation="193" range="157" threshold="15" />
      <horizontal>
        <mul>
          <cos>
            <sin>
              <cos>
                <lrf />
              </cos>
            </sin>
          </cos>
          <mul>
            <div>
              <cos>
                <lrf />
              </cos>
              <sin>
                <add>
                  <time />
                  <segment_id />
                </add>
              </sin>
            </div>
            <div>
              <add>
                <pi />
                <lrf />
              </add>
              <cos>
                <pi />
              </cos>
            </div>
          </mul>
        </mul>
      </horizontal>
      <vertical>
        <sub>
          <add>
            <adf />
            <cos>
              <cos>
                <mul>
                  <sin>
                    <sub>
                      <mul>
                        <time />
                        <const value="0.6185840170511991" />
                      </mul>
                      <add>
                        <segment_id />
                        <pi />
                      </add>
                    </sub>
                  </sin>
                  <sin>
                    <const value="0.06825032580273804" />
                  </sin>
                </mul>
              </cos>
            </cos>
          </add>
          <const value="0.6185840170511991" />
        </sub>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="6" fitness="99.93267865524913" generation="15" index="37" scene="corridor" terrain="rough" map_seed="8152025153093123356" trial_seeds="9336376035227545300">
    <genome version="2">
      <lrf orientation="193" range="157" threshold="15" />
      <horizontal>
        <mul>
          <cos>
            <sin>
              <cos>
                <lrf />
              </cos>
            </sin>
          </cos>
          <mul>
            <div>
              <cos>
                <lrf />
              </cos>
              <sin>
                <add>
                  <time />
                  <segment_id />
                </add>
              </sin>
            </div>
            <div>
              <add>
                <pi />
                <lrf />
              </add>
              <cos>
                <pi />
              </cos>
            </div>
          </mul>
        </mul>
      </horizontal>
      <vertical>
        <sub>
          <add>
            <adf />
            <cos>
              <cos>
                <mul>
                  <mul>
                    <lrf />
                    <const value="1.459275322598723" />
                  </mul>
                  <mul>
                    <div>
                      <adf />
                      <const value="1.940460483350827" />
                    </div>
                    <add>
                      <pi />
                      <segment_id />
                    </add>
                  </mul>
                </mul>
              </cos>
            </cos>
          </add>
          <const value="0.6185840170511991" />
        </sub>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="7" fitness="99.93267865524913" generation="15" index="40" scene="corridor" terrain="rough" map_seed="8152025153093123356" trial_seeds="9336376035227545300">
    <genome version="2">
      <lrf orientation="193" range="157" threshold="34" />
      <horizontal>
        <mul>
          <cos>
            <sin>
              <cos>
                <lrf />
              </cos>
            </sin>
          </cos>
          <mul>
            <div>
              <cos>
                <lrf />
              </cos>
              <sin>
                <add>
                  <time />
                  <segment_id />
                </add>
              </sin>
            </div>
            <div>
              <add>
                <pi />
                <lrf />
              </add>
              <cos>
                <pi />
              </cos>
            </div>
          </mul>
        </mul>
      </horizontal>
      <vertical>
        <sub>
          <add>
            <adf />
            <cos>
              <cos>
                <add>
                  <div>
                    <pi />
                    <adf />
                  </div>
                  <adf />
                </add>
              </cos>
            </cos>
          </add>
          <const value="0.6185840170511991" />
        </sub>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="8" fitness="99.93267865524913" generation="15" index="115" scene="corridor" terrain="rough" map_seed="8152025153093123356" trial_seeds="9336376035227545300">
    <genome version="2">
      <lrf orientation="193" range="157" threshold="15" />
      <horizontal>
        <mul>
          <cos>
            <sin>
              <cos>
                <lrf />
              </cos>
            </sin>
          </cos>
          <mul>
            <div>
              <cos>
                <lrf />
              </cos>
              <sin>
                <add>
                  <time />
                  <segment_id />
                </add>
              </sin>
            </div>
            <div>
              <add>
                <pi />
                <lrf />
              </add>
              <cos>
                <pi />
              </cos>
            </div>
          </mul>
        </mul>
      </horizontal>
      <vertical>
        <sub>
          <add>
            <adf />
            <cos>
              <cos>
                <mul>
                  <mul>
                    <lrf />
                    <const value="1.459275322598723" />
                  </mul>
                  <mul>
                    <mul>
                      <sub>
                        <const value="1.6916544195368406" />
                        <lrf />
                      </sub>
                      <segment_id />
                    </mul>
                    <adf />
                  </mul>
                </mul>
              </cos>
            </cos>
          </add>
          <const value="0.6185840170511991" />
        </sub>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="9" fitness="99.93267865524913" generation="15" index="191" scene="corridor" terrain="rough" map_seed="8152025153093123356" trial_seeds="9336376035227545300">
    <genome version="2">
      <lrf orientation="193" range="157" threshold="171" />
      <horizontal>
        <mul>
          <cos>
            <sin>
              <cos>
                <lrf />
              </cos>
            </sin>
          </cos>
          <mul>
            <div>
              <cos>
                <lrf />
              </cos>
              <sin>
                <add>
                  <time />
                  <segment_id />
                </add>
              </sin>
            </div>
            <div>
              <add>
                <pi />
                <lrf />
              </add>
              <cos>
                <pi />
              </cos>
            </div>
          </mul>
        </mul>
      </horizontal>
      <vertical>
        <sub>
          <add>
            <adf />
            <cos>
              <cos>
                <add>
                  <lrf />
                  <adf />
                </add>
              </cos>
            </cos>
          </add>
          <const value="0.6185840170511991" />
        </sub>
      </vertical>
    </genome>
  </entry>
</hall_of_fame>
