<?xml version="1.0" encoding="UTF-8"?>
<genomes version="1">
  <genome version="1" fitness="28.05255743843185">
    <lrf orientation="47" range="142" threshold="0" />
    <horizontal>
      <sin>
        <cos>
          <time />
        </cos>
      </sin>
    </horizontal>
    <vertical>
      <mul>
        <add>
          <adf />
          <sin>
            <sin>
              <sub>
                <const value="1.8695541166407472" />
                <mul>
                  <add>
                    <const value="1.6732847139395939" />
                    <time />
                  </add>
                  <segment_id />
                </mul>
              </sub>
            </sin>
          </sin>
        </add>
        <sub>
          <const value="1.8695541166407472" />
          <mul>
            <add>
              <const value="1.6732847139395939" />
              <time />
            </add>
            <segment_id />
          </mul>
        </sub>
      </mul>
    </vertical>
  </genome>
  <genome version="1" fitness="28.05255743843185">
    <lrf orientation="47" range="142" threshold="0" />
    <horizontal>
      <sin>
        <cos>
          <time />
        </cos>
      </sin>
    </horizontal>
    <vertical>
      <mul>
        <add>
          <adf />
          <sin>
            <sin>
              <sub>
                <const value="1.8695541166407472" />
                <mul>
                  <add>
                    <const value="1.6732847139395939" />
                    <time />
                  </add>
                  <segment_id />
                </mul>
              </sub>
            </sin>
          </sin>
        </add>
        <sub>
          <const value="1.8695541166407472" />
          <mul>
            <add>
              <const value="1.6732847139395939" />
              <time />
            </add>
            <segment_id />
          </mul>
        </sub>
      </mul>
    </vertical>
  </genome>
  <genome version="1" fitness="27.644552506126082">
    <lrf orientation="47" range="142" threshold="0" />
    <horizontal>
      <sin>
        <cos>
          <time />
        </cos>
      </sin>
    </horizontal>
    <vertical>
      <mul>
        <add>
          <adf />
          <sin>
            <div>
              <pi />
              <pi />
            </div>
          </sin>
        </add>
        <sub>
          <sub>
            <const value="0.07228854418950448" />
            <segment_id />
          </sub>
          <mul>
            <add>
              <const value="1.6732847139395939" />
              <time />
            </add>
            <segment_id />
          </mul>
        </sub>
      </mul>
    </vertical>
  </genome>
  <genome version="1" fitness="27.644552506126082">
    <lrf orientation="47" range="142" threshold="0" />
    <horizontal>
      <sin>
        <cos>
          <time />
        </cos>
      </sin>
    </horizontal>
    <vertical>
      <mul>
        <add>
          <adf />
          <sin>
            <div>
              <pi />
              <pi />
            </div>
          </sin>
        </add>
        <sub>
          <sub>
            <const value="0.07228854418950448" />
            <segment_id />
          </sub>
          <mul>
            <add>
              <const value="1.6732847139395939" />
              <time />
            </add>
            <segment_id />
          </mul>
        </sub>
      </mul>
    </vertical>
  </genome>
  <genome version="1" fitness="27.472442048083895">
    <lrf orientation="132" range="87" threshold="76" />
    <horizontal>
      <sin>
        <add>
          <div>
            <sub>
              <sin>
                <const value="1.8291029138820052" />
              </sin>
              <cos>
                <pi />
              </cos>
            </sub>
            <cos>
              <sub>
                <time />
                <time />
              </sub>
            </cos>
          </div>
          <sub>
            <sin>
              <add>
                <sin>
                  <const value="1.8291029138820052" />
                </sin>
                <sub>
                  <sin>
                    <cos>
                      <pi />
                    </cos>
                  </sin>
                  <add>
                    <cos>
                      <time />
                    </cos>
                    <sin>
                      <segment_id />
                    </sin>
                  </add>
                </sub>
              </add>
            </sin>
            <add>
              <cos>
                <time />
              </cos>
              <sin>
                <segment_id />
              </sin>
            </add>
          </sub>
        </add>
      </sin>
    </horizontal>
    <vertical>
      <sin>
        <mul>
          <add>
            <add>
              <div>
                <time />
                <pi />
              </div>
              <mul>
                <segment_id />
                <time />
              </mul>
            </add>
            <sub>
              <add>
                <adf />
                <adf />
              </add>
              <mul>
                <sub>
                  <segment_id />
                  <time />
                </sub>
                <div>
                  <adf />
                  <adf />
                </div>
              </mul>
            </sub>
          </add>
          <cos>
            <sub>
              <add>
                <time />
                <time />
              </add>
              <sub>
                <adf />
                <time />
              </sub>
            </sub>
          </cos>
        </mul>
      </sin>
    </vertical>
  </genome>
  <genome version="1" fitness="17.896202725122137">
    <lrf orientation="47" range="142" threshold="0" />
    <horizontal>
      <sub>
        <sin>
          <const value="1.8291029138820052" />
        </sin>
        <add>
          <cos>
            <time />
          </cos>
          <sin>
            <const value="1.8291029138820052" />
          </sin>
        </add>
      </sub>
    </horizontal>
    <vertical>
      <mul>
        <add>
          <adf />
          <add>
            <adf />
            <sin>
              <div>
                <pi />
                <pi />
              </div>
            </sin>
          </add>
        </add>
        <sub>
          <const value="1.8695541166407472" />
          <mul>
            <add>
              <const value="1.6732847139395939" />
              <time />
            </add>
            <segment_id />
          </mul>
        </sub>
      </mul>
    </vertical>
  </genome>
</genomes>
