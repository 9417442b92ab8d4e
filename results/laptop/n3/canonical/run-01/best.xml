<?xml version="1.0" encoding="UTF-8"?>
<genome version="1">
  <lrf orientation="229" range="100" threshold="245" />
  <horizontal>
    <add>
      <sin>
        <add>
          <segment_id />
          <lrf />
        </add>
      </sin>
      <cos>
        <time />
      </cos>
    </add>
  </horizontal>
  <vertical>
    <sin>
      <sub>
        <pi />
        <adf />
      </sub>
    </sin>
  </vertical>
</genome>
