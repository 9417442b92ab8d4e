<?xml version="1.0" encoding="UTF-8"?>
<genome version="2">
  <lrf orientation="200" range="129" threshold="128" />
  <horizontal>
    <mul>
      <mul>
        <add>
          <lrf />
          <cos>
            <pi />
          </cos>
        </add>
        <lrf />
      </mul>
      <sub>
        <sub>
          <segment_id />
          <const value="0.5107315490450741" />
        </sub>
        <cos>
          <segment_id />
        </cos>
      </sub>
    </mul>
  </horizontal>
  <vertical>
    <sin>
      <add>
        <segment_id />
        <time />
      </add>
    </sin>
  </vertical>
</genome>
