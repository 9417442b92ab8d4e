<?xml version="1.0" encoding="UTF-8"?>
<hall_of_fame version="1" size="10" aggregate="mean">
  <entry stage="1" rank="0" fitness="60.41358421963399" generation="4" index="66" scene="plain" terrain="smooth" map_seed="1" trial_seeds="9861965154101786319">
    <genome version="2">
      <lrf orientation="109" range="217" threshold="8" />
      <horizontal>
        <div>
          <div>
            <segment_id />
            <pi />
          </div>
          <segment_id />
        </div>
      </horizontal>
      <vertical>
        <sub>
          <sin>
            <sub>
              <mul>
                <const value="0.40654648620382106" />
                <pi />
              </mul>
              <sub>
                <time />
                <segment_id />
              </sub>
            </sub>
          </sin>
          <mul>
            <adf />
            <pi />
          </mul>
        </sub>
      </vertical>
    </genome>
  </entry>
  <entry stage="1" rank="1" fitness="59.17078198679701" generation="9" index="176" scene="plain" terrain="smooth" map_seed="1" trial_seeds="2859353497340357708">
    <genome version="2">
      <lrf orientation="66" range="99" threshold="34" />
      <horizontal>
        <mul>
          <cos>
            <div>
              <div>
                <segment_id />
                <pi />
              </div>
              <div>
                <time />
                <segment_id />
              </div>
            </div>
          </cos>
          <sin>
            <cos>
              <time />
            </cos>
          </sin>
        </mul>
      </horizontal>
      <vertical>
        <cos>
          <time />
        </cos>
      </vertical>
    </genome>
  </entry>
  <entry stage="1" rank="2" fitness="58.0005266555245" generation="39" index="188" scene="plain" terrain="smooth" map_seed="1" trial_seeds="5592866784898038531">
    <genome version="2">
      <lrf orientation="164" range="69" threshold="173" />
      <horizontal>
        <mul>
          <cos>
            <time />
          </cos>
          <add>
            <const value="0.8485102465153838" />
            <sub>
              <div>
                <sin>
                  <add>
                    <const value="0.8485102465153838" />
                    <segment_id />
                  </add>
                </sin>
                <mul>
                  <cos>
                    <pi />
                  </cos>
                  <sub>
                    <pi />
                    <mul>
                      <add>
                        <segment_id />
                        <cos>
                          <pi />
                        </cos>
                      </add>
                      <sub>
                        <pi />
                        <segment_id />
                      </sub>
                    </mul>
                  </sub>
                </mul>
              </div>
              <segment_id />
            </sub>
          </add>
        </mul>
      </horizontal>
      <vertical>
        <cos>
          <div>
            <add>
              <segment_id />
              <pi />
            </add>
            <const value="0.5182498326143001" />
          </div>
        </cos>
      </vertical>
    </genome>
  </entry>
  <entry stage="1" rank="3" fitness="54.03294542591979" generation="8" index="143" scene="plain" terrain="smooth" map_seed="1" trial_seeds="17198990053475786762">
    <genome version="2">
      <lrf orientation="222" range="238" threshold="202" />
      <horizontal>
        <sub>
          <sin>
            <mul>
              <sin>
                <segment_id />
              </sin>
              <sin>
                <sin>
                  <time />
                </sin>
              </sin>
            </mul>
          </sin>
          <sin>
            <sin>
              <cos>
                <time />
              </cos>
            </sin>
          </sin>
        </sub>
      </horizontal>
      <vertical>
        <div>
          <sub>
            <add>
              <cos>
                <div>
                  <const value="0.5141899814918274" />
                  <adf />
                </div>
              </cos>
              <div>
                <add>
                  <segment_id />
                  <adf />
                </add>
                <div>
                  <segment_id />
                  <pi />
                </div>
              </div>
            </add>
            <sin>
              <sin>
                <add>
                  <const value="0.8140498095912627" />
                  <segment_id />
                </add>
              </sin>
            </sin>
          </sub>
          <add>
            <div>
              <div>
                <sub>
                  <cos>
                    <sin>
                      <sin>
                        <mul>
                          <adf />
                          <const value="1.1515926314360818" />
                        </mul>
                      </sin>
                    </sin>
                  </cos>
                  <add>
                    <add>
                      <mul>
                        <sin>
                          <add>
                            <time />
                            <adf />
                          </add>
                        </sin>
                        <sub>
                          <segment_id />
                          <pi />
                        </sub>
                      </mul>
                      <div>
                        <mul>
                          <pi />
                          <adf />
                        </mul>
                        <mul>
                          <time />
                          <time />
                        </mul>
                      </div>
                    </add>
                    <sin>
                      <div>
                        <sin>
                          <pi />
                        </sin>
                        <mul>
                          <const value="1.3304236084840217" />
                          <adf />
                        </mul>
                      </div>
                    </sin>
                  </add>
                </sub>
                <mul>
                  <segment_id />
                  <const value="1.073913374729988" />
                </mul>
              </div>
              <cos>
                <mul>
                  <const value="1.3335281194081394" />
                  <time />
                </mul>
              </cos>
            </div>
            <div>
              <div>
                <add>
                  <segment_id />
                  <adf />
                </add>
                <mul>
                  <pi />
                  <adf />
                </mul>
              </div>
              <cos>
                <div>
                  <segment_id />
                  <adf />
                </div>
              </cos>
            </div>
          </add>
        </div>
      </vertical>
    </genome>
  </entry>
  <entry stage="1" rank="4" fitness="53.20289475458097" generation="32" index="156" scene="plain" terrain="smooth" map_seed="1" trial_seeds="9842947124821492456">
    <genome version="2">
      <lrf orientation="164" range="69" threshold="173" />
      <horizontal>
        <cos>
          <add>
            <segment_id />
            <time />
          </add>
        </cos>
      </horizontal>
      <vertical>
        <add>
          <sub>
            <pi />
            <div>
              <segment_id />
              <adf />
            </div>
          </sub>
          <cos>
            <mul>
              <mul>
                <cos>
                  <mul>
                    <mul>
                      <div>
                        <adf />
                        <time />
                      </div>
                      <add>
                        <segment_id />
                        <pi />
                      </add>
                    </mul>
                    <mul>
                      <adf />
                      <pi />
                    </mul>
                  </mul>
                </cos>
                <div>
                  <div>
                    <cos>
                      <time />
                    </cos>
                    <const value="0.5182498326143001" />
                  </div>
                  <cos>
                    <const value="1.6023586025811134" />
                  </cos>
                </div>
              </mul>
              <cos>
                <time />
              </cos>
            </mul>
          </cos>
        </add>
      </vertical>
    </genome>
  </entry>
  <entry stage="1" rank="5" fitness="50.27391110551027" generation="3" index="157" scene="plain" terrain="smooth" map_seed="1" trial_seeds="9596802199891132456">
    <genome version="2">
      <lrf orientation="126" range="216" threshold="190" />
      <horizontal>
        <sin>
          <cos>
            <mul>
              <segment_id />
              <time />
            </mul>
          </cos>
        </sin>
      </horizontal>
      <vertical>
        <div>
          <div>
            <cos>
              <pi />
            </cos>
            <div>
              <adf />
              <time />
            </div>
          </div>
          <time />
        </div>
      </vertical>
    </genome>
  </entry>
  <entry stage="1" rank="6" fitness="48.93121342312008" generation="31" index="138" scene="plain" terrain="smooth" map_seed="1" trial_seeds="12715040583009868535">
    <genome version="2">
      <lrf orientation="5" range="124" threshold="165" />
      <horizontal>
        <div>
          <pi />
          <mul>
            <cos>
              <time />
            </cos>
            <add>
              <const value="0.8485102465153838" />
              <sub>
                <div>
                  <pi />
                  <segment_id />
                </div>
                <segment_id />
              </sub>
            </add>
          </mul>
        </div>
      </horizontal>
      <vertical>
        <sub>
          <cos>
            <mul>
              <mul>
                <add>
                  <div>
                    <time />
                    <div>
                      <mul>
                        <cos>
                          <time />
                        </cos>
                        <mul>
                          <div>
                            <time />
                            <add>
                              <sub>
                                <const value="1.8241918735786786" />
                                <const value="0.02819782189450515" />
                              </sub>
                              <div>
                                <segment_id />
                                <adf />
                              </div>
                            </add>
                          </div>
                          <sub>
                            <time />
                            <pi />
                          </sub>
                        </mul>
                      </mul>
                      <cos>
                        <sin>
                          <add>
                            <time />
                            <adf />
                          </add>
                        </sin>
                      </cos>
                    </div>
                  </div>
                  <div>
                    <adf />
                    <adf />
                  </div>
                </add>
                <add>
                  <segment_id />
                  <pi />
                </add>
              </mul>
              <mul>
                <adf />
                <pi />
              </mul>
            </mul>
          </cos>
          <mul>
            <adf />
            <pi />
          </mul>
        </sub>
      </vertical>
    </genome>
  </entry>
  <entry stage="1" rank="7" fitness="47.86218203496882" generation="35" index="153" scene="plain" terrain="smooth" map_seed="1" trial_seeds="18332823496486190687">
    <genome version="2">
      <lrf orientation="164" range="69" threshold="173" />
      <horizontal>
        <sin>
          <div>
            <pi />
            <mul>
              <cos>
                <time />
              </cos>
              <add>
                <const value="0.8485102465153838" />
                <sub>
                  <div>
                    <pi />
                    <segment_id />
                  </div>
                  <segment_id />
                </sub>
              </add>
            </mul>
          </div>
        </sin>
      </horizontal>
      <vertical>
        <add>
          <sub>
            <pi />
            <div>
              <segment_id />
              <adf />
            </div>
          </sub>
          <cos>
            <mul>
              <cos>
                <sub>
                  <sub>
                    <sub>
                      <div>
                        <time />
                        <cos>
                          <segment_id />
                        </cos>
                      </div>
                      <adf />
                    </sub>
                    <adf />
                  </sub>
                  <mul>
                    <adf />
                    <pi />
                  </mul>
                </sub>
              </cos>
              <add>
                <sin>
                  <add>
                    <segment_id />
                    <pi />
                  </add>
                </sin>
                <time />
              </add>
            </mul>
          </cos>
        </add>
      </vertical>
    </genome>
  </entry>
  <entry stage="1" rank="8" fitness="46.924205023363186" generation="29" index="59" scene="plain" terrain="smooth" map_seed="1" trial_seeds="462274493850702208">
    <genome version="2">
      <lrf orientation="5" range="124" threshold="165" />
      <horizontal>
        <div>
          <pi />
          <mul>
            <cos>
              <time />
            </cos>
            <add>
              <const value="0.8485102465153838" />
              <sub>
                <div>
                  <pi />
                  <mul>
                    <cos>
                      <time />
                    </cos>
                    <cos>
                      <pi />
                    </cos>
                  </mul>
                </div>
                <segment_id />
              </sub>
            </add>
          </mul>
        </div>
      </horizontal>
      <vertical>
        <sub>
          <cos>
            <mul>
              <mul>
                <add>
                  <div>
                    <time />
                    <mul>
                      <time />
                      <sub>
                        <time />
                        <pi />
                      </sub>
                    </mul>
                  </div>
                  <div>
                    <adf />
                    <adf />
                  </div>
                </add>
                <add>
                  <segment_id />
                  <pi />
                </add>
              </mul>
              <mul>
                <adf />
                <pi />
              </mul>
            </mul>
          </cos>
          <mul>
            <adf />
            <pi />
          </mul>
        </sub>
      </vertical>
    </genome>
  </entry>
  <entry stage="1" rank="9" fitness="44.15811723455026" generation="11" index="44" scene="plain" terrain="smooth" map_seed="1" trial_seeds="17752801310717390860">
    <genome version="2">
      <lrf orientation="164" range="69" threshold="173" />
      <horizontal>
        <sub>
          <div>
            <sin>
              <sin>
                <sub>
                  <add>
                    <pi />
                    <pi />
                  </add>
                  <sin>
                    <time />
                  </sin>
                </sub>
              </sin>
            </sin>
            <mul>
              <sub>
                <const value="1.7606873292016907" />
                <div>
                  <segment_id />
                  <sin>
                    <const value="1.3333070152826314" />
                  </sin>
                </div>
              </sub>
              <cos>
                <cos>
                  <time />
                </cos>
              </cos>
            </mul>
          </div>
          <segment_id />
        </sub>
      </horizontal>
      <vertical>
        <cos>
          <time />
        </cos>
      </vertical>
    </genome>
  </entry>
</hall_of_fame>
