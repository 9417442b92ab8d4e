<?xml version="1.0" encoding="UTF-8"?>
<genome version="2">
  <lrf orientation="97" range="13" threshold="118" />
  <horizontal>
    <sub>
      <div>
        <div>
          <segment_id />
          <pi />
        </div>
        <segment_id />
      </div>
      <sin>
        <sin>
          <lrf />
        </sin>
      </sin>
    </sub>
  </horizontal>
  <vertical>
    <sub>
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
      <sin>
        <sub>
          <lrf />
          <adf />
        </sub>
      </sin>
    </sub>
  </vertical>
</genome>
