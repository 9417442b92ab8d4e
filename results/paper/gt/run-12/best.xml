<?xml version="1.0" encoding="UTF-8"?>
<genome version="2">
  <lrf orientation="117" range="14" threshold="251" />
  <horizontal>
    <sub>
      <sin>
        <sin>
          <add>
            <sin>
              <sub>
                <sub>
                  <const value="0.5453645188223102" />
                  <const value="0.9531809416528079" />
                </sub>
                <sub>
                  <time />
                  <time />
                </sub>
              </sub>
            </sin>
            <add>
              <cos>
                <const value="1.4969459546248012" />
              </cos>
              <sub>
                <sin>
                  <sin>
                    <add>
                      <sin>
                        <lrf />
                      </sin>
                      <mul>
                        <pi />
                        <pi />
                      </mul>
                    </add>
                  </sin>
                </sin>
                <add>
                  <sub>
                    <const value="0.5453645188223102" />
                    <const value="0.9531809416528079" />
                  </sub>
                  <sub>
                    <time />
                    <segment_id />
                  </sub>
                </add>
              </sub>
            </add>
          </add>
        </sin>
      </sin>
      <mul>
        <lrf />
        <add>
          <sin>
            <segment_id />
          </sin>
          <cos>
            <cos>
              <sub>
                <cos>
                  <div>
                    <cos>
                      <sin>
                        <time />
                      </sin>
                    </cos>
                    <sub>
                      <time />
                      <lrf />
                    </sub>
                  </div>
                </cos>
                <mul>
                  <sin>
                    <pi />
                  </sin>
                  <mul>
                    <cos>
                      <cos>
                        <div>
                          <cos>
                            <sin>
                              <lrf />
                            </sin>
                          </cos>
                          <div>
                            <lrf />
                            <time />
                          </div>
                        </div>
                      </cos>
                    </cos>
                    <sub>
                      <mul>
                        <segment_id />
                        <pi />
                      </mul>
                      <add>
                        <pi />
                        <pi />
                      </add>
                    </sub>
                  </mul>
                </mul>
              </sub>
            </cos>
          </cos>
        </add>
      </mul>
    </sub>
  </horizontal>
  <vertical>
    <add>
      <adf />
      <lrf />
    </add>
  </vertical>
</genome>
