<?xml version="1.0" encoding="UTF-8"?>
<genome version="2">
  <lrf orientation="94" range="119" threshold="120" />
  <horizontal>
    <cos>
      <add>
        <sub>
          <const value="1.589897410312553" />
          <time />
        </sub>
        <sub>
          <mul>
            <add>
              <lrf />
              <lrf />
            </add>
            <sub>
              <add>
                <time />
                <cos>
                  <add>
                    <segment_id />
                    <time />
                  </add>
                </cos>
              </add>
              <sin>
                <time />
              </sin>
            </sub>
          </mul>
          <segment_id />
        </sub>
      </add>
    </cos>
  </horizontal>
  <vertical>
    <sub>
      <sin>
        <sub>
          <adf />
          <pi />
        </sub>
      </sin>
      <mul>
        <lrf />
        <sin>
          <sub>
            <adf />
            <pi />
          </sub>
        </sin>
      </mul>
    </sub>
  </vertical>
</genome>
