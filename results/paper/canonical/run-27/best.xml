<?xml version="1.0" encoding="UTF-8"?>
<genome version="2">
  <lrf orientation="106" range="210" threshold="100" />
  <horizontal>
    <mul>
      <sub>
        <sin>
          <const value="0.36572884345645296" />
        </sin>
        <mul>
          <sub>
            <sin>
              <add>
                <mul>
                  <cos>
                    <const value="0.6923970327045066" />
                  </cos>
                  <cos>
                    <sub>
                      <add>
                        <time />
                        <segment_id />
                      </add>
                      <mul>
                        <pi />
                        <div>
                          <cos>
                            <cos>
                              <add>
                                <time />
                                <segment_id />
                              </add>
                            </cos>
                          </cos>
                          <sin>
                            <const value="0.307300223024054" />
                          </sin>
                        </div>
                      </mul>
                    </sub>
                  </cos>
                </mul>
                <add>
                  <time />
                  <segment_id />
                </add>
              </add>
            </sin>
            <mul>
              <const value="1.6165299708521894" />
              <const value="1.2815523946700818" />
            </mul>
          </sub>
          <const value="1.2815523946700818" />
        </mul>
      </sub>
      <add>
        <div>
          <sin>
            <add>
              <lrf />
              <pi />
            </add>
          </sin>
          <sin>
            <sin>
              <segment_id />
            </sin>
          </sin>
        </div>
        <mul>
          <cos>
            <add>
              <time />
              <segment_id />
            </add>
          </cos>
          <add>
            <time />
            <const value="1.5486899517262707" />
          </add>
        </mul>
      </add>
    </mul>
  </horizontal>
  <vertical>
    <sub>
      <adf />
      <div>
        <sub>
          <adf />
          <div>
            <const value="1.1086057136030627" />
            <const value="0.4364091201348057" />
          </div>
        </sub>
        <const value="0.4364091201348057" />
      </div>
    </sub>
  </vertical>
</genome>
