<?xml version="1.0" encoding="UTF-8"?>
<genomes version="1">
  <genome version="1" fitness="41.034026231162755">
    <lrf orientation="31" range="97" threshold="186" />
    <horizontal>
      <add>
        <add>
          <cos>
            <add>
              <time />
              <pi />
            </add>
          </cos>
          <div>
            <cos>
              <time />
            </cos>
            <sub>
              <sub>
                <const value="1.2199735585874405" />
                <segment_id />
              </sub>
              <sub>
                <time />
                <const value="1.1879802361839333" />
              </sub>
            </sub>
          </div>
        </add>
        <sub>
          <add>
            <div>
              <time />
              <time />
            </div>
            <sin>
              <time />
            </sin>
          </add>
          <sub>
            <sin>
              <const value="1.7563279469310977" />
            </sin>
            <mul>
              <div>
                <sin>
                  <const value="0.014071343812826154" />
                </sin>
                <sub>
                  <time />
                  <pi />
                </sub>
              </div>
              <cos>
                <sin>
                  <time />
                </sin>
              </cos>
            </mul>
          </sub>
        </sub>
      </add>
    </horizontal>
    <vertical>
      <div>
        <sin>
          <cos>
            <div>
              <segment_id />
              <time />
            </div>
          </cos>
        </sin>
        <sin>
          <div>
            <div>
              <segment_id />
              <time />
            </div>
            <sin>
              <time />
            </sin>
          </div>
        </sin>
      </div>
    </vertical>
  </genome>
  <genome version="1" fitness="37.40993599759003">
    <lrf orientation="150" range="118" threshold="100" />
    <horizontal>
      <mul>
        <mul>
          <sin>
            <div>
              <sub>
                <const value="1.408862899866867" />
                <pi />
              </sub>
              <cos>
                <time />
              </cos>
            </div>
          </sin>
          <sub>
            <add>
              <add>
                <time />
                <const value="0.98064770827363" />
              </add>
              <div>
                <segment_id />
                <segment_id />
              </div>
            </add>
            <mul>
              <mul>
                <segment_id />
                <segment_id />
              </mul>
              <add>
                <segment_id />
                <pi />
              </add>
            </mul>
          </sub>
        </mul>
        <sub>
          <sin>
            <sub>
              <sub>
                <const value="1.2199735585874405" />
                <segment_id />
              </sub>
              <sub>
                <mul>
                  <pi />
                  <pi />
                </mul>
                <const value="1.1879802361839333" />
              </sub>
            </sub>
          </sin>
          <cos>
            <sin>
              <sub>
                <pi />
                <const value="1.087324581756657" />
              </sub>
            </sin>
          </cos>
        </sub>
      </mul>
    </horizontal>
    <vertical>
      <add>
        <add>
          <cos>
            <sub>
              <cos>
                <segment_id />
              </cos>
              <sub>
                <pi />
                <segment_id />
              </sub>
            </sub>
          </cos>
          <mul>
            <mul>
              <add>
                <pi />
                <pi />
              </add>
              <cos>
                <time />
              </cos>
            </mul>
            <div>
              <mul>
                <segment_id />
                <time />
              </mul>
              <sin>
                <const value="0.37709825204393255" />
              </sin>
            </div>
          </mul>
        </add>
        <sin>
          <div>
            <cos>
              <cos>
                <const value="0.4870427149801071" />
              </cos>
            </cos>
            <sin>
              <add>
                <adf />
                <segment_id />
              </add>
            </sin>
          </div>
        </sin>
      </add>
    </vertical>
  </genome>
  <genome version="1" fitness="37.40993599759003">
    <lrf orientation="150" range="118" threshold="100" />
    <horizontal>
      <mul>
        <mul>
          <sin>
            <div>
              <sub>
                <const value="1.408862899866867" />
                <pi />
              </sub>
              <cos>
                <time />
              </cos>
            </div>
          </sin>
          <sub>
            <add>
              <add>
                <time />
                <const value="0.98064770827363" />
              </add>
              <div>
                <segment_id />
                <segment_id />
              </div>
            </add>
            <mul>
              <mul>
                <segment_id />
                <segment_id />
              </mul>
              <add>
                <segment_id />
                <pi />
              </add>
            </mul>
          </sub>
        </mul>
        <sub>
          <sin>
            <sub>
              <sub>
                <const value="1.2199735585874405" />
                <segment_id />
              </sub>
              <sub>
                <mul>
                  <pi />
                  <pi />
                </mul>
                <const value="1.1879802361839333" />
              </sub>
            </sub>
          </sin>
          <cos>
            <sin>
              <sub>
                <pi />
                <const value="1.087324581756657" />
              </sub>
            </sin>
          </cos>
        </sub>
      </mul>
    </horizontal>
    <vertical>
      <add>
        <add>
          <cos>
            <sub>
              <cos>
                <segment_id />
              </cos>
              <sub>
                <pi />
                <segment_id />
              </sub>
            </sub>
          </cos>
          <mul>
            <mul>
              <add>
                <pi />
                <pi />
              </add>
              <cos>
                <time />
              </cos>
            </mul>
            <div>
              <mul>
                <segment_id />
                <time />
              </mul>
              <sin>
                <const value="0.37709825204393255" />
              </sin>
            </div>
          </mul>
        </add>
        <sin>
          <div>
            <cos>
              <cos>
                <const value="0.4870427149801071" />
              </cos>
            </cos>
            <sin>
              <add>
                <adf />
                <segment_id />
              </add>
            </sin>
          </div>
        </sin>
      </add>
    </vertical>
  </genome>
  <genome version="1" fitness="36.885064497597824">
    <lrf orientation="150" range="118" threshold="100" />
    <horizontal>
      <mul>
        <mul>
          <sin>
            <div>
              <time />
              <cos>
                <time />
              </cos>
            </div>
          </sin>
          <sub>
            <add>
              <add>
                <time />
                <const value="0.98064770827363" />
              </add>
              <div>
                <segment_id />
                <segment_id />
              </div>
            </add>
            <mul>
              <mul>
                <segment_id />
                <segment_id />
              </mul>
              <add>
                <segment_id />
                <pi />
              </add>
            </mul>
          </sub>
        </mul>
        <sub>
          <sin>
            <sub>
              <sub>
                <const value="1.2199735585874405" />
                <segment_id />
              </sub>
              <sub>
                <time />
                <const value="1.1879802361839333" />
              </sub>
            </sub>
          </sin>
          <cos>
            <sin>
              <sub>
                <pi />
                <const value="1.087324581756657" />
              </sub>
            </sin>
          </cos>
        </sub>
      </mul>
    </horizontal>
    <vertical>
      <add>
        <add>
          <cos>
            <sub>
              <cos>
                <segment_id />
              </cos>
              <sub>
                <pi />
                <segment_id />
              </sub>
            </sub>
          </cos>
          <mul>
            <mul>
              <add>
                <pi />
                <pi />
              </add>
              <cos>
                <time />
              </cos>
            </mul>
            <div>
              <mul>
                <segment_id />
                <time />
              </mul>
              <sin>
                <const value="0.37709825204393255" />
              </sin>
            </div>
          </mul>
        </add>
        <sin>
          <div>
            <cos>
              <cos>
                <const value="0.4870427149801071" />
              </cos>
            </cos>
            <sin>
              <add>
                <adf />
                <segment_id />
              </add>
            </sin>
          </div>
        </sin>
      </add>
    </vertical>
  </genome>
  <genome version="1" fitness="35.879587253534964">
    <lrf orientation="31" range="97" threshold="186" />
    <horizontal>
      <add>
        <add>
          <cos>
            <add>
              <time />
              <pi />
            </add>
          </cos>
          <div>
            <cos>
              <time />
            </cos>
            <sub>
              <sub>
                <const value="1.2199735585874405" />
                <segment_id />
              </sub>
              <sub>
                <time />
                <const value="1.1879802361839333" />
              </sub>
            </sub>
          </div>
        </add>
        <sub>
          <add>
            <div>
              <time />
              <time />
            </div>
            <sin>
              <time />
            </sin>
          </add>
          <sub>
            <sin>
              <const value="1.7563279469310977" />
            </sin>
            <mul>
              <div>
                <sin>
                  <const value="0.014071343812826154" />
                </sin>
                <sub>
                  <time />
                  <pi />
                </sub>
              </div>
              <cos>
                <sin>
                  <time />
                </sin>
              </cos>
            </mul>
          </sub>
        </sub>
      </add>
    </horizontal>
    <vertical>
      <div>
        <sin>
          <cos>
            <div>
              <sin>
                <time />
              </sin>
              <time />
            </div>
          </cos>
        </sin>
        <sin>
          <div>
            <div>
              <segment_id />
              <time />
            </div>
            <sin>
              <time />
            </sin>
          </div>
        </sin>
      </div>
    </vertical>
  </genome>
  <genome version="1" fitness="31.291472224094374">
    <lrf orientation="31" range="97" threshold="186" />
    <horizontal>
      <add>
        <add>
          <cos>
            <add>
              <time />
              <pi />
            </add>
          </cos>
          <div>
            <sin>
              <sub>
                <pi />
                <const value="1.087324581756657" />
              </sub>
            </sin>
            <sub>
              <sub>
                <const value="1.2199735585874405" />
                <segment_id />
              </sub>
              <sub>
                <time />
                <const value="1.1879802361839333" />
              </sub>
            </sub>
          </div>
        </add>
        <sub>
          <add>
            <div>
              <time />
              <time />
            </div>
            <sin>
              <time />
            </sin>
          </add>
          <sub>
            <sin>
              <const value="1.7563279469310977" />
            </sin>
            <mul>
              <div>
                <sin>
                  <const value="0.014071343812826154" />
                </sin>
                <sub>
                  <time />
                  <pi />
                </sub>
              </div>
              <cos>
                <sin>
                  <time />
                </sin>
              </cos>
            </mul>
          </sub>
        </sub>
      </add>
    </horizontal>
    <vertical>
      <div>
        <sin>
          <cos>
            <sin>
              <segment_id />
            </sin>
          </cos>
        </sin>
        <sin>
          <sin>
            <time />
          </sin>
        </sin>
      </div>
    </vertical>
  </genome>
</genomes>
