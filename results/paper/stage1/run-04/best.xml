<?xml version="1.0" encoding="UTF-8"?>
<genome version="2">
  <lrf orientation="41" range="103" threshold="70" />
  <horizontal>
    <sub>
      <add>
        <add>
          <cos>
            <pi />
          </cos>
          <sub>
            <div>
              <sub>
                <const value="0.13593812838864183" />
                <mul>
                  <time />
                  <time />
                </mul>
              </sub>
              <cos>
                <sub>
                  <time />
                  <segment_id />
                </sub>
              </cos>
            </div>
            <pi />
          </sub>
        </add>
        <sin>
          <sub>
            <pi />
            <const value="1.0542238578567984" />
          </sub>
        </sin>
      </add>
      <cos>
        <time />
      </cos>
    </sub>
  </horizontal>
  <vertical>
    <sub>
      <mul>
        <pi />
        <cos>
          <mul>
            <segment_id />
            <mul>
              <const value="0.5666762406368626" />
              <add>
                <cos>
                  <sin>
                    <add>
                      <const value="1.789441351765005" />
                      <cos>
                        <cos>
                          <adf />
                        </cos>
                      </cos>
                    </add>
                  </sin>
                </cos>
                <sub>
                  <time />
                  <segment_id />
                </sub>
              </add>
            </mul>
          </mul>
        </cos>
      </mul>
      <adf />
    </sub>
  </vertical>
</genome>
