<?xml version="1.0" encoding="UTF-8"?>
<genome version="2">
  <lrf orientation="10" range="144" threshold="10" />
  <horizontal>
    <cos>
      <sub>
        <time />
        <segment_id />
      </sub>
    </cos>
  </horizontal>
  <vertical>
    <sub>
      <sub>
        <div>
          <time />
          <adf />
        </div>
        <cos>
          <sin>
            <pi />
          </sin>
        </cos>
      </sub>
      <cos>
        <mul>
          <sub>
            <mul>
              <cos>
                <time />
              </cos>
              <time />
            </mul>
            <cos>
              <cos>
                <pi />
              </cos>
            </cos>
          </sub>
          <div>
            <pi />
            <time />
          </div>
        </mul>
      </cos>
    </sub>
  </vertical>
</genome>
