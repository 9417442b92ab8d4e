<?xml version="1.0" encoding="UTF-8"?>
<hall_of_fame version="1" size="10" aggregate="mean">
  <entry stage="2" rank="0" fitness="87.66718974317898" generation="16" index="25" scene="corridor" terrain="rough" map_seed="8763801406982613985" trial_seeds="3759903563254130303">
    <genome version="2">
      <lrf orientation="89" range="10" threshold="56" />
      <horizontal>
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
      </horizontal>
      <vertical>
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
                      <add>
                        <time />
                        <time />
                      </add>
                      <cos>
                        <const value="0.9026762387436846" />
                      </cos>
                    </add>
                    <cos>
                      <const value="0.9026762387436846" />
                    </cos>
                  </add>
                  <cos>
                    <cos>
                      <cos>
                        <sub>
                          <add>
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
                                        <add>
                                          <time />
                                          <time />
                                        </add>
                                        <cos>
                                          <const value="0.9026762387436846" />
                                        </cos>
                                      </add>
                                      <cos>
                                        <const value="0.9026762387436846" />
                                      </cos>
                                    </add>
                                    <cos>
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
                                                <div>
                                                  <cos>
                                                    <sin>
                                                      <pi />
                                                    </sin>
                                                  </cos>
                                                  <sin>
                                                    <time />
                                                  </sin>
                                                </div>
                                              </cos>
                                            </cos>
                                          </sub>
                                        </cos>
                                      </cos>
                                    </cos>
                                  </sub>
                                </cos>
                              </cos>
                            </sub>
                            <cos>
                              <const value="0.9026762387436846" />
                            </cos>
                          </add>
                          <cos>
                            <cos>
                              <div>
                                <cos>
                                  <sin>
                                    <pi />
                                  </sin>
                                </cos>
                                <sin>
                                  <time />
                                </sin>
                              </div>
                            </cos>
                          </cos>
                        </sub>
                      </cos>
                    </cos>
                  </cos>
                </sub>
              </cos>
            </cos>
          </sub>
        </cos>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="1" fitness="82.51593595662155" generation="15" index="10" scene="corridor" terrain="rough" map_seed="4266918443383592339" trial_seeds="5109076129417512026">
    <genome version="2">
      <lrf orientation="89" range="32" threshold="56" />
      <horizontal>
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
      </horizontal>
      <vertical>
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
                          <sub>
                            <cos>
                              <const value="0.9026762387436846" />
                            </cos>
                            <cos>
                              <sin>
                                <cos>
                                  <sin>
                                    <pi />
                                  </sin>
                                </cos>
                              </sin>
                            </cos>
                          </sub>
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
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="2" fitness="82.49853252157874" generation="1" index="7" scene="corridor" terrain="smooth" map_seed="1" trial_seeds="9540117359344256542">
    <genome version="2">
      <lrf orientation="24" range="119" threshold="54" />
      <horizontal>
        <add>
          <sin>
            <sub>
              <time />
              <segment_id />
            </sub>
          </sin>
          <mul>
            <cos>
              <pi />
            </cos>
            <div>
              <lrf />
              <time />
            </div>
          </mul>
        </add>
      </horizontal>
      <vertical>
        <sin>
          <mul>
            <div>
              <const value="0.405216091943039" />
              <pi />
            </div>
            <cos>
              <lrf />
            </cos>
          </mul>
        </sin>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="3" fitness="81.06687890031597" generation="19" index="0" scene="corridor" terrain="rough" map_seed="4579992245056219166" trial_seeds="17244100782980995121">
    <genome version="2">
      <lrf orientation="89" range="115" threshold="56" />
      <horizontal>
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
      </horizontal>
      <vertical>
        <cos>
          <sub>
            <add>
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
                        <cos>
                          <const value="0.9026762387436846" />
                        </cos>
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
                          <cos>
                            <const value="0.9026762387436846" />
                          </cos>
                        </add>
                        <cos>
                          <cos>
                            <sub>
                              <cos>
                                <sub>
                                  <sin>
                                    <time />
                                  </sin>
                                  <cos>
                                    <add>
                                      <add>
                                        <time />
                                        <segment_id />
                                      </add>
                                      <time />
                                    </add>
                                  </cos>
                                </sub>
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
            </cos>
          </sub>
        </cos>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="4" fitness="80.52135603783448" generation="11" index="48" scene="corridor" terrain="rough" map_seed="6553967171944159930" trial_seeds="4102331272687915641">
    <genome version="2">
      <lrf orientation="89" range="32" threshold="56" />
      <horizontal>
        <div>
          <sin>
            <time />
          </sin>
          <cos>
            <const value="1.598750241797609" />
          </cos>
        </div>
      </horizontal>
      <vertical>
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
                      <div>
                        <sin>
                          <add>
                            <time />
                            <segment_id />
                          </add>
                        </sin>
                        <sin>
                          <time />
                        </sin>
                      </div>
                    </cos>
                  </cos>
                </sub>
              </cos>
            </cos>
          </sub>
        </cos>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="5" fitness="79.90709344766002" generation="19" index="29" scene="corridor" terrain="rough" map_seed="4579992245056219166" trial_seeds="17244100782980995121">
    <genome version="2">
      <lrf orientation="89" range="115" threshold="56" />
      <horizontal>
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
      </horizontal>
      <vertical>
        <cos>
          <sub>
            <add>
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
                        <cos>
                          <const value="0.9026762387436846" />
                        </cos>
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
              <cos>
                <const value="0.9026762387436846" />
              </cos>
            </add>
            <cos>
              <const value="0.9026762387436846" />
            </cos>
          </sub>
        </cos>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="6" fitness="78.99021388025385" generation="19" index="38" scene="corridor" terrain="rough" map_seed="4579992245056219166" trial_seeds="17244100782980995121">
    <genome version="2">
      <lrf orientation="89" range="32" threshold="56" />
      <horizontal>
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
      </horizontal>
      <vertical>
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
                          <sub>
                            <cos>
                              <const value="0.9026762387436846" />
                            </cos>
                            <cos>
                              <sin>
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
                                            <const value="0.9026762387436846" />
                                          </cos>
                                          <add>
                                            <add>
                                              <time />
                                              <segment_id />
                                            </add>
                                            <cos>
                                              <const value="0.9026762387436846" />
                                            </cos>
                                          </add>
                                        </sub>
                                      </cos>
                                    </cos>
                                  </sub>
                                </cos>
                              </sin>
                            </cos>
                          </sub>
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
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="7" fitness="76.97797442516054" generation="16" index="20" scene="corridor" terrain="rough" map_seed="8763801406982613985" trial_seeds="3759903563254130303">
    <genome version="2">
      <lrf orientation="89" range="10" threshold="56" />
      <horizontal>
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
      </horizontal>
      <vertical>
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
                      <add>
                        <time />
                        <time />
                      </add>
                      <cos>
                        <const value="0.9026762387436846" />
                      </cos>
                    </add>
                    <cos>
                      <const value="0.9026762387436846" />
                    </cos>
                  </add>
                  <cos>
                    <cos>
                      <cos>
                        <sub>
                          <add>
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
                                        <add>
                                          <time />
                                          <time />
                                        </add>
                                        <cos>
                                          <const value="0.9026762387436846" />
                                        </cos>
                                      </add>
                                      <cos>
                                        <const value="0.9026762387436846" />
                                      </cos>
                                    </add>
                                    <cos>
                                      <cos>
                                        <cos>
                                          <sub>
                                            <add>
                                              <sub>
                                                <pi />
                                                <cos>
                                                  <sin>
                                                    <pi />
                                                  </sin>
                                                </cos>
                                              </sub>
                                              <cos>
                                                <const value="0.9026762387436846" />
                                              </cos>
                                            </add>
                                            <cos>
                                              <cos>
                                                <div>
                                                  <cos>
                                                    <sin>
                                                      <pi />
                                                    </sin>
                                                  </cos>
                                                  <sin>
                                                    <time />
                                                  </sin>
                                                </div>
                                              </cos>
                                            </cos>
                                          </sub>
                                        </cos>
                                      </cos>
                                    </cos>
                                  </sub>
                                </cos>
                              </cos>
                            </sub>
                            <cos>
                              <const value="0.9026762387436846" />
                            </cos>
                          </add>
                          <cos>
                            <cos>
                              <div>
                                <cos>
                                  <sin>
                                    <pi />
                                  </sin>
                                </cos>
                                <sin>
                                  <time />
                                </sin>
                              </div>
                            </cos>
                          </cos>
                        </sub>
                      </cos>
                    </cos>
                  </cos>
                </sub>
              </cos>
            </cos>
          </sub>
        </cos>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="8" fitness="76.27274656467176" generation="9" index="1" scene="corridor" terrain="rough" map_seed="154298365690957695" trial_seeds="10970625768044076456">
    <genome version="2">
      <lrf orientation="89" range="32" threshold="56" />
      <horizontal>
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
      </horizontal>
      <vertical>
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
                      <div>
                        <sin>
                          <add>
                            <time />
                            <segment_id />
                          </add>
                        </sin>
                        <sin>
                          <time />
                        </sin>
                      </div>
                    </cos>
                  </cos>
                </sub>
              </cos>
            </cos>
          </sub>
        </cos>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="9" fitness="76.27274656467176" generation="9" index="9" scene="corridor" terrain="rough" map_seed="154298365690957695" trial_seeds="10970625768044076456">
    <genome version="2">
      <lrf orientation="89" range="10" threshold="151" />
      <horizontal>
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
      </horizontal>
      <vertical>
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
                      <div>
                        <sin>
                          <add>
                            <time />
                            <segment_id />
                          </add>
                        </sin>
                        <sin>
                          <time />
                        </sin>
                      </div>
                    </cos>
                  </cos>
                </sub>
              </cos>
            </cos>
          </sub>
        </cos>
      </vertical>
    </genome>
  </entry>
</hall_of_fame>
