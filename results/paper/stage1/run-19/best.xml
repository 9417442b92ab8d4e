<?xml version="1.0" encoding="UTF-8"?>
<genome version="2">
  <lrf orientation="124" range="168" threshold="103" />
  <horizontal>
    <sin>
      <add>
        <mul>
          <time />
          <pi />
        </mul>
        <sub>
          <const value="0.2492721112752907" />
          <pi />
        </sub>
      </add>
    </sin>
  </horizontal>
  <vertical>
    <div>
      <sin>
        <adf />
      </sin>
      <segment_id />
    </div>
  </vertical>
</genome>
