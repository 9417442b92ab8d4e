<?xml version="1.0" encoding="UTF-8"?>
<genomes version="1">
  <genome version="1" fitness="52.544417508993995">
    <lrf orientation="71" range="155" threshold="245" />
    <horizontal>
      <cos>
        <sub>
          <const value="1.0157531763687617" />
          <time />
        </sub>
      </cos>
    </horizontal>
    <vertical>
      <mul>
        <cos>
          <time />
        </cos>
        <sub>
          <const value="1.5781027602131998" />
          <segment_id />
        </sub>
      </mul>
    </vertical>
  </genome>
  <genome version="1" fitness="31.914526269205645">
    <lrf orientation="35" range="92" threshold="3" />
    <horizontal>
      <sin>
        <sin>
          <add>
            <sin>
              <time />
            </sin>
            <pi />
          </add>
        </sin>
      </sin>
    </horizontal>
    <vertical>
      <sin>
        <mul>
          <sin>
            <time />
          </sin>
          <sub>
            <const value="1.5781027602131998" />
            <segment_id />
          </sub>
        </mul>
      </sin>
    </vertical>
  </genome>
  <genome version="1" fitness="31.914526269205645">
    <lrf orientation="35" range="92" threshold="3" />
    <horizontal>
      <sin>
        <sin>
          <add>
            <sin>
              <time />
            </sin>
            <pi />
          </add>
        </sin>
      </sin>
    </horizontal>
    <vertical>
      <sin>
        <mul>
          <sin>
            <time />
          </sin>
          <sub>
            <const value="1.5781027602131998" />
            <segment_id />
          </sub>
        </mul>
      </sin>
    </vertical>
  </genome>
  <genome version="1" fitness="27.90077484053559">
    <lrf orientation="71" range="155" threshold="245" />
    <horizontal>
      <cos>
        <sub>
          <const value="1.0157531763687617" />
          <time />
        </sub>
      </cos>
    </horizontal>
    <vertical>
      <add>
        <adf />
        <sin>
          <cos>
            <time />
          </cos>
        </sin>
      </add>
    </vertical>
  </genome>
  <genome version="1" fitness="27.90077484053559">
    <lrf orientation="71" range="155" threshold="245" />
    <horizontal>
      <cos>
        <sub>
          <const value="1.0157531763687617" />
          <time />
        </sub>
      </cos>
    </horizontal>
    <vertical>
      <add>
        <adf />
        <sin>
          <cos>
            <time />
          </cos>
        </sin>
      </add>
    </vertical>
  </genome>
  <genome version="1" fitness="27.90077484053559">
    <lrf orientation="71" range="155" threshold="245" />
    <horizontal>
      <cos>
        <sub>
          <const value="1.0157531763687617" />
          <time />
        </sub>
      </cos>
    </horizontal>
    <vertical>
      <add>
        <adf />
        <sin>
          <cos>
            <time />
          </cos>
        </sin>
      </add>
    </vertical>
  </genome>
</genomes>
