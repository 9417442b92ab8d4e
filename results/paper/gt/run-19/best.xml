<?xml version="1.0" encoding="UTF-8"?>
<genome version="2">
  <lrf orientation="210" range="24" threshold="234" />
  <horizontal>
    <add>
      <sin>
        <add>
          <add>
            <mul>
              <add>
                <cos>
                  <pi />
                </cos>
                <div>
                  <mul>
                    <const value="0.44872444603711115" />
                    <const value="1.1974470383181384" />
                  </mul>
                  <sub>
                    <sub>
                      <pi />
                      <const value="0.8016678614465318" />
                    </sub>
                    <add>
                      <mul>
                        <time />
                        <pi />
                      </mul>
                      <sub>
                        <const value="0.2492721112752907" />
                        <pi />
                      </sub>
                    </add>
                  </sub>
                </div>
              </add>
              <sin>
                <add>
                  <pi />
                  <pi />
                </add>
              </sin>
            </mul>
            <sin>
              <mul>
                <time />
                <pi />
              </mul>
            </sin>
          </add>
          <add>
            <time />
            <segment_id />
          </add>
        </add>
      </sin>
      <mul>
        <lrf />
        <div>
          <const value="0.28755016608433426" />
          <cos>
            <div>
              <sub>
                <sub>
                  <pi />
                  <time />
                </sub>
                <sub>
                  <lrf />
                  <lrf />
                </sub>
              </sub>
              <div>
                <mul>
                  <add>
                    <cos>
                      <pi />
                    </cos>
                    <div>
                      <mul>
                        <const value="0.44872444603711115" />
                        <const value="1.1974470383181384" />
                      </mul>
                      <sub>
                        <sub>
                          <pi />
                          <const value="0.8016678614465318" />
                        </sub>
                        <cos>
                          <const value="1.918721153384039" />
                        </cos>
                      </sub>
                    </div>
                  </add>
                  <sin>
                    <sin>
                      <segment_id />
                    </sin>
                  </sin>
                </mul>
                <const value="0.2741206436232513" />
              </div>
            </div>
          </cos>
        </div>
      </mul>
    </add>
  </horizontal>
  <vertical>
    <sub>
      <sub>
        <sub>
          <adf />
          <mul>
            <lrf />
            <cos>
              <cos>
                <const value="0.6597295339893596" />
              </cos>
            </cos>
          </mul>
        </sub>
        <div>
          <sub>
            <pi />
            <const value="1.3406584567007367" />
          </sub>
          <sin>
            <adf />
          </sin>
        </div>
      </sub>
      <sin>
        <adf />
      </sin>
    </sub>
  </vertical>
</genome>
