<?xml version="1.0" encoding="UTF-8"?>
<genome version="2">
  <lrf orientation="224" range="129" threshold="121" />
  <horizontal>
    <div>
      <time />
      <sin>
        <sin>
          <sub>
            <sub>
              <time />
              <segment_id />
            </sub>
            <cos>
              <cos>
                <add>
                  <add>
                    <mul>
                      <add>
                        <cos>
                          <div>
                            <add>
                              <mul>
                                <pi />
                                <sin>
                                  <pi />
                                </sin>
                              </mul>
                              <time />
                            </add>
                            <sin>
                              <sin>
                                <sub>
                                  <sub>
                                    <pi />
                                    <time />
                                  </sub>
                                  <cos>
                                    <segment_id />
                                  </cos>
                                </sub>
                              </sin>
                            </sin>
                          </div>
                        </cos>
                        <const value="1.9934843089088616" />
                      </add>
                      <segment_id />
                    </mul>
                    <sin>
                      <div>
                        <pi />
                        <pi />
                      </div>
                    </sin>
                  </add>
                  <segment_id />
                </add>
              </cos>
            </cos>
          </sub>
        </sin>
      </sin>
    </div>
  </horizontal>
  <vertical>
    <add>
      <pi />
      <adf />
    </add>
  </vertical>
</genome>
