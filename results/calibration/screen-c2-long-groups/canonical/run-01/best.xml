<?xml version="1.0" encoding="UTF-8"?>
<genome version="2">
  <lrf orientation="190" range="175" threshold="59" />
  <horizontal>
    <cos>
      <time />
    </cos>
  </horizontal>
  <vertical>
    <add>
      <adf />
      <lrf />
    </add>
  </vertical>
</genome>
