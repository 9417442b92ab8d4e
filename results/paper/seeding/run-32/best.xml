<?xml version="1.0" encoding="UTF-8"?>
<genome version="2">
  <lrf orientation="136" range="189" threshold="193" />
  <horizontal>
    <mul>
      <mul>
        <add>
          <segment_id />
          <time />
        </add>
        <cos>
          <add>
            <time />
            <segment_id />
          </add>
        </cos>
      </mul>
      <time />
    </mul>
  </horizontal>
  <vertical>
    <add>
      <adf />
      <div>
        <sin>
          <div>
            <time />
            <pi />
          </div>
        </sin>
        <div>
          <pi />
          <cos>
            <adf />
          </cos>
        </div>
      </div>
    </add>
  </vertical>
</genome>
