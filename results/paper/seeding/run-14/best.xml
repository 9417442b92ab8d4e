<?xml version="1.0" encoding="UTF-8"?>
<genome version="2">
  <lrf orientation="241" range="190" threshold="58" />
  <horizontal>
    <add>
      <mul>
        <sub>
          <pi />
          <segment_id />
        </sub>
        <sub>
          <mul>
            <cos>
              <time />
            </cos>
            <mul>
              <pi />
              <time />
            </mul>
          </mul>
          <cos>
            <div>
              <pi />
              <lrf />
            </div>
          </cos>
        </sub>
      </mul>
      <sin>
        <add>
          <time />
          <cos>
            <pi />
          </cos>
        </add>
      </sin>
    </add>
  </horizontal>
  <vertical>
    <sub>
      <mul>
        <const value="0.6070163314189596" />
        <adf />
      </mul>
      <mul>
        <lrf />
        <segment_id />
      </mul>
    </sub>
  </vertical>
</genome>
