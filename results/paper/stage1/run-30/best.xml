<?xml version="1.0" encoding="UTF-8"?>
<genome version="2">
  <lrf orientation="144" range="68" threshold="238" />
  <horizontal>
    <sub>
      <div>
        <cos>
          <segment_id />
        </cos>
        <sub>
          <time />
          <time />
        </sub>
      </div>
      <cos>
        <sub>
          <add>
            <time />
            <segment_id />
          </add>
          <add>
            <cos>
              <sub>
                <div>
                  <pi />
                  <time />
                </div>
                <const value="1.5347993655475771" />
              </sub>
            </cos>
            <const value="1.242810387412864" />
          </add>
        </sub>
      </cos>
    </sub>
  </horizontal>
  <vertical>
    <add>
      <mul>
        <add>
          <mul>
            <div>
              <time />
              <sub>
                <sin>
                  <adf />
                </sin>
                <sub>
                  <const value="0.6419850480282434" />
                  <adf />
                </sub>
              </sub>
            </div>
            <time />
          </mul>
          <const value="0.08437475161815611" />
        </add>
        <const value="0.15904949521476253" />
      </mul>
      <sub>
        <time />
        <mul>
          <const value="0.7506606145915233" />
          <const value="1.0281030798804773" />
        </mul>
      </sub>
    </add>
  </vertical>
</genome>
