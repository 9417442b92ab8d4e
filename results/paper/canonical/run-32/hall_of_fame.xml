<?xml version="1.0" encoding="UTF-8"?>
<hall_of_fame version="1" size="10" aggregate="mean">
  <entry stage="2" rank="0" fitness="99.04303546154968" generation="78" index="68" scene="corridor" terrain="rough" map_seed="8710234553079873944" trial_seeds="764413558866040558">
    <genome version="2">
      <lrf orientation="58" range="68" threshold="200" />
      <horizontal>
        <div>
          <cos>
            <add>
              <add>
                <time />
                <add>
                  <lrf />
                  <mul>
                    <lrf />
                    <add>
                      <add>
                        <add>
                          <time />
                          <add>
                            <lrf />
                            <mul>
                              <lrf />
                              <add>
                                <add>
                                  <add>
                                    <pi />
                                    <time />
                                  </add>
                                  <cos>
                                    <segment_id />
                                  </cos>
                                </add>
                                <time />
                              </add>
                            </mul>
                          </add>
                        </add>
                        <time />
                      </add>
                      <time />
                    </add>
                  </mul>
                </add>
              </add>
              <segment_id />
            </add>
          </cos>
          <cos>
            <pi />
          </cos>
        </div>
      </horizontal>
      <vertical>
        <sin>
          <sin>
            <sub>
              <const value="1.2387543931004112" />
              <sub>
                <div>
                  <add>
                    <sin>
                      <const value="0.9060656199548134" />
                    </sin>
                    <div>
                      <lrf />
                      <pi />
                    </div>
                  </add>
                  <cos>
                    <sin>
                      <add>
                        <sub>
                          <adf />
                          <mul>
                            <sin>
                              <add>
                                <cos>
                                  <sin>
                                    <sin>
                                      <time />
                                    </sin>
                                  </sin>
                                </cos>
                                <cos>
                                  <segment_id />
                                </cos>
                              </add>
                            </sin>
                            <add>
                              <const value="1.2387543931004112" />
                              <time />
                            </add>
                          </mul>
                        </sub>
                        <sin>
                          <mul>
                            <time />
                            <lrf />
                          </mul>
                        </sin>
                      </add>
                    </sin>
                  </cos>
                </div>
                <add>
                  <mul>
                    <time />
                    <lrf />
                  </mul>
                  <add>
                    <segment_id />
                    <add>
                      <const value="1.2387543931004112" />
                      <time />
                    </add>
                  </add>
                </add>
              </sub>
            </sub>
          </sin>
        </sin>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="1" fitness="84.96236032295683" generation="75" index="106" scene="corridor" terrain="rough" map_seed="950235807804336182" trial_seeds="14581580339271634872">
    <genome version="2">
      <lrf orientation="58" range="68" threshold="200" />
      <horizontal>
        <div>
          <cos>
            <add>
              <add>
                <time />
                <add>
                  <lrf />
                  <mul>
                    <lrf />
                    <add>
                      <time />
                      <add>
                        <lrf />
                        <add>
                          <time />
                          <add>
                            <lrf />
                            <add>
                              <mul>
                                <div>
                                  <add>
                                    <cos>
                                      <pi />
                                    </cos>
                                    <cos>
                                      <add>
                                        <segment_id />
                                        <pi />
                                      </add>
                                    </cos>
                                  </add>
                                  <cos>
                                    <sin>
                                      <time />
                                    </sin>
                                  </cos>
                                </div>
                                <mul>
                                  <segment_id />
                                  <cos>
                                    <segment_id />
                                  </cos>
                                </mul>
                              </mul>
                              <cos>
                                <add>
                                  <segment_id />
                                  <pi />
                                </add>
                              </cos>
                            </add>
                          </add>
                        </add>
                      </add>
                    </add>
                  </mul>
                </add>
              </add>
              <segment_id />
            </add>
          </cos>
          <cos>
            <pi />
          </cos>
        </div>
      </horizontal>
      <vertical>
        <sin>
          <sin>
            <sub>
              <const value="1.2387543931004112" />
              <sub>
                <div>
                  <add>
                    <sin>
                      <const value="0.9060656199548134" />
                    </sin>
                    <div>
                      <lrf />
                      <pi />
                    </div>
                  </add>
                  <cos>
                    <sin>
                      <add>
                        <sub>
                          <adf />
                          <mul>
                            <sin>
                              <add>
                                <cos>
                                  <sin>
                                    <sin>
                                      <time />
                                    </sin>
                                  </sin>
                                </cos>
                                <cos>
                                  <segment_id />
                                </cos>
                              </add>
                            </sin>
                            <add>
                              <const value="1.2387543931004112" />
                              <time />
                            </add>
                          </mul>
                        </sub>
                        <cos>
                          <add>
                            <add>
                              <segment_id />
                              <add>
                                <add>
                                  <sin>
                                    <add>
                                      <mul>
                                        <add>
                                          <cos>
                                            <sin>
                                              <cos>
                                                <sin>
                                                  <time />
                                                </sin>
                                              </cos>
                                            </sin>
                                          </cos>
                                          <sin>
                                            <time />
                                          </sin>
                                        </add>
                                        <sin>
                                          <time />
                                        </sin>
                                      </mul>
                                      <add>
                                        <sin>
                                          <add>
                                            <cos>
                                              <add>
                                                <segment_id />
                                                <add>
                                                  <const value="1.2387543931004112" />
                                                  <time />
                                                </add>
                                              </add>
                                            </cos>
                                            <add>
                                              <cos>
                                                <segment_id />
                                              </cos>
                                              <adf />
                                            </add>
                                          </add>
                                        </sin>
                                        <adf />
                                      </add>
                                    </add>
                                  </sin>
                                  <time />
                                </add>
                                <time />
                              </add>
                            </add>
                            <add>
                              <segment_id />
                              <add>
                                <const value="1.2387543931004112" />
                                <time />
                              </add>
                            </add>
                          </add>
                        </cos>
                      </add>
                    </sin>
                  </cos>
                </div>
                <add>
                  <mul>
                    <time />
                    <lrf />
                  </mul>
                  <add>
                    <segment_id />
                    <add>
                      <const value="1.2387543931004112" />
                      <time />
                    </add>
                  </add>
                </add>
              </sub>
            </sub>
          </sin>
        </sin>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="2" fitness="82.55384493266693" generation="76" index="18" scene="corridor" terrain="rough" map_seed="363020525168970661" trial_seeds="11111546356232820775">
    <genome version="2">
      <lrf orientation="58" range="68" threshold="200" />
      <horizontal>
        <div>
          <cos>
            <add>
              <add>
                <time />
                <add>
                  <lrf />
                  <mul>
                    <lrf />
                    <add>
                      <add>
                        <cos>
                          <time />
                        </cos>
                        <time />
                      </add>
                      <time />
                    </add>
                  </mul>
                </add>
              </add>
              <segment_id />
            </add>
          </cos>
          <cos>
            <pi />
          </cos>
        </div>
      </horizontal>
      <vertical>
        <sin>
          <sin>
            <sub>
              <const value="1.2387543931004112" />
              <sub>
                <div>
                  <add>
                    <sin>
                      <const value="0.9060656199548134" />
                    </sin>
                    <div>
                      <lrf />
                      <pi />
                    </div>
                  </add>
                  <cos>
                    <sin>
                      <add>
                        <sin>
                          <const value="0.9060656199548134" />
                        </sin>
                        <cos>
                          <add>
                            <add>
                              <segment_id />
                              <add>
                                <add>
                                  <sin>
                                    <add>
                                      <mul>
                                        <add>
                                          <cos>
                                            <sin>
                                              <cos>
                                                <sin>
                                                  <time />
                                                </sin>
                                              </cos>
                                            </sin>
                                          </cos>
                                          <sin>
                                            <time />
                                          </sin>
                                        </add>
                                        <sin>
                                          <time />
                                        </sin>
                                      </mul>
                                      <add>
                                        <sin>
                                          <add>
                                            <cos>
                                              <add>
                                                <segment_id />
                                                <add>
                                                  <const value="1.2387543931004112" />
                                                  <time />
                                                </add>
                                              </add>
                                            </cos>
                                            <add>
                                              <cos>
                                                <segment_id />
                                              </cos>
                                              <adf />
                                            </add>
                                          </add>
                                        </sin>
                                        <adf />
                                      </add>
                                    </add>
                                  </sin>
                                  <time />
                                </add>
                                <time />
                              </add>
                            </add>
                            <add>
                              <segment_id />
                              <add>
                                <const value="1.2387543931004112" />
                                <time />
                              </add>
                            </add>
                          </add>
                        </cos>
                      </add>
                    </sin>
                  </cos>
                </div>
                <add>
                  <mul>
                    <time />
                    <lrf />
                  </mul>
                  <add>
                    <segment_id />
                    <add>
                      <const value="1.2387543931004112" />
                      <time />
                    </add>
                  </add>
                </add>
              </sub>
            </sub>
          </sin>
        </sin>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="3" fitness="81.4259307765832" generation="75" index="2" scene="corridor" terrain="rough" map_seed="950235807804336182" trial_seeds="14581580339271634872">
    <genome version="2">
      <lrf orientation="58" range="68" threshold="240" />
      <horizontal>
        <div>
          <cos>
            <add>
              <add>
                <time />
                <add>
                  <lrf />
                  <cos>
                    <pi />
                  </cos>
                </add>
              </add>
              <segment_id />
            </add>
          </cos>
          <cos>
            <pi />
          </cos>
        </div>
      </horizontal>
      <vertical>
        <sin>
          <sin>
            <sub>
              <const value="1.2387543931004112" />
              <sub>
                <div>
                  <add>
                    <sin>
                      <const value="0.9060656199548134" />
                    </sin>
                    <div>
                      <lrf />
                      <pi />
                    </div>
                  </add>
                  <cos>
                    <sin>
                      <add>
                        <sub>
                          <adf />
                          <mul>
                            <sin>
                              <add>
                                <cos>
                                  <sin>
                                    <sin>
                                      <time />
                                    </sin>
                                  </sin>
                                </cos>
                                <cos>
                                  <segment_id />
                                </cos>
                              </add>
                            </sin>
                            <add>
                              <const value="1.2387543931004112" />
                              <time />
                            </add>
                          </mul>
                        </sub>
                        <cos>
                          <add>
                            <add>
                              <segment_id />
                              <add>
                                <add>
                                  <sin>
                                    <add>
                                      <mul>
                                        <add>
                                          <cos>
                                            <sin>
                                              <cos>
                                                <sin>
                                                  <time />
                                                </sin>
                                              </cos>
                                            </sin>
                                          </cos>
                                          <sin>
                                            <time />
                                          </sin>
                                        </add>
                                        <sin>
                                          <time />
                                        </sin>
                                      </mul>
                                      <add>
                                        <sin>
                                          <add>
                                            <cos>
                                              <add>
                                                <segment_id />
                                                <add>
                                                  <const value="1.2387543931004112" />
                                                  <time />
                                                </add>
                                              </add>
                                            </cos>
                                            <add>
                                              <cos>
                                                <segment_id />
                                              </cos>
                                              <adf />
                                            </add>
                                          </add>
                                        </sin>
                                        <adf />
                                      </add>
                                    </add>
                                  </sin>
                                  <time />
                                </add>
                                <time />
                              </add>
                            </add>
                            <add>
                              <segment_id />
                              <add>
                                <const value="1.2387543931004112" />
                                <time />
                              </add>
                            </add>
                          </add>
                        </cos>
                      </add>
                    </sin>
                  </cos>
                </div>
                <add>
                  <mul>
                    <time />
                    <lrf />
                  </mul>
                  <add>
                    <segment_id />
                    <add>
                      <const value="1.2387543931004112" />
                      <time />
                    </add>
                  </add>
                </add>
              </sub>
            </sub>
          </sin>
        </sin>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="4" fitness="80.26705981788623" generation="72" index="63" scene="corridor" terrain="rough" map_seed="3404787693500125432" trial_seeds="17408291510169805492">
    <genome version="2">
      <lrf orientation="58" range="68" threshold="200" />
      <horizontal>
        <div>
          <cos>
            <add>
              <add>
                <time />
                <add>
                  <lrf />
                  <mul>
                    <lrf />
                    <add>
                      <cos>
                        <time />
                      </cos>
                      <time />
                    </add>
                  </mul>
                </add>
              </add>
              <segment_id />
            </add>
          </cos>
          <segment_id />
        </div>
      </horizontal>
      <vertical>
        <sin>
          <sin>
            <sub>
              <const value="1.2387543931004112" />
              <add>
                <mul>
                  <div>
                    <lrf />
                    <pi />
                  </div>
                  <lrf />
                </mul>
                <add>
                  <segment_id />
                  <add>
                    <const value="1.2387543931004112" />
                    <time />
                  </add>
                </add>
              </add>
            </sub>
          </sin>
        </sin>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="5" fitness="80.17202926762576" generation="79" index="23" scene="corridor" terrain="rough" map_seed="1781098594095258459" trial_seeds="1651680768185154222">
    <genome version="2">
      <lrf orientation="58" range="68" threshold="240" />
      <horizontal>
        <div>
          <cos>
            <add>
              <add>
                <time />
                <add>
                  <lrf />
                  <mul>
                    <lrf />
                    <add>
                      <time />
                      <add>
                        <lrf />
                        <add>
                          <time />
                          <add>
                            <lrf />
                            <add>
                              <mul>
                                <div>
                                  <add>
                                    <cos>
                                      <pi />
                                    </cos>
                                    <cos>
                                      <add>
                                        <segment_id />
                                        <pi />
                                      </add>
                                    </cos>
                                  </add>
                                  <cos>
                                    <sin>
                                      <time />
                                    </sin>
                                  </cos>
                                </div>
                                <mul>
                                  <segment_id />
                                  <cos>
                                    <segment_id />
                                  </cos>
                                </mul>
                              </mul>
                              <cos>
                                <add>
                                  <segment_id />
                                  <pi />
                                </add>
                              </cos>
                            </add>
                          </add>
                        </add>
                      </add>
                    </add>
                  </mul>
                </add>
              </add>
              <segment_id />
            </add>
          </cos>
          <cos>
            <pi />
          </cos>
        </div>
      </horizontal>
      <vertical>
        <sin>
          <sin>
            <sub>
              <const value="1.2387543931004112" />
              <sub>
                <div>
                  <add>
                    <sin>
                      <const value="0.9060656199548134" />
                    </sin>
                    <div>
                      <lrf />
                      <pi />
                    </div>
                  </add>
                  <cos>
                    <sin>
                      <add>
                        <sub>
                          <adf />
                          <mul>
                            <div>
                              <lrf />
                              <pi />
                            </div>
                            <add>
                              <const value="1.2387543931004112" />
                              <time />
                            </add>
                          </mul>
                        </sub>
                        <mul>
                          <add>
                            <cos>
                              <sin>
                                <add>
                                  <time />
                                  <adf />
                                </add>
                              </sin>
                            </cos>
                            <div>
                              <add>
                                <sin>
                                  <sin>
                                    <const value="0.9060656199548134" />
                                  </sin>
                                </sin>
                                <div>
                                  <lrf />
                                  <pi />
                                </div>
                              </add>
                              <sin>
                                <add>
                                  <sub>
                                    <adf />
                                    <mul>
                                      <sin>
                                        <add>
                                          <cos>
                                            <sin>
                                              <sin>
                                                <time />
                                              </sin>
                                            </sin>
                                          </cos>
                                          <cos>
                                            <segment_id />
                                          </cos>
                                        </add>
                                      </sin>
                                      <add>
                                        <const value="1.2387543931004112" />
                                        <time />
                                      </add>
                                    </mul>
                                  </sub>
                                  <cos>
                                    <add>
                                      <sin>
                                        <time />
                                      </sin>
                                      <add>
                                        <segment_id />
                                        <add>
                                          <const value="1.2387543931004112" />
                                          <time />
                                        </add>
                                      </add>
                                    </add>
                                  </cos>
                                </add>
                              </sin>
                            </div>
                          </add>
                          <add>
                            <time />
                            <adf />
                          </add>
                        </mul>
                      </add>
                    </sin>
                  </cos>
                </div>
                <add>
                  <mul>
                    <time />
                    <lrf />
                  </mul>
                  <add>
                    <segment_id />
                    <add>
                      <const value="1.2387543931004112" />
                      <time />
                    </add>
                  </add>
                </add>
              </sub>
            </sub>
          </sin>
        </sin>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="6" fitness="79.44337749290652" generation="77" index="121" scene="corridor" terrain="rough" map_seed="7055281318579504586" trial_seeds="17367606503506719471">
    <genome version="2">
      <lrf orientation="58" range="68" threshold="200" />
      <horizontal>
        <div>
          <cos>
            <add>
              <add>
                <time />
                <add>
                  <lrf />
                  <mul>
                    <lrf />
                    <add>
                      <time />
                      <add>
                        <lrf />
                        <add>
                          <time />
                          <add>
                            <lrf />
                            <add>
                              <mul>
                                <div>
                                  <add>
                                    <cos>
                                      <pi />
                                    </cos>
                                    <cos>
                                      <add>
                                        <segment_id />
                                        <pi />
                                      </add>
                                    </cos>
                                  </add>
                                  <cos>
                                    <sin>
                                      <time />
                                    </sin>
                                  </cos>
                                </div>
                                <mul>
                                  <segment_id />
                                  <cos>
                                    <segment_id />
                                  </cos>
                                </mul>
                              </mul>
                              <cos>
                                <add>
                                  <segment_id />
                                  <pi />
                                </add>
                              </cos>
                            </add>
                          </add>
                        </add>
                      </add>
                    </add>
                  </mul>
                </add>
              </add>
              <segment_id />
            </add>
          </cos>
          <cos>
            <pi />
          </cos>
        </div>
      </horizontal>
      <vertical>
        <sin>
          <sin>
            <sub>
              <const value="1.2387543931004112" />
              <sub>
                <div>
                  <add>
                    <sin>
                      <const value="0.9060656199548134" />
                    </sin>
                    <div>
                      <lrf />
                      <pi />
                    </div>
                  </add>
                  <cos>
                    <sin>
                      <add>
                        <sub>
                          <adf />
                          <mul>
                            <sin>
                              <add>
                                <sin>
                                  <const value="0.9060656199548134" />
                                </sin>
                                <cos>
                                  <segment_id />
                                </cos>
                              </add>
                            </sin>
                            <add>
                              <const value="1.2387543931004112" />
                              <time />
                            </add>
                          </mul>
                        </sub>
                        <cos>
                          <add>
                            <add>
                              <segment_id />
                              <add>
                                <add>
                                  <sin>
                                    <add>
                                      <mul>
                                        <add>
                                          <cos>
                                            <sin>
                                              <cos>
                                                <sin>
                                                  <time />
                                                </sin>
                                              </cos>
                                            </sin>
                                          </cos>
                                          <sin>
                                            <time />
                                          </sin>
                                        </add>
                                        <sin>
                                          <time />
                                        </sin>
                                      </mul>
                                      <add>
                                        <sin>
                                          <add>
                                            <cos>
                                              <add>
                                                <segment_id />
                                                <add>
                                                  <const value="1.2387543931004112" />
                                                  <time />
                                                </add>
                                              </add>
                                            </cos>
                                            <add>
                                              <cos>
                                                <segment_id />
                                              </cos>
                                              <adf />
                                            </add>
                                          </add>
                                        </sin>
                                        <adf />
                                      </add>
                                    </add>
                                  </sin>
                                  <time />
                                </add>
                                <time />
                              </add>
                            </add>
                            <add>
                              <segment_id />
                              <add>
                                <const value="1.2387543931004112" />
                                <time />
                              </add>
                            </add>
                          </add>
                        </cos>
                      </add>
                    </sin>
                  </cos>
                </div>
                <add>
                  <mul>
                    <time />
                    <lrf />
                  </mul>
                  <add>
                    <segment_id />
                    <add>
                      <const value="1.2387543931004112" />
                      <time />
                    </add>
                  </add>
                </add>
              </sub>
            </sub>
          </sin>
        </sin>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="7" fitness="76.23901452410048" generation="69" index="175" scene="corridor" terrain="rough" map_seed="4082362455179017731" trial_seeds="5867823881931778903">
    <genome version="2">
      <lrf orientation="58" range="68" threshold="240" />
      <horizontal>
        <div>
          <cos>
            <add>
              <add>
                <time />
                <add>
                  <lrf />
                  <mul>
                    <lrf />
                    <add>
                      <add>
                        <cos>
                          <time />
                        </cos>
                        <time />
                      </add>
                      <time />
                    </add>
                  </mul>
                </add>
              </add>
              <segment_id />
            </add>
          </cos>
          <cos>
            <pi />
          </cos>
        </div>
      </horizontal>
      <vertical>
        <sin>
          <sin>
            <sub>
              <const value="1.2387543931004112" />
              <sub>
                <div>
                  <add>
                    <sin>
                      <const value="0.9060656199548134" />
                    </sin>
                    <div>
                      <lrf />
                      <pi />
                    </div>
                  </add>
                  <cos>
                    <sin>
                      <add>
                        <sub>
                          <adf />
                          <mul>
                            <sin>
                              <add>
                                <cos>
                                  <sin>
                                    <sin>
                                      <time />
                                    </sin>
                                  </sin>
                                </cos>
                                <cos>
                                  <segment_id />
                                </cos>
                              </add>
                            </sin>
                            <add>
                              <const value="1.2387543931004112" />
                              <time />
                            </add>
                          </mul>
                        </sub>
                        <cos>
                          <add>
                            <add>
                              <segment_id />
                              <add>
                                <add>
                                  <sin>
                                    <add>
                                      <mul>
                                        <add>
                                          <cos>
                                            <sin>
                                              <cos>
                                                <sin>
                                                  <time />
                                                </sin>
                                              </cos>
                                            </sin>
                                          </cos>
                                          <cos>
                                            <segment_id />
                                          </cos>
                                        </add>
                                        <sin>
                                          <time />
                                        </sin>
                                      </mul>
                                      <add>
                                        <sin>
                                          <add>
                                            <cos>
                                              <add>
                                                <segment_id />
                                                <add>
                                                  <const value="1.2387543931004112" />
                                                  <time />
                                                </add>
                                              </add>
                                            </cos>
                                            <add>
                                              <cos>
                                                <segment_id />
                                              </cos>
                                              <adf />
                                            </add>
                                          </add>
                                        </sin>
                                        <adf />
                                      </add>
                                    </add>
                                  </sin>
                                  <time />
                                </add>
                                <time />
                              </add>
                            </add>
                            <add>
                              <segment_id />
                              <add>
                                <const value="1.2387543931004112" />
                                <time />
                              </add>
                            </add>
                          </add>
                        </cos>
                      </add>
                    </sin>
                  </cos>
                </div>
                <add>
                  <mul>
                    <time />
                    <lrf />
                  </mul>
                  <add>
                    <segment_id />
                    <add>
                      <const value="1.2387543931004112" />
                      <time />
                    </add>
                  </add>
                </add>
              </sub>
            </sub>
          </sin>
        </sin>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="8" fitness="75.58111261974834" generation="6" index="145" scene="corridor" terrain="smooth" map_seed="1" trial_seeds="7919553376792359264">
    <genome version="2">
      <lrf orientation="139" range="174" threshold="99" />
      <horizontal>
        <add>
          <add>
            <cos>
              <pi />
            </cos>
            <mul>
              <lrf />
              <lrf />
            </mul>
          </add>
          <cos>
            <add>
              <add>
                <lrf />
                <const value="0.7293828199688643" />
              </add>
              <cos>
                <const value="1.347567280325252" />
              </cos>
            </add>
          </cos>
        </add>
      </horizontal>
      <vertical>
        <cos>
          <add>
            <mul>
              <time />
              <lrf />
            </mul>
            <add>
              <segment_id />
              <add>
                <const value="1.2387543931004112" />
                <time />
              </add>
            </add>
          </add>
        </cos>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="9" fitness="72.85493442654011" generation="50" index="197" scene="corridor" terrain="rough" map_seed="1698930495496108840" trial_seeds="5125756171320780293">
    <genome version="2">
      <lrf orientation="223" range="68" threshold="200" />
      <horizontal>
        <add>
          <cos>
            <mul>
              <const value="1.4673929863209607" />
              <pi />
            </mul>
          </cos>
          <cos>
            <add>
              <time />
              <add>
                <cos>
                  <mul>
                    <add>
                      <cos>
                        <segment_id />
                      </cos>
                      <mul>
                        <const value="1.4673929863209607" />
                        <pi />
                      </mul>
                    </add>
                    <mul>
                      <sin>
                        <time />
                      </sin>
                      <cos>
                        <segment_id />
                      </cos>
                    </mul>
                  </mul>
                </cos>
                <mul>
                  <segment_id />
                  <cos>
                    <cos>
                      <time />
                    </cos>
                  </cos>
                </mul>
              </add>
            </add>
          </cos>
        </add>
      </horizontal>
      <vertical>
        <sin>
          <sin>
            <sub>
              <div>
                <add>
                  <sin>
                    <const value="0.9060656199548134" />
                  </sin>
                  <div>
                    <lrf />
                    <pi />
                  </div>
                </add>
                <cos>
                  <sin>
                    <add>
                      <sub>
                        <adf />
                        <mul>
                          <segment_id />
                          <add>
                            <add>
                              <const value="1.2387543931004112" />
                              <time />
                            </add>
                            <time />
                          </add>
                        </mul>
                      </sub>
                      <add>
                        <segment_id />
                        <add>
                          <const value="1.2387543931004112" />
                          <time />
                        </add>
                      </add>
                    </add>
                  </sin>
                </cos>
              </div>
              <add>
                <mul>
                  <time />
                  <lrf />
                </mul>
                <add>
                  <segment_id />
                  <add>
                    <const value="1.2387543931004112" />
                    <time />
                  </add>
                </add>
              </add>
            </sub>
          </sin>
        </sin>
      </vertical>
    </genome>
  </entry>
</hall_of_fame>
