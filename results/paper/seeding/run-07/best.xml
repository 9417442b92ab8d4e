<?xml version="1.0" encoding="UTF-8"?>
<genome version="2">
  <lrf orientation="143" range="241" threshold="182" />
  <horizontal>
    <sin>
      <sub>
        <sub>
          <segment_id />
          <time />
        </sub>
        <sub>
          <pi />
          <cos>
            <sin>
              <sub>
                <sub>
                  <segment_id />
                  <sin>
                    <sub>
                      <pi />
                      <time />
                    </sub>
                  </sin>
                </sub>
                <add>
                  <time />
                  <segment_id />
                </add>
              </sub>
            </sin>
          </cos>
        </sub>
      </sub>
    </sin>
  </horizontal>
  <vertical>
    <sub>
      <div>
        <sin>
          <adf />
        </sin>
        <pi />
      </div>
      <sin>
        <sub>
          <div>
            <adf />
            <time />
          </div>
          <sin>
            <sin>
              <adf />
            </sin>
          </sin>
        </sub>
      </sin>
    </sub>
  </vertical>
</genome>
