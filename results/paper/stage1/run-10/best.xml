<?xml version="1.0" encoding="UTF-8"?>
<genome version="2">
  <lrf orientation="112" range="131" threshold="26" />
  <horizontal>
    <sin>
      <sin>
        <sin>
          <cos>
            <sub>
              <segment_id />
              <time />
            </sub>
          </cos>
        </sin>
      </sin>
    </sin>
  </horizontal>
  <vertical>
    <adf />
  </vertical>
</genome>
