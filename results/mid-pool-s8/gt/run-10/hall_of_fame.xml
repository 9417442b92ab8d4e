<?xml version="1.0" encoding="UTF-8"?>
<hall_of_fame version="1" size="10" aggregate="mean">
  <entry stage="2" rank="0" fitness="94.21337505774731" generation="13" index="17" scene="corridor" terrain="rough" map_seed="6199709593865689028" trial_seeds="5080417004718188159">
    <genome version="2">
      <lrf orientation="238" range="42" threshold="92" />
      <horizontal>
        <add>
          <div>
            <div>
              <sin>
                <time />
              </sin>
              <div>
                <sin>
                  <segment_id />
                </sin>
                <cos>
                  <pi />
                </cos>
              </div>
            </div>
            <sub>
              <sin>
                <div>
                  <sin>
                    <sin>
                      <segment_id />
                    </sin>
                  </sin>
                  <cos>
                    <lrf />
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
          <mul>
            <lrf />
            <div>
              <time />
              <sub>
                <cos>
                  <segment_id />
                </cos>
                <div>
                  <cos>
                    <add>
                      <const value="1.598750241797609" />
                      <sin>
                        <segment_id />
                      </sin>
                    </add>
                  </cos>
                  <sub>
                    <cos>
                      <const value="0.5224704674900269" />
                    </cos>
                    <cos>
                      <const value="0.5224704674900269" />
                    </cos>
                  </sub>
                </div>
              </sub>
            </div>
          </mul>
        </add>
      </horizontal>
      <vertical>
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
                        <segment_id />
                      </add>
                      <cos>
                        <const value="0.9026762387436846" />
                      </cos>
                    </add>
                    <cos>
                      <cos>
                        <sub>
                          <sub>
                            <sub>
                              <adf />
                              <const value="0.5973246363341913" />
                            </sub>
                            <sin>
                              <adf />
                            </sin>
                          </sub>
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
            <sub>
              <sin>
                <lrf />
              </sin>
              <sin>
                <mul>
                  <div>
                    <mul>
                      <lrf />
                      <pi />
                    </mul>
                    <sin>
                      <time />
                    </sin>
                  </div>
                  <sin>
                    <sin>
                      <div>
                        <sub>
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
                              <div>
                                <adf />
                                <sin>
                                  <div>
                                    <div>
                                      <sub>
                                        <lrf />
                                        <const value="1.0833753242094744" />
                                      </sub>
                                      <sin>
                                        <adf />
                                      </sin>
                                    </div>
                                    <sin>
                                      <sin>
                                        <add>
                                          <sub>
                                            <div>
                                              <pi />
                                              <const value="1.056823754573248" />
                                            </div>
                                            <sin>
                                              <adf />
                                            </sin>
                                          </sub>
                                          <sin>
                                            <sin>
                                              <add>
                                                <sub>
                                                  <mul>
                                                    <pi />
                                                    <segment_id />
                                                  </mul>
                                                  <sin>
                                                    <segment_id />
                                                  </sin>
                                                </sub>
                                                <sin>
                                                  <cos>
                                                    <const value="0.9884847932723024" />
                                                  </cos>
                                                </sin>
                                              </add>
                                            </sin>
                                          </sin>
                                        </add>
                                      </sin>
                                    </sin>
                                  </div>
                                </sin>
                              </div>
                            </mul>
                          </add>
                          <sin>
                            <lrf />
                          </sin>
                        </sub>
                        <sin>
                          <sin>
                            <add>
                              <sub>
                                <div>
                                  <pi />
                                  <const value="1.235300422569434" />
                                </div>
                                <sin>
                                  <pi />
                                </sin>
                              </sub>
                              <sin>
                                <div>
                                  <div>
                                    <sub>
                                      <pi />
                                      <adf />
                                    </sub>
                                    <sin>
                                      <lrf />
                                    </sin>
                                  </div>
                                  <sin>
                                    <sin>
                                      <add>
                                        <sub>
                                          <sub>
                                            <adf />
                                            <const value="0.5973246363341913" />
                                          </sub>
                                          <sin>
                                            <adf />
                                          </sin>
                                        </sub>
                                        <sin>
                                          <add>
                                            <adf />
                                            <lrf />
                                          </add>
                                        </sin>
                                      </add>
                                    </sin>
                                  </sin>
                                </div>
                              </sin>
                            </add>
                          </sin>
                        </sin>
                      </div>
                    </sin>
                  </sin>
                </mul>
              </sin>
            </sub>
          </mul>
        </add>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="1" fitness="92.26661843167201" generation="18" index="44" scene="corridor" terrain="rough" map_seed="7389507793061578922" trial_seeds="12073315302169982726">
    <genome version="2">
      <lrf orientation="238" range="18" threshold="73" />
      <horizontal>
        <add>
          <div>
            <div>
              <sin>
                <time />
              </sin>
              <div>
                <sin>
                  <segment_id />
                </sin>
                <cos>
                  <pi />
                </cos>
              </div>
            </div>
            <sub>
              <sin>
                <div>
                  <sin>
                    <const value="0.6571425456583861" />
                  </sin>
                  <cos>
                    <lrf />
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
          <mul>
            <lrf />
            <div>
              <time />
              <sub>
                <cos>
                  <segment_id />
                </cos>
                <div>
                  <cos>
                    <add>
                      <const value="1.598750241797609" />
                      <sin>
                        <segment_id />
                      </sin>
                    </add>
                  </cos>
                  <sub>
                    <cos>
                      <const value="0.5224704674900269" />
                    </cos>
                    <sin>
                      <segment_id />
                    </sin>
                  </sub>
                </div>
              </sub>
            </div>
          </mul>
        </add>
      </horizontal>
      <vertical>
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
                        <segment_id />
                      </add>
                      <cos>
                        <const value="0.9026762387436846" />
                      </cos>
                    </add>
                    <cos>
                      <cos>
                        <sub>
                          <sub>
                            <sub>
                              <adf />
                              <const value="0.5973246363341913" />
                            </sub>
                            <sin>
                              <adf />
                            </sin>
                          </sub>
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
            <sub>
              <sin>
                <lrf />
              </sin>
              <sin>
                <mul>
                  <pi />
                  <sin>
                    <sin>
                      <div>
                        <sub>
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
                                  <add>
                                    <add>
                                      <time />
                                      <segment_id />
                                    </add>
                                    <cos>
                                      <const value="0.9026762387436846" />
                                    </cos>
                                  </add>
                                </cos>
                              </sub>
                            </cos>
                            <mul>
                              <lrf />
                              <div>
                                <adf />
                                <sin>
                                  <div>
                                    <div>
                                      <sub>
                                        <lrf />
                                        <const value="1.0833753242094744" />
                                      </sub>
                                      <sin>
                                        <adf />
                                      </sin>
                                    </div>
                                    <sin>
                                      <sin>
                                        <add>
                                          <sub>
                                            <div>
                                              <pi />
                                              <const value="1.056823754573248" />
                                            </div>
                                            <sin>
                                              <add>
                                                <adf />
                                                <lrf />
                                              </add>
                                            </sin>
                                          </sub>
                                          <sin>
                                            <sin>
                                              <add>
                                                <sub>
                                                  <mul>
                                                    <pi />
                                                    <segment_id />
                                                  </mul>
                                                  <sin>
                                                    <segment_id />
                                                  </sin>
                                                </sub>
                                                <sin>
                                                  <cos>
                                                    <const value="0.9884847932723024" />
                                                  </cos>
                                                </sin>
                                              </add>
                                            </sin>
                                          </sin>
                                        </add>
                                      </sin>
                                    </sin>
                                  </div>
                                </sin>
                              </div>
                            </mul>
                          </add>
                          <sin>
                            <lrf />
                          </sin>
                        </sub>
                        <sin>
                          <sin>
                            <add>
                              <sub>
                                <div>
                                  <pi />
                                  <const value="1.235300422569434" />
                                </div>
                                <sin>
                                  <pi />
                                </sin>
                              </sub>
                              <sin>
                                <div>
                                  <div>
                                    <lrf />
                                    <sin>
                                      <lrf />
                                    </sin>
                                  </div>
                                  <sin>
                                    <sin>
                                      <add>
                                        <sub>
                                          <sub>
                                            <adf />
                                            <const value="0.5973246363341913" />
                                          </sub>
                                          <sin>
                                            <adf />
                                          </sin>
                                        </sub>
                                        <sin>
                                          <add>
                                            <adf />
                                            <lrf />
                                          </add>
                                        </sin>
                                      </add>
                                    </sin>
                                  </sin>
                                </div>
                              </sin>
                            </add>
                          </sin>
                        </sin>
                      </div>
                    </sin>
                  </sin>
                </mul>
              </sin>
            </sub>
          </mul>
        </add>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="2" fitness="89.5995587792353" generation="9" index="0" scene="corridor" terrain="rough" map_seed="1844115310520329452" trial_seeds="13036124265016872966">
    <genome version="2">
      <lrf orientation="238" range="42" threshold="92" />
      <horizontal>
        <add>
          <div>
            <div>
              <sin>
                <time />
              </sin>
              <div>
                <sin>
                  <segment_id />
                </sin>
                <cos>
                  <pi />
                </cos>
              </div>
            </div>
            <sub>
              <sin>
                <div>
                  <sin>
                    <const value="0.6571425456583861" />
                  </sin>
                  <cos>
                    <lrf />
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
          <mul>
            <lrf />
            <div>
              <time />
              <sub>
                <cos>
                  <segment_id />
                </cos>
                <div>
                  <cos>
                    <add>
                      <const value="1.598750241797609" />
                      <sin>
                        <segment_id />
                      </sin>
                    </add>
                  </cos>
                  <sub>
                    <cos>
                      <const value="0.5224704674900269" />
                    </cos>
                    <sin>
                      <segment_id />
                    </sin>
                  </sub>
                </div>
              </sub>
            </div>
          </mul>
        </add>
      </horizontal>
      <vertical>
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
            <sub>
              <sin>
                <lrf />
              </sin>
              <sin>
                <mul>
                  <div>
                    <mul>
                      <lrf />
                      <pi />
                    </mul>
                    <sin>
                      <time />
                    </sin>
                  </div>
                  <sin>
                    <sin>
                      <div>
                        <sub>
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
                              <div>
                                <adf />
                                <sin>
                                  <div>
                                    <div>
                                      <sub>
                                        <lrf />
                                        <const value="1.0833753242094744" />
                                      </sub>
                                      <sin>
                                        <adf />
                                      </sin>
                                    </div>
                                    <sin>
                                      <sin>
                                        <add>
                                          <sub>
                                            <div>
                                              <pi />
                                              <const value="1.056823754573248" />
                                            </div>
                                            <sin>
                                              <adf />
                                            </sin>
                                          </sub>
                                          <sin>
                                            <sin>
                                              <add>
                                                <sub>
                                                  <mul>
                                                    <pi />
                                                    <segment_id />
                                                  </mul>
                                                  <sin>
                                                    <segment_id />
                                                  </sin>
                                                </sub>
                                                <sin>
                                                  <cos>
                                                    <const value="0.9884847932723024" />
                                                  </cos>
                                                </sin>
                                              </add>
                                            </sin>
                                          </sin>
                                        </add>
                                      </sin>
                                    </sin>
                                  </div>
                                </sin>
                              </div>
                            </mul>
                          </add>
                          <sin>
                            <lrf />
                          </sin>
                        </sub>
                        <sin>
                          <sin>
                            <add>
                              <sub>
                                <div>
                                  <pi />
                                  <const value="1.235300422569434" />
                                </div>
                                <sin>
                                  <pi />
                                </sin>
                              </sub>
                              <sin>
                                <div>
                                  <div>
                                    <sub>
                                      <pi />
                                      <adf />
                                    </sub>
                                    <sin>
                                      <lrf />
                                    </sin>
                                  </div>
                                  <sin>
                                    <sin>
                                      <add>
                                        <sub>
                                          <sub>
                                            <adf />
                                            <const value="0.5973246363341913" />
                                          </sub>
                                          <sin>
                                            <adf />
                                          </sin>
                                        </sub>
                                        <sin>
                                          <add>
                                            <adf />
                                            <lrf />
                                          </add>
                                        </sin>
                                      </add>
                                    </sin>
                                  </sin>
                                </div>
                              </sin>
                            </add>
                          </sin>
                        </sin>
                      </div>
                    </sin>
                  </sin>
                </mul>
              </sin>
            </sub>
          </mul>
        </add>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="3" fitness="82.01117942749006" generation="17" index="7" scene="corridor" terrain="rough" map_seed="2094673256241468947" trial_seeds="7062174093101522825">
    <genome version="2">
      <lrf orientation="144" range="18" threshold="73" />
      <horizontal>
        <sub>
          <div>
            <segment_id />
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
          <mul>
            <lrf />
            <mul>
              <segment_id />
              <sub>
                <cos>
                  <lrf />
                </cos>
                <mul>
                  <sin>
                    <segment_id />
                  </sin>
                  <sub>
                    <cos>
                      <const value="1.598750241797609" />
                    </cos>
                    <cos>
                      <const value="0.5224704674900269" />
                    </cos>
                  </sub>
                </mul>
              </sub>
            </mul>
          </mul>
        </sub>
      </horizontal>
      <vertical>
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
                        <add>
                          <div>
                            <cos>
                              <sub>
                                <segment_id />
                                <time />
                              </sub>
                            </cos>
                            <sin>
                              <time />
                            </sin>
                          </div>
                          <time />
                        </add>
                        <segment_id />
                      </add>
                      <segment_id />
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
                            <sub>
                              <segment_id />
                              <time />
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
          <mul>
            <lrf />
            <div>
              <const value="1.3457064331153896" />
              <sin>
                <mul>
                  <mul>
                    <mul>
                      <const value="1.9925700745320265" />
                      <const value="0.028131805978009794" />
                    </mul>
                    <sin>
                      <segment_id />
                    </sin>
                  </mul>
                  <sin>
                    <sin>
                      <const value="0.9884847932723024" />
                    </sin>
                  </sin>
                </mul>
              </sin>
            </div>
          </mul>
        </add>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="4" fitness="80.03981539298994" generation="19" index="36" scene="corridor" terrain="rough" map_seed="6114886683506595442" trial_seeds="10821704030414198333">
    <genome version="2">
      <lrf orientation="183" range="68" threshold="122" />
      <horizontal>
        <sub>
          <div>
            <sin>
              <time />
            </sin>
            <sub>
              <add>
                <cos>
                  <cos>
                    <lrf />
                  </cos>
                </cos>
                <mul>
                  <cos>
                    <time />
                  </cos>
                  <sin>
                    <segment_id />
                  </sin>
                </mul>
              </add>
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
          <mul>
            <lrf />
            <sub>
              <div>
                <sin>
                  <time />
                </sin>
                <sub>
                  <add>
                    <cos>
                      <cos>
                        <lrf />
                      </cos>
                    </cos>
                    <mul>
                      <cos>
                        <time />
                      </cos>
                      <sin>
                        <segment_id />
                      </sin>
                    </mul>
                  </add>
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
              <mul>
                <lrf />
                <div>
                  <lrf />
                  <cos>
                    <lrf />
                  </cos>
                </div>
              </mul>
            </sub>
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
                <sin>
                  <sub>
                    <mul>
                      <sub>
                        <time />
                        <sin>
                          <lrf />
                        </sin>
                      </sub>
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
          <mul>
            <lrf />
            <div>
              <sin>
                <adf />
              </sin>
              <sin>
                <mul>
                  <sin>
                    <div>
                      <div>
                        <sub>
                          <pi />
                          <adf />
                        </sub>
                        <sin>
                          <lrf />
                        </sin>
                      </div>
                      <sin>
                        <sin>
                          <add>
                            <sub>
                              <sub>
                                <adf />
                                <const value="0.5973246363341913" />
                              </sub>
                              <pi />
                            </sub>
                            <sin>
                              <add>
                                <adf />
                                <lrf />
                              </add>
                            </sin>
                          </add>
                        </sin>
                      </sin>
                    </div>
                  </sin>
                  <sin>
                    <cos>
                      <mul>
                        <add>
                          <sub>
                            <cos>
                              <lrf />
                            </cos>
                            <add>
                              <cos>
                                <lrf />
                              </cos>
                              <segment_id />
                            </add>
                          </sub>
                          <div>
                            <const value="0.9999558083105777" />
                            <segment_id />
                          </div>
                        </add>
                        <add>
                          <mul>
                            <lrf />
                            <div>
                              <const value="1.3457064331153896" />
                              <sin>
                                <mul>
                                  <mul>
                                    <mul>
                                      <const value="1.9925700745320265" />
                                      <const value="0.028131805978009794" />
                                    </mul>
                                    <sin>
                                      <segment_id />
                                    </sin>
                                  </mul>
                                  <sin>
                                    <sin>
                                      <div>
                                        <div>
                                          <sub>
                                            <pi />
                                            <adf />
                                          </sub>
                                          <sin>
                                            <lrf />
                                          </sin>
                                        </div>
                                        <sin>
                                          <sin>
                                            <add>
                                              <sub>
                                                <sub>
                                                  <adf />
                                                  <const value="0.5973246363341913" />
                                                </sub>
                                                <pi />
                                              </sub>
                                              <sin>
                                                <add>
                                                  <adf />
                                                  <lrf />
                                                </add>
                                              </sin>
                                            </add>
                                          </sin>
                                        </sin>
                                      </div>
                                    </sin>
                                  </sin>
                                </mul>
                              </sin>
                            </div>
                          </mul>
                          <add>
                            <segment_id />
                            <segment_id />
                          </add>
                        </add>
                      </mul>
                    </cos>
                  </sin>
                </mul>
              </sin>
            </div>
          </mul>
        </sub>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="5" fitness="79.98091706054393" generation="15" index="45" scene="corridor" terrain="rough" map_seed="7076440927705366669" trial_seeds="4967809542919296708">
    <genome version="2">
      <lrf orientation="238" range="68" threshold="122" />
      <horizontal>
        <add>
          <div>
            <div>
              <sin>
                <time />
              </sin>
              <sin>
                <segment_id />
              </sin>
            </div>
            <sub>
              <sin>
                <div>
                  <sin>
                    <const value="0.6571425456583861" />
                  </sin>
                  <cos>
                    <lrf />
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
          <mul>
            <lrf />
            <div>
              <time />
              <sub>
                <cos>
                  <segment_id />
                </cos>
                <div>
                  <cos>
                    <add>
                      <const value="1.598750241797609" />
                      <sin>
                        <segment_id />
                      </sin>
                    </add>
                  </cos>
                  <sub>
                    <cos>
                      <const value="0.5224704674900269" />
                    </cos>
                    <sin>
                      <segment_id />
                    </sin>
                  </sub>
                </div>
              </sub>
            </div>
          </mul>
        </add>
      </horizontal>
      <vertical>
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
                        <segment_id />
                      </add>
                      <cos>
                        <const value="0.9026762387436846" />
                      </cos>
                    </add>
                    <cos>
                      <cos>
                        <sub>
                          <sub>
                            <sub>
                              <adf />
                              <const value="0.5973246363341913" />
                            </sub>
                            <sin>
                              <adf />
                            </sin>
                          </sub>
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
            <sub>
              <sin>
                <lrf />
              </sin>
              <sin>
                <mul>
                  <div>
                    <mul>
                      <lrf />
                      <pi />
                    </mul>
                    <sin>
                      <time />
                    </sin>
                  </div>
                  <sin>
                    <sin>
                      <div>
                        <sub>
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
                              <div>
                                <adf />
                                <sin>
                                  <div>
                                    <div>
                                      <sub>
                                        <lrf />
                                        <const value="1.0833753242094744" />
                                      </sub>
                                      <sin>
                                        <adf />
                                      </sin>
                                    </div>
                                    <sin>
                                      <sin>
                                        <add>
                                          <sub>
                                            <div>
                                              <pi />
                                              <const value="1.056823754573248" />
                                            </div>
                                            <sin>
                                              <adf />
                                            </sin>
                                          </sub>
                                          <sin>
                                            <sin>
                                              <add>
                                                <sub>
                                                  <mul>
                                                    <pi />
                                                    <segment_id />
                                                  </mul>
                                                  <sin>
                                                    <segment_id />
                                                  </sin>
                                                </sub>
                                                <sin>
                                                  <cos>
                                                    <const value="0.9884847932723024" />
                                                  </cos>
                                                </sin>
                                              </add>
                                            </sin>
                                          </sin>
                                        </add>
                                      </sin>
                                    </sin>
                                  </div>
                                </sin>
                              </div>
                            </mul>
                          </add>
                          <sin>
                            <lrf />
                          </sin>
                        </sub>
                        <sin>
                          <sin>
                            <add>
                              <sub>
                                <div>
                                  <pi />
                                  <const value="1.235300422569434" />
                                </div>
                                <sin>
                                  <pi />
                                </sin>
                              </sub>
                              <sin>
                                <div>
                                  <div>
                                    <sub>
                                      <pi />
                                      <adf />
                                    </sub>
                                    <sin>
                                      <lrf />
                                    </sin>
                                  </div>
                                  <sin>
                                    <sin>
                                      <add>
                                        <sub>
                                          <sub>
                                            <adf />
                                            <const value="0.5973246363341913" />
                                          </sub>
                                          <sin>
                                            <adf />
                                          </sin>
                                        </sub>
                                        <sin>
                                          <add>
                                            <adf />
                                            <lrf />
                                          </add>
                                        </sin>
                                      </add>
                                    </sin>
                                  </sin>
                                </div>
                              </sin>
                            </add>
                          </sin>
                        </sin>
                      </div>
                    </sin>
                  </sin>
                </mul>
              </sin>
            </sub>
          </mul>
        </add>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="6" fitness="79.93586141290788" generation="16" index="6" scene="corridor" terrain="rough" map_seed="7476112247967749221" trial_seeds="5699291696682133008">
    <genome version="2">
      <lrf orientation="238" range="42" threshold="104" />
      <horizontal>
        <add>
          <div>
            <div>
              <sin>
                <time />
              </sin>
              <div>
                <sin>
                  <segment_id />
                </sin>
                <cos>
                  <pi />
                </cos>
              </div>
            </div>
            <sub>
              <sin>
                <div>
                  <sin>
                    <const value="0.6571425456583861" />
                  </sin>
                  <cos>
                    <lrf />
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
          <mul>
            <lrf />
            <div>
              <time />
              <sub>
                <cos>
                  <segment_id />
                </cos>
                <div>
                  <cos>
                    <add>
                      <const value="1.598750241797609" />
                      <sin>
                        <segment_id />
                      </sin>
                    </add>
                  </cos>
                  <sub>
                    <cos>
                      <const value="0.5224704674900269" />
                    </cos>
                    <sin>
                      <segment_id />
                    </sin>
                  </sub>
                </div>
              </sub>
            </div>
          </mul>
        </add>
      </horizontal>
      <vertical>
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
                        <segment_id />
                      </add>
                      <cos>
                        <const value="0.9026762387436846" />
                      </cos>
                    </add>
                    <cos>
                      <cos>
                        <sub>
                          <sub>
                            <sub>
                              <adf />
                              <const value="0.5973246363341913" />
                            </sub>
                            <sin>
                              <adf />
                            </sin>
                          </sub>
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
            <sub>
              <sin>
                <lrf />
              </sin>
              <sin>
                <mul>
                  <div>
                    <mul>
                      <lrf />
                      <pi />
                    </mul>
                    <sin>
                      <time />
                    </sin>
                  </div>
                  <sin>
                    <sin>
                      <div>
                        <sub>
                          <time />
                          <sin>
                            <lrf />
                          </sin>
                        </sub>
                        <sin>
                          <sin>
                            <add>
                              <sub>
                                <div>
                                  <pi />
                                  <const value="1.235300422569434" />
                                </div>
                                <sin>
                                  <pi />
                                </sin>
                              </sub>
                              <sin>
                                <div>
                                  <div>
                                    <sub>
                                      <pi />
                                      <adf />
                                    </sub>
                                    <sin>
                                      <lrf />
                                    </sin>
                                  </div>
                                  <sin>
                                    <sin>
                                      <add>
                                        <sub>
                                          <sub>
                                            <adf />
                                            <const value="0.5973246363341913" />
                                          </sub>
                                          <sin>
                                            <adf />
                                          </sin>
                                        </sub>
                                        <sin>
                                          <add>
                                            <adf />
                                            <lrf />
                                          </add>
                                        </sin>
                                      </add>
                                    </sin>
                                  </sin>
                                </div>
                              </sin>
                            </add>
                          </sin>
                        </sin>
                      </div>
                    </sin>
                  </sin>
                </mul>
              </sin>
            </sub>
          </mul>
        </add>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="7" fitness="79.14449222145733" generation="14" index="6" scene="corridor" terrain="rough" map_seed="192622680019722836" trial_seeds="5485844322917582998">
    <genome version="2">
      <lrf orientation="238" range="42" threshold="92" />
      <horizontal>
        <add>
          <div>
            <div>
              <sin>
                <time />
              </sin>
              <div>
                <sin>
                  <segment_id />
                </sin>
                <cos>
                  <pi />
                </cos>
              </div>
            </div>
            <sub>
              <sin>
                <div>
                  <div>
                    <sin>
                      <time />
                    </sin>
                    <div>
                      <sin>
                        <segment_id />
                      </sin>
                      <cos>
                        <pi />
                      </cos>
                    </div>
                  </div>
                  <cos>
                    <lrf />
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
          <mul>
            <lrf />
            <div>
              <time />
              <sub>
                <cos>
                  <segment_id />
                </cos>
                <div>
                  <cos>
                    <add>
                      <const value="1.598750241797609" />
                      <sin>
                        <segment_id />
                      </sin>
                    </add>
                  </cos>
                  <sub>
                    <cos>
                      <const value="0.5224704674900269" />
                    </cos>
                    <sin>
                      <segment_id />
                    </sin>
                  </sub>
                </div>
              </sub>
            </div>
          </mul>
        </add>
      </horizontal>
      <vertical>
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
                        <segment_id />
                      </add>
                      <cos>
                        <const value="0.9026762387436846" />
                      </cos>
                    </add>
                    <cos>
                      <cos>
                        <sub>
                          <sub>
                            <sub>
                              <adf />
                              <const value="0.5973246363341913" />
                            </sub>
                            <sin>
                              <adf />
                            </sin>
                          </sub>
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
            <sub>
              <sin>
                <lrf />
              </sin>
              <sin>
                <mul>
                  <div>
                    <mul>
                      <lrf />
                      <pi />
                    </mul>
                    <sin>
                      <time />
                    </sin>
                  </div>
                  <sin>
                    <sin>
                      <div>
                        <sub>
                          <add>
                            <cos>
                              <add>
                                <add>
                                  <time />
                                  <time />
                                </add>
                                <cos>
                                  <const value="0.9026762387436846" />
                                </cos>
                              </add>
                            </cos>
                            <mul>
                              <lrf />
                              <div>
                                <adf />
                                <sin>
                                  <div>
                                    <div>
                                      <sub>
                                        <lrf />
                                        <const value="1.0833753242094744" />
                                      </sub>
                                      <sin>
                                        <adf />
                                      </sin>
                                    </div>
                                    <sin>
                                      <sin>
                                        <add>
                                          <sub>
                                            <div>
                                              <pi />
                                              <const value="1.056823754573248" />
                                            </div>
                                            <sin>
                                              <adf />
                                            </sin>
                                          </sub>
                                          <sin>
                                            <sin>
                                              <add>
                                                <sub>
                                                  <mul>
                                                    <pi />
                                                    <segment_id />
                                                  </mul>
                                                  <sin>
                                                    <segment_id />
                                                  </sin>
                                                </sub>
                                                <sin>
                                                  <cos>
                                                    <const value="0.9884847932723024" />
                                                  </cos>
                                                </sin>
                                              </add>
                                            </sin>
                                          </sin>
                                        </add>
                                      </sin>
                                    </sin>
                                  </div>
                                </sin>
                              </div>
                            </mul>
                          </add>
                          <sin>
                            <lrf />
                          </sin>
                        </sub>
                        <sin>
                          <sin>
                            <add>
                              <sub>
                                <div>
                                  <pi />
                                  <const value="1.235300422569434" />
                                </div>
                                <sin>
                                  <pi />
                                </sin>
                              </sub>
                              <sin>
                                <div>
                                  <div>
                                    <sub>
                                      <pi />
                                      <adf />
                                    </sub>
                                    <sin>
                                      <lrf />
                                    </sin>
                                  </div>
                                  <sin>
                                    <sin>
                                      <add>
                                        <sub>
                                          <sub>
                                            <adf />
                                            <const value="0.5973246363341913" />
                                          </sub>
                                          <sin>
                                            <adf />
                                          </sin>
                                        </sub>
                                        <sin>
                                          <add>
                                            <adf />
                                            <lrf />
                                          </add>
                                        </sin>
                                      </add>
                                    </sin>
                                  </sin>
                                </div>
                              </sin>
                            </add>
                          </sin>
                        </sin>
                      </div>
                    </sin>
                  </sin>
                </mul>
              </sin>
            </sub>
          </mul>
        </add>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="8" fitness="79.11927270837121" generation="2" index="4" scene="corridor" terrain="rough" map_seed="6778989385840352433" trial_seeds="13567579355011803731">
    <genome version="2">
      <lrf orientation="88" range="220" threshold="104" />
      <horizontal>
        <add>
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
                    <const value="1.598750241797609" />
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
          <mul>
            <lrf />
            <mul>
              <cos>
                <pi />
              </cos>
              <add>
                <cos>
                  <pi />
                </cos>
                <add>
                  <cos>
                    <add>
                      <cos>
                        <segment_id />
                      </cos>
                      <sin>
                        <lrf />
                      </sin>
                    </add>
                  </cos>
                  <add>
                    <cos>
                      <const value="0.8446885462899778" />
                    </cos>
                    <sin>
                      <segment_id />
                    </sin>
                  </add>
                </add>
              </add>
            </mul>
          </mul>
        </add>
      </horizontal>
      <vertical>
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
            <div>
              <adf />
              <sin>
                <div>
                  <div>
                    <sub>
                      <lrf />
                      <const value="1.0833753242094744" />
                    </sub>
                    <sin>
                      <adf />
                    </sin>
                  </div>
                  <sin>
                    <sin>
                      <add>
                        <sub>
                          <div>
                            <pi />
                            <const value="1.056823754573248" />
                          </div>
                          <sin>
                            <adf />
                          </sin>
                        </sub>
                        <sin>
                          <sin>
                            <add>
                              <sub>
                                <mul>
                                  <pi />
                                  <segment_id />
                                </mul>
                                <sin>
                                  <segment_id />
                                </sin>
                              </sub>
                              <sin>
                                <cos>
                                  <const value="0.9884847932723024" />
                                </cos>
                              </sin>
                            </add>
                          </sin>
                        </sin>
                      </add>
                    </sin>
                  </sin>
                </div>
              </sin>
            </div>
          </mul>
        </add>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="9" fitness="77.6632547925005" generation="12" index="49" scene="corridor" terrain="rough" map_seed="3828302663886317508" trial_seeds="959308657224079625">
    <genome version="2">
      <lrf orientation="238" range="42" threshold="92" />
      <horizontal>
        <add>
          <div>
            <div>
              <sin>
                <time />
              </sin>
              <div>
                <sin>
                  <segment_id />
                </sin>
                <cos>
                  <pi />
                </cos>
              </div>
            </div>
            <sub>
              <sin>
                <div>
                  <sin>
                    <const value="0.6571425456583861" />
                  </sin>
                  <cos>
                    <lrf />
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
          <mul>
            <lrf />
            <div>
              <time />
              <sub>
                <cos>
                  <segment_id />
                </cos>
                <div>
                  <cos>
                    <add>
                      <const value="1.598750241797609" />
                      <sin>
                        <segment_id />
                      </sin>
                    </add>
                  </cos>
                  <sub>
                    <cos>
                      <const value="0.5224704674900269" />
                    </cos>
                    <sin>
                      <segment_id />
                    </sin>
                  </sub>
                </div>
              </sub>
            </div>
          </mul>
        </add>
      </horizontal>
      <vertical>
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
            <sub>
              <sin>
                <lrf />
              </sin>
              <sin>
                <mul>
                  <div>
                    <mul>
                      <lrf />
                      <pi />
                    </mul>
                    <sin>
                      <time />
                    </sin>
                  </div>
                  <sin>
                    <sin>
                      <div>
                        <sub>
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
                                          <sub>
                                            <sub>
                                              <adf />
                                              <const value="0.5973246363341913" />
                                            </sub>
                                            <sin>
                                              <adf />
                                            </sin>
                                          </sub>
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
                              </sub>
                            </cos>
                            <mul>
                              <lrf />
                              <div>
                                <adf />
                                <sin>
                                  <div>
                                    <div>
                                      <sub>
                                        <lrf />
                                        <const value="1.0833753242094744" />
                                      </sub>
                                      <sin>
                                        <adf />
                                      </sin>
                                    </div>
                                    <sin>
                                      <sin>
                                        <add>
                                          <sub>
                                            <div>
                                              <pi />
                                              <const value="1.056823754573248" />
                                            </div>
                                            <sin>
                                              <adf />
                                            </sin>
                                          </sub>
                                          <sin>
                                            <sin>
                                              <add>
                                                <sub>
                                                  <mul>
                                                    <pi />
                                                    <segment_id />
                                                  </mul>
                                                  <sin>
                                                    <segment_id />
                                                  </sin>
                                                </sub>
                                                <sin>
                                                  <cos>
                                                    <const value="0.9884847932723024" />
                                                  </cos>
                                                </sin>
                                              </add>
                                            </sin>
                                          </sin>
                                        </add>
                                      </sin>
                                    </sin>
                                  </div>
                                </sin>
                              </div>
                            </mul>
                          </add>
                          <sin>
                            <lrf />
                          </sin>
                        </sub>
                        <sin>
                          <sin>
                            <add>
                              <sub>
                                <div>
                                  <pi />
                                  <const value="1.235300422569434" />
                                </div>
                                <sin>
                                  <pi />
                                </sin>
                              </sub>
                              <sin>
                                <div>
                                  <div>
                                    <sub>
                                      <pi />
                                      <adf />
                                    </sub>
                                    <sin>
                                      <lrf />
                                    </sin>
                                  </div>
                                  <sin>
                                    <sin>
                                      <add>
                                        <sub>
                                          <sub>
                                            <adf />
                                            <const value="0.5973246363341913" />
                                          </sub>
                                          <sin>
                                            <adf />
                                          </sin>
                                        </sub>
                                        <sin>
                                          <add>
                                            <adf />
                                            <lrf />
                                          </add>
                                        </sin>
                                      </add>
                                    </sin>
                                  </sin>
                                </div>
                              </sin>
                            </add>
                          </sin>
                        </sin>
                      </div>
                    </sin>
                  </sin>
                </mul>
              </sin>
            </sub>
          </mul>
        </add>
      </vertical>
    </genome>
  </entry>
</hall_of_fame>
