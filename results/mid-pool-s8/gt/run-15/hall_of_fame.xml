<?xml version="1.0" encoding="UTF-8"?>
<hall_of_fame version="1" size="10" aggregate="mean">
  <entry stage="2" rank="0" fitness="89.17920584199496" generation="18" index="37" scene="corridor" terrain="rough" map_seed="8005817550513499037" trial_seeds="12402386070403541517">
    <genome version="2">
      <lrf orientation="39" range="147" threshold="237" />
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
                    <sin>
                      <sin>
                        <segment_id />
                      </sin>
                    </sin>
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
            <sub>
              <mul>
                <lrf />
                <const value="0.14136234395546232" />
              </mul>
              <sub>
                <cos>
                  <segment_id />
                </cos>
                <mul>
                  <add>
                    <cos>
                      <cos>
                        <pi />
                      </cos>
                    </cos>
                    <sin>
                      <segment_id />
                    </sin>
                  </add>
                  <mul>
                    <cos>
                      <const value="0.26348121021113613" />
                    </cos>
                    <sin>
                      <segment_id />
                    </sin>
                  </mul>
                </mul>
              </sub>
            </sub>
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
                  <sin>
                    <sin>
                      <mul>
                        <div>
                          <div>
                            <mul>
                              <div>
                                <adf />
                                <const value="1.4405357462546489" />
                              </div>
                              <sin>
                                <segment_id />
                              </sin>
                            </mul>
                            <sin>
                              <sin>
                                <div>
                                  <div>
                                    <div>
                                      <lrf />
                                      <const value="0.8216209663693765" />
                                    </div>
                                    <sin>
                                      <adf />
                                    </sin>
                                  </div>
                                  <sin>
                                    <sin>
                                      <mul>
                                        <div>
                                          <sub>
                                            <pi />
                                            <lrf />
                                          </sub>
                                          <sin>
                                            <lrf />
                                          </sin>
                                        </div>
                                        <sin>
                                          <cos>
                                            <lrf />
                                          </cos>
                                        </sin>
                                      </mul>
                                    </sin>
                                  </sin>
                                </div>
                              </sin>
                            </sin>
                          </div>
                          <sin>
                            <lrf />
                          </sin>
                        </div>
                        <sin>
                          <cos>
                            <lrf />
                          </cos>
                        </sin>
                      </mul>
                    </sin>
                  </sin>
                </cos>
              </cos>
            </sub>
          </cos>
          <mul>
            <lrf />
            <add>
              <time />
              <sin>
                <sin>
                  <segment_id />
                </sin>
              </sin>
            </add>
          </mul>
        </add>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="1" fitness="85.53072710440094" generation="10" index="35" scene="corridor" terrain="rough" map_seed="7424326146584453474" trial_seeds="16089946250661828712">
    <genome version="2">
      <lrf orientation="39" range="83" threshold="237" />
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
                    <sin>
                      <sin>
                        <segment_id />
                      </sin>
                    </sin>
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
            <sub>
              <mul>
                <lrf />
                <const value="0.14136234395546232" />
              </mul>
              <sub>
                <cos>
                  <segment_id />
                </cos>
                <mul>
                  <cos>
                    <mul>
                      <time />
                      <time />
                    </mul>
                  </cos>
                  <mul>
                    <cos>
                      <const value="0.26348121021113613" />
                    </cos>
                    <sin>
                      <segment_id />
                    </sin>
                  </mul>
                </mul>
              </sub>
            </sub>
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
                          <sin>
                            <pi />
                          </sin>
                          <cos>
                            <sin>
                              <time />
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
              <time />
              <sin>
                <div>
                  <mul>
                    <div>
                      <adf />
                      <const value="1.4405357462546489" />
                    </div>
                    <sin>
                      <segment_id />
                    </sin>
                  </mul>
                  <sin>
                    <sin>
                      <div>
                        <div>
                          <div>
                            <lrf />
                            <const value="0.8216209663693765" />
                          </div>
                          <sin>
                            <adf />
                          </sin>
                        </div>
                        <sin>
                          <sin>
                            <mul>
                              <div>
                                <sub>
                                  <pi />
                                  <lrf />
                                </sub>
                                <sin>
                                  <lrf />
                                </sin>
                              </div>
                              <sin>
                                <cos>
                                  <lrf />
                                </cos>
                              </sin>
                            </mul>
                          </sin>
                        </sin>
                      </div>
                    </sin>
                  </sin>
                </div>
              </sin>
            </add>
          </mul>
        </add>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="2" fitness="84.98747747657694" generation="10" index="49" scene="corridor" terrain="rough" map_seed="7424326146584453474" trial_seeds="16089946250661828712">
    <genome version="2">
      <lrf orientation="224" range="101" threshold="149" />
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
            <div>
              <mul>
                <time />
                <time />
              </mul>
              <sub>
                <cos>
                  <const value="0.3924624210162244" />
                </cos>
                <add>
                  <cos>
                    <cos>
                      <pi />
                    </cos>
                  </cos>
                  <mul>
                    <cos>
                      <time />
                    </cos>
                    <cos>
                      <cos>
                        <pi />
                      </cos>
                    </cos>
                  </mul>
                </add>
              </sub>
            </div>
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
                    <cos>
                      <sub>
                        <add>
                          <sin>
                            <sin>
                              <segment_id />
                            </sin>
                          </sin>
                          <div>
                            <segment_id />
                            <cos>
                              <cos>
                                <adf />
                              </cos>
                            </cos>
                          </div>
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
              <segment_id />
              <sin>
                <add>
                  <mul>
                    <div>
                      <pi />
                      <lrf />
                    </div>
                    <sin>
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
                                  <sin>
                                    <pi />
                                  </sin>
                                  <cos>
                                    <sin>
                                      <time />
                                    </sin>
                                  </cos>
                                </sub>
                              </cos>
                            </cos>
                          </sub>
                        </cos>
                      </cos>
                    </sin>
                  </mul>
                  <sin>
                    <sin>
                      <div>
                        <div>
                          <mul>
                            <lrf />
                            <const value="1.3591085148188533" />
                          </mul>
                          <sin>
                            <segment_id />
                          </sin>
                        </div>
                        <sin>
                          <sin>
                            <div>
                              <div>
                                <mul>
                                  <adf />
                                  <pi />
                                </mul>
                                <sin>
                                  <time />
                                </sin>
                              </div>
                              <sin>
                                <cos>
                                  <adf />
                                </cos>
                              </sin>
                            </div>
                          </sin>
                        </sin>
                      </div>
                    </sin>
                  </sin>
                </add>
              </sin>
            </sub>
          </mul>
        </sub>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="3" fitness="83.53268129372148" generation="9" index="49" scene="corridor" terrain="rough" map_seed="4155143171908231264" trial_seeds="14103886420385857100">
    <genome version="2">
      <lrf orientation="39" range="147" threshold="149" />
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
                    <sin>
                      <sin>
                        <segment_id />
                      </sin>
                    </sin>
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
            <sub>
              <mul>
                <lrf />
                <const value="0.14136234395546232" />
              </mul>
              <sub>
                <cos>
                  <segment_id />
                </cos>
                <mul>
                  <cos>
                    <mul>
                      <cos>
                        <lrf />
                      </cos>
                      <sin>
                        <lrf />
                      </sin>
                    </mul>
                  </cos>
                  <mul>
                    <cos>
                      <const value="0.26348121021113613" />
                    </cos>
                    <sin>
                      <segment_id />
                    </sin>
                  </mul>
                </mul>
              </sub>
            </sub>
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
            <add>
              <time />
              <sin>
                <div>
                  <mul>
                    <div>
                      <adf />
                      <const value="1.4405357462546489" />
                    </div>
                    <sin>
                      <segment_id />
                    </sin>
                  </mul>
                  <sin>
                    <sin>
                      <div>
                        <div>
                          <div>
                            <lrf />
                            <const value="0.8216209663693765" />
                          </div>
                          <sin>
                            <adf />
                          </sin>
                        </div>
                        <sin>
                          <sin>
                            <mul>
                              <div>
                                <sub>
                                  <pi />
                                  <lrf />
                                </sub>
                                <sin>
                                  <lrf />
                                </sin>
                              </div>
                              <sin>
                                <cos>
                                  <lrf />
                                </cos>
                              </sin>
                            </mul>
                          </sin>
                        </sin>
                      </div>
                    </sin>
                  </sin>
                </div>
              </sin>
            </add>
          </mul>
        </add>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="4" fitness="83.49700897498525" generation="19" index="12" scene="corridor" terrain="rough" map_seed="3019617764108069795" trial_seeds="6100572341260870250">
    <genome version="2">
      <lrf orientation="39" range="58" threshold="150" />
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
                    <sin>
                      <mul>
                        <cos>
                          <mul>
                            <time />
                            <time />
                          </mul>
                        </cos>
                        <mul>
                          <cos>
                            <const value="0.26348121021113613" />
                          </cos>
                          <sin>
                            <segment_id />
                          </sin>
                        </mul>
                      </mul>
                    </sin>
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
            <sub>
              <mul>
                <lrf />
                <const value="0.14136234395546232" />
              </mul>
              <sub>
                <cos>
                  <segment_id />
                </cos>
                <mul>
                  <cos>
                    <mul>
                      <cos>
                        <lrf />
                      </cos>
                      <sin>
                        <lrf />
                      </sin>
                    </mul>
                  </cos>
                  <mul>
                    <cos>
                      <cos>
                        <const value="1.598750241797609" />
                      </cos>
                    </cos>
                    <sin>
                      <segment_id />
                    </sin>
                  </mul>
                </mul>
              </sub>
            </sub>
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
                  <add>
                    <time />
                    <segment_id />
                  </add>
                </cos>
              </cos>
            </sub>
          </cos>
          <mul>
            <lrf />
            <add>
              <time />
              <sin>
                <div>
                  <mul>
                    <div>
                      <adf />
                      <const value="1.4405357462546489" />
                    </div>
                    <sin>
                      <segment_id />
                    </sin>
                  </mul>
                  <sin>
                    <sin>
                      <div>
                        <div>
                          <div>
                            <lrf />
                            <const value="0.8216209663693765" />
                          </div>
                          <sin>
                            <adf />
                          </sin>
                        </div>
                        <sin>
                          <sin>
                            <mul>
                              <div>
                                <sub>
                                  <pi />
                                  <lrf />
                                </sub>
                                <sin>
                                  <lrf />
                                </sin>
                              </div>
                              <sin>
                                <cos>
                                  <lrf />
                                </cos>
                              </sin>
                            </mul>
                          </sin>
                        </sin>
                      </div>
                    </sin>
                  </sin>
                </div>
              </sin>
            </add>
          </mul>
        </add>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="5" fitness="83.39809037037581" generation="16" index="9" scene="corridor" terrain="rough" map_seed="3967248845112326853" trial_seeds="4698223711254895363">
    <genome version="2">
      <lrf orientation="39" range="83" threshold="149" />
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
                    <sin>
                      <sin>
                        <segment_id />
                      </sin>
                    </sin>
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
            <sub>
              <mul>
                <lrf />
                <const value="0.14136234395546232" />
              </mul>
              <sub>
                <cos>
                  <segment_id />
                </cos>
                <mul>
                  <cos>
                    <segment_id />
                  </cos>
                  <mul>
                    <cos>
                      <const value="0.26348121021113613" />
                    </cos>
                    <sin>
                      <segment_id />
                    </sin>
                  </mul>
                </mul>
              </sub>
            </sub>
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
                          <sin>
                            <pi />
                          </sin>
                          <cos>
                            <sin>
                              <time />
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
              <time />
              <sin>
                <div>
                  <mul>
                    <div>
                      <adf />
                      <const value="1.4405357462546489" />
                    </div>
                    <sin>
                      <segment_id />
                    </sin>
                  </mul>
                  <sin>
                    <sin>
                      <div>
                        <div>
                          <div>
                            <lrf />
                            <const value="0.8216209663693765" />
                          </div>
                          <sin>
                            <adf />
                          </sin>
                        </div>
                        <sin>
                          <mul>
                            <div>
                              <sub>
                                <pi />
                                <lrf />
                              </sub>
                              <sin>
                                <lrf />
                              </sin>
                            </div>
                            <sin>
                              <cos>
                                <lrf />
                              </cos>
                            </sin>
                          </mul>
                        </sin>
                      </div>
                    </sin>
                  </sin>
                </div>
              </sin>
            </add>
          </mul>
        </add>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="6" fitness="83.16207626710528" generation="19" index="1" scene="corridor" terrain="rough" map_seed="3019617764108069795" trial_seeds="6100572341260870250">
    <genome version="2">
      <lrf orientation="39" range="58" threshold="150" />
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
                    <sin>
                      <sin>
                        <segment_id />
                      </sin>
                    </sin>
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
            <sub>
              <mul>
                <lrf />
                <const value="0.14136234395546232" />
              </mul>
              <sub>
                <cos>
                  <segment_id />
                </cos>
                <mul>
                  <cos>
                    <mul>
                      <cos>
                        <lrf />
                      </cos>
                      <sin>
                        <lrf />
                      </sin>
                    </mul>
                  </cos>
                  <mul>
                    <cos>
                      <cos>
                        <const value="1.598750241797609" />
                      </cos>
                    </cos>
                    <sin>
                      <segment_id />
                    </sin>
                  </mul>
                </mul>
              </sub>
            </sub>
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
                  <add>
                    <time />
                    <segment_id />
                  </add>
                </cos>
              </cos>
            </sub>
          </cos>
          <mul>
            <lrf />
            <add>
              <time />
              <sin>
                <div>
                  <mul>
                    <div>
                      <adf />
                      <const value="1.4405357462546489" />
                    </div>
                    <sin>
                      <segment_id />
                    </sin>
                  </mul>
                  <sin>
                    <sin>
                      <div>
                        <div>
                          <div>
                            <lrf />
                            <const value="0.8216209663693765" />
                          </div>
                          <sin>
                            <adf />
                          </sin>
                        </div>
                        <sin>
                          <sin>
                            <mul>
                              <div>
                                <sub>
                                  <pi />
                                  <lrf />
                                </sub>
                                <sin>
                                  <lrf />
                                </sin>
                              </div>
                              <sin>
                                <cos>
                                  <lrf />
                                </cos>
                              </sin>
                            </mul>
                          </sin>
                        </sin>
                      </div>
                    </sin>
                  </sin>
                </div>
              </sin>
            </add>
          </mul>
        </add>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="7" fitness="82.52444629349277" generation="10" index="46" scene="corridor" terrain="rough" map_seed="7424326146584453474" trial_seeds="16089946250661828712">
    <genome version="2">
      <lrf orientation="39" range="58" threshold="237" />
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
                    <sin>
                      <sin>
                        <segment_id />
                      </sin>
                    </sin>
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
            <sub>
              <mul>
                <lrf />
                <const value="0.14136234395546232" />
              </mul>
              <sub>
                <cos>
                  <segment_id />
                </cos>
                <mul>
                  <add>
                    <cos>
                      <cos>
                        <pi />
                      </cos>
                    </cos>
                    <mul>
                      <cos>
                        <time />
                      </cos>
                      <sin>
                        <mul>
                          <lrf />
                          <div>
                            <div>
                              <lrf />
                              <segment_id />
                            </div>
                            <mul>
                              <cos>
                                <lrf />
                              </cos>
                              <div>
                                <cos>
                                  <cos>
                                    <sin>
                                      <segment_id />
                                    </sin>
                                  </cos>
                                </cos>
                                <add>
                                  <cos>
                                    <const value="1.9666089294292728" />
                                  </cos>
                                  <sin>
                                    <lrf />
                                  </sin>
                                </add>
                              </div>
                            </mul>
                          </div>
                        </mul>
                      </sin>
                    </mul>
                  </add>
                  <mul>
                    <cos>
                      <const value="0.26348121021113613" />
                    </cos>
                    <sin>
                      <segment_id />
                    </sin>
                  </mul>
                </mul>
              </sub>
            </sub>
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
            <add>
              <time />
              <sin>
                <div>
                  <mul>
                    <div>
                      <adf />
                      <const value="1.4405357462546489" />
                    </div>
                    <sin>
                      <segment_id />
                    </sin>
                  </mul>
                  <sin>
                    <sin>
                      <div>
                        <div>
                          <div>
                            <mul>
                              <adf />
                              <pi />
                            </mul>
                            <sin>
                              <time />
                            </sin>
                          </div>
                          <sin>
                            <adf />
                          </sin>
                        </div>
                        <sin>
                          <sin>
                            <mul>
                              <div>
                                <sub>
                                  <pi />
                                  <lrf />
                                </sub>
                                <sin>
                                  <lrf />
                                </sin>
                              </div>
                              <sin>
                                <cos>
                                  <lrf />
                                </cos>
                              </sin>
                            </mul>
                          </sin>
                        </sin>
                      </div>
                    </sin>
                  </sin>
                </div>
              </sin>
            </add>
          </mul>
        </add>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="8" fitness="80.64702058982132" generation="13" index="28" scene="corridor" terrain="rough" map_seed="8898242732065577519" trial_seeds="14968966928775159524">
    <genome version="2">
      <lrf orientation="39" range="58" threshold="237" />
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
                    <sin>
                      <sin>
                        <segment_id />
                      </sin>
                    </sin>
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
            <sub>
              <mul>
                <lrf />
                <const value="0.14136234395546232" />
              </mul>
              <sub>
                <cos>
                  <segment_id />
                </cos>
                <mul>
                  <cos>
                    <mul>
                      <time />
                      <time />
                    </mul>
                  </cos>
                  <mul>
                    <cos>
                      <const value="0.26348121021113613" />
                    </cos>
                    <sin>
                      <segment_id />
                    </sin>
                  </mul>
                </mul>
              </sub>
            </sub>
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
                          <sin>
                            <pi />
                          </sin>
                          <cos>
                            <sin>
                              <time />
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
              <time />
              <sin>
                <div>
                  <mul>
                    <div>
                      <adf />
                      <const value="1.4405357462546489" />
                    </div>
                    <sin>
                      <segment_id />
                    </sin>
                  </mul>
                  <sin>
                    <sin>
                      <div>
                        <div>
                          <div>
                            <lrf />
                            <const value="0.8216209663693765" />
                          </div>
                          <sin>
                            <adf />
                          </sin>
                        </div>
                        <sin>
                          <sin>
                            <mul>
                              <div>
                                <sub>
                                  <pi />
                                  <lrf />
                                </sub>
                                <sin>
                                  <lrf />
                                </sin>
                              </div>
                              <sin>
                                <cos>
                                  <lrf />
                                </cos>
                              </sin>
                            </mul>
                          </sin>
                        </sin>
                      </div>
                    </sin>
                  </sin>
                </div>
              </sin>
            </add>
          </mul>
        </add>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="9" fitness="80.51466546690116" generation="19" index="40" scene="corridor" terrain="rough" map_seed="3019617764108069795" trial_seeds="6100572341260870250">
    <genome version="2">
      <lrf orientation="39" range="147" threshold="149" />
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
                    <sin>
                      <sin>
                        <segment_id />
                      </sin>
                    </sin>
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
            <sub>
              <mul>
                <lrf />
                <const value="0.14136234395546232" />
              </mul>
              <sin>
                <segment_id />
              </sin>
            </sub>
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
                          <sin>
                            <pi />
                          </sin>
                          <cos>
                            <sin>
                              <time />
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
              <time />
              <sin>
                <div>
                  <mul>
                    <div>
                      <adf />
                      <const value="1.4405357462546489" />
                    </div>
                    <sin>
                      <segment_id />
                    </sin>
                  </mul>
                  <sin>
                    <sin>
                      <div>
                        <div>
                          <div>
                            <lrf />
                            <const value="0.8216209663693765" />
                          </div>
                          <sin>
                            <adf />
                          </sin>
                        </div>
                        <sin>
                          <mul>
                            <div>
                              <sub>
                                <pi />
                                <lrf />
                              </sub>
                              <sin>
                                <lrf />
                              </sin>
                            </div>
                            <sin>
                              <cos>
                                <lrf />
                              </cos>
                            </sin>
                          </mul>
                        </sin>
                      </div>
                    </sin>
                  </sin>
                </div>
              </sin>
            </add>
          </mul>
        </add>
      </vertical>
    </genome>
  </entry>
</hall_of_fame>
