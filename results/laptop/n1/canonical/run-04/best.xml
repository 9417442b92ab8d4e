<?xml version="1.0" encoding="UTF-8"?>
<genome version="1">
  <lrf orientation="186" range="58" threshold="66" />
  <horizontal>
    <add>
      <mul>
        <cos>
          <sin>
            <mul>
              <pi />
              <time />
            </mul>
          </sin>
        </cos>
        <sub>
          <sin>
            <cos>
              <time />
            </cos>
          </sin>
          <sin>
            <add>
              <time />
              <time />
            </add>
          </sin>
        </sub>
      </mul>
      <div>
        <div>
          <sub>
            <sin>
              <lrf />
            </sin>
            <sub>
              <segment_id />
              <time />
            </sub>
          </sub>
          <cos>
            <add>
              <time />
              <segment_id />
            </add>
          </cos>
        </div>
        <sub>
          <cos>
            <sub>
              <lrf />
              <segment_id />
            </sub>
          </cos>
          <cos>
            <sin>
              <time />
            </sin>
          </cos>
        </sub>
      </div>
    </add>
  </horizontal>
  <vertical>
    <div>
      <sub>
        <sin>
          <sub>
            <sub>
              <pi />
              <time />
            </sub>
            <sin>
              <time />
            </sin>
          </sub>
        </sin>
        <add>
          <add>
            <sub>
              <segment_id />
              <pi />
            </sub>
            <add>
              <time />
              <const value="1.5485296928239591" />
            </add>
          </add>
          <add>
            <sub>
              <segment_id />
              <time />
            </sub>
            <add>
              <time />
              <adf />
            </add>
          </add>
        </add>
      </sub>
      <sin>
        <mul>
          <add>
            <sin>
              <time />
            </sin>
            <mul>
              <adf />
              <time />
            </mul>
          </add>
          <add>
            <sub>
              <adf />
              <lrf />
            </sub>
            <add>
              <adf />
              <lrf />
            </add>
          </add>
        </mul>
      </sin>
    </div>
  </vertical>
</genome>
