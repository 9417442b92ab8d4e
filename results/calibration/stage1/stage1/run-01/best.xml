<?xml version="1.0" encoding="UTF-8"?>
<genome version="2">
  <lrf orientation="53" range="173" threshold="231" />
  <horizontal>
    <sub>
      <sin>
        <sub>
          <segment_id />
          <add>
            <sub>
              <sub>
                <cos>
                  <sin>
                    <const value="1.8200111786423459" />
                  </sin>
                </cos>
                <sub>
                  <pi />
                  <pi />
                </sub>
              </sub>
              <div>
                <cos>
                  <sin>
                    <const value="1.8200111786423459" />
                  </sin>
                </cos>
                <pi />
              </div>
            </sub>
            <time />
          </add>
        </sub>
      </sin>
      <sub>
        <pi />
        <pi />
      </sub>
    </sub>
  </horizontal>
  <vertical>
    <sin>
      <adf />
    </sin>
  </vertical>
</genome>
