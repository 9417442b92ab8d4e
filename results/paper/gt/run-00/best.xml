<?xml version="1.0" encoding="UTF-8"?>
<genome version="2">
  <lrf orientation="140" range="41" threshold="254" />
  <horizontal>
    <sub>
      <mul>
        <cos>
          <sub>
            <segment_id />
            <add>
              <add>
                <time />
                <segment_id />
              </add>
              <sub>
                <time />
                <segment_id />
              </sub>
            </add>
          </sub>
        </cos>
        <cos>
          <sub>
            <cos>
              <const value="0.2468232346318595" />
            </cos>
            <const value="0.131090261166235" />
          </sub>
        </cos>
      </mul>
      <mul>
        <lrf />
        <mul>
          <lrf />
          <div>
            <mul>
              <lrf />
              <add>
                <cos>
                  <pi />
                </cos>
                <div>
                  <sin>
                    <sub>
                      <sin>
                        <add>
                          <const value="1.590987163734153" />
                          <sin>
                            <mul>
                              <pi />
                              <sub>
                                <div>
                                  <pi />
                                  <time />
                                </div>
                                <add>
                                  <segment_id />
                                  <mul>
                                    <add>
                                      <mul>
                                        <add>
                                          <add>
                                            <time />
                                            <segment_id />
                                          </add>
                                          <sub>
                                            <time />
                                            <segment_id />
                                          </sub>
                                        </add>
                                        <cos>
                                          <sub>
                                            <cos>
                                              <const value="0.2468232346318595" />
                                            </cos>
                                            <const value="0.131090261166235" />
                                          </sub>
                                        </cos>
                                      </mul>
                                      <sin>
                                        <div>
                                          <sin>
                                            <mul>
                                              <const value="1.0293361171239666" />
                                              <sub>
                                                <sub>
                                                  <lrf />
                                                  <time />
                                                </sub>
                                                <mul>
                                                  <pi />
                                                  <pi />
                                                </mul>
                                              </sub>
                                            </mul>
                                          </sin>
                                          <sub>
                                            <time />
                                            <segment_id />
                                          </sub>
                                        </div>
                                      </sin>
                                    </add>
                                    <sub>
                                      <time />
                                      <lrf />
                                    </sub>
                                  </mul>
                                </add>
                              </sub>
                            </mul>
                          </sin>
                        </add>
                      </sin>
                      <sub>
                        <sin>
                          <add>
                            <const value="1.590987163734153" />
                            <sub>
                              <sub>
                                <pi />
                                <lrf />
                              </sub>
                              <mul>
                                <segment_id />
                                <time />
                              </mul>
                            </sub>
                          </add>
                        </sin>
                        <sin>
                          <mul>
                            <cos>
                              <sub>
                                <segment_id />
                                <add>
                                  <add>
                                    <time />
                                    <segment_id />
                                  </add>
                                  <sub>
                                    <time />
                                    <segment_id />
                                  </sub>
                                </add>
                              </sub>
                            </cos>
                            <cos>
                              <cos>
                                <pi />
                              </cos>
                            </cos>
                          </mul>
                        </sin>
                      </sub>
                    </sub>
                  </sin>
                  <sin>
                    <mul>
                      <sin>
                        <pi />
                      </sin>
                      <pi />
                    </mul>
                  </sin>
                </div>
              </add>
            </mul>
            <sub>
              <sin>
                <mul>
                  <pi />
                  <sub>
                    <div>
                      <pi />
                      <time />
                    </div>
                    <add>
                      <segment_id />
                      <add>
                        <time />
                        <segment_id />
                      </add>
                    </add>
                  </sub>
                </mul>
              </sin>
              <sin>
                <add>
                  <sin>
                    <cos>
                      <sub>
                        <segment_id />
                        <time />
                      </sub>
                    </cos>
                  </sin>
                  <lrf />
                </add>
              </sin>
            </sub>
          </div>
        </mul>
      </mul>
    </sub>
  </horizontal>
  <vertical>
    <sub>
      <div>
        <div>
          <time />
          <const value="1.0215462407416234" />
        </div>
        <sub>
          <add>
            <mul>
              <div>
                <const value="0.8347427652319301" />
                <adf />
              </div>
              <segment_id />
            </mul>
            <mul>
              <div>
                <const value="0.8347427652319301" />
                <adf />
              </div>
              <div>
                <time />
                <const value="1.0215462407416234" />
              </div>
            </mul>
          </add>
          <sub>
            <add>
              <cos>
                <adf />
              </cos>
              <sin>
                <time />
              </sin>
            </add>
            <div>
              <cos>
                <const value="1.9043220189197292" />
              </cos>
              <sub>
                <pi />
                <const value="0.8003095504899964" />
              </sub>
            </div>
          </sub>
        </sub>
      </div>
      <mul>
        <lrf />
        <add>
          <add>
            <add>
              <segment_id />
              <sin>
                <time />
              </sin>
            </add>
            <segment_id />
          </add>
          <add>
            <sin>
              <segment_id />
            </sin>
            <mul>
              <div>
                <const value="0.8003095504899964" />
                <add>
                  <sub>
                    <adf />
                    <segment_id />
                  </sub>
                  <div>
                    <mul>
                      <segment_id />
                      <adf />
                    </mul>
                    <mul>
                      <sin>
                        <time />
                      </sin>
                      <add>
                        <segment_id />
                        <adf />
                      </add>
                    </mul>
                  </div>
                </add>
              </div>
              <mul>
                <sub>
                  <sin>
                    <segment_id />
                  </sin>
                  <add>
                    <cos>
                      <div>
                        <const value="0.891049841827839" />
                        <segment_id />
                      </div>
                    </cos>
                    <div>
                      <const value="0.891049841827839" />
                      <segment_id />
                    </div>
                  </add>
                </sub>
                <mul>
                  <sin>
                    <time />
                  </sin>
                  <mul>
                    <const value="1.171047247837559" />
                    <adf />
                  </mul>
                </mul>
              </mul>
            </mul>
          </add>
        </add>
      </mul>
    </sub>
  </vertical>
</genome>
