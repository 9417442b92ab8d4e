<?xml version="1.0" encoding="UTF-8"?>
<genome version="1">
  <lrf orientation="145" range="161" threshold="3" />
  <horizontal>
    <add>
      <sin>
        <mul>
          <cos>
            <add>
              <const value="0.18227839846448846" />
              <time />
            </add>
          </cos>
          <cos>
            <sin>
              <const value="1.0496522243879791" />
            </sin>
          </cos>
        </mul>
      </sin>
      <div>
        <div>
          <lrf />
          <const value="0.39675143682123837" />
        </div>
        <cos>
          <add>
            <sin>
              <sub>
                <lrf />
                <segment_id />
              </sub>
            </sin>
            <sin>
              <cos>
                <segment_id />
              </cos>
            </sin>
          </add>
        </cos>
      </div>
    </add>
  </horizontal>
  <vertical>
    <add>
      <mul>
        <sin>
          <add>
            <mul>
              <pi />
              <const value="1.5480041087821463" />
            </mul>
            <mul>
              <sub>
                <sub>
                  <segment_id />
                  <adf />
                </sub>
                <cos>
                  <sin>
                    <segment_id />
                  </sin>
                </cos>
              </sub>
              <pi />
            </mul>
          </add>
        </sin>
        <div>
          <add>
            <cos>
              <const value="0.7365364493490618" />
            </cos>
            <add>
              <const value="1.3908269146754595" />
              <const value="1.354026487778156" />
            </add>
          </add>
          <cos>
            <div>
              <time />
              <segment_id />
            </div>
          </cos>
        </div>
      </mul>
      <sub>
        <const value="0.09933650693500384" />
        <div>
          <cos>
            <div>
              <div>
                <lrf />
                <adf />
              </div>
              <add>
                <div>
                  <mul>
                    <adf />
                    <lrf />
                  </mul>
                  <sin>
                    <cos>
                      <const value="0.7248218338663697" />
                    </cos>
                  </sin>
                </div>
                <adf />
              </add>
            </div>
          </cos>
          <add>
            <mul>
              <sin>
                <adf />
              </sin>
              <sub>
                <adf />
                <pi />
              </sub>
            </mul>
            <sin>
              <add>
                <segment_id />
                <lrf />
              </add>
            </sin>
          </add>
        </div>
      </sub>
    </add>
  </vertical>
</genome>
