<?xml version="1.0" encoding="UTF-8"?>
<genome version="2">
  <lrf orientation="36" range="236" threshold="103" />
  <horizontal>
    <cos>
      <sub>
        <cos>
          <add>
            <sub>
              <add>
                <const value="1.4785240784675615" />
                <time />
              </add>
              <segment_id />
            </sub>
            <add>
              <const value="1.4785240784675615" />
              <const value="1.5630150212263545" />
            </add>
          </add>
        </cos>
        <const value="1.6154319806467121" />
      </sub>
    </cos>
  </horizontal>
  <vertical>
    <adf />
  </vertical>
</genome>
