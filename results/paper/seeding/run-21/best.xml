<?xml version="1.0" encoding="UTF-8"?>
<genome version="2">
  <lrf orientation="105" range="236" threshold="27" />
  <horizontal>
    <sub>
      <sin>
        <div>
          <const value="0.28653460565073563" />
          <div>
            <const value="0.28653460565073563" />
            <pi />
          </div>
        </div>
      </sin>
      <sub>
        <const value="0.07974833322920238" />
        <sin>
          <pi />
        </sin>
      </sub>
    </sub>
  </horizontal>
  <vertical>
    <cos>
      <add>
        <sub>
          <segment_id />
          <time />
        </sub>
        <sin>
          <cos>
            <sub>
              <add>
                <cos>
                  <sin>
                    <mul>
                      <pi />
                      <const value="0.9916080990292635" />
                    </mul>
                  </sin>
                </cos>
                <sin>
                  <cos>
                    <div>
                      <const value="0.48470086053435524" />
                      <segment_id />
                    </div>
                  </cos>
                </sin>
              </add>
              <sub>
                <segment_id />
                <segment_id />
              </sub>
            </sub>
          </cos>
        </sin>
      </add>
    </cos>
  </vertical>
</genome>
