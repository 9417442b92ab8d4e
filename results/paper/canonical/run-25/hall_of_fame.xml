<?xml version="1.0" encoding="UTF-8"?>
<hall_of_fame version="1" size="10" aggregate="mean">
  <entry stage="2" rank="0" fitness="90.3074286555043" generation="57" index="1" scene="corridor" terrain="rough" map_seed="6046899747634280837" trial_seeds="8734846085621992075">
    <genome version="2">
      <lrf orientation="228" range="231" threshold="232" />
      <horizontal>
        <div>
          <div>
            <sin>
              <sub>
                <sin>
                  <segment_id />
                </sin>
                <sub>
                  <lrf />
                  <time />
                </sub>
              </sub>
            </sin>
            <mul>
              <sin>
                <segment_id />
              </sin>
              <add>
                <add>
                  <lrf />
                  <lrf />
                </add>
                <cos>
                  <pi />
                </cos>
              </add>
            </mul>
          </div>
          <sub>
            <mul>
              <sin>
                <pi />
              </sin>
              <sin>
                <sub>
                  <mul>
                    <lrf />
                    <const value="0.7279896348031378" />
                  </mul>
                  <cos>
                    <time />
                  </cos>
                </sub>
              </sin>
            </mul>
            <sub>
              <add>
                <add>
                  <add>
                    <add>
                      <add>
                        <pi />
                        <segment_id />
                      </add>
                      <sin>
                        <lrf />
                      </sin>
                    </add>
                    <segment_id />
                  </add>
                  <sin>
                    <lrf />
                  </sin>
                </add>
                <div>
                  <div>
                    <sin>
                      <sub>
                        <sin>
                          <segment_id />
                        </sin>
                        <sub>
                          <lrf />
                          <time />
                        </sub>
                      </sub>
                    </sin>
                    <sin>
                      <time />
                    </sin>
                  </div>
                  <sub>
                    <div>
                      <sub>
                        <mul>
                          <sub>
                            <mul>
                              <lrf />
                              <const value="0.7279896348031378" />
                            </mul>
                            <segment_id />
                          </sub>
                          <cos>
                            <time />
                          </cos>
                        </mul>
                        <mul>
                          <sub>
                            <mul>
                              <lrf />
                              <const value="0.7279896348031378" />
                            </mul>
                            <cos>
                              <time />
                            </cos>
                          </sub>
                          <add>
                            <add>
                              <lrf />
                              <lrf />
                            </add>
                            <cos>
                              <pi />
                            </cos>
                          </add>
                        </mul>
                      </sub>
                      <time />
                    </div>
                    <sub>
                      <add>
                        <add>
                          <add>
                            <add>
                              <cos>
                                <pi />
                              </cos>
                              <segment_id />
                            </add>
                            <sin>
                              <lrf />
                            </sin>
                          </add>
                          <segment_id />
                        </add>
                        <const value="0.7279896348031378" />
                      </add>
                      <sin>
                        <sin>
                          <pi />
                        </sin>
                      </sin>
                    </sub>
                  </sub>
                </div>
              </add>
              <sin>
                <sin>
                  <pi />
                </sin>
              </sin>
            </sub>
          </sub>
        </div>
      </horizontal>
      <vertical>
        <cos>
          <sub>
            <sub>
              <div>
                <sin>
                  <segment_id />
                </sin>
                <sub>
                  <cos>
                    <pi />
                  </cos>
                  <div>
                    <time />
                    <const value="1.8611595046838774" />
                  </div>
                </sub>
              </div>
              <div>
                <mul>
                  <lrf />
                  <cos>
                    <sub>
                      <sub>
                        <time />
                        <mul>
                          <add>
                            <time />
                            <segment_id />
                          </add>
                          <cos>
                            <time />
                          </cos>
                        </mul>
                      </sub>
                      <add>
                        <sub>
                          <lrf />
                          <adf />
                        </sub>
                        <add>
                          <sub>
                            <div>
                              <sub>
                                <lrf />
                                <adf />
                              </sub>
                              <sin>
                                <adf />
                              </sin>
                            </div>
                            <add>
                              <div>
                                <cos>
                                  <sub>
                                    <sub>
                                      <lrf />
                                      <adf />
                                    </sub>
                                    <add>
                                      <div>
                                        <add>
                                          <add>
                                            <time />
                                            <segment_id />
                                          </add>
                                          <cos>
                                            <pi />
                                          </cos>
                                        </add>
                                        <add>
                                          <pi />
                                          <lrf />
                                        </add>
                                      </div>
                                      <sub>
                                        <sub>
                                          <lrf />
                                          <adf />
                                        </sub>
                                        <add>
                                          <div>
                                            <add>
                                              <add>
                                                <div>
                                                  <mul>
                                                    <pi />
                                                    <sub>
                                                      <lrf />
                                                      <const value="1.0096700379921988" />
                                                    </sub>
                                                  </mul>
                                                  <add>
                                                    <pi />
                                                    <lrf />
                                                  </add>
                                                </div>
                                                <add>
                                                  <add>
                                                    <time />
                                                    <segment_id />
                                                  </add>
                                                  <cos>
                                                    <pi />
                                                  </cos>
                                                </add>
                                              </add>
                                              <add>
                                                <time />
                                                <segment_id />
                                              </add>
                                            </add>
                                            <add>
                                              <pi />
                                              <lrf />
                                            </add>
                                          </div>
                                          <add>
                                            <add>
                                              <time />
                                              <segment_id />
                                            </add>
                                            <cos>
                                              <pi />
                                            </cos>
                                          </add>
                                        </add>
                                      </sub>
                                    </add>
                                  </sub>
                                </cos>
                                <add>
                                  <pi />
                                  <lrf />
                                </add>
                              </div>
                              <add>
                                <add>
                                  <time />
                                  <segment_id />
                                </add>
                                <cos>
                                  <div>
                                    <time />
                                    <const value="1.8611595046838774" />
                                  </div>
                                </cos>
                              </add>
                            </add>
                          </sub>
                          <add>
                            <adf />
                            <lrf />
                          </add>
                        </add>
                      </add>
                    </sub>
                  </cos>
                </mul>
                <sin>
                  <const value="0.6963923709208422" />
                </sin>
              </div>
            </sub>
            <add>
              <div>
                <mul>
                  <pi />
                  <sub>
                    <lrf />
                    <const value="1.0096700379921988" />
                  </sub>
                </mul>
                <sub>
                  <add>
                    <div>
                      <mul>
                        <pi />
                        <sub>
                          <lrf />
                          <const value="1.0096700379921988" />
                        </sub>
                      </mul>
                      <add>
                        <pi />
                        <lrf />
                      </add>
                    </div>
                    <add>
                      <sub>
                        <lrf />
                        <const value="1.0096700379921988" />
                      </sub>
                      <cos>
                        <pi />
                      </cos>
                    </add>
                  </add>
                  <div>
                    <time />
                    <const value="1.8611595046838774" />
                  </div>
                </sub>
              </div>
              <add>
                <add>
                  <time />
                  <segment_id />
                </add>
                <cos>
                  <pi />
                </cos>
              </add>
            </add>
          </sub>
        </cos>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="1" fitness="90.10563024000308" generation="74" index="7" scene="corridor" terrain="rough" map_seed="5417275476477515200" trial_seeds="5294136114977185562">
    <genome version="2">
      <lrf orientation="228" range="231" threshold="192" />
      <horizontal>
        <div>
          <div>
            <sin>
              <sub>
                <sin>
                  <segment_id />
                </sin>
                <sub>
                  <lrf />
                  <time />
                </sub>
              </sub>
            </sin>
            <mul>
              <sin>
                <segment_id />
              </sin>
              <add>
                <add>
                  <lrf />
                  <lrf />
                </add>
                <cos>
                  <pi />
                </cos>
              </add>
            </mul>
          </div>
          <sub>
            <mul>
              <sin>
                <pi />
              </sin>
              <sin>
                <sub>
                  <mul>
                    <lrf />
                    <const value="0.7279896348031378" />
                  </mul>
                  <cos>
                    <time />
                  </cos>
                </sub>
              </sin>
            </mul>
            <sub>
              <add>
                <add>
                  <add>
                    <add>
                      <add>
                        <pi />
                        <segment_id />
                      </add>
                      <sin>
                        <lrf />
                      </sin>
                    </add>
                    <segment_id />
                  </add>
                  <sin>
                    <lrf />
                  </sin>
                </add>
                <div>
                  <div>
                    <sin>
                      <sub>
                        <sin>
                          <segment_id />
                        </sin>
                        <sub>
                          <lrf />
                          <time />
                        </sub>
                      </sub>
                    </sin>
                    <sin>
                      <time />
                    </sin>
                  </div>
                  <sub>
                    <div>
                      <sub>
                        <mul>
                          <sub>
                            <sub>
                              <add>
                                <add>
                                  <add>
                                    <add>
                                      <add>
                                        <pi />
                                        <segment_id />
                                      </add>
                                      <sin>
                                        <sin>
                                          <pi />
                                        </sin>
                                      </sin>
                                    </add>
                                    <segment_id />
                                  </add>
                                  <sin>
                                    <lrf />
                                  </sin>
                                </add>
                                <sin>
                                  <pi />
                                </sin>
                              </add>
                              <sin>
                                <sin>
                                  <pi />
                                </sin>
                              </sin>
                            </sub>
                            <segment_id />
                          </sub>
                          <cos>
                            <time />
                          </cos>
                        </mul>
                        <mul>
                          <sub>
                            <mul>
                              <lrf />
                              <const value="0.7279896348031378" />
                            </mul>
                            <mul>
                              <sin>
                                <segment_id />
                              </sin>
                              <add>
                                <add>
                                  <div>
                                    <sin>
                                      <sub>
                                        <sin>
                                          <segment_id />
                                        </sin>
                                        <sub>
                                          <lrf />
                                          <time />
                                        </sub>
                                      </sub>
                                    </sin>
                                    <mul>
                                      <sin>
                                        <segment_id />
                                      </sin>
                                      <sin>
                                        <lrf />
                                      </sin>
                                    </mul>
                                  </div>
                                  <lrf />
                                </add>
                                <cos>
                                  <pi />
                                </cos>
                              </add>
                            </mul>
                          </sub>
                          <add>
                            <add>
                              <lrf />
                              <lrf />
                            </add>
                            <cos>
                              <pi />
                            </cos>
                          </add>
                        </mul>
                      </sub>
                      <time />
                    </div>
                    <sub>
                      <add>
                        <add>
                          <add>
                            <add>
                              <cos>
                                <pi />
                              </cos>
                              <segment_id />
                            </add>
                            <sin>
                              <lrf />
                            </sin>
                          </add>
                          <segment_id />
                        </add>
                        <const value="0.7279896348031378" />
                      </add>
                      <sin>
                        <sin>
                          <pi />
                        </sin>
                      </sin>
                    </sub>
                  </sub>
                </div>
              </add>
              <sin>
                <time />
              </sin>
            </sub>
          </sub>
        </div>
      </horizontal>
      <vertical>
        <cos>
          <sub>
            <sub>
              <div>
                <sin>
                  <segment_id />
                </sin>
                <sub>
                  <cos>
                    <pi />
                  </cos>
                  <div>
                    <time />
                    <const value="1.8611595046838774" />
                  </div>
                </sub>
              </div>
              <div>
                <mul>
                  <lrf />
                  <cos>
                    <sub>
                      <sub>
                        <time />
                        <mul>
                          <add>
                            <time />
                            <segment_id />
                          </add>
                          <cos>
                            <time />
                          </cos>
                        </mul>
                      </sub>
                      <add>
                        <add>
                          <time />
                          <segment_id />
                        </add>
                        <add>
                          <sub>
                            <div>
                              <sub>
                                <lrf />
                                <adf />
                              </sub>
                              <sin>
                                <adf />
                              </sin>
                            </div>
                            <add>
                              <div>
                                <cos>
                                  <sub>
                                    <sub>
                                      <lrf />
                                      <adf />
                                    </sub>
                                    <add>
                                      <const value="1.0096700379921988" />
                                      <sub>
                                        <sub>
                                          <lrf />
                                          <adf />
                                        </sub>
                                        <add>
                                          <div>
                                            <add>
                                              <add>
                                                <div>
                                                  <mul>
                                                    <pi />
                                                    <sub>
                                                      <lrf />
                                                      <const value="1.0096700379921988" />
                                                    </sub>
                                                  </mul>
                                                  <add>
                                                    <pi />
                                                    <lrf />
                                                  </add>
                                                </div>
                                                <add>
                                                  <add>
                                                    <time />
                                                    <segment_id />
                                                  </add>
                                                  <sub>
                                                    <lrf />
                                                    <const value="1.0096700379921988" />
                                                  </sub>
                                                </add>
                                              </add>
                                              <cos>
                                                <pi />
                                              </cos>
                                            </add>
                                            <add>
                                              <pi />
                                              <lrf />
                                            </add>
                                          </div>
                                          <add>
                                            <add>
                                              <time />
                                              <segment_id />
                                            </add>
                                            <cos>
                                              <pi />
                                            </cos>
                                          </add>
                                        </add>
                                      </sub>
                                    </add>
                                  </sub>
                                </cos>
                                <add>
                                  <pi />
                                  <lrf />
                                </add>
                              </div>
                              <add>
                                <cos>
                                  <time />
                                </cos>
                                <cos>
                                  <pi />
                                </cos>
                              </add>
                            </add>
                          </sub>
                          <add>
                            <adf />
                            <lrf />
                          </add>
                        </add>
                      </add>
                    </sub>
                  </cos>
                </mul>
                <sin>
                  <const value="0.6963923709208422" />
                </sin>
              </div>
            </sub>
            <add>
              <div>
                <mul>
                  <pi />
                  <sub>
                    <lrf />
                    <const value="1.0096700379921988" />
                  </sub>
                </mul>
                <sub>
                  <add>
                    <div>
                      <cos>
                        <pi />
                      </cos>
                      <add>
                        <pi />
                        <lrf />
                      </add>
                    </div>
                    <add>
                      <sub>
                        <lrf />
                        <const value="1.0096700379921988" />
                      </sub>
                      <cos>
                        <pi />
                      </cos>
                    </add>
                  </add>
                  <div>
                    <time />
                    <const value="1.8611595046838774" />
                  </div>
                </sub>
              </div>
              <add>
                <add>
                  <time />
                  <segment_id />
                </add>
                <cos>
                  <pi />
                </cos>
              </add>
            </add>
          </sub>
        </cos>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="2" fitness="88.94500503632123" generation="72" index="13" scene="corridor" terrain="rough" map_seed="6748145096611103049" trial_seeds="525692450901720290">
    <genome version="2">
      <lrf orientation="228" range="231" threshold="192" />
      <horizontal>
        <div>
          <div>
            <sin>
              <sub>
                <sin>
                  <segment_id />
                </sin>
                <sub>
                  <lrf />
                  <time />
                </sub>
              </sub>
            </sin>
            <mul>
              <sin>
                <segment_id />
              </sin>
              <add>
                <add>
                  <lrf />
                  <lrf />
                </add>
                <cos>
                  <pi />
                </cos>
              </add>
            </mul>
          </div>
          <sub>
            <mul>
              <sin>
                <pi />
              </sin>
              <sin>
                <sub>
                  <mul>
                    <lrf />
                    <const value="0.7279896348031378" />
                  </mul>
                  <cos>
                    <time />
                  </cos>
                </sub>
              </sin>
            </mul>
            <sub>
              <add>
                <add>
                  <add>
                    <add>
                      <add>
                        <pi />
                        <segment_id />
                      </add>
                      <sin>
                        <lrf />
                      </sin>
                    </add>
                    <segment_id />
                  </add>
                  <sin>
                    <lrf />
                  </sin>
                </add>
                <div>
                  <div>
                    <sin>
                      <sub>
                        <sin>
                          <segment_id />
                        </sin>
                        <sub>
                          <lrf />
                          <time />
                        </sub>
                      </sub>
                    </sin>
                    <sin>
                      <time />
                    </sin>
                  </div>
                  <sub>
                    <div>
                      <sub>
                        <mul>
                          <sub>
                            <mul>
                              <lrf />
                              <const value="0.7279896348031378" />
                            </mul>
                            <segment_id />
                          </sub>
                          <cos>
                            <time />
                          </cos>
                        </mul>
                        <sin>
                          <lrf />
                        </sin>
                      </sub>
                      <time />
                    </div>
                    <sub>
                      <add>
                        <add>
                          <add>
                            <add>
                              <mul>
                                <lrf />
                                <const value="0.7279896348031378" />
                              </mul>
                              <segment_id />
                            </add>
                            <sin>
                              <lrf />
                            </sin>
                          </add>
                          <segment_id />
                        </add>
                        <const value="0.7279896348031378" />
                      </add>
                      <sin>
                        <lrf />
                      </sin>
                    </sub>
                  </sub>
                </div>
              </add>
              <sin>
                <sin>
                  <pi />
                </sin>
              </sin>
            </sub>
          </sub>
        </div>
      </horizontal>
      <vertical>
        <cos>
          <sub>
            <sub>
              <div>
                <sin>
                  <segment_id />
                </sin>
                <sub>
                  <sub>
                    <sub>
                      <sub>
                        <lrf />
                        <adf />
                      </sub>
                      <div>
                        <mul>
                          <lrf />
                          <cos>
                            <sub>
                              <add>
                                <pi />
                                <lrf />
                              </add>
                              <add>
                                <sub>
                                  <lrf />
                                  <adf />
                                </sub>
                                <add>
                                  <sub>
                                    <div>
                                      <sub>
                                        <lrf />
                                        <adf />
                                      </sub>
                                      <sub>
                                        <time />
                                        <mul>
                                          <add>
                                            <time />
                                            <segment_id />
                                          </add>
                                          <cos>
                                            <time />
                                          </cos>
                                        </mul>
                                      </sub>
                                    </div>
                                    <add>
                                      <div>
                                        <mul>
                                          <pi />
                                          <adf />
                                        </mul>
                                        <add>
                                          <pi />
                                          <lrf />
                                        </add>
                                      </div>
                                      <add>
                                        <sub>
                                          <lrf />
                                          <const value="1.0096700379921988" />
                                        </sub>
                                        <cos>
                                          <pi />
                                        </cos>
                                      </add>
                                    </add>
                                  </sub>
                                  <add>
                                    <adf />
                                    <lrf />
                                  </add>
                                </add>
                              </add>
                            </sub>
                          </cos>
                        </mul>
                        <sin>
                          <const value="0.6963923709208422" />
                        </sin>
                      </div>
                    </sub>
                    <add>
                      <div>
                        <mul>
                          <pi />
                          <sub>
                            <lrf />
                            <const value="1.0096700379921988" />
                          </sub>
                        </mul>
                        <sub>
                          <add>
                            <div>
                              <mul>
                                <pi />
                                <sub>
                                  <lrf />
                                  <const value="1.0096700379921988" />
                                </sub>
                              </mul>
                              <add>
                                <pi />
                                <lrf />
                              </add>
                            </div>
                            <add>
                              <sub>
                                <lrf />
                                <const value="1.0096700379921988" />
                              </sub>
                              <cos>
                                <pi />
                              </cos>
                            </add>
                          </add>
                          <div>
                            <time />
                            <const value="1.8611595046838774" />
                          </div>
                        </sub>
                      </div>
                      <add>
                        <add>
                          <time />
                          <segment_id />
                        </add>
                        <cos>
                          <pi />
                        </cos>
                      </add>
                    </add>
                  </sub>
                  <div>
                    <time />
                    <const value="1.8611595046838774" />
                  </div>
                </sub>
              </div>
              <div>
                <mul>
                  <lrf />
                  <cos>
                    <sub>
                      <sub>
                        <time />
                        <mul>
                          <add>
                            <time />
                            <segment_id />
                          </add>
                          <cos>
                            <time />
                          </cos>
                        </mul>
                      </sub>
                      <add>
                        <sub>
                          <lrf />
                          <adf />
                        </sub>
                        <add>
                          <sub>
                            <div>
                              <sub>
                                <lrf />
                                <adf />
                              </sub>
                              <sin>
                                <adf />
                              </sin>
                            </div>
                            <add>
                              <div>
                                <cos>
                                  <sub>
                                    <sub>
                                      <lrf />
                                      <adf />
                                    </sub>
                                    <add>
                                      <div>
                                        <add>
                                          <add>
                                            <time />
                                            <segment_id />
                                          </add>
                                          <mul>
                                            <pi />
                                            <sub>
                                              <lrf />
                                              <const value="1.0096700379921988" />
                                            </sub>
                                          </mul>
                                        </add>
                                        <add>
                                          <pi />
                                          <lrf />
                                        </add>
                                      </div>
                                      <sub>
                                        <div>
                                          <sub>
                                            <lrf />
                                            <adf />
                                          </sub>
                                          <sin>
                                            <adf />
                                          </sin>
                                        </div>
                                        <div>
                                          <mul>
                                            <lrf />
                                            <mul>
                                              <pi />
                                              <sub>
                                                <lrf />
                                                <const value="1.0096700379921988" />
                                              </sub>
                                            </mul>
                                          </mul>
                                          <add>
                                            <time />
                                            <segment_id />
                                          </add>
                                        </div>
                                      </sub>
                                    </add>
                                  </sub>
                                </cos>
                                <add>
                                  <pi />
                                  <lrf />
                                </add>
                              </div>
                              <add>
                                <add>
                                  <time />
                                  <segment_id />
                                </add>
                                <cos>
                                  <pi />
                                </cos>
                              </add>
                            </add>
                          </sub>
                          <add>
                            <adf />
                            <lrf />
                          </add>
                        </add>
                      </add>
                    </sub>
                  </cos>
                </mul>
                <sin>
                  <const value="0.6963923709208422" />
                </sin>
              </div>
            </sub>
            <add>
              <div>
                <mul>
                  <pi />
                  <sub>
                    <lrf />
                    <const value="1.0096700379921988" />
                  </sub>
                </mul>
                <sub>
                  <add>
                    <div>
                      <mul>
                        <pi />
                        <sub>
                          <lrf />
                          <const value="1.0096700379921988" />
                        </sub>
                      </mul>
                      <add>
                        <pi />
                        <lrf />
                      </add>
                    </div>
                    <cos>
                      <pi />
                    </cos>
                  </add>
                  <div>
                    <time />
                    <const value="1.8611595046838774" />
                  </div>
                </sub>
              </div>
              <add>
                <add>
                  <time />
                  <segment_id />
                </add>
                <cos>
                  <pi />
                </cos>
              </add>
            </add>
          </sub>
        </cos>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="3" fitness="87.26072466346842" generation="59" index="59" scene="corridor" terrain="rough" map_seed="2599873715557843791" trial_seeds="13581948106941599760">
    <genome version="2">
      <lrf orientation="228" range="231" threshold="232" />
      <horizontal>
        <div>
          <div>
            <sin>
              <sub>
                <sin>
                  <segment_id />
                </sin>
                <sub>
                  <lrf />
                  <time />
                </sub>
              </sub>
            </sin>
            <mul>
              <sin>
                <segment_id />
              </sin>
              <add>
                <add>
                  <lrf />
                  <lrf />
                </add>
                <cos>
                  <pi />
                </cos>
              </add>
            </mul>
          </div>
          <sub>
            <mul>
              <sin>
                <pi />
              </sin>
              <sin>
                <sub>
                  <mul>
                    <lrf />
                    <const value="0.7279896348031378" />
                  </mul>
                  <cos>
                    <time />
                  </cos>
                </sub>
              </sin>
            </mul>
            <sub>
              <add>
                <add>
                  <add>
                    <add>
                      <add>
                        <pi />
                        <segment_id />
                      </add>
                      <sin>
                        <lrf />
                      </sin>
                    </add>
                    <segment_id />
                  </add>
                  <sin>
                    <lrf />
                  </sin>
                </add>
                <div>
                  <div>
                    <sin>
                      <sub>
                        <sin>
                          <segment_id />
                        </sin>
                        <sub>
                          <lrf />
                          <time />
                        </sub>
                      </sub>
                    </sin>
                    <sin>
                      <time />
                    </sin>
                  </div>
                  <sub>
                    <div>
                      <sub>
                        <mul>
                          <sub>
                            <mul>
                              <lrf />
                              <add>
                                <add>
                                  <lrf />
                                  <lrf />
                                </add>
                                <cos>
                                  <pi />
                                </cos>
                              </add>
                            </mul>
                            <segment_id />
                          </sub>
                          <cos>
                            <sub>
                              <lrf />
                              <time />
                            </sub>
                          </cos>
                        </mul>
                        <mul>
                          <sub>
                            <mul>
                              <lrf />
                              <const value="0.7279896348031378" />
                            </mul>
                            <cos>
                              <time />
                            </cos>
                          </sub>
                          <cos>
                            <time />
                          </cos>
                        </mul>
                      </sub>
                      <time />
                    </div>
                    <sub>
                      <add>
                        <add>
                          <add>
                            <add>
                              <cos>
                                <pi />
                              </cos>
                              <segment_id />
                            </add>
                            <sin>
                              <lrf />
                            </sin>
                          </add>
                          <segment_id />
                        </add>
                        <const value="0.7279896348031378" />
                      </add>
                      <sin>
                        <sin>
                          <pi />
                        </sin>
                      </sin>
                    </sub>
                  </sub>
                </div>
              </add>
              <sin>
                <sin>
                  <pi />
                </sin>
              </sin>
            </sub>
          </sub>
        </div>
      </horizontal>
      <vertical>
        <cos>
          <sub>
            <sub>
              <div>
                <sin>
                  <segment_id />
                </sin>
                <sub>
                  <cos>
                    <pi />
                  </cos>
                  <div>
                    <time />
                    <const value="1.8611595046838774" />
                  </div>
                </sub>
              </div>
              <div>
                <mul>
                  <lrf />
                  <cos>
                    <sub>
                      <sub>
                        <time />
                        <mul>
                          <add>
                            <time />
                            <segment_id />
                          </add>
                          <cos>
                            <time />
                          </cos>
                        </mul>
                      </sub>
                      <add>
                        <sub>
                          <lrf />
                          <adf />
                        </sub>
                        <add>
                          <sub>
                            <div>
                              <sub>
                                <lrf />
                                <adf />
                              </sub>
                              <sin>
                                <adf />
                              </sin>
                            </div>
                            <add>
                              <div>
                                <cos>
                                  <sub>
                                    <sub>
                                      <lrf />
                                      <adf />
                                    </sub>
                                    <add>
                                      <div>
                                        <add>
                                          <add>
                                            <time />
                                            <segment_id />
                                          </add>
                                          <cos>
                                            <pi />
                                          </cos>
                                        </add>
                                        <add>
                                          <pi />
                                          <lrf />
                                        </add>
                                      </div>
                                      <sub>
                                        <sub>
                                          <lrf />
                                          <adf />
                                        </sub>
                                        <add>
                                          <div>
                                            <add>
                                              <add>
                                                <add>
                                                  <pi />
                                                  <lrf />
                                                </add>
                                                <add>
                                                  <add>
                                                    <time />
                                                    <segment_id />
                                                  </add>
                                                  <cos>
                                                    <pi />
                                                  </cos>
                                                </add>
                                              </add>
                                              <cos>
                                                <pi />
                                              </cos>
                                            </add>
                                            <add>
                                              <pi />
                                              <lrf />
                                            </add>
                                          </div>
                                          <add>
                                            <add>
                                              <time />
                                              <segment_id />
                                            </add>
                                            <cos>
                                              <pi />
                                            </cos>
                                          </add>
                                        </add>
                                      </sub>
                                    </add>
                                  </sub>
                                </cos>
                                <add>
                                  <pi />
                                  <lrf />
                                </add>
                              </div>
                              <add>
                                <add>
                                  <sub>
                                    <div>
                                      <lrf />
                                      <div>
                                        <segment_id />
                                        <pi />
                                      </div>
                                    </div>
                                    <lrf />
                                  </sub>
                                  <segment_id />
                                </add>
                                <cos>
                                  <pi />
                                </cos>
                              </add>
                            </add>
                          </sub>
                          <add>
                            <adf />
                            <lrf />
                          </add>
                        </add>
                      </add>
                    </sub>
                  </cos>
                </mul>
                <sin>
                  <const value="0.6963923709208422" />
                </sin>
              </div>
            </sub>
            <add>
              <div>
                <mul>
                  <pi />
                  <sub>
                    <lrf />
                    <const value="1.0096700379921988" />
                  </sub>
                </mul>
                <sub>
                  <add>
                    <div>
                      <mul>
                        <pi />
                        <sub>
                          <lrf />
                          <const value="1.0096700379921988" />
                        </sub>
                      </mul>
                      <add>
                        <pi />
                        <lrf />
                      </add>
                    </div>
                    <add>
                      <sub>
                        <lrf />
                        <const value="1.0096700379921988" />
                      </sub>
                      <cos>
                        <pi />
                      </cos>
                    </add>
                  </add>
                  <div>
                    <time />
                    <const value="1.8611595046838774" />
                  </div>
                </sub>
              </div>
              <add>
                <add>
                  <time />
                  <segment_id />
                </add>
                <cos>
                  <pi />
                </cos>
              </add>
            </add>
          </sub>
        </cos>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="4" fitness="85.69133867332853" generation="72" index="86" scene="corridor" terrain="rough" map_seed="6748145096611103049" trial_seeds="525692450901720290">
    <genome version="2">
      <lrf orientation="228" range="231" threshold="232" />
      <horizontal>
        <div>
          <div>
            <sin>
              <sub>
                <sin>
                  <segment_id />
                </sin>
                <sub>
                  <lrf />
                  <time />
                </sub>
              </sub>
            </sin>
            <mul>
              <sin>
                <segment_id />
              </sin>
              <add>
                <add>
                  <lrf />
                  <lrf />
                </add>
                <cos>
                  <pi />
                </cos>
              </add>
            </mul>
          </div>
          <sub>
            <mul>
              <sin>
                <pi />
              </sin>
              <sin>
                <sub>
                  <mul>
                    <lrf />
                    <const value="0.7279896348031378" />
                  </mul>
                  <cos>
                    <time />
                  </cos>
                </sub>
              </sin>
            </mul>
            <sub>
              <add>
                <add>
                  <add>
                    <add>
                      <add>
                        <pi />
                        <segment_id />
                      </add>
                      <sin>
                        <lrf />
                      </sin>
                    </add>
                    <segment_id />
                  </add>
                  <sin>
                    <lrf />
                  </sin>
                </add>
                <div>
                  <div>
                    <sin>
                      <sub>
                        <sin>
                          <segment_id />
                        </sin>
                        <sub>
                          <lrf />
                          <time />
                        </sub>
                      </sub>
                    </sin>
                    <sin>
                      <time />
                    </sin>
                  </div>
                  <sub>
                    <div>
                      <sub>
                        <mul>
                          <sub>
                            <sub>
                              <add>
                                <add>
                                  <add>
                                    <add>
                                      <add>
                                        <pi />
                                        <segment_id />
                                      </add>
                                      <sin>
                                        <sin>
                                          <pi />
                                        </sin>
                                      </sin>
                                    </add>
                                    <segment_id />
                                  </add>
                                  <sin>
                                    <lrf />
                                  </sin>
                                </add>
                                <sin>
                                  <pi />
                                </sin>
                              </add>
                              <sin>
                                <sin>
                                  <pi />
                                </sin>
                              </sin>
                            </sub>
                            <segment_id />
                          </sub>
                          <cos>
                            <time />
                          </cos>
                        </mul>
                        <mul>
                          <sub>
                            <mul>
                              <lrf />
                              <const value="0.7279896348031378" />
                            </mul>
                            <mul>
                              <sin>
                                <segment_id />
                              </sin>
                              <add>
                                <add>
                                  <lrf />
                                  <lrf />
                                </add>
                                <cos>
                                  <pi />
                                </cos>
                              </add>
                            </mul>
                          </sub>
                          <add>
                            <add>
                              <lrf />
                              <lrf />
                            </add>
                            <cos>
                              <pi />
                            </cos>
                          </add>
                        </mul>
                      </sub>
                      <time />
                    </div>
                    <sub>
                      <add>
                        <add>
                          <add>
                            <add>
                              <cos>
                                <pi />
                              </cos>
                              <segment_id />
                            </add>
                            <sin>
                              <lrf />
                            </sin>
                          </add>
                          <segment_id />
                        </add>
                        <const value="0.7279896348031378" />
                      </add>
                      <sin>
                        <sin>
                          <pi />
                        </sin>
                      </sin>
                    </sub>
                  </sub>
                </div>
              </add>
              <sin>
                <sin>
                  <pi />
                </sin>
              </sin>
            </sub>
          </sub>
        </div>
      </horizontal>
      <vertical>
        <cos>
          <sub>
            <sub>
              <div>
                <sin>
                  <segment_id />
                </sin>
                <sub>
                  <cos>
                    <pi />
                  </cos>
                  <div>
                    <time />
                    <const value="1.8611595046838774" />
                  </div>
                </sub>
              </div>
              <div>
                <mul>
                  <lrf />
                  <cos>
                    <sub>
                      <sub>
                        <time />
                        <mul>
                          <add>
                            <time />
                            <segment_id />
                          </add>
                          <cos>
                            <time />
                          </cos>
                        </mul>
                      </sub>
                      <add>
                        <sub>
                          <lrf />
                          <adf />
                        </sub>
                        <add>
                          <sub>
                            <div>
                              <sub>
                                <div>
                                  <add>
                                    <add>
                                      <div>
                                        <mul>
                                          <pi />
                                          <sub>
                                            <lrf />
                                            <const value="1.0096700379921988" />
                                          </sub>
                                        </mul>
                                        <add>
                                          <pi />
                                          <lrf />
                                        </add>
                                      </div>
                                      <add>
                                        <add>
                                          <time />
                                          <segment_id />
                                        </add>
                                        <cos>
                                          <pi />
                                        </cos>
                                      </add>
                                    </add>
                                    <cos>
                                      <pi />
                                    </cos>
                                  </add>
                                  <add>
                                    <pi />
                                    <lrf />
                                  </add>
                                </div>
                                <adf />
                              </sub>
                              <sin>
                                <adf />
                              </sin>
                            </div>
                            <add>
                              <div>
                                <cos>
                                  <sub>
                                    <sub>
                                      <lrf />
                                      <adf />
                                    </sub>
                                    <add>
                                      <const value="1.0096700379921988" />
                                      <sub>
                                        <sub>
                                          <lrf />
                                          <adf />
                                        </sub>
                                        <add>
                                          <div>
                                            <time />
                                            <const value="1.8611595046838774" />
                                          </div>
                                          <add>
                                            <add>
                                              <time />
                                              <segment_id />
                                            </add>
                                            <cos>
                                              <pi />
                                            </cos>
                                          </add>
                                        </add>
                                      </sub>
                                    </add>
                                  </sub>
                                </cos>
                                <add>
                                  <pi />
                                  <lrf />
                                </add>
                              </div>
                              <add>
                                <cos>
                                  <time />
                                </cos>
                                <cos>
                                  <pi />
                                </cos>
                              </add>
                            </add>
                          </sub>
                          <add>
                            <adf />
                            <lrf />
                          </add>
                        </add>
                      </add>
                    </sub>
                  </cos>
                </mul>
                <sin>
                  <const value="0.6963923709208422" />
                </sin>
              </div>
            </sub>
            <add>
              <div>
                <mul>
                  <pi />
                  <sub>
                    <lrf />
                    <const value="1.0096700379921988" />
                  </sub>
                </mul>
                <sub>
                  <add>
                    <div>
                      <cos>
                        <pi />
                      </cos>
                      <add>
                        <pi />
                        <lrf />
                      </add>
                    </div>
                    <add>
                      <sub>
                        <lrf />
                        <const value="1.0096700379921988" />
                      </sub>
                      <cos>
                        <pi />
                      </cos>
                    </add>
                  </add>
                  <div>
                    <time />
                    <const value="1.8611595046838774" />
                  </div>
                </sub>
              </div>
              <add>
                <add>
                  <time />
                  <segment_id />
                </add>
                <cos>
                  <pi />
                </cos>
              </add>
            </add>
          </sub>
        </cos>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="5" fitness="85.4398025164275" generation="66" index="100" scene="corridor" terrain="rough" map_seed="5289569824412943912" trial_seeds="10215594142491629221">
    <genome version="2">
      <lrf orientation="228" range="231" threshold="232" />
      <horizontal>
        <div>
          <div>
            <sin>
              <sub>
                <sin>
                  <segment_id />
                </sin>
                <sub>
                  <lrf />
                  <time />
                </sub>
              </sub>
            </sin>
            <mul>
              <sin>
                <segment_id />
              </sin>
              <add>
                <add>
                  <lrf />
                  <lrf />
                </add>
                <cos>
                  <pi />
                </cos>
              </add>
            </mul>
          </div>
          <sub>
            <mul>
              <sin>
                <pi />
              </sin>
              <sin>
                <sub>
                  <mul>
                    <lrf />
                    <const value="0.7279896348031378" />
                  </mul>
                  <cos>
                    <time />
                  </cos>
                </sub>
              </sin>
            </mul>
            <sub>
              <add>
                <add>
                  <add>
                    <add>
                      <add>
                        <pi />
                        <segment_id />
                      </add>
                      <sin>
                        <lrf />
                      </sin>
                    </add>
                    <segment_id />
                  </add>
                  <sin>
                    <lrf />
                  </sin>
                </add>
                <div>
                  <div>
                    <sin>
                      <sub>
                        <sin>
                          <segment_id />
                        </sin>
                        <segment_id />
                      </sub>
                    </sin>
                    <sin>
                      <time />
                    </sin>
                  </div>
                  <sub>
                    <div>
                      <sub>
                        <mul>
                          <sub>
                            <mul>
                              <lrf />
                              <const value="0.7279896348031378" />
                            </mul>
                            <segment_id />
                          </sub>
                          <cos>
                            <time />
                          </cos>
                        </mul>
                        <mul>
                          <lrf />
                          <const value="0.7279896348031378" />
                        </mul>
                      </sub>
                      <time />
                    </div>
                    <sub>
                      <add>
                        <add>
                          <add>
                            <add>
                              <cos>
                                <pi />
                              </cos>
                              <segment_id />
                            </add>
                            <sin>
                              <lrf />
                            </sin>
                          </add>
                          <segment_id />
                        </add>
                        <const value="0.7279896348031378" />
                      </add>
                      <sin>
                        <sin>
                          <pi />
                        </sin>
                      </sin>
                    </sub>
                  </sub>
                </div>
              </add>
              <sin>
                <sin>
                  <pi />
                </sin>
              </sin>
            </sub>
          </sub>
        </div>
      </horizontal>
      <vertical>
        <cos>
          <sub>
            <sub>
              <div>
                <sin>
                  <segment_id />
                </sin>
                <sub>
                  <cos>
                    <pi />
                  </cos>
                  <div>
                    <time />
                    <const value="1.8611595046838774" />
                  </div>
                </sub>
              </div>
              <div>
                <mul>
                  <lrf />
                  <cos>
                    <sub>
                      <sub>
                        <time />
                        <mul>
                          <add>
                            <time />
                            <segment_id />
                          </add>
                          <cos>
                            <time />
                          </cos>
                        </mul>
                      </sub>
                      <add>
                        <sub>
                          <lrf />
                          <adf />
                        </sub>
                        <add>
                          <sub>
                            <div>
                              <sub>
                                <lrf />
                                <adf />
                              </sub>
                              <sin>
                                <adf />
                              </sin>
                            </div>
                            <add>
                              <add>
                                <time />
                                <segment_id />
                              </add>
                              <cos>
                                <pi />
                              </cos>
                            </add>
                          </sub>
                          <add>
                            <adf />
                            <lrf />
                          </add>
                        </add>
                      </add>
                    </sub>
                  </cos>
                </mul>
                <add>
                  <time />
                  <segment_id />
                </add>
              </div>
            </sub>
            <add>
              <div>
                <mul>
                  <pi />
                  <sub>
                    <lrf />
                    <const value="1.0096700379921988" />
                  </sub>
                </mul>
                <sub>
                  <add>
                    <div>
                      <cos>
                        <pi />
                      </cos>
                      <add>
                        <pi />
                        <lrf />
                      </add>
                    </div>
                    <add>
                      <sub>
                        <lrf />
                        <const value="1.0096700379921988" />
                      </sub>
                      <cos>
                        <pi />
                      </cos>
                    </add>
                  </add>
                  <div>
                    <time />
                    <const value="1.8611595046838774" />
                  </div>
                </sub>
              </div>
              <add>
                <add>
                  <time />
                  <segment_id />
                </add>
                <cos>
                  <pi />
                </cos>
              </add>
            </add>
          </sub>
        </cos>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="6" fitness="85.28493415012414" generation="71" index="10" scene="corridor" terrain="rough" map_seed="7678173648186804024" trial_seeds="10520912277299298703">
    <genome version="2">
      <lrf orientation="228" range="231" threshold="192" />
      <horizontal>
        <div>
          <div>
            <sin>
              <sub>
                <sin>
                  <segment_id />
                </sin>
                <sub>
                  <lrf />
                  <time />
                </sub>
              </sub>
            </sin>
            <mul>
              <sin>
                <segment_id />
              </sin>
              <add>
                <add>
                  <lrf />
                  <lrf />
                </add>
                <cos>
                  <pi />
                </cos>
              </add>
            </mul>
          </div>
          <sub>
            <mul>
              <sin>
                <pi />
              </sin>
              <sin>
                <sub>
                  <mul>
                    <lrf />
                    <sub>
                      <mul>
                        <sin>
                          <pi />
                        </sin>
                        <add>
                          <add>
                            <add>
                              <add>
                                <add>
                                  <pi />
                                  <segment_id />
                                </add>
                                <sin>
                                  <lrf />
                                </sin>
                              </add>
                              <segment_id />
                            </add>
                            <sin>
                              <lrf />
                            </sin>
                          </add>
                          <div>
                            <div>
                              <sin>
                                <sub>
                                  <sin>
                                    <segment_id />
                                  </sin>
                                  <sub>
                                    <lrf />
                                    <time />
                                  </sub>
                                </sub>
                              </sin>
                              <sin>
                                <time />
                              </sin>
                            </div>
                            <sub>
                              <div>
                                <sub>
                                  <sin>
                                    <segment_id />
                                  </sin>
                                  <sub>
                                    <lrf />
                                    <time />
                                  </sub>
                                </sub>
                                <time />
                              </div>
                              <sub>
                                <add>
                                  <add>
                                    <add>
                                      <add>
                                        <cos>
                                          <pi />
                                        </cos>
                                        <segment_id />
                                      </add>
                                      <sin>
                                        <lrf />
                                      </sin>
                                    </add>
                                    <segment_id />
                                  </add>
                                  <const value="0.7279896348031378" />
                                </add>
                                <sin>
                                  <sin>
                                    <pi />
                                  </sin>
                                </sin>
                              </sub>
                            </sub>
                          </div>
                        </add>
                      </mul>
                      <sub>
                        <add>
                          <add>
                            <add>
                              <add>
                                <add>
                                  <pi />
                                  <segment_id />
                                </add>
                                <sin>
                                  <sin>
                                    <pi />
                                  </sin>
                                </sin>
                              </add>
                              <segment_id />
                            </add>
                            <mul>
                              <lrf />
                              <const value="0.7279896348031378" />
                            </mul>
                          </add>
                          <sin>
                            <pi />
                          </sin>
                        </add>
                        <sin>
                          <sin>
                            <pi />
                          </sin>
                        </sin>
                      </sub>
                    </sub>
                  </mul>
                  <cos>
                    <time />
                  </cos>
                </sub>
              </sin>
            </mul>
            <sub>
              <add>
                <add>
                  <add>
                    <add>
                      <add>
                        <pi />
                        <segment_id />
                      </add>
                      <cos>
                        <pi />
                      </cos>
                    </add>
                    <segment_id />
                  </add>
                  <sin>
                    <lrf />
                  </sin>
                </add>
                <div>
                  <div>
                    <sin>
                      <sub>
                        <sin>
                          <segment_id />
                        </sin>
                        <sub>
                          <div>
                            <sin>
                              <sub>
                                <sin>
                                  <time />
                                </sin>
                                <sub>
                                  <lrf />
                                  <time />
                                </sub>
                              </sub>
                            </sin>
                            <mul>
                              <sin>
                                <segment_id />
                              </sin>
                              <add>
                                <mul>
                                  <sub>
                                    <mul>
                                      <lrf />
                                      <const value="0.7279896348031378" />
                                    </mul>
                                    <cos>
                                      <time />
                                    </cos>
                                  </sub>
                                  <add>
                                    <add>
                                      <lrf />
                                      <lrf />
                                    </add>
                                    <cos>
                                      <pi />
                                    </cos>
                                  </add>
                                </mul>
                                <cos>
                                  <pi />
                                </cos>
                              </add>
                            </mul>
                          </div>
                          <time />
                        </sub>
                      </sub>
                    </sin>
                    <sin>
                      <time />
                    </sin>
                  </div>
                  <sub>
                    <div>
                      <sub>
                        <mul>
                          <sub>
                            <mul>
                              <lrf />
                              <const value="0.7279896348031378" />
                            </mul>
                            <segment_id />
                          </sub>
                          <cos>
                            <time />
                          </cos>
                        </mul>
                        <mul>
                          <sub>
                            <mul>
                              <lrf />
                              <const value="0.7279896348031378" />
                            </mul>
                            <cos>
                              <time />
                            </cos>
                          </sub>
                          <add>
                            <add>
                              <lrf />
                              <lrf />
                            </add>
                            <cos>
                              <pi />
                            </cos>
                          </add>
                        </mul>
                      </sub>
                      <time />
                    </div>
                    <sub>
                      <add>
                        <add>
                          <add>
                            <add>
                              <cos>
                                <pi />
                              </cos>
                              <segment_id />
                            </add>
                            <sin>
                              <lrf />
                            </sin>
                          </add>
                          <segment_id />
                        </add>
                        <const value="0.7279896348031378" />
                      </add>
                      <sin>
                        <sin>
                          <pi />
                        </sin>
                      </sin>
                    </sub>
                  </sub>
                </div>
              </add>
              <sin>
                <sin>
                  <pi />
                </sin>
              </sin>
            </sub>
          </sub>
        </div>
      </horizontal>
      <vertical>
        <cos>
          <sub>
            <sub>
              <div>
                <sin>
                  <segment_id />
                </sin>
                <sub>
                  <cos>
                    <pi />
                  </cos>
                  <div>
                    <time />
                    <const value="1.8611595046838774" />
                  </div>
                </sub>
              </div>
              <div>
                <mul>
                  <lrf />
                  <cos>
                    <sub>
                      <sub>
                        <time />
                        <mul>
                          <add>
                            <time />
                            <segment_id />
                          </add>
                          <cos>
                            <time />
                          </cos>
                        </mul>
                      </sub>
                      <add>
                        <sub>
                          <lrf />
                          <adf />
                        </sub>
                        <add>
                          <sub>
                            <div>
                              <sub>
                                <sub>
                                  <time />
                                  <mul>
                                    <add>
                                      <time />
                                      <segment_id />
                                    </add>
                                    <cos>
                                      <time />
                                    </cos>
                                  </mul>
                                </sub>
                                <add>
                                  <sub>
                                    <lrf />
                                    <adf />
                                  </sub>
                                  <add>
                                    <sub>
                                      <div>
                                        <sub>
                                          <lrf />
                                          <adf />
                                        </sub>
                                        <sin>
                                          <adf />
                                        </sin>
                                      </div>
                                      <add>
                                        <div>
                                          <mul>
                                            <pi />
                                            <sub>
                                              <lrf />
                                              <const value="1.0096700379921988" />
                                            </sub>
                                          </mul>
                                          <add>
                                            <pi />
                                            <lrf />
                                          </add>
                                        </div>
                                        <add>
                                          <add>
                                            <time />
                                            <segment_id />
                                          </add>
                                          <cos>
                                            <pi />
                                          </cos>
                                        </add>
                                      </add>
                                    </sub>
                                    <add>
                                      <adf />
                                      <lrf />
                                    </add>
                                  </add>
                                </add>
                              </sub>
                              <sin>
                                <adf />
                              </sin>
                            </div>
                            <add>
                              <div>
                                <cos>
                                  <sub>
                                    <sub>
                                      <cos>
                                        <pi />
                                      </cos>
                                      <div>
                                        <time />
                                        <const value="1.8611595046838774" />
                                      </div>
                                    </sub>
                                    <add>
                                      <div>
                                        <add>
                                          <add>
                                            <time />
                                            <segment_id />
                                          </add>
                                          <cos>
                                            <pi />
                                          </cos>
                                        </add>
                                        <add>
                                          <pi />
                                          <lrf />
                                        </add>
                                      </div>
                                      <sub>
                                        <sub>
                                          <lrf />
                                          <adf />
                                        </sub>
                                        <add>
                                          <div>
                                            <add>
                                              <add>
                                                <div>
                                                  <mul>
                                                    <pi />
                                                    <sub>
                                                      <lrf />
                                                      <const value="1.0096700379921988" />
                                                    </sub>
                                                  </mul>
                                                  <add>
                                                    <pi />
                                                    <lrf />
                                                  </add>
                                                </div>
                                                <add>
                                                  <time />
                                                  <segment_id />
                                                </add>
                                              </add>
                                              <add>
                                                <adf />
                                                <lrf />
                                              </add>
                                            </add>
                                            <add>
                                              <pi />
                                              <lrf />
                                            </add>
                                          </div>
                                          <add>
                                            <add>
                                              <time />
                                              <segment_id />
                                            </add>
                                            <cos>
                                              <pi />
                                            </cos>
                                          </add>
                                        </add>
                                      </sub>
                                    </add>
                                  </sub>
                                </cos>
                                <add>
                                  <pi />
                                  <lrf />
                                </add>
                              </div>
                              <lrf />
                            </add>
                          </sub>
                          <add>
                            <adf />
                            <lrf />
                          </add>
                        </add>
                      </add>
                    </sub>
                  </cos>
                </mul>
                <sin>
                  <const value="0.6963923709208422" />
                </sin>
              </div>
            </sub>
            <add>
              <div>
                <mul>
                  <pi />
                  <sub>
                    <lrf />
                    <const value="1.0096700379921988" />
                  </sub>
                </mul>
                <sub>
                  <add>
                    <div>
                      <mul>
                        <pi />
                        <sub>
                          <lrf />
                          <const value="1.0096700379921988" />
                        </sub>
                      </mul>
                      <add>
                        <pi />
                        <lrf />
                      </add>
                    </div>
                    <add>
                      <sub>
                        <lrf />
                        <const value="1.0096700379921988" />
                      </sub>
                      <cos>
                        <pi />
                      </cos>
                    </add>
                  </add>
                  <div>
                    <time />
                    <const value="1.8611595046838774" />
                  </div>
                </sub>
              </div>
              <add>
                <add>
                  <time />
                  <segment_id />
                </add>
                <cos>
                  <pi />
                </cos>
              </add>
            </add>
          </sub>
        </cos>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="7" fitness="84.81854385959545" generation="64" index="146" scene="corridor" terrain="rough" map_seed="1830410099703199431" trial_seeds="6683052317322196836">
    <genome version="2">
      <lrf orientation="228" range="231" threshold="232" />
      <horizontal>
        <div>
          <div>
            <sin>
              <sub>
                <sin>
                  <segment_id />
                </sin>
                <sub>
                  <lrf />
                  <time />
                </sub>
              </sub>
            </sin>
            <mul>
              <sin>
                <segment_id />
              </sin>
              <add>
                <add>
                  <lrf />
                  <lrf />
                </add>
                <cos>
                  <pi />
                </cos>
              </add>
            </mul>
          </div>
          <sub>
            <mul>
              <sin>
                <pi />
              </sin>
              <sin>
                <sub>
                  <mul>
                    <lrf />
                    <const value="0.7279896348031378" />
                  </mul>
                  <cos>
                    <time />
                  </cos>
                </sub>
              </sin>
            </mul>
            <sub>
              <add>
                <add>
                  <add>
                    <add>
                      <add>
                        <pi />
                        <segment_id />
                      </add>
                      <sin>
                        <lrf />
                      </sin>
                    </add>
                    <segment_id />
                  </add>
                  <sin>
                    <lrf />
                  </sin>
                </add>
                <div>
                  <div>
                    <sin>
                      <sub>
                        <sin>
                          <segment_id />
                        </sin>
                        <sub>
                          <lrf />
                          <time />
                        </sub>
                      </sub>
                    </sin>
                    <sin>
                      <time />
                    </sin>
                  </div>
                  <sub>
                    <div>
                      <sub>
                        <sin>
                          <segment_id />
                        </sin>
                        <sub>
                          <lrf />
                          <time />
                        </sub>
                      </sub>
                      <time />
                    </div>
                    <sub>
                      <add>
                        <add>
                          <add>
                            <add>
                              <cos>
                                <pi />
                              </cos>
                              <segment_id />
                            </add>
                            <sin>
                              <lrf />
                            </sin>
                          </add>
                          <segment_id />
                        </add>
                        <const value="0.7279896348031378" />
                      </add>
                      <sin>
                        <sin>
                          <sub>
                            <sin>
                              <segment_id />
                            </sin>
                            <sub>
                              <lrf />
                              <time />
                            </sub>
                          </sub>
                        </sin>
                      </sin>
                    </sub>
                  </sub>
                </div>
              </add>
              <sin>
                <sin>
                  <pi />
                </sin>
              </sin>
            </sub>
          </sub>
        </div>
      </horizontal>
      <vertical>
        <cos>
          <sub>
            <sub>
              <div>
                <sin>
                  <segment_id />
                </sin>
                <sub>
                  <cos>
                    <pi />
                  </cos>
                  <div>
                    <time />
                    <const value="1.8611595046838774" />
                  </div>
                </sub>
              </div>
              <div>
                <mul>
                  <lrf />
                  <cos>
                    <sub>
                      <sub>
                        <time />
                        <mul>
                          <add>
                            <time />
                            <segment_id />
                          </add>
                          <cos>
                            <time />
                          </cos>
                        </mul>
                      </sub>
                      <add>
                        <sub>
                          <lrf />
                          <adf />
                        </sub>
                        <add>
                          <sub>
                            <div>
                              <sub>
                                <lrf />
                                <adf />
                              </sub>
                              <sin>
                                <adf />
                              </sin>
                            </div>
                            <add>
                              <div>
                                <cos>
                                  <sub>
                                    <sub>
                                      <lrf />
                                      <adf />
                                    </sub>
                                    <add>
                                      <div>
                                        <add>
                                          <add>
                                            <time />
                                            <segment_id />
                                          </add>
                                          <cos>
                                            <pi />
                                          </cos>
                                        </add>
                                        <add>
                                          <pi />
                                          <lrf />
                                        </add>
                                      </div>
                                      <sub>
                                        <sub>
                                          <lrf />
                                          <adf />
                                        </sub>
                                        <add>
                                          <div>
                                            <add>
                                              <add>
                                                <add>
                                                  <pi />
                                                  <lrf />
                                                </add>
                                                <add>
                                                  <add>
                                                    <time />
                                                    <segment_id />
                                                  </add>
                                                  <cos>
                                                    <pi />
                                                  </cos>
                                                </add>
                                              </add>
                                              <cos>
                                                <pi />
                                              </cos>
                                            </add>
                                            <add>
                                              <pi />
                                              <lrf />
                                            </add>
                                          </div>
                                          <add>
                                            <add>
                                              <time />
                                              <segment_id />
                                            </add>
                                            <cos>
                                              <pi />
                                            </cos>
                                          </add>
                                        </add>
                                      </sub>
                                    </add>
                                  </sub>
                                </cos>
                                <add>
                                  <pi />
                                  <lrf />
                                </add>
                              </div>
                              <add>
                                <sub>
                                  <add>
                                    <time />
                                    <segment_id />
                                  </add>
                                  <add>
                                    <div>
                                      <mul>
                                        <pi />
                                        <sub>
                                          <lrf />
                                          <const value="1.0096700379921988" />
                                        </sub>
                                      </mul>
                                      <add>
                                        <pi />
                                        <lrf />
                                      </add>
                                    </div>
                                    <add>
                                      <add>
                                        <time />
                                        <segment_id />
                                      </add>
                                      <cos>
                                        <pi />
                                      </cos>
                                    </add>
                                  </add>
                                </sub>
                                <add>
                                  <adf />
                                  <lrf />
                                </add>
                              </add>
                            </add>
                          </sub>
                          <add>
                            <adf />
                            <lrf />
                          </add>
                        </add>
                      </add>
                    </sub>
                  </cos>
                </mul>
                <sin>
                  <const value="0.6963923709208422" />
                </sin>
              </div>
            </sub>
            <add>
              <div>
                <mul>
                  <pi />
                  <sub>
                    <lrf />
                    <const value="1.0096700379921988" />
                  </sub>
                </mul>
                <sub>
                  <add>
                    <div>
                      <mul>
                        <pi />
                        <sub>
                          <lrf />
                          <const value="1.0096700379921988" />
                        </sub>
                      </mul>
                      <add>
                        <pi />
                        <lrf />
                      </add>
                    </div>
                    <add>
                      <sub>
                        <lrf />
                        <const value="1.0096700379921988" />
                      </sub>
                      <cos>
                        <pi />
                      </cos>
                    </add>
                  </add>
                  <div>
                    <time />
                    <const value="1.8611595046838774" />
                  </div>
                </sub>
              </div>
              <add>
                <add>
                  <time />
                  <segment_id />
                </add>
                <cos>
                  <pi />
                </cos>
              </add>
            </add>
          </sub>
        </cos>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="8" fitness="84.63863833204982" generation="65" index="42" scene="corridor" terrain="rough" map_seed="2670056513909265969" trial_seeds="5303247174875701103">
    <genome version="2">
      <lrf orientation="228" range="235" threshold="192" />
      <horizontal>
        <div>
          <div>
            <sin>
              <sub>
                <sin>
                  <segment_id />
                </sin>
                <sub>
                  <lrf />
                  <time />
                </sub>
              </sub>
            </sin>
            <mul>
              <sin>
                <segment_id />
              </sin>
              <add>
                <add>
                  <lrf />
                  <lrf />
                </add>
                <cos>
                  <pi />
                </cos>
              </add>
            </mul>
          </div>
          <sub>
            <mul>
              <sin>
                <pi />
              </sin>
              <sin>
                <sub>
                  <mul>
                    <lrf />
                    <const value="0.7279896348031378" />
                  </mul>
                  <cos>
                    <time />
                  </cos>
                </sub>
              </sin>
            </mul>
            <sub>
              <add>
                <add>
                  <add>
                    <add>
                      <add>
                        <pi />
                        <segment_id />
                      </add>
                      <sin>
                        <lrf />
                      </sin>
                    </add>
                    <segment_id />
                  </add>
                  <sin>
                    <lrf />
                  </sin>
                </add>
                <div>
                  <div>
                    <sin>
                      <sub>
                        <sin>
                          <segment_id />
                        </sin>
                        <sub>
                          <lrf />
                          <time />
                        </sub>
                      </sub>
                    </sin>
                    <sin>
                      <time />
                    </sin>
                  </div>
                  <sub>
                    <div>
                      <sub>
                        <mul>
                          <sub>
                            <mul>
                              <lrf />
                              <const value="0.7279896348031378" />
                            </mul>
                            <segment_id />
                          </sub>
                          <cos>
                            <time />
                          </cos>
                        </mul>
                        <mul>
                          <sub>
                            <mul>
                              <lrf />
                              <const value="0.7279896348031378" />
                            </mul>
                            <cos>
                              <time />
                            </cos>
                          </sub>
                          <add>
                            <mul>
                              <lrf />
                              <const value="0.7279896348031378" />
                            </mul>
                            <cos>
                              <pi />
                            </cos>
                          </add>
                        </mul>
                      </sub>
                      <time />
                    </div>
                    <sub>
                      <add>
                        <add>
                          <add>
                            <add>
                              <cos>
                                <pi />
                              </cos>
                              <segment_id />
                            </add>
                            <sin>
                              <lrf />
                            </sin>
                          </add>
                          <segment_id />
                        </add>
                        <const value="0.7279896348031378" />
                      </add>
                      <sin>
                        <sub>
                          <mul>
                            <sub>
                              <sub>
                                <add>
                                  <add>
                                    <add>
                                      <add>
                                        <add>
                                          <pi />
                                          <segment_id />
                                        </add>
                                        <sin>
                                          <sin>
                                            <pi />
                                          </sin>
                                        </sin>
                                      </add>
                                      <segment_id />
                                    </add>
                                    <sin>
                                      <lrf />
                                    </sin>
                                  </add>
                                  <sin>
                                    <pi />
                                  </sin>
                                </add>
                                <sin>
                                  <sin>
                                    <pi />
                                  </sin>
                                </sin>
                              </sub>
                              <segment_id />
                            </sub>
                            <cos>
                              <time />
                            </cos>
                          </mul>
                          <mul>
                            <sub>
                              <mul>
                                <lrf />
                                <const value="0.7279896348031378" />
                              </mul>
                              <mul>
                                <sin>
                                  <segment_id />
                                </sin>
                                <add>
                                  <add>
                                    <lrf />
                                    <lrf />
                                  </add>
                                  <cos>
                                    <pi />
                                  </cos>
                                </add>
                              </mul>
                            </sub>
                            <add>
                              <add>
                                <lrf />
                                <lrf />
                              </add>
                              <cos>
                                <pi />
                              </cos>
                            </add>
                          </mul>
                        </sub>
                      </sin>
                    </sub>
                  </sub>
                </div>
              </add>
              <sin>
                <sin>
                  <pi />
                </sin>
              </sin>
            </sub>
          </sub>
        </div>
      </horizontal>
      <vertical>
        <cos>
          <sub>
            <sub>
              <div>
                <sin>
                  <segment_id />
                </sin>
                <sub>
                  <cos>
                    <pi />
                  </cos>
                  <div>
                    <time />
                    <const value="1.8611595046838774" />
                  </div>
                </sub>
              </div>
              <div>
                <mul>
                  <lrf />
                  <cos>
                    <sub>
                      <sub>
                        <time />
                        <mul>
                          <add>
                            <time />
                            <segment_id />
                          </add>
                          <cos>
                            <time />
                          </cos>
                        </mul>
                      </sub>
                      <add>
                        <sub>
                          <lrf />
                          <adf />
                        </sub>
                        <add>
                          <sub>
                            <div>
                              <sub>
                                <sub>
                                  <time />
                                  <mul>
                                    <add>
                                      <time />
                                      <segment_id />
                                    </add>
                                    <cos>
                                      <time />
                                    </cos>
                                  </mul>
                                </sub>
                                <add>
                                  <sub>
                                    <lrf />
                                    <adf />
                                  </sub>
                                  <add>
                                    <sub>
                                      <div>
                                        <sub>
                                          <lrf />
                                          <adf />
                                        </sub>
                                        <sin>
                                          <adf />
                                        </sin>
                                      </div>
                                      <add>
                                        <div>
                                          <mul>
                                            <pi />
                                            <sub>
                                              <lrf />
                                              <const value="1.0096700379921988" />
                                            </sub>
                                          </mul>
                                          <add>
                                            <pi />
                                            <lrf />
                                          </add>
                                        </div>
                                        <add>
                                          <add>
                                            <time />
                                            <segment_id />
                                          </add>
                                          <cos>
                                            <pi />
                                          </cos>
                                        </add>
                                      </add>
                                    </sub>
                                    <add>
                                      <adf />
                                      <lrf />
                                    </add>
                                  </add>
                                </add>
                              </sub>
                              <sin>
                                <adf />
                              </sin>
                            </div>
                            <add>
                              <div>
                                <cos>
                                  <sub>
                                    <sub>
                                      <lrf />
                                      <adf />
                                    </sub>
                                    <add>
                                      <div>
                                        <add>
                                          <add>
                                            <time />
                                            <segment_id />
                                          </add>
                                          <cos>
                                            <pi />
                                          </cos>
                                        </add>
                                        <add>
                                          <pi />
                                          <lrf />
                                        </add>
                                      </div>
                                      <sub>
                                        <sub>
                                          <lrf />
                                          <adf />
                                        </sub>
                                        <add>
                                          <div>
                                            <add>
                                              <add>
                                                <div>
                                                  <mul>
                                                    <pi />
                                                    <sub>
                                                      <lrf />
                                                      <const value="1.0096700379921988" />
                                                    </sub>
                                                  </mul>
                                                  <add>
                                                    <pi />
                                                    <lrf />
                                                  </add>
                                                </div>
                                                <add>
                                                  <time />
                                                  <segment_id />
                                                </add>
                                              </add>
                                              <cos>
                                                <pi />
                                              </cos>
                                            </add>
                                            <add>
                                              <pi />
                                              <lrf />
                                            </add>
                                          </div>
                                          <add>
                                            <add>
                                              <time />
                                              <segment_id />
                                            </add>
                                            <cos>
                                              <pi />
                                            </cos>
                                          </add>
                                        </add>
                                      </sub>
                                    </add>
                                  </sub>
                                </cos>
                                <add>
                                  <pi />
                                  <lrf />
                                </add>
                              </div>
                              <add>
                                <sub>
                                  <div>
                                    <mul>
                                      <pi />
                                      <sub>
                                        <lrf />
                                        <const value="1.0096700379921988" />
                                      </sub>
                                    </mul>
                                    <sin>
                                      <adf />
                                    </sin>
                                  </div>
                                  <lrf />
                                </sub>
                                <cos>
                                  <pi />
                                </cos>
                              </add>
                            </add>
                          </sub>
                          <add>
                            <adf />
                            <lrf />
                          </add>
                        </add>
                      </add>
                    </sub>
                  </cos>
                </mul>
                <sin>
                  <const value="0.6963923709208422" />
                </sin>
              </div>
            </sub>
            <add>
              <div>
                <mul>
                  <pi />
                  <sub>
                    <lrf />
                    <const value="1.0096700379921988" />
                  </sub>
                </mul>
                <sub>
                  <add>
                    <div>
                      <mul>
                        <pi />
                        <sub>
                          <lrf />
                          <const value="1.0096700379921988" />
                        </sub>
                      </mul>
                      <add>
                        <pi />
                        <lrf />
                      </add>
                    </div>
                    <add>
                      <sub>
                        <lrf />
                        <const value="1.0096700379921988" />
                      </sub>
                      <cos>
                        <pi />
                      </cos>
                    </add>
                  </add>
                  <div>
                    <time />
                    <const value="1.8611595046838774" />
                  </div>
                </sub>
              </div>
              <add>
                <add>
                  <time />
                  <segment_id />
                </add>
                <cos>
                  <pi />
                </cos>
              </add>
            </add>
          </sub>
        </cos>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="9" fitness="84.24797374715925" generation="63" index="108" scene="corridor" terrain="rough" map_seed="7485905055743764095" trial_seeds="8715780405990043744">
    <genome version="2">
      <lrf orientation="228" range="231" threshold="232" />
      <horizontal>
        <div>
          <div>
            <sin>
              <sub>
                <sin>
                  <segment_id />
                </sin>
                <sub>
                  <lrf />
                  <time />
                </sub>
              </sub>
            </sin>
            <mul>
              <sin>
                <segment_id />
              </sin>
              <add>
                <add>
                  <lrf />
                  <lrf />
                </add>
                <cos>
                  <pi />
                </cos>
              </add>
            </mul>
          </div>
          <sub>
            <mul>
              <sin>
                <pi />
              </sin>
              <sin>
                <sub>
                  <mul>
                    <lrf />
                    <const value="0.7279896348031378" />
                  </mul>
                  <cos>
                    <time />
                  </cos>
                </sub>
              </sin>
            </mul>
            <sub>
              <add>
                <add>
                  <add>
                    <add>
                      <add>
                        <pi />
                        <segment_id />
                      </add>
                      <sin>
                        <lrf />
                      </sin>
                    </add>
                    <segment_id />
                  </add>
                  <sin>
                    <lrf />
                  </sin>
                </add>
                <div>
                  <add>
                    <add>
                      <lrf />
                      <lrf />
                    </add>
                    <cos>
                      <pi />
                    </cos>
                  </add>
                  <sub>
                    <div>
                      <sub>
                        <mul>
                          <sub>
                            <mul>
                              <lrf />
                              <const value="0.7279896348031378" />
                            </mul>
                            <segment_id />
                          </sub>
                          <cos>
                            <time />
                          </cos>
                        </mul>
                        <mul>
                          <sub>
                            <mul>
                              <lrf />
                              <const value="0.7279896348031378" />
                            </mul>
                            <cos>
                              <time />
                            </cos>
                          </sub>
                          <add>
                            <add>
                              <lrf />
                              <lrf />
                            </add>
                            <cos>
                              <pi />
                            </cos>
                          </add>
                        </mul>
                      </sub>
                      <time />
                    </div>
                    <sub>
                      <add>
                        <add>
                          <add>
                            <add>
                              <cos>
                                <pi />
                              </cos>
                              <segment_id />
                            </add>
                            <add>
                              <add>
                                <add>
                                  <cos>
                                    <pi />
                                  </cos>
                                  <segment_id />
                                </add>
                                <sin>
                                  <lrf />
                                </sin>
                              </add>
                              <segment_id />
                            </add>
                          </add>
                          <segment_id />
                        </add>
                        <const value="0.7279896348031378" />
                      </add>
                      <sin>
                        <sin>
                          <pi />
                        </sin>
                      </sin>
                    </sub>
                  </sub>
                </div>
              </add>
              <sin>
                <sin>
                  <pi />
                </sin>
              </sin>
            </sub>
          </sub>
        </div>
      </horizontal>
      <vertical>
        <cos>
          <sub>
            <sub>
              <div>
                <sin>
                  <segment_id />
                </sin>
                <sub>
                  <cos>
                    <pi />
                  </cos>
                  <div>
                    <time />
                    <const value="1.8611595046838774" />
                  </div>
                </sub>
              </div>
              <div>
                <mul>
                  <lrf />
                  <cos>
                    <sub>
                      <sub>
                        <time />
                        <mul>
                          <add>
                            <time />
                            <segment_id />
                          </add>
                          <cos>
                            <time />
                          </cos>
                        </mul>
                      </sub>
                      <add>
                        <sub>
                          <lrf />
                          <adf />
                        </sub>
                        <sub>
                          <lrf />
                          <adf />
                        </sub>
                      </add>
                    </sub>
                  </cos>
                </mul>
                <sin>
                  <const value="0.6963923709208422" />
                </sin>
              </div>
            </sub>
            <add>
              <div>
                <mul>
                  <pi />
                  <sub>
                    <lrf />
                    <const value="1.0096700379921988" />
                  </sub>
                </mul>
                <sub>
                  <add>
                    <div>
                      <mul>
                        <pi />
                        <sub>
                          <lrf />
                          <const value="1.0096700379921988" />
                        </sub>
                      </mul>
                      <add>
                        <pi />
                        <lrf />
                      </add>
                    </div>
                    <add>
                      <sub>
                        <lrf />
                        <const value="1.0096700379921988" />
                      </sub>
                      <cos>
                        <pi />
                      </cos>
                    </add>
                  </add>
                  <div>
                    <time />
                    <const value="1.8611595046838774" />
                  </div>
                </sub>
              </div>
              <add>
                <add>
                  <time />
                  <segment_id />
                </add>
                <cos>
                  <pi />
                </cos>
              </add>
            </add>
          </sub>
        </cos>
      </vertical>
    </genome>
  </entry>
</hall_of_fame>
