<?xml version="1.0" encoding="UTF-8"?>
<genome version="2">
  <lrf orientation="234" range="194" threshold="180" />
  <horizontal>
    <cos>
      <sub>
        <add>
          <time />
          <segment_id />
        </add>
        <cos>
          <div>
            <div>
              <cos>
                <sub>
                  <cos>
                    <sub>
                      <add>
                        <time />
                        <segment_id />
                      </add>
                      <div>
                        <sin>
                          <time />
                        </sin>
                        <div>
                          <sin>
                            <sub>
                              <add>
                                <time />
                                <segment_id />
                              </add>
                              <cos>
                                <div>
                                  <lrf />
                                  <segment_id />
                                </div>
                              </cos>
                            </sub>
                          </sin>
                          <sub>
                            <cos>
                              <sub>
                                <add>
                                  <time />
                                  <segment_id />
                                </add>
                                <cos>
                                  <sin>
                                    <time />
                                  </sin>
                                </cos>
                              </sub>
                            </cos>
                            <mul>
                              <pi />
                              <time />
                            </mul>
                          </sub>
                        </div>
                      </div>
                    </sub>
                  </cos>
                  <cos>
                    <div>
                      <cos>
                        <time />
                      </cos>
                      <segment_id />
                    </div>
                  </cos>
                </sub>
              </cos>
              <cos>
                <lrf />
              </cos>
            </div>
            <segment_id />
          </div>
        </cos>
      </sub>
    </cos>
  </horizontal>
  <vertical>
    <adf />
  </vertical>
</genome>
