<?xml version="1.0" encoding="UTF-8"?>
<hall_of_fame version="1" size="10" aggregate="mean">
  <entry stage="2" rank="0" fitness="120" generation="36" index="13" scene="corridor" terrain="rough" map_seed="7887956385650735714" trial_seeds="8473468407586240188">
    <genome version="2">
      <lrf orientation="132" range="57" threshold="25" />
      <horizontal>
        <add>
          <div>
            <sin>
              <add>
                <segment_id />
                <time />
              </add>
            </sin>
            <add>
              <pi />
              <lrf />
            </add>
          </div>
          <sin>
            <add>
              <time />
              <segment_id />
            </add>
          </sin>
        </add>
      </horizontal>
      <vertical>
        <adf />
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="1" fitness="119.49263343904383" generation="35" index="141" scene="corridor" terrain="rough" map_seed="3263794637698876419" trial_seeds="15411646478512381847">
    <genome version="2">
      <lrf orientation="250" range="18" threshold="139" />
      <horizontal>
        <sub>
          <div>
            <div>
              <mul>
                <pi />
                <lrf />
              </mul>
              <lrf />
            </div>
            <add>
              <cos>
                <add>
                  <time />
                  <segment_id />
                </add>
              </cos>
              <time />
            </add>
          </div>
          <sin>
            <add>
              <time />
              <segment_id />
            </add>
          </sin>
        </sub>
      </horizontal>
      <vertical>
        <adf />
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="2" fitness="94.34666477691877" generation="35" index="2" scene="corridor" terrain="rough" map_seed="3263794637698876419" trial_seeds="15411646478512381847">
    <genome version="2">
      <lrf orientation="250" range="18" threshold="139" />
      <horizontal>
        <sub>
          <div>
            <mul>
              <sin>
                <lrf />
              </sin>
              <sin>
                <time />
              </sin>
            </mul>
            <add>
              <cos>
                <add>
                  <time />
                  <segment_id />
                </add>
              </cos>
              <time />
            </add>
          </div>
          <sin>
            <add>
              <time />
              <segment_id />
            </add>
          </sin>
        </sub>
      </horizontal>
      <vertical>
        <adf />
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="3" fitness="89.69808472422604" generation="23" index="52" scene="corridor" terrain="rough" map_seed="6059128590509678388" trial_seeds="17406968050152358145">
    <genome version="2">
      <lrf orientation="176" range="56" threshold="28" />
      <horizontal>
        <sub>
          <sub>
            <time />
            <time />
          </sub>
          <sin>
            <add>
              <div>
                <mul>
                  <lrf />
                  <pi />
                </mul>
                <add>
                  <pi />
                  <lrf />
                </add>
              </div>
              <sin>
                <add>
                  <segment_id />
                  <time />
                </add>
              </sin>
            </add>
          </sin>
        </sub>
      </horizontal>
      <vertical>
        <cos>
          <sub>
            <div>
              <adf />
              <adf />
            </div>
            <add>
              <time />
              <segment_id />
            </add>
          </sub>
        </cos>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="4" fitness="89.044464084101" generation="35" index="41" scene="corridor" terrain="rough" map_seed="3263794637698876419" trial_seeds="15411646478512381847">
    <genome version="2">
      <lrf orientation="176" range="112" threshold="184" />
      <horizontal>
        <sin>
          <add>
            <div>
              <segment_id />
              <add>
                <segment_id />
                <time />
              </add>
            </div>
            <sin>
              <add>
                <segment_id />
                <time />
              </add>
            </sin>
          </add>
        </sin>
      </horizontal>
      <vertical>
        <adf />
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="5" fitness="89.03425499191341" generation="36" index="138" scene="corridor" terrain="rough" map_seed="7887956385650735714" trial_seeds="8473468407586240188">
    <genome version="2">
      <lrf orientation="132" range="57" threshold="150" />
      <horizontal>
        <add>
          <div>
            <sin>
              <add>
                <segment_id />
                <time />
              </add>
            </sin>
            <add>
              <pi />
              <lrf />
            </add>
          </div>
          <sin>
            <add>
              <time />
              <segment_id />
            </add>
          </sin>
        </add>
      </horizontal>
      <vertical>
        <adf />
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="6" fitness="86.91802243806285" generation="24" index="130" scene="corridor" terrain="rough" map_seed="793281725897493104" trial_seeds="15793311728884232521">
    <genome version="2">
      <lrf orientation="176" range="112" threshold="150" />
      <horizontal>
        <sin>
          <add>
            <segment_id />
            <time />
          </add>
        </sin>
      </horizontal>
      <vertical>
        <cos>
          <sub>
            <sub>
              <div>
                <adf />
                <adf />
              </div>
              <div>
                <const value="0.44964250085697377" />
                <adf />
              </div>
            </sub>
            <lrf />
          </sub>
        </cos>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="7" fitness="82.93076202927473" generation="1" index="144" scene="corridor" terrain="smooth" map_seed="1" trial_seeds="13000554972834818283">
    <genome version="2">
      <lrf orientation="176" range="231" threshold="40" />
      <horizontal>
        <sub>
          <sub>
            <time />
            <time />
          </sub>
          <sin>
            <lrf />
          </sin>
        </sub>
      </horizontal>
      <vertical>
        <cos>
          <sub>
            <div>
              <adf />
              <adf />
            </div>
            <add>
              <time />
              <segment_id />
            </add>
          </sub>
        </cos>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="8" fitness="81.82586797209566" generation="25" index="10" scene="corridor" terrain="rough" map_seed="3452379206137151785" trial_seeds="14943864552881949242">
    <genome version="2">
      <lrf orientation="132" range="57" threshold="139" />
      <horizontal>
        <add>
          <div>
            <mul>
              <lrf />
              <pi />
            </mul>
            <add>
              <pi />
              <lrf />
            </add>
          </div>
          <sin>
            <add>
              <segment_id />
              <time />
            </add>
          </sin>
        </add>
      </horizontal>
      <vertical>
        <sub>
          <lrf />
          <adf />
        </sub>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="9" fitness="81.72310356585007" generation="30" index="196" scene="corridor" terrain="rough" map_seed="6143615441382393631" trial_seeds="9496493212515829908">
    <genome version="2">
      <lrf orientation="176" range="18" threshold="184" />
      <horizontal>
        <sub>
          <sub>
            <time />
            <time />
          </sub>
          <sin>
            <add>
              <div>
                <sin>
                  <lrf />
                </sin>
                <add>
                  <pi />
                  <lrf />
                </add>
              </div>
              <sin>
                <add>
                  <segment_id />
                  <time />
                </add>
              </sin>
            </add>
          </sin>
        </sub>
      </horizontal>
      <vertical>
        <sub>
          <lrf />
          <adf />
        </sub>
      </vertical>
    </genome>
  </entry>
</hall_of_fame>
