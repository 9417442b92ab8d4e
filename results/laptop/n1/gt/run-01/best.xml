<?xml version="1.0" encoding="UTF-8"?>
<genome version="1">
  <lrf orientation="46" range="76" threshold="57" />
  <horizontal>
    <sin>
      <sin>
        <sin>
          <add>
            <sin>
              <time />
            </sin>
            <pi />
          </add>
        </sin>
      </sin>
    </sin>
  </horizontal>
  <vertical>
    <mul>
      <add>
        <adf />
        <sin>
          <cos>
            <time />
          </cos>
        </sin>
      </add>
      <div>
        <add>
          <pi />
          <const value="0.8662273614307219" />
        </add>
        <sub>
          <time />
          <cos>
            <sin>
              <pi />
            </sin>
          </cos>
        </sub>
      </div>
    </mul>
  </vertical>
</genome>
