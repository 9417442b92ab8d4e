<?xml version="1.0" encoding="UTF-8"?>
<hall_of_fame version="1" size="10" aggregate="mean">
  <entry stage="1" rank="0" fitness="249.10777495605322" generation="27" index="26" scene="plain" terrain="smooth" map_seed="1" trial_seeds="468099684550145757">
    <genome version="2">
      <lrf orientation="32" range="212" threshold="31" />
      <horizontal>
        <sin>
          <add>
            <time />
            <segment_id />
          </add>
        </sin>
      </horizontal>
      <vertical>
        <div>
          <adf />
          <sub>
            <mul>
              <const value="0.28012461003483424" />
              <cos>
                <const value="1.8547841075177847" />
              </cos>
            </mul>
            <sin>
              <const value="0.8589021330268731" />
            </sin>
          </sub>
        </div>
      </vertical>
    </genome>
  </entry>
  <entry stage="1" rank="1" fitness="137.46173194376564" generation="26" index="119" scene="plain" terrain="smooth" map_seed="1" trial_seeds="11561400619429520209">
    <genome version="2">
      <lrf orientation="32" range="212" threshold="31" />
      <horizontal>
        <sin>
          <add>
            <time />
            <segment_id />
          </add>
        </sin>
      </horizontal>
      <vertical>
        <div>
          <adf />
          <mul>
            <cos>
              <const value="1.8547841075177847" />
            </cos>
            <div>
              <segment_id />
              <pi />
            </div>
          </mul>
        </div>
      </vertical>
    </genome>
  </entry>
  <entry stage="1" rank="2" fitness="120.16281017503512" generation="31" index="2" scene="plain" terrain="smooth" map_seed="1" trial_seeds="16800972360090640236">
    <genome version="2">
      <lrf orientation="32" range="212" threshold="31" />
      <horizontal>
        <sin>
          <add>
            <time />
            <segment_id />
          </add>
        </sin>
      </horizontal>
      <vertical>
        <div>
          <adf />
          <sub>
            <mul>
              <const value="0.28012461003483424" />
              <sin>
                <cos>
                  <add>
                    <adf />
                    <const value="1.8570932130315354" />
                  </add>
                </cos>
              </sin>
            </mul>
            <add>
              <mul>
                <add>
                  <add>
                    <pi />
                    <adf />
                  </add>
                  <sin>
                    <time />
                  </sin>
                </add>
                <sin>
                  <cos>
                    <const value="1.8547841075177847" />
                  </cos>
                </sin>
              </mul>
              <segment_id />
            </add>
          </sub>
        </div>
      </vertical>
    </genome>
  </entry>
  <entry stage="1" rank="3" fitness="116.0027663700408" generation="38" index="113" scene="plain" terrain="smooth" map_seed="1" trial_seeds="1778443898214271304">
    <genome version="2">
      <lrf orientation="32" range="212" threshold="31" />
      <horizontal>
        <div>
          <pi />
          <mul>
            <add>
              <div>
                <time />
                <const value="0.005642653934880393" />
              </div>
              <sin>
                <const value="0.26988970040025184" />
              </sin>
            </add>
            <div>
              <time />
              <add>
                <const value="0.7426151952981184" />
                <time />
              </add>
            </div>
          </mul>
        </div>
      </horizontal>
      <vertical>
        <div>
          <adf />
          <sub>
            <mul>
              <const value="0.28012461003483424" />
              <sin>
                <add>
                  <adf />
                  <sub>
                    <sin>
                      <sub>
                        <cos>
                          <add>
                            <adf />
                            <cos>
                              <const value="1.8547841075177847" />
                            </cos>
                          </add>
                        </cos>
                        <sin>
                          <const value="1.8547841075177847" />
                        </sin>
                      </sub>
                    </sin>
                    <pi />
                  </sub>
                </add>
              </sin>
            </mul>
            <add>
              <adf />
              <const value="1.8570932130315354" />
            </add>
          </sub>
        </div>
      </vertical>
    </genome>
  </entry>
  <entry stage="1" rank="4" fitness="114.38762463280206" generation="25" index="76" scene="plain" terrain="smooth" map_seed="1" trial_seeds="11530173314145485514">
    <genome version="2">
      <lrf orientation="32" range="212" threshold="31" />
      <horizontal>
        <sin>
          <add>
            <time />
            <add>
              <segment_id />
              <const value="0.08199969176319977" />
            </add>
          </add>
        </sin>
      </horizontal>
      <vertical>
        <div>
          <adf />
          <sub>
            <mul>
              <const value="0.28012461003483424" />
              <sin>
                <cos>
                  <add>
                    <adf />
                    <const value="1.8570932130315354" />
                  </add>
                </cos>
              </sin>
            </mul>
            <add>
              <cos>
                <const value="1.8547841075177847" />
              </cos>
              <segment_id />
            </add>
          </sub>
        </div>
      </vertical>
    </genome>
  </entry>
  <entry stage="1" rank="5" fitness="111.987998354551" generation="35" index="86" scene="plain" terrain="smooth" map_seed="1" trial_seeds="5674906533307894778">
    <genome version="2">
      <lrf orientation="32" range="212" threshold="31" />
      <horizontal>
        <div>
          <pi />
          <mul>
            <add>
              <div>
                <time />
                <const value="0.005642653934880393" />
              </div>
              <sin>
                <const value="0.26988970040025184" />
              </sin>
            </add>
            <div>
              <mul>
                <sub>
                  <pi />
                  <segment_id />
                </sub>
                <sub>
                  <segment_id />
                  <segment_id />
                </sub>
              </mul>
              <sin>
                <pi />
              </sin>
            </div>
          </mul>
        </div>
      </horizontal>
      <vertical>
        <div>
          <adf />
          <sub>
            <mul>
              <const value="0.28012461003483424" />
              <div>
                <mul>
                  <time />
                  <pi />
                </mul>
                <pi />
              </div>
            </mul>
            <sin>
              <cos>
                <sin>
                  <mul>
                    <cos>
                      <const value="1.8547841075177847" />
                    </cos>
                    <add>
                      <sin>
                        <const value="0.8589021330268731" />
                      </sin>
                      <add>
                        <adf />
                        <segment_id />
                      </add>
                    </add>
                  </mul>
                </sin>
              </cos>
            </sin>
          </sub>
        </div>
      </vertical>
    </genome>
  </entry>
  <entry stage="1" rank="6" fitness="111.41571819333674" generation="9" index="112" scene="plain" terrain="smooth" map_seed="1" trial_seeds="7722005961047431031">
    <genome version="2">
      <lrf orientation="253" range="180" threshold="223" />
      <horizontal>
        <sin>
          <cos>
            <add>
              <time />
              <segment_id />
            </add>
          </cos>
        </sin>
      </horizontal>
      <vertical>
        <sin>
          <sub>
            <cos>
              <add>
                <adf />
                <const value="1.8570932130315354" />
              </add>
            </cos>
            <mul>
              <cos>
                <const value="1.8547841075177847" />
              </cos>
              <cos>
                <add>
                  <adf />
                  <const value="1.8570932130315354" />
                </add>
              </cos>
            </mul>
          </sub>
        </sin>
      </vertical>
    </genome>
  </entry>
  <entry stage="1" rank="7" fitness="95.64360707051257" generation="37" index="1" scene="plain" terrain="smooth" map_seed="1" trial_seeds="13124796358959216653">
    <genome version="2">
      <lrf orientation="32" range="212" threshold="31" />
      <horizontal>
        <div>
          <pi />
          <add>
            <div>
              <time />
              <const value="0.005642653934880393" />
            </div>
            <sin>
              <const value="0.26988970040025184" />
            </sin>
          </add>
        </div>
      </horizontal>
      <vertical>
        <div>
          <adf />
          <sub>
            <mul>
              <const value="0.28012461003483424" />
              <div>
                <mul>
                  <time />
                  <pi />
                </mul>
                <pi />
              </div>
            </mul>
            <sin>
              <cos>
                <sin>
                  <mul>
                    <cos>
                      <const value="1.8547841075177847" />
                    </cos>
                    <add>
                      <sin>
                        <const value="0.8589021330268731" />
                      </sin>
                      <add>
                        <adf />
                        <segment_id />
                      </add>
                    </add>
                  </mul>
                </sin>
              </cos>
            </sin>
          </sub>
        </div>
      </vertical>
    </genome>
  </entry>
  <entry stage="1" rank="8" fitness="93.71285640011753" generation="7" index="186" scene="plain" terrain="smooth" map_seed="1" trial_seeds="14693315684455549268">
    <genome version="2">
      <lrf orientation="253" range="180" threshold="223" />
      <horizontal>
        <sin>
          <mul>
            <add>
              <sub>
                <segment_id />
                <time />
              </sub>
              <sin>
                <const value="0.26988970040025184" />
              </sin>
            </add>
            <div>
              <cos>
                <const value="1.7085230683570458" />
              </cos>
              <cos>
                <const value="1.7237454902025529" />
              </cos>
            </div>
          </mul>
        </sin>
      </horizontal>
      <vertical>
        <sin>
          <sub>
            <cos>
              <add>
                <adf />
                <const value="1.8570932130315354" />
              </add>
            </cos>
            <mul>
              <cos>
                <const value="1.8547841075177847" />
              </cos>
              <div>
                <segment_id />
                <pi />
              </div>
            </mul>
          </sub>
        </sin>
      </vertical>
    </genome>
  </entry>
  <entry stage="1" rank="9" fitness="90.99811920311646" generation="28" index="28" scene="plain" terrain="smooth" map_seed="1" trial_seeds="16005351552333841259">
    <genome version="2">
      <lrf orientation="32" range="212" threshold="31" />
      <horizontal>
        <sin>
          <add>
            <time />
            <segment_id />
          </add>
        </sin>
      </horizontal>
      <vertical>
        <div>
          <adf />
          <time />
        </div>
      </vertical>
    </genome>
  </entry>
</hall_of_fame>
