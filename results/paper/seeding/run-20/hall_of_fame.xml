<?xml version="1.0" encoding="UTF-8"?>
<hall_of_fame version="1" size="10" aggregate="mean">
  <entry stage="2" rank="0" fitness="120" generation="23" index="142" scene="corridor" terrain="rough" map_seed="6928516811432198356" trial_seeds="8833293365270420539">
    <genome version="2">
      <lrf orientation="55" range="150" threshold="132" />
      <horizontal>
        <mul>
          <mul>
            <time />
            <time />
          </mul>
          <mul>
            <add>
              <time />
              <segment_id />
            </add>
            <cos>
              <add>
                <time />
                <segment_id />
              </add>
            </cos>
          </mul>
        </mul>
      </horizontal>
      <vertical>
        <add>
          <adf />
          <div>
            <adf />
            <const value="1.5165939230017074" />
          </div>
        </add>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="1" fitness="113.20207986604855" generation="19" index="0" scene="corridor" terrain="rough" map_seed="1060617092681879202" trial_seeds="9105210946757340366">
    <genome version="2">
      <lrf orientation="73" range="190" threshold="220" />
      <horizontal>
        <mul>
          <add>
            <time />
            <segment_id />
          </add>
          <cos>
            <add>
              <time />
              <segment_id />
            </add>
          </cos>
        </mul>
      </horizontal>
      <vertical>
        <add>
          <adf />
          <cos>
            <time />
          </cos>
        </add>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="2" fitness="113.20207986604855" generation="19" index="1" scene="corridor" terrain="rough" map_seed="1060617092681879202" trial_seeds="9105210946757340366">
    <genome version="2">
      <lrf orientation="73" range="190" threshold="224" />
      <horizontal>
        <mul>
          <add>
            <time />
            <segment_id />
          </add>
          <cos>
            <add>
              <time />
              <segment_id />
            </add>
          </cos>
        </mul>
      </horizontal>
      <vertical>
        <add>
          <adf />
          <cos>
            <time />
          </cos>
        </add>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="3" fitness="113.20207986604855" generation="19" index="3" scene="corridor" terrain="rough" map_seed="1060617092681879202" trial_seeds="9105210946757340366">
    <genome version="2">
      <lrf orientation="55" range="190" threshold="132" />
      <horizontal>
        <mul>
          <add>
            <time />
            <segment_id />
          </add>
          <cos>
            <add>
              <time />
              <segment_id />
            </add>
          </cos>
        </mul>
      </horizontal>
      <vertical>
        <add>
          <adf />
          <cos>
            <time />
          </cos>
        </add>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="4" fitness="103.26625625233632" generation="22" index="130" scene="corridor" terrain="rough" map_seed="4125472964419368070" trial_seeds="2740241014512459827">
    <genome version="2">
      <lrf orientation="100" range="77" threshold="90" />
      <horizontal>
        <mul>
          <add>
            <add>
              <time />
              <segment_id />
            </add>
            <mul>
              <add>
                <cos>
                  <time />
                </cos>
                <sub>
                  <const value="0.2357185739691654" />
                  <pi />
                </sub>
              </add>
              <cos>
                <mul>
                  <cos>
                    <pi />
                  </cos>
                  <mul>
                    <sub>
                      <mul>
                        <mul>
                          <const value="0.37064293823356187" />
                          <time />
                        </mul>
                        <sin>
                          <segment_id />
                        </sin>
                      </mul>
                      <mul>
                        <mul>
                          <lrf />
                          <div>
                            <add>
                              <lrf />
                              <const value="0.18523792428470287" />
                            </add>
                            <const value="1.4483253168607775" />
                          </div>
                        </mul>
                        <cos>
                          <segment_id />
                        </cos>
                      </mul>
                    </sub>
                    <pi />
                  </mul>
                </mul>
              </cos>
            </mul>
          </add>
          <sin>
            <add>
              <segment_id />
              <time />
            </add>
          </sin>
        </mul>
      </horizontal>
      <vertical>
        <div>
          <mul>
            <adf />
            <cos>
              <pi />
            </cos>
          </mul>
          <div>
            <pi />
            <time />
          </div>
        </div>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="5" fitness="99.14113026810845" generation="23" index="191" scene="corridor" terrain="rough" map_seed="6928516811432198356" trial_seeds="8833293365270420539">
    <genome version="2">
      <lrf orientation="73" range="190" threshold="224" />
      <horizontal>
        <mul>
          <mul>
            <sin>
              <cos>
                <pi />
              </cos>
            </sin>
            <add>
              <cos>
                <mul>
                  <sub>
                    <sin>
                      <cos>
                        <mul>
                          <segment_id />
                          <time />
                        </mul>
                      </cos>
                    </sin>
                    <const value="0.5393149237872565" />
                  </sub>
                  <cos>
                    <sub>
                      <div>
                        <div>
                          <time />
                          <pi />
                        </div>
                        <time />
                      </div>
                      <div>
                        <mul>
                          <const value="0.20406079271332778" />
                          <const value="0.011937660323899202" />
                        </mul>
                        <cos>
                          <div>
                            <lrf />
                            <pi />
                          </div>
                        </cos>
                      </div>
                    </sub>
                  </cos>
                </mul>
              </cos>
              <mul>
                <pi />
                <mul>
                  <sin>
                    <const value="0.17275934318196962" />
                  </sin>
                  <div>
                    <div>
                      <time />
                      <segment_id />
                    </div>
                    <div>
                      <div>
                        <time />
                        <segment_id />
                      </div>
                      <sub>
                        <time />
                        <segment_id />
                      </sub>
                    </div>
                  </div>
                </mul>
              </mul>
            </add>
          </mul>
          <div>
            <add>
              <lrf />
              <const value="0.18523792428470287" />
            </add>
            <cos>
              <add>
                <time />
                <segment_id />
              </add>
            </cos>
          </div>
        </mul>
      </horizontal>
      <vertical>
        <add>
          <adf />
          <cos>
            <time />
          </cos>
        </add>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="6" fitness="93.90156928445525" generation="20" index="40" scene="corridor" terrain="rough" map_seed="5523911458801111111" trial_seeds="7587855655049231892">
    <genome version="2">
      <lrf orientation="100" range="190" threshold="132" />
      <horizontal>
        <mul>
          <add>
            <add>
              <time />
              <segment_id />
            </add>
            <sub>
              <const value="0.2357185739691654" />
              <pi />
            </sub>
          </add>
          <sin>
            <add>
              <segment_id />
              <time />
            </add>
          </sin>
        </mul>
      </horizontal>
      <vertical>
        <div>
          <mul>
            <adf />
            <cos>
              <pi />
            </cos>
          </mul>
          <div>
            <pi />
            <time />
          </div>
        </div>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="7" fitness="87.0077121814038" generation="20" index="69" scene="corridor" terrain="rough" map_seed="5523911458801111111" trial_seeds="7587855655049231892">
    <genome version="2">
      <lrf orientation="55" range="190" threshold="224" />
      <horizontal>
        <mul>
          <mul>
            <time />
            <time />
          </mul>
          <cos>
            <add>
              <time />
              <segment_id />
            </add>
          </cos>
        </mul>
      </horizontal>
      <vertical>
        <add>
          <adf />
          <cos>
            <sin>
              <div>
                <adf />
                <const value="1.5165939230017074" />
              </div>
            </sin>
          </cos>
        </add>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="8" fitness="83.46415601160926" generation="14" index="6" scene="corridor" terrain="rough" map_seed="3885400788242759430" trial_seeds="15950267794151409863">
    <genome version="2">
      <lrf orientation="73" range="150" threshold="224" />
      <horizontal>
        <mul>
          <add>
            <cos>
              <time />
            </cos>
            <sub>
              <const value="0.2357185739691654" />
              <pi />
            </sub>
          </add>
          <cos>
            <add>
              <time />
              <segment_id />
            </add>
          </cos>
        </mul>
      </horizontal>
      <vertical>
        <div>
          <const value="1.4318859724727289" />
          <adf />
        </div>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="9" fitness="83.45066758673008" generation="20" index="124" scene="corridor" terrain="rough" map_seed="5523911458801111111" trial_seeds="7587855655049231892">
    <genome version="2">
      <lrf orientation="73" range="151" threshold="245" />
      <horizontal>
        <mul>
          <add>
            <pi />
            <sub>
              <cos>
                <pi />
              </cos>
              <cos>
                <time />
              </cos>
            </sub>
          </add>
          <cos>
            <add>
              <time />
              <segment_id />
            </add>
          </cos>
        </mul>
      </horizontal>
      <vertical>
        <adf />
      </vertical>
    </genome>
  </entry>
</hall_of_fame>
