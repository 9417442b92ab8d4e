<?xml version="1.0" encoding="UTF-8"?>
<hall_of_fame version="1" size="10" aggregate="mean">
  <entry stage="2" rank="0" fitness="120" generation="28" index="41" scene="corridor" terrain="rough" map_seed="1033817085228711350" trial_seeds="15270749484912750254">
    <genome version="2">
      <lrf orientation="106" range="210" threshold="100" />
      <horizontal>
        <mul>
          <sub>
            <sin>
              <const value="0.36572884345645296" />
            </sin>
            <mul>
              <sub>
                <sin>
                  <add>
                    <mul>
                      <cos>
                        <const value="0.6923970327045066" />
                      </cos>
                      <cos>
                        <sub>
                          <add>
                            <time />
                            <segment_id />
                          </add>
                          <mul>
                            <pi />
                            <div>
                              <cos>
                                <cos>
                                  <add>
                                    <time />
                                    <segment_id />
                                  </add>
                                </cos>
                              </cos>
                              <sin>
                                <const value="0.307300223024054" />
                              </sin>
                            </div>
                          </mul>
                        </sub>
                      </cos>
                    </mul>
                    <add>
                      <time />
                      <segment_id />
                    </add>
                  </add>
                </sin>
                <mul>
                  <const value="1.6165299708521894" />
                  <const value="1.2815523946700818" />
                </mul>
              </sub>
              <const value="1.2815523946700818" />
            </mul>
          </sub>
          <add>
            <div>
              <sin>
                <add>
                  <lrf />
                  <pi />
                </add>
              </sin>
              <sin>
                <sin>
                  <segment_id />
                </sin>
              </sin>
            </div>
            <mul>
              <cos>
                <add>
                  <time />
                  <segment_id />
                </add>
              </cos>
              <add>
                <time />
                <const value="1.5486899517262707" />
              </add>
            </mul>
          </add>
        </mul>
      </horizontal>
      <vertical>
        <sub>
          <adf />
          <div>
            <sub>
              <adf />
              <div>
                <const value="1.1086057136030627" />
                <const value="0.4364091201348057" />
              </div>
            </sub>
            <const value="0.4364091201348057" />
          </div>
        </sub>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="1" fitness="115.14906125111247" generation="28" index="195" scene="corridor" terrain="rough" map_seed="1033817085228711350" trial_seeds="15270749484912750254">
    <genome version="2">
      <lrf orientation="106" range="210" threshold="5" />
      <horizontal>
        <mul>
          <sub>
            <sin>
              <const value="0.36572884345645296" />
            </sin>
            <mul>
              <sub>
                <sin>
                  <add>
                    <mul>
                      <cos>
                        <const value="0.6923970327045066" />
                      </cos>
                      <sin>
                        <add>
                          <lrf />
                          <pi />
                        </add>
                      </sin>
                    </mul>
                    <mul>
                      <pi />
                      <sin>
                        <const value="0.307300223024054" />
                      </sin>
                    </mul>
                  </add>
                </sin>
                <mul>
                  <const value="1.6165299708521894" />
                  <const value="1.2815523946700818" />
                </mul>
              </sub>
              <const value="1.2815523946700818" />
            </mul>
          </sub>
          <add>
            <div>
              <sin>
                <add>
                  <lrf />
                  <pi />
                </add>
              </sin>
              <sin>
                <sin>
                  <segment_id />
                </sin>
              </sin>
            </div>
            <mul>
              <cos>
                <add>
                  <time />
                  <segment_id />
                </add>
              </cos>
              <add>
                <time />
                <const value="1.5486899517262707" />
              </add>
            </mul>
          </add>
        </mul>
      </horizontal>
      <vertical>
        <adf />
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="2" fitness="115.04335926494302" generation="21" index="171" scene="corridor" terrain="rough" map_seed="4355587995889118541" trial_seeds="1074064333446591746">
    <genome version="2">
      <lrf orientation="106" range="210" threshold="100" />
      <horizontal>
        <mul>
          <sub>
            <sin>
              <const value="0.36572884345645296" />
            </sin>
            <mul>
              <sub>
                <sin>
                  <add>
                    <mul>
                      <cos>
                        <const value="0.6923970327045066" />
                      </cos>
                      <cos>
                        <sub>
                          <div>
                            <const value="0.8613275772584974" />
                            <time />
                          </div>
                          <mul>
                            <pi />
                            <div>
                              <cos>
                                <mul>
                                  <sub>
                                    <lrf />
                                    <time />
                                  </sub>
                                  <sin>
                                    <add>
                                      <div>
                                        <pi />
                                        <const value="1.7813918761528478" />
                                      </div>
                                      <mul>
                                        <const value="1.523603923916984" />
                                        <const value="1.6693271657414288" />
                                      </mul>
                                    </add>
                                  </sin>
                                </mul>
                              </cos>
                              <sin>
                                <const value="0.307300223024054" />
                              </sin>
                            </div>
                          </mul>
                        </sub>
                      </cos>
                    </mul>
                    <mul>
                      <pi />
                      <add>
                        <time />
                        <lrf />
                      </add>
                    </mul>
                  </add>
                </sin>
                <mul>
                  <const value="1.6165299708521894" />
                  <const value="1.2815523946700818" />
                </mul>
              </sub>
              <const value="1.2815523946700818" />
            </mul>
          </sub>
          <add>
            <div>
              <sin>
                <add>
                  <lrf />
                  <pi />
                </add>
              </sin>
              <sin>
                <sin>
                  <segment_id />
                </sin>
              </sin>
            </div>
            <mul>
              <cos>
                <add>
                  <time />
                  <segment_id />
                </add>
              </cos>
              <add>
                <time />
                <const value="1.5486899517262707" />
              </add>
            </mul>
          </add>
        </mul>
      </horizontal>
      <vertical>
        <adf />
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="3" fitness="106.44467627845634" generation="21" index="5" scene="corridor" terrain="rough" map_seed="4355587995889118541" trial_seeds="1074064333446591746">
    <genome version="2">
      <lrf orientation="106" range="12" threshold="5" />
      <horizontal>
        <mul>
          <sub>
            <sin>
              <const value="0.36572884345645296" />
            </sin>
            <mul>
              <sub>
                <sin>
                  <add>
                    <mul>
                      <cos>
                        <const value="0.6923970327045066" />
                      </cos>
                      <cos>
                        <sub>
                          <div>
                            <const value="0.8613275772584974" />
                            <time />
                          </div>
                          <mul>
                            <pi />
                            <div>
                              <cos>
                                <add>
                                  <time />
                                  <segment_id />
                                </add>
                              </cos>
                              <sin>
                                <const value="0.307300223024054" />
                              </sin>
                            </div>
                          </mul>
                        </sub>
                      </cos>
                    </mul>
                    <mul>
                      <pi />
                      <add>
                        <time />
                        <lrf />
                      </add>
                    </mul>
                  </add>
                </sin>
                <mul>
                  <const value="1.6165299708521894" />
                  <const value="1.2815523946700818" />
                </mul>
              </sub>
              <const value="1.2815523946700818" />
            </mul>
          </sub>
          <add>
            <div>
              <sin>
                <add>
                  <lrf />
                  <pi />
                </add>
              </sin>
              <sin>
                <sin>
                  <segment_id />
                </sin>
              </sin>
            </div>
            <mul>
              <cos>
                <add>
                  <time />
                  <segment_id />
                </add>
              </cos>
              <add>
                <time />
                <const value="1.5486899517262707" />
              </add>
            </mul>
          </add>
        </mul>
      </horizontal>
      <vertical>
        <adf />
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="4" fitness="103.36278242045304" generation="8" index="71" scene="corridor" terrain="smooth" map_seed="1" trial_seeds="4690449592219768247">
    <genome version="2">
      <lrf orientation="13" range="11" threshold="230" />
      <horizontal>
        <cos>
          <add>
            <time />
            <segment_id />
          </add>
        </cos>
      </horizontal>
      <vertical>
        <adf />
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="5" fitness="94.40018499844666" generation="17" index="1" scene="corridor" terrain="rough" map_seed="8507291422156851119" trial_seeds="15971828190827063423">
    <genome version="2">
      <lrf orientation="106" range="210" threshold="100" />
      <horizontal>
        <mul>
          <sub>
            <sin>
              <const value="0.36572884345645296" />
            </sin>
            <sin>
              <pi />
            </sin>
          </sub>
          <add>
            <const value="0.8930426356723353" />
            <mul>
              <cos>
                <add>
                  <time />
                  <segment_id />
                </add>
              </cos>
              <add>
                <time />
                <const value="1.5486899517262707" />
              </add>
            </mul>
          </add>
        </mul>
      </horizontal>
      <vertical>
        <sub>
          <adf />
          <pi />
        </sub>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="6" fitness="93.07739822770012" generation="28" index="187" scene="corridor" terrain="rough" map_seed="1033817085228711350" trial_seeds="15270749484912750254">
    <genome version="2">
      <lrf orientation="106" range="210" threshold="5" />
      <horizontal>
        <mul>
          <sub>
            <sin>
              <const value="0.36572884345645296" />
            </sin>
            <mul>
              <sub>
                <sin>
                  <add>
                    <mul>
                      <cos>
                        <const value="0.6923970327045066" />
                      </cos>
                      <cos>
                        <sub>
                          <add>
                            <time />
                            <segment_id />
                          </add>
                          <mul>
                            <pi />
                            <sin>
                              <add>
                                <lrf />
                                <pi />
                              </add>
                            </sin>
                          </mul>
                        </sub>
                      </cos>
                    </mul>
                    <mul>
                      <pi />
                      <sin>
                        <const value="0.307300223024054" />
                      </sin>
                    </mul>
                  </add>
                </sin>
                <mul>
                  <const value="1.6165299708521894" />
                  <const value="1.2815523946700818" />
                </mul>
              </sub>
              <const value="1.2815523946700818" />
            </mul>
          </sub>
          <add>
            <div>
              <sin>
                <add>
                  <lrf />
                  <pi />
                </add>
              </sin>
              <sin>
                <sin>
                  <segment_id />
                </sin>
              </sin>
            </div>
            <mul>
              <cos>
                <add>
                  <time />
                  <segment_id />
                </add>
              </cos>
              <add>
                <time />
                <const value="1.5486899517262707" />
              </add>
            </mul>
          </add>
        </mul>
      </horizontal>
      <vertical>
        <sub>
          <adf />
          <cos>
            <adf />
          </cos>
        </sub>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="7" fitness="89.8766711132914" generation="28" index="49" scene="corridor" terrain="rough" map_seed="1033817085228711350" trial_seeds="15270749484912750254">
    <genome version="2">
      <lrf orientation="106" range="210" threshold="132" />
      <horizontal>
        <mul>
          <sub>
            <sin>
              <const value="0.36572884345645296" />
            </sin>
            <mul>
              <sub>
                <sin>
                  <add>
                    <mul>
                      <cos>
                        <const value="0.6923970327045066" />
                      </cos>
                      <sin>
                        <add>
                          <lrf />
                          <pi />
                        </add>
                      </sin>
                    </mul>
                    <mul>
                      <pi />
                      <sin>
                        <const value="0.307300223024054" />
                      </sin>
                    </mul>
                  </add>
                </sin>
                <mul>
                  <const value="1.6165299708521894" />
                  <const value="1.2815523946700818" />
                </mul>
              </sub>
              <const value="1.2815523946700818" />
            </mul>
          </sub>
          <add>
            <div>
              <sin>
                <add>
                  <lrf />
                  <pi />
                </add>
              </sin>
              <sin>
                <sin>
                  <segment_id />
                </sin>
              </sin>
            </div>
            <mul>
              <cos>
                <add>
                  <time />
                  <segment_id />
                </add>
              </cos>
              <add>
                <time />
                <const value="1.5486899517262707" />
              </add>
            </mul>
          </add>
        </mul>
      </horizontal>
      <vertical>
        <adf />
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="8" fitness="88.34585889893036" generation="20" index="143" scene="corridor" terrain="rough" map_seed="5708151336459397913" trial_seeds="4440535925795177497">
    <genome version="2">
      <lrf orientation="53" range="53" threshold="66" />
      <horizontal>
        <sin>
          <sub>
            <sub>
              <add>
                <time />
                <segment_id />
              </add>
              <sin>
                <pi />
              </sin>
            </sub>
            <mul>
              <cos>
                <pi />
              </cos>
              <sub>
                <pi />
                <const value="0.13175613897334593" />
              </sub>
            </mul>
          </sub>
        </sin>
      </horizontal>
      <vertical>
        <add>
          <div>
            <cos>
              <adf />
            </cos>
            <time />
          </div>
          <adf />
        </add>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="9" fitness="87.70193359200591" generation="22" index="133" scene="corridor" terrain="rough" map_seed="793009335963582806" trial_seeds="11663524693298869467">
    <genome version="2">
      <lrf orientation="225" range="12" threshold="5" />
      <horizontal>
        <cos>
          <sub>
            <sub>
              <add>
                <time />
                <segment_id />
              </add>
              <sin>
                <pi />
              </sin>
            </sub>
            <sin>
              <const value="0.307300223024054" />
            </sin>
          </sub>
        </cos>
      </horizontal>
      <vertical>
        <adf />
      </vertical>
    </genome>
  </entry>
</hall_of_fame>
