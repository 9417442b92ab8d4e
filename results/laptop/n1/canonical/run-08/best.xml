<?xml version="1.0" encoding="UTF-8"?>
<genome version="1">
  <lrf orientation="204" range="203" threshold="9" />
  <horizontal>
    <add>
      <mul>
        <add>
          <div>
            <sin>
              <lrf />
            </sin>
            <sin>
              <segment_id />
            </sin>
          </div>
          <cos>
            <cos>
              <time />
            </cos>
          </cos>
        </add>
        <sin>
          <sub>
            <sub>
              <pi />
              <pi />
            </sub>
            <sin>
              <segment_id />
            </sin>
          </sub>
        </sin>
      </mul>
      <cos>
        <time />
      </cos>
    </add>
  </horizontal>
  <vertical>
    <cos>
      <add>
        <mul>
          <mul>
            <div>
              <const value="1.2649691526350797" />
              <pi />
            </div>
            <mul>
              <time />
              <const value="0.4145936277938804" />
            </mul>
          </mul>
          <mul>
            <sin>
              <pi />
            </sin>
            <sub>
              <const value="0.9183892668586446" />
              <adf />
            </sub>
          </mul>
        </mul>
        <sub>
          <sub>
            <sub>
              <time />
              <pi />
            </sub>
            <sin>
              <segment_id />
            </sin>
          </sub>
          <mul>
            <mul>
              <time />
              <lrf />
            </mul>
            <sin>
              <time />
            </sin>
          </mul>
        </sub>
      </add>
    </cos>
  </vertical>
</genome>
