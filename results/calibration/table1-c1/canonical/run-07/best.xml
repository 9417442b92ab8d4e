<?xml version="1.0" encoding="UTF-8"?>
<genome version="2">
  <lrf orientation="126" range="122" threshold="20" />
  <horizontal>
    <sin>
      <mul>
        <time />
        <lrf />
      </mul>
    </sin>
  </horizontal>
  <vertical>
    <mul>
      <div>
        <sub>
          <sub>
            <time />
            <lrf />
          </sub>
          <add>
            <sin>
              <cos>
                <time />
              </cos>
            </sin>
            <lrf />
          </add>
        </sub>
        <mul>
          <add>
            <const value="1.4286468362286426" />
            <lrf />
          </add>
          <add>
            <time />
            <const value="0.04914538642564237" />
          </add>
        </mul>
      </div>
      <add>
        <sub>
          <mul>
            <lrf />
            <pi />
          </mul>
          <mul>
            <time />
            <adf />
          </mul>
        </sub>
        <cos>
          <add>
            <segment_id />
            <time />
          </add>
        </cos>
      </add>
    </mul>
  </vertical>
</genome>
