<?xml version="1.0" encoding="UTF-8"?>
<genome version="1">
  <lrf orientation="229" range="145" threshold="158" />
  <horizontal>
    <add>
      <sin>
        <const value="0.4356131850162124" />
      </sin>
      <cos>
        <time />
      </cos>
    </add>
  </horizontal>
  <vertical>
    <sin>
      <sub>
        <pi />
        <adf />
      </sub>
    </sin>
  </vertical>
</genome>
