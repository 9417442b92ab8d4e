<?xml version="1.0" encoding="UTF-8"?>
<hall_of_fame version="1" size="10" aggregate="mean">
  <entry stage="2" rank="0" fitness="120" generation="0" index="6" scene="corridor" terrain="smooth" map_seed="1" trial_seeds="16864277761398613026">
    <genome version="2">
      <lrf orientation="194" range="168" threshold="75" />
      <horizontal>
        <sub>
          <div>
            <time />
            <sin>
              <mul>
                <sin>
                  <sin>
                    <sub>
                      <time />
                      <segment_id />
                    </sub>
                  </sin>
                </sin>
                <add>
                  <pi />
                  <sub>
                    <const value="1.1199019802335046" />
                    <const value="1.5490502185661823" />
                  </sub>
                </add>
              </mul>
            </sin>
          </div>
          <mul>
            <lrf />
            <add>
              <sin>
                <lrf />
              </sin>
              <add>
                <pi />
                <cos>
                  <div>
                    <cos>
                      <cos>
                        <div>
                          <lrf />
                          <time />
                        </div>
                      </cos>
                    </cos>
                    <div>
                      <const value="1.242215535188851" />
                      <mul>
                        <segment_id />
                        <pi />
                      </mul>
                    </div>
                  </div>
                </cos>
              </add>
            </add>
          </mul>
        </sub>
      </horizontal>
      <vertical>
        <sub>
          <mul>
            <adf />
            <sub>
              <time />
              <mul>
                <adf />
                <sub>
                  <segment_id />
                  <segment_id />
                </sub>
              </mul>
            </sub>
          </mul>
          <mul>
            <lrf />
            <add>
              <div>
                <lrf />
                <segment_id />
              </div>
              <sub>
                <segment_id />
                <mul>
                  <lrf />
                  <add>
                    <time />
                    <add>
                      <time />
                      <lrf />
                    </add>
                  </add>
                </mul>
              </sub>
            </add>
          </mul>
        </sub>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="1" fitness="120" generation="0" index="60" scene="corridor" terrain="smooth" map_seed="1" trial_seeds="16864277761398613026">
    <genome version="2">
      <lrf orientation="217" range="81" threshold="132" />
      <horizontal>
        <add>
          <div>
            <time />
            <sin>
              <mul>
                <sin>
                  <sin>
                    <sub>
                      <time />
                      <segment_id />
                    </sub>
                  </sin>
                </sin>
                <add>
                  <pi />
                  <sub>
                    <const value="1.1199019802335046" />
                    <const value="1.5490502185661823" />
                  </sub>
                </add>
              </mul>
            </sin>
          </div>
          <mul>
            <lrf />
            <add>
              <div>
                <pi />
                <pi />
              </div>
              <add>
                <lrf />
                <cos>
                  <sub>
                    <cos>
                      <cos>
                        <mul>
                          <lrf />
                          <lrf />
                        </mul>
                      </cos>
                    </cos>
                    <div>
                      <segment_id />
                      <div>
                        <segment_id />
                        <segment_id />
                      </div>
                    </div>
                  </sub>
                </cos>
              </add>
            </add>
          </mul>
        </add>
      </horizontal>
      <vertical>
        <add>
          <mul>
            <adf />
            <sub>
              <time />
              <mul>
                <adf />
                <sub>
                  <segment_id />
                  <segment_id />
                </sub>
              </mul>
            </sub>
          </mul>
          <mul>
            <lrf />
            <mul>
              <add>
                <lrf />
                <adf />
              </add>
              <sub>
                <pi />
                <mul>
                  <lrf />
                  <add>
                    <segment_id />
                    <div>
                      <pi />
                      <adf />
                    </div>
                  </add>
                </mul>
              </sub>
            </mul>
          </mul>
        </add>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="2" fitness="120" generation="0" index="66" scene="corridor" terrain="smooth" map_seed="1" trial_seeds="16864277761398613026">
    <genome version="2">
      <lrf orientation="85" range="171" threshold="202" />
      <horizontal>
        <add>
          <div>
            <time />
            <sin>
              <mul>
                <sin>
                  <sin>
                    <sub>
                      <time />
                      <segment_id />
                    </sub>
                  </sin>
                </sin>
                <add>
                  <pi />
                  <sub>
                    <const value="1.1199019802335046" />
                    <const value="1.5490502185661823" />
                  </sub>
                </add>
              </mul>
            </sin>
          </div>
          <mul>
            <lrf />
            <div>
              <segment_id />
              <mul>
                <pi />
                <cos>
                  <sub>
                    <cos>
                      <cos>
                        <div>
                          <const value="0.7157278410899961" />
                          <const value="1.43455258723191" />
                        </div>
                      </cos>
                    </cos>
                    <mul>
                      <segment_id />
                      <div>
                        <segment_id />
                        <time />
                      </div>
                    </mul>
                  </sub>
                </cos>
              </mul>
            </div>
          </mul>
        </add>
      </horizontal>
      <vertical>
        <add>
          <mul>
            <adf />
            <sub>
              <time />
              <mul>
                <adf />
                <sub>
                  <segment_id />
                  <segment_id />
                </sub>
              </mul>
            </sub>
          </mul>
          <mul>
            <lrf />
            <div>
              <const value="0.8890010853021972" />
              <div>
                <segment_id />
                <add>
                  <adf />
                  <div>
                    <time />
                    <div>
                      <time />
                      <lrf />
                    </div>
                  </div>
                </add>
              </div>
            </div>
          </mul>
        </add>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="3" fitness="120" generation="0" index="73" scene="corridor" terrain="smooth" map_seed="1" trial_seeds="16864277761398613026">
    <genome version="2">
      <lrf orientation="125" range="106" threshold="234" />
      <horizontal>
        <sub>
          <div>
            <time />
            <sin>
              <mul>
                <sin>
                  <sin>
                    <sub>
                      <time />
                      <segment_id />
                    </sub>
                  </sin>
                </sin>
                <add>
                  <pi />
                  <sub>
                    <const value="1.1199019802335046" />
                    <const value="1.5490502185661823" />
                  </sub>
                </add>
              </mul>
            </sin>
          </div>
          <mul>
            <lrf />
            <sub>
              <pi />
              <sub>
                <pi />
                <cos>
                  <sub>
                    <cos>
                      <cos>
                        <div>
                          <lrf />
                          <const value="0.3093634166250119" />
                        </div>
                      </cos>
                    </cos>
                    <sub>
                      <segment_id />
                      <mul>
                        <time />
                        <pi />
                      </mul>
                    </sub>
                  </sub>
                </cos>
              </sub>
            </sub>
          </mul>
        </sub>
      </horizontal>
      <vertical>
        <sub>
          <mul>
            <adf />
            <sub>
              <time />
              <pi />
            </sub>
          </mul>
          <mul>
            <lrf />
            <div>
              <adf />
              <add>
                <segment_id />
                <div>
                  <const value="1.8296617305699787" />
                  <const value="1.906216297051554" />
                </div>
              </add>
            </div>
          </mul>
        </sub>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="4" fitness="120" generation="0" index="146" scene="corridor" terrain="smooth" map_seed="1" trial_seeds="16864277761398613026">
    <genome version="2">
      <lrf orientation="133" range="250" threshold="244" />
      <horizontal>
        <add>
          <sin>
            <sin>
              <add>
                <time />
                <segment_id />
              </add>
            </sin>
          </sin>
          <mul>
            <lrf />
            <div>
              <lrf />
              <cos>
                <cos>
                  <sub>
                    <const value="0.06947567195869353" />
                    <const value="0.5029222626210197" />
                  </sub>
                </cos>
              </cos>
            </div>
          </mul>
        </add>
      </horizontal>
      <vertical>
        <add>
          <sub>
            <sub>
              <segment_id />
              <segment_id />
            </sub>
            <sin>
              <adf />
            </sin>
          </sub>
          <mul>
            <lrf />
            <add>
              <pi />
              <div>
                <mul>
                  <adf />
                  <adf />
                </mul>
                <cos>
                  <pi />
                </cos>
              </div>
            </add>
          </mul>
        </add>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="5" fitness="107.57264968117089" generation="0" index="156" scene="corridor" terrain="smooth" map_seed="1" trial_seeds="16864277761398613026">
    <genome version="2">
      <lrf orientation="58" range="129" threshold="102" />
      <horizontal>
        <sub>
          <div>
            <time />
            <sin>
              <mul>
                <sin>
                  <sin>
                    <sub>
                      <time />
                      <segment_id />
                    </sub>
                  </sin>
                </sin>
                <add>
                  <pi />
                  <sub>
                    <const value="1.1199019802335046" />
                    <const value="1.5490502185661823" />
                  </sub>
                </add>
              </mul>
            </sin>
          </div>
          <mul>
            <lrf />
            <add>
              <div>
                <time />
                <pi />
              </div>
              <sub>
                <pi />
                <cos>
                  <div>
                    <cos>
                      <cos>
                        <mul>
                          <segment_id />
                          <lrf />
                        </mul>
                      </cos>
                    </cos>
                    <mul>
                      <time />
                      <add>
                        <pi />
                        <segment_id />
                      </add>
                    </mul>
                  </div>
                </cos>
              </sub>
            </add>
          </mul>
        </sub>
      </horizontal>
      <vertical>
        <sub>
          <mul>
            <adf />
            <sub>
              <time />
              <mul>
                <adf />
                <sub>
                  <segment_id />
                  <segment_id />
                </sub>
              </mul>
            </sub>
          </mul>
          <mul>
            <lrf />
            <sub>
              <time />
              <add>
                <pi />
                <mul>
                  <segment_id />
                  <div>
                    <lrf />
                    <mul>
                      <pi />
                      <const value="1.2495724437784057" />
                    </mul>
                  </div>
                </mul>
              </add>
            </sub>
          </mul>
        </sub>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="6" fitness="86.30404838881508" generation="0" index="109" scene="corridor" terrain="smooth" map_seed="1" trial_seeds="16864277761398613026">
    <genome version="2">
      <lrf orientation="222" range="94" threshold="88" />
      <horizontal>
        <sub>
          <div>
            <time />
            <sin>
              <mul>
                <sin>
                  <sin>
                    <sub>
                      <time />
                      <segment_id />
                    </sub>
                  </sin>
                </sin>
                <add>
                  <pi />
                  <sub>
                    <const value="1.1199019802335046" />
                    <const value="1.5490502185661823" />
                  </sub>
                </add>
              </mul>
            </sin>
          </div>
          <mul>
            <lrf />
            <mul>
              <add>
                <time />
                <lrf />
              </add>
              <sub>
                <const value="0.7002136701019652" />
                <cos>
                  <sub>
                    <cos>
                      <cos>
                        <div>
                          <const value="1.4339913638122663" />
                          <const value="0.8583154574838483" />
                        </div>
                      </cos>
                    </cos>
                    <div>
                      <segment_id />
                      <div>
                        <segment_id />
                        <time />
                      </div>
                    </div>
                  </sub>
                </cos>
              </sub>
            </mul>
          </mul>
        </sub>
      </horizontal>
      <vertical>
        <sub>
          <mul>
            <adf />
            <sub>
              <time />
              <pi />
            </sub>
          </mul>
          <mul>
            <lrf />
            <div>
              <div>
                <time />
                <segment_id />
              </div>
              <div>
                <time />
                <div>
                  <const value="0.3847009898145861" />
                  <segment_id />
                </div>
              </div>
            </div>
          </mul>
        </sub>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="7" fitness="83.86823476143745" generation="0" index="25" scene="corridor" terrain="smooth" map_seed="1" trial_seeds="16864277761398613026">
    <genome version="2">
      <lrf orientation="213" range="253" threshold="179" />
      <horizontal>
        <sub>
          <div>
            <time />
            <sin>
              <mul>
                <sin>
                  <sin>
                    <sub>
                      <time />
                      <segment_id />
                    </sub>
                  </sin>
                </sin>
                <add>
                  <pi />
                  <sub>
                    <const value="1.1199019802335046" />
                    <const value="1.5490502185661823" />
                  </sub>
                </add>
              </mul>
            </sin>
          </div>
          <mul>
            <lrf />
            <mul>
              <cos>
                <const value="1.3395307670497105" />
              </cos>
              <mul>
                <pi />
                <cos>
                  <sub>
                    <cos>
                      <cos>
                        <div>
                          <lrf />
                          <pi />
                        </div>
                      </cos>
                    </cos>
                    <mul>
                      <segment_id />
                      <add>
                        <lrf />
                        <time />
                      </add>
                    </mul>
                  </sub>
                </cos>
              </mul>
            </mul>
          </mul>
        </sub>
      </horizontal>
      <vertical>
        <sub>
          <mul>
            <adf />
            <sub>
              <time />
              <pi />
            </sub>
          </mul>
          <mul>
            <lrf />
            <div>
              <sin>
                <pi />
              </sin>
              <div>
                <lrf />
                <mul>
                  <lrf />
                  <segment_id />
                </mul>
              </div>
            </div>
          </mul>
        </sub>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="8" fitness="82.72688965668442" generation="0" index="112" scene="corridor" terrain="smooth" map_seed="1" trial_seeds="16864277761398613026">
    <genome version="2">
      <lrf orientation="94" range="86" threshold="227" />
      <horizontal>
        <add>
          <mul>
            <mul>
              <sub>
                <const value="1.1199019802335046" />
                <sub>
                  <const value="1.1199019802335046" />
                  <const value="1.5490502185661823" />
                </sub>
              </sub>
              <sub>
                <const value="1.1199019802335046" />
                <const value="1.5490502185661823" />
              </sub>
            </mul>
            <sin>
              <add>
                <time />
                <segment_id />
              </add>
            </sin>
          </mul>
          <mul>
            <lrf />
            <add>
              <mul>
                <const value="0.9795306225890339" />
                <segment_id />
              </mul>
              <add>
                <add>
                  <add>
                    <segment_id />
                    <div>
                      <segment_id />
                      <time />
                    </div>
                  </add>
                  <add>
                    <segment_id />
                    <lrf />
                  </add>
                </add>
                <cos>
                  <mul>
                    <segment_id />
                    <const value="0.0004316171700640137" />
                  </mul>
                </cos>
              </add>
            </add>
          </mul>
        </add>
      </horizontal>
      <vertical>
        <sub>
          <sub>
            <cos>
              <sub>
                <sub>
                  <pi />
                  <add>
                    <mul>
                      <time />
                      <sub>
                        <time />
                        <adf />
                      </sub>
                    </mul>
                    <cos>
                      <sin>
                        <mul>
                          <segment_id />
                          <sub>
                            <pi />
                            <pi />
                          </sub>
                        </mul>
                      </sin>
                    </cos>
                  </add>
                </sub>
                <pi />
              </sub>
            </cos>
            <sin>
              <sin>
                <adf />
              </sin>
            </sin>
          </sub>
          <mul>
            <lrf />
            <add>
              <div>
                <const value="0.5878640625513178" />
                <time />
              </div>
              <add>
                <sin>
                  <add>
                    <div>
                      <segment_id />
                      <sub>
                        <add>
                          <adf />
                          <div>
                            <lrf />
                            <const value="0.5239759434839473" />
                          </div>
                        </add>
                        <sin>
                          <cos>
                            <add>
                              <pi />
                              <div>
                                <const value="0.7747581315827861" />
                                <time />
                              </div>
                            </add>
                          </cos>
                        </sin>
                      </sub>
                    </div>
                    <adf />
                  </add>
                </sin>
                <cos>
                  <cos>
                    <pi />
                  </cos>
                </cos>
              </add>
            </add>
          </mul>
        </sub>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="9" fitness="82.28109164593322" generation="0" index="139" scene="corridor" terrain="smooth" map_seed="1" trial_seeds="16864277761398613026">
    <genome version="2">
      <lrf orientation="68" range="215" threshold="15" />
      <horizontal>
        <add>
          <div>
            <time />
            <sin>
              <mul>
                <sin>
                  <sin>
                    <sub>
                      <time />
                      <segment_id />
                    </sub>
                  </sin>
                </sin>
                <add>
                  <pi />
                  <sub>
                    <const value="1.1199019802335046" />
                    <const value="1.5490502185661823" />
                  </sub>
                </add>
              </mul>
            </sin>
          </div>
          <mul>
            <lrf />
            <sub>
              <mul>
                <const value="1.507222114535724" />
                <pi />
              </mul>
              <add>
                <pi />
                <cos>
                  <add>
                    <cos>
                      <cos>
                        <mul>
                          <pi />
                          <lrf />
                        </mul>
                      </cos>
                    </cos>
                    <mul>
                      <const value="1.6902457017071686" />
                      <div>
                        <pi />
                        <lrf />
                      </div>
                    </mul>
                  </add>
                </cos>
              </add>
            </sub>
          </mul>
        </add>
      </horizontal>
      <vertical>
        <add>
          <mul>
            <adf />
            <sub>
              <time />
              <pi />
            </sub>
          </mul>
          <mul>
            <lrf />
            <mul>
              <const value="1.6611598672350276" />
              <div>
                <segment_id />
                <div>
                  <pi />
                  <adf />
                </div>
              </div>
            </mul>
          </mul>
        </add>
      </vertical>
    </genome>
  </entry>
</hall_of_fame>
