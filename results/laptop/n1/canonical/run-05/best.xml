<?xml version="1.0" encoding="UTF-8"?>
<genome version="1">
  <lrf orientation="13" range="211" threshold="139" />
  <horizontal>
    <cos>
      <sub>
        <time />
        <pi />
      </sub>
    </cos>
  </horizontal>
  <vertical>
    <add>
      <cos>
        <segment_id />
      </cos>
      <add>
        <lrf />
        <adf />
      </add>
    </add>
  </vertical>
</genome>
