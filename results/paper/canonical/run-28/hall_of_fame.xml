<?xml version="1.0" encoding="UTF-8"?>
<hall_of_fame version="1" size="10" aggregate="mean">
  <entry stage="2" rank="0" fitness="120" generation="12" index="27" scene="corridor" terrain="smooth" map_seed="1" trial_seeds="17351327282789895072">
    <genome version="2">
      <lrf orientation="44" range="27" threshold="79" />
      <horizontal>
        <div>
          <cos>
            <add>
              <add>
                <time />
                <segment_id />
              </add>
              <sin>
                <pi />
              </sin>
            </add>
          </cos>
          <div>
            <div>
              <pi />
              <sin>
                <pi />
              </sin>
            </div>
            <sub>
              <time />
              <lrf />
            </sub>
          </div>
        </div>
      </horizontal>
      <vertical>
        <div>
          <sin>
            <div>
              <add>
                <lrf />
                <segment_id />
              </add>
              <div>
                <adf />
                <const value="1.3976204290903151" />
              </div>
            </div>
          </sin>
          <cos>
            <const value="1.5486832887453246" />
          </cos>
        </div>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="1" fitness="76.19861513200891" generation="12" index="3" scene="corridor" terrain="smooth" map_seed="1" trial_seeds="17351327282789895072">
    <genome version="2">
      <lrf orientation="44" range="233" threshold="71" />
      <horizontal>
        <div>
          <cos>
            <add>
              <add>
                <time />
                <segment_id />
              </add>
              <sin>
                <pi />
              </sin>
            </add>
          </cos>
          <div>
            <div>
              <pi />
              <sin>
                <pi />
              </sin>
            </div>
            <sub>
              <time />
              <lrf />
            </sub>
          </div>
        </div>
      </horizontal>
      <vertical>
        <div>
          <sin>
            <div>
              <add>
                <lrf />
                <segment_id />
              </add>
              <div>
                <adf />
                <const value="1.3976204290903151" />
              </div>
            </div>
          </sin>
          <cos>
            <const value="1.5486832887453246" />
          </cos>
        </div>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="2" fitness="66.12002311762261" generation="12" index="111" scene="corridor" terrain="smooth" map_seed="1" trial_seeds="17351327282789895072">
    <genome version="2">
      <lrf orientation="238" range="140" threshold="152" />
      <horizontal>
        <sin>
          <sin>
            <div>
              <cos>
                <add>
                  <add>
                    <time />
                    <segment_id />
                  </add>
                  <sub>
                    <time />
                    <lrf />
                  </sub>
                </add>
              </cos>
              <sub>
                <div>
                  <lrf />
                  <time />
                </div>
                <sub>
                  <pi />
                  <lrf />
                </sub>
              </sub>
            </div>
          </sin>
        </sin>
      </horizontal>
      <vertical>
        <sin>
          <mul>
            <cos>
              <add>
                <const value="1.5858539829311387" />
                <time />
              </add>
            </cos>
            <add>
              <mul>
                <segment_id />
                <pi />
              </mul>
              <add>
                <lrf />
                <lrf />
              </add>
            </add>
          </mul>
        </sin>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="3" fitness="56.6649656030642" generation="12" index="0" scene="corridor" terrain="smooth" map_seed="1" trial_seeds="17351327282789895072">
    <genome version="2">
      <lrf orientation="44" range="233" threshold="73" />
      <horizontal>
        <div>
          <cos>
            <add>
              <add>
                <mul>
                  <sub>
                    <segment_id />
                    <segment_id />
                  </sub>
                  <add>
                    <add>
                      <sin>
                        <sub>
                          <div>
                            <pi />
                            <const value="0.2046411359951552" />
                          </div>
                          <add>
                            <const value="0.7398695352664812" />
                            <segment_id />
                          </add>
                        </sub>
                      </sin>
                      <mul>
                        <sin>
                          <mul>
                            <lrf />
                            <time />
                          </mul>
                        </sin>
                        <mul>
                          <sub>
                            <const value="0.11781442511024309" />
                            <time />
                          </sub>
                          <cos>
                            <const value="1.8029799641412472" />
                          </cos>
                        </mul>
                      </mul>
                    </add>
                    <div>
                      <cos>
                        <div>
                          <add>
                            <lrf />
                            <time />
                          </add>
                          <cos>
                            <time />
                          </cos>
                        </div>
                      </cos>
                      <add>
                        <cos>
                          <mul>
                            <const value="0.9648179145053644" />
                            <time />
                          </mul>
                        </cos>
                        <div>
                          <div>
                            <sin>
                              <segment_id />
                            </sin>
                            <sin>
                              <pi />
                            </sin>
                          </div>
                          <div>
                            <div>
                              <lrf />
                              <segment_id />
                            </div>
                            <sin>
                              <sin>
                                <cos>
                                  <sin>
                                    <cos>
                                      <lrf />
                                    </cos>
                                  </sin>
                                </cos>
                              </sin>
                            </sin>
                          </div>
                        </div>
                      </add>
                    </div>
                  </add>
                </mul>
                <div>
                  <div>
                    <segment_id />
                    <const value="1.969807061262067" />
                  </div>
                  <cos>
                    <lrf />
                  </cos>
                </div>
              </add>
              <sub>
                <time />
                <lrf />
              </sub>
            </add>
          </cos>
          <sub>
            <div>
              <lrf />
              <time />
            </div>
            <sin>
              <cos>
                <const value="1.674473040397261" />
              </cos>
            </sin>
          </sub>
        </div>
      </horizontal>
      <vertical>
        <div>
          <sin>
            <div>
              <add>
                <lrf />
                <segment_id />
              </add>
              <div>
                <adf />
                <const value="1.3976204290903151" />
              </div>
            </div>
          </sin>
          <add>
            <sub>
              <add>
                <lrf />
                <time />
              </add>
              <cos>
                <time />
              </cos>
            </sub>
            <div>
              <cos>
                <const value="1.5486832887453246" />
              </cos>
              <mul>
                <time />
                <pi />
              </mul>
            </div>
          </add>
        </div>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="4" fitness="56.6649656030642" generation="12" index="72" scene="corridor" terrain="smooth" map_seed="1" trial_seeds="17351327282789895072">
    <genome version="2">
      <lrf orientation="44" range="233" threshold="73" />
      <horizontal>
        <div>
          <cos>
            <add>
              <add>
                <mul>
                  <sub>
                    <segment_id />
                    <segment_id />
                  </sub>
                  <add>
                    <add>
                      <sin>
                        <sub>
                          <div>
                            <pi />
                            <const value="0.2046411359951552" />
                          </div>
                          <add>
                            <const value="0.7398695352664812" />
                            <segment_id />
                          </add>
                        </sub>
                      </sin>
                      <mul>
                        <sin>
                          <mul>
                            <lrf />
                            <time />
                          </mul>
                        </sin>
                        <add>
                          <add>
                            <time />
                            <segment_id />
                          </add>
                          <sub>
                            <time />
                            <lrf />
                          </sub>
                        </add>
                      </mul>
                    </add>
                    <div>
                      <cos>
                        <div>
                          <add>
                            <lrf />
                            <time />
                          </add>
                          <cos>
                            <time />
                          </cos>
                        </div>
                      </cos>
                      <add>
                        <cos>
                          <mul>
                            <const value="0.9648179145053644" />
                            <time />
                          </mul>
                        </cos>
                        <div>
                          <div>
                            <sin>
                              <segment_id />
                            </sin>
                            <sin>
                              <pi />
                            </sin>
                          </div>
                          <div>
                            <div>
                              <lrf />
                              <segment_id />
                            </div>
                            <sin>
                              <sin>
                                <cos>
                                  <sin>
                                    <cos>
                                      <lrf />
                                    </cos>
                                  </sin>
                                </cos>
                              </sin>
                            </sin>
                          </div>
                        </div>
                      </add>
                    </div>
                  </add>
                </mul>
                <div>
                  <div>
                    <segment_id />
                    <const value="1.969807061262067" />
                  </div>
                  <cos>
                    <lrf />
                  </cos>
                </div>
              </add>
              <sub>
                <time />
                <lrf />
              </sub>
            </add>
          </cos>
          <sub>
            <div>
              <lrf />
              <time />
            </div>
            <sin>
              <cos>
                <const value="1.674473040397261" />
              </cos>
            </sin>
          </sub>
        </div>
      </horizontal>
      <vertical>
        <div>
          <sin>
            <div>
              <add>
                <lrf />
                <segment_id />
              </add>
              <div>
                <adf />
                <const value="1.3976204290903151" />
              </div>
            </div>
          </sin>
          <add>
            <sub>
              <add>
                <lrf />
                <time />
              </add>
              <cos>
                <time />
              </cos>
            </sub>
            <div>
              <cos>
                <const value="1.5486832887453246" />
              </cos>
              <mul>
                <time />
                <pi />
              </mul>
            </div>
          </add>
        </div>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="5" fitness="54.71132413634385" generation="12" index="22" scene="corridor" terrain="smooth" map_seed="1" trial_seeds="17351327282789895072">
    <genome version="2">
      <lrf orientation="44" range="53" threshold="6" />
      <horizontal>
        <div>
          <cos>
            <add>
              <add>
                <time />
                <segment_id />
              </add>
              <div>
                <cos>
                  <cos>
                    <time />
                  </cos>
                </cos>
                <sub>
                  <div>
                    <lrf />
                    <time />
                  </div>
                  <sin>
                    <lrf />
                  </sin>
                </sub>
              </div>
            </add>
          </cos>
          <sub>
            <div>
              <lrf />
              <time />
            </div>
            <sin>
              <cos>
                <const value="1.674473040397261" />
              </cos>
            </sin>
          </sub>
        </div>
      </horizontal>
      <vertical>
        <add>
          <sub>
            <cos>
              <time />
            </cos>
            <cos>
              <time />
            </cos>
          </sub>
          <div>
            <mul>
              <time />
              <adf />
            </mul>
            <mul>
              <time />
              <pi />
            </mul>
          </div>
        </add>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="6" fitness="51.28288916512172" generation="12" index="23" scene="corridor" terrain="smooth" map_seed="1" trial_seeds="17351327282789895072">
    <genome version="2">
      <lrf orientation="11" range="220" threshold="49" />
      <horizontal>
        <sin>
          <add>
            <time />
            <segment_id />
          </add>
        </sin>
      </horizontal>
      <vertical>
        <div>
          <sin>
            <sin>
              <add>
                <pi />
                <const value="1.7272895220250297" />
              </add>
            </sin>
          </sin>
          <add>
            <sub>
              <sin>
                <time />
              </sin>
              <sin>
                <time />
              </sin>
            </sub>
            <mul>
              <time />
              <pi />
            </mul>
          </add>
        </div>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="7" fitness="51.00212760749209" generation="10" index="134" scene="corridor" terrain="smooth" map_seed="1" trial_seeds="11160457360182253139">
    <genome version="2">
      <lrf orientation="22" range="140" threshold="102" />
      <horizontal>
        <sin>
          <div>
            <sub>
              <const value="0.05720358871612419" />
              <add>
                <mul>
                  <sin>
                    <const value="0.17115846737349516" />
                  </sin>
                  <div>
                    <lrf />
                    <lrf />
                  </div>
                </mul>
                <sub>
                  <time />
                  <lrf />
                </sub>
              </add>
            </sub>
            <sin>
              <add>
                <div>
                  <time />
                  <pi />
                </div>
                <mul>
                  <const value="1.5435959637248189" />
                  <lrf />
                </mul>
              </add>
            </sin>
          </div>
        </sin>
      </horizontal>
      <vertical>
        <sub>
          <add>
            <mul>
              <cos>
                <sub>
                  <time />
                  <pi />
                </sub>
              </cos>
              <sub>
                <mul>
                  <const value="0.2312589741625357" />
                  <const value="0.6793059664214454" />
                </mul>
                <div>
                  <segment_id />
                  <segment_id />
                </div>
              </sub>
            </mul>
            <mul>
              <cos>
                <add>
                  <const value="1.5858539829311387" />
                  <time />
                </add>
              </cos>
              <add>
                <mul>
                  <segment_id />
                  <pi />
                </mul>
                <add>
                  <lrf />
                  <lrf />
                </add>
              </add>
            </mul>
          </add>
          <add>
            <mul>
              <cos>
                <const value="1.5413121980906404" />
              </cos>
              <sin>
                <div>
                  <time />
                  <lrf />
                </div>
              </sin>
            </mul>
            <add>
              <add>
                <sin>
                  <cos>
                    <div>
                      <adf />
                      <sub>
                        <cos>
                          <sin>
                            <segment_id />
                          </sin>
                        </cos>
                        <add>
                          <sin>
                            <pi />
                          </sin>
                          <cos>
                            <const value="1.580032734566141" />
                          </cos>
                        </add>
                      </sub>
                    </div>
                  </cos>
                </sin>
                <add>
                  <adf />
                  <const value="1.5000124118637188" />
                </add>
              </add>
              <add>
                <add>
                  <adf />
                  <adf />
                </add>
                <cos>
                  <time />
                </cos>
              </add>
            </add>
          </add>
        </sub>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="8" fitness="50.52696135298127" generation="9" index="12" scene="corridor" terrain="smooth" map_seed="1" trial_seeds="15132626183542417656">
    <genome version="2">
      <lrf orientation="19" range="219" threshold="112" />
      <horizontal>
        <sub>
          <sin>
            <add>
              <sin>
                <cos>
                  <lrf />
                </cos>
              </sin>
              <cos>
                <mul>
                  <time />
                  <const value="0.6956882735526189" />
                </mul>
              </cos>
            </add>
          </sin>
          <sub>
            <const value="1.168283107985373" />
            <pi />
          </sub>
        </sub>
      </horizontal>
      <vertical>
        <div>
          <sin>
            <sin>
              <add>
                <pi />
                <const value="1.7272895220250297" />
              </add>
            </sin>
          </sin>
          <mul>
            <sub>
              <mul>
                <pi />
                <lrf />
              </mul>
              <sin>
                <mul>
                  <segment_id />
                  <lrf />
                </mul>
              </sin>
            </sub>
            <sin>
              <sub>
                <time />
                <segment_id />
              </sub>
            </sin>
          </mul>
        </div>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="9" fitness="50.52696135298127" generation="9" index="160" scene="corridor" terrain="smooth" map_seed="1" trial_seeds="15132626183542417656">
    <genome version="2">
      <lrf orientation="19" range="219" threshold="112" />
      <horizontal>
        <sub>
          <add>
            <sin>
              <pi />
            </sin>
            <div>
              <add>
                <segment_id />
                <const value="0.16078319652971218" />
              </add>
              <time />
            </div>
          </add>
          <sub>
            <const value="1.168283107985373" />
            <pi />
          </sub>
        </sub>
      </horizontal>
      <vertical>
        <div>
          <sin>
            <sin>
              <add>
                <pi />
                <const value="1.7272895220250297" />
              </add>
            </sin>
          </sin>
          <mul>
            <sub>
              <mul>
                <pi />
                <lrf />
              </mul>
              <sin>
                <mul>
                  <segment_id />
                  <lrf />
                </mul>
              </sin>
            </sub>
            <sin>
              <sub>
                <time />
                <segment_id />
              </sub>
            </sin>
          </mul>
        </div>
      </vertical>
    </genome>
  </entry>
</hall_of_fame>
