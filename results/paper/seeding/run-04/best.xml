<?xml version="1.0" encoding="UTF-8"?>
<genome version="2">
  <lrf orientation="44" range="107" threshold="223" />
  <horizontal>
    <sub>
      <add>
        <div>
          <div>
            <time />
            <pi />
          </div>
          <cos>
            <sub>
              <time />
              <segment_id />
            </sub>
          </cos>
        </div>
        <segment_id />
      </add>
      <cos>
        <pi />
      </cos>
    </sub>
  </horizontal>
  <vertical>
    <sub>
      <mul>
        <adf />
        <mul>
          <const value="0.5666762406368626" />
          <pi />
        </mul>
      </mul>
      <cos>
        <mul>
          <adf />
          <mul>
            <const value="0.5666762406368626" />
            <pi />
          </mul>
        </mul>
      </cos>
    </sub>
  </vertical>
</genome>
