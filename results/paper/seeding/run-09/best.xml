<?xml version="1.0" encoding="UTF-8"?>
<genome version="2">
  <lrf orientation="123" range="44" threshold="169" />
  <horizontal>
    <mul>
      <add>
        <add>
          <add>
            <time />
            <add>
              <pi />
              <time />
            </add>
          </add>
          <add>
            <div>
              <pi />
              <mul>
                <pi />
                <time />
              </mul>
            </div>
            <segment_id />
          </add>
        </add>
        <div>
          <add>
            <div>
              <lrf />
              <const value="1.0536315057051462" />
            </div>
            <time />
          </add>
          <add>
            <cos>
              <sin>
                <pi />
              </sin>
            </cos>
            <div>
              <add>
                <lrf />
                <pi />
              </add>
              <lrf />
            </div>
          </add>
        </div>
      </add>
      <sub>
        <div>
          <pi />
          <mul>
            <pi />
            <time />
          </mul>
        </div>
        <cos>
          <add>
            <segment_id />
            <time />
          </add>
        </cos>
      </sub>
    </mul>
  </horizontal>
  <vertical>
    <add>
      <sub>
        <sin>
          <const value="1.140512820091212" />
        </sin>
        <add>
          <sin>
            <const value="1.9214779572197362" />
          </sin>
          <adf />
        </add>
      </sub>
      <mul>
        <mul>
          <div>
            <const value="0.41301224198186515" />
            <segment_id />
          </div>
          <cos>
            <sub>
              <const value="1.6133416409268935" />
              <const value="0.6949605665262237" />
            </sub>
          </cos>
        </mul>
        <mul>
          <cos>
            <sin>
              <pi />
            </sin>
          </cos>
          <sin>
            <mul>
              <time />
              <segment_id />
            </mul>
          </sin>
        </mul>
      </mul>
    </add>
  </vertical>
</genome>
