<?xml version="1.0" encoding="UTF-8"?>
<genome version="2">
  <lrf orientation="238" range="42" threshold="92" />
  <horizontal>
    <add>
      <div>
        <div>
          <sin>
            <time />
          </sin>
          <div>
            <sin>
              <segment_id />
            </sin>
            <cos>
              <pi />
            </cos>
          </div>
        </div>
        <sub>
          <sin>
            <div>
              <sin>
                <sin>
                  <segment_id />
                </sin>
              </sin>
              <cos>
                <lrf />
              </cos>
            </div>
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
        <div>
          <time />
          <sub>
            <cos>
              <segment_id />
            </cos>
            <div>
              <cos>
                <add>
                  <const value="1.598750241797609" />
                  <sin>
                    <segment_id />
                  </sin>
                </add>
              </cos>
              <sub>
                <cos>
                  <const value="0.5224704674900269" />
                </cos>
                <cos>
                  <const value="0.5224704674900269" />
                </cos>
              </sub>
            </div>
          </sub>
        </div>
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
                      <sub>
                        <sub>
                          <adf />
                          <const value="0.5973246363341913" />
                        </sub>
                        <sin>
                          <adf />
                        </sin>
                      </sub>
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
          <sin>
            <lrf />
          </sin>
          <sin>
            <mul>
              <div>
                <mul>
                  <lrf />
                  <pi />
                </mul>
                <sin>
                  <time />
                </sin>
              </div>
              <sin>
                <sin>
                  <div>
                    <sub>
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
                          <div>
                            <adf />
                            <sin>
                              <div>
                                <div>
                                  <sub>
                                    <lrf />
                                    <const value="1.0833753242094744" />
                                  </sub>
                                  <sin>
                                    <adf />
                                  </sin>
                                </div>
                                <sin>
                                  <sin>
                                    <add>
                                      <sub>
                                        <div>
                                          <pi />
                                          <const value="1.056823754573248" />
                                        </div>
                                        <sin>
                                          <adf />
                                        </sin>
                                      </sub>
                                      <sin>
                                        <sin>
                                          <add>
                                            <sub>
                                              <mul>
                                                <pi />
                                                <segment_id />
                                              </mul>
                                              <sin>
                                                <segment_id />
                                              </sin>
                                            </sub>
                                            <sin>
                                              <cos>
                                                <const value="0.9884847932723024" />
                                              </cos>
                                            </sin>
                                          </add>
                                        </sin>
                                      </sin>
                                    </add>
                                  </sin>
                                </sin>
                              </div>
                            </sin>
                          </div>
                        </mul>
                      </add>
                      <sin>
                        <lrf />
                      </sin>
                    </sub>
                    <sin>
                      <sin>
                        <add>
                          <sub>
                            <div>
                              <pi />
                              <const value="1.235300422569434" />
                            </div>
                            <sin>
                              <pi />
                            </sin>
                          </sub>
                          <sin>
                            <div>
                              <div>
                                <sub>
                                  <pi />
                                  <adf />
                                </sub>
                                <sin>
                                  <lrf />
                                </sin>
                              </div>
                              <sin>
                                <sin>
                                  <add>
                                    <sub>
                                      <sub>
                                        <adf />
                                        <const value="0.5973246363341913" />
                                      </sub>
                                      <sin>
                                        <adf />
                                      </sin>
                                    </sub>
                                    <sin>
                                      <add>
                                        <adf />
                                        <lrf />
                                      </add>
                                    </sin>
                                  </add>
                                </sin>
                              </sin>
                            </div>
                          </sin>
                        </add>
                      </sin>
                    </sin>
                  </div>
                </sin>
              </sin>
            </mul>
          </sin>
        </sub>
      </mul>
    </add>
  </vertical>
</genome>
