<?xml version="1.0" encoding="UTF-8"?>
<hall_of_fame version="1" size="10" aggregate="mean">
  <entry stage="1" rank="0" fitness="90.0238097408732" generation="32" index="151" scene="plain" terrain="smooth" map_seed="1" trial_seeds="15413123470196424567">
    <genome version="2">
      <lrf orientation="61" range="90" threshold="127" />
      <horizontal>
        <mul>
          <div>
            <mul>
              <add>
                <mul>
                  <pi />
                  <sub>
                    <const value="1.1199019802335046" />
                    <const value="1.5490502185661823" />
                  </sub>
                </mul>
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
                      <sub>
                        <time />
                        <pi />
                      </sub>
                      <const value="1.5490502185661823" />
                    </sub>
                  </add>
                </mul>
              </add>
              <segment_id />
            </mul>
            <pi />
          </div>
          <add>
            <sub>
              <sub>
                <pi />
                <pi />
              </sub>
              <mul>
                <segment_id />
                <add>
                  <pi />
                  <sub>
                    <sin>
                      <time />
                    </sin>
                    <const value="1.5490502185661823" />
                  </sub>
                </add>
              </mul>
            </sub>
            <cos>
              <sin>
                <add>
                  <sub>
                    <sub>
                      <pi />
                      <pi />
                    </sub>
                    <sub>
                      <sub>
                        <time />
                        <pi />
                      </sub>
                      <add>
                        <time />
                        <segment_id />
                      </add>
                    </sub>
                  </sub>
                  <cos>
                    <sub>
                      <time />
                      <segment_id />
                    </sub>
                  </cos>
                </add>
              </sin>
            </cos>
          </add>
        </mul>
      </horizontal>
      <vertical>
        <mul>
          <add>
            <pi />
            <sub>
              <cos>
                <mul>
                  <segment_id />
                  <adf />
                </mul>
              </cos>
              <adf />
            </sub>
          </add>
          <cos>
            <sin>
              <sub>
                <add>
                  <sub>
                    <pi />
                    <pi />
                  </sub>
                  <cos>
                    <time />
                  </cos>
                </add>
                <adf />
              </sub>
            </sin>
          </cos>
        </mul>
      </vertical>
    </genome>
  </entry>
  <entry stage="1" rank="1" fitness="85.08824234893275" generation="22" index="83" scene="plain" terrain="smooth" map_seed="1" trial_seeds="8249613291754973507">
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
  <entry stage="1" rank="2" fitness="70.58345143241822" generation="38" index="9" scene="plain" terrain="smooth" map_seed="1" trial_seeds="8945890554318681322">
    <genome version="2">
      <lrf orientation="61" range="90" threshold="127" />
      <horizontal>
        <mul>
          <mul>
            <sub>
              <const value="1.1199019802335046" />
              <sub>
                <const value="1.1199019802335046" />
                <const value="1.5490502185661823" />
              </sub>
            </sub>
            <sub>
              <const value="1.1199019802335046" />
              <const value="1.5490502185661823" />
            </sub>
          </mul>
          <sin>
            <add>
              <time />
              <segment_id />
            </add>
          </sin>
        </mul>
      </horizontal>
      <vertical>
        <sub>
          <cos>
            <sub>
              <sub>
                <pi />
                <add>
                  <mul>
                    <time />
                    <sub>
                      <time />
                      <adf />
                    </sub>
                  </mul>
                  <cos>
                    <sin>
                      <mul>
                        <segment_id />
                        <sub>
                          <pi />
                          <pi />
                        </sub>
                      </mul>
                    </sin>
                  </cos>
                </add>
              </sub>
              <pi />
            </sub>
          </cos>
          <sin>
            <sin>
              <adf />
            </sin>
          </sin>
        </sub>
      </vertical>
    </genome>
  </entry>
  <entry stage="1" rank="3" fitness="67.261829120893" generation="37" index="2" scene="plain" terrain="smooth" map_seed="1" trial_seeds="2086314039248836153">
    <genome version="2">
      <lrf orientation="61" range="90" threshold="127" />
      <horizontal>
        <mul>
          <mul>
            <sub>
              <const value="1.1199019802335046" />
              <sub>
                <const value="1.1199019802335046" />
                <const value="1.5490502185661823" />
              </sub>
            </sub>
            <sub>
              <const value="1.1199019802335046" />
              <const value="1.5490502185661823" />
            </sub>
          </mul>
          <sin>
            <add>
              <time />
              <segment_id />
            </add>
          </sin>
        </mul>
      </horizontal>
      <vertical>
        <sub>
          <cos>
            <sub>
              <sub>
                <pi />
                <add>
                  <cos>
                    <time />
                  </cos>
                  <cos>
                    <sin>
                      <mul>
                        <segment_id />
                        <adf />
                      </mul>
                    </sin>
                  </cos>
                </add>
              </sub>
              <pi />
            </sub>
          </cos>
          <sin>
            <sin>
              <adf />
            </sin>
          </sin>
        </sub>
      </vertical>
    </genome>
  </entry>
  <entry stage="1" rank="4" fitness="58.3914414272738" generation="3" index="161" scene="plain" terrain="smooth" map_seed="1" trial_seeds="2671571214501454981">
    <genome version="2">
      <lrf orientation="33" range="31" threshold="127" />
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
  <entry stage="1" rank="5" fitness="57.13385174175438" generation="24" index="96" scene="plain" terrain="smooth" map_seed="1" trial_seeds="8873474704419401118">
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
            <pi />
          </sub>
        </mul>
      </vertical>
    </genome>
  </entry>
  <entry stage="1" rank="6" fitness="55.747678529280485" generation="18" index="161" scene="plain" terrain="smooth" map_seed="1" trial_seeds="4759202882117833879">
    <genome version="2">
      <lrf orientation="235" range="142" threshold="73" />
      <horizontal>
        <sin>
          <div>
            <sin>
              <sin>
                <add>
                  <time />
                  <segment_id />
                </add>
              </sin>
            </sin>
            <sin>
              <sub>
                <const value="1.1199019802335046" />
                <const value="1.5490502185661823" />
              </sub>
            </sin>
          </div>
        </sin>
      </horizontal>
      <vertical>
        <sin>
          <add>
            <add>
              <time />
              <mul>
                <sin>
                  <sub>
                    <segment_id />
                    <time />
                  </sub>
                </sin>
                <div>
                  <pi />
                  <time />
                </div>
              </mul>
            </add>
            <cos>
              <time />
            </cos>
          </add>
        </sin>
      </vertical>
    </genome>
  </entry>
  <entry stage="1" rank="7" fitness="52.57810483820756" generation="10" index="0" scene="plain" terrain="smooth" map_seed="1" trial_seeds="178970395341468718">
    <genome version="2">
      <lrf orientation="84" range="182" threshold="20" />
      <horizontal>
        <mul>
          <add>
            <const value="0.8141538724936159" />
            <div>
              <sin>
                <sin>
                  <add>
                    <time />
                    <segment_id />
                  </add>
                </sin>
              </sin>
              <cos>
                <pi />
              </cos>
            </div>
          </add>
          <add>
            <pi />
            <sub>
              <const value="1.1199019802335046" />
              <const value="1.5490502185661823" />
            </sub>
          </add>
        </mul>
      </horizontal>
      <vertical>
        <sub>
          <adf />
          <pi />
        </sub>
      </vertical>
    </genome>
  </entry>
  <entry stage="1" rank="8" fitness="52.44592592026756" generation="37" index="1" scene="plain" terrain="smooth" map_seed="1" trial_seeds="2086314039248836153">
    <genome version="2">
      <lrf orientation="61" range="90" threshold="127" />
      <horizontal>
        <mul>
          <mul>
            <sub>
              <const value="1.1199019802335046" />
              <sub>
                <const value="1.1199019802335046" />
                <const value="1.5490502185661823" />
              </sub>
            </sub>
            <sub>
              <const value="1.1199019802335046" />
              <const value="1.5490502185661823" />
            </sub>
          </mul>
          <sin>
            <add>
              <time />
              <segment_id />
            </add>
          </sin>
        </mul>
      </horizontal>
      <vertical>
        <sub>
          <cos>
            <sub>
              <sub>
                <pi />
                <add>
                  <cos>
                    <time />
                  </cos>
                  <cos>
                    <sin>
                      <mul>
                        <segment_id />
                        <sub>
                          <pi />
                          <pi />
                        </sub>
                      </mul>
                    </sin>
                  </cos>
                </add>
              </sub>
              <pi />
            </sub>
          </cos>
          <sin>
            <sin>
              <adf />
            </sin>
          </sin>
        </sub>
      </vertical>
    </genome>
  </entry>
  <entry stage="1" rank="9" fitness="52.44592592026756" generation="37" index="168" scene="plain" terrain="smooth" map_seed="1" trial_seeds="2086314039248836153">
    <genome version="2">
      <lrf orientation="61" range="90" threshold="127" />
      <horizontal>
        <mul>
          <mul>
            <sub>
              <const value="1.1199019802335046" />
              <sub>
                <const value="1.1199019802335046" />
                <const value="1.5490502185661823" />
              </sub>
            </sub>
            <sub>
              <const value="1.1199019802335046" />
              <const value="1.5490502185661823" />
            </sub>
          </mul>
          <sin>
            <add>
              <time />
              <segment_id />
            </add>
          </sin>
        </mul>
      </horizontal>
      <vertical>
        <sub>
          <cos>
            <sub>
              <sub>
                <pi />
                <add>
                  <cos>
                    <time />
                  </cos>
                  <cos>
                    <sin>
                      <mul>
                        <segment_id />
                        <mul>
                          <mul>
                            <cos>
                              <time />
                            </cos>
                            <sub>
                              <pi />
                              <pi />
                            </sub>
                          </mul>
                          <time />
                        </mul>
                      </mul>
                    </sin>
                  </cos>
                </add>
              </sub>
              <pi />
            </sub>
          </cos>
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
