<?xml version="1.0" encoding="UTF-8"?>
<genomes version="1">
  <genome version="1" fitness="79.06016841164407">
    <lrf orientation="87" range="169" threshold="250" />
    <horizontal>
      <add>
        <cos>
          <sin>
            <pi />
          </sin>
        </cos>
        <cos>
          <sub>
            <segment_id />
            <time />
          </sub>
        </cos>
      </add>
    </horizontal>
    <vertical>
      <sin>
        <mul>
          <const value="1.5082631460131692" />
          <adf />
        </mul>
      </sin>
    </vertical>
  </genome>
  <genome version="1" fitness="79.06016841164407">
    <lrf orientation="87" range="169" threshold="250" />
    <horizontal>
      <add>
        <cos>
          <sin>
            <pi />
          </sin>
        </cos>
        <cos>
          <sub>
            <segment_id />
            <time />
          </sub>
        </cos>
      </add>
    </horizontal>
    <vertical>
      <sin>
        <mul>
          <const value="1.5082631460131692" />
          <adf />
        </mul>
      </sin>
    </vertical>
  </genome>
  <genome version="1" fitness="79.06016841164407">
    <lrf orientation="87" range="169" threshold="250" />
    <horizontal>
      <add>
        <cos>
          <sin>
            <pi />
          </sin>
        </cos>
        <cos>
          <sub>
            <segment_id />
            <time />
          </sub>
        </cos>
      </add>
    </horizontal>
    <vertical>
      <sin>
        <mul>
          <const value="1.5082631460131692" />
          <adf />
        </mul>
      </sin>
    </vertical>
  </genome>
  <genome version="1" fitness="79.06016841164407">
    <lrf orientation="87" range="169" threshold="250" />
    <horizontal>
      <add>
        <cos>
          <sin>
            <pi />
          </sin>
        </cos>
        <cos>
          <sub>
            <segment_id />
            <time />
          </sub>
        </cos>
      </add>
    </horizontal>
    <vertical>
      <sin>
        <mul>
          <const value="1.5082631460131692" />
          <adf />
        </mul>
      </sin>
    </vertical>
  </genome>
  <genome version="1" fitness="79.06016841164407">
    <lrf orientation="87" range="169" threshold="250" />
    <horizontal>
      <add>
        <cos>
          <sin>
            <pi />
          </sin>
        </cos>
        <cos>
          <sub>
            <segment_id />
            <time />
          </sub>
        </cos>
      </add>
    </horizontal>
    <vertical>
      <sin>
        <mul>
          <const value="1.5082631460131692" />
          <adf />
        </mul>
      </sin>
    </vertical>
  </genome>
  <genome version="1" fitness="17.633202479283042">
    <lrf orientation="87" range="169" threshold="250" />
    <horizontal>
      <add>
        <cos>
          <sub>
            <segment_id />
            <time />
          </sub>
        </cos>
        <sin>
          <pi />
        </sin>
      </add>
    </horizontal>
    <vertical>
      <sin>
        <cos>
          <sub>
            <cos>
              <mul>
                <const value="0.2316385986266951" />
                <const value="1.421954311904409" />
              </mul>
            </cos>
            <add>
              <time />
              <pi />
            </add>
          </sub>
        </cos>
      </sin>
    </vertical>
  </genome>
</genomes>
