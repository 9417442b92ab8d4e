<?xml version="1.0" encoding="UTF-8"?>
<hall_of_fame version="1" size="10" aggregate="mean">
  <entry stage="2" rank="0" fitness="120" generation="12" index="49" scene="corridor" terrain="rough" map_seed="6858410408334371671" trial_seeds="15403535589460061777">
    <genome version="2">
      <lrf orientation="234" range="43" threshold="47" />
      <horizontal>
        <div>
          <div>
            <mul>
              <mul>
                <div>
                  <sub>
                    <const value="0.3630153686511739" />
                    <const value="0.8244911919508833" />
                  </sub>
                  <cos>
                    <cos>
                      <add>
                        <segment_id />
                        <time />
                      </add>
                    </cos>
                  </cos>
                </div>
                <const value="1.1196661463586197" />
              </mul>
              <add>
                <segment_id />
                <time />
              </add>
            </mul>
            <cos>
              <add>
                <segment_id />
                <time />
              </add>
            </cos>
          </div>
          <cos>
            <cos>
              <div>
                <mul>
                  <const value="0.28993816316016363" />
                  <add>
                    <segment_id />
                    <time />
                  </add>
                </mul>
                <cos>
                  <add>
                    <segment_id />
                    <time />
                  </add>
                </cos>
              </div>
            </cos>
          </cos>
        </div>
      </horizontal>
      <vertical>
        <sub>
          <time />
          <div>
            <mul>
              <segment_id />
              <adf />
            </mul>
            <div>
              <const value="0.1885788787623892" />
              <div>
                <cos>
                  <const value="0.3267873334052034" />
                </cos>
                <div>
                  <const value="0.1885788787623892" />
                  <sub>
                    <time />
                    <const value="0.6616856005222089" />
                  </sub>
                </div>
              </div>
            </div>
          </div>
        </sub>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="1" fitness="95.05689112387924" generation="7" index="91" scene="corridor" terrain="rough" map_seed="8638630750956334437" trial_seeds="18423956077891138192">
    <genome version="2">
      <lrf orientation="253" range="154" threshold="134" />
      <horizontal>
        <mul>
          <cos>
            <add>
              <segment_id />
              <time />
            </add>
          </cos>
          <const value="1.5862544355987203" />
        </mul>
      </horizontal>
      <vertical>
        <mul>
          <add>
            <add>
              <pi />
              <cos>
                <adf />
              </cos>
            </add>
            <const value="0.6616856005222089" />
          </add>
          <adf />
        </mul>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="2" fitness="90.54829860768727" generation="0" index="5" scene="corridor" terrain="smooth" map_seed="1" trial_seeds="5320593685953838463">
    <genome version="2">
      <lrf orientation="234" range="74" threshold="248" />
      <horizontal>
        <div>
          <div>
            <mul>
              <mul>
                <div>
                  <sub>
                    <const value="0.3630153686511739" />
                    <const value="0.8244911919508833" />
                  </sub>
                  <cos>
                    <cos>
                      <add>
                        <segment_id />
                        <time />
                      </add>
                    </cos>
                  </cos>
                </div>
                <const value="1.1196661463586197" />
              </mul>
              <add>
                <segment_id />
                <time />
              </add>
            </mul>
            <cos>
              <add>
                <segment_id />
                <time />
              </add>
            </cos>
          </div>
          <cos>
            <cos>
              <add>
                <segment_id />
                <time />
              </add>
            </cos>
          </cos>
        </div>
      </horizontal>
      <vertical>
        <sub>
          <time />
          <div>
            <mul>
              <segment_id />
              <adf />
            </mul>
            <div>
              <const value="0.1885788787623892" />
              <add>
                <add>
                  <pi />
                  <cos>
                    <adf />
                  </cos>
                </add>
                <const value="0.6616856005222089" />
              </add>
            </div>
          </div>
        </sub>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="3" fitness="87.47008848340242" generation="9" index="3" scene="corridor" terrain="rough" map_seed="5280379630811034975" trial_seeds="10841552139130543248">
    <genome version="2">
      <lrf orientation="234" range="43" threshold="47" />
      <horizontal>
        <div>
          <div>
            <mul>
              <mul>
                <div>
                  <sub>
                    <const value="0.3630153686511739" />
                    <const value="0.8244911919508833" />
                  </sub>
                  <cos>
                    <cos>
                      <add>
                        <segment_id />
                        <time />
                      </add>
                    </cos>
                  </cos>
                </div>
                <const value="1.1196661463586197" />
              </mul>
              <add>
                <segment_id />
                <time />
              </add>
            </mul>
            <cos>
              <add>
                <segment_id />
                <time />
              </add>
            </cos>
          </div>
          <cos>
            <cos>
              <div>
                <mul>
                  <const value="0.28993816316016363" />
                  <add>
                    <segment_id />
                    <time />
                  </add>
                </mul>
                <cos>
                  <add>
                    <segment_id />
                    <time />
                  </add>
                </cos>
              </div>
            </cos>
          </cos>
        </div>
      </horizontal>
      <vertical>
        <sub>
          <time />
          <div>
            <mul>
              <segment_id />
              <adf />
            </mul>
            <div>
              <const value="0.1885788787623892" />
              <sub>
                <time />
                <const value="0.6616856005222089" />
              </sub>
            </div>
          </div>
        </sub>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="4" fitness="83.77305154171238" generation="9" index="58" scene="corridor" terrain="rough" map_seed="5280379630811034975" trial_seeds="10841552139130543248">
    <genome version="2">
      <lrf orientation="234" range="154" threshold="134" />
      <horizontal>
        <div>
          <div>
            <mul>
              <const value="0.28993816316016363" />
              <add>
                <segment_id />
                <time />
              </add>
            </mul>
            <cos>
              <add>
                <segment_id />
                <time />
              </add>
            </cos>
          </div>
          <cos>
            <cos>
              <add>
                <cos>
                  <pi />
                </cos>
                <segment_id />
              </add>
            </cos>
          </cos>
        </div>
      </horizontal>
      <vertical>
        <sub>
          <time />
          <div>
            <mul>
              <segment_id />
              <adf />
            </mul>
            <div>
              <const value="0.1885788787623892" />
              <sub>
                <time />
                <const value="0.6616856005222089" />
              </sub>
            </div>
          </div>
        </sub>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="5" fitness="82.8216700350536" generation="5" index="80" scene="corridor" terrain="rough" map_seed="5000715588524481441" trial_seeds="9607702448372115712">
    <genome version="2">
      <lrf orientation="234" range="43" threshold="45" />
      <horizontal>
        <div>
          <div>
            <mul>
              <const value="0.28993816316016363" />
              <add>
                <segment_id />
                <time />
              </add>
            </mul>
            <cos>
              <add>
                <segment_id />
                <time />
              </add>
            </cos>
          </div>
          <cos>
            <cos>
              <mul>
                <const value="0.2453384608158209" />
                <cos>
                  <lrf />
                </cos>
              </mul>
            </cos>
          </cos>
        </div>
      </horizontal>
      <vertical>
        <sub>
          <time />
          <div>
            <mul>
              <segment_id />
              <adf />
            </mul>
            <div>
              <const value="0.1885788787623892" />
              <sub>
                <time />
                <const value="0.6616856005222089" />
              </sub>
            </div>
          </div>
        </sub>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="6" fitness="81.96982309069264" generation="9" index="133" scene="corridor" terrain="rough" map_seed="5280379630811034975" trial_seeds="10841552139130543248">
    <genome version="2">
      <lrf orientation="234" range="43" threshold="47" />
      <horizontal>
        <div>
          <div>
            <mul>
              <mul>
                <div>
                  <sub>
                    <const value="0.3630153686511739" />
                    <const value="0.8244911919508833" />
                  </sub>
                  <cos>
                    <cos>
                      <add>
                        <segment_id />
                        <time />
                      </add>
                    </cos>
                  </cos>
                </div>
                <const value="1.1196661463586197" />
              </mul>
              <add>
                <segment_id />
                <time />
              </add>
            </mul>
            <cos>
              <add>
                <segment_id />
                <time />
              </add>
            </cos>
          </div>
          <cos>
            <cos>
              <div>
                <mul>
                  <const value="0.28993816316016363" />
                  <add>
                    <segment_id />
                    <time />
                  </add>
                </mul>
                <cos>
                  <add>
                    <segment_id />
                    <time />
                  </add>
                </cos>
              </div>
            </cos>
          </cos>
        </div>
      </horizontal>
      <vertical>
        <sub>
          <time />
          <div>
            <mul>
              <segment_id />
              <adf />
            </mul>
            <div>
              <const value="0.1885788787623892" />
              <sub>
                <div>
                  <mul>
                    <add>
                      <lrf />
                      <sin>
                        <cos>
                          <lrf />
                        </cos>
                      </sin>
                    </add>
                    <lrf />
                  </mul>
                  <adf />
                </div>
                <const value="0.6616856005222089" />
              </sub>
            </div>
          </div>
        </sub>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="7" fitness="81.95169433549975" generation="12" index="178" scene="corridor" terrain="rough" map_seed="6858410408334371671" trial_seeds="15403535589460061777">
    <genome version="2">
      <lrf orientation="234" range="43" threshold="47" />
      <horizontal>
        <div>
          <div>
            <mul>
              <mul>
                <div>
                  <sub>
                    <const value="0.3630153686511739" />
                    <const value="0.8244911919508833" />
                  </sub>
                  <cos>
                    <cos>
                      <add>
                        <segment_id />
                        <time />
                      </add>
                    </cos>
                  </cos>
                </div>
                <const value="1.1196661463586197" />
              </mul>
              <add>
                <segment_id />
                <time />
              </add>
            </mul>
            <cos>
              <add>
                <segment_id />
                <time />
              </add>
            </cos>
          </div>
          <cos>
            <sin>
              <segment_id />
            </sin>
          </cos>
        </div>
      </horizontal>
      <vertical>
        <sub>
          <time />
          <div>
            <mul>
              <segment_id />
              <adf />
            </mul>
            <div>
              <const value="0.1885788787623892" />
              <time />
            </div>
          </div>
        </sub>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="8" fitness="79.72565937575959" generation="8" index="114" scene="corridor" terrain="rough" map_seed="523869138123065783" trial_seeds="16297046013501848104">
    <genome version="2">
      <lrf orientation="234" range="217" threshold="24" />
      <horizontal>
        <div>
          <div>
            <mul>
              <const value="0.28993816316016363" />
              <add>
                <segment_id />
                <time />
              </add>
            </mul>
            <cos>
              <add>
                <segment_id />
                <time />
              </add>
            </cos>
          </div>
          <cos>
            <cos>
              <add>
                <segment_id />
                <time />
              </add>
            </cos>
          </cos>
        </div>
      </horizontal>
      <vertical>
        <sub>
          <time />
          <div>
            <mul>
              <const value="1.2295757897823647" />
              <adf />
            </mul>
            <div>
              <const value="0.1885788787623892" />
              <sub>
                <time />
                <const value="0.6616856005222089" />
              </sub>
            </div>
          </div>
        </sub>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="9" fitness="79.22280148791151" generation="2" index="3" scene="corridor" terrain="rough" map_seed="1662757100783010478" trial_seeds="8734070583712233410">
    <genome version="2">
      <lrf orientation="253" range="165" threshold="88" />
      <horizontal>
        <mul>
          <cos>
            <add>
              <segment_id />
              <time />
            </add>
          </cos>
          <const value="1.5862544355987203" />
        </mul>
      </horizontal>
      <vertical>
        <mul>
          <sin>
            <const value="1.9591433571398837" />
          </sin>
          <adf />
        </mul>
      </vertical>
    </genome>
  </entry>
</hall_of_fame>
