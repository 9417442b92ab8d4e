<?xml version="1.0" encoding="UTF-8"?>
<genome version="2">
  <lrf orientation="32" range="28" threshold="23" />
  <horizontal>
    <cos>
      <add>
        <mul>
          <sin>
            <const value="1.7493525323197006" />
          </sin>
          <add>
            <segment_id />
            <time />
          </add>
        </mul>
        <cos>
          <pi />
        </cos>
      </add>
    </cos>
  </horizontal>
  <vertical>
    <mul>
      <time />
      <adf />
    </mul>
  </vertical>
</genome>
