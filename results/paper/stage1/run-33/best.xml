<?xml version="1.0" encoding="UTF-8"?>
<genome version="2">
  <lrf orientation="183" range="171" threshold="81" />
  <horizontal>
    <sin>
      <cos>
        <add>
          <segment_id />
          <time />
        </add>
      </cos>
    </sin>
  </horizontal>
  <vertical>
    <adf />
  </vertical>
</genome>
