<?xml version="1.0" encoding="UTF-8"?>
<genome version="2">
  <lrf orientation="252" range="224" threshold="240" />
  <horizontal>
    <cos>
      <sub>
        <time />
        <segment_id />
      </sub>
    </cos>
  </horizontal>
  <vertical>
    <sin>
      <adf />
    </sin>
  </vertical>
</genome>
