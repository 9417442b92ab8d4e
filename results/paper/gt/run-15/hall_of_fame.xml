<?xml version="1.0" encoding="UTF-8"?>
<hall_of_fame version="1" size="10" aggregate="mean">
  <entry stage="2" rank="0" fitness="108.75249442548551" generation="10" index="34" scene="corridor" terrain="rough" map_seed="5382052103219868746" trial_seeds="1239058167896545164">
    <genome version="2">
      <lrf orientation="139" range="112" threshold="165" />
      <horizontal>
        <sin>
          <sub>
            <sub>
              <time />
              <pi />
            </sub>
            <sub>
              <cos>
                <const value="0.6299028815123939" />
              </cos>
              <add>
                <div>
                  <sin>
                    <sin>
                      <mul>
                        <cos>
                          <segment_id />
                        </cos>
                        <div>
                          <time />
                          <time />
                        </div>
                      </mul>
                    </sin>
                  </sin>
                  <sub>
                    <sub>
                      <sin>
                        <sub>
                          <time />
                          <sub>
                            <add>
                              <time />
                              <const value="0.6299028815123939" />
                            </add>
                            <cos>
                              <add>
                                <segment_id />
                                <segment_id />
                              </add>
                            </cos>
                          </sub>
                        </sub>
                      </sin>
                      <div>
                        <segment_id />
                        <sin>
                          <sin>
                            <div>
                              <const value="0.5217497401831357" />
                              <time />
                            </div>
                          </sin>
                        </sin>
                      </div>
                    </sub>
                    <sub>
                      <div>
                        <segment_id />
                        <sin>
                          <cos>
                            <const value="0.15120957784209943" />
                          </cos>
                        </sin>
                      </div>
                      <div>
                        <const value="0.5217497401831357" />
                        <time />
                      </div>
                    </sub>
                  </sub>
                </div>
                <sub>
                  <sub>
                    <cos>
                      <const value="0.6299028815123939" />
                    </cos>
                    <add>
                      <div>
                        <sin>
                          <sub>
                            <mul>
                              <sin>
                                <div>
                                  <mul>
                                    <time />
                                    <sin>
                                      <sin>
                                        <pi />
                                      </sin>
                                    </sin>
                                  </mul>
                                  <cos>
                                    <cos>
                                      <segment_id />
                                    </cos>
                                  </cos>
                                </div>
                              </sin>
                              <mul>
                                <segment_id />
                                <time />
                              </mul>
                            </mul>
                            <const value="1.936106521194348" />
                          </sub>
                        </sin>
                        <mul>
                          <mul>
                            <time />
                            <pi />
                          </mul>
                          <time />
                        </mul>
                      </div>
                      <add>
                        <time />
                        <pi />
                      </add>
                    </add>
                  </sub>
                  <cos>
                    <sub>
                      <segment_id />
                      <time />
                    </sub>
                  </cos>
                </sub>
              </add>
            </sub>
          </sub>
        </sin>
      </horizontal>
      <vertical>
        <adf />
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="1" fitness="108.75249442548551" generation="10" index="35" scene="corridor" terrain="rough" map_seed="5382052103219868746" trial_seeds="1239058167896545164">
    <genome version="2">
      <lrf orientation="139" range="112" threshold="162" />
      <horizontal>
        <sin>
          <sub>
            <sub>
              <time />
              <pi />
            </sub>
            <sub>
              <cos>
                <const value="0.6299028815123939" />
              </cos>
              <add>
                <div>
                  <sin>
                    <sin>
                      <mul>
                        <cos>
                          <segment_id />
                        </cos>
                        <div>
                          <time />
                          <time />
                        </div>
                      </mul>
                    </sin>
                  </sin>
                  <sub>
                    <sub>
                      <sin>
                        <sub>
                          <time />
                          <sub>
                            <add>
                              <time />
                              <const value="0.6299028815123939" />
                            </add>
                            <cos>
                              <add>
                                <segment_id />
                                <segment_id />
                              </add>
                            </cos>
                          </sub>
                        </sub>
                      </sin>
                      <div>
                        <segment_id />
                        <sin>
                          <sin>
                            <div>
                              <const value="0.5217497401831357" />
                              <time />
                            </div>
                          </sin>
                        </sin>
                      </div>
                    </sub>
                    <sub>
                      <div>
                        <segment_id />
                        <sin>
                          <cos>
                            <const value="0.15120957784209943" />
                          </cos>
                        </sin>
                      </div>
                      <div>
                        <const value="0.5217497401831357" />
                        <time />
                      </div>
                    </sub>
                  </sub>
                </div>
                <sub>
                  <sub>
                    <cos>
                      <const value="0.6299028815123939" />
                    </cos>
                    <add>
                      <div>
                        <sin>
                          <sub>
                            <mul>
                              <sin>
                                <div>
                                  <mul>
                                    <time />
                                    <sin>
                                      <sin>
                                        <pi />
                                      </sin>
                                    </sin>
                                  </mul>
                                  <cos>
                                    <cos>
                                      <segment_id />
                                    </cos>
                                  </cos>
                                </div>
                              </sin>
                              <mul>
                                <segment_id />
                                <time />
                              </mul>
                            </mul>
                            <const value="1.936106521194348" />
                          </sub>
                        </sin>
                        <mul>
                          <mul>
                            <time />
                            <pi />
                          </mul>
                          <time />
                        </mul>
                      </div>
                      <add>
                        <time />
                        <pi />
                      </add>
                    </add>
                  </sub>
                  <cos>
                    <sub>
                      <segment_id />
                      <time />
                    </sub>
                  </cos>
                </sub>
              </add>
            </sub>
          </sub>
        </sin>
      </horizontal>
      <vertical>
        <adf />
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="2" fitness="108.75249442548551" generation="10" index="65" scene="corridor" terrain="rough" map_seed="5382052103219868746" trial_seeds="1239058167896545164">
    <genome version="2">
      <lrf orientation="139" range="112" threshold="2" />
      <horizontal>
        <sin>
          <sub>
            <sub>
              <time />
              <pi />
            </sub>
            <sub>
              <cos>
                <const value="0.6299028815123939" />
              </cos>
              <add>
                <div>
                  <sin>
                    <sin>
                      <mul>
                        <cos>
                          <segment_id />
                        </cos>
                        <div>
                          <time />
                          <time />
                        </div>
                      </mul>
                    </sin>
                  </sin>
                  <sub>
                    <sub>
                      <sin>
                        <sub>
                          <time />
                          <sub>
                            <add>
                              <time />
                              <const value="0.6299028815123939" />
                            </add>
                            <cos>
                              <add>
                                <segment_id />
                                <segment_id />
                              </add>
                            </cos>
                          </sub>
                        </sub>
                      </sin>
                      <div>
                        <segment_id />
                        <sin>
                          <sin>
                            <div>
                              <const value="0.5217497401831357" />
                              <time />
                            </div>
                          </sin>
                        </sin>
                      </div>
                    </sub>
                    <sub>
                      <div>
                        <segment_id />
                        <sin>
                          <cos>
                            <const value="0.15120957784209943" />
                          </cos>
                        </sin>
                      </div>
                      <div>
                        <const value="0.5217497401831357" />
                        <time />
                      </div>
                    </sub>
                  </sub>
                </div>
                <sub>
                  <sub>
                    <cos>
                      <const value="0.6299028815123939" />
                    </cos>
                    <add>
                      <div>
                        <sin>
                          <sub>
                            <mul>
                              <sin>
                                <div>
                                  <mul>
                                    <time />
                                    <sin>
                                      <sin>
                                        <pi />
                                      </sin>
                                    </sin>
                                  </mul>
                                  <cos>
                                    <cos>
                                      <segment_id />
                                    </cos>
                                  </cos>
                                </div>
                              </sin>
                              <mul>
                                <segment_id />
                                <time />
                              </mul>
                            </mul>
                            <const value="1.936106521194348" />
                          </sub>
                        </sin>
                        <mul>
                          <mul>
                            <time />
                            <pi />
                          </mul>
                          <time />
                        </mul>
                      </div>
                      <add>
                        <time />
                        <pi />
                      </add>
                    </add>
                  </sub>
                  <cos>
                    <sub>
                      <segment_id />
                      <time />
                    </sub>
                  </cos>
                </sub>
              </add>
            </sub>
          </sub>
        </sin>
      </horizontal>
      <vertical>
        <adf />
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="3" fitness="108.75249442548551" generation="10" index="155" scene="corridor" terrain="rough" map_seed="5382052103219868746" trial_seeds="1239058167896545164">
    <genome version="2">
      <lrf orientation="139" range="112" threshold="98" />
      <horizontal>
        <sin>
          <sub>
            <sub>
              <time />
              <pi />
            </sub>
            <sub>
              <cos>
                <const value="0.6299028815123939" />
              </cos>
              <add>
                <div>
                  <sin>
                    <sin>
                      <mul>
                        <cos>
                          <segment_id />
                        </cos>
                        <div>
                          <time />
                          <time />
                        </div>
                      </mul>
                    </sin>
                  </sin>
                  <sub>
                    <sub>
                      <sin>
                        <sub>
                          <time />
                          <sub>
                            <add>
                              <time />
                              <const value="0.6299028815123939" />
                            </add>
                            <cos>
                              <add>
                                <segment_id />
                                <segment_id />
                              </add>
                            </cos>
                          </sub>
                        </sub>
                      </sin>
                      <div>
                        <segment_id />
                        <sin>
                          <sin>
                            <div>
                              <const value="0.5217497401831357" />
                              <time />
                            </div>
                          </sin>
                        </sin>
                      </div>
                    </sub>
                    <sub>
                      <div>
                        <segment_id />
                        <sin>
                          <cos>
                            <const value="0.15120957784209943" />
                          </cos>
                        </sin>
                      </div>
                      <div>
                        <const value="0.5217497401831357" />
                        <time />
                      </div>
                    </sub>
                  </sub>
                </div>
                <sub>
                  <sub>
                    <cos>
                      <const value="0.6299028815123939" />
                    </cos>
                    <add>
                      <div>
                        <sin>
                          <sub>
                            <mul>
                              <sin>
                                <div>
                                  <mul>
                                    <time />
                                    <sin>
                                      <sin>
                                        <pi />
                                      </sin>
                                    </sin>
                                  </mul>
                                  <cos>
                                    <cos>
                                      <segment_id />
                                    </cos>
                                  </cos>
                                </div>
                              </sin>
                              <mul>
                                <segment_id />
                                <time />
                              </mul>
                            </mul>
                            <const value="1.936106521194348" />
                          </sub>
                        </sin>
                        <mul>
                          <mul>
                            <time />
                            <pi />
                          </mul>
                          <time />
                        </mul>
                      </div>
                      <add>
                        <time />
                        <pi />
                      </add>
                    </add>
                  </sub>
                  <cos>
                    <sub>
                      <segment_id />
                      <time />
                    </sub>
                  </cos>
                </sub>
              </add>
            </sub>
          </sub>
        </sin>
      </horizontal>
      <vertical>
        <adf />
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="4" fitness="105.09376334669797" generation="17" index="31" scene="corridor" terrain="rough" map_seed="860348794997280532" trial_seeds="5264291526070245079">
    <genome version="2">
      <lrf orientation="139" range="195" threshold="98" />
      <horizontal>
        <sin>
          <sub>
            <sub>
              <time />
              <pi />
            </sub>
            <sub>
              <cos>
                <const value="0.6299028815123939" />
              </cos>
              <add>
                <div>
                  <sin>
                    <sin>
                      <mul>
                        <cos>
                          <segment_id />
                        </cos>
                        <div>
                          <time />
                          <mul>
                            <add>
                              <div>
                                <const value="1.2223099961878297" />
                                <const value="1.050134842117059" />
                              </div>
                              <sin>
                                <lrf />
                              </sin>
                            </add>
                            <add>
                              <lrf />
                              <segment_id />
                            </add>
                          </mul>
                        </div>
                      </mul>
                    </sin>
                  </sin>
                  <sub>
                    <sub>
                      <add>
                        <pi />
                        <lrf />
                      </add>
                      <div>
                        <segment_id />
                        <sin>
                          <sin>
                            <pi />
                          </sin>
                        </sin>
                      </div>
                    </sub>
                    <sub>
                      <div>
                        <segment_id />
                        <sin>
                          <sin>
                            <div>
                              <const value="0.5217497401831357" />
                              <time />
                            </div>
                          </sin>
                        </sin>
                      </div>
                      <div>
                        <const value="0.5217497401831357" />
                        <time />
                      </div>
                    </sub>
                  </sub>
                </div>
                <sub>
                  <sub>
                    <cos>
                      <const value="0.6299028815123939" />
                    </cos>
                    <add>
                      <div>
                        <sin>
                          <sub>
                            <mul>
                              <sin>
                                <div>
                                  <sub>
                                    <pi />
                                    <segment_id />
                                  </sub>
                                  <cos>
                                    <cos>
                                      <segment_id />
                                    </cos>
                                  </cos>
                                </div>
                              </sin>
                              <mul>
                                <segment_id />
                                <time />
                              </mul>
                            </mul>
                            <const value="1.936106521194348" />
                          </sub>
                        </sin>
                        <mul>
                          <mul>
                            <time />
                            <pi />
                          </mul>
                          <time />
                        </mul>
                      </div>
                      <add>
                        <time />
                        <pi />
                      </add>
                    </add>
                  </sub>
                  <cos>
                    <sub>
                      <segment_id />
                      <time />
                    </sub>
                  </cos>
                </sub>
              </add>
            </sub>
          </sub>
        </sin>
      </horizontal>
      <vertical>
        <adf />
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="5" fitness="93.41259943181609" generation="8" index="155" scene="corridor" terrain="rough" map_seed="2377446175513335634" trial_seeds="13852081429472541124">
    <genome version="2">
      <lrf orientation="139" range="112" threshold="208" />
      <horizontal>
        <sin>
          <sub>
            <sub>
              <time />
              <pi />
            </sub>
            <sub>
              <cos>
                <const value="0.6299028815123939" />
              </cos>
              <add>
                <div>
                  <sin>
                    <sin>
                      <mul>
                        <cos>
                          <segment_id />
                        </cos>
                        <div>
                          <time />
                          <time />
                        </div>
                      </mul>
                    </sin>
                  </sin>
                  <sub>
                    <sub>
                      <sin>
                        <sub>
                          <time />
                          <sub>
                            <add>
                              <time />
                              <const value="0.6299028815123939" />
                            </add>
                            <cos>
                              <add>
                                <segment_id />
                                <segment_id />
                              </add>
                            </cos>
                          </sub>
                        </sub>
                      </sin>
                      <div>
                        <segment_id />
                        <sin>
                          <sin>
                            <div>
                              <const value="0.5217497401831357" />
                              <time />
                            </div>
                          </sin>
                        </sin>
                      </div>
                    </sub>
                    <sub>
                      <div>
                        <segment_id />
                        <sin>
                          <cos>
                            <const value="0.15120957784209943" />
                          </cos>
                        </sin>
                      </div>
                      <div>
                        <const value="0.5217497401831357" />
                        <time />
                      </div>
                    </sub>
                  </sub>
                </div>
                <sub>
                  <sub>
                    <cos>
                      <const value="0.6299028815123939" />
                    </cos>
                    <add>
                      <div>
                        <sin>
                          <sub>
                            <mul>
                              <sin>
                                <div>
                                  <mul>
                                    <time />
                                    <sin>
                                      <sin>
                                        <pi />
                                      </sin>
                                    </sin>
                                  </mul>
                                  <cos>
                                    <cos>
                                      <segment_id />
                                    </cos>
                                  </cos>
                                </div>
                              </sin>
                              <mul>
                                <segment_id />
                                <time />
                              </mul>
                            </mul>
                            <const value="1.936106521194348" />
                          </sub>
                        </sin>
                        <mul>
                          <mul>
                            <time />
                            <pi />
                          </mul>
                          <time />
                        </mul>
                      </div>
                      <add>
                        <time />
                        <pi />
                      </add>
                    </add>
                  </sub>
                  <cos>
                    <sub>
                      <segment_id />
                      <time />
                    </sub>
                  </cos>
                </sub>
              </add>
            </sub>
          </sub>
        </sin>
      </horizontal>
      <vertical>
        <adf />
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="6" fitness="91.41737022528109" generation="30" index="186" scene="corridor" terrain="rough" map_seed="6979973984739065467" trial_seeds="13950829253560870255">
    <genome version="2">
      <lrf orientation="51" range="195" threshold="199" />
      <horizontal>
        <add>
          <sin>
            <sub>
              <sub>
                <time />
                <pi />
              </sub>
              <sub>
                <cos>
                  <const value="0.6299028815123939" />
                </cos>
                <add>
                  <div>
                    <sin>
                      <mul>
                        <sub>
                          <mul>
                            <mul>
                              <time />
                              <add>
                                <sin>
                                  <time />
                                </sin>
                                <sin>
                                  <time />
                                </sin>
                              </add>
                            </mul>
                            <div>
                              <segment_id />
                              <const value="1.3297899273054892" />
                            </div>
                          </mul>
                          <mul>
                            <mul>
                              <mul>
                                <time />
                                <div>
                                  <time />
                                  <time />
                                </div>
                              </mul>
                              <sub>
                                <time />
                                <pi />
                              </sub>
                            </mul>
                            <mul>
                              <segment_id />
                              <div>
                                <time />
                                <time />
                              </div>
                            </mul>
                          </mul>
                        </sub>
                        <segment_id />
                      </mul>
                    </sin>
                    <sub>
                      <sub>
                        <sin>
                          <sin>
                            <mul>
                              <cos>
                                <const value="0.6299028815123939" />
                              </cos>
                              <div>
                                <time />
                                <time />
                              </div>
                            </mul>
                          </sin>
                        </sin>
                        <div>
                          <segment_id />
                          <sin>
                            <sin>
                              <div>
                                <const value="0.5217497401831357" />
                                <time />
                              </div>
                            </sin>
                          </sin>
                        </div>
                      </sub>
                      <sub>
                        <div>
                          <segment_id />
                          <sin>
                            <sin>
                              <div>
                                <const value="0.5217497401831357" />
                                <time />
                              </div>
                            </sin>
                          </sin>
                        </div>
                        <div>
                          <const value="0.5217497401831357" />
                          <time />
                        </div>
                      </sub>
                    </sub>
                  </div>
                  <sub>
                    <sub>
                      <cos>
                        <const value="0.6299028815123939" />
                      </cos>
                      <add>
                        <div>
                          <sin>
                            <sub>
                              <mul>
                                <sin>
                                  <div>
                                    <cos>
                                      <sub>
                                        <sin>
                                          <lrf />
                                        </sin>
                                        <sub>
                                          <sub>
                                            <segment_id />
                                            <lrf />
                                          </sub>
                                          <cos>
                                            <cos>
                                              <lrf />
                                            </cos>
                                          </cos>
                                        </sub>
                                      </sub>
                                    </cos>
                                    <add>
                                      <time />
                                      <pi />
                                    </add>
                                  </div>
                                </sin>
                                <cos>
                                  <const value="0.6299028815123939" />
                                </cos>
                              </mul>
                              <const value="1.936106521194348" />
                            </sub>
                          </sin>
                          <mul>
                            <mul>
                              <time />
                              <pi />
                            </mul>
                            <time />
                          </mul>
                        </div>
                        <add>
                          <time />
                          <pi />
                        </add>
                      </add>
                    </sub>
                    <cos>
                      <sub>
                        <segment_id />
                        <time />
                      </sub>
                    </cos>
                  </sub>
                </add>
              </sub>
            </sub>
          </sin>
          <mul>
            <lrf />
            <mul>
              <sin>
                <pi />
              </sin>
              <cos>
                <div>
                  <sin>
                    <div>
                      <const value="0.5217497401831357" />
                      <time />
                    </div>
                  </sin>
                  <div>
                    <sin>
                      <lrf />
                    </sin>
                    <sub>
                      <add>
                        <cos>
                          <cos>
                            <add>
                              <const value="1.8067306759834574" />
                              <sub>
                                <segment_id />
                                <lrf />
                              </sub>
                            </add>
                          </cos>
                        </cos>
                        <mul>
                          <add>
                            <cos>
                              <cos>
                                <sub>
                                  <sin>
                                    <pi />
                                  </sin>
                                  <mul>
                                    <pi />
                                    <const value="0.09323512968925729" />
                                  </mul>
                                </sub>
                              </cos>
                            </cos>
                            <add>
                              <pi />
                              <cos>
                                <cos>
                                  <mul>
                                    <lrf />
                                    <const value="0.5802310488779379" />
                                  </mul>
                                </cos>
                              </cos>
                            </add>
                          </add>
                          <add>
                            <add>
                              <time />
                              <cos>
                                <cos>
                                  <sub>
                                    <pi />
                                    <const value="1.6415378198517916" />
                                  </sub>
                                </cos>
                              </cos>
                            </add>
                            <sub>
                              <segment_id />
                              <lrf />
                            </sub>
                          </add>
                        </mul>
                      </add>
                      <div>
                        <const value="0.5217497401831357" />
                        <time />
                      </div>
                    </sub>
                  </div>
                </div>
              </cos>
            </mul>
          </mul>
        </add>
      </horizontal>
      <vertical>
        <mul>
          <pi />
          <adf />
        </mul>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="7" fitness="91.37659703828633" generation="6" index="44" scene="corridor" terrain="rough" map_seed="6595543185128059455" trial_seeds="14995001863967924089">
    <genome version="2">
      <lrf orientation="60" range="231" threshold="49" />
      <horizontal>
        <sub>
          <sin>
            <sub>
              <sub>
                <time />
                <pi />
              </sub>
              <sub>
                <cos>
                  <const value="0.6299028815123939" />
                </cos>
                <add>
                  <div>
                    <sin>
                      <sin>
                        <mul>
                          <time />
                          <div>
                            <time />
                            <time />
                          </div>
                        </mul>
                      </sin>
                    </sin>
                    <sub>
                      <sub>
                        <sin>
                          <sub>
                            <time />
                            <sub>
                              <add>
                                <time />
                                <const value="0.6299028815123939" />
                              </add>
                              <cos>
                                <add>
                                  <segment_id />
                                  <segment_id />
                                </add>
                              </cos>
                            </sub>
                          </sub>
                        </sin>
                        <div>
                          <segment_id />
                          <sin>
                            <sin>
                              <div>
                                <const value="0.5217497401831357" />
                                <time />
                              </div>
                            </sin>
                          </sin>
                        </div>
                      </sub>
                      <sub>
                        <mul>
                          <sub>
                            <mul>
                              <mul>
                                <time />
                                <add>
                                  <sin>
                                    <time />
                                  </sin>
                                  <sin>
                                    <time />
                                  </sin>
                                </add>
                              </mul>
                              <div>
                                <segment_id />
                                <const value="1.3297899273054892" />
                              </div>
                            </mul>
                            <mul>
                              <mul>
                                <mul>
                                  <time />
                                  <div>
                                    <time />
                                    <time />
                                  </div>
                                </mul>
                                <sub>
                                  <time />
                                  <pi />
                                </sub>
                              </mul>
                              <mul>
                                <segment_id />
                                <div>
                                  <time />
                                  <time />
                                </div>
                              </mul>
                            </mul>
                          </sub>
                          <segment_id />
                        </mul>
                        <div>
                          <const value="0.5217497401831357" />
                          <time />
                        </div>
                      </sub>
                    </sub>
                  </div>
                  <sub>
                    <sub>
                      <cos>
                        <const value="0.6299028815123939" />
                      </cos>
                      <add>
                        <div>
                          <sin>
                            <sub>
                              <mul>
                                <cos>
                                  <const value="0.6299028815123939" />
                                </cos>
                                <mul>
                                  <segment_id />
                                  <time />
                                </mul>
                              </mul>
                              <const value="1.936106521194348" />
                            </sub>
                          </sin>
                          <mul>
                            <mul>
                              <time />
                              <pi />
                            </mul>
                            <time />
                          </mul>
                        </div>
                        <add>
                          <time />
                          <pi />
                        </add>
                      </add>
                    </sub>
                    <cos>
                      <sub>
                        <segment_id />
                        <time />
                      </sub>
                    </cos>
                  </sub>
                </add>
              </sub>
            </sub>
          </sin>
          <mul>
            <lrf />
            <mul>
              <sin>
                <lrf />
              </sin>
              <cos>
                <add>
                  <div>
                    <lrf />
                    <const value="0.643513148421424" />
                  </div>
                  <mul>
                    <sin>
                      <lrf />
                    </sin>
                    <sub>
                      <add>
                        <cos>
                          <cos>
                            <add>
                              <segment_id />
                              <add>
                                <segment_id />
                                <segment_id />
                              </add>
                            </add>
                          </cos>
                        </cos>
                        <add>
                          <add>
                            <cos>
                              <div>
                                <const value="1.9191466552697893" />
                                <add>
                                  <div>
                                    <lrf />
                                    <lrf />
                                  </div>
                                  <sin>
                                    <sub>
                                      <const value="0.5004259311849815" />
                                      <time />
                                    </sub>
                                  </sin>
                                </add>
                              </div>
                            </cos>
                            <mul>
                              <pi />
                              <cos>
                                <cos>
                                  <sub>
                                    <pi />
                                    <lrf />
                                  </sub>
                                </cos>
                              </cos>
                            </mul>
                          </add>
                          <add>
                            <sub>
                              <mul>
                                <sub>
                                  <sub>
                                    <pi />
                                    <sub>
                                      <cos>
                                        <pi />
                                      </cos>
                                      <cos>
                                        <pi />
                                      </cos>
                                    </sub>
                                  </sub>
                                  <mul>
                                    <pi />
                                    <pi />
                                  </mul>
                                </sub>
                                <sub>
                                  <add>
                                    <add>
                                      <lrf />
                                      <mul>
                                        <pi />
                                        <pi />
                                      </mul>
                                    </add>
                                    <mul>
                                      <const value="0.9243891429241353" />
                                      <lrf />
                                    </mul>
                                  </add>
                                  <div>
                                    <pi />
                                    <add>
                                      <pi />
                                      <const value="0.45362745337473775" />
                                    </add>
                                  </div>
                                </sub>
                              </mul>
                              <pi />
                            </sub>
                            <sub>
                              <segment_id />
                              <const value="0.2954507554419321" />
                            </sub>
                          </add>
                        </add>
                      </add>
                      <add>
                        <add>
                          <sin>
                            <lrf />
                          </sin>
                          <mul>
                            <add>
                              <cos>
                                <mul>
                                  <sub>
                                    <sin>
                                      <lrf />
                                    </sin>
                                    <add>
                                      <time />
                                      <segment_id />
                                    </add>
                                  </sub>
                                  <time />
                                </mul>
                              </cos>
                              <div>
                                <sub>
                                  <segment_id />
                                  <time />
                                </sub>
                                <const value="0.7452613959099885" />
                              </div>
                            </add>
                            <div>
                              <segment_id />
                              <const value="1.8067306759834574" />
                            </div>
                          </mul>
                        </add>
                        <sin>
                          <div>
                            <lrf />
                            <pi />
                          </div>
                        </sin>
                      </add>
                    </sub>
                  </mul>
                </add>
              </cos>
            </mul>
          </mul>
        </sub>
      </horizontal>
      <vertical>
        <adf />
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="8" fitness="91.3258174411163" generation="37" index="159" scene="corridor" terrain="rough" map_seed="3762667460805898755" trial_seeds="10979493004015813918">
    <genome version="2">
      <lrf orientation="139" range="112" threshold="162" />
      <horizontal>
        <sin>
          <sub>
            <sub>
              <time />
              <pi />
            </sub>
            <sub>
              <cos>
                <const value="0.6299028815123939" />
              </cos>
              <add>
                <div>
                  <sin>
                    <sin>
                      <mul>
                        <cos>
                          <segment_id />
                        </cos>
                        <mul>
                          <sub>
                            <cos>
                              <mul>
                                <sub>
                                  <sin>
                                    <segment_id />
                                  </sin>
                                  <add>
                                    <lrf />
                                    <const value="0.3357577433510299" />
                                  </add>
                                </sub>
                                <segment_id />
                              </mul>
                            </cos>
                            <sub>
                              <sub>
                                <lrf />
                                <segment_id />
                              </sub>
                              <const value="1.463876858854478" />
                            </sub>
                          </sub>
                          <div>
                            <lrf />
                            <time />
                          </div>
                        </mul>
                      </mul>
                    </sin>
                  </sin>
                  <sub>
                    <sub>
                      <sin>
                        <sub>
                          <time />
                          <sub>
                            <add>
                              <time />
                              <const value="0.6299028815123939" />
                            </add>
                            <cos>
                              <add>
                                <segment_id />
                                <segment_id />
                              </add>
                            </cos>
                          </sub>
                        </sub>
                      </sin>
                      <div>
                        <segment_id />
                        <div>
                          <sin>
                            <sin>
                              <mul>
                                <cos>
                                  <segment_id />
                                </cos>
                                <mul>
                                  <mul>
                                    <time />
                                    <pi />
                                  </mul>
                                  <time />
                                </mul>
                              </mul>
                            </sin>
                          </sin>
                          <sub>
                            <sub>
                              <add>
                                <pi />
                                <lrf />
                              </add>
                              <div>
                                <segment_id />
                                <sin>
                                  <sin>
                                    <div>
                                      <const value="0.5217497401831357" />
                                      <time />
                                    </div>
                                  </sin>
                                </sin>
                              </div>
                            </sub>
                            <sub>
                              <div>
                                <segment_id />
                                <sin>
                                  <sin>
                                    <div>
                                      <const value="0.5217497401831357" />
                                      <time />
                                    </div>
                                  </sin>
                                </sin>
                              </div>
                              <div>
                                <const value="0.5217497401831357" />
                                <time />
                              </div>
                            </sub>
                          </sub>
                        </div>
                      </div>
                    </sub>
                    <sub>
                      <div>
                        <segment_id />
                        <add>
                          <segment_id />
                          <segment_id />
                        </add>
                      </div>
                      <add>
                        <cos>
                          <div>
                            <const value="1.9191466552697893" />
                            <add>
                              <div>
                                <lrf />
                                <lrf />
                              </div>
                              <sin>
                                <sub>
                                  <const value="0.5004259311849815" />
                                  <time />
                                </sub>
                              </sin>
                            </add>
                          </div>
                        </cos>
                        <mul>
                          <pi />
                          <cos>
                            <cos>
                              <sub>
                                <pi />
                                <lrf />
                              </sub>
                            </cos>
                          </cos>
                        </mul>
                      </add>
                    </sub>
                  </sub>
                </div>
                <sub>
                  <sub>
                    <cos>
                      <const value="0.6299028815123939" />
                    </cos>
                    <add>
                      <div>
                        <sin>
                          <sub>
                            <div>
                              <cos>
                                <mul>
                                  <sub>
                                    <cos>
                                      <cos>
                                        <mul>
                                          <sub>
                                            <cos>
                                              <sub>
                                                <sin>
                                                  <sin>
                                                    <div>
                                                      <const value="0.5217497401831357" />
                                                      <time />
                                                    </div>
                                                  </sin>
                                                </sin>
                                                <sin>
                                                  <sin>
                                                    <lrf />
                                                  </sin>
                                                </sin>
                                              </sub>
                                            </cos>
                                            <sin>
                                              <pi />
                                            </sin>
                                          </sub>
                                          <segment_id />
                                        </mul>
                                      </cos>
                                    </cos>
                                    <sin>
                                      <pi />
                                    </sin>
                                  </sub>
                                  <segment_id />
                                </mul>
                              </cos>
                              <mul>
                                <mul>
                                  <time />
                                  <pi />
                                </mul>
                                <time />
                              </mul>
                            </div>
                            <const value="1.936106521194348" />
                          </sub>
                        </sin>
                        <mul>
                          <mul>
                            <time />
                            <pi />
                          </mul>
                          <time />
                        </mul>
                      </div>
                      <add>
                        <time />
                        <pi />
                      </add>
                    </add>
                  </sub>
                  <cos>
                    <sub>
                      <segment_id />
                      <time />
                    </sub>
                  </cos>
                </sub>
              </add>
            </sub>
          </sub>
        </sin>
      </horizontal>
      <vertical>
        <mul>
          <pi />
          <adf />
        </mul>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="9" fitness="89.41601847901481" generation="33" index="21" scene="corridor" terrain="rough" map_seed="9089637782326900261" trial_seeds="18333073109044720154">
    <genome version="2">
      <lrf orientation="139" range="203" threshold="165" />
      <horizontal>
        <sin>
          <sub>
            <sub>
              <time />
              <pi />
            </sub>
            <sub>
              <cos>
                <const value="0.6299028815123939" />
              </cos>
              <add>
                <div>
                  <sin>
                    <sin>
                      <div>
                        <const value="0.5217497401831357" />
                        <time />
                      </div>
                    </sin>
                  </sin>
                  <add>
                    <time />
                    <const value="0.6299028815123939" />
                  </add>
                </div>
                <sub>
                  <sub>
                    <cos>
                      <const value="0.6299028815123939" />
                    </cos>
                    <add>
                      <div>
                        <sin>
                          <add>
                            <div>
                              <sin>
                                <sub>
                                  <sub>
                                    <div>
                                      <segment_id />
                                      <sin>
                                        <sin>
                                          <div>
                                            <const value="0.5217497401831357" />
                                            <time />
                                          </div>
                                        </sin>
                                      </sin>
                                    </div>
                                    <div>
                                      <const value="0.5217497401831357" />
                                      <time />
                                    </div>
                                  </sub>
                                  <const value="1.936106521194348" />
                                </sub>
                              </sin>
                              <mul>
                                <mul>
                                  <time />
                                  <pi />
                                </mul>
                                <time />
                              </mul>
                            </div>
                            <add>
                              <time />
                              <pi />
                            </add>
                          </add>
                        </sin>
                        <mul>
                          <mul>
                            <time />
                            <pi />
                          </mul>
                          <time />
                        </mul>
                      </div>
                      <add>
                        <time />
                        <pi />
                      </add>
                    </add>
                  </sub>
                  <cos>
                    <sub>
                      <segment_id />
                      <time />
                    </sub>
                  </cos>
                </sub>
              </add>
            </sub>
          </sub>
        </sin>
      </horizontal>
      <vertical>
        <mul>
          <pi />
          <adf />
        </mul>
      </vertical>
    </genome>
  </entry>
</hall_of_fame>
