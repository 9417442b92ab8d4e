<?xml version="1.0" encoding="UTF-8"?>
<genome version="2">
  <lrf orientation="36" range="255" threshold="232" />
  <horizontal>
    <sub>
      <sub>
        <sub>
          <const value="0.7900914601368167" />
          <mul>
            <time />
            <sin>
              <add>
                <segment_id />
                <time />
              </add>
            </sin>
          </mul>
        </sub>
        <const value="0.48770518743735414" />
      </sub>
      <mul>
        <segment_id />
        <lrf />
      </mul>
    </sub>
  </horizontal>
  <vertical>
    <mul>
      <sub>
        <cos>
          <time />
        </cos>
        <pi />
      </sub>
      <adf />
    </mul>
  </vertical>
</genome>
