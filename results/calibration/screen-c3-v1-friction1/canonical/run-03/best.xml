<?xml version="1.0" encoding="UTF-8"?>
<genome version="2">
  <lrf orientation="75" range="250" threshold="172" />
  <horizontal>
    <sin>
      <add>
        <add>
          <add>
            <sub>
              <segment_id />
              <lrf />
            </sub>
            <add>
              <pi />
              <time />
            </add>
          </add>
          <add>
            <add>
              <time />
              <segment_id />
            </add>
            <sub>
              <const value="0.17344067083281178" />
              <segment_id />
            </sub>
          </add>
        </add>
        <add>
          <mul>
            <lrf />
            <lrf />
          </mul>
          <sin>
            <mul>
              <const value="1.9720282309151966" />
              <div>
                <segment_id />
                <time />
              </div>
            </mul>
          </sin>
        </add>
      </add>
    </sin>
  </horizontal>
  <vertical>
    <mul>
      <mul>
        <mul>
          <sub>
            <add>
              <cos>
                <mul>
                  <segment_id />
                  <pi />
                </mul>
              </cos>
              <sub>
                <sub>
                  <sub>
                    <segment_id />
                    <time />
                  </sub>
                  <sub>
                    <lrf />
                    <adf />
                  </sub>
                </sub>
                <sub>
                  <lrf />
                  <adf />
                </sub>
              </sub>
            </add>
            <sub>
              <sub>
                <segment_id />
                <time />
              </sub>
              <mul>
                <pi />
                <segment_id />
              </mul>
            </sub>
          </sub>
          <add>
            <add>
              <lrf />
              <time />
            </add>
            <sin>
              <const value="0.055084004416045884" />
            </sin>
          </add>
        </mul>
        <mul>
          <cos>
            <time />
          </cos>
          <adf />
        </mul>
      </mul>
      <sub>
        <add>
          <mul>
            <div>
              <segment_id />
              <pi />
            </div>
            <add>
              <div>
                <segment_id />
                <pi />
              </div>
              <sin>
                <const value="0.055084004416045884" />
              </sin>
            </add>
          </mul>
          <sub>
            <sub>
              <segment_id />
              <time />
            </sub>
            <sub>
              <lrf />
              <adf />
            </sub>
          </sub>
        </add>
        <sub>
          <time />
          <sin>
            <const value="0.055084004416045884" />
          </sin>
        </sub>
      </sub>
    </mul>
  </vertical>
</genome>
