<?xml version="1.0" encoding="UTF-8"?>
<genome version="2">
  <lrf orientation="253" range="145" threshold="27" />
  <horizontal>
    <sub>
      <sub>
        <sin>
          <mul>
            <div>
              <add>
                <const value="1.0400291692733785" />
                <time />
              </add>
              <cos>
                <const value="0.33953226983518103" />
              </cos>
            </div>
            <const value="0.5024262449811996" />
          </mul>
        </sin>
        <mul>
          <div>
            <div>
              <time />
              <const value="0.6582540347145609" />
            </div>
            <sub>
              <const value="0.13108540419115533" />
              <segment_id />
            </sub>
          </div>
          <sub>
            <mul>
              <segment_id />
              <segment_id />
            </mul>
            <mul>
              <mul>
                <time />
                <pi />
              </mul>
              <cos>
                <add>
                  <sub>
                    <time />
                    <segment_id />
                  </sub>
                  <pi />
                </add>
              </cos>
            </mul>
          </sub>
        </mul>
      </sub>
      <mul>
        <lrf />
        <sub>
          <sin>
            <const value="0.08613106516748403" />
          </sin>
          <add>
            <cos>
              <sub>
                <mul>
                  <div>
                    <lrf />
                    <lrf />
                  </div>
                  <sin>
                    <pi />
                  </sin>
                </mul>
                <time />
              </sub>
            </cos>
            <sub>
              <sub>
                <sub>
                  <lrf />
                  <lrf />
                </sub>
                <mul>
                  <lrf />
                  <lrf />
                </mul>
              </sub>
              <mul>
                <sub>
                  <const value="1.9660301535220523" />
                  <time />
                </sub>
                <sub>
                  <div>
                    <const value="1.7935370333057588" />
                    <time />
                  </div>
                  <sin>
                    <sub>
                      <div>
                        <pi />
                        <lrf />
                      </div>
                      <time />
                    </sub>
                  </sin>
                </sub>
              </mul>
            </sub>
          </add>
        </sub>
      </mul>
    </sub>
  </horizontal>
  <vertical>
    <sub>
      <adf />
      <mul>
        <lrf />
        <sub>
          <time />
          <lrf />
        </sub>
      </mul>
    </sub>
  </vertical>
</genome>
