<?xml version="1.0" encoding="UTF-8"?>
<genome version="1">
  <lrf orientation="171" range="228" threshold="238" />
  <horizontal>
    <sin>
      <sub>
        <time />
        <sin>
          <sub>
            <time />
            <sub>
              <pi />
              <sin>
                <sub>
                  <time />
                  <sin>
                    <sub>
                      <time />
                      <sub>
                        <pi />
                        <pi />
                      </sub>
                    </sub>
                  </sin>
                </sub>
              </sin>
            </sub>
          </sub>
        </sin>
      </sub>
    </sin>
  </horizontal>
  <vertical>
    <mul>
      <adf />
      <segment_id />
    </mul>
  </vertical>
</genome>
