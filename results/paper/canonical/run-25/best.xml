<?xml version="1.0" encoding="UTF-8"?>
<genome version="2">
  <lrf orientation="228" range="231" threshold="232" />
  <horizontal>
    <div>
      <div>
        <sin>
          <sub>
            <sin>
              <segment_id />
            </sin>
            <sub>
              <lrf />
              <time />
            </sub>
          </sub>
        </sin>
        <mul>
          <sin>
            <segment_id />
          </sin>
          <add>
            <add>
              <lrf />
              <lrf />
            </add>
            <cos>
              <pi />
            </cos>
          </add>
        </mul>
      </div>
      <sub>
        <mul>
          <sin>
            <pi />
          </sin>
          <sin>
            <sub>
              <mul>
                <lrf />
                <const value="0.7279896348031378" />
              </mul>
              <cos>
                <time />
              </cos>
            </sub>
          </sin>
        </mul>
        <sub>
          <add>
            <add>
              <add>
                <add>
                  <add>
                    <pi />
                    <segment_id />
                  </add>
                  <sin>
                    <lrf />
                  </sin>
                </add>
                <segment_id />
              </add>
              <sin>
                <lrf />
              </sin>
            </add>
            <div>
              <div>
                <sin>
                  <sub>
                    <sin>
                      <segment_id />
                    </sin>
                    <sub>
                      <lrf />
                      <time />
                    </sub>
                  </sub>
                </sin>
                <sin>
                  <time />
                </sin>
              </div>
              <sub>
                <div>
                  <sub>
                    <mul>
                      <sub>
                        <mul>
                          <lrf />
                          <const value="0.7279896348031378" />
                        </mul>
                        <segment_id />
                      </sub>
                      <cos>
                        <time />
                      </cos>
                    </mul>
                    <mul>
                      <sub>
                        <mul>
                          <lrf />
                          <const value="0.7279896348031378" />
                        </mul>
                        <cos>
                          <time />
                        </cos>
                      </sub>
                      <add>
                        <add>
                          <lrf />
                          <lrf />
                        </add>
                        <cos>
                          <pi />
                        </cos>
                      </add>
                    </mul>
                  </sub>
                  <time />
                </div>
                <sub>
                  <add>
                    <add>
                      <add>
                        <add>
                          <cos>
                            <pi />
                          </cos>
                          <segment_id />
                        </add>
                        <sin>
                          <lrf />
                        </sin>
                      </add>
                      <segment_id />
                    </add>
                    <const value="0.7279896348031378" />
                  </add>
                  <sin>
                    <sin>
                      <pi />
                    </sin>
                  </sin>
                </sub>
              </sub>
            </div>
          </add>
          <sin>
            <sin>
              <pi />
            </sin>
          </sin>
        </sub>
      </sub>
    </div>
  </horizontal>
  <vertical>
    <cos>
      <sub>
        <sub>
          <div>
            <sin>
              <segment_id />
            </sin>
            <sub>
              <cos>
                <pi />
              </cos>
              <div>
                <time />
                <const value="1.8611595046838774" />
              </div>
            </sub>
          </div>
          <div>
            <mul>
              <lrf />
              <cos>
                <sub>
                  <sub>
                    <time />
                    <mul>
                      <add>
                        <time />
                        <segment_id />
                      </add>
                      <cos>
                        <time />
                      </cos>
                    </mul>
                  </sub>
                  <add>
                    <sub>
                      <lrf />
                      <adf />
                    </sub>
                    <add>
                      <sub>
                        <div>
                          <sub>
                            <lrf />
                            <adf />
                          </sub>
                          <sin>
                            <adf />
                          </sin>
                        </div>
                        <add>
                          <div>
                            <cos>
                              <sub>
                                <sub>
                                  <lrf />
                                  <adf />
                                </sub>
                                <add>
                                  <div>
                                    <add>
                                      <add>
                                        <time />
                                        <segment_id />
                                      </add>
                                      <cos>
                                        <pi />
                                      </cos>
                                    </add>
                                    <add>
                                      <pi />
                                      <lrf />
                                    </add>
                                  </div>
                                  <sub>
                                    <sub>
                                      <lrf />
                                      <adf />
                                    </sub>
                                    <add>
                                      <div>
                                        <add>
                                          <add>
                                            <div>
                                              <mul>
                                                <pi />
                                                <sub>
                                                  <lrf />
                                                  <const value="1.0096700379921988" />
                                                </sub>
                                              </mul>
                                              <add>
                                                <pi />
                                                <lrf />
                                              </add>
                                            </div>
                                            <add>
                                              <add>
                                                <time />
                                                <segment_id />
                                              </add>
                                              <cos>
                                                <pi />
                                              </cos>
                                            </add>
                                          </add>
                                          <add>
                                            <time />
                                            <segment_id />
                                          </add>
                                        </add>
                                        <add>
                                          <pi />
                                          <lrf />
                                        </add>
                                      </div>
                                      <add>
                                        <add>
                                          <time />
                                          <segment_id />
                                        </add>
                                        <cos>
                                          <pi />
                                        </cos>
                                      </add>
                                    </add>
                                  </sub>
                                </add>
                              </sub>
                            </cos>
                            <add>
                              <pi />
                              <lrf />
                            </add>
                          </div>
                          <add>
                            <add>
                              <time />
                              <segment_id />
                            </add>
                            <cos>
                              <div>
                                <time />
                                <const value="1.8611595046838774" />
                              </div>
                            </cos>
                          </add>
                        </add>
                      </sub>
                      <add>
                        <adf />
                        <lrf />
                      </add>
                    </add>
                  </add>
                </sub>
              </cos>
            </mul>
            <sin>
              <const value="0.6963923709208422" />
            </sin>
          </div>
        </sub>
        <add>
          <div>
            <mul>
              <pi />
              <sub>
                <lrf />
                <const value="1.0096700379921988" />
              </sub>
            </mul>
            <sub>
              <add>
                <div>
                  <mul>
                    <pi />
                    <sub>
                      <lrf />
                      <const value="1.0096700379921988" />
                    </sub>
                  </mul>
                  <add>
                    <pi />
                    <lrf />
                  </add>
                </div>
                <add>
                  <sub>
                    <lrf />
                    <const value="1.0096700379921988" />
                  </sub>
                  <cos>
                    <pi />
                  </cos>
                </add>
              </add>
              <div>
                <time />
                <const value="1.8611595046838774" />
              </div>
            </sub>
          </div>
          <add>
            <add>
              <time />
              <segment_id />
            </add>
            <cos>
              <pi />
            </cos>
          </add>
        </add>
      </sub>
    </cos>
  </vertical>
</genome>
