<?xml version="1.0" encoding="UTF-8"?>
<hall_of_fame version="1" size="10" aggregate="mean">
  <entry stage="1" rank="0" fitness="97.5693249006985" generation="22" index="3" scene="plain" terrain="smooth" map_seed="1" trial_seeds="133138023551530095">
    <genome version="2">
      <lrf orientation="116" range="16" threshold="66" />
      <horizontal>
        <sin>
          <add>
            <segment_id />
            <time />
          </add>
        </sin>
      </horizontal>
      <vertical>
        <div>
          <mul>
            <adf />
            <cos>
              <pi />
            </cos>
          </mul>
          <sub>
            <pi />
            <div>
              <add>
                <adf />
                <time />
              </add>
              <sub>
                <sin>
                  <sub>
                    <pi />
                    <add>
                      <adf />
                      <time />
                    </add>
                  </sub>
                </sin>
                <sub>
                  <cos>
                    <pi />
                  </cos>
                  <cos>
                    <adf />
                  </cos>
                </sub>
              </sub>
            </div>
          </sub>
        </div>
      </vertical>
    </genome>
  </entry>
  <entry stage="1" rank="1" fitness="82.16406478441304" generation="2" index="87" scene="plain" terrain="smooth" map_seed="1" trial_seeds="11121081650957922780">
    <genome version="2">
      <lrf orientation="73" range="4" threshold="98" />
      <horizontal>
        <mul>
          <add>
            <cos>
              <time />
            </cos>
            <sub>
              <const value="0.2357185739691654" />
              <pi />
            </sub>
          </add>
          <cos>
            <add>
              <time />
              <segment_id />
            </add>
          </cos>
        </mul>
      </horizontal>
      <vertical>
        <div>
          <pi />
          <time />
        </div>
      </vertical>
    </genome>
  </entry>
  <entry stage="1" rank="2" fitness="78.60525429500647" generation="34" index="137" scene="plain" terrain="smooth" map_seed="1" trial_seeds="8695144611717340194">
    <genome version="2">
      <lrf orientation="160" range="229" threshold="126" />
      <horizontal>
        <add>
          <mul>
            <cos>
              <pi />
            </cos>
            <div>
              <add>
                <sub>
                  <time />
                  <cos>
                    <pi />
                  </cos>
                </sub>
                <time />
              </add>
              <cos>
                <time />
              </cos>
            </div>
          </mul>
          <sub>
            <const value="0.2357185739691654" />
            <pi />
          </sub>
        </add>
      </horizontal>
      <vertical>
        <cos>
          <add>
            <time />
            <segment_id />
          </add>
        </cos>
      </vertical>
    </genome>
  </entry>
  <entry stage="1" rank="3" fitness="51.869664913919834" generation="33" index="3" scene="plain" terrain="smooth" map_seed="1" trial_seeds="4239394368193761607">
    <genome version="2">
      <lrf orientation="240" range="190" threshold="224" />
      <horizontal>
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
                        <sub>
                          <div>
                            <div>
                              <time />
                              <pi />
                            </div>
                            <time />
                          </div>
                          <div>
                            <mul>
                              <const value="0.20406079271332778" />
                              <const value="0.011937660323899202" />
                            </mul>
                            <cos>
                              <segment_id />
                            </cos>
                          </div>
                        </sub>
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
                    <mul>
                      <sub>
                        <mul>
                          <mul>
                            <const value="0.37064293823356187" />
                            <time />
                          </mul>
                          <sin>
                            <segment_id />
                          </sin>
                        </mul>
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
          <cos>
            <time />
          </cos>
        </div>
      </horizontal>
      <vertical>
        <sub>
          <div>
            <cos>
              <cos>
                <cos>
                  <adf />
                </cos>
              </cos>
            </cos>
            <add>
              <pi />
              <const value="0.5848296550763692" />
            </add>
          </div>
          <add>
            <adf />
            <cos>
              <time />
            </cos>
          </add>
        </sub>
      </vertical>
    </genome>
  </entry>
  <entry stage="1" rank="4" fitness="51.194854323404165" generation="33" index="1" scene="plain" terrain="smooth" map_seed="1" trial_seeds="4239394368193761607">
    <genome version="2">
      <lrf orientation="240" range="190" threshold="224" />
      <horizontal>
        <div>
          <add>
            <div>
              <segment_id />
              <pi />
            </div>
            <time />
          </add>
          <cos>
            <time />
          </cos>
        </div>
      </horizontal>
      <vertical>
        <div>
          <div>
            <sub>
              <add>
                <adf />
                <time />
              </add>
              <sin>
                <pi />
              </sin>
            </sub>
            <div>
              <time />
              <pi />
            </div>
          </div>
          <div>
            <sub>
              <cos>
                <sin>
                  <cos>
                    <sin>
                      <sub>
                        <pi />
                        <add>
                          <adf />
                          <time />
                        </add>
                      </sub>
                    </sin>
                  </cos>
                </sin>
              </cos>
              <add>
                <adf />
                <cos>
                  <time />
                </cos>
              </add>
            </sub>
            <adf />
          </div>
        </div>
      </vertical>
    </genome>
  </entry>
  <entry stage="1" rank="5" fitness="50.809361890461105" generation="5" index="70" scene="plain" terrain="smooth" map_seed="1" trial_seeds="14333674536085592767">
    <genome version="2">
      <lrf orientation="170" range="174" threshold="92" />
      <horizontal>
        <sin>
          <cos>
            <div>
              <pi />
              <mul>
                <div>
                  <const value="0.4965526500179207" />
                  <time />
                </div>
                <sin>
                  <const value="1.0545874271902962" />
                </sin>
              </mul>
            </div>
          </cos>
        </sin>
      </horizontal>
      <vertical>
        <div>
          <mul>
            <sin>
              <mul>
                <adf />
                <segment_id />
              </mul>
            </sin>
            <cos>
              <cos>
                <adf />
              </cos>
            </cos>
          </mul>
          <sub>
            <cos>
              <add>
                <pi />
                <pi />
              </add>
            </cos>
            <add>
              <cos>
                <const value="1.926825769957661" />
              </cos>
              <sub>
                <pi />
                <segment_id />
              </sub>
            </add>
          </sub>
        </div>
      </vertical>
    </genome>
  </entry>
  <entry stage="1" rank="6" fitness="47.689635431973585" generation="29" index="59" scene="plain" terrain="smooth" map_seed="1" trial_seeds="11245303623434169900">
    <genome version="2">
      <lrf orientation="240" range="190" threshold="224" />
      <horizontal>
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
                        <sub>
                          <div>
                            <div>
                              <time />
                              <pi />
                            </div>
                            <time />
                          </div>
                          <div>
                            <mul>
                              <const value="0.20406079271332778" />
                              <const value="0.011937660323899202" />
                            </mul>
                            <cos>
                              <segment_id />
                            </cos>
                          </div>
                        </sub>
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
                    <mul>
                      <sub>
                        <div>
                          <segment_id />
                          <cos>
                            <cos>
                              <sub>
                                <cos>
                                  <pi />
                                </cos>
                                <sub>
                                  <mul>
                                    <time />
                                    <segment_id />
                                  </mul>
                                  <cos>
                                    <pi />
                                  </cos>
                                </sub>
                              </sub>
                            </cos>
                          </cos>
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
                    <const value="1.8354011301213806" />
                  </sub>
                  <sin>
                    <mul>
                      <cos>
                        <mul>
                          <div>
                            <sin>
                              <mul>
                                <pi />
                                <pi />
                              </mul>
                            </sin>
                            <sub>
                              <time />
                              <segment_id />
                            </sub>
                          </div>
                          <add>
                            <sub>
                              <pi />
                              <const value="0.5393149237872565" />
                            </sub>
                            <mul>
                              <time />
                              <segment_id />
                            </mul>
                          </add>
                        </mul>
                      </cos>
                      <mul>
                        <sin>
                          <mul>
                            <const value="0.37064293823356187" />
                            <time />
                          </mul>
                        </sin>
                        <sub>
                          <div>
                            <segment_id />
                            <pi />
                          </div>
                          <sin>
                            <cos>
                              <pi />
                            </cos>
                          </sin>
                        </sub>
                      </mul>
                    </mul>
                  </sin>
                </mul>
              </sub>
            </sub>
          </add>
          <cos>
            <time />
          </cos>
        </div>
      </horizontal>
      <vertical>
        <sub>
          <div>
            <add>
              <time />
              <pi />
            </add>
            <add>
              <pi />
              <const value="0.5848296550763692" />
            </add>
          </div>
          <add>
            <adf />
            <cos>
              <time />
            </cos>
          </add>
        </sub>
      </vertical>
    </genome>
  </entry>
  <entry stage="1" rank="7" fitness="46.882367817966546" generation="37" index="173" scene="plain" terrain="smooth" map_seed="1" trial_seeds="16224320212974039391">
    <genome version="2">
      <lrf orientation="240" range="190" threshold="224" />
      <horizontal>
        <div>
          <add>
            <sub>
              <time />
              <pi />
            </sub>
            <cos>
              <time />
            </cos>
          </add>
          <cos>
            <time />
          </cos>
        </div>
      </horizontal>
      <vertical>
        <sub>
          <div>
            <add>
              <time />
              <pi />
            </add>
            <add>
              <pi />
              <const value="0.5848296550763692" />
            </add>
          </div>
          <add>
            <adf />
            <cos>
              <div>
                <cos>
                  <pi />
                </cos>
                <cos>
                  <pi />
                </cos>
              </div>
            </cos>
          </add>
        </sub>
      </vertical>
    </genome>
  </entry>
  <entry stage="1" rank="8" fitness="46.881319058414654" generation="31" index="86" scene="plain" terrain="smooth" map_seed="1" trial_seeds="13954707438369944589">
    <genome version="2">
      <lrf orientation="240" range="190" threshold="224" />
      <horizontal>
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
                    <cos>
                      <time />
                    </cos>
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
                        <sub>
                          <div>
                            <div>
                              <time />
                              <pi />
                            </div>
                            <time />
                          </div>
                          <div>
                            <mul>
                              <const value="0.20406079271332778" />
                              <const value="0.011937660323899202" />
                            </mul>
                            <cos>
                              <segment_id />
                            </cos>
                          </div>
                        </sub>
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
                    <mul>
                      <sub>
                        <div>
                          <segment_id />
                          <cos>
                            <cos>
                              <sub>
                                <cos>
                                  <pi />
                                </cos>
                                <sub>
                                  <mul>
                                    <time />
                                    <segment_id />
                                  </mul>
                                  <cos>
                                    <pi />
                                  </cos>
                                </sub>
                              </sub>
                            </cos>
                          </cos>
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
                    <const value="1.8354011301213806" />
                  </sub>
                  <sin>
                    <mul>
                      <cos>
                        <mul>
                          <div>
                            <sin>
                              <mul>
                                <pi />
                                <pi />
                              </mul>
                            </sin>
                            <sub>
                              <time />
                              <segment_id />
                            </sub>
                          </div>
                          <add>
                            <sub>
                              <pi />
                              <const value="0.5393149237872565" />
                            </sub>
                            <mul>
                              <time />
                              <segment_id />
                            </mul>
                          </add>
                        </mul>
                      </cos>
                      <mul>
                        <sin>
                          <mul>
                            <const value="0.37064293823356187" />
                            <time />
                          </mul>
                        </sin>
                        <sub>
                          <div>
                            <segment_id />
                            <pi />
                          </div>
                          <sin>
                            <cos>
                              <pi />
                            </cos>
                          </sin>
                        </sub>
                      </mul>
                    </mul>
                  </sin>
                </mul>
              </sub>
            </sub>
          </add>
          <cos>
            <time />
          </cos>
        </div>
      </horizontal>
      <vertical>
        <sub>
          <add>
            <const value="1.8393639965917967" />
            <time />
          </add>
          <add>
            <adf />
            <cos>
              <time />
            </cos>
          </add>
        </sub>
      </vertical>
    </genome>
  </entry>
  <entry stage="1" rank="9" fitness="46.42737628655479" generation="22" index="74" scene="plain" terrain="smooth" map_seed="1" trial_seeds="133138023551530095">
    <genome version="2">
      <lrf orientation="240" range="190" threshold="224" />
      <horizontal>
        <div>
          <add>
            <sub>
              <time />
              <pi />
            </sub>
            <sub>
              <mul>
                <sin>
                  <add>
                    <segment_id />
                    <time />
                  </add>
                </sin>
                <add>
                  <cos>
                    <time />
                  </cos>
                  <mul>
                    <pi />
                    <mul>
                      <sin>
                        <const value="0.17275934318196962" />
                      </sin>
                      <div>
                        <cos>
                          <cos>
                            <time />
                          </cos>
                        </cos>
                        <sub>
                          <time />
                          <segment_id />
                        </sub>
                      </div>
                    </mul>
                  </mul>
                </add>
              </mul>
              <sub>
                <sin>
                  <div>
                    <segment_id />
                    <segment_id />
                  </div>
                </sin>
                <mul>
                  <sub>
                    <pi />
                    <const value="1.8354011301213806" />
                  </sub>
                  <sub>
                    <time />
                    <segment_id />
                  </sub>
                </mul>
              </sub>
            </sub>
          </add>
          <cos>
            <time />
          </cos>
        </div>
      </horizontal>
      <vertical>
        <sub>
          <sub>
            <time />
            <adf />
          </sub>
          <add>
            <adf />
            <adf />
          </add>
        </sub>
      </vertical>
    </genome>
  </entry>
</hall_of_fame>
