<?xml version="1.0" encoding="UTF-8"?>
<hall_of_fame version="1" size="10" aggregate="mean">
  <entry stage="2" rank="0" fitness="89.07057054358013" generation="8" index="2" scene="corridor" terrain="smooth" map_seed="1" trial_seeds="4578060253896978880">
    <genome version="2">
      <lrf orientation="126" range="122" threshold="20" />
      <horizontal>
        <sin>
          <mul>
            <time />
            <lrf />
          </mul>
        </sin>
      </horizontal>
      <vertical>
        <mul>
          <div>
            <sub>
              <sub>
                <time />
                <lrf />
              </sub>
              <add>
                <sin>
                  <cos>
                    <time />
                  </cos>
                </sin>
                <lrf />
              </add>
            </sub>
            <mul>
              <add>
                <const value="1.4286468362286426" />
                <lrf />
              </add>
              <add>
                <time />
                <const value="0.04914538642564237" />
              </add>
            </mul>
          </div>
          <add>
            <sub>
              <mul>
                <lrf />
                <pi />
              </mul>
              <mul>
                <time />
                <adf />
              </mul>
            </sub>
            <cos>
              <add>
                <segment_id />
                <time />
              </add>
            </cos>
          </add>
        </mul>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="1" fitness="83.22942133237264" generation="8" index="27" scene="corridor" terrain="smooth" map_seed="1" trial_seeds="4578060253896978880">
    <genome version="2">
      <lrf orientation="126" range="122" threshold="21" />
      <horizontal>
        <sin>
          <mul>
            <time />
            <lrf />
          </mul>
        </sin>
      </horizontal>
      <vertical>
        <mul>
          <div>
            <sub>
              <sub>
                <time />
                <lrf />
              </sub>
              <add>
                <sin>
                  <cos>
                    <time />
                  </cos>
                </sin>
                <lrf />
              </add>
            </sub>
            <mul>
              <add>
                <const value="1.4286468362286426" />
                <lrf />
              </add>
              <add>
                <time />
                <const value="0.04914538642564237" />
              </add>
            </mul>
          </div>
          <add>
            <sub>
              <mul>
                <lrf />
                <pi />
              </mul>
              <mul>
                <time />
                <adf />
              </mul>
            </sub>
            <cos>
              <add>
                <segment_id />
                <time />
              </add>
            </cos>
          </add>
        </mul>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="2" fitness="79.75860618724515" generation="39" index="168" scene="corridor" terrain="rough" map_seed="140858191551564649" trial_seeds="2739914444742852776">
    <genome version="2">
      <lrf orientation="67" range="30" threshold="32" />
      <horizontal>
        <mul>
          <sub>
            <div>
              <div>
                <segment_id />
                <segment_id />
              </div>
              <time />
            </div>
            <mul>
              <sub>
                <mul>
                  <div>
                    <pi />
                    <lrf />
                  </div>
                  <sub>
                    <segment_id />
                    <lrf />
                  </sub>
                </mul>
                <div>
                  <sin>
                    <lrf />
                  </sin>
                  <div>
                    <pi />
                    <time />
                  </div>
                </div>
              </sub>
              <sub>
                <div>
                  <div>
                    <cos>
                      <time />
                    </cos>
                    <segment_id />
                  </div>
                  <sub>
                    <mul>
                      <div>
                        <pi />
                        <lrf />
                      </div>
                      <sub>
                        <segment_id />
                        <lrf />
                      </sub>
                    </mul>
                    <segment_id />
                  </sub>
                </div>
                <sub>
                  <cos>
                    <add>
                      <time />
                      <sub>
                        <segment_id />
                        <sin>
                          <time />
                        </sin>
                      </sub>
                    </add>
                  </cos>
                  <div>
                    <const value="1.7630258894171507" />
                    <lrf />
                  </div>
                </sub>
              </sub>
            </mul>
          </sub>
          <sub>
            <div>
              <div>
                <const value="0.9704200154958491" />
                <segment_id />
              </div>
              <cos>
                <time />
              </cos>
            </div>
            <sin>
              <time />
            </sin>
          </sub>
        </mul>
      </horizontal>
      <vertical>
        <add>
          <sin>
            <sin>
              <add>
                <segment_id />
                <time />
              </add>
            </sin>
          </sin>
          <div>
            <mul>
              <sin>
                <time />
              </sin>
              <cos>
                <adf />
              </cos>
            </mul>
            <mul>
              <sin>
                <segment_id />
              </sin>
              <sub>
                <time />
                <lrf />
              </sub>
            </mul>
          </div>
        </add>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="3" fitness="79.13071900580927" generation="79" index="148" scene="corridor" terrain="rough" map_seed="6266535236762307225" trial_seeds="1527460182690536223">
    <genome version="2">
      <lrf orientation="67" range="30" threshold="21" />
      <horizontal>
        <mul>
          <sub>
            <sin>
              <time />
            </sin>
            <sub>
              <sin>
                <time />
              </sin>
              <add>
                <time />
                <div>
                  <cos>
                    <time />
                  </cos>
                  <cos>
                    <time />
                  </cos>
                </div>
              </add>
            </sub>
          </sub>
          <sub>
            <div>
              <div>
                <const value="0.9704200154958491" />
                <segment_id />
              </div>
              <cos>
                <time />
              </cos>
            </div>
            <sin>
              <time />
            </sin>
          </sub>
        </mul>
      </horizontal>
      <vertical>
        <add>
          <sin>
            <add>
              <segment_id />
              <time />
            </add>
          </sin>
          <div>
            <mul>
              <sin>
                <sin>
                  <add>
                    <segment_id />
                    <time />
                  </add>
                </sin>
              </sin>
              <cos>
                <adf />
              </cos>
            </mul>
            <mul>
              <add>
                <sin>
                  <sin>
                    <add>
                      <segment_id />
                      <time />
                    </add>
                  </sin>
                </sin>
                <add>
                  <sin>
                    <sin>
                      <add>
                        <segment_id />
                        <time />
                      </add>
                    </sin>
                  </sin>
                  <div>
                    <sin>
                      <sin>
                        <sub>
                          <time />
                          <add>
                            <lrf />
                            <sin>
                              <div>
                                <time />
                                <segment_id />
                              </div>
                            </sin>
                          </add>
                        </sub>
                      </sin>
                    </sin>
                    <mul>
                      <add>
                        <sin>
                          <sin>
                            <add>
                              <segment_id />
                              <time />
                            </add>
                          </sin>
                        </sin>
                        <div>
                          <add>
                            <segment_id />
                            <time />
                          </add>
                          <mul>
                            <sin>
                              <add>
                                <segment_id />
                                <time />
                              </add>
                            </sin>
                            <sub>
                              <time />
                              <lrf />
                            </sub>
                          </mul>
                        </div>
                      </add>
                      <sub>
                        <time />
                        <mul>
                          <time />
                          <const value="0.3007799938525979" />
                        </mul>
                      </sub>
                    </mul>
                  </div>
                </add>
              </add>
              <sub>
                <time />
                <add>
                  <lrf />
                  <sin>
                    <div>
                      <sin>
                        <segment_id />
                      </sin>
                      <segment_id />
                    </div>
                  </sin>
                </add>
              </sub>
            </mul>
          </div>
        </add>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="4" fitness="78.73078229777066" generation="77" index="189" scene="corridor" terrain="rough" map_seed="6968824780151091741" trial_seeds="5824420208346026199">
    <genome version="2">
      <lrf orientation="67" range="171" threshold="32" />
      <horizontal>
        <mul>
          <sub>
            <sin>
              <time />
            </sin>
            <sub>
              <sin>
                <time />
              </sin>
              <div>
                <cos>
                  <time />
                </cos>
                <segment_id />
              </div>
            </sub>
          </sub>
          <sub>
            <div>
              <div>
                <const value="0.9704200154958491" />
                <segment_id />
              </div>
              <cos>
                <time />
              </cos>
            </div>
            <sin>
              <time />
            </sin>
          </sub>
        </mul>
      </horizontal>
      <vertical>
        <add>
          <sin>
            <add>
              <sin>
                <add>
                  <segment_id />
                  <time />
                </add>
              </sin>
              <sin>
                <add>
                  <segment_id />
                  <time />
                </add>
              </sin>
            </add>
          </sin>
          <div>
            <sin>
              <add>
                <sin>
                  <add>
                    <segment_id />
                    <time />
                  </add>
                </sin>
                <sin>
                  <add>
                    <segment_id />
                    <time />
                  </add>
                </sin>
              </add>
            </sin>
            <mul>
              <div>
                <time />
                <segment_id />
              </div>
              <sub>
                <time />
                <add>
                  <lrf />
                  <sin>
                    <div>
                      <sin>
                        <segment_id />
                      </sin>
                      <segment_id />
                    </div>
                  </sin>
                </add>
              </sub>
            </mul>
          </div>
        </add>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="5" fitness="73.96689838085007" generation="74" index="3" scene="corridor" terrain="rough" map_seed="2610313740442725811" trial_seeds="2007451003058294073">
    <genome version="2">
      <lrf orientation="67" range="171" threshold="21" />
      <horizontal>
        <mul>
          <sub>
            <sin>
              <time />
            </sin>
            <sub>
              <sin>
                <time />
              </sin>
              <add>
                <time />
                <div>
                  <sub>
                    <div>
                      <sin>
                        <lrf />
                      </sin>
                      <sub>
                        <mul>
                          <div>
                            <pi />
                            <lrf />
                          </div>
                          <sub>
                            <segment_id />
                            <lrf />
                          </sub>
                        </mul>
                        <div>
                          <const value="0.9704200154958491" />
                          <segment_id />
                        </div>
                      </sub>
                    </div>
                    <sub>
                      <cos>
                        <add>
                          <time />
                          <sub>
                            <mul>
                              <sub>
                                <mul>
                                  <lrf />
                                  <sin>
                                    <div>
                                      <div>
                                        <pi />
                                        <lrf />
                                      </div>
                                      <lrf />
                                    </div>
                                  </sin>
                                </mul>
                                <time />
                              </sub>
                              <sub>
                                <sub>
                                  <segment_id />
                                  <lrf />
                                </sub>
                                <sin>
                                  <time />
                                </sin>
                              </sub>
                            </mul>
                            <sin>
                              <time />
                            </sin>
                          </sub>
                        </add>
                      </cos>
                      <div>
                        <const value="1.7630258894171507" />
                        <lrf />
                      </div>
                    </sub>
                  </sub>
                  <cos>
                    <time />
                  </cos>
                </div>
              </add>
            </sub>
          </sub>
          <sub>
            <div>
              <div>
                <const value="0.9704200154958491" />
                <segment_id />
              </div>
              <cos>
                <time />
              </cos>
            </div>
            <sin>
              <time />
            </sin>
          </sub>
        </mul>
      </horizontal>
      <vertical>
        <add>
          <sin>
            <add>
              <sin>
                <add>
                  <segment_id />
                  <time />
                </add>
              </sin>
              <sin>
                <add>
                  <segment_id />
                  <time />
                </add>
              </sin>
            </add>
          </sin>
          <div>
            <sin>
              <add>
                <sin>
                  <sin>
                    <add>
                      <segment_id />
                      <time />
                    </add>
                  </sin>
                </sin>
                <sin>
                  <add>
                    <segment_id />
                    <time />
                  </add>
                </sin>
              </add>
            </sin>
            <mul>
              <div>
                <time />
                <segment_id />
              </div>
              <sub>
                <time />
                <add>
                  <lrf />
                  <sin>
                    <div>
                      <sin>
                        <segment_id />
                      </sin>
                      <segment_id />
                    </div>
                  </sin>
                </add>
              </sub>
            </mul>
          </div>
        </add>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="6" fitness="73.59256846811994" generation="29" index="133" scene="corridor" terrain="rough" map_seed="5029074583532420602" trial_seeds="6940379785822954520">
    <genome version="2">
      <lrf orientation="67" range="201" threshold="32" />
      <horizontal>
        <mul>
          <mul>
            <time />
            <lrf />
          </mul>
          <sub>
            <div>
              <div>
                <segment_id />
                <segment_id />
              </div>
              <cos>
                <time />
              </cos>
            </div>
            <sub>
              <sub>
                <add>
                  <pi />
                  <pi />
                </add>
                <pi />
              </sub>
              <sub>
                <div>
                  <div>
                    <segment_id />
                    <segment_id />
                  </div>
                  <cos>
                    <time />
                  </cos>
                </div>
                <sub>
                  <sin>
                    <time />
                  </sin>
                  <lrf />
                </sub>
              </sub>
            </sub>
          </sub>
        </mul>
      </horizontal>
      <vertical>
        <add>
          <sin>
            <sin>
              <add>
                <segment_id />
                <time />
              </add>
            </sin>
          </sin>
          <div>
            <sin>
              <mul>
                <time />
                <const value="0.3007799938525979" />
              </mul>
            </sin>
            <mul>
              <sin>
                <segment_id />
              </sin>
              <sub>
                <time />
                <lrf />
              </sub>
            </mul>
          </div>
        </add>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="7" fitness="73.00156053920315" generation="68" index="186" scene="corridor" terrain="rough" map_seed="6558433686966913989" trial_seeds="8882887348987012805">
    <genome version="2">
      <lrf orientation="67" range="30" threshold="32" />
      <horizontal>
        <mul>
          <sub>
            <div>
              <segment_id />
              <const value="0.7168762058188807" />
            </div>
            <mul>
              <sub>
                <add>
                  <time />
                  <div>
                    <cos>
                      <time />
                    </cos>
                    <const value="0.7168762058188807" />
                  </div>
                </add>
                <div>
                  <sin>
                    <lrf />
                  </sin>
                  <div>
                    <pi />
                    <time />
                  </div>
                </div>
              </sub>
              <sub>
                <div>
                  <sin>
                    <lrf />
                  </sin>
                  <sub>
                    <mul>
                      <div>
                        <pi />
                        <lrf />
                      </div>
                      <sub>
                        <segment_id />
                        <lrf />
                      </sub>
                    </mul>
                    <segment_id />
                  </sub>
                </div>
                <sub>
                  <cos>
                    <add>
                      <time />
                      <sub>
                        <mul>
                          <mul>
                            <add>
                              <time />
                              <div>
                                <cos>
                                  <time />
                                </cos>
                                <const value="0.7168762058188807" />
                              </div>
                            </add>
                            <sub>
                              <sub>
                                <segment_id />
                                <lrf />
                              </sub>
                              <sub>
                                <cos>
                                  <add>
                                    <time />
                                    <div>
                                      <cos>
                                        <time />
                                      </cos>
                                      <const value="0.7168762058188807" />
                                    </div>
                                  </add>
                                </cos>
                                <div>
                                  <const value="1.7630258894171507" />
                                  <lrf />
                                </div>
                              </sub>
                            </sub>
                          </mul>
                          <sub>
                            <div>
                              <div>
                                <segment_id />
                                <segment_id />
                              </div>
                              <add>
                                <time />
                                <div>
                                  <cos>
                                    <time />
                                  </cos>
                                  <const value="0.7168762058188807" />
                                </div>
                              </add>
                            </div>
                            <sin>
                              <time />
                            </sin>
                          </sub>
                        </mul>
                        <mul>
                          <mul>
                            <time />
                            <lrf />
                          </mul>
                          <add>
                            <pi />
                            <pi />
                          </add>
                        </mul>
                      </sub>
                    </add>
                  </cos>
                  <div>
                    <const value="1.7630258894171507" />
                    <lrf />
                  </div>
                </sub>
              </sub>
            </mul>
          </sub>
          <sub>
            <div>
              <div>
                <const value="0.9704200154958491" />
                <segment_id />
              </div>
              <cos>
                <time />
              </cos>
            </div>
            <sin>
              <time />
            </sin>
          </sub>
        </mul>
      </horizontal>
      <vertical>
        <add>
          <sin>
            <sin>
              <add>
                <segment_id />
                <time />
              </add>
            </sin>
          </sin>
          <div>
            <div>
              <cos>
                <adf />
              </cos>
              <mul>
                <sin>
                  <segment_id />
                </sin>
                <adf />
              </mul>
            </div>
            <mul>
              <sin>
                <segment_id />
              </sin>
              <sub>
                <time />
                <lrf />
              </sub>
            </mul>
          </div>
        </add>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="8" fitness="72.58398078665377" generation="39" index="51" scene="corridor" terrain="rough" map_seed="140858191551564649" trial_seeds="2739914444742852776">
    <genome version="2">
      <lrf orientation="67" range="30" threshold="21" />
      <horizontal>
        <mul>
          <sub>
            <div>
              <div>
                <segment_id />
                <segment_id />
              </div>
              <time />
            </div>
            <mul>
              <sub>
                <mul>
                  <div>
                    <pi />
                    <lrf />
                  </div>
                  <sub>
                    <segment_id />
                    <lrf />
                  </sub>
                </mul>
                <div>
                  <sin>
                    <lrf />
                  </sin>
                  <div>
                    <pi />
                    <time />
                  </div>
                </div>
              </sub>
              <sub>
                <div>
                  <div>
                    <cos>
                      <time />
                    </cos>
                    <segment_id />
                  </div>
                  <sub>
                    <mul>
                      <div>
                        <pi />
                        <lrf />
                      </div>
                      <sub>
                        <segment_id />
                        <lrf />
                      </sub>
                    </mul>
                    <segment_id />
                  </sub>
                </div>
                <sub>
                  <cos>
                    <add>
                      <time />
                      <sub>
                        <segment_id />
                        <sin>
                          <time />
                        </sin>
                      </sub>
                    </add>
                  </cos>
                  <div>
                    <const value="1.7630258894171507" />
                    <lrf />
                  </div>
                </sub>
              </sub>
            </mul>
          </sub>
          <sub>
            <div>
              <div>
                <const value="0.9704200154958491" />
                <segment_id />
              </div>
              <cos>
                <time />
              </cos>
            </div>
            <sin>
              <time />
            </sin>
          </sub>
        </mul>
      </horizontal>
      <vertical>
        <add>
          <sin>
            <sin>
              <add>
                <segment_id />
                <time />
              </add>
            </sin>
          </sin>
          <div>
            <mul>
              <sin>
                <time />
              </sin>
              <cos>
                <adf />
              </cos>
            </mul>
            <mul>
              <sin>
                <segment_id />
              </sin>
              <sub>
                <time />
                <lrf />
              </sub>
            </mul>
          </div>
        </add>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="9" fitness="72.34204338198731" generation="40" index="183" scene="corridor" terrain="rough" map_seed="1764218067511609403" trial_seeds="18095115174748149484">
    <genome version="2">
      <lrf orientation="67" range="171" threshold="32" />
      <horizontal>
        <mul>
          <mul>
            <time />
            <lrf />
          </mul>
          <sub>
            <div>
              <div>
                <segment_id />
                <segment_id />
              </div>
              <cos>
                <pi />
              </cos>
            </div>
            <sub>
              <sub>
                <add>
                  <pi />
                  <pi />
                </add>
                <sub>
                  <const value="0.06959973188150248" />
                  <const value="1.7461514587211548" />
                </sub>
              </sub>
              <mul>
                <cos>
                  <add>
                    <time />
                    <time />
                  </add>
                </cos>
                <mul>
                  <sub>
                    <mul>
                      <div>
                        <pi />
                        <lrf />
                      </div>
                      <sub>
                        <segment_id />
                        <lrf />
                      </sub>
                    </mul>
                    <div>
                      <pi />
                      <time />
                    </div>
                  </sub>
                  <sub>
                    <div>
                      <div>
                        <segment_id />
                        <segment_id />
                      </div>
                      <sub>
                        <sub>
                          <div>
                            <div>
                              <segment_id />
                              <segment_id />
                            </div>
                            <cos>
                              <time />
                            </cos>
                          </div>
                          <sub>
                            <div>
                              <cos>
                                <time />
                              </cos>
                              <div>
                                <div>
                                  <segment_id />
                                  <segment_id />
                                </div>
                                <cos>
                                  <time />
                                </cos>
                              </div>
                            </div>
                            <div>
                              <div>
                                <pi />
                                <lrf />
                              </div>
                              <lrf />
                            </div>
                          </sub>
                        </sub>
                        <segment_id />
                      </sub>
                    </div>
                    <sub>
                      <sin>
                        <time />
                      </sin>
                      <div>
                        <const value="1.7630258894171507" />
                        <lrf />
                      </div>
                    </sub>
                  </sub>
                </mul>
              </mul>
            </sub>
          </sub>
        </mul>
      </horizontal>
      <vertical>
        <add>
          <sin>
            <add>
              <segment_id />
              <time />
            </add>
          </sin>
          <div>
            <add>
              <lrf />
              <sin>
                <div>
                  <sub>
                    <time />
                    <time />
                  </sub>
                  <segment_id />
                </div>
              </sin>
            </add>
            <mul>
              <sin>
                <segment_id />
              </sin>
              <sub>
                <time />
                <lrf />
              </sub>
            </mul>
          </div>
        </add>
      </vertical>
    </genome>
  </entry>
</hall_of_fame>
