<?xml version="1.0" encoding="UTF-8"?>
<genome version="2">
  <lrf orientation="110" range="57" threshold="238" />
  <horizontal>
    <div>
      <sin>
        <div>
          <sin>
            <add>
              <pi />
              <time />
            </add>
          </sin>
          <sin>
            <mul>
              <const value="1.9883145765100365" />
              <div>
                <sin>
                  <div>
                    <const value="1.0613609994990483" />
                    <sin>
                      <mul>
                        <const value="1.9883145765100365" />
                        <sin>
                          <div>
                            <pi />
                            <const value="1.0613609994990483" />
                          </div>
                        </sin>
                      </mul>
                    </sin>
                  </div>
                </sin>
                <sin>
                  <mul>
                    <const value="1.9883145765100365" />
                    <sin>
                      <div>
                        <pi />
                        <const value="1.0613609994990483" />
                      </div>
                    </sin>
                  </mul>
                </sin>
              </div>
            </mul>
          </sin>
        </div>
      </sin>
      <sin>
        <mul>
          <const value="1.9883145765100365" />
          <sin>
            <div>
              <pi />
              <const value="1.0613609994990483" />
            </div>
          </sin>
        </mul>
      </sin>
    </div>
  </horizontal>
  <vertical>
    <add>
      <sin>
        <segment_id />
      </sin>
      <add>
        <sin>
          <segment_id />
        </sin>
        <add>
          <sin>
            <segment_id />
          </sin>
          <add>
            <sin>
              <segment_id />
            </sin>
            <mul>
              <const value="1.8947004123657254" />
              <adf />
            </mul>
          </add>
        </add>
      </add>
    </add>
  </vertical>
</genome>
