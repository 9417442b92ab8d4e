<?xml version="1.0" encoding="UTF-8"?>
<genome version="2">
  <lrf orientation="135" range="80" threshold="130" />
  <horizontal>
    <add>
      <sub>
        <div>
          <cos>
            <segment_id />
          </cos>
          <sub>
            <time />
            <time />
          </sub>
        </div>
        <cos>
          <sub>
            <add>
              <time />
              <segment_id />
            </add>
            <add>
              <cos>
                <sub>
                  <div>
                    <pi />
                    <time />
                  </div>
                  <const value="1.5347993655475771" />
                </sub>
              </cos>
              <const value="1.242810387412864" />
            </add>
          </sub>
        </cos>
      </sub>
      <mul>
        <lrf />
        <div>
          <segment_id />
          <div>
            <add>
              <sin>
                <const value="0.7107701559053476" />
              </sin>
              <div>
                <const value="1.5511149854215829" />
                <const value="1.3165985813732437" />
              </div>
            </add>
            <sin>
              <div>
                <sub>
                  <const value="1.4149879592661574" />
                  <pi />
                </sub>
                <mul>
                  <sin>
                    <div>
                      <sub>
                        <time />
                        <segment_id />
                      </sub>
                      <pi />
                    </div>
                  </sin>
                  <lrf />
                </mul>
              </div>
            </sin>
          </div>
        </div>
      </mul>
    </add>
  </horizontal>
  <vertical>
    <add>
      <add>
        <mul>
          <add>
            <mul>
              <div>
                <time />
                <sub>
                  <sin>
                    <adf />
                  </sin>
                  <sub>
                    <const value="0.6419850480282434" />
                    <adf />
                  </sub>
                </sub>
              </div>
              <time />
            </mul>
            <const value="0.08437475161815611" />
          </add>
          <const value="0.15904949521476253" />
        </mul>
        <sub>
          <time />
          <mul>
            <const value="0.7506606145915233" />
            <const value="1.0281030798804773" />
          </mul>
        </sub>
      </add>
      <mul>
        <lrf />
        <div>
          <lrf />
          <sub>
            <div>
              <sub>
                <add>
                  <sub>
                    <adf />
                    <mul>
                      <cos>
                        <const value="1.9066128309795094" />
                      </cos>
                      <add>
                        <adf />
                        <segment_id />
                      </add>
                    </mul>
                  </sub>
                  <pi />
                </add>
                <segment_id />
              </sub>
              <pi />
            </div>
            <div>
              <lrf />
              <div>
                <pi />
                <lrf />
              </div>
            </div>
          </sub>
        </div>
      </mul>
    </add>
  </vertical>
</genome>
