<?xml version="1.0" encoding="UTF-8"?>
<genome version="2">
  <lrf orientation="250" range="210" threshold="44" />
  <horizontal>
    <mul>
      <cos>
        <sub>
          <segment_id />
          <add>
            <add>
              <time />
              <sub>
                <segment_id />
                <time />
              </sub>
            </add>
            <sub>
              <time />
              <segment_id />
            </sub>
          </add>
        </sub>
      </cos>
      <sub>
        <segment_id />
        <add>
          <add>
            <time />
            <segment_id />
          </add>
          <sub>
            <time />
            <segment_id />
          </sub>
        </add>
      </sub>
    </mul>
  </horizontal>
  <vertical>
    <div>
      <time />
      <add>
        <div>
          <const value="0.8347427652319301" />
          <adf />
        </div>
        <mul>
          <div>
            <const value="0.8347427652319301" />
            <adf />
          </div>
          <div>
            <time />
            <const value="1.0215462407416234" />
          </div>
        </mul>
      </add>
    </div>
  </vertical>
</genome>
