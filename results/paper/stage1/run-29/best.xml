<?xml version="1.0" encoding="UTF-8"?>
<genome version="2">
  <lrf orientation="109" range="217" threshold="8" />
  <horizontal>
    <div>
      <div>
        <segment_id />
        <pi />
      </div>
      <segment_id />
    </div>
  </horizontal>
  <vertical>
    <sub>
      <sin>
        <sub>
          <mul>
            <const value="0.40654648620382106" />
            <pi />
          </mul>
          <sub>
            <time />
            <segment_id />
          </sub>
        </sub>
      </sin>
      <mul>
        <adf />
        <pi />
      </mul>
    </sub>
  </vertical>
</genome>
