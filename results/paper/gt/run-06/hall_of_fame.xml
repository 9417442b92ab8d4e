<?xml version="1.0" encoding="UTF-8"?>
<hall_of_fame version="1" size="10" aggregate="mean">
  <entry stage="2" rank="0" fitness="120" generation="0" index="12" scene="corridor" terrain="smooth" map_seed="1" trial_seeds="6487872979218153764">
    <genome version="2">
      <lrf orientation="161" range="84" threshold="44" />
      <horizontal>
        <add>
          <div>
            <sin>
              <sub>
                <segment_id />
                <time />
              </sub>
            </sin>
            <sin>
              <const value="0.7873451913972782" />
            </sin>
          </div>
          <mul>
            <lrf />
            <mul>
              <const value="0.014324614106196565" />
              <mul>
                <cos>
                  <div>
                    <time />
                    <pi />
                  </div>
                </cos>
                <cos>
                  <pi />
                </cos>
              </mul>
            </mul>
          </mul>
        </add>
      </horizontal>
      <vertical>
        <sub>
          <sin>
            <sub>
              <const value="0.01023457760407176" />
              <adf />
            </sub>
          </sin>
          <mul>
            <lrf />
            <div>
              <mul>
                <segment_id />
                <adf />
              </mul>
              <cos>
                <add>
                  <lrf />
                  <const value="0.427837181399336" />
                </add>
              </cos>
            </div>
          </mul>
        </sub>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="1" fitness="120" generation="0" index="26" scene="corridor" terrain="smooth" map_seed="1" trial_seeds="6487872979218153764">
    <genome version="2">
      <lrf orientation="112" range="36" threshold="23" />
      <horizontal>
        <sub>
          <sin>
            <sub>
              <segment_id />
              <time />
            </sub>
          </sin>
          <mul>
            <lrf />
            <div>
              <sin>
                <lrf />
              </sin>
              <cos>
                <add>
                  <pi />
                  <pi />
                </add>
              </cos>
            </div>
          </mul>
        </sub>
      </horizontal>
      <vertical>
        <sub>
          <sin>
            <adf />
          </sin>
          <mul>
            <lrf />
            <mul>
              <add>
                <segment_id />
                <lrf />
              </add>
              <cos>
                <const value="0.858734561892087" />
              </cos>
            </mul>
          </mul>
        </sub>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="2" fitness="120" generation="0" index="66" scene="corridor" terrain="smooth" map_seed="1" trial_seeds="6487872979218153764">
    <genome version="2">
      <lrf orientation="181" range="232" threshold="185" />
      <horizontal>
        <sub>
          <div>
            <sin>
              <sub>
                <segment_id />
                <time />
              </sub>
            </sin>
            <sin>
              <const value="0.7873451913972782" />
            </sin>
          </div>
          <mul>
            <lrf />
            <mul>
              <cos>
                <lrf />
              </cos>
              <mul>
                <cos>
                  <add>
                    <lrf />
                    <lrf />
                  </add>
                </cos>
                <cos>
                  <lrf />
                </cos>
              </mul>
            </mul>
          </mul>
        </sub>
      </horizontal>
      <vertical>
        <add>
          <sin>
            <sub>
              <const value="0.01023457760407176" />
              <adf />
            </sub>
          </sin>
          <mul>
            <lrf />
            <add>
              <cos>
                <lrf />
              </cos>
              <cos>
                <add>
                  <segment_id />
                  <segment_id />
                </add>
              </cos>
            </add>
          </mul>
        </add>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="3" fitness="120" generation="0" index="67" scene="corridor" terrain="smooth" map_seed="1" trial_seeds="6487872979218153764">
    <genome version="2">
      <lrf orientation="120" range="117" threshold="232" />
      <horizontal>
        <sub>
          <div>
            <sub>
              <cos>
                <sin>
                  <time />
                </sin>
              </cos>
              <time />
            </sub>
            <div>
              <sin>
                <sub>
                  <segment_id />
                  <time />
                </sub>
              </sin>
              <mul>
                <segment_id />
                <time />
              </mul>
            </div>
          </div>
          <mul>
            <lrf />
            <mul>
              <div>
                <lrf />
                <pi />
              </div>
              <sub>
                <add>
                  <sin>
                    <cos>
                      <segment_id />
                    </cos>
                  </sin>
                  <segment_id />
                </add>
                <mul>
                  <cos>
                    <div>
                      <lrf />
                      <segment_id />
                    </div>
                  </cos>
                  <sub>
                    <lrf />
                    <segment_id />
                  </sub>
                </mul>
              </sub>
            </mul>
          </mul>
        </sub>
      </horizontal>
      <vertical>
        <sub>
          <adf />
          <mul>
            <lrf />
            <add>
              <sin>
                <lrf />
              </sin>
              <const value="1.0371808748806897" />
            </add>
          </mul>
        </sub>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="4" fitness="120" generation="0" index="127" scene="corridor" terrain="smooth" map_seed="1" trial_seeds="6487872979218153764">
    <genome version="2">
      <lrf orientation="49" range="152" threshold="107" />
      <horizontal>
        <add>
          <div>
            <sub>
              <cos>
                <sin>
                  <time />
                </sin>
              </cos>
              <time />
            </sub>
            <div>
              <sin>
                <sub>
                  <segment_id />
                  <time />
                </sub>
              </sin>
              <mul>
                <segment_id />
                <time />
              </mul>
            </div>
          </div>
          <mul>
            <lrf />
            <mul>
              <time />
              <sub>
                <add>
                  <sin>
                    <cos>
                      <lrf />
                    </cos>
                  </sin>
                  <pi />
                </add>
                <sub>
                  <cos>
                    <mul>
                      <const value="0.46782391137436363" />
                      <segment_id />
                    </mul>
                  </cos>
                  <div>
                    <pi />
                    <segment_id />
                  </div>
                </sub>
              </sub>
            </mul>
          </mul>
        </add>
      </horizontal>
      <vertical>
        <sub>
          <adf />
          <mul>
            <lrf />
            <div>
              <add>
                <lrf />
                <pi />
              </add>
              <lrf />
            </div>
          </mul>
        </sub>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="5" fitness="120" generation="0" index="131" scene="corridor" terrain="smooth" map_seed="1" trial_seeds="6487872979218153764">
    <genome version="2">
      <lrf orientation="135" range="240" threshold="182" />
      <horizontal>
        <sub>
          <sin>
            <sub>
              <segment_id />
              <time />
            </sub>
          </sin>
          <mul>
            <lrf />
            <sub>
              <segment_id />
              <cos>
                <add>
                  <time />
                  <pi />
                </add>
              </cos>
            </sub>
          </mul>
        </sub>
      </horizontal>
      <vertical>
        <sub>
          <sin>
            <sub>
              <const value="0.01023457760407176" />
              <adf />
            </sub>
          </sin>
          <mul>
            <lrf />
            <sub>
              <add>
                <time />
                <time />
              </add>
              <cos>
                <div>
                  <pi />
                  <lrf />
                </div>
              </cos>
            </sub>
          </mul>
        </sub>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="6" fitness="110.12807063343344" generation="0" index="39" scene="corridor" terrain="smooth" map_seed="1" trial_seeds="6487872979218153764">
    <genome version="2">
      <lrf orientation="24" range="130" threshold="145" />
      <horizontal>
        <add>
          <sin>
            <sub>
              <segment_id />
              <time />
            </sub>
          </sin>
          <mul>
            <lrf />
            <sub>
              <cos>
                <time />
              </cos>
              <cos>
                <add>
                  <pi />
                  <segment_id />
                </add>
              </cos>
            </sub>
          </mul>
        </add>
      </horizontal>
      <vertical>
        <sub>
          <sub>
            <const value="0.01023457760407176" />
            <adf />
          </sub>
          <mul>
            <lrf />
            <add>
              <cos>
                <time />
              </cos>
              <add>
                <time />
                <segment_id />
              </add>
            </add>
          </mul>
        </sub>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="7" fitness="109.08863828756269" generation="0" index="187" scene="corridor" terrain="smooth" map_seed="1" trial_seeds="6487872979218153764">
    <genome version="2">
      <lrf orientation="204" range="45" threshold="86" />
      <horizontal>
        <add>
          <div>
            <sub>
              <cos>
                <sin>
                  <time />
                </sin>
              </cos>
              <time />
            </sub>
            <div>
              <sin>
                <sub>
                  <segment_id />
                  <time />
                </sub>
              </sin>
              <mul>
                <segment_id />
                <time />
              </mul>
            </div>
          </div>
          <mul>
            <lrf />
            <mul>
              <const value="1.3665404179718" />
              <add>
                <mul>
                  <sin>
                    <cos>
                      <lrf />
                    </cos>
                  </sin>
                  <pi />
                </mul>
                <mul>
                  <cos>
                    <add>
                      <const value="1.217146641828397" />
                      <lrf />
                    </add>
                  </cos>
                  <sub>
                    <pi />
                    <lrf />
                  </sub>
                </mul>
              </add>
            </mul>
          </mul>
        </add>
      </horizontal>
      <vertical>
        <add>
          <adf />
          <mul>
            <lrf />
            <add>
              <adf />
              <time />
            </add>
          </mul>
        </add>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="8" fitness="102.78757955726323" generation="0" index="45" scene="corridor" terrain="smooth" map_seed="1" trial_seeds="6487872979218153764">
    <genome version="2">
      <lrf orientation="236" range="130" threshold="170" />
      <horizontal>
        <sub>
          <sin>
            <sub>
              <segment_id />
              <time />
            </sub>
          </sin>
          <mul>
            <lrf />
            <div>
              <div>
                <const value="1.0187240496197152" />
                <pi />
              </div>
              <cos>
                <mul>
                  <lrf />
                  <pi />
                </mul>
              </cos>
            </div>
          </mul>
        </sub>
      </horizontal>
      <vertical>
        <sub>
          <sub>
            <const value="0.01023457760407176" />
            <adf />
          </sub>
          <mul>
            <lrf />
            <div>
              <add>
                <pi />
                <time />
              </add>
              <mul>
                <adf />
                <const value="0.6925572016596746" />
              </mul>
            </div>
          </mul>
        </sub>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="9" fitness="101.93133517883211" generation="0" index="91" scene="corridor" terrain="smooth" map_seed="1" trial_seeds="6487872979218153764">
    <genome version="2">
      <lrf orientation="102" range="85" threshold="41" />
      <horizontal>
        <sub>
          <div>
            <sub>
              <cos>
                <sin>
                  <time />
                </sin>
              </cos>
              <time />
            </sub>
            <div>
              <sin>
                <sub>
                  <segment_id />
                  <time />
                </sub>
              </sin>
              <mul>
                <segment_id />
                <time />
              </mul>
            </div>
          </div>
          <mul>
            <lrf />
            <add>
              <segment_id />
              <mul>
                <div>
                  <sin>
                    <cos>
                      <lrf />
                    </cos>
                  </sin>
                  <pi />
                </div>
                <add>
                  <cos>
                    <add>
                      <const value="1.7828109490966926" />
                      <const value="1.8200225725643915" />
                    </add>
                  </cos>
                  <add>
                    <const value="1.6161067717505515" />
                    <segment_id />
                  </add>
                </add>
              </mul>
            </add>
          </mul>
        </sub>
      </horizontal>
      <vertical>
        <sub>
          <adf />
          <mul>
            <lrf />
            <div>
              <lrf />
              <pi />
            </div>
          </mul>
        </sub>
      </vertical>
    </genome>
  </entry>
</hall_of_fame>
