<?xml version="1.0" encoding="UTF-8"?>
<genomes version="1">
  <genome version="1" fitness="26.74268629639241">
    <lrf orientation="171" range="42" threshold="44" />
    <horizontal>
      <div>
        <mul>
          <add>
            <mul>
              <cos>
                <segment_id />
              </cos>
              <cos>
                <const value="1.622865163857621" />
              </cos>
            </mul>
            <add>
              <sin>
                <const value="0.3342291720176296" />
              </sin>
              <sub>
                <pi />
                <time />
              </sub>
            </add>
          </add>
          <cos>
            <div>
              <sub>
                <segment_id />
                <time />
              </sub>
              <div>
                <time />
                <time />
              </div>
            </div>
          </cos>
        </mul>
        <cos>
          <cos>
            <mul>
              <sub>
                <pi />
                <pi />
              </sub>
              <sub>
                <segment_id />
                <segment_id />
              </sub>
            </mul>
          </cos>
        </cos>
      </div>
    </horizontal>
    <vertical>
      <div>
        <cos>
          <sub>
            <sin>
              <adf />
            </sin>
            <add>
              <cos>
                <segment_id />
              </cos>
              <sin>
                <pi />
              </sin>
            </add>
          </sub>
        </cos>
        <sub>
          <mul>
            <mul>
              <mul>
                <time />
                <sin>
                  <time />
                </sin>
              </mul>
              <sin>
                <time />
              </sin>
            </mul>
            <add>
              <sin>
                <time />
              </sin>
              <add>
                <segment_id />
                <adf />
              </add>
            </add>
          </mul>
          <cos>
            <div>
              <add>
                <const value="1.6377584308706952" />
                <adf />
              </add>
              <div>
                <adf />
                <adf />
              </div>
            </div>
          </cos>
        </sub>
      </div>
    </vertical>
  </genome>
  <genome version="1" fitness="26.74268629639241">
    <lrf orientation="171" range="42" threshold="44" />
    <horizontal>
      <div>
        <mul>
          <add>
            <mul>
              <cos>
                <segment_id />
              </cos>
              <cos>
                <const value="1.622865163857621" />
              </cos>
            </mul>
            <add>
              <sin>
                <const value="0.3342291720176296" />
              </sin>
              <sub>
                <pi />
                <time />
              </sub>
            </add>
          </add>
          <cos>
            <div>
              <sub>
                <segment_id />
                <time />
              </sub>
              <div>
                <time />
                <time />
              </div>
            </div>
          </cos>
        </mul>
        <cos>
          <cos>
            <mul>
              <sub>
                <pi />
                <pi />
              </sub>
              <sub>
                <segment_id />
                <segment_id />
              </sub>
            </mul>
          </cos>
        </cos>
      </div>
    </horizontal>
    <vertical>
      <div>
        <cos>
          <sub>
            <sin>
              <adf />
            </sin>
            <add>
              <cos>
                <segment_id />
              </cos>
              <sin>
                <pi />
              </sin>
            </add>
          </sub>
        </cos>
        <sub>
          <mul>
            <mul>
              <mul>
                <time />
                <sin>
                  <time />
                </sin>
              </mul>
              <sin>
                <time />
              </sin>
            </mul>
            <add>
              <sin>
                <time />
              </sin>
              <add>
                <segment_id />
                <adf />
              </add>
            </add>
          </mul>
          <cos>
            <div>
              <add>
                <const value="1.6377584308706952" />
                <adf />
              </add>
              <div>
                <adf />
                <adf />
              </div>
            </div>
          </cos>
        </sub>
      </div>
    </vertical>
  </genome>
  <genome version="1" fitness="22.037702760140785">
    <lrf orientation="171" range="42" threshold="44" />
    <horizontal>
      <div>
        <mul>
          <add>
            <mul>
              <cos>
                <segment_id />
              </cos>
              <cos>
                <const value="1.622865163857621" />
              </cos>
            </mul>
            <add>
              <sin>
                <const value="0.3342291720176296" />
              </sin>
              <sub>
                <pi />
                <time />
              </sub>
            </add>
          </add>
          <cos>
            <div>
              <sub>
                <segment_id />
                <time />
              </sub>
              <div>
                <time />
                <time />
              </div>
            </div>
          </cos>
        </mul>
        <cos>
          <cos>
            <mul>
              <sub>
                <pi />
                <pi />
              </sub>
              <sub>
                <segment_id />
                <segment_id />
              </sub>
            </mul>
          </cos>
        </cos>
      </div>
    </horizontal>
    <vertical>
      <div>
        <cos>
          <sub>
            <sin>
              <adf />
            </sin>
            <add>
              <cos>
                <segment_id />
              </cos>
              <sin>
                <pi />
              </sin>
            </add>
          </sub>
        </cos>
        <sub>
          <mul>
            <mul>
              <mul>
                <time />
                <sin>
                  <time />
                </sin>
              </mul>
              <sin>
                <sin>
                  <time />
                </sin>
              </sin>
            </mul>
            <add>
              <sin>
                <time />
              </sin>
              <add>
                <segment_id />
                <adf />
              </add>
            </add>
          </mul>
          <cos>
            <div>
              <add>
                <const value="1.6377584308706952" />
                <adf />
              </add>
              <div>
                <adf />
                <adf />
              </div>
            </div>
          </cos>
        </sub>
      </div>
    </vertical>
  </genome>
  <genome version="1" fitness="19.749746936685565">
    <lrf orientation="35" range="92" threshold="3" />
    <horizontal>
      <sin>
        <add>
          <mul>
            <cos>
              <segment_id />
            </cos>
            <cos>
              <cos>
                <mul>
                  <sub>
                    <pi />
                    <pi />
                  </sub>
                  <sub>
                    <segment_id />
                    <segment_id />
                  </sub>
                </mul>
              </cos>
            </cos>
          </mul>
          <add>
            <sin>
              <const value="0.3342291720176296" />
            </sin>
            <sub>
              <pi />
              <time />
            </sub>
          </add>
        </add>
      </sin>
    </horizontal>
    <vertical>
      <sin>
        <mul>
          <sin>
            <time />
          </sin>
          <sub>
            <const value="1.5781027602131998" />
            <segment_id />
          </sub>
        </mul>
      </sin>
    </vertical>
  </genome>
  <genome version="1" fitness="16.849360807541732">
    <lrf orientation="35" range="92" threshold="3" />
    <horizontal>
      <sin>
        <sin>
          <time />
        </sin>
      </sin>
    </horizontal>
    <vertical>
      <sin>
        <mul>
          <sin>
            <time />
          </sin>
          <sub>
            <const value="1.5781027602131998" />
            <segment_id />
          </sub>
        </mul>
      </sin>
    </vertical>
  </genome>
  <genome version="1" fitness="16.849360807541732">
    <lrf orientation="35" range="92" threshold="3" />
    <horizontal>
      <sin>
        <sin>
          <time />
        </sin>
      </sin>
    </horizontal>
    <vertical>
      <sin>
        <mul>
          <sin>
            <time />
          </sin>
          <sub>
            <const value="1.5781027602131998" />
            <segment_id />
          </sub>
        </mul>
      </sin>
    </vertical>
  </genome>
</genomes>
