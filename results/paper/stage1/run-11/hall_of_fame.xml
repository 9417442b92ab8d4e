<?xml version="1.0" encoding="UTF-8"?>
<hall_of_fame version="1" size="10" aggregate="mean">
  <entry stage="1" rank="0" fitness="71.94407925401302" generation="22" index="0" scene="plain" terrain="smooth" map_seed="1" trial_seeds="14783394504203850516">
    <genome version="2">
      <lrf orientation="93" range="162" threshold="31" />
      <horizontal>
        <cos>
          <mul>
            <segment_id />
            <time />
          </mul>
        </cos>
      </horizontal>
      <vertical>
        <sin>
          <sin>
            <div>
              <adf />
              <segment_id />
            </div>
          </sin>
        </sin>
      </vertical>
    </genome>
  </entry>
  <entry stage="1" rank="1" fitness="61.313964604671554" generation="14" index="1" scene="plain" terrain="smooth" map_seed="1" trial_seeds="17940562407498449235">
    <genome version="2">
      <lrf orientation="248" range="181" threshold="44" />
      <horizontal>
        <cos>
          <div>
            <sub>
              <mul>
                <segment_id />
                <time />
              </mul>
              <pi />
            </sub>
            <cos>
              <time />
            </cos>
          </div>
        </cos>
      </horizontal>
      <vertical>
        <div>
          <sin>
            <sin>
              <sin>
                <adf />
              </sin>
            </sin>
          </sin>
          <pi />
        </div>
      </vertical>
    </genome>
  </entry>
  <entry stage="1" rank="2" fitness="53.66722276671867" generation="16" index="150" scene="plain" terrain="smooth" map_seed="1" trial_seeds="14212539751274121396">
    <genome version="2">
      <lrf orientation="93" range="162" threshold="31" />
      <horizontal>
        <sin>
          <add>
            <add>
              <pi />
              <const value="1.9649746517762425" />
            </add>
            <cos>
              <sub>
                <cos>
                  <cos>
                    <div>
                      <mul>
                        <segment_id />
                        <time />
                      </mul>
                      <segment_id />
                    </div>
                  </cos>
                </cos>
                <add>
                  <sin>
                    <time />
                  </sin>
                  <sin>
                    <time />
                  </sin>
                </add>
              </sub>
            </cos>
          </add>
        </sin>
      </horizontal>
      <vertical>
        <sin>
          <div>
            <cos>
              <sin>
                <add>
                  <pi />
                  <segment_id />
                </add>
              </sin>
            </cos>
            <sin>
              <segment_id />
            </sin>
          </div>
        </sin>
      </vertical>
    </genome>
  </entry>
  <entry stage="1" rank="3" fitness="51.88385452667731" generation="3" index="102" scene="plain" terrain="smooth" map_seed="1" trial_seeds="6586007511786388386">
    <genome version="2">
      <lrf orientation="93" range="162" threshold="31" />
      <horizontal>
        <cos>
          <mul>
            <sub>
              <sin>
                <time />
              </sin>
              <pi />
            </sub>
            <cos>
              <pi />
            </cos>
          </mul>
        </cos>
      </horizontal>
      <vertical>
        <sin>
          <div>
            <cos>
              <sin>
                <add>
                  <pi />
                  <segment_id />
                </add>
              </sin>
            </cos>
            <sin>
              <segment_id />
            </sin>
          </div>
        </sin>
      </vertical>
    </genome>
  </entry>
  <entry stage="1" rank="4" fitness="51.37782194408628" generation="13" index="188" scene="plain" terrain="smooth" map_seed="1" trial_seeds="6843915864880845480">
    <genome version="2">
      <lrf orientation="179" range="54" threshold="16" />
      <horizontal>
        <div>
          <sin>
            <time />
          </sin>
          <segment_id />
        </div>
      </horizontal>
      <vertical>
        <div>
          <div>
            <sub>
              <sub>
                <segment_id />
                <time />
              </sub>
              <sin>
                <adf />
              </sin>
            </sub>
            <time />
          </div>
          <div>
            <sub>
              <adf />
              <pi />
            </sub>
            <sin>
              <time />
            </sin>
          </div>
        </div>
      </vertical>
    </genome>
  </entry>
  <entry stage="1" rank="5" fitness="50.729147300005316" generation="16" index="93" scene="plain" terrain="smooth" map_seed="1" trial_seeds="14212539751274121396">
    <genome version="2">
      <lrf orientation="93" range="162" threshold="31" />
      <horizontal>
        <sin>
          <add>
            <add>
              <pi />
              <const value="1.9649746517762425" />
            </add>
            <cos>
              <sub>
                <cos>
                  <cos>
                    <div>
                      <mul>
                        <segment_id />
                        <time />
                      </mul>
                      <segment_id />
                    </div>
                  </cos>
                </cos>
                <add>
                  <sin>
                    <time />
                  </sin>
                  <mul>
                    <sin>
                      <time />
                    </sin>
                    <cos>
                      <const value="0.11390511029943862" />
                    </cos>
                  </mul>
                </add>
              </sub>
            </cos>
          </add>
        </sin>
      </horizontal>
      <vertical>
        <sin>
          <div>
            <cos>
              <sin>
                <add>
                  <pi />
                  <segment_id />
                </add>
              </sin>
            </cos>
            <sin>
              <segment_id />
            </sin>
          </div>
        </sin>
      </vertical>
    </genome>
  </entry>
  <entry stage="1" rank="6" fitness="46.88063327516609" generation="8" index="156" scene="plain" terrain="smooth" map_seed="1" trial_seeds="16846319935000700646">
    <genome version="2">
      <lrf orientation="190" range="43" threshold="223" />
      <horizontal>
        <sub>
          <cos>
            <const value="1.5262092784916452" />
          </cos>
          <add>
            <sin>
              <time />
            </sin>
            <sin>
              <segment_id />
            </sin>
          </add>
        </sub>
      </horizontal>
      <vertical>
        <sub>
          <sub>
            <sin>
              <segment_id />
            </sin>
            <div>
              <segment_id />
              <segment_id />
            </div>
          </sub>
          <sub>
            <mul>
              <adf />
              <pi />
            </mul>
            <div>
              <adf />
              <segment_id />
            </div>
          </sub>
        </sub>
      </vertical>
    </genome>
  </entry>
  <entry stage="1" rank="7" fitness="46.808805121733265" generation="2" index="61" scene="plain" terrain="smooth" map_seed="1" trial_seeds="10228529818236481490">
    <genome version="2">
      <lrf orientation="248" range="181" threshold="44" />
      <horizontal>
        <cos>
          <sub>
            <segment_id />
            <mul>
              <const value="1.6724626835161984" />
              <time />
            </mul>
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
  <entry stage="1" rank="8" fitness="46.62137238475972" generation="34" index="113" scene="plain" terrain="smooth" map_seed="1" trial_seeds="5860653957279178261">
    <genome version="2">
      <lrf orientation="93" range="162" threshold="31" />
      <horizontal>
        <sin>
          <add>
            <add>
              <pi />
              <const value="1.9649746517762425" />
            </add>
            <cos>
              <sub>
                <cos>
                  <time />
                </cos>
                <add>
                  <sin>
                    <time />
                  </sin>
                  <cos>
                    <cos>
                      <mul>
                        <time />
                        <sin>
                          <time />
                        </sin>
                      </mul>
                    </cos>
                  </cos>
                </add>
              </sub>
            </cos>
          </add>
        </sin>
      </horizontal>
      <vertical>
        <cos>
          <sub>
            <div>
              <sub>
                <sub>
                  <segment_id />
                  <time />
                </sub>
                <sin>
                  <adf />
                </sin>
              </sub>
              <cos>
                <div>
                  <pi />
                  <cos>
                    <pi />
                  </cos>
                </div>
              </cos>
            </div>
            <mul>
              <div>
                <const value="1.3387787672191174" />
                <const value="1.7261248841128085" />
              </div>
              <const value="1.19580268550161" />
            </mul>
          </sub>
        </cos>
      </vertical>
    </genome>
  </entry>
  <entry stage="1" rank="9" fitness="46.45073845533169" generation="34" index="198" scene="plain" terrain="smooth" map_seed="1" trial_seeds="5860653957279178261">
    <genome version="2">
      <lrf orientation="69" range="192" threshold="227" />
      <horizontal>
        <div>
          <cos>
            <cos>
              <time />
            </cos>
          </cos>
          <cos>
            <pi />
          </cos>
        </div>
      </horizontal>
      <vertical>
        <sub>
          <cos>
            <sin>
              <cos>
                <const value="0.3728064636377262" />
              </cos>
            </sin>
          </cos>
          <mul>
            <mul>
              <div>
                <adf />
                <sin>
                  <segment_id />
                </sin>
              </div>
              <sin>
                <mul>
                  <sin>
                    <time />
                  </sin>
                  <sin>
                    <sin>
                      <segment_id />
                    </sin>
                  </sin>
                </mul>
              </sin>
            </mul>
            <segment_id />
          </mul>
        </sub>
      </vertical>
    </genome>
  </entry>
</hall_of_fame>
