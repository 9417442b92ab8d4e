<?xml version="1.0" encoding="UTF-8"?>
<genome version="1">
  <lrf orientation="48" range="26" threshold="245" />
  <horizontal>
    <sin>
      <sub>
        <segment_id />
        <sub>
          <time />
          <const value="1.479394638429302" />
        </sub>
      </sub>
    </sin>
  </horizontal>
  <vertical>
    <div>
      <sub>
        <cos>
          <pi />
        </cos>
        <div>
          <segment_id />
          <pi />
        </div>
      </sub>
      <div>
        <mul>
          <pi />
          <adf />
        </mul>
        <add>
          <pi />
          <segment_id />
        </add>
      </div>
    </div>
  </vertical>
</genome>
