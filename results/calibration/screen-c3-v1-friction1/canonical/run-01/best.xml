<?xml version="1.0" encoding="UTF-8"?>
<genome version="2">
  <lrf orientation="39" range="222" threshold="61" />
  <horizontal>
    <sin>
      <time />
    </sin>
  </horizontal>
  <vertical>
    <mul>
      <mul>
        <cos>
          <mul>
            <add>
              <sin>
                <segment_id />
              </sin>
              <div>
                <time />
                <pi />
              </div>
            </add>
            <sin>
              <time />
            </sin>
          </mul>
        </cos>
        <sin>
          <time />
        </sin>
      </mul>
      <sin>
        <add>
          <sin>
            <segment_id />
          </sin>
          <div>
            <div>
              <time />
              <pi />
            </div>
            <pi />
          </div>
        </add>
      </sin>
    </mul>
  </vertical>
</genome>
