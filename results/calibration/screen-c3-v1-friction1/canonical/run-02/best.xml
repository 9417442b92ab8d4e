<?xml version="1.0" encoding="UTF-8"?>
<genome version="2">
  <lrf orientation="89" range="204" threshold="7" />
  <horizontal>
    <sub>
      <cos>
        <add>
          <cos>
            <time />
          </cos>
          <sin>
            <time />
          </sin>
        </add>
      </cos>
      <cos>
        <time />
      </cos>
    </sub>
  </horizontal>
  <vertical>
    <sub>
      <div>
        <cos>
          <time />
        </cos>
        <div>
          <div>
            <pi />
            <time />
          </div>
          <sin>
            <segment_id />
          </sin>
        </div>
      </div>
      <div>
        <div>
          <pi />
          <time />
        </div>
        <sin>
          <segment_id />
        </sin>
      </div>
    </sub>
  </vertical>
</genome>
