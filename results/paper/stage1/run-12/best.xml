<?xml version="1.0" encoding="UTF-8"?>
<genome version="2">
  <lrf orientation="232" range="56" threshold="70" />
  <horizontal>
    <sin>
      <add>
        <sub>
          <const value="1.5341414637968127" />
          <time />
        </sub>
        <add>
          <segment_id />
          <const value="0.8758694238300266" />
        </add>
      </add>
    </sin>
  </horizontal>
  <vertical>
    <sin>
      <sub>
        <pi />
        <adf />
      </sub>
    </sin>
  </vertical>
</genome>
