<?xml version="1.0" encoding="UTF-8"?>
<genomes version="1">
  <genome version="1" fitness="75.16213027165804">
    <lrf orientation="176" range="147" threshold="245" />
    <horizontal>
      <sub>
        <cos>
          <pi />
        </cos>
        <sin>
          <sub>
            <time />
            <segment_id />
          </sub>
        </sin>
      </sub>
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
  <genome version="1" fitness="24.100780798216814">
    <lrf orientation="195" range="187" threshold="241" />
    <horizontal>
      <mul>
        <cos>
          <add>
            <time />
            <const value="1.907729529755305" />
          </add>
        </cos>
        <cos>
          <sub>
            <sin>
              <sin>
                <segment_id />
              </sin>
            </sin>
            <sin>
              <add>
                <time />
                <const value="1.907729529755305" />
              </add>
            </sin>
          </sub>
        </cos>
      </mul>
    </horizontal>
    <vertical>
      <sin>
        <add>
          <add>
            <sub>
              <adf />
              <div>
                <segment_id />
                <pi />
              </div>
            </sub>
            <sin>
              <adf />
            </sin>
          </add>
          <add>
            <div>
              <adf />
              <pi />
            </div>
            <add>
              <time />
              <pi />
            </add>
          </add>
        </add>
      </sin>
    </vertical>
  </genome>
  <genome version="1" fitness="23.453303444356404">
    <lrf orientation="195" range="187" threshold="241" />
    <horizontal>
      <mul>
        <sub>
          <cos>
            <pi />
          </cos>
          <sin>
            <sub>
              <time />
              <segment_id />
            </sub>
          </sin>
        </sub>
        <cos>
          <cos>
            <add>
              <time />
              <const value="1.907729529755305" />
            </add>
          </cos>
        </cos>
      </mul>
    </horizontal>
    <vertical>
      <sin>
        <sin>
          <adf />
        </sin>
      </sin>
    </vertical>
  </genome>
  <genome version="1" fitness="23.453303444356404">
    <lrf orientation="195" range="187" threshold="241" />
    <horizontal>
      <mul>
        <sub>
          <cos>
            <pi />
          </cos>
          <sin>
            <sub>
              <time />
              <segment_id />
            </sub>
          </sin>
        </sub>
        <cos>
          <cos>
            <add>
              <time />
              <const value="1.907729529755305" />
            </add>
          </cos>
        </cos>
      </mul>
    </horizontal>
    <vertical>
      <sin>
        <sin>
          <adf />
        </sin>
      </sin>
    </vertical>
  </genome>
  <genome version="1" fitness="23.453303444356404">
    <lrf orientation="195" range="187" threshold="241" />
    <horizontal>
      <mul>
        <sub>
          <cos>
            <pi />
          </cos>
          <sin>
            <sub>
              <time />
              <segment_id />
            </sub>
          </sin>
        </sub>
        <cos>
          <cos>
            <add>
              <time />
              <const value="1.907729529755305" />
            </add>
          </cos>
        </cos>
      </mul>
    </horizontal>
    <vertical>
      <sin>
        <sin>
          <adf />
        </sin>
      </sin>
    </vertical>
  </genome>
  <genome version="1" fitness="23.453303444356404">
    <lrf orientation="195" range="187" threshold="241" />
    <horizontal>
      <mul>
        <sub>
          <cos>
            <pi />
          </cos>
          <sin>
            <sub>
              <time />
              <segment_id />
            </sub>
          </sin>
        </sub>
        <cos>
          <cos>
            <add>
              <time />
              <const value="1.907729529755305" />
            </add>
          </cos>
        </cos>
      </mul>
    </horizontal>
    <vertical>
      <sin>
        <sin>
          <adf />
        </sin>
      </sin>
    </vertical>
  </genome>
</genomes>
