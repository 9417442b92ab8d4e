<?xml version="1.0" encoding="UTF-8"?>
<genome version="2">
  <lrf orientation="10" range="165" threshold="250" />
  <horizontal>
    <sin>
      <div>
        <div>
          <const value="0.14787968599397838" />
          <mul>
            <time />
            <time />
          </mul>
        </div>
        <add>
          <div>
            <sin>
              <pi />
            </sin>
            <mul>
              <time />
              <time />
            </mul>
          </div>
          <pi />
        </add>
      </div>
    </sin>
  </horizontal>
  <vertical>
    <sin>
      <sub>
        <adf />
        <pi />
      </sub>
    </sin>
  </vertical>
</genome>
