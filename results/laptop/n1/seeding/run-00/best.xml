<?xml version="1.0" encoding="UTF-8"?>
<genome version="1">
  <lrf orientation="169" range="78" threshold="207" />
  <horizontal>
    <sub>
      <segment_id />
      <div>
        <segment_id />
        <sin>
          <const value="0.31322007338180247" />
        </sin>
      </div>
    </sub>
  </horizontal>
  <vertical>
    <sin>
      <cos>
        <add>
          <sin>
            <cos>
              <time />
            </cos>
          </sin>
          <sin>
            <div>
              <sin>
                <div>
                  <time />
                  <const value="0.9601260095819377" />
                </div>
              </sin>
              <const value="0.9601260095819377" />
            </div>
          </sin>
        </add>
      </cos>
    </sin>
  </vertical>
</genome>
