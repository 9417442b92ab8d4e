<?xml version="1.0" encoding="UTF-8"?>
<hall_of_fame version="1" size="10" aggregate="mean">
  <entry stage="2" rank="0" fitness="120" generation="0" index="29" scene="corridor" terrain="smooth" map_seed="1" trial_seeds="12683225342669044280">
    <genome version="2">
      <lrf orientation="0" range="111" threshold="136" />
      <horizontal>
        <sub>
          <sub>
            <sub>
              <const value="0.7900914601368167" />
              <mul>
                <time />
                <sin>
                  <add>
                    <segment_id />
                    <time />
                  </add>
                </sin>
              </mul>
            </sub>
            <const value="0.48770518743735414" />
          </sub>
          <mul>
            <lrf />
            <sub>
              <div>
                <pi />
                <pi />
              </div>
              <div>
                <div>
                  <segment_id />
                  <div>
                    <segment_id />
                    <cos>
                      <sub>
                        <time />
                        <lrf />
                      </sub>
                    </cos>
                  </div>
                </div>
                <segment_id />
              </div>
            </sub>
          </mul>
        </sub>
      </horizontal>
      <vertical>
        <sub>
          <mul>
            <sub>
              <cos>
                <adf />
              </cos>
              <pi />
            </sub>
            <adf />
          </mul>
          <mul>
            <lrf />
            <add>
              <segment_id />
              <sub>
                <mul>
                  <sin>
                    <lrf />
                  </sin>
                  <adf />
                </mul>
                <pi />
              </sub>
            </add>
          </mul>
        </sub>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="1" fitness="120" generation="0" index="36" scene="corridor" terrain="smooth" map_seed="1" trial_seeds="12683225342669044280">
    <genome version="2">
      <lrf orientation="158" range="152" threshold="87" />
      <horizontal>
        <add>
          <sub>
            <sub>
              <const value="0.7900914601368167" />
              <mul>
                <time />
                <sin>
                  <add>
                    <segment_id />
                    <time />
                  </add>
                </sin>
              </mul>
            </sub>
            <const value="0.48770518743735414" />
          </sub>
          <mul>
            <lrf />
            <sub>
              <time />
              <div>
                <div>
                  <lrf />
                  <sub>
                    <pi />
                    <cos>
                      <div>
                        <time />
                        <const value="0.8109489923348143" />
                      </div>
                    </cos>
                  </sub>
                </div>
                <segment_id />
              </div>
            </sub>
          </mul>
        </add>
      </horizontal>
      <vertical>
        <sub>
          <sub>
            <pi />
            <add>
              <sub>
                <add>
                  <div>
                    <cos>
                      <add>
                        <sub>
                          <pi />
                          <segment_id />
                        </sub>
                        <time />
                      </add>
                    </cos>
                    <add>
                      <pi />
                      <const value="0.9515327894960022" />
                    </add>
                  </div>
                  <sin>
                    <sub>
                      <sub>
                        <add>
                          <pi />
                          <const value="0.9515327894960022" />
                        </add>
                        <add>
                          <add>
                            <pi />
                            <time />
                          </add>
                          <time />
                        </add>
                      </sub>
                      <add>
                        <pi />
                        <const value="0.9515327894960022" />
                      </add>
                    </sub>
                  </sin>
                </add>
                <sin>
                  <segment_id />
                </sin>
              </sub>
              <adf />
            </add>
          </sub>
          <mul>
            <lrf />
            <add>
              <adf />
              <add>
                <segment_id />
                <mul>
                  <mul>
                    <sub>
                      <add>
                        <sin>
                          <div>
                            <add>
                              <lrf />
                              <const value="1.346443425329364" />
                            </add>
                            <segment_id />
                          </div>
                        </sin>
                        <sub>
                          <time />
                          <segment_id />
                        </sub>
                      </add>
                      <cos>
                        <div>
                          <mul>
                            <mul>
                              <adf />
                              <lrf />
                            </mul>
                            <mul>
                              <div>
                                <adf />
                                <pi />
                              </div>
                              <lrf />
                            </mul>
                          </mul>
                          <mul>
                            <time />
                            <lrf />
                          </mul>
                        </div>
                      </cos>
                    </sub>
                    <cos>
                      <pi />
                    </cos>
                  </mul>
                  <lrf />
                </mul>
              </add>
            </add>
          </mul>
        </sub>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="2" fitness="120" generation="0" index="116" scene="corridor" terrain="smooth" map_seed="1" trial_seeds="12683225342669044280">
    <genome version="2">
      <lrf orientation="59" range="146" threshold="87" />
      <horizontal>
        <add>
          <sub>
            <sub>
              <const value="0.7900914601368167" />
              <mul>
                <time />
                <sin>
                  <add>
                    <segment_id />
                    <time />
                  </add>
                </sin>
              </mul>
            </sub>
            <const value="0.48770518743735414" />
          </sub>
          <mul>
            <lrf />
            <mul>
              <const value="1.3401326966499152" />
              <div>
                <div>
                  <pi />
                  <add>
                    <pi />
                    <cos>
                      <mul>
                        <const value="1.8932503331250736" />
                        <const value="1.0815920960451275" />
                      </mul>
                    </cos>
                  </add>
                </div>
                <segment_id />
              </div>
            </mul>
          </mul>
        </add>
      </horizontal>
      <vertical>
        <sub>
          <sub>
            <pi />
            <add>
              <sub>
                <add>
                  <div>
                    <cos>
                      <add>
                        <sub>
                          <pi />
                          <segment_id />
                        </sub>
                        <time />
                      </add>
                    </cos>
                    <pi />
                  </div>
                  <const value="0.9515327894960022" />
                </add>
                <sin>
                  <segment_id />
                </sin>
              </sub>
              <adf />
            </add>
          </sub>
          <mul>
            <lrf />
            <mul>
              <div>
                <const value="1.280995189456039" />
                <lrf />
              </div>
              <add>
                <const value="0.7960521968137109" />
                <div>
                  <mul>
                    <div>
                      <add>
                        <sin>
                          <mul>
                            <add>
                              <segment_id />
                              <const value="0.36828952803251225" />
                            </add>
                            <lrf />
                          </mul>
                        </sin>
                        <segment_id />
                      </add>
                      <lrf />
                    </div>
                    <cos>
                      <time />
                    </cos>
                  </mul>
                  <const value="1.1289470224301474" />
                </div>
              </add>
            </mul>
          </mul>
        </sub>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="3" fitness="120" generation="0" index="162" scene="corridor" terrain="smooth" map_seed="1" trial_seeds="12683225342669044280">
    <genome version="2">
      <lrf orientation="154" range="206" threshold="219" />
      <horizontal>
        <add>
          <sub>
            <sub>
              <const value="0.7900914601368167" />
              <mul>
                <time />
                <sin>
                  <add>
                    <segment_id />
                    <time />
                  </add>
                </sin>
              </mul>
            </sub>
            <const value="0.48770518743735414" />
          </sub>
          <mul>
            <lrf />
            <sub>
              <div>
                <lrf />
                <lrf />
              </div>
              <div>
                <mul>
                  <pi />
                  <div>
                    <segment_id />
                    <cos>
                      <div>
                        <time />
                        <segment_id />
                      </div>
                    </cos>
                  </div>
                </mul>
                <time />
              </div>
            </sub>
          </mul>
        </add>
      </horizontal>
      <vertical>
        <add>
          <sub>
            <pi />
            <add>
              <sub>
                <add>
                  <div>
                    <cos>
                      <add>
                        <sub>
                          <pi />
                          <segment_id />
                        </sub>
                        <time />
                      </add>
                    </cos>
                    <add>
                      <pi />
                      <const value="0.9515327894960022" />
                    </add>
                  </div>
                  <sin>
                    <sub>
                      <sub>
                        <add>
                          <pi />
                          <const value="0.9515327894960022" />
                        </add>
                        <add>
                          <add>
                            <pi />
                            <time />
                          </add>
                          <time />
                        </add>
                      </sub>
                      <add>
                        <pi />
                        <const value="0.9515327894960022" />
                      </add>
                    </sub>
                  </sin>
                </add>
                <sin>
                  <segment_id />
                </sin>
              </sub>
              <adf />
            </add>
          </sub>
          <mul>
            <lrf />
            <add>
              <sub>
                <lrf />
                <adf />
              </sub>
              <add>
                <adf />
                <div>
                  <mul>
                    <sub>
                      <sub>
                        <sin>
                          <div>
                            <mul>
                              <const value="1.1793385008901183" />
                              <lrf />
                            </mul>
                            <pi />
                          </div>
                        </sin>
                        <mul>
                          <const value="1.0936541517267127" />
                          <pi />
                        </mul>
                      </sub>
                      <cos>
                        <div>
                          <add>
                            <div>
                              <segment_id />
                              <time />
                            </div>
                            <mul>
                              <mul>
                                <time />
                                <segment_id />
                              </mul>
                              <lrf />
                            </mul>
                          </add>
                          <mul>
                            <const value="0.20388151218836437" />
                            <adf />
                          </mul>
                        </div>
                      </cos>
                    </sub>
                    <cos>
                      <lrf />
                    </cos>
                  </mul>
                  <time />
                </div>
              </add>
            </add>
          </mul>
        </add>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="4" fitness="120" generation="0" index="191" scene="corridor" terrain="smooth" map_seed="1" trial_seeds="12683225342669044280">
    <genome version="2">
      <lrf orientation="73" range="190" threshold="181" />
      <horizontal>
        <sub>
          <sub>
            <sub>
              <const value="0.7900914601368167" />
              <mul>
                <time />
                <sin>
                  <add>
                    <segment_id />
                    <time />
                  </add>
                </sin>
              </mul>
            </sub>
            <const value="0.48770518743735414" />
          </sub>
          <mul>
            <lrf />
            <mul>
              <mul>
                <lrf />
                <lrf />
              </mul>
              <add>
                <div>
                  <pi />
                  <div>
                    <const value="1.1231887912095846" />
                    <cos>
                      <sub>
                        <pi />
                        <lrf />
                      </sub>
                    </cos>
                  </div>
                </div>
                <pi />
              </add>
            </mul>
          </mul>
        </sub>
      </horizontal>
      <vertical>
        <sub>
          <mul>
            <sub>
              <cos>
                <adf />
              </cos>
              <pi />
            </sub>
            <adf />
          </mul>
          <mul>
            <lrf />
            <add>
              <pi />
              <add>
                <add>
                  <sin>
                    <segment_id />
                  </sin>
                  <lrf />
                </add>
                <lrf />
              </add>
            </add>
          </mul>
        </sub>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="5" fitness="119.82763357476641" generation="0" index="51" scene="corridor" terrain="smooth" map_seed="1" trial_seeds="12683225342669044280">
    <genome version="2">
      <lrf orientation="166" range="208" threshold="155" />
      <horizontal>
        <sub>
          <sub>
            <sub>
              <const value="0.7900914601368167" />
              <mul>
                <time />
                <sin>
                  <add>
                    <segment_id />
                    <time />
                  </add>
                </sin>
              </mul>
            </sub>
            <const value="0.48770518743735414" />
          </sub>
          <mul>
            <lrf />
            <div>
              <sub>
                <const value="1.3759418431601014" />
                <lrf />
              </sub>
              <mul>
                <mul>
                  <pi />
                  <add>
                    <lrf />
                    <cos>
                      <sub>
                        <pi />
                        <const value="1.2360455907041754" />
                      </sub>
                    </cos>
                  </add>
                </mul>
                <time />
              </mul>
            </div>
          </mul>
        </sub>
      </horizontal>
      <vertical>
        <sub>
          <mul>
            <sub>
              <cos>
                <adf />
              </cos>
              <add>
                <add>
                  <pi />
                  <time />
                </add>
                <time />
              </add>
            </sub>
            <adf />
          </mul>
          <mul>
            <lrf />
            <mul>
              <segment_id />
              <sub>
                <mul>
                  <sin>
                    <time />
                  </sin>
                  <div>
                    <div>
                      <lrf />
                      <segment_id />
                    </div>
                    <segment_id />
                  </div>
                </mul>
                <segment_id />
              </sub>
            </mul>
          </mul>
        </sub>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="6" fitness="117.90221003127299" generation="0" index="110" scene="corridor" terrain="smooth" map_seed="1" trial_seeds="12683225342669044280">
    <genome version="2">
      <lrf orientation="38" range="167" threshold="57" />
      <horizontal>
        <add>
          <sub>
            <sub>
              <const value="0.7900914601368167" />
              <mul>
                <time />
                <sin>
                  <add>
                    <segment_id />
                    <time />
                  </add>
                </sin>
              </mul>
            </sub>
            <const value="0.48770518743735414" />
          </sub>
          <mul>
            <lrf />
            <div>
              <cos>
                <pi />
              </cos>
              <mul>
                <div>
                  <segment_id />
                  <div>
                    <segment_id />
                    <cos>
                      <div>
                        <lrf />
                        <segment_id />
                      </div>
                    </cos>
                  </div>
                </div>
                <segment_id />
              </mul>
            </div>
          </mul>
        </add>
      </horizontal>
      <vertical>
        <sub>
          <sub>
            <pi />
            <add>
              <sub>
                <add>
                  <div>
                    <cos>
                      <add>
                        <sub>
                          <pi />
                          <segment_id />
                        </sub>
                        <time />
                      </add>
                    </cos>
                    <pi />
                  </div>
                  <const value="0.9515327894960022" />
                </add>
                <sin>
                  <segment_id />
                </sin>
              </sub>
              <adf />
            </add>
          </sub>
          <mul>
            <lrf />
            <sub>
              <adf />
              <div>
                <time />
                <sub>
                  <mul>
                    <mul>
                      <sub>
                        <sin>
                          <div>
                            <mul>
                              <segment_id />
                              <const value="1.0970984176146141" />
                            </mul>
                            <segment_id />
                          </div>
                        </sin>
                        <const value="0.8551002980030113" />
                      </sub>
                      <segment_id />
                    </mul>
                    <cos>
                      <time />
                    </cos>
                  </mul>
                  <segment_id />
                </sub>
              </div>
            </sub>
          </mul>
        </sub>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="7" fitness="117.24994796927298" generation="0" index="49" scene="corridor" terrain="smooth" map_seed="1" trial_seeds="12683225342669044280">
    <genome version="2">
      <lrf orientation="26" range="7" threshold="101" />
      <horizontal>
        <sub>
          <sub>
            <mul>
              <time />
              <sin>
                <add>
                  <segment_id />
                  <time />
                </add>
              </sin>
            </mul>
            <pi />
          </sub>
          <mul>
            <lrf />
            <sub>
              <div>
                <pi />
                <segment_id />
              </div>
              <div>
                <sub>
                  <pi />
                  <cos>
                    <div>
                      <lrf />
                      <segment_id />
                    </div>
                  </cos>
                </sub>
                <segment_id />
              </div>
            </sub>
          </mul>
        </sub>
      </horizontal>
      <vertical>
        <add>
          <sub>
            <pi />
            <add>
              <sub>
                <const value="0.6666871516941242" />
                <cos>
                  <cos>
                    <sub>
                      <cos>
                        <adf />
                      </cos>
                      <add>
                        <add>
                          <pi />
                          <time />
                        </add>
                        <time />
                      </add>
                    </sub>
                  </cos>
                </cos>
              </sub>
              <adf />
            </add>
          </sub>
          <mul>
            <lrf />
            <add>
              <sin>
                <const value="0.397336859710417" />
              </sin>
              <div>
                <time />
                <mul>
                  <div>
                    <adf />
                    <sin>
                      <sin>
                        <mul>
                          <sin>
                            <pi />
                          </sin>
                          <mul>
                            <mul>
                              <time />
                              <pi />
                            </mul>
                            <pi />
                          </mul>
                        </mul>
                      </sin>
                    </sin>
                  </div>
                  <const value="1.8265547010047425" />
                </mul>
              </div>
            </add>
          </mul>
        </add>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="8" fitness="112.92083938207158" generation="0" index="180" scene="corridor" terrain="smooth" map_seed="1" trial_seeds="12683225342669044280">
    <genome version="2">
      <lrf orientation="210" range="186" threshold="45" />
      <horizontal>
        <add>
          <sub>
            <sub>
              <const value="0.7900914601368167" />
              <mul>
                <time />
                <sin>
                  <add>
                    <segment_id />
                    <time />
                  </add>
                </sin>
              </mul>
            </sub>
            <const value="0.48770518743735414" />
          </sub>
          <mul>
            <lrf />
            <div>
              <const value="0.0772370841880683" />
              <div>
                <mul>
                  <lrf />
                  <sub>
                    <segment_id />
                    <cos>
                      <sub>
                        <const value="0.8351365102174151" />
                        <pi />
                      </sub>
                    </cos>
                  </sub>
                </mul>
                <segment_id />
              </div>
            </div>
          </mul>
        </add>
      </horizontal>
      <vertical>
        <add>
          <sub>
            <pi />
            <add>
              <sub>
                <add>
                  <div>
                    <cos>
                      <add>
                        <sub>
                          <pi />
                          <segment_id />
                        </sub>
                        <time />
                      </add>
                    </cos>
                    <add>
                      <pi />
                      <const value="0.9515327894960022" />
                    </add>
                  </div>
                  <sin>
                    <sub>
                      <sub>
                        <add>
                          <pi />
                          <const value="0.9515327894960022" />
                        </add>
                        <add>
                          <add>
                            <pi />
                            <time />
                          </add>
                          <time />
                        </add>
                      </sub>
                      <add>
                        <pi />
                        <const value="0.9515327894960022" />
                      </add>
                    </sub>
                  </sin>
                </add>
                <sin>
                  <segment_id />
                </sin>
              </sub>
              <adf />
            </add>
          </sub>
          <mul>
            <lrf />
            <mul>
              <sin>
                <time />
              </sin>
              <div>
                <const value="1.6448896052475395" />
                <div>
                  <div>
                    <sub>
                      <sub>
                        <sin>
                          <mul>
                            <mul>
                              <const value="1.1067290295464853" />
                              <lrf />
                            </mul>
                            <lrf />
                          </mul>
                        </sin>
                        <div>
                          <adf />
                          <time />
                        </div>
                      </sub>
                      <cos>
                        <div>
                          <add>
                            <mul>
                              <segment_id />
                              <adf />
                            </mul>
                            <sub>
                              <sub>
                                <time />
                                <adf />
                              </sub>
                              <lrf />
                            </sub>
                          </add>
                          <mul>
                            <lrf />
                            <time />
                          </mul>
                        </div>
                      </cos>
                    </sub>
                    <cos>
                      <lrf />
                    </cos>
                  </div>
                  <lrf />
                </div>
              </div>
            </mul>
          </mul>
        </add>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="9" fitness="110.31477153842344" generation="0" index="136" scene="corridor" terrain="smooth" map_seed="1" trial_seeds="12683225342669044280">
    <genome version="2">
      <lrf orientation="235" range="130" threshold="153" />
      <horizontal>
        <add>
          <sub>
            <sub>
              <const value="0.7900914601368167" />
              <mul>
                <time />
                <sin>
                  <add>
                    <segment_id />
                    <time />
                  </add>
                </sin>
              </mul>
            </sub>
            <const value="0.48770518743735414" />
          </sub>
          <mul>
            <lrf />
            <sub>
              <div>
                <pi />
                <const value="1.7791076358398767" />
              </div>
              <div>
                <mul>
                  <pi />
                  <sub>
                    <const value="1.883617955932718" />
                    <cos>
                      <mul>
                        <time />
                        <segment_id />
                      </mul>
                    </cos>
                  </sub>
                </mul>
                <lrf />
              </div>
            </sub>
          </mul>
        </add>
      </horizontal>
      <vertical>
        <add>
          <mul>
            <sub>
              <cos>
                <time />
              </cos>
              <pi />
            </sub>
            <adf />
          </mul>
          <mul>
            <lrf />
            <sub>
              <pi />
              <div>
                <mul>
                  <sin>
                    <pi />
                  </sin>
                  <lrf />
                </mul>
                <time />
              </div>
            </sub>
          </mul>
        </add>
      </vertical>
    </genome>
  </entry>
</hall_of_fame>
