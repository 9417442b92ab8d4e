<?xml version="1.0" encoding="UTF-8"?>
<hall_of_fame version="1" size="10" aggregate="mean">
  <entry stage="2" rank="0" fitness="87.52707282992658" generation="28" index="50" scene="corridor" terrain="rough" map_seed="6149402960077364242" trial_seeds="3184547553195934687">
    <genome version="2">
      <lrf orientation="83" range="162" threshold="40" />
      <horizontal>
        <div>
          <mul>
            <cos>
              <pi />
            </cos>
            <cos>
              <add>
                <add>
                  <segment_id />
                  <const value="1.9777904085778089" />
                </add>
                <add>
                  <segment_id />
                  <time />
                </add>
              </add>
            </cos>
          </mul>
          <sin>
            <cos>
              <add>
                <lrf />
                <segment_id />
              </add>
            </cos>
          </sin>
        </div>
      </horizontal>
      <vertical>
        <add>
          <sin>
            <div>
              <pi />
              <cos>
                <cos>
                  <time />
                </cos>
              </cos>
            </div>
          </sin>
          <add>
            <mul>
              <sub>
                <time />
                <sin>
                  <lrf />
                </sin>
              </sub>
              <sin>
                <add>
                  <time />
                  <segment_id />
                </add>
              </sin>
            </mul>
            <mul>
              <cos>
                <mul>
                  <cos>
                    <sub>
                      <div>
                        <sub>
                          <sub>
                            <segment_id />
                            <time />
                          </sub>
                          <sin>
                            <adf />
                          </sin>
                        </sub>
                        <cos>
                          <div>
                            <pi />
                            <cos>
                              <sub>
                                <div>
                                  <sub>
                                    <sub>
                                      <segment_id />
                                      <time />
                                    </sub>
                                    <sin>
                                      <adf />
                                    </sin>
                                  </sub>
                                  <cos>
                                    <div>
                                      <pi />
                                      <cos>
                                        <pi />
                                      </cos>
                                    </div>
                                  </cos>
                                </div>
                                <add>
                                  <pi />
                                  <pi />
                                </add>
                              </sub>
                            </cos>
                          </div>
                        </cos>
                      </div>
                      <sin>
                        <add>
                          <const value="0.2340208398872312" />
                          <adf />
                        </add>
                      </sin>
                    </sub>
                  </cos>
                  <sin>
                    <sin>
                      <segment_id />
                    </sin>
                  </sin>
                </mul>
              </cos>
              <sin>
                <sin>
                  <segment_id />
                </sin>
              </sin>
            </mul>
          </add>
        </add>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="1" fitness="85.13283337495389" generation="35" index="23" scene="corridor" terrain="rough" map_seed="1690785982820202724" trial_seeds="7779759303265386425">
    <genome version="2">
      <lrf orientation="83" range="162" threshold="70" />
      <horizontal>
        <cos>
          <add>
            <cos>
              <add>
                <lrf />
                <lrf />
              </add>
            </cos>
            <add>
              <segment_id />
              <time />
            </add>
          </add>
        </cos>
      </horizontal>
      <vertical>
        <add>
          <sin>
            <sub>
              <div>
                <const value="0.3053979437234964" />
                <adf />
              </div>
              <add>
                <pi />
                <pi />
              </add>
            </sub>
          </sin>
          <add>
            <mul>
              <sub>
                <time />
                <sub>
                  <const value="0.992075514656457" />
                  <adf />
                </sub>
              </sub>
              <sin>
                <add>
                  <time />
                  <segment_id />
                </add>
              </sin>
            </mul>
            <mul>
              <cos>
                <sin>
                  <const value="1.914493987214149" />
                </sin>
              </cos>
              <add>
                <mul>
                  <sub>
                    <time />
                    <sin>
                      <lrf />
                    </sin>
                  </sub>
                  <sin>
                    <add>
                      <time />
                      <segment_id />
                    </add>
                  </sin>
                </mul>
                <mul>
                  <cos>
                    <sub>
                      <div>
                        <sub>
                          <sub>
                            <segment_id />
                            <sin>
                              <add>
                                <const value="0.2340208398872312" />
                                <adf />
                              </add>
                            </sin>
                          </sub>
                          <sin>
                            <adf />
                          </sin>
                        </sub>
                        <cos>
                          <div>
                            <pi />
                            <cos>
                              <sub>
                                <div>
                                  <sub>
                                    <sub>
                                      <segment_id />
                                      <time />
                                    </sub>
                                    <sin>
                                      <adf />
                                    </sin>
                                  </sub>
                                  <cos>
                                    <div>
                                      <pi />
                                      <cos>
                                        <pi />
                                      </cos>
                                    </div>
                                  </cos>
                                </div>
                                <add>
                                  <pi />
                                  <pi />
                                </add>
                              </sub>
                            </cos>
                          </div>
                        </cos>
                      </div>
                      <sin>
                        <add>
                          <const value="0.2340208398872312" />
                          <adf />
                        </add>
                      </sin>
                    </sub>
                  </cos>
                  <sin>
                    <sin>
                      <segment_id />
                    </sin>
                  </sin>
                </mul>
              </add>
            </mul>
          </add>
        </add>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="2" fitness="83.98035403284915" generation="4" index="109" scene="corridor" terrain="smooth" map_seed="1" trial_seeds="18149068117367039654">
    <genome version="2">
      <lrf orientation="93" range="162" threshold="31" />
      <horizontal>
        <const value="0.2900407310189015" />
      </horizontal>
      <vertical>
        <cos>
          <sub>
            <div>
              <sub>
                <sub>
                  <segment_id />
                  <time />
                </sub>
                <div>
                  <pi />
                  <pi />
                </div>
              </sub>
              <cos>
                <div>
                  <pi />
                  <cos>
                    <pi />
                  </cos>
                </div>
              </cos>
            </div>
            <add>
              <pi />
              <pi />
            </add>
          </sub>
        </cos>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="3" fitness="83.93857835364523" generation="27" index="6" scene="corridor" terrain="rough" map_seed="8486624698675601453" trial_seeds="10889058258793579703">
    <genome version="2">
      <lrf orientation="182" range="244" threshold="187" />
      <horizontal>
        <mul>
          <cos>
            <add>
              <lrf />
              <lrf />
            </add>
          </cos>
          <cos>
            <sub>
              <add>
                <time />
                <add>
                  <segment_id />
                  <pi />
                </add>
              </add>
              <add>
                <lrf />
                <lrf />
              </add>
            </sub>
          </cos>
        </mul>
      </horizontal>
      <vertical>
        <sub>
          <adf />
          <mul>
            <lrf />
            <mul>
              <cos>
                <time />
              </cos>
              <cos>
                <sub>
                  <div>
                    <sub>
                      <sub>
                        <segment_id />
                        <time />
                      </sub>
                      <sub>
                        <mul>
                          <mul>
                            <const value="1.4039303535210315" />
                            <adf />
                          </mul>
                          <sin>
                            <add>
                              <div>
                                <pi />
                                <cos>
                                  <pi />
                                </cos>
                              </div>
                              <segment_id />
                            </add>
                          </sin>
                        </mul>
                        <add>
                          <pi />
                          <pi />
                        </add>
                      </sub>
                    </sub>
                    <cos>
                      <div>
                        <pi />
                        <sin>
                          <adf />
                        </sin>
                      </div>
                    </cos>
                  </div>
                  <sin>
                    <sub>
                      <segment_id />
                      <time />
                    </sub>
                  </sin>
                </sub>
              </cos>
            </mul>
          </mul>
        </sub>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="4" fitness="83.1784616548147" generation="23" index="146" scene="corridor" terrain="rough" map_seed="5970208579796708405" trial_seeds="567073701979668592">
    <genome version="2">
      <lrf orientation="83" range="162" threshold="40" />
      <horizontal>
        <div>
          <mul>
            <cos>
              <pi />
            </cos>
            <cos>
              <add>
                <add>
                  <segment_id />
                  <const value="1.9777904085778089" />
                </add>
                <add>
                  <segment_id />
                  <time />
                </add>
              </add>
            </cos>
          </mul>
          <sin>
            <cos>
              <add>
                <lrf />
                <segment_id />
              </add>
            </cos>
          </sin>
        </div>
      </horizontal>
      <vertical>
        <add>
          <sin>
            <div>
              <pi />
              <cos>
                <cos>
                  <time />
                </cos>
              </cos>
            </div>
          </sin>
          <add>
            <mul>
              <sub>
                <time />
                <sin>
                  <lrf />
                </sin>
              </sub>
              <sin>
                <add>
                  <time />
                  <segment_id />
                </add>
              </sin>
            </mul>
            <mul>
              <cos>
                <sub>
                  <div>
                    <sub>
                      <sub>
                        <segment_id />
                        <time />
                      </sub>
                      <sin>
                        <adf />
                      </sin>
                    </sub>
                    <cos>
                      <div>
                        <pi />
                        <cos>
                          <sub>
                            <div>
                              <sub>
                                <sub>
                                  <segment_id />
                                  <time />
                                </sub>
                                <sin>
                                  <adf />
                                </sin>
                              </sub>
                              <cos>
                                <div>
                                  <pi />
                                  <cos>
                                    <pi />
                                  </cos>
                                </div>
                              </cos>
                            </div>
                            <add>
                              <pi />
                              <pi />
                            </add>
                          </sub>
                        </cos>
                      </div>
                    </cos>
                  </div>
                  <sin>
                    <add>
                      <const value="0.2340208398872312" />
                      <adf />
                    </add>
                  </sin>
                </sub>
              </cos>
              <sin>
                <sin>
                  <segment_id />
                </sin>
              </sin>
            </mul>
          </add>
        </add>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="5" fitness="82.88413217780635" generation="35" index="115" scene="corridor" terrain="rough" map_seed="1690785982820202724" trial_seeds="7779759303265386425">
    <genome version="2">
      <lrf orientation="83" range="162" threshold="187" />
      <horizontal>
        <cos>
          <add>
            <cos>
              <add>
                <lrf />
                <lrf />
              </add>
            </cos>
            <add>
              <segment_id />
              <time />
            </add>
          </add>
        </cos>
      </horizontal>
      <vertical>
        <add>
          <div>
            <pi />
            <cos>
              <pi />
            </cos>
          </div>
          <add>
            <mul>
              <sub>
                <time />
                <sub>
                  <const value="0.992075514656457" />
                  <adf />
                </sub>
              </sub>
              <sin>
                <add>
                  <time />
                  <segment_id />
                </add>
              </sin>
            </mul>
            <mul>
              <cos>
                <sin>
                  <const value="1.914493987214149" />
                </sin>
              </cos>
              <add>
                <mul>
                  <sub>
                    <time />
                    <sin>
                      <lrf />
                    </sin>
                  </sub>
                  <sin>
                    <add>
                      <time />
                      <segment_id />
                    </add>
                  </sin>
                </mul>
                <mul>
                  <cos>
                    <sub>
                      <div>
                        <sub>
                          <sub>
                            <segment_id />
                            <sin>
                              <sin>
                                <mul>
                                  <cos>
                                    <sub>
                                      <div>
                                        <sub>
                                          <sub>
                                            <div>
                                              <const value="0.3053979437234964" />
                                              <adf />
                                            </div>
                                            <add>
                                              <pi />
                                              <pi />
                                            </add>
                                          </sub>
                                          <sin>
                                            <adf />
                                          </sin>
                                        </sub>
                                        <cos>
                                          <div>
                                            <pi />
                                            <cos>
                                              <pi />
                                            </cos>
                                          </div>
                                        </cos>
                                      </div>
                                      <add>
                                        <pi />
                                        <pi />
                                      </add>
                                    </sub>
                                  </cos>
                                  <sub>
                                    <lrf />
                                    <cos>
                                      <adf />
                                    </cos>
                                  </sub>
                                </mul>
                              </sin>
                            </sin>
                          </sub>
                          <sin>
                            <adf />
                          </sin>
                        </sub>
                        <cos>
                          <div>
                            <pi />
                            <cos>
                              <sub>
                                <div>
                                  <sub>
                                    <sub>
                                      <segment_id />
                                      <time />
                                    </sub>
                                    <sin>
                                      <adf />
                                    </sin>
                                  </sub>
                                  <cos>
                                    <div>
                                      <pi />
                                      <cos>
                                        <pi />
                                      </cos>
                                    </div>
                                  </cos>
                                </div>
                                <add>
                                  <pi />
                                  <pi />
                                </add>
                              </sub>
                            </cos>
                          </div>
                        </cos>
                      </div>
                      <sin>
                        <add>
                          <const value="0.2340208398872312" />
                          <adf />
                        </add>
                      </sin>
                    </sub>
                  </cos>
                  <sin>
                    <sin>
                      <segment_id />
                    </sin>
                  </sin>
                </mul>
              </add>
            </mul>
          </add>
        </add>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="6" fitness="82.28472796370863" generation="34" index="15" scene="corridor" terrain="rough" map_seed="1111403797125971002" trial_seeds="9623836460355262598">
    <genome version="2">
      <lrf orientation="83" range="244" threshold="184" />
      <horizontal>
        <cos>
          <add>
            <cos>
              <add>
                <lrf />
                <lrf />
              </add>
            </cos>
            <add>
              <segment_id />
              <time />
            </add>
          </add>
        </cos>
      </horizontal>
      <vertical>
        <add>
          <sin>
            <div>
              <pi />
              <mul>
                <div>
                  <const value="1.3387787672191174" />
                  <const value="1.7261248841128085" />
                </div>
                <const value="1.19580268550161" />
              </mul>
            </div>
          </sin>
          <add>
            <mul>
              <sub>
                <time />
                <sub>
                  <const value="0.992075514656457" />
                  <adf />
                </sub>
              </sub>
              <sin>
                <add>
                  <time />
                  <segment_id />
                </add>
              </sin>
            </mul>
            <mul>
              <cos>
                <sin>
                  <const value="1.914493987214149" />
                </sin>
              </cos>
              <add>
                <mul>
                  <sub>
                    <time />
                    <sin>
                      <lrf />
                    </sin>
                  </sub>
                  <sin>
                    <add>
                      <time />
                      <segment_id />
                    </add>
                  </sin>
                </mul>
                <mul>
                  <cos>
                    <sub>
                      <div>
                        <sub>
                          <sub>
                            <segment_id />
                            <sin>
                              <sin>
                                <mul>
                                  <cos>
                                    <sub>
                                      <div>
                                        <sub>
                                          <sub>
                                            <div>
                                              <const value="0.3053979437234964" />
                                              <adf />
                                            </div>
                                            <add>
                                              <pi />
                                              <pi />
                                            </add>
                                          </sub>
                                          <sin>
                                            <adf />
                                          </sin>
                                        </sub>
                                        <cos>
                                          <div>
                                            <pi />
                                            <cos>
                                              <pi />
                                            </cos>
                                          </div>
                                        </cos>
                                      </div>
                                      <add>
                                        <pi />
                                        <pi />
                                      </add>
                                    </sub>
                                  </cos>
                                  <sub>
                                    <lrf />
                                    <cos>
                                      <adf />
                                    </cos>
                                  </sub>
                                </mul>
                              </sin>
                            </sin>
                          </sub>
                          <sin>
                            <adf />
                          </sin>
                        </sub>
                        <cos>
                          <div>
                            <pi />
                            <cos>
                              <sub>
                                <div>
                                  <sub>
                                    <sub>
                                      <segment_id />
                                      <time />
                                    </sub>
                                    <sin>
                                      <adf />
                                    </sin>
                                  </sub>
                                  <cos>
                                    <div>
                                      <pi />
                                      <cos>
                                        <pi />
                                      </cos>
                                    </div>
                                  </cos>
                                </div>
                                <add>
                                  <pi />
                                  <pi />
                                </add>
                              </sub>
                            </cos>
                          </div>
                        </cos>
                      </div>
                      <sin>
                        <add>
                          <const value="0.2340208398872312" />
                          <adf />
                        </add>
                      </sin>
                    </sub>
                  </cos>
                  <sin>
                    <sin>
                      <segment_id />
                    </sin>
                  </sin>
                </mul>
              </add>
            </mul>
          </add>
        </add>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="7" fitness="81.09661830184089" generation="31" index="182" scene="corridor" terrain="rough" map_seed="6026424657428203123" trial_seeds="6635192530312595154">
    <genome version="2">
      <lrf orientation="83" range="162" threshold="70" />
      <horizontal>
        <div>
          <mul>
            <cos>
              <pi />
            </cos>
            <cos>
              <add>
                <add>
                  <segment_id />
                  <const value="1.9777904085778089" />
                </add>
                <add>
                  <segment_id />
                  <time />
                </add>
              </add>
            </cos>
          </mul>
          <sin>
            <cos>
              <add>
                <lrf />
                <segment_id />
              </add>
            </cos>
          </sin>
        </div>
      </horizontal>
      <vertical>
        <add>
          <sin>
            <div>
              <pi />
              <cos>
                <cos>
                  <time />
                </cos>
              </cos>
            </div>
          </sin>
          <add>
            <mul>
              <sub>
                <time />
                <mul>
                  <div>
                    <segment_id />
                    <adf />
                  </div>
                  <sub>
                    <lrf />
                    <cos>
                      <adf />
                    </cos>
                  </sub>
                </mul>
              </sub>
              <sin>
                <add>
                  <time />
                  <segment_id />
                </add>
              </sin>
            </mul>
            <mul>
              <cos>
                <sub>
                  <div>
                    <add>
                      <sin>
                        <mul>
                          <div>
                            <const value="1.3387787672191174" />
                            <const value="1.7261248841128085" />
                          </div>
                          <const value="1.19580268550161" />
                        </mul>
                      </sin>
                      <sin>
                        <div>
                          <pi />
                          <add>
                            <const value="0.2340208398872312" />
                            <adf />
                          </add>
                        </div>
                      </sin>
                    </add>
                    <sub>
                      <sub>
                        <segment_id />
                        <time />
                      </sub>
                      <sin>
                        <adf />
                      </sin>
                    </sub>
                  </div>
                  <sin>
                    <add>
                      <const value="0.2340208398872312" />
                      <adf />
                    </add>
                  </sin>
                </sub>
              </cos>
              <sin>
                <sin>
                  <segment_id />
                </sin>
              </sin>
            </mul>
          </add>
        </add>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="8" fitness="79.63528899816245" generation="37" index="107" scene="corridor" terrain="rough" map_seed="3325253402781976939" trial_seeds="14175130448170321399">
    <genome version="2">
      <lrf orientation="83" range="162" threshold="31" />
      <horizontal>
        <div>
          <mul>
            <add>
              <sub>
                <cos>
                  <sub>
                    <add>
                      <segment_id />
                      <time />
                    </add>
                    <add>
                      <lrf />
                      <lrf />
                    </add>
                  </sub>
                </cos>
                <div>
                  <const value="1.3271369440533038" />
                  <segment_id />
                </div>
              </sub>
              <mul>
                <sin>
                  <time />
                </sin>
                <add>
                  <lrf />
                  <time />
                </add>
              </mul>
            </add>
            <cos>
              <add>
                <add>
                  <segment_id />
                  <const value="1.9777904085778089" />
                </add>
                <add>
                  <segment_id />
                  <time />
                </add>
              </add>
            </cos>
          </mul>
          <add>
            <time />
            <pi />
          </add>
        </div>
      </horizontal>
      <vertical>
        <add>
          <sin>
            <div>
              <pi />
              <cos>
                <cos>
                  <time />
                </cos>
              </cos>
            </div>
          </sin>
          <add>
            <mul>
              <sub>
                <time />
                <sin>
                  <lrf />
                </sin>
              </sub>
              <sin>
                <add>
                  <time />
                  <segment_id />
                </add>
              </sin>
            </mul>
            <mul>
              <cos>
                <time />
              </cos>
              <sin>
                <sin>
                  <segment_id />
                </sin>
              </sin>
            </mul>
          </add>
        </add>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="9" fitness="79.38633848239972" generation="33" index="134" scene="corridor" terrain="rough" map_seed="2967830934495739589" trial_seeds="112047904723489119">
    <genome version="2">
      <lrf orientation="83" range="69" threshold="40" />
      <horizontal>
        <div>
          <mul>
            <cos>
              <pi />
            </cos>
            <cos>
              <add>
                <add>
                  <segment_id />
                  <const value="1.9777904085778089" />
                </add>
                <add>
                  <segment_id />
                  <time />
                </add>
              </add>
            </cos>
          </mul>
          <sin>
            <cos>
              <mul>
                <sin>
                  <const value="0.41214112703540295" />
                </sin>
                <add>
                  <lrf />
                  <segment_id />
                </add>
              </mul>
            </cos>
          </sin>
        </div>
      </horizontal>
      <vertical>
        <add>
          <sin>
            <div>
              <pi />
              <cos>
                <cos>
                  <time />
                </cos>
              </cos>
            </div>
          </sin>
          <add>
            <mul>
              <sub>
                <time />
                <sin>
                  <lrf />
                </sin>
              </sub>
              <sin>
                <add>
                  <time />
                  <segment_id />
                </add>
              </sin>
            </mul>
            <mul>
              <cos>
                <sub>
                  <div>
                    <sub>
                      <sub>
                        <segment_id />
                        <time />
                      </sub>
                      <sin>
                        <adf />
                      </sin>
                    </sub>
                    <cos>
                      <div>
                        <pi />
                        <cos>
                          <add>
                            <sin>
                              <cos>
                                <pi />
                              </cos>
                            </sin>
                            <add>
                              <mul>
                                <sub>
                                  <time />
                                  <sin>
                                    <lrf />
                                  </sin>
                                </sub>
                                <sin>
                                  <add>
                                    <time />
                                    <segment_id />
                                  </add>
                                </sin>
                              </mul>
                              <div>
                                <cos>
                                  <cos>
                                    <time />
                                  </cos>
                                </cos>
                                <cos>
                                  <sub>
                                    <cos>
                                      <time />
                                    </cos>
                                    <add>
                                      <pi />
                                      <pi />
                                    </add>
                                  </sub>
                                </cos>
                              </div>
                            </add>
                          </add>
                        </cos>
                      </div>
                    </cos>
                  </div>
                  <sin>
                    <add>
                      <const value="0.2340208398872312" />
                      <adf />
                    </add>
                  </sin>
                </sub>
              </cos>
              <sin>
                <sin>
                  <segment_id />
                </sin>
              </sin>
            </mul>
          </add>
        </add>
      </vertical>
    </genome>
  </entry>
</hall_of_fame>
