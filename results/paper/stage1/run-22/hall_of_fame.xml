<?xml version="1.0" encoding="UTF-8"?>
<hall_of_fame version="1" size="10" aggregate="mean">
  <entry stage="1" rank="0" fitness="98.48768856517842" generation="6" index="0" scene="plain" terrain="smooth" map_seed="1" trial_seeds="190098081604632567">
    <genome version="2">
      <lrf orientation="246" range="228" threshold="28" />
      <horizontal>
        <sub>
          <sin>
            <cos>
              <sub>
                <cos>
                  <time />
                </cos>
                <cos>
                  <mul>
                    <time />
                    <time />
                  </mul>
                </cos>
              </sub>
            </cos>
          </sin>
          <cos>
            <sub>
              <segment_id />
              <time />
            </sub>
          </cos>
        </sub>
      </horizontal>
      <vertical>
        <sub>
          <sin>
            <cos>
              <add>
                <adf />
                <const value="0.8137977757531012" />
              </add>
            </cos>
          </sin>
          <mul>
            <add>
              <pi />
              <segment_id />
            </add>
            <div>
              <const value="0.39767848385674376" />
              <segment_id />
            </div>
          </mul>
        </sub>
      </vertical>
    </genome>
  </entry>
  <entry stage="1" rank="1" fitness="68.30340315434813" generation="27" index="0" scene="plain" terrain="smooth" map_seed="1" trial_seeds="13244533358762136152">
    <genome version="2">
      <lrf orientation="252" range="20" threshold="61" />
      <horizontal>
        <div>
          <sin>
            <add>
              <sin>
                <pi />
              </sin>
              <const value="1.0099972799514187" />
            </add>
          </sin>
          <segment_id />
        </div>
      </horizontal>
      <vertical>
        <sub>
          <div>
            <cos>
              <adf />
            </cos>
            <pi />
          </div>
          <cos>
            <sin>
              <time />
            </sin>
          </cos>
        </sub>
      </vertical>
    </genome>
  </entry>
  <entry stage="1" rank="2" fitness="63.2287692797064" generation="22" index="83" scene="plain" terrain="smooth" map_seed="1" trial_seeds="11395731035557915354">
    <genome version="2">
      <lrf orientation="252" range="20" threshold="61" />
      <horizontal>
        <sub>
          <sin>
            <sin>
              <sin>
                <div>
                  <add>
                    <mul>
                      <add>
                        <time />
                        <const value="1.0099972799514187" />
                      </add>
                      <time />
                    </mul>
                    <segment_id />
                  </add>
                  <time />
                </div>
              </sin>
            </sin>
          </sin>
          <cos>
            <sub>
              <segment_id />
              <time />
            </sub>
          </cos>
        </sub>
      </horizontal>
      <vertical>
        <div>
          <adf />
          <segment_id />
        </div>
      </vertical>
    </genome>
  </entry>
  <entry stage="1" rank="3" fitness="62.801180897295545" generation="37" index="114" scene="plain" terrain="smooth" map_seed="1" trial_seeds="2376596107738176139">
    <genome version="2">
      <lrf orientation="252" range="20" threshold="61" />
      <horizontal>
        <div>
          <sin>
            <sin>
              <const value="1.8083287944716173" />
            </sin>
          </sin>
          <segment_id />
        </div>
      </horizontal>
      <vertical>
        <sub>
          <div>
            <cos>
              <adf />
            </cos>
            <pi />
          </div>
          <cos>
            <sin>
              <time />
            </sin>
          </cos>
        </sub>
      </vertical>
    </genome>
  </entry>
  <entry stage="1" rank="4" fitness="62.48012047827558" generation="12" index="0" scene="plain" terrain="smooth" map_seed="1" trial_seeds="17914557023703932543">
    <genome version="2">
      <lrf orientation="252" range="20" threshold="61" />
      <horizontal>
        <div>
          <sin>
            <mul>
              <add>
                <sin>
                  <pi />
                </sin>
                <const value="1.0099972799514187" />
              </add>
              <sin>
                <const value="1.8083287944716173" />
              </sin>
            </mul>
          </sin>
          <segment_id />
        </div>
      </horizontal>
      <vertical>
        <sub>
          <div>
            <sin>
              <mul>
                <cos>
                  <adf />
                </cos>
                <const value="1.5062041565895052" />
              </mul>
            </sin>
            <pi />
          </div>
          <cos>
            <sin>
              <time />
            </sin>
          </cos>
        </sub>
      </vertical>
    </genome>
  </entry>
  <entry stage="1" rank="5" fitness="60.508241937185275" generation="33" index="2" scene="plain" terrain="smooth" map_seed="1" trial_seeds="5251296441312027552">
    <genome version="2">
      <lrf orientation="252" range="20" threshold="61" />
      <horizontal>
        <div>
          <sin>
            <add>
              <mul>
                <cos>
                  <sub>
                    <segment_id />
                    <time />
                  </sub>
                </cos>
                <sin>
                  <pi />
                </sin>
              </mul>
              <const value="1.0099972799514187" />
            </add>
          </sin>
          <segment_id />
        </div>
      </horizontal>
      <vertical>
        <sub>
          <div>
            <sin>
              <mul>
                <cos>
                  <adf />
                </cos>
                <const value="1.5062041565895052" />
              </mul>
            </sin>
            <pi />
          </div>
          <cos>
            <sin>
              <time />
            </sin>
          </cos>
        </sub>
      </vertical>
    </genome>
  </entry>
  <entry stage="1" rank="6" fitness="60.28121058608121" generation="13" index="36" scene="plain" terrain="smooth" map_seed="1" trial_seeds="5924633398840636583">
    <genome version="2">
      <lrf orientation="252" range="20" threshold="61" />
      <horizontal>
        <div>
          <sin>
            <mul>
              <const value="1.0099972799514187" />
              <sin>
                <const value="1.8083287944716173" />
              </sin>
            </mul>
          </sin>
          <segment_id />
        </div>
      </horizontal>
      <vertical>
        <sub>
          <div>
            <sin>
              <mul>
                <cos>
                  <adf />
                </cos>
                <const value="1.5062041565895052" />
              </mul>
            </sin>
            <pi />
          </div>
          <cos>
            <sin>
              <time />
            </sin>
          </cos>
        </sub>
      </vertical>
    </genome>
  </entry>
  <entry stage="1" rank="7" fitness="59.84092156256014" generation="2" index="173" scene="plain" terrain="smooth" map_seed="1" trial_seeds="469089886493101990">
    <genome version="2">
      <lrf orientation="246" range="228" threshold="28" />
      <horizontal>
        <sub>
          <sin>
            <sub>
              <segment_id />
              <time />
            </sub>
          </sin>
          <cos>
            <sub>
              <segment_id />
              <time />
            </sub>
          </cos>
        </sub>
      </horizontal>
      <vertical>
        <sub>
          <sin>
            <div>
              <time />
              <time />
            </div>
          </sin>
          <mul>
            <add>
              <pi />
              <segment_id />
            </add>
            <div>
              <const value="0.39767848385674376" />
              <segment_id />
            </div>
          </mul>
        </sub>
      </vertical>
    </genome>
  </entry>
  <entry stage="1" rank="8" fitness="59.541142823809906" generation="23" index="1" scene="plain" terrain="smooth" map_seed="1" trial_seeds="3691442232860650499">
    <genome version="2">
      <lrf orientation="252" range="20" threshold="61" />
      <horizontal>
        <div>
          <sin>
            <add>
              <sin>
                <pi />
              </sin>
              <const value="1.0099972799514187" />
            </add>
          </sin>
          <segment_id />
        </div>
      </horizontal>
      <vertical>
        <sub>
          <div>
            <sin>
              <mul>
                <cos>
                  <adf />
                </cos>
                <const value="1.5062041565895052" />
              </mul>
            </sin>
            <pi />
          </div>
          <cos>
            <sin>
              <time />
            </sin>
          </cos>
        </sub>
      </vertical>
    </genome>
  </entry>
  <entry stage="1" rank="9" fitness="59.504347059530545" generation="29" index="0" scene="plain" terrain="smooth" map_seed="1" trial_seeds="10359236503641090772">
    <genome version="2">
      <lrf orientation="252" range="20" threshold="61" />
      <horizontal>
        <div>
          <sin>
            <add>
              <sin>
                <pi />
              </sin>
              <const value="1.0099972799514187" />
            </add>
          </sin>
          <segment_id />
        </div>
      </horizontal>
      <vertical>
        <sub>
          <div>
            <sin>
              <mul>
                <cos>
                  <adf />
                </cos>
                <const value="1.5062041565895052" />
              </mul>
            </sin>
            <pi />
          </div>
          <cos>
            <sin>
              <add>
                <pi />
                <time />
              </add>
            </sin>
          </cos>
        </sub>
      </vertical>
    </genome>
  </entry>
</hall_of_fame>
