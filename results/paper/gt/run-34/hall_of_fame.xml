<?xml version="1.0" encoding="UTF-8"?>
<hall_of_fame version="1" size="10" aggregate="mean">
  <entry stage="2" rank="0" fitness="120" generation="7" index="1" scene="corridor" terrain="rough" map_seed="1992799157097522692" trial_seeds="11689989881802021057">
    <genome version="2">
      <lrf orientation="162" range="196" threshold="64" />
      <horizontal>
        <sub>
          <sub>
            <sub>
              <time />
              <time />
            </sub>
            <sub>
              <segment_id />
              <sub>
                <segment_id />
                <cos>
                  <sub>
                    <sin>
                      <const value="1.8059646603445423" />
                    </sin>
                    <add>
                      <add>
                        <time />
                        <sin>
                          <const value="1.8059646603445423" />
                        </sin>
                      </add>
                      <sub>
                        <segment_id />
                        <cos>
                          <sin>
                            <time />
                          </sin>
                        </cos>
                      </sub>
                    </add>
                  </sub>
                </cos>
              </sub>
            </sub>
          </sub>
          <mul>
            <lrf />
            <div>
              <lrf />
              <mul>
                <add>
                  <const value="0.9075969915586695" />
                  <lrf />
                </add>
                <div>
                  <pi />
                  <add>
                    <lrf />
                    <sin>
                      <div>
                        <cos>
                          <lrf />
                        </cos>
                        <div>
                          <mul>
                            <pi />
                            <cos>
                              <time />
                            </cos>
                          </mul>
                          <mul>
                            <const value="0.9552430440670749" />
                            <const value="1.6765915792240664" />
                          </mul>
                        </div>
                      </div>
                    </sin>
                  </add>
                </div>
              </mul>
            </div>
          </mul>
        </sub>
      </horizontal>
      <vertical>
        <adf />
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="1" fitness="109.72292847303098" generation="0" index="119" scene="corridor" terrain="smooth" map_seed="1" trial_seeds="13125215545947137428">
    <genome version="2">
      <lrf orientation="184" range="18" threshold="21" />
      <horizontal>
        <sub>
          <add>
            <cos>
              <sub>
                <segment_id />
                <time />
              </sub>
            </cos>
            <sin>
              <sub>
                <const value="1.6765915792240664" />
                <const value="1.9424479360474383" />
              </sub>
            </sin>
          </add>
          <mul>
            <lrf />
            <div>
              <lrf />
              <mul>
                <sin>
                  <div>
                    <time />
                    <const value="0.8072639792039888" />
                  </div>
                </sin>
                <cos>
                  <add>
                    <segment_id />
                    <lrf />
                  </add>
                </cos>
              </mul>
            </div>
          </mul>
        </sub>
      </horizontal>
      <vertical>
        <add>
          <sub>
            <add>
              <adf />
              <adf />
            </add>
            <div>
              <cos>
                <const value="0.4253110946681289" />
              </cos>
              <sub>
                <time />
                <segment_id />
              </sub>
            </div>
          </sub>
          <mul>
            <lrf />
            <mul>
              <sub>
                <lrf />
                <lrf />
              </sub>
              <mul>
                <div>
                  <time />
                  <pi />
                </div>
                <sub>
                  <sin>
                    <segment_id />
                  </sin>
                  <div>
                    <adf />
                    <pi />
                  </div>
                </sub>
              </mul>
            </mul>
          </mul>
        </add>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="2" fitness="97.36346558000649" generation="6" index="74" scene="corridor" terrain="rough" map_seed="1882467881342005334" trial_seeds="17956052996416404225">
    <genome version="2">
      <lrf orientation="243" range="128" threshold="53" />
      <horizontal>
        <add>
          <div>
            <add>
              <time />
              <add>
                <sin>
                  <sub>
                    <sub>
                      <pi />
                      <time />
                    </sub>
                    <cos>
                      <segment_id />
                    </cos>
                  </sub>
                </sin>
                <sin>
                  <sub>
                    <const value="1.6765915792240664" />
                    <const value="1.9424479360474383" />
                  </sub>
                </sin>
              </add>
            </add>
            <sin>
              <sin>
                <sub>
                  <sub>
                    <time />
                    <segment_id />
                  </sub>
                  <cos>
                    <div>
                      <sin>
                        <pi />
                      </sin>
                      <sin>
                        <pi />
                      </sin>
                    </div>
                  </cos>
                </sub>
              </sin>
            </sin>
          </div>
          <mul>
            <lrf />
            <sub>
              <segment_id />
              <add>
                <mul>
                  <segment_id />
                  <sub>
                    <sub>
                      <segment_id />
                      <lrf />
                    </sub>
                    <cos>
                      <add>
                        <time />
                        <time />
                      </add>
                    </cos>
                  </sub>
                </mul>
                <cos>
                  <cos>
                    <mul>
                      <mul>
                        <lrf />
                        <time />
                      </mul>
                      <sin>
                        <pi />
                      </sin>
                    </mul>
                  </cos>
                </cos>
              </add>
            </sub>
          </mul>
        </add>
      </horizontal>
      <vertical>
        <add>
          <add>
            <cos>
              <mul>
                <time />
                <pi />
              </mul>
            </cos>
            <add>
              <pi />
              <adf />
            </add>
          </add>
          <mul>
            <lrf />
            <sub>
              <adf />
              <mul>
                <sin>
                  <div>
                    <pi />
                    <time />
                  </div>
                </sin>
                <sub>
                  <adf />
                  <lrf />
                </sub>
              </mul>
            </sub>
          </mul>
        </add>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="3" fitness="94.00348676434947" generation="7" index="73" scene="corridor" terrain="rough" map_seed="1992799157097522692" trial_seeds="11689989881802021057">
    <genome version="2">
      <lrf orientation="243" range="119" threshold="148" />
      <horizontal>
        <add>
          <div>
            <add>
              <time />
              <add>
                <sin>
                  <sub>
                    <sub>
                      <pi />
                      <time />
                    </sub>
                    <cos>
                      <segment_id />
                    </cos>
                  </sub>
                </sin>
                <sin>
                  <sub>
                    <const value="1.6765915792240664" />
                    <const value="1.9424479360474383" />
                  </sub>
                </sin>
              </add>
            </add>
            <sin>
              <sin>
                <sub>
                  <sub>
                    <time />
                    <segment_id />
                  </sub>
                  <cos>
                    <div>
                      <sin>
                        <pi />
                      </sin>
                      <sin>
                        <pi />
                      </sin>
                    </div>
                  </cos>
                </sub>
              </sin>
            </sin>
          </div>
          <mul>
            <lrf />
            <sub>
              <segment_id />
              <add>
                <mul>
                  <segment_id />
                  <sub>
                    <sub>
                      <segment_id />
                      <lrf />
                    </sub>
                    <cos>
                      <add>
                        <time />
                        <time />
                      </add>
                    </cos>
                  </sub>
                </mul>
                <cos>
                  <cos>
                    <mul>
                      <mul>
                        <lrf />
                        <time />
                      </mul>
                      <sin>
                        <pi />
                      </sin>
                    </mul>
                  </cos>
                </cos>
              </add>
            </sub>
          </mul>
        </add>
      </horizontal>
      <vertical>
        <add>
          <add>
            <cos>
              <mul>
                <time />
                <pi />
              </mul>
            </cos>
            <add>
              <pi />
              <adf />
            </add>
          </add>
          <mul>
            <lrf />
            <sub>
              <adf />
              <mul>
                <sin>
                  <div>
                    <pi />
                    <time />
                  </div>
                </sin>
                <sub>
                  <adf />
                  <lrf />
                </sub>
              </mul>
            </sub>
          </mul>
        </add>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="4" fitness="91.1728284201258" generation="5" index="67" scene="corridor" terrain="rough" map_seed="4538533483098159973" trial_seeds="3010669962152517141">
    <genome version="2">
      <lrf orientation="180" range="5" threshold="245" />
      <horizontal>
        <sub>
          <div>
            <add>
              <time />
              <add>
                <div>
                  <pi />
                  <pi />
                </div>
                <sin>
                  <sub>
                    <const value="1.6765915792240664" />
                    <const value="1.9424479360474383" />
                  </sub>
                </sin>
              </add>
            </add>
            <sin>
              <sin>
                <sub>
                  <sub>
                    <time />
                    <segment_id />
                  </sub>
                  <cos>
                    <mul>
                      <lrf />
                      <add>
                        <segment_id />
                        <sub>
                          <pi />
                          <const value="0.7032393763920233" />
                        </sub>
                      </add>
                    </mul>
                  </cos>
                </sub>
              </sin>
            </sin>
          </div>
          <mul>
            <lrf />
            <sub>
              <add>
                <segment_id />
                <lrf />
              </add>
              <mul>
                <mul>
                  <segment_id />
                  <mul>
                    <add>
                      <const value="0.939582364074887" />
                      <const value="1.9654508061516258" />
                    </add>
                    <cos>
                      <mul>
                        <pi />
                        <lrf />
                      </mul>
                    </cos>
                  </mul>
                </mul>
                <cos>
                  <div>
                    <pi />
                    <pi />
                  </div>
                </cos>
              </mul>
            </sub>
          </mul>
        </sub>
      </horizontal>
      <vertical>
        <sub>
          <add>
            <cos>
              <mul>
                <time />
                <pi />
              </mul>
            </cos>
            <add>
              <pi />
              <adf />
            </add>
          </add>
          <mul>
            <lrf />
            <mul>
              <const value="0.25644496282140494" />
              <add>
                <const value="0.9215955278768995" />
                <sin>
                  <sin>
                    <pi />
                  </sin>
                </sin>
              </add>
            </mul>
          </mul>
        </sub>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="5" fitness="90.76821463136983" generation="3" index="91" scene="corridor" terrain="rough" map_seed="1860481152695369649" trial_seeds="1849382887655512838">
    <genome version="2">
      <lrf orientation="105" range="33" threshold="255" />
      <horizontal>
        <sub>
          <sub>
            <sub>
              <time />
              <time />
            </sub>
            <sub>
              <segment_id />
              <sub>
                <segment_id />
                <cos>
                  <sub>
                    <sin>
                      <const value="1.8059646603445423" />
                    </sin>
                    <add>
                      <add>
                        <time />
                        <sin>
                          <const value="1.8059646603445423" />
                        </sin>
                      </add>
                      <sub>
                        <segment_id />
                        <cos>
                          <sin>
                            <time />
                          </sin>
                        </cos>
                      </sub>
                    </add>
                  </sub>
                </cos>
              </sub>
            </sub>
          </sub>
          <mul>
            <lrf />
            <sub>
              <const value="0.22821080633347046" />
              <div>
                <div>
                  <lrf />
                  <segment_id />
                </div>
                <add>
                  <const value="0.15491237269314673" />
                  <div>
                    <lrf />
                    <sin>
                      <mul>
                        <cos>
                          <lrf />
                        </cos>
                        <cos>
                          <segment_id />
                        </cos>
                      </mul>
                    </sin>
                  </div>
                </add>
              </div>
            </sub>
          </mul>
        </sub>
      </horizontal>
      <vertical>
        <add>
          <adf />
          <mul>
            <lrf />
            <mul>
              <lrf />
              <div>
                <sin>
                  <div>
                    <pi />
                    <time />
                  </div>
                </sin>
                <sub>
                  <sin>
                    <div>
                      <segment_id />
                      <adf />
                    </div>
                  </sin>
                  <div>
                    <time />
                    <pi />
                  </div>
                </sub>
              </div>
            </mul>
          </mul>
        </add>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="6" fitness="81.34169718917563" generation="6" index="10" scene="corridor" terrain="rough" map_seed="1882467881342005334" trial_seeds="17956052996416404225">
    <genome version="2">
      <lrf orientation="243" range="165" threshold="169" />
      <horizontal>
        <add>
          <div>
            <add>
              <time />
              <add>
                <sin>
                  <sub>
                    <sub>
                      <pi />
                      <time />
                    </sub>
                    <cos>
                      <segment_id />
                    </cos>
                  </sub>
                </sin>
                <sin>
                  <sub>
                    <const value="1.6765915792240664" />
                    <const value="1.9424479360474383" />
                  </sub>
                </sin>
              </add>
            </add>
            <sin>
              <sin>
                <sub>
                  <sub>
                    <time />
                    <segment_id />
                  </sub>
                  <cos>
                    <div>
                      <sin>
                        <pi />
                      </sin>
                      <sin>
                        <pi />
                      </sin>
                    </div>
                  </cos>
                </sub>
              </sin>
            </sin>
          </div>
          <mul>
            <lrf />
            <sub>
              <segment_id />
              <add>
                <mul>
                  <segment_id />
                  <sub>
                    <sub>
                      <segment_id />
                      <lrf />
                    </sub>
                    <cos>
                      <add>
                        <time />
                        <time />
                      </add>
                    </cos>
                  </sub>
                </mul>
                <cos>
                  <cos>
                    <mul>
                      <mul>
                        <lrf />
                        <time />
                      </mul>
                      <sin>
                        <pi />
                      </sin>
                    </mul>
                  </cos>
                </cos>
              </add>
            </sub>
          </mul>
        </add>
      </horizontal>
      <vertical>
        <add>
          <add>
            <cos>
              <mul>
                <time />
                <pi />
              </mul>
            </cos>
            <add>
              <pi />
              <adf />
            </add>
          </add>
          <mul>
            <lrf />
            <sub>
              <adf />
              <div>
                <lrf />
                <time />
              </div>
            </sub>
          </mul>
        </add>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="7" fitness="76.41150716805902" generation="4" index="50" scene="corridor" terrain="rough" map_seed="6423513438274183135" trial_seeds="18062941806105616800">
    <genome version="2">
      <lrf orientation="105" range="15" threshold="255" />
      <horizontal>
        <sub>
          <sub>
            <sub>
              <time />
              <time />
            </sub>
            <sub>
              <segment_id />
              <sub>
                <segment_id />
                <cos>
                  <sub>
                    <sin>
                      <const value="1.8059646603445423" />
                    </sin>
                    <add>
                      <add>
                        <time />
                        <sin>
                          <const value="1.8059646603445423" />
                        </sin>
                      </add>
                      <sub>
                        <segment_id />
                        <cos>
                          <sin>
                            <time />
                          </sin>
                        </cos>
                      </sub>
                    </add>
                  </sub>
                </cos>
              </sub>
            </sub>
          </sub>
          <mul>
            <lrf />
            <sub>
              <const value="0.22821080633347046" />
              <div>
                <div>
                  <lrf />
                  <segment_id />
                </div>
                <add>
                  <const value="0.15491237269314673" />
                  <div>
                    <lrf />
                    <sin>
                      <mul>
                        <cos>
                          <lrf />
                        </cos>
                        <cos>
                          <segment_id />
                        </cos>
                      </mul>
                    </sin>
                  </div>
                </add>
              </div>
            </sub>
          </mul>
        </sub>
      </horizontal>
      <vertical>
        <add>
          <adf />
          <mul>
            <lrf />
            <add>
              <adf />
              <time />
            </add>
          </mul>
        </add>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="8" fitness="76.18515846763324" generation="0" index="109" scene="corridor" terrain="smooth" map_seed="1" trial_seeds="13125215545947137428">
    <genome version="2">
      <lrf orientation="54" range="111" threshold="255" />
      <horizontal>
        <sub>
          <div>
            <add>
              <sub>
                <const value="1.6765915792240664" />
                <const value="1.9424479360474383" />
              </sub>
              <add>
                <mul>
                  <add>
                    <cos>
                      <div>
                        <add>
                          <add>
                            <cos>
                              <div>
                                <pi />
                                <pi />
                              </div>
                            </cos>
                            <cos>
                              <sin>
                                <time />
                              </sin>
                            </cos>
                          </add>
                          <add>
                            <cos>
                              <sub>
                                <segment_id />
                                <time />
                              </sub>
                            </cos>
                            <sin>
                              <sub>
                                <const value="1.6765915792240664" />
                                <const value="1.9424479360474383" />
                              </sub>
                            </sin>
                          </add>
                        </add>
                        <sin>
                          <sin>
                            <sub>
                              <cos>
                                <segment_id />
                              </cos>
                              <cos>
                                <segment_id />
                              </cos>
                            </sub>
                          </sin>
                        </sin>
                      </div>
                    </cos>
                    <const value="1.9934843089088616" />
                  </add>
                  <segment_id />
                </mul>
                <sin>
                  <sub>
                    <const value="1.6765915792240664" />
                    <const value="1.9424479360474383" />
                  </sub>
                </sin>
              </add>
            </add>
            <sin>
              <sin>
                <sub>
                  <sub>
                    <pi />
                    <time />
                  </sub>
                  <cos>
                    <segment_id />
                  </cos>
                </sub>
              </sin>
            </sin>
          </div>
          <mul>
            <lrf />
            <add>
              <add>
                <const value="0.09267989611648209" />
                <lrf />
              </add>
              <add>
                <mul>
                  <mul>
                    <pi />
                    <lrf />
                  </mul>
                  <div>
                    <sub>
                      <mul>
                        <sin>
                          <add>
                            <mul>
                              <mul>
                                <sin>
                                  <sub>
                                    <lrf />
                                    <lrf />
                                  </sub>
                                </sin>
                                <sin>
                                  <cos>
                                    <pi />
                                  </cos>
                                </sin>
                              </mul>
                              <mul>
                                <sin>
                                  <mul>
                                    <time />
                                    <segment_id />
                                  </mul>
                                </sin>
                                <cos>
                                  <div>
                                    <segment_id />
                                    <pi />
                                  </div>
                                </cos>
                              </mul>
                            </mul>
                            <cos>
                              <cos>
                                <mul>
                                  <sin>
                                    <pi />
                                  </sin>
                                  <sin>
                                    <const value="0.4374013291341199" />
                                  </sin>
                                </mul>
                              </cos>
                            </cos>
                          </add>
                        </sin>
                        <time />
                      </mul>
                      <time />
                    </sub>
                    <cos>
                      <div>
                        <lrf />
                        <lrf />
                      </div>
                    </cos>
                  </div>
                </mul>
                <cos>
                  <cos>
                    <mul>
                      <div>
                        <lrf />
                        <lrf />
                      </div>
                      <sin>
                        <pi />
                      </sin>
                    </mul>
                  </cos>
                </cos>
              </add>
            </add>
          </mul>
        </sub>
      </horizontal>
      <vertical>
        <sub>
          <mul>
            <mul>
              <const value="0.25644496282140494" />
              <add>
                <const value="0.9215955278768995" />
                <add>
                  <pi />
                  <adf />
                </add>
              </add>
            </mul>
            <sub>
              <mul>
                <sin>
                  <segment_id />
                </sin>
                <sin>
                  <div>
                    <pi />
                    <time />
                  </div>
                </sin>
              </mul>
              <const value="0.9215955278768995" />
            </sub>
          </mul>
          <mul>
            <lrf />
            <add>
              <cos>
                <const value="0.5039028412350626" />
              </cos>
              <sub>
                <add>
                  <lrf />
                  <mul>
                    <segment_id />
                    <sub>
                      <adf />
                      <segment_id />
                    </sub>
                  </mul>
                </add>
                <mul>
                  <div>
                    <cos>
                      <lrf />
                    </cos>
                    <cos>
                      <mul>
                        <const value="1.2923478627353424" />
                        <adf />
                      </mul>
                    </cos>
                  </div>
                  <lrf />
                </mul>
              </sub>
            </add>
          </mul>
        </sub>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="9" fitness="75.24297116996208" generation="3" index="24" scene="corridor" terrain="rough" map_seed="1860481152695369649" trial_seeds="1849382887655512838">
    <genome version="2">
      <lrf orientation="243" range="165" threshold="169" />
      <horizontal>
        <add>
          <div>
            <add>
              <time />
              <add>
                <sin>
                  <sub>
                    <sub>
                      <pi />
                      <time />
                    </sub>
                    <cos>
                      <segment_id />
                    </cos>
                  </sub>
                </sin>
                <sin>
                  <sub>
                    <const value="1.6765915792240664" />
                    <const value="1.9424479360474383" />
                  </sub>
                </sin>
              </add>
            </add>
            <sin>
              <sin>
                <sub>
                  <sub>
                    <time />
                    <segment_id />
                  </sub>
                  <cos>
                    <div>
                      <sin>
                        <pi />
                      </sin>
                      <sin>
                        <pi />
                      </sin>
                    </div>
                  </cos>
                </sub>
              </sin>
            </sin>
          </div>
          <mul>
            <lrf />
            <sub>
              <segment_id />
              <add>
                <mul>
                  <segment_id />
                  <sub>
                    <sub>
                      <segment_id />
                      <lrf />
                    </sub>
                    <cos>
                      <add>
                        <time />
                        <time />
                      </add>
                    </cos>
                  </sub>
                </mul>
                <cos>
                  <cos>
                    <mul>
                      <mul>
                        <lrf />
                        <time />
                      </mul>
                      <sin>
                        <pi />
                      </sin>
                    </mul>
                  </cos>
                </cos>
              </add>
            </sub>
          </mul>
        </add>
      </horizontal>
      <vertical>
        <add>
          <add>
            <cos>
              <mul>
                <time />
                <pi />
              </mul>
            </cos>
            <add>
              <pi />
              <adf />
            </add>
          </add>
          <mul>
            <lrf />
            <sub>
              <adf />
              <mul>
                <sin>
                  <div>
                    <pi />
                    <time />
                  </div>
                </sin>
                <sub>
                  <adf />
                  <lrf />
                </sub>
              </mul>
            </sub>
          </mul>
        </add>
      </vertical>
    </genome>
  </entry>
</hall_of_fame>
