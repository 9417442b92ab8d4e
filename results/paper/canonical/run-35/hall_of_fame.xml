<?xml version="1.0" encoding="UTF-8"?>
<hall_of_fame version="1" size="10" aggregate="mean">
  <entry stage="2" rank="0" fitness="120" generation="57" index="28" scene="corridor" terrain="rough" map_seed="8929283943996573052" trial_seeds="17182342476233993395">
    <genome version="2">
      <lrf orientation="48" range="15" threshold="182" />
      <horizontal>
        <sub>
          <add>
            <lrf />
            <mul>
              <sub>
                <mul>
                  <segment_id />
                  <lrf />
                </mul>
                <div>
                  <segment_id />
                  <const value="1.6825591600614078" />
                </div>
              </sub>
              <cos>
                <mul>
                  <time />
                  <const value="0.6338439101642381" />
                </mul>
              </cos>
            </mul>
          </add>
          <div>
            <sin>
              <add>
                <segment_id />
                <time />
              </add>
            </sin>
            <div>
              <sub>
                <sin>
                  <sub>
                    <sub>
                      <pi />
                      <time />
                    </sub>
                    <cos>
                      <segment_id />
                    </cos>
                  </sub>
                </sin>
                <add>
                  <pi />
                  <lrf />
                </add>
              </sub>
              <sub>
                <sub>
                  <mul>
                    <add>
                      <pi />
                      <lrf />
                    </add>
                    <time />
                  </mul>
                  <add>
                    <const value="1.623099484679181" />
                    <segment_id />
                  </add>
                </sub>
                <mul>
                  <lrf />
                  <pi />
                </mul>
              </sub>
            </div>
          </div>
        </sub>
      </horizontal>
      <vertical>
        <sub>
          <mul>
            <const value="0.7561428347221169" />
            <adf />
          </mul>
          <cos>
            <div>
              <time />
              <div>
                <add>
                  <sin>
                    <div>
                      <time />
                      <sin>
                        <div>
                          <time />
                          <pi />
                        </div>
                      </sin>
                    </div>
                  </sin>
                  <mul>
                    <sin>
                      <const value="1.6032526964084757" />
                    </sin>
                    <cos>
                      <time />
                    </cos>
                  </mul>
                </add>
                <mul>
                  <mul>
                    <lrf />
                    <time />
                  </mul>
                  <sin>
                    <sin>
                      <adf />
                    </sin>
                  </sin>
                </mul>
              </div>
            </div>
          </cos>
        </sub>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="1" fitness="114.8762610383619" generation="42" index="27" scene="corridor" terrain="rough" map_seed="737608123888747424" trial_seeds="7655461763356113331">
    <genome version="2">
      <lrf orientation="48" range="15" threshold="35" />
      <horizontal>
        <sub>
          <cos>
            <segment_id />
          </cos>
          <div>
            <sin>
              <add>
                <segment_id />
                <time />
              </add>
            </sin>
            <div>
              <sub>
                <cos>
                  <add>
                    <segment_id />
                    <time />
                  </add>
                </cos>
                <add>
                  <pi />
                  <lrf />
                </add>
              </sub>
              <sub>
                <sub>
                  <sub>
                    <pi />
                    <time />
                  </sub>
                  <add>
                    <lrf />
                    <mul>
                      <add>
                        <pi />
                        <lrf />
                      </add>
                      <cos>
                        <mul>
                          <time />
                          <const value="0.6338439101642381" />
                        </mul>
                      </cos>
                    </mul>
                  </add>
                </sub>
                <mul>
                  <lrf />
                  <pi />
                </mul>
              </sub>
            </div>
          </div>
        </sub>
      </horizontal>
      <vertical>
        <sub>
          <mul>
            <const value="0.7561428347221169" />
            <adf />
          </mul>
          <cos>
            <div>
              <time />
              <div>
                <add>
                  <sin>
                    <div>
                      <time />
                      <sin>
                        <div>
                          <time />
                          <pi />
                        </div>
                      </sin>
                    </div>
                  </sin>
                  <mul>
                    <sin>
                      <const value="1.6032526964084757" />
                    </sin>
                    <cos>
                      <time />
                    </cos>
                  </mul>
                </add>
                <div>
                  <mul>
                    <add>
                      <const value="0.8489956951863449" />
                      <const value="0.9073856319237616" />
                    </add>
                    <mul>
                      <const value="0.7561428347221169" />
                      <adf />
                    </mul>
                  </mul>
                  <sub>
                    <div>
                      <adf />
                      <segment_id />
                    </div>
                    <add>
                      <adf />
                      <sin>
                        <time />
                      </sin>
                    </add>
                  </sub>
                </div>
              </div>
            </div>
          </cos>
        </sub>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="2" fitness="113.12109010143976" generation="45" index="87" scene="corridor" terrain="rough" map_seed="2394533393445245691" trial_seeds="16326598418814790938">
    <genome version="2">
      <lrf orientation="48" range="15" threshold="170" />
      <horizontal>
        <sub>
          <add>
            <lrf />
            <const value="0.6338439101642381" />
          </add>
          <div>
            <sin>
              <add>
                <segment_id />
                <time />
              </add>
            </sin>
            <div>
              <sub>
                <sin>
                  <add>
                    <const value="1.623099484679181" />
                    <segment_id />
                  </add>
                </sin>
                <add>
                  <pi />
                  <lrf />
                </add>
              </sub>
              <sub>
                <sub>
                  <sub>
                    <pi />
                    <time />
                  </sub>
                  <add>
                    <const value="1.623099484679181" />
                    <segment_id />
                  </add>
                </sub>
                <mul>
                  <lrf />
                  <pi />
                </mul>
              </sub>
            </div>
          </div>
        </sub>
      </horizontal>
      <vertical>
        <sub>
          <mul>
            <const value="0.7561428347221169" />
            <adf />
          </mul>
          <cos>
            <div>
              <time />
              <div>
                <add>
                  <sin>
                    <div>
                      <time />
                      <sin>
                        <div>
                          <time />
                          <pi />
                        </div>
                      </sin>
                    </div>
                  </sin>
                  <mul>
                    <sin>
                      <const value="1.6032526964084757" />
                    </sin>
                    <cos>
                      <time />
                    </cos>
                  </mul>
                </add>
                <div>
                  <sin>
                    <time />
                  </sin>
                  <sub>
                    <div>
                      <adf />
                      <segment_id />
                    </div>
                    <add>
                      <adf />
                      <sin>
                        <time />
                      </sin>
                    </add>
                  </sub>
                </div>
              </div>
            </div>
          </cos>
        </sub>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="3" fitness="112.23538028135896" generation="57" index="95" scene="corridor" terrain="rough" map_seed="8929283943996573052" trial_seeds="17182342476233993395">
    <genome version="2">
      <lrf orientation="48" range="98" threshold="95" />
      <horizontal>
        <sub>
          <add>
            <cos>
              <segment_id />
            </cos>
            <mul>
              <sub>
                <mul>
                  <segment_id />
                  <lrf />
                </mul>
                <div>
                  <sub>
                    <cos>
                      <mul>
                        <time />
                        <const value="0.6338439101642381" />
                      </mul>
                    </cos>
                    <div>
                      <segment_id />
                      <const value="1.6825591600614078" />
                    </div>
                  </sub>
                  <sub>
                    <sub>
                      <sub>
                        <pi />
                        <time />
                      </sub>
                      <add>
                        <sub>
                          <mul>
                            <segment_id />
                            <lrf />
                          </mul>
                          <div>
                            <segment_id />
                            <const value="1.6825591600614078" />
                          </div>
                        </sub>
                        <segment_id />
                      </add>
                    </sub>
                    <mul>
                      <lrf />
                      <pi />
                    </mul>
                  </sub>
                </div>
              </sub>
              <cos>
                <mul>
                  <time />
                  <const value="0.6338439101642381" />
                </mul>
              </cos>
            </mul>
          </add>
          <div>
            <sin>
              <add>
                <segment_id />
                <time />
              </add>
            </sin>
            <div>
              <sub>
                <cos>
                  <mul>
                    <time />
                    <const value="0.6338439101642381" />
                  </mul>
                </cos>
                <add>
                  <const value="1.623099484679181" />
                  <segment_id />
                </add>
              </sub>
              <sub>
                <sub>
                  <sub>
                    <pi />
                    <time />
                  </sub>
                  <add>
                    <const value="1.623099484679181" />
                    <segment_id />
                  </add>
                </sub>
                <mul>
                  <lrf />
                  <pi />
                </mul>
              </sub>
            </div>
          </div>
        </sub>
      </horizontal>
      <vertical>
        <sub>
          <mul>
            <const value="0.7561428347221169" />
            <adf />
          </mul>
          <cos>
            <div>
              <time />
              <mul>
                <sin>
                  <div>
                    <time />
                    <pi />
                  </div>
                </sin>
                <cos>
                  <pi />
                </cos>
              </mul>
            </div>
          </cos>
        </sub>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="4" fitness="111.09520450729971" generation="53" index="17" scene="corridor" terrain="rough" map_seed="8842580212985361558" trial_seeds="12658498575195411531">
    <genome version="2">
      <lrf orientation="48" range="15" threshold="170" />
      <horizontal>
        <sub>
          <mul>
            <lrf />
            <pi />
          </mul>
          <div>
            <sin>
              <add>
                <segment_id />
                <time />
              </add>
            </sin>
            <div>
              <sub>
                <add>
                  <const value="1.623099484679181" />
                  <segment_id />
                </add>
                <div>
                  <segment_id />
                  <const value="1.6825591600614078" />
                </div>
              </sub>
              <sub>
                <sub>
                  <sub>
                    <pi />
                    <time />
                  </sub>
                  <add>
                    <add>
                      <const value="1.623099484679181" />
                      <segment_id />
                    </add>
                    <segment_id />
                  </add>
                </sub>
                <mul>
                  <time />
                  <mul>
                    <lrf />
                    <pi />
                  </mul>
                </mul>
              </sub>
            </div>
          </div>
        </sub>
      </horizontal>
      <vertical>
        <sub>
          <mul>
            <const value="0.7561428347221169" />
            <adf />
          </mul>
          <cos>
            <div>
              <time />
              <div>
                <add>
                  <sin>
                    <div>
                      <time />
                      <pi />
                    </div>
                  </sin>
                  <mul>
                    <sin>
                      <const value="1.6032526964084757" />
                    </sin>
                    <div>
                      <div>
                        <time />
                        <mul>
                          <div>
                            <time />
                            <mul>
                              <mul>
                                <const value="0.8227882018665544" />
                                <lrf />
                              </mul>
                              <mul>
                                <cos>
                                  <div>
                                    <time />
                                    <pi />
                                  </div>
                                </cos>
                                <mul>
                                  <mul>
                                    <segment_id />
                                    <const value="1.2976185315999322" />
                                  </mul>
                                  <cos>
                                    <adf />
                                  </cos>
                                </mul>
                              </mul>
                            </mul>
                          </div>
                          <mul>
                            <const value="0.7561428347221169" />
                            <adf />
                          </mul>
                        </mul>
                      </div>
                      <div>
                        <mul>
                          <const value="0.7561428347221169" />
                          <adf />
                        </mul>
                        <lrf />
                      </div>
                    </div>
                  </mul>
                </add>
                <div>
                  <mul>
                    <const value="0.7561428347221169" />
                    <adf />
                  </mul>
                  <sub>
                    <div>
                      <adf />
                      <segment_id />
                    </div>
                    <add>
                      <adf />
                      <sin>
                        <time />
                      </sin>
                    </add>
                  </sub>
                </div>
              </div>
            </div>
          </cos>
        </sub>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="5" fitness="111.08016764153238" generation="50" index="97" scene="corridor" terrain="rough" map_seed="7644392561434158986" trial_seeds="7983629733749783592">
    <genome version="2">
      <lrf orientation="48" range="15" threshold="95" />
      <horizontal>
        <sub>
          <mul>
            <lrf />
            <pi />
          </mul>
          <div>
            <sin>
              <add>
                <segment_id />
                <time />
              </add>
            </sin>
            <div>
              <sub>
                <cos>
                  <mul>
                    <time />
                    <const value="0.6338439101642381" />
                  </mul>
                </cos>
                <div>
                  <segment_id />
                  <const value="1.6825591600614078" />
                </div>
              </sub>
              <sub>
                <sub>
                  <sub>
                    <pi />
                    <time />
                  </sub>
                  <add>
                    <const value="1.623099484679181" />
                    <segment_id />
                  </add>
                </sub>
                <mul>
                  <lrf />
                  <pi />
                </mul>
              </sub>
            </div>
          </div>
        </sub>
      </horizontal>
      <vertical>
        <sub>
          <mul>
            <const value="0.7561428347221169" />
            <adf />
          </mul>
          <cos>
            <div>
              <time />
              <div>
                <time />
                <mul>
                  <mul>
                    <const value="0.8227882018665544" />
                    <lrf />
                  </mul>
                  <mul>
                    <cos>
                      <mul>
                        <lrf />
                        <time />
                      </mul>
                    </cos>
                    <mul>
                      <mul>
                        <segment_id />
                        <const value="1.2976185315999322" />
                      </mul>
                      <cos>
                        <adf />
                      </cos>
                    </mul>
                  </mul>
                </mul>
              </div>
            </div>
          </cos>
        </sub>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="6" fitness="108.93375028745317" generation="57" index="58" scene="corridor" terrain="rough" map_seed="8929283943996573052" trial_seeds="17182342476233993395">
    <genome version="2">
      <lrf orientation="48" range="15" threshold="95" />
      <horizontal>
        <sub>
          <mul>
            <lrf />
            <pi />
          </mul>
          <div>
            <sin>
              <add>
                <segment_id />
                <time />
              </add>
            </sin>
            <div>
              <sub>
                <cos>
                  <add>
                    <const value="1.623099484679181" />
                    <segment_id />
                  </add>
                </cos>
                <div>
                  <segment_id />
                  <const value="1.6825591600614078" />
                </div>
              </sub>
              <sub>
                <sub>
                  <sub>
                    <pi />
                    <time />
                  </sub>
                  <add>
                    <const value="1.623099484679181" />
                    <segment_id />
                  </add>
                </sub>
                <mul>
                  <lrf />
                  <pi />
                </mul>
              </sub>
            </div>
          </div>
        </sub>
      </horizontal>
      <vertical>
        <sub>
          <mul>
            <const value="0.7561428347221169" />
            <adf />
          </mul>
          <cos>
            <div>
              <time />
              <div>
                <time />
                <mul>
                  <mul>
                    <mul>
                      <const value="0.7561428347221169" />
                      <adf />
                    </mul>
                    <lrf />
                  </mul>
                  <mul>
                    <cos>
                      <mul>
                        <lrf />
                        <time />
                      </mul>
                    </cos>
                    <mul>
                      <mul>
                        <segment_id />
                        <const value="1.2976185315999322" />
                      </mul>
                      <cos>
                        <adf />
                      </cos>
                    </mul>
                  </mul>
                </mul>
              </div>
            </div>
          </cos>
        </sub>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="7" fitness="106.30192879920881" generation="44" index="174" scene="corridor" terrain="rough" map_seed="6457488276571485273" trial_seeds="3258507736604729613">
    <genome version="2">
      <lrf orientation="48" range="118" threshold="170" />
      <horizontal>
        <sub>
          <add>
            <lrf />
            <const value="0.6338439101642381" />
          </add>
          <div>
            <sin>
              <add>
                <segment_id />
                <time />
              </add>
            </sin>
            <div>
              <sub>
                <sin>
                  <add>
                    <const value="1.623099484679181" />
                    <segment_id />
                  </add>
                </sin>
                <add>
                  <pi />
                  <lrf />
                </add>
              </sub>
              <sub>
                <sub>
                  <sub>
                    <pi />
                    <time />
                  </sub>
                  <add>
                    <const value="1.623099484679181" />
                    <segment_id />
                  </add>
                </sub>
                <mul>
                  <lrf />
                  <pi />
                </mul>
              </sub>
            </div>
          </div>
        </sub>
      </horizontal>
      <vertical>
        <sub>
          <mul>
            <const value="0.7561428347221169" />
            <adf />
          </mul>
          <cos>
            <div>
              <time />
              <div>
                <add>
                  <sin>
                    <div>
                      <time />
                      <sin>
                        <div>
                          <time />
                          <pi />
                        </div>
                      </sin>
                    </div>
                  </sin>
                  <mul>
                    <sin>
                      <const value="1.6032526964084757" />
                    </sin>
                    <cos>
                      <time />
                    </cos>
                  </mul>
                </add>
                <div>
                  <sin>
                    <time />
                  </sin>
                  <sub>
                    <div>
                      <adf />
                      <segment_id />
                    </div>
                    <add>
                      <adf />
                      <sin>
                        <time />
                      </sin>
                    </add>
                  </sub>
                </div>
              </div>
            </div>
          </cos>
        </sub>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="8" fitness="102.36071786629593" generation="54" index="141" scene="corridor" terrain="rough" map_seed="4779209239832976406" trial_seeds="6175332515954841977">
    <genome version="2">
      <lrf orientation="48" range="15" threshold="95" />
      <horizontal>
        <sub>
          <add>
            <cos>
              <segment_id />
            </cos>
            <mul>
              <const value="1.6825591600614078" />
              <cos>
                <div>
                  <add>
                    <const value="1.623099484679181" />
                    <segment_id />
                  </add>
                  <div>
                    <mul>
                      <segment_id />
                      <lrf />
                    </mul>
                    <sub>
                      <add>
                        <const value="1.623099484679181" />
                        <segment_id />
                      </add>
                      <mul>
                        <lrf />
                        <pi />
                      </mul>
                    </sub>
                  </div>
                </div>
              </cos>
            </mul>
          </add>
          <div>
            <sin>
              <add>
                <segment_id />
                <time />
              </add>
            </sin>
            <div>
              <sub>
                <cos>
                  <mul>
                    <time />
                    <const value="0.6338439101642381" />
                  </mul>
                </cos>
                <pi />
              </sub>
              <sub>
                <sub>
                  <sub>
                    <pi />
                    <time />
                  </sub>
                  <add>
                    <const value="1.623099484679181" />
                    <segment_id />
                  </add>
                </sub>
                <mul>
                  <lrf />
                  <pi />
                </mul>
              </sub>
            </div>
          </div>
        </sub>
      </horizontal>
      <vertical>
        <sub>
          <mul>
            <const value="0.7561428347221169" />
            <adf />
          </mul>
          <cos>
            <div>
              <time />
              <mul>
                <mul>
                  <sin>
                    <mul>
                      <const value="0.7561428347221169" />
                      <adf />
                    </mul>
                  </sin>
                  <mul>
                    <mul>
                      <cos>
                        <mul>
                          <lrf />
                          <time />
                        </mul>
                      </cos>
                      <mul>
                        <mul>
                          <segment_id />
                          <const value="1.2976185315999322" />
                        </mul>
                        <mul>
                          <mul>
                            <const value="0.7561428347221169" />
                            <adf />
                          </mul>
                          <mul>
                            <const value="0.7561428347221169" />
                            <adf />
                          </mul>
                        </mul>
                      </mul>
                    </mul>
                    <mul>
                      <const value="0.7561428347221169" />
                      <adf />
                    </mul>
                  </mul>
                </mul>
                <mul>
                  <sub>
                    <cos>
                      <div>
                        <time />
                        <mul>
                          <mul>
                            <const value="0.8227882018665544" />
                            <lrf />
                          </mul>
                          <const value="0.9073856319237616" />
                        </mul>
                      </div>
                    </cos>
                    <cos>
                      <cos>
                        <mul>
                          <lrf />
                          <time />
                        </mul>
                      </cos>
                    </cos>
                  </sub>
                  <const value="1.2976185315999322" />
                </mul>
              </mul>
            </div>
          </cos>
        </sub>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="9" fitness="102.07626691891784" generation="41" index="0" scene="corridor" terrain="rough" map_seed="2968434048530000524" trial_seeds="10356610130368031458">
    <genome version="2">
      <lrf orientation="48" range="118" threshold="170" />
      <horizontal>
        <sub>
          <add>
            <lrf />
            <mul>
              <add>
                <pi />
                <lrf />
              </add>
              <cos>
                <mul>
                  <time />
                  <const value="0.6338439101642381" />
                </mul>
              </cos>
            </mul>
          </add>
          <div>
            <sin>
              <add>
                <segment_id />
                <time />
              </add>
            </sin>
            <div>
              <sub>
                <sin>
                  <sub>
                    <sub>
                      <pi />
                      <time />
                    </sub>
                    <cos>
                      <segment_id />
                    </cos>
                  </sub>
                </sin>
                <add>
                  <pi />
                  <lrf />
                </add>
              </sub>
              <sub>
                <sub>
                  <sub>
                    <pi />
                    <time />
                  </sub>
                  <add>
                    <const value="1.623099484679181" />
                    <segment_id />
                  </add>
                </sub>
                <mul>
                  <lrf />
                  <pi />
                </mul>
              </sub>
            </div>
          </div>
        </sub>
      </horizontal>
      <vertical>
        <sub>
          <mul>
            <const value="0.7561428347221169" />
            <adf />
          </mul>
          <cos>
            <div>
              <time />
              <div>
                <add>
                  <sin>
                    <div>
                      <time />
                      <sin>
                        <sub>
                          <div>
                            <adf />
                            <segment_id />
                          </div>
                          <add>
                            <adf />
                            <sin>
                              <time />
                            </sin>
                          </add>
                        </sub>
                      </sin>
                    </div>
                  </sin>
                  <mul>
                    <sin>
                      <const value="1.6032526964084757" />
                    </sin>
                    <cos>
                      <time />
                    </cos>
                  </mul>
                </add>
                <div>
                  <add>
                    <const value="0.8489956951863449" />
                    <const value="0.9073856319237616" />
                  </add>
                  <sub>
                    <div>
                      <adf />
                      <segment_id />
                    </div>
                    <add>
                      <adf />
                      <sin>
                        <time />
                      </sin>
                    </add>
                  </sub>
                </div>
              </div>
            </div>
          </cos>
        </sub>
      </vertical>
    </genome>
  </entry>
</hall_of_fame>
