<?xml version="1.0" encoding="UTF-8"?>
<genome version="2">
  <lrf orientation="227" range="187" threshold="154" />
  <horizontal>
    <div>
      <add>
        <segment_id />
        <time />
      </add>
      <sin>
        <sin>
          <cos>
            <sub>
              <segment_id />
              <time />
            </sub>
          </cos>
        </sin>
      </sin>
    </div>
  </horizontal>
  <vertical>
    <div>
      <sub>
        <sub>
          <sub>
            <time />
            <const value="1.2447563321708182" />
          </sub>
          <cos>
            <time />
          </cos>
        </sub>
        <adf />
      </sub>
      <cos>
        <cos>
          <pi />
        </cos>
      </cos>
    </div>
  </vertical>
</genome>
