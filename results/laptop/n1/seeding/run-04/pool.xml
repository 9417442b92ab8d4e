<?xml version="1.0" encoding="UTF-8"?>
<genomes version="1">
  <genome version="1" fitness="36.60520732661113">
    <lrf orientation="239" range="111" threshold="74" />
    <horizontal>
      <cos>
        <sub>
          <div>
            <const value="0.07665039573172594" />
            <mul>
              <pi />
              <const value="1.9937054120111366" />
            </mul>
          </div>
          <sub>
            <div>
              <time />
              <const value="1.4498580963399488" />
            </div>
            <pi />
          </sub>
        </sub>
      </cos>
    </horizontal>
    <vertical>
      <mul>
        <const value="1.324649151702381" />
        <mul>
          <mul>
            <cos>
              <time />
            </cos>
            <mul>
              <div>
                <const value="1.7703027033625482" />
                <pi />
              </div>
              <div>
                <const value="1.7703027033625482" />
                <pi />
              </div>
            </mul>
          </mul>
          <segment_id />
        </mul>
      </mul>
    </vertical>
  </genome>
  <genome version="1" fitness="31.3941290650178">
    <lrf orientation="239" range="111" threshold="74" />
    <horizontal>
      <cos>
        <sub>
          <div>
            <const value="0.07665039573172594" />
            <sub>
              <div>
                <const value="0.07665039573172594" />
                <mul>
                  <div>
                    <mul>
                      <time />
                      <pi />
                    </mul>
                    <sub>
                      <div>
                        <time />
                        <const value="1.4498580963399488" />
                      </div>
                      <pi />
                    </sub>
                  </div>
                  <const value="1.9937054120111366" />
                </mul>
              </div>
              <sub>
                <div>
                  <time />
                  <const value="1.4498580963399488" />
                </div>
                <pi />
              </sub>
            </sub>
          </div>
          <sub>
            <div>
              <time />
              <const value="1.4498580963399488" />
            </div>
            <pi />
          </sub>
        </sub>
      </cos>
    </horizontal>
    <vertical>
      <cos>
        <time />
      </cos>
    </vertical>
  </genome>
  <genome version="1" fitness="21.390486455253694">
    <lrf orientation="239" range="111" threshold="74" />
    <horizontal>
      <cos>
        <sub>
          <div>
            <const value="0.07665039573172594" />
            <mul>
              <pi />
              <const value="1.9937054120111366" />
            </mul>
          </div>
          <sub>
            <div>
              <time />
              <const value="1.4498580963399488" />
            </div>
            <pi />
          </sub>
        </sub>
      </cos>
    </horizontal>
    <vertical>
      <mul>
        <const value="1.324649151702381" />
        <mul>
          <mul>
            <cos>
              <time />
            </cos>
            <div>
              <adf />
              <const value="1.5828277441422003" />
            </div>
          </mul>
          <segment_id />
        </mul>
      </mul>
    </vertical>
  </genome>
  <genome version="1" fitness="21.390486455253694">
    <lrf orientation="239" range="111" threshold="74" />
    <horizontal>
      <cos>
        <sub>
          <div>
            <const value="0.07665039573172594" />
            <mul>
              <pi />
              <const value="1.9937054120111366" />
            </mul>
          </div>
          <sub>
            <div>
              <time />
              <const value="1.4498580963399488" />
            </div>
            <pi />
          </sub>
        </sub>
      </cos>
    </horizontal>
    <vertical>
      <mul>
        <const value="1.324649151702381" />
        <mul>
          <mul>
            <cos>
              <time />
            </cos>
            <div>
              <adf />
              <const value="1.5828277441422003" />
            </div>
          </mul>
          <segment_id />
        </mul>
      </mul>
    </vertical>
  </genome>
  <genome version="1" fitness="21.390486455253694">
    <lrf orientation="239" range="111" threshold="74" />
    <horizontal>
      <cos>
        <sub>
          <div>
            <const value="0.07665039573172594" />
            <mul>
              <pi />
              <const value="1.9937054120111366" />
            </mul>
          </div>
          <sub>
            <div>
              <time />
              <const value="1.4498580963399488" />
            </div>
            <pi />
          </sub>
        </sub>
      </cos>
    </horizontal>
    <vertical>
      <mul>
        <const value="1.324649151702381" />
        <mul>
          <mul>
            <cos>
              <time />
            </cos>
            <div>
              <adf />
              <const value="1.5828277441422003" />
            </div>
          </mul>
          <segment_id />
        </mul>
      </mul>
    </vertical>
  </genome>
  <genome version="1" fitness="19.805618711558672">
    <lrf orientation="239" range="111" threshold="74" />
    <horizontal>
      <cos>
        <sub>
          <cos>
            <sub>
              <div>
                <const value="0.07665039573172594" />
                <mul>
                  <pi />
                  <const value="1.9937054120111366" />
                </mul>
              </div>
              <sub>
                <div>
                  <time />
                  <const value="1.4498580963399488" />
                </div>
                <pi />
              </sub>
            </sub>
          </cos>
          <sub>
            <div>
              <time />
              <const value="1.4498580963399488" />
            </div>
            <pi />
          </sub>
        </sub>
      </cos>
    </horizontal>
    <vertical>
      <mul>
        <segment_id />
        <pi />
      </mul>
    </vertical>
  </genome>
</genomes>
