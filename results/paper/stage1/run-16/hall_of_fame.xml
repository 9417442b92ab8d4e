<?xml version="1.0" encoding="UTF-8"?>
<hall_of_fame version="1" size="10" aggregate="mean">
  <entry stage="1" rank="0" fitness="309.6665193899388" generation="36" index="0" scene="plain" terrain="smooth" map_seed="1" trial_seeds="996070260013762774">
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
  <entry stage="1" rank="1" fitness="176.00477866545893" generation="37" index="97" scene="plain" terrain="smooth" map_seed="1" trial_seeds="693912174469746838">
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
            <sub>
              <time />
              <cos>
                <mul>
                  <sub>
                    <cos>
                      <const value="1.3959227677206296" />
                    </cos>
                    <cos>
                      <const value="1.3959227677206296" />
                    </cos>
                  </sub>
                  <const value="1.529697578540868" />
                </mul>
              </cos>
            </sub>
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
  <entry stage="1" rank="2" fitness="118.83036903151708" generation="35" index="54" scene="plain" terrain="smooth" map_seed="1" trial_seeds="1695175011218231903">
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
              <sin>
                <pi />
              </sin>
            </add>
            <add>
              <sin>
                <const value="0.29053290602273263" />
              </sin>
              <sub>
                <const value="0.3204355007671409" />
                <pi />
              </sub>
            </add>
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
  <entry stage="1" rank="3" fitness="118.23761930905656" generation="33" index="59" scene="plain" terrain="smooth" map_seed="1" trial_seeds="17546911216580738727">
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
      </vertical>
    </genome>
  </entry>
  <entry stage="1" rank="4" fitness="98.3266925153682" generation="7" index="0" scene="plain" terrain="smooth" map_seed="1" trial_seeds="15572906982689021688">
    <genome version="2">
      <lrf orientation="9" range="26" threshold="213" />
      <horizontal>
        <cos>
          <add>
            <time />
            <segment_id />
          </add>
        </cos>
      </horizontal>
      <vertical>
        <div>
          <mul>
            <pi />
            <adf />
          </mul>
          <add>
            <mul>
              <sub>
                <time />
                <adf />
              </sub>
              <const value="1.529697578540868" />
            </mul>
            <cos>
              <mul>
                <const value="0.7228177291793496" />
                <const value="0.8980952154128867" />
              </mul>
            </cos>
          </add>
        </div>
      </vertical>
    </genome>
  </entry>
  <entry stage="1" rank="5" fitness="93.72117475415533" generation="39" index="166" scene="plain" terrain="smooth" map_seed="1" trial_seeds="8558456094319885831">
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
            <sub>
              <time />
              <cos>
                <mul>
                  <pi />
                  <sin>
                    <const value="0.29053290602273263" />
                  </sin>
                </mul>
              </cos>
            </sub>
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
  <entry stage="1" rank="6" fitness="81.43939772348011" generation="30" index="1" scene="plain" terrain="smooth" map_seed="1" trial_seeds="4384803509347194708">
    <genome version="2">
      <lrf orientation="24" range="216" threshold="135" />
      <horizontal>
        <sin>
          <sub>
            <cos>
              <div>
                <segment_id />
                <pi />
              </div>
            </cos>
            <add>
              <add>
                <sin>
                  <div>
                    <segment_id />
                    <pi />
                  </div>
                </sin>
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
      </horizontal>
      <vertical>
        <div>
          <add>
            <const value="1.2305819813213068" />
            <adf />
          </add>
          <add>
            <mul>
              <sub>
                <time />
                <cos>
                  <mul>
                    <sub>
                      <sub>
                        <cos>
                          <sub>
                            <time />
                            <segment_id />
                          </sub>
                        </cos>
                        <const value="1.523880594955518" />
                      </sub>
                      <pi />
                    </sub>
                    <const value="1.529697578540868" />
                  </mul>
                </cos>
              </sub>
              <const value="1.529697578540868" />
            </mul>
            <sin>
              <segment_id />
            </sin>
          </add>
        </div>
      </vertical>
    </genome>
  </entry>
  <entry stage="1" rank="7" fitness="77.23698860740977" generation="24" index="125" scene="plain" terrain="smooth" map_seed="1" trial_seeds="2195726086507685892">
    <genome version="2">
      <lrf orientation="24" range="216" threshold="135" />
      <horizontal>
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
      </horizontal>
      <vertical>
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
      </vertical>
    </genome>
  </entry>
  <entry stage="1" rank="8" fitness="75.91040667229363" generation="31" index="3" scene="plain" terrain="smooth" map_seed="1" trial_seeds="4771688023217242695">
    <genome version="2">
      <lrf orientation="24" range="216" threshold="135" />
      <horizontal>
        <sin>
          <sub>
            <cos>
              <div>
                <segment_id />
                <pi />
              </div>
            </cos>
            <add>
              <add>
                <sin>
                  <div>
                    <segment_id />
                    <pi />
                  </div>
                </sin>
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
      </horizontal>
      <vertical>
        <div>
          <add>
            <const value="1.2305819813213068" />
            <adf />
          </add>
          <add>
            <mul>
              <sub>
                <time />
                <cos>
                  <mul>
                    <sub>
                      <cos>
                        <const value="1.3959227677206296" />
                      </cos>
                      <pi />
                    </sub>
                    <const value="1.529697578540868" />
                  </mul>
                </cos>
              </sub>
              <const value="1.529697578540868" />
            </mul>
            <sin>
              <segment_id />
            </sin>
          </add>
        </div>
      </vertical>
    </genome>
  </entry>
  <entry stage="1" rank="9" fitness="73.54715354217676" generation="36" index="125" scene="plain" terrain="smooth" map_seed="1" trial_seeds="996070260013762774">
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
            <sub>
              <time />
              <cos>
                <mul>
                  <sub>
                    <cos>
                      <const value="1.3959227677206296" />
                    </cos>
                    <pi />
                  </sub>
                  <const value="1.529697578540868" />
                </mul>
              </cos>
            </sub>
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
</hall_of_fame>
