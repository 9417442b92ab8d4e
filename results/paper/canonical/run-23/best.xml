<?xml version="1.0" encoding="UTF-8"?>
<genome version="2">
  <lrf orientation="242" range="41" threshold="219" />
  <horizontal>
    <sub>
      <div>
        <lrf />
        <sub>
          <const value="0.9293371723919011" />
          <pi />
        </sub>
      </div>
      <sub>
        <add>
          <mul>
            <div>
              <time />
              <cos>
                <add>
                  <mul>
                    <add>
                      <const value="1.173136740658924" />
                      <segment_id />
                    </add>
                    <cos>
                      <add>
                        <add>
                          <pi />
                          <add>
                            <lrf />
                            <const value="0.00880428278671963" />
                          </add>
                        </add>
                        <mul>
                          <sub>
                            <pi />
                            <segment_id />
                          </sub>
                          <div>
                            <lrf />
                            <const value="0.5286869498709357" />
                          </div>
                        </mul>
                      </add>
                    </cos>
                  </mul>
                  <time />
                </add>
              </cos>
            </div>
            <div>
              <pi />
              <pi />
            </div>
          </mul>
          <add>
            <mul>
              <time />
              <lrf />
            </mul>
            <sin>
              <div>
                <add>
                  <div>
                    <lrf />
                    <sub>
                      <const value="0.9293371723919011" />
                      <pi />
                    </sub>
                  </div>
                  <sub>
                    <time />
                    <segment_id />
                  </sub>
                </add>
                <div>
                  <time />
                  <cos>
                    <add>
                      <mul>
                        <add>
                          <const value="1.173136740658924" />
                          <segment_id />
                        </add>
                        <div>
                          <div>
                            <const value="0.90426579979202" />
                            <div>
                              <lrf />
                              <const value="0.5286869498709357" />
                            </div>
                          </div>
                          <sub>
                            <const value="0.9293371723919011" />
                            <pi />
                          </sub>
                        </div>
                      </mul>
                      <time />
                    </add>
                  </cos>
                </div>
              </div>
            </sin>
          </add>
        </add>
        <sin>
          <div>
            <const value="0.90426579979202" />
            <div>
              <lrf />
              <const value="0.5286869498709357" />
            </div>
          </div>
        </sin>
      </sub>
    </sub>
  </horizontal>
  <vertical>
    <mul>
      <const value="1.1707716376051405" />
      <add>
        <adf />
        <lrf />
      </add>
    </mul>
  </vertical>
</genome>
