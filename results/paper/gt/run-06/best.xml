<?xml version="1.0" encoding="UTF-8"?>
<genome version="2">
  <lrf orientation="161" range="84" threshold="44" />
  <horizontal>
    <add>
      <div>
        <sin>
          <sub>
            <segment_id />
            <time />
          </sub>
        </sin>
        <sin>
          <const value="0.7873451913972782" />
        </sin>
      </div>
      <mul>
        <lrf />
        <mul>
          <const value="0.014324614106196565" />
          <mul>
            <cos>
              <div>
                <time />
                <pi />
              </div>
            </cos>
            <cos>
              <pi />
            </cos>
          </mul>
        </mul>
      </mul>
    </add>
  </horizontal>
  <vertical>
    <sub>
      <sin>
        <sub>
          <const value="0.01023457760407176" />
          <adf />
        </sub>
      </sin>
      <mul>
        <lrf />
        <div>
          <mul>
            <segment_id />
            <adf />
          </mul>
          <cos>
            <add>
              <lrf />
              <const value="0.427837181399336" />
            </add>
          </cos>
        </div>
      </mul>
    </sub>
  </vertical>
</genome>
