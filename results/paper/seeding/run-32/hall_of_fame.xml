<?xml version="1.0" encoding="UTF-8"?>
<hall_of_fame version="1" size="10" aggregate="mean">
  <entry stage="2" rank="0" fitness="120" generation="7" index="0" scene="corridor" terrain="rough" map_seed="5932950925202640251" trial_seeds="4423711171719743747">
    <genome version="2">
      <lrf orientation="136" range="189" threshold="193" />
      <horizontal>
        <mul>
          <mul>
            <add>
              <segment_id />
              <time />
            </add>
            <cos>
              <add>
                <time />
                <segment_id />
              </add>
            </cos>
          </mul>
          <time />
        </mul>
      </horizontal>
      <vertical>
        <add>
          <adf />
          <div>
            <sin>
              <div>
                <time />
                <pi />
              </div>
            </sin>
            <div>
              <pi />
              <cos>
                <adf />
              </cos>
            </div>
          </div>
        </add>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="1" fitness="120" generation="7" index="1" scene="corridor" terrain="rough" map_seed="5932950925202640251" trial_seeds="4423711171719743747">
    <genome version="2">
      <lrf orientation="210" range="189" threshold="110" />
      <horizontal>
        <mul>
          <mul>
            <add>
              <segment_id />
              <time />
            </add>
            <cos>
              <add>
                <time />
                <segment_id />
              </add>
            </cos>
          </mul>
          <time />
        </mul>
      </horizontal>
      <vertical>
        <add>
          <adf />
          <div>
            <sin>
              <div>
                <time />
                <pi />
              </div>
            </sin>
            <div>
              <pi />
              <cos>
                <adf />
              </cos>
            </div>
          </div>
        </add>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="2" fitness="120" generation="7" index="2" scene="corridor" terrain="rough" map_seed="5932950925202640251" trial_seeds="4423711171719743747">
    <genome version="2">
      <lrf orientation="136" range="133" threshold="7" />
      <horizontal>
        <mul>
          <mul>
            <add>
              <segment_id />
              <time />
            </add>
            <cos>
              <add>
                <time />
                <segment_id />
              </add>
            </cos>
          </mul>
          <time />
        </mul>
      </horizontal>
      <vertical>
        <add>
          <adf />
          <div>
            <sin>
              <div>
                <time />
                <pi />
              </div>
            </sin>
            <div>
              <pi />
              <cos>
                <adf />
              </cos>
            </div>
          </div>
        </add>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="3" fitness="120" generation="7" index="31" scene="corridor" terrain="rough" map_seed="5932950925202640251" trial_seeds="4423711171719743747">
    <genome version="2">
      <lrf orientation="136" range="189" threshold="193" />
      <horizontal>
        <mul>
          <mul>
            <add>
              <time />
              <segment_id />
            </add>
            <cos>
              <add>
                <time />
                <segment_id />
              </add>
            </cos>
          </mul>
          <time />
        </mul>
      </horizontal>
      <vertical>
        <add>
          <adf />
          <div>
            <sin>
              <div>
                <time />
                <pi />
              </div>
            </sin>
            <div>
              <pi />
              <cos>
                <adf />
              </cos>
            </div>
          </div>
        </add>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="4" fitness="120" generation="7" index="67" scene="corridor" terrain="rough" map_seed="5932950925202640251" trial_seeds="4423711171719743747">
    <genome version="2">
      <lrf orientation="136" range="133" threshold="110" />
      <horizontal>
        <mul>
          <mul>
            <add>
              <segment_id />
              <time />
            </add>
            <cos>
              <add>
                <time />
                <segment_id />
              </add>
            </cos>
          </mul>
          <time />
        </mul>
      </horizontal>
      <vertical>
        <add>
          <adf />
          <div>
            <sin>
              <div>
                <time />
                <pi />
              </div>
            </sin>
            <div>
              <pi />
              <cos>
                <adf />
              </cos>
            </div>
          </div>
        </add>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="5" fitness="120" generation="7" index="77" scene="corridor" terrain="rough" map_seed="5932950925202640251" trial_seeds="4423711171719743747">
    <genome version="2">
      <lrf orientation="136" range="130" threshold="111" />
      <horizontal>
        <mul>
          <mul>
            <add>
              <segment_id />
              <time />
            </add>
            <cos>
              <add>
                <time />
                <segment_id />
              </add>
            </cos>
          </mul>
          <time />
        </mul>
      </horizontal>
      <vertical>
        <add>
          <adf />
          <div>
            <sin>
              <div>
                <time />
                <pi />
              </div>
            </sin>
            <div>
              <pi />
              <cos>
                <adf />
              </cos>
            </div>
          </div>
        </add>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="6" fitness="120" generation="7" index="173" scene="corridor" terrain="rough" map_seed="5932950925202640251" trial_seeds="4423711171719743747">
    <genome version="2">
      <lrf orientation="136" range="12" threshold="121" />
      <horizontal>
        <mul>
          <mul>
            <add>
              <segment_id />
              <time />
            </add>
            <cos>
              <add>
                <time />
                <segment_id />
              </add>
            </cos>
          </mul>
          <time />
        </mul>
      </horizontal>
      <vertical>
        <add>
          <adf />
          <div>
            <sin>
              <div>
                <time />
                <pi />
              </div>
            </sin>
            <div>
              <pi />
              <cos>
                <adf />
              </cos>
            </div>
          </div>
        </add>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="7" fitness="85.73805795934936" generation="2" index="142" scene="corridor" terrain="rough" map_seed="4768021004068459447" trial_seeds="10093719259462852666">
    <genome version="2">
      <lrf orientation="25" range="134" threshold="164" />
      <horizontal>
        <cos>
          <add>
            <add>
              <segment_id />
              <time />
            </add>
            <cos>
              <const value="0.5541270289288003" />
            </cos>
          </add>
        </cos>
      </horizontal>
      <vertical>
        <sin>
          <div>
            <add>
              <adf />
              <const value="0.07707607265612104" />
            </add>
            <cos>
              <add>
                <pi />
                <pi />
              </add>
            </cos>
          </div>
        </sin>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="8" fitness="69.90345008803777" generation="1" index="40" scene="corridor" terrain="smooth" map_seed="1" trial_seeds="7836505220574689975">
    <genome version="2">
      <lrf orientation="15" range="229" threshold="9" />
      <horizontal>
        <mul>
          <mul>
            <mul>
              <mul>
                <pi />
                <segment_id />
              </mul>
              <mul>
                <pi />
                <pi />
              </mul>
            </mul>
            <cos>
              <add>
                <time />
                <segment_id />
              </add>
            </cos>
          </mul>
          <time />
        </mul>
      </horizontal>
      <vertical>
        <add>
          <mul>
            <div>
              <segment_id />
              <lrf />
            </div>
            <const value="1.7587058399976487" />
          </mul>
          <adf />
        </add>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="9" fitness="64.99761992111907" generation="7" index="133" scene="corridor" terrain="rough" map_seed="5932950925202640251" trial_seeds="4423711171719743747">
    <genome version="2">
      <lrf orientation="25" range="121" threshold="121" />
      <horizontal>
        <cos>
          <add>
            <lrf />
            <add>
              <segment_id />
              <time />
            </add>
          </add>
        </cos>
      </horizontal>
      <vertical>
        <sin>
          <div>
            <add>
              <adf />
              <const value="0.07707607265612104" />
            </add>
            <cos>
              <add>
                <pi />
                <pi />
              </add>
            </cos>
          </div>
        </sin>
      </vertical>
    </genome>
  </entry>
</hall_of_fame>
