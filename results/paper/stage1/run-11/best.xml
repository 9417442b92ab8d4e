<?xml version="1.0" encoding="UTF-8"?>
<genome version="2">
  <lrf orientation="93" range="162" threshold="31" />
  <horizontal>
    <cos>
      <mul>
        <segment_id />
        <time />
      </mul>
    </cos>
  </horizontal>
  <vertical>
    <sin>
      <sin>
        <div>
          <adf />
          <segment_id />
        </div>
      </sin>
    </sin>
  </vertical>
</genome>
