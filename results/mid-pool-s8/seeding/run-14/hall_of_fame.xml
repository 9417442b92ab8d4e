<?xml version="1.0" encoding="UTF-8"?>
<hall_of_fame version="1" size="10" aggregate="mean">
  <entry stage="2" rank="0" fitness="96.58802606373304" generation="3" index="16" scene="corridor" terrain="smooth" map_seed="1" trial_seeds="14748736830650161064">
    <genome version="2">
      <lrf orientation="89" range="10" threshold="56" />
      <horizontal>
        <div>
          <sin>
            <segment_id />
          </sin>
          <sub>
            <sin>
              <sin>
                <segment_id />
              </sin>
            </sin>
            <div>
              <sin>
                <segment_id />
              </sin>
              <cos>
                <const value="1.598750241797609" />
              </cos>
            </div>
          </sub>
        </div>
      </horizontal>
      <vertical>
        <cos>
          <sub>
            <add>
              <add>
                <time />
                <segment_id />
              </add>
              <cos>
                <const value="0.9026762387436846" />
              </cos>
            </add>
            <cos>
              <sin>
                <sub>
                  <mul>
                    <mul>
                      <sin>
                        <segment_id />
                      </sin>
                      <mul>
                        <sin>
                          <pi />
                        </sin>
                        <const value="1.7431371285049166" />
                      </mul>
                    </mul>
                    <mul>
                      <segment_id />
                      <const value="1.7431371285049166" />
                    </mul>
                  </mul>
                  <sub>
                    <mul>
                      <time />
                      <sin>
                        <sin>
                          <segment_id />
                        </sin>
                      </sin>
                    </mul>
                    <div>
                      <adf />
                      <const value="0.5318463826503388" />
                    </div>
                  </sub>
                </sub>
              </sin>
            </cos>
          </sub>
        </cos>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="1" fitness="86.86708130507792" generation="16" index="38" scene="corridor" terrain="rough" map_seed="3674717239560994749" trial_seeds="1430968857469186397">
    <genome version="2">
      <lrf orientation="89" range="10" threshold="254" />
      <horizontal>
        <div>
          <sin>
            <time />
          </sin>
          <sub>
            <sin>
              <const value="0.6571425456583861" />
            </sin>
            <div>
              <sin>
                <segment_id />
              </sin>
              <cos>
                <const value="1.598750241797609" />
              </cos>
            </div>
          </sub>
        </div>
      </horizontal>
      <vertical>
        <cos>
          <sub>
            <add>
              <add>
                <time />
                <segment_id />
              </add>
              <cos>
                <const value="0.9026762387436846" />
              </cos>
            </add>
            <cos>
              <cos>
                <sub>
                  <add>
                    <add>
                      <add>
                        <lrf />
                        <segment_id />
                      </add>
                      <segment_id />
                    </add>
                    <cos>
                      <const value="0.9026762387436846" />
                    </cos>
                  </add>
                  <cos>
                    <cos>
                      <sub>
                        <add>
                          <add>
                            <cos>
                              <sin>
                                <pi />
                              </sin>
                            </cos>
                            <time />
                          </add>
                          <cos>
                            <const value="0.9026762387436846" />
                          </cos>
                        </add>
                        <cos>
                          <sin>
                            <add>
                              <time />
                              <segment_id />
                            </add>
                          </sin>
                        </cos>
                      </sub>
                    </cos>
                  </cos>
                </sub>
              </cos>
            </cos>
          </sub>
        </cos>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="2" fitness="85.78903440226271" generation="8" index="32" scene="corridor" terrain="rough" map_seed="3017776984284215910" trial_seeds="6856407010948480909">
    <genome version="2">
      <lrf orientation="89" range="10" threshold="56" />
      <horizontal>
        <div>
          <sin>
            <time />
          </sin>
          <sub>
            <sin>
              <const value="0.6571425456583861" />
            </sin>
            <div>
              <sin>
                <segment_id />
              </sin>
              <cos>
                <const value="1.598750241797609" />
              </cos>
            </div>
          </sub>
        </div>
      </horizontal>
      <vertical>
        <cos>
          <sub>
            <add>
              <add>
                <time />
                <segment_id />
              </add>
              <cos>
                <const value="0.9026762387436846" />
              </cos>
            </add>
            <cos>
              <cos>
                <sub>
                  <add>
                    <add>
                      <cos>
                        <sub>
                          <add>
                            <add>
                              <time />
                              <segment_id />
                            </add>
                            <cos>
                              <const value="0.9026762387436846" />
                            </cos>
                          </add>
                          <cos>
                            <cos>
                              <sub>
                                <add>
                                  <add>
                                    <time />
                                    <time />
                                  </add>
                                  <cos>
                                    <const value="0.9026762387436846" />
                                  </cos>
                                </add>
                                <cos>
                                  <sin>
                                    <add>
                                      <time />
                                      <segment_id />
                                    </add>
                                  </sin>
                                </cos>
                              </sub>
                            </cos>
                          </cos>
                        </sub>
                      </cos>
                      <segment_id />
                    </add>
                    <cos>
                      <const value="0.9026762387436846" />
                    </cos>
                  </add>
                  <cos>
                    <cos>
                      <sub>
                        <add>
                          <add>
                            <mul>
                              <pi />
                              <pi />
                            </mul>
                            <time />
                          </add>
                          <cos>
                            <const value="0.9026762387436846" />
                          </cos>
                        </add>
                        <cos>
                          <sin>
                            <add>
                              <time />
                              <segment_id />
                            </add>
                          </sin>
                        </cos>
                      </sub>
                    </cos>
                  </cos>
                </sub>
              </cos>
            </cos>
          </sub>
        </cos>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="3" fitness="85.27400050981001" generation="15" index="28" scene="corridor" terrain="rough" map_seed="285469636559459565" trial_seeds="120378711586649645">
    <genome version="2">
      <lrf orientation="89" range="10" threshold="56" />
      <horizontal>
        <div>
          <sin>
            <time />
          </sin>
          <sub>
            <sin>
              <const value="0.6571425456583861" />
            </sin>
            <div>
              <sin>
                <segment_id />
              </sin>
              <cos>
                <const value="1.598750241797609" />
              </cos>
            </div>
          </sub>
        </div>
      </horizontal>
      <vertical>
        <cos>
          <sub>
            <add>
              <add>
                <time />
                <segment_id />
              </add>
              <cos>
                <const value="0.9026762387436846" />
              </cos>
            </add>
            <cos>
              <cos>
                <sub>
                  <add>
                    <add>
                      <time />
                      <segment_id />
                    </add>
                    <cos>
                      <const value="0.9026762387436846" />
                    </cos>
                  </add>
                  <cos>
                    <cos>
                      <sub>
                        <add>
                          <add>
                            <add>
                              <time />
                              <segment_id />
                            </add>
                            <time />
                          </add>
                          <cos>
                            <const value="0.9026762387436846" />
                          </cos>
                        </add>
                        <cos>
                          <sub>
                            <add>
                              <add>
                                <cos>
                                  <sin>
                                    <pi />
                                  </sin>
                                </cos>
                                <time />
                              </add>
                              <cos>
                                <const value="0.9026762387436846" />
                              </cos>
                            </add>
                            <cos>
                              <sin>
                                <add>
                                  <time />
                                  <segment_id />
                                </add>
                              </sin>
                            </cos>
                          </sub>
                        </cos>
                      </sub>
                    </cos>
                  </cos>
                </sub>
              </cos>
            </cos>
          </sub>
        </cos>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="4" fitness="82.7234648751146" generation="10" index="0" scene="corridor" terrain="rough" map_seed="3459130766006327937" trial_seeds="11991684026494893405">
    <genome version="2">
      <lrf orientation="89" range="10" threshold="56" />
      <horizontal>
        <div>
          <sin>
            <time />
          </sin>
          <sub>
            <sin>
              <const value="0.6571425456583861" />
            </sin>
            <div>
              <sin>
                <segment_id />
              </sin>
              <cos>
                <const value="1.598750241797609" />
              </cos>
            </div>
          </sub>
        </div>
      </horizontal>
      <vertical>
        <cos>
          <sub>
            <add>
              <add>
                <time />
                <segment_id />
              </add>
              <cos>
                <const value="0.9026762387436846" />
              </cos>
            </add>
            <cos>
              <cos>
                <sub>
                  <add>
                    <add>
                      <time />
                      <segment_id />
                    </add>
                    <cos>
                      <const value="0.9026762387436846" />
                    </cos>
                  </add>
                  <cos>
                    <cos>
                      <sub>
                        <add>
                          <add>
                            <cos>
                              <sin>
                                <pi />
                              </sin>
                            </cos>
                            <time />
                          </add>
                          <cos>
                            <const value="0.9026762387436846" />
                          </cos>
                        </add>
                        <cos>
                          <sin>
                            <add>
                              <time />
                              <segment_id />
                            </add>
                          </sin>
                        </cos>
                      </sub>
                    </cos>
                  </cos>
                </sub>
              </cos>
            </cos>
          </sub>
        </cos>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="5" fitness="82.26535552323305" generation="17" index="29" scene="corridor" terrain="rough" map_seed="4230389710691498935" trial_seeds="2107105618560006753">
    <genome version="2">
      <lrf orientation="89" range="10" threshold="56" />
      <horizontal>
        <div>
          <sin>
            <time />
          </sin>
          <sub>
            <sin>
              <const value="0.6571425456583861" />
            </sin>
            <div>
              <sin>
                <segment_id />
              </sin>
              <cos>
                <const value="1.598750241797609" />
              </cos>
            </div>
          </sub>
        </div>
      </horizontal>
      <vertical>
        <cos>
          <sub>
            <add>
              <add>
                <time />
                <segment_id />
              </add>
              <cos>
                <const value="0.9026762387436846" />
              </cos>
            </add>
            <cos>
              <cos>
                <const value="0.9026762387436846" />
              </cos>
            </cos>
          </sub>
        </cos>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="6" fitness="82.02478647025956" generation="15" index="5" scene="corridor" terrain="rough" map_seed="285469636559459565" trial_seeds="120378711586649645">
    <genome version="2">
      <lrf orientation="89" range="10" threshold="56" />
      <horizontal>
        <div>
          <sin>
            <time />
          </sin>
          <sub>
            <sin>
              <const value="0.6571425456583861" />
            </sin>
            <div>
              <sin>
                <segment_id />
              </sin>
              <cos>
                <const value="1.598750241797609" />
              </cos>
            </div>
          </sub>
        </div>
      </horizontal>
      <vertical>
        <cos>
          <sub>
            <add>
              <add>
                <time />
                <segment_id />
              </add>
              <cos>
                <const value="0.9026762387436846" />
              </cos>
            </add>
            <cos>
              <cos>
                <sub>
                  <add>
                    <add>
                      <add>
                        <lrf />
                        <segment_id />
                      </add>
                      <segment_id />
                    </add>
                    <cos>
                      <const value="0.9026762387436846" />
                    </cos>
                  </add>
                  <cos>
                    <cos>
                      <sub>
                        <add>
                          <add>
                            <cos>
                              <sin>
                                <pi />
                              </sin>
                            </cos>
                            <time />
                          </add>
                          <cos>
                            <const value="0.9026762387436846" />
                          </cos>
                        </add>
                        <cos>
                          <sin>
                            <add>
                              <time />
                              <segment_id />
                            </add>
                          </sin>
                        </cos>
                      </sub>
                    </cos>
                  </cos>
                </sub>
              </cos>
            </cos>
          </sub>
        </cos>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="7" fitness="80.86794780189994" generation="17" index="1" scene="corridor" terrain="rough" map_seed="4230389710691498935" trial_seeds="2107105618560006753">
    <genome version="2">
      <lrf orientation="89" range="10" threshold="56" />
      <horizontal>
        <div>
          <sin>
            <time />
          </sin>
          <sub>
            <sin>
              <const value="0.6571425456583861" />
            </sin>
            <div>
              <sin>
                <segment_id />
              </sin>
              <cos>
                <const value="1.598750241797609" />
              </cos>
            </div>
          </sub>
        </div>
      </horizontal>
      <vertical>
        <cos>
          <sub>
            <add>
              <add>
                <time />
                <segment_id />
              </add>
              <cos>
                <const value="0.9026762387436846" />
              </cos>
            </add>
            <cos>
              <cos>
                <sub>
                  <add>
                    <add>
                      <add>
                        <lrf />
                        <segment_id />
                      </add>
                      <segment_id />
                    </add>
                    <add>
                      <time />
                      <segment_id />
                    </add>
                  </add>
                  <cos>
                    <cos>
                      <sub>
                        <add>
                          <add>
                            <cos>
                              <sin>
                                <pi />
                              </sin>
                            </cos>
                            <time />
                          </add>
                          <cos>
                            <const value="0.9026762387436846" />
                          </cos>
                        </add>
                        <cos>
                          <sin>
                            <add>
                              <time />
                              <segment_id />
                            </add>
                          </sin>
                        </cos>
                      </sub>
                    </cos>
                  </cos>
                </sub>
              </cos>
            </cos>
          </sub>
        </cos>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="8" fitness="78.65296532517976" generation="19" index="41" scene="corridor" terrain="rough" map_seed="3331470711392712938" trial_seeds="6360334284443921090">
    <genome version="2">
      <lrf orientation="89" range="10" threshold="56" />
      <horizontal>
        <div>
          <sin>
            <time />
          </sin>
          <sub>
            <sin>
              <const value="0.6571425456583861" />
            </sin>
            <div>
              <sin>
                <segment_id />
              </sin>
              <cos>
                <const value="1.598750241797609" />
              </cos>
            </div>
          </sub>
        </div>
      </horizontal>
      <vertical>
        <cos>
          <sub>
            <add>
              <add>
                <time />
                <segment_id />
              </add>
              <cos>
                <const value="0.9026762387436846" />
              </cos>
            </add>
            <cos>
              <cos>
                <sub>
                  <add>
                    <add>
                      <add>
                        <add>
                          <cos>
                            <sin>
                              <pi />
                            </sin>
                          </cos>
                          <time />
                        </add>
                        <cos>
                          <const value="0.9026762387436846" />
                        </cos>
                      </add>
                      <segment_id />
                    </add>
                    <cos>
                      <add>
                        <add>
                          <cos>
                            <sin>
                              <pi />
                            </sin>
                          </cos>
                          <time />
                        </add>
                        <cos>
                          <const value="0.9026762387436846" />
                        </cos>
                      </add>
                    </cos>
                  </add>
                  <cos>
                    <cos>
                      <sub>
                        <add>
                          <add>
                            <cos>
                              <sin>
                                <pi />
                              </sin>
                            </cos>
                            <time />
                          </add>
                          <cos>
                            <const value="0.9026762387436846" />
                          </cos>
                        </add>
                        <cos>
                          <sin>
                            <add>
                              <time />
                              <segment_id />
                            </add>
                          </sin>
                        </cos>
                      </sub>
                    </cos>
                  </cos>
                </sub>
              </cos>
            </cos>
          </sub>
        </cos>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="9" fitness="78.46270826787061" generation="4" index="16" scene="corridor" terrain="rough" map_seed="4097009851717630566" trial_seeds="5481933189234749557">
    <genome version="2">
      <lrf orientation="89" range="10" threshold="56" />
      <horizontal>
        <div>
          <sin>
            <time />
          </sin>
          <sub>
            <sin>
              <div>
                <sin>
                  <const value="0.6571425456583861" />
                </sin>
                <cos>
                  <div>
                    <div>
                      <sin>
                        <time />
                      </sin>
                      <mul>
                        <time />
                        <lrf />
                      </mul>
                    </div>
                    <sub>
                      <sin>
                        <sin>
                          <segment_id />
                        </sin>
                      </sin>
                      <div>
                        <sin>
                          <segment_id />
                        </sin>
                        <cos>
                          <const value="1.598750241797609" />
                        </cos>
                      </div>
                    </sub>
                  </div>
                </cos>
              </div>
            </sin>
            <div>
              <sin>
                <segment_id />
              </sin>
              <cos>
                <const value="1.598750241797609" />
              </cos>
            </div>
          </sub>
        </div>
      </horizontal>
      <vertical>
        <cos>
          <sub>
            <add>
              <add>
                <time />
                <segment_id />
              </add>
              <cos>
                <const value="0.9026762387436846" />
              </cos>
            </add>
            <cos>
              <cos>
                <sub>
                  <add>
                    <add>
                      <time />
                      <segment_id />
                    </add>
                    <cos>
                      <const value="0.9026762387436846" />
                    </cos>
                  </add>
                  <cos>
                    <cos>
                      <sin>
                        <pi />
                      </sin>
                    </cos>
                  </cos>
                </sub>
              </cos>
            </cos>
          </sub>
        </cos>
      </vertical>
    </genome>
  </entry>
</hall_of_fame>
