<?xml version="1.0" encoding="UTF-8"?>
<hall_of_fame version="1" size="10" aggregate="mean">
  <entry stage="2" rank="0" fitness="81.41016526712525" generation="0" index="99" scene="corridor" terrain="smooth" map_seed="1" trial_seeds="17673263215875031412">
    <genome version="2">
      <lrf orientation="133" range="51" threshold="99" />
      <horizontal>
        <add>
          <div>
            <sin>
              <time />
            </sin>
            <sub>
              <sin>
                <sin>
                  <segment_id />
                </sin>
              </sin>
              <div>
                <sin>
                  <segment_id />
                </sin>
                <cos>
                  <const value="1.598750241797609" />
                </cos>
              </div>
            </sub>
          </div>
          <mul>
            <lrf />
            <sub>
              <mul>
                <time />
                <segment_id />
              </mul>
              <mul>
                <cos>
                  <pi />
                </cos>
                <add>
                  <cos>
                    <cos>
                      <time />
                    </cos>
                  </cos>
                  <sub>
                    <cos>
                      <const value="1.1988055674819607" />
                    </cos>
                    <sin>
                      <segment_id />
                    </sin>
                  </sub>
                </add>
              </mul>
            </sub>
          </mul>
        </add>
      </horizontal>
      <vertical>
        <add>
          <cos>
            <sub>
              <add>
                <add>
                  <time />
                  <segment_id />
                </add>
                <cos>
                  <const value="0.9026762387436846" />
                </cos>
              </add>
              <cos>
                <cos>
                  <sub>
                    <add>
                      <add>
                        <time />
                        <segment_id />
                      </add>
                      <cos>
                        <const value="0.9026762387436846" />
                      </cos>
                    </add>
                    <cos>
                      <cos>
                        <sub>
                          <add>
                            <add>
                              <time />
                              <time />
                            </add>
                            <cos>
                              <const value="0.9026762387436846" />
                            </cos>
                          </add>
                          <cos>
                            <sin>
                              <pi />
                            </sin>
                          </cos>
                        </sub>
                      </cos>
                    </cos>
                  </sub>
                </cos>
              </cos>
            </sub>
          </cos>
          <mul>
            <lrf />
            <sub>
              <const value="1.843302686536018" />
              <sin>
                <div>
                  <mul>
                    <div>
                      <lrf />
                      <adf />
                    </div>
                    <sin>
                      <lrf />
                    </sin>
                  </mul>
                  <sin>
                    <sin>
                      <div>
                        <sub>
                          <mul>
                            <adf />
                            <const value="0.931521631636195" />
                          </mul>
                          <sin>
                            <lrf />
                          </sin>
                        </sub>
                        <sin>
                          <sin>
                            <add>
                              <div>
                                <div>
                                  <const value="1.5725245165180513" />
                                  <adf />
                                </div>
                                <sin>
                                  <segment_id />
                                </sin>
                              </div>
                              <sin>
                                <cos>
                                  <time />
                                </cos>
                              </sin>
                            </add>
                          </sin>
                        </sin>
                      </div>
                    </sin>
                  </sin>
                </div>
              </sin>
            </sub>
          </mul>
        </add>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="1" fitness="79.79477915520718" generation="0" index="51" scene="corridor" terrain="smooth" map_seed="1" trial_seeds="17673263215875031412">
    <genome version="2">
      <lrf orientation="181" range="76" threshold="84" />
      <horizontal>
        <add>
          <div>
            <sin>
              <time />
            </sin>
            <sub>
              <sin>
                <sin>
                  <segment_id />
                </sin>
              </sin>
              <div>
                <sin>
                  <segment_id />
                </sin>
                <cos>
                  <const value="1.598750241797609" />
                </cos>
              </div>
            </sub>
          </div>
          <mul>
            <lrf />
            <mul>
              <const value="1.245715248660702" />
              <add>
                <cos>
                  <lrf />
                </cos>
                <mul>
                  <cos>
                    <cos>
                      <time />
                    </cos>
                  </cos>
                  <add>
                    <cos>
                      <lrf />
                    </cos>
                    <sin>
                      <lrf />
                    </sin>
                  </add>
                </mul>
              </add>
            </mul>
          </mul>
        </add>
      </horizontal>
      <vertical>
        <sub>
          <cos>
            <sub>
              <add>
                <add>
                  <time />
                  <segment_id />
                </add>
                <cos>
                  <const value="0.9026762387436846" />
                </cos>
              </add>
              <cos>
                <cos>
                  <sub>
                    <add>
                      <add>
                        <time />
                        <segment_id />
                      </add>
                      <cos>
                        <const value="0.9026762387436846" />
                      </cos>
                    </add>
                    <cos>
                      <cos>
                        <sub>
                          <add>
                            <add>
                              <time />
                              <time />
                            </add>
                            <cos>
                              <const value="0.9026762387436846" />
                            </cos>
                          </add>
                          <cos>
                            <sin>
                              <pi />
                            </sin>
                          </cos>
                        </sub>
                      </cos>
                    </cos>
                  </sub>
                </cos>
              </cos>
            </sub>
          </cos>
          <mul>
            <lrf />
            <add>
              <sub>
                <adf />
                <adf />
              </sub>
              <sin>
                <div>
                  <mul>
                    <sub>
                      <pi />
                      <const value="1.7629597549939633" />
                    </sub>
                    <sin>
                      <segment_id />
                    </sin>
                  </mul>
                  <sin>
                    <sin>
                      <add>
                        <div>
                          <div>
                            <lrf />
                            <adf />
                          </div>
                          <sin>
                            <segment_id />
                          </sin>
                        </div>
                        <sin>
                          <sin>
                            <div>
                              <sub>
                                <mul>
                                  <lrf />
                                  <adf />
                                </mul>
                                <sin>
                                  <time />
                                </sin>
                              </sub>
                              <sin>
                                <cos>
                                  <lrf />
                                </cos>
                              </sin>
                            </div>
                          </sin>
                        </sin>
                      </add>
                    </sin>
                  </sin>
                </div>
              </sin>
            </add>
          </mul>
        </sub>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="2" fitness="78.65058825376028" generation="0" index="28" scene="corridor" terrain="smooth" map_seed="1" trial_seeds="17673263215875031412">
    <genome version="2">
      <lrf orientation="217" range="34" threshold="56" />
      <horizontal>
        <sub>
          <div>
            <sin>
              <time />
            </sin>
            <sub>
              <sin>
                <sin>
                  <segment_id />
                </sin>
              </sin>
              <div>
                <sin>
                  <segment_id />
                </sin>
                <cos>
                  <const value="1.598750241797609" />
                </cos>
              </div>
            </sub>
          </div>
          <mul>
            <lrf />
            <div>
              <sub>
                <time />
                <lrf />
              </sub>
              <add>
                <cos>
                  <pi />
                </cos>
                <add>
                  <cos>
                    <cos>
                      <const value="1.5237695664370023" />
                    </cos>
                  </cos>
                  <sub>
                    <cos>
                      <lrf />
                    </cos>
                    <sin>
                      <segment_id />
                    </sin>
                  </sub>
                </add>
              </add>
            </div>
          </mul>
        </sub>
      </horizontal>
      <vertical>
        <add>
          <cos>
            <sub>
              <add>
                <add>
                  <time />
                  <segment_id />
                </add>
                <cos>
                  <const value="0.9026762387436846" />
                </cos>
              </add>
              <cos>
                <cos>
                  <sub>
                    <add>
                      <add>
                        <time />
                        <segment_id />
                      </add>
                      <cos>
                        <const value="0.9026762387436846" />
                      </cos>
                    </add>
                    <cos>
                      <cos>
                        <sub>
                          <add>
                            <add>
                              <time />
                              <time />
                            </add>
                            <cos>
                              <const value="0.9026762387436846" />
                            </cos>
                          </add>
                          <cos>
                            <sub>
                              <segment_id />
                              <time />
                            </sub>
                          </cos>
                        </sub>
                      </cos>
                    </cos>
                  </sub>
                </cos>
              </cos>
            </sub>
          </cos>
          <mul>
            <lrf />
            <mul>
              <sin>
                <lrf />
              </sin>
              <sin>
                <mul>
                  <sub>
                    <sub>
                      <lrf />
                      <adf />
                    </sub>
                    <sin>
                      <time />
                    </sin>
                  </sub>
                  <sin>
                    <sin>
                      <mul>
                        <mul>
                          <mul>
                            <pi />
                            <time />
                          </mul>
                          <sin>
                            <pi />
                          </sin>
                        </mul>
                        <sin>
                          <sin>
                            <mul>
                              <mul>
                                <mul>
                                  <pi />
                                  <lrf />
                                </mul>
                                <sin>
                                  <time />
                                </sin>
                              </mul>
                              <sin>
                                <div>
                                  <const value="1.0088126096665537" />
                                  <adf />
                                </div>
                              </sin>
                            </mul>
                          </sin>
                        </sin>
                      </mul>
                    </sin>
                  </sin>
                </mul>
              </sin>
            </mul>
          </mul>
        </add>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="3" fitness="63.076391419201265" generation="0" index="112" scene="corridor" terrain="smooth" map_seed="1" trial_seeds="17673263215875031412">
    <genome version="2">
      <lrf orientation="189" range="146" threshold="138" />
      <horizontal>
        <sub>
          <div>
            <sin>
              <time />
            </sin>
            <sub>
              <sin>
                <sin>
                  <segment_id />
                </sin>
              </sin>
              <div>
                <sin>
                  <segment_id />
                </sin>
                <cos>
                  <const value="1.598750241797609" />
                </cos>
              </div>
            </sub>
          </div>
          <mul>
            <lrf />
            <div>
              <mul>
                <time />
                <const value="0.058094782233548026" />
              </mul>
              <add>
                <cos>
                  <pi />
                </cos>
                <mul>
                  <cos>
                    <cos>
                      <lrf />
                    </cos>
                  </cos>
                  <sub>
                    <cos>
                      <pi />
                    </cos>
                    <sin>
                      <lrf />
                    </sin>
                  </sub>
                </mul>
              </add>
            </div>
          </mul>
        </sub>
      </horizontal>
      <vertical>
        <sub>
          <cos>
            <sub>
              <add>
                <add>
                  <time />
                  <segment_id />
                </add>
                <cos>
                  <const value="0.9026762387436846" />
                </cos>
              </add>
              <cos>
                <cos>
                  <sub>
                    <add>
                      <add>
                        <time />
                        <segment_id />
                      </add>
                      <cos>
                        <const value="0.9026762387436846" />
                      </cos>
                    </add>
                    <cos>
                      <cos>
                        <sub>
                          <add>
                            <add>
                              <time />
                              <time />
                            </add>
                            <cos>
                              <const value="0.9026762387436846" />
                            </cos>
                          </add>
                          <cos>
                            <sub>
                              <segment_id />
                              <time />
                            </sub>
                          </cos>
                        </sub>
                      </cos>
                    </cos>
                  </sub>
                </cos>
              </cos>
            </sub>
          </cos>
          <mul>
            <lrf />
            <mul>
              <div>
                <time />
                <lrf />
              </div>
              <sin>
                <mul>
                  <div>
                    <sub>
                      <const value="1.7879928865052994" />
                      <lrf />
                    </sub>
                    <sin>
                      <pi />
                    </sin>
                  </div>
                  <sin>
                    <sin>
                      <mul>
                        <div>
                          <mul>
                            <lrf />
                            <lrf />
                          </mul>
                          <sin>
                            <lrf />
                          </sin>
                        </div>
                        <sin>
                          <sin>
                            <div>
                              <div>
                                <mul>
                                  <adf />
                                  <adf />
                                </mul>
                                <sin>
                                  <adf />
                                </sin>
                              </div>
                              <sin>
                                <mul>
                                  <const value="1.8709923500123562" />
                                  <adf />
                                </mul>
                              </sin>
                            </div>
                          </sin>
                        </sin>
                      </mul>
                    </sin>
                  </sin>
                </mul>
              </sin>
            </mul>
          </mul>
        </sub>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="4" fitness="59.523583471602784" generation="0" index="44" scene="corridor" terrain="smooth" map_seed="1" trial_seeds="17673263215875031412">
    <genome version="2">
      <lrf orientation="55" range="12" threshold="27" />
      <horizontal>
        <add>
          <div>
            <sin>
              <time />
            </sin>
            <sub>
              <sin>
                <sin>
                  <segment_id />
                </sin>
              </sin>
              <div>
                <sin>
                  <segment_id />
                </sin>
                <cos>
                  <const value="1.598750241797609" />
                </cos>
              </div>
            </sub>
          </div>
          <mul>
            <lrf />
            <add>
              <sin>
                <lrf />
              </sin>
              <mul>
                <cos>
                  <const value="0.6845059482635276" />
                </cos>
                <add>
                  <cos>
                    <cos>
                      <time />
                    </cos>
                  </cos>
                  <add>
                    <cos>
                      <pi />
                    </cos>
                    <sin>
                      <pi />
                    </sin>
                  </add>
                </add>
              </mul>
            </add>
          </mul>
        </add>
      </horizontal>
      <vertical>
        <sub>
          <cos>
            <sub>
              <add>
                <add>
                  <time />
                  <segment_id />
                </add>
                <cos>
                  <const value="0.9026762387436846" />
                </cos>
              </add>
              <cos>
                <cos>
                  <sub>
                    <add>
                      <add>
                        <time />
                        <segment_id />
                      </add>
                      <cos>
                        <const value="0.9026762387436846" />
                      </cos>
                    </add>
                    <cos>
                      <cos>
                        <sub>
                          <add>
                            <add>
                              <time />
                              <time />
                            </add>
                            <cos>
                              <const value="0.9026762387436846" />
                            </cos>
                          </add>
                          <cos>
                            <sin>
                              <add>
                                <time />
                                <segment_id />
                              </add>
                            </sin>
                          </cos>
                        </sub>
                      </cos>
                    </cos>
                  </sub>
                </cos>
              </cos>
            </sub>
          </cos>
          <mul>
            <lrf />
            <div>
              <sin>
                <lrf />
              </sin>
              <sin>
                <add>
                  <sub>
                    <sub>
                      <adf />
                      <pi />
                    </sub>
                    <sin>
                      <pi />
                    </sin>
                  </sub>
                  <sin>
                    <sin>
                      <mul>
                        <div>
                          <sub>
                            <segment_id />
                            <const value="1.3349064036375147" />
                          </sub>
                          <sin>
                            <pi />
                          </sin>
                        </div>
                        <sin>
                          <sin>
                            <div>
                              <div>
                                <div>
                                  <adf />
                                  <lrf />
                                </div>
                                <sin>
                                  <lrf />
                                </sin>
                              </div>
                              <sin>
                                <cos>
                                  <sub>
                                    <const value="1.6213728426905145" />
                                    <pi />
                                  </sub>
                                </cos>
                              </sin>
                            </div>
                          </sin>
                        </sin>
                      </mul>
                    </sin>
                  </sin>
                </add>
              </sin>
            </div>
          </mul>
        </sub>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="5" fitness="58.33541726025027" generation="0" index="141" scene="corridor" terrain="smooth" map_seed="1" trial_seeds="17673263215875031412">
    <genome version="2">
      <lrf orientation="78" range="32" threshold="42" />
      <horizontal>
        <add>
          <div>
            <sin>
              <time />
            </sin>
            <sub>
              <sin>
                <sin>
                  <segment_id />
                </sin>
              </sin>
              <div>
                <sin>
                  <segment_id />
                </sin>
                <cos>
                  <const value="1.598750241797609" />
                </cos>
              </div>
            </sub>
          </div>
          <mul>
            <lrf />
            <div>
              <lrf />
              <add>
                <cos>
                  <pi />
                </cos>
                <mul>
                  <cos>
                    <cos>
                      <time />
                    </cos>
                  </cos>
                  <sub>
                    <cos>
                      <const value="0.7065732516330092" />
                    </cos>
                    <sin>
                      <lrf />
                    </sin>
                  </sub>
                </mul>
              </add>
            </div>
          </mul>
        </add>
      </horizontal>
      <vertical>
        <sub>
          <cos>
            <sub>
              <add>
                <add>
                  <time />
                  <segment_id />
                </add>
                <cos>
                  <const value="0.9026762387436846" />
                </cos>
              </add>
              <cos>
                <cos>
                  <sub>
                    <add>
                      <add>
                        <time />
                        <segment_id />
                      </add>
                      <cos>
                        <const value="0.9026762387436846" />
                      </cos>
                    </add>
                    <cos>
                      <cos>
                        <sub>
                          <add>
                            <add>
                              <time />
                              <time />
                            </add>
                            <cos>
                              <const value="0.9026762387436846" />
                            </cos>
                          </add>
                          <cos>
                            <sin>
                              <pi />
                            </sin>
                          </cos>
                        </sub>
                      </cos>
                    </cos>
                  </sub>
                </cos>
              </cos>
            </sub>
          </cos>
          <mul>
            <lrf />
            <add>
              <sin>
                <segment_id />
              </sin>
              <sin>
                <mul>
                  <sub>
                    <div>
                      <const value="1.5773086990198288" />
                      <const value="1.5874014272728802" />
                    </div>
                    <sin>
                      <lrf />
                    </sin>
                  </sub>
                  <sin>
                    <sin>
                      <mul>
                        <sub>
                          <sub>
                            <adf />
                            <lrf />
                          </sub>
                          <sin>
                            <segment_id />
                          </sin>
                        </sub>
                        <sin>
                          <sin>
                            <add>
                              <mul>
                                <mul>
                                  <pi />
                                  <adf />
                                </mul>
                                <sin>
                                  <time />
                                </sin>
                              </mul>
                              <sin>
                                <cos>
                                  <time />
                                </cos>
                              </sin>
                            </add>
                          </sin>
                        </sin>
                      </mul>
                    </sin>
                  </sin>
                </mul>
              </sin>
            </add>
          </mul>
        </sub>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="6" fitness="54.50055746810958" generation="0" index="24" scene="corridor" terrain="smooth" map_seed="1" trial_seeds="17673263215875031412">
    <genome version="2">
      <lrf orientation="149" range="36" threshold="4" />
      <horizontal>
        <add>
          <div>
            <sin>
              <time />
            </sin>
            <sub>
              <sin>
                <div>
                  <sin>
                    <const value="0.6571425456583861" />
                  </sin>
                  <cos>
                    <const value="1.598750241797609" />
                  </cos>
                </div>
              </sin>
              <div>
                <sin>
                  <segment_id />
                </sin>
                <cos>
                  <const value="1.598750241797609" />
                </cos>
              </div>
            </sub>
          </div>
          <mul>
            <lrf />
            <div>
              <sin>
                <time />
              </sin>
              <sub>
                <cos>
                  <const value="0.11395058752928122" />
                </cos>
                <add>
                  <cos>
                    <mul>
                      <cos>
                        <time />
                      </cos>
                      <sin>
                        <pi />
                      </sin>
                    </mul>
                  </cos>
                  <sub>
                    <cos>
                      <const value="0.7111046453602996" />
                    </cos>
                    <sin>
                      <time />
                    </sin>
                  </sub>
                </add>
              </sub>
            </div>
          </mul>
        </add>
      </horizontal>
      <vertical>
        <add>
          <cos>
            <sub>
              <add>
                <add>
                  <time />
                  <segment_id />
                </add>
                <cos>
                  <const value="0.9026762387436846" />
                </cos>
              </add>
              <cos>
                <cos>
                  <sub>
                    <add>
                      <add>
                        <time />
                        <segment_id />
                      </add>
                      <cos>
                        <const value="0.9026762387436846" />
                      </cos>
                    </add>
                    <cos>
                      <cos>
                        <sub>
                          <add>
                            <add>
                              <time />
                              <time />
                            </add>
                            <cos>
                              <const value="0.9026762387436846" />
                            </cos>
                          </add>
                          <cos>
                            <sin>
                              <pi />
                            </sin>
                          </cos>
                        </sub>
                      </cos>
                    </cos>
                  </sub>
                </cos>
              </cos>
            </sub>
          </cos>
          <mul>
            <lrf />
            <add>
              <lrf />
              <sin>
                <div>
                  <mul>
                    <div>
                      <adf />
                      <time />
                    </div>
                    <sin>
                      <time />
                    </sin>
                  </mul>
                  <sin>
                    <sin>
                      <mul>
                        <sub>
                          <sub>
                            <const value="1.4336500331321003" />
                            <pi />
                          </sub>
                          <sin>
                            <lrf />
                          </sin>
                        </sub>
                        <sin>
                          <sin>
                            <add>
                              <mul>
                                <sub>
                                  <segment_id />
                                  <lrf />
                                </sub>
                                <sin>
                                  <segment_id />
                                </sin>
                              </mul>
                              <sin>
                                <cos>
                                  <adf />
                                </cos>
                              </sin>
                            </add>
                          </sin>
                        </sin>
                      </mul>
                    </sin>
                  </sin>
                </div>
              </sin>
            </add>
          </mul>
        </add>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="7" fitness="54.39561862266409" generation="0" index="133" scene="corridor" terrain="smooth" map_seed="1" trial_seeds="17673263215875031412">
    <genome version="2">
      <lrf orientation="127" range="77" threshold="136" />
      <horizontal>
        <add>
          <div>
            <sin>
              <time />
            </sin>
            <sub>
              <sin>
                <sin>
                  <segment_id />
                </sin>
              </sin>
              <div>
                <sin>
                  <segment_id />
                </sin>
                <cos>
                  <const value="1.598750241797609" />
                </cos>
              </div>
            </sub>
          </div>
          <mul>
            <lrf />
            <mul>
              <const value="1.6816120864609545" />
              <sub>
                <cos>
                  <const value="1.8447043580216704" />
                </cos>
                <mul>
                  <cos>
                    <cos>
                      <pi />
                    </cos>
                  </cos>
                  <mul>
                    <cos>
                      <pi />
                    </cos>
                    <sin>
                      <segment_id />
                    </sin>
                  </mul>
                </mul>
              </sub>
            </mul>
          </mul>
        </add>
      </horizontal>
      <vertical>
        <add>
          <cos>
            <sub>
              <add>
                <add>
                  <time />
                  <segment_id />
                </add>
                <cos>
                  <const value="0.9026762387436846" />
                </cos>
              </add>
              <cos>
                <sin>
                  <sub>
                    <mul>
                      <mul>
                        <sin>
                          <segment_id />
                        </sin>
                        <mul>
                          <sin>
                            <pi />
                          </sin>
                          <const value="1.7431371285049166" />
                        </mul>
                      </mul>
                      <mul>
                        <segment_id />
                        <const value="1.7431371285049166" />
                      </mul>
                    </mul>
                    <sub>
                      <mul>
                        <time />
                        <sin>
                          <sin>
                            <segment_id />
                          </sin>
                        </sin>
                      </mul>
                      <div>
                        <adf />
                        <const value="0.5318463826503388" />
                      </div>
                    </sub>
                  </sub>
                </sin>
              </cos>
            </sub>
          </cos>
          <mul>
            <lrf />
            <div>
              <time />
              <sin>
                <div>
                  <mul>
                    <mul>
                      <pi />
                      <time />
                    </mul>
                    <sin>
                      <lrf />
                    </sin>
                  </mul>
                  <sin>
                    <cos>
                      <mul>
                        <sub>
                          <div>
                            <cos>
                              <lrf />
                            </cos>
                            <div>
                              <cos>
                                <const value="0.9160571995663336" />
                              </cos>
                              <adf />
                            </div>
                          </div>
                          <add>
                            <adf />
                            <time />
                          </add>
                        </sub>
                        <div>
                          <sub>
                            <lrf />
                            <cos>
                              <cos>
                                <lrf />
                              </cos>
                            </cos>
                          </sub>
                          <add>
                            <segment_id />
                            <time />
                          </add>
                        </div>
                      </mul>
                    </cos>
                  </sin>
                </div>
              </sin>
            </div>
          </mul>
        </add>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="8" fitness="53.501113762155065" generation="0" index="171" scene="corridor" terrain="smooth" map_seed="1" trial_seeds="17673263215875031412">
    <genome version="2">
      <lrf orientation="88" range="89" threshold="186" />
      <horizontal>
        <add>
          <div>
            <sin>
              <time />
            </sin>
            <sub>
              <sin>
                <sin>
                  <segment_id />
                </sin>
              </sin>
              <div>
                <sin>
                  <segment_id />
                </sin>
                <cos>
                  <const value="1.598750241797609" />
                </cos>
              </div>
            </sub>
          </div>
          <mul>
            <lrf />
            <mul>
              <pi />
              <sub>
                <cos>
                  <lrf />
                </cos>
                <mul>
                  <cos>
                    <cos>
                      <time />
                    </cos>
                  </cos>
                  <sub>
                    <cos>
                      <lrf />
                    </cos>
                    <sin>
                      <segment_id />
                    </sin>
                  </sub>
                </mul>
              </sub>
            </mul>
          </mul>
        </add>
      </horizontal>
      <vertical>
        <sub>
          <cos>
            <sub>
              <add>
                <add>
                  <time />
                  <segment_id />
                </add>
                <cos>
                  <const value="0.9026762387436846" />
                </cos>
              </add>
              <cos>
                <cos>
                  <sub>
                    <add>
                      <add>
                        <time />
                        <segment_id />
                      </add>
                      <cos>
                        <const value="0.9026762387436846" />
                      </cos>
                    </add>
                    <cos>
                      <cos>
                        <sub>
                          <add>
                            <add>
                              <time />
                              <time />
                            </add>
                            <cos>
                              <const value="0.9026762387436846" />
                            </cos>
                          </add>
                          <cos>
                            <sin>
                              <pi />
                            </sin>
                          </cos>
                        </sub>
                      </cos>
                    </cos>
                  </sub>
                </cos>
              </cos>
            </sub>
          </cos>
          <mul>
            <lrf />
            <div>
              <cos>
                <adf />
              </cos>
              <sin>
                <mul>
                  <sub>
                    <sub>
                      <segment_id />
                      <pi />
                    </sub>
                    <sin>
                      <pi />
                    </sin>
                  </sub>
                  <sin>
                    <sin>
                      <add>
                        <div>
                          <mul>
                            <segment_id />
                            <const value="0.572289510441043" />
                          </mul>
                          <sin>
                            <adf />
                          </sin>
                        </div>
                        <sin>
                          <sin>
                            <add>
                              <div>
                                <div>
                                  <adf />
                                  <segment_id />
                                </div>
                                <sin>
                                  <lrf />
                                </sin>
                              </div>
                              <sin>
                                <cos>
                                  <const value="1.2372942694582418" />
                                </cos>
                              </sin>
                            </add>
                          </sin>
                        </sin>
                      </add>
                    </sin>
                  </sin>
                </mul>
              </sin>
            </div>
          </mul>
        </sub>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="9" fitness="52.81748496609053" generation="0" index="145" scene="corridor" terrain="smooth" map_seed="1" trial_seeds="17673263215875031412">
    <genome version="2">
      <lrf orientation="205" range="195" threshold="207" />
      <horizontal>
        <sub>
          <div>
            <sin>
              <time />
            </sin>
            <sub>
              <sin>
                <sin>
                  <segment_id />
                </sin>
              </sin>
              <div>
                <sin>
                  <segment_id />
                </sin>
                <cos>
                  <const value="1.598750241797609" />
                </cos>
              </div>
            </sub>
          </div>
          <mul>
            <lrf />
            <mul>
              <pi />
              <mul>
                <cos>
                  <pi />
                </cos>
                <mul>
                  <cos>
                    <cos>
                      <time />
                    </cos>
                  </cos>
                  <mul>
                    <cos>
                      <lrf />
                    </cos>
                    <sin>
                      <pi />
                    </sin>
                  </mul>
                </mul>
              </mul>
            </mul>
          </mul>
        </sub>
      </horizontal>
      <vertical>
        <sub>
          <cos>
            <sub>
              <add>
                <add>
                  <time />
                  <segment_id />
                </add>
                <cos>
                  <const value="0.9026762387436846" />
                </cos>
              </add>
              <cos>
                <sin>
                  <sub>
                    <mul>
                      <mul>
                        <sin>
                          <segment_id />
                        </sin>
                        <mul>
                          <sin>
                            <pi />
                          </sin>
                          <const value="1.7431371285049166" />
                        </mul>
                      </mul>
                      <mul>
                        <segment_id />
                        <const value="1.7431371285049166" />
                      </mul>
                    </mul>
                    <sub>
                      <mul>
                        <time />
                        <sin>
                          <sin>
                            <segment_id />
                          </sin>
                        </sin>
                      </mul>
                      <div>
                        <adf />
                        <const value="0.5318463826503388" />
                      </div>
                    </sub>
                  </sub>
                </sin>
              </cos>
            </sub>
          </cos>
          <mul>
            <lrf />
            <sub>
              <segment_id />
              <sin>
                <add>
                  <mul>
                    <div>
                      <const value="0.580325373624687" />
                      <const value="1.1388474160847966" />
                    </div>
                    <sin>
                      <pi />
                    </sin>
                  </mul>
                  <sin>
                    <cos>
                      <mul>
                        <div>
                          <sub>
                            <cos>
                              <const value="1.4834908440989765" />
                            </cos>
                            <div>
                              <cos>
                                <lrf />
                              </cos>
                              <lrf />
                            </div>
                          </sub>
                          <add>
                            <pi />
                            <lrf />
                          </add>
                        </div>
                        <mul>
                          <add>
                            <segment_id />
                            <cos>
                              <cos>
                                <pi />
                              </cos>
                            </cos>
                          </add>
                          <sub>
                            <const value="1.18098436386734" />
                            <time />
                          </sub>
                        </mul>
                      </mul>
                    </cos>
                  </sin>
                </add>
              </sin>
            </sub>
          </mul>
        </sub>
      </vertical>
    </genome>
  </entry>
  <entry stage="1" rank="0" fitness="172.9421064494942" generation="15" index="62" scene="plain" terrain="smooth" map_seed="1" trial_seeds="9300310455365396617">
    <genome version="2">
      <lrf orientation="89" range="10" threshold="56" />
      <horizontal>
        <div>
          <sin>
            <time />
          </sin>
          <sub>
            <sin>
              <div>
                <sin>
                  <const value="0.6571425456583861" />
                </sin>
                <cos>
                  <const value="1.598750241797609" />
                </cos>
              </div>
            </sin>
            <div>
              <sin>
                <segment_id />
              </sin>
              <cos>
                <const value="1.598750241797609" />
              </cos>
            </div>
          </sub>
        </div>
      </horizontal>
      <vertical>
        <cos>
          <sub>
            <add>
              <add>
                <time />
                <segment_id />
              </add>
              <cos>
                <const value="0.9026762387436846" />
              </cos>
            </add>
            <cos>
              <cos>
                <sub>
                  <add>
                    <add>
                      <time />
                      <segment_id />
                    </add>
                    <cos>
                      <const value="0.9026762387436846" />
                    </cos>
                  </add>
                  <cos>
                    <cos>
                      <sub>
                        <add>
                          <add>
                            <time />
                            <time />
                          </add>
                          <cos>
                            <const value="0.9026762387436846" />
                          </cos>
                        </add>
                        <cos>
                          <sin>
                            <pi />
                          </sin>
                        </cos>
                      </sub>
                    </cos>
                  </cos>
                </sub>
              </cos>
            </cos>
          </sub>
        </cos>
      </vertical>
    </genome>
  </entry>
  <entry stage="1" rank="1" fitness="150.29698305144606" generation="16" index="69" scene="plain" terrain="smooth" map_seed="1" trial_seeds="9606438148733229476">
    <genome version="2">
      <lrf orientation="89" range="10" threshold="56" />
      <horizontal>
        <div>
          <sin>
            <time />
          </sin>
          <sub>
            <sin>
              <sin>
                <segment_id />
              </sin>
            </sin>
            <div>
              <sin>
                <segment_id />
              </sin>
              <cos>
                <const value="1.598750241797609" />
              </cos>
            </div>
          </sub>
        </div>
      </horizontal>
      <vertical>
        <cos>
          <sub>
            <add>
              <add>
                <time />
                <segment_id />
              </add>
              <cos>
                <const value="0.9026762387436846" />
              </cos>
            </add>
            <cos>
              <sin>
                <sub>
                  <mul>
                    <mul>
                      <sin>
                        <segment_id />
                      </sin>
                      <mul>
                        <sin>
                          <pi />
                        </sin>
                        <const value="1.7431371285049166" />
                      </mul>
                    </mul>
                    <mul>
                      <segment_id />
                      <const value="1.7431371285049166" />
                    </mul>
                  </mul>
                  <sub>
                    <mul>
                      <time />
                      <sin>
                        <sin>
                          <segment_id />
                        </sin>
                      </sin>
                    </mul>
                    <div>
                      <adf />
                      <const value="0.5318463826503388" />
                    </div>
                  </sub>
                </sub>
              </sin>
            </cos>
          </sub>
        </cos>
      </vertical>
    </genome>
  </entry>
  <entry stage="1" rank="2" fitness="149.2604526429105" generation="16" index="2" scene="plain" terrain="smooth" map_seed="1" trial_seeds="9606438148733229476">
    <genome version="2">
      <lrf orientation="89" range="10" threshold="56" />
      <horizontal>
        <div>
          <sin>
            <time />
          </sin>
          <sub>
            <sin>
              <sin>
                <segment_id />
              </sin>
            </sin>
            <div>
              <sin>
                <segment_id />
              </sin>
              <cos>
                <const value="1.598750241797609" />
              </cos>
            </div>
          </sub>
        </div>
      </horizontal>
      <vertical>
        <cos>
          <sub>
            <add>
              <add>
                <time />
                <segment_id />
              </add>
              <cos>
                <const value="0.9026762387436846" />
              </cos>
            </add>
            <cos>
              <cos>
                <sub>
                  <add>
                    <add>
                      <time />
                      <segment_id />
                    </add>
                    <cos>
                      <const value="0.9026762387436846" />
                    </cos>
                  </add>
                  <cos>
                    <cos>
                      <sub>
                        <add>
                          <add>
                            <time />
                            <time />
                          </add>
                          <cos>
                            <const value="0.9026762387436846" />
                          </cos>
                        </add>
                        <cos>
                          <sin>
                            <add>
                              <time />
                              <segment_id />
                            </add>
                          </sin>
                        </cos>
                      </sub>
                    </cos>
                  </cos>
                </sub>
              </cos>
            </cos>
          </sub>
        </cos>
      </vertical>
    </genome>
  </entry>
  <entry stage="1" rank="3" fitness="148.15769982000813" generation="13" index="79" scene="plain" terrain="smooth" map_seed="1" trial_seeds="3759621187859179822">
    <genome version="2">
      <lrf orientation="89" range="10" threshold="56" />
      <horizontal>
        <div>
          <sin>
            <time />
          </sin>
          <sub>
            <sin>
              <sin>
                <segment_id />
              </sin>
            </sin>
            <div>
              <sin>
                <segment_id />
              </sin>
              <cos>
                <const value="1.598750241797609" />
              </cos>
            </div>
          </sub>
        </div>
      </horizontal>
      <vertical>
        <cos>
          <sub>
            <add>
              <add>
                <time />
                <segment_id />
              </add>
              <cos>
                <const value="0.9026762387436846" />
              </cos>
            </add>
            <cos>
              <cos>
                <sub>
                  <add>
                    <add>
                      <time />
                      <segment_id />
                    </add>
                    <cos>
                      <const value="0.9026762387436846" />
                    </cos>
                  </add>
                  <cos>
                    <cos>
                      <sub>
                        <add>
                          <add>
                            <time />
                            <time />
                          </add>
                          <cos>
                            <const value="0.9026762387436846" />
                          </cos>
                        </add>
                        <cos>
                          <sin>
                            <pi />
                          </sin>
                        </cos>
                      </sub>
                    </cos>
                  </cos>
                </sub>
              </cos>
            </cos>
          </sub>
        </cos>
      </vertical>
    </genome>
  </entry>
  <entry stage="1" rank="4" fitness="137.54674917935628" generation="15" index="2" scene="plain" terrain="smooth" map_seed="1" trial_seeds="9300310455365396617">
    <genome version="2">
      <lrf orientation="89" range="10" threshold="56" />
      <horizontal>
        <div>
          <sin>
            <time />
          </sin>
          <sub>
            <sin>
              <sin>
                <segment_id />
              </sin>
            </sin>
            <div>
              <sin>
                <segment_id />
              </sin>
              <cos>
                <const value="1.598750241797609" />
              </cos>
            </div>
          </sub>
        </div>
      </horizontal>
      <vertical>
        <cos>
          <sub>
            <add>
              <add>
                <time />
                <segment_id />
              </add>
              <cos>
                <const value="0.9026762387436846" />
              </cos>
            </add>
            <cos>
              <cos>
                <sub>
                  <add>
                    <add>
                      <time />
                      <segment_id />
                    </add>
                    <cos>
                      <const value="0.9026762387436846" />
                    </cos>
                  </add>
                  <cos>
                    <cos>
                      <sub>
                        <add>
                          <add>
                            <time />
                            <time />
                          </add>
                          <cos>
                            <const value="0.9026762387436846" />
                          </cos>
                        </add>
                        <mul>
                          <cos>
                            <const value="0.9026762387436846" />
                          </cos>
                          <cos>
                            <pi />
                          </cos>
                        </mul>
                      </sub>
                    </cos>
                  </cos>
                </sub>
              </cos>
            </cos>
          </sub>
        </cos>
      </vertical>
    </genome>
  </entry>
  <entry stage="1" rank="5" fitness="136.94159200319555" generation="14" index="89" scene="plain" terrain="smooth" map_seed="1" trial_seeds="15082275293672900744">
    <genome version="2">
      <lrf orientation="89" range="10" threshold="56" />
      <horizontal>
        <div>
          <sin>
            <time />
          </sin>
          <sub>
            <sin>
              <sin>
                <segment_id />
              </sin>
            </sin>
            <div>
              <sin>
                <segment_id />
              </sin>
              <cos>
                <const value="1.598750241797609" />
              </cos>
            </div>
          </sub>
        </div>
      </horizontal>
      <vertical>
        <cos>
          <sub>
            <add>
              <add>
                <time />
                <segment_id />
              </add>
              <cos>
                <const value="0.9026762387436846" />
              </cos>
            </add>
            <cos>
              <cos>
                <sub>
                  <add>
                    <add>
                      <time />
                      <segment_id />
                    </add>
                    <cos>
                      <const value="0.9026762387436846" />
                    </cos>
                  </add>
                  <cos>
                    <cos>
                      <sub>
                        <add>
                          <add>
                            <time />
                            <time />
                          </add>
                          <cos>
                            <const value="0.9026762387436846" />
                          </cos>
                        </add>
                        <cos>
                          <sub>
                            <segment_id />
                            <time />
                          </sub>
                        </cos>
                      </sub>
                    </cos>
                  </cos>
                </sub>
              </cos>
            </cos>
          </sub>
        </cos>
      </vertical>
    </genome>
  </entry>
  <entry stage="1" rank="6" fitness="135.47046952889215" generation="16" index="133" scene="plain" terrain="smooth" map_seed="1" trial_seeds="9606438148733229476">
    <genome version="2">
      <lrf orientation="89" range="10" threshold="56" />
      <horizontal>
        <div>
          <sin>
            <time />
          </sin>
          <sub>
            <sin>
              <sin>
                <segment_id />
              </sin>
            </sin>
            <div>
              <sin>
                <segment_id />
              </sin>
              <cos>
                <const value="1.598750241797609" />
              </cos>
            </div>
          </sub>
        </div>
      </horizontal>
      <vertical>
        <cos>
          <sub>
            <add>
              <add>
                <time />
                <segment_id />
              </add>
              <cos>
                <const value="0.9026762387436846" />
              </cos>
            </add>
            <cos>
              <cos>
                <sub>
                  <add>
                    <add>
                      <time />
                      <segment_id />
                    </add>
                    <cos>
                      <const value="0.9026762387436846" />
                    </cos>
                  </add>
                  <sin>
                    <add>
                      <segment_id />
                      <adf />
                    </add>
                  </sin>
                </sub>
              </cos>
            </cos>
          </sub>
        </cos>
      </vertical>
    </genome>
  </entry>
  <entry stage="1" rank="7" fitness="130.54914481580354" generation="16" index="151" scene="plain" terrain="smooth" map_seed="1" trial_seeds="9606438148733229476">
    <genome version="2">
      <lrf orientation="89" range="10" threshold="56" />
      <horizontal>
        <div>
          <sin>
            <time />
          </sin>
          <sub>
            <sin>
              <sin>
                <segment_id />
              </sin>
            </sin>
            <div>
              <sin>
                <segment_id />
              </sin>
              <cos>
                <const value="1.598750241797609" />
              </cos>
            </div>
          </sub>
        </div>
      </horizontal>
      <vertical>
        <cos>
          <sub>
            <add>
              <add>
                <time />
                <segment_id />
              </add>
              <cos>
                <const value="0.9026762387436846" />
              </cos>
            </add>
            <cos>
              <cos>
                <sub>
                  <add>
                    <add>
                      <time />
                      <segment_id />
                    </add>
                    <cos>
                      <const value="0.9026762387436846" />
                    </cos>
                  </add>
                  <cos>
                    <cos>
                      <sub>
                        <time />
                        <cos>
                          <sin>
                            <add>
                              <time />
                              <segment_id />
                            </add>
                          </sin>
                        </cos>
                      </sub>
                    </cos>
                  </cos>
                </sub>
              </cos>
            </cos>
          </sub>
        </cos>
      </vertical>
    </genome>
  </entry>
  <entry stage="1" rank="8" fitness="119.96469435867881" generation="16" index="60" scene="plain" terrain="smooth" map_seed="1" trial_seeds="9606438148733229476">
    <genome version="2">
      <lrf orientation="89" range="10" threshold="56" />
      <horizontal>
        <div>
          <sin>
            <time />
          </sin>
          <sub>
            <sin>
              <time />
            </sin>
            <div>
              <sin>
                <segment_id />
              </sin>
              <cos>
                <const value="1.598750241797609" />
              </cos>
            </div>
          </sub>
        </div>
      </horizontal>
      <vertical>
        <cos>
          <sub>
            <add>
              <add>
                <time />
                <segment_id />
              </add>
              <cos>
                <const value="0.9026762387436846" />
              </cos>
            </add>
            <cos>
              <cos>
                <sub>
                  <add>
                    <time />
                    <segment_id />
                  </add>
                  <cos>
                    <add>
                      <cos>
                        <const value="1.6035572198950543" />
                      </cos>
                      <pi />
                    </add>
                  </cos>
                </sub>
              </cos>
            </cos>
          </sub>
        </cos>
      </vertical>
    </genome>
  </entry>
  <entry stage="1" rank="9" fitness="111.42021918702288" generation="16" index="81" scene="plain" terrain="smooth" map_seed="1" trial_seeds="9606438148733229476">
    <genome version="2">
      <lrf orientation="89" range="10" threshold="56" />
      <horizontal>
        <div>
          <sin>
            <time />
          </sin>
          <sub>
            <sin>
              <sin>
                <segment_id />
              </sin>
            </sin>
            <div>
              <sin>
                <segment_id />
              </sin>
              <cos>
                <const value="1.598750241797609" />
              </cos>
            </div>
          </sub>
        </div>
      </horizontal>
      <vertical>
        <cos>
          <sub>
            <add>
              <add>
                <time />
                <segment_id />
              </add>
              <cos>
                <const value="0.9026762387436846" />
              </cos>
            </add>
            <cos>
              <cos>
                <sub>
                  <add>
                    <add>
                      <time />
                      <segment_id />
                    </add>
                    <cos>
                      <const value="0.9026762387436846" />
                    </cos>
                  </add>
                  <mul>
                    <sin>
                      <pi />
                    </sin>
                    <segment_id />
                  </mul>
                </sub>
              </cos>
            </cos>
          </sub>
        </cos>
      </vertical>
    </genome>
  </entry>
</hall_of_fame>
