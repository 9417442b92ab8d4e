<?xml version="1.0" encoding="UTF-8"?>
<hall_of_fame version="1" size="10" aggregate="mean">
  <entry stage="2" rank="0" fitness="111.91275234193267" generation="32" index="128" scene="corridor" terrain="rough" map_seed="6908439134482620355" trial_seeds="2271771452215108890">
    <genome version="2">
      <lrf orientation="104" range="133" threshold="215" />
      <horizontal>
        <add>
          <div>
            <add>
              <sub>
                <time />
                <pi />
              </sub>
              <sub>
                <mul>
                  <sin>
                    <cos>
                      <pi />
                    </cos>
                  </sin>
                  <add>
                    <cos>
                      <mul>
                        <sub>
                          <pi />
                          <const value="0.5393149237872565" />
                        </sub>
                        <mul>
                          <lrf />
                          <div>
                            <time />
                            <add>
                              <sub>
                                <sin>
                                  <div>
                                    <mul>
                                      <lrf />
                                      <pi />
                                    </mul>
                                    <sin>
                                      <add>
                                        <sub>
                                          <add>
                                            <pi />
                                            <lrf />
                                          </add>
                                          <segment_id />
                                        </sub>
                                        <add>
                                          <div>
                                            <segment_id />
                                            <time />
                                          </div>
                                          <sin>
                                            <const value="1.731272203199024" />
                                          </sin>
                                        </add>
                                      </add>
                                    </sin>
                                  </div>
                                </sin>
                                <sub>
                                  <const value="0.4435111909079472" />
                                  <sub>
                                    <cos>
                                      <pi />
                                    </cos>
                                    <sub>
                                      <mul>
                                        <pi />
                                        <const value="1.3446967392369322" />
                                      </mul>
                                      <mul>
                                        <add>
                                          <segment_id />
                                          <const value="1.7197550154294223" />
                                        </add>
                                        <div>
                                          <segment_id />
                                          <const value="0.49900485257949856" />
                                        </div>
                                      </mul>
                                    </sub>
                                  </sub>
                                </sub>
                              </sub>
                              <sin>
                                <div>
                                  <segment_id />
                                  <time />
                                </div>
                              </sin>
                            </add>
                          </div>
                        </mul>
                      </mul>
                    </cos>
                    <mul>
                      <pi />
                      <mul>
                        <add>
                          <segment_id />
                          <time />
                        </add>
                        <add>
                          <segment_id />
                          <time />
                        </add>
                      </mul>
                    </mul>
                  </add>
                </mul>
                <sub>
                  <sin>
                    <mul>
                      <mul>
                        <sub>
                          <pi />
                          <cos>
                            <segment_id />
                          </cos>
                        </sub>
                        <cos>
                          <cos>
                            <time />
                          </cos>
                        </cos>
                      </mul>
                      <sub>
                        <sin>
                          <add>
                            <segment_id />
                            <time />
                          </add>
                        </sin>
                        <mul>
                          <lrf />
                          <add>
                            <const value="0.265341108258232" />
                            <cos>
                              <mul>
                                <time />
                                <lrf />
                              </mul>
                            </cos>
                          </add>
                        </mul>
                      </sub>
                    </mul>
                  </sin>
                  <mul>
                    <sub>
                      <pi />
                      <cos>
                        <segment_id />
                      </cos>
                    </sub>
                    <cos>
                      <cos>
                        <time />
                      </cos>
                    </cos>
                  </mul>
                </sub>
              </sub>
            </add>
            <sin>
              <add>
                <segment_id />
                <time />
              </add>
            </sin>
          </div>
          <mul>
            <lrf />
            <const value="0.43321735154098784" />
          </mul>
        </add>
      </horizontal>
      <vertical>
        <sub>
          <sub>
            <add>
              <pi />
              <const value="0.5848296550763692" />
            </add>
            <add>
              <adf />
              <cos>
                <time />
              </cos>
            </add>
          </sub>
          <mul>
            <lrf />
            <add>
              <div>
                <sub>
                  <cos>
                    <time />
                  </cos>
                  <time />
                </sub>
                <sin>
                  <segment_id />
                </sin>
              </div>
              <div>
                <sub>
                  <add>
                    <adf />
                    <time />
                  </add>
                  <cos>
                    <adf />
                  </cos>
                </sub>
                <adf />
              </div>
            </add>
          </mul>
        </sub>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="1" fitness="109.80243009702707" generation="36" index="147" scene="corridor" terrain="rough" map_seed="5672516097833322983" trial_seeds="2865141833980821861">
    <genome version="2">
      <lrf orientation="104" range="133" threshold="215" />
      <horizontal>
        <add>
          <div>
            <add>
              <sub>
                <time />
                <pi />
              </sub>
              <sub>
                <mul>
                  <mul>
                    <const value="0.20406079271332778" />
                    <const value="0.011937660323899202" />
                  </mul>
                  <add>
                    <cos>
                      <mul>
                        <sub>
                          <pi />
                          <const value="0.5393149237872565" />
                        </sub>
                        <mul>
                          <lrf />
                          <div>
                            <time />
                            <add>
                              <sub>
                                <sin>
                                  <div>
                                    <mul>
                                      <lrf />
                                      <pi />
                                    </mul>
                                    <mul>
                                      <sub>
                                        <pi />
                                        <cos>
                                          <segment_id />
                                        </cos>
                                      </sub>
                                      <cos>
                                        <cos>
                                          <time />
                                        </cos>
                                      </cos>
                                    </mul>
                                  </div>
                                </sin>
                                <sub>
                                  <const value="0.4435111909079472" />
                                  <sub>
                                    <cos>
                                      <pi />
                                    </cos>
                                    <sub>
                                      <mul>
                                        <lrf />
                                        <add>
                                          <const value="0.265341108258232" />
                                          <cos>
                                            <div>
                                              <time />
                                              <segment_id />
                                            </div>
                                          </cos>
                                        </add>
                                      </mul>
                                      <mul>
                                        <add>
                                          <segment_id />
                                          <const value="1.7197550154294223" />
                                        </add>
                                        <div>
                                          <segment_id />
                                          <const value="0.49900485257949856" />
                                        </div>
                                      </mul>
                                    </sub>
                                  </sub>
                                </sub>
                              </sub>
                              <sin>
                                <div>
                                  <segment_id />
                                  <time />
                                </div>
                              </sin>
                            </add>
                          </div>
                        </mul>
                      </mul>
                    </cos>
                    <mul>
                      <pi />
                      <mul>
                        <add>
                          <segment_id />
                          <time />
                        </add>
                        <div>
                          <time />
                          <add>
                            <sub>
                              <sin>
                                <div>
                                  <mul>
                                    <lrf />
                                    <pi />
                                  </mul>
                                  <mul>
                                    <sin>
                                      <add>
                                        <segment_id />
                                        <time />
                                      </add>
                                    </sin>
                                    <cos>
                                      <cos>
                                        <time />
                                      </cos>
                                    </cos>
                                  </mul>
                                </div>
                              </sin>
                              <sub>
                                <const value="0.4435111909079472" />
                                <sub>
                                  <cos>
                                    <pi />
                                  </cos>
                                  <sub>
                                    <mul>
                                      <pi />
                                      <const value="1.3446967392369322" />
                                    </mul>
                                    <mul>
                                      <add>
                                        <segment_id />
                                        <const value="1.7197550154294223" />
                                      </add>
                                      <div>
                                        <segment_id />
                                        <const value="0.49900485257949856" />
                                      </div>
                                    </mul>
                                  </sub>
                                </sub>
                              </sub>
                            </sub>
                            <sin>
                              <div>
                                <segment_id />
                                <time />
                              </div>
                            </sin>
                          </add>
                        </div>
                      </mul>
                    </mul>
                  </add>
                </mul>
                <sub>
                  <sin>
                    <mul>
                      <sub>
                        <mul>
                          <mul>
                            <const value="0.20406079271332778" />
                            <const value="0.011937660323899202" />
                          </mul>
                          <add>
                            <cos>
                              <mul>
                                <sub>
                                  <pi />
                                  <const value="0.5393149237872565" />
                                </sub>
                                <mul>
                                  <lrf />
                                  <div>
                                    <time />
                                    <add>
                                      <sub>
                                        <sin>
                                          <div>
                                            <mul>
                                              <lrf />
                                              <pi />
                                            </mul>
                                            <mul>
                                              <sub>
                                                <pi />
                                                <cos>
                                                  <segment_id />
                                                </cos>
                                              </sub>
                                              <cos>
                                                <cos>
                                                  <time />
                                                </cos>
                                              </cos>
                                            </mul>
                                          </div>
                                        </sin>
                                        <sub>
                                          <const value="0.4435111909079472" />
                                          <sub>
                                            <cos>
                                              <pi />
                                            </cos>
                                            <sub>
                                              <mul>
                                                <lrf />
                                                <add>
                                                  <const value="0.265341108258232" />
                                                  <cos>
                                                    <div>
                                                      <time />
                                                      <segment_id />
                                                    </div>
                                                  </cos>
                                                </add>
                                              </mul>
                                              <mul>
                                                <add>
                                                  <segment_id />
                                                  <const value="1.7197550154294223" />
                                                </add>
                                                <div>
                                                  <segment_id />
                                                  <const value="0.49900485257949856" />
                                                </div>
                                              </mul>
                                            </sub>
                                          </sub>
                                        </sub>
                                      </sub>
                                      <sin>
                                        <div>
                                          <segment_id />
                                          <time />
                                        </div>
                                      </sin>
                                    </add>
                                  </div>
                                </mul>
                              </mul>
                            </cos>
                            <mul>
                              <pi />
                              <mul>
                                <add>
                                  <segment_id />
                                  <time />
                                </add>
                                <div>
                                  <div>
                                    <time />
                                    <segment_id />
                                  </div>
                                  <cos>
                                    <div>
                                      <div>
                                        <time />
                                        <segment_id />
                                      </div>
                                      <div>
                                        <div>
                                          <time />
                                          <segment_id />
                                        </div>
                                        <sub>
                                          <time />
                                          <segment_id />
                                        </sub>
                                      </div>
                                    </div>
                                  </cos>
                                </div>
                              </mul>
                            </mul>
                          </add>
                        </mul>
                        <sub>
                          <sin>
                            <mul>
                              <cos>
                                <pi />
                              </cos>
                              <sub>
                                <sin>
                                  <add>
                                    <segment_id />
                                    <time />
                                  </add>
                                </sin>
                                <mul>
                                  <lrf />
                                  <add>
                                    <const value="0.265341108258232" />
                                    <cos>
                                      <mul>
                                        <time />
                                        <lrf />
                                      </mul>
                                    </cos>
                                  </add>
                                </mul>
                              </sub>
                            </mul>
                          </sin>
                          <mul>
                            <sub>
                              <pi />
                              <cos>
                                <segment_id />
                              </cos>
                            </sub>
                            <cos>
                              <div>
                                <div>
                                  <time />
                                  <segment_id />
                                </div>
                                <div>
                                  <div>
                                    <time />
                                    <segment_id />
                                  </div>
                                  <sub>
                                    <time />
                                    <segment_id />
                                  </sub>
                                </div>
                              </div>
                            </cos>
                          </mul>
                        </sub>
                      </sub>
                      <sub>
                        <sin>
                          <add>
                            <segment_id />
                            <time />
                          </add>
                        </sin>
                        <mul>
                          <lrf />
                          <add>
                            <const value="0.265341108258232" />
                            <cos>
                              <mul>
                                <time />
                                <lrf />
                              </mul>
                            </cos>
                          </add>
                        </mul>
                      </sub>
                    </mul>
                  </sin>
                  <mul>
                    <sub>
                      <pi />
                      <cos>
                        <segment_id />
                      </cos>
                    </sub>
                    <cos>
                      <div>
                        <div>
                          <time />
                          <segment_id />
                        </div>
                        <cos>
                          <pi />
                        </cos>
                      </div>
                    </cos>
                  </mul>
                </sub>
              </sub>
            </add>
            <sin>
              <add>
                <segment_id />
                <time />
              </add>
            </sin>
          </div>
          <mul>
            <lrf />
            <const value="0.43321735154098784" />
          </mul>
        </add>
      </horizontal>
      <vertical>
        <sub>
          <sub>
            <add>
              <pi />
              <const value="0.5848296550763692" />
            </add>
            <add>
              <adf />
              <sub>
                <const value="1.5839361031980435" />
                <const value="1.6303082457486715" />
              </sub>
            </add>
          </sub>
          <mul>
            <lrf />
            <add>
              <div>
                <sub>
                  <cos>
                    <time />
                  </cos>
                  <add>
                    <adf />
                    <cos>
                      <time />
                    </cos>
                  </add>
                </sub>
                <sin>
                  <segment_id />
                </sin>
              </div>
              <div>
                <sin>
                  <segment_id />
                </sin>
                <adf />
              </div>
            </add>
          </mul>
        </sub>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="2" fitness="108.4834118663787" generation="33" index="94" scene="corridor" terrain="rough" map_seed="2680152664164411843" trial_seeds="6046259488432766695">
    <genome version="2">
      <lrf orientation="104" range="133" threshold="215" />
      <horizontal>
        <add>
          <div>
            <add>
              <sub>
                <time />
                <pi />
              </sub>
              <sub>
                <mul>
                  <mul>
                    <const value="0.20406079271332778" />
                    <const value="0.011937660323899202" />
                  </mul>
                  <add>
                    <cos>
                      <mul>
                        <sub>
                          <pi />
                          <const value="0.5393149237872565" />
                        </sub>
                        <mul>
                          <lrf />
                          <div>
                            <time />
                            <add>
                              <sub>
                                <sin>
                                  <div>
                                    <mul>
                                      <lrf />
                                      <pi />
                                    </mul>
                                    <mul>
                                      <add>
                                        <segment_id />
                                        <time />
                                      </add>
                                      <cos>
                                        <cos>
                                          <time />
                                        </cos>
                                      </cos>
                                    </mul>
                                  </div>
                                </sin>
                                <sub>
                                  <const value="0.4435111909079472" />
                                  <sub>
                                    <cos>
                                      <pi />
                                    </cos>
                                    <sub>
                                      <mul>
                                        <pi />
                                        <const value="1.3446967392369322" />
                                      </mul>
                                      <mul>
                                        <add>
                                          <segment_id />
                                          <const value="1.7197550154294223" />
                                        </add>
                                        <div>
                                          <segment_id />
                                          <const value="0.49900485257949856" />
                                        </div>
                                      </mul>
                                    </sub>
                                  </sub>
                                </sub>
                              </sub>
                              <sin>
                                <div>
                                  <segment_id />
                                  <time />
                                </div>
                              </sin>
                            </add>
                          </div>
                        </mul>
                      </mul>
                    </cos>
                    <mul>
                      <pi />
                      <mul>
                        <add>
                          <segment_id />
                          <time />
                        </add>
                        <div>
                          <div>
                            <time />
                            <segment_id />
                          </div>
                          <div>
                            <div>
                              <time />
                              <segment_id />
                            </div>
                            <sub>
                              <time />
                              <segment_id />
                            </sub>
                          </div>
                        </div>
                      </mul>
                    </mul>
                  </add>
                </mul>
                <sub>
                  <sin>
                    <mul>
                      <cos>
                        <pi />
                      </cos>
                      <sub>
                        <sin>
                          <add>
                            <segment_id />
                            <time />
                          </add>
                        </sin>
                        <mul>
                          <lrf />
                          <add>
                            <const value="0.265341108258232" />
                            <cos>
                              <mul>
                                <time />
                                <lrf />
                              </mul>
                            </cos>
                          </add>
                        </mul>
                      </sub>
                    </mul>
                  </sin>
                  <mul>
                    <sub>
                      <pi />
                      <cos>
                        <segment_id />
                      </cos>
                    </sub>
                    <cos>
                      <cos>
                        <time />
                      </cos>
                    </cos>
                  </mul>
                </sub>
              </sub>
            </add>
            <sin>
              <add>
                <segment_id />
                <time />
              </add>
            </sin>
          </div>
          <mul>
            <lrf />
            <const value="0.43321735154098784" />
          </mul>
        </add>
      </horizontal>
      <vertical>
        <sub>
          <sub>
            <add>
              <pi />
              <const value="0.5848296550763692" />
            </add>
            <add>
              <adf />
              <cos>
                <time />
              </cos>
            </add>
          </sub>
          <mul>
            <lrf />
            <add>
              <sub>
                <const value="1.5839361031980435" />
                <const value="1.6303082457486715" />
              </sub>
              <time />
            </add>
          </mul>
        </sub>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="3" fitness="107.68485652637742" generation="36" index="69" scene="corridor" terrain="rough" map_seed="5672516097833322983" trial_seeds="2865141833980821861">
    <genome version="2">
      <lrf orientation="104" range="133" threshold="215" />
      <horizontal>
        <add>
          <div>
            <add>
              <sub>
                <time />
                <pi />
              </sub>
              <sub>
                <mul>
                  <sin>
                    <cos>
                      <pi />
                    </cos>
                  </sin>
                  <add>
                    <cos>
                      <pi />
                    </cos>
                    <mul>
                      <pi />
                      <mul>
                        <add>
                          <segment_id />
                          <time />
                        </add>
                        <div>
                          <div>
                            <time />
                            <segment_id />
                          </div>
                          <div>
                            <lrf />
                            <sub>
                              <time />
                              <segment_id />
                            </sub>
                          </div>
                        </div>
                      </mul>
                    </mul>
                  </add>
                </mul>
                <sub>
                  <sin>
                    <mul>
                      <mul>
                        <sub>
                          <pi />
                          <cos>
                            <segment_id />
                          </cos>
                        </sub>
                        <add>
                          <const value="0.265341108258232" />
                          <lrf />
                        </add>
                      </mul>
                      <sub>
                        <sin>
                          <add>
                            <segment_id />
                            <time />
                          </add>
                        </sin>
                        <mul>
                          <lrf />
                          <add>
                            <const value="0.265341108258232" />
                            <cos>
                              <mul>
                                <time />
                                <lrf />
                              </mul>
                            </cos>
                          </add>
                        </mul>
                      </sub>
                    </mul>
                  </sin>
                  <mul>
                    <time />
                    <cos>
                      <cos>
                        <time />
                      </cos>
                    </cos>
                  </mul>
                </sub>
              </sub>
            </add>
            <sin>
              <add>
                <segment_id />
                <time />
              </add>
            </sin>
          </div>
          <mul>
            <lrf />
            <const value="0.43321735154098784" />
          </mul>
        </add>
      </horizontal>
      <vertical>
        <sub>
          <sub>
            <add>
              <pi />
              <add>
                <pi />
                <const value="0.5848296550763692" />
              </add>
            </add>
            <add>
              <adf />
              <cos>
                <time />
              </cos>
            </add>
          </sub>
          <mul>
            <lrf />
            <add>
              <div>
                <sub>
                  <cos>
                    <time />
                  </cos>
                  <add>
                    <adf />
                    <sub>
                      <add>
                        <pi />
                        <const value="0.5848296550763692" />
                      </add>
                      <add>
                        <adf />
                        <cos>
                          <time />
                        </cos>
                      </add>
                    </sub>
                  </add>
                </sub>
                <sin>
                  <segment_id />
                </sin>
              </div>
              <div>
                <sub>
                  <div>
                    <add>
                      <div>
                        <segment_id />
                        <sin>
                          <segment_id />
                        </sin>
                      </div>
                      <div>
                        <sub>
                          <cos>
                            <sin>
                              <cos>
                                <sin>
                                  <sin>
                                    <sin>
                                      <segment_id />
                                    </sin>
                                  </sin>
                                </sin>
                              </cos>
                            </sin>
                          </cos>
                          <cos>
                            <adf />
                          </cos>
                        </sub>
                        <adf />
                      </div>
                    </add>
                    <sin>
                      <segment_id />
                    </sin>
                  </div>
                  <cos>
                    <adf />
                  </cos>
                </sub>
                <adf />
              </div>
            </add>
          </mul>
        </sub>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="4" fitness="107.53585997874495" generation="34" index="177" scene="corridor" terrain="rough" map_seed="9049267240519219125" trial_seeds="17644181983045789472">
    <genome version="2">
      <lrf orientation="104" range="227" threshold="143" />
      <horizontal>
        <add>
          <div>
            <add>
              <sub>
                <time />
                <pi />
              </sub>
              <sub>
                <mul>
                  <sin>
                    <cos>
                      <pi />
                    </cos>
                  </sin>
                  <add>
                    <cos>
                      <mul>
                        <sub>
                          <pi />
                          <const value="0.5393149237872565" />
                        </sub>
                        <cos>
                          <mul>
                            <time />
                            <time />
                          </mul>
                        </cos>
                      </mul>
                    </cos>
                    <mul>
                      <pi />
                      <mul>
                        <sin>
                          <const value="0.17275934318196962" />
                        </sin>
                        <div>
                          <time />
                          <sub>
                            <const value="0.30259764741726425" />
                            <const value="1.5421239937986846" />
                          </sub>
                        </div>
                      </mul>
                    </mul>
                  </add>
                </mul>
                <sub>
                  <sin>
                    <mul>
                      <cos>
                        <pi />
                      </cos>
                      <mul>
                        <sub>
                          <div>
                            <div>
                              <time />
                              <pi />
                            </div>
                            <time />
                          </div>
                          <sin>
                            <time />
                          </sin>
                        </sub>
                        <pi />
                      </mul>
                    </mul>
                  </sin>
                  <mul>
                    <sub>
                      <pi />
                      <cos>
                        <segment_id />
                      </cos>
                    </sub>
                    <cos>
                      <cos>
                        <time />
                      </cos>
                    </cos>
                  </mul>
                </sub>
              </sub>
            </add>
            <sin>
              <add>
                <segment_id />
                <time />
              </add>
            </sin>
          </div>
          <mul>
            <lrf />
            <add>
              <const value="0.16868176479829589" />
              <mul>
                <segment_id />
                <sin>
                  <pi />
                </sin>
              </mul>
            </add>
          </mul>
        </add>
      </horizontal>
      <vertical>
        <sub>
          <sub>
            <div>
              <sub>
                <div>
                  <add>
                    <div>
                      <lrf />
                      <sin>
                        <segment_id />
                      </sin>
                    </div>
                    <div>
                      <sub>
                        <cos>
                          <add>
                            <adf />
                            <cos>
                              <time />
                            </cos>
                          </add>
                        </cos>
                        <cos>
                          <adf />
                        </cos>
                      </sub>
                      <adf />
                    </div>
                  </add>
                  <sin>
                    <segment_id />
                  </sin>
                </div>
                <cos>
                  <adf />
                </cos>
              </sub>
              <adf />
            </div>
            <sub>
              <sub>
                <cos>
                  <adf />
                </cos>
                <add>
                  <adf />
                  <cos>
                    <time />
                  </cos>
                </add>
              </sub>
              <sin>
                <segment_id />
              </sin>
            </sub>
          </sub>
          <mul>
            <lrf />
            <add>
              <sin>
                <segment_id />
              </sin>
              <div>
                <add>
                  <sin>
                    <sin>
                      <mul>
                        <lrf />
                        <cos>
                          <sin>
                            <sub>
                              <pi />
                              <add>
                                <adf />
                                <sub>
                                  <sub>
                                    <cos>
                                      <adf />
                                    </cos>
                                    <add>
                                      <adf />
                                      <cos>
                                        <time />
                                      </cos>
                                    </add>
                                  </sub>
                                  <sin>
                                    <segment_id />
                                  </sin>
                                </sub>
                              </add>
                            </sub>
                          </sin>
                        </cos>
                      </mul>
                    </sin>
                  </sin>
                  <mul>
                    <pi />
                    <sub>
                      <const value="1.6754178416976517" />
                      <lrf />
                    </sub>
                  </mul>
                </add>
                <sin>
                  <sin>
                    <segment_id />
                  </sin>
                </sin>
              </div>
            </add>
          </mul>
        </sub>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="5" fitness="107.25380356515181" generation="37" index="65" scene="corridor" terrain="rough" map_seed="9205913869927124242" trial_seeds="32535535714555560">
    <genome version="2">
      <lrf orientation="104" range="133" threshold="215" />
      <horizontal>
        <add>
          <div>
            <add>
              <sub>
                <time />
                <pi />
              </sub>
              <sub>
                <mul>
                  <mul>
                    <const value="0.20406079271332778" />
                    <const value="0.011937660323899202" />
                  </mul>
                  <add>
                    <cos>
                      <mul>
                        <sub>
                          <pi />
                          <const value="0.5393149237872565" />
                        </sub>
                        <mul>
                          <lrf />
                          <div>
                            <time />
                            <add>
                              <sub>
                                <sin>
                                  <div>
                                    <mul>
                                      <lrf />
                                      <pi />
                                    </mul>
                                    <mul>
                                      <div>
                                        <mul>
                                          <const value="0.20406079271332778" />
                                          <sub>
                                            <pi />
                                            <const value="0.5393149237872565" />
                                          </sub>
                                        </mul>
                                        <cos>
                                          <segment_id />
                                        </cos>
                                      </div>
                                      <cos>
                                        <cos>
                                          <time />
                                        </cos>
                                      </cos>
                                    </mul>
                                  </div>
                                </sin>
                                <sub>
                                  <const value="0.4435111909079472" />
                                  <sub>
                                    <cos>
                                      <pi />
                                    </cos>
                                    <sub>
                                      <mul>
                                        <pi />
                                        <const value="1.3446967392369322" />
                                      </mul>
                                      <mul>
                                        <add>
                                          <segment_id />
                                          <const value="1.7197550154294223" />
                                        </add>
                                        <div>
                                          <segment_id />
                                          <const value="0.49900485257949856" />
                                        </div>
                                      </mul>
                                    </sub>
                                  </sub>
                                </sub>
                              </sub>
                              <sin>
                                <div>
                                  <segment_id />
                                  <time />
                                </div>
                              </sin>
                            </add>
                          </div>
                        </mul>
                      </mul>
                    </cos>
                    <mul>
                      <pi />
                      <mul>
                        <add>
                          <segment_id />
                          <time />
                        </add>
                        <div>
                          <div>
                            <time />
                            <segment_id />
                          </div>
                          <div>
                            <div>
                              <time />
                              <segment_id />
                            </div>
                            <sub>
                              <time />
                              <segment_id />
                            </sub>
                          </div>
                        </div>
                      </mul>
                    </mul>
                  </add>
                </mul>
                <sub>
                  <sin>
                    <mul>
                      <cos>
                        <pi />
                      </cos>
                      <sub>
                        <mul>
                          <lrf />
                          <add>
                            <const value="0.265341108258232" />
                            <sub>
                              <pi />
                              <const value="0.5393149237872565" />
                            </sub>
                          </add>
                        </mul>
                        <mul>
                          <lrf />
                          <add>
                            <const value="0.265341108258232" />
                            <cos>
                              <mul>
                                <time />
                                <lrf />
                              </mul>
                            </cos>
                          </add>
                        </mul>
                      </sub>
                    </mul>
                  </sin>
                  <mul>
                    <sub>
                      <pi />
                      <cos>
                        <segment_id />
                      </cos>
                    </sub>
                    <cos>
                      <cos>
                        <time />
                      </cos>
                    </cos>
                  </mul>
                </sub>
              </sub>
            </add>
            <sin>
              <add>
                <segment_id />
                <time />
              </add>
            </sin>
          </div>
          <mul>
            <lrf />
            <const value="0.43321735154098784" />
          </mul>
        </add>
      </horizontal>
      <vertical>
        <sub>
          <sub>
            <sin>
              <cos>
                <sin>
                  <sub>
                    <pi />
                    <sin>
                      <adf />
                    </sin>
                  </sub>
                </sin>
              </cos>
            </sin>
            <add>
              <adf />
              <cos>
                <time />
              </cos>
            </add>
          </sub>
          <mul>
            <lrf />
            <mul>
              <lrf />
              <add>
                <sin>
                  <segment_id />
                </sin>
                <div>
                  <add>
                    <sin>
                      <sin>
                        <mul>
                          <lrf />
                          <cos>
                            <sin>
                              <sub>
                                <pi />
                                <add>
                                  <adf />
                                  <sub>
                                    <sub>
                                      <cos>
                                        <adf />
                                      </cos>
                                      <add>
                                        <adf />
                                        <cos>
                                          <time />
                                        </cos>
                                      </add>
                                    </sub>
                                    <sin>
                                      <segment_id />
                                    </sin>
                                  </sub>
                                </add>
                              </sub>
                            </sin>
                          </cos>
                        </mul>
                      </sin>
                    </sin>
                    <mul>
                      <pi />
                      <sub>
                        <const value="1.6754178416976517" />
                        <lrf />
                      </sub>
                    </mul>
                  </add>
                  <sin>
                    <sin>
                      <segment_id />
                    </sin>
                  </sin>
                </div>
              </add>
            </mul>
          </mul>
        </sub>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="6" fitness="106.12476032581878" generation="37" index="190" scene="corridor" terrain="rough" map_seed="9205913869927124242" trial_seeds="32535535714555560">
    <genome version="2">
      <lrf orientation="104" range="133" threshold="143" />
      <horizontal>
        <add>
          <div>
            <add>
              <sub>
                <time />
                <pi />
              </sub>
              <sub>
                <mul>
                  <mul>
                    <const value="0.20406079271332778" />
                    <const value="0.011937660323899202" />
                  </mul>
                  <add>
                    <cos>
                      <mul>
                        <sub>
                          <pi />
                          <const value="0.5393149237872565" />
                        </sub>
                        <mul>
                          <lrf />
                          <div>
                            <time />
                            <add>
                              <sub>
                                <sin>
                                  <div>
                                    <mul>
                                      <lrf />
                                      <pi />
                                    </mul>
                                    <mul>
                                      <div>
                                        <mul>
                                          <const value="0.20406079271332778" />
                                          <sub>
                                            <pi />
                                            <const value="0.5393149237872565" />
                                          </sub>
                                        </mul>
                                        <cos>
                                          <segment_id />
                                        </cos>
                                      </div>
                                      <cos>
                                        <cos>
                                          <time />
                                        </cos>
                                      </cos>
                                    </mul>
                                  </div>
                                </sin>
                                <sub>
                                  <const value="0.4435111909079472" />
                                  <sub>
                                    <cos>
                                      <pi />
                                    </cos>
                                    <sub>
                                      <mul>
                                        <pi />
                                        <const value="1.3446967392369322" />
                                      </mul>
                                      <mul>
                                        <add>
                                          <segment_id />
                                          <const value="1.7197550154294223" />
                                        </add>
                                        <div>
                                          <segment_id />
                                          <const value="0.49900485257949856" />
                                        </div>
                                      </mul>
                                    </sub>
                                  </sub>
                                </sub>
                              </sub>
                              <sin>
                                <div>
                                  <segment_id />
                                  <time />
                                </div>
                              </sin>
                            </add>
                          </div>
                        </mul>
                      </mul>
                    </cos>
                    <mul>
                      <pi />
                      <mul>
                        <add>
                          <segment_id />
                          <time />
                        </add>
                        <div>
                          <div>
                            <time />
                            <segment_id />
                          </div>
                          <div>
                            <div>
                              <time />
                              <segment_id />
                            </div>
                            <sub>
                              <time />
                              <segment_id />
                            </sub>
                          </div>
                        </div>
                      </mul>
                    </mul>
                  </add>
                </mul>
                <sub>
                  <sin>
                    <mul>
                      <cos>
                        <pi />
                      </cos>
                      <sub>
                        <mul>
                          <lrf />
                          <add>
                            <const value="0.265341108258232" />
                            <sub>
                              <pi />
                              <const value="0.5393149237872565" />
                            </sub>
                          </add>
                        </mul>
                        <mul>
                          <lrf />
                          <add>
                            <const value="0.265341108258232" />
                            <cos>
                              <mul>
                                <time />
                                <lrf />
                              </mul>
                            </cos>
                          </add>
                        </mul>
                      </sub>
                    </mul>
                  </sin>
                  <mul>
                    <sub>
                      <pi />
                      <cos>
                        <segment_id />
                      </cos>
                    </sub>
                    <cos>
                      <cos>
                        <time />
                      </cos>
                    </cos>
                  </mul>
                </sub>
              </sub>
            </add>
            <sin>
              <add>
                <segment_id />
                <time />
              </add>
            </sin>
          </div>
          <mul>
            <lrf />
            <const value="0.43321735154098784" />
          </mul>
        </add>
      </horizontal>
      <vertical>
        <sub>
          <sub>
            <add>
              <pi />
              <const value="0.5848296550763692" />
            </add>
            <add>
              <adf />
              <cos>
                <time />
              </cos>
            </add>
          </sub>
          <mul>
            <lrf />
            <mul>
              <lrf />
              <add>
                <sin>
                  <segment_id />
                </sin>
                <div>
                  <add>
                    <sin>
                      <sin>
                        <mul>
                          <lrf />
                          <cos>
                            <sin>
                              <sub>
                                <pi />
                                <add>
                                  <adf />
                                  <sub>
                                    <sub>
                                      <cos>
                                        <adf />
                                      </cos>
                                      <add>
                                        <adf />
                                        <cos>
                                          <time />
                                        </cos>
                                      </add>
                                    </sub>
                                    <sin>
                                      <segment_id />
                                    </sin>
                                  </sub>
                                </add>
                              </sub>
                            </sin>
                          </cos>
                        </mul>
                      </sin>
                    </sin>
                    <mul>
                      <pi />
                      <sub>
                        <const value="1.6754178416976517" />
                        <lrf />
                      </sub>
                    </mul>
                  </add>
                  <sin>
                    <sin>
                      <segment_id />
                    </sin>
                  </sin>
                </div>
              </add>
            </mul>
          </mul>
        </sub>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="7" fitness="104.03833467328454" generation="32" index="183" scene="corridor" terrain="rough" map_seed="6908439134482620355" trial_seeds="2271771452215108890">
    <genome version="2">
      <lrf orientation="104" range="227" threshold="143" />
      <horizontal>
        <add>
          <div>
            <add>
              <sub>
                <time />
                <pi />
              </sub>
              <sub>
                <mul>
                  <sin>
                    <cos>
                      <pi />
                    </cos>
                  </sin>
                  <add>
                    <cos>
                      <mul>
                        <sub>
                          <pi />
                          <const value="0.5393149237872565" />
                        </sub>
                        <cos>
                          <mul>
                            <time />
                            <time />
                          </mul>
                        </cos>
                      </mul>
                    </cos>
                    <mul>
                      <pi />
                      <mul>
                        <sin>
                          <const value="0.17275934318196962" />
                        </sin>
                        <div>
                          <time />
                          <sub>
                            <const value="0.30259764741726425" />
                            <const value="1.5421239937986846" />
                          </sub>
                        </div>
                      </mul>
                    </mul>
                  </add>
                </mul>
                <sub>
                  <sin>
                    <mul>
                      <cos>
                        <pi />
                      </cos>
                      <mul>
                        <sub>
                          <div>
                            <div>
                              <time />
                              <pi />
                            </div>
                            <time />
                          </div>
                          <sin>
                            <time />
                          </sin>
                        </sub>
                        <pi />
                      </mul>
                    </mul>
                  </sin>
                  <mul>
                    <sub>
                      <pi />
                      <cos>
                        <segment_id />
                      </cos>
                    </sub>
                    <cos>
                      <cos>
                        <time />
                      </cos>
                    </cos>
                  </mul>
                </sub>
              </sub>
            </add>
            <sin>
              <add>
                <segment_id />
                <time />
              </add>
            </sin>
          </div>
          <mul>
            <lrf />
            <add>
              <const value="0.16868176479829589" />
              <mul>
                <segment_id />
                <sin>
                  <pi />
                </sin>
              </mul>
            </add>
          </mul>
        </add>
      </horizontal>
      <vertical>
        <sub>
          <sub>
            <pi />
            <add>
              <adf />
              <sin>
                <segment_id />
              </sin>
            </add>
          </sub>
          <mul>
            <lrf />
            <add>
              <sin>
                <segment_id />
              </sin>
              <div>
                <add>
                  <sin>
                    <sin>
                      <mul>
                        <lrf />
                        <cos>
                          <sin>
                            <sub>
                              <pi />
                              <add>
                                <adf />
                                <sub>
                                  <sub>
                                    <add>
                                      <adf />
                                      <cos>
                                        <time />
                                      </cos>
                                    </add>
                                    <add>
                                      <adf />
                                      <cos>
                                        <time />
                                      </cos>
                                    </add>
                                  </sub>
                                  <sin>
                                    <segment_id />
                                  </sin>
                                </sub>
                              </add>
                            </sub>
                          </sin>
                        </cos>
                      </mul>
                    </sin>
                  </sin>
                  <mul>
                    <pi />
                    <sub>
                      <const value="1.6754178416976517" />
                      <lrf />
                    </sub>
                  </mul>
                </add>
                <sin>
                  <sin>
                    <segment_id />
                  </sin>
                </sin>
              </div>
            </add>
          </mul>
        </sub>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="8" fitness="103.07378815407517" generation="33" index="70" scene="corridor" terrain="rough" map_seed="2680152664164411843" trial_seeds="6046259488432766695">
    <genome version="2">
      <lrf orientation="104" range="133" threshold="215" />
      <horizontal>
        <add>
          <div>
            <add>
              <sub>
                <time />
                <pi />
              </sub>
              <sub>
                <mul>
                  <sin>
                    <cos>
                      <pi />
                    </cos>
                  </sin>
                  <add>
                    <cos>
                      <mul>
                        <sub>
                          <pi />
                          <const value="0.5393149237872565" />
                        </sub>
                        <mul>
                          <lrf />
                          <div>
                            <time />
                            <add>
                              <sub>
                                <sin>
                                  <div>
                                    <mul>
                                      <lrf />
                                      <pi />
                                    </mul>
                                    <sin>
                                      <add>
                                        <sub>
                                          <add>
                                            <pi />
                                            <lrf />
                                          </add>
                                          <segment_id />
                                        </sub>
                                        <add>
                                          <div>
                                            <segment_id />
                                            <time />
                                          </div>
                                          <sin>
                                            <const value="1.731272203199024" />
                                          </sin>
                                        </add>
                                      </add>
                                    </sin>
                                  </div>
                                </sin>
                                <sub>
                                  <const value="0.4435111909079472" />
                                  <sub>
                                    <cos>
                                      <pi />
                                    </cos>
                                    <sub>
                                      <div>
                                        <segment_id />
                                        <const value="0.49900485257949856" />
                                      </div>
                                      <mul>
                                        <add>
                                          <segment_id />
                                          <const value="1.7197550154294223" />
                                        </add>
                                        <div>
                                          <segment_id />
                                          <const value="0.49900485257949856" />
                                        </div>
                                      </mul>
                                    </sub>
                                  </sub>
                                </sub>
                              </sub>
                              <sin>
                                <div>
                                  <segment_id />
                                  <time />
                                </div>
                              </sin>
                            </add>
                          </div>
                        </mul>
                      </mul>
                    </cos>
                    <mul>
                      <pi />
                      <mul>
                        <add>
                          <segment_id />
                          <time />
                        </add>
                        <div>
                          <div>
                            <time />
                            <segment_id />
                          </div>
                          <div>
                            <div>
                              <time />
                              <segment_id />
                            </div>
                            <sub>
                              <time />
                              <segment_id />
                            </sub>
                          </div>
                        </div>
                      </mul>
                    </mul>
                  </add>
                </mul>
                <sub>
                  <sin>
                    <mul>
                      <mul>
                        <sub>
                          <pi />
                          <cos>
                            <segment_id />
                          </cos>
                        </sub>
                        <cos>
                          <cos>
                            <time />
                          </cos>
                        </cos>
                      </mul>
                      <sub>
                        <sin>
                          <add>
                            <segment_id />
                            <time />
                          </add>
                        </sin>
                        <mul>
                          <lrf />
                          <add>
                            <const value="0.265341108258232" />
                            <cos>
                              <mul>
                                <time />
                                <lrf />
                              </mul>
                            </cos>
                          </add>
                        </mul>
                      </sub>
                    </mul>
                  </sin>
                  <mul>
                    <sub>
                      <pi />
                      <sub>
                        <time />
                        <pi />
                      </sub>
                    </sub>
                    <cos>
                      <cos>
                        <time />
                      </cos>
                    </cos>
                  </mul>
                </sub>
              </sub>
            </add>
            <sin>
              <add>
                <segment_id />
                <time />
              </add>
            </sin>
          </div>
          <mul>
            <lrf />
            <const value="0.43321735154098784" />
          </mul>
        </add>
      </horizontal>
      <vertical>
        <sub>
          <sub>
            <add>
              <pi />
              <const value="0.5848296550763692" />
            </add>
            <add>
              <adf />
              <cos>
                <time />
              </cos>
            </add>
          </sub>
          <sin>
            <cos>
              <sin>
                <sub>
                  <pi />
                  <sin>
                    <adf />
                  </sin>
                </sub>
              </sin>
            </cos>
          </sin>
        </sub>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="9" fitness="102.69877306416056" generation="26" index="2" scene="corridor" terrain="rough" map_seed="6872159594775849946" trial_seeds="16796902364560624874">
    <genome version="2">
      <lrf orientation="104" range="133" threshold="215" />
      <horizontal>
        <add>
          <div>
            <add>
              <sub>
                <time />
                <pi />
              </sub>
              <sub>
                <mul>
                  <mul>
                    <const value="0.20406079271332778" />
                    <const value="0.011937660323899202" />
                  </mul>
                  <add>
                    <cos>
                      <mul>
                        <sub>
                          <pi />
                          <const value="0.5393149237872565" />
                        </sub>
                        <mul>
                          <lrf />
                          <div>
                            <time />
                            <add>
                              <sub>
                                <sin>
                                  <div>
                                    <mul>
                                      <lrf />
                                      <pi />
                                    </mul>
                                    <mul>
                                      <sub>
                                        <pi />
                                        <cos>
                                          <segment_id />
                                        </cos>
                                      </sub>
                                      <cos>
                                        <cos>
                                          <time />
                                        </cos>
                                      </cos>
                                    </mul>
                                  </div>
                                </sin>
                                <sub>
                                  <const value="0.4435111909079472" />
                                  <sub>
                                    <cos>
                                      <pi />
                                    </cos>
                                    <sub>
                                      <mul>
                                        <pi />
                                        <const value="1.3446967392369322" />
                                      </mul>
                                      <mul>
                                        <add>
                                          <segment_id />
                                          <const value="1.7197550154294223" />
                                        </add>
                                        <div>
                                          <segment_id />
                                          <const value="0.49900485257949856" />
                                        </div>
                                      </mul>
                                    </sub>
                                  </sub>
                                </sub>
                              </sub>
                              <sin>
                                <div>
                                  <segment_id />
                                  <time />
                                </div>
                              </sin>
                            </add>
                          </div>
                        </mul>
                      </mul>
                    </cos>
                    <mul>
                      <pi />
                      <mul>
                        <add>
                          <segment_id />
                          <time />
                        </add>
                        <div>
                          <div>
                            <time />
                            <segment_id />
                          </div>
                          <div>
                            <div>
                              <time />
                              <segment_id />
                            </div>
                            <sub>
                              <time />
                              <segment_id />
                            </sub>
                          </div>
                        </div>
                      </mul>
                    </mul>
                  </add>
                </mul>
                <sub>
                  <sin>
                    <mul>
                      <cos>
                        <pi />
                      </cos>
                      <sub>
                        <sin>
                          <add>
                            <segment_id />
                            <time />
                          </add>
                        </sin>
                        <mul>
                          <lrf />
                          <add>
                            <const value="0.265341108258232" />
                            <cos>
                              <mul>
                                <time />
                                <lrf />
                              </mul>
                            </cos>
                          </add>
                        </mul>
                      </sub>
                    </mul>
                  </sin>
                  <mul>
                    <sub>
                      <pi />
                      <cos>
                        <segment_id />
                      </cos>
                    </sub>
                    <cos>
                      <cos>
                        <time />
                      </cos>
                    </cos>
                  </mul>
                </sub>
              </sub>
            </add>
            <sin>
              <add>
                <segment_id />
                <time />
              </add>
            </sin>
          </div>
          <mul>
            <lrf />
            <const value="0.43321735154098784" />
          </mul>
        </add>
      </horizontal>
      <vertical>
        <sub>
          <sub>
            <add>
              <pi />
              <const value="0.5848296550763692" />
            </add>
            <add>
              <adf />
              <cos>
                <time />
              </cos>
            </add>
          </sub>
          <mul>
            <div>
              <sub>
                <div>
                  <add>
                    <div>
                      <segment_id />
                      <sin>
                        <segment_id />
                      </sin>
                    </div>
                    <div>
                      <sub>
                        <cos>
                          <sin>
                            <cos>
                              <sin>
                                <sin>
                                  <sin>
                                    <segment_id />
                                  </sin>
                                </sin>
                              </sin>
                            </cos>
                          </sin>
                        </cos>
                        <cos>
                          <adf />
                        </cos>
                      </sub>
                      <adf />
                    </div>
                  </add>
                  <sin>
                    <segment_id />
                  </sin>
                </div>
                <cos>
                  <adf />
                </cos>
              </sub>
              <adf />
            </div>
            <add>
              <mul>
                <pi />
                <sub>
                  <const value="1.6754178416976517" />
                  <lrf />
                </sub>
              </mul>
              <div>
                <sub>
                  <div>
                    <add>
                      <div>
                        <segment_id />
                        <sin>
                          <segment_id />
                        </sin>
                      </div>
                      <div>
                        <sub>
                          <cos>
                            <sin>
                              <cos>
                                <sin>
                                  <sin>
                                    <sin>
                                      <segment_id />
                                    </sin>
                                  </sin>
                                </sin>
                              </cos>
                            </sin>
                          </cos>
                          <cos>
                            <adf />
                          </cos>
                        </sub>
                        <adf />
                      </div>
                    </add>
                    <sin>
                      <segment_id />
                    </sin>
                  </div>
                  <cos>
                    <adf />
                  </cos>
                </sub>
                <adf />
              </div>
            </add>
          </mul>
        </sub>
      </vertical>
    </genome>
  </entry>
</hall_of_fame>
