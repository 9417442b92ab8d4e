<?xml version="1.0" encoding="UTF-8"?>
<genome version="1">
  <lrf orientation="51" range="133" threshold="38" />
  <horizontal>
    <add>
      <sub>
        <cos>
          <div>
            <sin>
              <segment_id />
            </sin>
            <div>
              <pi />
              <const value="1.9663158759933386" />
            </div>
          </div>
        </cos>
        <mul>
          <sub>
            <sub>
              <lrf />
              <const value="1.2799841007824304" />
            </sub>
            <cos>
              <pi />
            </cos>
          </sub>
          <sub>
            <mul>
              <segment_id />
              <time />
            </mul>
            <add>
              <segment_id />
              <segment_id />
            </add>
          </sub>
        </mul>
      </sub>
      <add>
        <add>
          <cos>
            <sin>
              <const value="0.4531973828591713" />
            </sin>
          </cos>
          <sin>
            <add>
              <segment_id />
              <pi />
            </add>
          </sin>
        </add>
        <div>
          <sin>
            <sin>
              <segment_id />
            </sin>
          </sin>
          <div>
            <sin>
              <const value="0.26818048651202786" />
            </sin>
            <div>
              <pi />
              <time />
            </div>
          </div>
        </div>
      </add>
    </add>
  </horizontal>
  <vertical>
    <sub>
      <sub>
        <mul>
          <mul>
            <div>
              <adf />
              <segment_id />
            </div>
            <cos>
              <time />
            </cos>
          </mul>
          <mul>
            <cos>
              <time />
            </cos>
            <sub>
              <const value="1.080051971493761" />
              <lrf />
            </sub>
          </mul>
        </mul>
        <sin>
          <sub>
            <cos>
              <time />
            </cos>
            <mul>
              <time />
              <lrf />
            </mul>
          </sub>
        </sin>
      </sub>
      <sin>
        <div>
          <cos>
            <mul>
              <lrf />
              <lrf />
            </mul>
          </cos>
          <sin>
            <cos>
              <const value="1.524777928765052" />
            </cos>
          </sin>
        </div>
      </sin>
    </sub>
  </vertical>
</genome>
