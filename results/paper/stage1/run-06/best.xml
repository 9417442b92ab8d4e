<?xml version="1.0" encoding="UTF-8"?>
<genome version="2">
  <lrf orientation="171" range="237" threshold="122" />
  <horizontal>
    <sin>
      <sub>
        <segment_id />
        <time />
      </sub>
    </sin>
  </horizontal>
  <vertical>
    <sin>
      <sub>
        <const value="0.01023457760407176" />
        <adf />
      </sub>
    </sin>
  </vertical>
</genome>
