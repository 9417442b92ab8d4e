<?xml version="1.0" encoding="UTF-8"?>
<genome version="2">
  <lrf orientation="236" range="160" threshold="187" />
  <horizontal>
    <cos>
      <sub>
        <segment_id />
        <time />
      </sub>
    </cos>
  </horizontal>
  <vertical>
    <mul>
      <add>
        <add>
          <segment_id />
          <const value="0.7528569890443444" />
        </add>
        <add>
          <lrf />
          <time />
        </add>
      </add>
      <mul>
        <add>
          <const value="0.5651834238735698" />
          <const value="1.7931637075712727" />
        </add>
        <sin>
          <adf />
        </sin>
      </mul>
    </mul>
  </vertical>
</genome>
