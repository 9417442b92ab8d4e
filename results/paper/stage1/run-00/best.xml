<?xml version="1.0" encoding="UTF-8"?>
<genome version="2">
  <lrf orientation="250" range="210" threshold="87" />
  <horizontal>
    <mul>
      <cos>
        <sub>
          <segment_id />
          <add>
            <add>
              <time />
              <segment_id />
            </add>
            <sub>
              <time />
              <segment_id />
            </sub>
          </add>
        </sub>
      </cos>
      <cos>
        <sub>
          <cos>
            <const value="0.2468232346318595" />
          </cos>
          <const value="0.131090261166235" />
        </sub>
      </cos>
    </mul>
  </horizontal>
  <vertical>
    <div>
      <add>
        <sin>
          <div>
            <sub>
              <pi />
              <segment_id />
            </sub>
            <cos>
              <adf />
            </cos>
          </div>
        </sin>
        <add>
          <cos>
            <div>
              <const value="0.891049841827839" />
              <segment_id />
            </div>
          </cos>
          <div>
            <const value="0.891049841827839" />
            <segment_id />
          </div>
        </add>
      </add>
      <sub>
        <add>
          <mul>
            <div>
              <const value="0.8347427652319301" />
              <adf />
            </div>
            <div>
              <time />
              <const value="1.0215462407416234" />
            </div>
          </mul>
          <add>
            <mul>
              <sub>
                <const value="0.46991416316986134" />
                <const value="1.641543423818939" />
              </sub>
              <div>
                <const value="0.8347427652319301" />
                <adf />
              </div>
            </mul>
            <const value="1.3736258310852223" />
          </add>
        </add>
        <sub>
          <add>
            <cos>
              <adf />
            </cos>
            <sin>
              <time />
            </sin>
          </add>
          <div>
            <cos>
              <const value="1.9043220189197292" />
            </cos>
            <sub>
              <pi />
              <const value="0.8003095504899964" />
            </sub>
          </div>
        </sub>
      </sub>
    </div>
  </vertical>
</genome>
