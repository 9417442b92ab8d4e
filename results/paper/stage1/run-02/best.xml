<?xml version="1.0" encoding="UTF-8"?>
<genome version="2">
  <lrf orientation="118" range="135" threshold="3" />
  <horizontal>
    <sin>
      <add>
        <sub>
          <pi />
          <segment_id />
        </sub>
        <sub>
          <pi />
          <time />
        </sub>
      </add>
    </sin>
  </horizontal>
  <vertical>
    <div>
      <sin>
        <sin>
          <mul>
            <pi />
            <pi />
          </mul>
        </sin>
      </sin>
      <sin>
        <sub>
          <add>
            <time />
            <adf />
          </add>
          <sub>
            <time />
            <adf />
          </sub>
        </sub>
      </sin>
    </div>
  </vertical>
</genome>
