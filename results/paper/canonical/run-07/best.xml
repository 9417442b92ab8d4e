<?xml version="1.0" encoding="UTF-8"?>
<genome version="2">
  <lrf orientation="193" range="251" threshold="7" />
  <horizontal>
    <sin>
      <cos>
        <add>
          <time />
          <segment_id />
        </add>
      </cos>
    </sin>
  </horizontal>
  <vertical>
    <cos>
      <add>
        <add>
          <mul>
            <sub>
              <sin>
                <sin>
                  <add>
                    <time />
                    <sub>
                      <add>
                        <cos>
                          <const value="0.6296820692058951" />
                        </cos>
                        <sin>
                          <add>
                            <cos>
                              <const value="0.6296820692058951" />
                            </cos>
                            <segment_id />
                          </add>
                        </sin>
                      </add>
                      <mul>
                        <pi />
                        <adf />
                      </mul>
                    </sub>
                  </add>
                </sin>
              </sin>
              <add>
                <div>
                  <lrf />
                  <const value="0.16280230112822447" />
                </div>
                <time />
              </add>
            </sub>
            <sin>
              <pi />
            </sin>
          </mul>
          <segment_id />
        </add>
        <time />
      </add>
    </cos>
  </vertical>
</genome>
