<?xml version="1.0" encoding="UTF-8"?>
<genome version="2">
  <lrf orientation="210" range="39" threshold="241" />
  <horizontal>
    <add>
      <sin>
        <cos>
          <add>
            <segment_id />
            <time />
          </add>
        </cos>
      </sin>
      <mul>
        <lrf />
        <mul>
          <sub>
            <lrf />
            <segment_id />
          </sub>
          <cos>
            <sin>
              <sub>
                <lrf />
                <segment_id />
              </sub>
            </sin>
          </cos>
        </mul>
      </mul>
    </add>
  </horizontal>
  <vertical>
    <sub>
      <adf />
      <mul>
        <lrf />
        <adf />
      </mul>
    </sub>
  </vertical>
</genome>
