<?xml version="1.0" encoding="UTF-8"?>
<genome version="2">
  <lrf orientation="5" range="236" threshold="196" />
  <horizontal>
    <sub>
      <div>
        <cos>
          <div>
            <time />
            <const value="0.6582540347145609" />
          </div>
        </cos>
        <cos>
          <pi />
        </cos>
      </div>
      <mul>
        <div>
          <div>
            <time />
            <const value="0.6582540347145609" />
          </div>
          <cos>
            <const value="0.33953226983518103" />
          </cos>
        </div>
        <sub>
          <mul>
            <segment_id />
            <segment_id />
          </mul>
          <mul>
            <mul>
              <time />
              <pi />
            </mul>
            <cos>
              <add>
                <sub>
                  <time />
                  <segment_id />
                </sub>
                <pi />
              </add>
            </cos>
          </mul>
        </sub>
      </mul>
    </sub>
  </horizontal>
  <vertical>
    <adf />
  </vertical>
</genome>
