<?xml version="1.0" encoding="UTF-8"?>
<genome version="2">
  <lrf orientation="143" range="241" threshold="225" />
  <horizontal>
    <sin>
      <sub>
        <sub>
          <segment_id />
          <time />
        </sub>
        <sub>
          <pi />
          <cos>
            <sin>
              <cos>
                <pi />
              </cos>
            </sin>
          </cos>
        </sub>
      </sub>
    </sin>
  </horizontal>
  <vertical>
    <sub>
      <div>
        <div>
          <cos>
            <const value="1.738638923662041" />
          </cos>
          <mul>
            <time />
            <adf />
          </mul>
        </div>
        <pi />
      </div>
      <sin>
        <adf />
      </sin>
    </sub>
  </vertical>
</genome>
