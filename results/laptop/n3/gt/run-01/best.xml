<?xml version="1.0" encoding="UTF-8"?>
<genome version="1">
  <lrf orientation="121" range="92" threshold="3" />
  <horizontal>
    <sub>
      <div>
        <mul>
          <add>
            <mul>
              <cos>
                <segment_id />
              </cos>
              <cos>
                <const value="1.622865163857621" />
              </cos>
            </mul>
            <add>
              <sin>
                <const value="0.3342291720176296" />
              </sin>
              <sub>
                <pi />
                <time />
              </sub>
            </add>
          </add>
          <cos>
            <div>
              <sub>
                <segment_id />
                <time />
              </sub>
              <div>
                <time />
                <time />
              </div>
            </div>
          </cos>
        </mul>
        <cos>
          <cos>
            <mul>
              <sub>
                <pi />
                <pi />
              </sub>
              <sub>
                <segment_id />
                <segment_id />
              </sub>
            </mul>
          </cos>
        </cos>
      </div>
      <div>
        <div>
          <time />
          <pi />
        </div>
        <mul>
          <sub>
            <div>
              <add>
                <sub>
                  <add>
                    <lrf />
                    <segment_id />
                  </add>
                  <add>
                    <pi />
                    <time />
                  </add>
                </sub>
                <sin>
                  <lrf />
                </sin>
              </add>
              <sub>
                <cos>
                  <pi />
                </cos>
                <mul>
                  <segment_id />
                  <pi />
                </mul>
              </sub>
            </div>
            <sin>
              <mul>
                <add>
                  <const value="0.8383711581321858" />
                  <const value="0.8188342826479797" />
                </add>
                <add>
                  <segment_id />
                  <segment_id />
                </add>
              </mul>
            </sin>
          </sub>
          <sin>
            <sin>
              <sub>
                <add>
                  <lrf />
                  <segment_id />
                </add>
                <add>
                  <pi />
                  <time />
                </add>
              </sub>
            </sin>
          </sin>
        </mul>
      </div>
    </sub>
  </horizontal>
  <vertical>
    <sub>
      <div>
        <cos>
          <sub>
            <sin>
              <adf />
            </sin>
            <add>
              <cos>
                <segment_id />
              </cos>
              <sin>
                <pi />
              </sin>
            </add>
          </sub>
        </cos>
        <sub>
          <mul>
            <mul>
              <mul>
                <time />
                <sin>
                  <time />
                </sin>
              </mul>
              <sin>
                <time />
              </sin>
            </mul>
            <add>
              <sin>
                <time />
              </sin>
              <add>
                <segment_id />
                <adf />
              </add>
            </add>
          </mul>
          <cos>
            <div>
              <add>
                <const value="1.6377584308706952" />
                <adf />
              </add>
              <div>
                <adf />
                <adf />
              </div>
            </div>
          </cos>
        </sub>
      </div>
      <sub>
        <add>
          <lrf />
          <adf />
        </add>
        <mul>
          <sin>
            <mul>
              <cos>
                <segment_id />
              </cos>
              <mul>
                <sin>
                  <time />
                </sin>
                <cos>
                  <const value="0.6758073833066813" />
                </cos>
              </mul>
            </mul>
          </sin>
          <add>
            <div>
              <sub>
                <div>
                  <pi />
                  <cos>
                    <segment_id />
                  </cos>
                </div>
                <cos>
                  <lrf />
                </cos>
              </sub>
              <sub>
                <cos>
                  <adf />
                </cos>
                <add>
                  <const value="1.6377584308706952" />
                  <adf />
                </add>
              </sub>
            </div>
            <sin>
              <sub>
                <sub>
                  <segment_id />
                  <pi />
                </sub>
                <add>
                  <const value="0.8429401618435992" />
                  <const value="1.884261589852136" />
                </add>
              </sub>
            </sin>
          </add>
        </mul>
      </sub>
    </sub>
  </vertical>
</genome>
