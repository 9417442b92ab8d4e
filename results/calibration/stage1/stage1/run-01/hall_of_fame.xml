<?xml version="1.0" encoding="UTF-8"?>
<hall_of_fame version="1" size="10" aggregate="mean">
  <entry stage="2" rank="0" fitness="264.8928890824978" generation="0" index="0" scene="corridor" terrain="smooth" map_seed="1" trial_seeds="1106176446865245431">
    <genome version="2">
      <lrf orientation="53" range="173" threshold="231" />
      <horizontal>
        <sub>
          <sin>
            <sub>
              <segment_id />
              <add>
                <sub>
                  <sub>
                    <cos>
                      <sin>
                        <const value="1.8200111786423459" />
                      </sin>
                    </cos>
                    <sub>
                      <pi />
                      <pi />
                    </sub>
                  </sub>
                  <div>
                    <cos>
                      <sin>
                        <const value="1.8200111786423459" />
                      </sin>
                    </cos>
                    <pi />
                  </div>
                </sub>
                <time />
              </add>
            </sub>
          </sin>
          <sub>
            <pi />
            <pi />
          </sub>
        </sub>
      </horizontal>
      <vertical>
        <sin>
          <adf />
        </sin>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="1" fitness="141.10233678099195" generation="0" index="2" scene="corridor" terrain="smooth" map_seed="1" trial_seeds="1106176446865245431">
    <genome version="2">
      <lrf orientation="53" range="173" threshold="231" />
      <horizontal>
        <sin>
          <sub>
            <segment_id />
            <add>
              <sub>
                <sub>
                  <sin>
                    <const value="1.8482738058968309" />
                  </sin>
                  <sub>
                    <pi />
                    <pi />
                  </sub>
                </sub>
                <div>
                  <sin>
                    <const value="1.8200111786423459" />
                  </sin>
                  <pi />
                </div>
              </sub>
              <time />
            </add>
          </sub>
        </sin>
      </horizontal>
      <vertical>
        <sin>
          <adf />
        </sin>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="2" fitness="41.82702697051915" generation="0" index="163" scene="corridor" terrain="smooth" map_seed="1" trial_seeds="1106176446865245431">
    <genome version="2">
      <lrf orientation="120" range="117" threshold="211" />
      <horizontal>
        <sub>
          <cos>
            <sub>
              <div>
                <lrf />
                <lrf />
              </div>
              <sin>
                <pi />
              </sin>
            </sub>
          </cos>
          <mul>
            <sin>
              <cos>
                <const value="1.8962271680629346" />
              </cos>
            </sin>
            <sin>
              <sin>
                <time />
              </sin>
            </sin>
          </mul>
        </sub>
      </horizontal>
      <vertical>
        <div>
          <sub>
            <cos>
              <sub>
                <segment_id />
                <time />
              </sub>
            </cos>
            <sin>
              <sub>
                <const value="1.9372806949789245" />
                <const value="1.2157992215880387" />
              </sub>
            </sin>
          </sub>
          <sin>
            <mul>
              <sin>
                <const value="0.0294029175235746" />
              </sin>
              <sub>
                <pi />
                <const value="1.1819385629454857" />
              </sub>
            </mul>
          </sin>
        </div>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="3" fitness="32.55953925858243" generation="0" index="168" scene="corridor" terrain="smooth" map_seed="1" trial_seeds="1106176446865245431">
    <genome version="2">
      <lrf orientation="171" range="99" threshold="21" />
      <horizontal>
        <cos>
          <sub>
            <sub>
              <time />
              <mul>
                <time />
                <const value="0.6139477825381559" />
              </mul>
            </sub>
            <sub>
              <cos>
                <time />
              </cos>
              <time />
            </sub>
          </sub>
        </cos>
      </horizontal>
      <vertical>
        <sub>
          <sin>
            <segment_id />
          </sin>
          <sin>
            <time />
          </sin>
        </sub>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="4" fitness="30.189602107774636" generation="0" index="74" scene="corridor" terrain="smooth" map_seed="1" trial_seeds="1106176446865245431">
    <genome version="2">
      <lrf orientation="18" range="87" threshold="249" />
      <horizontal>
        <sin>
          <sub>
            <add>
              <cos>
                <cos>
                  <time />
                </cos>
              </cos>
              <add>
                <mul>
                  <time />
                  <lrf />
                </mul>
                <sin>
                  <time />
                </sin>
              </add>
            </add>
            <div>
              <sub>
                <mul>
                  <pi />
                  <segment_id />
                </mul>
                <add>
                  <const value="0.892856865902991" />
                  <pi />
                </add>
              </sub>
              <add>
                <add>
                  <pi />
                  <segment_id />
                </add>
                <add>
                  <time />
                  <pi />
                </add>
              </add>
            </div>
          </sub>
        </sin>
      </horizontal>
      <vertical>
        <sub>
          <sin>
            <cos>
              <div>
                <div>
                  <time />
                  <adf />
                </div>
                <mul>
                  <segment_id />
                  <const value="1.753363637291225" />
                </mul>
              </div>
            </cos>
          </sin>
          <add>
            <sin>
              <add>
                <sub>
                  <time />
                  <lrf />
                </sub>
                <mul>
                  <segment_id />
                  <segment_id />
                </mul>
              </add>
            </sin>
            <mul>
              <add>
                <sub>
                  <const value="0.2900573464477263" />
                  <const value="0.0423927801664532" />
                </sub>
                <sin>
                  <time />
                </sin>
              </add>
              <div>
                <add>
                  <segment_id />
                  <lrf />
                </add>
                <cos>
                  <const value="1.3296702495776733" />
                </cos>
              </div>
            </mul>
          </add>
        </sub>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="5" fitness="29.40862355299056" generation="0" index="69" scene="corridor" terrain="smooth" map_seed="1" trial_seeds="1106176446865245431">
    <genome version="2">
      <lrf orientation="167" range="147" threshold="58" />
      <horizontal>
        <add>
          <div>
            <mul>
              <mul>
                <pi />
                <sub>
                  <time />
                  <const value="1.2621628383022343" />
                </sub>
              </mul>
              <sin>
                <pi />
              </sin>
            </mul>
            <segment_id />
          </div>
          <sin>
            <div>
              <time />
              <cos>
                <sub>
                  <segment_id />
                  <segment_id />
                </sub>
              </cos>
            </div>
          </sin>
        </add>
      </horizontal>
      <vertical>
        <sin>
          <adf />
        </sin>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="6" fitness="28.782648020146002" generation="0" index="93" scene="corridor" terrain="smooth" map_seed="1" trial_seeds="1106176446865245431">
    <genome version="2">
      <lrf orientation="34" range="75" threshold="119" />
      <horizontal>
        <cos>
          <add>
            <cos>
              <add>
                <segment_id />
                <segment_id />
              </add>
            </cos>
            <cos>
              <mul>
                <time />
                <lrf />
              </mul>
            </cos>
          </add>
        </cos>
      </horizontal>
      <vertical>
        <add>
          <sin>
            <sub>
              <cos>
                <adf />
              </cos>
              <sin>
                <pi />
              </sin>
            </sub>
          </sin>
          <sin>
            <div>
              <div>
                <adf />
                <lrf />
              </div>
              <cos>
                <time />
              </cos>
            </div>
          </sin>
        </add>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="7" fitness="26.681063022194387" generation="0" index="114" scene="corridor" terrain="smooth" map_seed="1" trial_seeds="1106176446865245431">
    <genome version="2">
      <lrf orientation="59" range="39" threshold="58" />
      <horizontal>
        <mul>
          <sin>
            <add>
              <sub>
                <sub>
                  <time />
                  <segment_id />
                </sub>
                <add>
                  <const value="0.9948336951252463" />
                  <pi />
                </add>
              </sub>
              <sub>
                <div>
                  <time />
                  <lrf />
                </div>
                <div>
                  <lrf />
                  <time />
                </div>
              </sub>
            </add>
          </sin>
          <sub>
            <sub>
              <add>
                <add>
                  <const value="1.7502236694812172" />
                  <time />
                </add>
                <sub>
                  <lrf />
                  <pi />
                </sub>
              </add>
              <div>
                <sub>
                  <pi />
                  <const value="0.9756392199752986" />
                </sub>
                <div>
                  <const value="0.867807541301191" />
                  <segment_id />
                </div>
              </div>
            </sub>
            <cos>
              <sin>
                <div>
                  <time />
                  <lrf />
                </div>
              </sin>
            </cos>
          </sub>
        </mul>
      </horizontal>
      <vertical>
        <cos>
          <sub>
            <sub>
              <sin>
                <sub>
                  <lrf />
                  <const value="1.07882587957486" />
                </sub>
              </sin>
              <cos>
                <sub>
                  <pi />
                  <const value="0.15478024094260023" />
                </sub>
              </cos>
            </sub>
            <cos>
              <sub>
                <add>
                  <pi />
                  <segment_id />
                </add>
                <sin>
                  <segment_id />
                </sin>
              </sub>
            </cos>
          </sub>
        </cos>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="8" fitness="25.056535094174546" generation="0" index="64" scene="corridor" terrain="smooth" map_seed="1" trial_seeds="1106176446865245431">
    <genome version="2">
      <lrf orientation="4" range="92" threshold="106" />
      <horizontal>
        <div>
          <mul>
            <cos>
              <sin>
                <add>
                  <lrf />
                  <const value="1.015554013569259" />
                </add>
              </sin>
            </cos>
            <add>
              <mul>
                <div>
                  <segment_id />
                  <pi />
                </div>
                <div>
                  <lrf />
                  <pi />
                </div>
              </mul>
              <mul>
                <add>
                  <time />
                  <time />
                </add>
                <mul>
                  <const value="1.3752114664991286" />
                  <pi />
                </mul>
              </mul>
            </add>
          </mul>
          <sin>
            <add>
              <cos>
                <sub>
                  <time />
                  <lrf />
                </sub>
              </cos>
              <sin>
                <sub>
                  <time />
                  <pi />
                </sub>
              </sin>
            </add>
          </sin>
        </div>
      </horizontal>
      <vertical>
        <cos>
          <sub>
            <add>
              <div>
                <sub>
                  <segment_id />
                  <adf />
                </sub>
                <cos>
                  <time />
                </cos>
              </div>
              <sub>
                <add>
                  <lrf />
                  <time />
                </add>
                <div>
                  <pi />
                  <time />
                </div>
              </sub>
            </add>
            <cos>
              <cos>
                <add>
                  <segment_id />
                  <adf />
                </add>
              </cos>
            </cos>
          </sub>
        </cos>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="9" fitness="23.822001920508708" generation="0" index="123" scene="corridor" terrain="smooth" map_seed="1" trial_seeds="1106176446865245431">
    <genome version="2">
      <lrf orientation="246" range="182" threshold="169" />
      <horizontal>
        <sub>
          <mul>
            <sub>
              <sub>
                <lrf />
                <time />
              </sub>
              <sin>
                <lrf />
              </sin>
            </sub>
            <div>
              <div>
                <lrf />
                <pi />
              </div>
              <sin>
                <segment_id />
              </sin>
            </div>
          </mul>
          <mul>
            <sub>
              <cos>
                <pi />
              </cos>
              <sub>
                <lrf />
                <const value="1.563661497944852" />
              </sub>
            </sub>
            <sin>
              <mul>
                <segment_id />
                <pi />
              </mul>
            </sin>
          </mul>
        </sub>
      </horizontal>
      <vertical>
        <sin>
          <mul>
            <div>
              <div>
                <pi />
                <const value="0.7474842068230816" />
              </div>
              <cos>
                <time />
              </cos>
            </div>
            <cos>
              <cos>
                <time />
              </cos>
            </cos>
          </mul>
        </sin>
      </vertical>
    </genome>
  </entry>
  <entry stage="1" rank="0" fitness="362.87621436035494" generation="35" index="29" scene="plain" terrain="smooth" map_seed="1" trial_seeds="8560576824443605849">
    <genome version="2">
      <lrf orientation="53" range="173" threshold="231" />
      <horizontal>
        <sub>
          <sin>
            <sub>
              <segment_id />
              <add>
                <sub>
                  <sub>
                    <sin>
                      <pi />
                    </sin>
                    <add>
                      <pi />
                      <sin>
                        <pi />
                      </sin>
                    </add>
                  </sub>
                  <add>
                    <const value="1.8482738058968309" />
                    <sub>
                      <sub>
                        <pi />
                        <pi />
                      </sub>
                      <sin>
                        <const value="1.8200111786423459" />
                      </sin>
                    </sub>
                  </add>
                </sub>
                <time />
              </add>
            </sub>
          </sin>
          <sin>
            <pi />
          </sin>
        </sub>
      </horizontal>
      <vertical>
        <add>
          <sin>
            <add>
              <sub>
                <time />
                <segment_id />
              </sub>
              <sin>
                <pi />
              </sin>
            </add>
          </sin>
          <adf />
        </add>
      </vertical>
    </genome>
  </entry>
  <entry stage="1" rank="1" fitness="354.04269798693093" generation="37" index="1" scene="plain" terrain="smooth" map_seed="1" trial_seeds="15398364128265008643">
    <genome version="2">
      <lrf orientation="53" range="173" threshold="231" />
      <horizontal>
        <sub>
          <sin>
            <sub>
              <segment_id />
              <add>
                <sub>
                  <sub>
                    <sin>
                      <pi />
                    </sin>
                    <add>
                      <pi />
                      <sin>
                        <pi />
                      </sin>
                    </add>
                  </sub>
                  <add>
                    <const value="1.8482738058968309" />
                    <sub>
                      <sub>
                        <pi />
                        <pi />
                      </sub>
                      <sin>
                        <const value="1.8200111786423459" />
                      </sin>
                    </sub>
                  </add>
                </sub>
                <time />
              </add>
            </sub>
          </sin>
          <sub>
            <pi />
            <pi />
          </sub>
        </sub>
      </horizontal>
      <vertical>
        <add>
          <sin>
            <sin>
              <add>
                <sub>
                  <time />
                  <segment_id />
                </sub>
                <sin>
                  <pi />
                </sin>
              </add>
            </sin>
          </sin>
          <adf />
        </add>
      </vertical>
    </genome>
  </entry>
  <entry stage="1" rank="2" fitness="349.8242044182099" generation="20" index="1" scene="plain" terrain="smooth" map_seed="1" trial_seeds="182450514913960579">
    <genome version="2">
      <lrf orientation="53" range="173" threshold="231" />
      <horizontal>
        <sub>
          <sin>
            <sub>
              <segment_id />
              <add>
                <sub>
                  <sub>
                    <sin>
                      <pi />
                    </sin>
                    <sub>
                      <pi />
                      <pi />
                    </sub>
                  </sub>
                  <div>
                    <cos>
                      <pi />
                    </cos>
                    <pi />
                  </div>
                </sub>
                <time />
              </add>
            </sub>
          </sin>
          <sub>
            <pi />
            <pi />
          </sub>
        </sub>
      </horizontal>
      <vertical>
        <sin>
          <adf />
        </sin>
      </vertical>
    </genome>
  </entry>
  <entry stage="1" rank="3" fitness="344.41739656390854" generation="22" index="3" scene="plain" terrain="smooth" map_seed="1" trial_seeds="15677475612955884823">
    <genome version="2">
      <lrf orientation="53" range="173" threshold="231" />
      <horizontal>
        <sub>
          <sin>
            <sub>
              <segment_id />
              <add>
                <sub>
                  <sub>
                    <sin>
                      <pi />
                    </sin>
                    <add>
                      <pi />
                      <sin>
                        <pi />
                      </sin>
                    </add>
                  </sub>
                  <add>
                    <const value="1.8482738058968309" />
                    <sin>
                      <const value="1.8200111786423459" />
                    </sin>
                  </add>
                </sub>
                <time />
              </add>
            </sub>
          </sin>
          <sub>
            <pi />
            <pi />
          </sub>
        </sub>
      </horizontal>
      <vertical>
        <sin>
          <adf />
        </sin>
      </vertical>
    </genome>
  </entry>
  <entry stage="1" rank="4" fitness="341.40183186958933" generation="19" index="1" scene="plain" terrain="smooth" map_seed="1" trial_seeds="6411869381652323444">
    <genome version="2">
      <lrf orientation="53" range="173" threshold="231" />
      <horizontal>
        <sub>
          <sin>
            <sub>
              <segment_id />
              <add>
                <sub>
                  <sub>
                    <sin>
                      <pi />
                    </sin>
                    <add>
                      <pi />
                      <sin>
                        <pi />
                      </sin>
                    </add>
                  </sub>
                  <div>
                    <cos>
                      <pi />
                    </cos>
                    <pi />
                  </div>
                </sub>
                <time />
              </add>
            </sub>
          </sin>
          <sub>
            <pi />
            <pi />
          </sub>
        </sub>
      </horizontal>
      <vertical>
        <sin>
          <adf />
        </sin>
      </vertical>
    </genome>
  </entry>
  <entry stage="1" rank="5" fitness="311.6209556256908" generation="25" index="0" scene="plain" terrain="smooth" map_seed="1" trial_seeds="14195147219813617287">
    <genome version="2">
      <lrf orientation="53" range="173" threshold="231" />
      <horizontal>
        <sub>
          <sin>
            <sub>
              <segment_id />
              <add>
                <sub>
                  <sub>
                    <sin>
                      <pi />
                    </sin>
                    <add>
                      <pi />
                      <sin>
                        <pi />
                      </sin>
                    </add>
                  </sub>
                  <add>
                    <const value="1.8482738058968309" />
                    <sub>
                      <sub>
                        <sin>
                          <pi />
                        </sin>
                        <add>
                          <pi />
                          <sin>
                            <pi />
                          </sin>
                        </add>
                      </sub>
                      <add>
                        <const value="1.8482738058968309" />
                        <div>
                          <cos>
                            <pi />
                          </cos>
                          <time />
                        </div>
                      </add>
                    </sub>
                  </add>
                </sub>
                <time />
              </add>
            </sub>
          </sin>
          <sub>
            <pi />
            <pi />
          </sub>
        </sub>
      </horizontal>
      <vertical>
        <sin>
          <adf />
        </sin>
      </vertical>
    </genome>
  </entry>
  <entry stage="1" rank="6" fitness="311.5482598067889" generation="37" index="2" scene="plain" terrain="smooth" map_seed="1" trial_seeds="15398364128265008643">
    <genome version="2">
      <lrf orientation="53" range="173" threshold="231" />
      <horizontal>
        <sin>
          <sub>
            <segment_id />
            <add>
              <sub>
                <sub>
                  <sin>
                    <const value="1.8482738058968309" />
                  </sin>
                  <sub>
                    <pi />
                    <pi />
                  </sub>
                </sub>
                <div>
                  <sin>
                    <const value="1.8200111786423459" />
                  </sin>
                  <pi />
                </div>
              </sub>
              <time />
            </add>
          </sub>
        </sin>
      </horizontal>
      <vertical>
        <sin>
          <adf />
        </sin>
      </vertical>
    </genome>
  </entry>
  <entry stage="1" rank="7" fitness="307.7185138929163" generation="39" index="1" scene="plain" terrain="smooth" map_seed="1" trial_seeds="17320714215213131108">
    <genome version="2">
      <lrf orientation="53" range="173" threshold="231" />
      <horizontal>
        <sub>
          <sin>
            <sub>
              <segment_id />
              <add>
                <sub>
                  <sub>
                    <cos>
                      <sin>
                        <const value="1.8200111786423459" />
                      </sin>
                    </cos>
                    <sub>
                      <pi />
                      <pi />
                    </sub>
                  </sub>
                  <div>
                    <cos>
                      <sin>
                        <const value="1.8200111786423459" />
                      </sin>
                    </cos>
                    <pi />
                  </div>
                </sub>
                <time />
              </add>
            </sub>
          </sin>
          <sub>
            <pi />
            <pi />
          </sub>
        </sub>
      </horizontal>
      <vertical>
        <sin>
          <adf />
        </sin>
      </vertical>
    </genome>
  </entry>
  <entry stage="1" rank="8" fitness="305.6436680641818" generation="38" index="41" scene="plain" terrain="smooth" map_seed="1" trial_seeds="11337605868980572456">
    <genome version="2">
      <lrf orientation="53" range="173" threshold="231" />
      <horizontal>
        <sin>
          <sub>
            <segment_id />
            <add>
              <sub>
                <sub>
                  <sin>
                    <const value="1.8482738058968309" />
                  </sin>
                  <cos>
                    <pi />
                  </cos>
                </sub>
                <cos>
                  <pi />
                </cos>
              </sub>
              <time />
            </add>
          </sub>
        </sin>
      </horizontal>
      <vertical>
        <sin>
          <adf />
        </sin>
      </vertical>
    </genome>
  </entry>
  <entry stage="1" rank="9" fitness="295.0424246285294" generation="25" index="90" scene="plain" terrain="smooth" map_seed="1" trial_seeds="14195147219813617287">
    <genome version="2">
      <lrf orientation="53" range="173" threshold="231" />
      <horizontal>
        <sub>
          <sin>
            <sub>
              <segment_id />
              <add>
                <sub>
                  <sub>
                    <sin>
                      <pi />
                    </sin>
                    <sub>
                      <pi />
                      <pi />
                    </sub>
                  </sub>
                  <div>
                    <cos>
                      <cos>
                        <pi />
                      </cos>
                    </cos>
                    <pi />
                  </div>
                </sub>
                <time />
              </add>
            </sub>
          </sin>
          <sub>
            <pi />
            <pi />
          </sub>
        </sub>
      </horizontal>
      <vertical>
        <sin>
          <adf />
        </sin>
      </vertical>
    </genome>
  </entry>
</hall_of_fame>
