<?xml version="1.0" encoding="UTF-8"?>
<hall_of_fame version="1" size="10" aggregate="mean">
  <entry stage="2" rank="0" fitness="120" generation="0" index="5" scene="corridor" terrain="smooth" map_seed="1" trial_seeds="14804059716599529424">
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
  <entry stage="2" rank="1" fitness="120" generation="0" index="11" scene="corridor" terrain="smooth" map_seed="1" trial_seeds="14804059716599529424">
    <genome version="2">
      <lrf orientation="66" range="13" threshold="240" />
      <horizontal>
        <add>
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
          <mul>
            <lrf />
            <div>
              <mul>
                <lrf />
                <const value="1.3385403941146086" />
              </mul>
              <div>
                <div>
                  <sub>
                    <mul>
                      <segment_id />
                      <div>
                        <pi />
                        <lrf />
                      </div>
                    </mul>
                    <sin>
                      <add>
                        <lrf />
                        <time />
                      </add>
                    </sin>
                  </sub>
                  <cos>
                    <sin>
                      <lrf />
                    </sin>
                  </cos>
                </div>
                <const value="1.9845501340900058" />
              </div>
            </div>
          </mul>
        </add>
      </horizontal>
      <vertical>
        <sub>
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
          <mul>
            <lrf />
            <div>
              <const value="0.9686745104923651" />
              <add>
                <segment_id />
                <div>
                  <mul>
                    <cos>
                      <add>
                        <div>
                          <sin>
                            <lrf />
                          </sin>
                          <segment_id />
                        </div>
                        <add>
                          <lrf />
                          <adf />
                        </add>
                      </add>
                    </cos>
                    <add>
                      <mul>
                        <div>
                          <const value="0.5198132603948391" />
                          <div>
                            <pi />
                            <adf />
                          </div>
                        </div>
                        <time />
                      </mul>
                      <sin>
                        <cos>
                          <adf />
                        </cos>
                      </sin>
                    </add>
                  </mul>
                  <sub>
                    <sin>
                      <mul>
                        <lrf />
                        <sin>
                          <time />
                        </sin>
                      </mul>
                    </sin>
                    <lrf />
                  </sub>
                </div>
              </add>
            </div>
          </mul>
        </sub>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="2" fitness="120" generation="0" index="23" scene="corridor" terrain="smooth" map_seed="1" trial_seeds="14804059716599529424">
    <genome version="2">
      <lrf orientation="147" range="121" threshold="243" />
      <horizontal>
        <sub>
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
          <mul>
            <lrf />
            <div>
              <time />
              <div>
                <div>
                  <add>
                    <mul>
                      <segment_id />
                      <div>
                        <segment_id />
                        <segment_id />
                      </div>
                    </mul>
                    <sin>
                      <div>
                        <const value="0.994572194302322" />
                        <const value="0.5123078189725554" />
                      </div>
                    </sin>
                  </add>
                  <cos>
                    <sin>
                      <time />
                    </sin>
                  </cos>
                </div>
                <const value="1.3445521903483642" />
              </div>
            </div>
          </mul>
        </sub>
      </horizontal>
      <vertical>
        <add>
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
          <mul>
            <lrf />
            <mul>
              <time />
              <add>
                <lrf />
                <mul>
                  <div>
                    <cos>
                      <add>
                        <div>
                          <sin>
                            <lrf />
                          </sin>
                          <time />
                        </div>
                        <add>
                          <lrf />
                          <segment_id />
                        </add>
                      </add>
                    </cos>
                    <mul>
                      <mul>
                        <sub>
                          <adf />
                          <div>
                            <pi />
                            <lrf />
                          </div>
                        </sub>
                        <time />
                      </mul>
                      <sin>
                        <cos>
                          <segment_id />
                        </cos>
                      </sin>
                    </mul>
                  </div>
                  <sub>
                    <sin>
                      <div>
                        <segment_id />
                        <sin>
                          <adf />
                        </sin>
                      </div>
                    </sin>
                    <adf />
                  </sub>
                </mul>
              </add>
            </mul>
          </mul>
        </add>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="3" fitness="120" generation="0" index="32" scene="corridor" terrain="smooth" map_seed="1" trial_seeds="14804059716599529424">
    <genome version="2">
      <lrf orientation="52" range="106" threshold="57" />
      <horizontal>
        <sub>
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
          <mul>
            <lrf />
            <sub>
              <time />
              <div>
                <mul>
                  <add>
                    <div>
                      <pi />
                      <sub>
                        <const value="1.9703037004381827" />
                        <lrf />
                      </sub>
                    </div>
                    <sin>
                      <div>
                        <const value="1.5239665831658065" />
                        <lrf />
                      </div>
                    </sin>
                  </add>
                  <pi />
                </mul>
                <time />
              </div>
            </sub>
          </mul>
        </sub>
      </horizontal>
      <vertical>
        <sub>
          <sub>
            <const value="1.558948664689171" />
            <adf />
          </sub>
          <mul>
            <lrf />
            <div>
              <segment_id />
              <add>
                <segment_id />
                <pi />
              </add>
            </div>
          </mul>
        </sub>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="4" fitness="120" generation="0" index="45" scene="corridor" terrain="smooth" map_seed="1" trial_seeds="14804059716599529424">
    <genome version="2">
      <lrf orientation="54" range="224" threshold="78" />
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
          <mul>
            <lrf />
            <div>
              <segment_id />
              <mul>
                <mul>
                  <div>
                    <lrf />
                    <add>
                      <lrf />
                      <segment_id />
                    </add>
                  </div>
                  <sin>
                    <div>
                      <segment_id />
                      <lrf />
                    </div>
                  </sin>
                </mul>
                <cos>
                  <sin>
                    <pi />
                  </sin>
                </cos>
              </mul>
            </div>
          </mul>
        </sub>
      </horizontal>
      <vertical>
        <sub>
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
          <mul>
            <lrf />
            <div>
              <adf />
              <add>
                <div>
                  <div>
                    <sub>
                      <mul>
                        <sub>
                          <pi />
                          <add>
                            <lrf />
                            <lrf />
                          </add>
                        </sub>
                        <mul>
                          <time />
                          <pi />
                        </mul>
                      </mul>
                      <sub>
                        <segment_id />
                        <lrf />
                      </sub>
                    </sub>
                    <time />
                  </div>
                  <time />
                </div>
                <sub>
                  <lrf />
                  <const value="1.9671138807394255" />
                </sub>
              </add>
            </div>
          </mul>
        </sub>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="5" fitness="120" generation="0" index="48" scene="corridor" terrain="smooth" map_seed="1" trial_seeds="14804059716599529424">
    <genome version="2">
      <lrf orientation="36" range="55" threshold="185" />
      <horizontal>
        <sub>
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
          <mul>
            <lrf />
            <sub>
              <add>
                <time />
                <segment_id />
              </add>
              <add>
                <add>
                  <add>
                    <cos>
                      <pi />
                    </cos>
                    <lrf />
                  </add>
                  <cos>
                    <mul>
                      <lrf />
                      <segment_id />
                    </mul>
                  </cos>
                </add>
                <sin>
                  <mul>
                    <segment_id />
                    <lrf />
                  </mul>
                </sin>
              </add>
            </sub>
          </mul>
        </sub>
      </horizontal>
      <vertical>
        <add>
          <sub>
            <div>
              <adf />
              <pi />
            </div>
            <adf />
          </sub>
          <mul>
            <lrf />
            <mul>
              <time />
              <add>
                <add>
                  <time />
                  <segment_id />
                </add>
                <time />
              </add>
            </mul>
          </mul>
        </add>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="6" fitness="120" generation="0" index="68" scene="corridor" terrain="smooth" map_seed="1" trial_seeds="14804059716599529424">
    <genome version="2">
      <lrf orientation="106" range="167" threshold="34" />
      <horizontal>
        <add>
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
          <mul>
            <lrf />
            <div>
              <add>
                <lrf />
                <segment_id />
              </add>
              <div>
                <div>
                  <add>
                    <div>
                      <segment_id />
                      <sub>
                        <segment_id />
                        <const value="1.9070745864246168" />
                      </sub>
                    </div>
                    <sin>
                      <div>
                        <const value="0.37461169874908906" />
                        <pi />
                      </div>
                    </sin>
                  </add>
                  <lrf />
                </div>
                <lrf />
              </div>
            </div>
          </mul>
        </add>
      </horizontal>
      <vertical>
        <sub>
          <sub>
            <const value="1.558948664689171" />
            <adf />
          </sub>
          <mul>
            <lrf />
            <sub>
              <cos>
                <time />
              </cos>
              <mul>
                <lrf />
                <pi />
              </mul>
            </sub>
          </mul>
        </sub>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="7" fitness="120" generation="0" index="72" scene="corridor" terrain="smooth" map_seed="1" trial_seeds="14804059716599529424">
    <genome version="2">
      <lrf orientation="138" range="58" threshold="206" />
      <horizontal>
        <add>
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
          <mul>
            <lrf />
            <sub>
              <sub>
                <pi />
                <lrf />
              </sub>
              <mul>
                <mul>
                  <add>
                    <cos>
                      <segment_id />
                    </cos>
                    <lrf />
                  </add>
                  <cos>
                    <add>
                      <pi />
                      <lrf />
                    </add>
                  </cos>
                </mul>
                <sin>
                  <add>
                    <pi />
                    <pi />
                  </add>
                </sin>
              </mul>
            </sub>
          </mul>
        </add>
      </horizontal>
      <vertical>
        <sub>
          <sub>
            <div>
              <adf />
              <pi />
            </div>
            <adf />
          </sub>
          <mul>
            <lrf />
            <sub>
              <add>
                <pi />
                <pi />
              </add>
              <mul>
                <sub>
                  <const value="0.6948668312510682" />
                  <adf />
                </sub>
                <lrf />
              </mul>
            </sub>
          </mul>
        </sub>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="8" fitness="120" generation="0" index="77" scene="corridor" terrain="smooth" map_seed="1" trial_seeds="14804059716599529424">
    <genome version="2">
      <lrf orientation="49" range="137" threshold="242" />
      <horizontal>
        <sub>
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
          <mul>
            <lrf />
            <mul>
              <cos>
                <lrf />
              </cos>
              <div>
                <add>
                  <sub>
                    <div>
                      <pi />
                      <div>
                        <segment_id />
                        <segment_id />
                      </div>
                    </div>
                    <sin>
                      <div>
                        <pi />
                        <const value="1.782413611016964" />
                      </div>
                    </sin>
                  </sub>
                  <cos>
                    <sin>
                      <pi />
                    </sin>
                  </cos>
                </add>
                <pi />
              </div>
            </mul>
          </mul>
        </sub>
      </horizontal>
      <vertical>
        <add>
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
          <mul>
            <lrf />
            <add>
              <adf />
              <mul>
                <segment_id />
                <div>
                  <mul>
                    <cos>
                      <div>
                        <div>
                          <sin>
                            <lrf />
                          </sin>
                          <pi />
                        </div>
                        <sub>
                          <pi />
                          <adf />
                        </sub>
                      </div>
                    </cos>
                    <add>
                      <div>
                        <sub>
                          <segment_id />
                          <div>
                            <adf />
                            <adf />
                          </div>
                        </sub>
                        <const value="0.4021347477425421" />
                      </div>
                      <sin>
                        <cos>
                          <const value="1.738419949183686" />
                        </cos>
                      </sin>
                    </add>
                  </mul>
                  <mul>
                    <sin>
                      <add>
                        <lrf />
                        <sin>
                          <lrf />
                        </sin>
                      </add>
                    </sin>
                    <lrf />
                  </mul>
                </div>
              </mul>
            </add>
          </mul>
        </add>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="9" fitness="120" generation="0" index="123" scene="corridor" terrain="smooth" map_seed="1" trial_seeds="14804059716599529424">
    <genome version="2">
      <lrf orientation="7" range="234" threshold="210" />
      <horizontal>
        <add>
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
          <mul>
            <lrf />
            <sub>
              <mul>
                <lrf />
                <time />
              </mul>
              <div>
                <sub>
                  <add>
                    <lrf />
                    <div>
                      <segment_id />
                      <lrf />
                    </div>
                  </add>
                  <sin>
                    <mul>
                      <segment_id />
                      <time />
                    </mul>
                  </sin>
                </sub>
                <cos>
                  <sin>
                    <pi />
                  </sin>
                </cos>
              </div>
            </sub>
          </mul>
        </add>
      </horizontal>
      <vertical>
        <add>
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
          <mul>
            <lrf />
            <div>
              <mul>
                <time />
                <segment_id />
              </mul>
              <mul>
                <add>
                  <sub>
                    <sub>
                      <mul>
                        <add>
                          <time />
                          <div>
                            <lrf />
                            <time />
                          </div>
                        </add>
                        <div>
                          <adf />
                          <lrf />
                        </div>
                      </mul>
                      <sub>
                        <lrf />
                        <const value="1.7056070424528793" />
                      </sub>
                    </sub>
                    <pi />
                  </sub>
                  <segment_id />
                </add>
                <div>
                  <time />
                  <lrf />
                </div>
              </mul>
            </div>
          </mul>
        </add>
      </vertical>
    </genome>
  </entry>
</hall_of_fame>
