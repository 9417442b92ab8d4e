<?xml version="1.0" encoding="UTF-8"?>
<genome version="2">
  <lrf orientation="168" range="56" threshold="56" />
  <horizontal>
    <sin>
      <sin>
        <add>
          <time />
          <segment_id />
        </add>
      </sin>
    </sin>
  </horizontal>
  <vertical>
    <sin>
      <add>
        <add>
          <time />
          <segment_id />
        </add>
        <cos>
          <const value="1.5875364232722602" />
        </cos>
      </add>
    </sin>
  </vertical>
</genome>
