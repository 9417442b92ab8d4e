<?xml version="1.0" encoding="UTF-8"?>
<genomes version="1">
  <genome version="1" fitness="17.56581791582076">
    <lrf orientation="169" range="78" threshold="207" />
    <horizontal>
      <sub>
        <segment_id />
        <div>
          <segment_id />
          <sin>
            <sin>
              <div>
                <div>
                  <segment_id />
                  <sin>
                    <sin>
                      <div>
                        <sin>
                          <segment_id />
                        </sin>
                        <div>
                          <sin>
                            <div>
                              <sin>
                                <segment_id />
                              </sin>
                              <add>
                                <time />
                                <segment_id />
                              </add>
                            </div>
                          </sin>
                          <pi />
                        </div>
                      </div>
                    </sin>
                  </sin>
                </div>
                <div>
                  <sin>
                    <div>
                      <sin>
                        <segment_id />
                      </sin>
                      <add>
                        <time />
                        <segment_id />
                      </add>
                    </div>
                  </sin>
                  <pi />
                </div>
              </div>
            </sin>
          </sin>
        </div>
      </sub>
    </horizontal>
    <vertical>
      <cos>
        <time />
      </cos>
    </vertical>
  </genome>
  <genome version="1" fitness="17.56581791582076">
    <lrf orientation="169" range="78" threshold="207" />
    <horizontal>
      <sub>
        <segment_id />
        <div>
          <segment_id />
          <sin>
            <sin>
              <div>
                <div>
                  <segment_id />
                  <sin>
                    <sin>
                      <div>
                        <sin>
                          <segment_id />
                        </sin>
                        <div>
                          <sin>
                            <div>
                              <sin>
                                <segment_id />
                              </sin>
                              <add>
                                <time />
                                <segment_id />
                              </add>
                            </div>
                          </sin>
                          <pi />
                        </div>
                      </div>
                    </sin>
                  </sin>
                </div>
                <div>
                  <sin>
                    <div>
                      <sin>
                        <segment_id />
                      </sin>
                      <add>
                        <time />
                        <segment_id />
                      </add>
                    </div>
                  </sin>
                  <pi />
                </div>
              </div>
            </sin>
          </sin>
        </div>
      </sub>
    </horizontal>
    <vertical>
      <cos>
        <time />
      </cos>
    </vertical>
  </genome>
  <genome version="1" fitness="17.56581791582076">
    <lrf orientation="169" range="78" threshold="207" />
    <horizontal>
      <sub>
        <segment_id />
        <div>
          <segment_id />
          <sin>
            <sin>
              <div>
                <div>
                  <segment_id />
                  <sin>
                    <sin>
                      <div>
                        <sin>
                          <segment_id />
                        </sin>
                        <div>
                          <sin>
                            <div>
                              <sin>
                                <segment_id />
                              </sin>
                              <add>
                                <time />
                                <segment_id />
                              </add>
                            </div>
                          </sin>
                          <pi />
                        </div>
                      </div>
                    </sin>
                  </sin>
                </div>
                <div>
                  <sin>
                    <div>
                      <sin>
                        <segment_id />
                      </sin>
                      <add>
                        <time />
                        <segment_id />
                      </add>
                    </div>
                  </sin>
                  <pi />
                </div>
              </div>
            </sin>
          </sin>
        </div>
      </sub>
    </horizontal>
    <vertical>
      <cos>
        <time />
      </cos>
    </vertical>
  </genome>
  <genome version="1" fitness="17.53551293896489">
    <lrf orientation="97" range="76" threshold="148" />
    <horizontal>
      <mul>
        <add>
          <mul>
            <add>
              <segment_id />
              <segment_id />
            </add>
            <add>
              <segment_id />
              <time />
            </add>
          </mul>
          <mul>
            <cos>
              <pi />
            </cos>
            <mul>
              <time />
              <pi />
            </mul>
          </mul>
        </add>
        <div>
          <mul>
            <cos>
              <const value="0.29708277485298007" />
            </cos>
            <sin>
              <time />
            </sin>
          </mul>
          <cos>
            <div>
              <const value="1.3570054704887553" />
              <const value="0.5166368494269886" />
            </div>
          </cos>
        </div>
      </mul>
    </horizontal>
    <vertical>
      <sub>
        <add>
          <add>
            <mul>
              <const value="1.9782475699918833" />
              <time />
            </mul>
            <sin>
              <div>
                <mul>
                  <segment_id />
                  <const value="0.732522913109668" />
                </mul>
                <div>
                  <time />
                  <pi />
                </div>
              </div>
            </sin>
          </add>
          <mul>
            <segment_id />
            <mul>
              <sub>
                <adf />
                <segment_id />
              </sub>
              <sin>
                <sub>
                  <sub>
                    <div>
                      <div>
                        <adf />
                        <segment_id />
                      </div>
                      <add>
                        <segment_id />
                        <segment_id />
                      </add>
                    </div>
                    <sub>
                      <sub>
                        <const value="0.2550485611189952" />
                        <segment_id />
                      </sub>
                      <sub>
                        <segment_id />
                        <time />
                      </sub>
                    </sub>
                  </sub>
                  <add>
                    <adf />
                    <segment_id />
                  </add>
                </sub>
              </sin>
            </mul>
          </mul>
        </add>
        <sin>
          <div>
            <mul>
              <segment_id />
              <const value="0.732522913109668" />
            </mul>
            <div>
              <time />
              <pi />
            </div>
          </div>
        </sin>
      </sub>
    </vertical>
  </genome>
  <genome version="1" fitness="14.585052942376636">
    <lrf orientation="169" range="78" threshold="207" />
    <horizontal>
      <sub>
        <segment_id />
        <div>
          <segment_id />
          <sin>
            <sin>
              <div>
                <div>
                  <segment_id />
                  <sin>
                    <sin>
                      <segment_id />
                    </sin>
                  </sin>
                </div>
                <div>
                  <sin>
                    <div>
                      <sin>
                        <segment_id />
                      </sin>
                      <add>
                        <time />
                        <segment_id />
                      </add>
                    </div>
                  </sin>
                  <pi />
                </div>
              </div>
            </sin>
          </sin>
        </div>
      </sub>
    </horizontal>
    <vertical>
      <cos>
        <time />
      </cos>
    </vertical>
  </genome>
  <genome version="1" fitness="14.223135557056233">
    <lrf orientation="97" range="76" threshold="148" />
    <horizontal>
      <mul>
        <add>
          <mul>
            <add>
              <segment_id />
              <segment_id />
            </add>
            <add>
              <segment_id />
              <time />
            </add>
          </mul>
          <mul>
            <cos>
              <pi />
            </cos>
            <mul>
              <time />
              <pi />
            </mul>
          </mul>
        </add>
        <div>
          <mul>
            <cos>
              <const value="0.29708277485298007" />
            </cos>
            <sin>
              <time />
            </sin>
          </mul>
          <cos>
            <div>
              <const value="1.3570054704887553" />
              <const value="0.5166368494269886" />
            </div>
          </cos>
        </div>
      </mul>
    </horizontal>
    <vertical>
      <sub>
        <add>
          <add>
            <mul>
              <const value="1.9782475699918833" />
              <time />
            </mul>
            <add>
              <time />
              <segment_id />
            </add>
          </add>
          <mul>
            <segment_id />
            <mul>
              <sub>
                <adf />
                <segment_id />
              </sub>
              <sin>
                <sub>
                  <sub>
                    <div>
                      <div>
                        <adf />
                        <segment_id />
                      </div>
                      <add>
                        <segment_id />
                        <segment_id />
                      </add>
                    </div>
                    <sub>
                      <sub>
                        <const value="0.2550485611189952" />
                        <segment_id />
                      </sub>
                      <sub>
                        <segment_id />
                        <time />
                      </sub>
                    </sub>
                  </sub>
                  <add>
                    <adf />
                    <segment_id />
                  </add>
                </sub>
              </sin>
            </mul>
          </mul>
        </add>
        <sin>
          <div>
            <mul>
              <segment_id />
              <const value="0.732522913109668" />
            </mul>
            <div>
              <time />
              <pi />
            </div>
          </div>
        </sin>
      </sub>
    </vertical>
  </genome>
</genomes>
