<?xml version="1.0" encoding="UTF-8"?>
<genome version="2">
  <lrf orientation="194" range="168" threshold="75" />
  <horizontal>
    <sub>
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
            <add>
              <pi />
              <sub>
                <const value="1.1199019802335046" />
                <const value="1.5490502185661823" />
              </sub>
            </add>
          </mul>
        </sin>
      </div>
      <mul>
        <lrf />
        <add>
          <sin>
            <lrf />
          </sin>
          <add>
            <pi />
            <cos>
              <div>
                <cos>
                  <cos>
                    <div>
                      <lrf />
                      <time />
                    </div>
                  </cos>
                </cos>
                <div>
                  <const value="1.242215535188851" />
                  <mul>
                    <segment_id />
                    <pi />
                  </mul>
                </div>
              </div>
            </cos>
          </add>
        </add>
      </mul>
    </sub>
  </horizontal>
  <vertical>
    <sub>
      <mul>
        <adf />
        <sub>
          <time />
          <mul>
            <adf />
            <sub>
              <segment_id />
              <segment_id />
            </sub>
          </mul>
        </sub>
      </mul>
      <mul>
        <lrf />
        <add>
          <div>
            <lrf />
            <segment_id />
          </div>
          <sub>
            <segment_id />
            <mul>
              <lrf />
              <add>
                <time />
                <add>
                  <time />
                  <lrf />
                </add>
              </add>
            </mul>
          </sub>
        </add>
      </mul>
    </sub>
  </vertical>
</genome>
