<?xml version="1.0" encoding="UTF-8"?>
<genome version="1">
  <lrf orientation="118" range="238" threshold="231" />
  <horizontal>
    <sin>
      <sub>
        <const value="1.1544749336632414" />
        <lrf />
      </sub>
    </sin>
  </horizontal>
  <vertical>
    <sub>
      <cos>
        <sub>
          <time />
          <segment_id />
        </sub>
      </cos>
      <lrf />
    </sub>
  </vertical>
</genome>
