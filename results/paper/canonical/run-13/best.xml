<?xml version="1.0" encoding="UTF-8"?>
<genome version="2">
  <lrf orientation="151" range="150" threshold="166" />
  <horizontal>
    <sin>
      <sub>
        <add>
          <mul>
            <segment_id />
            <const value="1.1342240486240522" />
          </mul>
          <sub>
            <cos>
              <const value="1.4228600613707059" />
            </cos>
            <sub>
              <cos>
                <const value="1.4228600613707059" />
              </cos>
              <cos>
                <const value="1.4228600613707059" />
              </cos>
            </sub>
          </sub>
        </add>
        <time />
      </sub>
    </sin>
  </horizontal>
  <vertical>
    <sin>
      <sin>
        <sin>
          <adf />
        </sin>
      </sin>
    </sin>
  </vertical>
</genome>
