<?xml version="1.0" encoding="UTF-8"?>
<genome version="2">
  <lrf orientation="55" range="150" threshold="132" />
  <horizontal>
    <mul>
      <mul>
        <time />
        <time />
      </mul>
      <mul>
        <add>
          <time />
          <segment_id />
        </add>
        <cos>
          <add>
            <time />
            <segment_id />
          </add>
        </cos>
      </mul>
    </mul>
  </horizontal>
  <vertical>
    <add>
      <adf />
      <div>
        <adf />
        <const value="1.5165939230017074" />
      </div>
    </add>
  </vertical>
</genome>
