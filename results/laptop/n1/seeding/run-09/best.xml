<?xml version="1.0" encoding="UTF-8"?>
<genome version="1">
  <lrf orientation="251" range="111" threshold="164" />
  <horizontal>
    <mul>
      <mul>
        <cos>
          <time />
        </cos>
        <sub>
          <segment_id />
          <time />
        </sub>
      </mul>
      <sin>
        <sin>
          <segment_id />
        </sin>
      </sin>
    </mul>
  </horizontal>
  <vertical>
    <cos>
      <adf />
    </cos>
  </vertical>
</genome>
