<?xml version="1.0" encoding="UTF-8"?>
<genomes version="1">
  <genome version="1" fitness="33.63199975069241">
    <lrf orientation="97" range="76" threshold="148" />
    <horizontal>
      <mul>
        <add>
          <mul>
            <add>
              <segment_id />
              <segment_id />
            </add>
            <add>
              <segment_id />
              <time />
            </add>
          </mul>
          <mul>
            <cos>
              <pi />
            </cos>
            <mul>
              <time />
              <pi />
            </mul>
          </mul>
        </add>
        <div>
          <mul>
            <cos>
              <const value="0.29708277485298007" />
            </cos>
            <sin>
              <time />
            </sin>
          </mul>
          <cos>
            <div>
              <const value="1.3570054704887553" />
              <const value="0.5166368494269886" />
            </div>
          </cos>
        </div>
      </mul>
    </horizontal>
    <vertical>
      <sub>
        <segment_id />
        <pi />
      </sub>
    </vertical>
  </genome>
  <genome version="1" fitness="17.137356631672272">
    <lrf orientation="180" range="77" threshold="4" />
    <horizontal>
      <div>
        <sin>
          <cos>
            <sub>
              <div>
                <pi />
                <const value="0.6477136603961027" />
              </div>
              <div>
                <time />
                <segment_id />
              </div>
            </sub>
          </cos>
        </sin>
        <sub>
          <sin>
            <mul>
              <cos>
                <segment_id />
              </cos>
              <div>
                <segment_id />
                <time />
              </div>
            </mul>
          </sin>
          <div>
            <mul>
              <cos>
                <segment_id />
              </cos>
              <sin>
                <const value="0.07301325030853922" />
              </sin>
            </mul>
            <sin>
              <pi />
            </sin>
          </div>
        </sub>
      </div>
    </horizontal>
    <vertical>
      <sin>
        <cos>
          <add>
            <sin>
              <cos>
                <time />
              </cos>
            </sin>
            <sin>
              <div>
                <time />
                <const value="0.9601260095819377" />
              </div>
            </sin>
          </add>
        </cos>
      </sin>
    </vertical>
  </genome>
  <genome version="1" fitness="17.137356631672272">
    <lrf orientation="180" range="77" threshold="4" />
    <horizontal>
      <div>
        <sin>
          <cos>
            <sub>
              <div>
                <pi />
                <const value="0.6477136603961027" />
              </div>
              <div>
                <time />
                <segment_id />
              </div>
            </sub>
          </cos>
        </sin>
        <sub>
          <sin>
            <mul>
              <cos>
                <segment_id />
              </cos>
              <div>
                <segment_id />
                <time />
              </div>
            </mul>
          </sin>
          <div>
            <mul>
              <cos>
                <segment_id />
              </cos>
              <sin>
                <const value="0.07301325030853922" />
              </sin>
            </mul>
            <sin>
              <pi />
            </sin>
          </div>
        </sub>
      </div>
    </horizontal>
    <vertical>
      <sin>
        <cos>
          <add>
            <sin>
              <cos>
                <time />
              </cos>
            </sin>
            <sin>
              <div>
                <time />
                <const value="0.9601260095819377" />
              </div>
            </sin>
          </add>
        </cos>
      </sin>
    </vertical>
  </genome>
  <genome version="1" fitness="17.137356631672272">
    <lrf orientation="180" range="77" threshold="4" />
    <horizontal>
      <div>
        <sin>
          <cos>
            <sub>
              <div>
                <pi />
                <const value="0.6477136603961027" />
              </div>
              <div>
                <time />
                <segment_id />
              </div>
            </sub>
          </cos>
        </sin>
        <sub>
          <sin>
            <mul>
              <cos>
                <segment_id />
              </cos>
              <div>
                <segment_id />
                <time />
              </div>
            </mul>
          </sin>
          <div>
            <mul>
              <cos>
                <segment_id />
              </cos>
              <sin>
                <const value="0.07301325030853922" />
              </sin>
            </mul>
            <sin>
              <pi />
            </sin>
          </div>
        </sub>
      </div>
    </horizontal>
    <vertical>
      <sin>
        <cos>
          <add>
            <sin>
              <cos>
                <time />
              </cos>
            </sin>
            <sin>
              <div>
                <time />
                <const value="0.9601260095819377" />
              </div>
            </sin>
          </add>
        </cos>
      </sin>
    </vertical>
  </genome>
  <genome version="1" fitness="16.84670729880444">
    <lrf orientation="169" range="78" threshold="207" />
    <horizontal>
      <sub>
        <segment_id />
        <div>
          <segment_id />
          <sin>
            <const value="0.31322007338180247" />
          </sin>
        </div>
      </sub>
    </horizontal>
    <vertical>
      <sin>
        <cos>
          <add>
            <sin>
              <cos>
                <time />
              </cos>
            </sin>
            <sin>
              <div>
                <time />
                <const value="0.9601260095819377" />
              </div>
            </sin>
          </add>
        </cos>
      </sin>
    </vertical>
  </genome>
  <genome version="1" fitness="15.505600075638117">
    <lrf orientation="169" range="78" threshold="207" />
    <horizontal>
      <sub>
        <segment_id />
        <div>
          <segment_id />
          <sin>
            <const value="0.31322007338180247" />
          </sin>
        </div>
      </sub>
    </horizontal>
    <vertical>
      <sin>
        <cos>
          <add>
            <sin>
              <cos>
                <time />
              </cos>
            </sin>
            <sin>
              <div>
                <sin>
                  <div>
                    <time />
                    <const value="0.9601260095819377" />
                  </div>
                </sin>
                <const value="0.9601260095819377" />
              </div>
            </sin>
          </add>
        </cos>
      </sin>
    </vertical>
  </genome>
</genomes>
