<?xml version="1.0" encoding="UTF-8"?>
<genome version="2">
  <lrf orientation="89" range="237" threshold="76" />
  <horizontal>
    <sub>
      <cos>
        <add>
          <cos>
            <pi />
          </cos>
          <sin>
            <time />
          </sin>
        </add>
      </cos>
      <div>
        <sin>
          <cos>
            <pi />
          </cos>
        </sin>
        <sin>
          <cos>
            <time />
          </cos>
        </sin>
      </div>
    </sub>
  </horizontal>
  <vertical>
    <div>
      <sub>
        <mul>
          <lrf />
          <pi />
        </mul>
        <adf />
      </sub>
      <div>
        <div>
          <pi />
          <lrf />
        </div>
        <sin>
          <segment_id />
        </sin>
      </div>
    </div>
  </vertical>
</genome>
