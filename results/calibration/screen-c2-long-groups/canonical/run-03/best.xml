<?xml version="1.0" encoding="UTF-8"?>
<genome version="2">
  <lrf orientation="75" range="175" threshold="248" />
  <horizontal>
    <sin>
      <add>
        <add>
          <add>
            <sub>
              <segment_id />
              <lrf />
            </sub>
            <add>
              <pi />
              <time />
            </add>
          </add>
          <add>
            <add>
              <time />
              <segment_id />
            </add>
            <sub>
              <const value="0.17344067083281178" />
              <segment_id />
            </sub>
          </add>
        </add>
        <add>
          <add>
            <div>
              <div>
                <mul>
                  <div>
                    <add>
                      <add>
                        <div>
                          <div>
                            <mul>
                              <div>
                                <div>
                                  <add>
                                    <segment_id />
                                    <time />
                                  </add>
                                  <div>
                                    <lrf />
                                    <const value="1.497942716100176" />
                                  </div>
                                </div>
                                <add>
                                  <mul>
                                    <segment_id />
                                    <lrf />
                                  </mul>
                                  <div>
                                    <time />
                                    <const value="0.35117238308607646" />
                                  </div>
                                </add>
                              </div>
                              <lrf />
                            </mul>
                            <div>
                              <lrf />
                              <const value="1.497942716100176" />
                            </div>
                          </div>
                          <mul>
                            <lrf />
                            <lrf />
                          </mul>
                        </div>
                        <mul>
                          <lrf />
                          <lrf />
                        </mul>
                      </add>
                      <sin>
                        <mul>
                          <const value="1.9720282309151966" />
                          <pi />
                        </mul>
                      </sin>
                    </add>
                    <add>
                      <sub>
                        <const value="0.17344067083281178" />
                        <segment_id />
                      </sub>
                      <const value="1.497942716100176" />
                    </add>
                  </div>
                  <lrf />
                </mul>
                <div>
                  <lrf />
                  <const value="1.497942716100176" />
                </div>
              </div>
              <mul>
                <lrf />
                <lrf />
              </mul>
            </div>
            <mul>
              <lrf />
              <lrf />
            </mul>
          </add>
          <sin>
            <mul>
              <const value="1.9720282309151966" />
              <pi />
            </mul>
          </sin>
        </add>
      </add>
    </sin>
  </horizontal>
  <vertical>
    <mul>
      <div>
        <segment_id />
        <adf />
      </div>
      <sub>
        <add>
          <lrf />
          <time />
        </add>
        <sub>
          <div>
            <time />
            <lrf />
          </div>
          <add>
            <cos>
              <lrf />
            </cos>
            <sub>
              <sub>
                <segment_id />
                <time />
              </sub>
              <add>
                <lrf />
                <time />
              </add>
            </sub>
          </add>
        </sub>
      </sub>
    </mul>
  </vertical>
</genome>
