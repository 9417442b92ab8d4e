<?xml version="1.0" encoding="UTF-8"?>
<genome version="2">
  <lrf orientation="5" range="236" threshold="128" />
  <horizontal>
    <mul>
      <mul>
        <time />
        <pi />
      </mul>
      <cos>
        <add>
          <sub>
            <time />
            <segment_id />
          </sub>
          <pi />
        </add>
      </cos>
    </mul>
  </horizontal>
  <vertical>
    <div>
      <div>
        <cos>
          <pi />
        </cos>
        <div>
          <const value="1.0466865090349542" />
          <adf />
        </div>
      </div>
      <pi />
    </div>
  </vertical>
</genome>
