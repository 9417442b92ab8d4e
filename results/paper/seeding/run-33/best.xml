<?xml version="1.0" encoding="UTF-8"?>
<genome version="2">
  <lrf orientation="111" range="168" threshold="18" />
  <horizontal>
    <sin>
      <add>
        <segment_id />
        <time />
      </add>
    </sin>
  </horizontal>
  <vertical>
    <sin>
      <mul>
        <sub>
          <const value="1.7659376371759838" />
          <lrf />
        </sub>
        <sin>
          <adf />
        </sin>
      </mul>
    </sin>
  </vertical>
</genome>
