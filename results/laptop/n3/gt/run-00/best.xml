<?xml version="1.0" encoding="UTF-8"?>
<genome version="1">
  <lrf orientation="128" range="162" threshold="243" />
  <horizontal>
    <sub>
      <add>
        <add>
          <cos>
            <add>
              <time />
              <pi />
            </add>
          </cos>
          <div>
            <cos>
              <time />
            </cos>
            <sub>
              <sub>
                <const value="1.2199735585874405" />
                <segment_id />
              </sub>
              <sub>
                <time />
                <const value="1.1879802361839333" />
              </sub>
            </sub>
          </div>
        </add>
        <add>
          <mul>
            <sin>
              <time />
            </sin>
            <add>
              <segment_id />
              <time />
            </add>
          </mul>
          <cos>
            <mul>
              <pi />
              <segment_id />
            </mul>
          </cos>
        </add>
      </add>
      <add>
        <mul>
          <pi />
          <const value="1.4077230018834925" />
        </mul>
        <div>
          <mul>
            <sin>
              <div>
                <const value="1.5212514353374402" />
                <time />
              </div>
            </sin>
            <add>
              <sin>
                <const value="0.5123162658595357" />
              </sin>
              <div>
                <add>
                  <segment_id />
                  <time />
                </add>
                <add>
                  <const value="1.086559089907246" />
                  <pi />
                </add>
              </div>
            </add>
          </mul>
          <div>
            <div>
              <cos>
                <pi />
              </cos>
              <sub>
                <const value="1.7482023454285858" />
                <const value="0.30829572390524684" />
              </sub>
            </div>
            <sin>
              <add>
                <segment_id />
                <pi />
              </add>
            </sin>
          </div>
        </div>
      </add>
    </sub>
  </horizontal>
  <vertical>
    <mul>
      <div>
        <mul>
          <time />
          <sin>
            <time />
          </sin>
        </mul>
        <sin>
          <sin>
            <div>
              <div>
                <segment_id />
                <time />
              </div>
              <time />
            </div>
          </sin>
        </sin>
      </div>
      <segment_id />
    </mul>
  </vertical>
</genome>
