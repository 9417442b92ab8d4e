<?xml version="1.0" encoding="UTF-8"?>
<hall_of_fame version="1" size="10" aggregate="mean">
  <entry stage="2" rank="0" fitness="92.81513431679556" generation="5" index="35" scene="corridor" terrain="rough" map_seed="165313786734830777" trial_seeds="12978804331693532385">
    <genome version="2">
      <lrf orientation="215" range="22" threshold="103" />
      <horizontal>
        <cos>
          <const value="1.7678286674662669" />
        </cos>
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
            <add>
              <cos>
                <time />
              </cos>
              <sin>
                <div>
                  <sub>
                    <mul>
                      <pi />
                      <lrf />
                    </mul>
                    <sin>
                      <time />
                    </sin>
                  </sub>
                  <sin>
                    <sin>
                      <add>
                        <div>
                          <sub>
                            <lrf />
                            <pi />
                          </sub>
                          <mul>
                            <sin>
                              <pi />
                            </sin>
                            <const value="1.7431371285049166" />
                          </mul>
                        </div>
                        <sin>
                          <sin>
                            <div>
                              <mul>
                                <div>
                                  <segment_id />
                                  <const value="0.2634041818574331" />
                                </div>
                                <sin>
                                  <time />
                                </sin>
                              </mul>
                              <sin>
                                <cos>
                                  <const value="1.672533748396858" />
                                </cos>
                              </sin>
                            </div>
                          </sin>
                        </sin>
                      </add>
                    </sin>
                  </sin>
                </div>
              </sin>
            </add>
          </mul>
        </sub>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="1" fitness="91.71633726248022" generation="6" index="31" scene="corridor" terrain="rough" map_seed="247072531073920623" trial_seeds="14984460927695660805">
    <genome version="2">
      <lrf orientation="88" range="247" threshold="238" />
      <horizontal>
        <add>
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
          <mul>
            <lrf />
            <sub>
              <div>
                <time />
                <segment_id />
              </div>
              <mul>
                <cos>
                  <segment_id />
                </cos>
                <add>
                  <cos>
                    <cos>
                      <const value="1.598750241797609" />
                    </cos>
                  </cos>
                  <mul>
                    <cos>
                      <const value="0.8638073904699486" />
                    </cos>
                    <sin>
                      <pi />
                    </sin>
                  </mul>
                </add>
              </mul>
            </sub>
          </mul>
        </add>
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
                      <cos>
                        <sin>
                          <pi />
                        </sin>
                      </cos>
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
            <mul>
              <segment_id />
              <sin>
                <mul>
                  <div>
                    <div>
                      <const value="1.6801828652946724" />
                      <pi />
                    </div>
                    <sin>
                      <time />
                    </sin>
                  </div>
                  <sin>
                    <cos>
                      <mul>
                        <sub>
                          <div>
                            <cos>
                              <adf />
                            </cos>
                            <div>
                              <cos>
                                <lrf />
                              </cos>
                              <pi />
                            </div>
                          </div>
                          <sub>
                            <adf />
                            <segment_id />
                          </sub>
                        </sub>
                        <div>
                          <add>
                            <adf />
                            <cos>
                              <cos>
                                <pi />
                              </cos>
                            </cos>
                          </add>
                          <sub>
                            <lrf />
                            <lrf />
                          </sub>
                        </div>
                      </mul>
                    </cos>
                  </sin>
                </mul>
              </sin>
            </mul>
          </mul>
        </sub>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="2" fitness="85.29574019371724" generation="13" index="36" scene="corridor" terrain="rough" map_seed="6317496144774041337" trial_seeds="15449321428515155346">
    <genome version="2">
      <lrf orientation="215" range="22" threshold="56" />
      <horizontal>
        <sub>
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
            <lrf />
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
                      <add>
                        <cos>
                          <const value="1.672533748396858" />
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
              <lrf />
              <add>
                <cos>
                  <time />
                </cos>
                <sin>
                  <div>
                    <sub>
                      <mul>
                        <pi />
                        <lrf />
                      </mul>
                      <sin>
                        <time />
                      </sin>
                    </sub>
                    <sin>
                      <sin>
                        <add>
                          <div>
                            <sub>
                              <lrf />
                              <pi />
                            </sub>
                            <sin>
                              <time />
                            </sin>
                          </div>
                          <sin>
                            <sin>
                              <div>
                                <mul>
                                  <div>
                                    <segment_id />
                                    <const value="0.2634041818574331" />
                                  </div>
                                  <sin>
                                    <time />
                                  </sin>
                                </mul>
                                <sin>
                                  <cos>
                                    <const value="1.672533748396858" />
                                  </cos>
                                </sin>
                              </div>
                            </sin>
                          </sin>
                        </add>
                      </sin>
                    </sin>
                  </div>
                </sin>
              </add>
            </mul>
          </mul>
        </sub>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="3" fitness="83.3004712250046" generation="10" index="5" scene="corridor" terrain="rough" map_seed="1470523167253907135" trial_seeds="11447373565846827015">
    <genome version="2">
      <lrf orientation="165" range="13" threshold="238" />
      <horizontal>
        <add>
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
          <mul>
            <lrf />
            <div>
              <cos>
                <lrf />
              </cos>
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
          <mul>
            <lrf />
            <div>
              <cos>
                <time />
              </cos>
              <sin>
                <div>
                  <div>
                    <div>
                      <lrf />
                      <time />
                    </div>
                    <mul>
                      <lrf />
                      <div>
                        <cos>
                          <time />
                        </cos>
                        <sin>
                          <div>
                            <div>
                              <div>
                                <lrf />
                                <time />
                              </div>
                              <sin>
                                <segment_id />
                              </sin>
                            </div>
                            <sin>
                              <cos>
                                <add>
                                  <sub>
                                    <div>
                                      <cos>
                                        <sin>
                                          <add>
                                            <mul>
                                              <sub>
                                                <segment_id />
                                                <adf />
                                              </sub>
                                              <cos>
                                                <time />
                                              </cos>
                                            </mul>
                                            <sin>
                                              <sin>
                                                <mul>
                                                  <div>
                                                    <segment_id />
                                                    <const value="0.2634041818574331" />
                                                  </div>
                                                  <sin>
                                                    <time />
                                                  </sin>
                                                </mul>
                                              </sin>
                                            </sin>
                                          </add>
                                        </sin>
                                      </cos>
                                      <div>
                                        <cos>
                                          <adf />
                                        </cos>
                                        <segment_id />
                                      </div>
                                    </div>
                                    <div>
                                      <adf />
                                      <pi />
                                    </div>
                                  </sub>
                                  <mul>
                                    <add>
                                      <adf />
                                      <cos>
                                        <cos>
                                          <time />
                                        </cos>
                                      </cos>
                                    </add>
                                    <mul>
                                      <time />
                                      <segment_id />
                                    </mul>
                                  </mul>
                                </add>
                              </cos>
                            </sin>
                          </div>
                        </sin>
                      </div>
                    </mul>
                  </div>
                  <sin>
                    <cos>
                      <add>
                        <sub>
                          <div>
                            <cos>
                              <pi />
                            </cos>
                            <div>
                              <cos>
                                <adf />
                              </cos>
                              <segment_id />
                            </div>
                          </div>
                          <div>
                            <adf />
                            <pi />
                          </div>
                        </sub>
                        <mul>
                          <add>
                            <adf />
                            <cos>
                              <cos>
                                <time />
                              </cos>
                            </cos>
                          </add>
                          <mul>
                            <time />
                            <segment_id />
                          </mul>
                        </mul>
                      </add>
                    </cos>
                  </sin>
                </div>
              </sin>
            </div>
          </mul>
        </add>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="4" fitness="82.92856428798831" generation="12" index="35" scene="corridor" terrain="rough" map_seed="6930817830286841199" trial_seeds="7480067352509503814">
    <genome version="2">
      <lrf orientation="165" range="13" threshold="238" />
      <horizontal>
        <add>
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
          <mul>
            <lrf />
            <div>
              <cos>
                <lrf />
              </cos>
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
                            <sin>
                              <sub>
                                <mul>
                                  <time />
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
                          <cos>
                            <time />
                          </cos>
                          <sin>
                            <div>
                              <div>
                                <div>
                                  <lrf />
                                  <time />
                                </div>
                                <sin>
                                  <segment_id />
                                </sin>
                              </div>
                              <sin>
                                <cos>
                                  <add>
                                    <sub>
                                      <div>
                                        <cos>
                                          <pi />
                                        </cos>
                                        <div>
                                          <cos>
                                            <adf />
                                          </cos>
                                          <segment_id />
                                        </div>
                                      </div>
                                      <div>
                                        <adf />
                                        <pi />
                                      </div>
                                    </sub>
                                    <mul>
                                      <add>
                                        <adf />
                                        <cos>
                                          <cos>
                                            <time />
                                          </cos>
                                        </cos>
                                      </add>
                                      <mul>
                                        <time />
                                        <segment_id />
                                      </mul>
                                    </mul>
                                  </add>
                                </cos>
                              </sin>
                            </div>
                          </sin>
                        </div>
                      </mul>
                    </add>
                  </sub>
                </sin>
              </cos>
            </sub>
          </cos>
          <mul>
            <lrf />
            <div>
              <cos>
                <time />
              </cos>
              <sin>
                <div>
                  <div>
                    <div>
                      <lrf />
                      <time />
                    </div>
                    <mul>
                      <lrf />
                      <div>
                        <cos>
                          <time />
                        </cos>
                        <sin>
                          <div>
                            <div>
                              <div>
                                <lrf />
                                <time />
                              </div>
                              <sin>
                                <segment_id />
                              </sin>
                            </div>
                            <sin>
                              <cos>
                                <add>
                                  <sub>
                                    <div>
                                      <cos>
                                        <sin>
                                          <add>
                                            <mul>
                                              <sub>
                                                <segment_id />
                                                <adf />
                                              </sub>
                                              <cos>
                                                <time />
                                              </cos>
                                            </mul>
                                            <sin>
                                              <sin>
                                                <mul>
                                                  <div>
                                                    <segment_id />
                                                    <const value="0.2634041818574331" />
                                                  </div>
                                                  <sin>
                                                    <time />
                                                  </sin>
                                                </mul>
                                              </sin>
                                            </sin>
                                          </add>
                                        </sin>
                                      </cos>
                                      <div>
                                        <cos>
                                          <adf />
                                        </cos>
                                        <segment_id />
                                      </div>
                                    </div>
                                    <div>
                                      <adf />
                                      <pi />
                                    </div>
                                  </sub>
                                  <mul>
                                    <add>
                                      <adf />
                                      <cos>
                                        <cos>
                                          <time />
                                        </cos>
                                      </cos>
                                    </add>
                                    <mul>
                                      <time />
                                      <segment_id />
                                    </mul>
                                  </mul>
                                </add>
                              </cos>
                            </sin>
                          </div>
                        </sin>
                      </div>
                    </mul>
                  </div>
                  <sin>
                    <cos>
                      <add>
                        <sub>
                          <div>
                            <cos>
                              <pi />
                            </cos>
                            <div>
                              <cos>
                                <adf />
                              </cos>
                              <segment_id />
                            </div>
                          </div>
                          <div>
                            <adf />
                            <pi />
                          </div>
                        </sub>
                        <mul>
                          <add>
                            <adf />
                            <cos>
                              <cos>
                                <time />
                              </cos>
                            </cos>
                          </add>
                          <mul>
                            <time />
                            <segment_id />
                          </mul>
                        </mul>
                      </add>
                    </cos>
                  </sin>
                </div>
              </sin>
            </div>
          </mul>
        </add>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="5" fitness="82.82205191247135" generation="4" index="47" scene="corridor" terrain="rough" map_seed="6270017933083406546" trial_seeds="11150275450049887124">
    <genome version="2">
      <lrf orientation="10" range="87" threshold="154" />
      <horizontal>
        <sub>
          <div>
            <sin>
              <time />
            </sin>
            <sub>
              <cos>
                <lrf />
              </cos>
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
              <mul>
                <time />
                <lrf />
              </mul>
              <add>
                <cos>
                  <pi />
                </cos>
                <mul>
                  <cos>
                    <cos>
                      <pi />
                    </cos>
                  </cos>
                  <mul>
                    <cos>
                      <lrf />
                    </cos>
                    <sin>
                      <segment_id />
                    </sin>
                  </mul>
                </mul>
              </add>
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
                            <sin>
                              <div>
                                <mul>
                                  <mul>
                                    <segment_id />
                                    <adf />
                                  </mul>
                                  <sin>
                                    <segment_id />
                                  </sin>
                                </mul>
                                <sin>
                                  <sin>
                                    <add>
                                      <sub>
                                        <sub>
                                          <lrf />
                                          <segment_id />
                                        </sub>
                                        <sin>
                                          <segment_id />
                                        </sin>
                                      </sub>
                                      <sin>
                                        <cos>
                                          <time />
                                        </cos>
                                      </sin>
                                    </add>
                                  </sin>
                                </sin>
                              </div>
                            </sin>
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
          <mul>
            <lrf />
            <div>
              <sub>
                <adf />
                <adf />
              </sub>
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
                    <sin>
                      <add>
                        <sub>
                          <div>
                            <pi />
                            <const value="1.9254782570224234" />
                          </div>
                          <sin>
                            <div>
                              <sub>
                                <lrf />
                                <pi />
                              </sub>
                              <sin>
                                <time />
                              </sin>
                            </div>
                          </sin>
                        </sub>
                        <sin>
                          <sin>
                            <div>
                              <div>
                                <div>
                                  <segment_id />
                                  <const value="0.5749790921544571" />
                                </div>
                                <sin>
                                  <lrf />
                                </sin>
                              </div>
                              <sin>
                                <cos>
                                  <div>
                                    <segment_id />
                                    <time />
                                  </div>
                                </cos>
                              </sin>
                            </div>
                          </sin>
                        </sin>
                      </add>
                    </sin>
                  </sin>
                </div>
              </sin>
            </div>
          </mul>
        </sub>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="6" fitness="81.15156167586063" generation="8" index="20" scene="corridor" terrain="rough" map_seed="6114518098308896775" trial_seeds="16948576533474563813">
    <genome version="2">
      <lrf orientation="165" range="13" threshold="175" />
      <horizontal>
        <add>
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
          <mul>
            <lrf />
            <div>
              <cos>
                <lrf />
              </cos>
              <sin>
                <div>
                  <sin>
                    <const value="0.6571425456583861" />
                  </sin>
                  <cos>
                    <sin>
                      <segment_id />
                    </sin>
                  </cos>
                </div>
              </sin>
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
          <mul>
            <lrf />
            <div>
              <cos>
                <time />
              </cos>
              <sin>
                <div>
                  <div>
                    <div>
                      <lrf />
                      <time />
                    </div>
                    <sin>
                      <segment_id />
                    </sin>
                  </div>
                  <sin>
                    <cos>
                      <add>
                        <sub>
                          <div>
                            <cos>
                              <pi />
                            </cos>
                            <div>
                              <cos>
                                <adf />
                              </cos>
                              <segment_id />
                            </div>
                          </div>
                          <div>
                            <adf />
                            <pi />
                          </div>
                        </sub>
                        <mul>
                          <add>
                            <adf />
                            <cos>
                              <cos>
                                <time />
                              </cos>
                            </cos>
                          </add>
                          <mul>
                            <time />
                            <segment_id />
                          </mul>
                        </mul>
                      </add>
                    </cos>
                  </sin>
                </div>
              </sin>
            </div>
          </mul>
        </add>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="7" fitness="79.91204780098317" generation="6" index="37" scene="corridor" terrain="rough" map_seed="247072531073920623" trial_seeds="14984460927695660805">
    <genome version="2">
      <lrf orientation="10" range="12" threshold="238" />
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
                <cos>
                  <const value="1.598750241797609" />
                </cos>
              </div>
            </sub>
          </div>
          <mul>
            <lrf />
            <sub>
              <mul>
                <time />
                <lrf />
              </mul>
              <add>
                <cos>
                  <pi />
                </cos>
                <mul>
                  <sin>
                    <time />
                  </sin>
                  <mul>
                    <cos>
                      <lrf />
                    </cos>
                    <sin>
                      <segment_id />
                    </sin>
                  </mul>
                </mul>
              </add>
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
              </cos>
            </sub>
          </cos>
          <mul>
            <lrf />
            <div>
              <sub>
                <adf />
                <adf />
              </sub>
              <sin>
                <div>
                  <cos>
                    <const value="0.9026762387436846" />
                  </cos>
                  <sin>
                    <sin>
                      <add>
                        <sub>
                          <div>
                            <pi />
                            <const value="1.9254782570224234" />
                          </div>
                          <sin>
                            <adf />
                          </sin>
                        </sub>
                        <sin>
                          <sin>
                            <div>
                              <div>
                                <div>
                                  <segment_id />
                                  <const value="0.5749790921544571" />
                                </div>
                                <sin>
                                  <lrf />
                                </sin>
                              </div>
                              <sin>
                                <cos>
                                  <div>
                                    <segment_id />
                                    <time />
                                  </div>
                                </cos>
                              </sin>
                            </div>
                          </sin>
                        </sin>
                      </add>
                    </sin>
                  </sin>
                </div>
              </sin>
            </div>
          </mul>
        </sub>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="8" fitness="79.79282144520425" generation="6" index="2" scene="corridor" terrain="rough" map_seed="247072531073920623" trial_seeds="14984460927695660805">
    <genome version="2">
      <lrf orientation="165" range="13" threshold="175" />
      <horizontal>
        <add>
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
          <mul>
            <lrf />
            <div>
              <cos>
                <lrf />
              </cos>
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
          <mul>
            <lrf />
            <div>
              <cos>
                <time />
              </cos>
              <sin>
                <div>
                  <div>
                    <div>
                      <lrf />
                      <time />
                    </div>
                    <sin>
                      <segment_id />
                    </sin>
                  </div>
                  <sin>
                    <cos>
                      <add>
                        <sub>
                          <div>
                            <cos>
                              <pi />
                            </cos>
                            <div>
                              <cos>
                                <adf />
                              </cos>
                              <segment_id />
                            </div>
                          </div>
                          <div>
                            <adf />
                            <pi />
                          </div>
                        </sub>
                        <mul>
                          <add>
                            <adf />
                            <cos>
                              <cos>
                                <time />
                              </cos>
                            </cos>
                          </add>
                          <mul>
                            <time />
                            <segment_id />
                          </mul>
                        </mul>
                      </add>
                    </cos>
                  </sin>
                </div>
              </sin>
            </div>
          </mul>
        </add>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="9" fitness="79.5261396997855" generation="2" index="8" scene="corridor" terrain="rough" map_seed="2320997164965804381" trial_seeds="17151337940202194139">
    <genome version="2">
      <lrf orientation="39" range="247" threshold="238" />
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
                <cos>
                  <const value="1.598750241797609" />
                </cos>
              </div>
            </sub>
          </div>
          <mul>
            <lrf />
            <mul>
              <div>
                <const value="1.3451586208041777" />
                <lrf />
              </div>
              <add>
                <cos>
                  <lrf />
                </cos>
                <div>
                  <cos>
                    <cos>
                      <const value="1.7678286674662669" />
                    </cos>
                  </cos>
                  <add>
                    <cos>
                      <pi />
                    </cos>
                    <sin>
                      <pi />
                    </sin>
                  </add>
                </div>
              </add>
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
            <add>
              <sin>
                <pi />
              </sin>
              <sin>
                <add>
                  <sub>
                    <mul>
                      <segment_id />
                      <const value="1.0765578011403223" />
                    </mul>
                    <sin>
                      <time />
                    </sin>
                  </sub>
                  <sin>
                    <sin>
                      <mul>
                        <mul>
                          <sub>
                            <adf />
                            <adf />
                          </sub>
                          <sin>
                            <segment_id />
                          </sin>
                        </mul>
                        <sin>
                          <sin>
                            <add>
                              <sub>
                                <sub>
                                  <const value="0.7578339336304099" />
                                  <const value="1.1557867046175128" />
                                </sub>
                                <sin>
                                  <lrf />
                                </sin>
                              </sub>
                              <sin>
                                <cos>
                                  <const value="0.1347888291499142" />
                                </cos>
                              </sin>
                            </add>
                          </sin>
                        </sin>
                      </mul>
                    </sin>
                  </sin>
                </add>
              </sin>
            </add>
          </mul>
        </add>
      </vertical>
    </genome>
  </entry>
</hall_of_fame>
