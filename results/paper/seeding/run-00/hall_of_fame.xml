<?xml version="1.0" encoding="UTF-8"?>
<hall_of_fame version="1" size="10" aggregate="mean">
  <entry stage="2" rank="0" fitness="120" generation="37" index="166" scene="corridor" terrain="rough" map_seed="8927906556529985682" trial_seeds="4767443568647160822">
    <genome version="2">
      <lrf orientation="250" range="210" threshold="44" />
      <horizontal>
        <mul>
          <cos>
            <sub>
              <segment_id />
              <add>
                <add>
                  <time />
                  <sub>
                    <segment_id />
                    <time />
                  </sub>
                </add>
                <sub>
                  <time />
                  <segment_id />
                </sub>
              </add>
            </sub>
          </cos>
          <sub>
            <segment_id />
            <add>
              <add>
                <time />
                <segment_id />
              </add>
              <sub>
                <time />
                <segment_id />
              </sub>
            </add>
          </sub>
        </mul>
      </horizontal>
      <vertical>
        <div>
          <time />
          <add>
            <div>
              <const value="0.8347427652319301" />
              <adf />
            </div>
            <mul>
              <div>
                <const value="0.8347427652319301" />
                <adf />
              </div>
              <div>
                <time />
                <const value="1.0215462407416234" />
              </div>
            </mul>
          </add>
        </div>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="1" fitness="114.11024726546522" generation="32" index="167" scene="corridor" terrain="rough" map_seed="2734810236736876153" trial_seeds="914658421259346375">
    <genome version="2">
      <lrf orientation="250" range="227" threshold="154" />
      <horizontal>
        <mul>
          <cos>
            <sub>
              <segment_id />
              <add>
                <add>
                  <time />
                  <sub>
                    <segment_id />
                    <time />
                  </sub>
                </add>
                <sub>
                  <time />
                  <segment_id />
                </sub>
              </add>
            </sub>
          </cos>
          <sub>
            <segment_id />
            <time />
          </sub>
        </mul>
      </horizontal>
      <vertical>
        <div>
          <time />
          <sub>
            <add>
              <mul>
                <div>
                  <lrf />
                  <adf />
                </div>
                <add>
                  <div>
                    <adf />
                    <segment_id />
                  </div>
                  <sub>
                    <mul>
                      <mul>
                        <div>
                          <adf />
                          <segment_id />
                        </div>
                        <div>
                          <adf />
                          <time />
                        </div>
                      </mul>
                      <mul>
                        <add>
                          <adf />
                          <segment_id />
                        </add>
                        <const value="1.0215462407416234" />
                      </mul>
                    </mul>
                    <const value="0.8347427652319301" />
                  </sub>
                </add>
              </mul>
              <mul>
                <div>
                  <const value="0.8347427652319301" />
                  <adf />
                </div>
                <div>
                  <time />
                  <const value="1.0215462407416234" />
                </div>
              </mul>
            </add>
            <sub>
              <adf />
              <add>
                <mul>
                  <div>
                    <const value="0.8347427652319301" />
                    <adf />
                  </div>
                  <add>
                    <sin>
                      <div>
                        <time />
                        <segment_id />
                      </div>
                    </sin>
                    <sub>
                      <mul>
                        <cos>
                          <time />
                        </cos>
                        <mul>
                          <sin>
                            <time />
                          </sin>
                          <sub>
                            <const value="1.080051971493761" />
                            <lrf />
                          </sub>
                        </mul>
                      </mul>
                      <div>
                        <lrf />
                        <pi />
                      </div>
                    </sub>
                  </add>
                </mul>
                <mul>
                  <div>
                    <const value="0.8347427652319301" />
                    <adf />
                  </div>
                  <div>
                    <time />
                    <const value="1.0215462407416234" />
                  </div>
                </mul>
              </add>
            </sub>
          </sub>
        </div>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="2" fitness="104.83441339176926" generation="17" index="100" scene="corridor" terrain="rough" map_seed="1824588010673687467" trial_seeds="6505462311962579755">
    <genome version="2">
      <lrf orientation="250" range="210" threshold="87" />
      <horizontal>
        <mul>
          <cos>
            <sub>
              <segment_id />
              <time />
            </sub>
          </cos>
          <cos>
            <cos>
              <add>
                <add>
                  <time />
                  <segment_id />
                </add>
                <sub>
                  <time />
                  <segment_id />
                </sub>
              </add>
            </cos>
          </cos>
        </mul>
      </horizontal>
      <vertical>
        <div>
          <time />
          <sub>
            <add>
              <mul>
                <div>
                  <const value="0.8347427652319301" />
                  <adf />
                </div>
                <sin>
                  <cos>
                    <const value="1.2165447409463028" />
                  </cos>
                </sin>
              </mul>
              <sub>
                <add>
                  <mul>
                    <div>
                      <const value="0.8347427652319301" />
                      <adf />
                    </div>
                    <div>
                      <time />
                      <const value="1.0215462407416234" />
                    </div>
                  </mul>
                  <add>
                    <mul>
                      <div>
                        <sub>
                          <pi />
                          <segment_id />
                        </sub>
                        <lrf />
                      </div>
                      <div>
                        <const value="0.8347427652319301" />
                        <adf />
                      </div>
                    </mul>
                    <const value="1.3736258310852223" />
                  </add>
                </add>
                <sub>
                  <add>
                    <cos>
                      <adf />
                    </cos>
                    <sin>
                      <time />
                    </sin>
                  </add>
                  <pi />
                </sub>
              </sub>
            </add>
            <sub>
              <add>
                <cos>
                  <adf />
                </cos>
                <sub>
                  <add>
                    <cos>
                      <adf />
                    </cos>
                    <sin>
                      <time />
                    </sin>
                  </add>
                  <pi />
                </sub>
              </add>
              <cos>
                <segment_id />
              </cos>
            </sub>
          </sub>
        </div>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="3" fitness="95.45265650102684" generation="32" index="146" scene="corridor" terrain="rough" map_seed="2734810236736876153" trial_seeds="914658421259346375">
    <genome version="2">
      <lrf orientation="250" range="210" threshold="76" />
      <horizontal>
        <mul>
          <cos>
            <sub>
              <segment_id />
              <add>
                <add>
                  <time />
                  <segment_id />
                </add>
                <sub>
                  <segment_id />
                  <add>
                    <add>
                      <time />
                      <segment_id />
                    </add>
                    <sub>
                      <time />
                      <segment_id />
                    </sub>
                  </add>
                </sub>
              </add>
            </sub>
          </cos>
          <segment_id />
        </mul>
      </horizontal>
      <vertical>
        <div>
          <time />
          <sub>
            <add>
              <mul>
                <div>
                  <const value="0.8347427652319301" />
                  <adf />
                </div>
                <add>
                  <sin>
                    <div>
                      <time />
                      <segment_id />
                    </div>
                  </sin>
                  <cos>
                    <adf />
                  </cos>
                </add>
              </mul>
              <mul>
                <div>
                  <const value="0.8347427652319301" />
                  <adf />
                </div>
                <div>
                  <time />
                  <const value="1.0215462407416234" />
                </div>
              </mul>
            </add>
            <sub>
              <segment_id />
              <div>
                <cos>
                  <const value="1.9043220189197292" />
                </cos>
                <sub>
                  <pi />
                  <const value="0.8003095504899964" />
                </sub>
              </div>
            </sub>
          </sub>
        </div>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="4" fitness="90.71901540688266" generation="29" index="2" scene="corridor" terrain="rough" map_seed="4388377495811939048" trial_seeds="8864586487160015129">
    <genome version="2">
      <lrf orientation="250" range="238" threshold="136" />
      <horizontal>
        <mul>
          <cos>
            <sub>
              <segment_id />
              <add>
                <add>
                  <time />
                  <segment_id />
                </add>
                <sub>
                  <time />
                  <segment_id />
                </sub>
              </add>
            </sub>
          </cos>
          <cos>
            <cos>
              <sub>
                <segment_id />
                <add>
                  <add>
                    <time />
                    <segment_id />
                  </add>
                  <sub>
                    <time />
                    <segment_id />
                  </sub>
                </add>
              </sub>
            </cos>
          </cos>
        </mul>
      </horizontal>
      <vertical>
        <div>
          <time />
          <sub>
            <add>
              <mul>
                <sin>
                  <time />
                </sin>
                <add>
                  <cos>
                    <adf />
                  </cos>
                  <sin>
                    <div>
                      <time />
                      <const value="1.0215462407416234" />
                    </div>
                  </sin>
                </add>
              </mul>
              <mul>
                <div>
                  <const value="0.8347427652319301" />
                  <adf />
                </div>
                <div>
                  <time />
                  <const value="1.0215462407416234" />
                </div>
              </mul>
            </add>
            <sub>
              <add>
                <cos>
                  <adf />
                </cos>
                <sin>
                  <time />
                </sin>
              </add>
              <const value="1.9281797892923112" />
            </sub>
          </sub>
        </div>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="5" fitness="88.5232432860153" generation="21" index="90" scene="corridor" terrain="rough" map_seed="6745886861625334663" trial_seeds="6295620064315609278">
    <genome version="2">
      <lrf orientation="250" range="210" threshold="87" />
      <horizontal>
        <mul>
          <cos>
            <sub>
              <segment_id />
              <add>
                <add>
                  <time />
                  <segment_id />
                </add>
                <add>
                  <time />
                  <segment_id />
                </add>
              </add>
            </sub>
          </cos>
          <cos>
            <cos>
              <sub>
                <segment_id />
                <add>
                  <cos>
                    <cos>
                      <lrf />
                    </cos>
                  </cos>
                  <sub>
                    <time />
                    <segment_id />
                  </sub>
                </add>
              </sub>
            </cos>
          </cos>
        </mul>
      </horizontal>
      <vertical>
        <div>
          <time />
          <sub>
            <add>
              <mul>
                <div>
                  <const value="0.8347427652319301" />
                  <adf />
                </div>
                <div>
                  <time />
                  <const value="1.0215462407416234" />
                </div>
              </mul>
              <sub>
                <pi />
                <const value="0.7277879580534066" />
              </sub>
            </add>
            <div>
              <lrf />
              <pi />
            </div>
          </sub>
        </div>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="6" fitness="88.06648646120429" generation="27" index="122" scene="corridor" terrain="rough" map_seed="4935841057815266489" trial_seeds="15232741834450747363">
    <genome version="2">
      <lrf orientation="250" range="210" threshold="76" />
      <horizontal>
        <mul>
          <cos>
            <sub>
              <segment_id />
              <add>
                <add>
                  <time />
                  <segment_id />
                </add>
                <sub>
                  <segment_id />
                  <add>
                    <add>
                      <time />
                      <segment_id />
                    </add>
                    <sub>
                      <time />
                      <segment_id />
                    </sub>
                  </add>
                </sub>
              </add>
            </sub>
          </cos>
          <cos>
            <cos>
              <sub>
                <segment_id />
                <add>
                  <add>
                    <time />
                    <segment_id />
                  </add>
                  <sub>
                    <time />
                    <segment_id />
                  </sub>
                </add>
              </sub>
            </cos>
          </cos>
        </mul>
      </horizontal>
      <vertical>
        <div>
          <time />
          <sub>
            <add>
              <mul>
                <div>
                  <const value="0.8347427652319301" />
                  <adf />
                </div>
                <add>
                  <sin>
                    <div>
                      <time />
                      <segment_id />
                    </div>
                  </sin>
                  <cos>
                    <adf />
                  </cos>
                </add>
              </mul>
              <mul>
                <div>
                  <const value="0.8347427652319301" />
                  <adf />
                </div>
                <div>
                  <time />
                  <const value="1.0215462407416234" />
                </div>
              </mul>
            </add>
            <sub>
              <segment_id />
              <div>
                <cos>
                  <const value="1.9043220189197292" />
                </cos>
                <sub>
                  <pi />
                  <const value="0.8003095504899964" />
                </sub>
              </div>
            </sub>
          </sub>
        </div>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="7" fitness="87.95975007519462" generation="21" index="174" scene="corridor" terrain="rough" map_seed="6745886861625334663" trial_seeds="6295620064315609278">
    <genome version="2">
      <lrf orientation="250" range="238" threshold="63" />
      <horizontal>
        <mul>
          <cos>
            <sub>
              <segment_id />
              <time />
            </sub>
          </cos>
          <cos>
            <cos>
              <time />
            </cos>
          </cos>
        </mul>
      </horizontal>
      <vertical>
        <div>
          <time />
          <sub>
            <add>
              <mul>
                <div>
                  <const value="0.8347427652319301" />
                  <adf />
                </div>
                <sin>
                  <cos>
                    <const value="1.2165447409463028" />
                  </cos>
                </sin>
              </mul>
              <sub>
                <add>
                  <mul>
                    <div>
                      <const value="0.8347427652319301" />
                      <adf />
                    </div>
                    <div>
                      <time />
                      <const value="1.0215462407416234" />
                    </div>
                  </mul>
                  <add>
                    <mul>
                      <div>
                        <sub>
                          <pi />
                          <segment_id />
                        </sub>
                        <lrf />
                      </div>
                      <div>
                        <const value="0.8347427652319301" />
                        <adf />
                      </div>
                    </mul>
                    <const value="1.3736258310852223" />
                  </add>
                </add>
                <sub>
                  <add>
                    <cos>
                      <adf />
                    </cos>
                    <add>
                      <cos>
                        <adf />
                      </cos>
                      <sin>
                        <time />
                      </sin>
                    </add>
                  </add>
                  <pi />
                </sub>
              </sub>
            </add>
            <sub>
              <add>
                <cos>
                  <adf />
                </cos>
                <sub>
                  <add>
                    <cos>
                      <adf />
                    </cos>
                    <sin>
                      <time />
                    </sin>
                  </add>
                  <pi />
                </sub>
              </add>
              <cos>
                <segment_id />
              </cos>
            </sub>
          </sub>
        </div>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="8" fitness="85.6916966410258" generation="30" index="133" scene="corridor" terrain="rough" map_seed="5267507508202017050" trial_seeds="13874560140062746018">
    <genome version="2">
      <lrf orientation="250" range="210" threshold="137" />
      <horizontal>
        <mul>
          <cos>
            <sub>
              <segment_id />
              <add>
                <add>
                  <time />
                  <sub>
                    <segment_id />
                    <time />
                  </sub>
                </add>
                <sub>
                  <time />
                  <segment_id />
                </sub>
              </add>
            </sub>
          </cos>
          <sub>
            <segment_id />
            <add>
              <add>
                <time />
                <segment_id />
              </add>
              <sub>
                <time />
                <segment_id />
              </sub>
            </add>
          </sub>
        </mul>
      </horizontal>
      <vertical>
        <div>
          <time />
          <sub>
            <add>
              <mul>
                <div>
                  <lrf />
                  <adf />
                </div>
                <add>
                  <div>
                    <adf />
                    <segment_id />
                  </div>
                  <cos>
                    <adf />
                  </cos>
                </add>
              </mul>
              <mul>
                <div>
                  <const value="0.8347427652319301" />
                  <adf />
                </div>
                <div>
                  <time />
                  <const value="1.0215462407416234" />
                </div>
              </mul>
            </add>
            <sub>
              <adf />
              <add>
                <mul>
                  <div>
                    <const value="0.8347427652319301" />
                    <adf />
                  </div>
                  <add>
                    <sin>
                      <div>
                        <time />
                        <segment_id />
                      </div>
                    </sin>
                    <sub>
                      <mul>
                        <cos>
                          <time />
                        </cos>
                        <mul>
                          <add>
                            <adf />
                            <segment_id />
                          </add>
                          <sub>
                            <const value="1.080051971493761" />
                            <lrf />
                          </sub>
                        </mul>
                      </mul>
                      <div>
                        <lrf />
                        <pi />
                      </div>
                    </sub>
                  </add>
                </mul>
                <mul>
                  <div>
                    <const value="0.8347427652319301" />
                    <adf />
                  </div>
                  <div>
                    <time />
                    <const value="1.0215462407416234" />
                  </div>
                </mul>
              </add>
            </sub>
          </sub>
        </div>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="9" fitness="85.26824519198945" generation="35" index="91" scene="corridor" terrain="rough" map_seed="593168912381566019" trial_seeds="7213064367297980055">
    <genome version="2">
      <lrf orientation="250" range="8" threshold="44" />
      <horizontal>
        <mul>
          <cos>
            <sub>
              <segment_id />
              <add>
                <add>
                  <time />
                  <segment_id />
                </add>
                <add>
                  <time />
                  <segment_id />
                </add>
              </add>
            </sub>
          </cos>
          <cos>
            <cos>
              <sub>
                <segment_id />
                <cos>
                  <sub>
                    <sub>
                      <time />
                      <segment_id />
                    </sub>
                    <add>
                      <add>
                        <time />
                        <segment_id />
                      </add>
                      <sub>
                        <segment_id />
                        <cos>
                          <add>
                            <time />
                            <segment_id />
                          </add>
                        </cos>
                      </sub>
                    </add>
                  </sub>
                </cos>
              </sub>
            </cos>
          </cos>
        </mul>
      </horizontal>
      <vertical>
        <div>
          <time />
          <mul>
            <div>
              <const value="0.8347427652319301" />
              <adf />
            </div>
            <div>
              <time />
              <const value="1.0215462407416234" />
            </div>
          </mul>
        </div>
      </vertical>
    </genome>
  </entry>
</hall_of_fame>
