<?xml version="1.0" encoding="UTF-8"?>
<genomes version="2">
  <genome version="2" fitness="147.18832809115239" recorded_fitness="136.2409720695626" label="stage 1 generation 31; fitness: mean of 1 trials on the plain, trial seeds 16953895394703581780">
    <lrf orientation="173" range="205" threshold="177" />
    <horizontal>
      <sin>
        <sin>
          <add>
            <sin>
              <cos>
                <const value="1.2275271904420995" />
              </cos>
            </sin>
            <add>
              <sub>
                <pi />
                <pi />
              </sub>
              <sub>
                <sin>
                  <sub>
                    <pi />
                    <pi />
                  </sub>
                </sin>
                <add>
                  <sub>
                    <const value="0.5453645188223102" />
                    <const value="0.9531809416528079" />
                  </sub>
                  <sub>
                    <time />
                    <segment_id />
                  </sub>
                </add>
              </sub>
            </add>
          </add>
        </sin>
      </sin>
    </horizontal>
    <vertical>
      <add>
        <div>
          <pi />
          <adf />
        </div>
        <cos>
          <cos>
            <segment_id />
          </cos>
        </cos>
      </add>
    </vertical>
  </genome>
  <genome version="2" fitness="147.18832809115239" recorded_fitness="136.2409720695626" label="stage 1 generation 31; fitness: mean of 1 trials on the plain, trial seeds 16953895394703581780">
    <lrf orientation="173" range="205" threshold="177" />
    <horizontal>
      <sin>
        <sin>
          <add>
            <sin>
              <cos>
                <const value="1.2275271904420995" />
              </cos>
            </sin>
            <add>
              <sub>
                <pi />
                <pi />
              </sub>
              <sub>
                <sin>
                  <sub>
                    <pi />
                    <pi />
                  </sub>
                </sin>
                <add>
                  <sub>
                    <const value="0.5453645188223102" />
                    <const value="0.9531809416528079" />
                  </sub>
                  <sub>
                    <time />
                    <segment_id />
                  </sub>
                </add>
              </sub>
            </add>
          </add>
        </sin>
      </sin>
    </horizontal>
    <vertical>
      <add>
        <div>
          <pi />
          <adf />
        </div>
        <cos>
          <add>
            <div>
              <pi />
              <adf />
            </div>
            <cos>
              <cos>
                <segment_id />
              </cos>
            </cos>
          </add>
        </cos>
      </add>
    </vertical>
  </genome>
  <genome version="2" fitness="132.17567046998906" recorded_fitness="132.39529179051988" label="stage 1 generation 25; fitness: mean of 1 trials on the plain, trial seeds 16953895394703581780">
    <lrf orientation="173" range="205" threshold="177" />
    <horizontal>
      <sin>
        <sin>
          <add>
            <sin>
              <cos>
                <const value="1.2275271904420995" />
              </cos>
            </sin>
            <add>
              <sub>
                <pi />
                <pi />
              </sub>
              <sub>
                <sin>
                  <sin>
                    <add>
                      <sin>
                        <const value="1.2275271904420995" />
                      </sin>
                      <mul>
                        <pi />
                        <pi />
                      </mul>
                    </add>
                  </sin>
                </sin>
                <add>
                  <sub>
                    <const value="0.5453645188223102" />
                    <const value="0.9531809416528079" />
                  </sub>
                  <sub>
                    <time />
                    <segment_id />
                  </sub>
                </add>
              </sub>
            </add>
          </add>
        </sin>
      </sin>
    </horizontal>
    <vertical>
      <add>
        <div>
          <pi />
          <adf />
        </div>
        <mul>
          <sub>
            <cos>
              <time />
            </cos>
            <pi />
          </sub>
          <adf />
        </mul>
      </add>
    </vertical>
  </genome>
  <genome version="2" fitness="111.52647738240921" recorded_fitness="137.59515691823742" label="stage 1 generation 21; fitness: mean of 1 trials on the plain, trial seeds 16953895394703581780">
    <lrf orientation="173" range="205" threshold="177" />
    <horizontal>
      <sin>
        <sin>
          <add>
            <sin>
              <cos>
                <const value="1.4969459546248012" />
              </cos>
            </sin>
            <add>
              <sub>
                <pi />
                <pi />
              </sub>
              <sub>
                <sin>
                  <sin>
                    <add>
                      <sin>
                        <const value="1.2275271904420995" />
                      </sin>
                      <mul>
                        <pi />
                        <pi />
                      </mul>
                    </add>
                  </sin>
                </sin>
                <add>
                  <sub>
                    <const value="0.5453645188223102" />
                    <const value="0.9531809416528079" />
                  </sub>
                  <sub>
                    <time />
                    <segment_id />
                  </sub>
                </add>
              </sub>
            </add>
          </add>
        </sin>
      </sin>
    </horizontal>
    <vertical>
      <add>
        <div>
          <pi />
          <adf />
        </div>
        <add>
          <cos>
            <pi />
          </cos>
          <sin>
            <cos>
              <add>
                <cos>
                  <pi />
                </cos>
                <sin>
                  <sin>
                    <sin>
                      <mul>
                        <cos>
                          <time />
                        </cos>
                        <add>
                          <time />
                          <segment_id />
                        </add>
                      </mul>
                    </sin>
                  </sin>
                </sin>
              </add>
            </cos>
          </sin>
        </add>
      </add>
    </vertical>
  </genome>
  <genome version="2" fitness="69.80546586217777" recorded_fitness="147.17315463466778" label="stage 1 generation 25; fitness: mean of 1 trials on the plain, trial seeds 16953895394703581780">
    <lrf orientation="173" range="205" threshold="177" />
    <horizontal>
      <sin>
        <sin>
          <add>
            <sin>
              <pi />
            </sin>
            <add>
              <sub>
                <pi />
                <pi />
              </sub>
              <sub>
                <sin>
                  <sub>
                    <div>
                      <time />
                      <const value="1.192484262998166" />
                    </div>
                    <time />
                  </sub>
                </sin>
                <add>
                  <sub>
                    <const value="0.5453645188223102" />
                    <const value="0.9531809416528079" />
                  </sub>
                  <sub>
                    <time />
                    <segment_id />
                  </sub>
                </add>
              </sub>
            </add>
          </add>
        </sin>
      </sin>
    </horizontal>
    <vertical>
      <add>
        <div>
          <pi />
          <adf />
        </div>
        <mul>
          <sub>
            <cos>
              <time />
            </cos>
            <pi />
          </sub>
          <adf />
        </mul>
      </add>
    </vertical>
  </genome>
  <genome version="2" fitness="21.836358289738097" recorded_fitness="155.11613794890442" label="stage 1 generation 15; fitness: mean of 1 trials on the plain, trial seeds 16953895394703581780">
    <lrf orientation="173" range="205" threshold="177" />
    <horizontal>
      <sin>
        <sin>
          <add>
            <sin>
              <sub>
                <sub>
                  <add>
                    <add>
                      <pi />
                      <pi />
                    </add>
                    <div>
                      <const value="0.9726902405091462" />
                      <time />
                    </div>
                  </add>
                  <sub>
                    <cos>
                      <const value="1.458013153017467" />
                    </cos>
                    <sub>
                      <time />
                      <time />
                    </sub>
                  </sub>
                </sub>
                <sub>
                  <time />
                  <time />
                </sub>
              </sub>
            </sin>
            <add>
              <cos>
                <const value="1.4969459546248012" />
              </cos>
              <sub>
                <sin>
                  <sin>
                    <add>
                      <sin>
                        <cos>
                          <const value="1.2275271904420995" />
                        </cos>
                      </sin>
                      <mul>
                        <pi />
                        <pi />
                      </mul>
                    </add>
                  </sin>
                </sin>
                <add>
                  <sub>
                    <const value="0.5453645188223102" />
                    <const value="0.9531809416528079" />
                  </sub>
                  <sub>
                    <time />
                    <segment_id />
                  </sub>
                </add>
              </sub>
            </add>
          </add>
        </sin>
      </sin>
    </horizontal>
    <vertical>
      <add>
        <div>
          <pi />
          <adf />
        </div>
        <cos>
          <time />
        </cos>
      </add>
    </vertical>
  </genome>
</genomes>
