<?xml version="1.0" encoding="UTF-8"?>
<genome version="2">
  <lrf orientation="250" range="1" threshold="236" />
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
      <mul>
        <adf />
        <sin>
          <const value="1.4931826978003657" />
        </sin>
      </mul>
    </sin>
  </vertical>
</genome>
