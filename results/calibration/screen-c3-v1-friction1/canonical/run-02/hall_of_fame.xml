<?xml version="1.0" encoding="UTF-8"?>
<hall_of_fame version="1" size="10" aggregate="mean">
  <entry stage="2" rank="0" fitness="56.80479748969638" generation="27" index="18" scene="corridor" terrain="smooth" map_seed="1" trial_seeds="11152460893746864469">
    <genome version="2">
      <lrf orientation="89" range="204" threshold="7" />
      <horizontal>
        <sub>
          <cos>
            <add>
              <cos>
                <time />
              </cos>
              <sin>
                <time />
              </sin>
            </add>
          </cos>
          <cos>
            <time />
          </cos>
        </sub>
      </horizontal>
      <vertical>
        <sub>
          <div>
            <cos>
              <time />
            </cos>
            <div>
              <div>
                <pi />
                <time />
              </div>
              <sin>
                <segment_id />
              </sin>
            </div>
          </div>
          <div>
            <div>
              <pi />
              <time />
            </div>
            <sin>
              <segment_id />
            </sin>
          </div>
        </sub>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="1" fitness="46.770916492760975" generation="36" index="30" scene="corridor" terrain="smooth" map_seed="1" trial_seeds="15254703124602947207">
    <genome version="2">
      <lrf orientation="89" range="204" threshold="66" />
      <horizontal>
        <sub>
          <sin>
            <cos>
              <pi />
            </cos>
          </sin>
          <div>
            <sin>
              <cos>
                <pi />
              </cos>
            </sin>
            <sin>
              <cos>
                <time />
              </cos>
            </sin>
          </div>
        </sub>
      </horizontal>
      <vertical>
        <div>
          <sub>
            <div>
              <sub>
                <pi />
                <lrf />
              </sub>
              <const value="0.6185571844116651" />
            </div>
            <sub>
              <add>
                <time />
                <segment_id />
              </add>
              <div>
                <const value="1.5636834532620816" />
                <sub>
                  <adf />
                  <lrf />
                </sub>
              </div>
            </sub>
          </sub>
          <sub>
            <div>
              <cos>
                <time />
              </cos>
              <div>
                <div>
                  <pi />
                  <time />
                </div>
                <sub>
                  <lrf />
                  <pi />
                </sub>
              </div>
            </div>
            <div>
              <div>
                <pi />
                <time />
              </div>
              <sin>
                <segment_id />
              </sin>
            </div>
          </sub>
        </div>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="2" fitness="45.98228347395195" generation="19" index="25" scene="corridor" terrain="smooth" map_seed="1" trial_seeds="4424612222794506541">
    <genome version="2">
      <lrf orientation="116" range="109" threshold="7" />
      <horizontal>
        <cos>
          <add>
            <cos>
              <pi />
            </cos>
            <sin>
              <time />
            </sin>
          </add>
        </cos>
      </horizontal>
      <vertical>
        <div>
          <const value="1.5636834532620816" />
          <div>
            <sub>
              <cos>
                <time />
              </cos>
              <lrf />
            </sub>
            <sin>
              <sub>
                <pi />
                <lrf />
              </sub>
            </sin>
          </div>
        </div>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="3" fitness="45.76459218504678" generation="32" index="10" scene="corridor" terrain="smooth" map_seed="1" trial_seeds="15292557807634396614">
    <genome version="2">
      <lrf orientation="89" range="204" threshold="66" />
      <horizontal>
        <sub>
          <cos>
            <sin>
              <sub>
                <cos>
                  <cos>
                    <time />
                  </cos>
                </cos>
                <div>
                  <sin>
                    <cos>
                      <pi />
                    </cos>
                  </sin>
                  <sin>
                    <cos>
                      <time />
                    </cos>
                  </sin>
                </div>
              </sub>
            </sin>
          </cos>
          <div>
            <sin>
              <cos>
                <pi />
              </cos>
            </sin>
            <sin>
              <div>
                <sin>
                  <cos>
                    <add>
                      <cos>
                        <time />
                      </cos>
                      <sin>
                        <time />
                      </sin>
                    </add>
                  </cos>
                </sin>
                <sin>
                  <cos>
                    <time />
                  </cos>
                </sin>
              </div>
            </sin>
          </div>
        </sub>
      </horizontal>
      <vertical>
        <div>
          <sub>
            <sub>
              <pi />
              <lrf />
            </sub>
            <sub>
              <add>
                <time />
                <segment_id />
              </add>
              <div>
                <cos>
                  <time />
                </cos>
                <div>
                  <const value="1.5636834532620816" />
                  <const value="0.6185571844116651" />
                </div>
              </div>
            </sub>
          </sub>
          <sub>
            <div>
              <cos>
                <time />
              </cos>
              <sub>
                <adf />
                <lrf />
              </sub>
            </div>
            <sub>
              <adf />
              <lrf />
            </sub>
          </sub>
        </div>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="4" fitness="45.092059033755724" generation="20" index="12" scene="corridor" terrain="smooth" map_seed="1" trial_seeds="4852190646186864534">
    <genome version="2">
      <lrf orientation="89" range="204" threshold="110" />
      <horizontal>
        <sub>
          <cos>
            <cos>
              <add>
                <cos>
                  <const value="1.2278287443808262" />
                </cos>
                <sin>
                  <time />
                </sin>
              </add>
            </cos>
          </cos>
          <div>
            <sin>
              <cos>
                <pi />
              </cos>
            </sin>
            <sin>
              <cos>
                <time />
              </cos>
            </sin>
          </div>
        </sub>
      </horizontal>
      <vertical>
        <div>
          <sub>
            <div>
              <pi />
              <time />
            </div>
            <sub>
              <add>
                <time />
                <segment_id />
              </add>
              <div>
                <const value="1.5636834532620816" />
                <const value="0.6185571844116651" />
              </div>
            </sub>
          </sub>
          <sub>
            <div>
              <cos>
                <time />
              </cos>
              <div>
                <const value="1.5636834532620816" />
                <const value="0.6185571844116651" />
              </div>
            </div>
            <div>
              <div>
                <pi />
                <time />
              </div>
              <sin>
                <segment_id />
              </sin>
            </div>
          </sub>
        </div>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="5" fitness="44.48128140858226" generation="34" index="43" scene="corridor" terrain="smooth" map_seed="1" trial_seeds="15428823733162279257">
    <genome version="2">
      <lrf orientation="89" range="35" threshold="110" />
      <horizontal>
        <sub>
          <cos>
            <sin>
              <sub>
                <cos>
                  <cos>
                    <pi />
                  </cos>
                </cos>
                <div>
                  <sin>
                    <cos>
                      <add>
                        <cos>
                          <time />
                        </cos>
                        <sin>
                          <time />
                        </sin>
                      </add>
                    </cos>
                  </sin>
                  <sin>
                    <cos>
                      <time />
                    </cos>
                  </sin>
                </div>
              </sub>
            </sin>
          </cos>
          <div>
            <sin>
              <cos>
                <div>
                  <sin>
                    <cos>
                      <pi />
                    </cos>
                  </sin>
                  <sin>
                    <cos>
                      <time />
                    </cos>
                  </sin>
                </div>
              </cos>
            </sin>
            <sin>
              <cos>
                <time />
              </cos>
            </sin>
          </div>
        </sub>
      </horizontal>
      <vertical>
        <div>
          <sub>
            <sub>
              <pi />
              <lrf />
            </sub>
            <sub>
              <add>
                <time />
                <segment_id />
              </add>
              <sub>
                <adf />
                <lrf />
              </sub>
            </sub>
          </sub>
          <sub>
            <div>
              <sub>
                <adf />
                <lrf />
              </sub>
              <div>
                <const value="1.5636834532620816" />
                <div>
                  <sub>
                    <cos>
                      <time />
                    </cos>
                    <sub>
                      <add>
                        <time />
                        <segment_id />
                      </add>
                      <sub>
                        <adf />
                        <lrf />
                      </sub>
                    </sub>
                  </sub>
                  <sub>
                    <div>
                      <cos>
                        <time />
                      </cos>
                      <div>
                        <const value="1.5636834532620816" />
                        <const value="0.6185571844116651" />
                      </div>
                    </div>
                    <sub>
                      <adf />
                      <lrf />
                    </sub>
                  </sub>
                </div>
              </div>
            </div>
            <sub>
              <adf />
              <lrf />
            </sub>
          </sub>
        </div>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="6" fitness="44.39012834980641" generation="28" index="33" scene="corridor" terrain="smooth" map_seed="1" trial_seeds="9345275047668930214">
    <genome version="2">
      <lrf orientation="89" range="204" threshold="66" />
      <horizontal>
        <sub>
          <cos>
            <add>
              <cos>
                <time />
              </cos>
              <sin>
                <time />
              </sin>
            </add>
          </cos>
          <cos>
            <time />
          </cos>
        </sub>
      </horizontal>
      <vertical>
        <div>
          <sub>
            <div>
              <pi />
              <time />
            </div>
            <div>
              <sub>
                <pi />
                <lrf />
              </sub>
              <sin>
                <segment_id />
              </sin>
            </div>
          </sub>
          <sub>
            <div>
              <cos>
                <time />
              </cos>
              <div>
                <const value="1.5636834532620816" />
                <const value="0.6185571844116651" />
              </div>
            </div>
            <div>
              <div>
                <pi />
                <time />
              </div>
              <sin>
                <segment_id />
              </sin>
            </div>
          </sub>
        </div>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="7" fitness="44.234805026129884" generation="39" index="5" scene="corridor" terrain="smooth" map_seed="1" trial_seeds="9446125244841464686">
    <genome version="2">
      <lrf orientation="89" range="204" threshold="66" />
      <horizontal>
        <sub>
          <cos>
            <sub>
              <cos>
                <cos>
                  <time />
                </cos>
              </cos>
              <div>
                <sin>
                  <cos>
                    <pi />
                  </cos>
                </sin>
                <sin>
                  <sin>
                    <div>
                      <sin>
                        <cos>
                          <pi />
                        </cos>
                      </sin>
                      <sin>
                        <cos>
                          <time />
                        </cos>
                      </sin>
                    </div>
                  </sin>
                </sin>
              </div>
            </sub>
          </cos>
          <div>
            <sin>
              <cos>
                <pi />
              </cos>
            </sin>
            <sin>
              <cos>
                <time />
              </cos>
            </sin>
          </div>
        </sub>
      </horizontal>
      <vertical>
        <div>
          <sub>
            <sub>
              <pi />
              <div>
                <pi />
                <time />
              </div>
            </sub>
            <sub>
              <add>
                <time />
                <segment_id />
              </add>
              <div>
                <cos>
                  <time />
                </cos>
                <div>
                  <const value="1.5636834532620816" />
                  <const value="0.6185571844116651" />
                </div>
              </div>
            </sub>
          </sub>
          <sub>
            <div>
              <cos>
                <time />
              </cos>
              <sub>
                <adf />
                <lrf />
              </sub>
            </div>
            <sub>
              <adf />
              <lrf />
            </sub>
          </sub>
        </div>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="8" fitness="43.47048613071969" generation="32" index="18" scene="corridor" terrain="smooth" map_seed="1" trial_seeds="15292557807634396614">
    <genome version="2">
      <lrf orientation="89" range="35" threshold="66" />
      <horizontal>
        <sub>
          <cos>
            <sin>
              <sub>
                <cos>
                  <cos>
                    <pi />
                  </cos>
                </cos>
                <div>
                  <sin>
                    <cos>
                      <pi />
                    </cos>
                  </sin>
                  <sin>
                    <div>
                      <sin>
                        <cos>
                          <pi />
                        </cos>
                      </sin>
                      <sin>
                        <cos>
                          <time />
                        </cos>
                      </sin>
                    </div>
                  </sin>
                </div>
              </sub>
            </sin>
          </cos>
          <div>
            <sin>
              <cos>
                <pi />
              </cos>
            </sin>
            <sin>
              <cos>
                <time />
              </cos>
            </sin>
          </div>
        </sub>
      </horizontal>
      <vertical>
        <div>
          <sub>
            <sub>
              <pi />
              <lrf />
            </sub>
            <sub>
              <add>
                <time />
                <segment_id />
              </add>
              <sub>
                <adf />
                <lrf />
              </sub>
            </sub>
          </sub>
          <sub>
            <div>
              <cos>
                <time />
              </cos>
              <div>
                <const value="1.5636834532620816" />
                <const value="0.6185571844116651" />
              </div>
            </div>
            <sub>
              <adf />
              <lrf />
            </sub>
          </sub>
        </div>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="9" fitness="43.11905241021004" generation="24" index="23" scene="corridor" terrain="smooth" map_seed="1" trial_seeds="5114799012608638998">
    <genome version="2">
      <lrf orientation="89" range="35" threshold="7" />
      <horizontal>
        <sub>
          <cos>
            <sin>
              <sub>
                <cos>
                  <cos>
                    <pi />
                  </cos>
                </cos>
                <div>
                  <sin>
                    <cos>
                      <pi />
                    </cos>
                  </sin>
                  <sin>
                    <div>
                      <sin>
                        <cos>
                          <pi />
                        </cos>
                      </sin>
                      <sin>
                        <cos>
                          <time />
                        </cos>
                      </sin>
                    </div>
                  </sin>
                </div>
              </sub>
            </sin>
          </cos>
          <div>
            <sin>
              <cos>
                <pi />
              </cos>
            </sin>
            <sin>
              <cos>
                <time />
              </cos>
            </sin>
          </div>
        </sub>
      </horizontal>
      <vertical>
        <div>
          <sub>
            <sub>
              <pi />
              <lrf />
            </sub>
            <sub>
              <add>
                <time />
                <segment_id />
              </add>
              <sub>
                <adf />
                <lrf />
              </sub>
            </sub>
          </sub>
          <sub>
            <div>
              <cos>
                <time />
              </cos>
              <div>
                <const value="1.5636834532620816" />
                <const value="0.6185571844116651" />
              </div>
            </div>
            <sub>
              <adf />
              <lrf />
            </sub>
          </sub>
        </div>
      </vertical>
    </genome>
  </entry>
</hall_of_fame>
