<?xml version="1.0" encoding="UTF-8"?>
<genome version="2">
  <lrf orientation="226" range="146" threshold="231" />
  <horizontal>
    <add>
      <sub>
        <cos>
          <sub>
            <sin>
              <lrf />
            </sin>
            <add>
              <segment_id />
              <time />
            </add>
          </sub>
        </cos>
        <div>
          <sub>
            <cos>
              <sub>
                <sin>
                  <lrf />
                </sin>
                <add>
                  <segment_id />
                  <time />
                </add>
              </sub>
            </cos>
            <div>
              <sin>
                <lrf />
              </sin>
              <sub>
                <add>
                  <sub>
                    <sin>
                      <cos>
                        <sub>
                          <sin>
                            <lrf />
                          </sin>
                          <add>
                            <segment_id />
                            <time />
                          </add>
                        </sub>
                      </cos>
                    </sin>
                    <lrf />
                  </sub>
                  <const value="1.0487721158791972" />
                </add>
                <cos>
                  <time />
                </cos>
              </sub>
            </div>
          </sub>
          <sub>
            <add>
              <time />
              <time />
            </add>
            <sin>
              <segment_id />
            </sin>
          </sub>
        </div>
      </sub>
      <sin>
        <cos>
          <cos>
            <const value="0.27716063884534736" />
          </cos>
        </cos>
      </sin>
    </add>
  </horizontal>
  <vertical>
    <add>
      <div>
        <adf />
        <const value="0.5713302187369151" />
      </div>
      <div>
        <adf />
        <const value="0.5713302187369151" />
      </div>
    </add>
  </vertical>
</genome>
