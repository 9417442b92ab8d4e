<?xml version="1.0" encoding="UTF-8"?>
<genomes version="1">
  <genome version="1" fitness="116.54777345271482">
    <lrf orientation="78" range="130" threshold="110" />
    <horizontal>
      <div>
        <div>
          <time />
          <cos>
            <const value="0.17002646820890588" />
          </cos>
        </div>
        <sin>
          <add>
            <segment_id />
            <time />
          </add>
        </sin>
      </div>
    </horizontal>
    <vertical>
      <sub>
        <cos>
          <time />
        </cos>
        <div>
          <cos>
            <div>
              <div>
                <const value="0.7161277368083427" />
                <segment_id />
              </div>
              <div>
                <time />
                <adf />
              </div>
            </div>
          </cos>
          <div>
            <cos>
              <div>
                <pi />
                <pi />
              </div>
            </cos>
            <div>
              <time />
              <adf />
            </div>
          </div>
        </div>
      </sub>
    </vertical>
  </genome>
  <genome version="1" fitness="73.99272219651546">
    <lrf orientation="78" range="130" threshold="110" />
    <horizontal>
      <div>
        <div>
          <time />
          <cos>
            <const value="0.17002646820890588" />
          </cos>
        </div>
        <sin>
          <add>
            <segment_id />
            <time />
          </add>
        </sin>
      </div>
    </horizontal>
    <vertical>
      <add>
        <adf />
        <time />
      </add>
    </vertical>
  </genome>
  <genome version="1" fitness="56.843610251652365">
    <lrf orientation="78" range="130" threshold="110" />
    <horizontal>
      <div>
        <add>
          <segment_id />
          <time />
        </add>
        <sin>
          <add>
            <segment_id />
            <time />
          </add>
        </sin>
      </div>
    </horizontal>
    <vertical>
      <sub>
        <add>
          <adf />
          <time />
        </add>
        <div>
          <time />
          <segment_id />
        </div>
      </sub>
    </vertical>
  </genome>
  <genome version="1" fitness="48.83120116040667">
    <lrf orientation="78" range="130" threshold="110" />
    <horizontal>
      <div>
        <const value="0.17002646820890588" />
        <sin>
          <add>
            <segment_id />
            <time />
          </add>
        </sin>
      </div>
    </horizontal>
    <vertical>
      <sub>
        <sin>
          <mul>
            <sub>
              <div>
                <sin>
                  <time />
                </sin>
                <adf />
              </div>
              <time />
            </sub>
            <time />
          </mul>
        </sin>
        <div>
          <cos>
            <div>
              <pi />
              <pi />
            </div>
          </cos>
          <div>
            <div>
              <const value="0.7161277368083427" />
              <segment_id />
            </div>
            <div>
              <time />
              <adf />
            </div>
          </div>
        </div>
      </sub>
    </vertical>
  </genome>
  <genome version="1" fitness="36.012060573665714">
    <lrf orientation="78" range="130" threshold="110" />
    <horizontal>
      <div>
        <div>
          <time />
          <cos>
            <const value="0.17002646820890588" />
          </cos>
        </div>
        <sin>
          <add>
            <segment_id />
            <time />
          </add>
        </sin>
      </div>
    </horizontal>
    <vertical>
      <sub>
        <cos>
          <time />
        </cos>
        <div>
          <cos>
            <div>
              <pi />
              <pi />
            </div>
          </cos>
          <div>
            <div>
              <const value="0.7161277368083427" />
              <segment_id />
            </div>
            <div>
              <time />
              <adf />
            </div>
          </div>
        </div>
      </sub>
    </vertical>
  </genome>
  <genome version="1" fitness="33.56761824550971">
    <lrf orientation="78" range="130" threshold="110" />
    <horizontal>
      <div>
        <div>
          <time />
          <cos>
            <const value="0.17002646820890588" />
          </cos>
        </div>
        <sin>
          <add>
            <segment_id />
            <time />
          </add>
        </sin>
      </div>
    </horizontal>
    <vertical>
      <sub>
        <sin>
          <mul>
            <sub>
              <div>
                <sin>
                  <time />
                </sin>
                <adf />
              </div>
              <time />
            </sub>
            <time />
          </mul>
        </sin>
        <div>
          <cos>
            <div>
              <pi />
              <pi />
            </div>
          </cos>
          <div>
            <div>
              <const value="0.7161277368083427" />
              <segment_id />
            </div>
            <div>
              <time />
              <adf />
            </div>
          </div>
        </div>
      </sub>
    </vertical>
  </genome>
</genomes>
