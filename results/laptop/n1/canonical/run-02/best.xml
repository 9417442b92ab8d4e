<?xml version="1.0" encoding="UTF-8"?>
<genome version="1">
  <lrf orientation="253" range="184" threshold="61" />
  <horizontal>
    <sin>
      <time />
    </sin>
  </horizontal>
  <vertical>
    <sub>
      <sub>
        <segment_id />
        <adf />
      </sub>
      <lrf />
    </sub>
  </vertical>
</genome>
