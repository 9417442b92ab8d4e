<?xml version="1.0" encoding="UTF-8"?>
<genomes version="1">
  <genome version="1" fitness="40.28264413266414">
    <lrf orientation="184" range="232" threshold="107" />
    <horizontal>
      <cos>
        <mul>
          <const value="1.9733295708687821" />
          <time />
        </mul>
      </cos>
    </horizontal>
    <vertical>
      <cos>
        <segment_id />
      </cos>
    </vertical>
  </genome>
  <genome version="1" fitness="25.549052419011403">
    <lrf orientation="167" range="44" threshold="223" />
    <horizontal>
      <add>
        <div>
          <cos>
            <const value="0.1230272151647891" />
          </cos>
          <cos>
            <mul>
              <mul>
                <segment_id />
                <pi />
              </mul>
              <time />
            </mul>
          </cos>
        </div>
        <add>
          <cos>
            <sin>
              <sin>
                <pi />
              </sin>
            </sin>
          </cos>
          <cos>
            <segment_id />
          </cos>
        </add>
      </add>
    </horizontal>
    <vertical>
      <div>
        <cos>
          <add>
            <sub>
              <sub>
                <sub>
                  <segment_id />
                  <time />
                </sub>
                <segment_id />
              </sub>
              <const value="0.04470172038874831" />
            </sub>
            <sin>
              <time />
            </sin>
          </add>
        </cos>
        <cos>
          <segment_id />
        </cos>
      </div>
    </vertical>
  </genome>
  <genome version="1" fitness="25.549052419011403">
    <lrf orientation="167" range="44" threshold="223" />
    <horizontal>
      <add>
        <div>
          <cos>
            <const value="0.1230272151647891" />
          </cos>
          <cos>
            <mul>
              <mul>
                <segment_id />
                <pi />
              </mul>
              <time />
            </mul>
          </cos>
        </div>
        <add>
          <cos>
            <sin>
              <sin>
                <pi />
              </sin>
            </sin>
          </cos>
          <cos>
            <segment_id />
          </cos>
        </add>
      </add>
    </horizontal>
    <vertical>
      <div>
        <cos>
          <add>
            <sub>
              <sub>
                <sub>
                  <segment_id />
                  <time />
                </sub>
                <segment_id />
              </sub>
              <const value="0.04470172038874831" />
            </sub>
            <sin>
              <time />
            </sin>
          </add>
        </cos>
        <cos>
          <segment_id />
        </cos>
      </div>
    </vertical>
  </genome>
  <genome version="1" fitness="20.825447160519463">
    <lrf orientation="56" range="139" threshold="30" />
    <horizontal>
      <add>
        <div>
          <div>
            <pi />
            <const value="1.9083597008415154" />
          </div>
          <cos>
            <mul>
              <time />
              <time />
            </mul>
          </cos>
        </div>
        <cos>
          <segment_id />
        </cos>
      </add>
    </horizontal>
    <vertical>
      <div>
        <cos>
          <add>
            <sub>
              <sin>
                <time />
              </sin>
              <const value="0.04470172038874831" />
            </sub>
            <sin>
              <adf />
            </sin>
          </add>
        </cos>
        <cos>
          <segment_id />
        </cos>
      </div>
    </vertical>
  </genome>
  <genome version="1" fitness="20.073618985510773">
    <lrf orientation="167" range="44" threshold="223" />
    <horizontal>
      <sin>
        <sub>
          <add>
            <div>
              <const value="0.9839308472364858" />
              <const value="1.3467480533161362" />
            </div>
            <const value="0.6636919489182564" />
          </add>
          <time />
        </sub>
      </sin>
    </horizontal>
    <vertical>
      <adf />
    </vertical>
  </genome>
  <genome version="1" fitness="19.579853571550622">
    <lrf orientation="167" range="44" threshold="223" />
    <horizontal>
      <sin>
        <sub>
          <add>
            <div>
              <const value="0.9839308472364858" />
              <const value="1.3467480533161362" />
            </div>
            <const value="0.6636919489182564" />
          </add>
          <time />
        </sub>
      </sin>
    </horizontal>
    <vertical>
      <mul>
        <add>
          <const value="1.2012442318760752" />
          <const value="1.1234550160272905" />
        </add>
        <const value="0.059552462612172175" />
      </mul>
    </vertical>
  </genome>
</genomes>
