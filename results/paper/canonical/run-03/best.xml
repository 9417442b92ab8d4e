<?xml version="1.0" encoding="UTF-8"?>
<genome version="2">
  <lrf orientation="110" range="5" threshold="6" />
  <horizontal>
    <cos>
      <sub>
        <time />
        <segment_id />
      </sub>
    </cos>
  </horizontal>
  <vertical>
    <sub>
      <adf />
      <lrf />
    </sub>
  </vertical>
</genome>
