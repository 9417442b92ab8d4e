<?xml version="1.0" encoding="UTF-8"?>
<hall_of_fame version="1" size="10" aggregate="mean">
  <entry stage="2" rank="0" fitness="120" generation="32" index="163" scene="corridor" terrain="rough" map_seed="401663849879108000" trial_seeds="2905484948155204469">
    <genome version="2">
      <lrf orientation="173" range="205" threshold="168" />
      <horizontal>
        <sin>
          <sin>
            <add>
              <sin>
                <sub>
                  <sub>
                    <add>
                      <mul>
                        <div>
                          <sin>
                            <pi />
                          </sin>
                          <mul>
                            <cos>
                              <segment_id />
                            </cos>
                            <time />
                          </mul>
                        </div>
                        <sin>
                          <mul>
                            <segment_id />
                            <sub>
                              <sin>
                                <sub>
                                  <pi />
                                  <pi />
                                </sub>
                              </sin>
                              <sin>
                                <sin>
                                  <add>
                                    <sin>
                                      <sub>
                                        <sub>
                                          <add>
                                            <add>
                                              <pi />
                                              <pi />
                                            </add>
                                            <sub>
                                              <sin>
                                                <sub>
                                                  <pi />
                                                  <pi />
                                                </sub>
                                              </sin>
                                              <add>
                                                <const value="1.9566236170508375" />
                                                <sub>
                                                  <time />
                                                  <segment_id />
                                                </sub>
                                              </add>
                                            </sub>
                                          </add>
                                          <sub>
                                            <sin>
                                              <add>
                                                <div>
                                                  <lrf />
                                                  <segment_id />
                                                </div>
                                                <div>
                                                  <pi />
                                                  <time />
                                                </div>
                                              </add>
                                            </sin>
                                            <sub>
                                              <time />
                                              <time />
                                            </sub>
                                          </sub>
                                        </sub>
                                        <sub>
                                          <time />
                                          <time />
                                        </sub>
                                      </sub>
                                    </sin>
                                    <add>
                                      <sin>
                                        <cos>
                                          <const value="1.2275271904420995" />
                                        </cos>
                                      </sin>
                                      <add>
                                        <const value="0.9531809416528079" />
                                        <sub>
                                          <sin>
                                            <cos>
                                              <const value="1.2275271904420995" />
                                            </cos>
                                          </sin>
                                          <add>
                                            <sub>
                                              <pi />
                                              <pi />
                                            </sub>
                                            <sub>
                                              <time />
                                              <segment_id />
                                            </sub>
                                          </add>
                                        </sub>
                                      </add>
                                    </add>
                                  </add>
                                </sin>
                              </sin>
                            </sub>
                          </mul>
                        </sin>
                      </mul>
                      <div>
                        <const value="0.9726902405091462" />
                        <time />
                      </div>
                    </add>
                    <sub>
                      <sub>
                        <pi />
                        <pi />
                      </sub>
                      <sub>
                        <time />
                        <time />
                      </sub>
                    </sub>
                  </sub>
                  <sub>
                    <time />
                    <time />
                  </sub>
                </sub>
              </sin>
              <sub>
                <sin>
                  <sub>
                    <pi />
                    <pi />
                  </sub>
                </sin>
                <add>
                  <const value="1.9566236170508375" />
                  <sub>
                    <time />
                    <segment_id />
                  </sub>
                </add>
              </sub>
            </add>
          </sin>
        </sin>
      </horizontal>
      <vertical>
        <adf />
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="1" fitness="106.25429430368614" generation="29" index="15" scene="corridor" terrain="rough" map_seed="7617214228161909699" trial_seeds="13662688583864895682">
    <genome version="2">
      <lrf orientation="173" range="184" threshold="168" />
      <horizontal>
        <sin>
          <sub>
            <sin>
              <sub>
                <pi />
                <pi />
              </sub>
            </sin>
            <add>
              <const value="1.9566236170508375" />
              <sub>
                <time />
                <segment_id />
              </sub>
            </add>
          </sub>
        </sin>
      </horizontal>
      <vertical>
        <adf />
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="2" fitness="98.28787637493593" generation="27" index="132" scene="corridor" terrain="rough" map_seed="6794706118608030758" trial_seeds="16637042273305165914">
    <genome version="2">
      <lrf orientation="173" range="225" threshold="46" />
      <horizontal>
        <sin>
          <sin>
            <add>
              <sub>
                <pi />
                <pi />
              </sub>
              <sub>
                <time />
                <segment_id />
              </sub>
            </add>
          </sin>
        </sin>
      </horizontal>
      <vertical>
        <adf />
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="3" fitness="83.97409507290757" generation="0" index="5" scene="corridor" terrain="smooth" map_seed="1" trial_seeds="8522274990906180640">
    <genome version="2">
      <lrf orientation="173" range="205" threshold="177" />
      <horizontal>
        <sin>
          <sin>
            <add>
              <sin>
                <sub>
                  <sub>
                    <add>
                      <add>
                        <pi />
                        <pi />
                      </add>
                      <div>
                        <const value="0.9726902405091462" />
                        <time />
                      </div>
                    </add>
                    <sub>
                      <cos>
                        <const value="1.458013153017467" />
                      </cos>
                      <sub>
                        <time />
                        <time />
                      </sub>
                    </sub>
                  </sub>
                  <sub>
                    <time />
                    <time />
                  </sub>
                </sub>
              </sin>
              <add>
                <cos>
                  <const value="1.4969459546248012" />
                </cos>
                <sub>
                  <sin>
                    <sin>
                      <add>
                        <sin>
                          <cos>
                            <const value="1.2275271904420995" />
                          </cos>
                        </sin>
                        <mul>
                          <pi />
                          <pi />
                        </mul>
                      </add>
                    </sin>
                  </sin>
                  <add>
                    <sub>
                      <const value="0.5453645188223102" />
                      <const value="0.9531809416528079" />
                    </sub>
                    <sub>
                      <time />
                      <segment_id />
                    </sub>
                  </add>
                </sub>
              </add>
            </add>
          </sin>
        </sin>
      </horizontal>
      <vertical>
        <add>
          <div>
            <pi />
            <adf />
          </div>
          <cos>
            <time />
          </cos>
        </add>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="4" fitness="82.51758894284242" generation="25" index="158" scene="corridor" terrain="rough" map_seed="4413129634999390025" trial_seeds="17180343617069046444">
    <genome version="2">
      <lrf orientation="173" range="184" threshold="38" />
      <horizontal>
        <sin>
          <sub>
            <sin>
              <sub>
                <pi />
                <pi />
              </sub>
            </sin>
            <add>
              <const value="1.9566236170508375" />
              <sub>
                <time />
                <segment_id />
              </sub>
            </add>
          </sub>
        </sin>
      </horizontal>
      <vertical>
        <add>
          <div>
            <pi />
            <adf />
          </div>
          <pi />
        </add>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="5" fitness="81.03192479006879" generation="0" index="0" scene="corridor" terrain="smooth" map_seed="1" trial_seeds="8522274990906180640">
    <genome version="2">
      <lrf orientation="173" range="205" threshold="177" />
      <horizontal>
        <sin>
          <sin>
            <add>
              <sin>
                <cos>
                  <const value="1.2275271904420995" />
                </cos>
              </sin>
              <add>
                <sub>
                  <pi />
                  <pi />
                </sub>
                <sub>
                  <sin>
                    <sub>
                      <pi />
                      <pi />
                    </sub>
                  </sin>
                  <add>
                    <sub>
                      <const value="0.5453645188223102" />
                      <const value="0.9531809416528079" />
                    </sub>
                    <sub>
                      <time />
                      <segment_id />
                    </sub>
                  </add>
                </sub>
              </add>
            </add>
          </sin>
        </sin>
      </horizontal>
      <vertical>
        <add>
          <div>
            <pi />
            <adf />
          </div>
          <cos>
            <cos>
              <segment_id />
            </cos>
          </cos>
        </add>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="6" fitness="81.03192479006879" generation="0" index="1" scene="corridor" terrain="smooth" map_seed="1" trial_seeds="8522274990906180640">
    <genome version="2">
      <lrf orientation="173" range="205" threshold="177" />
      <horizontal>
        <sin>
          <sin>
            <add>
              <sin>
                <cos>
                  <const value="1.2275271904420995" />
                </cos>
              </sin>
              <add>
                <sub>
                  <pi />
                  <pi />
                </sub>
                <sub>
                  <sin>
                    <sub>
                      <pi />
                      <pi />
                    </sub>
                  </sin>
                  <add>
                    <sub>
                      <const value="0.5453645188223102" />
                      <const value="0.9531809416528079" />
                    </sub>
                    <sub>
                      <time />
                      <segment_id />
                    </sub>
                  </add>
                </sub>
              </add>
            </add>
          </sin>
        </sin>
      </horizontal>
      <vertical>
        <add>
          <div>
            <pi />
            <adf />
          </div>
          <cos>
            <add>
              <div>
                <pi />
                <adf />
              </div>
              <cos>
                <cos>
                  <segment_id />
                </cos>
              </cos>
            </add>
          </cos>
        </add>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="7" fitness="80.9833029282429" generation="13" index="16" scene="corridor" terrain="rough" map_seed="8730900797917143238" trial_seeds="14024643657109404481">
    <genome version="2">
      <lrf orientation="173" range="205" threshold="177" />
      <horizontal>
        <sin>
          <add>
            <const value="1.9566236170508375" />
            <sub>
              <time />
              <segment_id />
            </sub>
          </add>
        </sin>
      </horizontal>
      <vertical>
        <add>
          <div>
            <pi />
            <adf />
          </div>
          <cos>
            <add>
              <sin>
                <lrf />
              </sin>
              <add>
                <segment_id />
                <pi />
              </add>
            </add>
          </cos>
        </add>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="8" fitness="80.03781878275173" generation="25" index="3" scene="corridor" terrain="rough" map_seed="4413129634999390025" trial_seeds="17180343617069046444">
    <genome version="2">
      <lrf orientation="173" range="205" threshold="46" />
      <horizontal>
        <sin>
          <sin>
            <add>
              <sin>
                <sub>
                  <const value="1.9029301449678606" />
                  <lrf />
                </sub>
              </sin>
              <add>
                <sub>
                  <pi />
                  <pi />
                </sub>
                <sub>
                  <sin>
                    <sub>
                      <pi />
                      <mul>
                        <div>
                          <sin>
                            <pi />
                          </sin>
                          <mul>
                            <cos>
                              <segment_id />
                            </cos>
                            <time />
                          </mul>
                        </div>
                        <sin>
                          <mul>
                            <segment_id />
                            <sub>
                              <sin>
                                <sub>
                                  <pi />
                                  <pi />
                                </sub>
                              </sin>
                              <sin>
                                <sin>
                                  <add>
                                    <sin>
                                      <sub>
                                        <sub>
                                          <add>
                                            <add>
                                              <pi />
                                              <pi />
                                            </add>
                                            <sub>
                                              <sin>
                                                <sub>
                                                  <pi />
                                                  <pi />
                                                </sub>
                                              </sin>
                                              <add>
                                                <const value="1.9566236170508375" />
                                                <sub>
                                                  <time />
                                                  <segment_id />
                                                </sub>
                                              </add>
                                            </sub>
                                          </add>
                                          <sub>
                                            <cos>
                                              <const value="1.458013153017467" />
                                            </cos>
                                            <sub>
                                              <time />
                                              <time />
                                            </sub>
                                          </sub>
                                        </sub>
                                        <sub>
                                          <time />
                                          <time />
                                        </sub>
                                      </sub>
                                    </sin>
                                    <sub>
                                      <sub>
                                        <pi />
                                        <pi />
                                      </sub>
                                      <add>
                                        <const value="1.9566236170508375" />
                                        <sub>
                                          <time />
                                          <segment_id />
                                        </sub>
                                      </add>
                                    </sub>
                                  </add>
                                </sin>
                              </sin>
                            </sub>
                          </mul>
                        </sin>
                      </mul>
                    </sub>
                  </sin>
                  <add>
                    <const value="1.9566236170508375" />
                    <sub>
                      <time />
                      <segment_id />
                    </sub>
                  </add>
                </sub>
              </add>
            </add>
          </sin>
        </sin>
      </horizontal>
      <vertical>
        <add>
          <div>
            <pi />
            <div>
              <pi />
              <adf />
            </div>
          </div>
          <add>
            <div>
              <pi />
              <adf />
            </div>
            <cos>
              <cos>
                <segment_id />
              </cos>
            </cos>
          </add>
        </add>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="9" fitness="80.03781878275173" generation="25" index="90" scene="corridor" terrain="rough" map_seed="4413129634999390025" trial_seeds="17180343617069046444">
    <genome version="2">
      <lrf orientation="173" range="205" threshold="46" />
      <horizontal>
        <sin>
          <sin>
            <add>
              <sin>
                <sub>
                  <const value="1.9029301449678606" />
                  <lrf />
                </sub>
              </sin>
              <add>
                <sub>
                  <pi />
                  <pi />
                </sub>
                <sub>
                  <sin>
                    <sub>
                      <pi />
                      <mul>
                        <div>
                          <sin>
                            <pi />
                          </sin>
                          <mul>
                            <cos>
                              <segment_id />
                            </cos>
                            <time />
                          </mul>
                        </div>
                        <sin>
                          <mul>
                            <segment_id />
                            <sub>
                              <sin>
                                <sub>
                                  <pi />
                                  <pi />
                                </sub>
                              </sin>
                              <sin>
                                <sin>
                                  <add>
                                    <sin>
                                      <sub>
                                        <sub>
                                          <add>
                                            <add>
                                              <pi />
                                              <pi />
                                            </add>
                                            <sub>
                                              <sin>
                                                <sub>
                                                  <pi />
                                                  <pi />
                                                </sub>
                                              </sin>
                                              <add>
                                                <const value="1.9566236170508375" />
                                                <sub>
                                                  <time />
                                                  <segment_id />
                                                </sub>
                                              </add>
                                            </sub>
                                          </add>
                                          <sub>
                                            <cos>
                                              <const value="1.458013153017467" />
                                            </cos>
                                            <sub>
                                              <time />
                                              <time />
                                            </sub>
                                          </sub>
                                        </sub>
                                        <sub>
                                          <time />
                                          <time />
                                        </sub>
                                      </sub>
                                    </sin>
                                    <sub>
                                      <sub>
                                        <pi />
                                        <pi />
                                      </sub>
                                      <add>
                                        <const value="1.9566236170508375" />
                                        <sub>
                                          <time />
                                          <segment_id />
                                        </sub>
                                      </add>
                                    </sub>
                                  </add>
                                </sin>
                              </sin>
                            </sub>
                          </mul>
                        </sin>
                      </mul>
                    </sub>
                  </sin>
                  <add>
                    <const value="1.9566236170508375" />
                    <sub>
                      <time />
                      <segment_id />
                    </sub>
                  </add>
                </sub>
              </add>
            </add>
          </sin>
        </sin>
      </horizontal>
      <vertical>
        <add>
          <div>
            <lrf />
            <div>
              <pi />
              <adf />
            </div>
          </div>
          <add>
            <div>
              <pi />
              <adf />
            </div>
            <cos>
              <cos>
                <segment_id />
              </cos>
            </cos>
          </add>
        </add>
      </vertical>
    </genome>
  </entry>
</hall_of_fame>
