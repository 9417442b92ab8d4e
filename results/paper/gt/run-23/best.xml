<?xml version="1.0" encoding="UTF-8"?>
<genome version="2">
  <lrf orientation="68" range="159" threshold="162" />
  <horizontal>
    <add>
      <cos>
        <sub>
          <segment_id />
          <sub>
            <time />
            <const value="1.6154319806467121" />
          </sub>
        </sub>
      </cos>
      <mul>
        <lrf />
        <div>
          <sin>
            <pi />
          </sin>
          <lrf />
        </div>
      </mul>
    </add>
  </horizontal>
  <vertical>
    <mul>
      <time />
      <sin>
        <div>
          <adf />
          <time />
        </div>
      </sin>
    </mul>
  </vertical>
</genome>
