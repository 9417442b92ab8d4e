<?xml version="1.0" encoding="UTF-8"?>
<genomes version="2">
  <genome version="2" fitness="54.34355692665877" recorded_fitness="60.508241937185275" label="from /work/main/results/paper/stage1/run-22/pool.xml: stage 1 generation 33; fitness: mean of 1 trials on the plain, trial seeds 6410531214511445205">
    <lrf orientation="252" range="20" threshold="61" />
    <horizontal>
      <div>
        <sin>
          <add>
            <mul>
              <cos>
                <sub>
                  <segment_id />
                  <time />
                </sub>
              </cos>
              <sin>
                <pi />
              </sin>
            </mul>
            <const value="1.0099972799514187" />
          </add>
        </sin>
        <segment_id />
      </div>
    </horizontal>
    <vertical>
      <sub>
        <div>
          <sin>
            <mul>
              <cos>
                <adf />
              </cos>
              <const value="1.5062041565895052" />
            </mul>
          </sin>
          <pi />
        </div>
        <cos>
          <sin>
            <time />
          </sin>
        </cos>
      </sub>
    </vertical>
  </genome>
  <genome version="2" fitness="53.10378719503304" recorded_fitness="62.801180897295545" label="from /work/main/results/paper/stage1/run-22/pool.xml: stage 1 generation 37; fitness: mean of 1 trials on the plain, trial seeds 6410531214511445205">
    <lrf orientation="252" range="20" threshold="61" />
    <horizontal>
      <div>
        <sin>
          <sin>
            <const value="1.8083287944716173" />
          </sin>
        </sin>
        <segment_id />
      </div>
    </horizontal>
    <vertical>
      <sub>
        <div>
          <cos>
            <adf />
          </cos>
          <pi />
        </div>
        <cos>
          <sin>
            <time />
          </sin>
        </cos>
      </sub>
    </vertical>
  </genome>
  <genome version="2" fitness="52.68328170272793" recorded_fitness="68.30340315434813" label="from /work/main/results/paper/stage1/run-22/pool.xml: stage 1 generation 27; fitness: mean of 1 trials on the plain, trial seeds 6410531214511445205">
    <lrf orientation="252" range="20" threshold="61" />
    <horizontal>
      <div>
        <sin>
          <add>
            <sin>
              <pi />
            </sin>
            <const value="1.0099972799514187" />
          </add>
        </sin>
        <segment_id />
      </div>
    </horizontal>
    <vertical>
      <sub>
        <div>
          <cos>
            <adf />
          </cos>
          <pi />
        </div>
        <cos>
          <sin>
            <time />
          </sin>
        </cos>
      </sub>
    </vertical>
  </genome>
  <genome version="2" fitness="51.75168731707607" recorded_fitness="60.28121058608121" label="from /work/main/results/paper/stage1/run-22/pool.xml: stage 1 generation 13; fitness: mean of 1 trials on the plain, trial seeds 6410531214511445205">
    <lrf orientation="252" range="20" threshold="61" />
    <horizontal>
      <div>
        <sin>
          <mul>
            <const value="1.0099972799514187" />
            <sin>
              <const value="1.8083287944716173" />
            </sin>
          </mul>
        </sin>
        <segment_id />
      </div>
    </horizontal>
    <vertical>
      <sub>
        <div>
          <sin>
            <mul>
              <cos>
                <adf />
              </cos>
              <const value="1.5062041565895052" />
            </mul>
          </sin>
          <pi />
        </div>
        <cos>
          <sin>
            <time />
          </sin>
        </cos>
      </sub>
    </vertical>
  </genome>
  <genome version="2" fitness="46.85883960851141" recorded_fitness="59.541142823809906" label="from /work/main/results/paper/stage1/run-22/pool.xml: stage 1 generation 23; fitness: mean of 1 trials on the plain, trial seeds 6410531214511445205">
    <lrf orientation="252" range="20" threshold="61" />
    <horizontal>
      <div>
        <sin>
          <add>
            <sin>
              <pi />
            </sin>
            <const value="1.0099972799514187" />
          </add>
        </sin>
        <segment_id />
      </div>
    </horizontal>
    <vertical>
      <sub>
        <div>
          <sin>
            <mul>
              <cos>
                <adf />
              </cos>
              <const value="1.5062041565895052" />
            </mul>
          </sin>
          <pi />
        </div>
        <cos>
          <sin>
            <time />
          </sin>
        </cos>
      </sub>
    </vertical>
  </genome>
  <genome version="2" fitness="31.00989143511147" recorded_fitness="59.504347059530545" label="from /work/main/results/paper/stage1/run-22/pool.xml: stage 1 generation 29; fitness: mean of 1 trials on the plain, trial seeds 6410531214511445205">
    <lrf orientation="252" range="20" threshold="61" />
    <horizontal>
      <div>
        <sin>
          <add>
            <sin>
              <pi />
            </sin>
            <const value="1.0099972799514187" />
          </add>
        </sin>
        <segment_id />
      </div>
    </horizontal>
    <vertical>
      <sub>
        <div>
          <sin>
            <mul>
              <cos>
                <adf />
              </cos>
              <const value="1.5062041565895052" />
            </mul>
          </sin>
          <pi />
        </div>
        <cos>
          <sin>
            <add>
              <pi />
              <time />
            </add>
          </sin>
        </cos>
      </sub>
    </vertical>
  </genome>
</genomes>
