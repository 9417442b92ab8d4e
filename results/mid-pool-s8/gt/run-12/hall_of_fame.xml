<?xml version="1.0" encoding="UTF-8"?>
<hall_of_fame version="1" size="10" aggregate="mean">
  <entry stage="2" rank="0" fitness="93.78774718075358" generation="17" index="8" scene="corridor" terrain="rough" map_seed="1940080407179877396" trial_seeds="560360568840310767">
    <genome version="2">
      <lrf orientation="91" range="151" threshold="180" />
      <horizontal>
        <sub>
          <div>
            <sin>
              <time />
            </sin>
            <sub>
              <sin>
                <sub>
                  <cos>
                    <lrf />
                  </cos>
                  <sub>
                    <div>
                      <sin>
                        <time />
                      </sin>
                      <sub>
                        <sin>
                          <div>
                            <sin>
                              <cos>
                                <const value="1.598750241797609" />
                              </cos>
                            </sin>
                            <cos>
                              <const value="1.598750241797609" />
                            </cos>
                          </div>
                        </sin>
                        <div>
                          <sin>
                            <segment_id />
                          </sin>
                          <cos>
                            <const value="1.598750241797609" />
                          </cos>
                        </div>
                      </sub>
                    </div>
                    <mul>
                      <lrf />
                      <add>
                        <lrf />
                        <mul>
                          <cos>
                            <pi />
                          </cos>
                          <div>
                            <cos>
                              <div>
                                <sin>
                                  <const value="0.6571425456583861" />
                                </sin>
                                <add>
                                  <cos>
                                    <segment_id />
                                  </cos>
                                  <sub>
                                    <cos>
                                      <segment_id />
                                    </cos>
                                    <sub>
                                      <sin>
                                        <div>
                                          <sin>
                                            <cos>
                                              <const value="1.598750241797609" />
                                            </cos>
                                          </sin>
                                          <cos>
                                            <const value="1.598750241797609" />
                                          </cos>
                                        </div>
                                      </sin>
                                      <div>
                                        <sin>
                                          <segment_id />
                                        </sin>
                                        <cos>
                                          <const value="1.598750241797609" />
                                        </cos>
                                      </div>
                                    </sub>
                                  </sub>
                                </add>
                              </div>
                            </cos>
                            <add>
                              <cos>
                                <pi />
                              </cos>
                              <sin>
                                <time />
                              </sin>
                            </add>
                          </div>
                        </mul>
                      </add>
                    </mul>
                  </sub>
                </sub>
              </sin>
              <div>
                <sin>
                  <segment_id />
                </sin>
                <cos>
                  <const value="1.598750241797609" />
                </cos>
              </div>
            </sub>
          </div>
          <mul>
            <lrf />
            <add>
              <lrf />
              <mul>
                <cos>
                  <pi />
                </cos>
                <div>
                  <cos>
                    <add>
                      <cos>
                        <time />
                      </cos>
                      <sin>
                        <pi />
                      </sin>
                    </add>
                  </cos>
                  <add>
                    <cos>
                      <mul>
                        <lrf />
                        <div>
                          <div>
                            <segment_id />
                            <lrf />
                          </div>
                          <add>
                            <cos>
                              <const value="1.6007467967563096" />
                            </cos>
                            <div>
                              <cos>
                                <cos>
                                  <const value="1.429119218385385" />
                                </cos>
                              </cos>
                              <sub>
                                <cos>
                                  <lrf />
                                </cos>
                                <sin>
                                  <time />
                                </sin>
                              </sub>
                            </div>
                          </add>
                        </div>
                      </mul>
                    </cos>
                    <sin>
                      <time />
                    </sin>
                  </add>
                </div>
              </mul>
            </add>
          </mul>
        </sub>
      </horizontal>
      <vertical>
        <sub>
          <cos>
            <sub>
              <add>
                <add>
                  <time />
                  <segment_id />
                </add>
                <cos>
                  <const value="0.9026762387436846" />
                </cos>
              </add>
              <cos>
                <cos>
                  <sub>
                    <add>
                      <add>
                        <time />
                        <segment_id />
                      </add>
                      <cos>
                        <const value="0.9026762387436846" />
                      </cos>
                    </add>
                    <cos>
                      <cos>
                        <sub>
                          <cos>
                            <cos>
                              <add>
                                <time />
                                <time />
                              </add>
                            </cos>
                          </cos>
                          <cos>
                            <sin>
                              <pi />
                            </sin>
                          </cos>
                        </sub>
                      </cos>
                    </cos>
                  </sub>
                </cos>
              </cos>
            </sub>
          </cos>
          <sin>
            <adf />
          </sin>
        </sub>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="1" fitness="92.42098830685782" generation="6" index="16" scene="corridor" terrain="rough" map_seed="6215064730430107933" trial_seeds="7794511230044293127">
    <genome version="2">
      <lrf orientation="91" range="151" threshold="225" />
      <horizontal>
        <sub>
          <div>
            <sin>
              <time />
            </sin>
            <sub>
              <sin>
                <div>
                  <sin>
                    <cos>
                      <const value="1.598750241797609" />
                    </cos>
                  </sin>
                  <cos>
                    <const value="1.598750241797609" />
                  </cos>
                </div>
              </sin>
              <div>
                <sin>
                  <segment_id />
                </sin>
                <cos>
                  <const value="1.598750241797609" />
                </cos>
              </div>
            </sub>
          </div>
          <mul>
            <lrf />
            <add>
              <lrf />
              <mul>
                <cos>
                  <pi />
                </cos>
                <div>
                  <cos>
                    <add>
                      <cos>
                        <time />
                      </cos>
                      <sin>
                        <pi />
                      </sin>
                    </add>
                  </cos>
                  <add>
                    <cos>
                      <pi />
                    </cos>
                    <sin>
                      <time />
                    </sin>
                  </add>
                </div>
              </mul>
            </add>
          </mul>
        </sub>
      </horizontal>
      <vertical>
        <sub>
          <cos>
            <sub>
              <add>
                <add>
                  <time />
                  <segment_id />
                </add>
                <cos>
                  <const value="0.9026762387436846" />
                </cos>
              </add>
              <cos>
                <cos>
                  <sub>
                    <add>
                      <add>
                        <time />
                        <segment_id />
                      </add>
                      <cos>
                        <const value="0.9026762387436846" />
                      </cos>
                    </add>
                    <cos>
                      <cos>
                        <sub>
                          <add>
                            <add>
                              <time />
                              <time />
                            </add>
                            <cos>
                              <const value="0.9026762387436846" />
                            </cos>
                          </add>
                          <cos>
                            <sin>
                              <pi />
                            </sin>
                          </cos>
                        </sub>
                      </cos>
                    </cos>
                  </sub>
                </cos>
              </cos>
            </sub>
          </cos>
          <mul>
            <lrf />
            <mul>
              <lrf />
              <sin>
                <add>
                  <sub>
                    <sub>
                      <segment_id />
                      <adf />
                    </sub>
                    <sin>
                      <lrf />
                    </sin>
                  </sub>
                  <sin>
                    <sin>
                      <mul>
                        <div>
                          <div>
                            <pi />
                            <lrf />
                          </div>
                          <sin>
                            <pi />
                          </sin>
                        </div>
                        <sin>
                          <sin>
                            <add>
                              <sub>
                                <sub>
                                  <const value="1.402374681186886" />
                                  <adf />
                                </sub>
                                <sin>
                                  <lrf />
                                </sin>
                              </sub>
                              <sin>
                                <cos>
                                  <const value="0.4102277767548581" />
                                </cos>
                              </sin>
                            </add>
                          </sin>
                        </sin>
                      </mul>
                    </sin>
                  </sin>
                </add>
              </sin>
            </mul>
          </mul>
        </sub>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="2" fitness="91.24151550999424" generation="2" index="0" scene="corridor" terrain="rough" map_seed="147034873398683952" trial_seeds="15821289974945266108">
    <genome version="2">
      <lrf orientation="132" range="200" threshold="162" />
      <horizontal>
        <add>
          <div>
            <sin>
              <time />
            </sin>
            <sub>
              <sin>
                <div>
                  <mul>
                    <cos>
                      <cos>
                        <time />
                      </cos>
                    </cos>
                    <mul>
                      <cos>
                        <pi />
                      </cos>
                      <sin>
                        <time />
                      </sin>
                    </mul>
                  </mul>
                  <cos>
                    <const value="1.598750241797609" />
                  </cos>
                </div>
              </sin>
              <div>
                <sin>
                  <segment_id />
                </sin>
                <cos>
                  <const value="1.598750241797609" />
                </cos>
              </div>
            </sub>
          </div>
          <mul>
            <lrf />
            <div>
              <time />
              <sub>
                <cos>
                  <pi />
                </cos>
                <mul>
                  <cos>
                    <sub>
                      <cos>
                        <pi />
                      </cos>
                      <sin>
                        <pi />
                      </sin>
                    </sub>
                  </cos>
                  <add>
                    <cos>
                      <const value="1.876954699947507" />
                    </cos>
                    <sin>
                      <time />
                    </sin>
                  </add>
                </mul>
              </sub>
            </div>
          </mul>
        </add>
      </horizontal>
      <vertical>
        <sub>
          <cos>
            <sub>
              <add>
                <add>
                  <time />
                  <segment_id />
                </add>
                <cos>
                  <const value="0.9026762387436846" />
                </cos>
              </add>
              <cos>
                <cos>
                  <sub>
                    <add>
                      <add>
                        <time />
                        <segment_id />
                      </add>
                      <cos>
                        <const value="0.9026762387436846" />
                      </cos>
                    </add>
                    <cos>
                      <cos>
                        <sub>
                          <add>
                            <add>
                              <time />
                              <time />
                            </add>
                            <cos>
                              <const value="0.9026762387436846" />
                            </cos>
                          </add>
                          <cos>
                            <sin>
                              <pi />
                            </sin>
                          </cos>
                        </sub>
                      </cos>
                    </cos>
                  </sub>
                </cos>
              </cos>
            </sub>
          </cos>
          <mul>
            <lrf />
            <sub>
              <const value="0.3269832209129142" />
              <sin>
                <mul>
                  <mul>
                    <div>
                      <const value="1.2970197680868751" />
                      <time />
                    </div>
                    <sin>
                      <time />
                    </sin>
                  </mul>
                  <sin>
                    <sin>
                      <mul>
                        <mul>
                          <sub>
                            <lrf />
                            <const value="0.36039208187448524" />
                          </sub>
                          <sin>
                            <adf />
                          </sin>
                        </mul>
                        <sin>
                          <sin>
                            <mul>
                              <mul>
                                <mul>
                                  <segment_id />
                                  <adf />
                                </mul>
                                <sin>
                                  <time />
                                </sin>
                              </mul>
                              <sin>
                                <cos>
                                  <const value="1.810374829018916" />
                                </cos>
                              </sin>
                            </mul>
                          </sin>
                        </sin>
                      </mul>
                    </sin>
                  </sin>
                </mul>
              </sin>
            </sub>
          </mul>
        </sub>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="3" fitness="89.68972193085897" generation="2" index="12" scene="corridor" terrain="rough" map_seed="147034873398683952" trial_seeds="15821289974945266108">
    <genome version="2">
      <lrf orientation="91" range="151" threshold="180" />
      <horizontal>
        <sub>
          <div>
            <sin>
              <time />
            </sin>
            <sub>
              <sin>
                <div>
                  <sin>
                    <const value="0.6571425456583861" />
                  </sin>
                  <add>
                    <cos>
                      <segment_id />
                    </cos>
                    <sub>
                      <cos>
                        <segment_id />
                      </cos>
                      <mul>
                        <cos>
                          <sub>
                            <cos>
                              <lrf />
                            </cos>
                            <sin>
                              <segment_id />
                            </sin>
                          </sub>
                        </cos>
                        <add>
                          <cos>
                            <lrf />
                          </cos>
                          <sin>
                            <lrf />
                          </sin>
                        </add>
                      </mul>
                    </sub>
                  </add>
                </div>
              </sin>
              <div>
                <sin>
                  <segment_id />
                </sin>
                <cos>
                  <const value="1.598750241797609" />
                </cos>
              </div>
            </sub>
          </div>
          <mul>
            <lrf />
            <add>
              <lrf />
              <mul>
                <cos>
                  <pi />
                </cos>
                <div>
                  <cos>
                    <add>
                      <cos>
                        <time />
                      </cos>
                      <sin>
                        <pi />
                      </sin>
                    </add>
                  </cos>
                  <add>
                    <cos>
                      <mul>
                        <lrf />
                        <div>
                          <div>
                            <segment_id />
                            <lrf />
                          </div>
                          <add>
                            <cos>
                              <const value="1.6007467967563096" />
                            </cos>
                            <div>
                              <cos>
                                <cos>
                                  <const value="1.429119218385385" />
                                </cos>
                              </cos>
                              <sub>
                                <cos>
                                  <lrf />
                                </cos>
                                <sin>
                                  <time />
                                </sin>
                              </sub>
                            </div>
                          </add>
                        </div>
                      </mul>
                    </cos>
                    <sin>
                      <time />
                    </sin>
                  </add>
                </div>
              </mul>
            </add>
          </mul>
        </sub>
      </horizontal>
      <vertical>
        <sub>
          <cos>
            <sub>
              <add>
                <add>
                  <time />
                  <segment_id />
                </add>
                <cos>
                  <const value="0.9026762387436846" />
                </cos>
              </add>
              <cos>
                <cos>
                  <sub>
                    <add>
                      <add>
                        <time />
                        <segment_id />
                      </add>
                      <cos>
                        <const value="0.9026762387436846" />
                      </cos>
                    </add>
                    <cos>
                      <cos>
                        <sub>
                          <add>
                            <add>
                              <time />
                              <time />
                            </add>
                            <cos>
                              <const value="0.9026762387436846" />
                            </cos>
                          </add>
                          <cos>
                            <sin>
                              <pi />
                            </sin>
                          </cos>
                        </sub>
                      </cos>
                    </cos>
                  </sub>
                </cos>
              </cos>
            </sub>
          </cos>
          <mul>
            <lrf />
            <mul>
              <lrf />
              <sin>
                <add>
                  <sub>
                    <sub>
                      <segment_id />
                      <adf />
                    </sub>
                    <sin>
                      <lrf />
                    </sin>
                  </sub>
                  <sin>
                    <sin>
                      <mul>
                        <div>
                          <div>
                            <pi />
                            <lrf />
                          </div>
                          <sin>
                            <pi />
                          </sin>
                        </div>
                        <sin>
                          <sin>
                            <add>
                              <sub>
                                <sub>
                                  <const value="1.402374681186886" />
                                  <adf />
                                </sub>
                                <sin>
                                  <lrf />
                                </sin>
                              </sub>
                              <sin>
                                <cos>
                                  <const value="0.4102277767548581" />
                                </cos>
                              </sin>
                            </add>
                          </sin>
                        </sin>
                      </mul>
                    </sin>
                  </sin>
                </add>
              </sin>
            </mul>
          </mul>
        </sub>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="4" fitness="87.69447436940273" generation="13" index="39" scene="corridor" terrain="rough" map_seed="6903363550030145295" trial_seeds="2906589579569842015">
    <genome version="2">
      <lrf orientation="91" range="151" threshold="193" />
      <horizontal>
        <sub>
          <div>
            <sin>
              <time />
            </sin>
            <sub>
              <sin>
                <div>
                  <sin>
                    <cos>
                      <const value="1.598750241797609" />
                    </cos>
                  </sin>
                  <cos>
                    <const value="1.598750241797609" />
                  </cos>
                </div>
              </sin>
              <div>
                <sin>
                  <segment_id />
                </sin>
                <cos>
                  <const value="1.598750241797609" />
                </cos>
              </div>
            </sub>
          </div>
          <mul>
            <lrf />
            <add>
              <lrf />
              <mul>
                <cos>
                  <sub>
                    <sin>
                      <sin>
                        <segment_id />
                      </sin>
                    </sin>
                    <div>
                      <sin>
                        <segment_id />
                      </sin>
                      <cos>
                        <const value="1.598750241797609" />
                      </cos>
                    </div>
                  </sub>
                </cos>
                <div>
                  <cos>
                    <add>
                      <cos>
                        <time />
                      </cos>
                      <sin>
                        <pi />
                      </sin>
                    </add>
                  </cos>
                  <add>
                    <cos>
                      <pi />
                    </cos>
                    <sub>
                      <cos>
                        <lrf />
                      </cos>
                      <sin>
                        <segment_id />
                      </sin>
                    </sub>
                  </add>
                </div>
              </mul>
            </add>
          </mul>
        </sub>
      </horizontal>
      <vertical>
        <sub>
          <cos>
            <sub>
              <add>
                <add>
                  <time />
                  <segment_id />
                </add>
                <cos>
                  <const value="0.9026762387436846" />
                </cos>
              </add>
              <cos>
                <cos>
                  <sub>
                    <add>
                      <add>
                        <time />
                        <segment_id />
                      </add>
                      <cos>
                        <const value="0.9026762387436846" />
                      </cos>
                    </add>
                    <add>
                      <sub>
                        <add>
                          <time />
                          <segment_id />
                        </add>
                        <sin>
                          <lrf />
                        </sin>
                      </sub>
                      <mul>
                        <lrf />
                        <lrf />
                      </mul>
                    </add>
                  </sub>
                </cos>
              </cos>
            </sub>
          </cos>
          <mul>
            <lrf />
            <mul>
              <lrf />
              <sin>
                <cos>
                  <cos>
                    <const value="0.9026762387436846" />
                  </cos>
                </cos>
              </sin>
            </mul>
          </mul>
        </sub>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="5" fitness="87.50467098942322" generation="12" index="36" scene="corridor" terrain="rough" map_seed="5794657719362371035" trial_seeds="16220080161880873201">
    <genome version="2">
      <lrf orientation="91" range="151" threshold="180" />
      <horizontal>
        <sub>
          <div>
            <sin>
              <time />
            </sin>
            <sub>
              <sin>
                <sub>
                  <cos>
                    <lrf />
                  </cos>
                  <sin>
                    <segment_id />
                  </sin>
                </sub>
              </sin>
              <div>
                <sin>
                  <segment_id />
                </sin>
                <cos>
                  <const value="1.598750241797609" />
                </cos>
              </div>
            </sub>
          </div>
          <mul>
            <lrf />
            <cos>
              <cos>
                <const value="1.429119218385385" />
              </cos>
            </cos>
          </mul>
        </sub>
      </horizontal>
      <vertical>
        <sub>
          <cos>
            <sub>
              <add>
                <add>
                  <time />
                  <segment_id />
                </add>
                <cos>
                  <const value="0.9026762387436846" />
                </cos>
              </add>
              <cos>
                <cos>
                  <sub>
                    <add>
                      <add>
                        <time />
                        <segment_id />
                      </add>
                      <cos>
                        <const value="0.9026762387436846" />
                      </cos>
                    </add>
                    <cos>
                      <cos>
                        <sub>
                          <add>
                            <add>
                              <time />
                              <time />
                            </add>
                            <cos>
                              <const value="0.9026762387436846" />
                            </cos>
                          </add>
                          <cos>
                            <sin>
                              <pi />
                            </sin>
                          </cos>
                        </sub>
                      </cos>
                    </cos>
                  </sub>
                </cos>
              </cos>
            </sub>
          </cos>
          <mul>
            <lrf />
            <mul>
              <lrf />
              <sin>
                <add>
                  <sub>
                    <sub>
                      <segment_id />
                      <adf />
                    </sub>
                    <sin>
                      <lrf />
                    </sin>
                  </sub>
                  <sin>
                    <sin>
                      <mul>
                        <div>
                          <div>
                            <pi />
                            <lrf />
                          </div>
                          <sin>
                            <pi />
                          </sin>
                        </div>
                        <sin>
                          <sin>
                            <add>
                              <sub>
                                <sub>
                                  <const value="1.402374681186886" />
                                  <adf />
                                </sub>
                                <sin>
                                  <lrf />
                                </sin>
                              </sub>
                              <mul>
                                <lrf />
                                <lrf />
                              </mul>
                            </add>
                          </sin>
                        </sin>
                      </mul>
                    </sin>
                  </sin>
                </add>
              </sin>
            </mul>
          </mul>
        </sub>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="6" fitness="86.31458808582315" generation="4" index="0" scene="corridor" terrain="rough" map_seed="6499067273718795696" trial_seeds="11828756889876735024">
    <genome version="2">
      <lrf orientation="91" range="151" threshold="180" />
      <horizontal>
        <sub>
          <div>
            <sin>
              <time />
            </sin>
            <sub>
              <sin>
                <div>
                  <sin>
                    <const value="0.6571425456583861" />
                  </sin>
                  <add>
                    <cos>
                      <segment_id />
                    </cos>
                    <sub>
                      <cos>
                        <segment_id />
                      </cos>
                      <mul>
                        <cos>
                          <sub>
                            <cos>
                              <lrf />
                            </cos>
                            <sin>
                              <segment_id />
                            </sin>
                          </sub>
                        </cos>
                        <add>
                          <cos>
                            <lrf />
                          </cos>
                          <sin>
                            <lrf />
                          </sin>
                        </add>
                      </mul>
                    </sub>
                  </add>
                </div>
              </sin>
              <div>
                <sin>
                  <segment_id />
                </sin>
                <cos>
                  <const value="1.598750241797609" />
                </cos>
              </div>
            </sub>
          </div>
          <mul>
            <lrf />
            <add>
              <lrf />
              <mul>
                <cos>
                  <pi />
                </cos>
                <div>
                  <cos>
                    <add>
                      <cos>
                        <time />
                      </cos>
                      <sin>
                        <pi />
                      </sin>
                    </add>
                  </cos>
                  <add>
                    <cos>
                      <mul>
                        <lrf />
                        <div>
                          <div>
                            <segment_id />
                            <lrf />
                          </div>
                          <add>
                            <cos>
                              <const value="1.6007467967563096" />
                            </cos>
                            <div>
                              <cos>
                                <cos>
                                  <const value="1.429119218385385" />
                                </cos>
                              </cos>
                              <sub>
                                <cos>
                                  <lrf />
                                </cos>
                                <sin>
                                  <time />
                                </sin>
                              </sub>
                            </div>
                          </add>
                        </div>
                      </mul>
                    </cos>
                    <sin>
                      <time />
                    </sin>
                  </add>
                </div>
              </mul>
            </add>
          </mul>
        </sub>
      </horizontal>
      <vertical>
        <sub>
          <cos>
            <sub>
              <add>
                <add>
                  <time />
                  <segment_id />
                </add>
                <cos>
                  <const value="0.9026762387436846" />
                </cos>
              </add>
              <cos>
                <cos>
                  <sub>
                    <add>
                      <add>
                        <time />
                        <segment_id />
                      </add>
                      <cos>
                        <const value="0.9026762387436846" />
                      </cos>
                    </add>
                    <cos>
                      <cos>
                        <sub>
                          <add>
                            <add>
                              <time />
                              <time />
                            </add>
                            <cos>
                              <const value="0.9026762387436846" />
                            </cos>
                          </add>
                          <cos>
                            <sin>
                              <pi />
                            </sin>
                          </cos>
                        </sub>
                      </cos>
                    </cos>
                  </sub>
                </cos>
              </cos>
            </sub>
          </cos>
          <mul>
            <lrf />
            <mul>
              <lrf />
              <sin>
                <add>
                  <sub>
                    <sub>
                      <segment_id />
                      <adf />
                    </sub>
                    <sin>
                      <lrf />
                    </sin>
                  </sub>
                  <sin>
                    <sin>
                      <mul>
                        <div>
                          <div>
                            <pi />
                            <lrf />
                          </div>
                          <sin>
                            <pi />
                          </sin>
                        </div>
                        <sin>
                          <sin>
                            <add>
                              <sub>
                                <sub>
                                  <const value="1.402374681186886" />
                                  <adf />
                                </sub>
                                <sin>
                                  <lrf />
                                </sin>
                              </sub>
                              <mul>
                                <lrf />
                                <lrf />
                              </mul>
                            </add>
                          </sin>
                        </sin>
                      </mul>
                    </sin>
                  </sin>
                </add>
              </sin>
            </mul>
          </mul>
        </sub>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="7" fitness="86.31458808582315" generation="4" index="38" scene="corridor" terrain="rough" map_seed="6499067273718795696" trial_seeds="11828756889876735024">
    <genome version="2">
      <lrf orientation="91" range="151" threshold="180" />
      <horizontal>
        <sub>
          <div>
            <sin>
              <time />
            </sin>
            <sub>
              <sin>
                <div>
                  <sin>
                    <const value="0.6571425456583861" />
                  </sin>
                  <add>
                    <cos>
                      <segment_id />
                    </cos>
                    <sub>
                      <cos>
                        <segment_id />
                      </cos>
                      <mul>
                        <cos>
                          <sub>
                            <cos>
                              <lrf />
                            </cos>
                            <sin>
                              <segment_id />
                            </sin>
                          </sub>
                        </cos>
                        <add>
                          <cos>
                            <lrf />
                          </cos>
                          <sin>
                            <lrf />
                          </sin>
                        </add>
                      </mul>
                    </sub>
                  </add>
                </div>
              </sin>
              <div>
                <sin>
                  <segment_id />
                </sin>
                <cos>
                  <const value="1.598750241797609" />
                </cos>
              </div>
            </sub>
          </div>
          <mul>
            <lrf />
            <add>
              <lrf />
              <mul>
                <cos>
                  <pi />
                </cos>
                <div>
                  <cos>
                    <add>
                      <cos>
                        <time />
                      </cos>
                      <sin>
                        <pi />
                      </sin>
                    </add>
                  </cos>
                  <add>
                    <cos>
                      <mul>
                        <lrf />
                        <div>
                          <div>
                            <segment_id />
                            <lrf />
                          </div>
                          <add>
                            <cos>
                              <const value="1.6007467967563096" />
                            </cos>
                            <div>
                              <cos>
                                <cos>
                                  <const value="1.429119218385385" />
                                </cos>
                              </cos>
                              <add>
                                <div>
                                  <sin>
                                    <time />
                                  </sin>
                                  <sub>
                                    <sin>
                                      <sin>
                                        <segment_id />
                                      </sin>
                                    </sin>
                                    <div>
                                      <sin>
                                        <segment_id />
                                      </sin>
                                      <cos>
                                        <const value="1.598750241797609" />
                                      </cos>
                                    </div>
                                  </sub>
                                </div>
                                <mul>
                                  <lrf />
                                  <add>
                                    <time />
                                    <add>
                                      <cos>
                                        <lrf />
                                      </cos>
                                      <mul>
                                        <cos>
                                          <cos>
                                            <time />
                                          </cos>
                                        </cos>
                                        <mul>
                                          <cos>
                                            <pi />
                                          </cos>
                                          <sin>
                                            <time />
                                          </sin>
                                        </mul>
                                      </mul>
                                    </add>
                                  </add>
                                </mul>
                              </add>
                            </div>
                          </add>
                        </div>
                      </mul>
                    </cos>
                    <sin>
                      <time />
                    </sin>
                  </add>
                </div>
              </mul>
            </add>
          </mul>
        </sub>
      </horizontal>
      <vertical>
        <sub>
          <cos>
            <sub>
              <add>
                <add>
                  <time />
                  <segment_id />
                </add>
                <cos>
                  <const value="0.9026762387436846" />
                </cos>
              </add>
              <cos>
                <cos>
                  <sub>
                    <add>
                      <add>
                        <time />
                        <segment_id />
                      </add>
                      <cos>
                        <const value="0.9026762387436846" />
                      </cos>
                    </add>
                    <cos>
                      <cos>
                        <sub>
                          <add>
                            <add>
                              <time />
                              <time />
                            </add>
                            <cos>
                              <const value="0.9026762387436846" />
                            </cos>
                          </add>
                          <cos>
                            <sin>
                              <pi />
                            </sin>
                          </cos>
                        </sub>
                      </cos>
                    </cos>
                  </sub>
                </cos>
              </cos>
            </sub>
          </cos>
          <mul>
            <lrf />
            <mul>
              <lrf />
              <sin>
                <add>
                  <sub>
                    <sub>
                      <segment_id />
                      <adf />
                    </sub>
                    <sin>
                      <lrf />
                    </sin>
                  </sub>
                  <sin>
                    <sin>
                      <mul>
                        <div>
                          <div>
                            <pi />
                            <lrf />
                          </div>
                          <sin>
                            <pi />
                          </sin>
                        </div>
                        <sin>
                          <sin>
                            <add>
                              <sub>
                                <sub>
                                  <const value="1.402374681186886" />
                                  <adf />
                                </sub>
                                <sin>
                                  <lrf />
                                </sin>
                              </sub>
                              <mul>
                                <lrf />
                                <lrf />
                              </mul>
                            </add>
                          </sin>
                        </sin>
                      </mul>
                    </sin>
                  </sin>
                </add>
              </sin>
            </mul>
          </mul>
        </sub>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="8" fitness="84.5687069511332" generation="12" index="34" scene="corridor" terrain="rough" map_seed="5794657719362371035" trial_seeds="16220080161880873201">
    <genome version="2">
      <lrf orientation="91" range="151" threshold="225" />
      <horizontal>
        <sub>
          <div>
            <sin>
              <time />
            </sin>
            <sub>
              <sin>
                <div>
                  <sin>
                    <cos>
                      <const value="1.598750241797609" />
                    </cos>
                  </sin>
                  <cos>
                    <const value="1.598750241797609" />
                  </cos>
                </div>
              </sin>
              <div>
                <sin>
                  <segment_id />
                </sin>
                <cos>
                  <const value="1.598750241797609" />
                </cos>
              </div>
            </sub>
          </div>
          <mul>
            <lrf />
            <add>
              <lrf />
              <mul>
                <cos>
                  <pi />
                </cos>
                <div>
                  <cos>
                    <add>
                      <cos>
                        <time />
                      </cos>
                      <sin>
                        <pi />
                      </sin>
                    </add>
                  </cos>
                  <add>
                    <cos>
                      <sub>
                        <cos>
                          <lrf />
                        </cos>
                        <sin>
                          <segment_id />
                        </sin>
                      </sub>
                    </cos>
                    <sin>
                      <time />
                    </sin>
                  </add>
                </div>
              </mul>
            </add>
          </mul>
        </sub>
      </horizontal>
      <vertical>
        <sub>
          <cos>
            <sub>
              <add>
                <add>
                  <time />
                  <segment_id />
                </add>
                <cos>
                  <const value="0.9026762387436846" />
                </cos>
              </add>
              <cos>
                <cos>
                  <add>
                    <sub>
                      <sub>
                        <const value="1.402374681186886" />
                        <adf />
                      </sub>
                      <sin>
                        <lrf />
                      </sin>
                    </sub>
                    <sin>
                      <cos>
                        <const value="0.4102277767548581" />
                      </cos>
                    </sin>
                  </add>
                </cos>
              </cos>
            </sub>
          </cos>
          <mul>
            <lrf />
            <mul>
              <lrf />
              <sin>
                <add>
                  <sub>
                    <sub>
                      <segment_id />
                      <adf />
                    </sub>
                    <sin>
                      <lrf />
                    </sin>
                  </sub>
                  <sin>
                    <sin>
                      <mul>
                        <div>
                          <div>
                            <pi />
                            <lrf />
                          </div>
                          <sin>
                            <pi />
                          </sin>
                        </div>
                        <sin>
                          <sin>
                            <add>
                              <sub>
                                <sub>
                                  <const value="1.402374681186886" />
                                  <adf />
                                </sub>
                                <sin>
                                  <lrf />
                                </sin>
                              </sub>
                              <sin>
                                <cos>
                                  <const value="0.4102277767548581" />
                                </cos>
                              </sin>
                            </add>
                          </sin>
                        </sin>
                      </mul>
                    </sin>
                  </sin>
                </add>
              </sin>
            </mul>
          </mul>
        </sub>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="9" fitness="83.27559129192535" generation="11" index="31" scene="corridor" terrain="rough" map_seed="709476242586018560" trial_seeds="3748298777566741630">
    <genome version="2">
      <lrf orientation="91" range="151" threshold="225" />
      <horizontal>
        <sub>
          <div>
            <sin>
              <time />
            </sin>
            <sub>
              <sin>
                <sub>
                  <cos>
                    <lrf />
                  </cos>
                  <sin>
                    <segment_id />
                  </sin>
                </sub>
              </sin>
              <div>
                <sin>
                  <segment_id />
                </sin>
                <cos>
                  <const value="1.598750241797609" />
                </cos>
              </div>
            </sub>
          </div>
          <mul>
            <lrf />
            <add>
              <lrf />
              <mul>
                <cos>
                  <pi />
                </cos>
                <div>
                  <cos>
                    <add>
                      <cos>
                        <time />
                      </cos>
                      <sin>
                        <pi />
                      </sin>
                    </add>
                  </cos>
                  <add>
                    <cos>
                      <mul>
                        <lrf />
                        <div>
                          <div>
                            <segment_id />
                            <lrf />
                          </div>
                          <div>
                            <sin>
                              <time />
                            </sin>
                            <sub>
                              <sin>
                                <sub>
                                  <cos>
                                    <lrf />
                                  </cos>
                                  <sin>
                                    <segment_id />
                                  </sin>
                                </sub>
                              </sin>
                              <div>
                                <sin>
                                  <segment_id />
                                </sin>
                                <cos>
                                  <const value="1.598750241797609" />
                                </cos>
                              </div>
                            </sub>
                          </div>
                        </div>
                      </mul>
                    </cos>
                    <sin>
                      <time />
                    </sin>
                  </add>
                </div>
              </mul>
            </add>
          </mul>
        </sub>
      </horizontal>
      <vertical>
        <sub>
          <cos>
            <sub>
              <add>
                <add>
                  <time />
                  <segment_id />
                </add>
                <cos>
                  <const value="0.9026762387436846" />
                </cos>
              </add>
              <cos>
                <cos>
                  <sub>
                    <add>
                      <add>
                        <time />
                        <segment_id />
                      </add>
                      <cos>
                        <const value="0.9026762387436846" />
                      </cos>
                    </add>
                    <cos>
                      <cos>
                        <sub>
                          <add>
                            <add>
                              <time />
                              <time />
                            </add>
                            <cos>
                              <const value="0.9026762387436846" />
                            </cos>
                          </add>
                          <cos>
                            <sin>
                              <pi />
                            </sin>
                          </cos>
                        </sub>
                      </cos>
                    </cos>
                  </sub>
                </cos>
              </cos>
            </sub>
          </cos>
          <mul>
            <lrf />
            <mul>
              <lrf />
              <sin>
                <add>
                  <sub>
                    <sub>
                      <segment_id />
                      <adf />
                    </sub>
                    <sin>
                      <lrf />
                    </sin>
                  </sub>
                  <sin>
                    <sin>
                      <mul>
                        <div>
                          <div>
                            <pi />
                            <lrf />
                          </div>
                          <sin>
                            <pi />
                          </sin>
                        </div>
                        <sin>
                          <sin>
                            <add>
                              <sub>
                                <sub>
                                  <const value="1.402374681186886" />
                                  <adf />
                                </sub>
                                <sin>
                                  <lrf />
                                </sin>
                              </sub>
                              <mul>
                                <lrf />
                                <lrf />
                              </mul>
                            </add>
                          </sin>
                        </sin>
                      </mul>
                    </sin>
                  </sin>
                </add>
              </sin>
            </mul>
          </mul>
        </sub>
      </vertical>
    </genome>
  </entry>
</hall_of_fame>
