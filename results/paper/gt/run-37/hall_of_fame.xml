<?xml version="1.0" encoding="UTF-8"?>
<hall_of_fame version="1" size="10" aggregate="mean">
  <entry stage="2" rank="0" fitness="120" generation="0" index="8" scene="corridor" terrain="smooth" map_seed="1" trial_seeds="2741968002855564735">
    <genome version="2">
      <lrf orientation="74" range="8" threshold="48" />
      <horizontal>
        <add>
          <mul>
            <sin>
              <sub>
                <add>
                  <const value="1.9271332243561041" />
                  <segment_id />
                </add>
                <time />
              </sub>
            </sin>
            <add>
              <sub>
                <mul>
                  <time />
                  <const value="1.7030839226057064" />
                </mul>
                <sin>
                  <time />
                </sin>
              </sub>
              <div>
                <mul>
                  <sin>
                    <sub>
                      <add>
                        <const value="1.9271332243561041" />
                        <segment_id />
                      </add>
                      <time />
                    </sub>
                  </sin>
                  <add>
                    <sub>
                      <mul>
                        <time />
                        <const value="1.7030839226057064" />
                      </mul>
                      <sin>
                        <time />
                      </sin>
                    </sub>
                    <div>
                      <pi />
                      <sub>
                        <cos>
                          <div>
                            <segment_id />
                            <pi />
                          </div>
                        </cos>
                        <time />
                      </sub>
                    </div>
                  </add>
                </mul>
                <sub>
                  <cos>
                    <div>
                      <segment_id />
                      <pi />
                    </div>
                  </cos>
                  <time />
                </sub>
              </div>
            </add>
          </mul>
          <mul>
            <lrf />
            <sub>
              <const value="1.3608492774702703" />
              <div>
                <cos>
                  <add>
                    <sub>
                      <pi />
                      <time />
                    </sub>
                    <lrf />
                  </add>
                </cos>
                <div>
                  <add>
                    <add>
                      <pi />
                      <lrf />
                    </add>
                    <cos>
                      <const value="0.826228657982762" />
                    </cos>
                  </add>
                  <add>
                    <sub>
                      <cos>
                        <add>
                          <div>
                            <segment_id />
                            <lrf />
                          </div>
                          <pi />
                        </add>
                      </cos>
                      <mul>
                        <add>
                          <div>
                            <const value="0.9903414152110133" />
                            <segment_id />
                          </div>
                          <cos>
                            <const value="0.5960692006354411" />
                          </cos>
                        </add>
                        <mul>
                          <time />
                          <add>
                            <sin>
                              <mul>
                                <const value="1.9366411025029144" />
                                <const value="1.448573102914251" />
                              </mul>
                            </sin>
                            <segment_id />
                          </add>
                        </mul>
                      </mul>
                    </sub>
                    <div>
                      <sin>
                        <add>
                          <pi />
                          <const value="0.012271902476235663" />
                        </add>
                      </sin>
                      <segment_id />
                    </div>
                  </add>
                </div>
              </div>
            </sub>
          </mul>
        </add>
      </horizontal>
      <vertical>
        <add>
          <add>
            <add>
              <add>
                <add>
                  <mul>
                    <adf />
                    <segment_id />
                  </mul>
                  <div>
                    <adf />
                    <pi />
                  </div>
                </add>
                <sin>
                  <sub>
                    <mul>
                      <time />
                      <sin>
                        <mul>
                          <div>
                            <const value="1.6256104344129014" />
                            <segment_id />
                          </div>
                          <sub>
                            <time />
                            <segment_id />
                          </sub>
                        </mul>
                      </sin>
                    </mul>
                    <cos>
                      <segment_id />
                    </cos>
                  </sub>
                </sin>
              </add>
              <div>
                <adf />
                <pi />
              </div>
            </add>
            <mul>
              <adf />
              <segment_id />
            </mul>
          </add>
          <mul>
            <lrf />
            <add>
              <const value="0.09662713429412007" />
              <div>
                <mul>
                  <mul>
                    <sub>
                      <add>
                        <const value="1.123336076582763" />
                        <adf />
                      </add>
                      <sub>
                        <lrf />
                        <time />
                      </sub>
                    </sub>
                    <cos>
                      <mul>
                        <div>
                          <lrf />
                          <cos>
                            <sub>
                              <sub>
                                <time />
                                <time />
                              </sub>
                              <add>
                                <segment_id />
                                <adf />
                              </add>
                            </sub>
                          </cos>
                        </div>
                        <sin>
                          <lrf />
                        </sin>
                      </mul>
                    </cos>
                  </mul>
                  <sub>
                    <pi />
                    <lrf />
                  </sub>
                </mul>
                <sub>
                  <lrf />
                  <time />
                </sub>
              </div>
            </add>
          </mul>
        </add>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="1" fitness="120" generation="0" index="29" scene="corridor" terrain="smooth" map_seed="1" trial_seeds="2741968002855564735">
    <genome version="2">
      <lrf orientation="125" range="122" threshold="26" />
      <horizontal>
        <add>
          <mul>
            <sin>
              <sub>
                <add>
                  <const value="1.9271332243561041" />
                  <segment_id />
                </add>
                <time />
              </sub>
            </sin>
            <add>
              <sub>
                <mul>
                  <time />
                  <const value="1.7030839226057064" />
                </mul>
                <sin>
                  <time />
                </sin>
              </sub>
              <div>
                <sin>
                  <const value="0.565645962632372" />
                </sin>
                <add>
                  <add>
                    <cos>
                      <cos>
                        <add>
                          <const value="1.9271332243561041" />
                          <segment_id />
                        </add>
                      </cos>
                    </cos>
                    <cos>
                      <const value="1.4990782989791227" />
                    </cos>
                  </add>
                  <sub>
                    <add>
                      <const value="1.9271332243561041" />
                      <segment_id />
                    </add>
                    <time />
                  </sub>
                </add>
              </div>
            </add>
          </mul>
          <mul>
            <lrf />
            <div>
              <cos>
                <time />
              </cos>
              <add>
                <cos>
                  <add>
                    <sub>
                      <lrf />
                      <const value="0.08966586583557823" />
                    </sub>
                    <pi />
                  </add>
                </cos>
                <mul>
                  <add>
                    <div>
                      <pi />
                      <lrf />
                    </div>
                    <cos>
                      <const value="0.8137542390541077" />
                    </cos>
                  </add>
                  <sub>
                    <cos>
                      <pi />
                    </cos>
                    <sub>
                      <mul>
                        <sin>
                          <sin>
                            <sub>
                              <lrf />
                              <time />
                            </sub>
                          </sin>
                        </sin>
                        <sin>
                          <lrf />
                        </sin>
                      </mul>
                      <add>
                        <mul>
                          <lrf />
                          <time />
                        </mul>
                        <pi />
                      </add>
                    </sub>
                  </sub>
                </mul>
              </add>
            </div>
          </mul>
        </add>
      </horizontal>
      <vertical>
        <add>
          <add>
            <add>
              <mul>
                <sin>
                  <div>
                    <pi />
                    <adf />
                  </div>
                </sin>
                <segment_id />
              </mul>
              <div>
                <adf />
                <pi />
              </div>
            </add>
            <sin>
              <sub>
                <mul>
                  <time />
                  <cos>
                    <add>
                      <segment_id />
                      <const value="0.7212968503968635" />
                    </add>
                  </cos>
                </mul>
                <cos>
                  <segment_id />
                </cos>
              </sub>
            </sin>
          </add>
          <mul>
            <lrf />
            <mul>
              <pi />
              <mul>
                <div>
                  <div>
                    <cos>
                      <sub>
                        <adf />
                        <lrf />
                      </sub>
                    </cos>
                    <adf />
                  </div>
                  <add>
                    <pi />
                    <lrf />
                  </add>
                </div>
                <cos>
                  <div>
                    <add>
                      <pi />
                      <sin>
                        <mul>
                          <pi />
                          <pi />
                        </mul>
                      </sin>
                    </add>
                    <sin>
                      <pi />
                    </sin>
                  </div>
                </cos>
              </mul>
            </mul>
          </mul>
        </add>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="2" fitness="120" generation="0" index="30" scene="corridor" terrain="smooth" map_seed="1" trial_seeds="2741968002855564735">
    <genome version="2">
      <lrf orientation="233" range="99" threshold="25" />
      <horizontal>
        <add>
          <mul>
            <sin>
              <sub>
                <add>
                  <const value="1.9271332243561041" />
                  <segment_id />
                </add>
                <time />
              </sub>
            </sin>
            <add>
              <sub>
                <mul>
                  <time />
                  <const value="1.9271332243561041" />
                </mul>
                <sin>
                  <time />
                </sin>
              </sub>
              <div>
                <sin>
                  <const value="0.565645962632372" />
                </sin>
                <add>
                  <const value="1.9271332243561041" />
                  <sub>
                    <add>
                      <const value="1.9271332243561041" />
                      <segment_id />
                    </add>
                    <time />
                  </sub>
                </add>
              </div>
            </add>
          </mul>
          <mul>
            <lrf />
            <div>
              <cos>
                <pi />
              </cos>
              <div>
                <cos>
                  <mul>
                    <div>
                      <segment_id />
                      <time />
                    </div>
                    <segment_id />
                  </mul>
                </cos>
                <div>
                  <mul>
                    <add>
                      <const value="0.29306021695226714" />
                      <pi />
                    </add>
                    <cos>
                      <pi />
                    </cos>
                  </mul>
                  <mul>
                    <cos>
                      <lrf />
                    </cos>
                    <div>
                      <time />
                      <mul>
                        <mul>
                          <segment_id />
                          <lrf />
                        </mul>
                        <segment_id />
                      </mul>
                    </div>
                  </mul>
                </div>
              </div>
            </div>
          </mul>
        </add>
      </horizontal>
      <vertical>
        <sub>
          <add>
            <add>
              <mul>
                <sin>
                  <sub>
                    <segment_id />
                    <adf />
                  </sub>
                </sin>
                <segment_id />
              </mul>
              <div>
                <adf />
                <pi />
              </div>
            </add>
            <sin>
              <sub>
                <mul>
                  <time />
                  <cos>
                    <add>
                      <segment_id />
                      <const value="0.7212968503968635" />
                    </add>
                  </cos>
                </mul>
                <cos>
                  <segment_id />
                </cos>
              </sub>
            </sin>
          </add>
          <mul>
            <lrf />
            <div>
              <add>
                <time />
                <time />
              </add>
              <mul>
                <mul>
                  <sub>
                    <cos>
                      <add>
                        <const value="1.0741224551710615" />
                        <pi />
                      </add>
                    </cos>
                    <lrf />
                  </sub>
                  <mul>
                    <pi />
                    <segment_id />
                  </mul>
                </mul>
                <cos>
                  <add>
                    <sub>
                      <const value="1.1240694018669712" />
                      <sin>
                        <div>
                          <const value="1.2481982101222568" />
                          <segment_id />
                        </div>
                      </sin>
                    </sub>
                    <sin>
                      <lrf />
                    </sin>
                  </add>
                </cos>
              </mul>
            </div>
          </mul>
        </sub>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="3" fitness="120" generation="0" index="71" scene="corridor" terrain="smooth" map_seed="1" trial_seeds="2741968002855564735">
    <genome version="2">
      <lrf orientation="105" range="219" threshold="180" />
      <horizontal>
        <add>
          <mul>
            <sin>
              <sub>
                <add>
                  <const value="1.9271332243561041" />
                  <segment_id />
                </add>
                <time />
              </sub>
            </sin>
            <add>
              <sub>
                <mul>
                  <time />
                  <const value="1.7030839226057064" />
                </mul>
                <sin>
                  <time />
                </sin>
              </sub>
              <div>
                <sin>
                  <const value="0.565645962632372" />
                </sin>
                <add>
                  <add>
                    <cos>
                      <cos>
                        <add>
                          <const value="1.9271332243561041" />
                          <segment_id />
                        </add>
                      </cos>
                    </cos>
                    <cos>
                      <const value="1.4990782989791227" />
                    </cos>
                  </add>
                  <sub>
                    <add>
                      <const value="1.9271332243561041" />
                      <segment_id />
                    </add>
                    <time />
                  </sub>
                </add>
              </div>
            </add>
          </mul>
          <mul>
            <lrf />
            <sub>
              <segment_id />
              <add>
                <cos>
                  <div>
                    <mul>
                      <pi />
                      <time />
                    </mul>
                    <segment_id />
                  </div>
                </cos>
                <mul>
                  <mul>
                    <add>
                      <const value="0.6104725229010639" />
                      <lrf />
                    </add>
                    <cos>
                      <lrf />
                    </cos>
                  </mul>
                  <sub>
                    <cos>
                      <segment_id />
                    </cos>
                    <sub>
                      <mul>
                        <sin>
                          <sin>
                            <mul>
                              <segment_id />
                              <pi />
                            </mul>
                          </sin>
                        </sin>
                        <sin>
                          <pi />
                        </sin>
                      </mul>
                      <div>
                        <sub>
                          <time />
                          <pi />
                        </sub>
                        <const value="1.5490668710668511" />
                      </div>
                    </sub>
                  </sub>
                </mul>
              </add>
            </sub>
          </mul>
        </add>
      </horizontal>
      <vertical>
        <sub>
          <add>
            <add>
              <mul>
                <sin>
                  <div>
                    <pi />
                    <adf />
                  </div>
                </sin>
                <segment_id />
              </mul>
              <div>
                <adf />
                <pi />
              </div>
            </add>
            <sin>
              <sub>
                <mul>
                  <time />
                  <cos>
                    <add>
                      <segment_id />
                      <const value="0.7212968503968635" />
                    </add>
                  </cos>
                </mul>
                <cos>
                  <segment_id />
                </cos>
              </sub>
            </sin>
          </add>
          <mul>
            <lrf />
            <add>
              <cos>
                <const value="1.6415037939763921" />
              </cos>
              <mul>
                <div>
                  <div>
                    <cos>
                      <sub>
                        <adf />
                        <time />
                      </sub>
                    </cos>
                    <adf />
                  </div>
                  <add>
                    <lrf />
                    <adf />
                  </add>
                </div>
                <cos>
                  <div>
                    <sub>
                      <adf />
                      <sin>
                        <div>
                          <lrf />
                          <time />
                        </div>
                      </sin>
                    </sub>
                    <sin>
                      <adf />
                    </sin>
                  </div>
                </cos>
              </mul>
            </add>
          </mul>
        </sub>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="4" fitness="120" generation="0" index="85" scene="corridor" terrain="smooth" map_seed="1" trial_seeds="2741968002855564735">
    <genome version="2">
      <lrf orientation="201" range="233" threshold="141" />
      <horizontal>
        <add>
          <mul>
            <sin>
              <sub>
                <add>
                  <const value="1.9271332243561041" />
                  <segment_id />
                </add>
                <time />
              </sub>
            </sin>
            <add>
              <sub>
                <mul>
                  <time />
                  <const value="1.9271332243561041" />
                </mul>
                <sin>
                  <time />
                </sin>
              </sub>
              <div>
                <add>
                  <const value="1.9271332243561041" />
                  <add>
                    <add>
                      <sin>
                        <add>
                          <cos>
                            <add>
                              <const value="1.9271332243561041" />
                              <segment_id />
                            </add>
                          </cos>
                          <cos>
                            <const value="1.4990782989791227" />
                          </cos>
                        </add>
                      </sin>
                      <time />
                    </add>
                    <add>
                      <cos>
                        <segment_id />
                      </cos>
                      <add>
                        <sin>
                          <div>
                            <pi />
                            <time />
                          </div>
                        </sin>
                        <add>
                          <time />
                          <pi />
                        </add>
                      </add>
                    </add>
                  </add>
                </add>
                <add>
                  <const value="1.9271332243561041" />
                  <sub>
                    <add>
                      <const value="1.9271332243561041" />
                      <segment_id />
                    </add>
                    <time />
                  </sub>
                </add>
              </div>
            </add>
          </mul>
          <mul>
            <lrf />
            <sub>
              <sub>
                <pi />
                <lrf />
              </sub>
              <div>
                <cos>
                  <mul>
                    <sub>
                      <pi />
                      <pi />
                    </sub>
                    <segment_id />
                  </mul>
                </cos>
                <sub>
                  <add>
                    <div>
                      <pi />
                      <lrf />
                    </div>
                    <cos>
                      <segment_id />
                    </cos>
                  </add>
                  <add>
                    <div>
                      <time />
                      <mul>
                        <mul>
                          <cos>
                            <sub>
                              <sin>
                                <div>
                                  <lrf />
                                  <const value="1.524428273159578" />
                                </div>
                              </sin>
                              <sin>
                                <pi />
                              </sin>
                            </sub>
                          </cos>
                          <segment_id />
                        </mul>
                        <div>
                          <sin>
                            <lrf />
                          </sin>
                          <mul>
                            <cos>
                              <sub>
                                <segment_id />
                                <segment_id />
                              </sub>
                            </cos>
                            <div>
                              <const value="0.966436382376022" />
                              <lrf />
                            </div>
                          </mul>
                        </div>
                      </mul>
                    </div>
                    <div>
                      <segment_id />
                      <div>
                        <div>
                          <segment_id />
                          <lrf />
                        </div>
                        <const value="1.1142211438849747" />
                      </div>
                    </div>
                  </add>
                </sub>
              </div>
            </sub>
          </mul>
        </add>
      </horizontal>
      <vertical>
        <sub>
          <add>
            <add>
              <mul>
                <sin>
                  <div>
                    <pi />
                    <adf />
                  </div>
                </sin>
                <segment_id />
              </mul>
              <div>
                <adf />
                <pi />
              </div>
            </add>
            <sin>
              <sub>
                <mul>
                  <time />
                  <cos>
                    <add>
                      <segment_id />
                      <const value="0.7212968503968635" />
                    </add>
                  </cos>
                </mul>
                <cos>
                  <segment_id />
                </cos>
              </sub>
            </sin>
          </add>
          <mul>
            <lrf />
            <sub>
              <mul>
                <lrf />
                <lrf />
              </mul>
              <mul>
                <mul>
                  <add>
                    <cos>
                      <add>
                        <const value="1.7660075265556612" />
                        <lrf />
                      </add>
                    </cos>
                    <adf />
                  </add>
                  <sub>
                    <segment_id />
                    <segment_id />
                  </sub>
                </mul>
                <cos>
                  <div>
                    <div>
                      <adf />
                      <sin>
                        <div>
                          <pi />
                          <adf />
                        </div>
                      </sin>
                    </div>
                    <sin>
                      <adf />
                    </sin>
                  </div>
                </cos>
              </mul>
            </sub>
          </mul>
        </sub>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="5" fitness="120" generation="0" index="87" scene="corridor" terrain="smooth" map_seed="1" trial_seeds="2741968002855564735">
    <genome version="2">
      <lrf orientation="112" range="46" threshold="112" />
      <horizontal>
        <sub>
          <mul>
            <sin>
              <sub>
                <add>
                  <const value="1.9271332243561041" />
                  <segment_id />
                </add>
                <time />
              </sub>
            </sin>
            <add>
              <sub>
                <mul>
                  <time />
                  <const value="1.7030839226057064" />
                </mul>
                <sin>
                  <time />
                </sin>
              </sub>
              <div>
                <sin>
                  <const value="0.565645962632372" />
                </sin>
                <sub>
                  <div>
                    <time />
                    <time />
                  </div>
                  <time />
                </sub>
              </div>
            </add>
          </mul>
          <mul>
            <lrf />
            <mul>
              <time />
              <div>
                <cos>
                  <div>
                    <div>
                      <time />
                      <const value="1.9990828855209983" />
                    </div>
                    <lrf />
                  </div>
                </cos>
                <div>
                  <add>
                    <div>
                      <segment_id />
                      <pi />
                    </div>
                    <cos>
                      <const value="1.5617365542223411" />
                    </cos>
                  </add>
                  <mul>
                    <cos>
                      <segment_id />
                    </cos>
                    <mul>
                      <sub>
                        <segment_id />
                        <pi />
                      </sub>
                      <pi />
                    </mul>
                  </mul>
                </div>
              </div>
            </mul>
          </mul>
        </sub>
      </horizontal>
      <vertical>
        <sub>
          <add>
            <add>
              <mul>
                <adf />
                <segment_id />
              </mul>
              <div>
                <adf />
                <pi />
              </div>
            </add>
            <div>
              <adf />
              <pi />
            </div>
          </add>
          <mul>
            <lrf />
            <add>
              <pi />
              <sub>
                <mul>
                  <sub>
                    <const value="0.05962860940281489" />
                    <pi />
                  </sub>
                  <sub>
                    <lrf />
                    <time />
                  </sub>
                </mul>
                <add>
                  <time />
                  <adf />
                </add>
              </sub>
            </add>
          </mul>
        </sub>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="6" fitness="120" generation="0" index="111" scene="corridor" terrain="smooth" map_seed="1" trial_seeds="2741968002855564735">
    <genome version="2">
      <lrf orientation="62" range="5" threshold="235" />
      <horizontal>
        <add>
          <mul>
            <sin>
              <sub>
                <add>
                  <const value="1.9271332243561041" />
                  <segment_id />
                </add>
                <time />
              </sub>
            </sin>
            <add>
              <sub>
                <mul>
                  <time />
                  <const value="1.7030839226057064" />
                </mul>
                <sin>
                  <time />
                </sin>
              </sub>
              <div>
                <sin>
                  <const value="0.565645962632372" />
                </sin>
                <sub>
                  <div>
                    <time />
                    <time />
                  </div>
                  <time />
                </sub>
              </div>
            </add>
          </mul>
          <mul>
            <lrf />
            <mul>
              <segment_id />
              <sub>
                <cos>
                  <div>
                    <sub>
                      <segment_id />
                      <const value="1.4236565792302556" />
                    </sub>
                    <lrf />
                  </div>
                </cos>
                <sub>
                  <mul>
                    <add>
                      <segment_id />
                      <pi />
                    </add>
                    <cos>
                      <const value="0.8155129840711763" />
                    </cos>
                  </mul>
                  <sub>
                    <cos>
                      <pi />
                    </cos>
                    <mul>
                      <mul>
                        <segment_id />
                        <lrf />
                      </mul>
                      <pi />
                    </mul>
                  </sub>
                </sub>
              </sub>
            </mul>
          </mul>
        </add>
      </horizontal>
      <vertical>
        <add>
          <add>
            <add>
              <mul>
                <adf />
                <segment_id />
              </mul>
              <div>
                <adf />
                <pi />
              </div>
            </add>
            <div>
              <adf />
              <pi />
            </div>
          </add>
          <mul>
            <lrf />
            <div>
              <const value="0.06321672636484754" />
              <div>
                <sub>
                  <div>
                    <lrf />
                    <lrf />
                  </div>
                  <add>
                    <segment_id />
                    <const value="0.05770008362949497" />
                  </add>
                </sub>
                <add>
                  <pi />
                  <adf />
                </add>
              </div>
            </div>
          </mul>
        </add>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="7" fitness="120" generation="0" index="117" scene="corridor" terrain="smooth" map_seed="1" trial_seeds="2741968002855564735">
    <genome version="2">
      <lrf orientation="130" range="4" threshold="192" />
      <horizontal>
        <add>
          <mul>
            <sin>
              <sub>
                <add>
                  <const value="1.9271332243561041" />
                  <segment_id />
                </add>
                <time />
              </sub>
            </sin>
            <add>
              <sub>
                <mul>
                  <time />
                  <const value="1.7030839226057064" />
                </mul>
                <sin>
                  <time />
                </sin>
              </sub>
              <div>
                <sin>
                  <const value="0.565645962632372" />
                </sin>
                <sub>
                  <div>
                    <time />
                    <time />
                  </div>
                  <time />
                </sub>
              </div>
            </add>
          </mul>
          <mul>
            <lrf />
            <sub>
              <sub>
                <const value="1.0746946574430518" />
                <time />
              </sub>
              <sub>
                <cos>
                  <mul>
                    <mul>
                      <pi />
                      <lrf />
                    </mul>
                    <pi />
                  </mul>
                </cos>
                <div>
                  <mul>
                    <add>
                      <segment_id />
                      <pi />
                    </add>
                    <cos>
                      <lrf />
                    </cos>
                  </mul>
                  <sub>
                    <cos>
                      <pi />
                    </cos>
                    <mul>
                      <mul>
                        <segment_id />
                        <lrf />
                      </mul>
                      <const value="0.27394205924731696" />
                    </mul>
                  </sub>
                </div>
              </sub>
            </sub>
          </mul>
        </add>
      </horizontal>
      <vertical>
        <sub>
          <add>
            <add>
              <mul>
                <adf />
                <segment_id />
              </mul>
              <div>
                <adf />
                <pi />
              </div>
            </add>
            <div>
              <adf />
              <pi />
            </div>
          </add>
          <mul>
            <lrf />
            <sub>
              <sin>
                <pi />
              </sin>
              <mul>
                <mul>
                  <div>
                    <lrf />
                    <adf />
                  </div>
                  <add>
                    <const value="1.6062181375657216" />
                    <const value="1.9936426413355084" />
                  </add>
                </mul>
                <sub>
                  <pi />
                  <const value="1.4102597309116178" />
                </sub>
              </mul>
            </sub>
          </mul>
        </sub>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="8" fitness="120" generation="0" index="173" scene="corridor" terrain="smooth" map_seed="1" trial_seeds="2741968002855564735">
    <genome version="2">
      <lrf orientation="151" range="6" threshold="41" />
      <horizontal>
        <sub>
          <mul>
            <sin>
              <sub>
                <add>
                  <const value="1.9271332243561041" />
                  <segment_id />
                </add>
                <time />
              </sub>
            </sin>
            <add>
              <sub>
                <mul>
                  <time />
                  <const value="1.7030839226057064" />
                </mul>
                <sin>
                  <time />
                </sin>
              </sub>
              <div>
                <sin>
                  <const value="0.565645962632372" />
                </sin>
                <add>
                  <add>
                    <cos>
                      <cos>
                        <add>
                          <const value="1.9271332243561041" />
                          <segment_id />
                        </add>
                      </cos>
                    </cos>
                    <cos>
                      <const value="1.4990782989791227" />
                    </cos>
                  </add>
                  <sub>
                    <add>
                      <const value="1.9271332243561041" />
                      <segment_id />
                    </add>
                    <time />
                  </sub>
                </add>
              </div>
            </add>
          </mul>
          <mul>
            <lrf />
            <mul>
              <mul>
                <const value="0.08130589656374898" />
                <segment_id />
              </mul>
              <sub>
                <cos>
                  <div>
                    <mul>
                      <segment_id />
                      <time />
                    </mul>
                    <pi />
                  </div>
                </cos>
                <sub>
                  <add>
                    <add>
                      <const value="0.887743722272414" />
                      <pi />
                    </add>
                    <cos>
                      <lrf />
                    </cos>
                  </add>
                  <mul>
                    <cos>
                      <pi />
                    </cos>
                    <div>
                      <div>
                        <sin>
                          <sin>
                            <mul>
                              <pi />
                              <time />
                            </mul>
                          </sin>
                        </sin>
                        <sin>
                          <lrf />
                        </sin>
                      </div>
                      <div>
                        <mul>
                          <segment_id />
                          <pi />
                        </mul>
                        <segment_id />
                      </div>
                    </div>
                  </mul>
                </sub>
              </sub>
            </mul>
          </mul>
        </sub>
      </horizontal>
      <vertical>
        <add>
          <add>
            <add>
              <mul>
                <sin>
                  <div>
                    <pi />
                    <adf />
                  </div>
                </sin>
                <segment_id />
              </mul>
              <div>
                <adf />
                <pi />
              </div>
            </add>
            <sin>
              <sub>
                <mul>
                  <time />
                  <cos>
                    <add>
                      <segment_id />
                      <const value="0.7212968503968635" />
                    </add>
                  </cos>
                </mul>
                <cos>
                  <segment_id />
                </cos>
              </sub>
            </sin>
          </add>
          <mul>
            <lrf />
            <sub>
              <time />
              <div>
                <mul>
                  <sub>
                    <cos>
                      <add>
                        <const value="0.8986870492447492" />
                        <pi />
                      </add>
                    </cos>
                    <adf />
                  </sub>
                  <sub>
                    <segment_id />
                    <adf />
                  </sub>
                </mul>
                <cos>
                  <div>
                    <sub>
                      <const value="1.2209805399326388" />
                      <sin>
                        <sub>
                          <lrf />
                          <pi />
                        </sub>
                      </sin>
                    </sub>
                    <sin>
                      <const value="1.5288938493470792" />
                    </sin>
                  </div>
                </cos>
              </div>
            </sub>
          </mul>
        </add>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="9" fitness="117.54946303967941" generation="0" index="134" scene="corridor" terrain="smooth" map_seed="1" trial_seeds="2741968002855564735">
    <genome version="2">
      <lrf orientation="213" range="212" threshold="200" />
      <horizontal>
        <add>
          <mul>
            <sin>
              <sub>
                <add>
                  <const value="1.9271332243561041" />
                  <segment_id />
                </add>
                <time />
              </sub>
            </sin>
            <add>
              <sub>
                <mul>
                  <time />
                  <const value="1.7030839226057064" />
                </mul>
                <sin>
                  <time />
                </sin>
              </sub>
              <div>
                <mul>
                  <sin>
                    <sub>
                      <add>
                        <const value="1.9271332243561041" />
                        <segment_id />
                      </add>
                      <time />
                    </sub>
                  </sin>
                  <add>
                    <sub>
                      <mul>
                        <time />
                        <const value="1.7030839226057064" />
                      </mul>
                      <sin>
                        <time />
                      </sin>
                    </sub>
                    <div>
                      <pi />
                      <sub>
                        <cos>
                          <div>
                            <segment_id />
                            <pi />
                          </div>
                        </cos>
                        <time />
                      </sub>
                    </div>
                  </add>
                </mul>
                <sub>
                  <cos>
                    <div>
                      <segment_id />
                      <pi />
                    </div>
                  </cos>
                  <time />
                </sub>
              </div>
            </add>
          </mul>
          <mul>
            <lrf />
            <sub>
              <pi />
              <sub>
                <cos>
                  <mul>
                    <sub>
                      <time />
                      <lrf />
                    </sub>
                    <lrf />
                  </mul>
                </cos>
                <mul>
                  <add>
                    <add>
                      <pi />
                      <time />
                    </add>
                    <cos>
                      <pi />
                    </cos>
                  </add>
                  <sub>
                    <sub>
                      <cos>
                        <mul>
                          <mul>
                            <time />
                            <pi />
                          </mul>
                          <lrf />
                        </mul>
                      </cos>
                      <div>
                        <add>
                          <sub>
                            <pi />
                            <time />
                          </sub>
                          <cos>
                            <segment_id />
                          </cos>
                        </add>
                        <sub>
                          <segment_id />
                          <mul>
                            <sin>
                              <sub>
                                <pi />
                                <lrf />
                              </sub>
                            </sin>
                            <lrf />
                          </mul>
                        </sub>
                      </div>
                    </sub>
                    <add>
                      <sin>
                        <add>
                          <pi />
                          <time />
                        </add>
                      </sin>
                      <pi />
                    </add>
                  </sub>
                </mul>
              </sub>
            </sub>
          </mul>
        </add>
      </horizontal>
      <vertical>
        <sub>
          <add>
            <add>
              <add>
                <add>
                  <mul>
                    <adf />
                    <segment_id />
                  </mul>
                  <div>
                    <adf />
                    <pi />
                  </div>
                </add>
                <sin>
                  <sub>
                    <mul>
                      <time />
                      <sin>
                        <mul>
                          <div>
                            <const value="1.6256104344129014" />
                            <segment_id />
                          </div>
                          <sub>
                            <time />
                            <segment_id />
                          </sub>
                        </mul>
                      </sin>
                    </mul>
                    <cos>
                      <segment_id />
                    </cos>
                  </sub>
                </sin>
              </add>
              <div>
                <adf />
                <pi />
              </div>
            </add>
            <mul>
              <adf />
              <segment_id />
            </mul>
          </add>
          <mul>
            <lrf />
            <sub>
              <time />
              <div>
                <sub>
                  <sub>
                    <sub>
                      <sub>
                        <time />
                        <const value="1.2049781519918923" />
                      </sub>
                      <add>
                        <lrf />
                        <const value="1.3430369908394437" />
                      </add>
                    </sub>
                    <cos>
                      <div>
                        <div>
                          <segment_id />
                          <cos>
                            <div>
                              <add>
                                <pi />
                                <adf />
                              </add>
                              <mul>
                                <segment_id />
                                <lrf />
                              </mul>
                            </div>
                          </cos>
                        </div>
                        <sin>
                          <time />
                        </sin>
                      </div>
                    </cos>
                  </sub>
                  <add>
                    <pi />
                    <lrf />
                  </add>
                </sub>
                <sub>
                  <lrf />
                  <pi />
                </sub>
              </div>
            </sub>
          </mul>
        </sub>
      </vertical>
    </genome>
  </entry>
</hall_of_fame>
