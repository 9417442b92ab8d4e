<?xml version="1.0" encoding="UTF-8"?>
<genomes version="1">
  <genome version="1" fitness="23.62443092121096">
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
              <div>
                <sin>
                  <const value="0.014071343812826154" />
                </sin>
                <sub>
                  <time />
                  <pi />
                </sub>
              </div>
            </sub>
          </div>
        </add>
        <add>
          <mul>
            <sin>
              <time />
            </sin>
            <add>
              <segment_id />
              <time />
            </add>
          </mul>
          <sin>
            <time />
          </sin>
        </add>
      </add>
    </horizontal>
    <vertical>
      <div>
        <mul>
          <time />
          <time />
        </mul>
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
  <genome version="1" fitness="21.25743139839281">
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
        <add>
          <mul>
            <sin>
              <time />
            </sin>
            <add>
              <segment_id />
              <time />
            </add>
          </mul>
          <cos>
            <mul>
              <pi />
              <segment_id />
            </mul>
          </cos>
        </add>
      </add>
    </horizontal>
    <vertical>
      <div>
        <mul>
          <time />
          <sin>
            <time />
          </sin>
        </mul>
        <sin>
          <sin>
            <div>
              <div>
                <segment_id />
                <time />
              </div>
              <time />
            </div>
          </sin>
        </sin>
      </div>
    </vertical>
  </genome>
  <genome version="1" fitness="21.042086401548634">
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
          <add>
            <mul>
              <sin>
                <time />
              </sin>
              <add>
                <segment_id />
                <time />
              </add>
            </mul>
            <div>
              <cos>
                <time />
              </cos>
              <sub>
                <sub>
                  <const value="1.2199735585874405" />
                  <segment_id />
                </sub>
                <sin>
                  <time />
                </sin>
              </sub>
            </div>
          </add>
        </add>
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
          <div>
            <div>
              <segment_id />
              <time />
            </div>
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
        </sin>
      </div>
    </vertical>
  </genome>
  <genome version="1" fitness="19.836677963752226">
    <lrf orientation="167" range="196" threshold="5" />
    <horizontal>
      <add>
        <add>
          <mul>
            <sin>
              <time />
            </sin>
            <add>
              <segment_id />
              <time />
            </add>
          </mul>
          <cos>
            <mul>
              <pi />
              <segment_id />
            </mul>
          </cos>
        </add>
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
      </add>
    </horizontal>
    <vertical>
      <add>
        <cos>
          <add>
            <sin>
              <pi />
            </sin>
            <mul>
              <adf />
              <time />
            </mul>
          </add>
        </cos>
        <sin>
          <div>
            <mul>
              <time />
              <time />
            </mul>
            <div>
              <segment_id />
              <const value="0.5477901793231272" />
            </div>
          </div>
        </sin>
      </add>
    </vertical>
  </genome>
  <genome version="1" fitness="19.50889193087629">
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
        <add>
          <mul>
            <sin>
              <time />
            </sin>
            <add>
              <segment_id />
              <time />
            </add>
          </mul>
          <cos>
            <mul>
              <pi />
              <segment_id />
            </mul>
          </cos>
        </add>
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
  <genome version="1" fitness="19.50889193087629">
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
        <add>
          <mul>
            <sin>
              <time />
            </sin>
            <add>
              <segment_id />
              <time />
            </add>
          </mul>
          <cos>
            <mul>
              <pi />
              <segment_id />
            </mul>
          </cos>
        </add>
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
</genomes>
