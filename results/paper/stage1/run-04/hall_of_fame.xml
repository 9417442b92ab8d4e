<?xml version="1.0" encoding="UTF-8"?>
<hall_of_fame version="1" size="10" aggregate="mean">
  <entry stage="1" rank="0" fitness="287.34749283139394" generation="31" index="88" scene="plain" terrain="smooth" map_seed="1" trial_seeds="15787622731700703427">
    <genome version="2">
      <lrf orientation="41" range="103" threshold="70" />
      <horizontal>
        <sub>
          <add>
            <add>
              <cos>
                <pi />
              </cos>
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
                <pi />
              </sub>
            </add>
            <sin>
              <sub>
                <pi />
                <const value="1.0542238578567984" />
              </sub>
            </sin>
          </add>
          <cos>
            <time />
          </cos>
        </sub>
      </horizontal>
      <vertical>
        <sub>
          <mul>
            <pi />
            <cos>
              <mul>
                <segment_id />
                <mul>
                  <const value="0.5666762406368626" />
                  <add>
                    <cos>
                      <sin>
                        <add>
                          <const value="1.789441351765005" />
                          <cos>
                            <cos>
                              <adf />
                            </cos>
                          </cos>
                        </add>
                      </sin>
                    </cos>
                    <sub>
                      <time />
                      <segment_id />
                    </sub>
                  </add>
                </mul>
              </mul>
            </cos>
          </mul>
          <adf />
        </sub>
      </vertical>
    </genome>
  </entry>
  <entry stage="1" rank="1" fitness="268.27013828893314" generation="31" index="89" scene="plain" terrain="smooth" map_seed="1" trial_seeds="15787622731700703427">
    <genome version="2">
      <lrf orientation="44" range="10" threshold="169" />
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
        <mul>
          <pi />
          <mul>
            <adf />
            <mul>
              <const value="0.5666762406368626" />
              <add>
                <cos>
                  <sin>
                    <add>
                      <const value="1.789441351765005" />
                      <cos>
                        <cos>
                          <adf />
                        </cos>
                      </cos>
                    </add>
                  </sin>
                </cos>
                <sub>
                  <time />
                  <const value="0.6460236420545871" />
                </sub>
              </add>
            </mul>
          </mul>
        </mul>
      </vertical>
    </genome>
  </entry>
  <entry stage="1" rank="2" fitness="252.02311972308027" generation="31" index="2" scene="plain" terrain="smooth" map_seed="1" trial_seeds="15787622731700703427">
    <genome version="2">
      <lrf orientation="238" range="190" threshold="59" />
      <horizontal>
        <sub>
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
            <const value="0.13593812838864183" />
          </sub>
          <segment_id />
        </sub>
      </horizontal>
      <vertical>
        <sub>
          <const value="1.558948664689171" />
          <adf />
        </sub>
      </vertical>
    </genome>
  </entry>
  <entry stage="1" rank="3" fitness="242.7298723803375" generation="21" index="41" scene="plain" terrain="smooth" map_seed="1" trial_seeds="12328557330560734589">
    <genome version="2">
      <lrf orientation="41" range="107" threshold="193" />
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
          <sin>
            <cos>
              <segment_id />
            </cos>
          </sin>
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
          <add>
            <pi />
            <segment_id />
          </add>
        </sub>
      </vertical>
    </genome>
  </entry>
  <entry stage="1" rank="4" fitness="210.7180604851323" generation="23" index="192" scene="plain" terrain="smooth" map_seed="1" trial_seeds="12359225915130562084">
    <genome version="2">
      <lrf orientation="41" range="103" threshold="70" />
      <horizontal>
        <sub>
          <mul>
            <add>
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
              <segment_id />
            </add>
            <div>
              <time />
              <pi />
            </div>
          </mul>
          <cos>
            <time />
          </cos>
        </sub>
      </horizontal>
      <vertical>
        <mul>
          <pi />
          <adf />
        </mul>
      </vertical>
    </genome>
  </entry>
  <entry stage="1" rank="5" fitness="182.79553018454627" generation="33" index="2" scene="plain" terrain="smooth" map_seed="1" trial_seeds="11699717939413994044">
    <genome version="2">
      <lrf orientation="44" range="10" threshold="169" />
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
              <cos>
                <adf />
              </cos>
              <sub>
                <pi />
                <add>
                  <pi />
                  <segment_id />
                </add>
              </sub>
            </mul>
          </cos>
        </sub>
      </vertical>
    </genome>
  </entry>
  <entry stage="1" rank="6" fitness="169.03458746529458" generation="39" index="1" scene="plain" terrain="smooth" map_seed="1" trial_seeds="12545790349872650534">
    <genome version="2">
      <lrf orientation="44" range="10" threshold="169" />
      <horizontal>
        <div>
          <sub>
            <sub>
              <sin>
                <time />
              </sin>
              <pi />
            </sub>
            <sin>
              <div>
                <time />
                <time />
              </div>
            </sin>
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
            <adf />
            <pi />
          </div>
          <adf />
        </sub>
      </vertical>
    </genome>
  </entry>
  <entry stage="1" rank="7" fitness="169.03458746529458" generation="39" index="2" scene="plain" terrain="smooth" map_seed="1" trial_seeds="12545790349872650534">
    <genome version="2">
      <lrf orientation="44" range="10" threshold="169" />
      <horizontal>
        <div>
          <sub>
            <sub>
              <sin>
                <time />
              </sin>
              <pi />
            </sub>
            <sin>
              <segment_id />
            </sin>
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
            <adf />
            <pi />
          </div>
          <adf />
        </sub>
      </vertical>
    </genome>
  </entry>
  <entry stage="1" rank="8" fitness="168.98803785962966" generation="26" index="109" scene="plain" terrain="smooth" map_seed="1" trial_seeds="17818888662495005041">
    <genome version="2">
      <lrf orientation="238" range="190" threshold="59" />
      <horizontal>
        <sub>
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
            <sin>
              <cos>
                <segment_id />
              </cos>
            </sin>
          </sub>
          <segment_id />
        </sub>
      </horizontal>
      <vertical>
        <sub>
          <pi />
          <sub>
            <sub>
              <sin>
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
              </sin>
              <sub>
                <add>
                  <add>
                    <time />
                    <sub>
                      <time />
                      <const value="0.6460236420545871" />
                    </sub>
                  </add>
                  <adf />
                </add>
                <cos>
                  <sin>
                    <time />
                  </sin>
                </cos>
              </sub>
            </sub>
            <add>
              <cos>
                <sub>
                  <pi />
                  <cos>
                    <segment_id />
                  </cos>
                </sub>
              </cos>
              <segment_id />
            </add>
          </sub>
        </sub>
      </vertical>
    </genome>
  </entry>
  <entry stage="1" rank="9" fitness="165.69098754616923" generation="34" index="136" scene="plain" terrain="smooth" map_seed="1" trial_seeds="7343994843862462600">
    <genome version="2">
      <lrf orientation="44" range="10" threshold="169" />
      <horizontal>
        <sub>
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
          <add>
            <add>
              <pi />
              <segment_id />
            </add>
            <segment_id />
          </add>
        </sub>
      </vertical>
    </genome>
  </entry>
</hall_of_fame>
