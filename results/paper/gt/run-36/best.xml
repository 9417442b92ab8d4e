<?xml version="1.0" encoding="UTF-8"?>
<genome version="2">
  <lrf orientation="0" range="111" threshold="136" />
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
        <lrf />
        <sub>
          <div>
            <pi />
            <pi />
          </div>
          <div>
            <div>
              <segment_id />
              <div>
                <segment_id />
                <cos>
                  <sub>
                    <time />
                    <lrf />
                  </sub>
                </cos>
              </div>
            </div>
            <segment_id />
          </div>
        </sub>
      </mul>
    </sub>
  </horizontal>
  <vertical>
    <sub>
      <mul>
        <sub>
          <cos>
            <adf />
          </cos>
          <pi />
        </sub>
        <adf />
      </mul>
      <mul>
        <lrf />
        <add>
          <segment_id />
          <sub>
            <mul>
              <sin>
                <lrf />
              </sin>
              <adf />
            </mul>
            <pi />
          </sub>
        </add>
      </mul>
    </sub>
  </vertical>
</genome>
