<?xml version="1.0" encoding="UTF-8"?>
<genomes version="1">
  <genome version="1" fitness="21.498334723849013">
    <lrf orientation="132" range="87" threshold="76" />
    <horizontal>
      <sin>
        <add>
          <div>
            <sub>
              <sin>
                <const value="1.8291029138820052" />
              </sin>
              <mul>
                <segment_id />
                <const value="0.8226277056800271" />
              </mul>
            </sub>
            <mul>
              <pi />
              <mul>
                <const value="1.5287307416346214" />
                <segment_id />
              </mul>
            </mul>
          </div>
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
    </horizontal>
    <vertical>
      <div>
        <cos>
          <sub>
            <add>
              <time />
              <sub>
                <pi />
                <const value="0.4686496299961198" />
              </sub>
            </add>
            <sub>
              <adf />
              <time />
            </sub>
          </sub>
        </cos>
        <cos>
          <segment_id />
        </cos>
      </div>
    </vertical>
  </genome>
  <genome version="1" fitness="21.498334723849013">
    <lrf orientation="132" range="87" threshold="76" />
    <horizontal>
      <sin>
        <add>
          <div>
            <sub>
              <sin>
                <const value="1.8291029138820052" />
              </sin>
              <mul>
                <segment_id />
                <const value="0.8226277056800271" />
              </mul>
            </sub>
            <mul>
              <pi />
              <mul>
                <const value="1.5287307416346214" />
                <segment_id />
              </mul>
            </mul>
          </div>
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
    </horizontal>
    <vertical>
      <div>
        <cos>
          <sub>
            <add>
              <time />
              <sub>
                <pi />
                <const value="0.4686496299961198" />
              </sub>
            </add>
            <sub>
              <adf />
              <time />
            </sub>
          </sub>
        </cos>
        <cos>
          <segment_id />
        </cos>
      </div>
    </vertical>
  </genome>
  <genome version="1" fitness="16.941514417188255">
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
            <cos>
              <adf />
            </cos>
            <const value="0.4686496299961198" />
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
  <genome version="1" fitness="15.02885846160236">
    <lrf orientation="47" range="75" threshold="212" />
    <horizontal>
      <sub>
        <mul>
          <pi />
          <add>
            <add>
              <pi />
              <sub>
                <time />
                <const value="1.8207504277687754" />
              </sub>
            </add>
            <div>
              <segment_id />
              <mul>
                <const value="1.5287307416346214" />
                <segment_id />
              </mul>
            </div>
          </add>
        </mul>
        <time />
      </sub>
    </horizontal>
    <vertical>
      <cos>
        <adf />
      </cos>
    </vertical>
  </genome>
  <genome version="1" fitness="11.407861356391335">
    <lrf orientation="132" range="87" threshold="76" />
    <horizontal>
      <sin>
        <add>
          <div>
            <sub>
              <sin>
                <const value="1.8291029138820052" />
              </sin>
              <mul>
                <segment_id />
                <const value="0.8226277056800271" />
              </mul>
            </sub>
            <mul>
              <pi />
              <mul>
                <const value="1.5287307416346214" />
                <segment_id />
              </mul>
            </mul>
          </div>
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
    </horizontal>
    <vertical>
      <div>
        <cos>
          <sub>
            <cos>
              <adf />
            </cos>
            <sub>
              <adf />
              <time />
            </sub>
          </sub>
        </cos>
        <cos>
          <segment_id />
        </cos>
      </div>
    </vertical>
  </genome>
  <genome version="1" fitness="9.65073557692577">
    <lrf orientation="47" range="75" threshold="212" />
    <horizontal>
      <sub>
        <mul>
          <pi />
          <add>
            <add>
              <pi />
              <sub>
                <time />
                <const value="1.8207504277687754" />
              </sub>
            </add>
            <div>
              <segment_id />
              <mul>
                <const value="1.5287307416346214" />
                <segment_id />
              </mul>
            </div>
          </add>
        </mul>
        <time />
      </sub>
    </horizontal>
    <vertical>
      <sub>
        <add>
          <time />
          <sub>
            <pi />
            <const value="0.4686496299961198" />
          </sub>
        </add>
        <sub>
          <adf />
          <time />
        </sub>
      </sub>
    </vertical>
  </genome>
</genomes>
