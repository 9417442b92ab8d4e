<?xml version="1.0" encoding="UTF-8"?>
<hall_of_fame version="1" size="10" aggregate="mean">
  <entry stage="2" rank="0" fitness="99.75107769756335" generation="10" index="0" scene="corridor" terrain="rough" map_seed="6587790571846898797" trial_seeds="4267558669014051507">
    <genome version="2">
      <lrf orientation="250" range="10" threshold="56" />
      <horizontal>
        <add>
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
                  <div>
                    <cos>
                      <cos>
                        <pi />
                      </cos>
                    </cos>
                    <sub>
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
                      <sin>
                        <pi />
                      </sin>
                    </sub>
                  </div>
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
            <mul>
              <mul>
                <lrf />
                <const value="1.5785697891602497" />
              </mul>
              <mul>
                <cos>
                  <lrf />
                </cos>
                <mul>
                  <cos>
                    <mul>
                      <cos>
                        <time />
                      </cos>
                      <sin>
                        <pi />
                      </sin>
                    </mul>
                  </cos>
                  <add>
                    <cos>
                      <pi />
                    </cos>
                    <sin>
                      <segment_id />
                    </sin>
                  </add>
                </mul>
              </mul>
            </mul>
          </mul>
        </add>
      </horizontal>
      <vertical>
        <add>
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
                          <sin>
                            <sin>
                              <div>
                                <sin>
                                  <mul>
                                    <sub>
                                      <sub>
                                        <segment_id />
                                        <segment_id />
                                      </sub>
                                      <sin>
                                        <lrf />
                                      </sin>
                                    </sub>
                                    <sin>
                                      <cos>
                                        <const value="1.8872031483364726" />
                                      </cos>
                                    </sin>
                                  </mul>
                                </sin>
                                <sin>
                                  <sin>
                                    <div>
                                      <mul>
                                        <mul>
                                          <pi />
                                          <pi />
                                        </mul>
                                        <sin>
                                          <adf />
                                        </sin>
                                      </mul>
                                      <sin>
                                        <div>
                                          <time />
                                          <adf />
                                        </div>
                                      </sin>
                                    </div>
                                  </sin>
                                </sin>
                              </div>
                            </sin>
                          </sin>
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
              <add>
                <segment_id />
                <adf />
              </add>
              <sin>
                <mul>
                  <sub>
                    <sub>
                      <segment_id />
                      <const value="0.14747603570649037" />
                    </sub>
                    <sin>
                      <time />
                    </sin>
                  </sub>
                  <sin>
                    <sin>
                      <div>
                        <div>
                          <div>
                            <lrf />
                            <time />
                          </div>
                          <sin>
                            <segment_id />
                          </sin>
                        </div>
                        <sin>
                          <sin>
                            <mul>
                              <mul>
                                <mul>
                                  <adf />
                                  <adf />
                                </mul>
                                <sin>
                                  <lrf />
                                </sin>
                              </mul>
                              <sin>
                                <cos>
                                  <time />
                                </cos>
                              </sin>
                            </mul>
                          </sin>
                        </sin>
                      </div>
                    </sin>
                  </sin>
                </mul>
              </sin>
            </mul>
          </mul>
        </add>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="1" fitness="87.5998783231224" generation="4" index="40" scene="corridor" terrain="rough" map_seed="7944427237284034016" trial_seeds="14869393646359565550">
    <genome version="2">
      <lrf orientation="172" range="19" threshold="184" />
      <horizontal>
        <sub>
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
            <mul>
              <cos>
                <const value="0.9416940948323314" />
              </cos>
              <add>
                <cos>
                  <pi />
                </cos>
                <div>
                  <cos>
                    <cos>
                      <pi />
                    </cos>
                  </cos>
                  <sub>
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
                        <const value="1.598750241797609" />
                      </sub>
                    </div>
                    <sin>
                      <pi />
                    </sin>
                  </sub>
                </div>
              </add>
            </mul>
          </mul>
        </sub>
      </horizontal>
      <vertical>
        <add>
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
                <sin>
                  <sub>
                    <mul>
                      <mul>
                        <sin>
                          <segment_id />
                        </sin>
                        <mul>
                          <sin>
                            <pi />
                          </sin>
                          <const value="1.7431371285049166" />
                        </mul>
                      </mul>
                      <mul>
                        <segment_id />
                        <const value="1.7431371285049166" />
                      </mul>
                    </mul>
                    <sub>
                      <mul>
                        <time />
                        <sin>
                          <sin>
                            <segment_id />
                          </sin>
                        </sin>
                      </mul>
                      <div>
                        <adf />
                        <const value="0.5318463826503388" />
                      </div>
                    </sub>
                  </sub>
                </sin>
              </cos>
            </sub>
          </cos>
          <mul>
            <lrf />
            <sub>
              <time />
              <sin>
                <add>
                  <sub>
                    <mul>
                      <const value="0.6640700615813775" />
                      <lrf />
                    </mul>
                    <sin>
                      <pi />
                    </sin>
                  </sub>
                  <sin>
                    <cos>
                      <mul>
                        <sub>
                          <div>
                            <cos>
                              <time />
                            </cos>
                            <sub>
                              <cos>
                                <time />
                              </cos>
                              <lrf />
                            </sub>
                          </div>
                          <sub>
                            <lrf />
                            <lrf />
                          </sub>
                        </sub>
                        <mul>
                          <div>
                            <const value="1.5216314100197463" />
                            <cos>
                              <cos>
                                <pi />
                              </cos>
                            </cos>
                          </div>
                          <sub>
                            <time />
                            <segment_id />
                          </sub>
                        </mul>
                      </mul>
                    </cos>
                  </sin>
                </add>
              </sin>
            </sub>
          </mul>
        </add>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="2" fitness="83.75986275439719" generation="4" index="11" scene="corridor" terrain="rough" map_seed="7944427237284034016" trial_seeds="14869393646359565550">
    <genome version="2">
      <lrf orientation="22" range="185" threshold="149" />
      <horizontal>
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
            <mul>
              <sub>
                <const value="1.7263548294619309" />
                <const value="1.1140735600301606" />
              </sub>
              <add>
                <cos>
                  <pi />
                </cos>
                <add>
                  <cos>
                    <cos>
                      <const value="0.7662925953830484" />
                    </cos>
                  </cos>
                  <add>
                    <cos>
                      <const value="0.06367218550036946" />
                    </cos>
                    <sin>
                      <pi />
                    </sin>
                  </add>
                </add>
              </add>
            </mul>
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
                <sin>
                  <sub>
                    <mul>
                      <mul>
                        <sin>
                          <segment_id />
                        </sin>
                        <mul>
                          <sin>
                            <pi />
                          </sin>
                          <const value="1.7431371285049166" />
                        </mul>
                      </mul>
                      <mul>
                        <segment_id />
                        <const value="1.7431371285049166" />
                      </mul>
                    </mul>
                    <sub>
                      <mul>
                        <time />
                        <sin>
                          <sin>
                            <segment_id />
                          </sin>
                        </sin>
                      </mul>
                      <div>
                        <adf />
                        <const value="0.5318463826503388" />
                      </div>
                    </sub>
                  </sub>
                </sin>
              </cos>
            </sub>
          </cos>
          <mul>
            <lrf />
            <mul>
              <mul>
                <segment_id />
                <pi />
              </mul>
              <sin>
                <div>
                  <sub>
                    <mul>
                      <segment_id />
                      <pi />
                    </mul>
                    <sin>
                      <pi />
                    </sin>
                  </sub>
                  <sin>
                    <cos>
                      <mul>
                        <sub>
                          <div>
                            <sin>
                              <mul>
                                <mul>
                                  <sub>
                                    <const value="1.9196501962099712" />
                                    <time />
                                  </sub>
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
                                          <lrf />
                                        </sub>
                                        <sin>
                                          <time />
                                        </sin>
                                      </mul>
                                      <sin>
                                        <sin>
                                          <div>
                                            <div>
                                              <sub>
                                                <const value="1.0031590608987602" />
                                                <segment_id />
                                              </sub>
                                              <sin>
                                                <pi />
                                              </sin>
                                            </div>
                                            <sin>
                                              <mul>
                                                <lrf />
                                                <adf />
                                              </mul>
                                            </sin>
                                          </div>
                                        </sin>
                                      </sin>
                                    </mul>
                                  </sin>
                                </sin>
                              </mul>
                            </sin>
                            <sub>
                              <cos>
                                <segment_id />
                              </cos>
                              <adf />
                            </sub>
                          </div>
                          <add>
                            <pi />
                            <segment_id />
                          </add>
                        </sub>
                        <mul>
                          <add>
                            <adf />
                            <cos>
                              <cos>
                                <pi />
                              </cos>
                            </cos>
                          </add>
                          <sub>
                            <lrf />
                            <adf />
                          </sub>
                        </mul>
                      </mul>
                    </cos>
                  </sin>
                </div>
              </sin>
            </mul>
          </mul>
        </sub>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="3" fitness="82.93973850742151" generation="10" index="22" scene="corridor" terrain="rough" map_seed="6587790571846898797" trial_seeds="4267558669014051507">
    <genome version="2">
      <lrf orientation="22" range="185" threshold="184" />
      <horizontal>
        <add>
          <div>
            <sin>
              <time />
            </sin>
            <sub>
              <cos>
                <lrf />
              </cos>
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
            <mul>
              <sub>
                <const value="1.7263548294619309" />
                <const value="1.1140735600301606" />
              </sub>
              <add>
                <cos>
                  <pi />
                </cos>
                <add>
                  <cos>
                    <cos>
                      <const value="0.7662925953830484" />
                    </cos>
                  </cos>
                  <add>
                    <cos>
                      <const value="0.06367218550036946" />
                    </cos>
                    <sin>
                      <pi />
                    </sin>
                  </add>
                </add>
              </add>
            </mul>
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
                <sin>
                  <sub>
                    <mul>
                      <mul>
                        <sin>
                          <segment_id />
                        </sin>
                        <mul>
                          <sin>
                            <pi />
                          </sin>
                          <const value="1.7431371285049166" />
                        </mul>
                      </mul>
                      <mul>
                        <segment_id />
                        <const value="1.7431371285049166" />
                      </mul>
                    </mul>
                    <sub>
                      <mul>
                        <time />
                        <sin>
                          <sin>
                            <segment_id />
                          </sin>
                        </sin>
                      </mul>
                      <div>
                        <adf />
                        <const value="0.5318463826503388" />
                      </div>
                    </sub>
                  </sub>
                </sin>
              </cos>
            </sub>
          </cos>
          <mul>
            <lrf />
            <mul>
              <mul>
                <segment_id />
                <pi />
              </mul>
              <sin>
                <div>
                  <sub>
                    <mul>
                      <segment_id />
                      <pi />
                    </mul>
                    <sin>
                      <pi />
                    </sin>
                  </sub>
                  <sin>
                    <cos>
                      <mul>
                        <sub>
                          <div>
                            <sin>
                              <mul>
                                <mul>
                                  <sub>
                                    <const value="1.9196501962099712" />
                                    <time />
                                  </sub>
                                  <sin>
                                    <time />
                                  </sin>
                                </mul>
                                <cos>
                                  <const value="0.21048346921777927" />
                                </cos>
                              </mul>
                            </sin>
                            <sub>
                              <cos>
                                <segment_id />
                              </cos>
                              <adf />
                            </sub>
                          </div>
                          <add>
                            <pi />
                            <segment_id />
                          </add>
                        </sub>
                        <add>
                          <time />
                          <segment_id />
                        </add>
                      </mul>
                    </cos>
                  </sin>
                </div>
              </sin>
            </mul>
          </mul>
        </sub>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="4" fitness="81.94631959888305" generation="17" index="46" scene="corridor" terrain="rough" map_seed="3241709497455469914" trial_seeds="5322493911080256624">
    <genome version="2">
      <lrf orientation="172" range="185" threshold="184" />
      <horizontal>
        <sub>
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
            <mul>
              <cos>
                <const value="0.9416940948323314" />
              </cos>
              <add>
                <cos>
                  <pi />
                </cos>
                <div>
                  <cos>
                    <sin>
                      <sin>
                        <segment_id />
                      </sin>
                    </sin>
                  </cos>
                  <sub>
                    <div>
                      <sin>
                        <time />
                      </sin>
                      <add>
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
                          <mul>
                            <sin>
                              <sin>
                                <segment_id />
                              </sin>
                            </sin>
                            <mul>
                              <cos>
                                <lrf />
                              </cos>
                              <mul>
                                <cos>
                                  <mul>
                                    <cos>
                                      <time />
                                    </cos>
                                    <sin>
                                      <pi />
                                    </sin>
                                  </mul>
                                </cos>
                                <add>
                                  <cos>
                                    <pi />
                                  </cos>
                                  <sin>
                                    <segment_id />
                                  </sin>
                                </add>
                              </mul>
                            </mul>
                          </mul>
                        </mul>
                      </add>
                    </div>
                    <sin>
                      <pi />
                    </sin>
                  </sub>
                </div>
              </add>
            </mul>
          </mul>
        </sub>
      </horizontal>
      <vertical>
        <add>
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
                <sin>
                  <sub>
                    <add>
                      <time />
                      <segment_id />
                    </add>
                    <sub>
                      <mul>
                        <time />
                        <sin>
                          <sin>
                            <segment_id />
                          </sin>
                        </sin>
                      </mul>
                      <div>
                        <adf />
                        <const value="0.5318463826503388" />
                      </div>
                    </sub>
                  </sub>
                </sin>
              </cos>
            </sub>
          </cos>
          <mul>
            <lrf />
            <sub>
              <time />
              <sin>
                <add>
                  <sub>
                    <mul>
                      <time />
                      <sin>
                        <sin>
                          <segment_id />
                        </sin>
                      </sin>
                    </mul>
                    <div>
                      <adf />
                      <const value="0.5318463826503388" />
                    </div>
                  </sub>
                  <sin>
                    <cos>
                      <mul>
                        <sub>
                          <div>
                            <cos>
                              <time />
                            </cos>
                            <sub>
                              <segment_id />
                              <const value="0.14747603570649037" />
                            </sub>
                          </div>
                          <sub>
                            <lrf />
                            <lrf />
                          </sub>
                        </sub>
                        <mul>
                          <div>
                            <const value="1.5216314100197463" />
                            <cos>
                              <cos>
                                <pi />
                              </cos>
                            </cos>
                          </div>
                          <sub>
                            <time />
                            <segment_id />
                          </sub>
                        </mul>
                      </mul>
                    </cos>
                  </sin>
                </add>
              </sin>
            </sub>
          </mul>
        </add>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="5" fitness="81.81227450378897" generation="14" index="5" scene="corridor" terrain="rough" map_seed="8438337965876537931" trial_seeds="15537592879006903170">
    <genome version="2">
      <lrf orientation="250" range="10" threshold="56" />
      <horizontal>
        <add>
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
                  <div>
                    <cos>
                      <cos>
                        <pi />
                      </cos>
                    </cos>
                    <sub>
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
                      <sin>
                        <pi />
                      </sin>
                    </sub>
                  </div>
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
            <mul>
              <mul>
                <lrf />
                <const value="1.5785697891602497" />
              </mul>
              <mul>
                <cos>
                  <lrf />
                </cos>
                <mul>
                  <cos>
                    <mul>
                      <cos>
                        <time />
                      </cos>
                      <sin>
                        <pi />
                      </sin>
                    </mul>
                  </cos>
                  <add>
                    <cos>
                      <pi />
                    </cos>
                    <sin>
                      <segment_id />
                    </sin>
                  </add>
                </mul>
              </mul>
            </mul>
          </mul>
        </add>
      </horizontal>
      <vertical>
        <add>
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
                <const value="0.9026762387436846" />
              </cos>
            </sub>
          </cos>
          <mul>
            <lrf />
            <mul>
              <add>
                <segment_id />
                <adf />
              </add>
              <sin>
                <mul>
                  <sub>
                    <sub>
                      <segment_id />
                      <const value="0.14747603570649037" />
                    </sub>
                    <sin>
                      <time />
                    </sin>
                  </sub>
                  <sin>
                    <sin>
                      <sin>
                        <segment_id />
                      </sin>
                    </sin>
                  </sin>
                </mul>
              </sin>
            </mul>
          </mul>
        </add>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="6" fitness="80.1198919895461" generation="10" index="47" scene="corridor" terrain="rough" map_seed="6587790571846898797" trial_seeds="4267558669014051507">
    <genome version="2">
      <lrf orientation="172" range="19" threshold="56" />
      <horizontal>
        <sub>
          <div>
            <sin>
              <time />
            </sin>
            <sub>
              <sin>
                <cos>
                  <const value="1.598750241797609" />
                </cos>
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
            <mul>
              <cos>
                <const value="0.9416940948323314" />
              </cos>
              <add>
                <cos>
                  <pi />
                </cos>
                <div>
                  <sin>
                    <const value="0.6571425456583861" />
                  </sin>
                  <sub>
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
                          <div>
                            <sin>
                              <time />
                            </sin>
                            <sub>
                              <sin>
                                <cos>
                                  <cos>
                                    <const value="0.26855131166458457" />
                                  </cos>
                                </cos>
                              </sin>
                              <const value="1.598750241797609" />
                            </sub>
                          </div>
                        </div>
                      </sub>
                    </div>
                    <sin>
                      <pi />
                    </sin>
                  </sub>
                </div>
              </add>
            </mul>
          </mul>
        </sub>
      </horizontal>
      <vertical>
        <add>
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
                <sin>
                  <mul>
                    <mul>
                      <pi />
                      <pi />
                    </mul>
                    <sin>
                      <adf />
                    </sin>
                  </mul>
                </sin>
              </cos>
            </sub>
          </cos>
          <mul>
            <lrf />
            <sub>
              <time />
              <time />
            </sub>
          </mul>
        </add>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="7" fitness="79.60081521673457" generation="7" index="2" scene="corridor" terrain="rough" map_seed="4782899916017025418" trial_seeds="422660758728894700">
    <genome version="2">
      <lrf orientation="150" range="10" threshold="243" />
      <horizontal>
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
            <mul>
              <sin>
                <segment_id />
              </sin>
              <add>
                <cos>
                  <lrf />
                </cos>
                <add>
                  <cos>
                    <cos>
                      <const value="1.4087832548103698" />
                    </cos>
                  </cos>
                  <add>
                    <cos>
                      <pi />
                    </cos>
                    <sin>
                      <pi />
                    </sin>
                  </add>
                </add>
              </add>
            </mul>
          </mul>
        </add>
      </horizontal>
      <vertical>
        <add>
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
                        <mul>
                          <lrf />
                          <mul>
                            <add>
                              <segment_id />
                              <adf />
                            </add>
                            <sin>
                              <mul>
                                <sub>
                                  <sub>
                                    <segment_id />
                                    <const value="0.14747603570649037" />
                                  </sub>
                                  <sin>
                                    <time />
                                  </sin>
                                </sub>
                                <sin>
                                  <sin>
                                    <div>
                                      <div>
                                        <div>
                                          <lrf />
                                          <time />
                                        </div>
                                        <sin>
                                          <segment_id />
                                        </sin>
                                      </div>
                                      <sin>
                                        <sin>
                                          <mul>
                                            <mul>
                                              <mul>
                                                <adf />
                                                <adf />
                                              </mul>
                                              <sin>
                                                <lrf />
                                              </sin>
                                            </mul>
                                            <sin>
                                              <cos>
                                                <time />
                                              </cos>
                                            </sin>
                                          </mul>
                                        </sin>
                                      </sin>
                                    </div>
                                  </sin>
                                </sin>
                              </mul>
                            </sin>
                          </mul>
                        </mul>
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
                            <sub>
                              <segment_id />
                              <time />
                            </sub>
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
            <add>
              <div>
                <lrf />
                <segment_id />
              </div>
              <sin>
                <div>
                  <div>
                    <sub>
                      <const value="0.9727533173620087" />
                      <adf />
                    </sub>
                    <sin>
                      <adf />
                    </sin>
                  </div>
                  <sin>
                    <sin>
                      <div>
                        <sin>
                          <mul>
                            <sub>
                              <sub>
                                <segment_id />
                                <segment_id />
                              </sub>
                              <sin>
                                <lrf />
                              </sin>
                            </sub>
                            <sin>
                              <cos>
                                <const value="1.8872031483364726" />
                              </cos>
                            </sin>
                          </mul>
                        </sin>
                        <sin>
                          <sin>
                            <div>
                              <mul>
                                <mul>
                                  <pi />
                                  <pi />
                                </mul>
                                <sin>
                                  <adf />
                                </sin>
                              </mul>
                              <sin>
                                <div>
                                  <time />
                                  <adf />
                                </div>
                              </sin>
                            </div>
                          </sin>
                        </sin>
                      </div>
                    </sin>
                  </sin>
                </div>
              </sin>
            </add>
          </mul>
        </add>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="8" fitness="79.10225782475611" generation="15" index="3" scene="corridor" terrain="rough" map_seed="5439639346955932278" trial_seeds="17321057605197591613">
    <genome version="2">
      <lrf orientation="150" range="185" threshold="184" />
      <horizontal>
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
            <mul>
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
              <add>
                <cos>
                  <lrf />
                </cos>
                <add>
                  <cos>
                    <cos>
                      <const value="1.4087832548103698" />
                    </cos>
                  </cos>
                  <add>
                    <cos>
                      <pi />
                    </cos>
                    <sin>
                      <pi />
                    </sin>
                  </add>
                </add>
              </add>
            </mul>
          </mul>
        </add>
      </horizontal>
      <vertical>
        <add>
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
                        <mul>
                          <lrf />
                          <mul>
                            <add>
                              <segment_id />
                              <adf />
                            </add>
                            <sin>
                              <mul>
                                <sub>
                                  <sub>
                                    <segment_id />
                                    <const value="0.14747603570649037" />
                                  </sub>
                                  <sin>
                                    <time />
                                  </sin>
                                </sub>
                                <sin>
                                  <sin>
                                    <div>
                                      <div>
                                        <div>
                                          <lrf />
                                          <time />
                                        </div>
                                        <sin>
                                          <segment_id />
                                        </sin>
                                      </div>
                                      <sin>
                                        <sin>
                                          <sin>
                                            <segment_id />
                                          </sin>
                                        </sin>
                                      </sin>
                                    </div>
                                  </sin>
                                </sin>
                              </mul>
                            </sin>
                          </mul>
                        </mul>
                        <segment_id />
                      </add>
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
                          <sin>
                            <sub>
                              <mul>
                                <mul>
                                  <sin>
                                    <segment_id />
                                  </sin>
                                  <mul>
                                    <sin>
                                      <pi />
                                    </sin>
                                    <const value="1.7431371285049166" />
                                  </mul>
                                </mul>
                                <mul>
                                  <segment_id />
                                  <const value="1.7431371285049166" />
                                </mul>
                              </mul>
                              <sub>
                                <mul>
                                  <time />
                                  <sin>
                                    <sin>
                                      <segment_id />
                                    </sin>
                                  </sin>
                                </mul>
                                <div>
                                  <adf />
                                  <const value="0.5318463826503388" />
                                </div>
                              </sub>
                            </sub>
                          </sin>
                        </cos>
                      </sub>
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
                            <sub>
                              <segment_id />
                              <time />
                            </sub>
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
            <add>
              <div>
                <lrf />
                <segment_id />
              </div>
              <sin>
                <div>
                  <div>
                    <sub>
                      <const value="0.9727533173620087" />
                      <adf />
                    </sub>
                    <sin>
                      <adf />
                    </sin>
                  </div>
                  <sin>
                    <sub>
                      <const value="1.836892544621426" />
                      <const value="1.5924712342181837" />
                    </sub>
                  </sin>
                </div>
              </sin>
            </add>
          </mul>
        </add>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="9" fitness="78.55363799255869" generation="14" index="1" scene="corridor" terrain="rough" map_seed="8438337965876537931" trial_seeds="15537592879006903170">
    <genome version="2">
      <lrf orientation="150" range="185" threshold="184" />
      <horizontal>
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
            <mul>
              <sin>
                <segment_id />
              </sin>
              <add>
                <cos>
                  <lrf />
                </cos>
                <add>
                  <cos>
                    <cos>
                      <const value="1.4087832548103698" />
                    </cos>
                  </cos>
                  <add>
                    <cos>
                      <pi />
                    </cos>
                    <sin>
                      <pi />
                    </sin>
                  </add>
                </add>
              </add>
            </mul>
          </mul>
        </add>
      </horizontal>
      <vertical>
        <add>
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
                        <mul>
                          <lrf />
                          <mul>
                            <add>
                              <segment_id />
                              <adf />
                            </add>
                            <mul>
                              <mul>
                                <mul>
                                  <adf />
                                  <adf />
                                </mul>
                                <sin>
                                  <lrf />
                                </sin>
                              </mul>
                              <sin>
                                <cos>
                                  <time />
                                </cos>
                              </sin>
                            </mul>
                          </mul>
                        </mul>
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
                            <sub>
                              <segment_id />
                              <time />
                            </sub>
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
            <add>
              <div>
                <lrf />
                <segment_id />
              </div>
              <sin>
                <div>
                  <div>
                    <sub>
                      <const value="0.9727533173620087" />
                      <adf />
                    </sub>
                    <sin>
                      <adf />
                    </sin>
                  </div>
                  <sin>
                    <sin>
                      <div>
                        <sin>
                          <mul>
                            <sub>
                              <sub>
                                <segment_id />
                                <segment_id />
                              </sub>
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
                            </sub>
                            <sin>
                              <cos>
                                <const value="1.8872031483364726" />
                              </cos>
                            </sin>
                          </mul>
                        </sin>
                        <sin>
                          <sin>
                            <div>
                              <mul>
                                <mul>
                                  <pi />
                                  <pi />
                                </mul>
                                <sin>
                                  <adf />
                                </sin>
                              </mul>
                              <sin>
                                <div>
                                  <time />
                                  <adf />
                                </div>
                              </sin>
                            </div>
                          </sin>
                        </sin>
                      </div>
                    </sin>
                  </sin>
                </div>
              </sin>
            </add>
          </mul>
        </add>
      </vertical>
    </genome>
  </entry>
</hall_of_fame>
