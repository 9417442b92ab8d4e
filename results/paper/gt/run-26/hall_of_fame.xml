<?xml version="1.0" encoding="UTF-8"?>
<hall_of_fame version="1" size="10" aggregate="mean">
  <entry stage="2" rank="0" fitness="120" generation="0" index="29" scene="corridor" terrain="smooth" map_seed="1" trial_seeds="11893385416005419830">
    <genome version="2">
      <lrf orientation="137" range="132" threshold="205" />
      <horizontal>
        <sub>
          <sub>
            <div>
              <sub>
                <cos>
                  <sin>
                    <pi />
                  </sin>
                </cos>
                <add>
                  <div>
                    <pi />
                    <time />
                  </div>
                  <sub>
                    <time />
                    <time />
                  </sub>
                </add>
              </sub>
              <add>
                <mul>
                  <pi />
                  <mul>
                    <const value="0.1300914512330409" />
                    <div>
                      <pi />
                      <time />
                    </div>
                  </mul>
                </mul>
                <sin>
                  <add>
                    <time />
                    <segment_id />
                  </add>
                </sin>
              </add>
            </div>
            <sin>
              <mul>
                <sin>
                  <div>
                    <pi />
                    <time />
                  </div>
                </sin>
                <pi />
              </mul>
            </sin>
          </sub>
          <mul>
            <lrf />
            <sub>
              <lrf />
              <mul>
                <mul>
                  <div>
                    <sin>
                      <cos>
                        <lrf />
                      </cos>
                    </sin>
                    <div>
                      <sub>
                        <time />
                        <pi />
                      </sub>
                      <add>
                        <lrf />
                        <pi />
                      </add>
                    </div>
                  </div>
                  <div>
                    <add>
                      <lrf />
                      <sub>
                        <pi />
                        <sub>
                          <lrf />
                          <lrf />
                        </sub>
                      </sub>
                    </add>
                    <cos>
                      <div>
                        <segment_id />
                        <time />
                      </div>
                    </cos>
                  </div>
                </mul>
                <cos>
                  <add>
                    <cos>
                      <add>
                        <time />
                        <const value="0.9001269789784845" />
                      </add>
                    </cos>
                    <segment_id />
                  </add>
                </cos>
              </mul>
            </sub>
          </mul>
        </sub>
      </horizontal>
      <vertical>
        <sub>
          <sub>
            <mul>
              <pi />
              <adf />
            </mul>
            <mul>
              <mul>
                <pi />
                <adf />
              </mul>
              <const value="1.8727200614514812" />
            </mul>
          </sub>
          <mul>
            <lrf />
            <mul>
              <adf />
              <add>
                <add>
                  <const value="1.827409227160639" />
                  <time />
                </add>
                <add>
                  <sub>
                    <const value="1.05412080994601" />
                    <pi />
                  </sub>
                  <adf />
                </add>
              </add>
            </mul>
          </mul>
        </sub>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="1" fitness="120" generation="0" index="42" scene="corridor" terrain="smooth" map_seed="1" trial_seeds="11893385416005419830">
    <genome version="2">
      <lrf orientation="211" range="229" threshold="195" />
      <horizontal>
        <add>
          <sub>
            <div>
              <sub>
                <time />
                <pi />
              </sub>
              <add>
                <mul>
                  <pi />
                  <sub>
                    <time />
                    <time />
                  </sub>
                </mul>
                <sin>
                  <add>
                    <time />
                    <segment_id />
                  </add>
                </sin>
              </add>
            </div>
            <sin>
              <mul>
                <sin>
                  <div>
                    <pi />
                    <time />
                  </div>
                </sin>
                <pi />
              </mul>
            </sin>
          </sub>
          <mul>
            <lrf />
            <mul>
              <segment_id />
              <add>
                <add>
                  <mul>
                    <pi />
                    <segment_id />
                  </mul>
                  <sub>
                    <add>
                      <lrf />
                      <mul>
                        <pi />
                        <segment_id />
                      </mul>
                    </add>
                    <cos>
                      <mul>
                        <pi />
                        <lrf />
                      </mul>
                    </cos>
                  </sub>
                </add>
                <cos>
                  <div>
                    <cos>
                      <sub>
                        <time />
                        <const value="0.4231596503841284" />
                      </sub>
                    </cos>
                    <time />
                  </div>
                </cos>
              </add>
            </mul>
          </mul>
        </add>
      </horizontal>
      <vertical>
        <add>
          <add>
            <sin>
              <add>
                <time />
                <const value="1.6413578442987233" />
              </add>
            </sin>
            <sub>
              <pi />
              <mul>
                <const value="1.01191906137353" />
                <adf />
              </mul>
            </sub>
          </add>
          <mul>
            <lrf />
            <sub>
              <pi />
              <div>
                <cos>
                  <sub>
                    <const value="1.380323698198065" />
                    <segment_id />
                  </sub>
                </cos>
                <mul>
                  <time />
                  <div>
                    <time />
                    <segment_id />
                  </div>
                </mul>
              </div>
            </sub>
          </mul>
        </add>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="2" fitness="120" generation="0" index="52" scene="corridor" terrain="smooth" map_seed="1" trial_seeds="11893385416005419830">
    <genome version="2">
      <lrf orientation="249" range="176" threshold="119" />
      <horizontal>
        <add>
          <sub>
            <div>
              <sub>
                <time />
                <pi />
              </sub>
              <add>
                <mul>
                  <pi />
                  <sub>
                    <time />
                    <time />
                  </sub>
                </mul>
                <sin>
                  <sin>
                    <add>
                      <time />
                      <segment_id />
                    </add>
                  </sin>
                </sin>
              </add>
            </div>
            <sin>
              <mul>
                <sin>
                  <sin>
                    <mul>
                      <sin>
                        <div>
                          <pi />
                          <time />
                        </div>
                      </sin>
                      <pi />
                    </mul>
                  </sin>
                </sin>
                <pi />
              </mul>
            </sin>
          </sub>
          <mul>
            <lrf />
            <sub>
              <segment_id />
              <div>
                <add>
                  <mul>
                    <const value="1.1906052264298104" />
                    <segment_id />
                  </mul>
                  <mul>
                    <add>
                      <segment_id />
                      <mul>
                        <pi />
                        <segment_id />
                      </mul>
                    </add>
                    <cos>
                      <cos>
                        <mul>
                          <segment_id />
                          <pi />
                        </mul>
                      </cos>
                    </cos>
                  </mul>
                </add>
                <cos>
                  <sub>
                    <cos>
                      <cos>
                        <sub>
                          <cos>
                            <add>
                              <segment_id />
                              <pi />
                            </add>
                          </cos>
                          <lrf />
                        </sub>
                      </cos>
                    </cos>
                    <segment_id />
                  </sub>
                </cos>
              </div>
            </sub>
          </mul>
        </add>
      </horizontal>
      <vertical>
        <sub>
          <mul>
            <mul>
              <pi />
              <adf />
            </mul>
            <const value="1.8727200614514812" />
          </mul>
          <mul>
            <lrf />
            <div>
              <sub>
                <lrf />
                <time />
              </sub>
              <sub>
                <div>
                  <adf />
                  <pi />
                </div>
                <time />
              </sub>
            </div>
          </mul>
        </sub>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="3" fitness="120" generation="0" index="122" scene="corridor" terrain="smooth" map_seed="1" trial_seeds="11893385416005419830">
    <genome version="2">
      <lrf orientation="172" range="93" threshold="21" />
      <horizontal>
        <add>
          <sub>
            <div>
              <sub>
                <cos>
                  <sin>
                    <pi />
                  </sin>
                </cos>
                <add>
                  <div>
                    <pi />
                    <time />
                  </div>
                  <sub>
                    <time />
                    <time />
                  </sub>
                </add>
              </sub>
              <add>
                <mul>
                  <pi />
                  <mul>
                    <const value="0.1300914512330409" />
                    <div>
                      <pi />
                      <time />
                    </div>
                  </mul>
                </mul>
                <sin>
                  <add>
                    <time />
                    <segment_id />
                  </add>
                </sin>
              </add>
            </div>
            <sin>
              <mul>
                <sin>
                  <div>
                    <pi />
                    <time />
                  </div>
                </sin>
                <pi />
              </mul>
            </sin>
          </sub>
          <mul>
            <lrf />
            <div>
              <lrf />
              <add>
                <sub>
                  <div>
                    <sin>
                      <cos>
                        <lrf />
                      </cos>
                    </sin>
                    <sub>
                      <add>
                        <const value="0.9997079719266926" />
                        <lrf />
                      </add>
                      <div>
                        <const value="1.9067380858963259" />
                        <segment_id />
                      </div>
                    </sub>
                  </div>
                  <mul>
                    <sub>
                      <time />
                      <sub>
                        <pi />
                        <mul>
                          <time />
                          <lrf />
                        </mul>
                      </sub>
                    </sub>
                    <cos>
                      <div>
                        <const value="1.479546153983112" />
                        <lrf />
                      </div>
                    </cos>
                  </mul>
                </sub>
                <cos>
                  <add>
                    <cos>
                      <sub>
                        <time />
                        <lrf />
                      </sub>
                    </cos>
                    <const value="1.532786779728865" />
                  </add>
                </cos>
              </add>
            </div>
          </mul>
        </add>
      </horizontal>
      <vertical>
        <add>
          <add>
            <sin>
              <mul>
                <pi />
                <const value="1.6413578442987233" />
              </mul>
            </sin>
            <sub>
              <pi />
              <mul>
                <mul>
                  <pi />
                  <time />
                </mul>
                <adf />
              </mul>
            </sub>
          </add>
          <mul>
            <lrf />
            <add>
              <lrf />
              <sub>
                <cos>
                  <add>
                    <adf />
                    <adf />
                  </add>
                </cos>
                <add>
                  <lrf />
                  <div>
                    <add>
                      <time />
                      <pi />
                    </add>
                    <lrf />
                  </div>
                </add>
              </sub>
            </add>
          </mul>
        </add>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="4" fitness="120" generation="0" index="125" scene="corridor" terrain="smooth" map_seed="1" trial_seeds="11893385416005419830">
    <genome version="2">
      <lrf orientation="196" range="49" threshold="251" />
      <horizontal>
        <add>
          <sub>
            <div>
              <sub>
                <cos>
                  <sin>
                    <pi />
                  </sin>
                </cos>
                <add>
                  <div>
                    <pi />
                    <time />
                  </div>
                  <sub>
                    <time />
                    <time />
                  </sub>
                </add>
              </sub>
              <add>
                <mul>
                  <pi />
                  <mul>
                    <const value="0.1300914512330409" />
                    <div>
                      <pi />
                      <time />
                    </div>
                  </mul>
                </mul>
                <sin>
                  <add>
                    <time />
                    <segment_id />
                  </add>
                </sin>
              </add>
            </div>
            <sin>
              <mul>
                <sin>
                  <div>
                    <pi />
                    <time />
                  </div>
                </sin>
                <pi />
              </mul>
            </sin>
          </sub>
          <mul>
            <lrf />
            <add>
              <lrf />
              <div>
                <mul>
                  <div>
                    <sin>
                      <cos>
                        <lrf />
                      </cos>
                    </sin>
                    <sub>
                      <sub>
                        <time />
                        <lrf />
                      </sub>
                      <div>
                        <segment_id />
                        <segment_id />
                      </div>
                    </sub>
                  </div>
                  <div>
                    <sub>
                      <time />
                      <add>
                        <time />
                        <add>
                          <const value="0.12162784442663943" />
                          <segment_id />
                        </add>
                      </add>
                    </sub>
                    <cos>
                      <div>
                        <const value="1.610586836773092" />
                        <time />
                      </div>
                    </cos>
                  </div>
                </mul>
                <cos>
                  <add>
                    <cos>
                      <mul>
                        <segment_id />
                        <lrf />
                      </mul>
                    </cos>
                    <const value="1.3395470067965984" />
                  </add>
                </cos>
              </div>
            </add>
          </mul>
        </add>
      </horizontal>
      <vertical>
        <sub>
          <sub>
            <mul>
              <pi />
              <adf />
            </mul>
            <mul>
              <mul>
                <pi />
                <adf />
              </mul>
              <const value="1.8727200614514812" />
            </mul>
          </sub>
          <mul>
            <lrf />
            <sub>
              <sub>
                <adf />
                <lrf />
              </sub>
              <add>
                <div>
                  <lrf />
                  <lrf />
                </div>
                <div>
                  <sub>
                    <time />
                    <lrf />
                  </sub>
                  <adf />
                </div>
              </add>
            </sub>
          </mul>
        </sub>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="5" fitness="120" generation="0" index="182" scene="corridor" terrain="smooth" map_seed="1" trial_seeds="11893385416005419830">
    <genome version="2">
      <lrf orientation="7" range="146" threshold="118" />
      <horizontal>
        <add>
          <sub>
            <div>
              <sub>
                <cos>
                  <sin>
                    <pi />
                  </sin>
                </cos>
                <add>
                  <div>
                    <pi />
                    <time />
                  </div>
                  <sub>
                    <time />
                    <time />
                  </sub>
                </add>
              </sub>
              <add>
                <mul>
                  <pi />
                  <mul>
                    <const value="0.1300914512330409" />
                    <div>
                      <pi />
                      <time />
                    </div>
                  </mul>
                </mul>
                <sin>
                  <add>
                    <time />
                    <segment_id />
                  </add>
                </sin>
              </add>
            </div>
            <sin>
              <mul>
                <sin>
                  <div>
                    <pi />
                    <time />
                  </div>
                </sin>
                <pi />
              </mul>
            </sin>
          </sub>
          <mul>
            <lrf />
            <div>
              <cos>
                <pi />
              </cos>
              <div>
                <mul>
                  <mul>
                    <sin>
                      <cos>
                        <const value="1.9843190246023035" />
                      </cos>
                    </sin>
                    <div>
                      <sub>
                        <time />
                        <segment_id />
                      </sub>
                      <div>
                        <segment_id />
                        <const value="0.42371550563683624" />
                      </div>
                    </div>
                  </mul>
                  <sub>
                    <div>
                      <segment_id />
                      <sub>
                        <time />
                        <sub>
                          <lrf />
                          <segment_id />
                        </sub>
                      </sub>
                    </div>
                    <cos>
                      <sub>
                        <pi />
                        <time />
                      </sub>
                    </cos>
                  </sub>
                </mul>
                <cos>
                  <add>
                    <cos>
                      <add>
                        <lrf />
                        <const value="1.6174218293534288" />
                      </add>
                    </cos>
                    <time />
                  </add>
                </cos>
              </div>
            </div>
          </mul>
        </add>
      </horizontal>
      <vertical>
        <sub>
          <add>
            <sin>
              <mul>
                <pi />
                <const value="1.6413578442987233" />
              </mul>
            </sin>
            <sub>
              <pi />
              <mul>
                <mul>
                  <pi />
                  <time />
                </mul>
                <adf />
              </mul>
            </sub>
          </add>
          <mul>
            <lrf />
            <sub>
              <time />
              <sub>
                <cos>
                  <add>
                    <const value="0.5290336533745092" />
                    <time />
                  </add>
                </cos>
                <div>
                  <adf />
                  <div>
                    <div>
                      <adf />
                      <const value="1.567808331869344" />
                    </div>
                    <pi />
                  </div>
                </div>
              </sub>
            </sub>
          </mul>
        </sub>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="6" fitness="116.88841505313518" generation="0" index="15" scene="corridor" terrain="smooth" map_seed="1" trial_seeds="11893385416005419830">
    <genome version="2">
      <lrf orientation="41" range="20" threshold="174" />
      <horizontal>
        <add>
          <sub>
            <div>
              <sub>
                <pi />
                <add>
                  <div>
                    <pi />
                    <time />
                  </div>
                  <mul>
                    <time />
                    <const value="0.01650218602098308" />
                  </mul>
                </add>
              </sub>
              <add>
                <mul>
                  <pi />
                  <mul>
                    <const value="0.1300914512330409" />
                    <div>
                      <pi />
                      <time />
                    </div>
                  </mul>
                </mul>
                <sin>
                  <add>
                    <time />
                    <segment_id />
                  </add>
                </sin>
              </add>
            </div>
            <sin>
              <mul>
                <sin>
                  <div>
                    <pi />
                    <time />
                  </div>
                </sin>
                <pi />
              </mul>
            </sin>
          </sub>
          <mul>
            <lrf />
            <div>
              <add>
                <segment_id />
                <segment_id />
              </add>
              <add>
                <add>
                  <mul>
                    <lrf />
                    <sub>
                      <mul>
                        <time />
                        <const value="1.8261122505491374" />
                      </mul>
                      <div>
                        <segment_id />
                        <lrf />
                      </div>
                    </sub>
                  </mul>
                  <mul>
                    <sub>
                      <segment_id />
                      <add>
                        <time />
                        <mul>
                          <time />
                          <pi />
                        </mul>
                      </add>
                    </sub>
                    <cos>
                      <sub>
                        <segment_id />
                        <time />
                      </sub>
                    </cos>
                  </mul>
                </add>
                <cos>
                  <div>
                    <cos>
                      <sub>
                        <const value="1.2354358032439554" />
                        <const value="1.1037619038279534" />
                      </sub>
                    </cos>
                    <segment_id />
                  </div>
                </cos>
              </add>
            </div>
          </mul>
        </add>
      </horizontal>
      <vertical>
        <add>
          <add>
            <sin>
              <cos>
                <mul>
                  <time />
                  <cos>
                    <adf />
                  </cos>
                </mul>
              </cos>
            </sin>
            <sub>
              <pi />
              <mul>
                <mul>
                  <pi />
                  <time />
                </mul>
                <adf />
              </mul>
            </sub>
          </add>
          <mul>
            <lrf />
            <sub>
              <mul>
                <pi />
                <adf />
              </mul>
              <mul>
                <cos>
                  <sin>
                    <sub>
                      <adf />
                      <sin>
                        <segment_id />
                      </sin>
                    </sub>
                  </sin>
                </cos>
                <div>
                  <segment_id />
                  <div>
                    <sub>
                      <segment_id />
                      <pi />
                    </sub>
                    <segment_id />
                  </div>
                </div>
              </mul>
            </sub>
          </mul>
        </add>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="7" fitness="110.79612642118175" generation="0" index="116" scene="corridor" terrain="smooth" map_seed="1" trial_seeds="11893385416005419830">
    <genome version="2">
      <lrf orientation="6" range="120" threshold="201" />
      <horizontal>
        <sub>
          <sub>
            <div>
              <sub>
                <cos>
                  <sin>
                    <pi />
                  </sin>
                </cos>
                <add>
                  <div>
                    <pi />
                    <time />
                  </div>
                  <sub>
                    <time />
                    <time />
                  </sub>
                </add>
              </sub>
              <add>
                <mul>
                  <pi />
                  <mul>
                    <const value="0.1300914512330409" />
                    <div>
                      <pi />
                      <time />
                    </div>
                  </mul>
                </mul>
                <sin>
                  <add>
                    <time />
                    <segment_id />
                  </add>
                </sin>
              </add>
            </div>
            <sin>
              <mul>
                <sin>
                  <div>
                    <pi />
                    <time />
                  </div>
                </sin>
                <pi />
              </mul>
            </sin>
          </sub>
          <mul>
            <lrf />
            <add>
              <time />
              <add>
                <mul>
                  <div>
                    <sin>
                      <cos>
                        <segment_id />
                      </cos>
                    </sin>
                    <mul>
                      <mul>
                        <lrf />
                        <lrf />
                      </mul>
                      <div>
                        <lrf />
                        <const value="1.3513784767937562" />
                      </div>
                    </mul>
                  </div>
                  <mul>
                    <div>
                      <segment_id />
                      <div>
                        <segment_id />
                        <add>
                          <lrf />
                          <const value="0.6925468063206248" />
                        </add>
                      </div>
                    </div>
                    <cos>
                      <mul>
                        <segment_id />
                        <time />
                      </mul>
                    </cos>
                  </mul>
                </mul>
                <cos>
                  <div>
                    <cos>
                      <mul>
                        <const value="0.13975172992481455" />
                        <const value="0.5743087321287845" />
                      </mul>
                    </cos>
                    <lrf />
                  </div>
                </cos>
              </add>
            </add>
          </mul>
        </sub>
      </horizontal>
      <vertical>
        <add>
          <add>
            <sin>
              <mul>
                <pi />
                <const value="1.6413578442987233" />
              </mul>
            </sin>
            <sub>
              <pi />
              <mul>
                <mul>
                  <pi />
                  <time />
                </mul>
                <adf />
              </mul>
            </sub>
          </add>
          <mul>
            <lrf />
            <div>
              <pi />
              <sub>
                <cos>
                  <add>
                    <time />
                    <adf />
                  </add>
                </cos>
                <mul>
                  <time />
                  <sub>
                    <div>
                      <adf />
                      <lrf />
                    </div>
                    <time />
                  </sub>
                </mul>
              </sub>
            </div>
          </mul>
        </add>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="8" fitness="109.96304381498973" generation="0" index="121" scene="corridor" terrain="smooth" map_seed="1" trial_seeds="11893385416005419830">
    <genome version="2">
      <lrf orientation="125" range="155" threshold="155" />
      <horizontal>
        <sub>
          <sub>
            <div>
              <sub>
                <time />
                <pi />
              </sub>
              <add>
                <mul>
                  <pi />
                  <sub>
                    <time />
                    <time />
                  </sub>
                </mul>
                <sin>
                  <sin>
                    <add>
                      <time />
                      <segment_id />
                    </add>
                  </sin>
                </sin>
              </add>
            </div>
            <sin>
              <mul>
                <sin>
                  <sin>
                    <mul>
                      <sin>
                        <div>
                          <pi />
                          <time />
                        </div>
                      </sin>
                      <pi />
                    </mul>
                  </sin>
                </sin>
                <pi />
              </mul>
            </sin>
          </sub>
          <mul>
            <lrf />
            <add>
              <pi />
              <div>
                <add>
                  <add>
                    <lrf />
                    <time />
                  </add>
                  <mul>
                    <div>
                      <time />
                      <add>
                        <const value="0.8968889223818364" />
                        <lrf />
                      </add>
                    </div>
                    <cos>
                      <cos>
                        <div>
                          <lrf />
                          <pi />
                        </div>
                      </cos>
                    </cos>
                  </mul>
                </add>
                <cos>
                  <div>
                    <cos>
                      <cos>
                        <div>
                          <cos>
                            <mul>
                              <segment_id />
                              <const value="1.556184023589715" />
                            </mul>
                          </cos>
                          <const value="1.731682359183921" />
                        </div>
                      </cos>
                    </cos>
                    <segment_id />
                  </div>
                </cos>
              </div>
            </add>
          </mul>
        </sub>
      </horizontal>
      <vertical>
        <sub>
          <add>
            <sin>
              <cos>
                <mul>
                  <time />
                  <cos>
                    <adf />
                  </cos>
                </mul>
              </cos>
            </sin>
            <sub>
              <pi />
              <mul>
                <mul>
                  <pi />
                  <time />
                </mul>
                <adf />
              </mul>
            </sub>
          </add>
          <mul>
            <lrf />
            <mul>
              <cos>
                <lrf />
              </cos>
              <mul>
                <cos>
                  <sin>
                    <sub>
                      <pi />
                      <sin>
                        <segment_id />
                      </sin>
                    </sub>
                  </sin>
                </cos>
                <div>
                  <adf />
                  <sub>
                    <div>
                      <segment_id />
                      <lrf />
                    </div>
                    <time />
                  </sub>
                </div>
              </mul>
            </mul>
          </mul>
        </sub>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="9" fitness="105.53575557291904" generation="0" index="132" scene="corridor" terrain="smooth" map_seed="1" trial_seeds="11893385416005419830">
    <genome version="2">
      <lrf orientation="255" range="129" threshold="243" />
      <horizontal>
        <add>
          <sub>
            <div>
              <sub>
                <time />
                <pi />
              </sub>
              <add>
                <mul>
                  <pi />
                  <sub>
                    <time />
                    <time />
                  </sub>
                </mul>
                <sin>
                  <add>
                    <time />
                    <segment_id />
                  </add>
                </sin>
              </add>
            </div>
            <sin>
              <mul>
                <sin>
                  <div>
                    <pi />
                    <time />
                  </div>
                </sin>
                <pi />
              </mul>
            </sin>
          </sub>
          <mul>
            <lrf />
            <mul>
              <cos>
                <segment_id />
              </cos>
              <mul>
                <sub>
                  <div>
                    <lrf />
                    <lrf />
                  </div>
                  <div>
                    <div>
                      <lrf />
                      <div>
                        <segment_id />
                        <const value="0.026707576162412483" />
                      </div>
                    </div>
                    <cos>
                      <mul>
                        <pi />
                        <pi />
                      </mul>
                    </cos>
                  </div>
                </sub>
                <cos>
                  <add>
                    <cos>
                      <add>
                        <const value="0.2406995157976064" />
                        <lrf />
                      </add>
                    </cos>
                    <lrf />
                  </add>
                </cos>
              </mul>
            </mul>
          </mul>
        </add>
      </horizontal>
      <vertical>
        <add>
          <add>
            <sin>
              <add>
                <time />
                <const value="1.6413578442987233" />
              </add>
            </sin>
            <sub>
              <pi />
              <mul>
                <const value="1.01191906137353" />
                <adf />
              </mul>
            </sub>
          </add>
          <mul>
            <lrf />
            <sub>
              <sub>
                <adf />
                <segment_id />
              </sub>
              <div>
                <cos>
                  <div>
                    <pi />
                    <pi />
                  </div>
                </cos>
                <div>
                  <time />
                  <sub>
                    <pi />
                    <pi />
                  </sub>
                </div>
              </div>
            </sub>
          </mul>
        </add>
      </vertical>
    </genome>
  </entry>
</hall_of_fame>
