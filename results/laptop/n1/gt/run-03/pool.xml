<?xml version="1.0" encoding="UTF-8"?>
<genomes version="1">
  <genome version="1" fitness="33.98628117733058">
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
  <genome version="1" fitness="33.98628117733058">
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
  <genome version="1" fitness="33.98628117733058">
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
  <genome version="1" fitness="33.98628117733058">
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
  <genome version="1" fitness="25.43373360812306">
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
              <add>
                <pi />
                <const value="0.7219413790711484" />
              </add>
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
  <genome version="1" fitness="25.111943207661977">
    <lrf orientation="245" range="44" threshold="125" />
    <horizontal>
      <mul>
        <pi />
        <cos>
          <add>
            <sub>
              <time />
              <pi />
            </sub>
            <cos>
              <time />
            </cos>
          </add>
        </cos>
      </mul>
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
