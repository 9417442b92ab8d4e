<?xml version="1.0" encoding="UTF-8"?>
<hall_of_fame version="1" size="10" aggregate="mean">
  <entry stage="2" rank="0" fitness="61.77251284564426" generation="31" index="195" scene="corridor" terrain="smooth" map_seed="1" trial_seeds="1663915517237686278">
    <genome version="2">
      <lrf orientation="205" range="97" threshold="51" />
      <horizontal>
        <add>
          <div>
            <sin>
              <time />
            </sin>
            <add>
              <cos>
                <div>
                  <add>
                    <lrf />
                    <const value="0.17561375547920077" />
                  </add>
                  <add>
                    <cos>
                      <segment_id />
                    </cos>
                    <sub>
                      <sin>
                        <sin>
                          <time />
                        </sin>
                      </sin>
                      <segment_id />
                    </sub>
                  </add>
                </div>
              </cos>
              <pi />
            </add>
          </div>
          <mul>
            <lrf />
            <div>
              <mul>
                <lrf />
                <div>
                  <add>
                    <lrf />
                    <const value="0.17561375547920077" />
                  </add>
                  <div>
                    <time />
                    <add>
                      <cos>
                        <segment_id />
                      </cos>
                      <mul>
                        <lrf />
                        <div>
                          <add>
                            <lrf />
                            <sin>
                              <time />
                            </sin>
                          </add>
                          <add>
                            <cos>
                              <segment_id />
                            </cos>
                            <sub>
                              <sin>
                                <sin>
                                  <time />
                                </sin>
                              </sin>
                              <segment_id />
                            </sub>
                          </add>
                        </div>
                      </mul>
                    </add>
                  </div>
                </div>
              </mul>
              <add>
                <sin>
                  <time />
                </sin>
                <sub>
                  <sin>
                    <div>
                      <sin>
                        <time />
                      </sin>
                      <add>
                        <cos>
                          <div>
                            <sin>
                              <time />
                            </sin>
                            <add>
                              <lrf />
                              <const value="0.17561375547920077" />
                            </add>
                          </div>
                        </cos>
                        <sin>
                          <time />
                        </sin>
                      </add>
                    </div>
                  </sin>
                  <segment_id />
                </sub>
              </add>
            </div>
          </mul>
        </add>
      </horizontal>
      <vertical>
        <add>
          <sin>
            <sub>
              <div>
                <pi />
                <segment_id />
              </div>
              <sub>
                <mul>
                  <segment_id />
                  <segment_id />
                </mul>
                <sub>
                  <div>
                    <const value="0.2828921675629146" />
                    <segment_id />
                  </div>
                  <add>
                    <pi />
                    <time />
                  </add>
                </sub>
              </sub>
            </sub>
          </sin>
          <mul>
            <lrf />
            <mul>
              <adf />
              <cos>
                <mul>
                  <mul>
                    <adf />
                    <time />
                  </mul>
                  <mul>
                    <sub>
                      <lrf />
                      <pi />
                    </sub>
                    <mul>
                      <add>
                        <time />
                        <lrf />
                      </add>
                      <sub>
                        <sin>
                          <sub>
                            <div>
                              <time />
                              <segment_id />
                            </div>
                            <sub>
                              <mul>
                                <segment_id />
                                <segment_id />
                              </mul>
                              <sub>
                                <div>
                                  <pi />
                                  <segment_id />
                                </div>
                                <sub>
                                  <mul>
                                    <segment_id />
                                    <segment_id />
                                  </mul>
                                  <sub>
                                    <div>
                                      <const value="0.2828921675629146" />
                                      <segment_id />
                                    </div>
                                    <add>
                                      <pi />
                                      <time />
                                    </add>
                                  </sub>
                                </sub>
                              </sub>
                            </sub>
                          </sub>
                        </sin>
                        <mul>
                          <lrf />
                          <div>
                            <segment_id />
                            <cos>
                              <add>
                                <mul>
                                  <adf />
                                  <lrf />
                                </mul>
                                <mul>
                                  <lrf />
                                  <div>
                                    <const value="1.30664269396572" />
                                    <cos>
                                      <mul>
                                        <add>
                                          <const value="0.3132112211722262" />
                                          <pi />
                                        </add>
                                        <div>
                                          <div>
                                            <const value="0.2828921675629146" />
                                            <segment_id />
                                          </div>
                                          <div>
                                            <sub>
                                              <time />
                                              <time />
                                            </sub>
                                            <div>
                                              <time />
                                              <lrf />
                                            </div>
                                          </div>
                                        </div>
                                      </mul>
                                    </cos>
                                  </div>
                                </mul>
                              </add>
                            </cos>
                          </div>
                        </mul>
                      </sub>
                    </mul>
                  </mul>
                </mul>
              </cos>
            </mul>
          </mul>
        </add>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="1" fitness="59.67424572128396" generation="3" index="199" scene="corridor" terrain="smooth" map_seed="1" trial_seeds="10191977309443243833">
    <genome version="2">
      <lrf orientation="205" range="131" threshold="160" />
      <horizontal>
        <add>
          <div>
            <sin>
              <time />
            </sin>
            <add>
              <cos>
                <div>
                  <sin>
                    <time />
                  </sin>
                  <add>
                    <segment_id />
                    <const value="1.7939984005330571" />
                  </add>
                </div>
              </cos>
              <pi />
            </add>
          </div>
          <mul>
            <lrf />
            <div>
              <div>
                <sin>
                  <time />
                </sin>
                <add>
                  <segment_id />
                  <pi />
                </add>
              </div>
              <add>
                <cos>
                  <segment_id />
                </cos>
                <sub>
                  <sin>
                    <mul>
                      <cos>
                        <lrf />
                      </cos>
                      <mul>
                        <lrf />
                        <pi />
                      </mul>
                    </mul>
                  </sin>
                  <segment_id />
                </sub>
              </add>
            </div>
          </mul>
        </add>
      </horizontal>
      <vertical>
        <add>
          <sin>
            <sub>
              <div>
                <pi />
                <segment_id />
              </div>
              <sub>
                <mul>
                  <segment_id />
                  <segment_id />
                </mul>
                <sub>
                  <div>
                    <const value="0.2828921675629146" />
                    <segment_id />
                  </div>
                  <add>
                    <pi />
                    <time />
                  </add>
                </sub>
              </sub>
            </sub>
          </sin>
          <mul>
            <lrf />
            <mul>
              <adf />
              <cos>
                <mul>
                  <mul>
                    <adf />
                    <time />
                  </mul>
                  <mul>
                    <sub>
                      <lrf />
                      <pi />
                    </sub>
                    <mul>
                      <add>
                        <time />
                        <lrf />
                      </add>
                      <mul>
                        <time />
                        <adf />
                      </mul>
                    </mul>
                  </mul>
                </mul>
              </cos>
            </mul>
          </mul>
        </add>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="2" fitness="59.45401613573774" generation="20" index="1" scene="corridor" terrain="smooth" map_seed="1" trial_seeds="14933685754025499836">
    <genome version="2">
      <lrf orientation="205" range="131" threshold="51" />
      <horizontal>
        <add>
          <div>
            <sin>
              <time />
            </sin>
            <add>
              <cos>
                <div>
                  <sin>
                    <time />
                  </sin>
                  <add>
                    <lrf />
                    <const value="0.17561375547920077" />
                  </add>
                </div>
              </cos>
              <pi />
            </add>
          </div>
          <mul>
            <lrf />
            <div>
              <add>
                <lrf />
                <sin>
                  <time />
                </sin>
              </add>
              <add>
                <cos>
                  <segment_id />
                </cos>
                <sub>
                  <sin>
                    <sub>
                      <sin>
                        <mul>
                          <cos>
                            <lrf />
                          </cos>
                          <segment_id />
                        </mul>
                      </sin>
                      <segment_id />
                    </sub>
                  </sin>
                  <segment_id />
                </sub>
              </add>
            </div>
          </mul>
        </add>
      </horizontal>
      <vertical>
        <add>
          <sin>
            <sub>
              <div>
                <pi />
                <segment_id />
              </div>
              <sub>
                <mul>
                  <segment_id />
                  <segment_id />
                </mul>
                <sub>
                  <div>
                    <const value="0.2828921675629146" />
                    <segment_id />
                  </div>
                  <add>
                    <pi />
                    <time />
                  </add>
                </sub>
              </sub>
            </sub>
          </sin>
          <mul>
            <lrf />
            <mul>
              <adf />
              <cos>
                <mul>
                  <mul>
                    <adf />
                    <time />
                  </mul>
                  <mul>
                    <sub>
                      <lrf />
                      <pi />
                    </sub>
                    <mul>
                      <add>
                        <time />
                        <lrf />
                      </add>
                      <sub>
                        <sin>
                          <sub>
                            <div>
                              <pi />
                              <segment_id />
                            </div>
                            <sub>
                              <mul>
                                <segment_id />
                                <segment_id />
                              </mul>
                              <sub>
                                <div>
                                  <const value="0.2828921675629146" />
                                  <segment_id />
                                </div>
                                <add>
                                  <pi />
                                  <time />
                                </add>
                              </sub>
                            </sub>
                          </sub>
                        </sin>
                        <mul>
                          <lrf />
                          <div>
                            <segment_id />
                            <cos>
                              <div>
                                <const value="0.2828921675629146" />
                                <segment_id />
                              </div>
                            </cos>
                          </div>
                        </mul>
                      </sub>
                    </mul>
                  </mul>
                </mul>
              </cos>
            </mul>
          </mul>
        </add>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="3" fitness="59.13090102547435" generation="26" index="5" scene="corridor" terrain="smooth" map_seed="1" trial_seeds="3594607704733612483">
    <genome version="2">
      <lrf orientation="205" range="131" threshold="31" />
      <horizontal>
        <add>
          <div>
            <sin>
              <time />
            </sin>
            <add>
              <cos>
                <time />
              </cos>
              <pi />
            </add>
          </div>
          <mul>
            <lrf />
            <div>
              <add>
                <lrf />
                <sin>
                  <sin>
                    <time />
                  </sin>
                </sin>
              </add>
              <add>
                <cos>
                  <segment_id />
                </cos>
                <sub>
                  <sin>
                    <sub>
                      <sin>
                        <mul>
                          <cos>
                            <lrf />
                          </cos>
                          <segment_id />
                        </mul>
                      </sin>
                      <segment_id />
                    </sub>
                  </sin>
                  <segment_id />
                </sub>
              </add>
            </div>
          </mul>
        </add>
      </horizontal>
      <vertical>
        <add>
          <sin>
            <sub>
              <div>
                <pi />
                <segment_id />
              </div>
              <sub>
                <mul>
                  <segment_id />
                  <segment_id />
                </mul>
                <sub>
                  <div>
                    <const value="0.2828921675629146" />
                    <segment_id />
                  </div>
                  <add>
                    <pi />
                    <time />
                  </add>
                </sub>
              </sub>
            </sub>
          </sin>
          <mul>
            <lrf />
            <mul>
              <adf />
              <cos>
                <mul>
                  <mul>
                    <adf />
                    <time />
                  </mul>
                  <mul>
                    <sub>
                      <lrf />
                      <pi />
                    </sub>
                    <mul>
                      <div>
                        <sub>
                          <time />
                          <time />
                        </sub>
                        <div>
                          <time />
                          <lrf />
                        </div>
                      </div>
                      <sub>
                        <sin>
                          <sub>
                            <div>
                              <pi />
                              <segment_id />
                            </div>
                            <sub>
                              <mul>
                                <segment_id />
                                <segment_id />
                              </mul>
                              <sub>
                                <div>
                                  <const value="0.2828921675629146" />
                                  <segment_id />
                                </div>
                                <add>
                                  <pi />
                                  <time />
                                </add>
                              </sub>
                            </sub>
                          </sub>
                        </sin>
                        <mul>
                          <lrf />
                          <div>
                            <segment_id />
                            <cos>
                              <add>
                                <mul>
                                  <adf />
                                  <lrf />
                                </mul>
                                <mul>
                                  <lrf />
                                  <div>
                                    <const value="1.30664269396572" />
                                    <cos>
                                      <mul>
                                        <add>
                                          <const value="0.3132112211722262" />
                                          <pi />
                                        </add>
                                        <div>
                                          <div>
                                            <const value="1.2143356737334083" />
                                            <time />
                                          </div>
                                          <div>
                                            <sub>
                                              <time />
                                              <time />
                                            </sub>
                                            <div>
                                              <time />
                                              <lrf />
                                            </div>
                                          </div>
                                        </div>
                                      </mul>
                                    </cos>
                                  </div>
                                </mul>
                              </add>
                            </cos>
                          </div>
                        </mul>
                      </sub>
                    </mul>
                  </mul>
                </mul>
              </cos>
            </mul>
          </mul>
        </add>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="4" fitness="58.54033545456257" generation="18" index="81" scene="corridor" terrain="smooth" map_seed="1" trial_seeds="11852547077453599588">
    <genome version="2">
      <lrf orientation="205" range="35" threshold="125" />
      <horizontal>
        <add>
          <div>
            <sin>
              <time />
            </sin>
            <add>
              <cos>
                <sin>
                  <div>
                    <pi />
                    <add>
                      <mul>
                        <time />
                        <pi />
                      </mul>
                      <add>
                        <segment_id />
                        <const value="1.7939984005330571" />
                      </add>
                    </add>
                  </div>
                </sin>
              </cos>
              <pi />
            </add>
          </div>
          <mul>
            <lrf />
            <div>
              <add>
                <lrf />
                <const value="0.17561375547920077" />
              </add>
              <add>
                <add>
                  <cos>
                    <segment_id />
                  </cos>
                  <sub>
                    <sin>
                      <mul>
                        <cos>
                          <lrf />
                        </cos>
                        <segment_id />
                      </mul>
                    </sin>
                    <segment_id />
                  </sub>
                </add>
                <sub>
                  <sin>
                    <mul>
                      <cos>
                        <lrf />
                      </cos>
                      <cos>
                        <div>
                          <sin>
                            <time />
                          </sin>
                          <add>
                            <segment_id />
                            <const value="1.7939984005330571" />
                          </add>
                        </div>
                      </cos>
                    </mul>
                  </sin>
                  <segment_id />
                </sub>
              </add>
            </div>
          </mul>
        </add>
      </horizontal>
      <vertical>
        <add>
          <sin>
            <sub>
              <div>
                <pi />
                <segment_id />
              </div>
              <sub>
                <mul>
                  <segment_id />
                  <segment_id />
                </mul>
                <sub>
                  <div>
                    <const value="0.2828921675629146" />
                    <segment_id />
                  </div>
                  <add>
                    <pi />
                    <time />
                  </add>
                </sub>
              </sub>
            </sub>
          </sin>
          <mul>
            <lrf />
            <mul>
              <adf />
              <cos>
                <mul>
                  <mul>
                    <adf />
                    <time />
                  </mul>
                  <mul>
                    <add>
                      <time />
                      <lrf />
                    </add>
                    <mul>
                      <add>
                        <time />
                        <lrf />
                      </add>
                      <sub>
                        <sin>
                          <sub>
                            <div>
                              <pi />
                              <segment_id />
                            </div>
                            <sub>
                              <mul>
                                <segment_id />
                                <segment_id />
                              </mul>
                              <sub>
                                <div>
                                  <const value="0.2828921675629146" />
                                  <segment_id />
                                </div>
                                <mul>
                                  <mul>
                                    <adf />
                                    <time />
                                  </mul>
                                  <mul>
                                    <sub>
                                      <lrf />
                                      <pi />
                                    </sub>
                                    <mul>
                                      <add>
                                        <time />
                                        <lrf />
                                      </add>
                                      <mul>
                                        <time />
                                        <adf />
                                      </mul>
                                    </mul>
                                  </mul>
                                </mul>
                              </sub>
                            </sub>
                          </sub>
                        </sin>
                        <mul>
                          <lrf />
                          <add>
                            <pi />
                            <pi />
                          </add>
                        </mul>
                      </sub>
                    </mul>
                  </mul>
                </mul>
              </cos>
            </mul>
          </mul>
        </add>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="5" fitness="58.28552698368333" generation="22" index="50" scene="corridor" terrain="smooth" map_seed="1" trial_seeds="6841179629548962285">
    <genome version="2">
      <lrf orientation="205" range="97" threshold="29" />
      <horizontal>
        <add>
          <div>
            <sin>
              <time />
            </sin>
            <add>
              <cos>
                <div>
                  <add>
                    <lrf />
                    <const value="0.17561375547920077" />
                  </add>
                  <add>
                    <cos>
                      <segment_id />
                    </cos>
                    <sub>
                      <sin>
                        <sin>
                          <time />
                        </sin>
                      </sin>
                      <segment_id />
                    </sub>
                  </add>
                </div>
              </cos>
              <pi />
            </add>
          </div>
          <mul>
            <lrf />
            <div>
              <mul>
                <lrf />
                <div>
                  <add>
                    <lrf />
                    <const value="0.17561375547920077" />
                  </add>
                  <div>
                    <time />
                    <add>
                      <cos>
                        <segment_id />
                      </cos>
                      <sub>
                        <sin>
                          <sin>
                            <time />
                          </sin>
                        </sin>
                        <segment_id />
                      </sub>
                    </add>
                  </div>
                </div>
              </mul>
              <add>
                <cos>
                  <segment_id />
                </cos>
                <sub>
                  <sin>
                    <div>
                      <sin>
                        <time />
                      </sin>
                      <add>
                        <cos>
                          <div>
                            <sin>
                              <time />
                            </sin>
                            <add>
                              <lrf />
                              <const value="0.17561375547920077" />
                            </add>
                          </div>
                        </cos>
                        <pi />
                      </add>
                    </div>
                  </sin>
                  <segment_id />
                </sub>
              </add>
            </div>
          </mul>
        </add>
      </horizontal>
      <vertical>
        <add>
          <sin>
            <sub>
              <div>
                <pi />
                <segment_id />
              </div>
              <sub>
                <mul>
                  <segment_id />
                  <segment_id />
                </mul>
                <sub>
                  <div>
                    <const value="0.2828921675629146" />
                    <segment_id />
                  </div>
                  <add>
                    <pi />
                    <time />
                  </add>
                </sub>
              </sub>
            </sub>
          </sin>
          <mul>
            <lrf />
            <mul>
              <adf />
              <cos>
                <mul>
                  <mul>
                    <adf />
                    <time />
                  </mul>
                  <mul>
                    <sub>
                      <lrf />
                      <pi />
                    </sub>
                    <mul>
                      <add>
                        <time />
                        <lrf />
                      </add>
                      <sub>
                        <sin>
                          <sub>
                            <div>
                              <time />
                              <segment_id />
                            </div>
                            <sub>
                              <mul>
                                <segment_id />
                                <segment_id />
                              </mul>
                              <sub>
                                <div>
                                  <pi />
                                  <segment_id />
                                </div>
                                <sub>
                                  <mul>
                                    <segment_id />
                                    <segment_id />
                                  </mul>
                                  <sub>
                                    <div>
                                      <const value="0.2828921675629146" />
                                      <segment_id />
                                    </div>
                                    <add>
                                      <pi />
                                      <time />
                                    </add>
                                  </sub>
                                </sub>
                              </sub>
                            </sub>
                          </sub>
                        </sin>
                        <mul>
                          <lrf />
                          <div>
                            <segment_id />
                            <cos>
                              <add>
                                <mul>
                                  <adf />
                                  <lrf />
                                </mul>
                                <mul>
                                  <lrf />
                                  <div>
                                    <const value="1.30664269396572" />
                                    <cos>
                                      <mul>
                                        <add>
                                          <const value="0.3132112211722262" />
                                          <pi />
                                        </add>
                                        <div>
                                          <div>
                                            <const value="0.2828921675629146" />
                                            <segment_id />
                                          </div>
                                          <div>
                                            <sub>
                                              <time />
                                              <time />
                                            </sub>
                                            <div>
                                              <time />
                                              <lrf />
                                            </div>
                                          </div>
                                        </div>
                                      </mul>
                                    </cos>
                                  </div>
                                </mul>
                              </add>
                            </cos>
                          </div>
                        </mul>
                      </sub>
                    </mul>
                  </mul>
                </mul>
              </cos>
            </mul>
          </mul>
        </add>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="6" fitness="57.301548108397775" generation="27" index="14" scene="corridor" terrain="smooth" map_seed="1" trial_seeds="10074465308696429734">
    <genome version="2">
      <lrf orientation="205" range="97" threshold="51" />
      <horizontal>
        <add>
          <div>
            <sin>
              <time />
            </sin>
            <add>
              <cos>
                <div>
                  <add>
                    <lrf />
                    <const value="0.17561375547920077" />
                  </add>
                  <add>
                    <cos>
                      <segment_id />
                    </cos>
                    <sub>
                      <sin>
                        <sin>
                          <time />
                        </sin>
                      </sin>
                      <segment_id />
                    </sub>
                  </add>
                </div>
              </cos>
              <pi />
            </add>
          </div>
          <mul>
            <lrf />
            <div>
              <mul>
                <lrf />
                <div>
                  <add>
                    <lrf />
                    <const value="0.17561375547920077" />
                  </add>
                  <div>
                    <time />
                    <add>
                      <cos>
                        <segment_id />
                      </cos>
                      <mul>
                        <lrf />
                        <div>
                          <add>
                            <lrf />
                            <sin>
                              <time />
                            </sin>
                          </add>
                          <add>
                            <cos>
                              <segment_id />
                            </cos>
                            <sub>
                              <sin>
                                <mul>
                                  <cos>
                                    <lrf />
                                  </cos>
                                  <sub>
                                    <sin>
                                      <mul>
                                        <cos>
                                          <lrf />
                                        </cos>
                                        <segment_id />
                                      </mul>
                                    </sin>
                                    <segment_id />
                                  </sub>
                                </mul>
                              </sin>
                              <segment_id />
                            </sub>
                          </add>
                        </div>
                      </mul>
                    </add>
                  </div>
                </div>
              </mul>
              <add>
                <cos>
                  <segment_id />
                </cos>
                <sub>
                  <sin>
                    <div>
                      <sin>
                        <time />
                      </sin>
                      <add>
                        <cos>
                          <div>
                            <sin>
                              <time />
                            </sin>
                            <add>
                              <lrf />
                              <const value="0.17561375547920077" />
                            </add>
                          </div>
                        </cos>
                        <pi />
                      </add>
                    </div>
                  </sin>
                  <segment_id />
                </sub>
              </add>
            </div>
          </mul>
        </add>
      </horizontal>
      <vertical>
        <add>
          <sin>
            <sub>
              <div>
                <pi />
                <segment_id />
              </div>
              <sub>
                <mul>
                  <segment_id />
                  <segment_id />
                </mul>
                <sub>
                  <div>
                    <const value="0.2828921675629146" />
                    <segment_id />
                  </div>
                  <add>
                    <pi />
                    <time />
                  </add>
                </sub>
              </sub>
            </sub>
          </sin>
          <mul>
            <lrf />
            <mul>
              <adf />
              <cos>
                <mul>
                  <mul>
                    <adf />
                    <time />
                  </mul>
                  <mul>
                    <sub>
                      <lrf />
                      <pi />
                    </sub>
                    <mul>
                      <add>
                        <time />
                        <lrf />
                      </add>
                      <sub>
                        <sin>
                          <sub>
                            <div>
                              <time />
                              <segment_id />
                            </div>
                            <sub>
                              <mul>
                                <segment_id />
                                <segment_id />
                              </mul>
                              <sub>
                                <div>
                                  <pi />
                                  <segment_id />
                                </div>
                                <sub>
                                  <mul>
                                    <segment_id />
                                    <segment_id />
                                  </mul>
                                  <sub>
                                    <div>
                                      <const value="0.2828921675629146" />
                                      <segment_id />
                                    </div>
                                    <add>
                                      <pi />
                                      <time />
                                    </add>
                                  </sub>
                                </sub>
                              </sub>
                            </sub>
                          </sub>
                        </sin>
                        <mul>
                          <lrf />
                          <div>
                            <segment_id />
                            <cos>
                              <add>
                                <mul>
                                  <adf />
                                  <lrf />
                                </mul>
                                <mul>
                                  <lrf />
                                  <div>
                                    <const value="1.30664269396572" />
                                    <cos>
                                      <mul>
                                        <add>
                                          <const value="0.3132112211722262" />
                                          <pi />
                                        </add>
                                        <div>
                                          <div>
                                            <const value="0.2828921675629146" />
                                            <segment_id />
                                          </div>
                                          <div>
                                            <sub>
                                              <time />
                                              <time />
                                            </sub>
                                            <div>
                                              <time />
                                              <lrf />
                                            </div>
                                          </div>
                                        </div>
                                      </mul>
                                    </cos>
                                  </div>
                                </mul>
                              </add>
                            </cos>
                          </div>
                        </mul>
                      </sub>
                    </mul>
                  </mul>
                </mul>
              </cos>
            </mul>
          </mul>
        </add>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="7" fitness="56.60090792863708" generation="17" index="71" scene="corridor" terrain="smooth" map_seed="1" trial_seeds="15592064677742225849">
    <genome version="2">
      <lrf orientation="205" range="35" threshold="125" />
      <horizontal>
        <add>
          <div>
            <sin>
              <time />
            </sin>
            <add>
              <cos>
                <sin>
                  <div>
                    <pi />
                    <add>
                      <mul>
                        <time />
                        <pi />
                      </mul>
                      <add>
                        <segment_id />
                        <const value="1.7939984005330571" />
                      </add>
                    </add>
                  </div>
                </sin>
              </cos>
              <pi />
            </add>
          </div>
          <mul>
            <lrf />
            <div>
              <add>
                <lrf />
                <const value="0.17561375547920077" />
              </add>
              <add>
                <add>
                  <cos>
                    <segment_id />
                  </cos>
                  <sub>
                    <sin>
                      <mul>
                        <cos>
                          <lrf />
                        </cos>
                        <segment_id />
                      </mul>
                    </sin>
                    <segment_id />
                  </sub>
                </add>
                <sub>
                  <sin>
                    <mul>
                      <cos>
                        <lrf />
                      </cos>
                      <cos>
                        <div>
                          <sin>
                            <time />
                          </sin>
                          <add>
                            <segment_id />
                            <const value="1.7939984005330571" />
                          </add>
                        </div>
                      </cos>
                    </mul>
                  </sin>
                  <segment_id />
                </sub>
              </add>
            </div>
          </mul>
        </add>
      </horizontal>
      <vertical>
        <add>
          <sin>
            <sub>
              <div>
                <pi />
                <segment_id />
              </div>
              <sub>
                <mul>
                  <segment_id />
                  <segment_id />
                </mul>
                <sub>
                  <div>
                    <const value="0.2828921675629146" />
                    <segment_id />
                  </div>
                  <add>
                    <pi />
                    <time />
                  </add>
                </sub>
              </sub>
            </sub>
          </sin>
          <mul>
            <lrf />
            <mul>
              <adf />
              <cos>
                <mul>
                  <mul>
                    <adf />
                    <time />
                  </mul>
                  <mul>
                    <sub>
                      <lrf />
                      <pi />
                    </sub>
                    <mul>
                      <add>
                        <time />
                        <lrf />
                      </add>
                      <sub>
                        <sin>
                          <sub>
                            <div>
                              <pi />
                              <segment_id />
                            </div>
                            <sub>
                              <mul>
                                <segment_id />
                                <segment_id />
                              </mul>
                              <sub>
                                <div>
                                  <const value="0.2828921675629146" />
                                  <segment_id />
                                </div>
                                <mul>
                                  <mul>
                                    <adf />
                                    <time />
                                  </mul>
                                  <mul>
                                    <sub>
                                      <lrf />
                                      <pi />
                                    </sub>
                                    <mul>
                                      <add>
                                        <time />
                                        <lrf />
                                      </add>
                                      <mul>
                                        <time />
                                        <adf />
                                      </mul>
                                    </mul>
                                  </mul>
                                </mul>
                              </sub>
                            </sub>
                          </sub>
                        </sin>
                        <mul>
                          <lrf />
                          <add>
                            <pi />
                            <pi />
                          </add>
                        </mul>
                      </sub>
                    </mul>
                  </mul>
                </mul>
              </cos>
            </mul>
          </mul>
        </add>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="8" fitness="56.541324493065474" generation="26" index="182" scene="corridor" terrain="smooth" map_seed="1" trial_seeds="3594607704733612483">
    <genome version="2">
      <lrf orientation="205" range="150" threshold="51" />
      <horizontal>
        <add>
          <div>
            <sin>
              <time />
            </sin>
            <add>
              <cos>
                <div>
                  <sin>
                    <time />
                  </sin>
                  <add>
                    <lrf />
                    <const value="0.17561375547920077" />
                  </add>
                </div>
              </cos>
              <pi />
            </add>
          </div>
          <mul>
            <lrf />
            <div>
              <add>
                <lrf />
                <sin>
                  <time />
                </sin>
              </add>
              <add>
                <cos>
                  <segment_id />
                </cos>
                <sub>
                  <sin>
                    <add>
                      <sin>
                        <time />
                      </sin>
                      <pi />
                    </add>
                  </sin>
                  <segment_id />
                </sub>
              </add>
            </div>
          </mul>
        </add>
      </horizontal>
      <vertical>
        <add>
          <sin>
            <sub>
              <div>
                <pi />
                <segment_id />
              </div>
              <sub>
                <mul>
                  <segment_id />
                  <segment_id />
                </mul>
                <sub>
                  <div>
                    <const value="0.2828921675629146" />
                    <segment_id />
                  </div>
                  <add>
                    <pi />
                    <time />
                  </add>
                </sub>
              </sub>
            </sub>
          </sin>
          <mul>
            <lrf />
            <mul>
              <adf />
              <cos>
                <mul>
                  <mul>
                    <adf />
                    <time />
                  </mul>
                  <mul>
                    <sub>
                      <lrf />
                      <pi />
                    </sub>
                    <mul>
                      <div>
                        <sub>
                          <time />
                          <time />
                        </sub>
                        <div>
                          <time />
                          <lrf />
                        </div>
                      </div>
                      <sub>
                        <sin>
                          <sub>
                            <div>
                              <pi />
                              <segment_id />
                            </div>
                            <sub>
                              <lrf />
                              <pi />
                            </sub>
                          </sub>
                        </sin>
                        <mul>
                          <lrf />
                          <div>
                            <segment_id />
                            <cos>
                              <add>
                                <mul>
                                  <adf />
                                  <lrf />
                                </mul>
                                <mul>
                                  <lrf />
                                  <div>
                                    <pi />
                                    <segment_id />
                                  </div>
                                </mul>
                              </add>
                            </cos>
                          </div>
                        </mul>
                      </sub>
                    </mul>
                  </mul>
                </mul>
              </cos>
            </mul>
          </mul>
        </add>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="9" fitness="56.05877660498881" generation="22" index="21" scene="corridor" terrain="smooth" map_seed="1" trial_seeds="6841179629548962285">
    <genome version="2">
      <lrf orientation="205" range="97" threshold="29" />
      <horizontal>
        <add>
          <div>
            <sin>
              <time />
            </sin>
            <add>
              <cos>
                <div>
                  <add>
                    <lrf />
                    <const value="0.17561375547920077" />
                  </add>
                  <add>
                    <cos>
                      <segment_id />
                    </cos>
                    <sub>
                      <sin>
                        <cos>
                          <segment_id />
                        </cos>
                      </sin>
                      <segment_id />
                    </sub>
                  </add>
                </div>
              </cos>
              <pi />
            </add>
          </div>
          <mul>
            <lrf />
            <div>
              <mul>
                <lrf />
                <div>
                  <add>
                    <lrf />
                    <const value="0.17561375547920077" />
                  </add>
                  <div>
                    <time />
                    <add>
                      <cos>
                        <segment_id />
                      </cos>
                      <sub>
                        <sin>
                          <cos>
                            <segment_id />
                          </cos>
                        </sin>
                        <segment_id />
                      </sub>
                    </add>
                  </div>
                </div>
              </mul>
              <add>
                <cos>
                  <segment_id />
                </cos>
                <sub>
                  <sin>
                    <div>
                      <sin>
                        <time />
                      </sin>
                      <add>
                        <segment_id />
                        <const value="1.7939984005330571" />
                      </add>
                    </div>
                  </sin>
                  <segment_id />
                </sub>
              </add>
            </div>
          </mul>
        </add>
      </horizontal>
      <vertical>
        <add>
          <sin>
            <sub>
              <div>
                <pi />
                <segment_id />
              </div>
              <sub>
                <mul>
                  <segment_id />
                  <segment_id />
                </mul>
                <sub>
                  <div>
                    <const value="0.2828921675629146" />
                    <segment_id />
                  </div>
                  <add>
                    <pi />
                    <time />
                  </add>
                </sub>
              </sub>
            </sub>
          </sin>
          <mul>
            <lrf />
            <mul>
              <adf />
              <cos>
                <mul>
                  <mul>
                    <adf />
                    <time />
                  </mul>
                  <mul>
                    <sub>
                      <lrf />
                      <pi />
                    </sub>
                    <mul>
                      <add>
                        <time />
                        <lrf />
                      </add>
                      <sub>
                        <sin>
                          <sub>
                            <div>
                              <time />
                              <segment_id />
                            </div>
                            <sub>
                              <mul>
                                <segment_id />
                                <segment_id />
                              </mul>
                              <sub>
                                <div>
                                  <pi />
                                  <segment_id />
                                </div>
                                <sub>
                                  <mul>
                                    <segment_id />
                                    <segment_id />
                                  </mul>
                                  <sub>
                                    <div>
                                      <const value="0.2828921675629146" />
                                      <segment_id />
                                    </div>
                                    <add>
                                      <pi />
                                      <time />
                                    </add>
                                  </sub>
                                </sub>
                              </sub>
                            </sub>
                          </sub>
                        </sin>
                        <mul>
                          <lrf />
                          <div>
                            <segment_id />
                            <cos>
                              <add>
                                <mul>
                                  <adf />
                                  <lrf />
                                </mul>
                                <mul>
                                  <lrf />
                                  <div>
                                    <const value="1.30664269396572" />
                                    <cos>
                                      <mul>
                                        <add>
                                          <const value="0.3132112211722262" />
                                          <pi />
                                        </add>
                                        <div>
                                          <div>
                                            <const value="0.2828921675629146" />
                                            <segment_id />
                                          </div>
                                          <div>
                                            <sub>
                                              <time />
                                              <time />
                                            </sub>
                                            <div>
                                              <time />
                                              <lrf />
                                            </div>
                                          </div>
                                        </div>
                                      </mul>
                                    </cos>
                                  </div>
                                </mul>
                              </add>
                            </cos>
                          </div>
                        </mul>
                      </sub>
                    </mul>
                  </mul>
                </mul>
              </cos>
            </mul>
          </mul>
        </add>
      </vertical>
    </genome>
  </entry>
</hall_of_fame>
