<?xml version="1.0" encoding="UTF-8"?>
<hall_of_fame version="1" size="10" aggregate="mean">
  <entry stage="2" rank="0" fitness="98.79429515503399" generation="16" index="17" scene="corridor" terrain="rough" map_seed="112092235830874290" trial_seeds="14494853056189074167">
    <genome version="2">
      <lrf orientation="197" range="23" threshold="125" />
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
                <segment_id />
                <time />
              </sub>
              <mul>
                <cos>
                  <pi />
                </cos>
                <mul>
                  <cos>
                    <cos>
                      <lrf />
                    </cos>
                  </cos>
                  <add>
                    <cos>
                      <pi />
                    </cos>
                    <sin>
                      <time />
                    </sin>
                  </add>
                </mul>
              </mul>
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
                      <time />
                      <segment_id />
                    </add>
                  </sub>
                </cos>
              </cos>
            </sub>
          </cos>
          <mul>
            <lrf />
            <mul>
              <pi />
              <sin>
                <sin>
                  <time />
                </sin>
              </sin>
            </mul>
          </mul>
        </add>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="1" fitness="90.07710548313261" generation="12" index="4" scene="corridor" terrain="rough" map_seed="5816762626413380740" trial_seeds="4276712592533497581">
    <genome version="2">
      <lrf orientation="197" range="23" threshold="125" />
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
                <segment_id />
                <time />
              </sub>
              <mul>
                <sin>
                  <const value="0.6571425456583861" />
                </sin>
                <mul>
                  <cos>
                    <cos>
                      <lrf />
                    </cos>
                  </cos>
                  <add>
                    <cos>
                      <lrf />
                    </cos>
                    <sin>
                      <time />
                    </sin>
                  </add>
                </mul>
              </mul>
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
                <add>
                  <lrf />
                  <cos>
                    <cos>
                      <time />
                    </cos>
                  </cos>
                </add>
              </add>
              <cos>
                <cos>
                  <sin>
                    <div>
                      <mul>
                        <sub>
                          <lrf />
                          <segment_id />
                        </sub>
                        <sin>
                          <pi />
                        </sin>
                      </mul>
                      <add>
                        <time />
                        <segment_id />
                      </add>
                    </div>
                  </sin>
                </cos>
              </cos>
            </sub>
          </cos>
          <mul>
            <lrf />
            <mul>
              <pi />
              <sin>
                <div>
                  <div>
                    <div>
                      <const value="1.1167913971675725" />
                      <adf />
                    </div>
                    <add>
                      <time />
                      <segment_id />
                    </add>
                  </div>
                  <sin>
                    <sin>
                      <add>
                        <mul>
                          <sub>
                            <adf />
                            <const value="0.8084706634693917" />
                          </sub>
                          <sin>
                            <lrf />
                          </sin>
                        </mul>
                        <sin>
                          <sin>
                            <div>
                              <mul>
                                <sub>
                                  <lrf />
                                  <segment_id />
                                </sub>
                                <sin>
                                  <pi />
                                </sin>
                              </mul>
                              <sin>
                                <cos>
                                  <lrf />
                                </cos>
                              </sin>
                            </div>
                          </sin>
                        </sin>
                      </add>
                    </sin>
                  </sin>
                </div>
              </sin>
            </mul>
          </mul>
        </add>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="2" fitness="90.07710548313261" generation="12" index="35" scene="corridor" terrain="rough" map_seed="5816762626413380740" trial_seeds="4276712592533497581">
    <genome version="2">
      <lrf orientation="197" range="23" threshold="125" />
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
                <segment_id />
                <time />
              </sub>
              <mul>
                <sin>
                  <const value="0.6571425456583861" />
                </sin>
                <mul>
                  <cos>
                    <cos>
                      <lrf />
                    </cos>
                  </cos>
                  <add>
                    <cos>
                      <lrf />
                    </cos>
                    <sin>
                      <time />
                    </sin>
                  </add>
                </mul>
              </mul>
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
                <add>
                  <lrf />
                  <cos>
                    <cos>
                      <time />
                    </cos>
                  </cos>
                </add>
              </add>
              <cos>
                <cos>
                  <sin>
                    <div>
                      <mul>
                        <sub>
                          <lrf />
                          <segment_id />
                        </sub>
                        <sin>
                          <pi />
                        </sin>
                      </mul>
                      <sin>
                        <cos>
                          <lrf />
                        </cos>
                      </sin>
                    </div>
                  </sin>
                </cos>
              </cos>
            </sub>
          </cos>
          <mul>
            <lrf />
            <mul>
              <pi />
              <sin>
                <div>
                  <div>
                    <div>
                      <const value="1.1167913971675725" />
                      <adf />
                    </div>
                    <add>
                      <time />
                      <segment_id />
                    </add>
                  </div>
                  <sin>
                    <sin>
                      <add>
                        <mul>
                          <sub>
                            <adf />
                            <const value="0.8084706634693917" />
                          </sub>
                          <sin>
                            <lrf />
                          </sin>
                        </mul>
                        <sin>
                          <sin>
                            <div>
                              <mul>
                                <sub>
                                  <lrf />
                                  <segment_id />
                                </sub>
                                <sin>
                                  <pi />
                                </sin>
                              </mul>
                              <sin>
                                <cos>
                                  <lrf />
                                </cos>
                              </sin>
                            </div>
                          </sin>
                        </sin>
                      </add>
                    </sin>
                  </sin>
                </div>
              </sin>
            </mul>
          </mul>
        </add>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="3" fitness="90.07710548313261" generation="12" index="47" scene="corridor" terrain="rough" map_seed="5816762626413380740" trial_seeds="4276712592533497581">
    <genome version="2">
      <lrf orientation="197" range="23" threshold="125" />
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
                <segment_id />
                <time />
              </sub>
              <mul>
                <sin>
                  <const value="0.6571425456583861" />
                </sin>
                <mul>
                  <cos>
                    <cos>
                      <lrf />
                    </cos>
                  </cos>
                  <add>
                    <cos>
                      <lrf />
                    </cos>
                    <sin>
                      <time />
                    </sin>
                  </add>
                </mul>
              </mul>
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
                <add>
                  <lrf />
                  <cos>
                    <cos>
                      <time />
                    </cos>
                  </cos>
                </add>
              </add>
              <cos>
                <cos>
                  <sin>
                    <div>
                      <mul>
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
                          <pi />
                        </sin>
                      </mul>
                      <sin>
                        <cos>
                          <lrf />
                        </cos>
                      </sin>
                    </div>
                  </sin>
                </cos>
              </cos>
            </sub>
          </cos>
          <mul>
            <lrf />
            <mul>
              <pi />
              <sin>
                <div>
                  <div>
                    <div>
                      <const value="1.1167913971675725" />
                      <adf />
                    </div>
                    <add>
                      <time />
                      <segment_id />
                    </add>
                  </div>
                  <sin>
                    <sin>
                      <add>
                        <mul>
                          <sub>
                            <adf />
                            <const value="0.8084706634693917" />
                          </sub>
                          <sin>
                            <lrf />
                          </sin>
                        </mul>
                        <sin>
                          <sin>
                            <div>
                              <mul>
                                <sub>
                                  <lrf />
                                  <segment_id />
                                </sub>
                                <sin>
                                  <pi />
                                </sin>
                              </mul>
                              <sin>
                                <cos>
                                  <lrf />
                                </cos>
                              </sin>
                            </div>
                          </sin>
                        </sin>
                      </add>
                    </sin>
                  </sin>
                </div>
              </sin>
            </mul>
          </mul>
        </add>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="4" fitness="88.75163568635749" generation="2" index="8" scene="corridor" terrain="rough" map_seed="8596775151230276858" trial_seeds="17984103029239670885">
    <genome version="2">
      <lrf orientation="197" range="23" threshold="125" />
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
                <segment_id />
                <time />
              </sub>
              <mul>
                <cos>
                  <pi />
                </cos>
                <mul>
                  <cos>
                    <cos>
                      <lrf />
                    </cos>
                  </cos>
                  <mul>
                    <lrf />
                    <mul>
                      <sub>
                        <segment_id />
                        <time />
                      </sub>
                      <mul>
                        <cos>
                          <pi />
                        </cos>
                        <mul>
                          <cos>
                            <cos>
                              <lrf />
                            </cos>
                          </cos>
                          <add>
                            <cos>
                              <lrf />
                            </cos>
                            <sin>
                              <time />
                            </sin>
                          </add>
                        </mul>
                      </mul>
                    </mul>
                  </mul>
                </mul>
              </mul>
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
              <pi />
              <sin>
                <div>
                  <div>
                    <div>
                      <const value="1.1167913971675725" />
                      <adf />
                    </div>
                    <sin>
                      <time />
                    </sin>
                  </div>
                  <sin>
                    <sin>
                      <add>
                        <mul>
                          <sub>
                            <adf />
                            <const value="0.8084706634693917" />
                          </sub>
                          <sin>
                            <lrf />
                          </sin>
                        </mul>
                        <sin>
                          <sin>
                            <div>
                              <mul>
                                <sub>
                                  <lrf />
                                  <segment_id />
                                </sub>
                                <sin>
                                  <pi />
                                </sin>
                              </mul>
                              <sin>
                                <cos>
                                  <lrf />
                                </cos>
                              </sin>
                            </div>
                          </sin>
                        </sin>
                      </add>
                    </sin>
                  </sin>
                </div>
              </sin>
            </mul>
          </mul>
        </add>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="5" fitness="87.59449495421408" generation="15" index="17" scene="corridor" terrain="rough" map_seed="3741624687211326238" trial_seeds="13430877205647502935">
    <genome version="2">
      <lrf orientation="197" range="23" threshold="125" />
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
                <segment_id />
                <time />
              </sub>
              <mul>
                <sin>
                  <const value="0.6571425456583861" />
                </sin>
                <mul>
                  <cos>
                    <cos>
                      <lrf />
                    </cos>
                  </cos>
                  <add>
                    <cos>
                      <lrf />
                    </cos>
                    <sin>
                      <time />
                    </sin>
                  </add>
                </mul>
              </mul>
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
                <add>
                  <lrf />
                  <cos>
                    <cos>
                      <time />
                    </cos>
                  </cos>
                </add>
              </add>
              <const value="0.9026762387436846" />
            </sub>
          </cos>
          <mul>
            <lrf />
            <mul>
              <pi />
              <sin>
                <div>
                  <div>
                    <div>
                      <const value="1.1167913971675725" />
                      <adf />
                    </div>
                    <add>
                      <time />
                      <segment_id />
                    </add>
                  </div>
                  <sin>
                    <sin>
                      <add>
                        <mul>
                          <sub>
                            <adf />
                            <const value="0.8084706634693917" />
                          </sub>
                          <sin>
                            <lrf />
                          </sin>
                        </mul>
                        <sin>
                          <sin>
                            <div>
                              <mul>
                                <sub>
                                  <lrf />
                                  <segment_id />
                                </sub>
                                <sin>
                                  <pi />
                                </sin>
                              </mul>
                              <sin>
                                <cos>
                                  <lrf />
                                </cos>
                              </sin>
                            </div>
                          </sin>
                        </sin>
                      </add>
                    </sin>
                  </sin>
                </div>
              </sin>
            </mul>
          </mul>
        </add>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="6" fitness="87.41381975445599" generation="15" index="28" scene="corridor" terrain="rough" map_seed="3741624687211326238" trial_seeds="13430877205647502935">
    <genome version="2">
      <lrf orientation="197" range="23" threshold="125" />
      <horizontal>
        <sub>
          <div>
            <sin>
              <time />
            </sin>
            <sub>
              <sin>
                <div>
                  <div>
                    <sin>
                      <segment_id />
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
                <segment_id />
                <time />
              </sub>
              <mul>
                <sin>
                  <const value="0.6571425456583861" />
                </sin>
                <mul>
                  <cos>
                    <cos>
                      <lrf />
                    </cos>
                  </cos>
                  <segment_id />
                </mul>
              </mul>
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
              <pi />
              <sin>
                <div>
                  <div>
                    <div>
                      <const value="1.1167913971675725" />
                      <adf />
                    </div>
                    <sin>
                      <time />
                    </sin>
                  </div>
                  <sin>
                    <sin>
                      <add>
                        <mul>
                          <sub>
                            <adf />
                            <const value="0.8084706634693917" />
                          </sub>
                          <sin>
                            <lrf />
                          </sin>
                        </mul>
                        <sin>
                          <sin>
                            <div>
                              <mul>
                                <sub>
                                  <lrf />
                                  <segment_id />
                                </sub>
                                <sin>
                                  <pi />
                                </sin>
                              </mul>
                              <sin>
                                <cos>
                                  <lrf />
                                </cos>
                              </sin>
                            </div>
                          </sin>
                        </sin>
                      </add>
                    </sin>
                  </sin>
                </div>
              </sin>
            </mul>
          </mul>
        </add>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="7" fitness="85.14798137640773" generation="15" index="40" scene="corridor" terrain="rough" map_seed="3741624687211326238" trial_seeds="13430877205647502935">
    <genome version="2">
      <lrf orientation="197" range="23" threshold="125" />
      <horizontal>
        <sub>
          <div>
            <sin>
              <time />
            </sin>
            <sub>
              <sin>
                <segment_id />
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
                <segment_id />
                <time />
              </sub>
              <mul>
                <sin>
                  <const value="0.6571425456583861" />
                </sin>
                <sin>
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
                </sin>
              </mul>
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
              <pi />
              <sin>
                <div>
                  <div>
                    <div>
                      <const value="1.1167913971675725" />
                      <adf />
                    </div>
                    <sin>
                      <time />
                    </sin>
                  </div>
                  <sin>
                    <sin>
                      <add>
                        <mul>
                          <sub>
                            <cos>
                              <sub>
                                <add>
                                  <add>
                                    <time />
                                    <segment_id />
                                  </add>
                                  <add>
                                    <lrf />
                                    <cos>
                                      <cos>
                                        <time />
                                      </cos>
                                    </cos>
                                  </add>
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
                                  </cos>
                                </cos>
                              </sub>
                            </cos>
                            <const value="0.8084706634693917" />
                          </sub>
                          <sin>
                            <lrf />
                          </sin>
                        </mul>
                        <sin>
                          <sin>
                            <div>
                              <mul>
                                <sub>
                                  <lrf />
                                  <segment_id />
                                </sub>
                                <sin>
                                  <pi />
                                </sin>
                              </mul>
                              <sin>
                                <cos>
                                  <lrf />
                                </cos>
                              </sin>
                            </div>
                          </sin>
                        </sin>
                      </add>
                    </sin>
                  </sin>
                </div>
              </sin>
            </mul>
          </mul>
        </add>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="8" fitness="84.09990969316769" generation="6" index="8" scene="corridor" terrain="rough" map_seed="6425943979051387816" trial_seeds="2250974852321723173">
    <genome version="2">
      <lrf orientation="197" range="23" threshold="125" />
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
                <segment_id />
                <time />
              </sub>
              <mul>
                <cos>
                  <pi />
                </cos>
                <mul>
                  <cos>
                    <cos>
                      <lrf />
                    </cos>
                  </cos>
                  <add>
                    <cos>
                      <pi />
                    </cos>
                    <sin>
                      <time />
                    </sin>
                  </add>
                </mul>
              </mul>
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
              <pi />
              <sin>
                <sin>
                  <time />
                </sin>
              </sin>
            </mul>
          </mul>
        </add>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="9" fitness="83.70992494784042" generation="18" index="37" scene="corridor" terrain="rough" map_seed="1968723095657374926" trial_seeds="4694741115151962700">
    <genome version="2">
      <lrf orientation="197" range="23" threshold="125" />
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
                <segment_id />
                <time />
              </sub>
              <mul>
                <sin>
                  <const value="0.6571425456583861" />
                </sin>
                <mul>
                  <cos>
                    <cos>
                      <lrf />
                    </cos>
                  </cos>
                  <add>
                    <cos>
                      <lrf />
                    </cos>
                    <sin>
                      <time />
                    </sin>
                  </add>
                </mul>
              </mul>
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
                            <lrf />
                            <cos>
                              <const value="0.9026762387436846" />
                            </cos>
                          </add>
                          <add>
                            <time />
                            <segment_id />
                          </add>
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
              <pi />
              <sin>
                <div>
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
                                      <lrf />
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
                        <pi />
                        <sin>
                          <div>
                            <div>
                              <div>
                                <const value="1.1167913971675725" />
                                <adf />
                              </div>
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
                            </div>
                            <sin>
                              <sin>
                                <add>
                                  <mul>
                                    <sub>
                                      <adf />
                                      <const value="0.8084706634693917" />
                                    </sub>
                                    <sin>
                                      <lrf />
                                    </sin>
                                  </mul>
                                  <add>
                                    <time />
                                    <segment_id />
                                  </add>
                                </add>
                              </sin>
                            </sin>
                          </div>
                        </sin>
                      </mul>
                    </mul>
                  </add>
                  <sub>
                    <adf />
                    <const value="0.8084706634693917" />
                  </sub>
                </div>
              </sin>
            </mul>
          </mul>
        </add>
      </vertical>
    </genome>
  </entry>
</hall_of_fame>
