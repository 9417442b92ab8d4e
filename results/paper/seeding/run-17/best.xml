<?xml version="1.0" encoding="UTF-8"?>
<genome version="2">
  <lrf orientation="79" range="9" threshold="122" />
  <horizontal>
    <sin>
      <cos>
        <sub>
          <time />
          <segment_id />
        </sub>
      </cos>
    </sin>
  </horizontal>
  <vertical>
    <div>
      <adf />
      <sin>
        <add>
          <mul>
            <sin>
              <lrf />
            </sin>
            <cos>
              <lrf />
            </cos>
          </mul>
          <cos>
            <sub>
              <pi />
              <lrf />
            </sub>
          </cos>
        </add>
      </sin>
    </div>
  </vertical>
</genome>
