<?xml version="1.0" encoding="UTF-8"?>
<genome version="2">
  <lrf orientation="74" range="8" threshold="48" />
  <horizontal>
    <add>
      <mul>
        <sin>
          <sub>
            <add>
              <const value="1.9271332243561041" />
              <segment_id />
            </add>
            <time />
          </sub>
        </sin>
        <add>
          <sub>
            <mul>
              <time />
              <const value="1.7030839226057064" />
            </mul>
            <sin>
              <time />
            </sin>
          </sub>
          <div>
            <mul>
              <sin>
                <sub>
                  <add>
                    <const value="1.9271332243561041" />
                    <segment_id />
                  </add>
                  <time />
                </sub>
              </sin>
              <add>
                <sub>
                  <mul>
                    <time />
                    <const value="1.7030839226057064" />
                  </mul>
                  <sin>
                    <time />
                  </sin>
                </sub>
                <div>
                  <pi />
                  <sub>
                    <cos>
                      <div>
                        <segment_id />
                        <pi />
                      </div>
                    </cos>
                    <time />
                  </sub>
                </div>
              </add>
            </mul>
            <sub>
              <cos>
                <div>
                  <segment_id />
                  <pi />
                </div>
              </cos>
              <time />
            </sub>
          </div>
        </add>
      </mul>
      <mul>
        <lrf />
        <sub>
          <const value="1.3608492774702703" />
          <div>
            <cos>
              <add>
                <sub>
                  <pi />
                  <time />
                </sub>
                <lrf />
              </add>
            </cos>
            <div>
              <add>
                <add>
                  <pi />
                  <lrf />
                </add>
                <cos>
                  <const value="0.826228657982762" />
                </cos>
              </add>
              <add>
                <sub>
                  <cos>
                    <add>
                      <div>
                        <segment_id />
                        <lrf />
                      </div>
                      <pi />
                    </add>
                  </cos>
                  <mul>
                    <add>
                      <div>
                        <const value="0.9903414152110133" />
                        <segment_id />
                      </div>
                      <cos>
                        <const value="0.5960692006354411" />
                      </cos>
                    </add>
                    <mul>
                      <time />
                      <add>
                        <sin>
                          <mul>
                            <const value="1.9366411025029144" />
                            <const value="1.448573102914251" />
                          </mul>
                        </sin>
                        <segment_id />
                      </add>
                    </mul>
                  </mul>
                </sub>
                <div>
                  <sin>
                    <add>
                      <pi />
                      <const value="0.012271902476235663" />
                    </add>
                  </sin>
                  <segment_id />
                </div>
              </add>
            </div>
          </div>
        </sub>
      </mul>
    </add>
  </horizontal>
  <vertical>
    <add>
      <add>
        <add>
          <add>
            <add>
              <mul>
                <adf />
                <segment_id />
              </mul>
              <div>
                <adf />
                <pi />
              </div>
            </add>
            <sin>
              <sub>
                <mul>
                  <time />
                  <sin>
                    <mul>
                      <div>
                        <const value="1.6256104344129014" />
                        <segment_id />
                      </div>
                      <sub>
                        <time />
                        <segment_id />
                      </sub>
                    </mul>
                  </sin>
                </mul>
                <cos>
                  <segment_id />
                </cos>
              </sub>
            </sin>
          </add>
          <div>
            <adf />
            <pi />
          </div>
        </add>
        <mul>
          <adf />
          <segment_id />
        </mul>
      </add>
      <mul>
        <lrf />
        <add>
          <const value="0.09662713429412007" />
          <div>
            <mul>
              <mul>
                <sub>
                  <add>
                    <const value="1.123336076582763" />
                    <adf />
                  </add>
                  <sub>
                    <lrf />
                    <time />
                  </sub>
                </sub>
                <cos>
                  <mul>
                    <div>
                      <lrf />
                      <cos>
                        <sub>
                          <sub>
                            <time />
                            <time />
                          </sub>
                          <add>
                            <segment_id />
                            <adf />
                          </add>
                        </sub>
                      </cos>
                    </div>
                    <sin>
                      <lrf />
                    </sin>
                  </mul>
                </cos>
              </mul>
              <sub>
                <pi />
                <lrf />
              </sub>
            </mul>
            <sub>
              <lrf />
              <time />
            </sub>
          </div>
        </add>
      </mul>
    </add>
  </vertical>
</genome>
