<?xml version="1.0" encoding="UTF-8"?>
<genome version="2">
  <lrf orientation="215" range="77" threshold="39" />
  <horizontal>
    <mul>
      <lrf />
      <segment_id />
    </mul>
  </horizontal>
  <vertical>
    <sub>
      <lrf />
      <mul>
        <div>
          <time />
          <lrf />
        </div>
        <sin>
          <time />
        </sin>
      </mul>
    </sub>
  </vertical>
</genome>
