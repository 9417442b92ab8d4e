<?xml version="1.0" encoding="UTF-8"?>
<genome version="2">
  <lrf orientation="156" range="0" threshold="120" />
  <horizontal>
    <add>
      <mul>
        <cos>
          <sub>
            <segment_id />
            <time />
          </sub>
        </cos>
        <sin>
          <lrf />
        </sin>
      </mul>
      <cos>
        <sub>
          <segment_id />
          <time />
        </sub>
      </cos>
    </add>
  </horizontal>
  <vertical>
    <adf />
  </vertical>
</genome>
