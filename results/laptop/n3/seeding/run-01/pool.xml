<?xml version="1.0" encoding="UTF-8"?>
<genomes version="1">
  <genome version="1" fitness="38.746277806274485">
    <lrf orientation="87" range="169" threshold="250" />
    <horizontal>
      <add>
        <add>
          <sub>
            <segment_id />
            <segment_id />
          </sub>
          <sin>
            <pi />
          </sin>
        </add>
        <cos>
          <sub>
            <segment_id />
            <time />
          </sub>
        </cos>
      </add>
    </horizontal>
    <vertical>
      <mul>
        <const value="0.2316385986266951" />
        <const value="1.421954311904409" />
      </mul>
    </vertical>
  </genome>
  <genome version="1" fitness="38.746277806274485">
    <lrf orientation="87" range="169" threshold="250" />
    <horizontal>
      <add>
        <add>
          <sub>
            <segment_id />
            <segment_id />
          </sub>
          <sin>
            <pi />
          </sin>
        </add>
        <cos>
          <sub>
            <segment_id />
            <time />
          </sub>
        </cos>
      </add>
    </horizontal>
    <vertical>
      <mul>
        <const value="0.2316385986266951" />
        <const value="1.421954311904409" />
      </mul>
    </vertical>
  </genome>
  <genome version="1" fitness="38.746277806274485">
    <lrf orientation="87" range="169" threshold="250" />
    <horizontal>
      <add>
        <sin>
          <pi />
        </sin>
        <cos>
          <sub>
            <segment_id />
            <time />
          </sub>
        </cos>
      </add>
    </horizontal>
    <vertical>
      <mul>
        <const value="0.2316385986266951" />
        <const value="1.421954311904409" />
      </mul>
    </vertical>
  </genome>
  <genome version="1" fitness="38.746277806274485">
    <lrf orientation="87" range="169" threshold="250" />
    <horizontal>
      <add>
        <add>
          <sub>
            <segment_id />
            <segment_id />
          </sub>
          <sin>
            <pi />
          </sin>
        </add>
        <cos>
          <sub>
            <segment_id />
            <time />
          </sub>
        </cos>
      </add>
    </horizontal>
    <vertical>
      <mul>
        <const value="0.2316385986266951" />
        <const value="1.421954311904409" />
      </mul>
    </vertical>
  </genome>
  <genome version="1" fitness="38.746277806274485">
    <lrf orientation="87" range="169" threshold="250" />
    <horizontal>
      <add>
        <add>
          <sub>
            <segment_id />
            <segment_id />
          </sub>
          <sin>
            <pi />
          </sin>
        </add>
        <cos>
          <sub>
            <segment_id />
            <time />
          </sub>
        </cos>
      </add>
    </horizontal>
    <vertical>
      <mul>
        <const value="0.2316385986266951" />
        <const value="1.421954311904409" />
      </mul>
    </vertical>
  </genome>
  <genome version="1" fitness="9.024300556817073">
    <lrf orientation="87" range="169" threshold="250" />
    <horizontal>
      <add>
        <add>
          <div>
            <const value="0.4696522396545826" />
            <pi />
          </div>
          <sin>
            <pi />
          </sin>
        </add>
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
        <add>
          <time />
          <adf />
        </add>
      </sin>
    </vertical>
  </genome>
</genomes>
