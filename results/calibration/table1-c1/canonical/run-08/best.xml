<?xml version="1.0" encoding="UTF-8"?>
<genome version="2">
  <lrf orientation="151" range="24" threshold="235" />
  <horizontal>
    <div>
      <sin>
        <cos>
          <time />
        </cos>
      </sin>
      <sin>
        <add>
          <add>
            <lrf />
            <add>
              <add>
                <add>
                  <lrf />
                  <segment_id />
                </add>
                <add>
                  <segment_id />
                  <lrf />
                </add>
              </add>
              <add>
                <segment_id />
                <lrf />
              </add>
            </add>
          </add>
          <sub>
            <add>
              <segment_id />
              <lrf />
            </add>
            <const value="1.898684281330127" />
          </sub>
        </add>
      </sin>
    </div>
  </horizontal>
  <vertical>
    <add>
      <sin>
        <sub>
          <adf />
          <adf />
        </sub>
      </sin>
      <add>
        <div>
          <div>
            <sub>
              <segment_id />
              <segment_id />
            </sub>
            <add>
              <pi />
              <adf />
            </add>
          </div>
          <pi />
        </div>
        <sin>
          <add>
            <time />
            <segment_id />
          </add>
        </sin>
      </add>
    </add>
  </vertical>
</genome>
