<?xml version="1.0" encoding="UTF-8"?>
<genome version="2">
  <lrf orientation="137" range="20" threshold="248" />
  <horizontal>
    <cos>
      <sub>
        <segment_id />
        <time />
      </sub>
    </cos>
  </horizontal>
  <vertical>
    <add>
      <add>
        <lrf />
        <time />
      </add>
      <sub>
        <adf />
        <time />
      </sub>
    </add>
  </vertical>
</genome>
