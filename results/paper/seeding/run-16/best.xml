<?xml version="1.0" encoding="UTF-8"?>
<genome version="2">
  <lrf orientation="24" range="216" threshold="135" />
  <horizontal>
    <div>
      <div>
        <const value="1.5358506041071123" />
        <cos>
          <sub>
            <time />
            <segment_id />
          </sub>
        </cos>
      </div>
      <const value="1.5165439300947425" />
    </div>
  </horizontal>
  <vertical>
    <div>
      <add>
        <add>
          <add>
            <const value="0.8075402538878913" />
            <lrf />
          </add>
          <pi />
        </add>
        <sin>
          <pi />
        </sin>
      </add>
      <cos>
        <sub>
          <time />
          <segment_id />
        </sub>
      </cos>
    </div>
  </vertical>
</genome>
