<?xml version="1.0" encoding="UTF-8"?>
<genome version="1">
  <lrf orientation="87" range="169" threshold="250" />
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
      <mul>
        <const value="1.5082631460131692" />
        <adf />
      </mul>
    </sin>
  </vertical>
</genome>
