<?xml version="1.0" encoding="UTF-8"?>
<genome version="1">
  <lrf orientation="1" range="103" threshold="185" />
  <horizontal>
    <cos>
      <sub>
        <time />
        <segment_id />
      </sub>
    </cos>
  </horizontal>
  <vertical>
    <sin>
      <sin>
        <add>
          <pi />
          <div>
            <adf />
            <const value="0.5721817509059579" />
          </div>
        </add>
      </sin>
    </sin>
  </vertical>
</genome>
