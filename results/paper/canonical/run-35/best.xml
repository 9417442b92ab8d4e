<?xml version="1.0" encoding="UTF-8"?>
<genome version="2">
  <lrf orientation="48" range="15" threshold="182" />
  <horizontal>
    <sub>
      <add>
        <lrf />
        <mul>
          <sub>
            <mul>
              <segment_id />
              <lrf />
            </mul>
            <div>
              <segment_id />
              <const value="1.6825591600614078" />
            </div>
          </sub>
          <cos>
            <mul>
              <time />
              <const value="0.6338439101642381" />
            </mul>
          </cos>
        </mul>
      </add>
      <div>
        <sin>
          <add>
            <segment_id />
            <time />
          </add>
        </sin>
        <div>
          <sub>
            <sin>
              <sub>
                <sub>
                  <pi />
                  <time />
                </sub>
                <cos>
                  <segment_id />
                </cos>
              </sub>
            </sin>
            <add>
              <pi />
              <lrf />
            </add>
          </sub>
          <sub>
            <sub>
              <mul>
                <add>
                  <pi />
                  <lrf />
                </add>
                <time />
              </mul>
              <add>
                <const value="1.623099484679181" />
                <segment_id />
              </add>
            </sub>
            <mul>
              <lrf />
              <pi />
            </mul>
          </sub>
        </div>
      </div>
    </sub>
  </horizontal>
  <vertical>
    <sub>
      <mul>
        <const value="0.7561428347221169" />
        <adf />
      </mul>
      <cos>
        <div>
          <time />
          <div>
            <add>
              <sin>
                <div>
                  <time />
                  <sin>
                    <div>
                      <time />
                      <pi />
                    </div>
                  </sin>
                </div>
              </sin>
              <mul>
                <sin>
                  <const value="1.6032526964084757" />
                </sin>
                <cos>
                  <time />
                </cos>
              </mul>
            </add>
            <mul>
              <mul>
                <lrf />
                <time />
              </mul>
              <sin>
                <sin>
                  <adf />
                </sin>
              </sin>
            </mul>
          </div>
        </div>
      </cos>
    </sub>
  </vertical>
</genome>
