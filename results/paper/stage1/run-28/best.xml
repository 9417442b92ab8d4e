<?xml version="1.0" encoding="UTF-8"?>
<genome version="2">
  <lrf orientation="3" range="216" threshold="190" />
  <horizontal>
    <cos>
      <add>
        <time />
        <segment_id />
      </add>
    </cos>
  </horizontal>
  <vertical>
    <mul>
      <sin>
        <sin>
          <sub>
            <segment_id />
            <const value="0.3991716983041975" />
          </sub>
        </sin>
      </sin>
      <sin>
        <add>
          <cos>
            <pi />
          </cos>
          <add>
            <const value="0.20513702391663124" />
            <segment_id />
          </add>
        </add>
      </sin>
    </mul>
  </vertical>
</genome>
