<?xml version="1.0" encoding="UTF-8"?>
<hall_of_fame version="1" size="10" aggregate="mean">
  <entry stage="2" rank="0" fitness="83.4670236679992" generation="67" index="165" scene="corridor" terrain="rough" map_seed="360936289731116777" trial_seeds="7731824830006364892">
    <genome version="2">
      <lrf orientation="138" range="75" threshold="38" />
      <horizontal>
        <sin>
          <mul>
            <sub>
              <mul>
                <sub>
                  <div>
                    <sin>
                      <segment_id />
                    </sin>
                    <sin>
                      <mul>
                        <sin>
                          <div>
                            <segment_id />
                            <sin>
                              <time />
                            </sin>
                          </div>
                        </sin>
                        <segment_id />
                      </mul>
                    </sin>
                  </div>
                  <sin>
                    <sin>
                      <time />
                    </sin>
                  </sin>
                </sub>
                <segment_id />
              </mul>
              <sin>
                <mul>
                  <sub>
                    <segment_id />
                    <div>
                      <segment_id />
                      <segment_id />
                    </div>
                  </sub>
                  <segment_id />
                </mul>
              </sin>
            </sub>
            <segment_id />
          </mul>
        </sin>
      </horizontal>
      <vertical>
        <add>
          <mul>
            <add>
              <time />
              <adf />
            </add>
            <cos>
              <add>
                <time />
                <segment_id />
              </add>
            </cos>
          </mul>
          <cos>
            <add>
              <time />
              <segment_id />
            </add>
          </cos>
        </add>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="1" fitness="79.84258309734422" generation="33" index="101" scene="corridor" terrain="rough" map_seed="6934265725212462280" trial_seeds="1787449093791028968">
    <genome version="2">
      <lrf orientation="138" range="75" threshold="114" />
      <horizontal>
        <sin>
          <mul>
            <sub>
              <div>
                <segment_id />
                <lrf />
              </div>
              <sin>
                <segment_id />
              </sin>
            </sub>
            <segment_id />
          </mul>
        </sin>
      </horizontal>
      <vertical>
        <add>
          <mul>
            <add>
              <time />
              <adf />
            </add>
            <cos>
              <add>
                <time />
                <segment_id />
              </add>
            </cos>
          </mul>
          <div>
            <mul>
              <add>
                <time />
                <adf />
              </add>
              <const value="0.8984540560251821" />
            </mul>
            <add>
              <add>
                <time />
                <adf />
              </add>
              <div>
                <sin>
                  <sub>
                    <cos>
                      <sub>
                        <sub>
                          <add>
                            <time />
                            <adf />
                          </add>
                          <div>
                            <mul>
                              <adf />
                              <segment_id />
                            </mul>
                            <add>
                              <div>
                                <pi />
                                <segment_id />
                              </div>
                              <mul>
                                <adf />
                                <const value="1.8385989246189127" />
                              </mul>
                            </add>
                          </div>
                        </sub>
                        <sin>
                          <cos>
                            <adf />
                          </cos>
                        </sin>
                      </sub>
                    </cos>
                    <sub>
                      <div>
                        <mul>
                          <const value="1.1931047172584754" />
                          <const value="0.8984540560251821" />
                        </mul>
                        <mul>
                          <const value="1.1931047172584754" />
                          <const value="0.8984540560251821" />
                        </mul>
                      </div>
                      <add>
                        <const value="1.3591092385961228" />
                        <time />
                      </add>
                    </sub>
                  </sub>
                </sin>
                <add>
                  <time />
                  <segment_id />
                </add>
              </div>
            </add>
          </div>
        </add>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="2" fitness="77.75269439761789" generation="52" index="127" scene="corridor" terrain="rough" map_seed="1557858537329299143" trial_seeds="13567673866570550888">
    <genome version="2">
      <lrf orientation="138" range="3" threshold="200" />
      <horizontal>
        <sin>
          <mul>
            <sub>
              <div>
                <segment_id />
                <lrf />
              </div>
              <segment_id />
            </sub>
            <segment_id />
          </mul>
        </sin>
      </horizontal>
      <vertical>
        <add>
          <mul>
            <mul>
              <sub>
                <time />
                <lrf />
              </sub>
              <add>
                <time />
                <const value="0.1888168454593604" />
              </add>
            </mul>
            <cos>
              <add>
                <time />
                <segment_id />
              </add>
            </cos>
          </mul>
          <div>
            <mul>
              <mul>
                <sub>
                  <time />
                  <lrf />
                </sub>
                <add>
                  <time />
                  <const value="0.1888168454593604" />
                </add>
              </mul>
              <mul>
                <add>
                  <time />
                  <adf />
                </add>
                <cos>
                  <add>
                    <time />
                    <segment_id />
                  </add>
                </cos>
              </mul>
            </mul>
            <add>
              <time />
              <segment_id />
            </add>
          </div>
        </add>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="3" fitness="77.57967988693379" generation="73" index="186" scene="corridor" terrain="rough" map_seed="5958840379662396423" trial_seeds="13975117676586055405">
    <genome version="2">
      <lrf orientation="138" range="3" threshold="114" />
      <horizontal>
        <sin>
          <sin>
            <sin>
              <mul>
                <sub>
                  <div>
                    <segment_id />
                    <lrf />
                  </div>
                  <segment_id />
                </sub>
                <segment_id />
              </mul>
            </sin>
          </sin>
        </sin>
      </horizontal>
      <vertical>
        <add>
          <mul>
            <mul>
              <add>
                <time />
                <adf />
              </add>
              <add>
                <time />
                <add>
                  <mul>
                    <mul>
                      <sub>
                        <const value="1.1931047172584754" />
                        <lrf />
                      </sub>
                      <add>
                        <time />
                        <const value="0.1888168454593604" />
                      </add>
                    </mul>
                    <div>
                      <sub>
                        <time />
                        <lrf />
                      </sub>
                      <add>
                        <time />
                        <adf />
                      </add>
                    </div>
                  </mul>
                  <segment_id />
                </add>
              </add>
            </mul>
            <add>
              <mul>
                <mul>
                  <add>
                    <time />
                    <adf />
                  </add>
                  <add>
                    <time />
                    <add>
                      <time />
                      <segment_id />
                    </add>
                  </add>
                </mul>
                <cos>
                  <add>
                    <time />
                    <segment_id />
                  </add>
                </cos>
              </mul>
              <add>
                <time />
                <segment_id />
              </add>
            </add>
          </mul>
          <add>
            <time />
            <mul>
              <add>
                <time />
                <adf />
              </add>
              <cos>
                <div>
                  <add>
                    <time />
                    <adf />
                  </add>
                  <add>
                    <time />
                    <segment_id />
                  </add>
                </div>
              </cos>
            </mul>
          </add>
        </add>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="4" fitness="76.66689649529057" generation="56" index="153" scene="corridor" terrain="rough" map_seed="664300787676378591" trial_seeds="5070712284947644399">
    <genome version="2">
      <lrf orientation="138" range="3" threshold="114" />
      <horizontal>
        <sin>
          <sin>
            <mul>
              <sub>
                <div>
                  <segment_id />
                  <lrf />
                </div>
                <segment_id />
              </sub>
              <segment_id />
            </mul>
          </sin>
        </sin>
      </horizontal>
      <vertical>
        <add>
          <mul>
            <add>
              <time />
              <adf />
            </add>
            <cos>
              <add>
                <time />
                <segment_id />
              </add>
            </cos>
          </mul>
          <div>
            <mul>
              <const value="1.1931047172584754" />
              <const value="0.8984540560251821" />
            </mul>
            <add>
              <add>
                <time />
                <adf />
              </add>
              <div>
                <sin>
                  <sub>
                    <cos>
                      <sub>
                        <sub>
                          <add>
                            <time />
                            <adf />
                          </add>
                          <div>
                            <time />
                            <add>
                              <add>
                                <time />
                                <segment_id />
                              </add>
                              <mul>
                                <adf />
                                <const value="1.8385989246189127" />
                              </mul>
                            </add>
                          </div>
                        </sub>
                        <sin>
                          <add>
                            <time />
                            <const value="0.1888168454593604" />
                          </add>
                        </sin>
                      </sub>
                    </cos>
                    <sub>
                      <div>
                        <mul>
                          <const value="1.1931047172584754" />
                          <const value="0.8984540560251821" />
                        </mul>
                        <mul>
                          <add>
                            <time />
                            <const value="0.1888168454593604" />
                          </add>
                          <add>
                            <time />
                            <const value="0.1888168454593604" />
                          </add>
                        </mul>
                      </div>
                      <cos>
                        <add>
                          <time />
                          <segment_id />
                        </add>
                      </cos>
                    </sub>
                  </sub>
                </sin>
                <add>
                  <time />
                  <segment_id />
                </add>
              </div>
            </add>
          </div>
        </add>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="5" fitness="76.11949665725795" generation="16" index="68" scene="corridor" terrain="rough" map_seed="157837560013410460" trial_seeds="17705717512661881421">
    <genome version="2">
      <lrf orientation="138" range="75" threshold="114" />
      <horizontal>
        <sin>
          <mul>
            <sub>
              <sin>
                <mul>
                  <sub>
                    <div>
                      <segment_id />
                      <lrf />
                    </div>
                    <sin>
                      <segment_id />
                    </sin>
                  </sub>
                  <segment_id />
                </mul>
              </sin>
              <sin>
                <segment_id />
              </sin>
            </sub>
            <segment_id />
          </mul>
        </sin>
      </horizontal>
      <vertical>
        <add>
          <mul>
            <mul>
              <sub>
                <time />
                <lrf />
              </sub>
              <add>
                <time />
                <const value="0.1888168454593604" />
              </add>
            </mul>
            <cos>
              <add>
                <time />
                <segment_id />
              </add>
            </cos>
          </mul>
          <div>
            <add>
              <adf />
              <pi />
            </add>
            <add>
              <add>
                <time />
                <adf />
              </add>
              <div>
                <mul>
                  <const value="1.1931047172584754" />
                  <const value="0.8984540560251821" />
                </mul>
                <add>
                  <add>
                    <add>
                      <time />
                      <add>
                        <time />
                        <segment_id />
                      </add>
                    </add>
                    <add>
                      <segment_id />
                      <time />
                    </add>
                  </add>
                  <add>
                    <time />
                    <adf />
                  </add>
                </add>
              </div>
            </add>
          </div>
        </add>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="6" fitness="74.25365373860909" generation="9" index="68" scene="corridor" terrain="rough" map_seed="6833655728071547245" trial_seeds="9918038099167727337">
    <genome version="2">
      <lrf orientation="138" range="75" threshold="114" />
      <horizontal>
        <sin>
          <mul>
            <sub>
              <div>
                <segment_id />
                <lrf />
              </div>
              <sin>
                <segment_id />
              </sin>
            </sub>
            <segment_id />
          </mul>
        </sin>
      </horizontal>
      <vertical>
        <add>
          <mul>
            <mul>
              <sub>
                <time />
                <lrf />
              </sub>
              <add>
                <time />
                <const value="0.1888168454593604" />
              </add>
            </mul>
            <cos>
              <add>
                <time />
                <segment_id />
              </add>
            </cos>
          </mul>
          <div>
            <mul>
              <const value="1.1931047172584754" />
              <const value="0.8984540560251821" />
            </mul>
            <add>
              <add>
                <time />
                <adf />
              </add>
              <add>
                <time />
                <adf />
              </add>
            </add>
          </div>
        </add>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="7" fitness="72.87365280759067" generation="56" index="85" scene="corridor" terrain="rough" map_seed="664300787676378591" trial_seeds="5070712284947644399">
    <genome version="2">
      <lrf orientation="144" range="75" threshold="200" />
      <horizontal>
        <sub>
          <lrf />
          <div>
            <sin>
              <segment_id />
            </sin>
            <segment_id />
          </div>
        </sub>
      </horizontal>
      <vertical>
        <add>
          <add>
            <mul>
              <add>
                <time />
                <const value="0.1888168454593604" />
              </add>
              <cos>
                <add>
                  <time />
                  <segment_id />
                </add>
              </cos>
            </mul>
            <div>
              <add>
                <time />
                <adf />
              </add>
              <add>
                <add>
                  <time />
                  <add>
                    <div>
                      <sub>
                        <time />
                        <lrf />
                      </sub>
                      <add>
                        <add>
                          <adf />
                          <add>
                            <time />
                            <adf />
                          </add>
                        </add>
                        <add>
                          <time />
                          <adf />
                        </add>
                      </add>
                    </div>
                    <adf />
                  </add>
                </add>
                <add>
                  <time />
                  <adf />
                </add>
              </add>
            </div>
          </add>
          <div>
            <mul>
              <mul>
                <sub>
                  <time />
                  <lrf />
                </sub>
                <add>
                  <time />
                  <const value="0.1888168454593604" />
                </add>
              </mul>
              <div>
                <sub>
                  <time />
                  <lrf />
                </sub>
                <mul>
                  <mul>
                    <pi />
                    <time />
                  </mul>
                  <cos>
                    <add>
                      <time />
                      <segment_id />
                    </add>
                  </cos>
                </mul>
              </div>
            </mul>
            <add>
              <add>
                <time />
                <div>
                  <sin>
                    <sub>
                      <cos>
                        <sub>
                          <sub>
                            <add>
                              <add>
                                <add>
                                  <time />
                                  <adf />
                                </add>
                                <div>
                                  <sub>
                                    <time />
                                    <add>
                                      <time />
                                      <adf />
                                    </add>
                                  </sub>
                                  <add>
                                    <time />
                                    <add>
                                      <adf />
                                      <lrf />
                                    </add>
                                  </add>
                                </div>
                              </add>
                              <adf />
                            </add>
                            <div>
                              <mul>
                                <adf />
                                <segment_id />
                              </mul>
                              <add>
                                <time />
                                <adf />
                              </add>
                            </div>
                          </sub>
                          <sin>
                            <add>
                              <time />
                              <segment_id />
                            </add>
                          </sin>
                        </sub>
                      </cos>
                      <sub>
                        <div>
                          <mul>
                            <const value="1.1931047172584754" />
                            <const value="0.8984540560251821" />
                          </mul>
                          <mul>
                            <const value="1.1931047172584754" />
                            <const value="0.8984540560251821" />
                          </mul>
                        </div>
                        <add>
                          <const value="1.3591092385961228" />
                          <time />
                        </add>
                      </sub>
                    </sub>
                  </sin>
                  <add>
                    <time />
                    <segment_id />
                  </add>
                </div>
              </add>
              <const value="1.1931047172584754" />
            </add>
          </div>
        </add>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="8" fitness="71.72013551266949" generation="78" index="52" scene="corridor" terrain="rough" map_seed="6362207882662910641" trial_seeds="11156149297905958951">
    <genome version="2">
      <lrf orientation="138" range="3" threshold="38" />
      <horizontal>
        <sin>
          <sin>
            <mul>
              <sub>
                <segment_id />
                <div>
                  <segment_id />
                  <segment_id />
                </div>
              </sub>
              <segment_id />
            </mul>
          </sin>
        </sin>
      </horizontal>
      <vertical>
        <mul>
          <div>
            <sub>
              <time />
              <lrf />
            </sub>
            <add>
              <add>
                <adf />
                <div>
                  <add>
                    <add>
                      <time />
                      <add>
                        <segment_id />
                        <adf />
                      </add>
                    </add>
                    <add>
                      <time />
                      <adf />
                    </add>
                  </add>
                  <mul>
                    <const value="0.1888168454593604" />
                    <add>
                      <time />
                      <const value="0.1888168454593604" />
                    </add>
                  </mul>
                </div>
              </add>
              <add>
                <time />
                <const value="0.1888168454593604" />
              </add>
            </add>
          </div>
          <cos>
            <add>
              <time />
              <segment_id />
            </add>
          </cos>
        </mul>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="9" fitness="71.2464131429877" generation="78" index="175" scene="corridor" terrain="rough" map_seed="6362207882662910641" trial_seeds="11156149297905958951">
    <genome version="2">
      <lrf orientation="138" range="3" threshold="38" />
      <horizontal>
        <sin>
          <sin>
            <mul>
              <sub>
                <segment_id />
                <div>
                  <segment_id />
                  <segment_id />
                </div>
              </sub>
              <segment_id />
            </mul>
          </sin>
        </sin>
      </horizontal>
      <vertical>
        <add>
          <div>
            <mul>
              <const value="1.1931047172584754" />
              <const value="0.8984540560251821" />
            </mul>
            <mul>
              <add>
                <time />
                <const value="0.1888168454593604" />
              </add>
              <add>
                <time />
                <const value="0.1888168454593604" />
              </add>
            </mul>
          </div>
          <sin>
            <add>
              <time />
              <segment_id />
            </add>
          </sin>
        </add>
      </vertical>
    </genome>
  </entry>
</hall_of_fame>
