<?xml version="1.0" encoding="UTF-8"?>
<genome version="1">
  <lrf orientation="195" range="213" threshold="140" />
  <horizontal>
    <sub>
      <add>
        <sub>
          <sin>
            <segment_id />
          </sin>
          <cos>
            <lrf />
          </cos>
        </sub>
        <div>
          <div>
            <const value="1.154073072934707" />
            <const value="0.36945079589433316" />
          </div>
          <mul>
            <const value="0.9859832988954411" />
            <lrf />
          </mul>
        </div>
      </add>
      <sub>
        <lrf />
        <mul>
          <cos>
            <lrf />
          </cos>
          <sin>
            <time />
          </sin>
        </mul>
      </sub>
    </sub>
  </horizontal>
  <vertical>
    <sub>
      <add>
        <sub>
          <const value="0.1027782405968849" />
          <pi />
        </sub>
        <sub>
          <sin>
            <pi />
          </sin>
          <sub>
            <lrf />
            <segment_id />
          </sub>
        </sub>
      </add>
      <sin>
        <cos>
          <div>
            <segment_id />
            <lrf />
          </div>
        </cos>
      </sin>
    </sub>
  </vertical>
</genome>
