<?xml version="1.0" encoding="UTF-8"?>
<genome version="1">
  <lrf orientation="19" range="40" threshold="51" />
  <horizontal>
    <add>
      <div>
        <div>
          <time />
          <cos>
            <const value="0.17002646820890588" />
          </cos>
        </div>
        <sin>
          <add>
            <segment_id />
            <time />
          </add>
        </sin>
      </div>
      <mul>
        <sub>
          <const value="0.8316743476302269" />
          <const value="1.9059250202829114" />
        </sub>
        <sub>
          <add>
            <div>
              <segment_id />
              <sub>
                <mul>
                  <const value="0.22407103815963159" />
                  <sin>
                    <time />
                  </sin>
                </mul>
                <cos>
                  <mul>
                    <pi />
                    <pi />
                  </mul>
                </cos>
              </sub>
            </div>
            <sin>
              <pi />
            </sin>
          </add>
          <cos>
            <div>
              <pi />
              <pi />
            </div>
          </cos>
        </sub>
      </mul>
    </add>
  </horizontal>
  <vertical>
    <sub>
      <add>
        <adf />
        <time />
      </add>
      <add>
        <add>
          <div>
            <const value="0.7161277368083427" />
            <segment_id />
          </div>
          <add>
            <pi />
            <lrf />
          </add>
        </add>
        <div>
          <const value="0.12748552141973457" />
          <const value="0.42050579431959334" />
        </div>
      </add>
    </sub>
  </vertical>
</genome>
