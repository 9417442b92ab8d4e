<?xml version="1.0" encoding="UTF-8"?>
<genome version="2">
  <lrf orientation="128" range="215" threshold="56" />
  <horizontal>
    <cos>
      <add>
        <segment_id />
        <time />
      </add>
    </cos>
  </horizontal>
  <vertical>
    <sub>
      <sub>
        <sub>
          <lrf />
          <adf />
        </sub>
        <sin>
          <pi />
        </sin>
      </sub>
      <sin>
        <lrf />
      </sin>
    </sub>
  </vertical>
</genome>
