<?xml version="1.0" encoding="UTF-8"?>
<genome version="1">
  <lrf orientation="194" range="162" threshold="243" />
  <horizontal>
    <sub>
      <add>
        <add>
          <cos>
            <add>
              <time />
              <pi />
            </add>
          </cos>
          <div>
            <mul>
              <div>
                <sin>
                  <sub>
                    <const value="1.0663476934459566" />
                    <lrf />
                  </sub>
                </sin>
                <add>
                  <cos>
                    <div>
                      <segment_id />
                      <pi />
                    </div>
                  </cos>
                  <div>
                    <add>
                      <pi />
                      <const value="1.4181962084480522" />
                    </add>
                    <div>
                      <pi />
                      <time />
                    </div>
                  </div>
                </add>
              </div>
              <mul>
                <mul>
                  <sub>
                    <pi />
                    <lrf />
                  </sub>
                  <cos>
                    <pi />
                  </cos>
                </mul>
                <mul>
                  <cos>
                    <time />
                  </cos>
                  <sub>
                    <pi />
                    <sin>
                      <cos>
                        <const value="1.8750782264490766" />
                      </cos>
                    </sin>
                  </sub>
                </mul>
              </mul>
            </mul>
            <sub>
              <sub>
                <const value="1.2199735585874405" />
                <segment_id />
              </sub>
              <sub>
                <time />
                <const value="1.1879802361839333" />
              </sub>
            </sub>
          </div>
        </add>
        <sub>
          <add>
            <div>
              <time />
              <time />
            </div>
            <sin>
              <time />
            </sin>
          </add>
          <sub>
            <sub>
              <add>
                <div>
                  <time />
                  <time />
                </div>
                <sin>
                  <time />
                </sin>
              </add>
              <sub>
                <sin>
                  <const value="1.7563279469310977" />
                </sin>
                <mul>
                  <div>
                    <sin>
                      <const value="0.014071343812826154" />
                    </sin>
                    <sub>
                      <time />
                      <pi />
                    </sub>
                  </div>
                  <cos>
                    <sin>
                      <time />
                    </sin>
                  </cos>
                </mul>
              </sub>
            </sub>
            <mul>
              <div>
                <sin>
                  <const value="0.014071343812826154" />
                </sin>
                <sub>
                  <time />
                  <pi />
                </sub>
              </div>
              <cos>
                <sin>
                  <time />
                </sin>
              </cos>
            </mul>
          </sub>
        </sub>
      </add>
      <div>
        <time />
        <mul>
          <div>
            <sin>
              <sub>
                <const value="1.0663476934459566" />
                <lrf />
              </sub>
            </sin>
            <add>
              <cos>
                <div>
                  <segment_id />
                  <pi />
                </div>
              </cos>
              <div>
                <add>
                  <pi />
                  <const value="1.4181962084480522" />
                </add>
                <div>
                  <pi />
                  <time />
                </div>
              </div>
            </add>
          </div>
          <mul>
            <mul>
              <sub>
                <pi />
                <lrf />
              </sub>
              <cos>
                <pi />
              </cos>
            </mul>
            <mul>
              <cos>
                <time />
              </cos>
              <sub>
                <pi />
                <sin>
                  <cos>
                    <const value="1.8750782264490766" />
                  </cos>
                </sin>
              </sub>
            </mul>
          </mul>
        </mul>
      </div>
    </sub>
  </horizontal>
  <vertical>
    <sub>
      <div>
        <sin>
          <cos>
            <sin>
              <segment_id />
            </sin>
          </cos>
        </sin>
        <sin>
          <sin>
            <time />
          </sin>
        </sin>
      </div>
      <sub>
        <segment_id />
        <add>
          <cos>
            <sin>
              <cos>
                <sin>
                  <cos>
                    <pi />
                  </cos>
                </sin>
              </cos>
            </sin>
          </cos>
          <cos>
            <cos>
              <adf />
            </cos>
          </cos>
        </add>
      </sub>
    </sub>
  </vertical>
</genome>
