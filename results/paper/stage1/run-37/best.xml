<?xml version="1.0" encoding="UTF-8"?>
<genome version="2">
  <lrf orientation="42" range="243" threshold="226" />
  <horizontal>
    <mul>
      <sin>
        <sub>
          <add>
            <const value="1.9271332243561041" />
            <segment_id />
          </add>
          <time />
        </sub>
      </sin>
      <add>
        <sub>
          <mul>
            <time />
            <const value="1.7030839226057064" />
          </mul>
          <sin>
            <time />
          </sin>
        </sub>
        <div>
          <sin>
            <const value="0.565645962632372" />
          </sin>
          <add>
            <const value="1.9271332243561041" />
            <sub>
              <add>
                <const value="1.9271332243561041" />
                <segment_id />
              </add>
              <time />
            </sub>
          </add>
        </div>
      </add>
    </mul>
  </horizontal>
  <vertical>
    <add>
      <add>
        <sin>
          <sub>
            <pi />
            <adf />
          </sub>
        </sin>
        <div>
          <adf />
          <pi />
        </div>
      </add>
      <sin>
        <sub>
          <mul>
            <time />
            <sin>
              <mul>
                <div>
                  <const value="1.6256104344129014" />
                  <segment_id />
                </div>
                <sub>
                  <time />
                  <segment_id />
                </sub>
              </mul>
            </sin>
          </mul>
          <cos>
            <segment_id />
          </cos>
        </sub>
      </sin>
    </add>
  </vertical>
</genome>
