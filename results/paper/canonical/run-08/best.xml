<?xml version="1.0" encoding="UTF-8"?>
<genome version="2">
  <lrf orientation="38" range="219" threshold="73" />
  <horizontal>
    <mul>
      <sub>
        <div>
          <sub>
            <div>
              <add>
                <const value="0.3124295732843507" />
                <time />
              </add>
              <pi />
            </div>
            <add>
              <const value="0.3124295732843507" />
              <time />
            </add>
          </sub>
          <sin>
            <segment_id />
          </sin>
        </div>
        <sub>
          <sin>
            <sin>
              <div>
                <sin>
                  <div>
                    <sub>
                      <segment_id />
                      <time />
                    </sub>
                    <sin>
                      <const value="1.0509372057258253" />
                    </sin>
                  </div>
                </sin>
                <sin>
                  <const value="1.0509372057258253" />
                </sin>
              </div>
            </sin>
          </sin>
          <mul>
            <mul>
              <pi />
              <pi />
            </mul>
            <add>
              <time />
              <lrf />
            </add>
          </mul>
        </sub>
      </sub>
      <sin>
        <sub>
          <add>
            <segment_id />
            <pi />
          </add>
          <add>
            <const value="0.3124295732843507" />
            <time />
          </add>
        </sub>
      </sin>
    </mul>
  </horizontal>
  <vertical>
    <div>
      <mul>
        <add>
          <adf />
          <cos>
            <sub>
              <const value="0.2323500564161547" />
              <segment_id />
            </sub>
          </cos>
        </add>
        <const value="0.11339827633000099" />
      </mul>
      <const value="0.11339827633000099" />
    </div>
  </vertical>
</genome>
