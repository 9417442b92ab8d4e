<?xml version="1.0" encoding="UTF-8"?>
<genomes version="2">
  <genome version="2">
    <lrf orientation="89" range="10" threshold="56" />
    <horizontal>
      <div>
        <sin>
          <time />
        </sin>
        <sub>
          <sin>
            <div>
              <sin>
                <const value="0.6571425456583861" />
              </sin>
              <cos>
                <const value="1.598750241797609" />
              </cos>
            </div>
          </sin>
          <div>
            <sin>
              <segment_id />
            </sin>
            <cos>
              <const value="1.598750241797609" />
            </cos>
          </div>
        </sub>
      </div>
    </horizontal>
    <vertical>
      <cos>
        <sub>
          <add>
            <add>
              <time />
              <segment_id />
            </add>
            <cos>
              <const value="0.9026762387436846" />
            </cos>
          </add>
          <cos>
            <cos>
              <sub>
                <add>
                  <add>
                    <time />
                    <segment_id />
                  </add>
                  <cos>
                    <const value="0.9026762387436846" />
                  </cos>
                </add>
                <cos>
                  <cos>
                    <sub>
                      <add>
                        <add>
                          <time />
                          <time />
                        </add>
                        <cos>
                          <const value="0.9026762387436846" />
                        </cos>
                      </add>
                      <cos>
                        <sin>
                          <pi />
                        </sin>
                      </cos>
                    </sub>
                  </cos>
                </cos>
              </sub>
            </cos>
          </cos>
        </sub>
      </cos>
    </vertical>
  </genome>
  <genome version="2">
    <lrf orientation="89" range="10" threshold="56" />
    <horizontal>
      <div>
        <sin>
          <time />
        </sin>
        <sub>
          <sin>
            <sin>
              <segment_id />
            </sin>
          </sin>
          <div>
            <sin>
              <segment_id />
            </sin>
            <cos>
              <const value="1.598750241797609" />
            </cos>
          </div>
        </sub>
      </div>
    </horizontal>
    <vertical>
      <cos>
        <sub>
          <add>
            <add>
              <time />
              <segment_id />
            </add>
            <cos>
              <const value="0.9026762387436846" />
            </cos>
          </add>
          <cos>
            <sin>
              <sub>
                <mul>
                  <mul>
                    <sin>
                      <segment_id />
                    </sin>
                    <mul>
                      <sin>
                        <pi />
                      </sin>
                      <const value="1.7431371285049166" />
                    </mul>
                  </mul>
                  <mul>
                    <segment_id />
                    <const value="1.7431371285049166" />
                  </mul>
                </mul>
                <sub>
                  <mul>
                    <time />
                    <sin>
                      <sin>
                        <segment_id />
                      </sin>
                    </sin>
                  </mul>
                  <div>
                    <adf />
                    <const value="0.5318463826503388" />
                  </div>
                </sub>
              </sub>
            </sin>
          </cos>
        </sub>
      </cos>
    </vertical>
  </genome>
  <genome version="2">
    <lrf orientation="89" range="10" threshold="56" />
    <horizontal>
      <div>
        <sin>
          <time />
        </sin>
        <sub>
          <sin>
            <sin>
              <segment_id />
            </sin>
          </sin>
          <div>
            <sin>
              <segment_id />
            </sin>
            <cos>
              <const value="1.598750241797609" />
            </cos>
          </div>
        </sub>
      </div>
    </horizontal>
    <vertical>
      <cos>
        <sub>
          <add>
            <add>
              <time />
              <segment_id />
            </add>
            <cos>
              <const value="0.9026762387436846" />
            </cos>
          </add>
          <cos>
            <cos>
              <sub>
                <add>
                  <add>
                    <time />
                    <segment_id />
                  </add>
                  <cos>
                    <const value="0.9026762387436846" />
                  </cos>
                </add>
                <cos>
                  <cos>
                    <sub>
                      <add>
                        <add>
                          <time />
                          <time />
                        </add>
                        <cos>
                          <const value="0.9026762387436846" />
                        </cos>
                      </add>
                      <cos>
                        <sin>
                          <add>
                            <time />
                            <segment_id />
                          </add>
                        </sin>
                      </cos>
                    </sub>
                  </cos>
                </cos>
              </sub>
            </cos>
          </cos>
        </sub>
      </cos>
    </vertical>
  </genome>
  <genome version="2">
    <lrf orientation="89" range="10" threshold="56" />
    <horizontal>
      <div>
        <sin>
          <time />
        </sin>
        <sub>
          <sin>
            <sin>
              <segment_id />
            </sin>
          </sin>
          <div>
            <sin>
              <segment_id />
            </sin>
            <cos>
              <const value="1.598750241797609" />
            </cos>
          </div>
        </sub>
      </div>
    </horizontal>
    <vertical>
      <cos>
        <sub>
          <add>
            <add>
              <time />
              <segment_id />
            </add>
            <cos>
              <const value="0.9026762387436846" />
            </cos>
          </add>
          <cos>
            <cos>
              <sub>
                <add>
                  <add>
                    <time />
                    <segment_id />
                  </add>
                  <cos>
                    <const value="0.9026762387436846" />
                  </cos>
                </add>
                <cos>
                  <cos>
                    <sub>
                      <add>
                        <add>
                          <time />
                          <time />
                        </add>
                        <cos>
                          <const value="0.9026762387436846" />
                        </cos>
                      </add>
                      <cos>
                        <sin>
                          <pi />
                        </sin>
                      </cos>
                    </sub>
                  </cos>
                </cos>
              </sub>
            </cos>
          </cos>
        </sub>
      </cos>
    </vertical>
  </genome>
  <genome version="2">
    <lrf orientation="89" range="10" threshold="56" />
    <horizontal>
      <div>
        <sin>
          <time />
        </sin>
        <sub>
          <sin>
            <sin>
              <segment_id />
            </sin>
          </sin>
          <div>
            <sin>
              <segment_id />
            </sin>
            <cos>
              <const value="1.598750241797609" />
            </cos>
          </div>
        </sub>
      </div>
    </horizontal>
    <vertical>
      <cos>
        <sub>
          <add>
            <add>
              <time />
              <segment_id />
            </add>
            <cos>
              <const value="0.9026762387436846" />
            </cos>
          </add>
          <cos>
            <cos>
              <sub>
                <add>
                  <add>
                    <time />
                    <segment_id />
                  </add>
                  <cos>
                    <const value="0.9026762387436846" />
                  </cos>
                </add>
                <cos>
                  <cos>
                    <sub>
                      <add>
                        <add>
                          <time />
                          <time />
                        </add>
                        <cos>
                          <const value="0.9026762387436846" />
                        </cos>
                      </add>
                      <cos>
                        <sub>
                          <segment_id />
                          <time />
                        </sub>
                      </cos>
                    </sub>
                  </cos>
                </cos>
              </sub>
            </cos>
          </cos>
        </sub>
      </cos>
    </vertical>
  </genome>
  <genome version="2">
    <lrf orientation="89" range="10" threshold="56" />
    <horizontal>
      <div>
        <sin>
          <time />
        </sin>
        <sub>
          <sin>
            <sin>
              <segment_id />
            </sin>
          </sin>
          <div>
            <sin>
              <segment_id />
            </sin>
            <cos>
              <const value="1.598750241797609" />
            </cos>
          </div>
        </sub>
      </div>
    </horizontal>
    <vertical>
      <cos>
        <sub>
          <add>
            <add>
              <time />
              <segment_id />
            </add>
            <cos>
              <const value="0.9026762387436846" />
            </cos>
          </add>
          <cos>
            <cos>
              <sub>
                <add>
                  <add>
                    <time />
                    <segment_id />
                  </add>
                  <cos>
                    <const value="0.9026762387436846" />
                  </cos>
                </add>
                <sin>
                  <add>
                    <segment_id />
                    <adf />
                  </add>
                </sin>
              </sub>
            </cos>
          </cos>
        </sub>
      </cos>
    </vertical>
  </genome>
</genomes>
