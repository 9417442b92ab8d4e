<?xml version="1.0" encoding="UTF-8"?>
<genome version="1">
  <lrf orientation="128" range="41" threshold="111" />
  <horizontal>
    <sin>
      <add>
        <sin>
          <div>
            <cos>
              <segment_id />
            </cos>
            <sin>
              <pi />
            </sin>
          </div>
        </sin>
        <div>
          <add>
            <add>
              <const value="1.9009461488226898" />
              <segment_id />
            </add>
            <add>
              <const value="1.9009461488226898" />
              <segment_id />
            </add>
          </add>
          <sin>
            <add>
              <sub>
                <segment_id />
                <lrf />
              </sub>
              <div>
                <time />
                <const value="1.8183604524674843" />
              </div>
            </add>
          </sin>
        </div>
      </add>
    </sin>
  </horizontal>
  <vertical>
    <sin>
      <mul>
        <add>
          <sub>
            <sin>
              <segment_id />
            </sin>
            <sin>
              <pi />
            </sin>
          </sub>
          <sub>
            <sin>
              <pi />
            </sin>
            <sub>
              <sin>
                <pi />
              </sin>
              <add>
                <sub>
                  <mul>
                    <lrf />
                    <segment_id />
                  </mul>
                  <add>
                    <pi />
                    <time />
                  </add>
                </sub>
                <cos>
                  <sub>
                    <cos>
                      <pi />
                    </cos>
                    <pi />
                  </sub>
                </cos>
              </add>
            </sub>
          </sub>
        </add>
        <sin>
          <cos>
            <cos>
              <pi />
            </cos>
          </cos>
        </sin>
      </mul>
    </sin>
  </vertical>
</genome>
