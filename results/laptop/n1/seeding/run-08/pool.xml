<?xml version="1.0" encoding="UTF-8"?>
<genomes version="1">
  <genome version="1" fitness="30.610236083290015">
    <lrf orientation="207" range="180" threshold="100" />
    <horizontal>
      <div>
        <sin>
          <mul>
            <time />
            <const value="0.5790320918558753" />
          </mul>
        </sin>
        <mul>
          <sub>
            <segment_id />
            <time />
          </sub>
          <sub>
            <segment_id />
            <const value="1.5537957732508647" />
          </sub>
        </mul>
      </div>
    </horizontal>
    <vertical>
      <sin>
        <adf />
      </sin>
    </vertical>
  </genome>
  <genome version="1" fitness="30.610236083290015">
    <lrf orientation="207" range="180" threshold="100" />
    <horizontal>
      <div>
        <sin>
          <mul>
            <time />
            <const value="0.5790320918558753" />
          </mul>
        </sin>
        <mul>
          <sub>
            <segment_id />
            <time />
          </sub>
          <sub>
            <segment_id />
            <const value="1.5537957732508647" />
          </sub>
        </mul>
      </div>
    </horizontal>
    <vertical>
      <sin>
        <adf />
      </sin>
    </vertical>
  </genome>
  <genome version="1" fitness="30.610236083290015">
    <lrf orientation="207" range="180" threshold="100" />
    <horizontal>
      <div>
        <sin>
          <mul>
            <time />
            <const value="0.5790320918558753" />
          </mul>
        </sin>
        <mul>
          <sub>
            <segment_id />
            <time />
          </sub>
          <sub>
            <segment_id />
            <const value="1.5537957732508647" />
          </sub>
        </mul>
      </div>
    </horizontal>
    <vertical>
      <sin>
        <adf />
      </sin>
    </vertical>
  </genome>
  <genome version="1" fitness="30.610236083290015">
    <lrf orientation="207" range="180" threshold="100" />
    <horizontal>
      <div>
        <sin>
          <mul>
            <time />
            <const value="0.5790320918558753" />
          </mul>
        </sin>
        <mul>
          <sub>
            <segment_id />
            <time />
          </sub>
          <sub>
            <segment_id />
            <const value="1.5537957732508647" />
          </sub>
        </mul>
      </div>
    </horizontal>
    <vertical>
      <sin>
        <adf />
      </sin>
    </vertical>
  </genome>
  <genome version="1" fitness="30.610236083290015">
    <lrf orientation="207" range="180" threshold="100" />
    <horizontal>
      <div>
        <sin>
          <mul>
            <time />
            <const value="0.5790320918558753" />
          </mul>
        </sin>
        <mul>
          <sub>
            <segment_id />
            <time />
          </sub>
          <sub>
            <segment_id />
            <const value="1.5537957732508647" />
          </sub>
        </mul>
      </div>
    </horizontal>
    <vertical>
      <sin>
        <adf />
      </sin>
    </vertical>
  </genome>
  <genome version="1" fitness="30.610236083290015">
    <lrf orientation="207" range="180" threshold="100" />
    <horizontal>
      <div>
        <sin>
          <mul>
            <time />
            <const value="0.5790320918558753" />
          </mul>
        </sin>
        <mul>
          <sub>
            <segment_id />
            <time />
          </sub>
          <sub>
            <segment_id />
            <const value="1.5537957732508647" />
          </sub>
        </mul>
      </div>
    </horizontal>
    <vertical>
      <sin>
        <adf />
      </sin>
    </vertical>
  </genome>
</genomes>
