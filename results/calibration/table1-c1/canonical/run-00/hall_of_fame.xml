<?xml version="1.0" encoding="UTF-8"?>
<hall_of_fame version="1" size="10" aggregate="mean">
  <entry stage="2" rank="0" fitness="75.6769501038714" generation="79" index="183" scene="corridor" terrain="rough" map_seed="6272646512511011509" trial_seeds="3108741050525565436">
    <genome version="2">
      <lrf orientation="70" range="109" threshold="125" />
      <horizontal>
        <sub>
          <mul>
            <sin>
              <segment_id />
            </sin>
            <cos>
              <segment_id />
            </cos>
          </mul>
          <mul>
            <div>
              <lrf />
              <pi />
            </div>
            <sub>
              <add>
                <mul>
                  <time />
                  <time />
                </mul>
                <sub>
                  <sub>
                    <mul>
                      <div>
                        <lrf />
                        <pi />
                      </div>
                      <mul>
                        <div>
                          <lrf />
                          <pi />
                        </div>
                        <add>
                          <cos>
                            <sin>
                              <lrf />
                            </sin>
                          </cos>
                          <add>
                            <mul>
                              <sin>
                                <lrf />
                              </sin>
                              <add>
                                <pi />
                                <time />
                              </add>
                            </mul>
                            <mul>
                              <const value="1.7485934015424407" />
                              <pi />
                            </mul>
                          </add>
                        </add>
                      </mul>
                    </mul>
                    <cos>
                      <time />
                    </cos>
                  </sub>
                  <sin>
                    <sin>
                      <segment_id />
                    </sin>
                  </sin>
                </sub>
              </add>
              <add>
                <cos>
                  <mul>
                    <mul>
                      <lrf />
                      <add>
                        <pi />
                        <lrf />
                      </add>
                    </mul>
                    <sub>
                      <time />
                      <lrf />
                    </sub>
                  </mul>
                </cos>
                <sub>
                  <mul>
                    <lrf />
                    <cos>
                      <segment_id />
                    </cos>
                  </mul>
                  <mul>
                    <div>
                      <lrf />
                      <pi />
                    </div>
                    <add>
                      <sub>
                        <time />
                        <lrf />
                      </sub>
                      <div>
                        <lrf />
                        <segment_id />
                      </div>
                    </add>
                  </mul>
                </sub>
              </add>
            </sub>
          </mul>
        </sub>
      </horizontal>
      <vertical>
        <sin>
          <add>
            <segment_id />
            <time />
          </add>
        </sin>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="1" fitness="72.04640563453054" generation="52" index="17" scene="corridor" terrain="rough" map_seed="800745247783700815" trial_seeds="8156230898773953046">
    <genome version="2">
      <lrf orientation="70" range="185" threshold="146" />
      <horizontal>
        <sub>
          <mul>
            <sub>
              <add>
                <div>
                  <lrf />
                  <segment_id />
                </div>
                <const value="0.643412535439619" />
              </add>
              <lrf />
            </sub>
            <cos>
              <segment_id />
            </cos>
          </mul>
          <mul>
            <div>
              <lrf />
              <pi />
            </div>
            <add>
              <cos>
                <sub>
                  <add>
                    <div>
                      <lrf />
                      <segment_id />
                    </div>
                    <const value="0.643412535439619" />
                  </add>
                  <lrf />
                </sub>
              </cos>
              <mul>
                <sub>
                  <mul>
                    <div>
                      <lrf />
                      <pi />
                    </div>
                    <add>
                      <cos>
                        <sin>
                          <lrf />
                        </sin>
                      </cos>
                      <add>
                        <mul>
                          <time />
                          <add>
                            <pi />
                            <time />
                          </add>
                        </mul>
                        <mul>
                          <const value="1.7485934015424407" />
                          <pi />
                        </mul>
                      </add>
                    </add>
                  </mul>
                  <sin>
                    <lrf />
                  </sin>
                </sub>
                <div>
                  <segment_id />
                  <const value="1.6320790066103101" />
                </div>
              </mul>
            </add>
          </mul>
        </sub>
      </horizontal>
      <vertical>
        <sin>
          <sin>
            <add>
              <segment_id />
              <time />
            </add>
          </sin>
        </sin>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="2" fitness="70.89045819903687" generation="5" index="192" scene="corridor" terrain="smooth" map_seed="1" trial_seeds="6543434189609928795">
    <genome version="2">
      <lrf orientation="244" range="161" threshold="146" />
      <horizontal>
        <sub>
          <lrf />
          <const value="0.23388286304515016" />
        </sub>
      </horizontal>
      <vertical>
        <sin>
          <add>
            <segment_id />
            <time />
          </add>
        </sin>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="3" fitness="69.80030905385031" generation="59" index="17" scene="corridor" terrain="rough" map_seed="7327995894416834201" trial_seeds="15262943877418595816">
    <genome version="2">
      <lrf orientation="70" range="250" threshold="125" />
      <horizontal>
        <sub>
          <mul>
            <sin>
              <segment_id />
            </sin>
            <cos>
              <segment_id />
            </cos>
          </mul>
          <mul>
            <div>
              <lrf />
              <pi />
            </div>
            <add>
              <sub>
                <time />
                <lrf />
              </sub>
              <mul>
                <sub>
                  <mul>
                    <div>
                      <lrf />
                      <pi />
                    </div>
                    <add>
                      <cos>
                        <sin>
                          <lrf />
                        </sin>
                      </cos>
                      <add>
                        <mul>
                          <div>
                            <lrf />
                            <pi />
                          </div>
                          <add>
                            <cos>
                              <sin>
                                <lrf />
                              </sin>
                            </cos>
                            <add>
                              <mul>
                                <time />
                                <add>
                                  <pi />
                                  <time />
                                </add>
                              </mul>
                              <mul>
                                <mul>
                                  <div>
                                    <sin>
                                      <add>
                                        <pi />
                                        <lrf />
                                      </add>
                                    </sin>
                                    <pi />
                                  </div>
                                  <add>
                                    <cos>
                                      <sin>
                                        <lrf />
                                      </sin>
                                    </cos>
                                    <add>
                                      <mul>
                                        <div>
                                          <lrf />
                                          <pi />
                                        </div>
                                        <pi />
                                      </mul>
                                      <div>
                                        <lrf />
                                        <pi />
                                      </div>
                                    </add>
                                  </add>
                                </mul>
                                <pi />
                              </mul>
                            </add>
                          </add>
                        </mul>
                        <mul>
                          <sub>
                            <add>
                              <mul>
                                <time />
                                <time />
                              </mul>
                              <cos>
                                <lrf />
                              </cos>
                            </add>
                            <add>
                              <div>
                                <lrf />
                                <pi />
                              </div>
                              <sub>
                                <mul>
                                  <lrf />
                                  <cos>
                                    <segment_id />
                                  </cos>
                                </mul>
                                <mul>
                                  <div>
                                    <lrf />
                                    <pi />
                                  </div>
                                  <add>
                                    <sub>
                                      <time />
                                      <lrf />
                                    </sub>
                                    <div>
                                      <lrf />
                                      <segment_id />
                                    </div>
                                  </add>
                                </mul>
                              </sub>
                            </add>
                          </sub>
                          <pi />
                        </mul>
                      </add>
                    </add>
                  </mul>
                  <sin>
                    <sub>
                      <sub>
                        <cos>
                          <const value="0.5016833967732657" />
                        </cos>
                        <cos>
                          <time />
                        </cos>
                      </sub>
                      <sin>
                        <add>
                          <pi />
                          <lrf />
                        </add>
                      </sin>
                    </sub>
                  </sin>
                </sub>
                <div>
                  <segment_id />
                  <const value="1.6320790066103101" />
                </div>
              </mul>
            </add>
          </mul>
        </sub>
      </horizontal>
      <vertical>
        <sin>
          <add>
            <segment_id />
            <time />
          </add>
        </sin>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="4" fitness="65.45743044935465" generation="5" index="118" scene="corridor" terrain="smooth" map_seed="1" trial_seeds="6543434189609928795">
    <genome version="2">
      <lrf orientation="19" range="190" threshold="47" />
      <horizontal>
        <cos>
          <mul>
            <mul>
              <pi />
              <add>
                <segment_id />
                <segment_id />
              </add>
            </mul>
            <add>
              <mul>
                <lrf />
                <const value="0.1822535181995415" />
              </mul>
              <cos>
                <lrf />
              </cos>
            </add>
          </mul>
        </cos>
      </horizontal>
      <vertical>
        <sin>
          <cos>
            <add>
              <div>
                <lrf />
                <pi />
              </div>
              <sub>
                <time />
                <segment_id />
              </sub>
            </add>
          </cos>
        </sin>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="5" fitness="63.95766972953302" generation="79" index="147" scene="corridor" terrain="rough" map_seed="6272646512511011509" trial_seeds="3108741050525565436">
    <genome version="2">
      <lrf orientation="70" range="100" threshold="146" />
      <horizontal>
        <sub>
          <mul>
            <sin>
              <segment_id />
            </sin>
            <cos>
              <segment_id />
            </cos>
          </mul>
          <mul>
            <div>
              <lrf />
              <pi />
            </div>
            <add>
              <sub>
                <time />
                <lrf />
              </sub>
              <mul>
                <sub>
                  <mul>
                    <div>
                      <lrf />
                      <pi />
                    </div>
                    <add>
                      <cos>
                        <sin>
                          <lrf />
                        </sin>
                      </cos>
                      <add>
                        <mul>
                          <div>
                            <lrf />
                            <pi />
                          </div>
                          <add>
                            <cos>
                              <sin>
                                <lrf />
                              </sin>
                            </cos>
                            <add>
                              <mul>
                                <time />
                                <add>
                                  <pi />
                                  <time />
                                </add>
                              </mul>
                              <mul>
                                <mul>
                                  <div>
                                    <sin>
                                      <segment_id />
                                    </sin>
                                    <pi />
                                  </div>
                                  <add>
                                    <cos>
                                      <sin>
                                        <lrf />
                                      </sin>
                                    </cos>
                                    <add>
                                      <mul>
                                        <div>
                                          <lrf />
                                          <pi />
                                        </div>
                                        <pi />
                                      </mul>
                                      <div>
                                        <lrf />
                                        <pi />
                                      </div>
                                    </add>
                                  </add>
                                </mul>
                                <pi />
                              </mul>
                            </add>
                          </add>
                        </mul>
                        <add>
                          <div>
                            <mul>
                              <pi />
                              <time />
                            </mul>
                            <add>
                              <time />
                              <add>
                                <pi />
                                <lrf />
                              </add>
                            </add>
                          </div>
                          <div>
                            <time />
                            <time />
                          </div>
                        </add>
                      </add>
                    </add>
                  </mul>
                  <sin>
                    <sub>
                      <sub>
                        <cos>
                          <const value="0.5016833967732657" />
                        </cos>
                        <cos>
                          <time />
                        </cos>
                      </sub>
                      <sin>
                        <add>
                          <pi />
                          <lrf />
                        </add>
                      </sin>
                    </sub>
                  </sin>
                </sub>
                <div>
                  <segment_id />
                  <const value="1.6320790066103101" />
                </div>
              </mul>
            </add>
          </mul>
        </sub>
      </horizontal>
      <vertical>
        <sin>
          <add>
            <segment_id />
            <time />
          </add>
        </sin>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="6" fitness="63.895089303738196" generation="57" index="10" scene="corridor" terrain="rough" map_seed="2544364655202459647" trial_seeds="15501858307293624987">
    <genome version="2">
      <lrf orientation="70" range="250" threshold="146" />
      <horizontal>
        <sub>
          <mul>
            <sin>
              <segment_id />
            </sin>
            <cos>
              <segment_id />
            </cos>
          </mul>
          <mul>
            <div>
              <lrf />
              <pi />
            </div>
            <add>
              <cos>
                <sub>
                  <pi />
                  <time />
                </sub>
              </cos>
              <mul>
                <sub>
                  <mul>
                    <add>
                      <add>
                        <sub>
                          <time />
                          <mul>
                            <div>
                              <lrf />
                              <pi />
                            </div>
                            <mul>
                              <time />
                              <add>
                                <pi />
                                <time />
                              </add>
                            </mul>
                          </mul>
                        </sub>
                        <mul>
                          <sub>
                            <mul>
                              <sin>
                                <div>
                                  <div>
                                    <sub>
                                      <pi />
                                      <time />
                                    </sub>
                                    <pi />
                                  </div>
                                  <sin>
                                    <sub>
                                      <sin>
                                        <add>
                                          <const value="1.276360857561284" />
                                          <const value="0.2566273311720635" />
                                        </add>
                                      </sin>
                                      <mul>
                                        <sub>
                                          <time />
                                          <lrf />
                                        </sub>
                                        <add>
                                          <pi />
                                          <lrf />
                                        </add>
                                      </mul>
                                    </sub>
                                  </sin>
                                </div>
                              </sin>
                              <sub>
                                <add>
                                  <div>
                                    <lrf />
                                    <segment_id />
                                  </div>
                                  <const value="0.643412535439619" />
                                </add>
                                <lrf />
                              </sub>
                            </mul>
                            <sin>
                              <sub>
                                <sub>
                                  <add>
                                    <pi />
                                    <time />
                                  </add>
                                  <cos>
                                    <time />
                                  </cos>
                                </sub>
                                <sin>
                                  <add>
                                    <pi />
                                    <lrf />
                                  </add>
                                </sin>
                              </sub>
                            </sin>
                          </sub>
                          <div>
                            <segment_id />
                            <const value="1.6320790066103101" />
                          </div>
                        </mul>
                      </add>
                      <mul>
                        <const value="1.7485934015424407" />
                        <pi />
                      </mul>
                    </add>
                    <add>
                      <cos>
                        <sin>
                          <lrf />
                        </sin>
                      </cos>
                      <add>
                        <mul>
                          <time />
                          <add>
                            <pi />
                            <time />
                          </add>
                        </mul>
                        <mul>
                          <const value="1.7485934015424407" />
                          <pi />
                        </mul>
                      </add>
                    </add>
                  </mul>
                  <sin>
                    <sub>
                      <sub>
                        <cos>
                          <const value="0.5016833967732657" />
                        </cos>
                        <cos>
                          <time />
                        </cos>
                      </sub>
                      <sin>
                        <add>
                          <pi />
                          <lrf />
                        </add>
                      </sin>
                    </sub>
                  </sin>
                </sub>
                <div>
                  <segment_id />
                  <const value="1.6320790066103101" />
                </div>
              </mul>
            </add>
          </mul>
        </sub>
      </horizontal>
      <vertical>
        <sin>
          <sin>
            <add>
              <segment_id />
              <time />
            </add>
          </sin>
        </sin>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="7" fitness="62.613367261496116" generation="45" index="176" scene="corridor" terrain="rough" map_seed="1565684891924778043" trial_seeds="2914086988291456970">
    <genome version="2">
      <lrf orientation="70" range="1" threshold="125" />
      <horizontal>
        <sub>
          <mul>
            <sin>
              <segment_id />
            </sin>
            <cos>
              <segment_id />
            </cos>
          </mul>
          <mul>
            <div>
              <lrf />
              <pi />
            </div>
            <add>
              <sub>
                <time />
                <lrf />
              </sub>
              <mul>
                <sub>
                  <mul>
                    <div>
                      <lrf />
                      <pi />
                    </div>
                    <add>
                      <cos>
                        <sin>
                          <lrf />
                        </sin>
                      </cos>
                      <add>
                        <mul>
                          <div>
                            <lrf />
                            <pi />
                          </div>
                          <pi />
                        </mul>
                        <mul>
                          <const value="1.7485934015424407" />
                          <pi />
                        </mul>
                      </add>
                    </add>
                  </mul>
                  <sin>
                    <sub>
                      <sub>
                        <cos>
                          <const value="0.5016833967732657" />
                        </cos>
                        <cos>
                          <time />
                        </cos>
                      </sub>
                      <sin>
                        <add>
                          <pi />
                          <lrf />
                        </add>
                      </sin>
                    </sub>
                  </sin>
                </sub>
                <div>
                  <segment_id />
                  <const value="1.6320790066103101" />
                </div>
              </mul>
            </add>
          </mul>
        </sub>
      </horizontal>
      <vertical>
        <sin>
          <add>
            <segment_id />
            <time />
          </add>
        </sin>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="8" fitness="62.59203574710893" generation="78" index="136" scene="corridor" terrain="rough" map_seed="2426661709826186003" trial_seeds="2528526023814881196">
    <genome version="2">
      <lrf orientation="70" range="250" threshold="146" />
      <horizontal>
        <sub>
          <mul>
            <sin>
              <segment_id />
            </sin>
            <cos>
              <segment_id />
            </cos>
          </mul>
          <mul>
            <div>
              <lrf />
              <pi />
            </div>
            <sub>
              <add>
                <mul>
                  <time />
                  <time />
                </mul>
                <sub>
                  <sub>
                    <cos>
                      <const value="0.5016833967732657" />
                    </cos>
                    <cos>
                      <time />
                    </cos>
                  </sub>
                  <sin>
                    <sin>
                      <segment_id />
                    </sin>
                  </sin>
                </sub>
              </add>
              <add>
                <cos>
                  <mul>
                    <sub>
                      <add>
                        <div>
                          <lrf />
                          <segment_id />
                        </div>
                        <const value="0.643412535439619" />
                      </add>
                      <lrf />
                    </sub>
                    <sub>
                      <time />
                      <lrf />
                    </sub>
                  </mul>
                </cos>
                <sub>
                  <mul>
                    <lrf />
                    <cos>
                      <segment_id />
                    </cos>
                  </mul>
                  <time />
                </sub>
              </add>
            </sub>
          </mul>
        </sub>
      </horizontal>
      <vertical>
        <sin>
          <add>
            <segment_id />
            <time />
          </add>
        </sin>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="9" fitness="62.589513823877574" generation="48" index="50" scene="corridor" terrain="rough" map_seed="5405141949304278766" trial_seeds="11353028646600309881">
    <genome version="2">
      <lrf orientation="70" range="250" threshold="125" />
      <horizontal>
        <sub>
          <mul>
            <sin>
              <segment_id />
            </sin>
            <cos>
              <segment_id />
            </cos>
          </mul>
          <mul>
            <div>
              <lrf />
              <pi />
            </div>
            <add>
              <sub>
                <time />
                <lrf />
              </sub>
              <mul>
                <sub>
                  <mul>
                    <div>
                      <lrf />
                      <pi />
                    </div>
                    <add>
                      <cos>
                        <sin>
                          <lrf />
                        </sin>
                      </cos>
                      <add>
                        <mul>
                          <div>
                            <lrf />
                            <pi />
                          </div>
                          <add>
                            <mul>
                              <sub>
                                <time />
                                <lrf />
                              </sub>
                              <add>
                                <pi />
                                <lrf />
                              </add>
                            </mul>
                            <add>
                              <mul>
                                <time />
                                <add>
                                  <pi />
                                  <time />
                                </add>
                              </mul>
                              <mul>
                                <const value="1.7485934015424407" />
                                <pi />
                              </mul>
                            </add>
                          </add>
                        </mul>
                        <mul>
                          <const value="1.7485934015424407" />
                          <pi />
                        </mul>
                      </add>
                    </add>
                  </mul>
                  <sin>
                    <sub>
                      <sub>
                        <cos>
                          <const value="0.5016833967732657" />
                        </cos>
                        <cos>
                          <time />
                        </cos>
                      </sub>
                      <sin>
                        <add>
                          <pi />
                          <lrf />
                        </add>
                      </sin>
                    </sub>
                  </sin>
                </sub>
                <div>
                  <segment_id />
                  <const value="1.6320790066103101" />
                </div>
              </mul>
            </add>
          </mul>
        </sub>
      </horizontal>
      <vertical>
        <sin>
          <sin>
            <add>
              <segment_id />
              <time />
            </add>
          </sin>
        </sin>
      </vertical>
    </genome>
  </entry>
</hall_of_fame>
