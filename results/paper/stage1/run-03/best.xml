<?xml version="1.0" encoding="UTF-8"?>
<genome version="2">
  <lrf orientation="234" range="74" threshold="248" />
  <horizontal>
    <div>
      <div>
        <cos>
          <pi />
        </cos>
        <cos>
          <add>
            <segment_id />
            <time />
          </add>
        </cos>
      </div>
      <cos>
        <cos>
          <add>
            <segment_id />
            <time />
          </add>
        </cos>
      </cos>
    </div>
  </horizontal>
  <vertical>
    <sub>
      <time />
      <div>
        <mul>
          <segment_id />
          <adf />
        </mul>
        <div>
          <const value="0.1885788787623892" />
          <sub>
            <time />
            <const value="0.6616856005222089" />
          </sub>
        </div>
      </div>
    </sub>
  </vertical>
</genome>
