<?xml version="1.0" encoding="UTF-8"?>
<genome version="2">
  <lrf orientation="247" range="49" threshold="218" />
  <horizontal>
    <cos>
      <sub>
        <sub>
          <add>
            <segment_id />
            <const value="1.3494788778532478" />
          </add>
          <add>
            <time />
            <const value="0.14722239729410602" />
          </add>
        </sub>
        <sub>
          <add>
            <const value="0.8824258038188026" />
            <const value="1.2875397266270878" />
          </add>
          <sin>
            <const value="1.6736099521759045" />
          </sin>
        </sub>
      </sub>
    </cos>
  </horizontal>
  <vertical>
    <adf />
  </vertical>
</genome>
