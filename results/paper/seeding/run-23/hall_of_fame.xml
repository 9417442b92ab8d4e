<?xml version="1.0" encoding="UTF-8"?>
<hall_of_fame version="1" size="10" aggregate="mean">
  <entry stage="2" rank="0" fitness="103.27704814244504" generation="31" index="128" scene="corridor" terrain="rough" map_seed="5243071231329674039" trial_seeds="1500511970862816875">
    <genome version="2">
      <lrf orientation="36" range="236" threshold="103" />
      <horizontal>
        <cos>
          <sub>
            <cos>
              <add>
                <sub>
                  <add>
                    <const value="1.4785240784675615" />
                    <time />
                  </add>
                  <segment_id />
                </sub>
                <add>
                  <const value="1.4785240784675615" />
                  <const value="1.5630150212263545" />
                </add>
              </add>
            </cos>
            <const value="1.6154319806467121" />
          </sub>
        </cos>
      </horizontal>
      <vertical>
        <adf />
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="1" fitness="86.09986696819234" generation="32" index="128" scene="corridor" terrain="rough" map_seed="6199791116199047069" trial_seeds="17139184257290867263">
    <genome version="2">
      <lrf orientation="36" range="154" threshold="134" />
      <horizontal>
        <cos>
          <mul>
            <add>
              <sin>
                <cos>
                  <add>
                    <sub>
                      <cos>
                        <const value="0.6705634528638216" />
                      </cos>
                      <segment_id />
                    </sub>
                    <add>
                      <const value="0.4996320152467877" />
                      <time />
                    </add>
                  </add>
                </cos>
              </sin>
              <const value="1.5630150212263545" />
            </add>
            <add>
              <const value="1.4785240784675615" />
              <const value="1.5630150212263545" />
            </add>
          </mul>
        </cos>
      </horizontal>
      <vertical>
        <add>
          <cos>
            <div>
              <pi />
              <pi />
            </div>
          </cos>
          <mul>
            <sub>
              <adf />
              <lrf />
            </sub>
            <pi />
          </mul>
        </add>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="2" fitness="82.01412274584506" generation="33" index="52" scene="corridor" terrain="rough" map_seed="3861888656110766103" trial_seeds="1550733480525858466">
    <genome version="2">
      <lrf orientation="180" range="211" threshold="134" />
      <horizontal>
        <cos>
          <add>
            <add>
              <add>
                <mul>
                  <pi />
                  <pi />
                </mul>
                <cos>
                  <pi />
                </cos>
              </add>
              <add>
                <sub>
                  <segment_id />
                  <time />
                </sub>
                <sin>
                  <pi />
                </sin>
              </add>
            </add>
            <div>
              <sub>
                <time />
                <const value="1.6154319806467121" />
              </sub>
              <add>
                <const value="0.4996320152467877" />
                <time />
              </add>
            </div>
          </add>
        </cos>
      </horizontal>
      <vertical>
        <add>
          <sub>
            <add>
              <sin>
                <cos>
                  <div>
                    <pi />
                    <pi />
                  </div>
                </cos>
              </sin>
              <sin>
                <cos>
                  <sub>
                    <div>
                      <lrf />
                      <lrf />
                    </div>
                    <add>
                      <segment_id />
                      <time />
                    </add>
                  </sub>
                </cos>
              </sin>
            </add>
            <cos>
              <lrf />
            </cos>
          </sub>
          <mul>
            <sub>
              <mul>
                <div>
                  <pi />
                  <pi />
                </div>
                <mul>
                  <div>
                    <pi />
                    <pi />
                  </div>
                  <mul>
                    <mul>
                      <sub>
                        <sub>
                          <mul>
                            <div>
                              <pi />
                              <pi />
                            </div>
                            <add>
                              <cos>
                                <cos>
                                  <pi />
                                </cos>
                              </cos>
                              <div>
                                <adf />
                                <time />
                              </div>
                            </add>
                          </mul>
                          <cos>
                            <mul>
                              <sub>
                                <mul>
                                  <div>
                                    <pi />
                                    <pi />
                                  </div>
                                  <add>
                                    <cos>
                                      <cos>
                                        <pi />
                                      </cos>
                                    </cos>
                                    <div>
                                      <adf />
                                      <time />
                                    </div>
                                  </add>
                                </mul>
                                <mul>
                                  <segment_id />
                                  <pi />
                                </mul>
                              </sub>
                              <sin>
                                <div>
                                  <segment_id />
                                  <lrf />
                                </div>
                              </sin>
                            </mul>
                          </cos>
                        </sub>
                        <cos>
                          <pi />
                        </cos>
                      </sub>
                      <mul>
                        <sub>
                          <div>
                            <lrf />
                            <lrf />
                          </div>
                          <mul>
                            <segment_id />
                            <add>
                              <mul>
                                <pi />
                                <time />
                              </mul>
                              <sub>
                                <const value="0.9719513331216498" />
                                <const value="1.94254693401325" />
                              </sub>
                            </add>
                          </mul>
                        </sub>
                        <sin>
                          <div>
                            <segment_id />
                            <lrf />
                          </div>
                        </sin>
                      </mul>
                    </mul>
                    <add>
                      <div>
                        <adf />
                        <time />
                      </div>
                      <div>
                        <adf />
                        <time />
                      </div>
                    </add>
                  </mul>
                </mul>
              </mul>
              <mul>
                <mul>
                  <segment_id />
                  <const value="0.34202850121521533" />
                </mul>
                <cos>
                  <pi />
                </cos>
              </mul>
            </sub>
            <mul>
              <sub>
                <div>
                  <lrf />
                  <div>
                    <lrf />
                    <lrf />
                  </div>
                </div>
                <mul>
                  <segment_id />
                  <add>
                    <mul>
                      <pi />
                      <time />
                    </mul>
                    <sub>
                      <const value="0.9719513331216498" />
                      <const value="1.94254693401325" />
                    </sub>
                  </add>
                </mul>
              </sub>
              <sin>
                <div>
                  <segment_id />
                  <lrf />
                </div>
              </sin>
            </mul>
          </mul>
        </add>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="3" fitness="81.40798456244066" generation="31" index="199" scene="corridor" terrain="rough" map_seed="5243071231329674039" trial_seeds="1500511970862816875">
    <genome version="2">
      <lrf orientation="36" range="220" threshold="156" />
      <horizontal>
        <cos>
          <add>
            <sub>
              <cos>
                <const value="0.6705634528638216" />
              </cos>
              <add>
                <add>
                  <add>
                    <mul>
                      <pi />
                      <pi />
                    </mul>
                    <const value="0.9436809595006306" />
                  </add>
                  <sub>
                    <time />
                    <const value="1.6154319806467121" />
                  </sub>
                </add>
                <add>
                  <sub>
                    <segment_id />
                    <time />
                  </sub>
                  <sin>
                    <pi />
                  </sin>
                </add>
              </add>
            </sub>
            <add>
              <const value="0.4996320152467877" />
              <time />
            </add>
          </add>
        </cos>
      </horizontal>
      <vertical>
        <sub>
          <mul>
            <sin>
              <cos>
                <sub>
                  <div>
                    <lrf />
                    <lrf />
                  </div>
                  <sub>
                    <add>
                      <sin>
                        <sub>
                          <adf />
                          <lrf />
                        </sub>
                      </sin>
                      <div>
                        <add>
                          <cos>
                            <cos>
                              <pi />
                            </cos>
                          </cos>
                          <div>
                            <adf />
                            <time />
                          </div>
                        </add>
                        <mul>
                          <segment_id />
                          <mul>
                            <segment_id />
                            <lrf />
                          </mul>
                        </mul>
                      </div>
                    </add>
                    <add>
                      <pi />
                      <const value="1.6976858642584416" />
                    </add>
                  </sub>
                </sub>
              </cos>
            </sin>
            <add>
              <mul>
                <div>
                  <pi />
                  <pi />
                </div>
                <add>
                  <cos>
                    <cos>
                      <pi />
                    </cos>
                  </cos>
                  <add>
                    <div>
                      <adf />
                      <time />
                    </div>
                    <div>
                      <adf />
                      <time />
                    </div>
                  </add>
                </add>
              </mul>
              <div>
                <adf />
                <time />
              </div>
            </add>
          </mul>
          <div>
            <adf />
            <time />
          </div>
        </sub>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="4" fitness="79.50932372815672" generation="25" index="0" scene="corridor" terrain="rough" map_seed="8858168028066527125" trial_seeds="11072312781164400832">
    <genome version="2">
      <lrf orientation="36" range="220" threshold="171" />
      <horizontal>
        <cos>
          <add>
            <sub>
              <pi />
              <segment_id />
            </sub>
            <add>
              <const value="0.4996320152467877" />
              <time />
            </add>
          </add>
        </cos>
      </horizontal>
      <vertical>
        <sub>
          <mul>
            <sin>
              <cos>
                <sub>
                  <div>
                    <lrf />
                    <lrf />
                  </div>
                  <sub>
                    <add>
                      <sin>
                        <sub>
                          <adf />
                          <lrf />
                        </sub>
                      </sin>
                      <div>
                        <add>
                          <pi />
                          <const value="1.6976858642584416" />
                        </add>
                        <mul>
                          <segment_id />
                          <mul>
                            <segment_id />
                            <lrf />
                          </mul>
                        </mul>
                      </div>
                    </add>
                    <mul>
                      <sub>
                        <cos>
                          <pi />
                        </cos>
                        <mul>
                          <const value="1.2025672936713767" />
                          <pi />
                        </mul>
                      </sub>
                      <cos>
                        <pi />
                      </cos>
                    </mul>
                  </sub>
                </sub>
              </cos>
            </sin>
            <add>
              <mul>
                <div>
                  <pi />
                  <pi />
                </div>
                <add>
                  <cos>
                    <cos>
                      <pi />
                    </cos>
                  </cos>
                  <div>
                    <adf />
                    <time />
                  </div>
                </add>
              </mul>
              <div>
                <adf />
                <time />
              </div>
            </add>
          </mul>
          <div>
            <adf />
            <time />
          </div>
        </sub>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="5" fitness="78.91047795177988" generation="34" index="93" scene="corridor" terrain="rough" map_seed="6417737628267477093" trial_seeds="12272375222105586502">
    <genome version="2">
      <lrf orientation="180" range="220" threshold="105" />
      <horizontal>
        <cos>
          <add>
            <add>
              <add>
                <mul>
                  <pi />
                  <pi />
                </mul>
                <cos>
                  <pi />
                </cos>
              </add>
              <add>
                <sub>
                  <segment_id />
                  <time />
                </sub>
                <sin>
                  <pi />
                </sin>
              </add>
            </add>
            <div>
              <mul>
                <add>
                  <time />
                  <time />
                </add>
                <add>
                  <const value="1.4785240784675615" />
                  <const value="1.5630150212263545" />
                </add>
              </mul>
              <sin>
                <pi />
              </sin>
            </div>
          </add>
        </cos>
      </horizontal>
      <vertical>
        <add>
          <sub>
            <add>
              <sin>
                <cos>
                  <div>
                    <pi />
                    <pi />
                  </div>
                </cos>
              </sin>
              <sin>
                <cos>
                  <sub>
                    <div>
                      <lrf />
                      <lrf />
                    </div>
                    <add>
                      <segment_id />
                      <time />
                    </add>
                  </sub>
                </cos>
              </sin>
            </add>
            <mul>
              <sub>
                <cos>
                  <time />
                </cos>
                <mul>
                  <adf />
                  <pi />
                </mul>
              </sub>
              <add>
                <cos>
                  <cos>
                    <pi />
                  </cos>
                </cos>
                <div>
                  <adf />
                  <time />
                </div>
              </add>
            </mul>
          </sub>
          <mul>
            <sub>
              <mul>
                <div>
                  <pi />
                  <pi />
                </div>
                <mul>
                  <div>
                    <pi />
                    <pi />
                  </div>
                  <mul>
                    <mul>
                      <pi />
                      <mul>
                        <sub>
                          <div>
                            <lrf />
                            <lrf />
                          </div>
                          <mul>
                            <segment_id />
                            <add>
                              <mul>
                                <pi />
                                <time />
                              </mul>
                              <sub>
                                <const value="0.9719513331216498" />
                                <const value="1.94254693401325" />
                              </sub>
                            </add>
                          </mul>
                        </sub>
                        <sin>
                          <div>
                            <segment_id />
                            <lrf />
                          </div>
                        </sin>
                      </mul>
                    </mul>
                    <add>
                      <div>
                        <adf />
                        <time />
                      </div>
                      <div>
                        <adf />
                        <time />
                      </div>
                    </add>
                  </mul>
                </mul>
              </mul>
              <mul>
                <mul>
                  <segment_id />
                  <const value="0.34202850121521533" />
                </mul>
                <cos>
                  <pi />
                </cos>
              </mul>
            </sub>
            <mul>
              <sub>
                <div>
                  <lrf />
                  <lrf />
                </div>
                <mul>
                  <segment_id />
                  <add>
                    <mul>
                      <pi />
                      <time />
                    </mul>
                    <sub>
                      <const value="0.9719513331216498" />
                      <const value="1.94254693401325" />
                    </sub>
                  </add>
                </mul>
              </sub>
              <sin>
                <div>
                  <segment_id />
                  <lrf />
                </div>
              </sin>
            </mul>
          </mul>
        </add>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="6" fitness="78.82454363744591" generation="39" index="54" scene="corridor" terrain="rough" map_seed="2851830519849094680" trial_seeds="10006021427969270886">
    <genome version="2">
      <lrf orientation="180" range="236" threshold="105" />
      <horizontal>
        <cos>
          <add>
            <add>
              <add>
                <cos>
                  <pi />
                </cos>
                <sin>
                  <pi />
                </sin>
              </add>
              <add>
                <sub>
                  <segment_id />
                  <time />
                </sub>
                <sin>
                  <pi />
                </sin>
              </add>
            </add>
            <div>
              <mul>
                <add>
                  <time />
                  <time />
                </add>
                <add>
                  <const value="1.4785240784675615" />
                  <const value="1.5630150212263545" />
                </add>
              </mul>
              <add>
                <add>
                  <time />
                  <time />
                </add>
                <add>
                  <const value="1.4785240784675615" />
                  <const value="1.5630150212263545" />
                </add>
              </add>
            </div>
          </add>
        </cos>
      </horizontal>
      <vertical>
        <add>
          <sub>
            <add>
              <sin>
                <cos>
                  <div>
                    <pi />
                    <pi />
                  </div>
                </cos>
              </sin>
              <sin>
                <cos>
                  <sub>
                    <div>
                      <lrf />
                      <lrf />
                    </div>
                    <add>
                      <segment_id />
                      <time />
                    </add>
                  </sub>
                </cos>
              </sin>
            </add>
            <mul>
              <sub>
                <cos>
                  <time />
                </cos>
                <mul>
                  <adf />
                  <pi />
                </mul>
              </sub>
              <add>
                <cos>
                  <cos>
                    <pi />
                  </cos>
                </cos>
                <div>
                  <adf />
                  <time />
                </div>
              </add>
            </mul>
          </sub>
          <mul>
            <sub>
              <mul>
                <div>
                  <pi />
                  <pi />
                </div>
                <mul>
                  <div>
                    <pi />
                    <pi />
                  </div>
                  <mul>
                    <mul>
                      <pi />
                      <mul>
                        <sub>
                          <div>
                            <lrf />
                            <lrf />
                          </div>
                          <mul>
                            <segment_id />
                            <add>
                              <mul>
                                <pi />
                                <time />
                              </mul>
                              <sub>
                                <const value="0.9719513331216498" />
                                <const value="1.94254693401325" />
                              </sub>
                            </add>
                          </mul>
                        </sub>
                        <sin>
                          <div>
                            <segment_id />
                            <lrf />
                          </div>
                        </sin>
                      </mul>
                    </mul>
                    <add>
                      <div>
                        <adf />
                        <time />
                      </div>
                      <div>
                        <adf />
                        <time />
                      </div>
                    </add>
                  </mul>
                </mul>
              </mul>
              <mul>
                <mul>
                  <segment_id />
                  <const value="0.34202850121521533" />
                </mul>
                <cos>
                  <pi />
                </cos>
              </mul>
            </sub>
            <mul>
              <sub>
                <div>
                  <lrf />
                  <lrf />
                </div>
                <mul>
                  <segment_id />
                  <add>
                    <mul>
                      <pi />
                      <time />
                    </mul>
                    <sub>
                      <const value="0.9719513331216498" />
                      <const value="1.94254693401325" />
                    </sub>
                  </add>
                </mul>
              </sub>
              <sin>
                <div>
                  <segment_id />
                  <lrf />
                </div>
              </sin>
            </mul>
          </mul>
        </add>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="7" fitness="78.39338915961369" generation="30" index="65" scene="corridor" terrain="rough" map_seed="8212200592658825644" trial_seeds="1403499503817844962">
    <genome version="2">
      <lrf orientation="180" range="236" threshold="156" />
      <horizontal>
        <cos>
          <add>
            <add>
              <add>
                <mul>
                  <pi />
                  <pi />
                </mul>
                <cos>
                  <pi />
                </cos>
              </add>
              <add>
                <sub>
                  <segment_id />
                  <time />
                </sub>
                <sin>
                  <pi />
                </sin>
              </add>
            </add>
            <div>
              <mul>
                <cos>
                  <mul>
                    <sub>
                      <const value="1.0525027584135958" />
                      <time />
                    </sub>
                    <pi />
                  </mul>
                </cos>
                <sub>
                  <lrf />
                  <pi />
                </sub>
              </mul>
              <add>
                <const value="0.4996320152467877" />
                <time />
              </add>
            </div>
          </add>
        </cos>
      </horizontal>
      <vertical>
        <add>
          <sub>
            <add>
              <sin>
                <cos>
                  <div>
                    <pi />
                    <pi />
                  </div>
                </cos>
              </sin>
              <sin>
                <cos>
                  <sub>
                    <div>
                      <lrf />
                      <lrf />
                    </div>
                    <add>
                      <segment_id />
                      <time />
                    </add>
                  </sub>
                </cos>
              </sin>
            </add>
            <mul>
              <sub>
                <cos>
                  <time />
                </cos>
                <mul>
                  <adf />
                  <pi />
                </mul>
              </sub>
              <add>
                <cos>
                  <cos>
                    <pi />
                  </cos>
                </cos>
                <div>
                  <adf />
                  <time />
                </div>
              </add>
            </mul>
          </sub>
          <mul>
            <sub>
              <mul>
                <div>
                  <pi />
                  <pi />
                </div>
                <mul>
                  <div>
                    <pi />
                    <pi />
                  </div>
                  <mul>
                    <mul>
                      <sub>
                        <sub>
                          <mul>
                            <div>
                              <pi />
                              <pi />
                            </div>
                            <add>
                              <cos>
                                <cos>
                                  <pi />
                                </cos>
                              </cos>
                              <div>
                                <adf />
                                <time />
                              </div>
                            </add>
                          </mul>
                          <cos>
                            <mul>
                              <sub>
                                <sin>
                                  <const value="0.593989325732184" />
                                </sin>
                                <mul>
                                  <segment_id />
                                  <pi />
                                </mul>
                              </sub>
                              <sin>
                                <div>
                                  <segment_id />
                                  <lrf />
                                </div>
                              </sin>
                            </mul>
                          </cos>
                        </sub>
                        <cos>
                          <pi />
                        </cos>
                      </sub>
                      <mul>
                        <sub>
                          <div>
                            <lrf />
                            <lrf />
                          </div>
                          <mul>
                            <segment_id />
                            <add>
                              <mul>
                                <pi />
                                <time />
                              </mul>
                              <sub>
                                <const value="0.9719513331216498" />
                                <const value="1.94254693401325" />
                              </sub>
                            </add>
                          </mul>
                        </sub>
                        <sin>
                          <div>
                            <segment_id />
                            <lrf />
                          </div>
                        </sin>
                      </mul>
                    </mul>
                    <add>
                      <div>
                        <adf />
                        <time />
                      </div>
                      <div>
                        <adf />
                        <time />
                      </div>
                    </add>
                  </mul>
                </mul>
              </mul>
              <mul>
                <mul>
                  <segment_id />
                  <const value="0.34202850121521533" />
                </mul>
                <cos>
                  <pi />
                </cos>
              </mul>
            </sub>
            <mul>
              <sub>
                <sub>
                  <add>
                    <sin>
                      <sub>
                        <adf />
                        <lrf />
                      </sub>
                    </sin>
                    <div>
                      <add>
                        <pi />
                        <const value="1.6976858642584416" />
                      </add>
                      <mul>
                        <segment_id />
                        <mul>
                          <segment_id />
                          <lrf />
                        </mul>
                      </mul>
                    </div>
                  </add>
                  <mul>
                    <sub>
                      <cos>
                        <pi />
                      </cos>
                      <mul>
                        <const value="1.2025672936713767" />
                        <pi />
                      </mul>
                    </sub>
                    <cos>
                      <pi />
                    </cos>
                  </mul>
                </sub>
                <mul>
                  <segment_id />
                  <add>
                    <mul>
                      <pi />
                      <time />
                    </mul>
                    <sub>
                      <const value="0.9719513331216498" />
                      <const value="1.94254693401325" />
                    </sub>
                  </add>
                </mul>
              </sub>
              <sin>
                <div>
                  <segment_id />
                  <lrf />
                </div>
              </sin>
            </mul>
          </mul>
        </add>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="8" fitness="77.83908795511724" generation="34" index="60" scene="corridor" terrain="rough" map_seed="6417737628267477093" trial_seeds="12272375222105586502">
    <genome version="2">
      <lrf orientation="180" range="220" threshold="105" />
      <horizontal>
        <cos>
          <add>
            <add>
              <add>
                <mul>
                  <pi />
                  <pi />
                </mul>
                <cos>
                  <pi />
                </cos>
              </add>
              <add>
                <sub>
                  <segment_id />
                  <time />
                </sub>
                <sin>
                  <pi />
                </sin>
              </add>
            </add>
            <div>
              <mul>
                <add>
                  <time />
                  <time />
                </add>
                <add>
                  <const value="1.4785240784675615" />
                  <const value="1.5630150212263545" />
                </add>
              </mul>
              <add>
                <add>
                  <time />
                  <time />
                </add>
                <sin>
                  <sin>
                    <sub>
                      <sin>
                        <add>
                          <sub>
                            <segment_id />
                            <time />
                          </sub>
                          <sin>
                            <pi />
                          </sin>
                        </add>
                      </sin>
                      <sub>
                        <time />
                        <const value="1.6154319806467121" />
                      </sub>
                    </sub>
                  </sin>
                </sin>
              </add>
            </div>
          </add>
        </cos>
      </horizontal>
      <vertical>
        <add>
          <sub>
            <add>
              <sin>
                <cos>
                  <div>
                    <pi />
                    <pi />
                  </div>
                </cos>
              </sin>
              <sin>
                <cos>
                  <sub>
                    <div>
                      <lrf />
                      <lrf />
                    </div>
                    <add>
                      <segment_id />
                      <time />
                    </add>
                  </sub>
                </cos>
              </sin>
            </add>
            <mul>
              <sub>
                <cos>
                  <time />
                </cos>
                <mul>
                  <adf />
                  <pi />
                </mul>
              </sub>
              <add>
                <cos>
                  <cos>
                    <pi />
                  </cos>
                </cos>
                <div>
                  <adf />
                  <time />
                </div>
              </add>
            </mul>
          </sub>
          <mul>
            <sub>
              <mul>
                <div>
                  <pi />
                  <pi />
                </div>
                <mul>
                  <div>
                    <pi />
                    <pi />
                  </div>
                  <mul>
                    <mul>
                      <pi />
                      <mul>
                        <sub>
                          <div>
                            <lrf />
                            <lrf />
                          </div>
                          <mul>
                            <segment_id />
                            <add>
                              <mul>
                                <pi />
                                <time />
                              </mul>
                              <sub>
                                <const value="0.9719513331216498" />
                                <const value="1.94254693401325" />
                              </sub>
                            </add>
                          </mul>
                        </sub>
                        <sin>
                          <div>
                            <segment_id />
                            <lrf />
                          </div>
                        </sin>
                      </mul>
                    </mul>
                    <add>
                      <div>
                        <adf />
                        <time />
                      </div>
                      <div>
                        <adf />
                        <time />
                      </div>
                    </add>
                  </mul>
                </mul>
              </mul>
              <mul>
                <mul>
                  <segment_id />
                  <const value="0.34202850121521533" />
                </mul>
                <cos>
                  <pi />
                </cos>
              </mul>
            </sub>
            <mul>
              <sub>
                <div>
                  <lrf />
                  <lrf />
                </div>
                <mul>
                  <segment_id />
                  <add>
                    <mul>
                      <pi />
                      <time />
                    </mul>
                    <sub>
                      <const value="0.9719513331216498" />
                      <const value="1.94254693401325" />
                    </sub>
                  </add>
                </mul>
              </sub>
              <sin>
                <div>
                  <segment_id />
                  <lrf />
                </div>
              </sin>
            </mul>
          </mul>
        </add>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="9" fitness="77.8278982702036" generation="37" index="9" scene="corridor" terrain="rough" map_seed="1300584500316295849" trial_seeds="8824766157611523394">
    <genome version="2">
      <lrf orientation="180" range="220" threshold="156" />
      <horizontal>
        <cos>
          <add>
            <add>
              <sin>
                <pi />
              </sin>
              <add>
                <sub>
                  <segment_id />
                  <time />
                </sub>
                <sin>
                  <pi />
                </sin>
              </add>
            </add>
            <div>
              <sub>
                <const value="0.6705634528638216" />
                <const value="1.6154319806467121" />
              </sub>
              <add>
                <mul>
                  <pi />
                  <pi />
                </mul>
                <cos>
                  <pi />
                </cos>
              </add>
            </div>
          </add>
        </cos>
      </horizontal>
      <vertical>
        <add>
          <sub>
            <add>
              <sin>
                <cos>
                  <div>
                    <pi />
                    <pi />
                  </div>
                </cos>
              </sin>
              <sin>
                <cos>
                  <sub>
                    <div>
                      <lrf />
                      <lrf />
                    </div>
                    <add>
                      <segment_id />
                      <time />
                    </add>
                  </sub>
                </cos>
              </sin>
            </add>
            <mul>
              <sub>
                <cos>
                  <time />
                </cos>
                <mul>
                  <adf />
                  <pi />
                </mul>
              </sub>
              <add>
                <cos>
                  <cos>
                    <pi />
                  </cos>
                </cos>
                <div>
                  <adf />
                  <time />
                </div>
              </add>
            </mul>
          </sub>
          <mul>
            <sub>
              <mul>
                <div>
                  <pi />
                  <pi />
                </div>
                <mul>
                  <div>
                    <pi />
                    <pi />
                  </div>
                  <mul>
                    <mul>
                      <sub>
                        <sub>
                          <mul>
                            <div>
                              <pi />
                              <pi />
                            </div>
                            <add>
                              <cos>
                                <cos>
                                  <pi />
                                </cos>
                              </cos>
                              <div>
                                <adf />
                                <time />
                              </div>
                            </add>
                          </mul>
                          <cos>
                            <mul>
                              <sub>
                                <mul>
                                  <div>
                                    <pi />
                                    <pi />
                                  </div>
                                  <add>
                                    <cos>
                                      <cos>
                                        <pi />
                                      </cos>
                                    </cos>
                                    <div>
                                      <adf />
                                      <time />
                                    </div>
                                  </add>
                                </mul>
                                <mul>
                                  <segment_id />
                                  <pi />
                                </mul>
                              </sub>
                              <sin>
                                <div>
                                  <segment_id />
                                  <lrf />
                                </div>
                              </sin>
                            </mul>
                          </cos>
                        </sub>
                        <cos>
                          <pi />
                        </cos>
                      </sub>
                      <mul>
                        <sub>
                          <div>
                            <lrf />
                            <lrf />
                          </div>
                          <mul>
                            <segment_id />
                            <add>
                              <mul>
                                <pi />
                                <time />
                              </mul>
                              <sub>
                                <const value="0.9719513331216498" />
                                <const value="1.94254693401325" />
                              </sub>
                            </add>
                          </mul>
                        </sub>
                        <sin>
                          <div>
                            <segment_id />
                            <lrf />
                          </div>
                        </sin>
                      </mul>
                    </mul>
                    <add>
                      <div>
                        <adf />
                        <time />
                      </div>
                      <div>
                        <adf />
                        <time />
                      </div>
                    </add>
                  </mul>
                </mul>
              </mul>
              <mul>
                <mul>
                  <segment_id />
                  <const value="0.34202850121521533" />
                </mul>
                <cos>
                  <pi />
                </cos>
              </mul>
            </sub>
            <mul>
              <sub>
                <div>
                  <lrf />
                  <div>
                    <lrf />
                    <lrf />
                  </div>
                </div>
                <mul>
                  <segment_id />
                  <add>
                    <mul>
                      <pi />
                      <time />
                    </mul>
                    <sub>
                      <const value="0.9719513331216498" />
                      <const value="1.94254693401325" />
                    </sub>
                  </add>
                </mul>
              </sub>
              <sin>
                <div>
                  <segment_id />
                  <lrf />
                </div>
              </sin>
            </mul>
          </mul>
        </add>
      </vertical>
    </genome>
  </entry>
</hall_of_fame>
