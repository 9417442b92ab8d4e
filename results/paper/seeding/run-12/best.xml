<?xml version="1.0" encoding="UTF-8"?>
<genome version="2">
  <lrf orientation="173" range="205" threshold="168" />
  <horizontal>
    <sin>
      <sin>
        <add>
          <sin>
            <sub>
              <sub>
                <add>
                  <mul>
                    <div>
                      <sin>
                        <pi />
                      </sin>
                      <mul>
                        <cos>
                          <segment_id />
                        </cos>
                        <time />
                      </mul>
                    </div>
                    <sin>
                      <mul>
                        <segment_id />
                        <sub>
                          <sin>
                            <sub>
                              <pi />
                              <pi />
                            </sub>
                          </sin>
                          <sin>
                            <sin>
                              <add>
                                <sin>
                                  <sub>
                                    <sub>
                                      <add>
                                        <add>
                                          <pi />
                                          <pi />
                                        </add>
                                        <sub>
                                          <sin>
                                            <sub>
                                              <pi />
                                              <pi />
                                            </sub>
                                          </sin>
                                          <add>
                                            <const value="1.9566236170508375" />
                                            <sub>
                                              <time />
                                              <segment_id />
                                            </sub>
                                          </add>
                                        </sub>
                                      </add>
                                      <sub>
                                        <sin>
                                          <add>
                                            <div>
                                              <lrf />
                                              <segment_id />
                                            </div>
                                            <div>
                                              <pi />
                                              <time />
                                            </div>
                                          </add>
                                        </sin>
                                        <sub>
                                          <time />
                                          <time />
                                        </sub>
                                      </sub>
                                    </sub>
                                    <sub>
                                      <time />
                                      <time />
                                    </sub>
                                  </sub>
                                </sin>
                                <add>
                                  <sin>
                                    <cos>
                                      <const value="1.2275271904420995" />
                                    </cos>
                                  </sin>
                                  <add>
                                    <const value="0.9531809416528079" />
                                    <sub>
                                      <sin>
                                        <cos>
                                          <const value="1.2275271904420995" />
                                        </cos>
                                      </sin>
                                      <add>
                                        <sub>
                                          <pi />
                                          <pi />
                                        </sub>
                                        <sub>
                                          <time />
                                          <segment_id />
                                        </sub>
                                      </add>
                                    </sub>
                                  </add>
                                </add>
                              </add>
                            </sin>
                          </sin>
                        </sub>
                      </mul>
                    </sin>
                  </mul>
                  <div>
                    <const value="0.9726902405091462" />
                    <time />
                  </div>
                </add>
                <sub>
                  <sub>
                    <pi />
                    <pi />
                  </sub>
                  <sub>
                    <time />
                    <time />
                  </sub>
                </sub>
              </sub>
              <sub>
                <time />
                <time />
              </sub>
            </sub>
          </sin>
          <sub>
            <sin>
              <sub>
                <pi />
                <pi />
              </sub>
            </sin>
            <add>
              <const value="1.9566236170508375" />
              <sub>
                <time />
                <segment_id />
              </sub>
            </add>
          </sub>
        </add>
      </sin>
    </sin>
  </horizontal>
  <vertical>
    <adf />
  </vertical>
</genome>
