<?xml version="1.0" encoding="UTF-8"?>
<genomes version="1">
  <genome version="1" fitness="124.94903181506324">
    <lrf orientation="48" range="26" threshold="54" />
    <horizontal>
      <sin>
        <sin>
          <sub>
            <segment_id />
            <sub>
              <time />
              <const value="1.479394638429302" />
            </sub>
          </sub>
        </sin>
      </sin>
    </horizontal>
    <vertical>
      <div>
        <mul>
          <pi />
          <adf />
        </mul>
        <div>
          <mul>
            <segment_id />
            <time />
          </mul>
          <add>
            <pi />
            <segment_id />
          </add>
        </div>
      </div>
    </vertical>
  </genome>
  <genome version="1" fitness="74.65288749075684">
    <lrf orientation="48" range="26" threshold="54" />
    <horizontal>
      <sin>
        <sin>
          <sub>
            <segment_id />
            <sub>
              <time />
              <const value="1.479394638429302" />
            </sub>
          </sub>
        </sin>
      </sin>
    </horizontal>
    <vertical>
      <div>
        <sub>
          <cos>
            <pi />
          </cos>
          <div>
            <segment_id />
            <pi />
          </div>
        </sub>
        <div>
          <mul>
            <segment_id />
            <time />
          </mul>
          <add>
            <pi />
            <segment_id />
          </add>
        </div>
      </div>
    </vertical>
  </genome>
  <genome version="1" fitness="23.637638705676846">
    <lrf orientation="48" range="26" threshold="54" />
    <horizontal>
      <sin>
        <sin>
          <sub>
            <segment_id />
            <sub>
              <time />
              <const value="1.479394638429302" />
            </sub>
          </sub>
        </sin>
      </sin>
    </horizontal>
    <vertical>
      <div>
        <sub>
          <adf />
          <time />
        </sub>
        <div>
          <mul>
            <segment_id />
            <time />
          </mul>
          <add>
            <pi />
            <segment_id />
          </add>
        </div>
      </div>
    </vertical>
  </genome>
  <genome version="1" fitness="16.43205547429556">
    <lrf orientation="176" range="147" threshold="245" />
    <horizontal>
      <sin>
        <cos>
          <add>
            <time />
            <const value="1.907729529755305" />
          </add>
        </cos>
      </sin>
    </horizontal>
    <vertical>
      <add>
        <const value="1.3273172140969733" />
        <mul>
          <pi />
          <adf />
        </mul>
      </add>
    </vertical>
  </genome>
  <genome version="1" fitness="16.43205547429556">
    <lrf orientation="176" range="147" threshold="245" />
    <horizontal>
      <sin>
        <cos>
          <add>
            <time />
            <const value="1.907729529755305" />
          </add>
        </cos>
      </sin>
    </horizontal>
    <vertical>
      <add>
        <const value="1.3273172140969733" />
        <mul>
          <pi />
          <adf />
        </mul>
      </add>
    </vertical>
  </genome>
  <genome version="1" fitness="15.663490920991261">
    <lrf orientation="48" range="26" threshold="54" />
    <horizontal>
      <sin>
        <sin>
          <sub>
            <segment_id />
            <sub>
              <time />
              <const value="1.479394638429302" />
            </sub>
          </sub>
        </sin>
      </sin>
    </horizontal>
    <vertical>
      <div>
        <sub>
          <cos>
            <segment_id />
          </cos>
          <add>
            <time />
            <adf />
          </add>
        </sub>
        <div>
          <mul>
            <segment_id />
            <time />
          </mul>
          <add>
            <pi />
            <segment_id />
          </add>
        </div>
      </div>
    </vertical>
  </genome>
</genomes>
