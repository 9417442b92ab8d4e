<?xml version="1.0" encoding="UTF-8"?>
<hall_of_fame version="1" size="10" aggregate="mean">
  <entry stage="2" rank="0" fitness="55.72889208779866" generation="31" index="152" scene="corridor" terrain="smooth" map_seed="1" trial_seeds="15556031762328891128">
    <genome version="2">
      <lrf orientation="65" range="26" threshold="164" />
      <horizontal>
        <sub>
          <sub>
            <cos>
              <sin>
                <sin>
                  <segment_id />
                </sin>
              </sin>
            </cos>
            <cos>
              <sin>
                <cos>
                  <cos>
                    <add>
                      <div>
                        <cos>
                          <const value="0.10198904027448763" />
                        </cos>
                        <add>
                          <add>
                            <const value="1.5804305996828174" />
                            <cos>
                              <div>
                                <cos>
                                  <const value="0.10198904027448763" />
                                </cos>
                                <mul>
                                  <const value="1.9593186980018031" />
                                  <const value="0.8061281202886739" />
                                </mul>
                              </div>
                            </cos>
                          </add>
                          <time />
                        </add>
                      </div>
                      <add>
                        <time />
                        <time />
                      </add>
                    </add>
                  </cos>
                </cos>
              </sin>
            </cos>
          </sub>
          <mul>
            <lrf />
            <sub>
              <time />
              <div>
                <sin>
                  <cos>
                    <cos>
                      <mul>
                        <lrf />
                        <sin>
                          <lrf />
                        </sin>
                      </mul>
                    </cos>
                  </cos>
                </sin>
                <add>
                  <cos>
                    <add>
                      <div>
                        <cos>
                          <const value="0.10198904027448763" />
                        </cos>
                        <add>
                          <add>
                            <const value="1.5804305996828174" />
                            <cos>
                              <div>
                                <cos>
                                  <const value="0.10198904027448763" />
                                </cos>
                                <mul>
                                  <const value="1.9593186980018031" />
                                  <const value="0.8061281202886739" />
                                </mul>
                              </div>
                            </cos>
                          </add>
                          <time />
                        </add>
                      </div>
                      <add>
                        <time />
                        <time />
                      </add>
                    </add>
                  </cos>
                  <add>
                    <time />
                    <time />
                  </add>
                </add>
              </div>
            </sub>
          </mul>
        </sub>
      </horizontal>
      <vertical>
        <add>
          <div>
            <sin>
              <sin>
                <mul>
                  <pi />
                  <pi />
                </mul>
              </sin>
            </sin>
            <sin>
              <sub>
                <add>
                  <time />
                  <adf />
                </add>
                <sub>
                  <time />
                  <adf />
                </sub>
              </sub>
            </sin>
          </div>
          <mul>
            <lrf />
            <sub>
              <cos>
                <sub>
                  <add>
                    <time />
                    <adf />
                  </add>
                  <sub>
                    <time />
                    <adf />
                  </sub>
                </sub>
              </cos>
              <div>
                <sin>
                  <sub>
                    <add>
                      <cos>
                        <pi />
                      </cos>
                      <add>
                        <div>
                          <sin>
                            <sin>
                              <mul>
                                <pi />
                                <pi />
                              </mul>
                            </sin>
                          </sin>
                          <sin>
                            <sub>
                              <add>
                                <time />
                                <adf />
                              </add>
                              <sub>
                                <time />
                                <adf />
                              </sub>
                            </sub>
                          </sin>
                        </div>
                        <lrf />
                      </add>
                    </add>
                    <sin>
                      <add>
                        <time />
                        <adf />
                      </add>
                    </sin>
                  </sub>
                </sin>
                <sin>
                  <sub>
                    <add>
                      <time />
                      <adf />
                    </add>
                    <sub>
                      <time />
                      <adf />
                    </sub>
                  </sub>
                </sin>
              </div>
            </sub>
          </mul>
        </add>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="1" fitness="55.033597352913" generation="11" index="159" scene="corridor" terrain="smooth" map_seed="1" trial_seeds="6769003496778018468">
    <genome version="2">
      <lrf orientation="147" range="221" threshold="164" />
      <horizontal>
        <sub>
          <cos>
            <time />
          </cos>
          <mul>
            <lrf />
            <sub>
              <segment_id />
              <cos>
                <sin>
                  <lrf />
                </sin>
              </cos>
            </sub>
          </mul>
        </sub>
      </horizontal>
      <vertical>
        <sub>
          <sub>
            <mul>
              <add>
                <sub>
                  <cos>
                    <time />
                  </cos>
                  <sin>
                    <const value="0.5160189901395684" />
                  </sin>
                </sub>
                <sin>
                  <div>
                    <pi />
                    <time />
                  </div>
                </sin>
              </add>
              <div>
                <cos>
                  <cos>
                    <mul>
                      <pi />
                      <pi />
                    </mul>
                  </cos>
                </cos>
                <add>
                  <mul>
                    <const value="1.8245130231597129" />
                    <sin>
                      <div>
                        <pi />
                        <time />
                      </div>
                    </sin>
                  </mul>
                  <time />
                </add>
              </div>
            </mul>
            <cos>
              <time />
            </cos>
          </sub>
          <mul>
            <lrf />
            <sub>
              <segment_id />
              <pi />
            </sub>
          </mul>
        </sub>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="2" fitness="54.65352904998536" generation="12" index="36" scene="corridor" terrain="smooth" map_seed="1" trial_seeds="1786694898514021691">
    <genome version="2">
      <lrf orientation="160" range="9" threshold="48" />
      <horizontal>
        <sub>
          <sub>
            <sub>
              <pi />
              <segment_id />
            </sub>
            <sin>
              <sub>
                <pi />
                <segment_id />
              </sub>
            </sin>
          </sub>
          <cos>
            <time />
          </cos>
        </sub>
      </horizontal>
      <vertical>
        <add>
          <sub>
            <mul>
              <sin>
                <time />
              </sin>
              <div>
                <adf />
                <time />
              </div>
            </mul>
            <cos>
              <time />
            </cos>
          </sub>
          <mul>
            <lrf />
            <add>
              <adf />
              <add>
                <add>
                  <cos>
                    <pi />
                  </cos>
                  <sub>
                    <cos>
                      <mul>
                        <sin>
                          <time />
                        </sin>
                        <div>
                          <sin>
                            <sin>
                              <mul>
                                <pi />
                                <pi />
                              </mul>
                            </sin>
                          </sin>
                          <sub>
                            <div>
                              <time />
                              <const value="0.2069228734793609" />
                            </div>
                            <mul>
                              <const value="0.621674872763913" />
                              <adf />
                            </mul>
                          </sub>
                        </div>
                      </mul>
                    </cos>
                    <sub>
                      <segment_id />
                      <sub>
                        <time />
                        <segment_id />
                      </sub>
                    </sub>
                  </sub>
                </add>
                <sin>
                  <const value="1.6096166800764693" />
                </sin>
              </add>
            </add>
          </mul>
        </add>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="3" fitness="54.602326078660994" generation="33" index="77" scene="corridor" terrain="smooth" map_seed="1" trial_seeds="8797420536087491412">
    <genome version="2">
      <lrf orientation="65" range="26" threshold="164" />
      <horizontal>
        <sub>
          <sub>
            <cos>
              <sin>
                <sin>
                  <segment_id />
                </sin>
              </sin>
            </cos>
            <cos>
              <sin>
                <cos>
                  <cos>
                    <add>
                      <div>
                        <cos>
                          <const value="0.10198904027448763" />
                        </cos>
                        <add>
                          <add>
                            <const value="1.5804305996828174" />
                            <cos>
                              <div>
                                <cos>
                                  <const value="0.10198904027448763" />
                                </cos>
                                <mul>
                                  <const value="1.9593186980018031" />
                                  <const value="0.8061281202886739" />
                                </mul>
                              </div>
                            </cos>
                          </add>
                          <time />
                        </add>
                      </div>
                      <add>
                        <time />
                        <time />
                      </add>
                    </add>
                  </cos>
                </cos>
              </sin>
            </cos>
          </sub>
          <mul>
            <lrf />
            <sub>
              <time />
              <div>
                <sin>
                  <cos>
                    <cos>
                      <mul>
                        <lrf />
                        <sin>
                          <lrf />
                        </sin>
                      </mul>
                    </cos>
                  </cos>
                </sin>
                <add>
                  <div>
                    <sub>
                      <cos>
                        <sin>
                          <sin>
                            <segment_id />
                          </sin>
                        </sin>
                      </cos>
                      <cos>
                        <sin>
                          <sin>
                            <segment_id />
                          </sin>
                        </sin>
                      </cos>
                    </sub>
                    <add>
                      <add>
                        <const value="1.5804305996828174" />
                        <pi />
                      </add>
                      <time />
                    </add>
                  </div>
                  <add>
                    <time />
                    <time />
                  </add>
                </add>
              </div>
            </sub>
          </mul>
        </sub>
      </horizontal>
      <vertical>
        <add>
          <div>
            <sin>
              <sin>
                <mul>
                  <pi />
                  <pi />
                </mul>
              </sin>
            </sin>
            <sin>
              <sub>
                <add>
                  <time />
                  <adf />
                </add>
                <sub>
                  <time />
                  <adf />
                </sub>
              </sub>
            </sin>
          </div>
          <mul>
            <lrf />
            <sin>
              <sub>
                <add>
                  <time />
                  <adf />
                </add>
                <sub>
                  <time />
                  <adf />
                </sub>
              </sub>
            </sin>
          </mul>
        </add>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="4" fitness="54.560605136873725" generation="32" index="63" scene="corridor" terrain="smooth" map_seed="1" trial_seeds="7028321445167171625">
    <genome version="2">
      <lrf orientation="65" range="26" threshold="164" />
      <horizontal>
        <sub>
          <sub>
            <cos>
              <sin>
                <sin>
                  <segment_id />
                </sin>
              </sin>
            </cos>
            <cos>
              <sin>
                <cos>
                  <cos>
                    <add>
                      <div>
                        <cos>
                          <const value="0.10198904027448763" />
                        </cos>
                        <add>
                          <add>
                            <const value="1.5804305996828174" />
                            <cos>
                              <div>
                                <cos>
                                  <const value="0.10198904027448763" />
                                </cos>
                                <mul>
                                  <const value="1.9593186980018031" />
                                  <const value="0.8061281202886739" />
                                </mul>
                              </div>
                            </cos>
                          </add>
                          <time />
                        </add>
                      </div>
                      <add>
                        <time />
                        <time />
                      </add>
                    </add>
                  </cos>
                </cos>
              </sin>
            </cos>
          </sub>
          <mul>
            <lrf />
            <sub>
              <time />
              <div>
                <sin>
                  <cos>
                    <cos>
                      <mul>
                        <lrf />
                        <sin>
                          <lrf />
                        </sin>
                      </mul>
                    </cos>
                  </cos>
                </sin>
                <add>
                  <div>
                    <const value="1.5804305996828174" />
                    <add>
                      <add>
                        <const value="1.5804305996828174" />
                        <pi />
                      </add>
                      <time />
                    </add>
                  </div>
                  <add>
                    <time />
                    <time />
                  </add>
                </add>
              </div>
            </sub>
          </mul>
        </sub>
      </horizontal>
      <vertical>
        <add>
          <div>
            <sin>
              <sin>
                <mul>
                  <pi />
                  <pi />
                </mul>
              </sin>
            </sin>
            <sin>
              <sub>
                <add>
                  <time />
                  <adf />
                </add>
                <sub>
                  <time />
                  <adf />
                </sub>
              </sub>
            </sin>
          </div>
          <mul>
            <lrf />
            <sub>
              <cos>
                <sub>
                  <add>
                    <time />
                    <adf />
                  </add>
                  <sub>
                    <time />
                    <adf />
                  </sub>
                </sub>
              </cos>
              <div>
                <sin>
                  <sub>
                    <add>
                      <cos>
                        <pi />
                      </cos>
                      <add>
                        <div>
                          <sin>
                            <sin>
                              <mul>
                                <pi />
                                <pi />
                              </mul>
                            </sin>
                          </sin>
                          <sin>
                            <sub>
                              <add>
                                <time />
                                <adf />
                              </add>
                              <sub>
                                <time />
                                <adf />
                              </sub>
                            </sub>
                          </sin>
                        </div>
                        <lrf />
                      </add>
                    </add>
                    <sin>
                      <add>
                        <time />
                        <adf />
                      </add>
                    </sin>
                  </sub>
                </sin>
                <sin>
                  <sub>
                    <add>
                      <time />
                      <adf />
                    </add>
                    <sub>
                      <time />
                      <adf />
                    </sub>
                  </sub>
                </sin>
              </div>
            </sub>
          </mul>
        </add>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="5" fitness="54.48176729258185" generation="34" index="74" scene="corridor" terrain="smooth" map_seed="1" trial_seeds="3898534910994342987">
    <genome version="2">
      <lrf orientation="65" range="26" threshold="164" />
      <horizontal>
        <sub>
          <sub>
            <cos>
              <sin>
                <sin>
                  <segment_id />
                </sin>
              </sin>
            </cos>
            <cos>
              <sin>
                <cos>
                  <cos>
                    <add>
                      <div>
                        <cos>
                          <const value="0.10198904027448763" />
                        </cos>
                        <add>
                          <mul>
                            <lrf />
                            <cos>
                              <sin>
                                <sin>
                                  <segment_id />
                                </sin>
                              </sin>
                            </cos>
                          </mul>
                          <time />
                        </add>
                      </div>
                      <add>
                        <time />
                        <time />
                      </add>
                    </add>
                  </cos>
                </cos>
              </sin>
            </cos>
          </sub>
          <mul>
            <lrf />
            <sub>
              <time />
              <div>
                <sin>
                  <cos>
                    <cos>
                      <cos>
                        <sin>
                          <sin>
                            <segment_id />
                          </sin>
                        </sin>
                      </cos>
                    </cos>
                  </cos>
                </sin>
                <add>
                  <div>
                    <sub>
                      <cos>
                        <sin>
                          <sin>
                            <segment_id />
                          </sin>
                        </sin>
                      </cos>
                      <cos>
                        <sin>
                          <cos>
                            <cos>
                              <add>
                                <sin>
                                  <segment_id />
                                </sin>
                                <add>
                                  <time />
                                  <time />
                                </add>
                              </add>
                            </cos>
                          </cos>
                        </sin>
                      </cos>
                    </sub>
                    <add>
                      <add>
                        <const value="1.5804305996828174" />
                        <pi />
                      </add>
                      <time />
                    </add>
                  </div>
                  <add>
                    <time />
                    <time />
                  </add>
                </add>
              </div>
            </sub>
          </mul>
        </sub>
      </horizontal>
      <vertical>
        <add>
          <div>
            <sin>
              <sin>
                <mul>
                  <pi />
                  <pi />
                </mul>
              </sin>
            </sin>
            <sin>
              <sub>
                <add>
                  <time />
                  <adf />
                </add>
                <sub>
                  <time />
                  <adf />
                </sub>
              </sub>
            </sin>
          </div>
          <mul>
            <lrf />
            <sub>
              <cos>
                <sub>
                  <add>
                    <time />
                    <adf />
                  </add>
                  <sub>
                    <time />
                    <adf />
                  </sub>
                </sub>
              </cos>
              <div>
                <sin>
                  <sub>
                    <add>
                      <sub>
                        <add>
                          <sub>
                            <mul>
                              <sub>
                                <div>
                                  <sin>
                                    <sin>
                                      <mul>
                                        <pi />
                                        <pi />
                                      </mul>
                                    </sin>
                                  </sin>
                                  <sin>
                                    <sub>
                                      <add>
                                        <time />
                                        <adf />
                                      </add>
                                      <sub>
                                        <time />
                                        <adf />
                                      </sub>
                                    </sub>
                                  </sin>
                                </div>
                                <mul>
                                  <lrf />
                                  <add>
                                    <sub>
                                      <time />
                                      <time />
                                    </sub>
                                    <sub>
                                      <cos>
                                        <div>
                                          <div>
                                            <adf />
                                            <time />
                                          </div>
                                          <cos>
                                            <adf />
                                          </cos>
                                        </div>
                                      </cos>
                                      <cos>
                                        <sub>
                                          <const value="0.8781106794907514" />
                                          <segment_id />
                                        </sub>
                                      </cos>
                                    </sub>
                                  </add>
                                </mul>
                              </sub>
                              <sub>
                                <time />
                                <adf />
                              </sub>
                            </mul>
                            <cos>
                              <time />
                            </cos>
                          </sub>
                          <add>
                            <sin>
                              <sin>
                                <mul>
                                  <pi />
                                  <pi />
                                </mul>
                              </sin>
                            </sin>
                            <sin>
                              <div>
                                <pi />
                                <time />
                              </div>
                            </sin>
                          </add>
                        </add>
                        <adf />
                      </sub>
                      <add>
                        <div>
                          <sin>
                            <sin>
                              <mul>
                                <pi />
                                <pi />
                              </mul>
                            </sin>
                          </sin>
                          <sin>
                            <sub>
                              <add>
                                <time />
                                <adf />
                              </add>
                              <sub>
                                <time />
                                <adf />
                              </sub>
                            </sub>
                          </sin>
                        </div>
                        <lrf />
                      </add>
                    </add>
                    <sin>
                      <add>
                        <time />
                        <adf />
                      </add>
                    </sin>
                  </sub>
                </sin>
                <sin>
                  <sub>
                    <add>
                      <time />
                      <adf />
                    </add>
                    <sub>
                      <time />
                      <adf />
                    </sub>
                  </sub>
                </sin>
              </div>
            </sub>
          </mul>
        </add>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="6" fitness="53.73478739766462" generation="35" index="9" scene="corridor" terrain="smooth" map_seed="1" trial_seeds="15604212534426378869">
    <genome version="2">
      <lrf orientation="65" range="26" threshold="164" />
      <horizontal>
        <sub>
          <sub>
            <cos>
              <sin>
                <sin>
                  <segment_id />
                </sin>
              </sin>
            </cos>
            <cos>
              <sin>
                <cos>
                  <cos>
                    <add>
                      <div>
                        <cos>
                          <const value="0.10198904027448763" />
                        </cos>
                        <add>
                          <add>
                            <const value="1.5804305996828174" />
                            <cos>
                              <div>
                                <cos>
                                  <const value="0.10198904027448763" />
                                </cos>
                                <mul>
                                  <const value="1.9593186980018031" />
                                  <const value="0.8061281202886739" />
                                </mul>
                              </div>
                            </cos>
                          </add>
                          <time />
                        </add>
                      </div>
                      <add>
                        <time />
                        <time />
                      </add>
                    </add>
                  </cos>
                </cos>
              </sin>
            </cos>
          </sub>
          <mul>
            <lrf />
            <sub>
              <time />
              <div>
                <sin>
                  <cos>
                    <add>
                      <sin>
                        <segment_id />
                      </sin>
                      <add>
                        <time />
                        <time />
                      </add>
                    </add>
                  </cos>
                </sin>
                <add>
                  <cos>
                    <add>
                      <div>
                        <cos>
                          <const value="0.10198904027448763" />
                        </cos>
                        <sin>
                          <segment_id />
                        </sin>
                      </div>
                      <add>
                        <time />
                        <time />
                      </add>
                    </add>
                  </cos>
                  <add>
                    <time />
                    <time />
                  </add>
                </add>
              </div>
            </sub>
          </mul>
        </sub>
      </horizontal>
      <vertical>
        <add>
          <div>
            <sin>
              <sin>
                <mul>
                  <pi />
                  <pi />
                </mul>
              </sin>
            </sin>
            <sin>
              <sub>
                <add>
                  <time />
                  <adf />
                </add>
                <sub>
                  <time />
                  <adf />
                </sub>
              </sub>
            </sin>
          </div>
          <mul>
            <lrf />
            <sub>
              <cos>
                <sub>
                  <add>
                    <time />
                    <adf />
                  </add>
                  <sub>
                    <time />
                    <adf />
                  </sub>
                </sub>
              </cos>
              <div>
                <sin>
                  <sub>
                    <add>
                      <cos>
                        <pi />
                      </cos>
                      <add>
                        <div>
                          <sin>
                            <sin>
                              <mul>
                                <pi />
                                <pi />
                              </mul>
                            </sin>
                          </sin>
                          <sin>
                            <sub>
                              <add>
                                <time />
                                <adf />
                              </add>
                              <sub>
                                <time />
                                <adf />
                              </sub>
                            </sub>
                          </sin>
                        </div>
                        <lrf />
                      </add>
                    </add>
                    <sin>
                      <add>
                        <time />
                        <adf />
                      </add>
                    </sin>
                  </sub>
                </sin>
                <sin>
                  <sub>
                    <add>
                      <time />
                      <adf />
                    </add>
                    <sub>
                      <time />
                      <adf />
                    </sub>
                  </sub>
                </sin>
              </div>
            </sub>
          </mul>
        </add>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="7" fitness="53.72273298440976" generation="35" index="27" scene="corridor" terrain="smooth" map_seed="1" trial_seeds="15604212534426378869">
    <genome version="2">
      <lrf orientation="65" range="26" threshold="164" />
      <horizontal>
        <sub>
          <sub>
            <cos>
              <sin>
                <sin>
                  <segment_id />
                </sin>
              </sin>
            </cos>
            <cos>
              <sin>
                <cos>
                  <cos>
                    <add>
                      <div>
                        <cos>
                          <const value="0.10198904027448763" />
                        </cos>
                        <add>
                          <add>
                            <const value="1.5804305996828174" />
                            <cos>
                              <div>
                                <cos>
                                  <const value="0.10198904027448763" />
                                </cos>
                                <mul>
                                  <const value="1.9593186980018031" />
                                  <const value="0.8061281202886739" />
                                </mul>
                              </div>
                            </cos>
                          </add>
                          <time />
                        </add>
                      </div>
                      <add>
                        <time />
                        <time />
                      </add>
                    </add>
                  </cos>
                </cos>
              </sin>
            </cos>
          </sub>
          <mul>
            <lrf />
            <sub>
              <time />
              <div>
                <sin>
                  <cos>
                    <cos>
                      <mul>
                        <const value="1.9593186980018031" />
                        <const value="0.8061281202886739" />
                      </mul>
                    </cos>
                  </cos>
                </sin>
                <add>
                  <sub>
                    <cos>
                      <sin>
                        <sin>
                          <segment_id />
                        </sin>
                      </sin>
                    </cos>
                    <cos>
                      <sin>
                        <cos>
                          <cos>
                            <add>
                              <sin>
                                <segment_id />
                              </sin>
                              <add>
                                <time />
                                <time />
                              </add>
                            </add>
                          </cos>
                        </cos>
                      </sin>
                    </cos>
                  </sub>
                  <add>
                    <time />
                    <time />
                  </add>
                </add>
              </div>
            </sub>
          </mul>
        </sub>
      </horizontal>
      <vertical>
        <add>
          <div>
            <sin>
              <sin>
                <mul>
                  <pi />
                  <pi />
                </mul>
              </sin>
            </sin>
            <sin>
              <sub>
                <add>
                  <time />
                  <adf />
                </add>
                <sub>
                  <time />
                  <adf />
                </sub>
              </sub>
            </sin>
          </div>
          <mul>
            <lrf />
            <sub>
              <cos>
                <sub>
                  <add>
                    <time />
                    <adf />
                  </add>
                  <sub>
                    <time />
                    <adf />
                  </sub>
                </sub>
              </cos>
              <div>
                <sin>
                  <sub>
                    <add>
                      <cos>
                        <pi />
                      </cos>
                      <add>
                        <div>
                          <sin>
                            <sin>
                              <mul>
                                <pi />
                                <pi />
                              </mul>
                            </sin>
                          </sin>
                          <sin>
                            <sub>
                              <add>
                                <time />
                                <adf />
                              </add>
                              <sub>
                                <time />
                                <adf />
                              </sub>
                            </sub>
                          </sin>
                        </div>
                        <lrf />
                      </add>
                    </add>
                    <sin>
                      <add>
                        <time />
                        <adf />
                      </add>
                    </sin>
                  </sub>
                </sin>
                <sin>
                  <sub>
                    <add>
                      <time />
                      <sub>
                        <add>
                          <time />
                          <add>
                            <cos>
                              <pi />
                            </cos>
                            <add>
                              <cos>
                                <pi />
                              </cos>
                              <sub>
                                <div>
                                  <lrf />
                                  <time />
                                </div>
                                <add>
                                  <segment_id />
                                  <adf />
                                </add>
                              </sub>
                            </add>
                          </add>
                        </add>
                        <sub>
                          <add>
                            <sub>
                              <mul>
                                <sin>
                                  <time />
                                </sin>
                                <sub>
                                  <time />
                                  <adf />
                                </sub>
                              </mul>
                              <cos>
                                <time />
                              </cos>
                            </sub>
                            <add>
                              <sub>
                                <div>
                                  <sin>
                                    <add>
                                      <time />
                                      <adf />
                                    </add>
                                  </sin>
                                  <sin>
                                    <sub>
                                      <add>
                                        <time />
                                        <adf />
                                      </add>
                                      <sub>
                                        <time />
                                        <adf />
                                      </sub>
                                    </sub>
                                  </sin>
                                </div>
                                <mul>
                                  <lrf />
                                  <add>
                                    <sub>
                                      <time />
                                      <time />
                                    </sub>
                                    <sub>
                                      <cos>
                                        <sub>
                                          <add>
                                            <time />
                                            <adf />
                                          </add>
                                          <sub>
                                            <time />
                                            <adf />
                                          </sub>
                                        </sub>
                                      </cos>
                                      <sin>
                                        <sub>
                                          <add>
                                            <time />
                                            <adf />
                                          </add>
                                          <sub>
                                            <time />
                                            <adf />
                                          </sub>
                                        </sub>
                                      </sin>
                                    </sub>
                                  </add>
                                </mul>
                              </sub>
                              <sin>
                                <div>
                                  <pi />
                                  <time />
                                </div>
                              </sin>
                            </add>
                          </add>
                          <adf />
                        </sub>
                      </sub>
                    </add>
                    <sub>
                      <time />
                      <adf />
                    </sub>
                  </sub>
                </sin>
              </div>
            </sub>
          </mul>
        </add>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="8" fitness="53.49439299944135" generation="2" index="60" scene="corridor" terrain="smooth" map_seed="1" trial_seeds="209153414457992189">
    <genome version="2">
      <lrf orientation="107" range="73" threshold="240" />
      <horizontal>
        <add>
          <sin>
            <add>
              <sin>
                <add>
                  <add>
                    <mul>
                      <const value="0.6193375210121428" />
                      <const value="0.4845838018833801" />
                    </mul>
                    <mul>
                      <segment_id />
                      <const value="1.9425997709254856" />
                    </mul>
                  </add>
                  <div>
                    <div>
                      <segment_id />
                      <cos>
                        <const value="1.8708974576383783" />
                      </cos>
                    </div>
                    <mul>
                      <time />
                      <const value="0.474745739168702" />
                    </mul>
                  </div>
                </add>
              </sin>
              <sub>
                <pi />
                <time />
              </sub>
            </add>
          </sin>
          <mul>
            <lrf />
            <sub>
              <add>
                <lrf />
                <segment_id />
              </add>
              <cos>
                <mul>
                  <cos>
                    <mul>
                      <div>
                        <add>
                          <time />
                          <lrf />
                        </add>
                        <sub>
                          <const value="1.5330001214252071" />
                          <lrf />
                        </sub>
                      </div>
                      <sub>
                        <add>
                          <time />
                          <sin>
                            <pi />
                          </sin>
                        </add>
                        <div>
                          <pi />
                          <pi />
                        </div>
                      </sub>
                    </mul>
                  </cos>
                  <div>
                    <lrf />
                    <segment_id />
                  </div>
                </mul>
              </cos>
            </sub>
          </mul>
        </add>
      </horizontal>
      <vertical>
        <sub>
          <div>
            <sin>
              <time />
            </sin>
            <div>
              <div>
                <sub>
                  <const value="0.8781106794907514" />
                  <segment_id />
                </sub>
                <div>
                  <sin>
                    <segment_id />
                  </sin>
                  <add>
                    <const value="0.0652758100479065" />
                    <time />
                  </add>
                </div>
              </div>
              <div>
                <pi />
                <mul>
                  <add>
                    <sub>
                      <sin>
                        <sin>
                          <mul>
                            <pi />
                            <pi />
                          </mul>
                        </sin>
                      </sin>
                      <cos>
                        <cos>
                          <sin>
                            <time />
                          </sin>
                        </cos>
                      </cos>
                    </sub>
                    <sin>
                      <div>
                        <pi />
                        <time />
                      </div>
                    </sin>
                  </add>
                  <cos>
                    <time />
                  </cos>
                </mul>
              </div>
            </div>
          </div>
          <mul>
            <lrf />
            <sub>
              <add>
                <lrf />
                <const value="1.3058198920886663" />
              </add>
              <mul>
                <cos>
                  <adf />
                </cos>
                <sub>
                  <mul>
                    <div>
                      <lrf />
                      <const value="0.7275060534775235" />
                    </div>
                    <mul>
                      <cos>
                        <const value="1.9082412261024861" />
                      </cos>
                      <mul>
                        <pi />
                        <pi />
                      </mul>
                    </mul>
                  </mul>
                  <add>
                    <adf />
                    <add>
                      <sub>
                        <div>
                          <cos>
                            <cos>
                              <sub>
                                <time />
                                <lrf />
                              </sub>
                            </cos>
                          </cos>
                          <sin>
                            <sin>
                              <cos>
                                <lrf />
                              </cos>
                            </sin>
                          </sin>
                        </div>
                        <cos>
                          <mul>
                            <lrf />
                            <adf />
                          </mul>
                        </cos>
                      </sub>
                      <sin>
                        <const value="1.412392548997176" />
                      </sin>
                    </add>
                  </add>
                </sub>
              </mul>
            </sub>
          </mul>
        </sub>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="9" fitness="53.40801587291525" generation="36" index="61" scene="corridor" terrain="smooth" map_seed="1" trial_seeds="16278900437839440035">
    <genome version="2">
      <lrf orientation="65" range="26" threshold="164" />
      <horizontal>
        <sub>
          <sub>
            <cos>
              <sin>
                <sin>
                  <segment_id />
                </sin>
              </sin>
            </cos>
            <cos>
              <sin>
                <cos>
                  <cos>
                    <add>
                      <div>
                        <cos>
                          <cos>
                            <add>
                              <sin>
                                <segment_id />
                              </sin>
                              <add>
                                <time />
                                <time />
                              </add>
                            </add>
                          </cos>
                        </cos>
                        <add>
                          <add>
                            <const value="1.5804305996828174" />
                            <cos>
                              <div>
                                <cos>
                                  <const value="0.10198904027448763" />
                                </cos>
                                <mul>
                                  <const value="1.9593186980018031" />
                                  <const value="0.8061281202886739" />
                                </mul>
                              </div>
                            </cos>
                          </add>
                          <time />
                        </add>
                      </div>
                      <add>
                        <time />
                        <time />
                      </add>
                    </add>
                  </cos>
                </cos>
              </sin>
            </cos>
          </sub>
          <mul>
            <lrf />
            <sub>
              <time />
              <div>
                <sin>
                  <cos>
                    <cos>
                      <mul>
                        <lrf />
                        <sin>
                          <lrf />
                        </sin>
                      </mul>
                    </cos>
                  </cos>
                </sin>
                <sin>
                  <segment_id />
                </sin>
              </div>
            </sub>
          </mul>
        </sub>
      </horizontal>
      <vertical>
        <add>
          <div>
            <sin>
              <sin>
                <mul>
                  <pi />
                  <pi />
                </mul>
              </sin>
            </sin>
            <sin>
              <sub>
                <add>
                  <time />
                  <adf />
                </add>
                <sub>
                  <time />
                  <adf />
                </sub>
              </sub>
            </sin>
          </div>
          <sub>
            <time />
            <time />
          </sub>
        </add>
      </vertical>
    </genome>
  </entry>
</hall_of_fame>
