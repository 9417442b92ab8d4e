<?xml version="1.0" encoding="UTF-8"?>
<genome version="2">
  <lrf orientation="173" range="93" threshold="42" />
  <horizontal>
    <add>
      <cos>
        <sub>
          <segment_id />
          <add>
            <time />
            <pi />
          </add>
        </sub>
      </cos>
      <div>
        <lrf />
        <pi />
      </div>
    </add>
  </horizontal>
  <vertical>
    <sin>
      <sin>
        <adf />
      </sin>
    </sin>
  </vertical>
</genome>
