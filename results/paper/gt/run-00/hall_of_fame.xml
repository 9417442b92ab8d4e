<?xml version="1.0" encoding="UTF-8"?>
<hall_of_fame version="1" size="10" aggregate="mean">
  <entry stage="2" rank="0" fitness="89.0904863801242" generation="26" index="2" scene="corridor" terrain="rough" map_seed="2365164206225288613" trial_seeds="1472276669715512166">
    <genome version="2">
      <lrf orientation="140" range="41" threshold="254" />
      <horizontal>
        <sub>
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
              <sub>
                <cos>
                  <const value="0.2468232346318595" />
                </cos>
                <const value="0.131090261166235" />
              </sub>
            </cos>
          </mul>
          <mul>
            <lrf />
            <mul>
              <lrf />
              <div>
                <mul>
                  <lrf />
                  <add>
                    <cos>
                      <pi />
                    </cos>
                    <div>
                      <sin>
                        <sub>
                          <sin>
                            <add>
                              <const value="1.590987163734153" />
                              <sin>
                                <mul>
                                  <pi />
                                  <sub>
                                    <div>
                                      <pi />
                                      <time />
                                    </div>
                                    <add>
                                      <segment_id />
                                      <mul>
                                        <add>
                                          <mul>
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
                                            <cos>
                                              <sub>
                                                <cos>
                                                  <const value="0.2468232346318595" />
                                                </cos>
                                                <const value="0.131090261166235" />
                                              </sub>
                                            </cos>
                                          </mul>
                                          <sin>
                                            <div>
                                              <sin>
                                                <mul>
                                                  <const value="1.0293361171239666" />
                                                  <sub>
                                                    <sub>
                                                      <lrf />
                                                      <time />
                                                    </sub>
                                                    <mul>
                                                      <pi />
                                                      <pi />
                                                    </mul>
                                                  </sub>
                                                </mul>
                                              </sin>
                                              <sub>
                                                <time />
                                                <segment_id />
                                              </sub>
                                            </div>
                                          </sin>
                                        </add>
                                        <sub>
                                          <time />
                                          <lrf />
                                        </sub>
                                      </mul>
                                    </add>
                                  </sub>
                                </mul>
                              </sin>
                            </add>
                          </sin>
                          <sub>
                            <sin>
                              <add>
                                <const value="1.590987163734153" />
                                <sub>
                                  <sub>
                                    <pi />
                                    <lrf />
                                  </sub>
                                  <mul>
                                    <segment_id />
                                    <time />
                                  </mul>
                                </sub>
                              </add>
                            </sin>
                            <sin>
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
                                    <pi />
                                  </cos>
                                </cos>
                              </mul>
                            </sin>
                          </sub>
                        </sub>
                      </sin>
                      <sin>
                        <mul>
                          <sin>
                            <pi />
                          </sin>
                          <pi />
                        </mul>
                      </sin>
                    </div>
                  </add>
                </mul>
                <sub>
                  <sin>
                    <mul>
                      <pi />
                      <sub>
                        <div>
                          <pi />
                          <time />
                        </div>
                        <add>
                          <segment_id />
                          <add>
                            <time />
                            <segment_id />
                          </add>
                        </add>
                      </sub>
                    </mul>
                  </sin>
                  <sin>
                    <add>
                      <sin>
                        <cos>
                          <sub>
                            <segment_id />
                            <time />
                          </sub>
                        </cos>
                      </sin>
                      <lrf />
                    </add>
                  </sin>
                </sub>
              </div>
            </mul>
          </mul>
        </sub>
      </horizontal>
      <vertical>
        <sub>
          <div>
            <div>
              <time />
              <const value="1.0215462407416234" />
            </div>
            <sub>
              <add>
                <mul>
                  <div>
                    <const value="0.8347427652319301" />
                    <adf />
                  </div>
                  <segment_id />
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
          <mul>
            <lrf />
            <add>
              <add>
                <add>
                  <segment_id />
                  <sin>
                    <time />
                  </sin>
                </add>
                <segment_id />
              </add>
              <add>
                <sin>
                  <segment_id />
                </sin>
                <mul>
                  <div>
                    <const value="0.8003095504899964" />
                    <add>
                      <sub>
                        <adf />
                        <segment_id />
                      </sub>
                      <div>
                        <mul>
                          <segment_id />
                          <adf />
                        </mul>
                        <mul>
                          <sin>
                            <time />
                          </sin>
                          <add>
                            <segment_id />
                            <adf />
                          </add>
                        </mul>
                      </div>
                    </add>
                  </div>
                  <mul>
                    <sub>
                      <sin>
                        <segment_id />
                      </sin>
                      <add>
                        <cos>
                          <div>
                            <const value="0.891049841827839" />
                            <segment_id />
                          </div>
                        </cos>
                        <div>
                          <const value="0.891049841827839" />
                          <segment_id />
                        </div>
                      </add>
                    </sub>
                    <mul>
                      <sin>
                        <time />
                      </sin>
                      <mul>
                        <const value="1.171047247837559" />
                        <adf />
                      </mul>
                    </mul>
                  </mul>
                </mul>
              </add>
            </add>
          </mul>
        </sub>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="1" fitness="89.0904863801242" generation="26" index="158" scene="corridor" terrain="rough" map_seed="2365164206225288613" trial_seeds="1472276669715512166">
    <genome version="2">
      <lrf orientation="140" range="2" threshold="254" />
      <horizontal>
        <sub>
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
              <sub>
                <cos>
                  <const value="0.2468232346318595" />
                </cos>
                <const value="0.131090261166235" />
              </sub>
            </cos>
          </mul>
          <mul>
            <lrf />
            <mul>
              <lrf />
              <div>
                <mul>
                  <lrf />
                  <add>
                    <cos>
                      <pi />
                    </cos>
                    <div>
                      <sin>
                        <sub>
                          <sin>
                            <add>
                              <const value="1.590987163734153" />
                              <sub>
                                <add>
                                  <time />
                                  <segment_id />
                                </add>
                                <mul>
                                  <segment_id />
                                  <time />
                                </mul>
                              </sub>
                            </add>
                          </sin>
                          <sin>
                            <mul>
                              <cos>
                                <sub>
                                  <segment_id />
                                  <add>
                                    <add>
                                      <time />
                                      <segment_id />
                                    </add>
                                    <segment_id />
                                  </add>
                                </sub>
                              </cos>
                              <cos>
                                <cos>
                                  <pi />
                                </cos>
                              </cos>
                            </mul>
                          </sin>
                        </sub>
                      </sin>
                      <sin>
                        <mul>
                          <sin>
                            <pi />
                          </sin>
                          <pi />
                        </mul>
                      </sin>
                    </div>
                  </add>
                </mul>
                <sub>
                  <sin>
                    <mul>
                      <pi />
                      <sub>
                        <div>
                          <pi />
                          <time />
                        </div>
                        <add>
                          <segment_id />
                          <add>
                            <time />
                            <segment_id />
                          </add>
                        </add>
                      </sub>
                    </mul>
                  </sin>
                  <sin>
                    <add>
                      <sin>
                        <cos>
                          <sub>
                            <segment_id />
                            <time />
                          </sub>
                        </cos>
                      </sin>
                      <lrf />
                    </add>
                  </sin>
                </sub>
              </div>
            </mul>
          </mul>
        </sub>
      </horizontal>
      <vertical>
        <sub>
          <div>
            <div>
              <time />
              <const value="1.0215462407416234" />
            </div>
            <sub>
              <add>
                <mul>
                  <div>
                    <const value="0.8347427652319301" />
                    <adf />
                  </div>
                  <segment_id />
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
          <mul>
            <lrf />
            <add>
              <add>
                <add>
                  <segment_id />
                  <sin>
                    <time />
                  </sin>
                </add>
                <segment_id />
              </add>
              <add>
                <div>
                  <cos>
                    <add>
                      <mul>
                        <time />
                        <const value="1.1635291686040452" />
                      </mul>
                      <sin>
                        <pi />
                      </sin>
                    </add>
                  </cos>
                  <div>
                    <sub>
                      <sub>
                        <add>
                          <segment_id />
                          <time />
                        </add>
                        <add>
                          <segment_id />
                          <time />
                        </add>
                      </sub>
                      <add>
                        <add>
                          <lrf />
                          <const value="1.9547876114833889" />
                        </add>
                        <mul>
                          <lrf />
                          <adf />
                        </mul>
                      </add>
                    </sub>
                    <mul>
                      <time />
                      <adf />
                    </mul>
                  </div>
                </div>
                <mul>
                  <div>
                    <const value="0.8003095504899964" />
                    <add>
                      <sub>
                        <adf />
                        <segment_id />
                      </sub>
                      <div>
                        <mul>
                          <segment_id />
                          <adf />
                        </mul>
                        <mul>
                          <sin>
                            <time />
                          </sin>
                          <add>
                            <segment_id />
                            <adf />
                          </add>
                        </mul>
                      </div>
                    </add>
                  </div>
                  <mul>
                    <sub>
                      <sin>
                        <segment_id />
                      </sin>
                      <add>
                        <sin>
                          <div>
                            <sub>
                              <pi />
                              <segment_id />
                            </sub>
                            <cos>
                              <adf />
                            </cos>
                          </div>
                        </sin>
                        <div>
                          <const value="0.891049841827839" />
                          <segment_id />
                        </div>
                      </add>
                    </sub>
                    <mul>
                      <sin>
                        <time />
                      </sin>
                      <mul>
                        <const value="1.171047247837559" />
                        <adf />
                      </mul>
                    </mul>
                  </mul>
                </mul>
              </add>
            </add>
          </mul>
        </sub>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="2" fitness="85.96973107466248" generation="36" index="104" scene="corridor" terrain="rough" map_seed="5151030214231953601" trial_seeds="16933466161927095091">
    <genome version="2">
      <lrf orientation="140" range="41" threshold="254" />
      <horizontal>
        <sub>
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
              <sub>
                <cos>
                  <const value="0.2468232346318595" />
                </cos>
                <const value="0.131090261166235" />
              </sub>
            </cos>
          </mul>
          <mul>
            <lrf />
            <mul>
              <lrf />
              <div>
                <mul>
                  <lrf />
                  <add>
                    <cos>
                      <pi />
                    </cos>
                    <div>
                      <sin>
                        <sub>
                          <sin>
                            <add>
                              <const value="1.590987163734153" />
                              <sub>
                                <sub>
                                  <pi />
                                  <lrf />
                                </sub>
                                <sin>
                                  <add>
                                    <time />
                                    <sub>
                                      <mul>
                                        <segment_id />
                                        <lrf />
                                      </mul>
                                      <div>
                                        <pi />
                                        <pi />
                                      </div>
                                    </sub>
                                  </add>
                                </sin>
                              </sub>
                            </add>
                          </sin>
                          <sin>
                            <mul>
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
                          </sin>
                        </sub>
                      </sin>
                      <sin>
                        <sub>
                          <segment_id />
                          <time />
                        </sub>
                      </sin>
                    </div>
                  </add>
                </mul>
                <sub>
                  <sin>
                    <mul>
                      <pi />
                      <sub>
                        <div>
                          <pi />
                          <time />
                        </div>
                        <add>
                          <segment_id />
                          <add>
                            <time />
                            <segment_id />
                          </add>
                        </add>
                      </sub>
                    </mul>
                  </sin>
                  <sin>
                    <add>
                      <sin>
                        <cos>
                          <sub>
                            <segment_id />
                            <time />
                          </sub>
                        </cos>
                      </sin>
                      <lrf />
                    </add>
                  </sin>
                </sub>
              </div>
            </mul>
          </mul>
        </sub>
      </horizontal>
      <vertical>
        <sub>
          <div>
            <div>
              <time />
              <const value="1.0215462407416234" />
            </div>
            <sub>
              <add>
                <mul>
                  <div>
                    <const value="0.8347427652319301" />
                    <adf />
                  </div>
                  <segment_id />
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
              <add>
                <sin>
                  <time />
                </sin>
                <sin>
                  <const value="1.5887967838584889" />
                </sin>
              </add>
            </sub>
          </div>
          <mul>
            <lrf />
            <add>
              <add>
                <add>
                  <segment_id />
                  <add>
                    <segment_id />
                    <time />
                  </add>
                </add>
                <segment_id />
              </add>
              <add>
                <div>
                  <cos>
                    <add>
                      <mul>
                        <time />
                        <const value="1.1635291686040452" />
                      </mul>
                      <sin>
                        <pi />
                      </sin>
                    </add>
                  </cos>
                  <div>
                    <sin>
                      <mul>
                        <pi />
                        <lrf />
                      </mul>
                    </sin>
                    <mul>
                      <time />
                      <adf />
                    </mul>
                  </div>
                </div>
                <mul>
                  <div>
                    <const value="0.8003095504899964" />
                    <add>
                      <sub>
                        <adf />
                        <segment_id />
                      </sub>
                      <div>
                        <mul>
                          <segment_id />
                          <adf />
                        </mul>
                        <mul>
                          <sin>
                            <time />
                          </sin>
                          <add>
                            <segment_id />
                            <adf />
                          </add>
                        </mul>
                      </div>
                    </add>
                  </div>
                  <cos>
                    <const value="1.9043220189197292" />
                  </cos>
                </mul>
              </add>
            </add>
          </mul>
        </sub>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="3" fitness="84.82008756833379" generation="36" index="75" scene="corridor" terrain="rough" map_seed="5151030214231953601" trial_seeds="16933466161927095091">
    <genome version="2">
      <lrf orientation="140" range="41" threshold="254" />
      <horizontal>
        <sub>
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
              <sub>
                <cos>
                  <const value="0.2468232346318595" />
                </cos>
                <const value="0.131090261166235" />
              </sub>
            </cos>
          </mul>
          <mul>
            <lrf />
            <sub>
              <time />
              <add>
                <sin>
                  <div>
                    <pi />
                    <div>
                      <div>
                        <lrf />
                        <time />
                      </div>
                      <mul>
                        <lrf />
                        <sin>
                          <div>
                            <mul>
                              <add>
                                <sin>
                                  <mul>
                                    <pi />
                                    <pi />
                                  </mul>
                                </sin>
                                <sin>
                                  <div>
                                    <sin>
                                      <add>
                                        <div>
                                          <sin>
                                            <mul>
                                              <const value="1.0293361171239666" />
                                              <sub>
                                                <sub>
                                                  <lrf />
                                                  <time />
                                                </sub>
                                                <mul>
                                                  <pi />
                                                  <pi />
                                                </mul>
                                              </sub>
                                            </mul>
                                          </sin>
                                          <sin>
                                            <div>
                                              <sin>
                                                <segment_id />
                                              </sin>
                                              <lrf />
                                            </div>
                                          </sin>
                                        </div>
                                        <segment_id />
                                      </add>
                                    </sin>
                                    <sin>
                                      <div>
                                        <sin>
                                          <segment_id />
                                        </sin>
                                        <lrf />
                                      </div>
                                    </sin>
                                  </div>
                                </sin>
                              </add>
                              <mul>
                                <sin>
                                  <add>
                                    <const value="1.590987163734153" />
                                    <sub>
                                      <add>
                                        <time />
                                        <segment_id />
                                      </add>
                                      <mul>
                                        <segment_id />
                                        <time />
                                      </mul>
                                    </sub>
                                  </add>
                                </sin>
                                <sub>
                                  <div>
                                    <pi />
                                    <time />
                                  </div>
                                  <add>
                                    <segment_id />
                                    <mul>
                                      <add>
                                        <mul>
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
                                          <cos>
                                            <sub>
                                              <cos>
                                                <const value="0.2468232346318595" />
                                              </cos>
                                              <const value="0.131090261166235" />
                                            </sub>
                                          </cos>
                                        </mul>
                                        <sin>
                                          <div>
                                            <sin>
                                              <mul>
                                                <const value="1.0293361171239666" />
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
                                              </mul>
                                            </sin>
                                            <sub>
                                              <time />
                                              <segment_id />
                                            </sub>
                                          </div>
                                        </sin>
                                      </add>
                                      <sub>
                                        <time />
                                        <lrf />
                                      </sub>
                                    </mul>
                                  </add>
                                </sub>
                              </mul>
                            </mul>
                            <div>
                              <sub>
                                <pi />
                                <const value="1.8750782264490766" />
                              </sub>
                              <mul>
                                <pi />
                                <const value="0.4017234998261827" />
                              </mul>
                            </div>
                          </div>
                        </sin>
                      </mul>
                    </div>
                  </div>
                </sin>
                <sin>
                  <add>
                    <sin>
                      <add>
                        <time />
                        <sub>
                          <mul>
                            <segment_id />
                            <lrf />
                          </mul>
                          <div>
                            <pi />
                            <pi />
                          </div>
                        </sub>
                      </add>
                    </sin>
                    <segment_id />
                  </add>
                </sin>
              </add>
            </sub>
          </mul>
        </sub>
      </horizontal>
      <vertical>
        <sub>
          <div>
            <div>
              <time />
              <const value="1.0215462407416234" />
            </div>
            <sub>
              <add>
                <mul>
                  <div>
                    <const value="0.8347427652319301" />
                    <adf />
                  </div>
                  <segment_id />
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
          <mul>
            <lrf />
            <add>
              <add>
                <add>
                  <segment_id />
                  <sin>
                    <time />
                  </sin>
                </add>
                <segment_id />
              </add>
              <add>
                <div>
                  <cos>
                    <add>
                      <mul>
                        <time />
                        <const value="1.1635291686040452" />
                      </mul>
                      <sin>
                        <mul>
                          <sin>
                            <time />
                          </sin>
                          <mul>
                            <sub>
                              <time />
                              <adf />
                            </sub>
                            <const value="0.46991416316986134" />
                          </mul>
                        </mul>
                      </sin>
                    </add>
                  </cos>
                  <div>
                    <sin>
                      <sin>
                        <time />
                      </sin>
                    </sin>
                    <mul>
                      <time />
                      <adf />
                    </mul>
                  </div>
                </div>
                <mul>
                  <div>
                    <const value="0.891049841827839" />
                    <segment_id />
                  </div>
                  <mul>
                    <sub>
                      <sin>
                        <segment_id />
                      </sin>
                      <add>
                        <cos>
                          <div>
                            <const value="0.891049841827839" />
                            <segment_id />
                          </div>
                        </cos>
                        <div>
                          <const value="0.891049841827839" />
                          <segment_id />
                        </div>
                      </add>
                    </sub>
                    <mul>
                      <sin>
                        <time />
                      </sin>
                      <mul>
                        <const value="1.171047247837559" />
                        <adf />
                      </mul>
                    </mul>
                  </mul>
                </mul>
              </add>
            </add>
          </mul>
        </sub>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="4" fitness="84.64294779074686" generation="30" index="124" scene="corridor" terrain="rough" map_seed="8454069536796583026" trial_seeds="10906760108489267270">
    <genome version="2">
      <lrf orientation="140" range="41" threshold="245" />
      <horizontal>
        <sub>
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
              <sub>
                <cos>
                  <const value="0.2468232346318595" />
                </cos>
                <const value="0.131090261166235" />
              </sub>
            </cos>
          </mul>
          <mul>
            <lrf />
            <mul>
              <lrf />
              <div>
                <mul>
                  <lrf />
                  <add>
                    <cos>
                      <pi />
                    </cos>
                    <div>
                      <sin>
                        <sub>
                          <sin>
                            <add>
                              <const value="1.590987163734153" />
                              <sub>
                                <sub>
                                  <pi />
                                  <lrf />
                                </sub>
                                <mul>
                                  <segment_id />
                                  <time />
                                </mul>
                              </sub>
                            </add>
                          </sin>
                          <sin>
                            <mul>
                              <cos>
                                <add>
                                  <segment_id />
                                  <add>
                                    <time />
                                    <segment_id />
                                  </add>
                                </add>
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
                          </sin>
                        </sub>
                      </sin>
                      <sin>
                        <sub>
                          <segment_id />
                          <time />
                        </sub>
                      </sin>
                    </div>
                  </add>
                </mul>
                <sub>
                  <sin>
                    <mul>
                      <pi />
                      <sub>
                        <div>
                          <pi />
                          <time />
                        </div>
                        <add>
                          <segment_id />
                          <add>
                            <time />
                            <segment_id />
                          </add>
                        </add>
                      </sub>
                    </mul>
                  </sin>
                  <sin>
                    <add>
                      <sin>
                        <cos>
                          <sub>
                            <segment_id />
                            <time />
                          </sub>
                        </cos>
                      </sin>
                      <lrf />
                    </add>
                  </sin>
                </sub>
              </div>
            </mul>
          </mul>
        </sub>
      </horizontal>
      <vertical>
        <sub>
          <div>
            <div>
              <time />
              <const value="1.0215462407416234" />
            </div>
            <sub>
              <add>
                <mul>
                  <div>
                    <const value="0.8347427652319301" />
                    <adf />
                  </div>
                  <segment_id />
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
          <mul>
            <lrf />
            <add>
              <add>
                <add>
                  <segment_id />
                  <add>
                    <segment_id />
                    <time />
                  </add>
                </add>
                <segment_id />
              </add>
              <add>
                <div>
                  <cos>
                    <add>
                      <mul>
                        <time />
                        <const value="1.1635291686040452" />
                      </mul>
                      <sin>
                        <pi />
                      </sin>
                    </add>
                  </cos>
                  <div>
                    <sin>
                      <mul>
                        <pi />
                        <lrf />
                      </mul>
                    </sin>
                    <mul>
                      <time />
                      <adf />
                    </mul>
                  </div>
                </div>
                <mul>
                  <div>
                    <const value="0.8003095504899964" />
                    <add>
                      <sub>
                        <adf />
                        <segment_id />
                      </sub>
                      <div>
                        <mul>
                          <segment_id />
                          <adf />
                        </mul>
                        <mul>
                          <sin>
                            <time />
                          </sin>
                          <add>
                            <segment_id />
                            <adf />
                          </add>
                        </mul>
                      </div>
                    </add>
                  </div>
                  <cos>
                    <const value="1.9043220189197292" />
                  </cos>
                </mul>
              </add>
            </add>
          </mul>
        </sub>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="5" fitness="84.362110304436" generation="32" index="51" scene="corridor" terrain="rough" map_seed="6566636293214130809" trial_seeds="12566444972022712674">
    <genome version="2">
      <lrf orientation="109" range="2" threshold="245" />
      <horizontal>
        <sub>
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
              <sub>
                <cos>
                  <const value="0.2468232346318595" />
                </cos>
                <const value="0.131090261166235" />
              </sub>
            </cos>
          </mul>
          <mul>
            <lrf />
            <div>
              <sin>
                <segment_id />
              </sin>
              <sub>
                <add>
                  <cos>
                    <pi />
                  </cos>
                  <sub>
                    <time />
                    <segment_id />
                  </sub>
                </add>
                <sin>
                  <add>
                    <sin>
                      <segment_id />
                    </sin>
                    <lrf />
                  </add>
                </sin>
              </sub>
            </div>
          </mul>
        </sub>
      </horizontal>
      <vertical>
        <add>
          <div>
            <add>
              <sin>
                <time />
              </sin>
              <mul>
                <time />
                <pi />
              </mul>
            </add>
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
                <mul>
                  <lrf />
                  <adf />
                </mul>
              </sub>
            </sub>
          </div>
          <mul>
            <lrf />
            <mul>
              <adf />
              <sub>
                <mul>
                  <cos>
                    <add>
                      <sin>
                        <time />
                      </sin>
                      <sin>
                        <const value="1.5887967838584889" />
                      </sin>
                    </add>
                  </cos>
                  <div>
                    <sin>
                      <mul>
                        <segment_id />
                        <add>
                          <sin>
                            <div>
                              <add>
                                <sub>
                                  <adf />
                                  <segment_id />
                                </sub>
                                <div>
                                  <mul>
                                    <segment_id />
                                    <adf />
                                  </mul>
                                  <mul>
                                    <sin>
                                      <time />
                                    </sin>
                                    <add>
                                      <segment_id />
                                      <adf />
                                    </add>
                                  </mul>
                                </div>
                              </add>
                              <cos>
                                <adf />
                              </cos>
                            </div>
                          </sin>
                          <add>
                            <cos>
                              <div>
                                <add>
                                  <cos>
                                    <adf />
                                  </cos>
                                  <sin>
                                    <time />
                                  </sin>
                                </add>
                                <segment_id />
                              </div>
                            </cos>
                            <div>
                              <const value="0.891049841827839" />
                              <segment_id />
                            </div>
                          </add>
                        </add>
                      </mul>
                    </sin>
                    <div>
                      <time />
                      <const value="1.0215462407416234" />
                    </div>
                  </div>
                </mul>
                <mul>
                  <sub>
                    <sub>
                      <add>
                        <segment_id />
                        <time />
                      </add>
                      <add>
                        <segment_id />
                        <time />
                      </add>
                    </sub>
                    <add>
                      <add>
                        <lrf />
                        <const value="1.9547876114833889" />
                      </add>
                      <mul>
                        <lrf />
                        <adf />
                      </mul>
                    </add>
                  </sub>
                  <mul>
                    <mul>
                      <sin>
                        <time />
                      </sin>
                      <cos>
                        <segment_id />
                      </cos>
                    </mul>
                    <sub>
                      <sin>
                        <segment_id />
                      </sin>
                      <add>
                        <cos>
                          <mul>
                            <div>
                              <add>
                                <cos>
                                  <adf />
                                </cos>
                                <sin>
                                  <time />
                                </sin>
                              </add>
                              <lrf />
                            </div>
                            <sin>
                              <pi />
                            </sin>
                          </mul>
                        </cos>
                        <pi />
                      </add>
                    </sub>
                  </mul>
                </mul>
              </sub>
            </mul>
          </mul>
        </add>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="6" fitness="83.81112638638493" generation="16" index="3" scene="corridor" terrain="rough" map_seed="2330323766794554089" trial_seeds="7474712190666338486">
    <genome version="2">
      <lrf orientation="109" range="2" threshold="254" />
      <horizontal>
        <sub>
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
              <sub>
                <cos>
                  <const value="0.2468232346318595" />
                </cos>
                <const value="0.131090261166235" />
              </sub>
            </cos>
          </mul>
          <mul>
            <lrf />
            <div>
              <mul>
                <lrf />
                <add>
                  <cos>
                    <pi />
                  </cos>
                  <div>
                    <sin>
                      <add>
                        <time />
                        <sub>
                          <mul>
                            <segment_id />
                            <lrf />
                          </mul>
                          <div>
                            <pi />
                            <pi />
                          </div>
                        </sub>
                      </add>
                    </sin>
                    <sin>
                      <mul>
                        <sin>
                          <pi />
                        </sin>
                        <pi />
                      </mul>
                    </sin>
                  </div>
                </add>
              </mul>
              <sub>
                <sin>
                  <mul>
                    <pi />
                    <sub>
                      <div>
                        <pi />
                        <time />
                      </div>
                      <add>
                        <segment_id />
                        <mul>
                          <add>
                            <sin>
                              <mul>
                                <sin>
                                  <segment_id />
                                </sin>
                                <pi />
                              </mul>
                            </sin>
                            <sin>
                              <div>
                                <sin>
                                  <mul>
                                    <const value="1.0293361171239666" />
                                    <sub>
                                      <sub>
                                        <lrf />
                                        <time />
                                      </sub>
                                      <mul>
                                        <pi />
                                        <pi />
                                      </mul>
                                    </sub>
                                  </mul>
                                </sin>
                                <sin>
                                  <div>
                                    <sin>
                                      <segment_id />
                                    </sin>
                                    <lrf />
                                  </div>
                                </sin>
                              </div>
                            </sin>
                          </add>
                          <sub>
                            <time />
                            <lrf />
                          </sub>
                        </mul>
                      </add>
                    </sub>
                  </mul>
                </sin>
                <sin>
                  <add>
                    <sin>
                      <segment_id />
                    </sin>
                    <lrf />
                  </add>
                </sin>
              </sub>
            </div>
          </mul>
        </sub>
      </horizontal>
      <vertical>
        <add>
          <div>
            <add>
              <sin>
                <div>
                  <sub>
                    <pi />
                    <segment_id />
                  </sub>
                  <cos>
                    <adf />
                  </cos>
                </div>
              </sin>
              <mul>
                <time />
                <pi />
              </mul>
            </add>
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
                <mul>
                  <lrf />
                  <adf />
                </mul>
              </sub>
            </sub>
          </div>
          <mul>
            <lrf />
            <mul>
              <adf />
              <sub>
                <mul>
                  <cos>
                    <add>
                      <div>
                        <lrf />
                        <const value="0.15577273525367352" />
                      </div>
                      <sin>
                        <const value="1.5887967838584889" />
                      </sin>
                    </add>
                  </cos>
                  <div>
                    <sin>
                      <mul>
                        <segment_id />
                        <add>
                          <sin>
                            <div>
                              <sub>
                                <pi />
                                <segment_id />
                              </sub>
                              <cos>
                                <adf />
                              </cos>
                            </div>
                          </sin>
                          <add>
                            <cos>
                              <div>
                                <const value="0.891049841827839" />
                                <segment_id />
                              </div>
                            </cos>
                            <div>
                              <const value="0.891049841827839" />
                              <segment_id />
                            </div>
                          </add>
                        </add>
                      </mul>
                    </sin>
                    <mul>
                      <lrf />
                      <const value="0.6341836375734995" />
                    </mul>
                  </div>
                </mul>
                <mul>
                  <sub>
                    <sub>
                      <add>
                        <segment_id />
                        <time />
                      </add>
                      <add>
                        <segment_id />
                        <time />
                      </add>
                    </sub>
                    <add>
                      <add>
                        <lrf />
                        <const value="1.9547876114833889" />
                      </add>
                      <mul>
                        <lrf />
                        <adf />
                      </mul>
                    </add>
                  </sub>
                  <mul>
                    <mul>
                      <sin>
                        <time />
                      </sin>
                      <cos>
                        <segment_id />
                      </cos>
                    </mul>
                    <sub>
                      <sin>
                        <segment_id />
                      </sin>
                      <add>
                        <segment_id />
                        <pi />
                      </add>
                    </sub>
                  </mul>
                </mul>
              </sub>
            </mul>
          </mul>
        </add>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="7" fitness="83.48638611943437" generation="17" index="50" scene="corridor" terrain="rough" map_seed="7555037654065652420" trial_seeds="1868313212895234334">
    <genome version="2">
      <lrf orientation="109" range="141" threshold="254" />
      <horizontal>
        <sub>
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
              <sub>
                <cos>
                  <const value="0.2468232346318595" />
                </cos>
                <const value="0.131090261166235" />
              </sub>
            </cos>
          </mul>
          <mul>
            <lrf />
            <div>
              <mul>
                <lrf />
                <add>
                  <cos>
                    <pi />
                  </cos>
                  <div>
                    <sin>
                      <add>
                        <time />
                        <sub>
                          <mul>
                            <segment_id />
                            <lrf />
                          </mul>
                          <div>
                            <pi />
                            <pi />
                          </div>
                        </sub>
                      </add>
                    </sin>
                    <sin>
                      <mul>
                        <sin>
                          <pi />
                        </sin>
                        <pi />
                      </mul>
                    </sin>
                  </div>
                </add>
              </mul>
              <sub>
                <sin>
                  <mul>
                    <pi />
                    <add>
                      <sin>
                        <segment_id />
                      </sin>
                      <lrf />
                    </add>
                  </mul>
                </sin>
                <mul>
                  <lrf />
                  <pi />
                </mul>
              </sub>
            </div>
          </mul>
        </sub>
      </horizontal>
      <vertical>
        <add>
          <div>
            <add>
              <sin>
                <div>
                  <sub>
                    <pi />
                    <segment_id />
                  </sub>
                  <cos>
                    <adf />
                  </cos>
                </div>
              </sin>
              <mul>
                <time />
                <pi />
              </mul>
            </add>
            <sub>
              <add>
                <mul>
                  <div>
                    <const value="0.8347427652319301" />
                    <adf />
                  </div>
                  <div>
                    <cos>
                      <const value="1.9043220189197292" />
                    </cos>
                    <sub>
                      <pi />
                      <const value="0.8003095504899964" />
                    </sub>
                  </div>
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
                  <segment_id />
                  <adf />
                </add>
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
          <mul>
            <lrf />
            <mul>
              <adf />
              <sub>
                <mul>
                  <cos>
                    <add>
                      <pi />
                      <sin>
                        <add>
                          <cos>
                            <sin>
                              <time />
                            </sin>
                          </cos>
                          <div>
                            <const value="0.891049841827839" />
                            <segment_id />
                          </div>
                        </add>
                      </sin>
                    </add>
                  </cos>
                  <div>
                    <sin>
                      <mul>
                        <sub>
                          <add>
                            <cos>
                              <adf />
                            </cos>
                            <sin>
                              <time />
                            </sin>
                          </add>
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
                        <adf />
                      </mul>
                    </sin>
                    <mul>
                      <lrf />
                      <const value="0.6341836375734995" />
                    </mul>
                  </div>
                </mul>
                <add>
                  <sin>
                    <segment_id />
                  </sin>
                  <div>
                    <segment_id />
                    <time />
                  </div>
                </add>
              </sub>
            </mul>
          </mul>
        </add>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="8" fitness="83.48638611943437" generation="17" index="120" scene="corridor" terrain="rough" map_seed="7555037654065652420" trial_seeds="1868313212895234334">
    <genome version="2">
      <lrf orientation="109" range="141" threshold="254" />
      <horizontal>
        <sub>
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
              <sub>
                <cos>
                  <const value="0.2468232346318595" />
                </cos>
                <const value="0.131090261166235" />
              </sub>
            </cos>
          </mul>
          <mul>
            <lrf />
            <div>
              <mul>
                <lrf />
                <add>
                  <cos>
                    <pi />
                  </cos>
                  <div>
                    <sin>
                      <add>
                        <time />
                        <sub>
                          <mul>
                            <segment_id />
                            <lrf />
                          </mul>
                          <div>
                            <pi />
                            <pi />
                          </div>
                        </sub>
                      </add>
                    </sin>
                    <sin>
                      <mul>
                        <sin>
                          <pi />
                        </sin>
                        <pi />
                      </mul>
                    </sin>
                  </div>
                </add>
              </mul>
              <sub>
                <sin>
                  <mul>
                    <pi />
                    <add>
                      <sin>
                        <segment_id />
                      </sin>
                      <lrf />
                    </add>
                  </mul>
                </sin>
                <mul>
                  <lrf />
                  <pi />
                </mul>
              </sub>
            </div>
          </mul>
        </sub>
      </horizontal>
      <vertical>
        <add>
          <div>
            <add>
              <sin>
                <div>
                  <sub>
                    <pi />
                    <segment_id />
                  </sub>
                  <cos>
                    <adf />
                  </cos>
                </div>
              </sin>
              <mul>
                <time />
                <pi />
              </mul>
            </add>
            <sub>
              <add>
                <mul>
                  <div>
                    <const value="0.8347427652319301" />
                    <adf />
                  </div>
                  <div>
                    <cos>
                      <const value="1.9043220189197292" />
                    </cos>
                    <sub>
                      <pi />
                      <const value="0.8003095504899964" />
                    </sub>
                  </div>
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
                  <segment_id />
                  <adf />
                </add>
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
          <mul>
            <lrf />
            <mul>
              <adf />
              <sub>
                <mul>
                  <cos>
                    <add>
                      <pi />
                      <sin>
                        <add>
                          <cos>
                            <div>
                              <const value="0.891049841827839" />
                              <segment_id />
                            </div>
                          </cos>
                          <div>
                            <const value="0.891049841827839" />
                            <segment_id />
                          </div>
                        </add>
                      </sin>
                    </add>
                  </cos>
                  <div>
                    <sin>
                      <mul>
                        <sub>
                          <add>
                            <cos>
                              <adf />
                            </cos>
                            <sin>
                              <time />
                            </sin>
                          </add>
                          <div>
                            <mul>
                              <adf />
                              <sub>
                                <mul>
                                  <cos>
                                    <add>
                                      <div>
                                        <lrf />
                                        <const value="0.15577273525367352" />
                                      </div>
                                      <sin>
                                        <const value="1.5887967838584889" />
                                      </sin>
                                    </add>
                                  </cos>
                                  <div>
                                    <sin>
                                      <mul>
                                        <segment_id />
                                        <adf />
                                      </mul>
                                    </sin>
                                    <mul>
                                      <lrf />
                                      <const value="0.6341836375734995" />
                                    </mul>
                                  </div>
                                </mul>
                                <mul>
                                  <sub>
                                    <sub>
                                      <add>
                                        <segment_id />
                                        <time />
                                      </add>
                                      <add>
                                        <segment_id />
                                        <time />
                                      </add>
                                    </sub>
                                    <add>
                                      <add>
                                        <lrf />
                                        <const value="1.9547876114833889" />
                                      </add>
                                      <mul>
                                        <lrf />
                                        <adf />
                                      </mul>
                                    </add>
                                  </sub>
                                  <mul>
                                    <mul>
                                      <sin>
                                        <time />
                                      </sin>
                                      <sin>
                                        <div>
                                          <div>
                                            <time />
                                            <const value="1.0215462407416234" />
                                          </div>
                                          <cos>
                                            <adf />
                                          </cos>
                                        </div>
                                      </sin>
                                    </mul>
                                    <sub>
                                      <sin>
                                        <segment_id />
                                      </sin>
                                      <add>
                                        <segment_id />
                                        <pi />
                                      </add>
                                    </sub>
                                  </mul>
                                </mul>
                              </sub>
                            </mul>
                            <sub>
                              <pi />
                              <const value="0.8003095504899964" />
                            </sub>
                          </div>
                        </sub>
                        <adf />
                      </mul>
                    </sin>
                    <mul>
                      <lrf />
                      <const value="0.6341836375734995" />
                    </mul>
                  </div>
                </mul>
                <add>
                  <sin>
                    <segment_id />
                  </sin>
                  <div>
                    <segment_id />
                    <time />
                  </div>
                </add>
              </sub>
            </mul>
          </mul>
        </add>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="9" fitness="83.3662583130262" generation="21" index="43" scene="corridor" terrain="rough" map_seed="7016423958525426322" trial_seeds="15862406905208821860">
    <genome version="2">
      <lrf orientation="140" range="2" threshold="254" />
      <horizontal>
        <sub>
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
              <sub>
                <cos>
                  <const value="0.2468232346318595" />
                </cos>
                <const value="0.131090261166235" />
              </sub>
            </cos>
          </mul>
          <mul>
            <lrf />
            <sub>
              <time />
              <add>
                <sin>
                  <div>
                    <pi />
                    <div>
                      <div>
                        <lrf />
                        <time />
                      </div>
                      <mul>
                        <lrf />
                        <sin>
                          <div>
                            <mul>
                              <add>
                                <sin>
                                  <mul>
                                    <pi />
                                    <pi />
                                  </mul>
                                </sin>
                                <sin>
                                  <div>
                                    <sin>
                                      <mul>
                                        <const value="1.0293361171239666" />
                                        <sub>
                                          <sub>
                                            <lrf />
                                            <time />
                                          </sub>
                                          <mul>
                                            <pi />
                                            <pi />
                                          </mul>
                                        </sub>
                                      </mul>
                                    </sin>
                                    <sin>
                                      <div>
                                        <sin>
                                          <segment_id />
                                        </sin>
                                        <lrf />
                                      </div>
                                    </sin>
                                  </div>
                                </sin>
                              </add>
                              <sub>
                                <time />
                                <lrf />
                              </sub>
                            </mul>
                            <div>
                              <sub>
                                <pi />
                                <const value="1.8750782264490766" />
                              </sub>
                              <mul>
                                <pi />
                                <const value="0.4017234998261827" />
                              </mul>
                            </div>
                          </div>
                        </sin>
                      </mul>
                    </div>
                  </div>
                </sin>
                <sin>
                  <add>
                    <sin>
                      <pi />
                    </sin>
                    <segment_id />
                  </add>
                </sin>
              </add>
            </sub>
          </mul>
        </sub>
      </horizontal>
      <vertical>
        <sub>
          <div>
            <div>
              <time />
              <const value="1.0215462407416234" />
            </div>
            <sub>
              <add>
                <mul>
                  <div>
                    <const value="0.8347427652319301" />
                    <adf />
                  </div>
                  <segment_id />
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
          <mul>
            <lrf />
            <add>
              <add>
                <add>
                  <segment_id />
                  <sin>
                    <time />
                  </sin>
                </add>
                <segment_id />
              </add>
              <lrf />
            </add>
          </mul>
        </sub>
      </vertical>
    </genome>
  </entry>
</hall_of_fame>
