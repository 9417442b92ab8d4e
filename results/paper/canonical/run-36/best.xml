<?xml version="1.0" encoding="UTF-8"?>
<genome version="2">
  <lrf orientation="64" range="80" threshold="83" />
  <horizontal>
    <cos>
      <sub>
        <segment_id />
        <time />
      </sub>
    </cos>
  </horizontal>
  <vertical>
    <sin>
      <sub>
        <sin>
          <pi />
        </sin>
        <sin>
          <adf />
        </sin>
      </sub>
    </sin>
  </vertical>
</genome>
