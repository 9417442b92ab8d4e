<?xml version="1.0" encoding="UTF-8"?>
<genome version="1">
  <lrf orientation="94" range="36" threshold="132" />
  <horizontal>
    <sin>
      <add>
        <time />
        <segment_id />
      </add>
    </sin>
  </horizontal>
  <vertical>
    <cos>
      <sub>
        <adf />
        <time />
      </sub>
    </cos>
  </vertical>
</genome>
