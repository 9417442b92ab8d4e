<?xml version="1.0" encoding="UTF-8"?>
<genomes version="1">
  <genome version="1" fitness="21.891220348936525">
    <lrf orientation="231" range="59" threshold="85" />
    <horizontal>
      <sin>
        <mul>
          <mul>
            <sin>
              <segment_id />
            </sin>
            <sin>
              <const value="0.6049356194983924" />
            </sin>
          </mul>
          <add>
            <mul>
              <segment_id />
              <const value="0.5883606617820869" />
            </mul>
            <sin>
              <time />
            </sin>
          </add>
        </mul>
      </sin>
    </horizontal>
    <vertical>
      <sub>
        <const value="1.5452334561218828" />
        <pi />
      </sub>
    </vertical>
  </genome>
  <genome version="1" fitness="18.903999756644456">
    <lrf orientation="202" range="158" threshold="243" />
    <horizontal>
      <sin>
        <sub>
          <pi />
          <time />
        </sub>
      </sin>
    </horizontal>
    <vertical>
      <mul>
        <add>
          <sin>
            <div>
              <const value="0.6075179530815835" />
              <const value="0.7048722924605566" />
            </div>
          </sin>
          <sin>
            <add>
              <pi />
              <const value="0.7219413790711484" />
            </add>
          </sin>
        </add>
        <add>
          <mul>
            <cos>
              <segment_id />
            </cos>
            <cos>
              <pi />
            </cos>
          </mul>
          <sub>
            <sin>
              <pi />
            </sin>
            <sub>
              <adf />
              <const value="1.7869898304392062" />
            </sub>
          </sub>
        </add>
      </mul>
    </vertical>
  </genome>
  <genome version="1" fitness="18.903999756644456">
    <lrf orientation="202" range="158" threshold="243" />
    <horizontal>
      <sin>
        <sub>
          <pi />
          <time />
        </sub>
      </sin>
    </horizontal>
    <vertical>
      <mul>
        <add>
          <sin>
            <div>
              <const value="0.6075179530815835" />
              <const value="0.7048722924605566" />
            </div>
          </sin>
          <sin>
            <add>
              <pi />
              <const value="0.7219413790711484" />
            </add>
          </sin>
        </add>
        <add>
          <mul>
            <cos>
              <segment_id />
            </cos>
            <cos>
              <pi />
            </cos>
          </mul>
          <sub>
            <sin>
              <pi />
            </sin>
            <sub>
              <adf />
              <const value="1.7869898304392062" />
            </sub>
          </sub>
        </add>
      </mul>
    </vertical>
  </genome>
  <genome version="1" fitness="18.903999756644456">
    <lrf orientation="202" range="158" threshold="243" />
    <horizontal>
      <sin>
        <sub>
          <pi />
          <time />
        </sub>
      </sin>
    </horizontal>
    <vertical>
      <mul>
        <add>
          <sin>
            <div>
              <const value="0.6075179530815835" />
              <const value="0.7048722924605566" />
            </div>
          </sin>
          <sin>
            <add>
              <pi />
              <const value="0.7219413790711484" />
            </add>
          </sin>
        </add>
        <add>
          <mul>
            <cos>
              <segment_id />
            </cos>
            <cos>
              <pi />
            </cos>
          </mul>
          <sub>
            <sin>
              <pi />
            </sin>
            <sub>
              <adf />
              <const value="1.7869898304392062" />
            </sub>
          </sub>
        </add>
      </mul>
    </vertical>
  </genome>
  <genome version="1" fitness="18.903999756644456">
    <lrf orientation="202" range="158" threshold="243" />
    <horizontal>
      <sin>
        <sub>
          <pi />
          <time />
        </sub>
      </sin>
    </horizontal>
    <vertical>
      <mul>
        <add>
          <sin>
            <div>
              <const value="0.6075179530815835" />
              <const value="0.7048722924605566" />
            </div>
          </sin>
          <sin>
            <add>
              <pi />
              <const value="0.7219413790711484" />
            </add>
          </sin>
        </add>
        <add>
          <mul>
            <cos>
              <segment_id />
            </cos>
            <cos>
              <pi />
            </cos>
          </mul>
          <sub>
            <sin>
              <pi />
            </sin>
            <sub>
              <adf />
              <const value="1.7869898304392062" />
            </sub>
          </sub>
        </add>
      </mul>
    </vertical>
  </genome>
  <genome version="1" fitness="18.903999756644456">
    <lrf orientation="202" range="158" threshold="243" />
    <horizontal>
      <sin>
        <sub>
          <pi />
          <time />
        </sub>
      </sin>
    </horizontal>
    <vertical>
      <mul>
        <add>
          <sin>
            <div>
              <const value="0.6075179530815835" />
              <const value="0.7048722924605566" />
            </div>
          </sin>
          <sin>
            <add>
              <pi />
              <const value="0.7219413790711484" />
            </add>
          </sin>
        </add>
        <add>
          <mul>
            <cos>
              <segment_id />
            </cos>
            <cos>
              <pi />
            </cos>
          </mul>
          <sub>
            <sin>
              <pi />
            </sin>
            <sub>
              <adf />
              <const value="1.7869898304392062" />
            </sub>
          </sub>
        </add>
      </mul>
    </vertical>
  </genome>
</genomes>
