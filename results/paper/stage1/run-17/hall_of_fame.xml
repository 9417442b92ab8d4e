<?xml version="1.0" encoding="UTF-8"?>
<hall_of_fame version="1" size="10" aggregate="mean">
  <entry stage="1" rank="0" fitness="227.18375668674835" generation="26" index="172" scene="plain" terrain="smooth" map_seed="1" trial_seeds="9594728031840706957">
    <genome version="2">
      <lrf orientation="227" range="187" threshold="154" />
      <horizontal>
        <div>
          <add>
            <segment_id />
            <time />
          </add>
          <sin>
            <sin>
              <cos>
                <sub>
                  <segment_id />
                  <time />
                </sub>
              </cos>
            </sin>
          </sin>
        </div>
      </horizontal>
      <vertical>
        <div>
          <sub>
            <sub>
              <sub>
                <time />
                <const value="1.2447563321708182" />
              </sub>
              <cos>
                <time />
              </cos>
            </sub>
            <adf />
          </sub>
          <cos>
            <cos>
              <pi />
            </cos>
          </cos>
        </div>
      </vertical>
    </genome>
  </entry>
  <entry stage="1" rank="1" fitness="135.2127170251475" generation="31" index="131" scene="plain" terrain="smooth" map_seed="1" trial_seeds="8994234970278800675">
    <genome version="2">
      <lrf orientation="79" range="153" threshold="243" />
      <horizontal>
        <cos>
          <sub>
            <segment_id />
            <time />
          </sub>
        </cos>
      </horizontal>
      <vertical>
        <div>
          <adf />
          <sub>
            <sub>
              <time />
              <const value="1.2447563321708182" />
            </sub>
            <sin>
              <mul>
                <add>
                  <sin>
                    <add>
                      <sub>
                        <sub>
                          <div>
                            <pi />
                            <time />
                          </div>
                          <add>
                            <adf />
                            <const value="0.9004776457067611" />
                          </add>
                        </sub>
                        <add>
                          <adf />
                          <const value="0.9004776457067611" />
                        </add>
                      </sub>
                      <sub>
                        <sin>
                          <time />
                        </sin>
                        <sub>
                          <sub>
                            <add>
                              <time />
                              <div>
                                <adf />
                                <pi />
                              </div>
                            </add>
                            <const value="1.2447563321708182" />
                          </sub>
                          <sub>
                            <sub>
                              <sub>
                                <time />
                                <const value="0.9016426818594103" />
                              </sub>
                              <mul>
                                <cos>
                                  <time />
                                </cos>
                                <time />
                              </mul>
                            </sub>
                            <add>
                              <adf />
                              <const value="0.9004776457067611" />
                            </add>
                          </sub>
                        </sub>
                      </sub>
                    </add>
                  </sin>
                  <sub>
                    <add>
                      <sin>
                        <pi />
                      </sin>
                      <mul>
                        <sub>
                          <sub>
                            <time />
                            <const value="1.2447563321708182" />
                          </sub>
                          <cos>
                            <time />
                          </cos>
                        </sub>
                        <sub>
                          <sub>
                            <time />
                            <const value="1.2447563321708182" />
                          </sub>
                          <cos>
                            <time />
                          </cos>
                        </sub>
                      </mul>
                    </add>
                    <sub>
                      <add>
                        <add>
                          <adf />
                          <pi />
                        </add>
                        <sin>
                          <pi />
                        </sin>
                      </add>
                      <time />
                    </sub>
                  </sub>
                </add>
                <sub>
                  <sub>
                    <time />
                    <const value="1.2447563321708182" />
                  </sub>
                  <cos>
                    <time />
                  </cos>
                </sub>
              </mul>
            </sin>
          </sub>
        </div>
      </vertical>
    </genome>
  </entry>
  <entry stage="1" rank="2" fitness="135.00090437974728" generation="31" index="75" scene="plain" terrain="smooth" map_seed="1" trial_seeds="8994234970278800675">
    <genome version="2">
      <lrf orientation="79" range="153" threshold="243" />
      <horizontal>
        <cos>
          <sub>
            <segment_id />
            <time />
          </sub>
        </cos>
      </horizontal>
      <vertical>
        <div>
          <adf />
          <sub>
            <sub>
              <time />
              <const value="1.2447563321708182" />
            </sub>
            <sin>
              <mul>
                <add>
                  <add>
                    <const value="0.15602294901484592" />
                    <adf />
                  </add>
                  <add>
                    <sub>
                      <const value="0.347924966299646" />
                      <time />
                    </sub>
                    <pi />
                  </add>
                </add>
                <sub>
                  <sub>
                    <time />
                    <const value="1.2447563321708182" />
                  </sub>
                  <cos>
                    <time />
                  </cos>
                </sub>
              </mul>
            </sin>
          </sub>
        </div>
      </vertical>
    </genome>
  </entry>
  <entry stage="1" rank="3" fitness="133.450378861277" generation="31" index="23" scene="plain" terrain="smooth" map_seed="1" trial_seeds="8994234970278800675">
    <genome version="2">
      <lrf orientation="79" range="153" threshold="243" />
      <horizontal>
        <cos>
          <sub>
            <segment_id />
            <time />
          </sub>
        </cos>
      </horizontal>
      <vertical>
        <div>
          <adf />
          <sub>
            <sub>
              <time />
              <const value="1.2447563321708182" />
            </sub>
            <sin>
              <mul>
                <add>
                  <sin>
                    <add>
                      <cos>
                        <add>
                          <const value="1.2447563321708182" />
                          <cos>
                            <time />
                          </cos>
                        </add>
                      </cos>
                      <sub>
                        <sin>
                          <time />
                        </sin>
                        <sub>
                          <sub>
                            <time />
                            <const value="1.2447563321708182" />
                          </sub>
                          <div>
                            <adf />
                            <pi />
                          </div>
                        </sub>
                      </sub>
                    </add>
                  </sin>
                  <sub>
                    <add>
                      <sin>
                        <pi />
                      </sin>
                      <pi />
                    </add>
                    <sub>
                      <add>
                        <add>
                          <adf />
                          <pi />
                        </add>
                        <sin>
                          <pi />
                        </sin>
                      </add>
                      <mul>
                        <add>
                          <adf />
                          <time />
                        </add>
                        <add>
                          <adf />
                          <pi />
                        </add>
                      </mul>
                    </sub>
                  </sub>
                </add>
                <sub>
                  <sub>
                    <time />
                    <const value="1.2447563321708182" />
                  </sub>
                  <cos>
                    <time />
                  </cos>
                </sub>
              </mul>
            </sin>
          </sub>
        </div>
      </vertical>
    </genome>
  </entry>
  <entry stage="1" rank="4" fitness="132.5607233114365" generation="29" index="46" scene="plain" terrain="smooth" map_seed="1" trial_seeds="16910105501880645300">
    <genome version="2">
      <lrf orientation="79" range="153" threshold="243" />
      <horizontal>
        <cos>
          <sub>
            <segment_id />
            <time />
          </sub>
        </cos>
      </horizontal>
      <vertical>
        <div>
          <adf />
          <sub>
            <sub>
              <time />
              <const value="1.2447563321708182" />
            </sub>
            <sin>
              <mul>
                <add>
                  <sin>
                    <add>
                      <sub>
                        <sub>
                          <add>
                            <const value="0.15602294901484592" />
                            <adf />
                          </add>
                          <add>
                            <adf />
                            <const value="0.9004776457067611" />
                          </add>
                        </sub>
                        <add>
                          <adf />
                          <const value="0.9004776457067611" />
                        </add>
                      </sub>
                      <sub>
                        <sin>
                          <time />
                        </sin>
                        <sub>
                          <sub>
                            <add>
                              <time />
                              <div>
                                <adf />
                                <pi />
                              </div>
                            </add>
                            <const value="1.2447563321708182" />
                          </sub>
                          <sub>
                            <sub>
                              <sub>
                                <time />
                                <const value="0.9016426818594103" />
                              </sub>
                              <mul>
                                <cos>
                                  <time />
                                </cos>
                                <time />
                              </mul>
                            </sub>
                            <add>
                              <adf />
                              <const value="0.9004776457067611" />
                            </add>
                          </sub>
                        </sub>
                      </sub>
                    </add>
                  </sin>
                  <sub>
                    <add>
                      <sin>
                        <pi />
                      </sin>
                      <sin>
                        <add>
                          <sub>
                            <sub>
                              <add>
                                <const value="0.15602294901484592" />
                                <adf />
                              </add>
                              <add>
                                <adf />
                                <const value="0.9004776457067611" />
                              </add>
                            </sub>
                            <add>
                              <adf />
                              <const value="0.9004776457067611" />
                            </add>
                          </sub>
                          <sub>
                            <sin>
                              <time />
                            </sin>
                            <sub>
                              <sub>
                                <time />
                                <const value="1.2447563321708182" />
                              </sub>
                              <sin>
                                <sub>
                                  <sin>
                                    <add>
                                      <sub>
                                        <const value="0.347924966299646" />
                                        <time />
                                      </sub>
                                      <pi />
                                    </add>
                                  </sin>
                                  <adf />
                                </sub>
                              </sin>
                            </sub>
                          </sub>
                        </add>
                      </sin>
                    </add>
                    <sub>
                      <add>
                        <add>
                          <adf />
                          <pi />
                        </add>
                        <sin>
                          <pi />
                        </sin>
                      </add>
                      <time />
                    </sub>
                  </sub>
                </add>
                <sub>
                  <sub>
                    <time />
                    <const value="1.2447563321708182" />
                  </sub>
                  <cos>
                    <time />
                  </cos>
                </sub>
              </mul>
            </sin>
          </sub>
        </div>
      </vertical>
    </genome>
  </entry>
  <entry stage="1" rank="5" fitness="131.30009079058937" generation="27" index="123" scene="plain" terrain="smooth" map_seed="1" trial_seeds="4922317281173089954">
    <genome version="2">
      <lrf orientation="79" range="153" threshold="243" />
      <horizontal>
        <cos>
          <sub>
            <segment_id />
            <time />
          </sub>
        </cos>
      </horizontal>
      <vertical>
        <div>
          <adf />
          <sub>
            <sub>
              <sub>
                <time />
                <const value="1.2447563321708182" />
              </sub>
              <sin>
                <mul>
                  <add>
                    <sin>
                      <add>
                        <sub>
                          <sub>
                            <add>
                              <const value="0.15602294901484592" />
                              <adf />
                            </add>
                            <add>
                              <adf />
                              <const value="0.9004776457067611" />
                            </add>
                          </sub>
                          <add>
                            <adf />
                            <const value="0.9004776457067611" />
                          </add>
                        </sub>
                        <sub>
                          <sin>
                            <time />
                          </sin>
                          <sub>
                            <sub>
                              <time />
                              <const value="1.2447563321708182" />
                            </sub>
                            <sin>
                              <sub>
                                <sin>
                                  <add>
                                    <sub>
                                      <const value="0.347924966299646" />
                                      <time />
                                    </sub>
                                    <pi />
                                  </add>
                                </sin>
                                <adf />
                              </sub>
                            </sin>
                          </sub>
                        </sub>
                      </add>
                    </sin>
                    <sub>
                      <add>
                        <sin>
                          <pi />
                        </sin>
                        <pi />
                      </add>
                      <sub>
                        <add>
                          <add>
                            <adf />
                            <pi />
                          </add>
                          <sin>
                            <pi />
                          </sin>
                        </add>
                        <time />
                      </sub>
                    </sub>
                  </add>
                  <sub>
                    <sub>
                      <time />
                      <const value="1.2447563321708182" />
                    </sub>
                    <cos>
                      <time />
                    </cos>
                  </sub>
                </mul>
              </sin>
            </sub>
            <sin>
              <mul>
                <sub>
                  <sub>
                    <time />
                    <const value="0.9016426818594103" />
                  </sub>
                  <sin>
                    <add>
                      <sub>
                        <time />
                        <const value="0.9016426818594103" />
                      </sub>
                      <pi />
                    </add>
                  </sin>
                </sub>
                <sub>
                  <sub>
                    <time />
                    <const value="1.2447563321708182" />
                  </sub>
                  <cos>
                    <time />
                  </cos>
                </sub>
              </mul>
            </sin>
          </sub>
        </div>
      </vertical>
    </genome>
  </entry>
  <entry stage="1" rank="6" fitness="131.1016806914306" generation="31" index="108" scene="plain" terrain="smooth" map_seed="1" trial_seeds="8994234970278800675">
    <genome version="2">
      <lrf orientation="79" range="153" threshold="243" />
      <horizontal>
        <cos>
          <sub>
            <segment_id />
            <time />
          </sub>
        </cos>
      </horizontal>
      <vertical>
        <div>
          <adf />
          <sub>
            <sub>
              <time />
              <const value="1.2447563321708182" />
            </sub>
            <sin>
              <mul>
                <add>
                  <sin>
                    <add>
                      <sub>
                        <sub>
                          <add>
                            <const value="0.15602294901484592" />
                            <adf />
                          </add>
                          <add>
                            <adf />
                            <const value="0.9004776457067611" />
                          </add>
                        </sub>
                        <add>
                          <adf />
                          <const value="0.9004776457067611" />
                        </add>
                      </sub>
                      <sub>
                        <sin>
                          <time />
                        </sin>
                        <sub>
                          <sub>
                            <time />
                            <const value="1.2447563321708182" />
                          </sub>
                          <sub>
                            <add>
                              <sin>
                                <pi />
                              </sin>
                              <pi />
                            </add>
                            <sub>
                              <add>
                                <sin>
                                  <pi />
                                </sin>
                                <sin>
                                  <pi />
                                </sin>
                              </add>
                              <mul>
                                <add>
                                  <adf />
                                  <time />
                                </add>
                                <sin>
                                  <segment_id />
                                </sin>
                              </mul>
                            </sub>
                          </sub>
                        </sub>
                      </sub>
                    </add>
                  </sin>
                  <sub>
                    <add>
                      <sin>
                        <pi />
                      </sin>
                      <pi />
                    </add>
                    <const value="0.347924966299646" />
                  </sub>
                </add>
                <sub>
                  <sub>
                    <time />
                    <const value="1.2447563321708182" />
                  </sub>
                  <cos>
                    <time />
                  </cos>
                </sub>
              </mul>
            </sin>
          </sub>
        </div>
      </vertical>
    </genome>
  </entry>
  <entry stage="1" rank="7" fitness="129.46900399476468" generation="30" index="150" scene="plain" terrain="smooth" map_seed="1" trial_seeds="8069563720375488693">
    <genome version="2">
      <lrf orientation="79" range="153" threshold="243" />
      <horizontal>
        <sin>
          <sub>
            <segment_id />
            <time />
          </sub>
        </sin>
      </horizontal>
      <vertical>
        <div>
          <adf />
          <sub>
            <sub>
              <time />
              <const value="1.2447563321708182" />
            </sub>
            <sin>
              <cos>
                <cos>
                  <cos>
                    <time />
                  </cos>
                </cos>
              </cos>
            </sin>
          </sub>
        </div>
      </vertical>
    </genome>
  </entry>
  <entry stage="1" rank="8" fitness="127.72841235134304" generation="28" index="110" scene="plain" terrain="smooth" map_seed="1" trial_seeds="6394317682971588540">
    <genome version="2">
      <lrf orientation="79" range="153" threshold="243" />
      <horizontal>
        <cos>
          <sub>
            <segment_id />
            <time />
          </sub>
        </cos>
      </horizontal>
      <vertical>
        <div>
          <adf />
          <sub>
            <sub>
              <time />
              <const value="1.2447563321708182" />
            </sub>
            <sin>
              <mul>
                <add>
                  <sin>
                    <add>
                      <mul>
                        <cos>
                          <time />
                        </cos>
                        <sub>
                          <time />
                          <const value="1.2447563321708182" />
                        </sub>
                      </mul>
                      <sub>
                        <sin>
                          <time />
                        </sin>
                        <sub>
                          <sub>
                            <time />
                            <const value="1.2447563321708182" />
                          </sub>
                          <sin>
                            <sub>
                              <sin>
                                <add>
                                  <sub>
                                    <const value="0.347924966299646" />
                                    <time />
                                  </sub>
                                  <pi />
                                </add>
                              </sin>
                              <adf />
                            </sub>
                          </sin>
                        </sub>
                      </sub>
                    </add>
                  </sin>
                  <sub>
                    <add>
                      <sin>
                        <pi />
                      </sin>
                      <pi />
                    </add>
                    <sub>
                      <add>
                        <sin>
                          <pi />
                        </sin>
                        <sin>
                          <pi />
                        </sin>
                      </add>
                      <mul>
                        <add>
                          <adf />
                          <time />
                        </add>
                        <add>
                          <sub>
                            <sin>
                              <time />
                            </sin>
                            <sub>
                              <sub>
                                <time />
                                <const value="1.2447563321708182" />
                              </sub>
                              <sin>
                                <sub>
                                  <sin>
                                    <add>
                                      <sub>
                                        <const value="0.347924966299646" />
                                        <time />
                                      </sub>
                                      <pi />
                                    </add>
                                  </sin>
                                  <adf />
                                </sub>
                              </sin>
                            </sub>
                          </sub>
                          <sin>
                            <pi />
                          </sin>
                        </add>
                      </mul>
                    </sub>
                  </sub>
                </add>
                <sub>
                  <sub>
                    <time />
                    <const value="1.2447563321708182" />
                  </sub>
                  <cos>
                    <time />
                  </cos>
                </sub>
              </mul>
            </sin>
          </sub>
        </div>
      </vertical>
    </genome>
  </entry>
  <entry stage="1" rank="9" fitness="126.52288872341067" generation="26" index="7" scene="plain" terrain="smooth" map_seed="1" trial_seeds="9594728031840706957">
    <genome version="2">
      <lrf orientation="79" range="153" threshold="243" />
      <horizontal>
        <cos>
          <sub>
            <segment_id />
            <time />
          </sub>
        </cos>
      </horizontal>
      <vertical>
        <div>
          <adf />
          <sub>
            <sub>
              <time />
              <const value="1.2447563321708182" />
            </sub>
            <sin>
              <mul>
                <add>
                  <sin>
                    <add>
                      <sub>
                        <sub>
                          <add>
                            <const value="0.15602294901484592" />
                            <adf />
                          </add>
                          <add>
                            <adf />
                            <const value="0.9004776457067611" />
                          </add>
                        </sub>
                        <add>
                          <adf />
                          <const value="0.9004776457067611" />
                        </add>
                      </sub>
                      <sub>
                        <sin>
                          <time />
                        </sin>
                        <sub>
                          <div>
                            <adf />
                            <pi />
                          </div>
                          <sub>
                            <sub>
                              <sub>
                                <time />
                                <const value="0.9016426818594103" />
                              </sub>
                              <mul>
                                <cos>
                                  <time />
                                </cos>
                                <time />
                              </mul>
                            </sub>
                            <add>
                              <adf />
                              <const value="0.9004776457067611" />
                            </add>
                          </sub>
                        </sub>
                      </sub>
                    </add>
                  </sin>
                  <sub>
                    <add>
                      <sin>
                        <pi />
                      </sin>
                      <pi />
                    </add>
                    <sub>
                      <add>
                        <add>
                          <adf />
                          <pi />
                        </add>
                        <sin>
                          <pi />
                        </sin>
                      </add>
                      <time />
                    </sub>
                  </sub>
                </add>
                <sub>
                  <sub>
                    <time />
                    <const value="1.2447563321708182" />
                  </sub>
                  <cos>
                    <time />
                  </cos>
                </sub>
              </mul>
            </sin>
          </sub>
        </div>
      </vertical>
    </genome>
  </entry>
</hall_of_fame>
