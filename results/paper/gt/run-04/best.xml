<?xml version="1.0" encoding="UTF-8"?>
<genome version="2">
  <lrf orientation="238" range="190" threshold="59" />
  <horizontal>
    <sub>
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
        <sin>
          <cos>
            <segment_id />
          </cos>
        </sin>
      </sub>
      <segment_id />
    </sub>
  </horizontal>
  <vertical>
    <sub>
      <pi />
      <sub>
        <sub>
          <sin>
            <sub>
              <sub>
                <cos>
                  <adf />
                </cos>
                <adf />
              </sub>
              <div>
                <segment_id />
                <time />
              </div>
            </sub>
          </sin>
          <sub>
            <add>
              <add>
                <time />
                <sub>
                  <time />
                  <const value="0.6460236420545871" />
                </sub>
              </add>
              <adf />
            </add>
            <cos>
              <sin>
                <time />
              </sin>
            </cos>
          </sub>
        </sub>
        <add>
          <cos>
            <sub>
              <pi />
              <cos>
                <segment_id />
              </cos>
            </sub>
          </cos>
          <segment_id />
        </add>
      </sub>
    </sub>
  </vertical>
</genome>
