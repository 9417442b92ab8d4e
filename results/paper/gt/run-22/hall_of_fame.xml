<?xml version="1.0" encoding="UTF-8"?>
<hall_of_fame version="1" size="10" aggregate="mean">
  <entry stage="2" rank="0" fitness="94.31962506204569" generation="38" index="137" scene="corridor" terrain="rough" map_seed="5873296128905505028" trial_seeds="11247034202365318325">
    <genome version="2">
      <lrf orientation="165" range="17" threshold="129" />
      <horizontal>
        <sub>
          <mul>
            <const value="1.0099972799514187" />
            <cos>
              <sub>
                <segment_id />
                <time />
              </sub>
            </cos>
          </mul>
          <mul>
            <lrf />
            <div>
              <segment_id />
              <add>
                <sub>
                  <cos>
                    <mul>
                      <cos>
                        <add>
                          <sub>
                            <segment_id />
                            <time />
                          </sub>
                          <const value="1.0099972799514187" />
                        </add>
                      </cos>
                      <time />
                    </mul>
                  </cos>
                  <time />
                </sub>
                <pi />
              </add>
            </div>
          </mul>
        </sub>
      </horizontal>
      <vertical>
        <sub>
          <sub>
            <sub>
              <add>
                <sin>
                  <lrf />
                </sin>
                <adf />
              </add>
              <cos>
                <const value="1.5062041565895052" />
              </cos>
            </sub>
            <mul>
              <lrf />
              <mul>
                <mul>
                  <lrf />
                  <add>
                    <add>
                      <segment_id />
                      <const value="0.8122059663674392" />
                    </add>
                    <div>
                      <add>
                        <add>
                          <sin>
                            <lrf />
                          </sin>
                          <adf />
                        </add>
                        <sin>
                          <mul>
                            <cos>
                              <adf />
                            </cos>
                            <const value="1.5062041565895052" />
                          </mul>
                        </sin>
                      </add>
                      <sin>
                        <mul>
                          <cos>
                            <adf />
                          </cos>
                          <const value="1.5062041565895052" />
                        </mul>
                      </sin>
                    </div>
                  </add>
                </mul>
                <sin>
                  <time />
                </sin>
              </mul>
            </mul>
          </sub>
          <mul>
            <lrf />
            <mul>
              <mul>
                <lrf />
                <add>
                  <add>
                    <segment_id />
                    <const value="0.8122059663674392" />
                  </add>
                  <sin>
                    <mul>
                      <cos>
                        <adf />
                      </cos>
                      <const value="1.5062041565895052" />
                    </mul>
                  </sin>
                </add>
              </mul>
              <sin>
                <time />
              </sin>
            </mul>
          </mul>
        </sub>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="1" fitness="81.60677150452808" generation="31" index="87" scene="corridor" terrain="rough" map_seed="5850259398036263705" trial_seeds="9119425792638778896">
    <genome version="2">
      <lrf orientation="165" range="17" threshold="129" />
      <horizontal>
        <sub>
          <mul>
            <const value="1.0099972799514187" />
            <cos>
              <sub>
                <segment_id />
                <time />
              </sub>
            </cos>
          </mul>
          <mul>
            <lrf />
            <div>
              <segment_id />
              <add>
                <mul>
                  <const value="1.0099972799514187" />
                  <cos>
                    <sub>
                      <segment_id />
                      <time />
                    </sub>
                  </cos>
                </mul>
                <pi />
              </add>
            </div>
          </mul>
        </sub>
      </horizontal>
      <vertical>
        <sub>
          <sub>
            <div>
              <sin>
                <mul>
                  <cos>
                    <adf />
                  </cos>
                  <const value="1.5062041565895052" />
                </mul>
              </sin>
              <pi />
            </div>
            <cos>
              <sin>
                <mul>
                  <cos>
                    <adf />
                  </cos>
                  <const value="1.5062041565895052" />
                </mul>
              </sin>
            </cos>
          </sub>
          <mul>
            <lrf />
            <mul>
              <mul>
                <time />
                <lrf />
              </mul>
              <add>
                <sub>
                  <sin>
                    <add>
                      <pi />
                      <time />
                    </add>
                  </sin>
                  <cos>
                    <adf />
                  </cos>
                </sub>
                <sin>
                  <mul>
                    <lrf />
                    <cos>
                      <sub>
                        <div>
                          <sub>
                            <sub>
                              <div>
                                <sin>
                                  <mul>
                                    <cos>
                                      <adf />
                                    </cos>
                                    <const value="1.5062041565895052" />
                                  </mul>
                                </sin>
                                <pi />
                              </div>
                              <cos>
                                <sin>
                                  <mul>
                                    <cos>
                                      <adf />
                                    </cos>
                                    <const value="1.5062041565895052" />
                                  </mul>
                                </sin>
                              </cos>
                            </sub>
                            <mul>
                              <cos>
                                <adf />
                              </cos>
                              <const value="1.5062041565895052" />
                            </mul>
                          </sub>
                          <pi />
                        </div>
                        <cos>
                          <sin>
                            <time />
                          </sin>
                        </cos>
                      </sub>
                    </cos>
                  </mul>
                </sin>
              </add>
            </mul>
          </mul>
        </sub>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="2" fitness="79.2861791222341" generation="36" index="58" scene="corridor" terrain="rough" map_seed="621389601538488897" trial_seeds="17499960172068920927">
    <genome version="2">
      <lrf orientation="165" range="17" threshold="129" />
      <horizontal>
        <sub>
          <mul>
            <const value="1.0099972799514187" />
            <cos>
              <sub>
                <segment_id />
                <time />
              </sub>
            </cos>
          </mul>
          <mul>
            <lrf />
            <div>
              <segment_id />
              <add>
                <cos>
                  <sub>
                    <segment_id />
                    <const value="1.8083287944716173" />
                  </sub>
                </cos>
                <segment_id />
              </add>
            </div>
          </mul>
        </sub>
      </horizontal>
      <vertical>
        <sub>
          <sub>
            <div>
              <sin>
                <mul>
                  <cos>
                    <adf />
                  </cos>
                  <const value="1.5062041565895052" />
                </mul>
              </sin>
              <pi />
            </div>
            <cos>
              <sin>
                <mul>
                  <cos>
                    <adf />
                  </cos>
                  <const value="1.5062041565895052" />
                </mul>
              </sin>
            </cos>
          </sub>
          <mul>
            <lrf />
            <mul>
              <mul>
                <time />
                <lrf />
              </mul>
              <add>
                <sub>
                  <sin>
                    <add>
                      <pi />
                      <time />
                    </add>
                  </sin>
                  <cos>
                    <adf />
                  </cos>
                </sub>
                <sin>
                  <mul>
                    <lrf />
                    <add>
                      <adf />
                      <div>
                        <add>
                          <sin>
                            <segment_id />
                          </sin>
                          <sin>
                            <cos>
                              <adf />
                            </cos>
                          </sin>
                        </add>
                        <sin>
                          <cos>
                            <lrf />
                          </cos>
                        </sin>
                      </div>
                    </add>
                  </mul>
                </sin>
              </add>
            </mul>
          </mul>
        </sub>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="3" fitness="77.63649343097354" generation="17" index="113" scene="corridor" terrain="smooth" map_seed="1" trial_seeds="4175706813446227440">
    <genome version="2">
      <lrf orientation="236" range="10" threshold="129" />
      <horizontal>
        <sub>
          <div>
            <sin>
              <add>
                <sin>
                  <pi />
                </sin>
                <const value="1.0099972799514187" />
              </add>
            </sin>
            <cos>
              <sub>
                <segment_id />
                <time />
              </sub>
            </cos>
          </div>
          <mul>
            <lrf />
            <sub>
              <sin>
                <const value="1.377865779716394" />
              </sin>
              <sub>
                <cos>
                  <mul>
                    <cos>
                      <mul>
                        <mul>
                          <lrf />
                          <add>
                            <pi />
                            <mul>
                              <cos>
                                <sub>
                                  <cos>
                                    <const value="1.413584091641653" />
                                  </cos>
                                  <segment_id />
                                </sub>
                              </cos>
                              <pi />
                            </mul>
                          </add>
                        </mul>
                        <lrf />
                      </mul>
                    </cos>
                    <time />
                  </mul>
                </cos>
                <time />
              </sub>
            </sub>
          </mul>
        </sub>
      </horizontal>
      <vertical>
        <add>
          <sub>
            <div>
              <mul>
                <cos>
                  <adf />
                </cos>
                <const value="1.5062041565895052" />
              </mul>
              <pi />
            </div>
            <lrf />
          </sub>
          <mul>
            <lrf />
            <sub>
              <pi />
              <mul>
                <add>
                  <cos>
                    <mul>
                      <lrf />
                      <add>
                        <add>
                          <segment_id />
                          <const value="0.8122059663674392" />
                        </add>
                        <div>
                          <cos>
                            <adf />
                          </cos>
                          <sin>
                            <cos>
                              <lrf />
                            </cos>
                          </sin>
                        </div>
                      </add>
                    </mul>
                  </cos>
                  <lrf />
                </add>
                <cos>
                  <sin>
                    <time />
                  </sin>
                </cos>
              </mul>
            </sub>
          </mul>
        </add>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="4" fitness="76.53860786638474" generation="38" index="85" scene="corridor" terrain="rough" map_seed="5873296128905505028" trial_seeds="11247034202365318325">
    <genome version="2">
      <lrf orientation="236" range="116" threshold="129" />
      <horizontal>
        <sub>
          <sub>
            <mul>
              <const value="1.0099972799514187" />
              <cos>
                <sub>
                  <segment_id />
                  <time />
                </sub>
              </cos>
            </mul>
            <mul>
              <lrf />
              <div>
                <segment_id />
                <add>
                  <cos>
                    <sub>
                      <segment_id />
                      <const value="1.8083287944716173" />
                    </sub>
                  </cos>
                  <pi />
                </add>
              </div>
            </mul>
          </sub>
          <mul>
            <lrf />
            <sin>
              <add>
                <sin>
                  <pi />
                </sin>
                <const value="1.0099972799514187" />
              </add>
            </sin>
          </mul>
        </sub>
      </horizontal>
      <vertical>
        <add>
          <sub>
            <div>
              <mul>
                <adf />
                <const value="1.5062041565895052" />
              </mul>
              <pi />
            </div>
            <lrf />
          </sub>
          <mul>
            <lrf />
            <sub>
              <pi />
              <mul>
                <add>
                  <cos>
                    <sin>
                      <sub>
                        <sub>
                          <add>
                            <sin>
                              <lrf />
                            </sin>
                            <adf />
                          </add>
                          <cos>
                            <sin>
                              <mul>
                                <cos>
                                  <adf />
                                </cos>
                                <const value="1.5062041565895052" />
                              </mul>
                            </sin>
                          </cos>
                        </sub>
                        <mul>
                          <lrf />
                          <mul>
                            <mul>
                              <lrf />
                              <add>
                                <add>
                                  <segment_id />
                                  <mul>
                                    <time />
                                    <lrf />
                                  </mul>
                                </add>
                                <sin>
                                  <mul>
                                    <cos>
                                      <adf />
                                    </cos>
                                    <const value="1.5062041565895052" />
                                  </mul>
                                </sin>
                              </add>
                            </mul>
                            <sin>
                              <time />
                            </sin>
                          </mul>
                        </mul>
                      </sub>
                    </sin>
                  </cos>
                  <lrf />
                </add>
                <cos>
                  <sin>
                    <sin>
                      <cos>
                        <pi />
                      </cos>
                    </sin>
                  </sin>
                </cos>
              </mul>
            </sub>
          </mul>
        </add>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="5" fitness="74.61973818338114" generation="35" index="3" scene="corridor" terrain="rough" map_seed="759733866565454713" trial_seeds="490977813323569574">
    <genome version="2">
      <lrf orientation="165" range="17" threshold="129" />
      <horizontal>
        <sub>
          <mul>
            <sin>
              <add>
                <sin>
                  <pi />
                </sin>
                <const value="1.0099972799514187" />
              </add>
            </sin>
            <cos>
              <sub>
                <segment_id />
                <time />
              </sub>
            </cos>
          </mul>
          <mul>
            <lrf />
            <div>
              <segment_id />
              <add>
                <cos>
                  <cos>
                    <sub>
                      <segment_id />
                      <time />
                    </sub>
                  </cos>
                </cos>
                <pi />
              </add>
            </div>
          </mul>
        </sub>
      </horizontal>
      <vertical>
        <add>
          <sin>
            <lrf />
          </sin>
          <adf />
        </add>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="6" fitness="73.069961781082" generation="36" index="144" scene="corridor" terrain="rough" map_seed="621389601538488897" trial_seeds="17499960172068920927">
    <genome version="2">
      <lrf orientation="165" range="17" threshold="129" />
      <horizontal>
        <mul>
          <const value="1.0099972799514187" />
          <cos>
            <sub>
              <segment_id />
              <time />
            </sub>
          </cos>
        </mul>
      </horizontal>
      <vertical>
        <sub>
          <sub>
            <div>
              <sin>
                <mul>
                  <cos>
                    <adf />
                  </cos>
                  <const value="1.5062041565895052" />
                </mul>
              </sin>
              <pi />
            </div>
            <cos>
              <sin>
                <mul>
                  <cos>
                    <adf />
                  </cos>
                  <const value="1.5062041565895052" />
                </mul>
              </sin>
            </cos>
          </sub>
          <mul>
            <lrf />
            <mul>
              <mul>
                <time />
                <lrf />
              </mul>
              <add>
                <sub>
                  <sin>
                    <add>
                      <pi />
                      <time />
                    </add>
                  </sin>
                  <cos>
                    <adf />
                  </cos>
                </sub>
                <sin>
                  <mul>
                    <lrf />
                    <cos>
                      <sub>
                        <div>
                          <sin>
                            <mul>
                              <cos>
                                <adf />
                              </cos>
                              <const value="1.5062041565895052" />
                            </mul>
                          </sin>
                          <pi />
                        </div>
                        <cos>
                          <sin>
                            <time />
                          </sin>
                        </cos>
                      </sub>
                    </cos>
                  </mul>
                </sin>
              </add>
            </mul>
          </mul>
        </sub>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="7" fitness="73.05865112710899" generation="31" index="159" scene="corridor" terrain="rough" map_seed="5850259398036263705" trial_seeds="9119425792638778896">
    <genome version="2">
      <lrf orientation="165" range="17" threshold="129" />
      <horizontal>
        <sub>
          <sub>
            <mul>
              <const value="1.0099972799514187" />
              <cos>
                <sub>
                  <segment_id />
                  <time />
                </sub>
              </cos>
            </mul>
            <mul>
              <lrf />
              <div>
                <segment_id />
                <add>
                  <cos>
                    <sin>
                      <sin>
                        <const value="1.8083287944716173" />
                      </sin>
                    </sin>
                  </cos>
                  <pi />
                </add>
              </div>
            </mul>
          </sub>
          <sin>
            <sin>
              <const value="1.8083287944716173" />
            </sin>
          </sin>
        </sub>
      </horizontal>
      <vertical>
        <sub>
          <sub>
            <div>
              <sin>
                <cos>
                  <adf />
                </cos>
              </sin>
              <pi />
            </div>
            <cos>
              <sin>
                <mul>
                  <cos>
                    <adf />
                  </cos>
                  <const value="1.5062041565895052" />
                </mul>
              </sin>
            </cos>
          </sub>
          <mul>
            <lrf />
            <mul>
              <mul>
                <time />
                <lrf />
              </mul>
              <add>
                <sub>
                  <sin>
                    <add>
                      <pi />
                      <time />
                    </add>
                  </sin>
                  <cos>
                    <adf />
                  </cos>
                </sub>
                <sin>
                  <cos>
                    <div>
                      <const value="1.2892435650291294" />
                      <segment_id />
                    </div>
                  </cos>
                </sin>
              </add>
            </mul>
          </mul>
        </sub>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="8" fitness="71.99634471751496" generation="32" index="97" scene="corridor" terrain="rough" map_seed="1347721778750940122" trial_seeds="6697659218054321599">
    <genome version="2">
      <lrf orientation="165" range="10" threshold="129" />
      <horizontal>
        <sub>
          <mul>
            <const value="1.0099972799514187" />
            <cos>
              <sub>
                <segment_id />
                <time />
              </sub>
            </cos>
          </mul>
          <mul>
            <lrf />
            <segment_id />
          </mul>
        </sub>
      </horizontal>
      <vertical>
        <sub>
          <sub>
            <div>
              <sin>
                <mul>
                  <cos>
                    <adf />
                  </cos>
                  <const value="1.5062041565895052" />
                </mul>
              </sin>
              <pi />
            </div>
            <cos>
              <sin>
                <mul>
                  <cos>
                    <adf />
                  </cos>
                  <const value="1.5062041565895052" />
                </mul>
              </sin>
            </cos>
          </sub>
          <mul>
            <lrf />
            <mul>
              <mul>
                <time />
                <lrf />
              </mul>
              <add>
                <sub>
                  <sin>
                    <add>
                      <pi />
                      <time />
                    </add>
                  </sin>
                  <cos>
                    <adf />
                  </cos>
                </sub>
                <sin>
                  <mul>
                    <lrf />
                    <add>
                      <add>
                        <segment_id />
                        <sin>
                          <add>
                            <pi />
                            <time />
                          </add>
                        </sin>
                      </add>
                      <div>
                        <add>
                          <sin>
                            <segment_id />
                          </sin>
                          <sin>
                            <cos>
                              <adf />
                            </cos>
                          </sin>
                        </add>
                        <sin>
                          <cos>
                            <lrf />
                          </cos>
                        </sin>
                      </div>
                    </add>
                  </mul>
                </sin>
              </add>
            </mul>
          </mul>
        </sub>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="9" fitness="71.47849983991914" generation="36" index="94" scene="corridor" terrain="rough" map_seed="621389601538488897" trial_seeds="17499960172068920927">
    <genome version="2">
      <lrf orientation="165" range="17" threshold="129" />
      <horizontal>
        <sub>
          <mul>
            <const value="1.0099972799514187" />
            <cos>
              <sub>
                <segment_id />
                <time />
              </sub>
            </cos>
          </mul>
          <mul>
            <lrf />
            <div>
              <segment_id />
              <add>
                <sub>
                  <cos>
                    <mul>
                      <cos>
                        <mul>
                          <mul>
                            <lrf />
                            <cos>
                              <div>
                                <sin>
                                  <add>
                                    <sin>
                                      <pi />
                                    </sin>
                                    <const value="1.0099972799514187" />
                                  </add>
                                </sin>
                                <segment_id />
                              </div>
                            </cos>
                          </mul>
                          <lrf />
                        </mul>
                      </cos>
                      <time />
                    </mul>
                  </cos>
                  <time />
                </sub>
                <pi />
              </add>
            </div>
          </mul>
        </sub>
      </horizontal>
      <vertical>
        <sub>
          <sub>
            <sub>
              <add>
                <sin>
                  <lrf />
                </sin>
                <adf />
              </add>
              <cos>
                <const value="1.5062041565895052" />
              </cos>
            </sub>
            <mul>
              <lrf />
              <mul>
                <mul>
                  <lrf />
                  <add>
                    <add>
                      <segment_id />
                      <const value="0.8122059663674392" />
                    </add>
                    <div>
                      <add>
                        <mul>
                          <cos>
                            <adf />
                          </cos>
                          <const value="1.5062041565895052" />
                        </mul>
                        <sin>
                          <mul>
                            <cos>
                              <adf />
                            </cos>
                            <const value="1.5062041565895052" />
                          </mul>
                        </sin>
                      </add>
                      <sin>
                        <div>
                          <sin>
                            <mul>
                              <cos>
                                <adf />
                              </cos>
                              <const value="1.5062041565895052" />
                            </mul>
                          </sin>
                          <pi />
                        </div>
                      </sin>
                    </div>
                  </add>
                </mul>
                <sin>
                  <time />
                </sin>
              </mul>
            </mul>
          </sub>
          <mul>
            <lrf />
            <mul>
              <mul>
                <lrf />
                <add>
                  <add>
                    <segment_id />
                    <const value="0.8122059663674392" />
                  </add>
                  <sin>
                    <mul>
                      <cos>
                        <adf />
                      </cos>
                      <const value="1.5062041565895052" />
                    </mul>
                  </sin>
                </add>
              </mul>
              <sin>
                <time />
              </sin>
            </mul>
          </mul>
        </sub>
      </vertical>
    </genome>
  </entry>
</hall_of_fame>
