<?xml version="1.0" encoding="UTF-8"?>
<genome version="2">
  <lrf orientation="58" range="19" threshold="31" />
  <horizontal>
    <sin>
      <sub>
        <time />
        <segment_id />
      </sub>
    </sin>
  </horizontal>
  <vertical>
    <sin>
      <adf />
    </sin>
  </vertical>
</genome>
