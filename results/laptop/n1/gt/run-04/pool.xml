<?xml version="1.0" encoding="UTF-8"?>
<genomes version="1">
  <genome version="1" fitness="25.90759510011071">
    <lrf orientation="229" range="171" threshold="216" />
    <horizontal>
      <sin>
        <mul>
          <cos>
            <add>
              <const value="0.18227839846448846" />
              <time />
            </add>
          </cos>
          <cos>
            <sin>
              <const value="1.0496522243879791" />
            </sin>
          </cos>
        </mul>
      </sin>
    </horizontal>
    <vertical>
      <mul>
        <sin>
          <add>
            <mul>
              <pi />
              <const value="1.5480041087821463" />
            </mul>
            <mul>
              <const value="1.8408954395921677" />
              <pi />
            </mul>
          </add>
        </sin>
        <div>
          <add>
            <cos>
              <const value="0.7365364493490618" />
            </cos>
            <add>
              <const value="1.3908269146754595" />
              <const value="1.354026487778156" />
            </add>
          </add>
          <cos>
            <div>
              <time />
              <segment_id />
            </div>
          </cos>
        </div>
      </mul>
    </vertical>
  </genome>
  <genome version="1" fitness="25.90759510011071">
    <lrf orientation="229" range="171" threshold="216" />
    <horizontal>
      <sin>
        <mul>
          <cos>
            <add>
              <const value="0.18227839846448846" />
              <time />
            </add>
          </cos>
          <cos>
            <sin>
              <const value="1.0496522243879791" />
            </sin>
          </cos>
        </mul>
      </sin>
    </horizontal>
    <vertical>
      <mul>
        <sin>
          <add>
            <mul>
              <pi />
              <const value="1.5480041087821463" />
            </mul>
            <mul>
              <const value="1.8408954395921677" />
              <pi />
            </mul>
          </add>
        </sin>
        <div>
          <add>
            <cos>
              <const value="0.7365364493490618" />
            </cos>
            <add>
              <const value="1.3908269146754595" />
              <const value="1.354026487778156" />
            </add>
          </add>
          <cos>
            <div>
              <time />
              <segment_id />
            </div>
          </cos>
        </div>
      </mul>
    </vertical>
  </genome>
  <genome version="1" fitness="24.714084257012086">
    <lrf orientation="229" range="171" threshold="216" />
    <horizontal>
      <sin>
        <mul>
          <cos>
            <add>
              <const value="0.18227839846448846" />
              <time />
            </add>
          </cos>
          <cos>
            <sin>
              <const value="1.0496522243879791" />
            </sin>
          </cos>
        </mul>
      </sin>
    </horizontal>
    <vertical>
      <mul>
        <sin>
          <add>
            <mul>
              <pi />
              <const value="1.5480041087821463" />
            </mul>
            <mul>
              <sub>
                <sub>
                  <segment_id />
                  <adf />
                </sub>
                <cos>
                  <sin>
                    <segment_id />
                  </sin>
                </cos>
              </sub>
              <pi />
            </mul>
          </add>
        </sin>
        <div>
          <add>
            <cos>
              <const value="0.7365364493490618" />
            </cos>
            <add>
              <const value="1.3908269146754595" />
              <const value="1.354026487778156" />
            </add>
          </add>
          <cos>
            <div>
              <time />
              <segment_id />
            </div>
          </cos>
        </div>
      </mul>
    </vertical>
  </genome>
  <genome version="1" fitness="22.346104471878782">
    <lrf orientation="229" range="171" threshold="216" />
    <horizontal>
      <sin>
        <mul>
          <div>
            <div>
              <segment_id />
              <div>
                <sub>
                  <time />
                  <mul>
                    <sub>
                      <segment_id />
                      <segment_id />
                    </sub>
                    <pi />
                  </mul>
                </sub>
                <cos>
                  <mul>
                    <cos>
                      <sin>
                        <const value="1.0496522243879791" />
                      </sin>
                    </cos>
                    <pi />
                  </mul>
                </cos>
              </div>
            </div>
            <cos>
              <pi />
            </cos>
          </div>
          <cos>
            <sin>
              <const value="1.0496522243879791" />
            </sin>
          </cos>
        </mul>
      </sin>
    </horizontal>
    <vertical>
      <add>
        <sub>
          <const value="0.9618573869098781" />
          <const value="0.12275501666935362" />
        </sub>
        <cos>
          <time />
        </cos>
      </add>
    </vertical>
  </genome>
  <genome version="1" fitness="20.344697517562086">
    <lrf orientation="230" range="39" threshold="0" />
    <horizontal>
      <div>
        <div>
          <segment_id />
          <div>
            <sub>
              <time />
              <mul>
                <sub>
                  <segment_id />
                  <segment_id />
                </sub>
                <pi />
              </mul>
            </sub>
            <cos>
              <mul>
                <cos>
                  <sin>
                    <const value="1.0496522243879791" />
                  </sin>
                </cos>
                <pi />
              </mul>
            </cos>
          </div>
        </div>
        <cos>
          <pi />
        </cos>
      </div>
    </horizontal>
    <vertical>
      <add>
        <sin>
          <segment_id />
        </sin>
        <cos>
          <time />
        </cos>
      </add>
    </vertical>
  </genome>
  <genome version="1" fitness="20.108668004483555">
    <lrf orientation="230" range="39" threshold="0" />
    <horizontal>
      <div>
        <div>
          <segment_id />
          <div>
            <sub>
              <time />
              <mul>
                <sub>
                  <segment_id />
                  <segment_id />
                </sub>
                <pi />
              </mul>
            </sub>
            <div>
              <const value="0.1968806049175862" />
              <segment_id />
            </div>
          </div>
        </div>
        <cos>
          <pi />
        </cos>
      </div>
    </horizontal>
    <vertical>
      <add>
        <sub>
          <const value="0.9618573869098781" />
          <const value="0.12275501666935362" />
        </sub>
        <cos>
          <time />
        </cos>
      </add>
    </vertical>
  </genome>
</genomes>
