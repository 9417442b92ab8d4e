<?xml version="1.0" encoding="UTF-8"?>
<genome version="2">
  <lrf orientation="32" range="212" threshold="31" />
  <horizontal>
    <sin>
      <add>
        <time />
        <segment_id />
      </add>
    </sin>
  </horizontal>
  <vertical>
    <div>
      <adf />
      <sub>
        <mul>
          <const value="0.28012461003483424" />
          <cos>
            <const value="1.8547841075177847" />
          </cos>
        </mul>
        <sin>
          <const value="0.8589021330268731" />
        </sin>
      </sub>
    </div>
  </vertical>
</genome>
