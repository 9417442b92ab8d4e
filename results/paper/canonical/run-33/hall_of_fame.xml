<?xml version="1.0" encoding="UTF-8"?>
<hall_of_fame version="1" size="10" aggregate="mean">
  <entry stage="2" rank="0" fitness="120" generation="34" index="196" scene="corridor" terrain="rough" map_seed="2288388155130234098" trial_seeds="17603607939848739974">
    <genome version="2">
      <lrf orientation="226" range="146" threshold="231" />
      <horizontal>
        <add>
          <sub>
            <cos>
              <sub>
                <sin>
                  <lrf />
                </sin>
                <add>
                  <segment_id />
                  <time />
                </add>
              </sub>
            </cos>
            <div>
              <sub>
                <cos>
                  <sub>
                    <sin>
                      <lrf />
                    </sin>
                    <add>
                      <segment_id />
                      <time />
                    </add>
                  </sub>
                </cos>
                <div>
                  <sin>
                    <lrf />
                  </sin>
                  <sub>
                    <add>
                      <sub>
                        <sin>
                          <cos>
                            <sub>
                              <sin>
                                <lrf />
                              </sin>
                              <add>
                                <segment_id />
                                <time />
                              </add>
                            </sub>
                          </cos>
                        </sin>
                        <lrf />
                      </sub>
                      <const value="1.0487721158791972" />
                    </add>
                    <cos>
                      <time />
                    </cos>
                  </sub>
                </div>
              </sub>
              <sub>
                <add>
                  <time />
                  <time />
                </add>
                <sin>
                  <segment_id />
                </sin>
              </sub>
            </div>
          </sub>
          <sin>
            <cos>
              <cos>
                <const value="0.27716063884534736" />
              </cos>
            </cos>
          </sin>
        </add>
      </horizontal>
      <vertical>
        <add>
          <div>
            <adf />
            <const value="0.5713302187369151" />
          </div>
          <div>
            <adf />
            <const value="0.5713302187369151" />
          </div>
        </add>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="1" fitness="109.83401947745548" generation="11" index="158" scene="corridor" terrain="rough" map_seed="8918498153986853235" trial_seeds="16635700168656195587">
    <genome version="2">
      <lrf orientation="59" range="146" threshold="36" />
      <horizontal>
        <cos>
          <sub>
            <segment_id />
            <time />
          </sub>
        </cos>
      </horizontal>
      <vertical>
        <sin>
          <adf />
        </sin>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="2" fitness="95.14989967835483" generation="21" index="182" scene="corridor" terrain="rough" map_seed="1847272156466419561" trial_seeds="15778988448405926501">
    <genome version="2">
      <lrf orientation="226" range="187" threshold="32" />
      <horizontal>
        <add>
          <sub>
            <cos>
              <div>
                <segment_id />
                <segment_id />
              </div>
            </cos>
            <div>
              <cos>
                <add>
                  <pi />
                  <const value="1.0487721158791972" />
                </add>
              </cos>
              <sub>
                <add>
                  <time />
                  <time />
                </add>
                <sin>
                  <segment_id />
                </sin>
              </sub>
            </div>
          </sub>
          <sin>
            <add>
              <segment_id />
              <time />
            </add>
          </sin>
        </add>
      </horizontal>
      <vertical>
        <add>
          <sin>
            <add>
              <sin>
                <adf />
              </sin>
              <add>
                <sin>
                  <add>
                    <cos>
                      <sin>
                        <pi />
                      </sin>
                    </cos>
                    <sin>
                      <cos>
                        <pi />
                      </cos>
                    </sin>
                  </add>
                </sin>
                <sub>
                  <cos>
                    <sin>
                      <lrf />
                    </sin>
                  </cos>
                  <cos>
                    <lrf />
                  </cos>
                </sub>
              </add>
            </add>
          </sin>
          <div>
            <adf />
            <const value="0.5713302187369151" />
          </div>
        </add>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="3" fitness="92.35929312758299" generation="16" index="0" scene="corridor" terrain="rough" map_seed="6169741163276026027" trial_seeds="2947508998301952831">
    <genome version="2">
      <lrf orientation="254" range="52" threshold="32" />
      <horizontal>
        <div>
          <div>
            <sin>
              <add>
                <sub>
                  <segment_id />
                  <pi />
                </sub>
                <add>
                  <time />
                  <time />
                </add>
              </add>
            </sin>
            <div>
              <cos>
                <cos>
                  <segment_id />
                </cos>
              </cos>
              <add>
                <add>
                  <time />
                  <pi />
                </add>
                <mul>
                  <segment_id />
                  <lrf />
                </mul>
              </add>
            </div>
          </div>
          <cos>
            <sin>
              <div>
                <add>
                  <cos>
                    <time />
                  </cos>
                  <time />
                </add>
                <mul>
                  <pi />
                  <const value="0.40629256965773997" />
                </mul>
              </div>
            </sin>
          </cos>
        </div>
      </horizontal>
      <vertical>
        <sub>
          <div>
            <adf />
            <const value="0.5713302187369151" />
          </div>
          <mul>
            <cos>
              <segment_id />
            </cos>
            <sub>
              <add>
                <lrf />
                <lrf />
              </add>
              <cos>
                <segment_id />
              </cos>
            </sub>
          </mul>
        </sub>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="4" fitness="89.4419558952662" generation="12" index="129" scene="corridor" terrain="rough" map_seed="8757433683388648099" trial_seeds="5338302619571926436">
    <genome version="2">
      <lrf orientation="226" range="187" threshold="32" />
      <horizontal>
        <add>
          <sub>
            <cos>
              <sub>
                <sin>
                  <lrf />
                </sin>
                <add>
                  <segment_id />
                  <time />
                </add>
              </sub>
            </cos>
            <div>
              <sub>
                <sin>
                  <lrf />
                </sin>
                <add>
                  <segment_id />
                  <time />
                </add>
              </sub>
              <cos>
                <sub>
                  <segment_id />
                  <time />
                </sub>
              </cos>
            </div>
          </sub>
          <sin>
            <cos>
              <cos>
                <const value="0.27716063884534736" />
              </cos>
            </cos>
          </sin>
        </add>
      </horizontal>
      <vertical>
        <add>
          <mul>
            <segment_id />
            <adf />
          </mul>
          <div>
            <adf />
            <const value="0.5713302187369151" />
          </div>
        </add>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="5" fitness="88.15187187121917" generation="18" index="153" scene="corridor" terrain="rough" map_seed="8962496204813611180" trial_seeds="8363241495771562235">
    <genome version="2">
      <lrf orientation="59" range="187" threshold="78" />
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
          <div>
            <adf />
            <const value="0.5713302187369151" />
          </div>
          <sub>
            <lrf />
            <lrf />
          </sub>
        </sub>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="6" fitness="82.31329337374521" generation="6" index="128" scene="corridor" terrain="rough" map_seed="5484354599140022237" trial_seeds="14217880131553240120">
    <genome version="2">
      <lrf orientation="129" range="147" threshold="74" />
      <horizontal>
        <cos>
          <sub>
            <segment_id />
            <time />
          </sub>
        </cos>
      </horizontal>
      <vertical>
        <div>
          <div>
            <adf />
            <segment_id />
          </div>
          <cos>
            <mul>
              <sub>
                <cos>
                  <lrf />
                </cos>
                <sin>
                  <segment_id />
                </sin>
              </sub>
              <cos>
                <sin>
                  <segment_id />
                </sin>
              </cos>
            </mul>
          </cos>
        </div>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="7" fitness="81.98038675034154" generation="21" index="180" scene="corridor" terrain="rough" map_seed="1847272156466419561" trial_seeds="15778988448405926501">
    <genome version="2">
      <lrf orientation="254" range="146" threshold="32" />
      <horizontal>
        <div>
          <div>
            <sin>
              <sub>
                <segment_id />
                <time />
              </sub>
            </sin>
            <div>
              <cos>
                <cos>
                  <segment_id />
                </cos>
              </cos>
              <add>
                <add>
                  <time />
                  <pi />
                </add>
                <mul>
                  <segment_id />
                  <lrf />
                </mul>
              </add>
            </div>
          </div>
          <cos>
            <sin>
              <div>
                <add>
                  <time />
                  <time />
                </add>
                <mul>
                  <pi />
                  <const value="0.40629256965773997" />
                </mul>
              </div>
            </sin>
          </cos>
        </div>
      </horizontal>
      <vertical>
        <div>
          <adf />
          <const value="0.5713302187369151" />
        </div>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="8" fitness="81.37554677297805" generation="32" index="51" scene="corridor" terrain="rough" map_seed="691050493304132500" trial_seeds="15464786620058473126">
    <genome version="2">
      <lrf orientation="226" range="187" threshold="93" />
      <horizontal>
        <add>
          <sub>
            <cos>
              <div>
                <segment_id />
                <segment_id />
              </div>
            </cos>
            <div>
              <cos>
                <add>
                  <sub>
                    <sin>
                      <lrf />
                    </sin>
                    <div>
                      <cos>
                        <add>
                          <pi />
                          <const value="1.0487721158791972" />
                        </add>
                      </cos>
                      <sub>
                        <add>
                          <time />
                          <time />
                        </add>
                        <sin>
                          <segment_id />
                        </sin>
                      </sub>
                    </div>
                  </sub>
                  <sin>
                    <add>
                      <segment_id />
                      <time />
                    </add>
                  </sin>
                </add>
              </cos>
              <sub>
                <segment_id />
                <time />
              </sub>
            </div>
          </sub>
          <sin>
            <sub>
              <sin>
                <lrf />
              </sin>
              <add>
                <segment_id />
                <time />
              </add>
            </sub>
          </sin>
        </add>
      </horizontal>
      <vertical>
        <add>
          <add>
            <sin>
              <add>
                <sin>
                  <lrf />
                </sin>
                <div>
                  <adf />
                  <const value="0.5713302187369151" />
                </div>
              </add>
            </sin>
            <div>
              <adf />
              <const value="0.5713302187369151" />
            </div>
          </add>
          <div>
            <add>
              <adf />
              <mul>
                <adf />
                <lrf />
              </mul>
            </add>
            <const value="0.5713302187369151" />
          </div>
        </add>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="9" fitness="81.03937528740276" generation="22" index="2" scene="corridor" terrain="rough" map_seed="8391041863593397448" trial_seeds="10623051087106144091">
    <genome version="2">
      <lrf orientation="226" range="187" threshold="168" />
      <horizontal>
        <add>
          <sub>
            <sin>
              <lrf />
            </sin>
            <div>
              <cos>
                <add>
                  <pi />
                  <const value="1.0487721158791972" />
                </add>
              </cos>
              <add>
                <sub>
                  <segment_id />
                  <pi />
                </sub>
                <add>
                  <time />
                  <time />
                </add>
              </add>
            </div>
          </sub>
          <sin>
            <add>
              <segment_id />
              <time />
            </add>
          </sin>
        </add>
      </horizontal>
      <vertical>
        <add>
          <sin>
            <add>
              <sin>
                <lrf />
              </sin>
              <sin>
                <cos>
                  <pi />
                </cos>
              </sin>
            </add>
          </sin>
          <div>
            <adf />
            <const value="0.5713302187369151" />
          </div>
        </add>
      </vertical>
    </genome>
  </entry>
</hall_of_fame>
