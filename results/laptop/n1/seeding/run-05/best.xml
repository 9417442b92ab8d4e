<?xml version="1.0" encoding="UTF-8"?>
<genome version="1">
  <lrf orientation="5" range="127" threshold="139" />
  <horizontal>
    <sin>
      <time />
    </sin>
  </horizontal>
  <vertical>
    <sin>
      <adf />
    </sin>
  </vertical>
</genome>
