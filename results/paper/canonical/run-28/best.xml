<?xml version="1.0" encoding="UTF-8"?>
<genome version="2">
  <lrf orientation="44" range="27" threshold="79" />
  <horizontal>
    <div>
      <cos>
        <add>
          <add>
            <time />
            <segment_id />
          </add>
          <sin>
            <pi />
          </sin>
        </add>
      </cos>
      <div>
        <div>
          <pi />
          <sin>
            <pi />
          </sin>
        </div>
        <sub>
          <time />
          <lrf />
        </sub>
      </div>
    </div>
  </horizontal>
  <vertical>
    <div>
      <sin>
        <div>
          <add>
            <lrf />
            <segment_id />
          </add>
          <div>
            <adf />
            <const value="1.3976204290903151" />
          </div>
        </div>
      </sin>
      <cos>
        <const value="1.5486832887453246" />
      </cos>
    </div>
  </vertical>
</genome>
