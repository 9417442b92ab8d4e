<?xml version="1.0" encoding="UTF-8"?>
<hall_of_fame version="1" size="10" aggregate="mean">
  <entry stage="2" rank="0" fitness="120" generation="48" index="198" scene="corridor" terrain="rough" map_seed="3533336193501305941" trial_seeds="17574840484589172526">
    <genome version="2">
      <lrf orientation="68" range="130" threshold="88" />
      <horizontal>
        <mul>
          <cos>
            <sub>
              <time />
              <segment_id />
            </sub>
          </cos>
          <add>
            <add>
              <sub>
                <time />
                <segment_id />
              </sub>
              <time />
            </add>
            <sub>
              <add>
                <cos>
                  <sub>
                    <time />
                    <segment_id />
                  </sub>
                </cos>
                <cos>
                  <add>
                    <mul>
                      <cos>
                        <sub>
                          <time />
                          <segment_id />
                        </sub>
                      </cos>
                      <add>
                        <mul>
                          <cos>
                            <sub>
                              <time />
                              <segment_id />
                            </sub>
                          </cos>
                          <div>
                            <add>
                              <time />
                              <sub>
                                <pi />
                                <time />
                              </sub>
                            </add>
                            <sin>
                              <time />
                            </sin>
                          </div>
                        </mul>
                        <sub>
                          <div>
                            <sin>
                              <sub>
                                <time />
                                <pi />
                              </sub>
                            </sin>
                            <sin>
                              <time />
                            </sin>
                          </div>
                          <div>
                            <lrf />
                            <cos>
                              <sub>
                                <time />
                                <segment_id />
                              </sub>
                            </cos>
                          </div>
                        </sub>
                      </add>
                    </mul>
                    <const value="1.5258920018907207" />
                  </add>
                </cos>
              </add>
              <sin>
                <div>
                  <lrf />
                  <cos>
                    <sub>
                      <time />
                      <segment_id />
                    </sub>
                  </cos>
                </div>
              </sin>
            </sub>
          </add>
        </mul>
      </horizontal>
      <vertical>
        <add>
          <adf />
          <sin>
            <time />
          </sin>
        </add>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="1" fitness="100.06476486362523" generation="13" index="100" scene="corridor" terrain="rough" map_seed="4387230612959746723" trial_seeds="1788967131560368606">
    <genome version="2">
      <lrf orientation="132" range="210" threshold="172" />
      <horizontal>
        <div>
          <mul>
            <cos>
              <sub>
                <time />
                <segment_id />
              </sub>
            </cos>
            <add>
              <div>
                <time />
                <const value="1.4166475284718592" />
              </div>
              <cos>
                <pi />
              </cos>
            </add>
          </mul>
          <add>
            <add>
              <sin>
                <lrf />
              </sin>
              <sub>
                <pi />
                <time />
              </sub>
            </add>
            <div>
              <sin>
                <mul>
                  <time />
                  <const value="1.7521117896470624" />
                </mul>
              </sin>
              <add>
                <segment_id />
                <segment_id />
              </add>
            </div>
          </add>
        </div>
      </horizontal>
      <vertical>
        <sin>
          <adf />
        </sin>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="2" fitness="98.44050466183224" generation="45" index="95" scene="corridor" terrain="rough" map_seed="7905546606149270447" trial_seeds="10244783926902270659">
    <genome version="2">
      <lrf orientation="68" range="130" threshold="88" />
      <horizontal>
        <mul>
          <cos>
            <sub>
              <time />
              <segment_id />
            </sub>
          </cos>
          <add>
            <add>
              <cos>
                <sub>
                  <time />
                  <segment_id />
                </sub>
              </cos>
              <time />
            </add>
            <sub>
              <add>
                <cos>
                  <sub>
                    <time />
                    <segment_id />
                  </sub>
                </cos>
                <cos>
                  <add>
                    <mul>
                      <cos>
                        <sub>
                          <time />
                          <segment_id />
                        </sub>
                      </cos>
                      <add>
                        <add>
                          <sin>
                            <lrf />
                          </sin>
                          <time />
                        </add>
                        <sub>
                          <div>
                            <sin>
                              <sub>
                                <time />
                                <pi />
                              </sub>
                            </sin>
                            <add>
                              <pi />
                              <const value="0.09262319702044053" />
                            </add>
                          </div>
                          <div>
                            <lrf />
                            <cos>
                              <sub>
                                <time />
                                <segment_id />
                              </sub>
                            </cos>
                          </div>
                        </sub>
                      </add>
                    </mul>
                    <const value="1.5258920018907207" />
                  </add>
                </cos>
              </add>
              <sin>
                <div>
                  <lrf />
                  <cos>
                    <sub>
                      <time />
                      <segment_id />
                    </sub>
                  </cos>
                </div>
              </sin>
            </sub>
          </add>
        </mul>
      </horizontal>
      <vertical>
        <add>
          <adf />
          <sub>
            <lrf />
            <const value="1.6709841957266933" />
          </sub>
        </add>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="3" fitness="82.55904532685676" generation="20" index="14" scene="corridor" terrain="rough" map_seed="1398130560378437369" trial_seeds="13247656470379671166">
    <genome version="2">
      <lrf orientation="132" range="192" threshold="62" />
      <horizontal>
        <div>
          <mul>
            <cos>
              <sub>
                <time />
                <segment_id />
              </sub>
            </cos>
            <sub>
              <pi />
              <time />
            </sub>
          </mul>
          <add>
            <add>
              <sin>
                <lrf />
              </sin>
              <sub>
                <pi />
                <time />
              </sub>
            </add>
            <div>
              <div>
                <time />
                <const value="1.4166475284718592" />
              </div>
              <sin>
                <sub>
                  <segment_id />
                  <segment_id />
                </sub>
              </sin>
            </div>
          </add>
        </div>
      </horizontal>
      <vertical>
        <adf />
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="4" fitness="81.09805809193588" generation="48" index="134" scene="corridor" terrain="rough" map_seed="3533336193501305941" trial_seeds="17574840484589172526">
    <genome version="2">
      <lrf orientation="68" range="130" threshold="88" />
      <horizontal>
        <mul>
          <cos>
            <sub>
              <time />
              <segment_id />
            </sub>
          </cos>
          <add>
            <add>
              <cos>
                <sub>
                  <time />
                  <segment_id />
                </sub>
              </cos>
              <time />
            </add>
            <sub>
              <add>
                <cos>
                  <sub>
                    <time />
                    <segment_id />
                  </sub>
                </cos>
                <cos>
                  <add>
                    <mul>
                      <cos>
                        <sub>
                          <time />
                          <segment_id />
                        </sub>
                      </cos>
                      <add>
                        <add>
                          <sin>
                            <lrf />
                          </sin>
                          <time />
                        </add>
                        <sub>
                          <div>
                            <sin>
                              <sub>
                                <time />
                                <pi />
                              </sub>
                            </sin>
                            <sin>
                              <time />
                            </sin>
                          </div>
                          <div>
                            <lrf />
                            <cos>
                              <sub>
                                <time />
                                <segment_id />
                              </sub>
                            </cos>
                          </div>
                        </sub>
                      </add>
                    </mul>
                    <const value="1.5258920018907207" />
                  </add>
                </cos>
              </add>
              <sin>
                <div>
                  <lrf />
                  <cos>
                    <sub>
                      <time />
                      <segment_id />
                    </sub>
                  </cos>
                </div>
              </sin>
            </sub>
          </add>
        </mul>
      </horizontal>
      <vertical>
        <add>
          <adf />
          <cos>
            <div>
              <cos>
                <div>
                  <add>
                    <sin>
                      <time />
                    </sin>
                    <sin>
                      <time />
                    </sin>
                  </add>
                  <add>
                    <mul>
                      <const value="1.685367269922956" />
                      <time />
                    </mul>
                    <sub>
                      <lrf />
                      <const value="1.6709841957266933" />
                    </sub>
                  </add>
                </div>
              </cos>
              <add>
                <mul>
                  <lrf />
                  <adf />
                </mul>
                <div>
                  <mul>
                    <const value="1.685367269922956" />
                    <time />
                  </mul>
                  <segment_id />
                </div>
              </add>
            </div>
          </cos>
        </add>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="5" fitness="79.35633118723707" generation="11" index="26" scene="corridor" terrain="smooth" map_seed="1" trial_seeds="15510178013107488817">
    <genome version="2">
      <lrf orientation="132" range="103" threshold="113" />
      <horizontal>
        <div>
          <mul>
            <cos>
              <sub>
                <time />
                <segment_id />
              </sub>
            </cos>
            <add>
              <div>
                <div>
                  <time />
                  <const value="1.4166475284718592" />
                </div>
                <const value="1.4166475284718592" />
              </div>
              <div>
                <time />
                <pi />
              </div>
            </add>
          </mul>
          <add>
            <add>
              <sin>
                <lrf />
              </sin>
              <sub>
                <pi />
                <time />
              </sub>
            </add>
            <div>
              <sin>
                <mul>
                  <time />
                  <const value="1.7521117896470624" />
                </mul>
              </sin>
              <sin>
                <cos>
                  <const value="1.5258920018907207" />
                </cos>
              </sin>
            </div>
          </add>
        </div>
      </horizontal>
      <vertical>
        <sin>
          <add>
            <div>
              <cos>
                <pi />
              </cos>
              <sin>
                <time />
              </sin>
            </div>
            <sin>
              <add>
                <mul>
                  <const value="1.685367269922956" />
                  <time />
                </mul>
                <sub>
                  <lrf />
                  <const value="1.6709841957266933" />
                </sub>
              </add>
            </sin>
          </add>
        </sin>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="6" fitness="76.52709720859728" generation="40" index="56" scene="corridor" terrain="rough" map_seed="7657273493273961375" trial_seeds="2348413465106160843">
    <genome version="2">
      <lrf orientation="68" range="74" threshold="88" />
      <horizontal>
        <mul>
          <cos>
            <sub>
              <time />
              <segment_id />
            </sub>
          </cos>
          <add>
            <add>
              <cos>
                <sub>
                  <time />
                  <segment_id />
                </sub>
              </cos>
              <time />
            </add>
            <sub>
              <add>
                <cos>
                  <sub>
                    <time />
                    <segment_id />
                  </sub>
                </cos>
                <cos>
                  <add>
                    <mul>
                      <cos>
                        <sub>
                          <time />
                          <segment_id />
                        </sub>
                      </cos>
                      <add>
                        <add>
                          <sin>
                            <lrf />
                          </sin>
                          <time />
                        </add>
                        <sub>
                          <div>
                            <sin>
                              <sub>
                                <time />
                                <pi />
                              </sub>
                            </sin>
                            <add>
                              <pi />
                              <const value="0.09262319702044053" />
                            </add>
                          </div>
                          <div>
                            <lrf />
                            <cos>
                              <sub>
                                <time />
                                <segment_id />
                              </sub>
                            </cos>
                          </div>
                        </sub>
                      </add>
                    </mul>
                    <const value="1.5258920018907207" />
                  </add>
                </cos>
              </add>
              <sin>
                <div>
                  <lrf />
                  <cos>
                    <sub>
                      <time />
                      <segment_id />
                    </sub>
                  </cos>
                </div>
              </sin>
            </sub>
          </add>
        </mul>
      </horizontal>
      <vertical>
        <add>
          <adf />
          <sin>
            <time />
          </sin>
        </add>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="7" fitness="75.19975092542751" generation="48" index="133" scene="corridor" terrain="rough" map_seed="3533336193501305941" trial_seeds="17574840484589172526">
    <genome version="2">
      <lrf orientation="68" range="130" threshold="254" />
      <horizontal>
        <mul>
          <cos>
            <sub>
              <time />
              <segment_id />
            </sub>
          </cos>
          <add>
            <add>
              <cos>
                <add>
                  <mul>
                    <cos>
                      <sub>
                        <time />
                        <segment_id />
                      </sub>
                    </cos>
                    <add>
                      <add>
                        <sin>
                          <lrf />
                        </sin>
                        <time />
                      </add>
                      <sub>
                        <div>
                          <sin>
                            <lrf />
                          </sin>
                          <add>
                            <pi />
                            <const value="0.09262319702044053" />
                          </add>
                        </div>
                        <sin>
                          <div>
                            <lrf />
                            <cos>
                              <sub>
                                <time />
                                <segment_id />
                              </sub>
                            </cos>
                          </div>
                        </sin>
                      </sub>
                    </add>
                  </mul>
                  <cos>
                    <sub>
                      <time />
                      <segment_id />
                    </sub>
                  </cos>
                </add>
              </cos>
              <time />
            </add>
            <sub>
              <add>
                <cos>
                  <sub>
                    <time />
                    <segment_id />
                  </sub>
                </cos>
                <cos>
                  <add>
                    <mul>
                      <cos>
                        <sub>
                          <time />
                          <segment_id />
                        </sub>
                      </cos>
                      <sub>
                        <time />
                        <segment_id />
                      </sub>
                    </mul>
                    <const value="1.5258920018907207" />
                  </add>
                </cos>
              </add>
              <sin>
                <div>
                  <lrf />
                  <cos>
                    <sub>
                      <time />
                      <segment_id />
                    </sub>
                  </cos>
                </div>
              </sin>
            </sub>
          </add>
        </mul>
      </horizontal>
      <vertical>
        <add>
          <adf />
          <sin>
            <time />
          </sin>
        </add>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="8" fitness="68.5254950759089" generation="42" index="193" scene="corridor" terrain="rough" map_seed="1206153604030275015" trial_seeds="16185308053512339175">
    <genome version="2">
      <lrf orientation="68" range="130" threshold="88" />
      <horizontal>
        <mul>
          <cos>
            <sub>
              <time />
              <segment_id />
            </sub>
          </cos>
          <add>
            <add>
              <cos>
                <sub>
                  <time />
                  <segment_id />
                </sub>
              </cos>
              <time />
            </add>
            <sub>
              <add>
                <cos>
                  <sub>
                    <time />
                    <segment_id />
                  </sub>
                </cos>
                <cos>
                  <add>
                    <mul>
                      <cos>
                        <sub>
                          <time />
                          <segment_id />
                        </sub>
                      </cos>
                      <add>
                        <add>
                          <sin>
                            <lrf />
                          </sin>
                          <time />
                        </add>
                        <sub>
                          <div>
                            <sin>
                              <sub>
                                <time />
                                <pi />
                              </sub>
                            </sin>
                            <sin>
                              <time />
                            </sin>
                          </div>
                          <div>
                            <lrf />
                            <cos>
                              <sub>
                                <time />
                                <segment_id />
                              </sub>
                            </cos>
                          </div>
                        </sub>
                      </add>
                    </mul>
                    <const value="1.5258920018907207" />
                  </add>
                </cos>
              </add>
              <sin>
                <div>
                  <lrf />
                  <cos>
                    <sub>
                      <time />
                      <segment_id />
                    </sub>
                  </cos>
                </div>
              </sin>
            </sub>
          </add>
        </mul>
      </horizontal>
      <vertical>
        <add>
          <adf />
          <sin>
            <time />
          </sin>
        </add>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="9" fitness="68.38205973176795" generation="41" index="3" scene="corridor" terrain="rough" map_seed="1006970018337822445" trial_seeds="9587591442099218101">
    <genome version="2">
      <lrf orientation="68" range="130" threshold="104" />
      <horizontal>
        <mul>
          <cos>
            <sub>
              <time />
              <segment_id />
            </sub>
          </cos>
          <add>
            <add>
              <cos>
                <sub>
                  <time />
                  <segment_id />
                </sub>
              </cos>
              <time />
            </add>
            <sub>
              <add>
                <cos>
                  <sub>
                    <time />
                    <segment_id />
                  </sub>
                </cos>
                <cos>
                  <add>
                    <mul>
                      <cos>
                        <sub>
                          <time />
                          <segment_id />
                        </sub>
                      </cos>
                      <add>
                        <add>
                          <sin>
                            <lrf />
                          </sin>
                          <time />
                        </add>
                        <sub>
                          <div>
                            <sin>
                              <sub>
                                <time />
                                <pi />
                              </sub>
                            </sin>
                            <add>
                              <pi />
                              <const value="0.09262319702044053" />
                            </add>
                          </div>
                          <div>
                            <lrf />
                            <cos>
                              <sub>
                                <time />
                                <segment_id />
                              </sub>
                            </cos>
                          </div>
                        </sub>
                      </add>
                    </mul>
                    <const value="1.5258920018907207" />
                  </add>
                </cos>
              </add>
              <sin>
                <div>
                  <lrf />
                  <cos>
                    <sub>
                      <time />
                      <segment_id />
                    </sub>
                  </cos>
                </div>
              </sin>
            </sub>
          </add>
        </mul>
      </horizontal>
      <vertical>
        <add>
          <adf />
          <sin>
            <time />
          </sin>
        </add>
      </vertical>
    </genome>
  </entry>
</hall_of_fame>
