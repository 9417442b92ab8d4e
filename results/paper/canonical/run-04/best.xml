<?xml version="1.0" encoding="UTF-8"?>
<genome version="2">
  <lrf orientation="112" range="131" threshold="253" />
  <horizontal>
    <div>
      <mul>
        <cos>
          <add>
            <add>
              <segment_id />
              <time />
            </add>
            <div>
              <pi />
              <div>
                <time />
                <lrf />
              </div>
            </div>
          </add>
        </cos>
        <sub>
          <cos>
            <time />
          </cos>
          <mul>
            <time />
            <div>
              <time />
              <lrf />
            </div>
          </mul>
        </sub>
      </mul>
      <div>
        <add>
          <sin>
            <mul>
              <time />
              <segment_id />
            </mul>
          </sin>
          <mul>
            <add>
              <segment_id />
              <segment_id />
            </add>
            <sub>
              <time />
              <segment_id />
            </sub>
          </mul>
        </add>
        <mul>
          <div>
            <div>
              <lrf />
              <time />
            </div>
            <div>
              <pi />
              <const value="1.9337916513494198" />
            </div>
          </div>
          <sub>
            <lrf />
            <time />
          </sub>
        </mul>
      </div>
    </div>
  </horizontal>
  <vertical>
    <sub>
      <cos>
        <time />
      </cos>
      <sub>
        <cos>
          <sub>
            <sin>
              <sub>
                <add>
                  <cos>
                    <sub>
                      <sin>
                        <const value="1.7197806348817661" />
                      </sin>
                      <mul>
                        <time />
                        <lrf />
                      </mul>
                    </sub>
                  </cos>
                  <const value="0.9651012368133376" />
                </add>
                <mul>
                  <sub>
                    <lrf />
                    <adf />
                  </sub>
                  <pi />
                </mul>
              </sub>
            </sin>
            <sub>
              <lrf />
              <adf />
            </sub>
          </sub>
        </cos>
        <mul>
          <sub>
            <lrf />
            <adf />
          </sub>
          <pi />
        </mul>
      </sub>
    </sub>
  </vertical>
</genome>
