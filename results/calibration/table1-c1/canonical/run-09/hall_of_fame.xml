<?xml version="1.0" encoding="UTF-8"?>
<hall_of_fame version="1" size="10" aggregate="mean">
  <entry stage="2" rank="0" fitness="112.56579930296554" generation="62" index="189" scene="corridor" terrain="rough" map_seed="6102264185880397589" trial_seeds="3016187762951395120">
    <genome version="2">
      <lrf orientation="173" range="93" threshold="42" />
      <horizontal>
        <add>
          <cos>
            <sub>
              <segment_id />
              <add>
                <time />
                <pi />
              </add>
            </sub>
          </cos>
          <div>
            <lrf />
            <pi />
          </div>
        </add>
      </horizontal>
      <vertical>
        <sin>
          <sin>
            <adf />
          </sin>
        </sin>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="1" fitness="106.69869839911968" generation="68" index="194" scene="corridor" terrain="rough" map_seed="4279318992054529645" trial_seeds="10561335524130593434">
    <genome version="2">
      <lrf orientation="173" range="93" threshold="42" />
      <horizontal>
        <cos>
          <sub>
            <segment_id />
            <add>
              <time />
              <add>
                <pi />
                <add>
                  <cos>
                    <div>
                      <lrf />
                      <lrf />
                    </div>
                  </cos>
                  <div>
                    <lrf />
                    <pi />
                  </div>
                </add>
              </add>
            </add>
          </sub>
        </cos>
      </horizontal>
      <vertical>
        <sin>
          <sin>
            <adf />
          </sin>
        </sin>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="2" fitness="104.05410388486189" generation="78" index="81" scene="corridor" terrain="rough" map_seed="6275285580231185068" trial_seeds="8149864747758426349">
    <genome version="2">
      <lrf orientation="173" range="90" threshold="12" />
      <horizontal>
        <cos>
          <sub>
            <segment_id />
            <add>
              <time />
              <pi />
            </add>
          </sub>
        </cos>
      </horizontal>
      <vertical>
        <sin>
          <adf />
        </sin>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="3" fitness="102.26199675437043" generation="76" index="153" scene="corridor" terrain="rough" map_seed="3178429003385294802" trial_seeds="14814654057742181109">
    <genome version="2">
      <lrf orientation="173" range="115" threshold="11" />
      <horizontal>
        <cos>
          <sub>
            <segment_id />
            <add>
              <time />
              <cos>
                <cos>
                  <sub>
                    <segment_id />
                    <add>
                      <time />
                      <pi />
                    </add>
                  </sub>
                </cos>
              </cos>
            </add>
          </sub>
        </cos>
      </horizontal>
      <vertical>
        <sin>
          <sin>
            <adf />
          </sin>
        </sin>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="4" fitness="100.26615709593297" generation="79" index="33" scene="corridor" terrain="rough" map_seed="711042642684407477" trial_seeds="16645733123945365714">
    <genome version="2">
      <lrf orientation="173" range="115" threshold="11" />
      <horizontal>
        <cos>
          <sub>
            <segment_id />
            <add>
              <time />
              <cos>
                <cos>
                  <sub>
                    <segment_id />
                    <add>
                      <time />
                      <pi />
                    </add>
                  </sub>
                </cos>
              </cos>
            </add>
          </sub>
        </cos>
      </horizontal>
      <vertical>
        <adf />
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="5" fitness="97.48576448234486" generation="79" index="18" scene="corridor" terrain="rough" map_seed="711042642684407477" trial_seeds="16645733123945365714">
    <genome version="2">
      <lrf orientation="173" range="90" threshold="42" />
      <horizontal>
        <add>
          <cos>
            <sub>
              <segment_id />
              <add>
                <time />
                <pi />
              </add>
            </sub>
          </cos>
          <div>
            <add>
              <cos>
                <sub>
                  <add>
                    <time />
                    <add>
                      <div>
                        <lrf />
                        <lrf />
                      </div>
                      <time />
                    </add>
                  </add>
                  <add>
                    <time />
                    <add>
                      <time />
                      <add>
                        <div>
                          <lrf />
                          <lrf />
                        </div>
                        <time />
                      </add>
                    </add>
                  </add>
                </sub>
              </cos>
              <sin>
                <mul>
                  <div>
                    <add>
                      <cos>
                        <sub>
                          <segment_id />
                          <add>
                            <time />
                            <pi />
                          </add>
                        </sub>
                      </cos>
                      <add>
                        <mul>
                          <sin>
                            <cos>
                              <pi />
                            </cos>
                          </sin>
                          <div>
                            <segment_id />
                            <pi />
                          </div>
                        </mul>
                        <time />
                      </add>
                    </add>
                    <add>
                      <time />
                      <time />
                    </add>
                  </div>
                  <sin>
                    <lrf />
                  </sin>
                </mul>
              </sin>
            </add>
            <pi />
          </div>
        </add>
      </horizontal>
      <vertical>
        <adf />
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="6" fitness="94.59407023511132" generation="75" index="44" scene="corridor" terrain="rough" map_seed="1459134433154141870" trial_seeds="919902350171922159">
    <genome version="2">
      <lrf orientation="173" range="90" threshold="42" />
      <horizontal>
        <add>
          <cos>
            <sub>
              <segment_id />
              <add>
                <time />
                <pi />
              </add>
            </sub>
          </cos>
          <div>
            <add>
              <cos>
                <sub>
                  <segment_id />
                  <add>
                    <time />
                    <add>
                      <time />
                      <add>
                        <div>
                          <lrf />
                          <lrf />
                        </div>
                        <time />
                      </add>
                    </add>
                  </add>
                </sub>
              </cos>
              <sin>
                <mul>
                  <div>
                    <add>
                      <cos>
                        <sub>
                          <segment_id />
                          <add>
                            <time />
                            <pi />
                          </add>
                        </sub>
                      </cos>
                      <add>
                        <mul>
                          <sin>
                            <cos>
                              <pi />
                            </cos>
                          </sin>
                          <div>
                            <segment_id />
                            <pi />
                          </div>
                        </mul>
                        <time />
                      </add>
                    </add>
                    <add>
                      <time />
                      <time />
                    </add>
                  </div>
                  <sin>
                    <lrf />
                  </sin>
                </mul>
              </sin>
            </add>
            <pi />
          </div>
        </add>
      </horizontal>
      <vertical>
        <sin>
          <adf />
        </sin>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="7" fitness="92.5498484501138" generation="59" index="98" scene="corridor" terrain="rough" map_seed="8483972788081727274" trial_seeds="18404015165029112529">
    <genome version="2">
      <lrf orientation="173" range="93" threshold="12" />
      <horizontal>
        <add>
          <cos>
            <sub>
              <segment_id />
              <add>
                <time />
                <pi />
              </add>
            </sub>
          </cos>
          <div>
            <lrf />
            <pi />
          </div>
        </add>
      </horizontal>
      <vertical>
        <sin>
          <sin>
            <adf />
          </sin>
        </sin>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="8" fitness="88.90956685487146" generation="58" index="185" scene="corridor" terrain="rough" map_seed="7313675509749320427" trial_seeds="375399825144387676">
    <genome version="2">
      <lrf orientation="173" range="93" threshold="42" />
      <horizontal>
        <add>
          <cos>
            <sub>
              <segment_id />
              <add>
                <time />
                <pi />
              </add>
            </sub>
          </cos>
          <div>
            <add>
              <cos>
                <sub>
                  <segment_id />
                  <add>
                    <time />
                    <pi />
                  </add>
                </sub>
              </cos>
              <div>
                <add>
                  <cos>
                    <sub>
                      <segment_id />
                      <add>
                        <time />
                        <pi />
                      </add>
                    </sub>
                  </cos>
                  <div>
                    <lrf />
                    <pi />
                  </div>
                </add>
                <pi />
              </div>
            </add>
            <pi />
          </div>
        </add>
      </horizontal>
      <vertical>
        <sin>
          <sin>
            <sin>
              <adf />
            </sin>
          </sin>
        </sin>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="9" fitness="88.74071863206699" generation="58" index="77" scene="corridor" terrain="rough" map_seed="7313675509749320427" trial_seeds="375399825144387676">
    <genome version="2">
      <lrf orientation="173" range="115" threshold="7" />
      <horizontal>
        <add>
          <cos>
            <sub>
              <segment_id />
              <add>
                <time />
                <pi />
              </add>
            </sub>
          </cos>
          <div>
            <pi />
            <time />
          </div>
        </add>
      </horizontal>
      <vertical>
        <sin>
          <sin>
            <adf />
          </sin>
        </sin>
      </vertical>
    </genome>
  </entry>
</hall_of_fame>
