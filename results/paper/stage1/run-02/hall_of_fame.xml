<?xml version="1.0" encoding="UTF-8"?>
<hall_of_fame version="1" size="10" aggregate="mean">
  <entry stage="1" rank="0" fitness="93.00693251483113" generation="7" index="1" scene="plain" terrain="smooth" map_seed="1" trial_seeds="6103384513474389625">
    <genome version="2">
      <lrf orientation="118" range="135" threshold="3" />
      <horizontal>
        <sin>
          <add>
            <sub>
              <pi />
              <segment_id />
            </sub>
            <sub>
              <pi />
              <time />
            </sub>
          </add>
        </sin>
      </horizontal>
      <vertical>
        <div>
          <sin>
            <sin>
              <mul>
                <pi />
                <pi />
              </mul>
            </sin>
          </sin>
          <sin>
            <sub>
              <add>
                <time />
                <adf />
              </add>
              <sub>
                <time />
                <adf />
              </sub>
            </sub>
          </sin>
        </div>
      </vertical>
    </genome>
  </entry>
  <entry stage="1" rank="1" fitness="61.37609892129797" generation="26" index="196" scene="plain" terrain="smooth" map_seed="1" trial_seeds="12948528155553617092">
    <genome version="2">
      <lrf orientation="231" range="102" threshold="123" />
      <horizontal>
        <sub>
          <sub>
            <pi />
            <segment_id />
          </sub>
          <sin>
            <sub>
              <pi />
              <segment_id />
            </sub>
          </sin>
        </sub>
      </horizontal>
      <vertical>
        <sub>
          <mul>
            <sin>
              <time />
            </sin>
            <div>
              <cos>
                <cos>
                  <time />
                </cos>
              </cos>
              <mul>
                <const value="0.848452301565771" />
                <mul>
                  <pi />
                  <pi />
                </mul>
              </mul>
            </div>
          </mul>
          <cos>
            <time />
          </cos>
        </sub>
      </vertical>
    </genome>
  </entry>
  <entry stage="1" rank="2" fitness="59.34603109814249" generation="6" index="24" scene="plain" terrain="smooth" map_seed="1" trial_seeds="3492045584639439284">
    <genome version="2">
      <lrf orientation="230" range="135" threshold="193" />
      <horizontal>
        <sin>
          <add>
            <sub>
              <pi />
              <segment_id />
            </sub>
            <cos>
              <time />
            </cos>
          </add>
        </sin>
      </horizontal>
      <vertical>
        <div>
          <div>
            <cos>
              <const value="1.8760263038332214" />
            </cos>
            <mul>
              <sin>
                <time />
              </sin>
              <sin>
                <segment_id />
              </sin>
            </mul>
          </div>
          <div>
            <div>
              <adf />
              <time />
            </div>
            <add>
              <const value="0.0652758100479065" />
              <time />
            </add>
          </div>
        </div>
      </vertical>
    </genome>
  </entry>
  <entry stage="1" rank="3" fitness="46.58493003366005" generation="15" index="86" scene="plain" terrain="smooth" map_seed="1" trial_seeds="17995146284441780741">
    <genome version="2">
      <lrf orientation="230" range="135" threshold="193" />
      <horizontal>
        <sin>
          <sin>
            <sub>
              <time />
              <const value="1.3146930961206857" />
            </sub>
          </sin>
        </sin>
      </horizontal>
      <vertical>
        <cos>
          <div>
            <segment_id />
            <sin>
              <segment_id />
            </sin>
          </div>
        </cos>
      </vertical>
    </genome>
  </entry>
  <entry stage="1" rank="4" fitness="46.12046971503398" generation="13" index="13" scene="plain" terrain="smooth" map_seed="1" trial_seeds="10790092201375326108">
    <genome version="2">
      <lrf orientation="230" range="135" threshold="193" />
      <horizontal>
        <sin>
          <cos>
            <time />
          </cos>
        </sin>
      </horizontal>
      <vertical>
        <div>
          <sin>
            <time />
          </sin>
          <div>
            <div>
              <sub>
                <const value="0.8781106794907514" />
                <segment_id />
              </sub>
              <div>
                <time />
                <time />
              </div>
            </div>
            <add>
              <const value="0.0652758100479065" />
              <time />
            </add>
          </div>
        </div>
      </vertical>
    </genome>
  </entry>
  <entry stage="1" rank="5" fitness="43.16377078954306" generation="17" index="151" scene="plain" terrain="smooth" map_seed="1" trial_seeds="8733320492283139838">
    <genome version="2">
      <lrf orientation="231" range="102" threshold="123" />
      <horizontal>
        <sin>
          <cos>
            <time />
          </cos>
        </sin>
      </horizontal>
      <vertical>
        <sub>
          <mul>
            <add>
              <sub>
                <sin>
                  <time />
                </sin>
                <sin>
                  <const value="0.5160189901395684" />
                </sin>
              </sub>
              <sin>
                <div>
                  <pi />
                  <time />
                </div>
              </sin>
            </add>
            <div>
              <cos>
                <mul>
                  <pi />
                  <pi />
                </mul>
              </cos>
              <mul>
                <cos>
                  <segment_id />
                </cos>
                <mul>
                  <pi />
                  <pi />
                </mul>
              </mul>
            </div>
          </mul>
          <cos>
            <time />
          </cos>
        </sub>
      </vertical>
    </genome>
  </entry>
  <entry stage="1" rank="6" fitness="42.74885888008426" generation="1" index="1" scene="plain" terrain="smooth" map_seed="1" trial_seeds="15981834421688285775">
    <genome version="2">
      <lrf orientation="118" range="135" threshold="3" />
      <horizontal>
        <sin>
          <add>
            <sub>
              <pi />
              <segment_id />
            </sub>
            <sub>
              <pi />
              <time />
            </sub>
          </add>
        </sin>
      </horizontal>
      <vertical>
        <div>
          <cos>
            <div>
              <adf />
              <adf />
            </div>
          </cos>
          <div>
            <sub>
              <const value="0.17774644281166485" />
              <adf />
            </sub>
            <cos>
              <pi />
            </cos>
          </div>
        </div>
      </vertical>
    </genome>
  </entry>
  <entry stage="1" rank="7" fitness="42.47868133092522" generation="16" index="105" scene="plain" terrain="smooth" map_seed="1" trial_seeds="7107236028970345154">
    <genome version="2">
      <lrf orientation="230" range="135" threshold="193" />
      <horizontal>
        <sin>
          <add>
            <sin>
              <add>
                <add>
                  <mul>
                    <const value="0.6193375210121428" />
                    <const value="0.4845838018833801" />
                  </mul>
                  <mul>
                    <segment_id />
                    <const value="1.9425997709254856" />
                  </mul>
                </add>
                <div>
                  <div>
                    <segment_id />
                    <cos>
                      <const value="1.8708974576383783" />
                    </cos>
                  </div>
                  <mul>
                    <time />
                    <const value="0.474745739168702" />
                  </mul>
                </div>
              </add>
            </sin>
            <sub>
              <pi />
              <time />
            </sub>
          </add>
        </sin>
      </horizontal>
      <vertical>
        <div>
          <sin>
            <time />
          </sin>
          <div>
            <div>
              <sub>
                <const value="0.8781106794907514" />
                <segment_id />
              </sub>
              <div>
                <sin>
                  <segment_id />
                </sin>
                <add>
                  <const value="0.0652758100479065" />
                  <time />
                </add>
              </div>
            </div>
            <div>
              <pi />
              <mul>
                <add>
                  <sub>
                    <sin>
                      <sin>
                        <mul>
                          <pi />
                          <pi />
                        </mul>
                      </sin>
                    </sin>
                    <cos>
                      <cos>
                        <sin>
                          <time />
                        </sin>
                      </cos>
                    </cos>
                  </sub>
                  <sin>
                    <div>
                      <pi />
                      <time />
                    </div>
                  </sin>
                </add>
                <cos>
                  <time />
                </cos>
              </mul>
            </div>
          </div>
        </div>
      </vertical>
    </genome>
  </entry>
  <entry stage="1" rank="8" fitness="41.327481076593784" generation="19" index="26" scene="plain" terrain="smooth" map_seed="1" trial_seeds="5320845949168749088">
    <genome version="2">
      <lrf orientation="231" range="102" threshold="123" />
      <horizontal>
        <cos>
          <time />
        </cos>
      </horizontal>
      <vertical>
        <sub>
          <mul>
            <add>
              <sub>
                <sin>
                  <time />
                </sin>
                <sin>
                  <const value="0.5160189901395684" />
                </sin>
              </sub>
              <sin>
                <div>
                  <pi />
                  <time />
                </div>
              </sin>
            </add>
            <div>
              <cos>
                <mul>
                  <pi />
                  <pi />
                </mul>
              </cos>
              <add>
                <mul>
                  <const value="1.8245130231597129" />
                  <sin>
                    <div>
                      <pi />
                      <time />
                    </div>
                  </sin>
                </mul>
                <time />
              </add>
            </div>
          </mul>
          <cos>
            <time />
          </cos>
        </sub>
      </vertical>
    </genome>
  </entry>
  <entry stage="1" rank="9" fitness="40.492289562743785" generation="6" index="145" scene="plain" terrain="smooth" map_seed="1" trial_seeds="3492045584639439284">
    <genome version="2">
      <lrf orientation="244" range="96" threshold="189" />
      <horizontal>
        <sub>
          <cos>
            <sin>
              <sin>
                <segment_id />
              </sin>
            </sin>
          </cos>
          <cos>
            <sin>
              <cos>
                <cos>
                  <add>
                    <div>
                      <cos>
                        <const value="0.10198904027448763" />
                      </cos>
                      <add>
                        <add>
                          <const value="1.5804305996828174" />
                          <pi />
                        </add>
                        <time />
                      </add>
                    </div>
                    <add>
                      <time />
                      <time />
                    </add>
                  </add>
                </cos>
              </cos>
            </sin>
          </cos>
        </sub>
      </horizontal>
      <vertical>
        <div>
          <sin>
            <sin>
              <mul>
                <pi />
                <pi />
              </mul>
            </sin>
          </sin>
          <sin>
            <sub>
              <add>
                <time />
                <adf />
              </add>
              <sub>
                <time />
                <adf />
              </sub>
            </sub>
          </sin>
        </div>
      </vertical>
    </genome>
  </entry>
</hall_of_fame>
