<?xml version="1.0" encoding="UTF-8"?>
<genome version="1">
  <lrf orientation="42" range="131" threshold="27" />
  <horizontal>
    <sub>
      <sin>
        <add>
          <pi />
          <time />
        </add>
      </sin>
      <sin>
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
                <add>
                  <pi />
                  <time />
                </add>
              </sin>
            </mul>
          </sin>
        </add>
      </sin>
    </sub>
  </horizontal>
  <vertical>
    <sub>
      <mul>
        <lrf />
        <time />
      </mul>
      <div>
        <cos>
          <segment_id />
        </cos>
        <sin>
          <lrf />
        </sin>
      </div>
    </sub>
  </vertical>
</genome>
