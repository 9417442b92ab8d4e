<?xml version="1.0" encoding="UTF-8"?>
<genome version="2">
  <lrf orientation="233" range="236" threshold="93" />
  <horizontal>
    <mul>
      <const value="1.3683757952389903" />
      <lrf />
    </mul>
  </horizontal>
  <vertical>
    <sin>
      <sub>
        <adf />
        <cos>
          <sub>
            <time />
            <segment_id />
          </sub>
        </cos>
      </sub>
    </sin>
  </vertical>
</genome>
