<?xml version="1.0" encoding="UTF-8"?>
<genome version="2">
  <lrf orientation="231" range="70" threshold="240" />
  <horizontal>
    <add>
      <lrf />
      <sin>
        <add>
          <time />
          <segment_id />
        </add>
      </sin>
    </add>
  </horizontal>
  <vertical>
    <adf />
  </vertical>
</genome>
