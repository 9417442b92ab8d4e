<?xml version="1.0" encoding="UTF-8"?>
<genome version="2">
  <lrf orientation="165" range="17" threshold="129" />
  <horizontal>
    <sub>
      <mul>
        <const value="1.0099972799514187" />
        <cos>
          <sub>
            <segment_id />
            <time />
          </sub>
        </cos>
      </mul>
      <mul>
        <lrf />
        <div>
          <segment_id />
          <add>
            <sub>
              <cos>
                <mul>
                  <cos>
                    <add>
                      <sub>
                        <segment_id />
                        <time />
                      </sub>
                      <const value="1.0099972799514187" />
                    </add>
                  </cos>
                  <time />
                </mul>
              </cos>
              <time />
            </sub>
            <pi />
          </add>
        </div>
      </mul>
    </sub>
  </horizontal>
  <vertical>
    <sub>
      <sub>
        <sub>
          <add>
            <sin>
              <lrf />
            </sin>
            <adf />
          </add>
          <cos>
            <const value="1.5062041565895052" />
          </cos>
        </sub>
        <mul>
          <lrf />
          <mul>
            <mul>
              <lrf />
              <add>
                <add>
                  <segment_id />
                  <const value="0.8122059663674392" />
                </add>
                <div>
                  <add>
                    <add>
                      <sin>
                        <lrf />
                      </sin>
                      <adf />
                    </add>
                    <sin>
                      <mul>
                        <cos>
                          <adf />
                        </cos>
                        <const value="1.5062041565895052" />
                      </mul>
                    </sin>
                  </add>
                  <sin>
                    <mul>
                      <cos>
                        <adf />
                      </cos>
                      <const value="1.5062041565895052" />
                    </mul>
                  </sin>
                </div>
              </add>
            </mul>
            <sin>
              <time />
            </sin>
          </mul>
        </mul>
      </sub>
      <mul>
        <lrf />
        <mul>
          <mul>
            <lrf />
            <add>
              <add>
                <segment_id />
                <const value="0.8122059663674392" />
              </add>
              <sin>
                <mul>
                  <cos>
                    <adf />
                  </cos>
                  <const value="1.5062041565895052" />
                </mul>
              </sin>
            </add>
          </mul>
          <sin>
            <time />
          </sin>
        </mul>
      </mul>
    </sub>
  </vertical>
</genome>
