<?xml version="1.0" encoding="UTF-8"?>
<hall_of_fame version="1" size="10" aggregate="mean">
  <entry stage="2" rank="0" fitness="98.59642930960773" generation="14" index="48" scene="corridor" terrain="rough" map_seed="1107008371786669083" trial_seeds="3511766511437191621">
    <genome version="2">
      <lrf orientation="89" range="234" threshold="56" />
      <horizontal>
        <div>
          <sin>
            <time />
          </sin>
          <sub>
            <sub>
              <sin>
                <const value="0.44772634058098437" />
              </sin>
              <div>
                <sin>
                  <segment_id />
                </sin>
                <sub>
                  <cos>
                    <const value="1.598750241797609" />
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
            </sub>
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
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="1" fitness="94.29413711311226" generation="18" index="4" scene="corridor" terrain="rough" map_seed="129206427772301361" trial_seeds="12153695368168844477">
    <genome version="2">
      <lrf orientation="89" range="10" threshold="137" />
      <horizontal>
        <div>
          <sin>
            <time />
          </sin>
          <sub>
            <cos>
              <const value="1.598750241797609" />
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
                                                <cos>
                                                  <sin>
                                                    <pi />
                                                  </sin>
                                                </cos>
                                              </mul>
                                            </mul>
                                            <mul>
                                              <time />
                                              <sin>
                                                <sin>
                                                  <segment_id />
                                                </sin>
                                              </sin>
                                            </mul>
                                          </mul>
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
                                        </sub>
                                      </sin>
                                    </cos>
                                  </sub>
                                </cos>
                                <mul>
                                  <segment_id />
                                  <const value="1.7431371285049166" />
                                </mul>
                              </mul>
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
                                  <mul>
                                    <time />
                                    <sin>
                                      <add>
                                        <add>
                                          <add>
                                            <time />
                                            <time />
                                          </add>
                                          <time />
                                        </add>
                                        <lrf />
                                      </add>
                                    </sin>
                                  </mul>
                                </cos>
                              </sub>
                            </sub>
                          </sin>
                        </cos>
                      </sub>
                    </cos>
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
                    <pi />
                  </sub>
                </sub>
              </sin>
            </cos>
          </sub>
        </cos>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="2" fitness="94.29413711311226" generation="18" index="9" scene="corridor" terrain="rough" map_seed="129206427772301361" trial_seeds="12153695368168844477">
    <genome version="2">
      <lrf orientation="89" range="10" threshold="56" />
      <horizontal>
        <div>
          <sin>
            <time />
          </sin>
          <sub>
            <cos>
              <const value="1.598750241797609" />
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
                          <pi />
                        </cos>
                      </sub>
                    </cos>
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
                    <pi />
                  </sub>
                </sub>
              </sin>
            </cos>
          </sub>
        </cos>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="3" fitness="87.46951019156978" generation="5" index="35" scene="corridor" terrain="rough" map_seed="8292766687862913505" trial_seeds="9707691649935964250">
    <genome version="2">
      <lrf orientation="89" range="10" threshold="56" />
      <horizontal>
        <div>
          <sin>
            <time />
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
                  <cos>
                    <const value="1.598750241797609" />
                  </cos>
                </div>
              </sub>
            </div>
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
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="4" fitness="85.85161745324324" generation="8" index="2" scene="corridor" terrain="rough" map_seed="8762563035289002894" trial_seeds="5407665079192562633">
    <genome version="2">
      <lrf orientation="89" range="165" threshold="56" />
      <horizontal>
        <div>
          <sin>
            <time />
          </sin>
          <sub>
            <div>
              <sin>
                <time />
              </sin>
              <sub>
                <sin>
                  <sin>
                    <time />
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
                </sub>
              </sin>
            </cos>
          </sub>
        </cos>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="5" fitness="85.84724370189414" generation="7" index="1" scene="corridor" terrain="rough" map_seed="4056809036971664017" trial_seeds="3659084079673187975">
    <genome version="2">
      <lrf orientation="89" range="165" threshold="56" />
      <horizontal>
        <div>
          <sin>
            <time />
          </sin>
          <sub>
            <div>
              <sin>
                <time />
              </sin>
              <sub>
                <sin>
                  <sin>
                    <time />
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
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="6" fitness="82.61852942929153" generation="12" index="12" scene="corridor" terrain="rough" map_seed="999056269265908277" trial_seeds="13438040748648546355">
    <genome version="2">
      <lrf orientation="89" range="10" threshold="137" />
      <horizontal>
        <div>
          <sin>
            <time />
          </sin>
          <sub>
            <div>
              <sin>
                <time />
              </sin>
              <sub>
                <sin>
                  <sin>
                    <time />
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
                </sub>
              </sin>
            </cos>
          </sub>
        </cos>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="7" fitness="82.61852942929153" generation="12" index="31" scene="corridor" terrain="rough" map_seed="999056269265908277" trial_seeds="13438040748648546355">
    <genome version="2">
      <lrf orientation="89" range="10" threshold="56" />
      <horizontal>
        <div>
          <sin>
            <time />
          </sin>
          <sub>
            <div>
              <sin>
                <time />
              </sin>
              <sub>
                <sin>
                  <sin>
                    <time />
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
                </sub>
              </sin>
            </cos>
          </sub>
        </cos>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="8" fitness="82.61852942929153" generation="12" index="45" scene="corridor" terrain="rough" map_seed="999056269265908277" trial_seeds="13438040748648546355">
    <genome version="2">
      <lrf orientation="89" range="165" threshold="207" />
      <horizontal>
        <div>
          <sin>
            <time />
          </sin>
          <sub>
            <div>
              <sin>
                <time />
              </sin>
              <sub>
                <sin>
                  <sin>
                    <time />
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
                </sub>
              </sin>
            </cos>
          </sub>
        </cos>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="9" fitness="81.47441668652905" generation="15" index="28" scene="corridor" terrain="rough" map_seed="2189914610477325" trial_seeds="11292929744973922676">
    <genome version="2">
      <lrf orientation="89" range="10" threshold="137" />
      <horizontal>
        <div>
          <sin>
            <time />
          </sin>
          <sub>
            <div>
              <sin>
                <time />
              </sin>
              <sub>
                <sin>
                  <sin>
                    <time />
                  </sin>
                </sin>
                <div>
                  <sin>
                    <segment_id />
                  </sin>
                  <sin>
                    <const value="0.44772634058098437" />
                  </sin>
                </div>
              </sub>
            </div>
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
                </sub>
              </sin>
            </cos>
          </sub>
        </cos>
      </vertical>
    </genome>
  </entry>
</hall_of_fame>
