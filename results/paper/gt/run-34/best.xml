<?xml version="1.0" encoding="UTF-8"?>
<genome version="2">
  <lrf orientation="162" range="196" threshold="64" />
  <horizontal>
    <sub>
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
      <mul>
        <lrf />
        <div>
          <lrf />
          <mul>
            <add>
              <const value="0.9075969915586695" />
              <lrf />
            </add>
            <div>
              <pi />
              <add>
                <lrf />
                <sin>
                  <div>
                    <cos>
                      <lrf />
                    </cos>
                    <div>
                      <mul>
                        <pi />
                        <cos>
                          <time />
                        </cos>
                      </mul>
                      <mul>
                        <const value="0.9552430440670749" />
                        <const value="1.6765915792240664" />
                      </mul>
                    </div>
                  </div>
                </sin>
              </add>
            </div>
          </mul>
        </div>
      </mul>
    </sub>
  </horizontal>
  <vertical>
    <adf />
  </vertical>
</genome>
