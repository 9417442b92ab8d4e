<?xml version="1.0" encoding="UTF-8"?>
<genome version="2">
  <lrf orientation="105" range="236" threshold="27" />
  <horizontal>
    <sub>
      <sin>
        <sub>
          <sin>
            <sin>
              <pi />
            </sin>
          </sin>
          <sub>
            <const value="0.07974833322920238" />
            <sin>
              <pi />
            </sin>
          </sub>
        </sub>
      </sin>
      <sub>
        <const value="0.07974833322920238" />
        <sin>
          <pi />
        </sin>
      </sub>
    </sub>
  </horizontal>
  <vertical>
    <cos>
      <add>
        <sub>
          <segment_id />
          <time />
        </sub>
        <sin>
          <cos>
            <cos>
              <add>
                <sub>
                  <segment_id />
                  <time />
                </sub>
                <sin>
                  <cos>
                    <sub>
                      <div>
                        <const value="1.0136879112092456" />
                        <time />
                      </div>
                      <sub>
                        <cos>
                          <cos>
                            <segment_id />
                          </cos>
                        </cos>
                        <div>
                          <cos>
                            <cos>
                              <segment_id />
                            </cos>
                          </cos>
                          <time />
                        </div>
                      </sub>
                    </sub>
                  </cos>
                </sin>
              </add>
            </cos>
          </cos>
        </sin>
      </add>
    </cos>
  </vertical>
</genome>
