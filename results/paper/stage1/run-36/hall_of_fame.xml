<?xml version="1.0" encoding="UTF-8"?>
<hall_of_fame version="1" size="10" aggregate="mean">
  <entry stage="1" rank="0" fitness="267.8172247162984" generation="39" index="2" scene="plain" terrain="smooth" map_seed="1" trial_seeds="10896803935152422913">
    <genome version="2">
      <lrf orientation="36" range="255" threshold="121" />
      <horizontal>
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
      </horizontal>
      <vertical>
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
      </vertical>
    </genome>
  </entry>
  <entry stage="1" rank="1" fitness="219.7681417432776" generation="35" index="126" scene="plain" terrain="smooth" map_seed="1" trial_seeds="12530575912314306450">
    <genome version="2">
      <lrf orientation="121" range="216" threshold="34" />
      <horizontal>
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
      </horizontal>
      <vertical>
        <sub>
          <pi />
          <add>
            <sub>
              <add>
                <div>
                  <cos>
                    <div>
                      <const value="0.5209441655196494" />
                      <adf />
                    </div>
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
      </vertical>
    </genome>
  </entry>
  <entry stage="1" rank="2" fitness="211.1300999742906" generation="31" index="51" scene="plain" terrain="smooth" map_seed="1" trial_seeds="11328970634536378789">
    <genome version="2">
      <lrf orientation="121" range="216" threshold="34" />
      <horizontal>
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
      </horizontal>
      <vertical>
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
      </vertical>
    </genome>
  </entry>
  <entry stage="1" rank="3" fitness="194.67710786259897" generation="32" index="160" scene="plain" terrain="smooth" map_seed="1" trial_seeds="18253407973430173099">
    <genome version="2">
      <lrf orientation="121" range="216" threshold="34" />
      <horizontal>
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
      </horizontal>
      <vertical>
        <sub>
          <pi />
          <add>
            <sub>
              <const value="0.6666871516941242" />
              <sin>
                <segment_id />
              </sin>
            </sub>
            <adf />
          </add>
        </sub>
      </vertical>
    </genome>
  </entry>
  <entry stage="1" rank="4" fitness="186.63414928972642" generation="30" index="132" scene="plain" terrain="smooth" map_seed="1" trial_seeds="16148254157146858678">
    <genome version="2">
      <lrf orientation="36" range="255" threshold="121" />
      <horizontal>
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
      </horizontal>
      <vertical>
        <mul>
          <sub>
            <cos>
              <adf />
            </cos>
            <pi />
          </sub>
          <adf />
        </mul>
      </vertical>
    </genome>
  </entry>
  <entry stage="1" rank="5" fitness="174.50119531031652" generation="31" index="154" scene="plain" terrain="smooth" map_seed="1" trial_seeds="11328970634536378789">
    <genome version="2">
      <lrf orientation="36" range="255" threshold="121" />
      <horizontal>
        <sub>
          <sub>
            <cos>
              <cos>
                <cos>
                  <pi />
                </cos>
              </cos>
            </cos>
            <const value="0.48770518743735414" />
          </sub>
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
        </sub>
      </horizontal>
      <vertical>
        <add>
          <sub>
            <sin>
              <div>
                <cos>
                  <cos>
                    <time />
                  </cos>
                </cos>
                <cos>
                  <time />
                </cos>
              </div>
            </sin>
            <add>
              <pi />
              <const value="0.9515327894960022" />
            </add>
          </sub>
          <add>
            <pi />
            <mul>
              <sub>
                <sub>
                  <pi />
                  <segment_id />
                </sub>
                <add>
                  <pi />
                  <const value="0.9515327894960022" />
                </add>
              </sub>
              <adf />
            </mul>
          </add>
        </add>
      </vertical>
    </genome>
  </entry>
  <entry stage="1" rank="6" fitness="168.7708199915059" generation="28" index="0" scene="plain" terrain="smooth" map_seed="1" trial_seeds="658473483526887298">
    <genome version="2">
      <lrf orientation="36" range="255" threshold="121" />
      <horizontal>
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
      </horizontal>
      <vertical>
        <mul>
          <sub>
            <cos>
              <time />
            </cos>
            <pi />
          </sub>
          <adf />
        </mul>
      </vertical>
    </genome>
  </entry>
  <entry stage="1" rank="7" fitness="167.11915787302684" generation="38" index="168" scene="plain" terrain="smooth" map_seed="1" trial_seeds="17868529152615234480">
    <genome version="2">
      <lrf orientation="121" range="216" threshold="34" />
      <horizontal>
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
      </horizontal>
      <vertical>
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
      </vertical>
    </genome>
  </entry>
  <entry stage="1" rank="8" fitness="133.51433941716118" generation="37" index="173" scene="plain" terrain="smooth" map_seed="1" trial_seeds="17381305178401060514">
    <genome version="2">
      <lrf orientation="121" range="216" threshold="34" />
      <horizontal>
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
      </horizontal>
      <vertical>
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
      </vertical>
    </genome>
  </entry>
  <entry stage="1" rank="9" fitness="132.54446738106174" generation="39" index="63" scene="plain" terrain="smooth" map_seed="1" trial_seeds="10896803935152422913">
    <genome version="2">
      <lrf orientation="121" range="216" threshold="34" />
      <horizontal>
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
      </horizontal>
      <vertical>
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
      </vertical>
    </genome>
  </entry>
</hall_of_fame>
