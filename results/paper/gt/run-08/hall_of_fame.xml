<?xml version="1.0" encoding="UTF-8"?>
<hall_of_fame version="1" size="10" aggregate="mean">
  <entry stage="2" rank="0" fitness="120" generation="0" index="92" scene="corridor" terrain="smooth" map_seed="1" trial_seeds="349106752270147105">
    <genome version="2">
      <lrf orientation="19" range="180" threshold="224" />
      <horizontal>
        <add>
          <sin>
            <add>
              <time />
              <segment_id />
            </add>
          </sin>
          <mul>
            <lrf />
            <mul>
              <add>
                <pi />
                <time />
              </add>
              <cos>
                <mul>
                  <segment_id />
                  <time />
                </mul>
              </cos>
            </mul>
          </mul>
        </add>
      </horizontal>
      <vertical>
        <sub>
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
          <mul>
            <lrf />
            <mul>
              <add>
                <adf />
                <pi />
              </add>
              <add>
                <time />
                <add>
                  <sin>
                    <time />
                  </sin>
                  <sub>
                    <pi />
                    <segment_id />
                  </sub>
                </add>
              </add>
            </mul>
          </mul>
        </sub>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="1" fitness="120" generation="0" index="144" scene="corridor" terrain="smooth" map_seed="1" trial_seeds="349106752270147105">
    <genome version="2">
      <lrf orientation="86" range="250" threshold="220" />
      <horizontal>
        <sub>
          <sin>
            <add>
              <time />
              <segment_id />
            </add>
          </sin>
          <mul>
            <lrf />
            <div>
              <const value="0.6922370457272864" />
              <cos>
                <mul>
                  <lrf />
                  <const value="1.3016940064571614" />
                </mul>
              </cos>
            </div>
          </mul>
        </sub>
      </horizontal>
      <vertical>
        <sub>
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
          <mul>
            <lrf />
            <sub>
              <div>
                <segment_id />
                <adf />
              </div>
              <add>
                <time />
                <mul>
                  <sub>
                    <adf />
                    <sin>
                      <pi />
                    </sin>
                  </sub>
                  <cos>
                    <time />
                  </cos>
                </mul>
              </add>
            </sub>
          </mul>
        </sub>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="2" fitness="107.79193911097836" generation="0" index="98" scene="corridor" terrain="smooth" map_seed="1" trial_seeds="349106752270147105">
    <genome version="2">
      <lrf orientation="4" range="171" threshold="226" />
      <horizontal>
        <sub>
          <sin>
            <add>
              <time />
              <segment_id />
            </add>
          </sin>
          <mul>
            <lrf />
            <add>
              <sub>
                <pi />
                <lrf />
              </sub>
              <cos>
                <sub>
                  <segment_id />
                  <const value="1.0358288158333768" />
                </sub>
              </cos>
            </add>
          </mul>
        </sub>
      </horizontal>
      <vertical>
        <sub>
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
          <mul>
            <lrf />
            <div>
              <sub>
                <adf />
                <adf />
              </sub>
              <add>
                <const value="1.648514848053729" />
                <add>
                  <sin>
                    <time />
                  </sin>
                  <sub>
                    <adf />
                    <segment_id />
                  </sub>
                </add>
              </add>
            </div>
          </mul>
        </sub>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="3" fitness="94.99940474157867" generation="0" index="24" scene="corridor" terrain="smooth" map_seed="1" trial_seeds="349106752270147105">
    <genome version="2">
      <lrf orientation="112" range="185" threshold="158" />
      <horizontal>
        <add>
          <sin>
            <add>
              <time />
              <segment_id />
            </add>
          </sin>
          <mul>
            <lrf />
            <add>
              <div>
                <segment_id />
                <time />
              </div>
              <cos>
                <mul>
                  <pi />
                  <pi />
                </mul>
              </cos>
            </add>
          </mul>
        </add>
      </horizontal>
      <vertical>
        <sub>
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
          <mul>
            <lrf />
            <sub>
              <sub>
                <lrf />
                <time />
              </sub>
              <add>
                <pi />
                <mul>
                  <sub>
                    <pi />
                    <sin>
                      <time />
                    </sin>
                  </sub>
                  <cos>
                    <time />
                  </cos>
                </mul>
              </add>
            </sub>
          </mul>
        </sub>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="4" fitness="86.60768897570706" generation="0" index="174" scene="corridor" terrain="smooth" map_seed="1" trial_seeds="349106752270147105">
    <genome version="2">
      <lrf orientation="126" range="229" threshold="150" />
      <horizontal>
        <sub>
          <sin>
            <add>
              <time />
              <segment_id />
            </add>
          </sin>
          <mul>
            <lrf />
            <sub>
              <lrf />
              <cos>
                <div>
                  <const value="1.3623102273606875" />
                  <pi />
                </div>
              </cos>
            </sub>
          </mul>
        </sub>
      </horizontal>
      <vertical>
        <add>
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
          <mul>
            <lrf />
            <div>
              <segment_id />
              <sub>
                <time />
                <add>
                  <div>
                    <segment_id />
                    <sin>
                      <time />
                    </sin>
                  </div>
                  <cos>
                    <segment_id />
                  </cos>
                </add>
              </sub>
            </div>
          </mul>
        </add>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="5" fitness="78.18525823241251" generation="0" index="140" scene="corridor" terrain="smooth" map_seed="1" trial_seeds="349106752270147105">
    <genome version="2">
      <lrf orientation="38" range="12" threshold="253" />
      <horizontal>
        <add>
          <sin>
            <add>
              <time />
              <segment_id />
            </add>
          </sin>
          <mul>
            <lrf />
            <mul>
              <div>
                <segment_id />
                <time />
              </div>
              <cos>
                <div>
                  <segment_id />
                  <pi />
                </div>
              </cos>
            </mul>
          </mul>
        </add>
      </horizontal>
      <vertical>
        <add>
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
          <mul>
            <lrf />
            <sub>
              <sub>
                <pi />
                <pi />
              </sub>
              <add>
                <segment_id />
                <sub>
                  <sin>
                    <segment_id />
                  </sin>
                  <mul>
                    <const value="0.7496935234268376" />
                    <time />
                  </mul>
                </sub>
              </add>
            </sub>
          </mul>
        </add>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="6" fitness="74.84861009762626" generation="0" index="60" scene="corridor" terrain="smooth" map_seed="1" trial_seeds="349106752270147105">
    <genome version="2">
      <lrf orientation="20" range="83" threshold="196" />
      <horizontal>
        <add>
          <sin>
            <add>
              <time />
              <segment_id />
            </add>
          </sin>
          <mul>
            <lrf />
            <mul>
              <cos>
                <lrf />
              </cos>
              <cos>
                <mul>
                  <lrf />
                  <const value="1.963755453411435" />
                </mul>
              </cos>
            </mul>
          </mul>
        </add>
      </horizontal>
      <vertical>
        <add>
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
          <mul>
            <lrf />
            <add>
              <const value="1.0329288000898535" />
              <mul>
                <pi />
                <div>
                  <sub>
                    <adf />
                    <sin>
                      <adf />
                    </sin>
                  </sub>
                  <cos>
                    <time />
                  </cos>
                </div>
              </mul>
            </add>
          </mul>
        </add>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="7" fitness="73.01086232652645" generation="0" index="0" scene="corridor" terrain="smooth" map_seed="1" trial_seeds="349106752270147105">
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
  <entry stage="2" rank="8" fitness="70.57457400814297" generation="0" index="132" scene="corridor" terrain="smooth" map_seed="1" trial_seeds="349106752270147105">
    <genome version="2">
      <lrf orientation="251" range="208" threshold="185" />
      <horizontal>
        <sub>
          <sin>
            <add>
              <time />
              <segment_id />
            </add>
          </sin>
          <mul>
            <lrf />
            <add>
              <sin>
                <time />
              </sin>
              <cos>
                <div>
                  <pi />
                  <lrf />
                </div>
              </cos>
            </add>
          </mul>
        </sub>
      </horizontal>
      <vertical>
        <add>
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
          <mul>
            <lrf />
            <add>
              <sub>
                <segment_id />
                <lrf />
              </sub>
              <sub>
                <const value="1.2329533756244775" />
                <add>
                  <div>
                    <pi />
                    <sin>
                      <lrf />
                    </sin>
                  </div>
                  <cos>
                    <lrf />
                  </cos>
                </add>
              </sub>
            </add>
          </mul>
        </add>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="9" fitness="69.9681212956685" generation="0" index="32" scene="corridor" terrain="smooth" map_seed="1" trial_seeds="349106752270147105">
    <genome version="2">
      <lrf orientation="245" range="69" threshold="64" />
      <horizontal>
        <sub>
          <sin>
            <add>
              <time />
              <segment_id />
            </add>
          </sin>
          <mul>
            <lrf />
            <div>
              <cos>
                <lrf />
              </cos>
              <cos>
                <div>
                  <lrf />
                  <time />
                </div>
              </cos>
            </div>
          </mul>
        </sub>
      </horizontal>
      <vertical>
        <add>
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
          <mul>
            <lrf />
            <div>
              <const value="0.6311099558638258" />
              <add>
                <lrf />
                <sub>
                  <sin>
                    <pi />
                  </sin>
                  <mul>
                    <pi />
                    <segment_id />
                  </mul>
                </sub>
              </add>
            </div>
          </mul>
        </add>
      </vertical>
    </genome>
  </entry>
</hall_of_fame>
