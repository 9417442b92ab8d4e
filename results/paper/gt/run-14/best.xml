<?xml version="1.0" encoding="UTF-8"?>
<genome version="2">
  <lrf orientation="199" range="148" threshold="205" />
  <horizontal>
    <add>
      <div>
        <sub>
          <sin>
            <add>
              <pi />
              <const value="0.6066989477242639" />
            </add>
          </sin>
          <const value="1.3254756758003707" />
        </sub>
        <sub>
          <mul>
            <sin>
              <sub>
                <time />
                <sin>
                  <const value="1.3600646701092924" />
                </sin>
              </sub>
            </sin>
            <add>
              <cos>
                <pi />
              </cos>
              <add>
                <div>
                  <sub>
                    <sub>
                      <time />
                      <time />
                    </sub>
                    <const value="1.3254756758003707" />
                  </sub>
                  <sub>
                    <mul>
                      <add>
                        <const value="1.6868089843251737" />
                        <pi />
                      </add>
                      <add>
                        <cos>
                          <mul>
                            <segment_id />
                            <segment_id />
                          </mul>
                        </cos>
                        <add>
                          <const value="0.42005291921744803" />
                          <sin>
                            <const value="1.0304061411824577" />
                          </sin>
                        </add>
                      </add>
                    </mul>
                    <div>
                      <add>
                        <sin>
                          <const value="1.3600646701092924" />
                        </sin>
                        <add>
                          <segment_id />
                          <time />
                        </add>
                      </add>
                      <sin>
                        <div>
                          <pi />
                          <lrf />
                        </div>
                      </sin>
                    </div>
                  </sub>
                </div>
                <sin>
                  <const value="1.0304061411824577" />
                </sin>
              </add>
            </add>
          </mul>
          <div>
            <add>
              <sin>
                <const value="1.3600646701092924" />
              </sin>
              <add>
                <time />
                <pi />
              </add>
            </add>
            <sin>
              <add>
                <time />
                <pi />
              </add>
            </sin>
          </div>
        </sub>
      </div>
      <mul>
        <lrf />
        <div>
          <cos>
            <segment_id />
          </cos>
          <mul>
            <add>
              <cos>
                <mul>
                  <time />
                  <lrf />
                </mul>
              </cos>
              <segment_id />
            </add>
            <mul>
              <const value="0.12955746989769645" />
              <time />
            </mul>
          </mul>
        </div>
      </mul>
    </add>
  </horizontal>
  <vertical>
    <cos>
      <sub>
        <sin>
          <lrf />
        </sin>
        <sub>
          <time />
          <const value="0.5761732039060616" />
        </sub>
      </sub>
    </cos>
  </vertical>
</genome>
