<?xml version="1.0" encoding="UTF-8"?>
<genomes version="1">
  <genome version="1" fitness="27.96258382069771">
    <lrf orientation="171" range="228" threshold="238" />
    <horizontal>
      <sin>
        <sub>
          <time />
          <sin>
            <sub>
              <time />
              <sub>
                <pi />
                <pi />
              </sub>
            </sub>
          </sin>
        </sub>
      </sin>
    </horizontal>
    <vertical>
      <mul>
        <adf />
        <segment_id />
      </mul>
    </vertical>
  </genome>
  <genome version="1" fitness="27.96258382069771">
    <lrf orientation="171" range="228" threshold="238" />
    <horizontal>
      <sin>
        <sub>
          <time />
          <sin>
            <sub>
              <time />
              <sub>
                <pi />
                <pi />
              </sub>
            </sub>
          </sin>
        </sub>
      </sin>
    </horizontal>
    <vertical>
      <mul>
        <adf />
        <segment_id />
      </mul>
    </vertical>
  </genome>
  <genome version="1" fitness="27.96258382069771">
    <lrf orientation="171" range="228" threshold="238" />
    <horizontal>
      <sin>
        <sub>
          <time />
          <sin>
            <sub>
              <time />
              <sub>
                <pi />
                <pi />
              </sub>
            </sub>
          </sin>
        </sub>
      </sin>
    </horizontal>
    <vertical>
      <mul>
        <adf />
        <segment_id />
      </mul>
    </vertical>
  </genome>
  <genome version="1" fitness="27.96258382069771">
    <lrf orientation="171" range="228" threshold="238" />
    <horizontal>
      <sin>
        <sub>
          <time />
          <sin>
            <sub>
              <time />
              <sub>
                <pi />
                <pi />
              </sub>
            </sub>
          </sin>
        </sub>
      </sin>
    </horizontal>
    <vertical>
      <mul>
        <adf />
        <segment_id />
      </mul>
    </vertical>
  </genome>
  <genome version="1" fitness="27.96258382069771">
    <lrf orientation="171" range="228" threshold="238" />
    <horizontal>
      <sin>
        <sub>
          <time />
          <sin>
            <sub>
              <time />
              <sub>
                <pi />
                <pi />
              </sub>
            </sub>
          </sin>
        </sub>
      </sin>
    </horizontal>
    <vertical>
      <mul>
        <adf />
        <segment_id />
      </mul>
    </vertical>
  </genome>
  <genome version="1" fitness="27.96258382069771">
    <lrf orientation="171" range="228" threshold="238" />
    <horizontal>
      <sin>
        <sub>
          <time />
          <sin>
            <sub>
              <time />
              <sub>
                <pi />
                <pi />
              </sub>
            </sub>
          </sin>
        </sub>
      </sin>
    </horizontal>
    <vertical>
      <mul>
        <adf />
        <segment_id />
      </mul>
    </vertical>
  </genome>
</genomes>
