<?xml version="1.0" encoding="UTF-8"?>
<genome version="2">
  <lrf orientation="137" range="233" threshold="47" />
  <horizontal>
    <add>
      <mul>
        <mul>
          <add>
            <pi />
            <pi />
          </add>
          <mul>
            <sub>
              <pi />
              <lrf />
            </sub>
            <cos>
              <add>
                <segment_id />
                <time />
              </add>
            </cos>
          </mul>
        </mul>
        <add>
          <const value="1.8938456212396384" />
          <segment_id />
        </add>
      </mul>
      <cos>
        <sin>
          <cos>
            <cos>
              <sin>
                <cos>
                  <time />
                </cos>
              </sin>
            </cos>
          </cos>
        </sin>
      </cos>
    </add>
  </horizontal>
  <vertical>
    <mul>
      <mul>
        <sub>
          <sin>
            <const value="0.2001997976004779" />
          </sin>
          <div>
            <lrf />
            <add>
              <time />
              <pi />
            </add>
          </div>
        </sub>
        <sub>
          <add>
            <pi />
            <segment_id />
          </add>
          <sub>
            <pi />
            <segment_id />
          </sub>
        </sub>
      </mul>
      <add>
        <adf />
        <const value="0.5609795736283048" />
      </add>
    </mul>
  </vertical>
</genome>
