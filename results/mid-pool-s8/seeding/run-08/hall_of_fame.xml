<?xml version="1.0" encoding="UTF-8"?>
<hall_of_fame version="1" size="10" aggregate="mean">
  <entry stage="2" rank="0" fitness="96.22274157833517" generation="14" index="1" scene="corridor" terrain="rough" map_seed="6503455136157965877" trial_seeds="5932180040723675023">
    <genome version="2">
      <lrf orientation="89" range="10" threshold="211" />
      <horizontal>
        <div>
          <sin>
            <time />
          </sin>
          <sub>
            <sin>
              <const value="1.1085327293394138" />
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
            <div>
              <adf />
              <lrf />
            </div>
          </sub>
        </cos>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="1" fitness="84.6014418258987" generation="7" index="32" scene="corridor" terrain="rough" map_seed="357985512802502555" trial_seeds="4460798149567518152">
    <genome version="2">
      <lrf orientation="89" range="10" threshold="56" />
      <horizontal>
        <div>
          <sin>
            <time />
          </sin>
          <sub>
            <sin>
              <cos>
                <cos>
                  <mul>
                    <segment_id />
                    <time />
                  </mul>
                </cos>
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
  <entry stage="2" rank="2" fitness="83.91256847576749" generation="10" index="40" scene="corridor" terrain="rough" map_seed="834735092082337463" trial_seeds="5644979664770280728">
    <genome version="2">
      <lrf orientation="89" range="28" threshold="56" />
      <horizontal>
        <div>
          <sin>
            <time />
          </sin>
          <sub>
            <sin>
              <cos>
                <cos>
                  <mul>
                    <segment_id />
                    <div>
                      <sin>
                        <sin>
                          <time />
                        </sin>
                      </sin>
                      <cos>
                        <const value="1.598750241797609" />
                      </cos>
                    </div>
                  </mul>
                </cos>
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
                            <add>
                              <time />
                              <segment_id />
                            </add>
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
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="3" fitness="83.40478658405888" generation="16" index="5" scene="corridor" terrain="rough" map_seed="9058639881972231567" trial_seeds="759801285744304460">
    <genome version="2">
      <lrf orientation="89" range="10" threshold="56" />
      <horizontal>
        <div>
          <sin>
            <time />
          </sin>
          <sub>
            <sin>
              <cos>
                <cos>
                  <time />
                </cos>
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
  <entry stage="2" rank="4" fitness="83.40478658405888" generation="16" index="9" scene="corridor" terrain="rough" map_seed="9058639881972231567" trial_seeds="759801285744304460">
    <genome version="2">
      <lrf orientation="89" range="10" threshold="211" />
      <horizontal>
        <div>
          <sin>
            <time />
          </sin>
          <sub>
            <sin>
              <cos>
                <cos>
                  <time />
                </cos>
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
  <entry stage="2" rank="5" fitness="83.01404224558557" generation="17" index="13" scene="corridor" terrain="rough" map_seed="1674804927382894502" trial_seeds="16532890431277959278">
    <genome version="2">
      <lrf orientation="89" range="10" threshold="56" />
      <horizontal>
        <div>
          <sin>
            <time />
          </sin>
          <sub>
            <sin>
              <cos>
                <cos>
                  <time />
                </cos>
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
                        <add>
                          <time />
                          <segment_id />
                        </add>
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
                    <cos>
                      <const value="0.9026762387436846" />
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
  <entry stage="2" rank="6" fitness="82.84810479369541" generation="19" index="39" scene="corridor" terrain="rough" map_seed="7346180848568582762" trial_seeds="14953591911436836389">
    <genome version="2">
      <lrf orientation="89" range="10" threshold="211" />
      <horizontal>
        <div>
          <sin>
            <time />
          </sin>
          <sub>
            <sin>
              <cos>
                <cos>
                  <time />
                </cos>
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
                      <cos>
                        <sub>
                          <add>
                            <time />
                            <segment_id />
                          </add>
                          <cos>
                            <cos>
                              <sub>
                                <add>
                                  <add>
                                    <time />
                                    <add>
                                      <time />
                                      <segment_id />
                                    </add>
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
                    <cos>
                      <const value="0.9026762387436846" />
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
  <entry stage="2" rank="7" fitness="81.94551651911111" generation="15" index="41" scene="corridor" terrain="rough" map_seed="73819188651472829" trial_seeds="5669220551346887691">
    <genome version="2">
      <lrf orientation="89" range="10" threshold="56" />
      <horizontal>
        <div>
          <sin>
            <time />
          </sin>
          <sub>
            <sin>
              <cos>
                <cos>
                  <time />
                </cos>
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
                          <segment_id />
                        </sin>
                        <mul>
                          <segment_id />
                          <const value="1.7431371285049166" />
                        </mul>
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
                    <cos>
                      <const value="0.9026762387436846" />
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
  <entry stage="2" rank="8" fitness="81.0572550383727" generation="11" index="3" scene="corridor" terrain="rough" map_seed="7450056542203921900" trial_seeds="18254413294159133199">
    <genome version="2">
      <lrf orientation="89" range="10" threshold="211" />
      <horizontal>
        <div>
          <sin>
            <time />
          </sin>
          <sub>
            <sin>
              <cos>
                <cos>
                  <mul>
                    <segment_id />
                    <time />
                  </mul>
                </cos>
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
                      <div>
                        <adf />
                        <lrf />
                      </div>
                      <add>
                        <time />
                        <segment_id />
                      </add>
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
                        <sin>
                          <segment_id />
                        </sin>
                      </sub>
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
  <entry stage="2" rank="9" fitness="80.68531755466421" generation="6" index="0" scene="corridor" terrain="rough" map_seed="3108998778831917527" trial_seeds="14068250126055692524">
    <genome version="2">
      <lrf orientation="89" range="10" threshold="211" />
      <horizontal>
        <div>
          <sin>
            <time />
          </sin>
          <sub>
            <sin>
              <cos>
                <cos>
                  <mul>
                    <segment_id />
                    <time />
                  </mul>
                </cos>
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
                      <div>
                        <adf />
                        <lrf />
                      </div>
                      <add>
                        <time />
                        <segment_id />
                      </add>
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
</hall_of_fame>
