<?xml version="1.0" encoding="UTF-8"?>
<genome version="2">
  <lrf orientation="93" range="185" threshold="146" />
  <horizontal>
    <add>
      <sin>
        <sin>
          <sin>
            <cos>
              <sub>
                <segment_id />
                <time />
              </sub>
            </cos>
          </sin>
        </sin>
      </sin>
      <mul>
        <lrf />
        <div>
          <time />
          <cos>
            <cos>
              <cos>
                <sin>
                  <add>
                    <time />
                    <segment_id />
                  </add>
                </sin>
              </cos>
            </cos>
          </cos>
        </div>
      </mul>
    </add>
  </horizontal>
  <vertical>
    <add>
      <adf />
      <mul>
        <lrf />
        <mul>
          <sin>
            <time />
          </sin>
          <const value="1.5333196661642734" />
        </mul>
      </mul>
    </add>
  </vertical>
</genome>
