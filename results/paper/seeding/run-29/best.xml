<?xml version="1.0" encoding="UTF-8"?>
<genome version="2">
  <lrf orientation="114" range="234" threshold="103" />
  <horizontal>
    <cos>
      <sub>
        <time />
        <segment_id />
      </sub>
    </cos>
  </horizontal>
  <vertical>
    <div>
      <sin>
        <add>
          <pi />
          <adf />
        </add>
      </sin>
      <div>
        <div>
          <segment_id />
          <pi />
        </div>
        <div>
          <segment_id />
          <pi />
        </div>
      </div>
    </div>
  </vertical>
</genome>
