<?xml version="1.0" encoding="UTF-8"?>
<genome version="1">
  <lrf orientation="58" range="103" threshold="226" />
  <horizontal>
    <div>
      <sin>
        <sub>
          <pi />
          <time />
        </sub>
      </sin>
      <sub>
        <cos>
          <lrf />
        </cos>
        <add>
          <sin>
            <pi />
          </sin>
          <cos>
            <div>
              <const value="1.9774923920658882" />
              <segment_id />
            </div>
          </cos>
        </add>
      </sub>
    </div>
  </horizontal>
  <vertical>
    <mul>
      <sub>
        <adf />
        <const value="1.7869898304392062" />
      </sub>
      <add>
        <segment_id />
        <div>
          <mul>
            <cos>
              <mul>
                <pi />
                <time />
              </mul>
            </cos>
            <cos>
              <div>
                <adf />
                <pi />
              </div>
            </cos>
          </mul>
          <div>
            <div>
              <sin>
                <pi />
              </sin>
              <sin>
                <adf />
              </sin>
            </div>
            <mul>
              <cos>
                <segment_id />
              </cos>
              <add>
                <const value="0.6886824806684768" />
                <lrf />
              </add>
            </mul>
          </div>
        </div>
      </add>
    </mul>
  </vertical>
</genome>
