<?xml version="1.0" encoding="UTF-8"?>
<genome version="1">
  <lrf orientation="211" range="45" threshold="60" />
  <horizontal>
    <cos>
      <add>
        <sub>
          <sin>
            <sin>
              <lrf />
            </sin>
          </sin>
          <cos>
            <sin>
              <segment_id />
            </sin>
          </cos>
        </sub>
        <sin>
          <mul>
            <mul>
              <time />
              <segment_id />
            </mul>
            <sin>
              <time />
            </sin>
          </mul>
        </sin>
      </add>
    </cos>
  </horizontal>
  <vertical>
    <div>
      <sub>
        <add>
          <pi />
          <segment_id />
        </add>
        <segment_id />
      </sub>
      <sub>
        <sin>
          <cos>
            <add>
              <pi />
              <const value="1.8105449235871247" />
            </add>
          </cos>
        </sin>
        <cos>
          <sin>
            <cos>
              <time />
            </cos>
          </sin>
        </cos>
      </sub>
    </div>
  </vertical>
</genome>
