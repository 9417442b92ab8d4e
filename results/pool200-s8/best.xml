<?xml version="1.0" encoding="UTF-8"?>
<genome version="2">
  <lrf orientation="133" range="51" threshold="99" />
  <horizontal>
    <add>
      <div>
        <sin>
          <time />
        </sin>
        <sub>
          <sin>
            <sin>
              <segment_id />
            </sin>
          </sin>
          <div>
            <sin>
              <segment_id />
            </sin>
            <cos>
              <const value="1.598750241797609" />
            </cos>
          </div>
        </sub>
      </div>
      <mul>
        <lrf />
        <sub>
          <mul>
            <time />
            <segment_id />
          </mul>
          <mul>
            <cos>
              <pi />
            </cos>
            <add>
              <cos>
                <cos>
                  <time />
                </cos>
              </cos>
              <sub>
                <cos>
                  <const value="1.1988055674819607" />
                </cos>
                <sin>
                  <segment_id />
                </sin>
              </sub>
            </add>
          </mul>
        </sub>
      </mul>
    </add>
  </horizontal>
  <vertical>
    <add>
      <cos>
        <sub>
          <add>
            <add>
              <time />
              <segment_id />
            </add>
            <cos>
              <const value="0.9026762387436846" />
            </cos>
          </add>
          <cos>
            <cos>
              <sub>
                <add>
                  <add>
                    <time />
                    <segment_id />
                  </add>
                  <cos>
                    <const value="0.9026762387436846" />
                  </cos>
                </add>
                <cos>
                  <cos>
                    <sub>
                      <add>
                        <add>
                          <time />
                          <time />
                        </add>
                        <cos>
                          <const value="0.9026762387436846" />
                        </cos>
                      </add>
                      <cos>
                        <sin>
                          <pi />
                        </sin>
                      </cos>
                    </sub>
                  </cos>
                </cos>
              </sub>
            </cos>
          </cos>
        </sub>
      </cos>
      <mul>
        <lrf />
        <sub>
          <const value="1.843302686536018" />
          <sin>
            <div>
              <mul>
                <div>
                  <lrf />
                  <adf />
                </div>
                <sin>
                  <lrf />
                </sin>
              </mul>
              <sin>
                <sin>
                  <div>
                    <sub>
                      <mul>
                        <adf />
                        <const value="0.931521631636195" />
                      </mul>
                      <sin>
                        <lrf />
                      </sin>
                    </sub>
                    <sin>
                      <sin>
                        <add>
                          <div>
                            <div>
                              <const value="1.5725245165180513" />
                              <adf />
                            </div>
                            <sin>
                              <segment_id />
                            </sin>
                          </div>
                          <sin>
                            <cos>
                              <time />
                            </cos>
                          </sin>
                        </add>
                      </sin>
                    </sin>
                  </div>
                </sin>
              </sin>
            </div>
          </sin>
        </sub>
      </mul>
    </add>
  </vertical>
</genome>
