<?xml version="1.0" encoding="UTF-8"?>
<genome version="2">
  <lrf orientation="164" range="24" threshold="138" />
  <horizontal>
    <sin>
      <sub>
        <add>
          <sub>
            <sin>
              <div>
                <sub>
                  <mul>
                    <const value="0.3449907616631849" />
                    <pi />
                  </mul>
                  <const value="1.9135103223181849" />
                </sub>
                <const value="0.11627548395982257" />
              </div>
            </sin>
            <cos>
              <mul>
                <pi />
                <const value="0.35883468422241616" />
              </mul>
            </cos>
          </sub>
          <sub>
            <sin>
              <pi />
            </sin>
            <add>
              <segment_id />
              <time />
            </add>
          </sub>
        </add>
        <div>
          <cos>
            <add>
              <sub>
                <cos>
                  <const value="1.655539333850772" />
                </cos>
                <sub>
                  <sin>
                    <div>
                      <div>
                        <pi />
                        <const value="0.16341257465681025" />
                      </div>
                      <add>
                        <sin>
                          <const value="0.5653699804066188" />
                        </sin>
                        <pi />
                      </add>
                    </div>
                  </sin>
                  <cos>
                    <add>
                      <sub>
                        <add>
                          <const value="1.001692278389472" />
                          <const value="0.6079170419909803" />
                        </add>
                        <const value="0.926537007372193" />
                      </sub>
                      <add>
                        <pi />
                        <segment_id />
                      </add>
                    </add>
                  </cos>
                </sub>
              </sub>
              <sub>
                <div>
                  <pi />
                  <pi />
                </div>
                <mul>
                  <pi />
                  <const value="0.6279134879915615" />
                </mul>
              </sub>
            </add>
          </cos>
          <sub>
            <mul>
              <time />
              <const value="0.9030028439326192" />
            </mul>
            <add>
              <pi />
              <segment_id />
            </add>
          </sub>
        </div>
      </sub>
    </sin>
  </horizontal>
  <vertical>
    <sin>
      <sub>
        <sub>
          <const value="0.6970208790524262" />
          <sub>
            <mul>
              <sin>
                <cos>
                  <div>
                    <pi />
                    <div>
                      <cos>
                        <segment_id />
                      </cos>
                      <pi />
                    </div>
                  </div>
                </cos>
              </sin>
              <cos>
                <mul>
                  <adf />
                  <pi />
                </mul>
              </cos>
            </mul>
            <adf />
          </sub>
        </sub>
        <sin>
          <mul>
            <const value="1.4796326093955108" />
            <const value="0.3640736632309485" />
          </mul>
        </sin>
      </sub>
    </sin>
  </vertical>
</genome>
