<?xml version="1.0" encoding="UTF-8"?>
<genome version="2">
  <lrf orientation="3" range="178" threshold="71" />
  <horizontal>
    <cos>
      <sub>
        <sub>
          <add>
            <time />
            <lrf />
          </add>
          <sub>
            <segment_id />
            <pi />
          </sub>
        </sub>
        <sin>
          <lrf />
        </sin>
      </sub>
    </cos>
  </horizontal>
  <vertical>
    <sub>
      <sin>
        <mul>
          <const value="0.37472774202068493" />
          <lrf />
        </mul>
      </sin>
      <sub>
        <sin>
          <time />
        </sin>
        <div>
          <adf />
          <const value="0.5906126720264784" />
        </div>
      </sub>
    </sub>
  </vertical>
</genome>
