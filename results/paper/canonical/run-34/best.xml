<?xml version="1.0" encoding="UTF-8"?>
<genome version="2">
  <lrf orientation="152" range="242" threshold="143" />
  <horizontal>
    <sin>
      <sin>
        <sin>
          <cos>
            <add>
              <time />
              <segment_id />
            </add>
          </cos>
        </sin>
      </sin>
    </sin>
  </horizontal>
  <vertical>
    <sin>
      <sub>
        <adf />
        <pi />
      </sub>
    </sin>
  </vertical>
</genome>
