<?xml version="1.0" encoding="UTF-8"?>
<genome version="2">
  <lrf orientation="59" range="59" threshold="164" />
  <horizontal>
    <sub>
      <cos>
        <sub>
          <segment_id />
          <time />
        </sub>
      </cos>
      <mul>
        <lrf />
        <add>
          <pi />
          <sin>
            <mul>
              <lrf />
              <lrf />
            </mul>
          </sin>
        </add>
      </mul>
    </sub>
  </horizontal>
  <vertical>
    <add>
      <const value="0.15602294901484592" />
      <adf />
    </add>
  </vertical>
</genome>
