<?xml version="1.0" encoding="UTF-8"?>
<genomes version="1">
  <genome version="1" fitness="35.78607957699756">
    <lrf orientation="87" range="23" threshold="21" />
    <horizontal>
      <div>
        <mul>
          <add>
            <sin>
              <sin>
                <time />
              </sin>
            </sin>
            <sin>
              <div>
                <time />
                <const value="0.8587981732911327" />
              </div>
            </sin>
          </add>
          <sin>
            <sub>
              <sub>
                <time />
                <pi />
              </sub>
              <div>
                <time />
                <pi />
              </div>
            </sub>
          </sin>
        </mul>
        <add>
          <sub>
            <div>
              <cos>
                <time />
              </cos>
              <add>
                <segment_id />
                <pi />
              </add>
            </div>
            <sub>
              <sin>
                <segment_id />
              </sin>
              <add>
                <pi />
                <segment_id />
              </add>
            </sub>
          </sub>
          <div>
            <sin>
              <div>
                <time />
                <time />
              </div>
            </sin>
            <add>
              <cos>
                <const value="1.9505566810823245" />
              </cos>
              <sin>
                <pi />
              </sin>
            </add>
          </div>
        </add>
      </div>
    </horizontal>
    <vertical>
      <sub>
        <div>
          <add>
            <sin>
              <sin>
                <time />
              </sin>
            </sin>
            <sub>
              <div>
                <segment_id />
                <adf />
              </div>
              <mul>
                <const value="0.8159806605189586" />
                <const value="0.9554384682358821" />
              </mul>
            </sub>
          </add>
          <div>
            <sub>
              <sub>
                <adf />
                <time />
              </sub>
              <sub>
                <adf />
                <segment_id />
              </sub>
            </sub>
            <sin>
              <sin>
                <pi />
              </sin>
            </sin>
          </div>
        </div>
        <sub>
          <sin>
            <sub>
              <sub>
                <pi />
                <pi />
              </sub>
              <sub>
                <const value="1.2408561059650733" />
                <time />
              </sub>
            </sub>
          </sin>
          <add>
            <sin>
              <sub>
                <pi />
                <pi />
              </sub>
            </sin>
            <cos>
              <div>
                <adf />
                <const value="0.004944961526101244" />
              </div>
            </cos>
          </add>
        </sub>
      </sub>
    </vertical>
  </genome>
  <genome version="1" fitness="35.78607957699756">
    <lrf orientation="87" range="23" threshold="21" />
    <horizontal>
      <div>
        <mul>
          <add>
            <sin>
              <sin>
                <time />
              </sin>
            </sin>
            <sin>
              <div>
                <time />
                <const value="0.8587981732911327" />
              </div>
            </sin>
          </add>
          <sin>
            <sub>
              <sub>
                <time />
                <pi />
              </sub>
              <div>
                <time />
                <pi />
              </div>
            </sub>
          </sin>
        </mul>
        <add>
          <sub>
            <div>
              <cos>
                <time />
              </cos>
              <add>
                <segment_id />
                <pi />
              </add>
            </div>
            <sub>
              <sin>
                <segment_id />
              </sin>
              <add>
                <pi />
                <segment_id />
              </add>
            </sub>
          </sub>
          <div>
            <sin>
              <div>
                <time />
                <time />
              </div>
            </sin>
            <add>
              <cos>
                <const value="1.9505566810823245" />
              </cos>
              <sin>
                <pi />
              </sin>
            </add>
          </div>
        </add>
      </div>
    </horizontal>
    <vertical>
      <sub>
        <div>
          <add>
            <sin>
              <sin>
                <time />
              </sin>
            </sin>
            <sub>
              <div>
                <segment_id />
                <adf />
              </div>
              <mul>
                <const value="0.8159806605189586" />
                <const value="0.9554384682358821" />
              </mul>
            </sub>
          </add>
          <div>
            <sub>
              <sub>
                <adf />
                <time />
              </sub>
              <sub>
                <adf />
                <segment_id />
              </sub>
            </sub>
            <sin>
              <sin>
                <pi />
              </sin>
            </sin>
          </div>
        </div>
        <sub>
          <sin>
            <sub>
              <sub>
                <pi />
                <pi />
              </sub>
              <sub>
                <const value="1.2408561059650733" />
                <time />
              </sub>
            </sub>
          </sin>
          <add>
            <sin>
              <sub>
                <pi />
                <pi />
              </sub>
            </sin>
            <cos>
              <div>
                <adf />
                <const value="0.004944961526101244" />
              </div>
            </cos>
          </add>
        </sub>
      </sub>
    </vertical>
  </genome>
  <genome version="1" fitness="35.78607957699756">
    <lrf orientation="87" range="23" threshold="21" />
    <horizontal>
      <div>
        <mul>
          <add>
            <sin>
              <sin>
                <time />
              </sin>
            </sin>
            <sin>
              <div>
                <time />
                <const value="0.8587981732911327" />
              </div>
            </sin>
          </add>
          <sin>
            <sub>
              <sub>
                <time />
                <pi />
              </sub>
              <div>
                <time />
                <pi />
              </div>
            </sub>
          </sin>
        </mul>
        <add>
          <sub>
            <div>
              <cos>
                <time />
              </cos>
              <add>
                <segment_id />
                <pi />
              </add>
            </div>
            <sub>
              <sin>
                <segment_id />
              </sin>
              <add>
                <pi />
                <segment_id />
              </add>
            </sub>
          </sub>
          <div>
            <sin>
              <div>
                <time />
                <time />
              </div>
            </sin>
            <add>
              <cos>
                <const value="1.9505566810823245" />
              </cos>
              <sin>
                <pi />
              </sin>
            </add>
          </div>
        </add>
      </div>
    </horizontal>
    <vertical>
      <sub>
        <div>
          <add>
            <sin>
              <sin>
                <time />
              </sin>
            </sin>
            <sub>
              <div>
                <segment_id />
                <adf />
              </div>
              <mul>
                <const value="0.8159806605189586" />
                <const value="0.9554384682358821" />
              </mul>
            </sub>
          </add>
          <div>
            <sub>
              <sub>
                <adf />
                <time />
              </sub>
              <sub>
                <adf />
                <segment_id />
              </sub>
            </sub>
            <sin>
              <sin>
                <pi />
              </sin>
            </sin>
          </div>
        </div>
        <sub>
          <sin>
            <sub>
              <sub>
                <pi />
                <pi />
              </sub>
              <sub>
                <const value="1.2408561059650733" />
                <time />
              </sub>
            </sub>
          </sin>
          <add>
            <sin>
              <sub>
                <pi />
                <pi />
              </sub>
            </sin>
            <cos>
              <div>
                <adf />
                <const value="0.004944961526101244" />
              </div>
            </cos>
          </add>
        </sub>
      </sub>
    </vertical>
  </genome>
  <genome version="1" fitness="35.78607957699756">
    <lrf orientation="87" range="23" threshold="21" />
    <horizontal>
      <div>
        <mul>
          <add>
            <sin>
              <sin>
                <time />
              </sin>
            </sin>
            <sin>
              <div>
                <time />
                <const value="0.8587981732911327" />
              </div>
            </sin>
          </add>
          <sin>
            <sub>
              <sub>
                <time />
                <pi />
              </sub>
              <div>
                <time />
                <pi />
              </div>
            </sub>
          </sin>
        </mul>
        <add>
          <sub>
            <div>
              <cos>
                <time />
              </cos>
              <add>
                <segment_id />
                <pi />
              </add>
            </div>
            <sub>
              <sin>
                <segment_id />
              </sin>
              <add>
                <pi />
                <segment_id />
              </add>
            </sub>
          </sub>
          <div>
            <sin>
              <div>
                <time />
                <time />
              </div>
            </sin>
            <add>
              <cos>
                <const value="1.9505566810823245" />
              </cos>
              <sin>
                <pi />
              </sin>
            </add>
          </div>
        </add>
      </div>
    </horizontal>
    <vertical>
      <sub>
        <div>
          <add>
            <sin>
              <sin>
                <time />
              </sin>
            </sin>
            <sub>
              <div>
                <segment_id />
                <adf />
              </div>
              <mul>
                <const value="0.8159806605189586" />
                <const value="0.9554384682358821" />
              </mul>
            </sub>
          </add>
          <div>
            <sub>
              <sub>
                <adf />
                <time />
              </sub>
              <sub>
                <adf />
                <segment_id />
              </sub>
            </sub>
            <sin>
              <sin>
                <pi />
              </sin>
            </sin>
          </div>
        </div>
        <sub>
          <sin>
            <sub>
              <sub>
                <pi />
                <pi />
              </sub>
              <sub>
                <const value="1.2408561059650733" />
                <time />
              </sub>
            </sub>
          </sin>
          <add>
            <sin>
              <sub>
                <pi />
                <pi />
              </sub>
            </sin>
            <cos>
              <div>
                <adf />
                <const value="0.004944961526101244" />
              </div>
            </cos>
          </add>
        </sub>
      </sub>
    </vertical>
  </genome>
  <genome version="1" fitness="35.78607957699756">
    <lrf orientation="87" range="23" threshold="21" />
    <horizontal>
      <div>
        <mul>
          <add>
            <sin>
              <sin>
                <time />
              </sin>
            </sin>
            <sin>
              <div>
                <time />
                <const value="0.8587981732911327" />
              </div>
            </sin>
          </add>
          <sin>
            <sub>
              <sub>
                <time />
                <pi />
              </sub>
              <div>
                <time />
                <pi />
              </div>
            </sub>
          </sin>
        </mul>
        <add>
          <sub>
            <div>
              <cos>
                <time />
              </cos>
              <add>
                <segment_id />
                <pi />
              </add>
            </div>
            <sub>
              <sin>
                <segment_id />
              </sin>
              <add>
                <pi />
                <segment_id />
              </add>
            </sub>
          </sub>
          <div>
            <sin>
              <div>
                <time />
                <time />
              </div>
            </sin>
            <add>
              <cos>
                <const value="1.9505566810823245" />
              </cos>
              <sin>
                <pi />
              </sin>
            </add>
          </div>
        </add>
      </div>
    </horizontal>
    <vertical>
      <sub>
        <div>
          <add>
            <sin>
              <sin>
                <time />
              </sin>
            </sin>
            <sub>
              <div>
                <segment_id />
                <adf />
              </div>
              <mul>
                <const value="0.8159806605189586" />
                <const value="0.9554384682358821" />
              </mul>
            </sub>
          </add>
          <div>
            <sub>
              <sub>
                <adf />
                <time />
              </sub>
              <sub>
                <adf />
                <segment_id />
              </sub>
            </sub>
            <sin>
              <sin>
                <pi />
              </sin>
            </sin>
          </div>
        </div>
        <sub>
          <sin>
            <sub>
              <sub>
                <pi />
                <pi />
              </sub>
              <sub>
                <const value="1.2408561059650733" />
                <time />
              </sub>
            </sub>
          </sin>
          <add>
            <sin>
              <sub>
                <pi />
                <pi />
              </sub>
            </sin>
            <cos>
              <div>
                <adf />
                <const value="0.004944961526101244" />
              </div>
            </cos>
          </add>
        </sub>
      </sub>
    </vertical>
  </genome>
  <genome version="1" fitness="35.78607957699756">
    <lrf orientation="87" range="23" threshold="21" />
    <horizontal>
      <div>
        <mul>
          <add>
            <sin>
              <sin>
                <time />
              </sin>
            </sin>
            <sin>
              <div>
                <time />
                <const value="0.8587981732911327" />
              </div>
            </sin>
          </add>
          <sin>
            <sub>
              <sub>
                <time />
                <pi />
              </sub>
              <div>
                <time />
                <pi />
              </div>
            </sub>
          </sin>
        </mul>
        <add>
          <sub>
            <div>
              <cos>
                <time />
              </cos>
              <add>
                <segment_id />
                <pi />
              </add>
            </div>
            <sub>
              <sin>
                <segment_id />
              </sin>
              <add>
                <pi />
                <segment_id />
              </add>
            </sub>
          </sub>
          <div>
            <sin>
              <div>
                <time />
                <time />
              </div>
            </sin>
            <add>
              <cos>
                <const value="1.9505566810823245" />
              </cos>
              <sin>
                <pi />
              </sin>
            </add>
          </div>
        </add>
      </div>
    </horizontal>
    <vertical>
      <sub>
        <div>
          <add>
            <sin>
              <sin>
                <time />
              </sin>
            </sin>
            <sub>
              <div>
                <segment_id />
                <adf />
              </div>
              <mul>
                <const value="0.8159806605189586" />
                <const value="0.9554384682358821" />
              </mul>
            </sub>
          </add>
          <div>
            <adf />
            <sin>
              <sin>
                <pi />
              </sin>
            </sin>
          </div>
        </div>
        <sub>
          <sin>
            <sub>
              <sub>
                <pi />
                <pi />
              </sub>
              <sub>
                <const value="1.2408561059650733" />
                <time />
              </sub>
            </sub>
          </sin>
          <add>
            <sin>
              <sub>
                <pi />
                <pi />
              </sub>
            </sin>
            <cos>
              <div>
                <adf />
                <const value="0.004944961526101244" />
              </div>
            </cos>
          </add>
        </sub>
      </sub>
    </vertical>
  </genome>
</genomes>
