<?xml version="1.0" encoding="UTF-8"?>
<hall_of_fame version="1" size="10" aggregate="mean">
  <entry stage="2" rank="0" fitness="93.72676403230791" generation="28" index="136" scene="corridor" terrain="rough" map_seed="3298962329144447384" trial_seeds="8122968856225077313">
    <genome version="2">
      <lrf orientation="210" range="24" threshold="234" />
      <horizontal>
        <add>
          <sin>
            <add>
              <add>
                <mul>
                  <add>
                    <cos>
                      <pi />
                    </cos>
                    <div>
                      <mul>
                        <const value="0.44872444603711115" />
                        <const value="1.1974470383181384" />
                      </mul>
                      <sub>
                        <sub>
                          <pi />
                          <const value="0.8016678614465318" />
                        </sub>
                        <add>
                          <mul>
                            <time />
                            <pi />
                          </mul>
                          <sub>
                            <const value="0.2492721112752907" />
                            <pi />
                          </sub>
                        </add>
                      </sub>
                    </div>
                  </add>
                  <sin>
                    <add>
                      <pi />
                      <pi />
                    </add>
                  </sin>
                </mul>
                <sin>
                  <mul>
                    <time />
                    <pi />
                  </mul>
                </sin>
              </add>
              <add>
                <time />
                <segment_id />
              </add>
            </add>
          </sin>
          <mul>
            <lrf />
            <div>
              <const value="0.28755016608433426" />
              <cos>
                <div>
                  <sub>
                    <sub>
                      <pi />
                      <time />
                    </sub>
                    <sub>
                      <lrf />
                      <lrf />
                    </sub>
                  </sub>
                  <div>
                    <mul>
                      <add>
                        <cos>
                          <pi />
                        </cos>
                        <div>
                          <mul>
                            <const value="0.44872444603711115" />
                            <const value="1.1974470383181384" />
                          </mul>
                          <sub>
                            <sub>
                              <pi />
                              <const value="0.8016678614465318" />
                            </sub>
                            <cos>
                              <const value="1.918721153384039" />
                            </cos>
                          </sub>
                        </div>
                      </add>
                      <sin>
                        <sin>
                          <segment_id />
                        </sin>
                      </sin>
                    </mul>
                    <const value="0.2741206436232513" />
                  </div>
                </div>
              </cos>
            </div>
          </mul>
        </add>
      </horizontal>
      <vertical>
        <sub>
          <sub>
            <sub>
              <adf />
              <mul>
                <lrf />
                <cos>
                  <cos>
                    <const value="0.6597295339893596" />
                  </cos>
                </cos>
              </mul>
            </sub>
            <div>
              <sub>
                <pi />
                <const value="1.3406584567007367" />
              </sub>
              <sin>
                <adf />
              </sin>
            </div>
          </sub>
          <sin>
            <adf />
          </sin>
        </sub>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="1" fitness="93.42345107385478" generation="39" index="9" scene="corridor" terrain="rough" map_seed="3369923632847056061" trial_seeds="13450133177241925603">
    <genome version="2">
      <lrf orientation="210" range="21" threshold="220" />
      <horizontal>
        <add>
          <sin>
            <add>
              <add>
                <mul>
                  <add>
                    <cos>
                      <pi />
                    </cos>
                    <div>
                      <mul>
                        <const value="0.44872444603711115" />
                        <const value="1.1974470383181384" />
                      </mul>
                      <sub>
                        <lrf />
                        <lrf />
                      </sub>
                    </div>
                  </add>
                  <cos>
                    <const value="1.918721153384039" />
                  </cos>
                </mul>
                <sin>
                  <add>
                    <mul>
                      <time />
                      <pi />
                    </mul>
                    <sub>
                      <const value="0.2492721112752907" />
                      <pi />
                    </sub>
                  </add>
                </sin>
              </add>
              <add>
                <time />
                <segment_id />
              </add>
            </add>
          </sin>
          <mul>
            <lrf />
            <div>
              <const value="0.28755016608433426" />
              <cos>
                <div>
                  <sub>
                    <add>
                      <mul>
                        <time />
                        <pi />
                      </mul>
                      <add>
                        <pi />
                        <pi />
                      </add>
                    </add>
                    <sub>
                      <lrf />
                      <lrf />
                    </sub>
                  </sub>
                  <div>
                    <sub>
                      <sub>
                        <const value="0.9055898217543668" />
                        <sin>
                          <time />
                        </sin>
                      </sub>
                      <sin>
                        <segment_id />
                      </sin>
                    </sub>
                    <const value="0.2741206436232513" />
                  </div>
                </div>
              </cos>
            </div>
          </mul>
        </add>
      </horizontal>
      <vertical>
        <sub>
          <sub>
            <sub>
              <adf />
              <mul>
                <lrf />
                <cos>
                  <div>
                    <div>
                      <segment_id />
                      <adf />
                    </div>
                    <div>
                      <sub>
                        <pi />
                        <const value="1.3406584567007367" />
                      </sub>
                      <sin>
                        <adf />
                      </sin>
                    </div>
                  </div>
                </cos>
              </mul>
            </sub>
            <div>
              <sub>
                <pi />
                <const value="1.3406584567007367" />
              </sub>
              <mul>
                <div>
                  <const value="0.6358313379029901" />
                  <adf />
                </div>
                <cos>
                  <cos>
                    <const value="0.6597295339893596" />
                  </cos>
                </cos>
              </mul>
            </div>
          </sub>
          <mul>
            <mul>
              <div>
                <segment_id />
                <pi />
              </div>
              <div>
                <lrf />
                <div>
                  <sub>
                    <const value="0.5578169340330938" />
                    <adf />
                  </sub>
                  <adf />
                </div>
              </div>
            </mul>
            <div>
              <lrf />
              <div>
                <sub>
                  <const value="0.5578169340330938" />
                  <adf />
                </sub>
                <adf />
              </div>
            </div>
          </mul>
        </sub>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="2" fitness="91.13774516930228" generation="39" index="11" scene="corridor" terrain="rough" map_seed="3369923632847056061" trial_seeds="13450133177241925603">
    <genome version="2">
      <lrf orientation="102" range="21" threshold="234" />
      <horizontal>
        <sub>
          <sin>
            <add>
              <mul>
                <time />
                <mul>
                  <const value="0.44872444603711115" />
                  <const value="1.1974470383181384" />
                </mul>
              </mul>
              <add>
                <time />
                <segment_id />
              </add>
            </add>
          </sin>
          <mul>
            <lrf />
            <mul>
              <lrf />
              <add>
                <mul>
                  <add>
                    <cos>
                      <pi />
                    </cos>
                    <div>
                      <cos>
                        <cos>
                          <lrf />
                        </cos>
                      </cos>
                      <sub>
                        <sub>
                          <pi />
                          <const value="0.8016678614465318" />
                        </sub>
                        <cos>
                          <const value="1.918721153384039" />
                        </cos>
                      </sub>
                    </div>
                  </add>
                  <sub>
                    <const value="0.9055898217543668" />
                    <sub>
                      <const value="0.9055898217543668" />
                      <const value="0.21124912169853505" />
                    </sub>
                  </sub>
                </mul>
                <sin>
                  <add>
                    <add>
                      <mul>
                        <add>
                          <cos>
                            <pi />
                          </cos>
                          <add>
                            <mul>
                              <time />
                              <pi />
                            </mul>
                            <sub>
                              <const value="0.2492721112752907" />
                              <pi />
                            </sub>
                          </add>
                        </add>
                        <sin>
                          <sub>
                            <div>
                              <pi />
                              <time />
                            </div>
                            <const value="0.8016678614465318" />
                          </sub>
                        </sin>
                      </mul>
                      <sin>
                        <add>
                          <mul>
                            <time />
                            <pi />
                          </mul>
                          <sub>
                            <const value="0.2492721112752907" />
                            <pi />
                          </sub>
                        </add>
                      </sin>
                    </add>
                    <add>
                      <time />
                      <segment_id />
                    </add>
                  </add>
                </sin>
              </add>
            </mul>
          </mul>
        </sub>
      </horizontal>
      <vertical>
        <add>
          <sub>
            <sin>
              <adf />
            </sin>
            <div>
              <cos>
                <time />
              </cos>
              <pi />
            </div>
          </sub>
          <div>
            <div>
              <lrf />
              <time />
            </div>
            <div>
              <div>
                <const value="0.6394970001798732" />
                <div>
                  <lrf />
                  <add>
                    <mul>
                      <adf />
                      <div>
                        <segment_id />
                        <pi />
                      </div>
                    </mul>
                    <adf />
                  </add>
                </div>
              </div>
              <sub>
                <add>
                  <sub>
                    <sin>
                      <adf />
                    </sin>
                    <div>
                      <div>
                        <sub>
                          <pi />
                          <const value="1.3406584567007367" />
                        </sub>
                        <sin>
                          <adf />
                        </sin>
                      </div>
                      <pi />
                    </div>
                  </sub>
                  <add>
                    <cos>
                      <segment_id />
                    </cos>
                    <sub>
                      <add>
                        <sub>
                          <sub>
                            <adf />
                            <mul>
                              <lrf />
                              <cos>
                                <cos>
                                  <const value="0.6597295339893596" />
                                </cos>
                              </cos>
                            </mul>
                          </sub>
                          <div>
                            <sub>
                              <pi />
                              <const value="1.3406584567007367" />
                            </sub>
                            <sin>
                              <adf />
                            </sin>
                          </div>
                        </sub>
                        <const value="0.7556598198701641" />
                      </add>
                      <add>
                        <pi />
                        <lrf />
                      </add>
                    </sub>
                  </add>
                </add>
                <add>
                  <sub>
                    <pi />
                    <const value="1.3406584567007367" />
                  </sub>
                  <const value="0.8189106669616344" />
                </add>
              </sub>
            </div>
          </div>
        </add>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="3" fitness="90.19095019991504" generation="38" index="164" scene="corridor" terrain="rough" map_seed="7359121724328063614" trial_seeds="10989313990962470550">
    <genome version="2">
      <lrf orientation="210" range="21" threshold="197" />
      <horizontal>
        <add>
          <sin>
            <add>
              <add>
                <mul>
                  <add>
                    <cos>
                      <pi />
                    </cos>
                    <div>
                      <mul>
                        <const value="0.44872444603711115" />
                        <const value="1.1974470383181384" />
                      </mul>
                      <sub>
                        <lrf />
                        <lrf />
                      </sub>
                    </div>
                  </add>
                  <add>
                    <mul>
                      <add>
                        <cos>
                          <pi />
                        </cos>
                        <div>
                          <mul>
                            <const value="0.44872444603711115" />
                            <const value="1.1974470383181384" />
                          </mul>
                          <sub>
                            <sub>
                              <pi />
                              <const value="0.8016678614465318" />
                            </sub>
                            <cos>
                              <const value="1.918721153384039" />
                            </cos>
                          </sub>
                        </div>
                      </add>
                      <sin>
                        <add>
                          <pi />
                          <pi />
                        </add>
                      </sin>
                    </mul>
                    <sin>
                      <mul>
                        <const value="0.44872444603711115" />
                        <const value="1.1974470383181384" />
                      </mul>
                    </sin>
                  </add>
                </mul>
                <sin>
                  <add>
                    <mul>
                      <time />
                      <pi />
                    </mul>
                    <sub>
                      <const value="0.2492721112752907" />
                      <pi />
                    </sub>
                  </add>
                </sin>
              </add>
              <add>
                <time />
                <segment_id />
              </add>
            </add>
          </sin>
          <mul>
            <lrf />
            <div>
              <const value="0.28755016608433426" />
              <cos>
                <div>
                  <sub>
                    <add>
                      <mul>
                        <time />
                        <pi />
                      </mul>
                      <add>
                        <pi />
                        <pi />
                      </add>
                    </add>
                    <sub>
                      <lrf />
                      <lrf />
                    </sub>
                  </sub>
                  <div>
                    <sub>
                      <sub>
                        <const value="0.9055898217543668" />
                        <sin>
                          <time />
                        </sin>
                      </sub>
                      <sin>
                        <segment_id />
                      </sin>
                    </sub>
                    <const value="0.2741206436232513" />
                  </div>
                </div>
              </cos>
            </div>
          </mul>
        </add>
      </horizontal>
      <vertical>
        <sub>
          <sub>
            <sub>
              <adf />
              <mul>
                <lrf />
                <cos>
                  <div>
                    <sub>
                      <pi />
                      <const value="1.3406584567007367" />
                    </sub>
                    <div>
                      <sub>
                        <pi />
                        <const value="1.3406584567007367" />
                      </sub>
                      <sin>
                        <adf />
                      </sin>
                    </div>
                  </div>
                </cos>
              </mul>
            </sub>
            <div>
              <sub>
                <pi />
                <const value="1.3406584567007367" />
              </sub>
              <mul>
                <div>
                  <const value="0.6358313379029901" />
                  <adf />
                </div>
                <cos>
                  <cos>
                    <const value="0.6597295339893596" />
                  </cos>
                </cos>
              </mul>
            </div>
          </sub>
          <mul>
            <div>
              <segment_id />
              <pi />
            </div>
            <div>
              <lrf />
              <div>
                <sub>
                  <const value="0.5578169340330938" />
                  <adf />
                </sub>
                <adf />
              </div>
            </div>
          </mul>
        </sub>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="4" fitness="88.64977289509467" generation="39" index="90" scene="corridor" terrain="rough" map_seed="3369923632847056061" trial_seeds="13450133177241925603">
    <genome version="2">
      <lrf orientation="102" range="21" threshold="234" />
      <horizontal>
        <sub>
          <sin>
            <add>
              <mul>
                <time />
                <mul>
                  <const value="0.44872444603711115" />
                  <const value="1.1974470383181384" />
                </mul>
              </mul>
              <add>
                <time />
                <segment_id />
              </add>
            </add>
          </sin>
          <mul>
            <lrf />
            <mul>
              <lrf />
              <add>
                <mul>
                  <add>
                    <cos>
                      <pi />
                    </cos>
                    <div>
                      <cos>
                        <cos>
                          <lrf />
                        </cos>
                      </cos>
                      <sub>
                        <sub>
                          <pi />
                          <const value="0.8016678614465318" />
                        </sub>
                        <cos>
                          <const value="1.918721153384039" />
                        </cos>
                      </sub>
                    </div>
                  </add>
                  <sub>
                    <const value="0.9055898217543668" />
                    <sub>
                      <const value="0.9055898217543668" />
                      <const value="0.21124912169853505" />
                    </sub>
                  </sub>
                </mul>
                <sin>
                  <add>
                    <add>
                      <mul>
                        <add>
                          <cos>
                            <pi />
                          </cos>
                          <add>
                            <mul>
                              <time />
                              <pi />
                            </mul>
                            <sub>
                              <const value="0.2492721112752907" />
                              <pi />
                            </sub>
                          </add>
                        </add>
                        <sin>
                          <sub>
                            <div>
                              <pi />
                              <time />
                            </div>
                            <const value="0.8016678614465318" />
                          </sub>
                        </sin>
                      </mul>
                      <sin>
                        <add>
                          <mul>
                            <time />
                            <pi />
                          </mul>
                          <sub>
                            <const value="0.2492721112752907" />
                            <pi />
                          </sub>
                        </add>
                      </sin>
                    </add>
                    <add>
                      <time />
                      <segment_id />
                    </add>
                  </add>
                </sin>
              </add>
            </mul>
          </mul>
        </sub>
      </horizontal>
      <vertical>
        <add>
          <sub>
            <sin>
              <adf />
            </sin>
            <div>
              <cos>
                <time />
              </cos>
              <pi />
            </div>
          </sub>
          <div>
            <div>
              <lrf />
              <time />
            </div>
            <div>
              <div>
                <const value="0.6394970001798732" />
                <div>
                  <lrf />
                  <add>
                    <mul>
                      <adf />
                      <div>
                        <segment_id />
                        <pi />
                      </div>
                    </mul>
                    <adf />
                  </add>
                </div>
              </div>
              <sub>
                <add>
                  <sub>
                    <sin>
                      <adf />
                    </sin>
                    <div>
                      <div>
                        <sub>
                          <pi />
                          <const value="1.3406584567007367" />
                        </sub>
                        <sin>
                          <adf />
                        </sin>
                      </div>
                      <pi />
                    </div>
                  </sub>
                  <add>
                    <cos>
                      <segment_id />
                    </cos>
                    <sub>
                      <add>
                        <sub>
                          <sub>
                            <adf />
                            <mul>
                              <lrf />
                              <cos>
                                <cos>
                                  <const value="0.6597295339893596" />
                                </cos>
                              </cos>
                            </mul>
                          </sub>
                          <sub>
                            <pi />
                            <const value="1.3406584567007367" />
                          </sub>
                        </sub>
                        <const value="0.7556598198701641" />
                      </add>
                      <add>
                        <pi />
                        <lrf />
                      </add>
                    </sub>
                  </add>
                </add>
                <add>
                  <sub>
                    <pi />
                    <const value="1.3406584567007367" />
                  </sub>
                  <const value="0.8189106669616344" />
                </add>
              </sub>
            </div>
          </div>
        </add>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="5" fitness="81.19317222364097" generation="33" index="153" scene="corridor" terrain="rough" map_seed="5062164584541000418" trial_seeds="13033416027292656487">
    <genome version="2">
      <lrf orientation="102" range="24" threshold="234" />
      <horizontal>
        <sub>
          <sin>
            <add>
              <mul>
                <time />
                <mul>
                  <const value="0.44872444603711115" />
                  <const value="1.1974470383181384" />
                </mul>
              </mul>
              <add>
                <time />
                <segment_id />
              </add>
            </add>
          </sin>
          <mul>
            <lrf />
            <mul>
              <sin>
                <div>
                  <sub>
                    <add>
                      <mul>
                        <add>
                          <cos>
                            <pi />
                          </cos>
                          <div>
                            <mul>
                              <const value="0.44872444603711115" />
                              <const value="1.1974470383181384" />
                            </mul>
                            <sub>
                              <sub>
                                <pi />
                                <const value="0.8016678614465318" />
                              </sub>
                              <cos>
                                <const value="1.918721153384039" />
                              </cos>
                            </sub>
                          </div>
                        </add>
                        <sin>
                          <add>
                            <pi />
                            <pi />
                          </add>
                        </sin>
                      </mul>
                      <sin>
                        <mul>
                          <const value="0.44872444603711115" />
                          <const value="1.1974470383181384" />
                        </mul>
                      </sin>
                    </add>
                    <sin>
                      <segment_id />
                    </sin>
                  </sub>
                  <const value="0.2741206436232513" />
                </div>
              </sin>
              <add>
                <mul>
                  <add>
                    <cos>
                      <pi />
                    </cos>
                    <div>
                      <cos>
                        <cos>
                          <lrf />
                        </cos>
                      </cos>
                      <sub>
                        <sub>
                          <pi />
                          <const value="0.8016678614465318" />
                        </sub>
                        <cos>
                          <const value="1.918721153384039" />
                        </cos>
                      </sub>
                    </div>
                  </add>
                  <sin>
                    <add>
                      <pi />
                      <pi />
                    </add>
                  </sin>
                </mul>
                <sin>
                  <add>
                    <add>
                      <mul>
                        <add>
                          <cos>
                            <pi />
                          </cos>
                          <add>
                            <mul>
                              <time />
                              <pi />
                            </mul>
                            <sub>
                              <const value="0.2492721112752907" />
                              <pi />
                            </sub>
                          </add>
                        </add>
                        <sin>
                          <sub>
                            <div>
                              <pi />
                              <time />
                            </div>
                            <const value="0.8016678614465318" />
                          </sub>
                        </sin>
                      </mul>
                      <sin>
                        <add>
                          <mul>
                            <time />
                            <pi />
                          </mul>
                          <sub>
                            <const value="0.2492721112752907" />
                            <pi />
                          </sub>
                        </add>
                      </sin>
                    </add>
                    <add>
                      <time />
                      <segment_id />
                    </add>
                  </add>
                </sin>
              </add>
            </mul>
          </mul>
        </sub>
      </horizontal>
      <vertical>
        <add>
          <sub>
            <sin>
              <adf />
            </sin>
            <div>
              <cos>
                <time />
              </cos>
              <pi />
            </div>
          </sub>
          <div>
            <div>
              <segment_id />
              <adf />
            </div>
            <div>
              <div>
                <const value="0.6394970001798732" />
                <div>
                  <lrf />
                  <add>
                    <mul>
                      <adf />
                      <div>
                        <segment_id />
                        <pi />
                      </div>
                    </mul>
                    <adf />
                  </add>
                </div>
              </div>
              <sub>
                <cos>
                  <lrf />
                </cos>
                <add>
                  <sub>
                    <pi />
                    <const value="1.3406584567007367" />
                  </sub>
                  <const value="0.8189106669616344" />
                </add>
              </sub>
            </div>
          </div>
        </add>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="6" fitness="80.75771592181295" generation="26" index="66" scene="corridor" terrain="rough" map_seed="6018311569255140965" trial_seeds="11272294664953832807">
    <genome version="2">
      <lrf orientation="210" range="205" threshold="234" />
      <horizontal>
        <add>
          <sin>
            <add>
              <add>
                <mul>
                  <add>
                    <cos>
                      <pi />
                    </cos>
                    <div>
                      <mul>
                        <const value="0.44872444603711115" />
                        <const value="1.1974470383181384" />
                      </mul>
                      <sub>
                        <sub>
                          <div>
                            <pi />
                            <time />
                          </div>
                          <const value="0.8016678614465318" />
                        </sub>
                        <cos>
                          <const value="1.918721153384039" />
                        </cos>
                      </sub>
                    </div>
                  </add>
                  <cos>
                    <const value="1.918721153384039" />
                  </cos>
                </mul>
                <sin>
                  <add>
                    <mul>
                      <time />
                      <pi />
                    </mul>
                    <sub>
                      <const value="0.2492721112752907" />
                      <pi />
                    </sub>
                  </add>
                </sin>
              </add>
              <add>
                <time />
                <segment_id />
              </add>
            </add>
          </sin>
          <mul>
            <lrf />
            <div>
              <const value="0.28755016608433426" />
              <cos>
                <div>
                  <sub>
                    <sub>
                      <pi />
                      <time />
                    </sub>
                    <sub>
                      <lrf />
                      <lrf />
                    </sub>
                  </sub>
                  <sin>
                    <add>
                      <pi />
                      <pi />
                    </add>
                  </sin>
                </div>
              </cos>
            </div>
          </mul>
        </add>
      </horizontal>
      <vertical>
        <sub>
          <sub>
            <sub>
              <adf />
              <mul>
                <lrf />
                <cos>
                  <cos>
                    <const value="0.6597295339893596" />
                  </cos>
                </cos>
              </mul>
            </sub>
            <div>
              <sub>
                <pi />
                <const value="1.3406584567007367" />
              </sub>
              <sin>
                <adf />
              </sin>
            </div>
          </sub>
          <mul>
            <div>
              <segment_id />
              <pi />
            </div>
            <div>
              <lrf />
              <div>
                <const value="0.7556598198701641" />
                <adf />
              </div>
            </div>
          </mul>
        </sub>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="7" fitness="80.35588518505821" generation="21" index="120" scene="corridor" terrain="rough" map_seed="7165693181704592787" trial_seeds="11022681061536382419">
    <genome version="2">
      <lrf orientation="210" range="186" threshold="220" />
      <horizontal>
        <add>
          <sin>
            <add>
              <add>
                <mul>
                  <add>
                    <cos>
                      <pi />
                    </cos>
                    <add>
                      <mul>
                        <lrf />
                        <pi />
                      </mul>
                      <sub>
                        <const value="0.2492721112752907" />
                        <pi />
                      </sub>
                    </add>
                  </add>
                  <sin>
                    <add>
                      <pi />
                      <pi />
                    </add>
                  </sin>
                </mul>
                <sin>
                  <add>
                    <mul>
                      <time />
                      <pi />
                    </mul>
                    <sub>
                      <const value="0.2492721112752907" />
                      <pi />
                    </sub>
                  </add>
                </sin>
              </add>
              <add>
                <time />
                <segment_id />
              </add>
            </add>
          </sin>
          <mul>
            <lrf />
            <div>
              <const value="0.28755016608433426" />
              <cos>
                <div>
                  <sub>
                    <sub>
                      <pi />
                      <time />
                    </sub>
                    <sub>
                      <lrf />
                      <lrf />
                    </sub>
                  </sub>
                  <div>
                    <sub>
                      <sub>
                        <const value="0.9055898217543668" />
                        <sin>
                          <sub>
                            <time />
                            <pi />
                          </sub>
                        </sin>
                      </sub>
                      <sin>
                        <segment_id />
                      </sin>
                    </sub>
                    <const value="0.2741206436232513" />
                  </div>
                </div>
              </cos>
            </div>
          </mul>
        </add>
      </horizontal>
      <vertical>
        <sub>
          <sub>
            <sub>
              <adf />
              <mul>
                <lrf />
                <cos>
                  <div>
                    <lrf />
                    <lrf />
                  </div>
                </cos>
              </mul>
            </sub>
            <div>
              <sub>
                <pi />
                <const value="1.3406584567007367" />
              </sub>
              <sin>
                <adf />
              </sin>
            </div>
          </sub>
          <mul>
            <lrf />
            <div>
              <lrf />
              <add>
                <cos>
                  <segment_id />
                </cos>
                <sub>
                  <const value="1.665053365831279" />
                  <mul>
                    <lrf />
                    <div>
                      <segment_id />
                      <add>
                        <time />
                        <time />
                      </add>
                    </div>
                  </mul>
                </sub>
              </add>
            </div>
          </mul>
        </sub>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="8" fitness="80.30050023015365" generation="37" index="50" scene="corridor" terrain="rough" map_seed="5902442983762330436" trial_seeds="4324486479212797089">
    <genome version="2">
      <lrf orientation="210" range="71" threshold="197" />
      <horizontal>
        <add>
          <sin>
            <add>
              <add>
                <mul>
                  <add>
                    <cos>
                      <pi />
                    </cos>
                    <div>
                      <mul>
                        <const value="0.44872444603711115" />
                        <const value="1.1974470383181384" />
                      </mul>
                      <sub>
                        <sub>
                          <pi />
                          <const value="0.8016678614465318" />
                        </sub>
                        <cos>
                          <const value="1.918721153384039" />
                        </cos>
                      </sub>
                    </div>
                  </add>
                  <sin>
                    <add>
                      <sin>
                        <add>
                          <mul>
                            <time />
                            <pi />
                          </mul>
                          <add>
                            <sub>
                              <lrf />
                              <lrf />
                            </sub>
                            <segment_id />
                          </add>
                        </add>
                      </sin>
                      <mul>
                        <lrf />
                        <cos>
                          <sub>
                            <sub>
                              <sub>
                                <div>
                                  <pi />
                                  <time />
                                </div>
                                <const value="0.8016678614465318" />
                              </sub>
                              <cos>
                                <const value="1.918721153384039" />
                              </cos>
                            </sub>
                            <div>
                              <sub>
                                <sub>
                                  <const value="0.9055898217543668" />
                                  <sin>
                                    <sub>
                                      <time />
                                      <pi />
                                    </sub>
                                  </sin>
                                </sub>
                                <cos>
                                  <pi />
                                </cos>
                              </sub>
                              <const value="0.2741206436232513" />
                            </div>
                          </sub>
                        </cos>
                      </mul>
                    </add>
                  </sin>
                </mul>
                <sin>
                  <mul>
                    <const value="0.44872444603711115" />
                    <const value="1.1974470383181384" />
                  </mul>
                </sin>
              </add>
              <add>
                <time />
                <segment_id />
              </add>
            </add>
          </sin>
          <mul>
            <lrf />
            <div>
              <const value="0.28755016608433426" />
              <cos>
                <div>
                  <sub>
                    <sub>
                      <pi />
                      <time />
                    </sub>
                    <sub>
                      <lrf />
                      <lrf />
                    </sub>
                  </sub>
                  <div>
                    <sub>
                      <sub>
                        <const value="0.9055898217543668" />
                        <sin>
                          <sub>
                            <time />
                            <pi />
                          </sub>
                        </sin>
                      </sub>
                      <add>
                        <pi />
                        <pi />
                      </add>
                    </sub>
                    <const value="0.2741206436232513" />
                  </div>
                </div>
              </cos>
            </div>
          </mul>
        </add>
      </horizontal>
      <vertical>
        <sub>
          <sub>
            <adf />
            <mul>
              <div>
                <const value="0.6358313379029901" />
                <adf />
              </div>
              <cos>
                <sub>
                  <pi />
                  <const value="1.3406584567007367" />
                </sub>
              </cos>
            </mul>
          </sub>
          <div>
            <mul>
              <time />
              <const value="0.7055774362721701" />
            </mul>
            <sin>
              <adf />
            </sin>
          </div>
        </sub>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="9" fitness="80.06567198293756" generation="26" index="79" scene="corridor" terrain="rough" map_seed="6018311569255140965" trial_seeds="11272294664953832807">
    <genome version="2">
      <lrf orientation="210" range="186" threshold="223" />
      <horizontal>
        <add>
          <sin>
            <add>
              <add>
                <mul>
                  <add>
                    <cos>
                      <pi />
                    </cos>
                    <add>
                      <mul>
                        <lrf />
                        <pi />
                      </mul>
                      <sub>
                        <const value="0.2492721112752907" />
                        <pi />
                      </sub>
                    </add>
                  </add>
                  <sin>
                    <add>
                      <pi />
                      <pi />
                    </add>
                  </sin>
                </mul>
                <sin>
                  <add>
                    <mul>
                      <time />
                      <pi />
                    </mul>
                    <sub>
                      <const value="0.2492721112752907" />
                      <pi />
                    </sub>
                  </add>
                </sin>
              </add>
              <add>
                <time />
                <segment_id />
              </add>
            </add>
          </sin>
          <mul>
            <lrf />
            <div>
              <const value="0.28755016608433426" />
              <cos>
                <div>
                  <sub>
                    <sub>
                      <pi />
                      <mul>
                        <lrf />
                        <div>
                          <const value="0.28755016608433426" />
                          <cos>
                            <div>
                              <sub>
                                <sub>
                                  <pi />
                                  <time />
                                </sub>
                                <sub>
                                  <lrf />
                                  <lrf />
                                </sub>
                              </sub>
                              <div>
                                <sub>
                                  <sub>
                                    <const value="0.9055898217543668" />
                                    <sin>
                                      <sub>
                                        <time />
                                        <pi />
                                      </sub>
                                    </sin>
                                  </sub>
                                  <add>
                                    <div>
                                      <sin>
                                        <sin>
                                          <lrf />
                                        </sin>
                                      </sin>
                                      <sub>
                                        <const value="1.828508743621525" />
                                        <time />
                                      </sub>
                                    </div>
                                    <time />
                                  </add>
                                </sub>
                                <const value="0.2741206436232513" />
                              </div>
                            </div>
                          </cos>
                        </div>
                      </mul>
                    </sub>
                    <sub>
                      <lrf />
                      <lrf />
                    </sub>
                  </sub>
                  <div>
                    <sub>
                      <sub>
                        <const value="0.9055898217543668" />
                        <sin>
                          <sub>
                            <time />
                            <pi />
                          </sub>
                        </sin>
                      </sub>
                      <sin>
                        <segment_id />
                      </sin>
                    </sub>
                    <pi />
                  </div>
                </div>
              </cos>
            </div>
          </mul>
        </add>
      </horizontal>
      <vertical>
        <sub>
          <sub>
            <sub>
              <adf />
              <mul>
                <lrf />
                <cos>
                  <sub>
                    <adf />
                    <mul>
                      <lrf />
                      <cos>
                        <add>
                          <sub>
                            <pi />
                            <const value="1.3406584567007367" />
                          </sub>
                          <const value="0.8189106669616344" />
                        </add>
                      </cos>
                    </mul>
                  </sub>
                </cos>
              </mul>
            </sub>
            <div>
              <sub>
                <pi />
                <const value="1.3406584567007367" />
              </sub>
              <sin>
                <adf />
              </sin>
            </div>
          </sub>
          <mul>
            <lrf />
            <div>
              <lrf />
              <add>
                <cos>
                  <segment_id />
                </cos>
                <sub>
                  <const value="1.665053365831279" />
                  <mul>
                    <lrf />
                    <div>
                      <segment_id />
                      <add>
                        <time />
                        <time />
                      </add>
                    </div>
                  </mul>
                </sub>
              </add>
            </div>
          </mul>
        </sub>
      </vertical>
    </genome>
  </entry>
</hall_of_fame>
