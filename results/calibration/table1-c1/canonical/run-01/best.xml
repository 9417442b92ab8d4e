<?xml version="1.0" encoding="UTF-8"?>
<genome version="2">
  <lrf orientation="22" range="227" threshold="21" />
  <horizontal>
    <sub>
      <sub>
        <mul>
          <const value="1.3368678247101038" />
          <segment_id />
        </mul>
        <div>
          <sub>
            <const value="0.7220988316536427" />
            <time />
          </sub>
          <mul>
            <const value="1.3368678247101038" />
            <sin>
              <sub>
                <mul>
                  <const value="1.3368678247101038" />
                  <segment_id />
                </mul>
                <sub>
                  <cos>
                    <const value="1.522413676176879" />
                  </cos>
                  <add>
                    <pi />
                    <time />
                  </add>
                </sub>
              </sub>
            </sin>
          </mul>
        </div>
      </sub>
      <sub>
        <sin>
          <sub>
            <const value="0.7220988316536427" />
            <time />
          </sub>
        </sin>
        <div>
          <sin>
            <cos>
              <const value="1.522413676176879" />
            </cos>
          </sin>
          <lrf />
        </div>
      </sub>
    </sub>
  </horizontal>
  <vertical>
    <add>
      <sub>
        <const value="1.1819628813726308" />
        <adf />
      </sub>
      <sub>
        <cos>
          <const value="0.5744220920416785" />
        </cos>
        <sub>
          <add>
            <sub>
              <sub>
                <sub>
                  <const value="1.1819628813726308" />
                  <adf />
                </sub>
                <sub>
                  <add>
                    <adf />
                    <add>
                      <cos>
                        <sin>
                          <pi />
                        </sin>
                      </cos>
                      <adf />
                    </add>
                  </add>
                  <add>
                    <sin>
                      <add>
                        <segment_id />
                        <adf />
                      </add>
                    </sin>
                    <add>
                      <cos>
                        <time />
                      </cos>
                      <sin>
                        <const value="0.8608373029087879" />
                      </sin>
                    </add>
                  </add>
                </sub>
              </sub>
              <segment_id />
            </sub>
            <sub>
              <cos>
                <const value="0.5744220920416785" />
              </cos>
              <cos>
                <lrf />
              </cos>
            </sub>
          </add>
          <sub>
            <sin>
              <const value="0.8608373029087879" />
            </sin>
            <div>
              <const value="0.9462476202409702" />
              <segment_id />
            </div>
          </sub>
        </sub>
      </sub>
    </add>
  </vertical>
</genome>
