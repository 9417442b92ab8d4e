<?xml version="1.0" encoding="UTF-8"?>
<genome version="2">
  <lrf orientation="70" range="158" threshold="172" />
  <horizontal>
    <sub>
      <sub>
        <time />
        <time />
      </sub>
      <sub>
        <segment_id />
        <sub>
          <segment_id />
          <cos>
            <sub>
              <sin>
                <const value="1.8059646603445423" />
              </sin>
              <add>
                <add>
                  <time />
                  <sin>
                    <const value="1.8059646603445423" />
                  </sin>
                </add>
                <sub>
                  <segment_id />
                  <cos>
                    <sin>
                      <time />
                    </sin>
                  </cos>
                </sub>
              </add>
            </sub>
          </cos>
        </sub>
      </sub>
    </sub>
  </horizontal>
  <vertical>
    <adf />
  </vertical>
</genome>
