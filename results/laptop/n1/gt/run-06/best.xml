<?xml version="1.0" encoding="UTF-8"?>
<genome version="1">
  <lrf orientation="237" range="180" threshold="53" />
  <horizontal>
    <mul>
      <div>
        <cos>
          <cos>
            <cos>
              <segment_id />
            </cos>
          </cos>
        </cos>
        <add>
          <sin>
            <add>
              <mul>
                <const value="0.5074624253365607" />
                <segment_id />
              </mul>
              <sub>
                <pi />
                <time />
              </sub>
            </add>
          </sin>
          <sin>
            <sin>
              <sin>
                <sin>
                  <time />
                </sin>
              </sin>
            </sin>
          </sin>
        </add>
      </div>
      <add>
        <sub>
          <time />
          <lrf />
        </sub>
        <add>
          <sin>
            <sin>
              <sin>
                <time />
              </sin>
            </sin>
          </sin>
          <mul>
            <cos>
              <mul>
                <add>
                  <lrf />
                  <lrf />
                </add>
                <mul>
                  <time />
                  <lrf />
                </mul>
              </mul>
            </cos>
            <add>
              <mul>
                <const value="0.5074624253365607" />
                <segment_id />
              </mul>
              <sub>
                <pi />
                <time />
              </sub>
            </add>
          </mul>
        </add>
      </add>
    </mul>
  </horizontal>
  <vertical>
    <add>
      <div>
        <cos>
          <sin>
            <add>
              <mul>
                <adf />
                <time />
              </mul>
              <mul>
                <pi />
                <pi />
              </mul>
            </add>
          </sin>
        </cos>
        <div>
          <div>
            <sub>
              <div>
                <div>
                  <cos>
                    <const value="0.5275660018795345" />
                  </cos>
                  <const value="1.5541340111669513" />
                </div>
                <const value="1.2965810516814937" />
              </div>
              <mul>
                <adf />
                <adf />
              </mul>
            </sub>
            <div>
              <sub>
                <pi />
                <const value="0.9768139363662722" />
              </sub>
              <cos>
                <adf />
              </cos>
            </div>
          </div>
          <mul>
            <pi />
            <pi />
          </mul>
        </div>
      </div>
      <mul>
        <sin>
          <pi />
        </sin>
        <mul>
          <sin>
            <cos>
              <mul>
                <sub>
                  <time />
                  <const value="0.791345919784719" />
                </sub>
                <div>
                  <time />
                  <adf />
                </div>
              </mul>
            </cos>
          </sin>
          <sub>
            <mul>
              <add>
                <mul>
                  <sub>
                    <sin>
                      <segment_id />
                    </sin>
                    <adf />
                  </sub>
                  <time />
                </mul>
                <sub>
                  <const value="0.8167034065563707" />
                  <pi />
                </sub>
              </add>
              <sub>
                <add>
                  <time />
                  <time />
                </add>
                <sin>
                  <time />
                </sin>
              </sub>
            </mul>
            <sub>
              <const value="0.5800769357342748" />
              <segment_id />
            </sub>
          </sub>
        </mul>
      </mul>
    </add>
  </vertical>
</genome>
