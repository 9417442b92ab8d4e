<?xml version="1.0" encoding="UTF-8"?>
<hall_of_fame version="1" size="10" aggregate="mean">
  <entry stage="2" rank="0" fitness="120" generation="22" index="174" scene="corridor" terrain="rough" map_seed="4385381138952871917" trial_seeds="4999742461171725905">
    <genome version="2">
      <lrf orientation="224" range="129" threshold="121" />
      <horizontal>
        <div>
          <time />
          <sin>
            <sin>
              <sub>
                <sub>
                  <time />
                  <segment_id />
                </sub>
                <cos>
                  <cos>
                    <add>
                      <add>
                        <mul>
                          <add>
                            <cos>
                              <div>
                                <add>
                                  <mul>
                                    <pi />
                                    <sin>
                                      <pi />
                                    </sin>
                                  </mul>
                                  <time />
                                </add>
                                <sin>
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
                                </sin>
                              </div>
                            </cos>
                            <const value="1.9934843089088616" />
                          </add>
                          <segment_id />
                        </mul>
                        <sin>
                          <div>
                            <pi />
                            <pi />
                          </div>
                        </sin>
                      </add>
                      <segment_id />
                    </add>
                  </cos>
                </cos>
              </sub>
            </sin>
          </sin>
        </div>
      </horizontal>
      <vertical>
        <add>
          <pi />
          <adf />
        </add>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="1" fitness="106.97156917856772" generation="19" index="125" scene="corridor" terrain="rough" map_seed="4613631437309329665" trial_seeds="15443733258855512115">
    <genome version="2">
      <lrf orientation="250" range="129" threshold="51" />
      <horizontal>
        <div>
          <time />
          <sin>
            <sin>
              <sub>
                <sub>
                  <time />
                  <segment_id />
                </sub>
                <cos>
                  <cos>
                    <add>
                      <add>
                        <mul>
                          <add>
                            <cos>
                              <div>
                                <add>
                                  <mul>
                                    <pi />
                                    <sin>
                                      <pi />
                                    </sin>
                                  </mul>
                                  <time />
                                </add>
                                <sin>
                                  <sin>
                                    <sub>
                                      <cos>
                                        <segment_id />
                                      </cos>
                                      <cos>
                                        <segment_id />
                                      </cos>
                                    </sub>
                                  </sin>
                                </sin>
                              </div>
                            </cos>
                            <const value="1.9934843089088616" />
                          </add>
                          <segment_id />
                        </mul>
                        <sin>
                          <div>
                            <pi />
                            <sin>
                              <div>
                                <pi />
                                <pi />
                              </div>
                            </sin>
                          </div>
                        </sin>
                      </add>
                      <segment_id />
                    </add>
                  </cos>
                </cos>
              </sub>
            </sin>
          </sin>
        </div>
      </horizontal>
      <vertical>
        <add>
          <cos>
            <adf />
          </cos>
          <add>
            <pi />
            <adf />
          </add>
        </add>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="2" fitness="101.5677216446979" generation="22" index="157" scene="corridor" terrain="rough" map_seed="4385381138952871917" trial_seeds="4999742461171725905">
    <genome version="2">
      <lrf orientation="224" range="129" threshold="121" />
      <horizontal>
        <div>
          <time />
          <sin>
            <sin>
              <sub>
                <sub>
                  <time />
                  <segment_id />
                </sub>
                <cos>
                  <cos>
                    <add>
                      <time />
                      <segment_id />
                    </add>
                  </cos>
                </cos>
              </sub>
            </sin>
          </sin>
        </div>
      </horizontal>
      <vertical>
        <sub>
          <segment_id />
          <adf />
        </sub>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="3" fitness="97.35475083306021" generation="21" index="95" scene="corridor" terrain="rough" map_seed="2782786583079905761" trial_seeds="8309542211173736849">
    <genome version="2">
      <lrf orientation="224" range="129" threshold="54" />
      <horizontal>
        <div>
          <time />
          <sin>
            <sin>
              <sub>
                <sub>
                  <time />
                  <segment_id />
                </sub>
                <cos>
                  <cos>
                    <add>
                      <add>
                        <mul>
                          <add>
                            <sin>
                              <sin>
                                <sub>
                                  <sub>
                                    <time />
                                    <segment_id />
                                  </sub>
                                  <cos>
                                    <cos>
                                      <add>
                                        <add>
                                          <mul>
                                            <mul>
                                              <pi />
                                              <sin>
                                                <pi />
                                              </sin>
                                            </mul>
                                            <segment_id />
                                          </mul>
                                          <sin>
                                            <div>
                                              <pi />
                                              <pi />
                                            </div>
                                          </sin>
                                        </add>
                                        <segment_id />
                                      </add>
                                    </cos>
                                  </cos>
                                </sub>
                              </sin>
                            </sin>
                            <const value="1.9934843089088616" />
                          </add>
                          <segment_id />
                        </mul>
                        <sin>
                          <div>
                            <pi />
                            <pi />
                          </div>
                        </sin>
                      </add>
                      <segment_id />
                    </add>
                  </cos>
                </cos>
              </sub>
            </sin>
          </sin>
        </div>
      </horizontal>
      <vertical>
        <add>
          <cos>
            <sub>
              <sin>
                <segment_id />
              </sin>
              <div>
                <pi />
                <time />
              </div>
            </sub>
          </cos>
          <add>
            <pi />
            <adf />
          </add>
        </add>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="4" fitness="96.7723110265492" generation="5" index="181" scene="corridor" terrain="rough" map_seed="8255651286779149851" trial_seeds="2835617173112589179">
    <genome version="2">
      <lrf orientation="182" range="78" threshold="121" />
      <horizontal>
        <sin>
          <cos>
            <sub>
              <segment_id />
              <time />
            </sub>
          </cos>
        </sin>
      </horizontal>
      <vertical>
        <sin>
          <adf />
        </sin>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="5" fitness="95.44887867498375" generation="21" index="8" scene="corridor" terrain="rough" map_seed="2782786583079905761" trial_seeds="8309542211173736849">
    <genome version="2">
      <lrf orientation="250" range="129" threshold="97" />
      <horizontal>
        <div>
          <add>
            <time />
            <div>
              <pi />
              <pi />
            </div>
          </add>
          <sin>
            <sin>
              <sub>
                <sub>
                  <time />
                  <segment_id />
                </sub>
                <cos>
                  <sin>
                    <sin>
                      <sub>
                        <sub>
                          <time />
                          <div>
                            <pi />
                            <lrf />
                          </div>
                        </sub>
                        <cos>
                          <sin>
                            <sub>
                              <cos>
                                <div>
                                  <pi />
                                  <pi />
                                </div>
                              </cos>
                              <cos>
                                <segment_id />
                              </cos>
                            </sub>
                          </sin>
                        </cos>
                      </sub>
                    </sin>
                  </sin>
                </cos>
              </sub>
            </sin>
          </sin>
        </div>
      </horizontal>
      <vertical>
        <mul>
          <add>
            <segment_id />
            <add>
              <pi />
              <adf />
            </add>
          </add>
          <pi />
        </mul>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="6" fitness="94.27734024133201" generation="19" index="140" scene="corridor" terrain="rough" map_seed="4613631437309329665" trial_seeds="15443733258855512115">
    <genome version="2">
      <lrf orientation="224" range="129" threshold="121" />
      <horizontal>
        <div>
          <time />
          <sin>
            <sin>
              <sub>
                <sub>
                  <time />
                  <segment_id />
                </sub>
                <cos>
                  <cos>
                    <add>
                      <add>
                        <mul>
                          <add>
                            <cos>
                              <div>
                                <add>
                                  <sin>
                                    <sub>
                                      <sub>
                                        <time />
                                        <segment_id />
                                      </sub>
                                      <cos>
                                        <cos>
                                          <add>
                                            <time />
                                            <segment_id />
                                          </add>
                                        </cos>
                                      </cos>
                                    </sub>
                                  </sin>
                                  <time />
                                </add>
                                <sin>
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
                                </sin>
                              </div>
                            </cos>
                            <const value="1.9934843089088616" />
                          </add>
                          <segment_id />
                        </mul>
                        <sin>
                          <div>
                            <pi />
                            <pi />
                          </div>
                        </sin>
                      </add>
                      <segment_id />
                    </add>
                  </cos>
                </cos>
              </sub>
            </sin>
          </sin>
        </div>
      </horizontal>
      <vertical>
        <add>
          <cos>
            <sub>
              <sin>
                <segment_id />
              </sin>
              <div>
                <pi />
                <time />
              </div>
            </sub>
          </cos>
          <add>
            <pi />
            <adf />
          </add>
        </add>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="7" fitness="94.08283298398075" generation="18" index="121" scene="corridor" terrain="rough" map_seed="6056386247834218522" trial_seeds="12310906879459559811">
    <genome version="2">
      <lrf orientation="250" range="129" threshold="113" />
      <horizontal>
        <div>
          <add>
            <time />
            <div>
              <pi />
              <pi />
            </div>
          </add>
          <sin>
            <sin>
              <sub>
                <sub>
                  <time />
                  <segment_id />
                </sub>
                <cos>
                  <sin>
                    <sin>
                      <sub>
                        <sub>
                          <time />
                          <div>
                            <pi />
                            <lrf />
                          </div>
                        </sub>
                        <cos>
                          <sin>
                            <sub>
                              <cos>
                                <div>
                                  <pi />
                                  <pi />
                                </div>
                              </cos>
                              <cos>
                                <segment_id />
                              </cos>
                            </sub>
                          </sin>
                        </cos>
                      </sub>
                    </sin>
                  </sin>
                </cos>
              </sub>
            </sin>
          </sin>
        </div>
      </horizontal>
      <vertical>
        <mul>
          <mul>
            <const value="0.25644496282140494" />
            <add>
              <const value="0.9215955278768995" />
              <add>
                <pi />
                <adf />
              </add>
            </add>
          </mul>
          <pi />
        </mul>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="8" fitness="93.38529979474612" generation="22" index="133" scene="corridor" terrain="rough" map_seed="4385381138952871917" trial_seeds="4999742461171725905">
    <genome version="2">
      <lrf orientation="224" range="129" threshold="154" />
      <horizontal>
        <div>
          <time />
          <sin>
            <sub>
              <time />
              <segment_id />
            </sub>
          </sin>
        </div>
      </horizontal>
      <vertical>
        <add>
          <add>
            <const value="0.9215955278768995" />
            <add>
              <pi />
              <adf />
            </add>
          </add>
          <add>
            <pi />
            <adf />
          </add>
        </add>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="9" fitness="93.24059648251425" generation="18" index="13" scene="corridor" terrain="rough" map_seed="6056386247834218522" trial_seeds="12310906879459559811">
    <genome version="2">
      <lrf orientation="224" range="129" threshold="54" />
      <horizontal>
        <div>
          <time />
          <sin>
            <sin>
              <sub>
                <sub>
                  <time />
                  <segment_id />
                </sub>
                <cos>
                  <cos>
                    <add>
                      <add>
                        <mul>
                          <add>
                            <cos>
                              <div>
                                <add>
                                  <mul>
                                    <pi />
                                    <sin>
                                      <pi />
                                    </sin>
                                  </mul>
                                  <time />
                                </add>
                                <sin>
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
                                </sin>
                              </div>
                            </cos>
                            <const value="1.9934843089088616" />
                          </add>
                          <segment_id />
                        </mul>
                        <sin>
                          <div>
                            <pi />
                            <pi />
                          </div>
                        </sin>
                      </add>
                      <segment_id />
                    </add>
                  </cos>
                </cos>
              </sub>
            </sin>
          </sin>
        </div>
      </horizontal>
      <vertical>
        <add>
          <cos>
            <sub>
              <sin>
                <segment_id />
              </sin>
              <div>
                <pi />
                <time />
              </div>
            </sub>
          </cos>
          <add>
            <pi />
            <adf />
          </add>
        </add>
      </vertical>
    </genome>
  </entry>
</hall_of_fame>
