<?xml version="1.0" encoding="UTF-8"?>
<genome version="2">
  <lrf orientation="132" range="51" threshold="117" />
  <horizontal>
    <sin>
      <add>
        <sub>
          <sub>
            <cos>
              <sin>
                <div>
                  <sin>
                    <add>
                      <sub>
                        <sub>
                          <lrf />
                          <lrf />
                        </sub>
                        <sub>
                          <pi />
                          <pi />
                        </sub>
                      </sub>
                      <add>
                        <sub>
                          <segment_id />
                          <time />
                        </sub>
                        <add>
                          <lrf />
                          <lrf />
                        </add>
                      </add>
                    </add>
                  </sin>
                  <segment_id />
                </div>
              </sin>
            </cos>
            <lrf />
          </sub>
          <sub>
            <pi />
            <pi />
          </sub>
        </sub>
        <add>
          <sub>
            <segment_id />
            <time />
          </sub>
          <add>
            <lrf />
            <lrf />
          </add>
        </add>
      </add>
    </sin>
  </horizontal>
  <vertical>
    <sin>
      <add>
        <adf />
        <pi />
      </add>
    </sin>
  </vertical>
</genome>
