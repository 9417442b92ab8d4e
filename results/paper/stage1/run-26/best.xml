<?xml version="1.0" encoding="UTF-8"?>
<genome version="2">
  <lrf orientation="244" range="117" threshold="133" />
  <horizontal>
    <sub>
      <div>
        <sub>
          <time />
          <pi />
        </sub>
        <add>
          <mul>
            <pi />
            <sub>
              <time />
              <time />
            </sub>
          </mul>
          <sin>
            <sin>
              <add>
                <time />
                <segment_id />
              </add>
            </sin>
          </sin>
        </add>
      </div>
      <sin>
        <mul>
          <sin>
            <div>
              <pi />
              <time />
            </div>
          </sin>
          <pi />
        </mul>
      </sin>
    </sub>
  </horizontal>
  <vertical>
    <add>
      <sin>
        <add>
          <time />
          <const value="1.6413578442987233" />
        </add>
      </sin>
      <sub>
        <pi />
        <mul>
          <mul>
            <pi />
            <time />
          </mul>
          <adf />
        </mul>
      </sub>
    </add>
  </vertical>
</genome>
