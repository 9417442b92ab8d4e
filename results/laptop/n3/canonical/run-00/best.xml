<?xml version="1.0" encoding="UTF-8"?>
<genome version="1">
  <lrf orientation="164" range="183" threshold="81" />
  <horizontal>
    <cos>
      <sub>
        <segment_id />
        <time />
      </sub>
    </cos>
  </horizontal>
  <vertical>
    <sin>
      <add>
        <adf />
        <lrf />
      </add>
    </sin>
  </vertical>
</genome>
