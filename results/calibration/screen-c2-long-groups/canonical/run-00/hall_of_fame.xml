<?xml version="1.0" encoding="UTF-8"?>
<hall_of_fame version="1" size="10" aggregate="mean">
  <entry stage="2" rank="0" fitness="64.73310525035484" generation="34" index="4" scene="corridor" terrain="rough" map_seed="3684043066055951250" trial_seeds="3981638700523821368">
    <genome version="2">
      <lrf orientation="79" range="57" threshold="78" />
      <horizontal>
        <add>
          <cos>
            <time />
          </cos>
          <lrf />
        </add>
      </horizontal>
      <vertical>
        <sin>
          <add>
            <sub>
              <segment_id />
              <time />
            </sub>
            <mul>
              <div>
                <adf />
                <adf />
              </div>
              <cos>
                <lrf />
              </cos>
            </mul>
          </add>
        </sin>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="1" fitness="60.45994550680507" generation="24" index="7" scene="corridor" terrain="smooth" map_seed="1" trial_seeds="4733764703980322878">
    <genome version="2">
      <lrf orientation="192" range="241" threshold="167" />
      <horizontal>
        <sub>
          <sin>
            <cos>
              <sub>
                <mul>
                  <const value="1.6182968862388052" />
                  <time />
                </mul>
                <cos>
                  <lrf />
                </cos>
              </sub>
            </cos>
          </sin>
          <mul>
            <sin>
              <add>
                <cos>
                  <time />
                </cos>
                <lrf />
              </add>
            </sin>
            <sub>
              <mul>
                <sub>
                  <mul>
                    <sub>
                      <time />
                      <time />
                    </sub>
                    <add>
                      <pi />
                      <time />
                    </add>
                  </mul>
                  <sub>
                    <mul>
                      <const value="1.6182968862388052" />
                      <time />
                    </mul>
                    <cos>
                      <div>
                        <cos>
                          <lrf />
                        </cos>
                        <cos>
                          <time />
                        </cos>
                      </div>
                    </cos>
                  </sub>
                </sub>
                <sub>
                  <time />
                  <time />
                </sub>
              </mul>
              <sub>
                <mul>
                  <const value="1.6182968862388052" />
                  <time />
                </mul>
                <cos>
                  <time />
                </cos>
              </sub>
            </sub>
          </mul>
        </sub>
      </horizontal>
      <vertical>
        <sub>
          <segment_id />
          <sub>
            <sub>
              <cos>
                <cos>
                  <pi />
                </cos>
              </cos>
              <add>
                <sub>
                  <pi />
                  <adf />
                </sub>
                <mul>
                  <segment_id />
                  <adf />
                </mul>
              </add>
            </sub>
            <mul>
              <cos>
                <cos>
                  <lrf />
                </cos>
              </cos>
              <add>
                <sub>
                  <segment_id />
                  <time />
                </sub>
                <div>
                  <segment_id />
                  <pi />
                </div>
              </add>
            </mul>
          </sub>
        </sub>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="2" fitness="52.006963585753454" generation="18" index="25" scene="corridor" terrain="smooth" map_seed="1" trial_seeds="9605253982670205008">
    <genome version="2">
      <lrf orientation="192" range="151" threshold="78" />
      <horizontal>
        <sub>
          <sin>
            <cos>
              <sub>
                <cos>
                  <time />
                </cos>
                <cos>
                  <lrf />
                </cos>
              </sub>
            </cos>
          </sin>
          <mul>
            <sin>
              <add>
                <cos>
                  <time />
                </cos>
                <lrf />
              </add>
            </sin>
            <sub>
              <mul>
                <sub>
                  <time />
                  <time />
                </sub>
                <add>
                  <pi />
                  <time />
                </add>
              </mul>
              <sub>
                <mul>
                  <const value="1.6182968862388052" />
                  <time />
                </mul>
                <cos>
                  <div>
                    <cos>
                      <lrf />
                    </cos>
                    <cos>
                      <time />
                    </cos>
                  </div>
                </cos>
              </sub>
            </sub>
          </mul>
        </sub>
      </horizontal>
      <vertical>
        <sub>
          <cos>
            <mul>
              <mul>
                <div>
                  <adf />
                  <adf />
                </div>
                <cos>
                  <segment_id />
                </cos>
              </mul>
              <sin>
                <mul>
                  <adf />
                  <lrf />
                </mul>
              </sin>
            </mul>
          </cos>
          <sub>
            <sub>
              <add>
                <add>
                  <cos>
                    <segment_id />
                  </cos>
                  <mul>
                    <lrf />
                    <const value="1.3003851373073625" />
                  </mul>
                </add>
                <sin>
                  <add>
                    <sub>
                      <segment_id />
                      <time />
                    </sub>
                    <div>
                      <segment_id />
                      <pi />
                    </div>
                  </add>
                </sin>
              </add>
              <add>
                <sub>
                  <pi />
                  <adf />
                </sub>
                <add>
                  <cos>
                    <segment_id />
                  </cos>
                  <mul>
                    <lrf />
                    <const value="1.3003851373073625" />
                  </mul>
                </add>
              </add>
            </sub>
            <mul>
              <cos>
                <sub>
                  <segment_id />
                  <adf />
                </sub>
              </cos>
              <add>
                <sub>
                  <segment_id />
                  <time />
                </sub>
                <sin>
                  <const value="1.9441000701628999" />
                </sin>
              </add>
            </mul>
          </sub>
        </sub>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="3" fitness="51.466829712583056" generation="36" index="27" scene="corridor" terrain="rough" map_seed="6710489062904600552" trial_seeds="5764989125130043999">
    <genome version="2">
      <lrf orientation="79" range="57" threshold="78" />
      <horizontal>
        <cos>
          <time />
        </cos>
      </horizontal>
      <vertical>
        <sin>
          <add>
            <sub>
              <segment_id />
              <time />
            </sub>
            <mul>
              <adf />
              <cos>
                <lrf />
              </cos>
            </mul>
          </add>
        </sin>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="4" fitness="51.079050186497966" generation="21" index="5" scene="corridor" terrain="smooth" map_seed="1" trial_seeds="14126779921306116315">
    <genome version="2">
      <lrf orientation="192" range="57" threshold="227" />
      <horizontal>
        <sub>
          <sin>
            <cos>
              <sub>
                <mul>
                  <const value="1.6182968862388052" />
                  <time />
                </mul>
                <cos>
                  <lrf />
                </cos>
              </sub>
            </cos>
          </sin>
          <mul>
            <sin>
              <add>
                <cos>
                  <time />
                </cos>
                <lrf />
              </add>
            </sin>
            <sub>
              <mul>
                <sub>
                  <time />
                  <time />
                </sub>
                <add>
                  <pi />
                  <time />
                </add>
              </mul>
              <sub>
                <mul>
                  <const value="1.6182968862388052" />
                  <time />
                </mul>
                <cos>
                  <div>
                    <cos>
                      <lrf />
                    </cos>
                    <cos>
                      <time />
                    </cos>
                  </div>
                </cos>
              </sub>
            </sub>
          </mul>
        </sub>
      </horizontal>
      <vertical>
        <sub>
          <cos>
            <mul>
              <mul>
                <div>
                  <adf />
                  <adf />
                </div>
                <cos>
                  <lrf />
                </cos>
              </mul>
              <sin>
                <add>
                  <cos>
                    <segment_id />
                  </cos>
                  <mul>
                    <lrf />
                    <const value="1.3003851373073625" />
                  </mul>
                </add>
              </sin>
            </mul>
          </cos>
          <sub>
            <sub>
              <cos>
                <cos>
                  <pi />
                </cos>
              </cos>
              <sin>
                <sin>
                  <segment_id />
                </sin>
              </sin>
            </sub>
            <mul>
              <cos>
                <sub>
                  <segment_id />
                  <adf />
                </sub>
              </cos>
              <add>
                <sub>
                  <segment_id />
                  <time />
                </sub>
                <sin>
                  <const value="1.9441000701628999" />
                </sin>
              </add>
            </mul>
          </sub>
        </sub>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="5" fitness="50.00488931739988" generation="16" index="1" scene="corridor" terrain="smooth" map_seed="1" trial_seeds="1123721407455694249">
    <genome version="2">
      <lrf orientation="192" range="57" threshold="169" />
      <horizontal>
        <sub>
          <sin>
            <cos>
              <sub>
                <sub>
                  <sin>
                    <cos>
                      <sub>
                        <mul>
                          <const value="1.6182968862388052" />
                          <time />
                        </mul>
                        <cos>
                          <lrf />
                        </cos>
                      </sub>
                    </cos>
                  </sin>
                  <mul>
                    <sin>
                      <add>
                        <cos>
                          <time />
                        </cos>
                        <lrf />
                      </add>
                    </sin>
                    <sub>
                      <mul>
                        <sub>
                          <time />
                          <time />
                        </sub>
                        <add>
                          <pi />
                          <time />
                        </add>
                      </mul>
                      <sub>
                        <mul>
                          <const value="1.6182968862388052" />
                          <time />
                        </mul>
                        <cos>
                          <div>
                            <cos>
                              <lrf />
                            </cos>
                            <cos>
                              <time />
                            </cos>
                          </div>
                        </cos>
                      </sub>
                    </sub>
                  </mul>
                </sub>
                <cos>
                  <lrf />
                </cos>
              </sub>
            </cos>
          </sin>
          <mul>
            <sin>
              <add>
                <cos>
                  <time />
                </cos>
                <lrf />
              </add>
            </sin>
            <sub>
              <mul>
                <sub>
                  <time />
                  <time />
                </sub>
                <add>
                  <pi />
                  <time />
                </add>
              </mul>
              <sub>
                <mul>
                  <const value="1.6182968862388052" />
                  <time />
                </mul>
                <cos>
                  <div>
                    <cos>
                      <lrf />
                    </cos>
                    <cos>
                      <time />
                    </cos>
                  </div>
                </cos>
              </sub>
            </sub>
          </mul>
        </sub>
      </horizontal>
      <vertical>
        <sub>
          <cos>
            <mul>
              <mul>
                <adf />
                <cos>
                  <lrf />
                </cos>
              </mul>
              <sin>
                <mul>
                  <const value="1.8947004123657254" />
                  <adf />
                </mul>
              </sin>
            </mul>
          </cos>
          <sub>
            <sub>
              <cos>
                <cos>
                  <pi />
                </cos>
              </cos>
              <add>
                <sub>
                  <pi />
                  <adf />
                </sub>
                <mul>
                  <segment_id />
                  <sin>
                    <mul>
                      <adf />
                      <lrf />
                    </mul>
                  </sin>
                </mul>
              </add>
            </sub>
            <mul>
              <cos>
                <sub>
                  <segment_id />
                  <adf />
                </sub>
              </cos>
              <add>
                <sub>
                  <segment_id />
                  <time />
                </sub>
                <div>
                  <segment_id />
                  <pi />
                </div>
              </add>
            </mul>
          </sub>
        </sub>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="6" fitness="49.04660422345693" generation="39" index="32" scene="corridor" terrain="rough" map_seed="7418959927047920121" trial_seeds="9394062015599481471">
    <genome version="2">
      <lrf orientation="192" range="57" threshold="78" />
      <horizontal>
        <sub>
          <sin>
            <cos>
              <sub>
                <mul>
                  <sin>
                    <add>
                      <cos>
                        <time />
                      </cos>
                      <lrf />
                    </add>
                  </sin>
                  <sub>
                    <time />
                    <time />
                  </sub>
                </mul>
                <cos>
                  <lrf />
                </cos>
              </sub>
            </cos>
          </sin>
          <mul>
            <sin>
              <add>
                <cos>
                  <time />
                </cos>
                <lrf />
              </add>
            </sin>
            <sub>
              <time />
              <sub>
                <mul>
                  <const value="1.6182968862388052" />
                  <time />
                </mul>
                <cos>
                  <sin>
                    <add>
                      <cos>
                        <time />
                      </cos>
                      <lrf />
                    </add>
                  </sin>
                </cos>
              </sub>
            </sub>
          </mul>
        </sub>
      </horizontal>
      <vertical>
        <sin>
          <add>
            <sub>
              <segment_id />
              <time />
            </sub>
            <mul>
              <div>
                <adf />
                <adf />
              </div>
              <cos>
                <lrf />
              </cos>
            </mul>
          </add>
        </sin>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="7" fitness="48.42635303403651" generation="33" index="15" scene="corridor" terrain="rough" map_seed="1629929023031657757" trial_seeds="16104944028404810142">
    <genome version="2">
      <lrf orientation="192" range="241" threshold="227" />
      <horizontal>
        <sub>
          <sin>
            <cos>
              <sub>
                <sub>
                  <sin>
                    <pi />
                  </sin>
                  <mul>
                    <sin>
                      <add>
                        <cos>
                          <time />
                        </cos>
                        <lrf />
                      </add>
                    </sin>
                    <sub>
                      <mul>
                        <sub>
                          <time />
                          <time />
                        </sub>
                        <add>
                          <pi />
                          <time />
                        </add>
                      </mul>
                      <sub>
                        <mul>
                          <const value="1.6182968862388052" />
                          <time />
                        </mul>
                        <cos>
                          <div>
                            <cos>
                              <lrf />
                            </cos>
                            <cos>
                              <time />
                            </cos>
                          </div>
                        </cos>
                      </sub>
                    </sub>
                  </mul>
                </sub>
                <cos>
                  <lrf />
                </cos>
              </sub>
            </cos>
          </sin>
          <mul>
            <sin>
              <add>
                <cos>
                  <time />
                </cos>
                <lrf />
              </add>
            </sin>
            <sub>
              <mul>
                <cos>
                  <time />
                </cos>
                <add>
                  <pi />
                  <time />
                </add>
              </mul>
              <sub>
                <mul>
                  <const value="1.6182968862388052" />
                  <time />
                </mul>
                <cos>
                  <div>
                    <cos>
                      <lrf />
                    </cos>
                    <mul>
                      <const value="1.6182968862388052" />
                      <time />
                    </mul>
                  </div>
                </cos>
              </sub>
            </sub>
          </mul>
        </sub>
      </horizontal>
      <vertical>
        <sub>
          <cos>
            <mul>
              <mul>
                <adf />
                <cos>
                  <sub>
                    <segment_id />
                    <adf />
                  </sub>
                </cos>
              </mul>
              <sin>
                <mul>
                  <const value="1.8947004123657254" />
                  <adf />
                </mul>
              </sin>
            </mul>
          </cos>
          <sub>
            <sub>
              <cos>
                <cos>
                  <pi />
                </cos>
              </cos>
              <add>
                <sub>
                  <pi />
                  <adf />
                </sub>
                <mul>
                  <segment_id />
                  <adf />
                </mul>
              </add>
            </sub>
            <mul>
              <cos>
                <sub>
                  <cos>
                    <sin>
                      <mul>
                        <adf />
                        <lrf />
                      </mul>
                    </sin>
                  </cos>
                  <mul>
                    <adf />
                    <cos>
                      <sub>
                        <segment_id />
                        <adf />
                      </sub>
                    </cos>
                  </mul>
                </sub>
              </cos>
              <add>
                <sub>
                  <segment_id />
                  <time />
                </sub>
                <div>
                  <segment_id />
                  <pi />
                </div>
              </add>
            </mul>
          </sub>
        </sub>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="8" fitness="48.369028947406434" generation="17" index="9" scene="corridor" terrain="smooth" map_seed="1" trial_seeds="5693149404065984283">
    <genome version="2">
      <lrf orientation="79" range="57" threshold="120" />
      <horizontal>
        <div>
          <sub>
            <time />
            <pi />
          </sub>
          <cos>
            <time />
          </cos>
        </div>
      </horizontal>
      <vertical>
        <sin>
          <add>
            <sub>
              <segment_id />
              <time />
            </sub>
            <sin>
              <adf />
            </sin>
          </add>
        </sin>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="9" fitness="46.92434080073184" generation="13" index="17" scene="corridor" terrain="smooth" map_seed="1" trial_seeds="15899525300804600184">
    <genome version="2">
      <lrf orientation="79" range="57" threshold="78" />
      <horizontal>
        <div>
          <cos>
            <lrf />
          </cos>
          <cos>
            <time />
          </cos>
        </div>
      </horizontal>
      <vertical>
        <add>
          <add>
            <add>
              <cos>
                <segment_id />
              </cos>
              <mul>
                <lrf />
                <const value="1.3003851373073625" />
              </mul>
            </add>
            <sin>
              <sub>
                <pi />
                <const value="1.529050639693065" />
              </sub>
            </sin>
          </add>
          <add>
            <mul>
              <sub>
                <sub>
                  <cos>
                    <cos>
                      <pi />
                    </cos>
                  </cos>
                  <add>
                    <sub>
                      <pi />
                      <adf />
                    </sub>
                    <mul>
                      <segment_id />
                      <adf />
                    </mul>
                  </add>
                </sub>
                <mul>
                  <cos>
                    <sub>
                      <segment_id />
                      <adf />
                    </sub>
                  </cos>
                  <add>
                    <sub>
                      <segment_id />
                      <time />
                    </sub>
                    <div>
                      <segment_id />
                      <pi />
                    </div>
                  </add>
                </mul>
              </sub>
              <mul>
                <pi />
                <adf />
              </mul>
            </mul>
            <cos>
              <mul>
                <adf />
                <lrf />
              </mul>
            </cos>
          </add>
        </add>
      </vertical>
    </genome>
  </entry>
</hall_of_fame>
