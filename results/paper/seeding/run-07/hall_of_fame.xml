<?xml version="1.0" encoding="UTF-8"?>
<hall_of_fame version="1" size="10" aggregate="mean">
  <entry stage="2" rank="0" fitness="120" generation="11" index="90" scene="corridor" terrain="rough" map_seed="1091398662677040057" trial_seeds="12975469878743739722">
    <genome version="2">
      <lrf orientation="143" range="241" threshold="182" />
      <horizontal>
        <sin>
          <sub>
            <sub>
              <segment_id />
              <time />
            </sub>
            <sub>
              <pi />
              <cos>
                <sin>
                  <sub>
                    <sub>
                      <segment_id />
                      <sin>
                        <sub>
                          <pi />
                          <time />
                        </sub>
                      </sin>
                    </sub>
                    <add>
                      <time />
                      <segment_id />
                    </add>
                  </sub>
                </sin>
              </cos>
            </sub>
          </sub>
        </sin>
      </horizontal>
      <vertical>
        <sub>
          <div>
            <sin>
              <adf />
            </sin>
            <pi />
          </div>
          <sin>
            <sub>
              <div>
                <adf />
                <time />
              </div>
              <sin>
                <sin>
                  <adf />
                </sin>
              </sin>
            </sub>
          </sin>
        </sub>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="1" fitness="109.28704500259249" generation="4" index="135" scene="corridor" terrain="rough" map_seed="6062455900500284465" trial_seeds="7788394678476450379">
    <genome version="2">
      <lrf orientation="16" range="105" threshold="10" />
      <horizontal>
        <cos>
          <sub>
            <const value="0.25812254046940053" />
            <add>
              <segment_id />
              <time />
            </add>
          </sub>
        </cos>
      </horizontal>
      <vertical>
        <sub>
          <div>
            <adf />
            <time />
          </div>
          <sin>
            <sin>
              <adf />
            </sin>
          </sin>
        </sub>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="2" fitness="109.28704500259249" generation="4" index="182" scene="corridor" terrain="rough" map_seed="6062455900500284465" trial_seeds="7788394678476450379">
    <genome version="2">
      <lrf orientation="16" range="201" threshold="186" />
      <horizontal>
        <cos>
          <sub>
            <const value="0.25812254046940053" />
            <add>
              <segment_id />
              <time />
            </add>
          </sub>
        </cos>
      </horizontal>
      <vertical>
        <sub>
          <div>
            <adf />
            <time />
          </div>
          <sin>
            <sin>
              <adf />
            </sin>
          </sin>
        </sub>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="3" fitness="103.82967936994716" generation="0" index="2" scene="corridor" terrain="smooth" map_seed="1" trial_seeds="9283475156029146724">
    <genome version="2">
      <lrf orientation="143" range="241" threshold="225" />
      <horizontal>
        <sin>
          <sub>
            <sub>
              <segment_id />
              <time />
            </sub>
            <mul>
              <const value="1.4018315591148758" />
              <pi />
            </mul>
          </sub>
        </sin>
      </horizontal>
      <vertical>
        <sub>
          <div>
            <div>
              <sin>
                <div>
                  <pi />
                  <mul>
                    <const value="1.7435128283206762" />
                    <pi />
                  </mul>
                </div>
              </sin>
              <mul>
                <time />
                <adf />
              </mul>
            </div>
            <pi />
          </div>
          <sin>
            <sin>
              <adf />
            </sin>
          </sin>
        </sub>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="4" fitness="93.89961060715864" generation="5" index="127" scene="corridor" terrain="rough" map_seed="802907997374557206" trial_seeds="17567422198524331527">
    <genome version="2">
      <lrf orientation="16" range="201" threshold="186" />
      <horizontal>
        <cos>
          <sub>
            <segment_id />
            <time />
          </sub>
        </cos>
      </horizontal>
      <vertical>
        <sub>
          <div>
            <adf />
            <time />
          </div>
          <sin>
            <sin>
              <adf />
            </sin>
          </sin>
        </sub>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="5" fitness="90.1455771731589" generation="5" index="11" scene="corridor" terrain="rough" map_seed="802907997374557206" trial_seeds="17567422198524331527">
    <genome version="2">
      <lrf orientation="143" range="145" threshold="202" />
      <horizontal>
        <sin>
          <cos>
            <sub>
              <const value="0.25812254046940053" />
              <add>
                <segment_id />
                <time />
              </add>
            </sub>
          </cos>
        </sin>
      </horizontal>
      <vertical>
        <sub>
          <div>
            <div>
              <sin>
                <div>
                  <pi />
                  <cos>
                    <div>
                      <add>
                        <sin>
                          <adf />
                        </sin>
                        <sin>
                          <pi />
                        </sin>
                      </add>
                      <sub>
                        <cos>
                          <time />
                        </cos>
                        <sin>
                          <pi />
                        </sin>
                      </sub>
                    </div>
                  </cos>
                </div>
              </sin>
              <mul>
                <time />
                <adf />
              </mul>
            </div>
            <pi />
          </div>
          <sin>
            <sin>
              <adf />
            </sin>
          </sin>
        </sub>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="6" fitness="87.79956867701358" generation="6" index="176" scene="corridor" terrain="rough" map_seed="7707551264505224344" trial_seeds="18040360649145839374">
    <genome version="2">
      <lrf orientation="143" range="84" threshold="155" />
      <horizontal>
        <sin>
          <sub>
            <sub>
              <segment_id />
              <time />
            </sub>
            <mul>
              <const value="1.4018315591148758" />
              <pi />
            </mul>
          </sub>
        </sin>
      </horizontal>
      <vertical>
        <sub>
          <div>
            <div>
              <sin>
                <div>
                  <pi />
                  <cos>
                    <div>
                      <add>
                        <sin>
                          <adf />
                        </sin>
                        <sin>
                          <pi />
                        </sin>
                      </add>
                      <sub>
                        <cos>
                          <time />
                        </cos>
                        <mul>
                          <sin>
                            <sin>
                              <adf />
                            </sin>
                          </sin>
                          <adf />
                        </mul>
                      </sub>
                    </div>
                  </cos>
                </div>
              </sin>
              <mul>
                <time />
                <adf />
              </mul>
            </div>
            <pi />
          </div>
          <sin>
            <sin>
              <adf />
            </sin>
          </sin>
        </sub>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="7" fitness="85.7645037890715" generation="9" index="9" scene="corridor" terrain="rough" map_seed="6280540169835956403" trial_seeds="1783407574335707300">
    <genome version="2">
      <lrf orientation="143" range="159" threshold="122" />
      <horizontal>
        <sin>
          <sub>
            <sub>
              <segment_id />
              <time />
            </sub>
            <pi />
          </sub>
        </sin>
      </horizontal>
      <vertical>
        <sub>
          <div>
            <adf />
            <time />
          </div>
          <sin>
            <sin>
              <adf />
            </sin>
          </sin>
        </sub>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="8" fitness="85.7645037890715" generation="9" index="96" scene="corridor" terrain="rough" map_seed="6280540169835956403" trial_seeds="1783407574335707300">
    <genome version="2">
      <lrf orientation="143" range="241" threshold="198" />
      <horizontal>
        <sin>
          <sub>
            <sub>
              <segment_id />
              <time />
            </sub>
            <pi />
          </sub>
        </sin>
      </horizontal>
      <vertical>
        <sub>
          <div>
            <adf />
            <time />
          </div>
          <sin>
            <sin>
              <adf />
            </sin>
          </sin>
        </sub>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="9" fitness="85.7645037890715" generation="9" index="98" scene="corridor" terrain="rough" map_seed="6280540169835956403" trial_seeds="1783407574335707300">
    <genome version="2">
      <lrf orientation="143" range="241" threshold="90" />
      <horizontal>
        <sin>
          <sub>
            <sub>
              <segment_id />
              <time />
            </sub>
            <pi />
          </sub>
        </sin>
      </horizontal>
      <vertical>
        <sub>
          <div>
            <adf />
            <time />
          </div>
          <sin>
            <sin>
              <adf />
            </sin>
          </sin>
        </sub>
      </vertical>
    </genome>
  </entry>
</hall_of_fame>
