<?xml version="1.0" encoding="UTF-8"?>
<hall_of_fame version="1" size="10" aggregate="mean">
  <entry stage="2" rank="0" fitness="66.85695347822717" generation="25" index="6" scene="corridor" terrain="smooth" map_seed="1" trial_seeds="6139814031936703988">
    <genome version="2">
      <lrf orientation="242" range="6" threshold="252" />
      <horizontal>
        <add>
          <add>
            <mul>
              <lrf />
              <div>
                <sin>
                  <pi />
                </sin>
                <mul>
                  <segment_id />
                  <pi />
                </mul>
              </div>
            </mul>
            <sin>
              <sub>
                <cos>
                  <cos>
                    <const value="0.004784368925507154" />
                  </cos>
                </cos>
                <mul>
                  <time />
                  <pi />
                </mul>
              </sub>
            </sin>
          </add>
          <mul>
            <lrf />
            <div>
              <mul>
                <sin>
                  <pi />
                </sin>
                <sin>
                  <pi />
                </sin>
              </mul>
              <mul>
                <sub>
                  <div>
                    <pi />
                    <div>
                      <add>
                        <pi />
                        <pi />
                      </add>
                      <add>
                        <pi />
                        <segment_id />
                      </add>
                    </div>
                  </div>
                  <cos>
                    <cos>
                      <time />
                    </cos>
                  </cos>
                </sub>
                <cos>
                  <add>
                    <sub>
                      <lrf />
                      <lrf />
                    </sub>
                    <sin>
                      <pi />
                    </sin>
                  </add>
                </cos>
              </mul>
            </div>
          </mul>
        </add>
      </horizontal>
      <vertical>
        <sub>
          <sin>
            <add>
              <cos>
                <mul>
                  <sin>
                    <mul>
                      <adf />
                      <segment_id />
                    </mul>
                  </sin>
                  <cos>
                    <const value="0.8550916375732995" />
                  </cos>
                </mul>
              </cos>
              <mul>
                <pi />
                <time />
              </mul>
            </add>
          </sin>
          <mul>
            <lrf />
            <cos>
              <cos>
                <add>
                  <cos>
                    <cos>
                      <time />
                    </cos>
                  </cos>
                  <sin>
                    <sin>
                      <mul>
                        <pi />
                        <pi />
                      </mul>
                    </sin>
                  </sin>
                </add>
              </cos>
            </cos>
          </mul>
        </sub>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="1" fitness="66.85695347822717" generation="25" index="17" scene="corridor" terrain="smooth" map_seed="1" trial_seeds="6139814031936703988">
    <genome version="2">
      <lrf orientation="242" range="39" threshold="234" />
      <horizontal>
        <add>
          <add>
            <mul>
              <lrf />
              <div>
                <sin>
                  <pi />
                </sin>
                <mul>
                  <segment_id />
                  <pi />
                </mul>
              </div>
            </mul>
            <sin>
              <sub>
                <cos>
                  <cos>
                    <const value="0.004784368925507154" />
                  </cos>
                </cos>
                <mul>
                  <time />
                  <pi />
                </mul>
              </sub>
            </sin>
          </add>
          <mul>
            <lrf />
            <div>
              <cos>
                <mul>
                  <sub>
                    <pi />
                    <time />
                  </sub>
                  <add>
                    <segment_id />
                    <const value="1.1379017349574936" />
                  </add>
                </mul>
              </cos>
              <mul>
                <sub>
                  <div>
                    <pi />
                    <div>
                      <add>
                        <pi />
                        <mul>
                          <lrf />
                          <mul>
                            <mul>
                              <time />
                              <pi />
                            </mul>
                            <sin>
                              <pi />
                            </sin>
                          </mul>
                        </mul>
                      </add>
                      <add>
                        <pi />
                        <segment_id />
                      </add>
                    </div>
                  </div>
                  <cos>
                    <cos>
                      <time />
                    </cos>
                  </cos>
                </sub>
                <cos>
                  <add>
                    <sub>
                      <lrf />
                      <lrf />
                    </sub>
                    <sin>
                      <pi />
                    </sin>
                  </add>
                </cos>
              </mul>
            </div>
          </mul>
        </add>
      </horizontal>
      <vertical>
        <sub>
          <sin>
            <add>
              <cos>
                <mul>
                  <sin>
                    <mul>
                      <adf />
                      <segment_id />
                    </mul>
                  </sin>
                  <cos>
                    <const value="0.8550916375732995" />
                  </cos>
                </mul>
              </cos>
              <mul>
                <pi />
                <time />
              </mul>
            </add>
          </sin>
          <mul>
            <lrf />
            <cos>
              <cos>
                <add>
                  <cos>
                    <cos>
                      <time />
                    </cos>
                  </cos>
                  <sin>
                    <sin>
                      <mul>
                        <pi />
                        <pi />
                      </mul>
                    </sin>
                  </sin>
                </add>
              </cos>
            </cos>
          </mul>
        </sub>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="2" fitness="66.85695347822717" generation="25" index="143" scene="corridor" terrain="smooth" map_seed="1" trial_seeds="6139814031936703988">
    <genome version="2">
      <lrf orientation="242" range="69" threshold="255" />
      <horizontal>
        <add>
          <add>
            <mul>
              <lrf />
              <div>
                <sin>
                  <sub>
                    <cos>
                      <cos>
                        <const value="0.004784368925507154" />
                      </cos>
                    </cos>
                    <mul>
                      <time />
                      <pi />
                    </mul>
                  </sub>
                </sin>
                <mul>
                  <segment_id />
                  <pi />
                </mul>
              </div>
            </mul>
            <sin>
              <sub>
                <cos>
                  <cos>
                    <const value="0.004784368925507154" />
                  </cos>
                </cos>
                <mul>
                  <time />
                  <pi />
                </mul>
              </sub>
            </sin>
          </add>
          <mul>
            <lrf />
            <div>
              <cos>
                <mul>
                  <sub>
                    <pi />
                    <time />
                  </sub>
                  <add>
                    <segment_id />
                    <const value="1.1379017349574936" />
                  </add>
                </mul>
              </cos>
              <mul>
                <sub>
                  <div>
                    <add>
                      <segment_id />
                      <const value="0.9055888967814381" />
                    </add>
                    <div>
                      <add>
                        <pi />
                        <pi />
                      </add>
                      <add>
                        <pi />
                        <segment_id />
                      </add>
                    </div>
                  </div>
                  <cos>
                    <cos>
                      <time />
                    </cos>
                  </cos>
                </sub>
                <cos>
                  <add>
                    <sub>
                      <lrf />
                      <lrf />
                    </sub>
                    <sin>
                      <pi />
                    </sin>
                  </add>
                </cos>
              </mul>
            </div>
          </mul>
        </add>
      </horizontal>
      <vertical>
        <sub>
          <sin>
            <add>
              <cos>
                <mul>
                  <sin>
                    <mul>
                      <adf />
                      <segment_id />
                    </mul>
                  </sin>
                  <cos>
                    <const value="0.8550916375732995" />
                  </cos>
                </mul>
              </cos>
              <mul>
                <pi />
                <time />
              </mul>
            </add>
          </sin>
          <mul>
            <lrf />
            <mul>
              <lrf />
              <add>
                <cos>
                  <mul>
                    <sin>
                      <add>
                        <cos>
                          <const value="1.6061746172299527" />
                        </cos>
                        <sin>
                          <time />
                        </sin>
                      </add>
                    </sin>
                    <cos>
                      <const value="0.8550916375732995" />
                    </cos>
                  </mul>
                </cos>
                <add>
                  <cos>
                    <const value="1.6061746172299527" />
                  </cos>
                  <mul>
                    <pi />
                    <time />
                  </mul>
                </add>
              </add>
            </mul>
          </mul>
        </sub>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="3" fitness="66.85695347822717" generation="25" index="150" scene="corridor" terrain="smooth" map_seed="1" trial_seeds="6139814031936703988">
    <genome version="2">
      <lrf orientation="242" range="6" threshold="252" />
      <horizontal>
        <add>
          <add>
            <mul>
              <lrf />
              <div>
                <sin>
                  <pi />
                </sin>
                <mul>
                  <segment_id />
                  <pi />
                </mul>
              </div>
            </mul>
            <sin>
              <sub>
                <cos>
                  <cos>
                    <const value="0.004784368925507154" />
                  </cos>
                </cos>
                <mul>
                  <time />
                  <pi />
                </mul>
              </sub>
            </sin>
          </add>
          <mul>
            <lrf />
            <div>
              <cos>
                <mul>
                  <sub>
                    <pi />
                    <time />
                  </sub>
                  <add>
                    <segment_id />
                    <const value="1.1379017349574936" />
                  </add>
                </mul>
              </cos>
              <mul>
                <sub>
                  <div>
                    <pi />
                    <div>
                      <add>
                        <pi />
                        <pi />
                      </add>
                      <add>
                        <pi />
                        <segment_id />
                      </add>
                    </div>
                  </div>
                  <cos>
                    <cos>
                      <time />
                    </cos>
                  </cos>
                </sub>
                <cos>
                  <add>
                    <sub>
                      <lrf />
                      <lrf />
                    </sub>
                    <sin>
                      <pi />
                    </sin>
                  </add>
                </cos>
              </mul>
            </div>
          </mul>
        </add>
      </horizontal>
      <vertical>
        <sub>
          <sin>
            <add>
              <cos>
                <mul>
                  <sin>
                    <mul>
                      <adf />
                      <segment_id />
                    </mul>
                  </sin>
                  <cos>
                    <const value="0.8550916375732995" />
                  </cos>
                </mul>
              </cos>
              <mul>
                <pi />
                <time />
              </mul>
            </add>
          </sin>
          <mul>
            <lrf />
            <cos>
              <cos>
                <add>
                  <cos>
                    <cos>
                      <time />
                    </cos>
                  </cos>
                  <sin>
                    <sin>
                      <mul>
                        <pi />
                        <pi />
                      </mul>
                    </sin>
                  </sin>
                </add>
              </cos>
            </cos>
          </mul>
        </sub>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="4" fitness="66.85695347822717" generation="25" index="168" scene="corridor" terrain="smooth" map_seed="1" trial_seeds="6139814031936703988">
    <genome version="2">
      <lrf orientation="242" range="39" threshold="255" />
      <horizontal>
        <add>
          <add>
            <mul>
              <lrf />
              <div>
                <sin>
                  <pi />
                </sin>
                <mul>
                  <segment_id />
                  <pi />
                </mul>
              </div>
            </mul>
            <sin>
              <sub>
                <cos>
                  <cos>
                    <const value="0.004784368925507154" />
                  </cos>
                </cos>
                <mul>
                  <time />
                  <pi />
                </mul>
              </sub>
            </sin>
          </add>
          <mul>
            <lrf />
            <div>
              <cos>
                <mul>
                  <sub>
                    <pi />
                    <time />
                  </sub>
                  <add>
                    <segment_id />
                    <const value="1.1379017349574936" />
                  </add>
                </mul>
              </cos>
              <mul>
                <sub>
                  <div>
                    <add>
                      <segment_id />
                      <const value="0.9055888967814381" />
                    </add>
                    <div>
                      <add>
                        <pi />
                        <pi />
                      </add>
                      <add>
                        <pi />
                        <segment_id />
                      </add>
                    </div>
                  </div>
                  <cos>
                    <cos>
                      <time />
                    </cos>
                  </cos>
                </sub>
                <cos>
                  <add>
                    <sub>
                      <lrf />
                      <lrf />
                    </sub>
                    <sin>
                      <pi />
                    </sin>
                  </add>
                </cos>
              </mul>
            </div>
          </mul>
        </add>
      </horizontal>
      <vertical>
        <sub>
          <sin>
            <add>
              <cos>
                <mul>
                  <sin>
                    <mul>
                      <adf />
                      <segment_id />
                    </mul>
                  </sin>
                  <cos>
                    <const value="0.8550916375732995" />
                  </cos>
                </mul>
              </cos>
              <mul>
                <pi />
                <time />
              </mul>
            </add>
          </sin>
          <mul>
            <lrf />
            <cos>
              <cos>
                <add>
                  <cos>
                    <mul>
                      <pi />
                      <time />
                    </mul>
                  </cos>
                  <mul>
                    <pi />
                    <time />
                  </mul>
                </add>
              </cos>
            </cos>
          </mul>
        </sub>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="5" fitness="66.85695347822717" generation="25" index="186" scene="corridor" terrain="smooth" map_seed="1" trial_seeds="6139814031936703988">
    <genome version="2">
      <lrf orientation="242" range="39" threshold="234" />
      <horizontal>
        <add>
          <add>
            <mul>
              <lrf />
              <div>
                <sub>
                  <div>
                    <segment_id />
                    <segment_id />
                  </div>
                  <mul>
                    <time />
                    <pi />
                  </mul>
                </sub>
                <mul>
                  <segment_id />
                  <pi />
                </mul>
              </div>
            </mul>
            <sin>
              <sub>
                <cos>
                  <cos>
                    <const value="0.004784368925507154" />
                  </cos>
                </cos>
                <mul>
                  <time />
                  <pi />
                </mul>
              </sub>
            </sin>
          </add>
          <mul>
            <lrf />
            <div>
              <cos>
                <mul>
                  <sub>
                    <pi />
                    <time />
                  </sub>
                  <add>
                    <segment_id />
                    <const value="1.1379017349574936" />
                  </add>
                </mul>
              </cos>
              <mul>
                <sub>
                  <div>
                    <add>
                      <segment_id />
                      <const value="0.9055888967814381" />
                    </add>
                    <div>
                      <add>
                        <pi />
                        <pi />
                      </add>
                      <add>
                        <pi />
                        <segment_id />
                      </add>
                    </div>
                  </div>
                  <cos>
                    <cos>
                      <time />
                    </cos>
                  </cos>
                </sub>
                <cos>
                  <add>
                    <sub>
                      <lrf />
                      <lrf />
                    </sub>
                    <sin>
                      <pi />
                    </sin>
                  </add>
                </cos>
              </mul>
            </div>
          </mul>
        </add>
      </horizontal>
      <vertical>
        <sub>
          <sin>
            <add>
              <cos>
                <mul>
                  <sin>
                    <mul>
                      <adf />
                      <segment_id />
                    </mul>
                  </sin>
                  <cos>
                    <const value="0.8550916375732995" />
                  </cos>
                </mul>
              </cos>
              <mul>
                <pi />
                <time />
              </mul>
            </add>
          </sin>
          <mul>
            <lrf />
            <cos>
              <cos>
                <add>
                  <cos>
                    <sin>
                      <add>
                        <cos>
                          <mul>
                            <sin>
                              <sin>
                                <add>
                                  <cos>
                                    <mul>
                                      <sin>
                                        <sub>
                                          <div>
                                            <mul>
                                              <adf />
                                              <segment_id />
                                            </mul>
                                            <mul>
                                              <adf />
                                              <time />
                                            </mul>
                                          </div>
                                          <pi />
                                        </sub>
                                      </sin>
                                      <cos>
                                        <const value="0.8550916375732995" />
                                      </cos>
                                    </mul>
                                  </cos>
                                  <mul>
                                    <pi />
                                    <time />
                                  </mul>
                                </add>
                              </sin>
                            </sin>
                            <cos>
                              <const value="0.8550916375732995" />
                            </cos>
                          </mul>
                        </cos>
                        <mul>
                          <pi />
                          <time />
                        </mul>
                      </add>
                    </sin>
                  </cos>
                  <pi />
                </add>
              </cos>
            </cos>
          </mul>
        </sub>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="6" fitness="66.85695347822717" generation="25" index="198" scene="corridor" terrain="smooth" map_seed="1" trial_seeds="6139814031936703988">
    <genome version="2">
      <lrf orientation="242" range="6" threshold="252" />
      <horizontal>
        <add>
          <add>
            <mul>
              <lrf />
              <div>
                <sin>
                  <pi />
                </sin>
                <mul>
                  <segment_id />
                  <pi />
                </mul>
              </div>
            </mul>
            <sin>
              <sub>
                <cos>
                  <cos>
                    <const value="0.004784368925507154" />
                  </cos>
                </cos>
                <mul>
                  <time />
                  <pi />
                </mul>
              </sub>
            </sin>
          </add>
          <mul>
            <lrf />
            <div>
              <cos>
                <mul>
                  <sub>
                    <pi />
                    <time />
                  </sub>
                  <add>
                    <segment_id />
                    <const value="1.1379017349574936" />
                  </add>
                </mul>
              </cos>
              <mul>
                <sub>
                  <div>
                    <pi />
                    <div>
                      <add>
                        <pi />
                        <pi />
                      </add>
                      <add>
                        <pi />
                        <segment_id />
                      </add>
                    </div>
                  </div>
                  <cos>
                    <cos>
                      <time />
                    </cos>
                  </cos>
                </sub>
                <cos>
                  <add>
                    <sub>
                      <lrf />
                      <lrf />
                    </sub>
                    <sin>
                      <pi />
                    </sin>
                  </add>
                </cos>
              </mul>
            </div>
          </mul>
        </add>
      </horizontal>
      <vertical>
        <sub>
          <sin>
            <add>
              <cos>
                <mul>
                  <sin>
                    <mul>
                      <adf />
                      <segment_id />
                    </mul>
                  </sin>
                  <cos>
                    <const value="0.8550916375732995" />
                  </cos>
                </mul>
              </cos>
              <mul>
                <pi />
                <time />
              </mul>
            </add>
          </sin>
          <mul>
            <lrf />
            <cos>
              <cos>
                <add>
                  <cos>
                    <cos>
                      <time />
                    </cos>
                  </cos>
                  <sin>
                    <add>
                      <div>
                        <div>
                          <const value="1.6061746172299527" />
                          <segment_id />
                        </div>
                        <mul>
                          <adf />
                          <time />
                        </mul>
                      </div>
                      <mul>
                        <pi />
                        <time />
                      </mul>
                    </add>
                  </sin>
                </add>
              </cos>
            </cos>
          </mul>
        </sub>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="7" fitness="55.629623063209905" generation="24" index="98" scene="corridor" terrain="smooth" map_seed="1" trial_seeds="10435007703441214405">
    <genome version="2">
      <lrf orientation="242" range="112" threshold="244" />
      <horizontal>
        <add>
          <add>
            <mul>
              <lrf />
              <div>
                <sin>
                  <pi />
                </sin>
                <mul>
                  <segment_id />
                  <pi />
                </mul>
              </div>
            </mul>
            <sin>
              <sub>
                <cos>
                  <cos>
                    <const value="0.004784368925507154" />
                  </cos>
                </cos>
                <mul>
                  <time />
                  <pi />
                </mul>
              </sub>
            </sin>
          </add>
          <mul>
            <lrf />
            <div>
              <sin>
                <sub>
                  <div>
                    <segment_id />
                    <segment_id />
                  </div>
                  <mul>
                    <time />
                    <pi />
                  </mul>
                </sub>
              </sin>
              <mul>
                <sub>
                  <div>
                    <pi />
                    <div>
                      <add>
                        <pi />
                        <pi />
                      </add>
                      <add>
                        <pi />
                        <segment_id />
                      </add>
                    </div>
                  </div>
                  <cos>
                    <cos>
                      <time />
                    </cos>
                  </cos>
                </sub>
                <cos>
                  <add>
                    <sub>
                      <lrf />
                      <lrf />
                    </sub>
                    <sin>
                      <pi />
                    </sin>
                  </add>
                </cos>
              </mul>
            </div>
          </mul>
        </add>
      </horizontal>
      <vertical>
        <sub>
          <sin>
            <add>
              <cos>
                <mul>
                  <sin>
                    <mul>
                      <mul>
                        <sin>
                          <sin>
                            <adf />
                          </sin>
                        </sin>
                        <mul>
                          <lrf />
                          <const value="0.6029860515320742" />
                        </mul>
                      </mul>
                      <segment_id />
                    </mul>
                  </sin>
                  <cos>
                    <const value="0.8550916375732995" />
                  </cos>
                </mul>
              </cos>
              <mul>
                <pi />
                <time />
              </mul>
            </add>
          </sin>
          <mul>
            <lrf />
            <cos>
              <cos>
                <add>
                  <cos>
                    <cos>
                      <time />
                    </cos>
                  </cos>
                  <sin>
                    <sin>
                      <mul>
                        <pi />
                        <pi />
                      </mul>
                    </sin>
                  </sin>
                </add>
              </cos>
            </cos>
          </mul>
        </sub>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="8" fitness="55.515521459516926" generation="9" index="87" scene="corridor" terrain="smooth" map_seed="1" trial_seeds="10701481574886732678">
    <genome version="2">
      <lrf orientation="242" range="134" threshold="252" />
      <horizontal>
        <add>
          <add>
            <mul>
              <lrf />
              <div>
                <sin>
                  <pi />
                </sin>
                <mul>
                  <segment_id />
                  <pi />
                </mul>
              </div>
            </mul>
            <sin>
              <sub>
                <div>
                  <segment_id />
                  <segment_id />
                </div>
                <mul>
                  <time />
                  <pi />
                </mul>
              </sub>
            </sin>
          </add>
          <mul>
            <lrf />
            <div>
              <cos>
                <mul>
                  <sub>
                    <pi />
                    <time />
                  </sub>
                  <add>
                    <segment_id />
                    <const value="1.1379017349574936" />
                  </add>
                </mul>
              </cos>
              <mul>
                <sub>
                  <div>
                    <add>
                      <segment_id />
                      <const value="0.9055888967814381" />
                    </add>
                    <cos>
                      <segment_id />
                    </cos>
                  </div>
                  <cos>
                    <cos>
                      <time />
                    </cos>
                  </cos>
                </sub>
                <cos>
                  <add>
                    <sub>
                      <lrf />
                      <lrf />
                    </sub>
                    <sin>
                      <pi />
                    </sin>
                  </add>
                </cos>
              </mul>
            </div>
          </mul>
        </add>
      </horizontal>
      <vertical>
        <sub>
          <sin>
            <add>
              <cos>
                <mul>
                  <sin>
                    <sub>
                      <div>
                        <cos>
                          <sub>
                            <sin>
                              <adf />
                            </sin>
                            <mul>
                              <sin>
                                <mul>
                                  <pi />
                                  <time />
                                </mul>
                              </sin>
                              <segment_id />
                            </mul>
                          </sub>
                        </cos>
                        <mul>
                          <adf />
                          <time />
                        </mul>
                      </div>
                      <pi />
                    </sub>
                  </sin>
                  <cos>
                    <const value="0.8550916375732995" />
                  </cos>
                </mul>
              </cos>
              <mul>
                <pi />
                <time />
              </mul>
            </add>
          </sin>
          <mul>
            <lrf />
            <add>
              <pi />
              <time />
            </add>
          </mul>
        </sub>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="9" fitness="54.312158524660376" generation="24" index="150" scene="corridor" terrain="smooth" map_seed="1" trial_seeds="10435007703441214405">
    <genome version="2">
      <lrf orientation="242" range="112" threshold="244" />
      <horizontal>
        <add>
          <add>
            <mul>
              <lrf />
              <div>
                <sin>
                  <pi />
                </sin>
                <mul>
                  <segment_id />
                  <pi />
                </mul>
              </div>
            </mul>
            <sin>
              <sub>
                <cos>
                  <cos>
                    <const value="0.004784368925507154" />
                  </cos>
                </cos>
                <mul>
                  <time />
                  <pi />
                </mul>
              </sub>
            </sin>
          </add>
          <mul>
            <lrf />
            <div>
              <sin>
                <pi />
              </sin>
              <mul>
                <sub>
                  <div>
                    <pi />
                    <div>
                      <add>
                        <pi />
                        <pi />
                      </add>
                      <add>
                        <pi />
                        <segment_id />
                      </add>
                    </div>
                  </div>
                  <cos>
                    <cos>
                      <time />
                    </cos>
                  </cos>
                </sub>
                <cos>
                  <add>
                    <sub>
                      <lrf />
                      <lrf />
                    </sub>
                    <pi />
                  </add>
                </cos>
              </mul>
            </div>
          </mul>
        </add>
      </horizontal>
      <vertical>
        <sub>
          <sin>
            <add>
              <cos>
                <mul>
                  <sin>
                    <mul>
                      <mul>
                        <sin>
                          <sin>
                            <adf />
                          </sin>
                        </sin>
                        <mul>
                          <lrf />
                          <const value="0.6029860515320742" />
                        </mul>
                      </mul>
                      <segment_id />
                    </mul>
                  </sin>
                  <cos>
                    <const value="0.8550916375732995" />
                  </cos>
                </mul>
              </cos>
              <mul>
                <pi />
                <time />
              </mul>
            </add>
          </sin>
          <mul>
            <lrf />
            <cos>
              <cos>
                <add>
                  <cos>
                    <cos>
                      <time />
                    </cos>
                  </cos>
                  <sin>
                    <sin>
                      <mul>
                        <pi />
                        <pi />
                      </mul>
                    </sin>
                  </sin>
                </add>
              </cos>
            </cos>
          </mul>
        </sub>
      </vertical>
    </genome>
  </entry>
</hall_of_fame>
