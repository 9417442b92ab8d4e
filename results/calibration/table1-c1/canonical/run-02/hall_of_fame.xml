<?xml version="1.0" encoding="UTF-8"?>
<hall_of_fame version="1" size="10" aggregate="mean">
  <entry stage="2" rank="0" fitness="120" generation="5" index="198" scene="corridor" terrain="smooth" map_seed="1" trial_seeds="11430413048387169841">
    <genome version="2">
      <lrf orientation="236" range="160" threshold="187" />
      <horizontal>
        <cos>
          <sub>
            <segment_id />
            <time />
          </sub>
        </cos>
      </horizontal>
      <vertical>
        <mul>
          <add>
            <add>
              <segment_id />
              <const value="0.7528569890443444" />
            </add>
            <add>
              <lrf />
              <time />
            </add>
          </add>
          <mul>
            <add>
              <const value="0.5651834238735698" />
              <const value="1.7931637075712727" />
            </add>
            <sin>
              <adf />
            </sin>
          </mul>
        </mul>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="1" fitness="78.66486935766302" generation="5" index="102" scene="corridor" terrain="smooth" map_seed="1" trial_seeds="11430413048387169841">
    <genome version="2">
      <lrf orientation="236" range="160" threshold="187" />
      <horizontal>
        <cos>
          <sub>
            <segment_id />
            <time />
          </sub>
        </cos>
      </horizontal>
      <vertical>
        <mul>
          <sin>
            <adf />
          </sin>
          <mul>
            <add>
              <const value="0.5651834238735698" />
              <const value="1.7931637075712727" />
            </add>
            <add>
              <segment_id />
              <const value="1.8243252995577939" />
            </add>
          </mul>
        </mul>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="2" fitness="59.81487739775645" generation="5" index="180" scene="corridor" terrain="smooth" map_seed="1" trial_seeds="11430413048387169841">
    <genome version="2">
      <lrf orientation="70" range="103" threshold="191" />
      <horizontal>
        <cos>
          <sub>
            <segment_id />
            <time />
          </sub>
        </cos>
      </horizontal>
      <vertical>
        <mul>
          <sub>
            <div>
              <cos>
                <mul>
                  <time />
                  <const value="1.367305436716904" />
                </mul>
              </cos>
              <cos>
                <div>
                  <segment_id />
                  <time />
                </div>
              </cos>
            </div>
            <mul>
              <add>
                <const value="1.9059829342027745" />
                <pi />
              </add>
              <add>
                <cos>
                  <pi />
                </cos>
                <add>
                  <adf />
                  <lrf />
                </add>
              </add>
            </mul>
          </sub>
          <sin>
            <sub>
              <mul>
                <const value="0.22354979367551242" />
                <adf />
              </mul>
              <sin>
                <sin>
                  <pi />
                </sin>
              </sin>
            </sub>
          </sin>
        </mul>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="3" fitness="54.35623812105864" generation="4" index="191" scene="corridor" terrain="smooth" map_seed="1" trial_seeds="8639953617505208913">
    <genome version="2">
      <lrf orientation="236" range="160" threshold="187" />
      <horizontal>
        <cos>
          <sub>
            <segment_id />
            <time />
          </sub>
        </cos>
      </horizontal>
      <vertical>
        <mul>
          <sin>
            <adf />
          </sin>
          <mul>
            <add>
              <const value="0.5651834238735698" />
              <const value="1.7931637075712727" />
            </add>
            <sin>
              <adf />
            </sin>
          </mul>
        </mul>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="4" fitness="52.947963845082825" generation="0" index="163" scene="corridor" terrain="smooth" map_seed="1" trial_seeds="17683744970329268229">
    <genome version="2">
      <lrf orientation="7" range="89" threshold="46" />
      <horizontal>
        <mul>
          <div>
            <div>
              <cos>
                <time />
              </cos>
              <sub>
                <time />
                <lrf />
              </sub>
            </div>
            <mul>
              <cos>
                <const value="0.5038776618924845" />
              </cos>
              <sin>
                <segment_id />
              </sin>
            </mul>
          </div>
          <sub>
            <add>
              <mul>
                <segment_id />
                <time />
              </mul>
              <sub>
                <time />
                <pi />
              </sub>
            </add>
            <cos>
              <div>
                <segment_id />
                <const value="1.7106387518949926" />
              </div>
            </cos>
          </sub>
        </mul>
      </horizontal>
      <vertical>
        <div>
          <cos>
            <cos>
              <mul>
                <adf />
                <segment_id />
              </mul>
            </cos>
          </cos>
          <mul>
            <add>
              <add>
                <adf />
                <const value="0.1547295096973078" />
              </add>
              <add>
                <lrf />
                <segment_id />
              </add>
            </add>
            <div>
              <sin>
                <segment_id />
              </sin>
              <sub>
                <pi />
                <adf />
              </sub>
            </div>
          </mul>
        </div>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="5" fitness="51.012605858023534" generation="4" index="88" scene="corridor" terrain="smooth" map_seed="1" trial_seeds="8639953617505208913">
    <genome version="2">
      <lrf orientation="140" range="166" threshold="129" />
      <horizontal>
        <sub>
          <cos>
            <mul>
              <time />
              <const value="0.3565586845059512" />
            </mul>
          </cos>
          <cos>
            <sin>
              <time />
            </sin>
          </cos>
        </sub>
      </horizontal>
      <vertical>
        <sin>
          <add>
            <add>
              <segment_id />
              <const value="0.7528569890443444" />
            </add>
            <add>
              <lrf />
              <time />
            </add>
          </add>
        </sin>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="6" fitness="49.860384471152564" generation="0" index="121" scene="corridor" terrain="smooth" map_seed="1" trial_seeds="17683744970329268229">
    <genome version="2">
      <lrf orientation="236" range="210" threshold="37" />
      <horizontal>
        <cos>
          <sub>
            <segment_id />
            <time />
          </sub>
        </cos>
      </horizontal>
      <vertical>
        <mul>
          <sin>
            <adf />
          </sin>
          <div>
            <const value="0.15972903076752032" />
            <const value="1.4851204863643803" />
          </div>
        </mul>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="7" fitness="48.84358444760794" generation="5" index="188" scene="corridor" terrain="smooth" map_seed="1" trial_seeds="11430413048387169841">
    <genome version="2">
      <lrf orientation="186" range="42" threshold="40" />
      <horizontal>
        <sin>
          <sin>
            <div>
              <sin>
                <time />
              </sin>
              <div>
                <segment_id />
                <pi />
              </div>
            </div>
          </sin>
        </sin>
      </horizontal>
      <vertical>
        <sin>
          <sin>
            <add>
              <add>
                <segment_id />
                <const value="0.7528569890443444" />
              </add>
              <sub>
                <const value="0.4592961414848429" />
                <time />
              </sub>
            </add>
          </sin>
        </sin>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="8" fitness="46.6908651606733" generation="3" index="68" scene="corridor" terrain="smooth" map_seed="1" trial_seeds="722237197986983846">
    <genome version="2">
      <lrf orientation="140" range="165" threshold="214" />
      <horizontal>
        <sub>
          <cos>
            <mul>
              <time />
              <const value="0.3565586845059512" />
            </mul>
          </cos>
          <cos>
            <sin>
              <time />
            </sin>
          </cos>
        </sub>
      </horizontal>
      <vertical>
        <sin>
          <add>
            <add>
              <segment_id />
              <const value="0.7528569890443444" />
            </add>
            <sub>
              <const value="0.4592961414848429" />
              <time />
            </sub>
          </add>
        </sin>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="9" fitness="46.6908651606733" generation="3" index="132" scene="corridor" terrain="smooth" map_seed="1" trial_seeds="722237197986983846">
    <genome version="2">
      <lrf orientation="140" range="166" threshold="129" />
      <horizontal>
        <sub>
          <cos>
            <mul>
              <time />
              <const value="0.3565586845059512" />
            </mul>
          </cos>
          <cos>
            <sin>
              <time />
            </sin>
          </cos>
        </sub>
      </horizontal>
      <vertical>
        <sin>
          <add>
            <add>
              <segment_id />
              <const value="0.7528569890443444" />
            </add>
            <sub>
              <const value="0.4592961414848429" />
              <time />
            </sub>
          </add>
        </sin>
      </vertical>
    </genome>
  </entry>
</hall_of_fame>
