<?xml version="1.0" encoding="UTF-8"?>
<hall_of_fame version="1" size="10" aggregate="mean">
  <entry stage="2" rank="0" fitness="62.29192267609544" generation="1" index="51" scene="corridor" terrain="smooth" map_seed="1" trial_seeds="3252536975932061600">
    <genome version="2">
      <lrf orientation="233" range="236" threshold="93" />
      <horizontal>
        <mul>
          <const value="1.3683757952389903" />
          <lrf />
        </mul>
      </horizontal>
      <vertical>
        <sin>
          <sub>
            <adf />
            <cos>
              <sub>
                <time />
                <segment_id />
              </sub>
            </cos>
          </sub>
        </sin>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="1" fitness="52.17682879867732" generation="24" index="0" scene="corridor" terrain="rough" map_seed="4429447852746227631" trial_seeds="8782107748482134532">
    <genome version="2">
      <lrf orientation="95" range="198" threshold="120" />
      <horizontal>
        <sin>
          <add>
            <div>
              <sin>
                <sub>
                  <cos>
                    <cos>
                      <sub>
                        <segment_id />
                        <segment_id />
                      </sub>
                    </cos>
                  </cos>
                  <cos>
                    <time />
                  </cos>
                </sub>
              </sin>
              <mul>
                <sin>
                  <segment_id />
                </sin>
                <sub>
                  <pi />
                  <segment_id />
                </sub>
              </mul>
            </div>
            <add>
              <sub>
                <div>
                  <segment_id />
                  <const value="1.5709045488074018" />
                </div>
                <cos>
                  <time />
                </cos>
              </sub>
              <cos>
                <sub>
                  <segment_id />
                  <segment_id />
                </sub>
              </cos>
            </add>
          </add>
        </sin>
      </horizontal>
      <vertical>
        <cos>
          <add>
            <div>
              <sub>
                <time />
                <adf />
              </sub>
              <div>
                <mul>
                  <adf />
                  <cos>
                    <cos>
                      <time />
                    </cos>
                  </cos>
                </mul>
                <sub>
                  <time />
                  <time />
                </sub>
              </div>
            </div>
            <div>
              <sub>
                <time />
                <time />
              </sub>
              <div>
                <sub>
                  <lrf />
                  <time />
                </sub>
                <mul>
                  <lrf />
                  <adf />
                </mul>
              </div>
            </div>
          </add>
        </cos>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="2" fitness="52.17682879867732" generation="24" index="130" scene="corridor" terrain="rough" map_seed="4429447852746227631" trial_seeds="8782107748482134532">
    <genome version="2">
      <lrf orientation="95" range="198" threshold="56" />
      <horizontal>
        <sin>
          <add>
            <div>
              <sin>
                <sub>
                  <cos>
                    <cos>
                      <sub>
                        <segment_id />
                        <segment_id />
                      </sub>
                    </cos>
                  </cos>
                  <cos>
                    <time />
                  </cos>
                </sub>
              </sin>
              <mul>
                <sin>
                  <segment_id />
                </sin>
                <sub>
                  <pi />
                  <segment_id />
                </sub>
              </mul>
            </div>
            <add>
              <sub>
                <div>
                  <segment_id />
                  <const value="1.5709045488074018" />
                </div>
                <cos>
                  <time />
                </cos>
              </sub>
              <cos>
                <sub>
                  <segment_id />
                  <segment_id />
                </sub>
              </cos>
            </add>
          </add>
        </sin>
      </horizontal>
      <vertical>
        <cos>
          <add>
            <div>
              <sub>
                <time />
                <adf />
              </sub>
              <div>
                <mul>
                  <adf />
                  <cos>
                    <cos>
                      <time />
                    </cos>
                  </cos>
                </mul>
                <sub>
                  <time />
                  <time />
                </sub>
              </div>
            </div>
            <div>
              <sub>
                <time />
                <time />
              </sub>
              <div>
                <sub>
                  <lrf />
                  <time />
                </sub>
                <mul>
                  <lrf />
                  <adf />
                </mul>
              </div>
            </div>
          </add>
        </cos>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="3" fitness="48.25401765532072" generation="8" index="90" scene="corridor" terrain="rough" map_seed="1012426310708982892" trial_seeds="12880418855162845744">
    <genome version="2">
      <lrf orientation="95" range="60" threshold="77" />
      <horizontal>
        <sin>
          <add>
            <div>
              <sin>
                <cos>
                  <const value="1.9086473927727265" />
                </cos>
              </sin>
              <mul>
                <add>
                  <segment_id />
                  <lrf />
                </add>
                <sin>
                  <const value="1.0333652676747895" />
                </sin>
              </mul>
            </div>
            <add>
              <sub>
                <div>
                  <segment_id />
                  <const value="1.5709045488074018" />
                </div>
                <cos>
                  <time />
                </cos>
              </sub>
              <cos>
                <sub>
                  <segment_id />
                  <segment_id />
                </sub>
              </cos>
            </add>
          </add>
        </sin>
      </horizontal>
      <vertical>
        <div>
          <adf />
          <segment_id />
        </div>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="4" fitness="46.86904939160425" generation="37" index="62" scene="corridor" terrain="rough" map_seed="5215031041618716430" trial_seeds="6621823547814395485">
    <genome version="2">
      <lrf orientation="166" range="31" threshold="120" />
      <horizontal>
        <add>
          <cos>
            <time />
          </cos>
          <cos>
            <const value="1.0333652676747895" />
          </cos>
        </add>
      </horizontal>
      <vertical>
        <mul>
          <time />
          <adf />
        </mul>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="5" fitness="46.86904939160425" generation="37" index="81" scene="corridor" terrain="rough" map_seed="5215031041618716430" trial_seeds="6621823547814395485">
    <genome version="2">
      <lrf orientation="166" range="31" threshold="116" />
      <horizontal>
        <add>
          <cos>
            <time />
          </cos>
          <cos>
            <const value="1.0333652676747895" />
          </cos>
        </add>
      </horizontal>
      <vertical>
        <mul>
          <time />
          <adf />
        </mul>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="6" fitness="46.71162319240406" generation="62" index="31" scene="corridor" terrain="rough" map_seed="7745901951353984455" trial_seeds="7405774577885820825">
    <genome version="2">
      <lrf orientation="77" range="31" threshold="222" />
      <horizontal>
        <div>
          <add>
            <mul>
              <div>
                <div>
                  <div>
                    <pi />
                    <const value="1.5981550858481128" />
                  </div>
                  <sin>
                    <add>
                      <sub>
                        <div>
                          <segment_id />
                          <const value="1.5709045488074018" />
                        </div>
                        <sin>
                          <cos>
                            <const value="1.9086473927727265" />
                          </cos>
                        </sin>
                      </sub>
                      <cos>
                        <sub>
                          <add>
                            <cos>
                              <time />
                            </cos>
                            <sin>
                              <segment_id />
                            </sin>
                          </add>
                          <segment_id />
                        </sub>
                      </cos>
                    </add>
                  </sin>
                </div>
                <mul>
                  <sin>
                    <time />
                  </sin>
                  <sin>
                    <cos>
                      <time />
                    </cos>
                  </sin>
                </mul>
              </div>
              <div>
                <pi />
                <const value="0.4346619265036571" />
              </div>
            </mul>
            <cos>
              <cos>
                <sub>
                  <sin>
                    <const value="1.876623965262162" />
                  </sin>
                  <const value="1.5981550858481128" />
                </sub>
              </cos>
            </cos>
          </add>
          <cos>
            <time />
          </cos>
        </div>
      </horizontal>
      <vertical>
        <add>
          <cos>
            <add>
              <add>
                <mul>
                  <add>
                    <mul>
                      <cos>
                        <time />
                      </cos>
                      <mul>
                        <sub>
                          <time />
                          <div>
                            <mul>
                              <mul>
                                <cos>
                                  <sin>
                                    <time />
                                  </sin>
                                </cos>
                                <mul>
                                  <sin>
                                    <time />
                                  </sin>
                                  <add>
                                    <div>
                                      <lrf />
                                      <segment_id />
                                    </div>
                                    <div>
                                      <lrf />
                                      <cos>
                                        <time />
                                      </cos>
                                    </div>
                                  </add>
                                </mul>
                              </mul>
                              <sub>
                                <lrf />
                                <time />
                              </sub>
                            </mul>
                            <cos>
                              <pi />
                            </cos>
                          </div>
                        </sub>
                        <div>
                          <cos>
                            <add>
                              <div>
                                <div>
                                  <lrf />
                                  <segment_id />
                                </div>
                                <div>
                                  <const value="1.2020288532011645" />
                                  <segment_id />
                                </div>
                              </div>
                              <mul>
                                <mul>
                                  <const value="0.23638929077812065" />
                                  <time />
                                </mul>
                                <cos>
                                  <segment_id />
                                </cos>
                              </mul>
                            </add>
                          </cos>
                          <sin>
                            <sub>
                              <time />
                              <adf />
                            </sub>
                          </sin>
                        </div>
                      </mul>
                    </mul>
                    <sin>
                      <time />
                    </sin>
                  </add>
                  <div>
                    <cos>
                      <add>
                        <div>
                          <adf />
                          <segment_id />
                        </div>
                        <div>
                          <adf />
                          <segment_id />
                        </div>
                      </add>
                    </cos>
                    <div>
                      <adf />
                      <segment_id />
                    </div>
                  </div>
                </mul>
                <adf />
              </add>
              <div>
                <adf />
                <segment_id />
              </div>
            </add>
          </cos>
          <adf />
        </add>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="7" fitness="46.71162319240406" generation="62" index="39" scene="corridor" terrain="rough" map_seed="7745901951353984455" trial_seeds="7405774577885820825">
    <genome version="2">
      <lrf orientation="77" range="31" threshold="222" />
      <horizontal>
        <div>
          <add>
            <mul>
              <div>
                <div>
                  <div>
                    <pi />
                    <const value="1.5981550858481128" />
                  </div>
                  <sin>
                    <add>
                      <sub>
                        <div>
                          <segment_id />
                          <const value="1.5709045488074018" />
                        </div>
                        <sin>
                          <cos>
                            <const value="1.9086473927727265" />
                          </cos>
                        </sin>
                      </sub>
                      <cos>
                        <sub>
                          <add>
                            <cos>
                              <time />
                            </cos>
                            <sin>
                              <segment_id />
                            </sin>
                          </add>
                          <segment_id />
                        </sub>
                      </cos>
                    </add>
                  </sin>
                </div>
                <mul>
                  <sin>
                    <time />
                  </sin>
                  <sin>
                    <cos>
                      <time />
                    </cos>
                  </sin>
                </mul>
              </div>
              <div>
                <pi />
                <const value="0.4346619265036571" />
              </div>
            </mul>
            <cos>
              <cos>
                <sub>
                  <add>
                    <mul>
                      <div>
                        <segment_id />
                        <mul>
                          <sin>
                            <time />
                          </sin>
                          <sin>
                            <cos>
                              <time />
                            </cos>
                          </sin>
                        </mul>
                      </div>
                      <div>
                        <pi />
                        <const value="0.4346619265036571" />
                      </div>
                    </mul>
                    <cos>
                      <cos>
                        <sub>
                          <sin>
                            <const value="1.876623965262162" />
                          </sin>
                          <div>
                            <cos>
                              <time />
                            </cos>
                            <segment_id />
                          </div>
                        </sub>
                      </cos>
                    </cos>
                  </add>
                  <const value="1.5981550858481128" />
                </sub>
              </cos>
            </cos>
          </add>
          <cos>
            <time />
          </cos>
        </div>
      </horizontal>
      <vertical>
        <add>
          <cos>
            <add>
              <add>
                <mul>
                  <add>
                    <mul>
                      <cos>
                        <time />
                      </cos>
                      <mul>
                        <sub>
                          <time />
                          <div>
                            <mul>
                              <mul>
                                <cos>
                                  <sin>
                                    <time />
                                  </sin>
                                </cos>
                                <mul>
                                  <sin>
                                    <time />
                                  </sin>
                                  <add>
                                    <div>
                                      <lrf />
                                      <segment_id />
                                    </div>
                                    <div>
                                      <lrf />
                                      <cos>
                                        <time />
                                      </cos>
                                    </div>
                                  </add>
                                </mul>
                              </mul>
                              <sub>
                                <lrf />
                                <time />
                              </sub>
                            </mul>
                            <cos>
                              <pi />
                            </cos>
                          </div>
                        </sub>
                        <div>
                          <cos>
                            <add>
                              <div>
                                <div>
                                  <lrf />
                                  <segment_id />
                                </div>
                                <div>
                                  <const value="1.2020288532011645" />
                                  <segment_id />
                                </div>
                              </div>
                              <mul>
                                <mul>
                                  <const value="0.23638929077812065" />
                                  <time />
                                </mul>
                                <cos>
                                  <segment_id />
                                </cos>
                              </mul>
                            </add>
                          </cos>
                          <sin>
                            <sub>
                              <time />
                              <adf />
                            </sub>
                          </sin>
                        </div>
                      </mul>
                    </mul>
                    <sin>
                      <time />
                    </sin>
                  </add>
                  <div>
                    <cos>
                      <add>
                        <div>
                          <adf />
                          <segment_id />
                        </div>
                        <div>
                          <adf />
                          <segment_id />
                        </div>
                      </add>
                    </cos>
                    <div>
                      <adf />
                      <segment_id />
                    </div>
                  </div>
                </mul>
                <adf />
              </add>
              <div>
                <adf />
                <segment_id />
              </div>
            </add>
          </cos>
          <adf />
        </add>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="8" fitness="46.57252358408464" generation="38" index="31" scene="corridor" terrain="rough" map_seed="8705883491513935132" trial_seeds="14311782856156382132">
    <genome version="2">
      <lrf orientation="166" range="136" threshold="253" />
      <horizontal>
        <add>
          <cos>
            <time />
          </cos>
          <cos>
            <segment_id />
          </cos>
        </add>
      </horizontal>
      <vertical>
        <div>
          <adf />
          <sin>
            <time />
          </sin>
        </div>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="9" fitness="45.654130564555416" generation="53" index="51" scene="corridor" terrain="rough" map_seed="4199676261042738676" trial_seeds="7596977736291119728">
    <genome version="2">
      <lrf orientation="166" range="31" threshold="42" />
      <horizontal>
        <add>
          <div>
            <div>
              <div>
                <pi />
                <const value="1.5981550858481128" />
              </div>
              <sub>
                <div>
                  <segment_id />
                  <const value="1.5709045488074018" />
                </div>
                <add>
                  <cos>
                    <time />
                  </cos>
                  <cos>
                    <segment_id />
                  </cos>
                </add>
              </sub>
            </div>
            <cos>
              <time />
            </cos>
          </div>
          <cos>
            <sin>
              <time />
            </sin>
          </cos>
        </add>
      </horizontal>
      <vertical>
        <sin>
          <time />
        </sin>
      </vertical>
    </genome>
  </entry>
</hall_of_fame>
