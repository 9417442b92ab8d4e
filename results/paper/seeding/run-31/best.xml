<?xml version="1.0" encoding="UTF-8"?>
<genome version="2">
  <lrf orientation="11" range="28" threshold="121" />
  <horizontal>
    <sin>
      <sub>
        <segment_id />
        <time />
      </sub>
    </sin>
  </horizontal>
  <vertical>
    <sin>
      <add>
        <lrf />
        <adf />
      </add>
    </sin>
  </vertical>
</genome>
