<?xml version="1.0" encoding="UTF-8"?>
<genome version="1">
  <lrf orientation="87" range="169" threshold="250" />
  <horizontal>
    <add>
      <add>
        <sub>
          <segment_id />
          <segment_id />
        </sub>
        <cos>
          <sub>
            <segment_id />
            <time />
          </sub>
        </cos>
      </add>
      <cos>
        <sub>
          <segment_id />
          <time />
        </sub>
      </cos>
    </add>
  </horizontal>
  <vertical>
    <mul>
      <const value="0.2316385986266951" />
      <mul>
        <const value="0.2316385986266951" />
        <const value="1.421954311904409" />
      </mul>
    </mul>
  </vertical>
</genome>
