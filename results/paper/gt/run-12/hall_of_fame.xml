<?xml version="1.0" encoding="UTF-8"?>
<hall_of_fame version="1" size="10" aggregate="mean">
  <entry stage="2" rank="0" fitness="120" generation="23" index="3" scene="corridor" terrain="rough" map_seed="2279306584983879318" trial_seeds="4319086333812510940">
    <genome version="2">
      <lrf orientation="117" range="14" threshold="251" />
      <horizontal>
        <sub>
          <sin>
            <sin>
              <add>
                <sin>
                  <sub>
                    <sub>
                      <const value="0.5453645188223102" />
                      <const value="0.9531809416528079" />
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
                            <lrf />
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
          <mul>
            <lrf />
            <add>
              <sin>
                <segment_id />
              </sin>
              <cos>
                <cos>
                  <sub>
                    <cos>
                      <div>
                        <cos>
                          <sin>
                            <time />
                          </sin>
                        </cos>
                        <sub>
                          <time />
                          <lrf />
                        </sub>
                      </div>
                    </cos>
                    <mul>
                      <sin>
                        <pi />
                      </sin>
                      <mul>
                        <cos>
                          <cos>
                            <div>
                              <cos>
                                <sin>
                                  <lrf />
                                </sin>
                              </cos>
                              <div>
                                <lrf />
                                <time />
                              </div>
                            </div>
                          </cos>
                        </cos>
                        <sub>
                          <mul>
                            <segment_id />
                            <pi />
                          </mul>
                          <add>
                            <pi />
                            <pi />
                          </add>
                        </sub>
                      </mul>
                    </mul>
                  </sub>
                </cos>
              </cos>
            </add>
          </mul>
        </sub>
      </horizontal>
      <vertical>
        <add>
          <adf />
          <lrf />
        </add>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="1" fitness="103.50929758366875" generation="20" index="161" scene="corridor" terrain="rough" map_seed="7609461127038417242" trial_seeds="17847466246758386793">
    <genome version="2">
      <lrf orientation="117" range="14" threshold="251" />
      <horizontal>
        <sub>
          <sin>
            <sin>
              <add>
                <sin>
                  <sub>
                    <sub>
                      <const value="0.5453645188223102" />
                      <const value="0.9531809416528079" />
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
                            <lrf />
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
          <mul>
            <lrf />
            <add>
              <sin>
                <segment_id />
              </sin>
              <cos>
                <cos>
                  <sub>
                    <cos>
                      <div>
                        <cos>
                          <sin>
                            <time />
                          </sin>
                        </cos>
                        <sub>
                          <time />
                          <lrf />
                        </sub>
                      </div>
                    </cos>
                    <mul>
                      <sin>
                        <pi />
                      </sin>
                      <mul>
                        <sub>
                          <time />
                          <time />
                        </sub>
                        <sub>
                          <mul>
                            <segment_id />
                            <pi />
                          </mul>
                          <add>
                            <pi />
                            <pi />
                          </add>
                        </sub>
                      </mul>
                    </mul>
                  </sub>
                </cos>
              </cos>
            </add>
          </mul>
        </sub>
      </horizontal>
      <vertical>
        <adf />
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="2" fitness="99.286403799581" generation="0" index="79" scene="corridor" terrain="smooth" map_seed="1" trial_seeds="11625441900452950820">
    <genome version="2">
      <lrf orientation="179" range="0" threshold="79" />
      <horizontal>
        <sub>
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
          <mul>
            <lrf />
            <add>
              <cos>
                <time />
              </cos>
              <cos>
                <cos>
                  <div>
                    <cos>
                      <sin>
                        <segment_id />
                      </sin>
                    </cos>
                    <sub>
                      <add>
                        <time />
                        <const value="1.5780789868922804" />
                      </add>
                      <mul>
                        <cos>
                          <mul>
                            <const value="0.5136256304520384" />
                            <time />
                          </mul>
                        </cos>
                        <div>
                          <add>
                            <pi />
                            <pi />
                          </add>
                          <add>
                            <segment_id />
                            <pi />
                          </add>
                        </div>
                      </mul>
                    </sub>
                  </div>
                </cos>
              </cos>
            </add>
          </mul>
        </sub>
      </horizontal>
      <vertical>
        <sub>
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
          <mul>
            <lrf />
            <add>
              <add>
                <pi />
                <adf />
              </add>
              <mul>
                <sub>
                  <time />
                  <pi />
                </sub>
                <sin>
                  <mul>
                    <add>
                      <const value="1.5062231094426504" />
                      <pi />
                    </add>
                    <sin>
                      <sin>
                        <adf />
                      </sin>
                    </sin>
                  </mul>
                </sin>
              </mul>
            </add>
          </mul>
        </sub>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="3" fitness="95.63703421828863" generation="0" index="24" scene="corridor" terrain="smooth" map_seed="1" trial_seeds="11625441900452950820">
    <genome version="2">
      <lrf orientation="253" range="249" threshold="222" />
      <horizontal>
        <sub>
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
          <mul>
            <lrf />
            <mul>
              <sin>
                <time />
              </sin>
              <cos>
                <cos>
                  <mul>
                    <cos>
                      <sin>
                        <pi />
                      </sin>
                    </cos>
                    <div>
                      <div>
                        <time />
                        <segment_id />
                      </div>
                      <div>
                        <cos>
                          <add>
                            <time />
                            <lrf />
                          </add>
                        </cos>
                        <sub>
                          <add>
                            <pi />
                            <lrf />
                          </add>
                          <div>
                            <lrf />
                            <const value="1.0386799097153385" />
                          </div>
                        </sub>
                      </div>
                    </div>
                  </mul>
                </cos>
              </cos>
            </mul>
          </mul>
        </sub>
      </horizontal>
      <vertical>
        <sub>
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
          <mul>
            <lrf />
            <add>
              <sub>
                <adf />
                <pi />
              </sub>
              <sub>
                <sub>
                  <segment_id />
                  <pi />
                </sub>
                <sin>
                  <sin>
                    <pi />
                  </sin>
                </sin>
              </sub>
            </add>
          </mul>
        </sub>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="4" fitness="94.18671640839858" generation="0" index="71" scene="corridor" terrain="smooth" map_seed="1" trial_seeds="11625441900452950820">
    <genome version="2">
      <lrf orientation="192" range="25" threshold="169" />
      <horizontal>
        <sub>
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
          <mul>
            <lrf />
            <mul>
              <cos>
                <const value="1.8600072557946035" />
              </cos>
              <cos>
                <cos>
                  <mul>
                    <cos>
                      <mul>
                        <mul>
                          <div>
                            <div>
                              <lrf />
                              <const value="1.9480269150536544" />
                            </div>
                            <mul>
                              <pi />
                              <const value="0.9386797523017847" />
                            </mul>
                          </div>
                          <div>
                            <sin>
                              <segment_id />
                            </sin>
                            <mul>
                              <const value="1.0937296434085182" />
                              <segment_id />
                            </mul>
                          </div>
                        </mul>
                        <add>
                          <lrf />
                          <const value="0.028780276102815083" />
                        </add>
                      </mul>
                    </cos>
                    <sub>
                      <sin>
                        <lrf />
                      </sin>
                      <mul>
                        <cos>
                          <cos>
                            <sub>
                              <cos>
                                <sin>
                                  <lrf />
                                </sin>
                              </cos>
                              <add>
                                <lrf />
                                <segment_id />
                              </add>
                            </sub>
                          </cos>
                        </cos>
                        <div>
                          <div>
                            <segment_id />
                            <time />
                          </div>
                          <div>
                            <const value="0.1588730623014929" />
                            <time />
                          </div>
                        </div>
                      </mul>
                    </sub>
                  </mul>
                </cos>
              </cos>
            </mul>
          </mul>
        </sub>
      </horizontal>
      <vertical>
        <sub>
          <add>
            <div>
              <pi />
              <adf />
            </div>
            <cos>
              <time />
            </cos>
          </add>
          <mul>
            <lrf />
            <div>
              <sub>
                <const value="1.9290355027918638" />
                <lrf />
              </sub>
              <sub>
                <sub>
                  <const value="1.9415780235384177" />
                  <time />
                </sub>
                <sin>
                  <segment_id />
                </sin>
              </sub>
            </div>
          </mul>
        </sub>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="5" fitness="92.6052345612935" generation="0" index="133" scene="corridor" terrain="smooth" map_seed="1" trial_seeds="11625441900452950820">
    <genome version="2">
      <lrf orientation="140" range="24" threshold="152" />
      <horizontal>
        <sub>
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
          <mul>
            <lrf />
            <sub>
              <const value="1.742761986024167" />
              <cos>
                <cos>
                  <sub>
                    <cos>
                      <sin>
                        <segment_id />
                      </sin>
                    </cos>
                    <sub>
                      <mul>
                        <lrf />
                        <segment_id />
                      </mul>
                      <mul>
                        <cos>
                          <add>
                            <segment_id />
                            <lrf />
                          </add>
                        </cos>
                        <div>
                          <div>
                            <pi />
                            <pi />
                          </div>
                          <mul>
                            <lrf />
                            <const value="0.45684849114767534" />
                          </mul>
                        </div>
                      </mul>
                    </sub>
                  </sub>
                </cos>
              </cos>
            </sub>
          </mul>
        </sub>
      </horizontal>
      <vertical>
        <sub>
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
          <mul>
            <lrf />
            <mul>
              <const value="0.5102123762041104" />
              <mul>
                <sub>
                  <time />
                  <pi />
                </sub>
                <sin>
                  <sub>
                    <add>
                      <lrf />
                      <pi />
                    </add>
                    <sin>
                      <sin>
                        <adf />
                      </sin>
                    </sin>
                  </sub>
                </sin>
              </mul>
            </mul>
          </mul>
        </sub>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="6" fitness="92.08756405036874" generation="0" index="167" scene="corridor" terrain="smooth" map_seed="1" trial_seeds="11625441900452950820">
    <genome version="2">
      <lrf orientation="182" range="213" threshold="214" />
      <horizontal>
        <sub>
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
          <mul>
            <lrf />
            <sub>
              <mul>
                <time />
                <lrf />
              </mul>
              <cos>
                <cos>
                  <div>
                    <cos>
                      <mul>
                        <mul>
                          <sub>
                            <mul>
                              <time />
                              <lrf />
                            </mul>
                            <mul>
                              <lrf />
                              <const value="1.1417301023931756" />
                            </mul>
                          </sub>
                          <add>
                            <sin>
                              <pi />
                            </sin>
                            <div>
                              <const value="1.9307406095094328" />
                              <segment_id />
                            </div>
                          </add>
                        </mul>
                        <mul>
                          <segment_id />
                          <lrf />
                        </mul>
                      </mul>
                    </cos>
                    <mul>
                      <sin>
                        <segment_id />
                      </sin>
                      <div>
                        <cos>
                          <cos>
                            <div>
                              <cos>
                                <sin>
                                  <pi />
                                </sin>
                              </cos>
                              <add>
                                <time />
                                <const value="1.2157617759490624" />
                              </add>
                            </div>
                          </cos>
                        </cos>
                        <div>
                          <add>
                            <pi />
                            <segment_id />
                          </add>
                          <mul>
                            <segment_id />
                            <pi />
                          </mul>
                        </div>
                      </div>
                    </mul>
                  </div>
                </cos>
              </cos>
            </sub>
          </mul>
        </sub>
      </horizontal>
      <vertical>
        <add>
          <add>
            <div>
              <pi />
              <adf />
            </div>
            <cos>
              <time />
            </cos>
          </add>
          <mul>
            <lrf />
            <sub>
              <const value="0.8690600307918466" />
              <sub>
                <mul>
                  <adf />
                  <segment_id />
                </mul>
                <sin>
                  <adf />
                </sin>
              </sub>
            </sub>
          </mul>
        </add>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="7" fitness="89.46227796953447" generation="0" index="87" scene="corridor" terrain="smooth" map_seed="1" trial_seeds="11625441900452950820">
    <genome version="2">
      <lrf orientation="180" range="28" threshold="201" />
      <horizontal>
        <sub>
          <sin>
            <sin>
              <add>
                <sin>
                  <cos>
                    <const value="1.4969459546248012" />
                  </cos>
                </sin>
                <add>
                  <sub>
                    <pi />
                    <pi />
                  </sub>
                  <sub>
                    <sin>
                      <sin>
                        <add>
                          <sin>
                            <const value="1.2275271904420995" />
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
          <mul>
            <lrf />
            <div>
              <lrf />
              <cos>
                <cos>
                  <div>
                    <cos>
                      <sin>
                        <time />
                      </sin>
                    </cos>
                    <div>
                      <mul>
                        <time />
                        <const value="0.3315772117833784" />
                      </mul>
                      <mul>
                        <cos>
                          <cos>
                            <div>
                              <cos>
                                <segment_id />
                              </cos>
                              <sub>
                                <const value="0.09032893025441835" />
                                <const value="0.17007259698209487" />
                              </sub>
                            </div>
                          </cos>
                        </cos>
                        <sub>
                          <add>
                            <pi />
                            <lrf />
                          </add>
                          <div>
                            <lrf />
                            <const value="1.9618898359066013" />
                          </div>
                        </sub>
                      </mul>
                    </div>
                  </div>
                </cos>
              </cos>
            </div>
          </mul>
        </sub>
      </horizontal>
      <vertical>
        <add>
          <add>
            <div>
              <pi />
              <adf />
            </div>
            <add>
              <cos>
                <pi />
              </cos>
              <sin>
                <cos>
                  <add>
                    <cos>
                      <pi />
                    </cos>
                    <sin>
                      <sin>
                        <sin>
                          <mul>
                            <cos>
                              <time />
                            </cos>
                            <add>
                              <time />
                              <segment_id />
                            </add>
                          </mul>
                        </sin>
                      </sin>
                    </sin>
                  </add>
                </cos>
              </sin>
            </add>
          </add>
          <mul>
            <lrf />
            <add>
              <segment_id />
              <mul>
                <mul>
                  <time />
                  <const value="1.5419880982986314" />
                </mul>
                <sub>
                  <sin>
                    <time />
                  </sin>
                  <cos>
                    <sin>
                      <div>
                        <sin>
                          <adf />
                        </sin>
                        <cos>
                          <cos>
                            <cos>
                              <div>
                                <sin>
                                  <adf />
                                </sin>
                                <mul>
                                  <const value="0.2382756315446004" />
                                  <const value="1.6167915145254796" />
                                </mul>
                              </div>
                            </cos>
                          </cos>
                        </cos>
                      </div>
                    </sin>
                  </cos>
                </sub>
              </mul>
            </add>
          </mul>
        </add>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="8" fitness="88.80832242800055" generation="0" index="117" scene="corridor" terrain="smooth" map_seed="1" trial_seeds="11625441900452950820">
    <genome version="2">
      <lrf orientation="156" range="69" threshold="225" />
      <horizontal>
        <add>
          <sin>
            <sin>
              <add>
                <sin>
                  <cos>
                    <const value="1.4969459546248012" />
                  </cos>
                </sin>
                <add>
                  <sub>
                    <pi />
                    <pi />
                  </sub>
                  <sub>
                    <sin>
                      <sin>
                        <add>
                          <sin>
                            <const value="1.2275271904420995" />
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
          <mul>
            <lrf />
            <sub>
              <cos>
                <lrf />
              </cos>
              <cos>
                <cos>
                  <mul>
                    <cos>
                      <sin>
                        <segment_id />
                      </sin>
                    </cos>
                    <mul>
                      <add>
                        <time />
                        <segment_id />
                      </add>
                      <div>
                        <cos>
                          <cos>
                            <mul>
                              <cos>
                                <lrf />
                              </cos>
                              <div>
                                <segment_id />
                                <lrf />
                              </div>
                            </mul>
                          </cos>
                        </cos>
                        <sub>
                          <mul>
                            <segment_id />
                            <pi />
                          </mul>
                          <add>
                            <segment_id />
                            <time />
                          </add>
                        </sub>
                      </div>
                    </mul>
                  </mul>
                </cos>
              </cos>
            </sub>
          </mul>
        </add>
      </horizontal>
      <vertical>
        <add>
          <add>
            <div>
              <pi />
              <adf />
            </div>
            <add>
              <cos>
                <pi />
              </cos>
              <sin>
                <cos>
                  <add>
                    <cos>
                      <pi />
                    </cos>
                    <sin>
                      <sin>
                        <sin>
                          <mul>
                            <cos>
                              <time />
                            </cos>
                            <add>
                              <time />
                              <segment_id />
                            </add>
                          </mul>
                        </sin>
                      </sin>
                    </sin>
                  </add>
                </cos>
              </sin>
            </add>
          </add>
          <mul>
            <lrf />
            <div>
              <sin>
                <lrf />
              </sin>
              <mul>
                <sub>
                  <lrf />
                  <const value="0.5156653388336412" />
                </sub>
                <mul>
                  <sin>
                    <const value="0.9331395965719729" />
                  </sin>
                  <cos>
                    <sin>
                      <sub>
                        <sin>
                          <lrf />
                        </sin>
                        <cos>
                          <cos>
                            <cos>
                              <div>
                                <sin>
                                  <segment_id />
                                </sin>
                                <sub>
                                  <const value="1.7245762981736075" />
                                  <pi />
                                </sub>
                              </div>
                            </cos>
                          </cos>
                        </cos>
                      </sub>
                    </sin>
                  </cos>
                </mul>
              </mul>
            </div>
          </mul>
        </add>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="9" fitness="88.10515408529034" generation="0" index="125" scene="corridor" terrain="smooth" map_seed="1" trial_seeds="11625441900452950820">
    <genome version="2">
      <lrf orientation="135" range="41" threshold="54" />
      <horizontal>
        <add>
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
          <mul>
            <lrf />
            <sub>
              <const value="0.4311218924401694" />
              <cos>
                <cos>
                  <mul>
                    <cos>
                      <add>
                        <mul>
                          <sub>
                            <sub>
                              <lrf />
                              <segment_id />
                            </sub>
                            <add>
                              <pi />
                              <const value="1.4153550251884357" />
                            </add>
                          </sub>
                          <div>
                            <sin>
                              <lrf />
                            </sin>
                            <add>
                              <segment_id />
                              <pi />
                            </add>
                          </div>
                        </mul>
                        <div>
                          <pi />
                          <segment_id />
                        </div>
                      </add>
                    </cos>
                    <mul>
                      <sin>
                        <time />
                      </sin>
                      <mul>
                        <cos>
                          <cos>
                            <sub>
                              <cos>
                                <sin>
                                  <lrf />
                                </sin>
                              </cos>
                              <add>
                                <lrf />
                                <lrf />
                              </add>
                            </sub>
                          </cos>
                        </cos>
                        <div>
                          <div>
                            <segment_id />
                            <pi />
                          </div>
                          <add>
                            <pi />
                            <time />
                          </add>
                        </div>
                      </mul>
                    </mul>
                  </mul>
                </cos>
              </cos>
            </sub>
          </mul>
        </add>
      </horizontal>
      <vertical>
        <add>
          <add>
            <div>
              <pi />
              <adf />
            </div>
            <cos>
              <time />
            </cos>
          </add>
          <mul>
            <lrf />
            <mul>
              <sin>
                <adf />
              </sin>
              <sub>
                <sub>
                  <segment_id />
                  <lrf />
                </sub>
                <sin>
                  <const value="0.3701483158368515" />
                </sin>
              </sub>
            </mul>
          </mul>
        </add>
      </vertical>
    </genome>
  </entry>
</hall_of_fame>
