<?xml version="1.0" encoding="UTF-8"?>
<genome version="1">
  <lrf orientation="239" range="111" threshold="74" />
  <horizontal>
    <cos>
      <sub>
        <div>
          <const value="0.07665039573172594" />
          <mul>
            <pi />
            <const value="1.9937054120111366" />
          </mul>
        </div>
        <sub>
          <div>
            <time />
            <const value="1.4498580963399488" />
          </div>
          <pi />
        </sub>
      </sub>
    </cos>
  </horizontal>
  <vertical>
    <mul>
      <const value="1.324649151702381" />
      <mul>
        <mul>
          <mul>
            <cos>
              <time />
            </cos>
            <div>
              <adf />
              <const value="1.5828277441422003" />
            </div>
          </mul>
          <div>
            <adf />
            <const value="1.5828277441422003" />
          </div>
        </mul>
        <segment_id />
      </mul>
    </mul>
  </vertical>
</genome>
