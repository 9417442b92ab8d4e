<?xml version="1.0" encoding="UTF-8"?>
<genome version="2">
  <lrf orientation="162" range="182" threshold="150" />
  <horizontal>
    <sub>
      <mul>
        <add>
          <add>
            <add>
              <time />
              <add>
                <const value="1.2945939166713716" />
                <cos>
                  <time />
                </cos>
              </add>
            </add>
            <sub>
              <sin>
                <time />
              </sin>
              <cos>
                <div>
                  <const value="0.8411007903657961" />
                  <const value="0.3566657228727421" />
                </div>
              </cos>
            </sub>
          </add>
          <div>
            <cos>
              <pi />
            </cos>
            <add>
              <pi />
              <time />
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
      <mul>
        <lrf />
        <mul>
          <sub>
            <time />
            <time />
          </sub>
          <add>
            <mul>
              <div>
                <mul>
                  <segment_id />
                  <div>
                    <segment_id />
                    <sin>
                      <segment_id />
                    </sin>
                  </div>
                </mul>
                <mul>
                  <cos>
                    <const value="1.5864151112679046" />
                  </cos>
                  <sin>
                    <add>
                      <lrf />
                      <segment_id />
                    </add>
                  </sin>
                </mul>
              </div>
              <mul>
                <sin>
                  <const value="0.6132644579544275" />
                </sin>
                <sub>
                  <time />
                  <lrf />
                </sub>
              </mul>
            </mul>
            <div>
              <sub>
                <segment_id />
                <add>
                  <lrf />
                  <segment_id />
                </add>
              </sub>
              <sin>
                <div>
                  <const value="1.0998616269753327" />
                  <const value="0.6088340571960884" />
                </div>
              </sin>
            </div>
          </add>
        </mul>
      </mul>
    </sub>
  </horizontal>
  <vertical>
    <add>
      <adf />
      <mul>
        <lrf />
        <div>
          <adf />
          <time />
        </div>
      </mul>
    </add>
  </vertical>
</genome>
