<?xml version="1.0" encoding="UTF-8"?>
<genomes version="1">
  <genome version="1" fitness="45.98109089561956">
    <lrf orientation="16" range="49" threshold="3" />
    <horizontal>
      <cos>
        <add>
          <add>
            <time />
            <const value="0.6020492521346847" />
          </add>
          <sin>
            <segment_id />
          </sin>
        </add>
      </cos>
    </horizontal>
    <vertical>
      <cos>
        <mul>
          <time />
          <const value="1.5859283104170863" />
        </mul>
      </cos>
    </vertical>
  </genome>
  <genome version="1" fitness="45.98109089561956">
    <lrf orientation="16" range="49" threshold="3" />
    <horizontal>
      <cos>
        <add>
          <add>
            <time />
            <const value="0.6020492521346847" />
          </add>
          <sin>
            <segment_id />
          </sin>
        </add>
      </cos>
    </horizontal>
    <vertical>
      <cos>
        <mul>
          <time />
          <const value="1.5859283104170863" />
        </mul>
      </cos>
    </vertical>
  </genome>
  <genome version="1" fitness="45.98109089561956">
    <lrf orientation="16" range="49" threshold="3" />
    <horizontal>
      <cos>
        <add>
          <add>
            <time />
            <const value="0.6020492521346847" />
          </add>
          <sin>
            <segment_id />
          </sin>
        </add>
      </cos>
    </horizontal>
    <vertical>
      <cos>
        <mul>
          <time />
          <const value="1.5859283104170863" />
        </mul>
      </cos>
    </vertical>
  </genome>
  <genome version="1" fitness="45.98109089561956">
    <lrf orientation="16" range="49" threshold="3" />
    <horizontal>
      <cos>
        <add>
          <add>
            <time />
            <const value="0.6020492521346847" />
          </add>
          <sin>
            <segment_id />
          </sin>
        </add>
      </cos>
    </horizontal>
    <vertical>
      <cos>
        <mul>
          <time />
          <const value="1.5859283104170863" />
        </mul>
      </cos>
    </vertical>
  </genome>
  <genome version="1" fitness="45.98109089561956">
    <lrf orientation="16" range="49" threshold="3" />
    <horizontal>
      <cos>
        <add>
          <add>
            <time />
            <const value="0.6020492521346847" />
          </add>
          <sin>
            <segment_id />
          </sin>
        </add>
      </cos>
    </horizontal>
    <vertical>
      <cos>
        <mul>
          <time />
          <const value="1.5859283104170863" />
        </mul>
      </cos>
    </vertical>
  </genome>
  <genome version="1" fitness="45.98109089561956">
    <lrf orientation="16" range="49" threshold="3" />
    <horizontal>
      <cos>
        <add>
          <add>
            <time />
            <const value="0.6020492521346847" />
          </add>
          <sin>
            <segment_id />
          </sin>
        </add>
      </cos>
    </horizontal>
    <vertical>
      <cos>
        <mul>
          <time />
          <const value="1.5859283104170863" />
        </mul>
      </cos>
    </vertical>
  </genome>
</genomes>
