<?xml version="1.0" encoding="UTF-8"?>
<genome version="2">
  <lrf orientation="205" range="223" threshold="68" />
  <horizontal>
    <sin>
      <sin>
        <sub>
          <segment_id />
          <time />
        </sub>
      </sin>
    </sin>
  </horizontal>
  <vertical>
    <adf />
  </vertical>
</genome>
