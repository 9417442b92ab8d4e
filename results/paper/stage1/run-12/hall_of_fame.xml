<?xml version="1.0" encoding="UTF-8"?>
<hall_of_fame version="1" size="10" aggregate="mean">
  <entry stage="1" rank="0" fitness="258.2858274947168" generation="4" index="180" scene="plain" terrain="smooth" map_seed="1" trial_seeds="7792126815022670964">
    <genome version="2">
      <lrf orientation="232" range="56" threshold="70" />
      <horizontal>
        <sin>
          <add>
            <sub>
              <const value="1.5341414637968127" />
              <time />
            </sub>
            <add>
              <segment_id />
              <const value="0.8758694238300266" />
            </add>
          </add>
        </sin>
      </horizontal>
      <vertical>
        <sin>
          <sub>
            <pi />
            <adf />
          </sub>
        </sin>
      </vertical>
    </genome>
  </entry>
  <entry stage="1" rank="1" fitness="155.11613794890442" generation="15" index="1" scene="plain" terrain="smooth" map_seed="1" trial_seeds="16754735864126615800">
    <genome version="2">
      <lrf orientation="173" range="205" threshold="177" />
      <horizontal>
        <sin>
          <sin>
            <add>
              <sin>
                <sub>
                  <sub>
                    <add>
                      <add>
                        <pi />
                        <pi />
                      </add>
                      <div>
                        <const value="0.9726902405091462" />
                        <time />
                      </div>
                    </add>
                    <sub>
                      <cos>
                        <const value="1.458013153017467" />
                      </cos>
                      <sub>
                        <time />
                        <time />
                      </sub>
                    </sub>
                  </sub>
                  <sub>
                    <time />
                    <time />
                  </sub>
                </sub>
              </sin>
              <add>
                <cos>
                  <const value="1.4969459546248012" />
                </cos>
                <sub>
                  <sin>
                    <sin>
                      <add>
                        <sin>
                          <cos>
                            <const value="1.2275271904420995" />
                          </cos>
                        </sin>
                        <mul>
                          <pi />
                          <pi />
                        </mul>
                      </add>
                    </sin>
                  </sin>
                  <add>
                    <sub>
                      <const value="0.5453645188223102" />
                      <const value="0.9531809416528079" />
                    </sub>
                    <sub>
                      <time />
                      <segment_id />
                    </sub>
                  </add>
                </sub>
              </add>
            </add>
          </sin>
        </sin>
      </horizontal>
      <vertical>
        <add>
          <div>
            <pi />
            <adf />
          </div>
          <cos>
            <time />
          </cos>
        </add>
      </vertical>
    </genome>
  </entry>
  <entry stage="1" rank="2" fitness="147.28763239383568" generation="23" index="1" scene="plain" terrain="smooth" map_seed="1" trial_seeds="16403038254934054673">
    <genome version="2">
      <lrf orientation="173" range="205" threshold="177" />
      <horizontal>
        <sin>
          <sin>
            <add>
              <sin>
                <cos>
                  <const value="1.2275271904420995" />
                </cos>
              </sin>
              <add>
                <sub>
                  <pi />
                  <pi />
                </sub>
                <sub>
                  <sin>
                    <sin>
                      <add>
                        <sin>
                          <const value="1.2275271904420995" />
                        </sin>
                        <mul>
                          <pi />
                          <pi />
                        </mul>
                      </add>
                    </sin>
                  </sin>
                  <add>
                    <sub>
                      <const value="0.5453645188223102" />
                      <const value="0.9531809416528079" />
                    </sub>
                    <sub>
                      <time />
                      <segment_id />
                    </sub>
                  </add>
                </sub>
              </add>
            </add>
          </sin>
        </sin>
      </horizontal>
      <vertical>
        <add>
          <div>
            <pi />
            <adf />
          </div>
          <cos>
            <mul>
              <cos>
                <pi />
              </cos>
              <cos>
                <cos>
                  <add>
                    <const value="0.6750564866121467" />
                    <time />
                  </add>
                </cos>
              </cos>
            </mul>
          </cos>
        </add>
      </vertical>
    </genome>
  </entry>
  <entry stage="1" rank="3" fitness="147.28763239383568" generation="23" index="25" scene="plain" terrain="smooth" map_seed="1" trial_seeds="16403038254934054673">
    <genome version="2">
      <lrf orientation="173" range="205" threshold="177" />
      <horizontal>
        <sin>
          <sin>
            <add>
              <sin>
                <cos>
                  <const value="1.2275271904420995" />
                </cos>
              </sin>
              <add>
                <sub>
                  <pi />
                  <pi />
                </sub>
                <sub>
                  <sin>
                    <sin>
                      <add>
                        <sin>
                          <const value="1.2275271904420995" />
                        </sin>
                        <mul>
                          <pi />
                          <pi />
                        </mul>
                      </add>
                    </sin>
                  </sin>
                  <add>
                    <sub>
                      <const value="0.5453645188223102" />
                      <const value="0.9531809416528079" />
                    </sub>
                    <sub>
                      <time />
                      <segment_id />
                    </sub>
                  </add>
                </sub>
              </add>
            </add>
          </sin>
        </sin>
      </horizontal>
      <vertical>
        <add>
          <div>
            <pi />
            <adf />
          </div>
          <cos>
            <mul>
              <cos>
                <time />
              </cos>
              <cos>
                <cos>
                  <add>
                    <const value="0.6750564866121467" />
                    <time />
                  </add>
                </cos>
              </cos>
            </mul>
          </cos>
        </add>
      </vertical>
    </genome>
  </entry>
  <entry stage="1" rank="4" fitness="147.17315463466778" generation="25" index="143" scene="plain" terrain="smooth" map_seed="1" trial_seeds="10247235340396787627">
    <genome version="2">
      <lrf orientation="173" range="205" threshold="177" />
      <horizontal>
        <sin>
          <sin>
            <add>
              <sin>
                <pi />
              </sin>
              <add>
                <sub>
                  <pi />
                  <pi />
                </sub>
                <sub>
                  <sin>
                    <sub>
                      <div>
                        <time />
                        <const value="1.192484262998166" />
                      </div>
                      <time />
                    </sub>
                  </sin>
                  <add>
                    <sub>
                      <const value="0.5453645188223102" />
                      <const value="0.9531809416528079" />
                    </sub>
                    <sub>
                      <time />
                      <segment_id />
                    </sub>
                  </add>
                </sub>
              </add>
            </add>
          </sin>
        </sin>
      </horizontal>
      <vertical>
        <add>
          <div>
            <pi />
            <adf />
          </div>
          <mul>
            <sub>
              <cos>
                <time />
              </cos>
              <pi />
            </sub>
            <adf />
          </mul>
        </add>
      </vertical>
    </genome>
  </entry>
  <entry stage="1" rank="5" fitness="137.59515691823742" generation="21" index="35" scene="plain" terrain="smooth" map_seed="1" trial_seeds="5681822411143068213">
    <genome version="2">
      <lrf orientation="173" range="205" threshold="177" />
      <horizontal>
        <sin>
          <sin>
            <add>
              <sin>
                <cos>
                  <const value="1.4969459546248012" />
                </cos>
              </sin>
              <add>
                <sub>
                  <pi />
                  <pi />
                </sub>
                <sub>
                  <sin>
                    <sin>
                      <add>
                        <sin>
                          <const value="1.2275271904420995" />
                        </sin>
                        <mul>
                          <pi />
                          <pi />
                        </mul>
                      </add>
                    </sin>
                  </sin>
                  <add>
                    <sub>
                      <const value="0.5453645188223102" />
                      <const value="0.9531809416528079" />
                    </sub>
                    <sub>
                      <time />
                      <segment_id />
                    </sub>
                  </add>
                </sub>
              </add>
            </add>
          </sin>
        </sin>
      </horizontal>
      <vertical>
        <add>
          <div>
            <pi />
            <adf />
          </div>
          <add>
            <cos>
              <pi />
            </cos>
            <sin>
              <cos>
                <add>
                  <cos>
                    <pi />
                  </cos>
                  <sin>
                    <sin>
                      <sin>
                        <mul>
                          <cos>
                            <time />
                          </cos>
                          <add>
                            <time />
                            <segment_id />
                          </add>
                        </mul>
                      </sin>
                    </sin>
                  </sin>
                </add>
              </cos>
            </sin>
          </add>
        </add>
      </vertical>
    </genome>
  </entry>
  <entry stage="1" rank="6" fitness="136.2409720695626" generation="31" index="0" scene="plain" terrain="smooth" map_seed="1" trial_seeds="7925770813271535979">
    <genome version="2">
      <lrf orientation="173" range="205" threshold="177" />
      <horizontal>
        <sin>
          <sin>
            <add>
              <sin>
                <cos>
                  <const value="1.2275271904420995" />
                </cos>
              </sin>
              <add>
                <sub>
                  <pi />
                  <pi />
                </sub>
                <sub>
                  <sin>
                    <sub>
                      <pi />
                      <pi />
                    </sub>
                  </sin>
                  <add>
                    <sub>
                      <const value="0.5453645188223102" />
                      <const value="0.9531809416528079" />
                    </sub>
                    <sub>
                      <time />
                      <segment_id />
                    </sub>
                  </add>
                </sub>
              </add>
            </add>
          </sin>
        </sin>
      </horizontal>
      <vertical>
        <add>
          <div>
            <pi />
            <adf />
          </div>
          <cos>
            <cos>
              <segment_id />
            </cos>
          </cos>
        </add>
      </vertical>
    </genome>
  </entry>
  <entry stage="1" rank="7" fitness="136.2409720695626" generation="31" index="97" scene="plain" terrain="smooth" map_seed="1" trial_seeds="7925770813271535979">
    <genome version="2">
      <lrf orientation="173" range="205" threshold="177" />
      <horizontal>
        <sin>
          <sin>
            <add>
              <sin>
                <cos>
                  <const value="1.2275271904420995" />
                </cos>
              </sin>
              <add>
                <sub>
                  <pi />
                  <pi />
                </sub>
                <sub>
                  <sin>
                    <sub>
                      <pi />
                      <pi />
                    </sub>
                  </sin>
                  <add>
                    <sub>
                      <const value="0.5453645188223102" />
                      <const value="0.9531809416528079" />
                    </sub>
                    <sub>
                      <time />
                      <segment_id />
                    </sub>
                  </add>
                </sub>
              </add>
            </add>
          </sin>
        </sin>
      </horizontal>
      <vertical>
        <add>
          <div>
            <pi />
            <adf />
          </div>
          <cos>
            <add>
              <div>
                <pi />
                <adf />
              </div>
              <cos>
                <cos>
                  <segment_id />
                </cos>
              </cos>
            </add>
          </cos>
        </add>
      </vertical>
    </genome>
  </entry>
  <entry stage="1" rank="8" fitness="132.39529179051988" generation="25" index="0" scene="plain" terrain="smooth" map_seed="1" trial_seeds="10247235340396787627">
    <genome version="2">
      <lrf orientation="173" range="205" threshold="177" />
      <horizontal>
        <sin>
          <sin>
            <add>
              <sin>
                <cos>
                  <const value="1.2275271904420995" />
                </cos>
              </sin>
              <add>
                <sub>
                  <pi />
                  <pi />
                </sub>
                <sub>
                  <sin>
                    <sin>
                      <add>
                        <sin>
                          <const value="1.2275271904420995" />
                        </sin>
                        <mul>
                          <pi />
                          <pi />
                        </mul>
                      </add>
                    </sin>
                  </sin>
                  <add>
                    <sub>
                      <const value="0.5453645188223102" />
                      <const value="0.9531809416528079" />
                    </sub>
                    <sub>
                      <time />
                      <segment_id />
                    </sub>
                  </add>
                </sub>
              </add>
            </add>
          </sin>
        </sin>
      </horizontal>
      <vertical>
        <add>
          <div>
            <pi />
            <adf />
          </div>
          <mul>
            <sub>
              <cos>
                <time />
              </cos>
              <pi />
            </sub>
            <adf />
          </mul>
        </add>
      </vertical>
    </genome>
  </entry>
  <entry stage="1" rank="9" fitness="130.0774809155097" generation="31" index="22" scene="plain" terrain="smooth" map_seed="1" trial_seeds="7925770813271535979">
    <genome version="2">
      <lrf orientation="173" range="205" threshold="177" />
      <horizontal>
        <sin>
          <sin>
            <add>
              <sin>
                <cos>
                  <const value="1.2275271904420995" />
                </cos>
              </sin>
              <add>
                <sub>
                  <pi />
                  <pi />
                </sub>
                <sub>
                  <sin>
                    <sin>
                      <add>
                        <sin>
                          <const value="1.2275271904420995" />
                        </sin>
                        <mul>
                          <pi />
                          <pi />
                        </mul>
                      </add>
                    </sin>
                  </sin>
                  <add>
                    <sub>
                      <const value="0.5453645188223102" />
                      <const value="0.9531809416528079" />
                    </sub>
                    <sub>
                      <time />
                      <segment_id />
                    </sub>
                  </add>
                </sub>
              </add>
            </add>
          </sin>
        </sin>
      </horizontal>
      <vertical>
        <add>
          <div>
            <pi />
            <adf />
          </div>
          <cos>
            <sub>
              <cos>
                <sub>
                  <add>
                    <div>
                      <time />
                      <cos>
                        <sub>
                          <div>
                            <pi />
                            <pi />
                          </div>
                          <div>
                            <pi />
                            <pi />
                          </div>
                        </sub>
                      </cos>
                    </div>
                    <cos>
                      <div>
                        <time />
                        <const value="1.069960164305331" />
                      </div>
                    </cos>
                  </add>
                  <const value="1.3963047892936218" />
                </sub>
              </cos>
              <pi />
            </sub>
          </cos>
        </add>
      </vertical>
    </genome>
  </entry>
</hall_of_fame>
