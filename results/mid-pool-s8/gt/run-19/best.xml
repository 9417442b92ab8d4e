<?xml version="1.0" encoding="UTF-8"?>
<genome version="2">
  <lrf orientation="107" range="81" threshold="223" />
  <horizontal>
    <sub>
      <div>
        <sin>
          <time />
        </sin>
        <sub>
          <sin>
            <cos>
              <cos>
                <const value="0.9815367686755034" />
              </cos>
            </cos>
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
        <sin>
          <time />
        </sin>
      </mul>
    </sub>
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
            <sin>
              <sub>
                <mul>
                  <mul>
                    <sin>
                      <segment_id />
                    </sin>
                    <mul>
                      <sin>
                        <pi />
                      </sin>
                      <const value="1.7431371285049166" />
                    </mul>
                  </mul>
                  <mul>
                    <segment_id />
                    <const value="1.7431371285049166" />
                  </mul>
                </mul>
                <sub>
                  <mul>
                    <sub>
                      <div>
                        <const value="0.5359892660768604" />
                        <lrf />
                      </div>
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
                                <mul>
                                  <sin>
                                    <segment_id />
                                  </sin>
                                  <mul>
                                    <sin>
                                      <pi />
                                    </sin>
                                    <const value="1.7431371285049166" />
                                  </mul>
                                </mul>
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
                                      <sub>
                                        <segment_id />
                                        <time />
                                      </sub>
                                    </cos>
                                  </sub>
                                </cos>
                              </cos>
                            </sub>
                          </cos>
                        </cos>
                      </sub>
                    </sub>
                    <sin>
                      <sin>
                        <div>
                          <div>
                            <mul>
                              <const value="1.746671300464732" />
                              <pi />
                            </mul>
                            <sin>
                              <time />
                            </sin>
                          </div>
                          <sin>
                            <cos>
                              <const value="0.09860105348671588" />
                            </cos>
                          </sin>
                        </div>
                      </sin>
                    </sin>
                  </mul>
                  <div>
                    <adf />
                    <const value="0.5318463826503388" />
                  </div>
                </sub>
              </sub>
            </sin>
          </cos>
        </sub>
      </cos>
      <mul>
        <lrf />
        <mul>
          <const value="1.0101297002826977" />
          <sin>
            <pi />
          </sin>
        </mul>
      </mul>
    </add>
  </vertical>
</genome>
