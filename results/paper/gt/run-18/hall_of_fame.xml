<?xml version="1.0" encoding="UTF-8"?>
<hall_of_fame version="1" size="10" aggregate="mean">
  <entry stage="2" rank="0" fitness="120" generation="0" index="6" scene="corridor" terrain="smooth" map_seed="1" trial_seeds="10929415517767106980">
    <genome version="2">
      <lrf orientation="253" range="145" threshold="27" />
      <horizontal>
        <sub>
          <sub>
            <sin>
              <mul>
                <div>
                  <add>
                    <const value="1.0400291692733785" />
                    <time />
                  </add>
                  <cos>
                    <const value="0.33953226983518103" />
                  </cos>
                </div>
                <const value="0.5024262449811996" />
              </mul>
            </sin>
            <mul>
              <div>
                <div>
                  <time />
                  <const value="0.6582540347145609" />
                </div>
                <sub>
                  <const value="0.13108540419115533" />
                  <segment_id />
                </sub>
              </div>
              <sub>
                <mul>
                  <segment_id />
                  <segment_id />
                </mul>
                <mul>
                  <mul>
                    <time />
                    <pi />
                  </mul>
                  <cos>
                    <add>
                      <sub>
                        <time />
                        <segment_id />
                      </sub>
                      <pi />
                    </add>
                  </cos>
                </mul>
              </sub>
            </mul>
          </sub>
          <mul>
            <lrf />
            <sub>
              <sin>
                <const value="0.08613106516748403" />
              </sin>
              <add>
                <cos>
                  <sub>
                    <mul>
                      <div>
                        <lrf />
                        <lrf />
                      </div>
                      <sin>
                        <pi />
                      </sin>
                    </mul>
                    <time />
                  </sub>
                </cos>
                <sub>
                  <sub>
                    <sub>
                      <lrf />
                      <lrf />
                    </sub>
                    <mul>
                      <lrf />
                      <lrf />
                    </mul>
                  </sub>
                  <mul>
                    <sub>
                      <const value="1.9660301535220523" />
                      <time />
                    </sub>
                    <sub>
                      <div>
                        <const value="1.7935370333057588" />
                        <time />
                      </div>
                      <sin>
                        <sub>
                          <div>
                            <pi />
                            <lrf />
                          </div>
                          <time />
                        </sub>
                      </sin>
                    </sub>
                  </mul>
                </sub>
              </add>
            </sub>
          </mul>
        </sub>
      </horizontal>
      <vertical>
        <sub>
          <adf />
          <mul>
            <lrf />
            <sub>
              <time />
              <lrf />
            </sub>
          </mul>
        </sub>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="1" fitness="117.73561525784015" generation="0" index="28" scene="corridor" terrain="smooth" map_seed="1" trial_seeds="10929415517767106980">
    <genome version="2">
      <lrf orientation="62" range="205" threshold="66" />
      <horizontal>
        <add>
          <sub>
            <cos>
              <div>
                <time />
                <add>
                  <sin>
                    <const value="1.5414627113636576" />
                  </sin>
                  <mul>
                    <cos>
                      <mul>
                        <mul>
                          <const value="1.573574625594506" />
                          <add>
                            <const value="1.1588188651821005" />
                            <pi />
                          </add>
                        </mul>
                        <const value="1.0400291692733785" />
                      </mul>
                    </cos>
                    <pi />
                  </mul>
                </add>
              </div>
            </cos>
            <mul>
              <div>
                <div>
                  <time />
                  <const value="0.6582540347145609" />
                </div>
                <cos>
                  <const value="0.33953226983518103" />
                </cos>
              </div>
              <sub>
                <mul>
                  <segment_id />
                  <segment_id />
                </mul>
                <mul>
                  <mul>
                    <time />
                    <pi />
                  </mul>
                  <cos>
                    <add>
                      <sub>
                        <time />
                        <segment_id />
                      </sub>
                      <pi />
                    </add>
                  </cos>
                </mul>
              </sub>
            </mul>
          </sub>
          <mul>
            <lrf />
            <mul>
              <lrf />
              <mul>
                <sin>
                  <add>
                    <segment_id />
                    <mul>
                      <cos>
                        <lrf />
                      </cos>
                      <add>
                        <sin>
                          <add>
                            <add>
                              <lrf />
                              <mul>
                                <lrf />
                                <const value="0.7214624546402735" />
                              </mul>
                            </add>
                            <time />
                          </add>
                        </sin>
                        <lrf />
                      </add>
                    </mul>
                  </add>
                </sin>
                <div>
                  <mul>
                    <sub>
                      <lrf />
                      <time />
                    </sub>
                    <sin>
                      <lrf />
                    </sin>
                  </mul>
                  <add>
                    <div>
                      <pi />
                      <time />
                    </div>
                    <add>
                      <div>
                        <const value="1.6629258793626085" />
                        <lrf />
                      </div>
                      <sin>
                        <sub>
                          <mul>
                            <pi />
                            <const value="0.5977782539050869" />
                          </mul>
                          <segment_id />
                        </sub>
                      </sin>
                    </add>
                  </add>
                </div>
              </mul>
            </mul>
          </mul>
        </add>
      </horizontal>
      <vertical>
        <add>
          <adf />
          <mul>
            <lrf />
            <add>
              <lrf />
              <segment_id />
            </add>
          </mul>
        </add>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="2" fitness="99.48622898760712" generation="0" index="79" scene="corridor" terrain="smooth" map_seed="1" trial_seeds="10929415517767106980">
    <genome version="2">
      <lrf orientation="152" range="221" threshold="2" />
      <horizontal>
        <add>
          <sub>
            <div>
              <cos>
                <div>
                  <time />
                  <const value="0.6582540347145609" />
                </div>
              </cos>
              <cos>
                <pi />
              </cos>
            </div>
            <mul>
              <div>
                <div>
                  <time />
                  <const value="0.6582540347145609" />
                </div>
                <cos>
                  <const value="0.33953226983518103" />
                </cos>
              </div>
              <sub>
                <mul>
                  <segment_id />
                  <segment_id />
                </mul>
                <mul>
                  <mul>
                    <time />
                    <pi />
                  </mul>
                  <cos>
                    <add>
                      <sub>
                        <time />
                        <segment_id />
                      </sub>
                      <pi />
                    </add>
                  </cos>
                </mul>
              </sub>
            </mul>
          </sub>
          <mul>
            <lrf />
            <add>
              <segment_id />
              <mul>
                <add>
                  <sin>
                    <mul>
                      <const value="1.4519240542527063" />
                      <time />
                    </mul>
                  </sin>
                  <sin>
                    <segment_id />
                  </sin>
                </add>
                <sub>
                  <mul>
                    <add>
                      <lrf />
                      <segment_id />
                    </add>
                    <sin>
                      <lrf />
                    </sin>
                  </mul>
                  <mul>
                    <sub>
                      <time />
                      <time />
                    </sub>
                    <sub>
                      <add>
                        <lrf />
                        <const value="0.6794027201762609" />
                      </add>
                      <sin>
                        <sub>
                          <mul>
                            <lrf />
                            <lrf />
                          </mul>
                          <segment_id />
                        </sub>
                      </sin>
                    </sub>
                  </mul>
                </sub>
              </mul>
            </add>
          </mul>
        </add>
      </horizontal>
      <vertical>
        <add>
          <adf />
          <mul>
            <lrf />
            <sub>
              <lrf />
              <const value="0.050692153288593556" />
            </sub>
          </mul>
        </add>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="3" fitness="97.4984080830437" generation="0" index="7" scene="corridor" terrain="smooth" map_seed="1" trial_seeds="10929415517767106980">
    <genome version="2">
      <lrf orientation="78" range="72" threshold="9" />
      <horizontal>
        <sub>
          <sub>
            <div>
              <cos>
                <div>
                  <time />
                  <const value="0.6582540347145609" />
                </div>
              </cos>
              <cos>
                <pi />
              </cos>
            </div>
            <mul>
              <div>
                <div>
                  <time />
                  <const value="0.6582540347145609" />
                </div>
                <cos>
                  <const value="0.33953226983518103" />
                </cos>
              </div>
              <sub>
                <mul>
                  <segment_id />
                  <segment_id />
                </mul>
                <mul>
                  <mul>
                    <time />
                    <pi />
                  </mul>
                  <cos>
                    <add>
                      <sub>
                        <time />
                        <segment_id />
                      </sub>
                      <pi />
                    </add>
                  </cos>
                </mul>
              </sub>
            </mul>
          </sub>
          <mul>
            <lrf />
            <div>
              <time />
              <div>
                <add>
                  <sin>
                    <add>
                      <segment_id />
                      <pi />
                    </add>
                  </sin>
                  <sin>
                    <lrf />
                  </sin>
                </add>
                <add>
                  <mul>
                    <sub>
                      <segment_id />
                      <segment_id />
                    </sub>
                    <sin>
                      <time />
                    </sin>
                  </mul>
                  <div>
                    <div>
                      <const value="1.2290820486346865" />
                      <pi />
                    </div>
                    <div>
                      <div>
                        <segment_id />
                        <lrf />
                      </div>
                      <sin>
                        <sub>
                          <div>
                            <segment_id />
                            <time />
                          </div>
                          <segment_id />
                        </sub>
                      </sin>
                    </div>
                  </div>
                </add>
              </div>
            </div>
          </mul>
        </sub>
      </horizontal>
      <vertical>
        <add>
          <adf />
          <mul>
            <lrf />
            <sub>
              <pi />
              <const value="1.499778275648151" />
            </sub>
          </mul>
        </add>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="4" fitness="94.19865858846059" generation="0" index="120" scene="corridor" terrain="smooth" map_seed="1" trial_seeds="10929415517767106980">
    <genome version="2">
      <lrf orientation="14" range="157" threshold="178" />
      <horizontal>
        <sub>
          <sub>
            <sin>
              <mul>
                <div>
                  <add>
                    <const value="1.0400291692733785" />
                    <time />
                  </add>
                  <cos>
                    <const value="0.33953226983518103" />
                  </cos>
                </div>
                <const value="0.5024262449811996" />
              </mul>
            </sin>
            <mul>
              <div>
                <div>
                  <time />
                  <const value="0.6582540347145609" />
                </div>
                <sub>
                  <const value="0.13108540419115533" />
                  <segment_id />
                </sub>
              </div>
              <sub>
                <mul>
                  <segment_id />
                  <segment_id />
                </mul>
                <mul>
                  <mul>
                    <time />
                    <pi />
                  </mul>
                  <cos>
                    <add>
                      <sub>
                        <time />
                        <segment_id />
                      </sub>
                      <pi />
                    </add>
                  </cos>
                </mul>
              </sub>
            </mul>
          </sub>
          <mul>
            <lrf />
            <div>
              <div>
                <time />
                <time />
              </div>
              <add>
                <cos>
                  <add>
                    <sub>
                      <div>
                        <time />
                        <const value="0.27264945332091584" />
                      </div>
                      <sin>
                        <segment_id />
                      </sin>
                    </sub>
                    <pi />
                  </add>
                </cos>
                <sub>
                  <add>
                    <sub>
                      <pi />
                      <pi />
                    </sub>
                    <add>
                      <pi />
                      <time />
                    </add>
                  </add>
                  <add>
                    <sub>
                      <time />
                      <pi />
                    </sub>
                    <add>
                      <sub>
                        <const value="1.1310612546985481" />
                        <const value="0.3699495722407755" />
                      </sub>
                      <sin>
                        <div>
                          <div>
                            <segment_id />
                            <time />
                          </div>
                          <time />
                        </div>
                      </sin>
                    </add>
                  </add>
                </sub>
              </add>
            </div>
          </mul>
        </sub>
      </horizontal>
      <vertical>
        <sub>
          <adf />
          <mul>
            <lrf />
            <div>
              <lrf />
              <segment_id />
            </div>
          </mul>
        </sub>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="5" fitness="83.36132764235377" generation="0" index="95" scene="corridor" terrain="smooth" map_seed="1" trial_seeds="10929415517767106980">
    <genome version="2">
      <lrf orientation="229" range="249" threshold="252" />
      <horizontal>
        <add>
          <sub>
            <sin>
              <mul>
                <div>
                  <add>
                    <const value="1.0400291692733785" />
                    <time />
                  </add>
                  <cos>
                    <const value="0.33953226983518103" />
                  </cos>
                </div>
                <const value="0.5024262449811996" />
              </mul>
            </sin>
            <mul>
              <const value="0.6582540347145609" />
              <sub>
                <mul>
                  <segment_id />
                  <segment_id />
                </mul>
                <mul>
                  <mul>
                    <time />
                    <pi />
                  </mul>
                  <cos>
                    <add>
                      <sub>
                        <time />
                        <segment_id />
                      </sub>
                      <pi />
                    </add>
                  </cos>
                </mul>
              </sub>
            </mul>
          </sub>
          <mul>
            <lrf />
            <sub>
              <sub>
                <lrf />
                <const value="1.1288234441285212" />
              </sub>
              <div>
                <cos>
                  <sub>
                    <sub>
                      <div>
                        <time />
                        <lrf />
                      </div>
                      <sin>
                        <pi />
                      </sin>
                    </sub>
                    <lrf />
                  </sub>
                </cos>
                <add>
                  <lrf />
                  <mul>
                    <div>
                      <const value="0.3019061669508456" />
                      <lrf />
                    </div>
                    <sub>
                      <add>
                        <const value="1.2384280264317098" />
                        <time />
                      </add>
                      <sin>
                        <div>
                          <div>
                            <pi />
                            <const value="1.0242399762349892" />
                          </div>
                          <lrf />
                        </div>
                      </sin>
                    </sub>
                  </mul>
                </add>
              </div>
            </sub>
          </mul>
        </add>
      </horizontal>
      <vertical>
        <add>
          <adf />
          <mul>
            <lrf />
            <add>
              <const value="1.1654048331120608" />
              <time />
            </add>
          </mul>
        </add>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="6" fitness="82.88365459565287" generation="0" index="181" scene="corridor" terrain="smooth" map_seed="1" trial_seeds="10929415517767106980">
    <genome version="2">
      <lrf orientation="151" range="114" threshold="155" />
      <horizontal>
        <add>
          <sub>
            <div>
              <cos>
                <div>
                  <time />
                  <const value="0.6582540347145609" />
                </div>
              </cos>
              <cos>
                <pi />
              </cos>
            </div>
            <mul>
              <div>
                <div>
                  <time />
                  <const value="0.6582540347145609" />
                </div>
                <cos>
                  <const value="0.33953226983518103" />
                </cos>
              </div>
              <sub>
                <mul>
                  <segment_id />
                  <segment_id />
                </mul>
                <mul>
                  <mul>
                    <time />
                    <pi />
                  </mul>
                  <cos>
                    <add>
                      <sub>
                        <time />
                        <segment_id />
                      </sub>
                      <pi />
                    </add>
                  </cos>
                </mul>
              </sub>
            </mul>
          </sub>
          <mul>
            <lrf />
            <div>
              <cos>
                <segment_id />
              </cos>
              <mul>
                <mul>
                  <sin>
                    <mul>
                      <const value="0.09825016458944402" />
                      <lrf />
                    </mul>
                  </sin>
                  <sin>
                    <lrf />
                  </sin>
                </mul>
                <sub>
                  <sub>
                    <add>
                      <const value="1.4010816921206306" />
                      <segment_id />
                    </add>
                    <sin>
                      <segment_id />
                    </sin>
                  </sub>
                  <mul>
                    <sub>
                      <const value="1.6707667247432674" />
                      <const value="0.8044067546838538" />
                    </sub>
                    <add>
                      <sub>
                        <segment_id />
                        <const value="0.8015315798673461" />
                      </sub>
                      <sin>
                        <div>
                          <div>
                            <segment_id />
                            <const value="0.609294907739846" />
                          </div>
                          <const value="0.8434744679875474" />
                        </div>
                      </sin>
                    </add>
                  </mul>
                </sub>
              </mul>
            </div>
          </mul>
        </add>
      </horizontal>
      <vertical>
        <sub>
          <adf />
          <mul>
            <lrf />
            <mul>
              <cos>
                <segment_id />
              </cos>
              <time />
            </mul>
          </mul>
        </sub>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="7" fitness="82.66479775117136" generation="0" index="101" scene="corridor" terrain="smooth" map_seed="1" trial_seeds="10929415517767106980">
    <genome version="2">
      <lrf orientation="210" range="40" threshold="203" />
      <horizontal>
        <sub>
          <sub>
            <sin>
              <mul>
                <div>
                  <add>
                    <const value="1.0400291692733785" />
                    <time />
                  </add>
                  <cos>
                    <const value="0.33953226983518103" />
                  </cos>
                </div>
                <const value="0.5024262449811996" />
              </mul>
            </sin>
            <mul>
              <const value="0.6582540347145609" />
              <sub>
                <mul>
                  <segment_id />
                  <segment_id />
                </mul>
                <mul>
                  <mul>
                    <time />
                    <pi />
                  </mul>
                  <cos>
                    <add>
                      <sub>
                        <time />
                        <segment_id />
                      </sub>
                      <pi />
                    </add>
                  </cos>
                </mul>
              </sub>
            </mul>
          </sub>
          <mul>
            <lrf />
            <mul>
              <time />
              <div>
                <cos>
                  <sub>
                    <mul>
                      <sub>
                        <time />
                        <lrf />
                      </sub>
                      <sin>
                        <lrf />
                      </sin>
                    </mul>
                    <pi />
                  </sub>
                </cos>
                <sub>
                  <lrf />
                  <add>
                    <sub>
                      <time />
                      <time />
                    </sub>
                    <div>
                      <sub>
                        <pi />
                        <time />
                      </sub>
                      <sin>
                        <sub>
                          <div>
                            <lrf />
                            <time />
                          </div>
                          <const value="1.7253094442163959" />
                        </sub>
                      </sin>
                    </div>
                  </add>
                </sub>
              </div>
            </mul>
          </mul>
        </sub>
      </horizontal>
      <vertical>
        <add>
          <adf />
          <mul>
            <lrf />
            <sub>
              <cos>
                <pi />
              </cos>
              <pi />
            </sub>
          </mul>
        </add>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="8" fitness="82.05706044783261" generation="0" index="1" scene="corridor" terrain="smooth" map_seed="1" trial_seeds="10929415517767106980">
    <genome version="2">
      <lrf orientation="5" range="236" threshold="196" />
      <horizontal>
        <sub>
          <div>
            <cos>
              <div>
                <time />
                <const value="0.6582540347145609" />
              </div>
            </cos>
            <cos>
              <pi />
            </cos>
          </div>
          <mul>
            <div>
              <div>
                <time />
                <const value="0.6582540347145609" />
              </div>
              <cos>
                <const value="0.33953226983518103" />
              </cos>
            </div>
            <sub>
              <mul>
                <segment_id />
                <segment_id />
              </mul>
              <mul>
                <mul>
                  <time />
                  <pi />
                </mul>
                <cos>
                  <add>
                    <sub>
                      <time />
                      <segment_id />
                    </sub>
                    <pi />
                  </add>
                </cos>
              </mul>
            </sub>
          </mul>
        </sub>
      </horizontal>
      <vertical>
        <adf />
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="9" fitness="82.05706044783261" generation="0" index="25" scene="corridor" terrain="smooth" map_seed="1" trial_seeds="10929415517767106980">
    <genome version="2">
      <lrf orientation="213" range="22" threshold="174" />
      <horizontal>
        <add>
          <sub>
            <div>
              <cos>
                <div>
                  <time />
                  <const value="0.6582540347145609" />
                </div>
              </cos>
              <cos>
                <pi />
              </cos>
            </div>
            <mul>
              <div>
                <div>
                  <time />
                  <const value="0.6582540347145609" />
                </div>
                <cos>
                  <const value="0.33953226983518103" />
                </cos>
              </div>
              <sub>
                <mul>
                  <segment_id />
                  <segment_id />
                </mul>
                <mul>
                  <mul>
                    <time />
                    <pi />
                  </mul>
                  <cos>
                    <add>
                      <sub>
                        <time />
                        <segment_id />
                      </sub>
                      <pi />
                    </add>
                  </cos>
                </mul>
              </sub>
            </mul>
          </sub>
          <mul>
            <lrf />
            <div>
              <lrf />
              <div>
                <mul>
                  <sin>
                    <mul>
                      <segment_id />
                      <pi />
                    </mul>
                  </sin>
                  <sin>
                    <const value="1.966250908351875" />
                  </sin>
                </mul>
                <div>
                  <sub>
                    <add>
                      <pi />
                      <segment_id />
                    </add>
                    <sin>
                      <segment_id />
                    </sin>
                  </sub>
                  <mul>
                    <add>
                      <const value="1.9320009871783972" />
                      <pi />
                    </add>
                    <div>
                      <add>
                        <pi />
                        <const value="0.12785924898474077" />
                      </add>
                      <sin>
                        <mul>
                          <div>
                            <segment_id />
                            <lrf />
                          </div>
                          <const value="0.034863407035528926" />
                        </mul>
                      </sin>
                    </div>
                  </mul>
                </div>
              </div>
            </div>
          </mul>
        </add>
      </horizontal>
      <vertical>
        <add>
          <adf />
          <mul>
            <lrf />
            <div>
              <lrf />
              <segment_id />
            </div>
          </mul>
        </add>
      </vertical>
    </genome>
  </entry>
</hall_of_fame>
