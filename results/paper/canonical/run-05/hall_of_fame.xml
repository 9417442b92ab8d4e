<?xml version="1.0" encoding="UTF-8"?>
<hall_of_fame version="1" size="10" aggregate="mean">
  <entry stage="2" rank="0" fitness="91.59068285425587" generation="38" index="6" scene="corridor" terrain="rough" map_seed="7214763561804404895" trial_seeds="16683487964914168385">
    <genome version="2">
      <lrf orientation="63" range="255" threshold="84" />
      <horizontal>
        <cos>
          <sub>
            <time />
            <segment_id />
          </sub>
        </cos>
      </horizontal>
      <vertical>
        <add>
          <sub>
            <sub>
              <cos>
                <sub>
                  <lrf />
                  <lrf />
                </sub>
              </cos>
              <div>
                <segment_id />
                <lrf />
              </div>
            </sub>
            <mul>
              <sub>
                <const value="1.3107493587913008" />
                <lrf />
              </sub>
              <add>
                <div>
                  <time />
                  <adf />
                </div>
                <cos>
                  <time />
                </cos>
              </add>
            </mul>
          </sub>
          <cos>
            <add>
              <div>
                <add>
                  <pi />
                  <add>
                    <const value="1.8101515272224695" />
                    <lrf />
                  </add>
                </add>
                <sin>
                  <adf />
                </sin>
              </div>
              <sin>
                <pi />
              </sin>
            </add>
          </cos>
        </add>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="1" fitness="91.59068285425587" generation="38" index="13" scene="corridor" terrain="rough" map_seed="7214763561804404895" trial_seeds="16683487964914168385">
    <genome version="2">
      <lrf orientation="63" range="255" threshold="84" />
      <horizontal>
        <cos>
          <sub>
            <time />
            <segment_id />
          </sub>
        </cos>
      </horizontal>
      <vertical>
        <add>
          <sub>
            <sub>
              <cos>
                <sub>
                  <lrf />
                  <lrf />
                </sub>
              </cos>
              <div>
                <segment_id />
                <lrf />
              </div>
            </sub>
            <mul>
              <sub>
                <const value="1.3107493587913008" />
                <lrf />
              </sub>
              <add>
                <div>
                  <time />
                  <adf />
                </div>
                <cos>
                  <time />
                </cos>
              </add>
            </mul>
          </sub>
          <cos>
            <add>
              <div>
                <add>
                  <pi />
                  <add>
                    <const value="1.8101515272224695" />
                    <lrf />
                  </add>
                </add>
                <sin>
                  <adf />
                </sin>
              </div>
              <sub>
                <lrf />
                <lrf />
              </sub>
            </add>
          </cos>
        </add>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="2" fitness="88.11543814577475" generation="49" index="22" scene="corridor" terrain="rough" map_seed="7173878778095071536" trial_seeds="17289855830185010296">
    <genome version="2">
      <lrf orientation="63" range="211" threshold="84" />
      <horizontal>
        <cos>
          <sub>
            <mul>
              <sub>
                <cos>
                  <div>
                    <time />
                    <add>
                      <cos>
                        <sub>
                          <cos>
                            <sub>
                              <sub>
                                <mul>
                                  <mul>
                                    <mul>
                                      <const value="0.7581973675461087" />
                                      <lrf />
                                    </mul>
                                    <div>
                                      <lrf />
                                      <time />
                                    </div>
                                  </mul>
                                  <div>
                                    <lrf />
                                    <time />
                                  </div>
                                </mul>
                                <sub>
                                  <time />
                                  <segment_id />
                                </sub>
                              </sub>
                              <sub>
                                <time />
                                <segment_id />
                              </sub>
                            </sub>
                          </cos>
                          <time />
                        </sub>
                      </cos>
                      <cos>
                        <sub>
                          <lrf />
                          <cos>
                            <time />
                          </cos>
                        </sub>
                      </cos>
                    </add>
                  </div>
                </cos>
                <cos>
                  <const value="1.1038394129381817" />
                </cos>
              </sub>
              <div>
                <lrf />
                <time />
              </div>
            </mul>
            <sub>
              <time />
              <segment_id />
            </sub>
          </sub>
        </cos>
      </horizontal>
      <vertical>
        <adf />
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="3" fitness="84.39488025514812" generation="39" index="44" scene="corridor" terrain="rough" map_seed="3921389251373640629" trial_seeds="11584729760872927895">
    <genome version="2">
      <lrf orientation="63" range="255" threshold="138" />
      <horizontal>
        <cos>
          <sub>
            <mul>
              <sub>
                <cos>
                  <sub>
                    <cos>
                      <const value="1.6246815209848324" />
                    </cos>
                    <cos>
                      <const value="1.1038394129381817" />
                    </cos>
                  </sub>
                </cos>
                <cos>
                  <const value="1.1038394129381817" />
                </cos>
              </sub>
              <div>
                <lrf />
                <time />
              </div>
            </mul>
            <sub>
              <time />
              <segment_id />
            </sub>
          </sub>
        </cos>
      </horizontal>
      <vertical>
        <div>
          <time />
          <adf />
        </div>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="4" fitness="84.10084606445356" generation="49" index="111" scene="corridor" terrain="rough" map_seed="7173878778095071536" trial_seeds="17289855830185010296">
    <genome version="2">
      <lrf orientation="63" range="255" threshold="84" />
      <horizontal>
        <cos>
          <sub>
            <sub>
              <mul>
                <cos>
                  <segment_id />
                </cos>
                <div>
                  <lrf />
                  <time />
                </div>
              </mul>
              <mul>
                <cos>
                  <div>
                    <time />
                    <add>
                      <cos>
                        <sub>
                          <time />
                          <mul>
                            <const value="0.7581973675461087" />
                            <lrf />
                          </mul>
                        </sub>
                      </cos>
                      <cos>
                        <sub>
                          <lrf />
                          <sub>
                            <time />
                            <segment_id />
                          </sub>
                        </sub>
                      </cos>
                    </add>
                  </div>
                </cos>
                <div>
                  <lrf />
                  <sub>
                    <mul>
                      <div>
                        <cos>
                          <const value="1.1038394129381817" />
                        </cos>
                        <time />
                      </div>
                      <div>
                        <lrf />
                        <cos>
                          <time />
                        </cos>
                      </div>
                    </mul>
                    <sub>
                      <time />
                      <segment_id />
                    </sub>
                  </sub>
                </div>
              </mul>
            </sub>
            <sub>
              <time />
              <sub>
                <mul>
                  <add>
                    <cos>
                      <segment_id />
                    </cos>
                    <cos>
                      <sub>
                        <lrf />
                        <sub>
                          <time />
                          <segment_id />
                        </sub>
                      </sub>
                    </cos>
                  </add>
                  <div>
                    <lrf />
                    <time />
                  </div>
                </mul>
                <sub>
                  <time />
                  <segment_id />
                </sub>
              </sub>
            </sub>
          </sub>
        </cos>
      </horizontal>
      <vertical>
        <add>
          <sub>
            <sub>
              <div>
                <time />
                <adf />
              </div>
              <sub>
                <sub>
                  <cos>
                    <sin>
                      <div>
                        <segment_id />
                        <lrf />
                      </div>
                    </sin>
                  </cos>
                  <mul>
                    <sub>
                      <const value="1.3107493587913008" />
                      <lrf />
                    </sub>
                    <cos>
                      <segment_id />
                    </cos>
                  </mul>
                </sub>
                <mul>
                  <sub>
                    <const value="1.3107493587913008" />
                    <lrf />
                  </sub>
                  <add>
                    <div>
                      <time />
                      <adf />
                    </div>
                    <cos>
                      <time />
                    </cos>
                  </add>
                </mul>
              </sub>
            </sub>
            <mul>
              <sub>
                <const value="1.3107493587913008" />
                <lrf />
              </sub>
              <cos>
                <segment_id />
              </cos>
            </mul>
          </sub>
          <div>
            <time />
            <adf />
          </div>
        </add>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="5" fitness="83.45315725432361" generation="56" index="10" scene="corridor" terrain="rough" map_seed="7312130552720263509" trial_seeds="14815654626511567558">
    <genome version="2">
      <lrf orientation="63" range="255" threshold="84" />
      <horizontal>
        <cos>
          <sub>
            <sub>
              <div>
                <sub>
                  <time />
                  <segment_id />
                </sub>
                <sub>
                  <time />
                  <sin>
                    <add>
                      <cos>
                        <cos>
                          <time />
                        </cos>
                      </cos>
                      <add>
                        <mul>
                          <mul>
                            <const value="0.7581973675461087" />
                            <lrf />
                          </mul>
                          <cos>
                            <mul>
                              <cos>
                                <segment_id />
                              </cos>
                              <time />
                            </mul>
                          </cos>
                        </mul>
                        <cos>
                          <sub>
                            <lrf />
                            <sub>
                              <time />
                              <pi />
                            </sub>
                          </sub>
                        </cos>
                      </add>
                    </add>
                  </sin>
                </sub>
              </div>
              <time />
            </sub>
            <sub>
              <time />
              <segment_id />
            </sub>
          </sub>
        </cos>
      </horizontal>
      <vertical>
        <sub>
          <lrf />
          <add>
            <sub>
              <sub>
                <cos>
                  <sub>
                    <lrf />
                    <lrf />
                  </sub>
                </cos>
                <sub>
                  <sub>
                    <cos>
                      <sub>
                        <sub>
                          <cos>
                            <sub>
                              <lrf />
                              <lrf />
                            </sub>
                          </cos>
                          <sub>
                            <sub>
                              <cos>
                                <sub>
                                  <lrf />
                                  <lrf />
                                </sub>
                              </cos>
                              <div>
                                <segment_id />
                                <lrf />
                              </div>
                            </sub>
                            <add>
                              <div>
                                <add>
                                  <pi />
                                  <add>
                                    <const value="1.8101515272224695" />
                                    <lrf />
                                  </add>
                                </add>
                                <sin>
                                  <adf />
                                </sin>
                              </div>
                              <sin>
                                <pi />
                              </sin>
                            </add>
                          </sub>
                        </sub>
                        <mul>
                          <div>
                            <time />
                            <adf />
                          </div>
                          <cos>
                            <segment_id />
                          </cos>
                        </mul>
                      </sub>
                    </cos>
                    <div>
                      <segment_id />
                      <lrf />
                    </div>
                  </sub>
                  <cos>
                    <add>
                      <div>
                        <div>
                          <lrf />
                          <sin>
                            <adf />
                          </sin>
                        </div>
                        <segment_id />
                      </div>
                      <sin>
                        <pi />
                      </sin>
                    </add>
                  </cos>
                </sub>
              </sub>
              <mul>
                <sub>
                  <const value="1.3107493587913008" />
                  <lrf />
                </sub>
                <add>
                  <div>
                    <div>
                      <pi />
                      <pi />
                    </div>
                    <segment_id />
                  </div>
                  <sin>
                    <pi />
                  </sin>
                </add>
              </mul>
            </sub>
            <div>
              <time />
              <adf />
            </div>
          </add>
        </sub>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="6" fitness="83.38663391075863" generation="55" index="115" scene="corridor" terrain="rough" map_seed="5691586424887934493" trial_seeds="12101175719913522645">
    <genome version="2">
      <lrf orientation="63" range="255" threshold="84" />
      <horizontal>
        <cos>
          <sub>
            <sub>
              <mul>
                <cos>
                  <segment_id />
                </cos>
                <div>
                  <lrf />
                  <time />
                </div>
              </mul>
              <mul>
                <cos>
                  <div>
                    <time />
                    <add>
                      <cos>
                        <sub>
                          <sub>
                            <time />
                            <pi />
                          </sub>
                          <mul>
                            <const value="0.7581973675461087" />
                            <lrf />
                          </mul>
                        </sub>
                      </cos>
                      <cos>
                        <sub>
                          <sub>
                            <lrf />
                            <sub>
                              <time />
                              <segment_id />
                            </sub>
                          </sub>
                          <sub>
                            <cos>
                              <const value="1.6246815209848324" />
                            </cos>
                            <cos>
                              <const value="1.1038394129381817" />
                            </cos>
                          </sub>
                        </sub>
                      </cos>
                    </add>
                  </div>
                </cos>
                <div>
                  <lrf />
                  <sub>
                    <time />
                    <segment_id />
                  </sub>
                </div>
              </mul>
            </sub>
            <sub>
              <time />
              <segment_id />
            </sub>
          </sub>
        </cos>
      </horizontal>
      <vertical>
        <add>
          <sub>
            <sub>
              <cos>
                <sub>
                  <lrf />
                  <lrf />
                </sub>
              </cos>
              <sub>
                <sub>
                  <cos>
                    <sub>
                      <sub>
                        <cos>
                          <sub>
                            <lrf />
                            <lrf />
                          </sub>
                        </cos>
                        <sub>
                          <add>
                            <mul>
                              <pi />
                              <mul>
                                <cos>
                                  <add>
                                    <div>
                                      <segment_id />
                                      <segment_id />
                                    </div>
                                    <sin>
                                      <pi />
                                    </sin>
                                  </add>
                                </cos>
                                <cos>
                                  <div>
                                    <time />
                                    <adf />
                                  </div>
                                </cos>
                              </mul>
                            </mul>
                            <const value="0.3900457469989309" />
                          </add>
                          <add>
                            <div>
                              <add>
                                <pi />
                                <add>
                                  <const value="1.8101515272224695" />
                                  <lrf />
                                </add>
                              </add>
                              <adf />
                            </div>
                            <sin>
                              <pi />
                            </sin>
                          </add>
                        </sub>
                      </sub>
                      <mul>
                        <sub>
                          <const value="1.3107493587913008" />
                          <lrf />
                        </sub>
                        <cos>
                          <segment_id />
                        </cos>
                      </mul>
                    </sub>
                  </cos>
                  <div>
                    <segment_id />
                    <lrf />
                  </div>
                </sub>
                <cos>
                  <add>
                    <div>
                      <div>
                        <lrf />
                        <adf />
                      </div>
                      <segment_id />
                    </div>
                    <sin>
                      <pi />
                    </sin>
                  </add>
                </cos>
              </sub>
            </sub>
            <mul>
              <sub>
                <const value="1.3107493587913008" />
                <lrf />
              </sub>
              <add>
                <div>
                  <div>
                    <pi />
                    <pi />
                  </div>
                  <segment_id />
                </div>
                <sin>
                  <pi />
                </sin>
              </add>
            </mul>
          </sub>
          <div>
            <time />
            <adf />
          </div>
        </add>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="7" fitness="82.43616266655067" generation="73" index="2" scene="corridor" terrain="rough" map_seed="8257284747824851339" trial_seeds="6707834891163311527">
    <genome version="2">
      <lrf orientation="63" range="255" threshold="84" />
      <horizontal>
        <cos>
          <sub>
            <mul>
              <div>
                <lrf />
                <time />
              </div>
              <div>
                <lrf />
                <time />
              </div>
            </mul>
            <sub>
              <time />
              <segment_id />
            </sub>
          </sub>
        </cos>
      </horizontal>
      <vertical>
        <add>
          <sub>
            <div>
              <time />
              <adf />
            </div>
            <add>
              <sub>
                <adf />
                <div>
                  <time />
                  <adf />
                </div>
              </sub>
              <cos>
                <segment_id />
              </cos>
            </add>
          </sub>
          <div>
            <time />
            <adf />
          </div>
        </add>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="8" fitness="82.06516091152918" generation="54" index="21" scene="corridor" terrain="rough" map_seed="7069398976809414772" trial_seeds="15334793852022399701">
    <genome version="2">
      <lrf orientation="63" range="255" threshold="11" />
      <horizontal>
        <cos>
          <sub>
            <sub>
              <div>
                <sub>
                  <time />
                  <segment_id />
                </sub>
                <sub>
                  <time />
                  <sin>
                    <add>
                      <lrf />
                      <add>
                        <mul>
                          <mul>
                            <const value="0.7581973675461087" />
                            <lrf />
                          </mul>
                          <div>
                            <lrf />
                            <sub>
                              <time />
                              <segment_id />
                            </sub>
                          </div>
                        </mul>
                        <cos>
                          <div>
                            <lrf />
                            <sub>
                              <time />
                              <segment_id />
                            </sub>
                          </div>
                        </cos>
                      </add>
                    </add>
                  </sin>
                </sub>
              </div>
              <time />
            </sub>
            <sub>
              <time />
              <segment_id />
            </sub>
          </sub>
        </cos>
      </horizontal>
      <vertical>
        <add>
          <sub>
            <div>
              <segment_id />
              <lrf />
            </div>
            <mul>
              <sub>
                <const value="1.3107493587913008" />
                <lrf />
              </sub>
              <adf />
            </mul>
          </sub>
          <div>
            <time />
            <adf />
          </div>
        </add>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="9" fitness="81.90112297134996" generation="79" index="18" scene="corridor" terrain="rough" map_seed="4307848956442160046" trial_seeds="8067135063879271032">
    <genome version="2">
      <lrf orientation="63" range="255" threshold="11" />
      <horizontal>
        <cos>
          <sub>
            <div>
              <cos>
                <const value="1.1038394129381817" />
              </cos>
              <time />
            </div>
            <sub>
              <div>
                <lrf />
                <time />
              </div>
              <sub>
                <time />
                <sub>
                  <mul>
                    <div>
                      <cos>
                        <const value="1.1038394129381817" />
                      </cos>
                      <time />
                    </div>
                    <div>
                      <lrf />
                      <cos>
                        <time />
                      </cos>
                    </div>
                  </mul>
                  <sub>
                    <time />
                    <segment_id />
                  </sub>
                </sub>
              </sub>
            </sub>
          </sub>
        </cos>
      </horizontal>
      <vertical>
        <add>
          <sub>
            <sub>
              <cos>
                <segment_id />
              </cos>
              <sub>
                <sub>
                  <div>
                    <sub>
                      <const value="1.3107493587913008" />
                      <lrf />
                    </sub>
                    <segment_id />
                  </div>
                  <add>
                    <div>
                      <time />
                      <adf />
                    </div>
                    <div>
                      <pi />
                      <cos>
                        <segment_id />
                      </cos>
                    </div>
                  </add>
                </sub>
                <mul>
                  <sub>
                    <sub>
                      <lrf />
                      <lrf />
                    </sub>
                    <lrf />
                  </sub>
                  <sub>
                    <const value="1.3107493587913008" />
                    <lrf />
                  </sub>
                </mul>
              </sub>
            </sub>
            <add>
              <add>
                <const value="1.8101515272224695" />
                <lrf />
              </add>
              <cos>
                <cos>
                  <sub>
                    <lrf />
                    <lrf />
                  </sub>
                </cos>
              </cos>
            </add>
          </sub>
          <div>
            <time />
            <adf />
          </div>
        </add>
      </vertical>
    </genome>
  </entry>
</hall_of_fame>
