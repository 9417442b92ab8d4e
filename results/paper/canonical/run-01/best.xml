<?xml version="1.0" encoding="UTF-8"?>
<genome version="2">
  <lrf orientation="150" range="145" threshold="82" />
  <horizontal>
    <sin>
      <cos>
        <sub>
          <segment_id />
          <time />
        </sub>
      </cos>
    </sin>
  </horizontal>
  <vertical>
    <adf />
  </vertical>
</genome>
