<?xml version="1.0" encoding="UTF-8"?>
<hall_of_fame version="1" size="10" aggregate="mean">
  <entry stage="2" rank="0" fitness="120" generation="18" index="21" scene="corridor" terrain="rough" map_seed="7661484111836755978" trial_seeds="4173844104468292833">
    <genome version="2">
      <lrf orientation="44" range="107" threshold="223" />
      <horizontal>
        <sub>
          <add>
            <div>
              <div>
                <time />
                <pi />
              </div>
              <cos>
                <sub>
                  <time />
                  <segment_id />
                </sub>
              </cos>
            </div>
            <segment_id />
          </add>
          <cos>
            <pi />
          </cos>
        </sub>
      </horizontal>
      <vertical>
        <sub>
          <mul>
            <adf />
            <mul>
              <const value="0.5666762406368626" />
              <pi />
            </mul>
          </mul>
          <cos>
            <mul>
              <adf />
              <mul>
                <const value="0.5666762406368626" />
                <pi />
              </mul>
            </mul>
          </cos>
        </sub>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="1" fitness="115.05955962180201" generation="17" index="140" scene="corridor" terrain="rough" map_seed="2910327174543060871" trial_seeds="16564740452851080265">
    <genome version="2">
      <lrf orientation="41" range="82" threshold="239" />
      <horizontal>
        <sub>
          <div>
            <sub>
              <const value="0.13593812838864183" />
              <mul>
                <time />
                <time />
              </mul>
            </sub>
            <cos>
              <sub>
                <time />
                <segment_id />
              </sub>
            </cos>
          </div>
          <div>
            <mul>
              <mul>
                <segment_id />
                <lrf />
              </mul>
              <cos>
                <lrf />
              </cos>
            </mul>
            <sub>
              <time />
              <segment_id />
            </sub>
          </div>
        </sub>
      </horizontal>
      <vertical>
        <sub>
          <sub>
            <add>
              <div>
                <adf />
                <time />
              </div>
              <adf />
            </add>
            <sub>
              <sub>
                <mul>
                  <sub>
                    <lrf />
                    <lrf />
                  </sub>
                  <div>
                    <adf />
                    <pi />
                  </div>
                </mul>
                <adf />
              </sub>
              <div>
                <adf />
                <time />
              </div>
            </sub>
          </sub>
          <add>
            <pi />
            <segment_id />
          </add>
        </sub>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="2" fitness="114.03377422881098" generation="14" index="135" scene="corridor" terrain="rough" map_seed="1114959356666632819" trial_seeds="4292495257177572880">
    <genome version="2">
      <lrf orientation="41" range="82" threshold="233" />
      <horizontal>
        <sub>
          <div>
            <sub>
              <const value="0.13593812838864183" />
              <mul>
                <time />
                <time />
              </mul>
            </sub>
            <cos>
              <sub>
                <time />
                <segment_id />
              </sub>
            </cos>
          </div>
          <div>
            <mul>
              <mul>
                <segment_id />
                <lrf />
              </mul>
              <cos>
                <lrf />
              </cos>
            </mul>
            <mul>
              <sub>
                <div>
                  <sub>
                    <const value="0.13593812838864183" />
                    <mul>
                      <time />
                      <time />
                    </mul>
                  </sub>
                  <cos>
                    <sub>
                      <time />
                      <segment_id />
                    </sub>
                  </cos>
                </div>
                <div>
                  <mul>
                    <mul>
                      <segment_id />
                      <lrf />
                    </mul>
                    <cos>
                      <lrf />
                    </cos>
                  </mul>
                  <cos>
                    <div>
                      <const value="0.4565729806282144" />
                      <lrf />
                    </div>
                  </cos>
                </div>
              </sub>
              <time />
            </mul>
          </div>
        </sub>
      </horizontal>
      <vertical>
        <sub>
          <sub>
            <add>
              <div>
                <sub>
                  <mul>
                    <adf />
                    <mul>
                      <const value="0.5666762406368626" />
                      <pi />
                    </mul>
                  </mul>
                  <add>
                    <pi />
                    <segment_id />
                  </add>
                </sub>
                <div>
                  <pi />
                  <time />
                </div>
              </div>
              <adf />
            </add>
            <adf />
          </sub>
          <pi />
        </sub>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="3" fitness="110.30464670200666" generation="15" index="156" scene="corridor" terrain="rough" map_seed="9030208378229465070" trial_seeds="4456378537193436719">
    <genome version="2">
      <lrf orientation="41" range="82" threshold="200" />
      <horizontal>
        <sub>
          <div>
            <sub>
              <const value="0.13593812838864183" />
              <mul>
                <time />
                <time />
              </mul>
            </sub>
            <cos>
              <sub>
                <time />
                <segment_id />
              </sub>
            </cos>
          </div>
          <div>
            <mul>
              <mul>
                <segment_id />
                <lrf />
              </mul>
              <cos>
                <lrf />
              </cos>
            </mul>
            <cos>
              <sub>
                <time />
                <segment_id />
              </sub>
            </cos>
          </div>
        </sub>
      </horizontal>
      <vertical>
        <sub>
          <sub>
            <cos>
              <cos>
                <lrf />
              </cos>
            </cos>
            <adf />
          </sub>
          <add>
            <sub>
              <mul>
                <adf />
                <mul>
                  <const value="0.5666762406368626" />
                  <pi />
                </mul>
              </mul>
              <add>
                <pi />
                <segment_id />
              </add>
            </sub>
            <segment_id />
          </add>
        </sub>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="4" fitness="109.63522127625201" generation="15" index="119" scene="corridor" terrain="rough" map_seed="9030208378229465070" trial_seeds="4456378537193436719">
    <genome version="2">
      <lrf orientation="41" range="107" threshold="166" />
      <horizontal>
        <sub>
          <div>
            <sub>
              <const value="0.13593812838864183" />
              <mul>
                <time />
                <time />
              </mul>
            </sub>
            <cos>
              <sub>
                <time />
                <segment_id />
              </sub>
            </cos>
          </div>
          <div>
            <mul>
              <mul>
                <segment_id />
                <lrf />
              </mul>
              <cos>
                <lrf />
              </cos>
            </mul>
            <sub>
              <sub>
                <sin>
                  <time />
                </sin>
                <pi />
              </sub>
              <sin>
                <div>
                  <const value="0.7171430202726317" />
                  <time />
                </div>
              </sin>
            </sub>
          </div>
        </sub>
      </horizontal>
      <vertical>
        <sub>
          <sub>
            <sub>
              <add>
                <pi />
                <segment_id />
              </add>
              <adf />
            </sub>
            <add>
              <pi />
              <segment_id />
            </add>
          </sub>
          <div>
            <adf />
            <time />
          </div>
        </sub>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="5" fitness="107.48141650447754" generation="15" index="70" scene="corridor" terrain="rough" map_seed="9030208378229465070" trial_seeds="4456378537193436719">
    <genome version="2">
      <lrf orientation="41" range="148" threshold="46" />
      <horizontal>
        <sub>
          <div>
            <sub>
              <const value="0.13593812838864183" />
              <mul>
                <time />
                <time />
              </mul>
            </sub>
            <cos>
              <sub>
                <time />
                <segment_id />
              </sub>
            </cos>
          </div>
          <div>
            <mul>
              <mul>
                <segment_id />
                <lrf />
              </mul>
              <cos>
                <lrf />
              </cos>
            </mul>
            <cos>
              <mul>
                <time />
                <time />
              </mul>
            </cos>
          </div>
        </sub>
      </horizontal>
      <vertical>
        <sub>
          <sub>
            <add>
              <div>
                <sub>
                  <mul>
                    <adf />
                    <mul>
                      <const value="0.5666762406368626" />
                      <pi />
                    </mul>
                  </mul>
                  <add>
                    <add>
                      <pi />
                      <segment_id />
                    </add>
                    <const value="0.512244938407376" />
                  </add>
                </sub>
                <div>
                  <sub>
                    <sub>
                      <cos>
                        <adf />
                      </cos>
                      <adf />
                    </sub>
                    <div>
                      <segment_id />
                      <time />
                    </div>
                  </sub>
                  <time />
                </div>
              </div>
              <adf />
            </add>
            <adf />
          </sub>
          <div>
            <sub>
              <mul>
                <adf />
                <mul>
                  <const value="0.5666762406368626" />
                  <pi />
                </mul>
              </mul>
              <add>
                <pi />
                <segment_id />
              </add>
            </sub>
            <div>
              <pi />
              <time />
            </div>
          </div>
        </sub>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="6" fitness="105.96197120855555" generation="16" index="41" scene="corridor" terrain="rough" map_seed="2250920005694831367" trial_seeds="11523070532421024109">
    <genome version="2">
      <lrf orientation="41" range="82" threshold="233" />
      <horizontal>
        <sub>
          <div>
            <sub>
              <const value="0.13593812838864183" />
              <mul>
                <time />
                <time />
              </mul>
            </sub>
            <cos>
              <sub>
                <time />
                <segment_id />
              </sub>
            </cos>
          </div>
          <div>
            <mul>
              <mul>
                <segment_id />
                <lrf />
              </mul>
              <cos>
                <lrf />
              </cos>
            </mul>
            <mul>
              <sub>
                <div>
                  <mul>
                    <time />
                    <time />
                  </mul>
                  <cos>
                    <sub>
                      <time />
                      <segment_id />
                    </sub>
                  </cos>
                </div>
                <div>
                  <mul>
                    <mul>
                      <segment_id />
                      <lrf />
                    </mul>
                    <cos>
                      <lrf />
                    </cos>
                  </mul>
                  <cos>
                    <sub>
                      <time />
                      <segment_id />
                    </sub>
                  </cos>
                </div>
              </sub>
              <time />
            </mul>
          </div>
        </sub>
      </horizontal>
      <vertical>
        <sub>
          <sub>
            <add>
              <div>
                <sub>
                  <mul>
                    <adf />
                    <mul>
                      <const value="0.5666762406368626" />
                      <pi />
                    </mul>
                  </mul>
                  <add>
                    <pi />
                    <segment_id />
                  </add>
                </sub>
                <div>
                  <pi />
                  <time />
                </div>
              </div>
              <adf />
            </add>
            <adf />
          </sub>
          <pi />
        </sub>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="7" fitness="105.40432190576496" generation="11" index="115" scene="corridor" terrain="rough" map_seed="5763670783217409614" trial_seeds="16850003691783314234">
    <genome version="2">
      <lrf orientation="44" range="107" threshold="166" />
      <horizontal>
        <sub>
          <mul>
            <add>
              <div>
                <div>
                  <time />
                  <pi />
                </div>
                <cos>
                  <sub>
                    <time />
                    <segment_id />
                  </sub>
                </cos>
              </div>
              <segment_id />
            </add>
            <div>
              <time />
              <pi />
            </div>
          </mul>
          <cos>
            <pi />
          </cos>
        </sub>
      </horizontal>
      <vertical>
        <sub>
          <mul>
            <adf />
            <mul>
              <const value="0.5666762406368626" />
              <pi />
            </mul>
          </mul>
          <cos>
            <mul>
              <adf />
              <mul>
                <const value="0.5666762406368626" />
                <pi />
              </mul>
            </mul>
          </cos>
        </sub>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="8" fitness="104.55280295358321" generation="7" index="0" scene="corridor" terrain="rough" map_seed="9185531242662502530" trial_seeds="8902648245783803506">
    <genome version="2">
      <lrf orientation="13" range="111" threshold="200" />
      <horizontal>
        <div>
          <sub>
            <const value="0.13593812838864183" />
            <mul>
              <time />
              <time />
            </mul>
          </sub>
          <cos>
            <sub>
              <time />
              <segment_id />
            </sub>
          </cos>
        </div>
      </horizontal>
      <vertical>
        <sub>
          <div>
            <add>
              <cos>
                <cos>
                  <lrf />
                </cos>
              </cos>
              <sub>
                <div>
                  <adf />
                  <pi />
                </div>
                <adf />
              </sub>
            </add>
            <time />
          </div>
          <lrf />
        </sub>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="9" fitness="104.55280295358321" generation="7" index="67" scene="corridor" terrain="rough" map_seed="9185531242662502530" trial_seeds="8902648245783803506">
    <genome version="2">
      <lrf orientation="13" range="111" threshold="193" />
      <horizontal>
        <div>
          <sub>
            <const value="0.13593812838864183" />
            <mul>
              <time />
              <time />
            </mul>
          </sub>
          <cos>
            <sub>
              <time />
              <segment_id />
            </sub>
          </cos>
        </div>
      </horizontal>
      <vertical>
        <sub>
          <div>
            <add>
              <cos>
                <cos>
                  <lrf />
                </cos>
              </cos>
              <sub>
                <div>
                  <adf />
                  <pi />
                </div>
                <adf />
              </sub>
            </add>
            <time />
          </div>
          <lrf />
        </sub>
      </vertical>
    </genome>
  </entry>
</hall_of_fame>
