<?xml version="1.0" encoding="UTF-8"?>
<genome version="2">
  <lrf orientation="107" range="183" threshold="2" />
  <horizontal>
    <div>
      <time />
      <sin>
        <mul>
          <sin>
            <sin>
              <sub>
                <time />
                <segment_id />
              </sub>
            </sin>
          </sin>
          <mul>
            <mul>
              <sin>
                <cos>
                  <sub>
                    <const value="1.1199019802335046" />
                    <const value="1.5490502185661823" />
                  </sub>
                </cos>
              </sin>
              <add>
                <pi />
                <sub>
                  <const value="1.1199019802335046" />
                  <const value="1.5490502185661823" />
                </sub>
              </add>
            </mul>
            <const value="0.17650221367482" />
          </mul>
        </mul>
      </sin>
    </div>
  </horizontal>
  <vertical>
    <adf />
  </vertical>
</genome>
