<?xml version="1.0" encoding="UTF-8"?>
<genome version="1">
  <lrf orientation="1" range="135" threshold="171" />
  <horizontal>
    <sin>
      <time />
    </sin>
  </horizontal>
  <vertical>
    <mul>
      <sub>
        <mul>
          <cos>
            <time />
          </cos>
          <sub>
            <mul>
              <cos>
                <time />
              </cos>
              <sin>
                <adf />
              </sin>
            </mul>
            <sin>
              <sin>
                <time />
              </sin>
            </sin>
          </sub>
        </mul>
        <sin>
          <sin>
            <time />
          </sin>
        </sin>
      </sub>
      <cos>
        <sub>
          <sin>
            <time />
          </sin>
          <sin>
            <sin>
              <time />
            </sin>
          </sin>
        </sub>
      </cos>
    </mul>
  </vertical>
</genome>
