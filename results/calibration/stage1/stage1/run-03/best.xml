<?xml version="1.0" encoding="UTF-8"?>
<genome version="2">
  <lrf orientation="100" range="206" threshold="109" />
  <horizontal>
    <sin>
      <add>
        <sub>
          <add>
            <pi />
            <segment_id />
          </add>
          <sub>
            <const value="1.4945362061173566" />
            <time />
          </sub>
        </sub>
        <sub>
          <div>
            <time />
            <lrf />
          </div>
          <div>
            <const value="0.35780166199186025" />
            <lrf />
          </div>
        </sub>
      </add>
    </sin>
  </horizontal>
  <vertical>
    <sub>
      <div>
        <sin>
          <add>
            <segment_id />
            <pi />
          </add>
        </sin>
        <sub>
          <mul>
            <time />
            <pi />
          </mul>
          <sin>
            <adf />
          </sin>
        </sub>
      </div>
      <mul>
        <sin>
          <mul>
            <pi />
            <adf />
          </mul>
        </sin>
        <cos>
          <div>
            <adf />
            <lrf />
          </div>
        </cos>
      </mul>
    </sub>
  </vertical>
</genome>
