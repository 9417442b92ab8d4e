<?xml version="1.0" encoding="UTF-8"?>
<genome version="2">
  <lrf orientation="89" range="10" threshold="56" />
  <horizontal>
    <div>
      <sin>
        <time />
      </sin>
      <sub>
        <pi />
        <div>
          <sin>
            <segment_id />
          </sin>
          <cos>
            <const value="1.598750241797609" />
          </cos>
        </div>
      </sub>
    </div>
  </horizontal>
  <vertical>
    <cos>
      <sub>
        <add>
          <add>
            <time />
            <segment_id />
          </add>
          <cos>
            <const value="0.9026762387436846" />
          </cos>
        </add>
        <cos>
          <const value="0.9026762387436846" />
        </cos>
      </sub>
    </cos>
  </vertical>
</genome>
