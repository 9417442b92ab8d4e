<?xml version="1.0" encoding="UTF-8"?>
<genome version="2">
  <lrf orientation="79" range="57" threshold="78" />
  <horizontal>
    <add>
      <cos>
        <time />
      </cos>
      <lrf />
    </add>
  </horizontal>
  <vertical>
    <sin>
      <add>
        <sub>
          <segment_id />
          <time />
        </sub>
        <mul>
          <div>
            <adf />
            <adf />
          </div>
          <cos>
            <lrf />
          </cos>
        </mul>
      </add>
    </sin>
  </vertical>
</genome>
