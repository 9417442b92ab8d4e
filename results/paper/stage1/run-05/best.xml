<?xml version="1.0" encoding="UTF-8"?>
<genome version="2">
  <lrf orientation="204" range="65" threshold="116" />
  <horizontal>
    <add>
      <add>
        <mul>
          <sin>
            <pi />
          </sin>
          <sin>
            <pi />
          </sin>
        </mul>
        <sin>
          <sin>
            <pi />
          </sin>
        </sin>
      </add>
      <sin>
        <sub>
          <div>
            <segment_id />
            <segment_id />
          </div>
          <mul>
            <time />
            <pi />
          </mul>
        </sub>
      </sin>
    </add>
  </horizontal>
  <vertical>
    <sin>
      <add>
        <cos>
          <const value="1.6061746172299527" />
        </cos>
        <mul>
          <pi />
          <time />
        </mul>
      </add>
    </sin>
  </vertical>
</genome>
