<?xml version="1.0" encoding="UTF-8"?>
<genome version="2">
  <lrf orientation="164" range="24" threshold="138" />
  <horizontal>
    <sin>
      <sub>
        <add>
          <sub>
            <sin>
              <div>
                <sub>
                  <mul>
                    <const value="0.3449907616631849" />
                    <pi />
                  </mul>
                  <const value="1.9135103223181849" />
                </sub>
                <const value="0.11627548395982257" />
              </div>
            </sin>
            <cos>
              <div>
                <const value="1.1091318395633398" />
                <const value="1.0459947488053019" />
              </div>
            </cos>
          </sub>
          <sub>
            <sin>
              <pi />
            </sin>
            <add>
              <segment_id />
              <time />
            </add>
          </sub>
        </add>
        <div>
          <add>
            <pi />
            <segment_id />
          </add>
          <sub>
            <mul>
              <time />
              <const value="0.9030028439326192" />
            </mul>
            <add>
              <pi />
              <segment_id />
            </add>
          </sub>
        </div>
      </sub>
    </sin>
  </horizontal>
  <vertical>
    <sin>
      <sub>
        <sub>
          <cos>
            <pi />
          </cos>
          <sub>
            <mul>
              <sin>
                <cos>
                  <div>
                    <pi />
                    <div>
                      <cos>
                        <segment_id />
                      </cos>
                      <pi />
                    </div>
                  </div>
                </cos>
              </sin>
              <cos>
                <mul>
                  <adf />
                  <pi />
                </mul>
              </cos>
            </mul>
            <adf />
          </sub>
        </sub>
        <cos>
          <pi />
        </cos>
      </sub>
    </sin>
  </vertical>
</genome>
