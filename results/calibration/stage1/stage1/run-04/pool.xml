<?xml version="1.0" encoding="UTF-8"?>
<genomes version="2">
  <genome version="2" fitness="138.09138190418471">
    <lrf orientation="121" range="99" threshold="242" />
    <horizontal>
      <div>
        <mul>
          <mul>
            <time />
            <time />
          </mul>
          <cos>
            <add>
              <const value="0.9550111808726918" />
              <pi />
            </add>
          </cos>
        </mul>
        <mul>
          <cos>
            <sub>
              <add>
                <add>
                  <time />
                  <segment_id />
                </add>
                <div>
                  <add>
                    <mul>
                      <time />
                      <sub>
                        <pi />
                        <time />
                      </sub>
                    </mul>
                    <add>
                      <pi />
                      <segment_id />
                    </add>
                  </add>
                  <mul>
                    <mul>
                      <time />
                      <time />
                    </mul>
                    <time />
                  </mul>
                </div>
              </add>
              <mul>
                <add>
                  <const value="0.9550111808726918" />
                  <pi />
                </add>
                <sin>
                  <pi />
                </sin>
              </mul>
            </sub>
          </cos>
          <sub>
            <pi />
            <time />
          </sub>
        </mul>
      </div>
    </horizontal>
    <vertical>
      <sub>
        <sub>
          <adf />
          <adf />
        </sub>
        <adf />
      </sub>
    </vertical>
  </genome>
  <genome version="2" fitness="120.26702845565991">
    <lrf orientation="49" range="237" threshold="188" />
    <horizontal>
      <div>
        <sin>
          <sub>
            <div>
              <sin>
                <sub>
                  <div>
                    <div>
                      <add>
                        <pi />
                        <const value="1.5055822422672496" />
                      </add>
                      <add>
                        <time />
                        <segment_id />
                      </add>
                    </div>
                    <div>
                      <sub>
                        <pi />
                        <pi />
                      </sub>
                      <sub>
                        <const value="0.7817984849823265" />
                        <const value="0.8308781423624652" />
                      </sub>
                    </div>
                  </div>
                  <div>
                    <sub>
                      <sub>
                        <pi />
                        <time />
                      </sub>
                      <cos>
                        <time />
                      </cos>
                    </sub>
                    <cos>
                      <sub>
                        <time />
                        <segment_id />
                      </sub>
                    </cos>
                  </div>
                </sub>
              </sin>
              <div>
                <sub>
                  <pi />
                  <pi />
                </sub>
                <segment_id />
              </div>
            </div>
            <div>
              <sub>
                <sub>
                  <pi />
                  <time />
                </sub>
                <cos>
                  <time />
                </cos>
              </sub>
              <mul>
                <time />
                <sub>
                  <pi />
                  <time />
                </sub>
              </mul>
            </div>
          </sub>
        </sin>
        <sin>
          <add>
            <sub>
              <pi />
              <segment_id />
            </sub>
            <add>
              <pi />
              <time />
            </add>
          </add>
        </sin>
      </div>
    </horizontal>
    <vertical>
      <sub>
        <adf />
        <cos>
          <adf />
        </cos>
      </sub>
    </vertical>
  </genome>
  <genome version="2" fitness="107.17273944828199">
    <lrf orientation="49" range="237" threshold="188" />
    <horizontal>
      <div>
        <sin>
          <sub>
            <div>
              <sin>
                <sub>
                  <div>
                    <div>
                      <add>
                        <pi />
                        <const value="1.5055822422672496" />
                      </add>
                      <add>
                        <time />
                        <segment_id />
                      </add>
                    </div>
                    <div>
                      <sub>
                        <pi />
                        <pi />
                      </sub>
                      <sub>
                        <const value="0.7817984849823265" />
                        <const value="0.8308781423624652" />
                      </sub>
                    </div>
                  </div>
                  <div>
                    <add>
                      <time />
                      <segment_id />
                    </add>
                    <mul>
                      <time />
                      <sub>
                        <pi />
                        <time />
                      </sub>
                    </mul>
                  </div>
                </sub>
              </sin>
              <div>
                <sub>
                  <pi />
                  <pi />
                </sub>
                <segment_id />
              </div>
            </div>
            <div>
              <sub>
                <sub>
                  <pi />
                  <time />
                </sub>
                <cos>
                  <time />
                </cos>
              </sub>
              <mul>
                <time />
                <sub>
                  <pi />
                  <time />
                </sub>
              </mul>
            </div>
          </sub>
        </sin>
        <sin>
          <add>
            <sub>
              <pi />
              <segment_id />
            </sub>
            <add>
              <pi />
              <time />
            </add>
          </add>
        </sin>
      </div>
    </horizontal>
    <vertical>
      <sub>
        <sub>
          <sub>
            <sub>
              <const value="0.39004797758590337" />
              <sin>
                <pi />
              </sin>
            </sub>
            <adf />
          </sub>
          <adf />
        </sub>
        <mul>
          <adf />
          <segment_id />
        </mul>
      </sub>
    </vertical>
  </genome>
  <genome version="2" fitness="98.56661013008458">
    <lrf orientation="49" range="237" threshold="188" />
    <horizontal>
      <div>
        <sin>
          <sub>
            <div>
              <sin>
                <sub>
                  <div>
                    <div>
                      <add>
                        <pi />
                        <const value="1.5055822422672496" />
                      </add>
                      <add>
                        <time />
                        <segment_id />
                      </add>
                    </div>
                    <div>
                      <sub>
                        <pi />
                        <pi />
                      </sub>
                      <sub>
                        <const value="0.7817984849823265" />
                        <const value="0.8308781423624652" />
                      </sub>
                    </div>
                  </div>
                  <div>
                    <add>
                      <time />
                      <segment_id />
                    </add>
                    <mul>
                      <time />
                      <sub>
                        <pi />
                        <time />
                      </sub>
                    </mul>
                  </div>
                </sub>
              </sin>
              <div>
                <sub>
                  <pi />
                  <pi />
                </sub>
                <segment_id />
              </div>
            </div>
            <div>
              <div>
                <sub>
                  <sub>
                    <pi />
                    <time />
                  </sub>
                  <cos>
                    <time />
                  </cos>
                </sub>
                <mul>
                  <time />
                  <sub>
                    <pi />
                    <time />
                  </sub>
                </mul>
              </div>
              <mul>
                <time />
                <add>
                  <time />
                  <segment_id />
                </add>
              </mul>
            </div>
          </sub>
        </sin>
        <sin>
          <add>
            <sub>
              <pi />
              <segment_id />
            </sub>
            <add>
              <pi />
              <time />
            </add>
          </add>
        </sin>
      </div>
    </horizontal>
    <vertical>
      <sub>
        <cos>
          <sub>
            <adf />
            <div>
              <sub>
                <const value="0.9066863161419436" />
                <adf />
              </sub>
              <pi />
            </div>
          </sub>
        </cos>
        <mul>
          <adf />
          <segment_id />
        </mul>
      </sub>
    </vertical>
  </genome>
  <genome version="2" fitness="90.50561898631192">
    <lrf orientation="49" range="237" threshold="188" />
    <horizontal>
      <div>
        <sin>
          <sub>
            <div>
              <sin>
                <sub>
                  <div>
                    <div>
                      <add>
                        <pi />
                        <const value="1.5055822422672496" />
                      </add>
                      <add>
                        <time />
                        <segment_id />
                      </add>
                    </div>
                    <div>
                      <sub>
                        <pi />
                        <pi />
                      </sub>
                      <sub>
                        <const value="0.7817984849823265" />
                        <const value="0.8308781423624652" />
                      </sub>
                    </div>
                  </div>
                  <div>
                    <sub>
                      <sub>
                        <pi />
                        <time />
                      </sub>
                      <cos>
                        <time />
                      </cos>
                    </sub>
                    <cos>
                      <sub>
                        <time />
                        <segment_id />
                      </sub>
                    </cos>
                  </div>
                </sub>
              </sin>
              <div>
                <sub>
                  <pi />
                  <pi />
                </sub>
                <segment_id />
              </div>
            </div>
            <div>
              <sub>
                <sub>
                  <pi />
                  <time />
                </sub>
                <cos>
                  <time />
                </cos>
              </sub>
              <mul>
                <time />
                <sub>
                  <pi />
                  <time />
                </sub>
              </mul>
            </div>
          </sub>
        </sin>
        <sin>
          <add>
            <sub>
              <pi />
              <segment_id />
            </sub>
            <add>
              <pi />
              <time />
            </add>
          </add>
        </sin>
      </div>
    </horizontal>
    <vertical>
      <sub>
        <const value="0.39004797758590337" />
        <adf />
      </sub>
    </vertical>
  </genome>
  <genome version="2" fitness="84.15459064855195">
    <lrf orientation="49" range="237" threshold="188" />
    <horizontal>
      <div>
        <sin>
          <sub>
            <div>
              <sin>
                <sub>
                  <div>
                    <div>
                      <add>
                        <pi />
                        <const value="1.5055822422672496" />
                      </add>
                      <add>
                        <time />
                        <segment_id />
                      </add>
                    </div>
                    <div>
                      <sub>
                        <pi />
                        <pi />
                      </sub>
                      <sub>
                        <const value="0.7817984849823265" />
                        <const value="0.8308781423624652" />
                      </sub>
                    </div>
                  </div>
                  <div>
                    <add>
                      <time />
                      <segment_id />
                    </add>
                    <mul>
                      <time />
                      <sub>
                        <pi />
                        <time />
                      </sub>
                    </mul>
                  </div>
                </sub>
              </sin>
              <div>
                <sub>
                  <pi />
                  <pi />
                </sub>
                <segment_id />
              </div>
            </div>
            <div>
              <sub>
                <sub>
                  <pi />
                  <time />
                </sub>
                <cos>
                  <time />
                </cos>
              </sub>
              <mul>
                <time />
                <sub>
                  <pi />
                  <time />
                </sub>
              </mul>
            </div>
          </sub>
        </sin>
        <sin>
          <add>
            <sub>
              <pi />
              <segment_id />
            </sub>
            <add>
              <pi />
              <time />
            </add>
          </add>
        </sin>
      </div>
    </horizontal>
    <vertical>
      <sub>
        <sub>
          <sub>
            <sin>
              <sub>
                <add>
                  <pi />
                  <sub>
                    <sub>
                      <sub>
                        <div>
                          <sub>
                            <const value="0.39004797758590337" />
                            <div>
                              <sub>
                                <const value="0.9066863161419436" />
                                <adf />
                              </sub>
                              <pi />
                            </div>
                          </sub>
                          <cos>
                            <sub>
                              <add>
                                <pi />
                                <cos>
                                  <sub>
                                    <sin>
                                      <adf />
                                    </sin>
                                    <adf />
                                  </sub>
                                </cos>
                              </add>
                              <adf />
                            </sub>
                          </cos>
                        </div>
                        <adf />
                      </sub>
                      <adf />
                    </sub>
                    <mul>
                      <adf />
                      <segment_id />
                    </mul>
                  </sub>
                </add>
                <adf />
              </sub>
            </sin>
            <adf />
          </sub>
          <adf />
        </sub>
        <mul>
          <adf />
          <segment_id />
        </mul>
      </sub>
    </vertical>
  </genome>
</genomes>
