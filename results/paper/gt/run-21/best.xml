<?xml version="1.0" encoding="UTF-8"?>
<genome version="2">
  <lrf orientation="59" range="57" threshold="117" />
  <horizontal>
    <sub>
      <sin>
        <pi />
      </sin>
      <sub>
        <sub>
          <sin>
            <cos>
              <sub>
                <segment_id />
                <add>
                  <time />
                  <const value="1.8359190041364193" />
                </add>
              </sub>
            </cos>
          </sin>
          <sub>
            <const value="0.07974833322920238" />
            <sin>
              <pi />
            </sin>
          </sub>
        </sub>
        <sub>
          <const value="0.07974833322920238" />
          <sin>
            <pi />
          </sin>
        </sub>
      </sub>
    </sub>
  </horizontal>
  <vertical>
    <sub>
      <cos>
        <add>
          <sub>
            <segment_id />
            <time />
          </sub>
          <sin>
            <cos>
              <div>
                <const value="0.48470086053435524" />
                <segment_id />
              </div>
            </cos>
          </sin>
        </add>
      </cos>
      <mul>
        <lrf />
        <mul>
          <cos>
            <segment_id />
          </cos>
          <sin>
            <sub>
              <div>
                <lrf />
                <lrf />
              </div>
              <cos>
                <sub>
                  <segment_id />
                  <time />
                </sub>
              </cos>
            </sub>
          </sin>
        </mul>
      </mul>
    </sub>
  </vertical>
</genome>
