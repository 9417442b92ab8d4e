<?xml version="1.0" encoding="UTF-8"?>
<genomes version="1">
  <genome version="1" fitness="22.625398233568845">
    <lrf orientation="40" range="106" threshold="154" />
    <horizontal>
      <sub>
        <sin>
          <div>
            <cos>
              <time />
            </cos>
            <div>
              <time />
              <pi />
            </div>
          </div>
        </sin>
        <div>
          <cos>
            <div>
              <segment_id />
              <const value="1.4248830240283212" />
            </div>
          </cos>
          <mul>
            <sub>
              <const value="0.10783200914562907" />
              <time />
            </sub>
            <cos>
              <const value="0.2569693696047963" />
            </cos>
          </mul>
        </div>
      </sub>
    </horizontal>
    <vertical>
      <add>
        <sin>
          <add>
            <time />
            <const value="1.8741443729484732" />
          </add>
        </sin>
        <cos>
          <sin>
            <time />
          </sin>
        </cos>
      </add>
    </vertical>
  </genome>
  <genome version="1" fitness="22.19010879769433">
    <lrf orientation="40" range="106" threshold="154" />
    <horizontal>
      <sub>
        <sin>
          <div>
            <cos>
              <time />
            </cos>
            <div>
              <time />
              <pi />
            </div>
          </div>
        </sin>
        <div>
          <cos>
            <div>
              <segment_id />
              <const value="1.4248830240283212" />
            </div>
          </cos>
          <mul>
            <sub>
              <const value="0.10783200914562907" />
              <time />
            </sub>
            <cos>
              <const value="0.2569693696047963" />
            </cos>
          </mul>
        </div>
      </sub>
    </horizontal>
    <vertical>
      <cos>
        <add>
          <sin>
            <add>
              <time />
              <const value="1.8741443729484732" />
            </add>
          </sin>
          <cos>
            <sin>
              <time />
            </sin>
          </cos>
        </add>
      </cos>
    </vertical>
  </genome>
  <genome version="1" fitness="22.19010879769433">
    <lrf orientation="40" range="106" threshold="154" />
    <horizontal>
      <sub>
        <sin>
          <div>
            <cos>
              <time />
            </cos>
            <div>
              <time />
              <pi />
            </div>
          </div>
        </sin>
        <div>
          <cos>
            <div>
              <segment_id />
              <const value="1.4248830240283212" />
            </div>
          </cos>
          <mul>
            <sub>
              <const value="0.10783200914562907" />
              <time />
            </sub>
            <cos>
              <const value="0.2569693696047963" />
            </cos>
          </mul>
        </div>
      </sub>
    </horizontal>
    <vertical>
      <cos>
        <add>
          <sin>
            <add>
              <time />
              <const value="1.8741443729484732" />
            </add>
          </sin>
          <cos>
            <sin>
              <time />
            </sin>
          </cos>
        </add>
      </cos>
    </vertical>
  </genome>
  <genome version="1" fitness="22.19010879769433">
    <lrf orientation="40" range="106" threshold="154" />
    <horizontal>
      <sub>
        <sin>
          <div>
            <cos>
              <time />
            </cos>
            <div>
              <time />
              <pi />
            </div>
          </div>
        </sin>
        <div>
          <cos>
            <div>
              <segment_id />
              <const value="1.4248830240283212" />
            </div>
          </cos>
          <mul>
            <sub>
              <const value="0.10783200914562907" />
              <time />
            </sub>
            <cos>
              <const value="0.2569693696047963" />
            </cos>
          </mul>
        </div>
      </sub>
    </horizontal>
    <vertical>
      <cos>
        <add>
          <sin>
            <add>
              <time />
              <const value="1.8741443729484732" />
            </add>
          </sin>
          <cos>
            <sin>
              <time />
            </sin>
          </cos>
        </add>
      </cos>
    </vertical>
  </genome>
  <genome version="1" fitness="22.19010879769433">
    <lrf orientation="40" range="106" threshold="154" />
    <horizontal>
      <sub>
        <sin>
          <div>
            <cos>
              <time />
            </cos>
            <div>
              <time />
              <pi />
            </div>
          </div>
        </sin>
        <div>
          <cos>
            <div>
              <segment_id />
              <const value="1.4248830240283212" />
            </div>
          </cos>
          <mul>
            <sub>
              <const value="0.10783200914562907" />
              <time />
            </sub>
            <cos>
              <const value="0.2569693696047963" />
            </cos>
          </mul>
        </div>
      </sub>
    </horizontal>
    <vertical>
      <cos>
        <add>
          <sin>
            <add>
              <time />
              <const value="1.8741443729484732" />
            </add>
          </sin>
          <cos>
            <sin>
              <time />
            </sin>
          </cos>
        </add>
      </cos>
    </vertical>
  </genome>
  <genome version="1" fitness="22.19010879769433">
    <lrf orientation="40" range="106" threshold="154" />
    <horizontal>
      <sub>
        <sin>
          <div>
            <cos>
              <time />
            </cos>
            <div>
              <time />
              <pi />
            </div>
          </div>
        </sin>
        <div>
          <cos>
            <div>
              <segment_id />
              <const value="1.4248830240283212" />
            </div>
          </cos>
          <mul>
            <sub>
              <const value="0.10783200914562907" />
              <time />
            </sub>
            <cos>
              <const value="0.2569693696047963" />
            </cos>
          </mul>
        </div>
      </sub>
    </horizontal>
    <vertical>
      <cos>
        <add>
          <sin>
            <add>
              <time />
              <const value="1.8741443729484732" />
            </add>
          </sin>
          <cos>
            <sin>
              <time />
            </sin>
          </cos>
        </add>
      </cos>
    </vertical>
  </genome>
</genomes>
