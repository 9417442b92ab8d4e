<?xml version="1.0" encoding="UTF-8"?>
<genome version="2">
  <lrf orientation="68" range="97" threshold="31" />
  <horizontal>
    <div>
      <sin>
        <sub>
          <sin>
            <time />
          </sin>
          <sin>
            <div>
              <sin>
                <cos>
                  <segment_id />
                </cos>
              </sin>
              <add>
                <add>
                  <pi />
                  <sub>
                    <sin>
                      <time />
                    </sin>
                    <add>
                      <cos>
                        <sin>
                          <segment_id />
                        </sin>
                      </cos>
                      <pi />
                    </add>
                  </sub>
                </add>
                <sub>
                  <pi />
                  <const value="1.2663569656059397" />
                </sub>
              </add>
            </div>
          </sin>
        </sub>
      </sin>
      <add>
        <segment_id />
        <const value="1.7939984005330571" />
      </add>
    </div>
  </horizontal>
  <vertical>
    <sin>
      <sub>
        <div>
          <pi />
          <segment_id />
        </div>
        <sub>
          <mul>
            <segment_id />
            <segment_id />
          </mul>
          <sub>
            <div>
              <const value="0.2828921675629146" />
              <segment_id />
            </div>
            <add>
              <pi />
              <time />
            </add>
          </sub>
        </sub>
      </sub>
    </sin>
  </vertical>
</genome>
