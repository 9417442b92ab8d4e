<?xml version="1.0" encoding="UTF-8"?>
<genome version="1">
  <lrf orientation="195" range="187" threshold="241" />
  <horizontal>
    <mul>
      <sub>
        <cos>
          <pi />
        </cos>
        <sin>
          <sub>
            <time />
            <segment_id />
          </sub>
        </sin>
      </sub>
      <cos>
        <cos>
          <add>
            <time />
            <const value="1.907729529755305" />
          </add>
        </cos>
      </cos>
    </mul>
  </horizontal>
  <vertical>
    <sin>
      <sin>
        <adf />
      </sin>
    </sin>
  </vertical>
</genome>
