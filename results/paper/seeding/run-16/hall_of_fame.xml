<?xml version="1.0" encoding="UTF-8"?>
<hall_of_fame version="1" size="10" aggregate="mean">
  <entry stage="2" rank="0" fitness="120" generation="2" index="72" scene="corridor" terrain="smooth" map_seed="1" trial_seeds="10441577285291414577">
    <genome version="2">
      <lrf orientation="24" range="216" threshold="135" />
      <horizontal>
        <div>
          <div>
            <const value="1.5358506041071123" />
            <cos>
              <sub>
                <time />
                <segment_id />
              </sub>
            </cos>
          </div>
          <const value="1.5165439300947425" />
        </div>
      </horizontal>
      <vertical>
        <div>
          <add>
            <add>
              <add>
                <const value="0.8075402538878913" />
                <lrf />
              </add>
              <pi />
            </add>
            <sin>
              <pi />
            </sin>
          </add>
          <cos>
            <sub>
              <time />
              <segment_id />
            </sub>
          </cos>
        </div>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="1" fitness="120" generation="2" index="106" scene="corridor" terrain="smooth" map_seed="1" trial_seeds="10441577285291414577">
    <genome version="2">
      <lrf orientation="24" range="91" threshold="182" />
      <horizontal>
        <div>
          <div>
            <const value="1.5358506041071123" />
            <cos>
              <sub>
                <time />
                <segment_id />
              </sub>
            </cos>
          </div>
          <const value="1.5165439300947425" />
        </div>
      </horizontal>
      <vertical>
        <div>
          <add>
            <add>
              <cos>
                <adf />
              </cos>
              <pi />
            </add>
            <sin>
              <pi />
            </sin>
          </add>
          <cos>
            <sub>
              <time />
              <segment_id />
            </sub>
          </cos>
        </div>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="2" fitness="61.63908420159779" generation="2" index="67" scene="corridor" terrain="smooth" map_seed="1" trial_seeds="10441577285291414577">
    <genome version="2">
      <lrf orientation="251" range="122" threshold="165" />
      <horizontal>
        <sin>
          <sub>
            <segment_id />
            <time />
          </sub>
        </sin>
      </horizontal>
      <vertical>
        <div>
          <adf />
          <pi />
        </div>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="3" fitness="55.14880840752937" generation="1" index="127" scene="corridor" terrain="smooth" map_seed="1" trial_seeds="16126398364110361133">
    <genome version="2">
      <lrf orientation="24" range="216" threshold="135" />
      <horizontal>
        <sin>
          <sub>
            <cos>
              <div>
                <segment_id />
                <pi />
              </div>
            </cos>
            <add>
              <add>
                <sin>
                  <div>
                    <segment_id />
                    <pi />
                  </div>
                </sin>
                <add>
                  <sub>
                    <pi />
                    <time />
                  </sub>
                  <cos>
                    <sub>
                      <div>
                        <const value="0.27871069186882047" />
                        <segment_id />
                      </div>
                      <sin>
                        <segment_id />
                      </sin>
                    </sub>
                  </cos>
                </add>
              </add>
              <sub>
                <mul>
                  <time />
                  <const value="0.38736151246649175" />
                </mul>
                <sub>
                  <time />
                  <segment_id />
                </sub>
              </sub>
            </add>
          </sub>
        </sin>
      </horizontal>
      <vertical>
        <div>
          <add>
            <const value="1.2305819813213068" />
            <adf />
          </add>
          <add>
            <mul>
              <sub>
                <time />
                <cos>
                  <mul>
                    <sub>
                      <sub>
                        <cos>
                          <sub>
                            <time />
                            <segment_id />
                          </sub>
                        </cos>
                        <const value="1.523880594955518" />
                      </sub>
                      <pi />
                    </sub>
                    <const value="1.529697578540868" />
                  </mul>
                </cos>
              </sub>
              <const value="1.529697578540868" />
            </mul>
            <sin>
              <segment_id />
            </sin>
          </add>
        </div>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="4" fitness="49.86468385138624" generation="0" index="2" scene="corridor" terrain="smooth" map_seed="1" trial_seeds="6344917551479542198">
    <genome version="2">
      <lrf orientation="24" range="216" threshold="135" />
      <horizontal>
        <div>
          <div>
            <const value="1.5358506041071123" />
            <cos>
              <sub>
                <time />
                <segment_id />
              </sub>
            </cos>
          </div>
          <const value="1.5165439300947425" />
        </div>
      </horizontal>
      <vertical>
        <div>
          <add>
            <add>
              <sub>
                <const value="0.3204355007671409" />
                <pi />
              </sub>
              <pi />
            </add>
            <sub>
              <time />
              <segment_id />
            </sub>
          </add>
          <cos>
            <sub>
              <time />
              <segment_id />
            </sub>
          </cos>
        </div>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="5" fitness="49.664600523903864" generation="1" index="47" scene="corridor" terrain="smooth" map_seed="1" trial_seeds="16126398364110361133">
    <genome version="2">
      <lrf orientation="24" range="216" threshold="151" />
      <horizontal>
        <sin>
          <sub>
            <cos>
              <cos>
                <pi />
              </cos>
            </cos>
            <add>
              <add>
                <cos>
                  <time />
                </cos>
                <add>
                  <sub>
                    <pi />
                    <time />
                  </sub>
                  <cos>
                    <sub>
                      <div>
                        <const value="0.27871069186882047" />
                        <segment_id />
                      </div>
                      <sin>
                        <segment_id />
                      </sin>
                    </sub>
                  </cos>
                </add>
              </add>
              <sub>
                <mul>
                  <time />
                  <const value="0.38736151246649175" />
                </mul>
                <sub>
                  <time />
                  <segment_id />
                </sub>
              </sub>
            </add>
          </sub>
        </sin>
      </horizontal>
      <vertical>
        <div>
          <mul>
            <time />
            <adf />
          </mul>
          <add>
            <mul>
              <sub>
                <time />
                <cos>
                  <sub>
                    <sub>
                      <pi />
                      <sub>
                        <adf />
                        <const value="1.5186092642092057" />
                      </sub>
                    </sub>
                    <adf />
                  </sub>
                </cos>
              </sub>
              <const value="1.529697578540868" />
            </mul>
            <div>
              <adf />
              <mul>
                <segment_id />
                <time />
              </mul>
            </div>
          </add>
        </div>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="6" fitness="49.46602327521354" generation="1" index="1" scene="corridor" terrain="smooth" map_seed="1" trial_seeds="16126398364110361133">
    <genome version="2">
      <lrf orientation="24" range="216" threshold="135" />
      <horizontal>
        <div>
          <div>
            <const value="1.5358506041071123" />
            <cos>
              <sub>
                <time />
                <segment_id />
              </sub>
            </cos>
          </div>
          <const value="1.5165439300947425" />
        </div>
      </horizontal>
      <vertical>
        <div>
          <add>
            <add>
              <sub>
                <const value="0.3204355007671409" />
                <pi />
              </sub>
              <pi />
            </add>
            <sin>
              <pi />
            </sin>
          </add>
          <cos>
            <sub>
              <time />
              <segment_id />
            </sub>
          </cos>
        </div>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="7" fitness="49.46602327521354" generation="1" index="108" scene="corridor" terrain="smooth" map_seed="1" trial_seeds="16126398364110361133">
    <genome version="2">
      <lrf orientation="24" range="91" threshold="182" />
      <horizontal>
        <div>
          <div>
            <const value="1.5358506041071123" />
            <cos>
              <sub>
                <time />
                <segment_id />
              </sub>
            </cos>
          </div>
          <const value="1.5165439300947425" />
        </div>
      </horizontal>
      <vertical>
        <div>
          <add>
            <add>
              <sub>
                <const value="0.3204355007671409" />
                <pi />
              </sub>
              <pi />
            </add>
            <sin>
              <pi />
            </sin>
          </add>
          <cos>
            <sub>
              <time />
              <segment_id />
            </sub>
          </cos>
        </div>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="8" fitness="38.98765911066356" generation="2" index="38" scene="corridor" terrain="smooth" map_seed="1" trial_seeds="10441577285291414577">
    <genome version="2">
      <lrf orientation="187" range="62" threshold="129" />
      <horizontal>
        <sub>
          <cos>
            <segment_id />
          </cos>
          <cos>
            <time />
          </cos>
        </sub>
      </horizontal>
      <vertical>
        <sin>
          <sub>
            <div>
              <lrf />
              <segment_id />
            </div>
            <div>
              <const value="1.719665616981863" />
              <adf />
            </div>
          </sub>
        </sin>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="9" fitness="37.83904740497319" generation="2" index="91" scene="corridor" terrain="smooth" map_seed="1" trial_seeds="10441577285291414577">
    <genome version="2">
      <lrf orientation="24" range="91" threshold="182" />
      <horizontal>
        <div>
          <div>
            <const value="1.5358506041071123" />
            <cos>
              <sub>
                <time />
                <segment_id />
              </sub>
            </cos>
          </div>
          <const value="1.5165439300947425" />
        </div>
      </horizontal>
      <vertical>
        <div>
          <add>
            <add>
              <sub>
                <const value="0.3204355007671409" />
                <pi />
              </sub>
              <pi />
            </add>
            <sin>
              <pi />
            </sin>
          </add>
          <cos>
            <cos>
              <time />
            </cos>
          </cos>
        </div>
      </vertical>
    </genome>
  </entry>
</hall_of_fame>
