<?xml version="1.0" encoding="UTF-8"?>
<genome version="1">
  <lrf orientation="206" range="45" threshold="129" />
  <horizontal>
    <cos>
      <add>
        <sin>
          <add>
            <sub>
              <pi />
              <const value="0.8707466518510314" />
            </sub>
            <mul>
              <const value="0.059983691873686906" />
              <segment_id />
            </mul>
          </add>
        </sin>
        <sin>
          <add>
            <sub>
              <lrf />
              <segment_id />
            </sub>
            <div>
              <segment_id />
              <lrf />
            </div>
          </add>
        </sin>
      </add>
    </cos>
  </horizontal>
  <vertical>
    <add>
      <cos>
        <sub>
          <mul>
            <sub>
              <adf />
              <const value="0.034606662192772086" />
            </sub>
            <mul>
              <segment_id />
              <const value="1.818732617986083" />
            </mul>
          </mul>
          <sin>
            <div>
              <lrf />
              <lrf />
            </div>
          </sin>
        </sub>
      </cos>
      <add>
        <mul>
          <add>
            <sub>
              <adf />
              <time />
            </sub>
            <sub>
              <time />
              <const value="1.0563378785162472" />
            </sub>
          </add>
          <sin>
            <time />
          </sin>
        </mul>
        <sub>
          <sin>
            <sub>
              <lrf />
              <segment_id />
            </sub>
          </sin>
          <mul>
            <sin>
              <segment_id />
            </sin>
            <div>
              <const value="0.060287717065783175" />
              <segment_id />
            </div>
          </mul>
        </sub>
      </add>
    </add>
  </vertical>
</genome>
