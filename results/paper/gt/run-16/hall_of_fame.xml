<?xml version="1.0" encoding="UTF-8"?>
<hall_of_fame version="1" size="10" aggregate="mean">
  <entry stage="2" rank="0" fitness="120" generation="0" index="0" scene="corridor" terrain="smooth" map_seed="1" trial_seeds="5961634163106567249">
    <genome version="2">
      <lrf orientation="24" range="216" threshold="135" />
      <horizontal>
        <div>
          <div>
            <const value="1.5358506041071123" />
            <cos>
              <sub>
                <time />
                <segment_id />
              </sub>
            </cos>
          </div>
          <const value="1.5165439300947425" />
        </div>
      </horizontal>
      <vertical>
        <div>
          <add>
            <add>
              <sub>
                <const value="0.3204355007671409" />
                <pi />
              </sub>
              <pi />
            </add>
            <sin>
              <pi />
            </sin>
          </add>
          <cos>
            <sub>
              <time />
              <segment_id />
            </sub>
          </cos>
        </div>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="1" fitness="120" generation="0" index="116" scene="corridor" terrain="smooth" map_seed="1" trial_seeds="5961634163106567249">
    <genome version="2">
      <lrf orientation="83" range="252" threshold="235" />
      <horizontal>
        <add>
          <div>
            <div>
              <const value="1.5358506041071123" />
              <cos>
                <sub>
                  <time />
                  <segment_id />
                </sub>
              </cos>
            </div>
            <const value="1.5165439300947425" />
          </div>
          <mul>
            <lrf />
            <div>
              <sub>
                <lrf />
                <segment_id />
              </sub>
              <mul>
                <mul>
                  <pi />
                  <sin>
                    <add>
                      <pi />
                      <pi />
                    </add>
                  </sin>
                </mul>
                <segment_id />
              </mul>
            </div>
          </mul>
        </add>
      </horizontal>
      <vertical>
        <add>
          <div>
            <add>
              <add>
                <sub>
                  <const value="0.3204355007671409" />
                  <pi />
                </sub>
                <pi />
              </add>
              <sub>
                <time />
                <segment_id />
              </sub>
            </add>
            <cos>
              <sub>
                <time />
                <segment_id />
              </sub>
            </cos>
          </div>
          <mul>
            <lrf />
            <div>
              <lrf />
              <add>
                <div>
                  <sub>
                    <add>
                      <lrf />
                      <lrf />
                    </add>
                    <lrf />
                  </sub>
                  <mul>
                    <lrf />
                    <time />
                  </mul>
                </div>
                <sin>
                  <add>
                    <adf />
                    <time />
                  </add>
                </sin>
              </add>
            </div>
          </mul>
        </add>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="2" fitness="98.67903768703634" generation="0" index="56" scene="corridor" terrain="smooth" map_seed="1" trial_seeds="5961634163106567249">
    <genome version="2">
      <lrf orientation="56" range="76" threshold="252" />
      <horizontal>
        <sub>
          <div>
            <div>
              <const value="1.5358506041071123" />
              <cos>
                <sub>
                  <time />
                  <segment_id />
                </sub>
              </cos>
            </div>
            <const value="1.5165439300947425" />
          </div>
          <mul>
            <lrf />
            <sub>
              <time />
              <mul>
                <sub>
                  <segment_id />
                  <sin>
                    <div>
                      <segment_id />
                      <pi />
                    </div>
                  </sin>
                </sub>
                <lrf />
              </mul>
            </sub>
          </mul>
        </sub>
      </horizontal>
      <vertical>
        <sub>
          <div>
            <add>
              <add>
                <sub>
                  <const value="0.3204355007671409" />
                  <pi />
                </sub>
                <pi />
              </add>
              <sub>
                <time />
                <segment_id />
              </sub>
            </add>
            <cos>
              <sub>
                <time />
                <segment_id />
              </sub>
            </cos>
          </div>
          <mul>
            <lrf />
            <add>
              <div>
                <lrf />
                <segment_id />
              </div>
              <sub>
                <mul>
                  <mul>
                    <add>
                      <lrf />
                      <const value="0.9714185859128421" />
                    </add>
                    <lrf />
                  </mul>
                  <add>
                    <adf />
                    <lrf />
                  </add>
                </mul>
                <sin>
                  <div>
                    <const value="1.631366993474188" />
                    <pi />
                  </div>
                </sin>
              </sub>
            </add>
          </mul>
        </sub>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="3" fitness="92.95129921077161" generation="0" index="146" scene="corridor" terrain="smooth" map_seed="1" trial_seeds="5961634163106567249">
    <genome version="2">
      <lrf orientation="229" range="18" threshold="13" />
      <horizontal>
        <add>
          <div>
            <div>
              <const value="1.5358506041071123" />
              <cos>
                <sub>
                  <time />
                  <segment_id />
                </sub>
              </cos>
            </div>
            <const value="1.5165439300947425" />
          </div>
          <mul>
            <lrf />
            <div>
              <pi />
              <mul>
                <add>
                  <lrf />
                  <sin>
                    <mul>
                      <const value="0.00796006224918866" />
                      <const value="0.16055733764411118" />
                    </mul>
                  </sin>
                </add>
                <segment_id />
              </mul>
            </div>
          </mul>
        </add>
      </horizontal>
      <vertical>
        <sub>
          <div>
            <add>
              <add>
                <sub>
                  <const value="0.3204355007671409" />
                  <pi />
                </sub>
                <pi />
              </add>
              <sub>
                <time />
                <segment_id />
              </sub>
            </add>
            <cos>
              <sub>
                <time />
                <segment_id />
              </sub>
            </cos>
          </div>
          <mul>
            <lrf />
            <add>
              <const value="1.4769862481758234" />
              <mul>
                <sub>
                  <sub>
                    <div>
                      <adf />
                      <time />
                    </div>
                    <time />
                  </sub>
                  <mul>
                    <adf />
                    <time />
                  </mul>
                </sub>
                <sin>
                  <div>
                    <pi />
                    <adf />
                  </div>
                </sin>
              </mul>
            </add>
          </mul>
        </sub>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="4" fitness="92.56273314129189" generation="0" index="96" scene="corridor" terrain="smooth" map_seed="1" trial_seeds="5961634163106567249">
    <genome version="2">
      <lrf orientation="43" range="206" threshold="235" />
      <horizontal>
        <sub>
          <div>
            <div>
              <const value="1.5358506041071123" />
              <cos>
                <sub>
                  <time />
                  <segment_id />
                </sub>
              </cos>
            </div>
            <const value="1.5165439300947425" />
          </div>
          <mul>
            <lrf />
            <add>
              <lrf />
              <mul>
                <add>
                  <lrf />
                  <sin>
                    <add>
                      <const value="1.3410475646710427" />
                      <lrf />
                    </add>
                  </sin>
                </add>
                <segment_id />
              </mul>
            </add>
          </mul>
        </sub>
      </horizontal>
      <vertical>
        <sub>
          <div>
            <add>
              <add>
                <sub>
                  <const value="0.3204355007671409" />
                  <pi />
                </sub>
                <pi />
              </add>
              <sin>
                <pi />
              </sin>
            </add>
            <cos>
              <sub>
                <time />
                <segment_id />
              </sub>
            </cos>
          </div>
          <mul>
            <lrf />
            <add>
              <const value="0.17549945350503915" />
              <mul>
                <mul>
                  <div>
                    <add>
                      <segment_id />
                      <adf />
                    </add>
                    <lrf />
                  </div>
                  <cos>
                    <segment_id />
                  </cos>
                </mul>
                <sin>
                  <add>
                    <const value="0.3496285883313226" />
                    <adf />
                  </add>
                </sin>
              </mul>
            </add>
          </mul>
        </sub>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="5" fitness="88.5331767305366" generation="0" index="155" scene="corridor" terrain="smooth" map_seed="1" trial_seeds="5961634163106567249">
    <genome version="2">
      <lrf orientation="184" range="80" threshold="204" />
      <horizontal>
        <sub>
          <sin>
            <sub>
              <cos>
                <cos>
                  <pi />
                </cos>
              </cos>
              <add>
                <add>
                  <cos>
                    <time />
                  </cos>
                  <add>
                    <sub>
                      <pi />
                      <time />
                    </sub>
                    <cos>
                      <sub>
                        <div>
                          <const value="0.27871069186882047" />
                          <segment_id />
                        </div>
                        <sin>
                          <segment_id />
                        </sin>
                      </sub>
                    </cos>
                  </add>
                </add>
                <sub>
                  <mul>
                    <time />
                    <const value="0.38736151246649175" />
                  </mul>
                  <sub>
                    <time />
                    <segment_id />
                  </sub>
                </sub>
              </add>
            </sub>
          </sin>
          <mul>
            <lrf />
            <sub>
              <time />
              <cos>
                <add>
                  <sin>
                    <sin>
                      <segment_id />
                    </sin>
                  </sin>
                  <sub>
                    <div>
                      <sin>
                        <const value="0.8333634618183934" />
                      </sin>
                      <div>
                        <add>
                          <const value="0.320370117346519" />
                          <segment_id />
                        </add>
                        <sin>
                          <add>
                            <mul>
                              <lrf />
                              <time />
                            </mul>
                            <cos>
                              <time />
                            </cos>
                          </add>
                        </sin>
                      </div>
                    </div>
                    <div>
                      <div>
                        <segment_id />
                        <segment_id />
                      </div>
                      <mul>
                        <segment_id />
                        <pi />
                      </mul>
                    </div>
                  </sub>
                </add>
              </cos>
            </sub>
          </mul>
        </sub>
      </horizontal>
      <vertical>
        <sub>
          <div>
            <mul>
              <time />
              <adf />
            </mul>
            <add>
              <mul>
                <sub>
                  <time />
                  <cos>
                    <sub>
                      <sub>
                        <pi />
                        <sub>
                          <adf />
                          <const value="1.5186092642092057" />
                        </sub>
                      </sub>
                      <adf />
                    </sub>
                  </cos>
                </sub>
                <const value="1.529697578540868" />
              </mul>
              <div>
                <adf />
                <mul>
                  <segment_id />
                  <time />
                </mul>
              </div>
            </add>
          </div>
          <mul>
            <lrf />
            <sub>
              <mul>
                <time />
                <adf />
              </mul>
              <add>
                <div>
                  <adf />
                  <const value="0.04058419282666281" />
                </div>
                <div>
                  <add>
                    <div>
                      <lrf />
                      <sin>
                        <mul>
                          <mul>
                            <lrf />
                            <mul>
                              <const value="0.5928007435616556" />
                              <time />
                            </mul>
                          </mul>
                          <time />
                        </mul>
                      </sin>
                    </div>
                    <lrf />
                  </add>
                  <add>
                    <segment_id />
                    <sub>
                      <lrf />
                      <segment_id />
                    </sub>
                  </add>
                </div>
              </add>
            </sub>
          </mul>
        </sub>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="6" fitness="81.45556852000036" generation="0" index="44" scene="corridor" terrain="smooth" map_seed="1" trial_seeds="5961634163106567249">
    <genome version="2">
      <lrf orientation="30" range="230" threshold="114" />
      <horizontal>
        <sub>
          <div>
            <div>
              <const value="1.5358506041071123" />
              <cos>
                <sub>
                  <time />
                  <segment_id />
                </sub>
              </cos>
            </div>
            <const value="1.5165439300947425" />
          </div>
          <mul>
            <lrf />
            <div>
              <div>
                <const value="1.1485856185678942" />
                <lrf />
              </div>
              <add>
                <sub>
                  <lrf />
                  <sin>
                    <mul>
                      <lrf />
                      <const value="0.23720232465599822" />
                    </mul>
                  </sin>
                </sub>
                <segment_id />
              </add>
            </div>
          </mul>
        </sub>
      </horizontal>
      <vertical>
        <sub>
          <div>
            <add>
              <add>
                <sub>
                  <const value="0.3204355007671409" />
                  <pi />
                </sub>
                <pi />
              </add>
              <sub>
                <time />
                <segment_id />
              </sub>
            </add>
            <cos>
              <sub>
                <time />
                <segment_id />
              </sub>
            </cos>
          </div>
          <mul>
            <lrf />
            <div>
              <sub>
                <time />
                <lrf />
              </sub>
              <sub>
                <mul>
                  <sub>
                    <mul>
                      <time />
                      <adf />
                    </mul>
                    <time />
                  </sub>
                  <add>
                    <pi />
                    <time />
                  </add>
                </mul>
                <sin>
                  <add>
                    <const value="0.303744572902674" />
                    <adf />
                  </add>
                </sin>
              </sub>
            </div>
          </mul>
        </sub>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="7" fitness="80.53024492077441" generation="0" index="38" scene="corridor" terrain="smooth" map_seed="1" trial_seeds="5961634163106567249">
    <genome version="2">
      <lrf orientation="105" range="167" threshold="209" />
      <horizontal>
        <sub>
          <div>
            <div>
              <const value="1.5358506041071123" />
              <cos>
                <sub>
                  <time />
                  <segment_id />
                </sub>
              </cos>
            </div>
            <const value="1.5165439300947425" />
          </div>
          <mul>
            <lrf />
            <mul>
              <add>
                <lrf />
                <time />
              </add>
              <sub>
                <add>
                  <time />
                  <sin>
                    <add>
                      <lrf />
                      <lrf />
                    </add>
                  </sin>
                </add>
                <segment_id />
              </sub>
            </mul>
          </mul>
        </sub>
      </horizontal>
      <vertical>
        <add>
          <div>
            <add>
              <add>
                <sub>
                  <const value="0.3204355007671409" />
                  <pi />
                </sub>
                <pi />
              </add>
              <sub>
                <time />
                <segment_id />
              </sub>
            </add>
            <cos>
              <sub>
                <time />
                <segment_id />
              </sub>
            </cos>
          </div>
          <mul>
            <lrf />
            <div>
              <sub>
                <time />
                <const value="1.3122279768064395" />
              </sub>
              <add>
                <sub>
                  <div>
                    <add>
                      <segment_id />
                      <adf />
                    </add>
                    <time />
                  </div>
                  <mul>
                    <adf />
                    <lrf />
                  </mul>
                </sub>
                <sin>
                  <add>
                    <lrf />
                    <time />
                  </add>
                </sin>
              </add>
            </div>
          </mul>
        </add>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="8" fitness="78.85818034754209" generation="0" index="32" scene="corridor" terrain="smooth" map_seed="1" trial_seeds="5961634163106567249">
    <genome version="2">
      <lrf orientation="200" range="107" threshold="128" />
      <horizontal>
        <add>
          <div>
            <div>
              <const value="1.5358506041071123" />
              <cos>
                <sub>
                  <time />
                  <segment_id />
                </sub>
              </cos>
            </div>
            <const value="1.5165439300947425" />
          </div>
          <mul>
            <lrf />
            <mul>
              <sin>
                <lrf />
              </sin>
              <mul>
                <mul>
                  <pi />
                  <sin>
                    <add>
                      <pi />
                      <lrf />
                    </add>
                  </sin>
                </mul>
                <lrf />
              </mul>
            </mul>
          </mul>
        </add>
      </horizontal>
      <vertical>
        <add>
          <div>
            <add>
              <add>
                <sub>
                  <const value="0.3204355007671409" />
                  <pi />
                </sub>
                <pi />
              </add>
              <sub>
                <time />
                <segment_id />
              </sub>
            </add>
            <cos>
              <sub>
                <time />
                <segment_id />
              </sub>
            </cos>
          </div>
          <mul>
            <lrf />
            <mul>
              <sin>
                <time />
              </sin>
              <mul>
                <sub>
                  <div>
                    <add>
                      <segment_id />
                      <segment_id />
                    </add>
                    <segment_id />
                  </div>
                  <mul>
                    <adf />
                    <adf />
                  </mul>
                </sub>
                <sin>
                  <add>
                    <const value="1.3845746071333247" />
                    <time />
                  </add>
                </sin>
              </mul>
            </mul>
          </mul>
        </add>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="9" fitness="76.9188889292368" generation="0" index="126" scene="corridor" terrain="smooth" map_seed="1" trial_seeds="5961634163106567249">
    <genome version="2">
      <lrf orientation="238" range="92" threshold="74" />
      <horizontal>
        <add>
          <div>
            <div>
              <const value="1.5358506041071123" />
              <cos>
                <sub>
                  <time />
                  <segment_id />
                </sub>
              </cos>
            </div>
            <const value="1.5165439300947425" />
          </div>
          <mul>
            <lrf />
            <div>
              <time />
              <sub>
                <sub>
                  <segment_id />
                  <sin>
                    <div>
                      <segment_id />
                      <pi />
                    </div>
                  </sin>
                </sub>
                <time />
              </sub>
            </div>
          </mul>
        </add>
      </horizontal>
      <vertical>
        <sub>
          <div>
            <add>
              <add>
                <sub>
                  <const value="0.3204355007671409" />
                  <pi />
                </sub>
                <pi />
              </add>
              <sin>
                <pi />
              </sin>
            </add>
            <cos>
              <sub>
                <time />
                <segment_id />
              </sub>
            </cos>
          </div>
          <mul>
            <lrf />
            <div>
              <time />
              <sub>
                <sub>
                  <div>
                    <div>
                      <pi />
                      <lrf />
                    </div>
                    <segment_id />
                  </div>
                  <cos>
                    <lrf />
                  </cos>
                </sub>
                <sin>
                  <mul>
                    <const value="1.1280732443025485" />
                    <adf />
                  </mul>
                </sin>
              </sub>
            </div>
          </mul>
        </sub>
      </vertical>
    </genome>
  </entry>
</hall_of_fame>
