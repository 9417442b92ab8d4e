<?xml version="1.0" encoding="UTF-8"?>
<hall_of_fame version="1" size="10" aggregate="mean">
  <entry stage="2" rank="0" fitness="120" generation="19" index="125" scene="corridor" terrain="rough" map_seed="2354030894803577218" trial_seeds="2414687614769467564">
    <genome version="2">
      <lrf orientation="107" range="183" threshold="2" />
      <horizontal>
        <div>
          <time />
          <sin>
            <mul>
              <sin>
                <sin>
                  <sub>
                    <time />
                    <segment_id />
                  </sub>
                </sin>
              </sin>
              <mul>
                <mul>
                  <sin>
                    <cos>
                      <sub>
                        <const value="1.1199019802335046" />
                        <const value="1.5490502185661823" />
                      </sub>
                    </cos>
                  </sin>
                  <add>
                    <pi />
                    <sub>
                      <const value="1.1199019802335046" />
                      <const value="1.5490502185661823" />
                    </sub>
                  </add>
                </mul>
                <const value="0.17650221367482" />
              </mul>
            </mul>
          </sin>
        </div>
      </horizontal>
      <vertical>
        <adf />
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="1" fitness="113.09299172328444" generation="8" index="144" scene="corridor" terrain="rough" map_seed="6719316089158202678" trial_seeds="15436888471945428484">
    <genome version="2">
      <lrf orientation="36" range="31" threshold="120" />
      <horizontal>
        <div>
          <time />
          <sin>
            <mul>
              <sin>
                <sin>
                  <sub>
                    <time />
                    <segment_id />
                  </sub>
                </sin>
              </sin>
              <add>
                <pi />
                <sub>
                  <const value="1.1199019802335046" />
                  <const value="1.5490502185661823" />
                </sub>
              </add>
            </mul>
          </sin>
        </div>
      </horizontal>
      <vertical>
        <mul>
          <adf />
          <add>
            <time />
            <time />
          </add>
        </mul>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="2" fitness="111.35101293864227" generation="3" index="63" scene="corridor" terrain="rough" map_seed="6524028934092060812" trial_seeds="1967357537408338758">
    <genome version="2">
      <lrf orientation="33" range="31" threshold="241" />
      <horizontal>
        <sin>
          <sin>
            <add>
              <time />
              <segment_id />
            </add>
          </sin>
        </sin>
      </horizontal>
      <vertical>
        <sub>
          <sub>
            <segment_id />
            <segment_id />
          </sub>
          <sin>
            <adf />
          </sin>
        </sub>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="3" fitness="106.61180320994842" generation="6" index="0" scene="corridor" terrain="rough" map_seed="1236064218529134627" trial_seeds="681407117686169986">
    <genome version="2">
      <lrf orientation="36" range="118" threshold="219" />
      <horizontal>
        <div>
          <time />
          <sin>
            <mul>
              <sin>
                <sin>
                  <sub>
                    <time />
                    <segment_id />
                  </sub>
                </sin>
              </sin>
              <add>
                <pi />
                <sub>
                  <const value="1.1199019802335046" />
                  <const value="1.5490502185661823" />
                </sub>
              </add>
            </mul>
          </sin>
        </div>
      </horizontal>
      <vertical>
        <mul>
          <adf />
          <div>
            <time />
            <segment_id />
          </div>
        </mul>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="4" fitness="106.61180320994842" generation="6" index="1" scene="corridor" terrain="rough" map_seed="1236064218529134627" trial_seeds="681407117686169986">
    <genome version="2">
      <lrf orientation="36" range="121" threshold="204" />
      <horizontal>
        <div>
          <time />
          <sin>
            <mul>
              <sin>
                <sin>
                  <sub>
                    <time />
                    <segment_id />
                  </sub>
                </sin>
              </sin>
              <add>
                <pi />
                <sub>
                  <const value="1.1199019802335046" />
                  <const value="1.5490502185661823" />
                </sub>
              </add>
            </mul>
          </sin>
        </div>
      </horizontal>
      <vertical>
        <mul>
          <adf />
          <div>
            <time />
            <segment_id />
          </div>
        </mul>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="5" fitness="106.61180320994842" generation="6" index="87" scene="corridor" terrain="rough" map_seed="1236064218529134627" trial_seeds="681407117686169986">
    <genome version="2">
      <lrf orientation="36" range="43" threshold="28" />
      <horizontal>
        <div>
          <time />
          <sin>
            <mul>
              <sin>
                <sin>
                  <sub>
                    <time />
                    <segment_id />
                  </sub>
                </sin>
              </sin>
              <add>
                <pi />
                <sub>
                  <const value="1.1199019802335046" />
                  <const value="1.5490502185661823" />
                </sub>
              </add>
            </mul>
          </sin>
        </div>
      </horizontal>
      <vertical>
        <mul>
          <adf />
          <div>
            <time />
            <segment_id />
          </div>
        </mul>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="6" fitness="102.71032520712544" generation="4" index="62" scene="corridor" terrain="rough" map_seed="5571898259412890107" trial_seeds="6688708540671339638">
    <genome version="2">
      <lrf orientation="36" range="31" threshold="125" />
      <horizontal>
        <div>
          <time />
          <sin>
            <mul>
              <sin>
                <sin>
                  <sub>
                    <time />
                    <segment_id />
                  </sub>
                </sin>
              </sin>
              <add>
                <pi />
                <sub>
                  <const value="1.1199019802335046" />
                  <const value="1.5490502185661823" />
                </sub>
              </add>
            </mul>
          </sin>
        </div>
      </horizontal>
      <vertical>
        <mul>
          <adf />
          <sub>
            <time />
            <mul>
              <adf />
              <sub>
                <segment_id />
                <segment_id />
              </sub>
            </mul>
          </sub>
        </mul>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="7" fitness="102.71032520712544" generation="4" index="110" scene="corridor" terrain="rough" map_seed="5571898259412890107" trial_seeds="6688708540671339638">
    <genome version="2">
      <lrf orientation="36" range="179" threshold="32" />
      <horizontal>
        <div>
          <time />
          <sin>
            <mul>
              <sin>
                <sin>
                  <sub>
                    <time />
                    <segment_id />
                  </sub>
                </sin>
              </sin>
              <add>
                <pi />
                <sub>
                  <const value="1.1199019802335046" />
                  <const value="1.5490502185661823" />
                </sub>
              </add>
            </mul>
          </sin>
        </div>
      </horizontal>
      <vertical>
        <mul>
          <adf />
          <sub>
            <time />
            <mul>
              <adf />
              <sub>
                <segment_id />
                <segment_id />
              </sub>
            </mul>
          </sub>
        </mul>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="8" fitness="102.71032520712544" generation="4" index="119" scene="corridor" terrain="rough" map_seed="5571898259412890107" trial_seeds="6688708540671339638">
    <genome version="2">
      <lrf orientation="36" range="179" threshold="53" />
      <horizontal>
        <div>
          <time />
          <sin>
            <mul>
              <sin>
                <sin>
                  <sub>
                    <time />
                    <segment_id />
                  </sub>
                </sin>
              </sin>
              <add>
                <pi />
                <sub>
                  <const value="1.1199019802335046" />
                  <const value="1.5490502185661823" />
                </sub>
              </add>
            </mul>
          </sin>
        </div>
      </horizontal>
      <vertical>
        <mul>
          <adf />
          <sub>
            <time />
            <mul>
              <adf />
              <sub>
                <segment_id />
                <segment_id />
              </sub>
            </mul>
          </sub>
        </mul>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="9" fitness="102.71032520712544" generation="4" index="135" scene="corridor" terrain="rough" map_seed="5571898259412890107" trial_seeds="6688708540671339638">
    <genome version="2">
      <lrf orientation="36" range="116" threshold="2" />
      <horizontal>
        <div>
          <time />
          <sin>
            <mul>
              <sin>
                <sin>
                  <sub>
                    <time />
                    <segment_id />
                  </sub>
                </sin>
              </sin>
              <add>
                <pi />
                <sub>
                  <const value="1.1199019802335046" />
                  <const value="1.5490502185661823" />
                </sub>
              </add>
            </mul>
          </sin>
        </div>
      </horizontal>
      <vertical>
        <mul>
          <adf />
          <sub>
            <time />
            <mul>
              <adf />
              <sub>
                <segment_id />
                <segment_id />
              </sub>
            </mul>
          </sub>
        </mul>
      </vertical>
    </genome>
  </entry>
</hall_of_fame>
