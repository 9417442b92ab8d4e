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
              <pi />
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
              <const value="0.06978940603652695" />
              <segment_id />
            </add>
            <div>
              <segment_id />
              <adf />
            </div>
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
        <sin>
          <mul>
            <sub>
              <segment_id />
              <const value="1.542459579132176" />
            </sub>
            <div>
              <segment_id />
              <pi />
            </div>
          </mul>
        </sin>
      </mul>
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
          <add>
            <adf />
            <const value="1.0083237331691002" />
          </add>
          <mul>
            <pi />
            <segment_id />
          </mul>
        </sub>
      </sub>
    </mul>
  </vertical>
</genome>
