<?xml version="1.0" encoding="UTF-8"?>
<genome version="1">
  <lrf orientation="190" range="6" threshold="51" />
  <horizontal>
    <mul>
      <sin>
        <add>
          <time />
          <segment_id />
        </add>
      </sin>
      <add>
        <time />
        <cos>
          <cos>
            <sub>
              <lrf />
              <pi />
            </sub>
          </cos>
        </cos>
      </add>
    </mul>
  </horizontal>
  <vertical>
    <mul>
      <cos>
        <sub>
          <adf />
          <time />
        </sub>
      </cos>
      <add>
        <mul>
          <time />
          <const value="0.7127255147784832" />
        </mul>
        <sin>
          <div>
            <pi />
            <pi />
          </div>
        </sin>
      </add>
    </mul>
  </vertical>
</genome>
