<?xml version="1.0" encoding="UTF-8"?>
<genomes version="1">
  <genome version="1" fitness="30.810217417071392">
    <lrf orientation="45" range="176" threshold="208" />
    <horizontal>
      <div>
        <div>
          <mul>
            <mul>
              <div>
                <const value="1.6438433521835996" />
                <const value="1.5381641930437975" />
              </div>
              <mul>
                <time />
                <const value="1.7421716458639172" />
              </mul>
            </mul>
            <sub>
              <mul>
                <const value="1.0235201671653242" />
                <segment_id />
              </mul>
              <div>
                <div>
                  <cos>
                    <add>
                      <pi />
                      <time />
                    </add>
                  </cos>
                  <mul>
                    <sub>
                      <time />
                      <segment_id />
                    </sub>
                    <cos>
                      <segment_id />
                    </cos>
                  </mul>
                </div>
                <sub>
                  <add>
                    <cos>
                      <segment_id />
                    </cos>
                    <mul>
                      <pi />
                      <pi />
                    </mul>
                  </add>
                  <cos>
                    <time />
                  </cos>
                </sub>
              </div>
            </sub>
          </mul>
          <div>
            <add>
              <sub>
                <pi />
                <pi />
              </sub>
              <cos>
                <time />
              </cos>
            </add>
            <add>
              <div>
                <const value="1.004602132233101" />
                <const value="0.3846603529647703" />
              </div>
              <add>
                <time />
                <pi />
              </add>
            </add>
          </div>
        </div>
        <div>
          <div>
            <div>
              <sin>
                <const value="0.611764592281647" />
              </sin>
              <mul>
                <const value="1.6153006449490683" />
                <pi />
              </mul>
            </div>
            <mul>
              <sin>
                <const value="0.2849989127472956" />
              </sin>
              <sub>
                <pi />
                <const value="0.7643985286681381" />
              </sub>
            </mul>
          </div>
          <div>
            <const value="1.6438433521835996" />
            <const value="1.5381641930437975" />
          </div>
        </div>
      </div>
    </horizontal>
    <vertical>
      <sub>
        <sub>
          <mul>
            <sub>
              <pi />
              <const value="1.5420665824269102" />
            </sub>
            <sin>
              <sub>
                <time />
                <pi />
              </sub>
            </sin>
          </mul>
          <cos>
            <cos>
              <sub>
                <segment_id />
                <segment_id />
              </sub>
            </cos>
          </cos>
        </sub>
        <add>
          <sub>
            <cos>
              <add>
                <pi />
                <time />
              </add>
            </cos>
            <mul>
              <cos>
                <time />
              </cos>
              <sin>
                <time />
              </sin>
            </mul>
          </sub>
          <sin>
            <sub>
              <sub>
                <pi />
                <const value="1.5420665824269102" />
              </sub>
              <add>
                <const value="1.4691452214337513" />
                <segment_id />
              </add>
            </sub>
          </sin>
        </add>
      </sub>
    </vertical>
  </genome>
  <genome version="1" fitness="30.810217417071392">
    <lrf orientation="45" range="176" threshold="208" />
    <horizontal>
      <div>
        <div>
          <mul>
            <mul>
              <div>
                <const value="1.6438433521835996" />
                <const value="1.5381641930437975" />
              </div>
              <mul>
                <time />
                <const value="1.7421716458639172" />
              </mul>
            </mul>
            <sub>
              <mul>
                <const value="1.0235201671653242" />
                <segment_id />
              </mul>
              <div>
                <div>
                  <cos>
                    <add>
                      <pi />
                      <time />
                    </add>
                  </cos>
                  <mul>
                    <sub>
                      <time />
                      <segment_id />
                    </sub>
                    <cos>
                      <segment_id />
                    </cos>
                  </mul>
                </div>
                <add>
                  <cos>
                    <segment_id />
                  </cos>
                  <mul>
                    <pi />
                    <pi />
                  </mul>
                </add>
              </div>
            </sub>
          </mul>
          <div>
            <add>
              <sub>
                <pi />
                <pi />
              </sub>
              <cos>
                <time />
              </cos>
            </add>
            <add>
              <div>
                <const value="1.004602132233101" />
                <const value="0.3846603529647703" />
              </div>
              <add>
                <time />
                <pi />
              </add>
            </add>
          </div>
        </div>
        <div>
          <div>
            <div>
              <sin>
                <const value="0.611764592281647" />
              </sin>
              <mul>
                <const value="1.6153006449490683" />
                <pi />
              </mul>
            </div>
            <mul>
              <sin>
                <const value="0.2849989127472956" />
              </sin>
              <sub>
                <pi />
                <const value="0.7643985286681381" />
              </sub>
            </mul>
          </div>
          <div>
            <const value="1.6438433521835996" />
            <const value="1.5381641930437975" />
          </div>
        </div>
      </div>
    </horizontal>
    <vertical>
      <sub>
        <sub>
          <mul>
            <sub>
              <pi />
              <const value="1.5420665824269102" />
            </sub>
            <sin>
              <sub>
                <time />
                <pi />
              </sub>
            </sin>
          </mul>
          <cos>
            <cos>
              <sub>
                <segment_id />
                <segment_id />
              </sub>
            </cos>
          </cos>
        </sub>
        <add>
          <sub>
            <cos>
              <add>
                <pi />
                <time />
              </add>
            </cos>
            <mul>
              <cos>
                <time />
              </cos>
              <sin>
                <time />
              </sin>
            </mul>
          </sub>
          <sin>
            <sub>
              <sub>
                <pi />
                <const value="1.5420665824269102" />
              </sub>
              <add>
                <const value="1.4691452214337513" />
                <segment_id />
              </add>
            </sub>
          </sin>
        </add>
      </sub>
    </vertical>
  </genome>
  <genome version="1" fitness="30.810217417071392">
    <lrf orientation="45" range="176" threshold="208" />
    <horizontal>
      <div>
        <div>
          <mul>
            <mul>
              <div>
                <const value="1.6438433521835996" />
                <const value="1.5381641930437975" />
              </div>
              <mul>
                <time />
                <const value="1.7421716458639172" />
              </mul>
            </mul>
            <sub>
              <mul>
                <const value="1.0235201671653242" />
                <segment_id />
              </mul>
              <div>
                <div>
                  <cos>
                    <add>
                      <pi />
                      <time />
                    </add>
                  </cos>
                  <mul>
                    <sub>
                      <time />
                      <segment_id />
                    </sub>
                    <cos>
                      <segment_id />
                    </cos>
                  </mul>
                </div>
                <sub>
                  <add>
                    <cos>
                      <segment_id />
                    </cos>
                    <mul>
                      <pi />
                      <pi />
                    </mul>
                  </add>
                  <cos>
                    <time />
                  </cos>
                </sub>
              </div>
            </sub>
          </mul>
          <div>
            <add>
              <sub>
                <pi />
                <pi />
              </sub>
              <cos>
                <time />
              </cos>
            </add>
            <add>
              <div>
                <const value="1.004602132233101" />
                <const value="0.3846603529647703" />
              </div>
              <add>
                <time />
                <pi />
              </add>
            </add>
          </div>
        </div>
        <div>
          <div>
            <div>
              <sin>
                <const value="0.611764592281647" />
              </sin>
              <mul>
                <const value="1.6153006449490683" />
                <pi />
              </mul>
            </div>
            <mul>
              <sin>
                <const value="0.2849989127472956" />
              </sin>
              <sub>
                <pi />
                <const value="0.7643985286681381" />
              </sub>
            </mul>
          </div>
          <div>
            <const value="1.6438433521835996" />
            <const value="1.5381641930437975" />
          </div>
        </div>
      </div>
    </horizontal>
    <vertical>
      <sub>
        <sub>
          <mul>
            <sub>
              <pi />
              <const value="1.5420665824269102" />
            </sub>
            <sin>
              <sub>
                <time />
                <pi />
              </sub>
            </sin>
          </mul>
          <cos>
            <cos>
              <sub>
                <segment_id />
                <segment_id />
              </sub>
            </cos>
          </cos>
        </sub>
        <add>
          <sub>
            <cos>
              <add>
                <pi />
                <time />
              </add>
            </cos>
            <mul>
              <cos>
                <time />
              </cos>
              <sin>
                <time />
              </sin>
            </mul>
          </sub>
          <sin>
            <sub>
              <sub>
                <pi />
                <const value="1.5420665824269102" />
              </sub>
              <add>
                <const value="1.4691452214337513" />
                <segment_id />
              </add>
            </sub>
          </sin>
        </add>
      </sub>
    </vertical>
  </genome>
  <genome version="1" fitness="25.482959688113493">
    <lrf orientation="45" range="176" threshold="208" />
    <horizontal>
      <div>
        <div>
          <mul>
            <mul>
              <div>
                <const value="1.6438433521835996" />
                <const value="1.5381641930437975" />
              </div>
              <mul>
                <time />
                <const value="1.7421716458639172" />
              </mul>
            </mul>
            <sub>
              <mul>
                <const value="1.0235201671653242" />
                <segment_id />
              </mul>
              <div>
                <div>
                  <cos>
                    <add>
                      <pi />
                      <time />
                    </add>
                  </cos>
                  <mul>
                    <sub>
                      <time />
                      <segment_id />
                    </sub>
                    <cos>
                      <segment_id />
                    </cos>
                  </mul>
                </div>
                <sub>
                  <add>
                    <cos>
                      <segment_id />
                    </cos>
                    <mul>
                      <pi />
                      <pi />
                    </mul>
                  </add>
                  <cos>
                    <time />
                  </cos>
                </sub>
              </div>
            </sub>
          </mul>
          <div>
            <add>
              <sub>
                <add>
                  <time />
                  <add>
                    <time />
                    <pi />
                  </add>
                </add>
                <pi />
              </sub>
              <cos>
                <time />
              </cos>
            </add>
            <add>
              <div>
                <const value="1.004602132233101" />
                <const value="0.3846603529647703" />
              </div>
              <add>
                <time />
                <pi />
              </add>
            </add>
          </div>
        </div>
        <div>
          <div>
            <div>
              <sin>
                <const value="0.611764592281647" />
              </sin>
              <mul>
                <const value="1.6153006449490683" />
                <pi />
              </mul>
            </div>
            <mul>
              <sin>
                <const value="0.2849989127472956" />
              </sin>
              <sub>
                <pi />
                <const value="0.7643985286681381" />
              </sub>
            </mul>
          </div>
          <cos>
            <mul>
              <mul>
                <time />
                <segment_id />
              </mul>
              <div>
                <time />
                <pi />
              </div>
            </mul>
          </cos>
        </div>
      </div>
    </horizontal>
    <vertical>
      <sub>
        <sub>
          <mul>
            <sub>
              <pi />
              <const value="1.5420665824269102" />
            </sub>
            <sin>
              <sub>
                <time />
                <pi />
              </sub>
            </sin>
          </mul>
          <cos>
            <cos>
              <sub>
                <segment_id />
                <segment_id />
              </sub>
            </cos>
          </cos>
        </sub>
        <add>
          <sub>
            <cos>
              <add>
                <pi />
                <time />
              </add>
            </cos>
            <mul>
              <cos>
                <time />
              </cos>
              <sin>
                <time />
              </sin>
            </mul>
          </sub>
          <sin>
            <sub>
              <sub>
                <pi />
                <const value="1.5420665824269102" />
              </sub>
              <add>
                <const value="1.4691452214337513" />
                <segment_id />
              </add>
            </sub>
          </sin>
        </add>
      </sub>
    </vertical>
  </genome>
  <genome version="1" fitness="23.404556593879093">
    <lrf orientation="45" range="176" threshold="208" />
    <horizontal>
      <div>
        <div>
          <mul>
            <mul>
              <div>
                <const value="1.6438433521835996" />
                <cos>
                  <mul>
                    <mul>
                      <time />
                      <segment_id />
                    </mul>
                    <div>
                      <time />
                      <pi />
                    </div>
                  </mul>
                </cos>
              </div>
              <mul>
                <time />
                <const value="1.7421716458639172" />
              </mul>
            </mul>
            <sub>
              <mul>
                <const value="1.0235201671653242" />
                <segment_id />
              </mul>
              <div>
                <div>
                  <cos>
                    <add>
                      <pi />
                      <time />
                    </add>
                  </cos>
                  <mul>
                    <sub>
                      <time />
                      <segment_id />
                    </sub>
                    <cos>
                      <segment_id />
                    </cos>
                  </mul>
                </div>
                <sub>
                  <add>
                    <sin>
                      <div>
                        <const value="1.004602132233101" />
                        <const value="0.3846603529647703" />
                      </div>
                    </sin>
                    <mul>
                      <pi />
                      <pi />
                    </mul>
                  </add>
                  <cos>
                    <time />
                  </cos>
                </sub>
              </div>
            </sub>
          </mul>
          <div>
            <add>
              <sub>
                <pi />
                <pi />
              </sub>
              <cos>
                <time />
              </cos>
            </add>
            <add>
              <div>
                <const value="1.004602132233101" />
                <const value="0.3846603529647703" />
              </div>
              <add>
                <time />
                <pi />
              </add>
            </add>
          </div>
        </div>
        <div>
          <div>
            <div>
              <sin>
                <const value="0.611764592281647" />
              </sin>
              <mul>
                <const value="1.6153006449490683" />
                <pi />
              </mul>
            </div>
            <mul>
              <sin>
                <const value="0.2849989127472956" />
              </sin>
              <sub>
                <pi />
                <const value="0.7643985286681381" />
              </sub>
            </mul>
          </div>
          <cos>
            <mul>
              <mul>
                <time />
                <segment_id />
              </mul>
              <div>
                <time />
                <pi />
              </div>
            </mul>
          </cos>
        </div>
      </div>
    </horizontal>
    <vertical>
      <sub>
        <sub>
          <mul>
            <sub>
              <pi />
              <const value="1.5420665824269102" />
            </sub>
            <sin>
              <sub>
                <time />
                <pi />
              </sub>
            </sin>
          </mul>
          <cos>
            <cos>
              <sub>
                <segment_id />
                <segment_id />
              </sub>
            </cos>
          </cos>
        </sub>
        <add>
          <sub>
            <cos>
              <add>
                <pi />
                <time />
              </add>
            </cos>
            <mul>
              <cos>
                <time />
              </cos>
              <sin>
                <time />
              </sin>
            </mul>
          </sub>
          <sin>
            <sub>
              <sub>
                <pi />
                <const value="1.5420665824269102" />
              </sub>
              <add>
                <const value="1.4691452214337513" />
                <segment_id />
              </add>
            </sub>
          </sin>
        </add>
      </sub>
    </vertical>
  </genome>
  <genome version="1" fitness="23.37561914070813">
    <lrf orientation="45" range="176" threshold="208" />
    <horizontal>
      <div>
        <div>
          <mul>
            <mul>
              <div>
                <const value="1.6438433521835996" />
                <const value="1.5381641930437975" />
              </div>
              <mul>
                <time />
                <const value="1.7421716458639172" />
              </mul>
            </mul>
            <sub>
              <mul>
                <const value="1.0235201671653242" />
                <segment_id />
              </mul>
              <div>
                <div>
                  <cos>
                    <add>
                      <pi />
                      <time />
                    </add>
                  </cos>
                  <mul>
                    <sub>
                      <time />
                      <segment_id />
                    </sub>
                    <cos>
                      <segment_id />
                    </cos>
                  </mul>
                </div>
                <sub>
                  <add>
                    <cos>
                      <segment_id />
                    </cos>
                    <mul>
                      <pi />
                      <pi />
                    </mul>
                  </add>
                  <pi />
                </sub>
              </div>
            </sub>
          </mul>
          <div>
            <add>
              <sub>
                <pi />
                <pi />
              </sub>
              <cos>
                <time />
              </cos>
            </add>
            <add>
              <div>
                <const value="1.004602132233101" />
                <const value="0.3846603529647703" />
              </div>
              <add>
                <time />
                <pi />
              </add>
            </add>
          </div>
        </div>
        <div>
          <div>
            <div>
              <sin>
                <const value="0.611764592281647" />
              </sin>
              <mul>
                <const value="1.6153006449490683" />
                <pi />
              </mul>
            </div>
            <mul>
              <sin>
                <const value="0.2849989127472956" />
              </sin>
              <sub>
                <pi />
                <const value="0.7643985286681381" />
              </sub>
            </mul>
          </div>
          <cos>
            <mul>
              <mul>
                <time />
                <segment_id />
              </mul>
              <div>
                <time />
                <pi />
              </div>
            </mul>
          </cos>
        </div>
      </div>
    </horizontal>
    <vertical>
      <sub>
        <sub>
          <mul>
            <sub>
              <pi />
              <const value="1.5420665824269102" />
            </sub>
            <sin>
              <sub>
                <time />
                <pi />
              </sub>
            </sin>
          </mul>
          <cos>
            <cos>
              <sub>
                <segment_id />
                <segment_id />
              </sub>
            </cos>
          </cos>
        </sub>
        <add>
          <sub>
            <cos>
              <add>
                <pi />
                <time />
              </add>
            </cos>
            <mul>
              <cos>
                <time />
              </cos>
              <sin>
                <time />
              </sin>
            </mul>
          </sub>
          <sin>
            <sub>
              <sub>
                <pi />
                <const value="1.5420665824269102" />
              </sub>
              <add>
                <const value="1.4691452214337513" />
                <segment_id />
              </add>
            </sub>
          </sin>
        </add>
      </sub>
    </vertical>
  </genome>
</genomes>
