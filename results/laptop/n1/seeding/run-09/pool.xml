<?xml version="1.0" encoding="UTF-8"?>
<genomes version="1">
  <genome version="1" fitness="34.87007867607711">
    <lrf orientation="251" range="111" threshold="164" />
    <horizontal>
      <mul>
        <mul>
          <cos>
            <time />
          </cos>
          <sub>
            <segment_id />
            <time />
          </sub>
        </mul>
        <sin>
          <sin>
            <segment_id />
          </sin>
        </sin>
      </mul>
    </horizontal>
    <vertical>
      <cos>
        <adf />
      </cos>
    </vertical>
  </genome>
  <genome version="1" fitness="34.87007867607711">
    <lrf orientation="251" range="111" threshold="164" />
    <horizontal>
      <mul>
        <mul>
          <cos>
            <time />
          </cos>
          <sub>
            <segment_id />
            <time />
          </sub>
        </mul>
        <sin>
          <sin>
            <segment_id />
          </sin>
        </sin>
      </mul>
    </horizontal>
    <vertical>
      <cos>
        <adf />
      </cos>
    </vertical>
  </genome>
  <genome version="1" fitness="34.87007867607711">
    <lrf orientation="251" range="111" threshold="164" />
    <horizontal>
      <mul>
        <mul>
          <cos>
            <time />
          </cos>
          <sub>
            <segment_id />
            <time />
          </sub>
        </mul>
        <sin>
          <sin>
            <segment_id />
          </sin>
        </sin>
      </mul>
    </horizontal>
    <vertical>
      <cos>
        <adf />
      </cos>
    </vertical>
  </genome>
  <genome version="1" fitness="34.87007867607711">
    <lrf orientation="251" range="111" threshold="164" />
    <horizontal>
      <mul>
        <mul>
          <cos>
            <time />
          </cos>
          <sub>
            <segment_id />
            <time />
          </sub>
        </mul>
        <sin>
          <sin>
            <segment_id />
          </sin>
        </sin>
      </mul>
    </horizontal>
    <vertical>
      <cos>
        <adf />
      </cos>
    </vertical>
  </genome>
  <genome version="1" fitness="34.87007867607711">
    <lrf orientation="251" range="111" threshold="164" />
    <horizontal>
      <mul>
        <mul>
          <cos>
            <time />
          </cos>
          <sub>
            <segment_id />
            <time />
          </sub>
        </mul>
        <sin>
          <sin>
            <segment_id />
          </sin>
        </sin>
      </mul>
    </horizontal>
    <vertical>
      <cos>
        <adf />
      </cos>
    </vertical>
  </genome>
  <genome version="1" fitness="21.133771510675615">
    <lrf orientation="118" range="154" threshold="16" />
    <horizontal>
      <sin>
        <sin>
          <segment_id />
        </sin>
      </sin>
    </horizontal>
    <vertical>
      <cos>
        <time />
      </cos>
    </vertical>
  </genome>
</genomes>
