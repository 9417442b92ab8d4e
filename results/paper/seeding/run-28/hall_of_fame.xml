<?xml version="1.0" encoding="UTF-8"?>
<hall_of_fame version="1" size="10" aggregate="mean">
  <entry stage="2" rank="0" fitness="75.49518452887679" generation="33" index="3" scene="corridor" terrain="rough" map_seed="3534408637632634302" trial_seeds="13544622339385871654">
    <genome version="2">
      <lrf orientation="3" range="178" threshold="71" />
      <horizontal>
        <cos>
          <sub>
            <sub>
              <add>
                <time />
                <lrf />
              </add>
              <sub>
                <segment_id />
                <pi />
              </sub>
            </sub>
            <sin>
              <lrf />
            </sin>
          </sub>
        </cos>
      </horizontal>
      <vertical>
        <sub>
          <sin>
            <mul>
              <const value="0.37472774202068493" />
              <lrf />
            </mul>
          </sin>
          <sub>
            <sin>
              <time />
            </sin>
            <div>
              <adf />
              <const value="0.5906126720264784" />
            </div>
          </sub>
        </sub>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="1" fitness="71.04371013924789" generation="25" index="2" scene="corridor" terrain="rough" map_seed="2803353920666854018" trial_seeds="7887423464322942876">
    <genome version="2">
      <lrf orientation="3" range="144" threshold="43" />
      <horizontal>
        <cos>
          <sub>
            <sub>
              <add>
                <time />
                <lrf />
              </add>
              <sub>
                <segment_id />
                <pi />
              </sub>
            </sub>
            <sin>
              <lrf />
            </sin>
          </sub>
        </cos>
      </horizontal>
      <vertical>
        <sub>
          <sin>
            <mul>
              <const value="0.37472774202068493" />
              <lrf />
            </mul>
          </sin>
          <sub>
            <sin>
              <time />
            </sin>
            <div>
              <adf />
              <const value="0.5906126720264784" />
            </div>
          </sub>
        </sub>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="2" fitness="69.50444547309955" generation="38" index="40" scene="corridor" terrain="rough" map_seed="7498176601187632554" trial_seeds="17249505986135525434">
    <genome version="2">
      <lrf orientation="3" range="88" threshold="71" />
      <horizontal>
        <cos>
          <sub>
            <sub>
              <add>
                <time />
                <lrf />
              </add>
              <sub>
                <segment_id />
                <pi />
              </sub>
            </sub>
            <sin>
              <lrf />
            </sin>
          </sub>
        </cos>
      </horizontal>
      <vertical>
        <sub>
          <sin>
            <mul>
              <const value="0.37472774202068493" />
              <lrf />
            </mul>
          </sin>
          <sub>
            <sin>
              <time />
            </sin>
            <div>
              <adf />
              <const value="0.5906126720264784" />
            </div>
          </sub>
        </sub>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="3" fitness="62.21390643778982" generation="9" index="8" scene="corridor" terrain="smooth" map_seed="1" trial_seeds="15675522294425493557">
    <genome version="2">
      <lrf orientation="5" range="26" threshold="113" />
      <horizontal>
        <cos>
          <div>
            <lrf />
            <lrf />
          </div>
        </cos>
      </horizontal>
      <vertical>
        <cos>
          <sub>
            <segment_id />
            <mul>
              <adf />
              <add>
                <sub>
                  <pi />
                  <adf />
                </sub>
                <time />
              </add>
            </mul>
          </sub>
        </cos>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="4" fitness="62.21390643778982" generation="9" index="11" scene="corridor" terrain="smooth" map_seed="1" trial_seeds="15675522294425493557">
    <genome version="2">
      <lrf orientation="5" range="113" threshold="166" />
      <horizontal>
        <cos>
          <div>
            <lrf />
            <lrf />
          </div>
        </cos>
      </horizontal>
      <vertical>
        <cos>
          <sub>
            <segment_id />
            <mul>
              <adf />
              <add>
                <sub>
                  <pi />
                  <adf />
                </sub>
                <time />
              </add>
            </mul>
          </sub>
        </cos>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="5" fitness="62.21390643778982" generation="9" index="14" scene="corridor" terrain="smooth" map_seed="1" trial_seeds="15675522294425493557">
    <genome version="2">
      <lrf orientation="5" range="86" threshold="43" />
      <horizontal>
        <cos>
          <div>
            <lrf />
            <lrf />
          </div>
        </cos>
      </horizontal>
      <vertical>
        <cos>
          <sub>
            <segment_id />
            <mul>
              <adf />
              <add>
                <sub>
                  <pi />
                  <adf />
                </sub>
                <time />
              </add>
            </mul>
          </sub>
        </cos>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="6" fitness="62.21390643778982" generation="9" index="49" scene="corridor" terrain="smooth" map_seed="1" trial_seeds="15675522294425493557">
    <genome version="2">
      <lrf orientation="5" range="78" threshold="4" />
      <horizontal>
        <cos>
          <div>
            <lrf />
            <lrf />
          </div>
        </cos>
      </horizontal>
      <vertical>
        <cos>
          <sub>
            <segment_id />
            <mul>
              <adf />
              <add>
                <sub>
                  <pi />
                  <adf />
                </sub>
                <time />
              </add>
            </mul>
          </sub>
        </cos>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="7" fitness="60.658494739476126" generation="36" index="59" scene="corridor" terrain="rough" map_seed="5642333893751660427" trial_seeds="6489663330948849167">
    <genome version="2">
      <lrf orientation="3" range="178" threshold="71" />
      <horizontal>
        <cos>
          <sub>
            <sub>
              <add>
                <time />
                <lrf />
              </add>
              <sub>
                <segment_id />
                <pi />
              </sub>
            </sub>
            <sin>
              <lrf />
            </sin>
          </sub>
        </cos>
      </horizontal>
      <vertical>
        <sub>
          <cos>
            <time />
          </cos>
          <sub>
            <sin>
              <time />
            </sin>
            <div>
              <adf />
              <const value="0.5906126720264784" />
            </div>
          </sub>
        </sub>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="8" fitness="60.1549692635763" generation="9" index="32" scene="corridor" terrain="smooth" map_seed="1" trial_seeds="15675522294425493557">
    <genome version="2">
      <lrf orientation="11" range="26" threshold="71" />
      <horizontal>
        <sin>
          <sub>
            <mul>
              <cos>
                <const value="0.9579491319817655" />
              </cos>
              <sub>
                <add>
                  <time />
                  <lrf />
                </add>
                <sub>
                  <sin>
                    <pi />
                  </sin>
                  <cos>
                    <time />
                  </cos>
                </sub>
              </sub>
            </mul>
            <sub>
              <const value="0.21093635957810508" />
              <segment_id />
            </sub>
          </sub>
        </sin>
      </horizontal>
      <vertical>
        <cos>
          <add>
            <lrf />
            <const value="1.8591288920328644" />
          </add>
        </cos>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="9" fitness="56.903715707067164" generation="36" index="14" scene="corridor" terrain="rough" map_seed="5642333893751660427" trial_seeds="6489663330948849167">
    <genome version="2">
      <lrf orientation="5" range="113" threshold="43" />
      <horizontal>
        <cos>
          <mul>
            <sub>
              <add>
                <time />
                <lrf />
              </add>
              <sub>
                <segment_id />
                <pi />
              </sub>
            </sub>
            <mul>
              <time />
              <sin>
                <cos>
                  <mul>
                    <time />
                    <sin>
                      <mul>
                        <mul>
                          <add>
                            <time />
                            <lrf />
                          </add>
                          <sin>
                            <segment_id />
                          </sin>
                        </mul>
                        <mul>
                          <sin>
                            <cos>
                              <cos>
                                <sin>
                                  <cos>
                                    <mul>
                                      <mul>
                                        <time />
                                        <sin>
                                          <cos>
                                            <add>
                                              <time />
                                              <lrf />
                                            </add>
                                          </cos>
                                        </sin>
                                      </mul>
                                      <div>
                                        <time />
                                        <const value="1.273339567453069" />
                                      </div>
                                    </mul>
                                  </cos>
                                </sin>
                              </cos>
                            </cos>
                          </sin>
                          <sub>
                            <div>
                              <pi />
                              <pi />
                            </div>
                            <segment_id />
                          </sub>
                        </mul>
                      </mul>
                    </sin>
                  </mul>
                </cos>
              </sin>
            </mul>
          </mul>
        </cos>
      </horizontal>
      <vertical>
        <cos>
          <sub>
            <sub>
              <time />
              <segment_id />
            </sub>
            <mul>
              <cos>
                <add>
                  <sub>
                    <lrf />
                    <segment_id />
                  </sub>
                  <div>
                    <cos>
                      <time />
                    </cos>
                    <cos>
                      <sub>
                        <sub>
                          <time />
                          <segment_id />
                        </sub>
                        <div>
                          <pi />
                          <const value="1.8192757154126085" />
                        </div>
                      </sub>
                    </cos>
                  </div>
                </add>
              </cos>
              <div>
                <sub>
                  <sub>
                    <div>
                      <cos>
                        <pi />
                      </cos>
                      <add>
                        <lrf />
                        <lrf />
                      </add>
                    </div>
                    <sub>
                      <const value="1.172735295456421" />
                      <lrf />
                    </sub>
                  </sub>
                  <sub>
                    <const value="1.172735295456421" />
                    <lrf />
                  </sub>
                </sub>
                <mul>
                  <div>
                    <pi />
                    <const value="1.8192757154126085" />
                  </div>
                  <cos>
                    <pi />
                  </cos>
                </mul>
              </div>
            </mul>
          </sub>
        </cos>
      </vertical>
    </genome>
  </entry>
</hall_of_fame>
