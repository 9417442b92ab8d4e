<?xml version="1.0" encoding="UTF-8"?>
<genome version="2">
  <lrf orientation="137" range="132" threshold="205" />
  <horizontal>
    <sub>
      <sub>
        <div>
          <sub>
            <cos>
              <sin>
                <pi />
              </sin>
            </cos>
            <add>
              <div>
                <pi />
                <time />
              </div>
              <sub>
                <time />
                <time />
              </sub>
            </add>
          </sub>
          <add>
            <mul>
              <pi />
              <mul>
                <const value="0.1300914512330409" />
                <div>
                  <pi />
                  <time />
                </div>
              </mul>
            </mul>
            <sin>
              <add>
                <time />
                <segment_id />
              </add>
            </sin>
          </add>
        </div>
        <sin>
          <mul>
            <sin>
              <div>
                <pi />
                <time />
              </div>
            </sin>
            <pi />
          </mul>
        </sin>
      </sub>
      <mul>
        <lrf />
        <sub>
          <lrf />
          <mul>
            <mul>
              <div>
                <sin>
                  <cos>
                    <lrf />
                  </cos>
                </sin>
                <div>
                  <sub>
                    <time />
                    <pi />
                  </sub>
                  <add>
                    <lrf />
                    <pi />
                  </add>
                </div>
              </div>
              <div>
                <add>
                  <lrf />
                  <sub>
                    <pi />
                    <sub>
                      <lrf />
                      <lrf />
                    </sub>
                  </sub>
                </add>
                <cos>
                  <div>
                    <segment_id />
                    <time />
                  </div>
                </cos>
              </div>
            </mul>
            <cos>
              <add>
                <cos>
                  <add>
                    <time />
                    <const value="0.9001269789784845" />
                  </add>
                </cos>
                <segment_id />
              </add>
            </cos>
          </mul>
        </sub>
      </mul>
    </sub>
  </horizontal>
  <vertical>
    <sub>
      <sub>
        <mul>
          <pi />
          <adf />
        </mul>
        <mul>
          <mul>
            <pi />
            <adf />
          </mul>
          <const value="1.8727200614514812" />
        </mul>
      </sub>
      <mul>
        <lrf />
        <mul>
          <adf />
          <add>
            <add>
              <const value="1.827409227160639" />
              <time />
            </add>
            <add>
              <sub>
                <const value="1.05412080994601" />
                <pi />
              </sub>
              <adf />
            </add>
          </add>
        </mul>
      </mul>
    </sub>
  </vertical>
</genome>
