<?xml version="1.0" encoding="UTF-8"?>
<hall_of_fame version="1" size="10" aggregate="mean">
  <entry stage="2" rank="0" fitness="97.11519857231174" generation="13" index="15" scene="corridor" terrain="rough" map_seed="8757529691533080631" trial_seeds="7275175825028227022">
    <genome version="2">
      <lrf orientation="244" range="18" threshold="227" />
      <horizontal>
        <sub>
          <div>
            <sin>
              <time />
            </sin>
            <sub>
              <sin>
                <div>
                  <sub>
                    <div>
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
                      <sub>
                        <div>
                          <time />
                          <lrf />
                        </div>
                        <add>
                          <sin>
                            <time />
                          </sin>
                          <div>
                            <cos>
                              <mul>
                                <cos>
                                  <time />
                                </cos>
                                <sin>
                                  <time />
                                </sin>
                              </mul>
                            </cos>
                            <sub>
                              <cos>
                                <time />
                              </cos>
                              <sin>
                                <pi />
                              </sin>
                            </sub>
                          </div>
                        </add>
                      </sub>
                    </mul>
                  </sub>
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
            <sub>
              <div>
                <time />
                <lrf />
              </div>
              <add>
                <sin>
                  <sin>
                    <segment_id />
                  </sin>
                </sin>
                <div>
                  <mul>
                    <lrf />
                    <div>
                      <lrf />
                      <sub>
                        <lrf />
                        <cos>
                          <lrf />
                        </cos>
                      </sub>
                    </div>
                  </mul>
                  <sub>
                    <time />
                    <sin>
                      <pi />
                    </sin>
                  </sub>
                </div>
              </add>
            </sub>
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
            <add>
              <pi />
              <sin>
                <div>
                  <div>
                    <div>
                      <pi />
                      <pi />
                    </div>
                    <sin>
                      <lrf />
                    </sin>
                  </div>
                  <sin>
                    <sin>
                      <div>
                        <sub>
                          <div>
                            <adf />
                            <adf />
                          </div>
                          <sin>
                            <time />
                          </sin>
                        </sub>
                        <sin>
                          <sin>
                            <mul>
                              <mul>
                                <div>
                                  <pi />
                                  <pi />
                                </div>
                                <sin>
                                  <lrf />
                                </sin>
                              </mul>
                              <sin>
                                <cos>
                                  <adf />
                                </cos>
                              </sin>
                            </mul>
                          </sin>
                        </sin>
                      </div>
                    </sin>
                  </sin>
                </div>
              </sin>
            </add>
          </mul>
        </sub>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="1" fitness="79.91635408859865" generation="15" index="48" scene="corridor" terrain="rough" map_seed="5846885542191686152" trial_seeds="12200122547251561845">
    <genome version="2">
      <lrf orientation="119" range="18" threshold="227" />
      <horizontal>
        <add>
          <div>
            <segment_id />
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
            <div>
              <time />
              <cos>
                <time />
              </cos>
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
                <sin>
                  <sub>
                    <mul>
                      <mul>
                        <sin>
                          <segment_id />
                        </sin>
                        <mul>
                          <sub>
                            <div>
                              <pi />
                              <const value="1.7827337309085016" />
                            </div>
                            <sin>
                              <segment_id />
                            </sin>
                          </sub>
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
              <lrf />
              <sin>
                <mul>
                  <sub>
                    <mul>
                      <adf />
                      <pi />
                    </mul>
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
                              <sin>
                                <lrf />
                              </sin>
                              <const value="0.029595153488958914" />
                            </add>
                            <cos>
                              <cos>
                                <div>
                                  <div>
                                    <div>
                                      <pi />
                                      <pi />
                                    </div>
                                    <sin>
                                      <lrf />
                                    </sin>
                                  </div>
                                  <sin>
                                    <sin>
                                      <div>
                                        <sub>
                                          <div>
                                            <adf />
                                            <adf />
                                          </div>
                                          <sin>
                                            <time />
                                          </sin>
                                        </sub>
                                        <sin>
                                          <sin>
                                            <mul>
                                              <mul>
                                                <div>
                                                  <pi />
                                                  <pi />
                                                </div>
                                                <sin>
                                                  <lrf />
                                                </sin>
                                              </mul>
                                              <sin>
                                                <cos>
                                                  <adf />
                                                </cos>
                                              </sin>
                                            </mul>
                                          </sin>
                                        </sin>
                                      </div>
                                    </sin>
                                  </sin>
                                </div>
                              </cos>
                            </cos>
                          </sub>
                        </cos>
                      </cos>
                    </sub>
                  </sub>
                  <sin>
                    <cos>
                      <div>
                        <sub>
                          <sub>
                            <cos>
                              <time />
                            </cos>
                            <sub>
                              <cos>
                                <adf />
                              </cos>
                              <adf />
                            </sub>
                          </sub>
                          <div>
                            <lrf />
                            <segment_id />
                          </div>
                        </sub>
                        <add>
                          <sub>
                            <adf />
                            <cos>
                              <cos>
                                <lrf />
                              </cos>
                            </cos>
                          </sub>
                          <sin>
                            <segment_id />
                          </sin>
                        </add>
                      </div>
                    </cos>
                  </sin>
                </mul>
              </sin>
            </sub>
          </mul>
        </sub>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="2" fitness="78.29288662188833" generation="18" index="10" scene="corridor" terrain="rough" map_seed="3443888876232789593" trial_seeds="8063330198025210502">
    <genome version="2">
      <lrf orientation="244" range="18" threshold="110" />
      <horizontal>
        <sub>
          <div>
            <sin>
              <time />
            </sin>
            <sub>
              <sin>
                <div>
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
                      <sub>
                        <div>
                          <time />
                          <lrf />
                        </div>
                        <add>
                          <sin>
                            <time />
                          </sin>
                          <div>
                            <cos>
                              <mul>
                                <cos>
                                  <time />
                                </cos>
                                <sin>
                                  <time />
                                </sin>
                              </mul>
                            </cos>
                            <sub>
                              <cos>
                                <time />
                              </cos>
                              <sin>
                                <pi />
                              </sin>
                            </sub>
                          </div>
                        </add>
                      </sub>
                    </mul>
                  </sub>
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
                  <pi />
                </cos>
              </div>
            </sub>
          </div>
          <mul>
            <lrf />
            <sub>
              <div>
                <time />
                <lrf />
              </div>
              <add>
                <sin>
                  <sin>
                    <segment_id />
                  </sin>
                </sin>
                <div>
                  <mul>
                    <lrf />
                    <div>
                      <lrf />
                      <sub>
                        <lrf />
                        <div>
                          <cos>
                            <cos>
                              <lrf />
                            </cos>
                          </cos>
                          <add>
                            <cos>
                              <const value="1.6200979136081006" />
                            </cos>
                            <sin>
                              <segment_id />
                            </sin>
                          </add>
                        </div>
                      </sub>
                    </div>
                  </mul>
                  <sub>
                    <time />
                    <sin>
                      <pi />
                    </sin>
                  </sub>
                </div>
              </add>
            </sub>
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
            <add>
              <pi />
              <sin>
                <div>
                  <sub>
                    <div>
                      <adf />
                      <adf />
                    </div>
                    <sin>
                      <time />
                    </sin>
                  </sub>
                  <cos>
                    <const value="0.9026762387436846" />
                  </cos>
                </div>
              </sin>
            </add>
          </mul>
        </sub>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="3" fitness="77.42204513552477" generation="14" index="10" scene="corridor" terrain="rough" map_seed="659579109781432029" trial_seeds="8100981577366879177">
    <genome version="2">
      <lrf orientation="199" range="184" threshold="110" />
      <horizontal>
        <add>
          <div>
            <sin>
              <time />
            </sin>
            <sub>
              <sin>
                <cos>
                  <time />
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
            <sub>
              <cos>
                <const value="1.415785239085939" />
              </cos>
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
            </sub>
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
                      <sin>
                        <pi />
                      </sin>
                    </sub>
                  </sub>
                </sin>
              </cos>
            </sub>
          </cos>
          <div>
            <div>
              <sub>
                <pi />
                <pi />
              </sub>
              <sin>
                <segment_id />
              </sin>
            </div>
            <sin>
              <sin>
                <mul>
                  <div>
                    <mul>
                      <const value="1.389091055283193" />
                      <adf />
                    </mul>
                    <sin>
                      <pi />
                    </sin>
                  </div>
                  <sin>
                    <cos>
                      <mul>
                        <const value="1.4992563446885776" />
                        <lrf />
                      </mul>
                    </cos>
                  </sin>
                </mul>
              </sin>
            </sin>
          </div>
        </sub>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="4" fitness="77.34862802272448" generation="13" index="26" scene="corridor" terrain="rough" map_seed="8757529691533080631" trial_seeds="7275175825028227022">
    <genome version="2">
      <lrf orientation="199" range="18" threshold="227" />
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
            <sub>
              <cos>
                <const value="1.415785239085939" />
              </cos>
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
                      <sub>
                        <time />
                        <sin>
                          <pi />
                        </sin>
                      </sub>
                    </cos>
                  </div>
                </sub>
              </div>
            </sub>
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
          <div>
            <div>
              <sub>
                <pi />
                <pi />
              </sub>
              <sin>
                <segment_id />
              </sin>
            </div>
            <sin>
              <sin>
                <mul>
                  <div>
                    <mul>
                      <const value="1.389091055283193" />
                      <adf />
                    </mul>
                    <sin>
                      <pi />
                    </sin>
                  </div>
                  <sin>
                    <cos>
                      <mul>
                        <const value="1.4992563446885776" />
                        <lrf />
                      </mul>
                    </cos>
                  </sin>
                </mul>
              </sin>
            </sin>
          </div>
        </sub>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="5" fitness="76.27321435469369" generation="5" index="27" scene="corridor" terrain="rough" map_seed="4660409790885681516" trial_seeds="1995952600500316055">
    <genome version="2">
      <lrf orientation="199" range="184" threshold="243" />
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
            <sub>
              <cos>
                <const value="1.415785239085939" />
              </cos>
              <add>
                <cos>
                  <lrf />
                </cos>
                <div>
                  <cos>
                    <cos>
                      <const value="1.8387942338088985" />
                    </cos>
                  </cos>
                  <mul>
                    <cos>
                      <lrf />
                    </cos>
                    <sin>
                      <lrf />
                    </sin>
                  </mul>
                </div>
              </add>
            </sub>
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
          <div>
            <div>
              <sub>
                <pi />
                <pi />
              </sub>
              <sin>
                <segment_id />
              </sin>
            </div>
            <sin>
              <sin>
                <sub>
                  <cos>
                    <const value="1.6690242234225168" />
                  </cos>
                  <sub>
                    <cos>
                      <adf />
                    </cos>
                    <pi />
                  </sub>
                </sub>
              </sin>
            </sin>
          </div>
        </sub>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="6" fitness="75.970482676533" generation="13" index="46" scene="corridor" terrain="rough" map_seed="8757529691533080631" trial_seeds="7275175825028227022">
    <genome version="2">
      <lrf orientation="119" range="18" threshold="227" />
      <horizontal>
        <add>
          <div>
            <segment_id />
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
            <div>
              <time />
              <mul>
                <cos>
                  <lrf />
                </cos>
                <add>
                  <cos>
                    <cos>
                      <pi />
                    </cos>
                  </cos>
                  <add>
                    <cos>
                      <const value="0.8643020253715246" />
                    </cos>
                    <sin>
                      <lrf />
                    </sin>
                  </add>
                </add>
              </mul>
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
                <sin>
                  <sub>
                    <mul>
                      <mul>
                        <sin>
                          <segment_id />
                        </sin>
                        <mul>
                          <sub>
                            <div>
                              <pi />
                              <const value="1.7827337309085016" />
                            </div>
                            <sin>
                              <segment_id />
                            </sin>
                          </sub>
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
              <lrf />
              <sin>
                <mul>
                  <sub>
                    <mul>
                      <adf />
                      <pi />
                    </mul>
                    <sub>
                      <sub>
                        <mul>
                          <time />
                          <sin>
                            <sin>
                              <segment_id />
                            </sin>
                          </sin>
                        </mul>
                        <sin>
                          <pi />
                        </sin>
                      </sub>
                      <cos>
                        <cos>
                          <sub>
                            <add>
                              <sin>
                                <lrf />
                              </sin>
                              <const value="0.029595153488958914" />
                            </add>
                            <cos>
                              <cos>
                                <div>
                                  <div>
                                    <div>
                                      <pi />
                                      <pi />
                                    </div>
                                    <sin>
                                      <lrf />
                                    </sin>
                                  </div>
                                  <sin>
                                    <sin>
                                      <div>
                                        <sub>
                                          <div>
                                            <adf />
                                            <adf />
                                          </div>
                                          <sin>
                                            <time />
                                          </sin>
                                        </sub>
                                        <sin>
                                          <sin>
                                            <mul>
                                              <mul>
                                                <div>
                                                  <pi />
                                                  <pi />
                                                </div>
                                                <sin>
                                                  <lrf />
                                                </sin>
                                              </mul>
                                              <sin>
                                                <cos>
                                                  <adf />
                                                </cos>
                                              </sin>
                                            </mul>
                                          </sin>
                                        </sin>
                                      </div>
                                    </sin>
                                  </sin>
                                </div>
                              </cos>
                            </cos>
                          </sub>
                        </cos>
                      </cos>
                    </sub>
                  </sub>
                  <sin>
                    <cos>
                      <div>
                        <sub>
                          <sub>
                            <cos>
                              <time />
                            </cos>
                            <sub>
                              <cos>
                                <adf />
                              </cos>
                              <adf />
                            </sub>
                          </sub>
                          <div>
                            <lrf />
                            <segment_id />
                          </div>
                        </sub>
                        <add>
                          <sub>
                            <adf />
                            <cos>
                              <cos>
                                <lrf />
                              </cos>
                            </cos>
                          </sub>
                          <sin>
                            <segment_id />
                          </sin>
                        </add>
                      </div>
                    </cos>
                  </sin>
                </mul>
              </sin>
            </sub>
          </mul>
        </sub>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="7" fitness="75.82804025088016" generation="7" index="23" scene="corridor" terrain="rough" map_seed="5210192409520158555" trial_seeds="1282476225482247689">
    <genome version="2">
      <lrf orientation="199" range="18" threshold="227" />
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
            <sub>
              <cos>
                <const value="1.415785239085939" />
              </cos>
              <add>
                <cos>
                  <lrf />
                </cos>
                <div>
                  <cos>
                    <cos>
                      <const value="1.8387942338088985" />
                    </cos>
                  </cos>
                  <mul>
                    <cos>
                      <lrf />
                    </cos>
                    <sin>
                      <lrf />
                    </sin>
                  </mul>
                </div>
              </add>
            </sub>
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
          <div>
            <div>
              <sub>
                <pi />
                <pi />
              </sub>
              <sin>
                <segment_id />
              </sin>
            </div>
            <sin>
              <sin>
                <sub>
                  <cos>
                    <const value="1.6690242234225168" />
                  </cos>
                  <sub>
                    <cos>
                      <adf />
                    </cos>
                    <pi />
                  </sub>
                </sub>
              </sin>
            </sin>
          </div>
        </sub>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="8" fitness="75.47349972482908" generation="18" index="32" scene="corridor" terrain="rough" map_seed="3443888876232789593" trial_seeds="8063330198025210502">
    <genome version="2">
      <lrf orientation="244" range="18" threshold="227" />
      <horizontal>
        <sub>
          <div>
            <sin>
              <time />
            </sin>
            <sub>
              <sin>
                <div>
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
                      <sub>
                        <div>
                          <time />
                          <lrf />
                        </div>
                        <add>
                          <sin>
                            <time />
                          </sin>
                          <div>
                            <cos>
                              <mul>
                                <cos>
                                  <time />
                                </cos>
                                <sin>
                                  <time />
                                </sin>
                              </mul>
                            </cos>
                            <sub>
                              <cos>
                                <time />
                              </cos>
                              <sin>
                                <pi />
                              </sin>
                            </sub>
                          </div>
                        </add>
                      </sub>
                    </mul>
                  </sub>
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
                  <pi />
                </cos>
              </div>
            </sub>
          </div>
          <mul>
            <lrf />
            <sub>
              <div>
                <time />
                <lrf />
              </div>
              <add>
                <sin>
                  <sin>
                    <segment_id />
                  </sin>
                </sin>
                <div>
                  <mul>
                    <lrf />
                    <div>
                      <lrf />
                      <sub>
                        <lrf />
                        <div>
                          <cos>
                            <cos>
                              <lrf />
                            </cos>
                          </cos>
                          <add>
                            <cos>
                              <const value="1.6200979136081006" />
                            </cos>
                            <sin>
                              <segment_id />
                            </sin>
                          </add>
                        </div>
                      </sub>
                    </div>
                  </mul>
                  <sub>
                    <time />
                    <sin>
                      <pi />
                    </sin>
                  </sub>
                </div>
              </add>
            </sub>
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
            <add>
              <pi />
              <sin>
                <div>
                  <div>
                    <div>
                      <pi />
                      <pi />
                    </div>
                    <sin>
                      <lrf />
                    </sin>
                  </div>
                  <cos>
                    <const value="0.9026762387436846" />
                  </cos>
                </div>
              </sin>
            </add>
          </mul>
        </sub>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="9" fitness="74.81230702900287" generation="13" index="45" scene="corridor" terrain="rough" map_seed="8757529691533080631" trial_seeds="7275175825028227022">
    <genome version="2">
      <lrf orientation="203" range="18" threshold="227" />
      <horizontal>
        <sub>
          <div>
            <sin>
              <time />
            </sin>
            <sub>
              <sin>
                <div>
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
                      <sub>
                        <div>
                          <time />
                          <lrf />
                        </div>
                        <add>
                          <sin>
                            <time />
                          </sin>
                          <div>
                            <cos>
                              <mul>
                                <cos>
                                  <time />
                                </cos>
                                <sin>
                                  <time />
                                </sin>
                              </mul>
                            </cos>
                            <sub>
                              <add>
                                <cos>
                                  <segment_id />
                                </cos>
                                <sin>
                                  <segment_id />
                                </sin>
                              </add>
                              <sin>
                                <pi />
                              </sin>
                            </sub>
                          </div>
                        </add>
                      </sub>
                    </mul>
                  </sub>
                  <segment_id />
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
            <sub>
              <div>
                <time />
                <lrf />
              </div>
              <add>
                <sin>
                  <sin>
                    <segment_id />
                  </sin>
                </sin>
                <div>
                  <mul>
                    <lrf />
                    <div>
                      <lrf />
                      <sub>
                        <lrf />
                        <div>
                          <cos>
                            <cos>
                              <lrf />
                            </cos>
                          </cos>
                          <add>
                            <cos>
                              <const value="1.6200979136081006" />
                            </cos>
                            <sin>
                              <segment_id />
                            </sin>
                          </add>
                        </div>
                      </sub>
                    </div>
                  </mul>
                  <sub>
                    <time />
                    <sin>
                      <pi />
                    </sin>
                  </sub>
                </div>
              </add>
            </sub>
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
                              <time />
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
                    </cos>
                  </sub>
                </cos>
              </cos>
            </sub>
          </cos>
          <mul>
            <lrf />
            <add>
              <pi />
              <sin>
                <div>
                  <div>
                    <div>
                      <pi />
                      <pi />
                    </div>
                    <sin>
                      <lrf />
                    </sin>
                  </div>
                  <sin>
                    <sin>
                      <div>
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
                                      <time />
                                    </add>
                                    <pi />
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
                        <sin>
                          <sin>
                            <mul>
                              <mul>
                                <div>
                                  <pi />
                                  <pi />
                                </div>
                                <sin>
                                  <lrf />
                                </sin>
                              </mul>
                              <sin>
                                <cos>
                                  <adf />
                                </cos>
                              </sin>
                            </mul>
                          </sin>
                        </sin>
                      </div>
                    </sin>
                  </sin>
                </div>
              </sin>
            </add>
          </mul>
        </sub>
      </vertical>
    </genome>
  </entry>
</hall_of_fame>
