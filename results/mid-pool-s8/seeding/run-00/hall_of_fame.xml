<?xml version="1.0" encoding="UTF-8"?>
<hall_of_fame version="1" size="10" aggregate="mean">
  <entry stage="2" rank="0" fitness="94.37456435993597" generation="18" index="22" scene="corridor" terrain="rough" map_seed="7727916360489422444" trial_seeds="7673184394734810882">
    <genome version="2">
      <lrf orientation="89" range="224" threshold="111" />
      <horizontal>
        <div>
          <sin>
            <segment_id />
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
                <div>
                  <sin>
                    <segment_id />
                  </sin>
                  <cos>
                    <const value="1.598750241797609" />
                  </cos>
                </div>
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
                <cos>
                  <sub>
                    <add>
                      <add>
                        <time />
                        <add>
                          <time />
                          <segment_id />
                        </add>
                      </add>
                      <cos>
                        <const value="0.9026762387436846" />
                      </cos>
                    </add>
                    <sin>
                      <adf />
                    </sin>
                  </sub>
                </cos>
              </cos>
            </cos>
          </sub>
        </cos>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="1" fitness="91.93157679632803" generation="13" index="0" scene="corridor" terrain="rough" map_seed="3367036420940071705" trial_seeds="9443826578966453966">
    <genome version="2">
      <lrf orientation="89" range="224" threshold="111" />
      <horizontal>
        <div>
          <sin>
            <segment_id />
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
                <div>
                  <sin>
                    <segment_id />
                  </sin>
                  <cos>
                    <const value="1.598750241797609" />
                  </cos>
                </div>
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
                            <sub>
                              <add>
                                <cos>
                                  <sub>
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
                                          <sin>
                                            <adf />
                                          </sin>
                                        </sub>
                                      </cos>
                                    </cos>
                                    <sin>
                                      <adf />
                                    </sin>
                                  </sub>
                                </cos>
                                <cos>
                                  <const value="0.9026762387436846" />
                                </cos>
                              </add>
                              <sin>
                                <adf />
                              </sin>
                            </sub>
                          </cos>
                        </add>
                        <sin>
                          <adf />
                        </sin>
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
  <entry stage="2" rank="2" fitness="90.76052697449126" generation="18" index="47" scene="corridor" terrain="rough" map_seed="7727916360489422444" trial_seeds="7673184394734810882">
    <genome version="2">
      <lrf orientation="89" range="224" threshold="111" />
      <horizontal>
        <div>
          <sin>
            <segment_id />
          </sin>
          <sub>
            <segment_id />
            <div>
              <sin>
                <segment_id />
              </sin>
              <cos>
                <div>
                  <sin>
                    <segment_id />
                  </sin>
                  <cos>
                    <const value="1.598750241797609" />
                  </cos>
                </div>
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
                            <sub>
                              <add>
                                <cos>
                                  <sub>
                                    <cos>
                                      <segment_id />
                                    </cos>
                                    <sin>
                                      <adf />
                                    </sin>
                                  </sub>
                                </cos>
                                <cos>
                                  <const value="0.9026762387436846" />
                                </cos>
                              </add>
                              <sin>
                                <adf />
                              </sin>
                            </sub>
                          </cos>
                        </add>
                        <sin>
                          <adf />
                        </sin>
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
  <entry stage="2" rank="3" fitness="84.8646883414022" generation="16" index="42" scene="corridor" terrain="rough" map_seed="4517404456348134224" trial_seeds="5372526506965805118">
    <genome version="2">
      <lrf orientation="89" range="224" threshold="195" />
      <horizontal>
        <div>
          <sin>
            <segment_id />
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
                <div>
                  <sin>
                    <segment_id />
                  </sin>
                  <cos>
                    <const value="1.598750241797609" />
                  </cos>
                </div>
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
                            <sub>
                              <cos>
                                <cos>
                                  <add>
                                    <add>
                                      <time />
                                      <segment_id />
                                    </add>
                                    <cos>
                                      <const value="0.9026762387436846" />
                                    </cos>
                                  </add>
                                </cos>
                              </cos>
                              <sin>
                                <adf />
                              </sin>
                            </sub>
                          </cos>
                        </add>
                        <sin>
                          <adf />
                        </sin>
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
  <entry stage="2" rank="4" fitness="84.37009234375114" generation="18" index="11" scene="corridor" terrain="rough" map_seed="7727916360489422444" trial_seeds="7673184394734810882">
    <genome version="2">
      <lrf orientation="89" range="224" threshold="195" />
      <horizontal>
        <div>
          <sin>
            <segment_id />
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
                <div>
                  <sin>
                    <segment_id />
                  </sin>
                  <cos>
                    <const value="1.598750241797609" />
                  </cos>
                </div>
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
                            <sub>
                              <add>
                                <cos>
                                  <sub>
                                    <cos>
                                      <segment_id />
                                    </cos>
                                    <sin>
                                      <adf />
                                    </sin>
                                  </sub>
                                </cos>
                                <cos>
                                  <const value="0.9026762387436846" />
                                </cos>
                              </add>
                              <sin>
                                <adf />
                              </sin>
                            </sub>
                          </cos>
                        </add>
                        <sin>
                          <adf />
                        </sin>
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
  <entry stage="2" rank="5" fitness="84.37009234375114" generation="18" index="26" scene="corridor" terrain="rough" map_seed="7727916360489422444" trial_seeds="7673184394734810882">
    <genome version="2">
      <lrf orientation="89" range="224" threshold="111" />
      <horizontal>
        <div>
          <sin>
            <segment_id />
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
                <div>
                  <sin>
                    <segment_id />
                  </sin>
                  <cos>
                    <const value="1.598750241797609" />
                  </cos>
                </div>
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
                            <sub>
                              <add>
                                <cos>
                                  <sub>
                                    <cos>
                                      <segment_id />
                                    </cos>
                                    <sin>
                                      <adf />
                                    </sin>
                                  </sub>
                                </cos>
                                <cos>
                                  <const value="0.9026762387436846" />
                                </cos>
                              </add>
                              <sin>
                                <adf />
                              </sin>
                            </sub>
                          </cos>
                        </add>
                        <sin>
                          <adf />
                        </sin>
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
  <entry stage="2" rank="6" fitness="84.37009234375114" generation="18" index="41" scene="corridor" terrain="rough" map_seed="7727916360489422444" trial_seeds="7673184394734810882">
    <genome version="2">
      <lrf orientation="89" range="224" threshold="61" />
      <horizontal>
        <div>
          <sin>
            <segment_id />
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
                <div>
                  <sin>
                    <segment_id />
                  </sin>
                  <cos>
                    <const value="1.598750241797609" />
                  </cos>
                </div>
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
                            <sub>
                              <add>
                                <cos>
                                  <sub>
                                    <cos>
                                      <segment_id />
                                    </cos>
                                    <sin>
                                      <adf />
                                    </sin>
                                  </sub>
                                </cos>
                                <cos>
                                  <const value="0.9026762387436846" />
                                </cos>
                              </add>
                              <sin>
                                <adf />
                              </sin>
                            </sub>
                          </cos>
                        </add>
                        <sin>
                          <adf />
                        </sin>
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
  <entry stage="2" rank="7" fitness="83.9734777949346" generation="18" index="0" scene="corridor" terrain="rough" map_seed="7727916360489422444" trial_seeds="7673184394734810882">
    <genome version="2">
      <lrf orientation="89" range="224" threshold="111" />
      <horizontal>
        <div>
          <sin>
            <segment_id />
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
                <div>
                  <sin>
                    <segment_id />
                  </sin>
                  <cos>
                    <const value="1.598750241797609" />
                  </cos>
                </div>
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
                                      <cos>
                                        <sub>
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
                                                <sin>
                                                  <adf />
                                                </sin>
                                              </sub>
                                            </cos>
                                          </cos>
                                          <sin>
                                            <adf />
                                          </sin>
                                        </sub>
                                      </cos>
                                      <cos>
                                        <const value="0.9026762387436846" />
                                      </cos>
                                    </add>
                                    <sin>
                                      <adf />
                                    </sin>
                                  </sub>
                                </cos>
                              </cos>
                            </sub>
                          </add>
                          <cos>
                            <const value="0.9026762387436846" />
                          </cos>
                        </add>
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
                                <cos>
                                  <adf />
                                </cos>
                                <sin>
                                  <adf />
                                </sin>
                              </sub>
                            </cos>
                          </cos>
                        </sub>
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
  <entry stage="2" rank="8" fitness="83.9734777949346" generation="18" index="23" scene="corridor" terrain="rough" map_seed="7727916360489422444" trial_seeds="7673184394734810882">
    <genome version="2">
      <lrf orientation="89" range="224" threshold="195" />
      <horizontal>
        <div>
          <sin>
            <segment_id />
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
                <div>
                  <sin>
                    <segment_id />
                  </sin>
                  <cos>
                    <const value="1.598750241797609" />
                  </cos>
                </div>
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
                                      <cos>
                                        <sub>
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
                                                <sin>
                                                  <adf />
                                                </sin>
                                              </sub>
                                            </cos>
                                          </cos>
                                          <sin>
                                            <adf />
                                          </sin>
                                        </sub>
                                      </cos>
                                      <cos>
                                        <const value="0.9026762387436846" />
                                      </cos>
                                    </add>
                                    <sin>
                                      <adf />
                                    </sin>
                                  </sub>
                                </cos>
                              </cos>
                            </sub>
                          </add>
                          <cos>
                            <const value="0.9026762387436846" />
                          </cos>
                        </add>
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
                                <cos>
                                  <adf />
                                </cos>
                                <sin>
                                  <adf />
                                </sin>
                              </sub>
                            </cos>
                          </cos>
                        </sub>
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
  <entry stage="2" rank="9" fitness="83.41967094804919" generation="14" index="28" scene="corridor" terrain="rough" map_seed="8232055558060748938" trial_seeds="10584724349594543946">
    <genome version="2">
      <lrf orientation="89" range="224" threshold="111" />
      <horizontal>
        <div>
          <sin>
            <segment_id />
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
                <div>
                  <sin>
                    <segment_id />
                  </sin>
                  <cos>
                    <const value="1.598750241797609" />
                  </cos>
                </div>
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
                    <sin>
                      <adf />
                    </sin>
                  </sub>
                </cos>
              </cos>
            </cos>
          </sub>
        </cos>
      </vertical>
    </genome>
  </entry>
</hall_of_fame>
