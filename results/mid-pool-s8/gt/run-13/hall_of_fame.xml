<?xml version="1.0" encoding="UTF-8"?>
<hall_of_fame version="1" size="10" aggregate="mean">
  <entry stage="2" rank="0" fitness="122.57654227337946" generation="18" index="37" scene="corridor" terrain="rough" map_seed="5667158791354271799" trial_seeds="3958909262855928062">
    <genome version="2">
      <lrf orientation="208" range="160" threshold="63" />
      <horizontal>
        <sub>
          <div>
            <cos>
              <cos>
                <time />
              </cos>
            </cos>
            <sub>
              <sin>
                <segment_id />
              </sin>
              <div>
                <sin>
                  <time />
                </sin>
                <cos>
                  <const value="1.598750241797609" />
                </cos>
              </div>
            </sub>
          </div>
          <mul>
            <lrf />
            <mul>
              <lrf />
              <mul>
                <sin>
                  <segment_id />
                </sin>
                <sub>
                  <cos>
                    <lrf />
                  </cos>
                  <mul>
                    <cos>
                      <cos>
                        <time />
                      </cos>
                    </cos>
                    <sub>
                      <cos>
                        <const value="0.9727330469693232" />
                      </cos>
                      <sin>
                        <lrf />
                      </sin>
                    </sub>
                  </mul>
                </sub>
              </mul>
            </mul>
          </mul>
        </sub>
      </horizontal>
      <vertical>
        <sub>
          <cos>
            <sub>
              <add>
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
                              <time />
                              <time />
                            </add>
                            <cos>
                              <const value="0.9026762387436846" />
                            </cos>
                          </add>
                          <cos>
                            <sin>
                              <pi />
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
          <mul>
            <lrf />
            <mul>
              <adf />
              <sin>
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
                          <div>
                            <mul>
                              <sub>
                                <segment_id />
                                <const value="1.7658295146558598" />
                              </sub>
                              <sin>
                                <time />
                              </sin>
                            </mul>
                            <sin>
                              <div>
                                <lrf />
                                <pi />
                              </div>
                            </sin>
                          </div>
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
              </sin>
            </mul>
          </mul>
        </sub>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="1" fitness="112.96929406229853" generation="14" index="1" scene="corridor" terrain="rough" map_seed="1538705771496169274" trial_seeds="1800605477655291419">
    <genome version="2">
      <lrf orientation="208" range="160" threshold="63" />
      <horizontal>
        <sub>
          <div>
            <sin>
              <time />
            </sin>
            <sub>
              <sin>
                <sin>
                  <div>
                    <div>
                      <sin>
                        <segment_id />
                      </sin>
                      <const value="1.598750241797609" />
                    </div>
                    <sub>
                      <sin>
                        <sin>
                          <segment_id />
                        </sin>
                      </sin>
                      <mul>
                        <cos>
                          <sub>
                            <sin>
                              <segment_id />
                            </sin>
                            <mul>
                              <lrf />
                              <add>
                                <cos>
                                  <const value="0.6436974654594385" />
                                </cos>
                                <add>
                                  <sin>
                                    <time />
                                  </sin>
                                  <mul>
                                    <sin>
                                      <time />
                                    </sin>
                                    <sub>
                                      <cos>
                                        <lrf />
                                      </cos>
                                      <mul>
                                        <cos>
                                          <cos>
                                            <time />
                                          </cos>
                                        </cos>
                                        <sub>
                                          <cos>
                                            <const value="0.9727330469693232" />
                                          </cos>
                                          <sin>
                                            <lrf />
                                          </sin>
                                        </sub>
                                      </mul>
                                    </sub>
                                  </mul>
                                </add>
                              </add>
                            </mul>
                          </sub>
                        </cos>
                        <mul>
                          <sin>
                            <time />
                          </sin>
                          <sin>
                            <time />
                          </sin>
                        </mul>
                      </mul>
                    </sub>
                  </div>
                </sin>
              </sin>
              <div>
                <sin>
                  <time />
                </sin>
                <cos>
                  <const value="1.598750241797609" />
                </cos>
              </div>
            </sub>
          </div>
          <mul>
            <lrf />
            <mul>
              <lrf />
              <mul>
                <sin>
                  <segment_id />
                </sin>
                <sub>
                  <cos>
                    <lrf />
                  </cos>
                  <mul>
                    <cos>
                      <cos>
                        <time />
                      </cos>
                    </cos>
                    <sub>
                      <cos>
                        <const value="0.9727330469693232" />
                      </cos>
                      <sin>
                        <lrf />
                      </sin>
                    </sub>
                  </mul>
                </sub>
              </mul>
            </mul>
          </mul>
        </sub>
      </horizontal>
      <vertical>
        <sub>
          <cos>
            <sub>
              <add>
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
                              <time />
                              <time />
                            </add>
                            <cos>
                              <const value="0.9026762387436846" />
                            </cos>
                          </add>
                          <cos>
                            <sin>
                              <pi />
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
          <mul>
            <lrf />
            <mul>
              <adf />
              <sin>
                <sub>
                  <div>
                    <mul>
                      <sub>
                        <segment_id />
                        <const value="1.7658295146558598" />
                      </sub>
                      <sin>
                        <time />
                      </sin>
                    </mul>
                    <sin>
                      <div>
                        <lrf />
                        <pi />
                      </div>
                    </sin>
                  </div>
                  <cos>
                    <cos>
                      <sub>
                        <add>
                          <add>
                            <time />
                            <segment_id />
                          </add>
                          <mul>
                            <sub>
                              <pi />
                              <const value="0.15833674761568073" />
                            </sub>
                            <sin>
                              <pi />
                            </sin>
                          </mul>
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
              </sin>
            </mul>
          </mul>
        </sub>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="2" fitness="105.92582696962815" generation="14" index="39" scene="corridor" terrain="rough" map_seed="1538705771496169274" trial_seeds="1800605477655291419">
    <genome version="2">
      <lrf orientation="208" range="160" threshold="63" />
      <horizontal>
        <sub>
          <div>
            <sin>
              <time />
            </sin>
            <sub>
              <sin>
                <sin>
                  <div>
                    <div>
                      <sin>
                        <segment_id />
                      </sin>
                      <const value="1.598750241797609" />
                    </div>
                    <sub>
                      <sin>
                        <sin>
                          <segment_id />
                        </sin>
                      </sin>
                      <mul>
                        <cos>
                          <sub>
                            <sin>
                              <segment_id />
                            </sin>
                            <mul>
                              <lrf />
                              <add>
                                <cos>
                                  <const value="0.6436974654594385" />
                                </cos>
                                <add>
                                  <sin>
                                    <time />
                                  </sin>
                                  <mul>
                                    <sin>
                                      <time />
                                    </sin>
                                    <sub>
                                      <cos>
                                        <lrf />
                                      </cos>
                                      <mul>
                                        <cos>
                                          <cos>
                                            <time />
                                          </cos>
                                        </cos>
                                        <sub>
                                          <cos>
                                            <const value="0.9727330469693232" />
                                          </cos>
                                          <sin>
                                            <lrf />
                                          </sin>
                                        </sub>
                                      </mul>
                                    </sub>
                                  </mul>
                                </add>
                              </add>
                            </mul>
                          </sub>
                        </cos>
                        <mul>
                          <sin>
                            <time />
                          </sin>
                          <sin>
                            <time />
                          </sin>
                        </mul>
                      </mul>
                    </sub>
                  </div>
                </sin>
              </sin>
              <div>
                <sin>
                  <time />
                </sin>
                <cos>
                  <const value="1.598750241797609" />
                </cos>
              </div>
            </sub>
          </div>
          <mul>
            <lrf />
            <mul>
              <lrf />
              <mul>
                <sin>
                  <segment_id />
                </sin>
                <sub>
                  <cos>
                    <lrf />
                  </cos>
                  <mul>
                    <cos>
                      <cos>
                        <time />
                      </cos>
                    </cos>
                    <sub>
                      <cos>
                        <const value="0.9727330469693232" />
                      </cos>
                      <sin>
                        <lrf />
                      </sin>
                    </sub>
                  </mul>
                </sub>
              </mul>
            </mul>
          </mul>
        </sub>
      </horizontal>
      <vertical>
        <sub>
          <cos>
            <sub>
              <add>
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
                              <time />
                              <time />
                            </add>
                            <cos>
                              <const value="0.9026762387436846" />
                            </cos>
                          </add>
                          <cos>
                            <sin>
                              <pi />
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
          <mul>
            <lrf />
            <mul>
              <adf />
              <sin>
                <sub>
                  <div>
                    <mul>
                      <sub>
                        <segment_id />
                        <const value="1.7658295146558598" />
                      </sub>
                      <sin>
                        <time />
                      </sin>
                    </mul>
                    <sin>
                      <div>
                        <lrf />
                        <pi />
                      </div>
                    </sin>
                  </div>
                  <cos>
                    <cos>
                      <sub>
                        <add>
                          <add>
                            <time />
                            <segment_id />
                          </add>
                          <mul>
                            <sub>
                              <add>
                                <lrf />
                                <adf />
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
                                        <pi />
                                      </sin>
                                    </cos>
                                  </sub>
                                </cos>
                              </cos>
                            </sub>
                            <sin>
                              <pi />
                            </sin>
                          </mul>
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
              </sin>
            </mul>
          </mul>
        </sub>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="3" fitness="101.34503856893674" generation="14" index="8" scene="corridor" terrain="rough" map_seed="1538705771496169274" trial_seeds="1800605477655291419">
    <genome version="2">
      <lrf orientation="208" range="160" threshold="56" />
      <horizontal>
        <sub>
          <div>
            <sin>
              <time />
            </sin>
            <sub>
              <sin>
                <sin>
                  <div>
                    <div>
                      <sin>
                        <segment_id />
                      </sin>
                      <const value="1.598750241797609" />
                    </div>
                    <sub>
                      <sin>
                        <sin>
                          <segment_id />
                        </sin>
                      </sin>
                      <mul>
                        <cos>
                          <sub>
                            <sin>
                              <segment_id />
                            </sin>
                            <mul>
                              <lrf />
                              <add>
                                <cos>
                                  <const value="0.6436974654594385" />
                                </cos>
                                <add>
                                  <sin>
                                    <time />
                                  </sin>
                                  <mul>
                                    <sin>
                                      <time />
                                    </sin>
                                    <sub>
                                      <cos>
                                        <lrf />
                                      </cos>
                                      <mul>
                                        <cos>
                                          <cos>
                                            <time />
                                          </cos>
                                        </cos>
                                        <sub>
                                          <cos>
                                            <const value="0.9727330469693232" />
                                          </cos>
                                          <sin>
                                            <lrf />
                                          </sin>
                                        </sub>
                                      </mul>
                                    </sub>
                                  </mul>
                                </add>
                              </add>
                            </mul>
                          </sub>
                        </cos>
                        <mul>
                          <sin>
                            <time />
                          </sin>
                          <sin>
                            <time />
                          </sin>
                        </mul>
                      </mul>
                    </sub>
                  </div>
                </sin>
              </sin>
              <div>
                <sin>
                  <time />
                </sin>
                <cos>
                  <const value="1.598750241797609" />
                </cos>
              </div>
            </sub>
          </div>
          <mul>
            <lrf />
            <mul>
              <lrf />
              <mul>
                <sin>
                  <segment_id />
                </sin>
                <sub>
                  <cos>
                    <lrf />
                  </cos>
                  <mul>
                    <cos>
                      <cos>
                        <time />
                      </cos>
                    </cos>
                    <sub>
                      <cos>
                        <const value="0.9727330469693232" />
                      </cos>
                      <sin>
                        <lrf />
                      </sin>
                    </sub>
                  </mul>
                </sub>
              </mul>
            </mul>
          </mul>
        </sub>
      </horizontal>
      <vertical>
        <sub>
          <cos>
            <sub>
              <add>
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
                              <time />
                              <time />
                            </add>
                            <cos>
                              <const value="0.9026762387436846" />
                            </cos>
                          </add>
                          <cos>
                            <sin>
                              <pi />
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
          <mul>
            <lrf />
            <mul>
              <adf />
              <sin>
                <sub>
                  <div>
                    <mul>
                      <sub>
                        <segment_id />
                        <const value="1.7658295146558598" />
                      </sub>
                      <sin>
                        <time />
                      </sin>
                    </mul>
                    <sin>
                      <div>
                        <lrf />
                        <pi />
                      </div>
                    </sin>
                  </div>
                  <cos>
                    <cos>
                      <sub>
                        <add>
                          <add>
                            <time />
                            <segment_id />
                          </add>
                          <mul>
                            <sub>
                              <pi />
                              <const value="0.15833674761568073" />
                            </sub>
                            <sin>
                              <pi />
                            </sin>
                          </mul>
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
              </sin>
            </mul>
          </mul>
        </sub>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="4" fitness="100.6639885392932" generation="16" index="25" scene="corridor" terrain="rough" map_seed="3379458622004804713" trial_seeds="9377271311530816401">
    <genome version="2">
      <lrf orientation="208" range="160" threshold="63" />
      <horizontal>
        <sub>
          <div>
            <sin>
              <time />
            </sin>
            <sub>
              <sin>
                <sin>
                  <div>
                    <div>
                      <sin>
                        <segment_id />
                      </sin>
                      <const value="1.598750241797609" />
                    </div>
                    <sub>
                      <sin>
                        <sin>
                          <segment_id />
                        </sin>
                      </sin>
                      <mul>
                        <cos>
                          <sub>
                            <sin>
                              <segment_id />
                            </sin>
                            <mul>
                              <lrf />
                              <add>
                                <cos>
                                  <const value="0.6436974654594385" />
                                </cos>
                                <add>
                                  <sin>
                                    <time />
                                  </sin>
                                  <mul>
                                    <sin>
                                      <time />
                                    </sin>
                                    <sub>
                                      <cos>
                                        <lrf />
                                      </cos>
                                      <mul>
                                        <cos>
                                          <cos>
                                            <time />
                                          </cos>
                                        </cos>
                                        <sub>
                                          <cos>
                                            <const value="0.9727330469693232" />
                                          </cos>
                                          <sin>
                                            <lrf />
                                          </sin>
                                        </sub>
                                      </mul>
                                    </sub>
                                  </mul>
                                </add>
                              </add>
                            </mul>
                          </sub>
                        </cos>
                        <mul>
                          <sin>
                            <time />
                          </sin>
                          <sin>
                            <time />
                          </sin>
                        </mul>
                      </mul>
                    </sub>
                  </div>
                </sin>
              </sin>
              <div>
                <sin>
                  <time />
                </sin>
                <cos>
                  <const value="1.598750241797609" />
                </cos>
              </div>
            </sub>
          </div>
          <mul>
            <lrf />
            <mul>
              <lrf />
              <mul>
                <sin>
                  <segment_id />
                </sin>
                <sub>
                  <cos>
                    <lrf />
                  </cos>
                  <mul>
                    <cos>
                      <cos>
                        <time />
                      </cos>
                    </cos>
                    <sub>
                      <cos>
                        <const value="0.9727330469693232" />
                      </cos>
                      <sin>
                        <lrf />
                      </sin>
                    </sub>
                  </mul>
                </sub>
              </mul>
            </mul>
          </mul>
        </sub>
      </horizontal>
      <vertical>
        <sub>
          <cos>
            <sub>
              <add>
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
          <mul>
            <lrf />
            <mul>
              <adf />
              <sin>
                <sub>
                  <div>
                    <mul>
                      <sub>
                        <segment_id />
                        <const value="1.7658295146558598" />
                      </sub>
                      <sin>
                        <time />
                      </sin>
                    </mul>
                    <sin>
                      <div>
                        <lrf />
                        <pi />
                      </div>
                    </sin>
                  </div>
                  <cos>
                    <cos>
                      <sub>
                        <add>
                          <add>
                            <time />
                            <segment_id />
                          </add>
                          <mul>
                            <sub>
                              <pi />
                              <const value="0.15833674761568073" />
                            </sub>
                            <sin>
                              <pi />
                            </sin>
                          </mul>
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
              </sin>
            </mul>
          </mul>
        </sub>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="5" fitness="91.8192252167145" generation="18" index="22" scene="corridor" terrain="rough" map_seed="5667158791354271799" trial_seeds="3958909262855928062">
    <genome version="2">
      <lrf orientation="89" range="62" threshold="63" />
      <horizontal>
        <div>
          <sin>
            <time />
          </sin>
          <sub>
            <sin>
              <sin>
                <div>
                  <sin>
                    <time />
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
              </sin>
            </sin>
            <div>
              <sin>
                <segment_id />
              </sin>
              <const value="0.4144608935999259" />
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
                <cos>
                  <sin>
                    <div>
                      <lrf />
                      <pi />
                    </div>
                  </sin>
                </cos>
              </cos>
            </add>
            <cos>
              <sin>
                <time />
              </sin>
            </cos>
          </sub>
        </cos>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="6" fitness="91.80326766439849" generation="11" index="43" scene="corridor" terrain="rough" map_seed="4486552931854589564" trial_seeds="365640880815403802">
    <genome version="2">
      <lrf orientation="208" range="160" threshold="169" />
      <horizontal>
        <sub>
          <div>
            <sin>
              <time />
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
                <sin>
                  <div>
                    <sin>
                      <segment_id />
                    </sin>
                    <const value="1.598750241797609" />
                  </div>
                </sin>
              </div>
            </sub>
          </div>
          <mul>
            <lrf />
            <add>
              <cos>
                <const value="0.6436974654594385" />
              </cos>
              <cos>
                <cos>
                  <const value="0.916667654813107" />
                </cos>
              </cos>
            </add>
          </mul>
        </sub>
      </horizontal>
      <vertical>
        <sub>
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
                      <lrf />
                      <adf />
                    </add>
                    <cos>
                      <cos>
                        <sin>
                          <div>
                            <lrf />
                            <pi />
                          </div>
                        </sin>
                      </cos>
                    </cos>
                  </sub>
                </cos>
              </cos>
            </sub>
          </cos>
          <mul>
            <lrf />
            <mul>
              <adf />
              <sin>
                <mul>
                  <mul>
                    <mul>
                      <sub>
                        <div>
                          <lrf />
                          <time />
                        </div>
                        <sin>
                          <segment_id />
                        </sin>
                      </sub>
                      <sin>
                        <sin>
                          <div>
                            <div>
                              <sub>
                                <pi />
                                <lrf />
                              </sub>
                              <sin>
                                <adf />
                              </sin>
                            </div>
                            <sin>
                              <cos>
                                <time />
                              </cos>
                            </sin>
                          </div>
                        </sin>
                      </sin>
                    </mul>
                    <sin>
                      <pi />
                    </sin>
                  </mul>
                  <sin>
                    <sin>
                      <mul>
                        <sub>
                          <div>
                            <lrf />
                            <time />
                          </div>
                          <sin>
                            <segment_id />
                          </sin>
                        </sub>
                        <sin>
                          <sin>
                            <div>
                              <sin>
                                <add>
                                  <time />
                                  <segment_id />
                                </add>
                              </sin>
                              <sin>
                                <cos>
                                  <time />
                                </cos>
                              </sin>
                            </div>
                          </sin>
                        </sin>
                      </mul>
                    </sin>
                  </sin>
                </mul>
              </sin>
            </mul>
          </mul>
        </sub>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="7" fitness="91.37165004024926" generation="9" index="14" scene="corridor" terrain="rough" map_seed="1426320853982743170" trial_seeds="2858168617395356669">
    <genome version="2">
      <lrf orientation="208" range="160" threshold="63" />
      <horizontal>
        <sub>
          <div>
            <sin>
              <time />
            </sin>
            <sub>
              <sin>
                <sin>
                  <div>
                    <div>
                      <sin>
                        <segment_id />
                      </sin>
                      <const value="1.598750241797609" />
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
                </sin>
              </sin>
              <div>
                <sin>
                  <time />
                </sin>
                <cos>
                  <const value="1.598750241797609" />
                </cos>
              </div>
            </sub>
          </div>
          <mul>
            <lrf />
            <mul>
              <lrf />
              <mul>
                <sin>
                  <segment_id />
                </sin>
                <sub>
                  <cos>
                    <lrf />
                  </cos>
                  <mul>
                    <cos>
                      <cos>
                        <time />
                      </cos>
                    </cos>
                    <sub>
                      <cos>
                        <const value="0.9727330469693232" />
                      </cos>
                      <sin>
                        <lrf />
                      </sin>
                    </sub>
                  </mul>
                </sub>
              </mul>
            </mul>
          </mul>
        </sub>
      </horizontal>
      <vertical>
        <sub>
          <cos>
            <sub>
              <add>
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
                              <time />
                              <time />
                            </add>
                            <cos>
                              <const value="0.9026762387436846" />
                            </cos>
                          </add>
                          <cos>
                            <sin>
                              <pi />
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
          <mul>
            <lrf />
            <mul>
              <adf />
              <sin>
                <mul>
                  <mul>
                    <sub>
                      <pi />
                      <const value="0.15833674761568073" />
                    </sub>
                    <sin>
                      <pi />
                    </sin>
                  </mul>
                  <sin>
                    <sin>
                      <mul>
                        <sub>
                          <div>
                            <lrf />
                            <time />
                          </div>
                          <sin>
                            <segment_id />
                          </sin>
                        </sub>
                        <sin>
                          <sin>
                            <div>
                              <div>
                                <sub>
                                  <pi />
                                  <lrf />
                                </sub>
                                <sin>
                                  <adf />
                                </sin>
                              </div>
                              <sin>
                                <cos>
                                  <time />
                                </cos>
                              </sin>
                            </div>
                          </sin>
                        </sin>
                      </mul>
                    </sin>
                  </sin>
                </mul>
              </sin>
            </mul>
          </mul>
        </sub>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="8" fitness="90.92828200342952" generation="16" index="42" scene="corridor" terrain="rough" map_seed="3379458622004804713" trial_seeds="9377271311530816401">
    <genome version="2">
      <lrf orientation="208" range="160" threshold="63" />
      <horizontal>
        <sub>
          <div>
            <sin>
              <time />
            </sin>
            <sub>
              <sin>
                <sin>
                  <div>
                    <div>
                      <sin>
                        <segment_id />
                      </sin>
                      <const value="1.598750241797609" />
                    </div>
                    <sub>
                      <sin>
                        <sin>
                          <segment_id />
                        </sin>
                      </sin>
                      <mul>
                        <cos>
                          <sub>
                            <sin>
                              <segment_id />
                            </sin>
                            <mul>
                              <lrf />
                              <add>
                                <cos>
                                  <const value="0.6436974654594385" />
                                </cos>
                                <add>
                                  <sin>
                                    <time />
                                  </sin>
                                  <mul>
                                    <mul>
                                      <cos>
                                        <cos>
                                          <time />
                                        </cos>
                                      </cos>
                                      <sub>
                                        <cos>
                                          <const value="0.9727330469693232" />
                                        </cos>
                                        <sin>
                                          <lrf />
                                        </sin>
                                      </sub>
                                    </mul>
                                    <sub>
                                      <cos>
                                        <lrf />
                                      </cos>
                                      <mul>
                                        <cos>
                                          <cos>
                                            <time />
                                          </cos>
                                        </cos>
                                        <sub>
                                          <cos>
                                            <const value="0.9727330469693232" />
                                          </cos>
                                          <sin>
                                            <lrf />
                                          </sin>
                                        </sub>
                                      </mul>
                                    </sub>
                                  </mul>
                                </add>
                              </add>
                            </mul>
                          </sub>
                        </cos>
                        <mul>
                          <sin>
                            <time />
                          </sin>
                          <sin>
                            <time />
                          </sin>
                        </mul>
                      </mul>
                    </sub>
                  </div>
                </sin>
              </sin>
              <div>
                <sin>
                  <time />
                </sin>
                <cos>
                  <const value="1.598750241797609" />
                </cos>
              </div>
            </sub>
          </div>
          <mul>
            <lrf />
            <mul>
              <lrf />
              <mul>
                <sin>
                  <segment_id />
                </sin>
                <sub>
                  <cos>
                    <lrf />
                  </cos>
                  <mul>
                    <cos>
                      <cos>
                        <time />
                      </cos>
                    </cos>
                    <sub>
                      <cos>
                        <const value="0.9727330469693232" />
                      </cos>
                      <sin>
                        <lrf />
                      </sin>
                    </sub>
                  </mul>
                </sub>
              </mul>
            </mul>
          </mul>
        </sub>
      </horizontal>
      <vertical>
        <sub>
          <cos>
            <sub>
              <add>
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
                              <time />
                              <time />
                            </add>
                            <cos>
                              <const value="0.9026762387436846" />
                            </cos>
                          </add>
                          <cos>
                            <sin>
                              <pi />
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
          <mul>
            <lrf />
            <mul>
              <adf />
              <sin>
                <sub>
                  <div>
                    <mul>
                      <sub>
                        <segment_id />
                        <const value="1.7658295146558598" />
                      </sub>
                      <sin>
                        <time />
                      </sin>
                    </mul>
                    <sin>
                      <div>
                        <lrf />
                        <pi />
                      </div>
                    </sin>
                  </div>
                  <cos>
                    <cos>
                      <sub>
                        <add>
                          <add>
                            <time />
                            <segment_id />
                          </add>
                          <mul>
                            <sub>
                              <pi />
                              <const value="0.15833674761568073" />
                            </sub>
                            <sin>
                              <pi />
                            </sin>
                          </mul>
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
              </sin>
            </mul>
          </mul>
        </sub>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="9" fitness="90.04759440920714" generation="17" index="37" scene="corridor" terrain="rough" map_seed="5339162132694596513" trial_seeds="6149164271644661221">
    <genome version="2">
      <lrf orientation="208" range="160" threshold="94" />
      <horizontal>
        <sub>
          <div>
            <sin>
              <time />
            </sin>
            <sub>
              <sin>
                <sin>
                  <div>
                    <div>
                      <sin>
                        <segment_id />
                      </sin>
                      <const value="1.598750241797609" />
                    </div>
                    <sub>
                      <sin>
                        <sin>
                          <segment_id />
                        </sin>
                      </sin>
                      <mul>
                        <cos>
                          <sub>
                            <sin>
                              <segment_id />
                            </sin>
                            <mul>
                              <lrf />
                              <add>
                                <cos>
                                  <const value="0.6436974654594385" />
                                </cos>
                                <add>
                                  <sin>
                                    <time />
                                  </sin>
                                  <mul>
                                    <mul>
                                      <cos>
                                        <cos>
                                          <time />
                                        </cos>
                                      </cos>
                                      <sub>
                                        <cos>
                                          <const value="0.9727330469693232" />
                                        </cos>
                                        <sin>
                                          <lrf />
                                        </sin>
                                      </sub>
                                    </mul>
                                    <sub>
                                      <cos>
                                        <lrf />
                                      </cos>
                                      <mul>
                                        <cos>
                                          <cos>
                                            <time />
                                          </cos>
                                        </cos>
                                        <sub>
                                          <cos>
                                            <const value="0.9727330469693232" />
                                          </cos>
                                          <sin>
                                            <lrf />
                                          </sin>
                                        </sub>
                                      </mul>
                                    </sub>
                                  </mul>
                                </add>
                              </add>
                            </mul>
                          </sub>
                        </cos>
                        <mul>
                          <sin>
                            <time />
                          </sin>
                          <sin>
                            <time />
                          </sin>
                        </mul>
                      </mul>
                    </sub>
                  </div>
                </sin>
              </sin>
              <div>
                <sin>
                  <time />
                </sin>
                <cos>
                  <const value="1.598750241797609" />
                </cos>
              </div>
            </sub>
          </div>
          <mul>
            <lrf />
            <mul>
              <lrf />
              <mul>
                <sin>
                  <segment_id />
                </sin>
                <sub>
                  <cos>
                    <lrf />
                  </cos>
                  <mul>
                    <cos>
                      <cos>
                        <time />
                      </cos>
                    </cos>
                    <sub>
                      <cos>
                        <const value="0.9727330469693232" />
                      </cos>
                      <sin>
                        <lrf />
                      </sin>
                    </sub>
                  </mul>
                </sub>
              </mul>
            </mul>
          </mul>
        </sub>
      </horizontal>
      <vertical>
        <sub>
          <cos>
            <sub>
              <add>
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
                              <time />
                              <time />
                            </add>
                            <cos>
                              <const value="0.9026762387436846" />
                            </cos>
                          </add>
                          <cos>
                            <sin>
                              <pi />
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
          <mul>
            <lrf />
            <mul>
              <adf />
              <sin>
                <sub>
                  <div>
                    <mul>
                      <sub>
                        <segment_id />
                        <const value="1.7658295146558598" />
                      </sub>
                      <sin>
                        <time />
                      </sin>
                    </mul>
                    <sin>
                      <div>
                        <lrf />
                        <pi />
                      </div>
                    </sin>
                  </div>
                  <cos>
                    <cos>
                      <sub>
                        <add>
                          <add>
                            <time />
                            <segment_id />
                          </add>
                          <mul>
                            <sub>
                              <pi />
                              <const value="0.15833674761568073" />
                            </sub>
                            <sin>
                              <pi />
                            </sin>
                          </mul>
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
              </sin>
            </mul>
          </mul>
        </sub>
      </vertical>
    </genome>
  </entry>
</hall_of_fame>
