<?xml version="1.0" encoding="UTF-8"?>
<hall_of_fame version="1" size="10" aggregate="mean">
  <entry stage="2" rank="0" fitness="79.47604848670221" generation="76" index="97" scene="corridor" terrain="rough" map_seed="1512116365839405308" trial_seeds="13624820357387706722">
    <genome version="2">
      <lrf orientation="151" range="24" threshold="235" />
      <horizontal>
        <div>
          <sin>
            <cos>
              <time />
            </cos>
          </sin>
          <sin>
            <add>
              <add>
                <lrf />
                <add>
                  <add>
                    <add>
                      <lrf />
                      <segment_id />
                    </add>
                    <add>
                      <segment_id />
                      <lrf />
                    </add>
                  </add>
                  <add>
                    <segment_id />
                    <lrf />
                  </add>
                </add>
              </add>
              <sub>
                <add>
                  <segment_id />
                  <lrf />
                </add>
                <const value="1.898684281330127" />
              </sub>
            </add>
          </sin>
        </div>
      </horizontal>
      <vertical>
        <add>
          <sin>
            <sub>
              <adf />
              <adf />
            </sub>
          </sin>
          <add>
            <div>
              <div>
                <sub>
                  <segment_id />
                  <segment_id />
                </sub>
                <add>
                  <pi />
                  <adf />
                </add>
              </div>
              <pi />
            </div>
            <sin>
              <add>
                <time />
                <segment_id />
              </add>
            </sin>
          </add>
        </add>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="1" fitness="77.03704153229125" generation="59" index="172" scene="corridor" terrain="rough" map_seed="4350886383912529725" trial_seeds="6909849690972991865">
    <genome version="2">
      <lrf orientation="151" range="24" threshold="23" />
      <horizontal>
        <sin>
          <sin>
            <mul>
              <sin>
                <cos>
                  <time />
                </cos>
              </sin>
              <sin>
                <add>
                  <add>
                    <lrf />
                    <segment_id />
                  </add>
                  <sin>
                    <add>
                      <segment_id />
                      <lrf />
                    </add>
                  </sin>
                </add>
              </sin>
            </mul>
          </sin>
        </sin>
      </horizontal>
      <vertical>
        <add>
          <div>
            <cos>
              <cos>
                <cos>
                  <time />
                </cos>
              </cos>
            </cos>
            <mul>
              <add>
                <pi />
                <pi />
              </add>
              <sub>
                <time />
                <const value="1.848287935272577" />
              </sub>
            </mul>
          </div>
          <add>
            <div>
              <div>
                <sub>
                  <segment_id />
                  <segment_id />
                </sub>
                <sub>
                  <time />
                  <const value="1.848287935272577" />
                </sub>
              </div>
              <mul>
                <div>
                  <mul>
                    <div>
                      <sub>
                        <time />
                        <segment_id />
                      </sub>
                      <pi />
                    </div>
                    <sin>
                      <cos>
                        <adf />
                      </cos>
                    </sin>
                  </mul>
                  <pi />
                </div>
                <mul>
                  <add>
                    <pi />
                    <pi />
                  </add>
                  <sub>
                    <time />
                    <const value="1.848287935272577" />
                  </sub>
                </mul>
              </mul>
            </div>
            <cos>
              <add>
                <time />
                <segment_id />
              </add>
            </cos>
          </add>
        </add>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="2" fitness="71.49694636154501" generation="53" index="48" scene="corridor" terrain="rough" map_seed="8858640450142905265" trial_seeds="15907386866022074859">
    <genome version="2">
      <lrf orientation="151" range="43" threshold="235" />
      <horizontal>
        <sin>
          <sin>
            <mul>
              <sin>
                <cos>
                  <time />
                </cos>
              </sin>
              <sin>
                <add>
                  <add>
                    <add>
                      <segment_id />
                      <lrf />
                    </add>
                    <segment_id />
                  </add>
                  <sin>
                    <add>
                      <add>
                        <lrf />
                        <segment_id />
                      </add>
                      <add>
                        <segment_id />
                        <lrf />
                      </add>
                    </add>
                  </sin>
                </add>
              </sin>
            </mul>
          </sin>
        </sin>
      </horizontal>
      <vertical>
        <add>
          <div>
            <cos>
              <cos>
                <cos>
                  <time />
                </cos>
              </cos>
            </cos>
            <mul>
              <add>
                <pi />
                <pi />
              </add>
              <sub>
                <time />
                <const value="1.848287935272577" />
              </sub>
            </mul>
          </div>
          <add>
            <div>
              <div>
                <sub>
                  <segment_id />
                  <segment_id />
                </sub>
                <sub>
                  <time />
                  <const value="1.848287935272577" />
                </sub>
              </div>
              <mul>
                <div>
                  <time />
                  <pi />
                </div>
                <mul>
                  <add>
                    <pi />
                    <pi />
                  </add>
                  <sub>
                    <time />
                    <const value="1.848287935272577" />
                  </sub>
                </mul>
              </mul>
            </div>
            <sin>
              <cos>
                <add>
                  <time />
                  <segment_id />
                </add>
              </cos>
            </sin>
          </add>
        </add>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="3" fitness="69.91388819928946" generation="72" index="66" scene="corridor" terrain="rough" map_seed="3966873296166101275" trial_seeds="6962474185953046361">
    <genome version="2">
      <lrf orientation="151" range="24" threshold="23" />
      <horizontal>
        <div>
          <sin>
            <sin>
              <add>
                <add>
                  <lrf />
                  <cos>
                    <time />
                  </cos>
                </add>
                <sub>
                  <pi />
                  <const value="1.898684281330127" />
                </sub>
              </add>
            </sin>
          </sin>
          <add>
            <lrf />
            <segment_id />
          </add>
        </div>
      </horizontal>
      <vertical>
        <add>
          <sin>
            <sub>
              <adf />
              <adf />
            </sub>
          </sin>
          <add>
            <div>
              <div>
                <sub>
                  <segment_id />
                  <segment_id />
                </sub>
                <add>
                  <pi />
                  <adf />
                </add>
              </div>
              <mul>
                <div>
                  <add>
                    <div>
                      <sub>
                        <time />
                        <const value="1.848287935272577" />
                      </sub>
                      <mul>
                        <div>
                          <cos>
                            <div>
                              <sin>
                                <div>
                                  <pi />
                                  <adf />
                                </div>
                              </sin>
                              <pi />
                            </div>
                          </cos>
                          <div>
                            <sin>
                              <sin>
                                <pi />
                              </sin>
                            </sin>
                            <add>
                              <cos>
                                <segment_id />
                              </cos>
                              <sin>
                                <segment_id />
                              </sin>
                            </add>
                          </div>
                        </div>
                        <sin>
                          <time />
                        </sin>
                      </mul>
                    </div>
                    <sin>
                      <cos>
                        <cos>
                          <add>
                            <time />
                            <segment_id />
                          </add>
                        </cos>
                      </cos>
                    </sin>
                  </add>
                  <pi />
                </div>
                <sin>
                  <add>
                    <div>
                      <mul>
                        <div>
                          <div>
                            <div>
                              <sub>
                                <sub>
                                  <segment_id />
                                  <segment_id />
                                </sub>
                                <segment_id />
                              </sub>
                              <add>
                                <pi />
                                <adf />
                              </add>
                            </div>
                            <div>
                              <mul>
                                <sin>
                                  <time />
                                </sin>
                                <sub>
                                  <time />
                                  <const value="1.848287935272577" />
                                </sub>
                              </mul>
                              <add>
                                <cos>
                                  <segment_id />
                                </cos>
                                <sin>
                                  <segment_id />
                                </sin>
                              </add>
                            </div>
                          </div>
                          <div>
                            <mul>
                              <add>
                                <pi />
                                <pi />
                              </add>
                              <sub>
                                <time />
                                <const value="1.848287935272577" />
                              </sub>
                            </mul>
                            <sub>
                              <time />
                              <segment_id />
                            </sub>
                          </div>
                        </div>
                        <time />
                      </mul>
                      <div>
                        <div>
                          <add>
                            <time />
                            <segment_id />
                          </add>
                          <div>
                            <mul>
                              <add>
                                <pi />
                                <pi />
                              </add>
                              <sub>
                                <time />
                                <const value="1.848287935272577" />
                              </sub>
                            </mul>
                            <add>
                              <cos>
                                <segment_id />
                              </cos>
                              <sin>
                                <segment_id />
                              </sin>
                            </add>
                          </div>
                        </div>
                        <sub>
                          <pi />
                          <adf />
                        </sub>
                      </div>
                    </div>
                    <cos>
                      <time />
                    </cos>
                  </add>
                </sin>
              </mul>
            </div>
            <sin>
              <add>
                <time />
                <segment_id />
              </add>
            </sin>
          </add>
        </add>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="4" fitness="66.15594382947388" generation="67" index="70" scene="corridor" terrain="rough" map_seed="3072513335876800595" trial_seeds="2822718950279067128">
    <genome version="2">
      <lrf orientation="151" range="43" threshold="235" />
      <horizontal>
        <div>
          <sin>
            <sin>
              <sin>
                <add>
                  <add>
                    <cos>
                      <sin>
                        <add>
                          <add>
                            <lrf />
                            <cos>
                              <time />
                            </cos>
                          </add>
                          <sub>
                            <pi />
                            <const value="1.898684281330127" />
                          </sub>
                        </add>
                      </sin>
                    </cos>
                    <segment_id />
                  </add>
                  <add>
                    <segment_id />
                    <lrf />
                  </add>
                </add>
              </sin>
            </sin>
          </sin>
          <cos>
            <sin>
              <cos>
                <sin>
                  <sub>
                    <sin>
                      <sub>
                        <div>
                          <cos>
                            <time />
                          </cos>
                          <cos>
                            <sin>
                              <sub>
                                <sin>
                                  <time />
                                </sin>
                                <add>
                                  <segment_id />
                                  <sin>
                                    <sin>
                                      <sub>
                                        <sin>
                                          <sub>
                                            <pi />
                                            <const value="1.898684281330127" />
                                          </sub>
                                        </sin>
                                        <cos>
                                          <time />
                                        </cos>
                                      </sub>
                                    </sin>
                                  </sin>
                                </add>
                              </sub>
                            </sin>
                          </cos>
                        </div>
                        <const value="1.898684281330127" />
                      </sub>
                    </sin>
                    <mul>
                      <add>
                        <lrf />
                        <segment_id />
                      </add>
                      <lrf />
                    </mul>
                  </sub>
                </sin>
              </cos>
            </sin>
          </cos>
        </div>
      </horizontal>
      <vertical>
        <add>
          <div>
            <cos>
              <add>
                <sin>
                  <time />
                </sin>
                <add>
                  <time />
                  <segment_id />
                </add>
              </add>
            </cos>
            <div>
              <time />
              <pi />
            </div>
          </div>
          <sub>
            <div>
              <div>
                <sub>
                  <segment_id />
                  <segment_id />
                </sub>
                <add>
                  <pi />
                  <adf />
                </add>
              </div>
              <cos>
                <sub>
                  <time />
                  <segment_id />
                </sub>
              </cos>
            </div>
            <cos>
              <sub>
                <time />
                <segment_id />
              </sub>
            </cos>
          </sub>
        </add>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="5" fitness="65.64755063938354" generation="69" index="52" scene="corridor" terrain="rough" map_seed="3025110232850433478" trial_seeds="16276529627706266434">
    <genome version="2">
      <lrf orientation="151" range="24" threshold="235" />
      <horizontal>
        <div>
          <sin>
            <cos>
              <time />
            </cos>
          </sin>
          <sin>
            <add>
              <add>
                <lrf />
                <add>
                  <add>
                    <add>
                      <lrf />
                      <segment_id />
                    </add>
                    <add>
                      <segment_id />
                      <lrf />
                    </add>
                  </add>
                  <add>
                    <segment_id />
                    <lrf />
                  </add>
                </add>
              </add>
              <sub>
                <pi />
                <const value="1.898684281330127" />
              </sub>
            </add>
          </sin>
        </div>
      </horizontal>
      <vertical>
        <add>
          <sin>
            <sub>
              <adf />
              <adf />
            </sub>
          </sin>
          <add>
            <div>
              <div>
                <sub>
                  <segment_id />
                  <segment_id />
                </sub>
                <mul>
                  <div>
                    <time />
                    <pi />
                  </div>
                  <cos>
                    <add>
                      <time />
                      <segment_id />
                    </add>
                  </cos>
                </mul>
              </div>
              <mul>
                <div>
                  <add>
                    <div>
                      <sub>
                        <time />
                        <const value="1.848287935272577" />
                      </sub>
                      <mul>
                        <div>
                          <cos>
                            <div>
                              <sin>
                                <div>
                                  <pi />
                                  <adf />
                                </div>
                              </sin>
                              <pi />
                            </div>
                          </cos>
                          <div>
                            <sin>
                              <sin>
                                <pi />
                              </sin>
                            </sin>
                            <add>
                              <cos>
                                <segment_id />
                              </cos>
                              <sin>
                                <segment_id />
                              </sin>
                            </add>
                          </div>
                        </div>
                        <sin>
                          <time />
                        </sin>
                      </mul>
                    </div>
                    <sin>
                      <cos>
                        <add>
                          <time />
                          <segment_id />
                        </add>
                      </cos>
                    </sin>
                  </add>
                  <pi />
                </div>
                <sin>
                  <add>
                    <div>
                      <mul>
                        <div>
                          <sub>
                            <time />
                            <const value="1.848287935272577" />
                          </sub>
                          <sub>
                            <pi />
                            <adf />
                          </sub>
                        </div>
                        <time />
                      </mul>
                      <div>
                        <div>
                          <add>
                            <time />
                            <segment_id />
                          </add>
                          <div>
                            <mul>
                              <add>
                                <pi />
                                <pi />
                              </add>
                              <sub>
                                <time />
                                <const value="1.848287935272577" />
                              </sub>
                            </mul>
                            <add>
                              <cos>
                                <segment_id />
                              </cos>
                              <sin>
                                <segment_id />
                              </sin>
                            </add>
                          </div>
                        </div>
                        <sub>
                          <pi />
                          <mul>
                            <add>
                              <pi />
                              <pi />
                            </add>
                            <sub>
                              <time />
                              <const value="1.848287935272577" />
                            </sub>
                          </mul>
                        </sub>
                      </div>
                    </div>
                    <cos>
                      <time />
                    </cos>
                  </add>
                </sin>
              </mul>
            </div>
            <sin>
              <add>
                <time />
                <segment_id />
              </add>
            </sin>
          </add>
        </add>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="6" fitness="64.19885484774039" generation="63" index="2" scene="corridor" terrain="rough" map_seed="4013611194929691116" trial_seeds="420734666845442325">
    <genome version="2">
      <lrf orientation="151" range="24" threshold="68" />
      <horizontal>
        <sin>
          <sin>
            <mul>
              <sin>
                <cos>
                  <time />
                </cos>
              </sin>
              <sin>
                <add>
                  <add>
                    <lrf />
                    <segment_id />
                  </add>
                  <add>
                    <segment_id />
                    <lrf />
                  </add>
                </add>
              </sin>
            </mul>
          </sin>
        </sin>
      </horizontal>
      <vertical>
        <add>
          <div>
            <cos>
              <cos>
                <cos>
                  <time />
                </cos>
              </cos>
            </cos>
            <mul>
              <add>
                <pi />
                <pi />
              </add>
              <sub>
                <time />
                <const value="1.848287935272577" />
              </sub>
            </mul>
          </div>
          <add>
            <div>
              <div>
                <sub>
                  <segment_id />
                  <segment_id />
                </sub>
                <sub>
                  <time />
                  <const value="1.848287935272577" />
                </sub>
              </div>
              <div>
                <div>
                  <mul>
                    <segment_id />
                    <const value="1.6459883928982686" />
                  </mul>
                  <lrf />
                </div>
                <segment_id />
              </div>
            </div>
            <cos>
              <add>
                <time />
                <segment_id />
              </add>
            </cos>
          </add>
        </add>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="7" fitness="63.965843440982134" generation="58" index="92" scene="corridor" terrain="rough" map_seed="1903969103764232196" trial_seeds="4954322033072202980">
    <genome version="2">
      <lrf orientation="151" range="24" threshold="23" />
      <horizontal>
        <sin>
          <sin>
            <mul>
              <sin>
                <cos>
                  <time />
                </cos>
              </sin>
              <sin>
                <add>
                  <add>
                    <lrf />
                    <segment_id />
                  </add>
                  <sin>
                    <add>
                      <segment_id />
                      <lrf />
                    </add>
                  </sin>
                </add>
              </sin>
            </mul>
          </sin>
        </sin>
      </horizontal>
      <vertical>
        <add>
          <div>
            <cos>
              <cos>
                <cos>
                  <time />
                </cos>
              </cos>
            </cos>
            <mul>
              <add>
                <pi />
                <pi />
              </add>
              <sub>
                <time />
                <const value="1.848287935272577" />
              </sub>
            </mul>
          </div>
          <add>
            <div>
              <div>
                <sub>
                  <segment_id />
                  <segment_id />
                </sub>
                <sub>
                  <time />
                  <const value="1.848287935272577" />
                </sub>
              </div>
              <mul>
                <div>
                  <time />
                  <pi />
                </div>
                <mul>
                  <add>
                    <pi />
                    <pi />
                  </add>
                  <sub>
                    <time />
                    <const value="1.848287935272577" />
                  </sub>
                </mul>
              </mul>
            </div>
            <cos>
              <add>
                <time />
                <segment_id />
              </add>
            </cos>
          </add>
        </add>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="8" fitness="61.21321753152016" generation="75" index="10" scene="corridor" terrain="rough" map_seed="6116936987114014630" trial_seeds="12107152439794230641">
    <genome version="2">
      <lrf orientation="151" range="24" threshold="235" />
      <horizontal>
        <div>
          <sin>
            <cos>
              <time />
            </cos>
          </sin>
          <sin>
            <add>
              <add>
                <lrf />
                <add>
                  <add>
                    <add>
                      <lrf />
                      <segment_id />
                    </add>
                    <add>
                      <segment_id />
                      <lrf />
                    </add>
                  </add>
                  <add>
                    <segment_id />
                    <lrf />
                  </add>
                </add>
              </add>
              <sub>
                <pi />
                <const value="1.898684281330127" />
              </sub>
            </add>
          </sin>
        </div>
      </horizontal>
      <vertical>
        <add>
          <sin>
            <sub>
              <adf />
              <adf />
            </sub>
          </sin>
          <add>
            <div>
              <div>
                <sub>
                  <segment_id />
                  <segment_id />
                </sub>
                <mul>
                  <div>
                    <time />
                    <pi />
                  </div>
                  <cos>
                    <add>
                      <time />
                      <segment_id />
                    </add>
                  </cos>
                </mul>
              </div>
              <mul>
                <div>
                  <add>
                    <div>
                      <sub>
                        <time />
                        <const value="1.848287935272577" />
                      </sub>
                      <mul>
                        <div>
                          <cos>
                            <div>
                              <sin>
                                <div>
                                  <pi />
                                  <adf />
                                </div>
                              </sin>
                              <pi />
                            </div>
                          </cos>
                          <div>
                            <sin>
                              <sin>
                                <pi />
                              </sin>
                            </sin>
                            <add>
                              <cos>
                                <segment_id />
                              </cos>
                              <sin>
                                <segment_id />
                              </sin>
                            </add>
                          </div>
                        </div>
                        <sin>
                          <time />
                        </sin>
                      </mul>
                    </div>
                    <sin>
                      <cos>
                        <add>
                          <time />
                          <segment_id />
                        </add>
                      </cos>
                    </sin>
                  </add>
                  <pi />
                </div>
                <sin>
                  <add>
                    <div>
                      <mul>
                        <div>
                          <sub>
                            <time />
                            <const value="1.848287935272577" />
                          </sub>
                          <sub>
                            <pi />
                            <adf />
                          </sub>
                        </div>
                        <time />
                      </mul>
                      <div>
                        <div>
                          <add>
                            <time />
                            <segment_id />
                          </add>
                          <div>
                            <sub>
                              <time />
                              <const value="1.848287935272577" />
                            </sub>
                            <add>
                              <cos>
                                <segment_id />
                              </cos>
                              <sin>
                                <segment_id />
                              </sin>
                            </add>
                          </div>
                        </div>
                        <sub>
                          <pi />
                          <mul>
                            <add>
                              <pi />
                              <pi />
                            </add>
                            <sub>
                              <time />
                              <const value="1.848287935272577" />
                            </sub>
                          </mul>
                        </sub>
                      </div>
                    </div>
                    <cos>
                      <time />
                    </cos>
                  </add>
                </sin>
              </mul>
            </div>
            <sin>
              <add>
                <time />
                <segment_id />
              </add>
            </sin>
          </add>
        </add>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="9" fitness="60.920251127728775" generation="9" index="49" scene="corridor" terrain="smooth" map_seed="1" trial_seeds="4900504795817205260">
    <genome version="2">
      <lrf orientation="126" range="43" threshold="68" />
      <horizontal>
        <mul>
          <add>
            <add>
              <lrf />
              <segment_id />
            </add>
            <add>
              <segment_id />
              <lrf />
            </add>
          </add>
          <sin>
            <cos>
              <time />
            </cos>
          </sin>
        </mul>
      </horizontal>
      <vertical>
        <div>
          <sub>
            <sub>
              <pi />
              <const value="1.378030804434728" />
            </sub>
            <add>
              <cos>
                <segment_id />
              </cos>
              <mul>
                <time />
                <time />
              </mul>
            </add>
          </sub>
          <cos>
            <sub>
              <time />
              <segment_id />
            </sub>
          </cos>
        </div>
      </vertical>
    </genome>
  </entry>
</hall_of_fame>
