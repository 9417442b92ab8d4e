<?xml version="1.0" encoding="UTF-8"?>
<genomes version="1">
  <genome version="1" fitness="38.20306412915047">
    <lrf orientation="68" range="207" threshold="47" />
    <horizontal>
      <div>
        <cos>
          <cos>
            <div>
              <mul>
                <time />
                <segment_id />
              </mul>
              <add>
                <time />
                <const value="0.37359308282841863" />
              </add>
            </div>
          </cos>
        </cos>
        <add>
          <sin>
            <add>
              <mul>
                <const value="0.5074624253365607" />
                <segment_id />
              </mul>
              <sub>
                <pi />
                <time />
              </sub>
            </add>
          </sin>
          <sin>
            <cos>
              <add>
                <const value="1.5821049480263565" />
                <time />
              </add>
            </cos>
          </sin>
        </add>
      </div>
    </horizontal>
    <vertical>
      <div>
        <cos>
          <sin>
            <add>
              <div>
                <time />
                <segment_id />
              </div>
              <mul>
                <pi />
                <pi />
              </mul>
            </add>
          </sin>
        </cos>
        <div>
          <div>
            <sub>
              <add>
                <pi />
                <adf />
              </add>
              <mul>
                <adf />
                <adf />
              </mul>
            </sub>
            <div>
              <sub>
                <pi />
                <const value="0.9768139363662722" />
              </sub>
              <cos>
                <adf />
              </cos>
            </div>
          </div>
          <sin>
            <mul>
              <sin>
                <segment_id />
              </sin>
              <sub>
                <segment_id />
                <pi />
              </sub>
            </mul>
          </sin>
        </div>
      </div>
    </vertical>
  </genome>
  <genome version="1" fitness="30.85185314374594">
    <lrf orientation="68" range="207" threshold="47" />
    <horizontal>
      <div>
        <cos>
          <cos>
            <cos>
              <segment_id />
            </cos>
          </cos>
        </cos>
        <add>
          <sin>
            <add>
              <cos>
                <cos>
                  <segment_id />
                </cos>
              </cos>
              <sub>
                <sin>
                  <segment_id />
                </sin>
                <time />
              </sub>
            </add>
          </sin>
          <sin>
            <cos>
              <add>
                <const value="1.5821049480263565" />
                <time />
              </add>
            </cos>
          </sin>
        </add>
      </div>
    </horizontal>
    <vertical>
      <div>
        <cos>
          <sin>
            <mul>
              <sub>
                <div>
                  <adf />
                  <const value="1.861276139810716" />
                </div>
                <mul>
                  <segment_id />
                  <segment_id />
                </mul>
              </sub>
              <sin>
                <div>
                  <time />
                  <const value="1.96046762924096" />
                </div>
              </sin>
            </mul>
          </sin>
        </cos>
        <div>
          <div>
            <sub>
              <div>
                <div>
                  <cos>
                    <const value="0.5275660018795345" />
                  </cos>
                  <const value="1.5541340111669513" />
                </div>
                <const value="1.2965810516814937" />
              </div>
              <mul>
                <adf />
                <adf />
              </mul>
            </sub>
            <div>
              <sub>
                <pi />
                <const value="0.9768139363662722" />
              </sub>
              <cos>
                <adf />
              </cos>
            </div>
          </div>
          <mul>
            <pi />
            <pi />
          </mul>
        </div>
      </div>
    </vertical>
  </genome>
  <genome version="1" fitness="29.32741505241708">
    <lrf orientation="68" range="207" threshold="47" />
    <horizontal>
      <div>
        <cos>
          <cos>
            <div>
              <mul>
                <time />
                <segment_id />
              </mul>
              <add>
                <time />
                <const value="0.37359308282841863" />
              </add>
            </div>
          </cos>
        </cos>
        <sin>
          <add>
            <mul>
              <const value="0.5074624253365607" />
              <segment_id />
            </mul>
            <sub>
              <pi />
              <time />
            </sub>
          </add>
        </sin>
      </div>
    </horizontal>
    <vertical>
      <div>
        <cos>
          <sin>
            <add>
              <div>
                <time />
                <segment_id />
              </div>
              <mul>
                <pi />
                <pi />
              </mul>
            </add>
          </sin>
        </cos>
        <div>
          <div>
            <sub>
              <add>
                <pi />
                <adf />
              </add>
              <mul>
                <adf />
                <adf />
              </mul>
            </sub>
            <div>
              <sub>
                <add>
                  <mul>
                    <sub>
                      <div>
                        <adf />
                        <const value="1.861276139810716" />
                      </div>
                      <mul>
                        <segment_id />
                        <segment_id />
                      </mul>
                    </sub>
                    <sin>
                      <div>
                        <time />
                        <const value="1.96046762924096" />
                      </div>
                    </sin>
                  </mul>
                  <div>
                    <cos>
                      <add>
                        <const value="1.6743342884587626" />
                        <segment_id />
                      </add>
                    </cos>
                    <sin>
                      <sub>
                        <adf />
                        <segment_id />
                      </sub>
                    </sin>
                  </div>
                </add>
                <const value="0.9768139363662722" />
              </sub>
              <cos>
                <adf />
              </cos>
            </div>
          </div>
          <sin>
            <mul>
              <sin>
                <segment_id />
              </sin>
              <sub>
                <segment_id />
                <pi />
              </sub>
            </mul>
          </sin>
        </div>
      </div>
    </vertical>
  </genome>
  <genome version="1" fitness="29.22507868938336">
    <lrf orientation="68" range="207" threshold="47" />
    <horizontal>
      <div>
        <cos>
          <cos>
            <sin>
              <cos>
                <add>
                  <const value="1.5821049480263565" />
                  <time />
                </add>
              </cos>
            </sin>
          </cos>
        </cos>
        <sin>
          <add>
            <mul>
              <const value="0.5074624253365607" />
              <segment_id />
            </mul>
            <sub>
              <pi />
              <time />
            </sub>
          </add>
        </sin>
      </div>
    </horizontal>
    <vertical>
      <div>
        <cos>
          <sin>
            <add>
              <div>
                <time />
                <segment_id />
              </div>
              <mul>
                <pi />
                <pi />
              </mul>
            </add>
          </sin>
        </cos>
        <div>
          <div>
            <sub>
              <add>
                <pi />
                <adf />
              </add>
              <mul>
                <adf />
                <adf />
              </mul>
            </sub>
            <div>
              <sub>
                <add>
                  <mul>
                    <sub>
                      <div>
                        <adf />
                        <const value="1.861276139810716" />
                      </div>
                      <mul>
                        <segment_id />
                        <segment_id />
                      </mul>
                    </sub>
                    <sin>
                      <div>
                        <time />
                        <const value="1.96046762924096" />
                      </div>
                    </sin>
                  </mul>
                  <div>
                    <cos>
                      <add>
                        <const value="1.6743342884587626" />
                        <segment_id />
                      </add>
                    </cos>
                    <sin>
                      <sub>
                        <adf />
                        <segment_id />
                      </sub>
                    </sin>
                  </div>
                </add>
                <const value="0.9768139363662722" />
              </sub>
              <cos>
                <adf />
              </cos>
            </div>
          </div>
          <sin>
            <mul>
              <sin>
                <segment_id />
              </sin>
              <sub>
                <segment_id />
                <pi />
              </sub>
            </mul>
          </sin>
        </div>
      </div>
    </vertical>
  </genome>
  <genome version="1" fitness="28.223217950030648">
    <lrf orientation="68" range="207" threshold="47" />
    <horizontal>
      <div>
        <cos>
          <cos>
            <cos>
              <segment_id />
            </cos>
          </cos>
        </cos>
        <add>
          <sin>
            <add>
              <mul>
                <const value="0.5074624253365607" />
                <segment_id />
              </mul>
              <sub>
                <pi />
                <time />
              </sub>
            </add>
          </sin>
          <sin>
            <sub>
              <pi />
              <time />
            </sub>
          </sin>
        </add>
      </div>
    </horizontal>
    <vertical>
      <div>
        <cos>
          <sin>
            <add>
              <mul>
                <adf />
                <time />
              </mul>
              <mul>
                <pi />
                <pi />
              </mul>
            </add>
          </sin>
        </cos>
        <div>
          <div>
            <sub>
              <div>
                <div>
                  <cos>
                    <const value="0.5275660018795345" />
                  </cos>
                  <const value="1.5541340111669513" />
                </div>
                <const value="1.2965810516814937" />
              </div>
              <mul>
                <adf />
                <adf />
              </mul>
            </sub>
            <div>
              <sub>
                <pi />
                <const value="0.9768139363662722" />
              </sub>
              <cos>
                <adf />
              </cos>
            </div>
          </div>
          <mul>
            <pi />
            <pi />
          </mul>
        </div>
      </div>
    </vertical>
  </genome>
  <genome version="1" fitness="26.35274167666084">
    <lrf orientation="68" range="207" threshold="47" />
    <horizontal>
      <div>
        <cos>
          <cos>
            <add>
              <const value="1.5821049480263565" />
              <time />
            </add>
          </cos>
        </cos>
        <add>
          <sin>
            <add>
              <mul>
                <const value="0.5074624253365607" />
                <segment_id />
              </mul>
              <sub>
                <pi />
                <time />
              </sub>
            </add>
          </sin>
          <sin>
            <cos>
              <add>
                <const value="1.5821049480263565" />
                <time />
              </add>
            </cos>
          </sin>
        </add>
      </div>
    </horizontal>
    <vertical>
      <div>
        <cos>
          <sin>
            <add>
              <div>
                <time />
                <segment_id />
              </div>
              <mul>
                <pi />
                <pi />
              </mul>
            </add>
          </sin>
        </cos>
        <div>
          <div>
            <sub>
              <add>
                <pi />
                <adf />
              </add>
              <mul>
                <adf />
                <adf />
              </mul>
            </sub>
            <div>
              <sub>
                <add>
                  <mul>
                    <sub>
                      <div>
                        <adf />
                        <const value="1.861276139810716" />
                      </div>
                      <mul>
                        <segment_id />
                        <segment_id />
                      </mul>
                    </sub>
                    <sin>
                      <div>
                        <time />
                        <const value="1.96046762924096" />
                      </div>
                    </sin>
                  </mul>
                  <div>
                    <cos>
                      <add>
                        <const value="1.6743342884587626" />
                        <segment_id />
                      </add>
                    </cos>
                    <sin>
                      <sub>
                        <adf />
                        <segment_id />
                      </sub>
                    </sin>
                  </div>
                </add>
                <const value="0.9768139363662722" />
              </sub>
              <cos>
                <adf />
              </cos>
            </div>
          </div>
          <sin>
            <mul>
              <sin>
                <segment_id />
              </sin>
              <sub>
                <segment_id />
                <pi />
              </sub>
            </mul>
          </sin>
        </div>
      </div>
    </vertical>
  </genome>
</genomes>
