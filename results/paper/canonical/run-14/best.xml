<?xml version="1.0" encoding="UTF-8"?>
<genome version="2">
  <lrf orientation="35" range="113" threshold="250" />
  <horizontal>
    <div>
      <cos>
        <div>
          <sub>
            <time />
            <segment_id />
          </sub>
          <cos>
            <pi />
          </cos>
        </div>
      </cos>
      <cos>
        <cos>
          <cos>
            <mul>
              <div>
                <lrf />
                <add>
                  <lrf />
                  <const value="0.8666037506893314" />
                </add>
              </div>
              <const value="0.6041209279578854" />
            </mul>
          </cos>
        </cos>
      </cos>
    </div>
  </horizontal>
  <vertical>
    <add>
      <adf />
      <const value="0.017993797101497844" />
    </add>
  </vertical>
</genome>
