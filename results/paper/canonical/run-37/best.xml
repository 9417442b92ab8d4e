<?xml version="1.0" encoding="UTF-8"?>
<genome version="2">
  <lrf orientation="224" range="77" threshold="241" />
  <horizontal>
    <sub>
      <add>
        <mul>
          <div>
            <sin>
              <lrf />
            </sin>
            <cos>
              <const value="0.21265677143385386" />
            </cos>
          </div>
          <div>
            <div>
              <pi />
              <const value="0.8933151729737607" />
            </div>
            <add>
              <time />
              <time />
            </add>
          </div>
        </mul>
        <sin>
          <add>
            <add>
              <time />
              <const value="0.8789312598342607" />
            </add>
            <add>
              <time />
              <segment_id />
            </add>
          </add>
        </sin>
      </add>
      <div>
        <div>
          <mul>
            <lrf />
            <time />
          </mul>
          <sub>
            <mul>
              <lrf />
              <pi />
            </mul>
            <mul>
              <time />
              <time />
            </mul>
          </sub>
        </div>
        <add>
          <add>
            <const value="1.2806040761517004" />
            <sin>
              <cos>
                <add>
                  <mul>
                    <pi />
                    <time />
                  </mul>
                  <mul>
                    <div>
                      <sub>
                        <const value="1.916258168657139" />
                        <pi />
                      </sub>
                      <cos>
                        <cos>
                          <time />
                        </cos>
                      </cos>
                    </div>
                    <div>
                      <div>
                        <pi />
                        <const value="0.8933151729737607" />
                      </div>
                      <add>
                        <pi />
                        <mul>
                          <lrf />
                          <add>
                            <time />
                            <time />
                          </add>
                        </mul>
                      </add>
                    </div>
                  </mul>
                </add>
              </cos>
            </sin>
          </add>
          <add>
            <mul>
              <pi />
              <time />
            </mul>
            <mul>
              <mul>
                <lrf />
                <time />
              </mul>
              <div>
                <mul>
                  <lrf />
                  <time />
                </mul>
                <add>
                  <pi />
                  <mul>
                    <lrf />
                    <time />
                  </mul>
                </add>
              </div>
            </mul>
          </add>
        </add>
      </div>
    </sub>
  </horizontal>
  <vertical>
    <mul>
      <adf />
      <cos>
        <sin>
          <mul>
            <adf />
            <mul>
              <adf />
              <segment_id />
            </mul>
          </mul>
        </sin>
      </cos>
    </mul>
  </vertical>
</genome>
