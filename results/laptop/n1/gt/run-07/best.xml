<?xml version="1.0" encoding="UTF-8"?>
<genome version="1">
  <lrf orientation="162" range="110" threshold="16" />
  <horizontal>
    <sub>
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
      <mul>
        <sin>
          <segment_id />
        </sin>
        <cos>
          <mul>
            <div>
              <add>
                <time />
                <time />
              </add>
              <pi />
            </div>
            <lrf />
          </mul>
        </cos>
      </mul>
    </sub>
  </horizontal>
  <vertical>
    <div>
      <mul>
        <add>
          <const value="1.2012442318760752" />
          <const value="1.1234550160272905" />
        </add>
        <const value="0.059552462612172175" />
      </mul>
      <div>
        <mul>
          <add>
            <const value="1.2012442318760752" />
            <const value="1.1234550160272905" />
          </add>
          <const value="0.059552462612172175" />
        </mul>
        <mul>
          <sin>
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
          </sin>
          <sub>
            <sub>
              <segment_id />
              <lrf />
            </sub>
            <lrf />
          </sub>
        </mul>
      </div>
    </div>
  </vertical>
</genome>
