<?xml version="1.0" encoding="UTF-8"?>
<genome version="2">
  <lrf orientation="5" range="60" threshold="164" />
  <horizontal>
    <sub>
      <div>
        <const value="0.7510305559283019" />
        <sub>
          <div>
            <cos>
              <div>
                <add>
                  <time />
                  <pi />
                </add>
                <mul>
                  <time />
                  <pi />
                </mul>
              </div>
            </cos>
            <sin>
              <add>
                <sin>
                  <pi />
                </sin>
                <add>
                  <segment_id />
                  <time />
                </add>
              </add>
            </sin>
          </div>
          <div>
            <sin>
              <add>
                <pi />
                <const value="0.6066989477242639" />
              </add>
            </sin>
            <sin>
              <sub>
                <const value="1.6309501458540598" />
                <pi />
              </sub>
            </sin>
          </div>
        </sub>
      </div>
      <const value="1.3254756758003707" />
    </sub>
  </horizontal>
  <vertical>
    <sub>
      <div>
        <mul>
          <cos>
            <time />
          </cos>
          <div>
            <const value="1.1512086795607401" />
            <time />
          </div>
        </mul>
        <const value="0.4839029005661599" />
      </div>
      <adf />
    </sub>
  </vertical>
</genome>
