<?xml version="1.0" encoding="UTF-8"?>
<hall_of_fame version="1" size="10" aggregate="mean">
  <entry stage="2" rank="0" fitness="91.93041119343128" generation="28" index="120" scene="corridor" terrain="rough" map_seed="324403330555385664" trial_seeds="16411466981232024311">
    <genome version="2">
      <lrf orientation="10" range="144" threshold="10" />
      <horizontal>
        <cos>
          <sub>
            <time />
            <segment_id />
          </sub>
        </cos>
      </horizontal>
      <vertical>
        <sub>
          <sub>
            <div>
              <time />
              <adf />
            </div>
            <cos>
              <sin>
                <pi />
              </sin>
            </cos>
          </sub>
          <cos>
            <mul>
              <sub>
                <mul>
                  <cos>
                    <time />
                  </cos>
                  <time />
                </mul>
                <cos>
                  <cos>
                    <pi />
                  </cos>
                </cos>
              </sub>
              <div>
                <pi />
                <time />
              </div>
            </mul>
          </cos>
        </sub>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="1" fitness="91.93041119343128" generation="28" index="179" scene="corridor" terrain="rough" map_seed="324403330555385664" trial_seeds="16411466981232024311">
    <genome version="2">
      <lrf orientation="10" range="144" threshold="23" />
      <horizontal>
        <cos>
          <sub>
            <time />
            <segment_id />
          </sub>
        </cos>
      </horizontal>
      <vertical>
        <sub>
          <sub>
            <div>
              <time />
              <adf />
            </div>
            <cos>
              <sin>
                <pi />
              </sin>
            </cos>
          </sub>
          <cos>
            <mul>
              <sub>
                <mul>
                  <cos>
                    <time />
                  </cos>
                  <time />
                </mul>
                <cos>
                  <cos>
                    <pi />
                  </cos>
                </cos>
              </sub>
              <div>
                <pi />
                <time />
              </div>
            </mul>
          </cos>
        </sub>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="2" fitness="91.93041119343128" generation="28" index="185" scene="corridor" terrain="rough" map_seed="324403330555385664" trial_seeds="16411466981232024311">
    <genome version="2">
      <lrf orientation="10" range="144" threshold="48" />
      <horizontal>
        <cos>
          <sub>
            <time />
            <segment_id />
          </sub>
        </cos>
      </horizontal>
      <vertical>
        <sub>
          <sub>
            <div>
              <time />
              <adf />
            </div>
            <cos>
              <sin>
                <pi />
              </sin>
            </cos>
          </sub>
          <cos>
            <mul>
              <sub>
                <mul>
                  <cos>
                    <time />
                  </cos>
                  <time />
                </mul>
                <cos>
                  <cos>
                    <pi />
                  </cos>
                </cos>
              </sub>
              <div>
                <pi />
                <time />
              </div>
            </mul>
          </cos>
        </sub>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="3" fitness="87.43097498248217" generation="3" index="142" scene="corridor" terrain="smooth" map_seed="1" trial_seeds="3952918312710057138">
    <genome version="2">
      <lrf orientation="10" range="83" threshold="168" />
      <horizontal>
        <cos>
          <sub>
            <time />
            <segment_id />
          </sub>
        </cos>
      </horizontal>
      <vertical>
        <sub>
          <div>
            <time />
            <adf />
          </div>
          <cos>
            <mul>
              <sub>
                <pi />
                <const value="0.9807294464922536" />
              </sub>
              <sin>
                <pi />
              </sin>
            </mul>
          </cos>
        </sub>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="4" fitness="86.79785236061423" generation="33" index="163" scene="corridor" terrain="rough" map_seed="979895676133716645" trial_seeds="11480316948419507107">
    <genome version="2">
      <lrf orientation="10" range="71" threshold="40" />
      <horizontal>
        <cos>
          <sub>
            <time />
            <segment_id />
          </sub>
        </cos>
      </horizontal>
      <vertical>
        <sub>
          <div>
            <time />
            <adf />
          </div>
          <cos>
            <mul>
              <cos>
                <pi />
              </cos>
              <mul>
                <sub>
                  <pi />
                  <const value="0.9807294464922536" />
                </sub>
                <cos>
                  <sub>
                    <mul>
                      <cos>
                        <time />
                      </cos>
                      <time />
                    </mul>
                    <cos>
                      <cos>
                        <pi />
                      </cos>
                    </cos>
                  </sub>
                </cos>
              </mul>
            </mul>
          </cos>
        </sub>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="5" fitness="86.41848943003845" generation="54" index="4" scene="corridor" terrain="rough" map_seed="7656894046935197550" trial_seeds="6622402486542393128">
    <genome version="2">
      <lrf orientation="10" range="73" threshold="54" />
      <horizontal>
        <cos>
          <sub>
            <time />
            <segment_id />
          </sub>
        </cos>
      </horizontal>
      <vertical>
        <sub>
          <div>
            <time />
            <adf />
          </div>
          <cos>
            <mul>
              <cos>
                <mul>
                  <mul>
                    <sub>
                      <mul>
                        <cos>
                          <time />
                        </cos>
                        <time />
                      </mul>
                      <cos>
                        <cos>
                          <mul>
                            <pi />
                            <cos>
                              <mul>
                                <cos>
                                  <mul>
                                    <sub>
                                      <mul>
                                        <cos>
                                          <time />
                                        </cos>
                                        <time />
                                      </mul>
                                      <cos>
                                        <sub>
                                          <div>
                                            <time />
                                            <adf />
                                          </div>
                                          <cos>
                                            <cos>
                                              <pi />
                                            </cos>
                                          </cos>
                                        </sub>
                                      </cos>
                                    </sub>
                                    <cos>
                                      <cos>
                                        <mul>
                                          <cos>
                                            <sub>
                                              <div>
                                                <time />
                                                <adf />
                                              </div>
                                              <sub>
                                                <pi />
                                                <const value="0.9807294464922536" />
                                              </sub>
                                            </sub>
                                          </cos>
                                          <time />
                                        </mul>
                                      </cos>
                                    </cos>
                                  </mul>
                                </cos>
                                <time />
                              </mul>
                            </cos>
                          </mul>
                        </cos>
                      </cos>
                    </sub>
                    <cos>
                      <sub>
                        <cos>
                          <pi />
                        </cos>
                        <cos>
                          <mul>
                            <cos>
                              <sin>
                                <pi />
                              </sin>
                            </cos>
                            <cos>
                              <sub>
                                <mul>
                                  <div>
                                    <time />
                                    <adf />
                                  </div>
                                  <time />
                                </mul>
                                <div>
                                  <lrf />
                                  <const value="1.0319057277960428" />
                                </div>
                              </sub>
                            </cos>
                          </mul>
                        </cos>
                      </sub>
                    </cos>
                  </mul>
                  <sin>
                    <pi />
                  </sin>
                </mul>
              </cos>
              <cos>
                <sub>
                  <mul>
                    <sub>
                      <pi />
                      <const value="0.9807294464922536" />
                    </sub>
                    <time />
                  </mul>
                  <cos>
                    <mul>
                      <sub>
                        <pi />
                        <const value="0.9807294464922536" />
                      </sub>
                      <mul>
                        <sub>
                          <pi />
                          <const value="0.9807294464922536" />
                        </sub>
                        <cos>
                          <sub>
                            <mul>
                              <div>
                                <time />
                                <adf />
                              </div>
                              <time />
                            </mul>
                            <cos>
                              <cos>
                                <pi />
                              </cos>
                            </cos>
                          </sub>
                        </cos>
                      </mul>
                    </mul>
                  </cos>
                </sub>
              </cos>
            </mul>
          </cos>
        </sub>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="6" fitness="86.41848943003845" generation="54" index="70" scene="corridor" terrain="rough" map_seed="7656894046935197550" trial_seeds="6622402486542393128">
    <genome version="2">
      <lrf orientation="10" range="73" threshold="54" />
      <horizontal>
        <cos>
          <sub>
            <time />
            <segment_id />
          </sub>
        </cos>
      </horizontal>
      <vertical>
        <sub>
          <div>
            <time />
            <adf />
          </div>
          <cos>
            <mul>
              <cos>
                <mul>
                  <mul>
                    <sub>
                      <mul>
                        <cos>
                          <time />
                        </cos>
                        <time />
                      </mul>
                      <cos>
                        <cos>
                          <mul>
                            <pi />
                            <cos>
                              <mul>
                                <cos>
                                  <mul>
                                    <sub>
                                      <mul>
                                        <cos>
                                          <time />
                                        </cos>
                                        <time />
                                      </mul>
                                      <cos>
                                        <sub>
                                          <div>
                                            <time />
                                            <adf />
                                          </div>
                                          <cos>
                                            <cos>
                                              <pi />
                                            </cos>
                                          </cos>
                                        </sub>
                                      </cos>
                                    </sub>
                                    <cos>
                                      <cos>
                                        <mul>
                                          <cos>
                                            <sub>
                                              <div>
                                                <time />
                                                <adf />
                                              </div>
                                              <sub>
                                                <pi />
                                                <const value="0.9807294464922536" />
                                              </sub>
                                            </sub>
                                          </cos>
                                          <time />
                                        </mul>
                                      </cos>
                                    </cos>
                                  </mul>
                                </cos>
                                <time />
                              </mul>
                            </cos>
                          </mul>
                        </cos>
                      </cos>
                    </sub>
                    <cos>
                      <sub>
                        <cos>
                          <pi />
                        </cos>
                        <cos>
                          <mul>
                            <cos>
                              <time />
                            </cos>
                            <cos>
                              <sub>
                                <mul>
                                  <div>
                                    <time />
                                    <adf />
                                  </div>
                                  <time />
                                </mul>
                                <div>
                                  <lrf />
                                  <const value="1.0319057277960428" />
                                </div>
                              </sub>
                            </cos>
                          </mul>
                        </cos>
                      </sub>
                    </cos>
                  </mul>
                  <sin>
                    <pi />
                  </sin>
                </mul>
              </cos>
              <cos>
                <sub>
                  <mul>
                    <sub>
                      <pi />
                      <const value="0.9807294464922536" />
                    </sub>
                    <time />
                  </mul>
                  <cos>
                    <mul>
                      <sub>
                        <pi />
                        <const value="0.9807294464922536" />
                      </sub>
                      <mul>
                        <sub>
                          <pi />
                          <const value="0.9807294464922536" />
                        </sub>
                        <cos>
                          <sub>
                            <mul>
                              <div>
                                <time />
                                <adf />
                              </div>
                              <time />
                            </mul>
                            <cos>
                              <cos>
                                <pi />
                              </cos>
                            </cos>
                          </sub>
                        </cos>
                      </mul>
                    </mul>
                  </cos>
                </sub>
              </cos>
            </mul>
          </cos>
        </sub>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="7" fitness="86.24412091713485" generation="34" index="151" scene="corridor" terrain="rough" map_seed="7059977163011533098" trial_seeds="1432976333365594692">
    <genome version="2">
      <lrf orientation="10" range="71" threshold="168" />
      <horizontal>
        <cos>
          <sub>
            <time />
            <segment_id />
          </sub>
        </cos>
      </horizontal>
      <vertical>
        <sub>
          <div>
            <time />
            <adf />
          </div>
          <mul>
            <sub>
              <pi />
              <const value="0.9807294464922536" />
            </sub>
            <cos>
              <sub>
                <mul>
                  <sub>
                    <div>
                      <time />
                      <sub>
                        <mul>
                          <cos>
                            <time />
                          </cos>
                          <time />
                        </mul>
                        <cos>
                          <cos>
                            <pi />
                          </cos>
                        </cos>
                      </sub>
                    </div>
                    <mul>
                      <sub>
                        <pi />
                        <const value="0.9807294464922536" />
                      </sub>
                      <sin>
                        <pi />
                      </sin>
                    </mul>
                  </sub>
                  <time />
                </mul>
                <cos>
                  <sub>
                    <div>
                      <time />
                      <adf />
                    </div>
                    <time />
                  </sub>
                </cos>
              </sub>
            </cos>
          </mul>
        </sub>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="8" fitness="85.40432918537037" generation="20" index="43" scene="corridor" terrain="rough" map_seed="2492337908051008493" trial_seeds="16671396974663444520">
    <genome version="2">
      <lrf orientation="10" range="73" threshold="168" />
      <horizontal>
        <cos>
          <sub>
            <time />
            <segment_id />
          </sub>
        </cos>
      </horizontal>
      <vertical>
        <sub>
          <div>
            <time />
            <adf />
          </div>
          <cos>
            <mul>
              <sub>
                <pi />
                <const value="0.9807294464922536" />
              </sub>
              <cos>
                <sub>
                  <cos>
                    <cos>
                      <pi />
                    </cos>
                  </cos>
                  <cos>
                    <cos>
                      <pi />
                    </cos>
                  </cos>
                </sub>
              </cos>
            </mul>
          </cos>
        </sub>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="9" fitness="85.40432918537037" generation="20" index="177" scene="corridor" terrain="rough" map_seed="2492337908051008493" trial_seeds="16671396974663444520">
    <genome version="2">
      <lrf orientation="10" range="71" threshold="40" />
      <horizontal>
        <cos>
          <sub>
            <time />
            <segment_id />
          </sub>
        </cos>
      </horizontal>
      <vertical>
        <sub>
          <div>
            <time />
            <adf />
          </div>
          <cos>
            <sub>
              <pi />
              <const value="0.9807294464922536" />
            </sub>
          </cos>
        </sub>
      </vertical>
    </genome>
  </entry>
</hall_of_fame>
