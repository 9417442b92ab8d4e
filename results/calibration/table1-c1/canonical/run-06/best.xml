<?xml version="1.0" encoding="UTF-8"?>
<genome version="2">
  <lrf orientation="107" range="5" threshold="90" />
  <horizontal>
    <div>
      <sin>
        <sub>
          <sub>
            <sub>
              <div>
                <segment_id />
                <segment_id />
              </div>
              <mul>
                <pi />
                <const value="1.6496385681756727" />
              </mul>
            </sub>
            <add>
              <segment_id />
              <time />
            </add>
          </sub>
          <sub>
            <div>
              <segment_id />
              <segment_id />
            </div>
            <div>
              <segment_id />
              <segment_id />
            </div>
          </sub>
        </sub>
      </sin>
      <sin>
        <cos>
          <mul>
            <pi />
            <const value="0.6242178845214479" />
          </mul>
        </cos>
      </sin>
    </div>
  </horizontal>
  <vertical>
    <mul>
      <adf />
      <const value="1.5364835558544794" />
    </mul>
  </vertical>
</genome>
