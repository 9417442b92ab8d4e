<?xml version="1.0" encoding="UTF-8"?>
<genome version="1">
  <lrf orientation="167" range="103" threshold="226" />
  <horizontal>
    <add>
      <sin>
        <mul>
          <mul>
            <sin>
              <segment_id />
            </sin>
            <sin>
              <const value="0.6049356194983924" />
            </sin>
          </mul>
          <add>
            <mul>
              <segment_id />
              <const value="0.5883606617820869" />
            </mul>
            <sin>
              <time />
            </sin>
          </add>
        </mul>
      </sin>
      <div>
        <lrf />
        <cos>
          <div>
            <add>
              <cos>
                <time />
              </cos>
              <cos>
                <time />
              </cos>
            </add>
            <mul>
              <cos>
                <time />
              </cos>
              <cos>
                <segment_id />
              </cos>
            </mul>
          </div>
        </cos>
      </div>
    </add>
  </horizontal>
  <vertical>
    <add>
      <sub>
        <const value="1.5452334561218828" />
        <pi />
      </sub>
      <sub>
        <const value="1.5779770281089225" />
        <div>
          <time />
          <const value="1.0378956574113052" />
        </div>
      </sub>
    </add>
  </vertical>
</genome>
