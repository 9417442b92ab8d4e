<?xml version="1.0" encoding="UTF-8"?>
<genome version="2">
  <lrf orientation="155" range="82" threshold="46" />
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
      <sin>
        <adf />
      </sin>
    </sin>
  </vertical>
</genome>
