<?xml version="1.0" encoding="UTF-8"?>
<genome version="2">
  <lrf orientation="132" range="57" threshold="25" />
  <horizontal>
    <add>
      <div>
        <sin>
          <add>
            <segment_id />
            <time />
          </add>
        </sin>
        <add>
          <pi />
          <lrf />
        </add>
      </div>
      <sin>
        <add>
          <time />
          <segment_id />
        </add>
      </sin>
    </add>
  </horizontal>
  <vertical>
    <adf />
  </vertical>
</genome>
