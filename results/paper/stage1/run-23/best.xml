<?xml version="1.0" encoding="UTF-8"?>
<genome version="2">
  <lrf orientation="12" range="16" threshold="218" />
  <horizontal>
    <mul>
      <mul>
        <time />
        <const value="1.4773333858456157" />
      </mul>
      <cos>
        <sub>
          <time />
          <segment_id />
        </sub>
      </cos>
    </mul>
  </horizontal>
  <vertical>
    <add>
      <const value="0.45693393383690983" />
      <adf />
    </add>
  </vertical>
</genome>
