<?xml version="1.0" encoding="UTF-8"?>
<genome version="2">
  <lrf orientation="81" range="223" threshold="244" />
  <horizontal>
    <sub>
      <div>
        <div>
          <mul>
            <mul>
              <div>
                <sub>
                  <const value="0.3630153686511739" />
                  <const value="0.8244911919508833" />
                </sub>
                <cos>
                  <cos>
                    <add>
                      <segment_id />
                      <time />
                    </add>
                  </cos>
                </cos>
              </div>
              <const value="1.1196661463586197" />
            </mul>
            <add>
              <segment_id />
              <time />
            </add>
          </mul>
          <cos>
            <add>
              <segment_id />
              <time />
            </add>
          </cos>
        </div>
        <cos>
          <cos>
            <add>
              <segment_id />
              <time />
            </add>
          </cos>
        </cos>
      </div>
      <mul>
        <lrf />
        <mul>
          <lrf />
          <mul>
            <sub>
              <sub>
                <sub>
                  <mul>
                    <mul>
                      <pi />
                      <pi />
                    </mul>
                    <sin>
                      <sin>
                        <div>
                          <lrf />
                          <const value="1.195165055054863" />
                        </div>
                      </sin>
                    </sin>
                  </mul>
                  <pi />
                </sub>
                <sub>
                  <lrf />
                  <pi />
                </sub>
              </sub>
              <sin>
                <mul>
                  <pi />
                  <segment_id />
                </mul>
              </sin>
            </sub>
            <sin>
              <sin>
                <mul>
                  <const value="1.1484465819942924" />
                  <lrf />
                </mul>
              </sin>
            </sin>
          </mul>
        </mul>
      </mul>
    </sub>
  </horizontal>
  <vertical>
    <add>
      <sub>
        <time />
        <div>
          <mul>
            <segment_id />
            <adf />
          </mul>
          <div>
            <const value="0.1885788787623892" />
            <add>
              <add>
                <pi />
                <cos>
                  <adf />
                </cos>
              </add>
              <const value="0.6616856005222089" />
            </add>
          </div>
        </div>
      </sub>
      <mul>
        <lrf />
        <mul>
          <mul>
            <lrf />
            <pi />
          </mul>
          <add>
            <adf />
            <add>
              <add>
                <lrf />
                <pi />
              </add>
              <sub>
                <adf />
                <sub>
                  <mul>
                    <segment_id />
                    <sin>
                      <time />
                    </sin>
                  </mul>
                  <time />
                </sub>
              </sub>
            </add>
          </add>
        </mul>
      </mul>
    </add>
  </vertical>
</genome>
