<?xml version="1.0" encoding="UTF-8"?>
<hall_of_fame version="1" size="10" aggregate="mean">
  <entry stage="2" rank="0" fitness="120" generation="11" index="61" scene="corridor" terrain="rough" map_seed="6809231992168095538" trial_seeds="8628515326624504834">
    <genome version="2">
      <lrf orientation="189" range="214" threshold="55" />
      <horizontal>
        <sub>
          <cos>
            <add>
              <mul>
                <sin>
                  <const value="1.7493525323197006" />
                </sin>
                <add>
                  <segment_id />
                  <time />
                </add>
              </mul>
              <cos>
                <pi />
              </cos>
            </add>
          </cos>
          <mul>
            <lrf />
            <div>
              <sin>
                <pi />
              </sin>
              <sin>
                <div>
                  <sub>
                    <cos>
                      <time />
                    </cos>
                    <mul>
                      <time />
                      <pi />
                    </mul>
                  </sub>
                  <sub>
                    <div>
                      <segment_id />
                      <const value="1.6134902504570319" />
                    </div>
                    <sin>
                      <sub>
                        <add>
                          <pi />
                          <add>
                            <sin>
                              <mul>
                                <sub>
                                  <cos>
                                    <time />
                                  </cos>
                                  <sub>
                                    <time />
                                    <const value="1.0863820401916513" />
                                  </sub>
                                </sub>
                                <sin>
                                  <lrf />
                                </sin>
                              </mul>
                            </sin>
                            <sub>
                              <add>
                                <sub>
                                  <pi />
                                  <const value="1.112568672667749" />
                                </sub>
                                <mul>
                                  <lrf />
                                  <sub>
                                    <add>
                                      <time />
                                      <segment_id />
                                    </add>
                                    <pi />
                                  </sub>
                                </mul>
                              </add>
                              <mul>
                                <lrf />
                                <sub>
                                  <segment_id />
                                  <sin>
                                    <div>
                                      <sub>
                                        <lrf />
                                        <const value="0.5008374547502343" />
                                      </sub>
                                      <time />
                                    </div>
                                  </sin>
                                </sub>
                              </mul>
                            </sub>
                          </add>
                        </add>
                        <sub>
                          <pi />
                          <lrf />
                        </sub>
                      </sub>
                    </sin>
                  </sub>
                </div>
              </sin>
            </div>
          </mul>
        </sub>
      </horizontal>
      <vertical>
        <adf />
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="1" fitness="116.66045161268954" generation="7" index="3" scene="corridor" terrain="rough" map_seed="8566763689233228347" trial_seeds="10463140416046098231">
    <genome version="2">
      <lrf orientation="60" range="71" threshold="200" />
      <horizontal>
        <sub>
          <cos>
            <sub>
              <add>
                <time />
                <segment_id />
              </add>
              <pi />
            </sub>
          </cos>
          <mul>
            <lrf />
            <sin>
              <mul>
                <add>
                  <cos>
                    <pi />
                  </cos>
                  <div>
                    <pi />
                    <const value="0.8119941221282403" />
                  </div>
                </add>
                <sin>
                  <lrf />
                </sin>
              </mul>
            </sin>
          </mul>
        </sub>
      </horizontal>
      <vertical>
        <add>
          <sin>
            <adf />
          </sin>
          <mul>
            <lrf />
            <mul>
              <const value="0.325444144836637" />
              <cos>
                <time />
              </cos>
            </mul>
          </mul>
        </add>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="2" fitness="114.89002689279367" generation="0" index="48" scene="corridor" terrain="smooth" map_seed="1" trial_seeds="16495843082954453222">
    <genome version="2">
      <lrf orientation="107" range="28" threshold="14" />
      <horizontal>
        <sub>
          <cos>
            <sub>
              <add>
                <time />
                <segment_id />
              </add>
              <pi />
            </sub>
          </cos>
          <mul>
            <lrf />
            <div>
              <pi />
              <sin>
                <add>
                  <sub>
                    <pi />
                    <lrf />
                  </sub>
                  <time />
                </add>
              </sin>
            </div>
          </mul>
        </sub>
      </horizontal>
      <vertical>
        <sub>
          <sin>
            <adf />
          </sin>
          <mul>
            <lrf />
            <div>
              <div>
                <lrf />
                <lrf />
              </div>
              <cos>
                <const value="1.4412951284928774" />
              </cos>
            </div>
          </mul>
        </sub>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="3" fitness="107.62094687369832" generation="0" index="198" scene="corridor" terrain="smooth" map_seed="1" trial_seeds="16495843082954453222">
    <genome version="2">
      <lrf orientation="22" range="87" threshold="41" />
      <horizontal>
        <add>
          <cos>
            <sub>
              <add>
                <time />
                <segment_id />
              </add>
              <pi />
            </sub>
          </cos>
          <mul>
            <lrf />
            <add>
              <pi />
              <sin>
                <mul>
                  <div>
                    <lrf />
                    <time />
                  </div>
                  <lrf />
                </mul>
              </sin>
            </add>
          </mul>
        </add>
      </horizontal>
      <vertical>
        <add>
          <sin>
            <adf />
          </sin>
          <mul>
            <lrf />
            <mul>
              <div>
                <segment_id />
                <segment_id />
              </div>
              <cos>
                <time />
              </cos>
            </mul>
          </mul>
        </add>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="4" fitness="93.36403637741448" generation="0" index="42" scene="corridor" terrain="smooth" map_seed="1" trial_seeds="16495843082954453222">
    <genome version="2">
      <lrf orientation="160" range="171" threshold="198" />
      <horizontal>
        <add>
          <cos>
            <sub>
              <add>
                <time />
                <segment_id />
              </add>
              <pi />
            </sub>
          </cos>
          <mul>
            <lrf />
            <div>
              <cos>
                <segment_id />
              </cos>
              <sin>
                <div>
                  <sub>
                    <pi />
                    <time />
                  </sub>
                  <time />
                </div>
              </sin>
            </div>
          </mul>
        </add>
      </horizontal>
      <vertical>
        <add>
          <sin>
            <adf />
          </sin>
          <mul>
            <lrf />
            <add>
              <sin>
                <pi />
              </sin>
              <cos>
                <lrf />
              </cos>
            </add>
          </mul>
        </add>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="5" fitness="92.89619796694346" generation="9" index="184" scene="corridor" terrain="rough" map_seed="4479499987196245502" trial_seeds="14319073847887351970">
    <genome version="2">
      <lrf orientation="194" range="191" threshold="225" />
      <horizontal>
        <sub>
          <cos>
            <sub>
              <segment_id />
              <time />
            </sub>
          </cos>
          <mul>
            <lrf />
            <div>
              <sub>
                <lrf />
                <const value="1.030052529062782" />
              </sub>
              <sin>
                <add>
                  <pi />
                  <lrf />
                </add>
              </sin>
            </div>
          </mul>
        </sub>
      </horizontal>
      <vertical>
        <sub>
          <sin>
            <adf />
          </sin>
          <mul>
            <lrf />
            <div>
              <div>
                <lrf />
                <lrf />
              </div>
              <mul>
                <time />
                <cos>
                  <cos>
                    <time />
                  </cos>
                </cos>
              </mul>
            </div>
          </mul>
        </sub>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="6" fitness="90.99958859250732" generation="10" index="115" scene="corridor" terrain="rough" map_seed="919246689005266351" trial_seeds="5750282462116361479">
    <genome version="2">
      <lrf orientation="229" range="10" threshold="149" />
      <horizontal>
        <cos>
          <sub>
            <segment_id />
            <time />
          </sub>
        </cos>
      </horizontal>
      <vertical>
        <sub>
          <sin>
            <adf />
          </sin>
          <mul>
            <lrf />
            <div>
              <lrf />
              <add>
                <div>
                  <add>
                    <segment_id />
                    <segment_id />
                  </add>
                  <sin>
                    <segment_id />
                  </sin>
                </div>
                <mul>
                  <pi />
                  <time />
                </mul>
              </add>
            </div>
          </mul>
        </sub>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="7" fitness="86.4058196520774" generation="10" index="114" scene="corridor" terrain="rough" map_seed="919246689005266351" trial_seeds="5750282462116361479">
    <genome version="2">
      <lrf orientation="189" range="214" threshold="236" />
      <horizontal>
        <sub>
          <cos>
            <add>
              <mul>
                <sin>
                  <const value="1.7493525323197006" />
                </sin>
                <add>
                  <segment_id />
                  <time />
                </add>
              </mul>
              <cos>
                <pi />
              </cos>
            </add>
          </cos>
          <mul>
            <lrf />
            <div>
              <sin>
                <pi />
              </sin>
              <sin>
                <div>
                  <sub>
                    <cos>
                      <time />
                    </cos>
                    <mul>
                      <time />
                      <pi />
                    </mul>
                  </sub>
                  <sub>
                    <add>
                      <lrf />
                      <time />
                    </add>
                    <sin>
                      <sub>
                        <add>
                          <pi />
                          <add>
                            <sin>
                              <mul>
                                <sub>
                                  <cos>
                                    <time />
                                  </cos>
                                  <sub>
                                    <time />
                                    <const value="1.0863820401916513" />
                                  </sub>
                                </sub>
                                <sin>
                                  <lrf />
                                </sin>
                              </mul>
                            </sin>
                            <sub>
                              <add>
                                <sub>
                                  <pi />
                                  <const value="1.112568672667749" />
                                </sub>
                                <segment_id />
                              </add>
                              <sub>
                                <lrf />
                                <add>
                                  <time />
                                  <segment_id />
                                </add>
                              </sub>
                            </sub>
                          </add>
                        </add>
                        <sub>
                          <pi />
                          <lrf />
                        </sub>
                      </sub>
                    </sin>
                  </sub>
                </div>
              </sin>
            </div>
          </mul>
        </sub>
      </horizontal>
      <vertical>
        <add>
          <sin>
            <adf />
          </sin>
          <mul>
            <lrf />
            <sub>
              <sub>
                <sin>
                  <lrf />
                </sin>
                <cos>
                  <segment_id />
                </cos>
              </sub>
              <cos>
                <const value="0.6167945501022714" />
              </cos>
            </sub>
          </mul>
        </add>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="8" fitness="86.06262970170813" generation="4" index="54" scene="corridor" terrain="rough" map_seed="1697680815622265841" trial_seeds="1522218978070337889">
    <genome version="2">
      <lrf orientation="155" range="16" threshold="247" />
      <horizontal>
        <add>
          <cos>
            <sub>
              <add>
                <time />
                <segment_id />
              </add>
              <pi />
            </sub>
          </cos>
          <mul>
            <lrf />
            <sub>
              <segment_id />
              <sin>
                <add>
                  <sub>
                    <const value="1.287527831222652" />
                    <const value="1.562248066659229" />
                  </sub>
                  <segment_id />
                </add>
              </sin>
            </sub>
          </mul>
        </add>
      </horizontal>
      <vertical>
        <add>
          <sin>
            <adf />
          </sin>
          <mul>
            <lrf />
            <sub>
              <add>
                <mul>
                  <time />
                  <adf />
                </mul>
                <mul>
                  <lrf />
                  <mul>
                    <div>
                      <segment_id />
                      <const value="1.5570851204338665" />
                    </div>
                    <div>
                      <lrf />
                      <const value="0.9620482314485514" />
                    </div>
                  </mul>
                </mul>
              </add>
              <cos>
                <time />
              </cos>
            </sub>
          </mul>
        </add>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="9" fitness="85.26086963573135" generation="4" index="55" scene="corridor" terrain="rough" map_seed="1697680815622265841" trial_seeds="1522218978070337889">
    <genome version="2">
      <lrf orientation="60" range="2" threshold="175" />
      <horizontal>
        <sub>
          <cos>
            <sub>
              <add>
                <time />
                <segment_id />
              </add>
              <pi />
            </sub>
          </cos>
          <mul>
            <lrf />
            <sin>
              <mul>
                <add>
                  <cos>
                    <pi />
                  </cos>
                  <div>
                    <pi />
                    <const value="0.8119941221282403" />
                  </div>
                </add>
                <sin>
                  <lrf />
                </sin>
              </mul>
            </sin>
          </mul>
        </sub>
      </horizontal>
      <vertical>
        <add>
          <sin>
            <adf />
          </sin>
          <mul>
            <lrf />
            <mul>
              <const value="0.325444144836637" />
              <cos>
                <time />
              </cos>
            </mul>
          </mul>
        </add>
      </vertical>
    </genome>
  </entry>
</hall_of_fame>
