<?xml version="1.0" encoding="UTF-8"?>
<hall_of_fame version="1" size="10" aggregate="mean">
  <entry stage="1" rank="0" fitness="166.084868039857" generation="22" index="2" scene="plain" terrain="smooth" map_seed="1" trial_seeds="9767601285511899922">
    <genome version="2">
      <lrf orientation="250" range="210" threshold="87" />
      <horizontal>
        <mul>
          <cos>
            <sub>
              <segment_id />
              <add>
                <add>
                  <time />
                  <segment_id />
                </add>
                <sub>
                  <time />
                  <segment_id />
                </sub>
              </add>
            </sub>
          </cos>
          <cos>
            <sub>
              <cos>
                <const value="0.2468232346318595" />
              </cos>
              <const value="0.131090261166235" />
            </sub>
          </cos>
        </mul>
      </horizontal>
      <vertical>
        <div>
          <add>
            <sin>
              <div>
                <sub>
                  <pi />
                  <segment_id />
                </sub>
                <cos>
                  <adf />
                </cos>
              </div>
            </sin>
            <add>
              <cos>
                <div>
                  <const value="0.891049841827839" />
                  <segment_id />
                </div>
              </cos>
              <div>
                <const value="0.891049841827839" />
                <segment_id />
              </div>
            </add>
          </add>
          <sub>
            <add>
              <mul>
                <div>
                  <const value="0.8347427652319301" />
                  <adf />
                </div>
                <div>
                  <time />
                  <const value="1.0215462407416234" />
                </div>
              </mul>
              <add>
                <mul>
                  <sub>
                    <const value="0.46991416316986134" />
                    <const value="1.641543423818939" />
                  </sub>
                  <div>
                    <const value="0.8347427652319301" />
                    <adf />
                  </div>
                </mul>
                <const value="1.3736258310852223" />
              </add>
            </add>
            <sub>
              <add>
                <cos>
                  <adf />
                </cos>
                <sin>
                  <time />
                </sin>
              </add>
              <div>
                <cos>
                  <const value="1.9043220189197292" />
                </cos>
                <sub>
                  <pi />
                  <const value="0.8003095504899964" />
                </sub>
              </div>
            </sub>
          </sub>
        </div>
      </vertical>
    </genome>
  </entry>
  <entry stage="1" rank="1" fitness="161.43689693602073" generation="24" index="116" scene="plain" terrain="smooth" map_seed="1" trial_seeds="2703756856642304021">
    <genome version="2">
      <lrf orientation="250" range="210" threshold="87" />
      <horizontal>
        <mul>
          <cos>
            <sub>
              <segment_id />
              <add>
                <add>
                  <time />
                  <segment_id />
                </add>
                <sub>
                  <time />
                  <segment_id />
                </sub>
              </add>
            </sub>
          </cos>
          <cos>
            <sub>
              <cos>
                <const value="0.2468232346318595" />
              </cos>
              <const value="0.131090261166235" />
            </sub>
          </cos>
        </mul>
      </horizontal>
      <vertical>
        <div>
          <add>
            <sin>
              <div>
                <sub>
                  <pi />
                  <segment_id />
                </sub>
                <cos>
                  <adf />
                </cos>
              </div>
            </sin>
            <add>
              <cos>
                <div>
                  <const value="0.891049841827839" />
                  <add>
                    <add>
                      <mul>
                        <sub>
                          <time />
                          <adf />
                        </sub>
                        <sub>
                          <adf />
                          <adf />
                        </sub>
                      </mul>
                      <mul>
                        <sub>
                          <time />
                          <adf />
                        </sub>
                        <const value="0.46991416316986134" />
                      </mul>
                    </add>
                    <const value="1.3736258310852223" />
                  </add>
                </div>
              </cos>
              <div>
                <const value="0.891049841827839" />
                <segment_id />
              </div>
            </add>
          </add>
          <sub>
            <add>
              <mul>
                <div>
                  <const value="0.8347427652319301" />
                  <adf />
                </div>
                <div>
                  <time />
                  <const value="1.0215462407416234" />
                </div>
              </mul>
              <add>
                <mul>
                  <sub>
                    <const value="0.46991416316986134" />
                    <const value="1.641543423818939" />
                  </sub>
                  <div>
                    <const value="0.8347427652319301" />
                    <adf />
                  </div>
                </mul>
                <const value="1.3736258310852223" />
              </add>
            </add>
            <sub>
              <add>
                <cos>
                  <adf />
                </cos>
                <sin>
                  <time />
                </sin>
              </add>
              <div>
                <cos>
                  <const value="1.9043220189197292" />
                </cos>
                <sub>
                  <pi />
                  <const value="0.8003095504899964" />
                </sub>
              </div>
            </sub>
          </sub>
        </div>
      </vertical>
    </genome>
  </entry>
  <entry stage="1" rank="2" fitness="153.48934653214323" generation="24" index="198" scene="plain" terrain="smooth" map_seed="1" trial_seeds="2703756856642304021">
    <genome version="2">
      <lrf orientation="250" range="210" threshold="87" />
      <horizontal>
        <mul>
          <cos>
            <sub>
              <segment_id />
              <add>
                <add>
                  <time />
                  <segment_id />
                </add>
                <sub>
                  <time />
                  <segment_id />
                </sub>
              </add>
            </sub>
          </cos>
          <cos>
            <cos>
              <sub>
                <cos>
                  <const value="0.2468232346318595" />
                </cos>
                <cos>
                  <sub>
                    <add>
                      <div>
                        <cos>
                          <sub>
                            <time />
                            <segment_id />
                          </sub>
                        </cos>
                        <cos>
                          <add>
                            <sub>
                              <segment_id />
                              <pi />
                            </sub>
                            <sub>
                              <segment_id />
                              <const value="0.5369228267375215" />
                            </sub>
                          </add>
                        </cos>
                      </div>
                      <div>
                        <const value="1.410092953944538" />
                        <const value="0.9341818280730736" />
                      </div>
                    </add>
                    <add>
                      <add>
                        <time />
                        <segment_id />
                      </add>
                      <sub>
                        <time />
                        <segment_id />
                      </sub>
                    </add>
                  </sub>
                </cos>
              </sub>
            </cos>
          </cos>
        </mul>
      </horizontal>
      <vertical>
        <div>
          <add>
            <sin>
              <div>
                <sub>
                  <pi />
                  <segment_id />
                </sub>
                <cos>
                  <adf />
                </cos>
              </div>
            </sin>
            <add>
              <cos>
                <div>
                  <const value="0.891049841827839" />
                  <segment_id />
                </div>
              </cos>
              <div>
                <const value="0.891049841827839" />
                <segment_id />
              </div>
            </add>
          </add>
          <sub>
            <add>
              <mul>
                <div>
                  <const value="0.8347427652319301" />
                  <adf />
                </div>
                <div>
                  <time />
                  <const value="1.0215462407416234" />
                </div>
              </mul>
              <add>
                <mul>
                  <sub>
                    <const value="0.46991416316986134" />
                    <const value="1.641543423818939" />
                  </sub>
                  <div>
                    <const value="0.8347427652319301" />
                    <adf />
                  </div>
                </mul>
                <const value="1.3736258310852223" />
              </add>
            </add>
            <sub>
              <add>
                <cos>
                  <adf />
                </cos>
                <sin>
                  <time />
                </sin>
              </add>
              <div>
                <cos>
                  <const value="1.9043220189197292" />
                </cos>
                <sub>
                  <pi />
                  <const value="0.8003095504899964" />
                </sub>
              </div>
            </sub>
          </sub>
        </div>
      </vertical>
    </genome>
  </entry>
  <entry stage="1" rank="3" fitness="150.24021858971884" generation="24" index="80" scene="plain" terrain="smooth" map_seed="1" trial_seeds="2703756856642304021">
    <genome version="2">
      <lrf orientation="250" range="210" threshold="87" />
      <horizontal>
        <mul>
          <cos>
            <sub>
              <segment_id />
              <add>
                <add>
                  <time />
                  <segment_id />
                </add>
                <sub>
                  <time />
                  <segment_id />
                </sub>
              </add>
            </sub>
          </cos>
          <cos>
            <sub>
              <cos>
                <const value="0.2468232346318595" />
              </cos>
              <const value="0.131090261166235" />
            </sub>
          </cos>
        </mul>
      </horizontal>
      <vertical>
        <div>
          <add>
            <sin>
              <div>
                <sub>
                  <pi />
                  <segment_id />
                </sub>
                <cos>
                  <adf />
                </cos>
              </div>
            </sin>
            <add>
              <cos>
                <div>
                  <const value="0.891049841827839" />
                  <segment_id />
                </div>
              </cos>
              <div>
                <const value="0.891049841827839" />
                <segment_id />
              </div>
            </add>
          </add>
          <sub>
            <add>
              <mul>
                <div>
                  <const value="0.8347427652319301" />
                  <adf />
                </div>
                <div>
                  <time />
                  <const value="1.0215462407416234" />
                </div>
              </mul>
              <add>
                <mul>
                  <sub>
                    <const value="0.46991416316986134" />
                    <const value="1.641543423818939" />
                  </sub>
                  <div>
                    <const value="0.8347427652319301" />
                    <adf />
                  </div>
                </mul>
                <const value="1.3736258310852223" />
              </add>
            </add>
            <sub>
              <add>
                <sin>
                  <div>
                    <sub>
                      <pi />
                      <segment_id />
                    </sub>
                    <cos>
                      <adf />
                    </cos>
                  </div>
                </sin>
                <add>
                  <cos>
                    <div>
                      <const value="0.891049841827839" />
                      <segment_id />
                    </div>
                  </cos>
                  <div>
                    <const value="0.891049841827839" />
                    <segment_id />
                  </div>
                </add>
              </add>
              <div>
                <cos>
                  <const value="1.9043220189197292" />
                </cos>
                <sub>
                  <pi />
                  <const value="0.8003095504899964" />
                </sub>
              </div>
            </sub>
          </sub>
        </div>
      </vertical>
    </genome>
  </entry>
  <entry stage="1" rank="4" fitness="148.31002406781926" generation="17" index="0" scene="plain" terrain="smooth" map_seed="1" trial_seeds="17247185561465542569">
    <genome version="2">
      <lrf orientation="250" range="210" threshold="87" />
      <horizontal>
        <mul>
          <cos>
            <sub>
              <segment_id />
              <add>
                <add>
                  <time />
                  <segment_id />
                </add>
                <sub>
                  <time />
                  <segment_id />
                </sub>
              </add>
            </sub>
          </cos>
          <cos>
            <sub>
              <cos>
                <const value="0.2468232346318595" />
              </cos>
              <const value="0.131090261166235" />
            </sub>
          </cos>
        </mul>
      </horizontal>
      <vertical>
        <div>
          <add>
            <sin>
              <div>
                <sub>
                  <pi />
                  <segment_id />
                </sub>
                <cos>
                  <adf />
                </cos>
              </div>
            </sin>
            <add>
              <cos>
                <div>
                  <const value="0.891049841827839" />
                  <segment_id />
                </div>
              </cos>
              <mul>
                <mul>
                  <cos>
                    <div>
                      <pi />
                      <segment_id />
                    </div>
                  </cos>
                  <mul>
                    <sub>
                      <const value="0.46991416316986134" />
                      <const value="1.641543423818939" />
                    </sub>
                    <cos>
                      <adf />
                    </cos>
                  </mul>
                </mul>
                <sub>
                  <adf />
                  <adf />
                </sub>
              </mul>
            </add>
          </add>
          <sub>
            <add>
              <mul>
                <div>
                  <const value="0.8347427652319301" />
                  <adf />
                </div>
                <div>
                  <time />
                  <const value="1.0215462407416234" />
                </div>
              </mul>
              <add>
                <sin>
                  <time />
                </sin>
                <const value="1.3736258310852223" />
              </add>
            </add>
            <sub>
              <add>
                <cos>
                  <adf />
                </cos>
                <sin>
                  <time />
                </sin>
              </add>
              <div>
                <cos>
                  <const value="1.9043220189197292" />
                </cos>
                <sub>
                  <pi />
                  <const value="0.8003095504899964" />
                </sub>
              </div>
            </sub>
          </sub>
        </div>
      </vertical>
    </genome>
  </entry>
  <entry stage="1" rank="5" fitness="148.31002406781926" generation="17" index="2" scene="plain" terrain="smooth" map_seed="1" trial_seeds="17247185561465542569">
    <genome version="2">
      <lrf orientation="250" range="210" threshold="87" />
      <horizontal>
        <mul>
          <cos>
            <sub>
              <segment_id />
              <add>
                <add>
                  <time />
                  <segment_id />
                </add>
                <sub>
                  <time />
                  <segment_id />
                </sub>
              </add>
            </sub>
          </cos>
          <cos>
            <sub>
              <cos>
                <const value="0.2468232346318595" />
              </cos>
              <const value="0.131090261166235" />
            </sub>
          </cos>
        </mul>
      </horizontal>
      <vertical>
        <div>
          <add>
            <sin>
              <div>
                <sub>
                  <pi />
                  <segment_id />
                </sub>
                <cos>
                  <adf />
                </cos>
              </div>
            </sin>
            <add>
              <cos>
                <div>
                  <const value="0.891049841827839" />
                  <segment_id />
                </div>
              </cos>
              <mul>
                <mul>
                  <cos>
                    <div>
                      <pi />
                      <segment_id />
                    </div>
                  </cos>
                  <mul>
                    <sub>
                      <const value="0.46991416316986134" />
                      <sin>
                        <div>
                          <sub>
                            <pi />
                            <segment_id />
                          </sub>
                          <cos>
                            <adf />
                          </cos>
                        </div>
                      </sin>
                    </sub>
                    <cos>
                      <adf />
                    </cos>
                  </mul>
                </mul>
                <sub>
                  <adf />
                  <adf />
                </sub>
              </mul>
            </add>
          </add>
          <sub>
            <add>
              <mul>
                <div>
                  <const value="0.8347427652319301" />
                  <adf />
                </div>
                <div>
                  <time />
                  <const value="1.0215462407416234" />
                </div>
              </mul>
              <add>
                <sin>
                  <time />
                </sin>
                <const value="1.3736258310852223" />
              </add>
            </add>
            <sub>
              <add>
                <cos>
                  <adf />
                </cos>
                <sin>
                  <time />
                </sin>
              </add>
              <div>
                <cos>
                  <const value="1.9043220189197292" />
                </cos>
                <sub>
                  <pi />
                  <const value="0.8003095504899964" />
                </sub>
              </div>
            </sub>
          </sub>
        </div>
      </vertical>
    </genome>
  </entry>
  <entry stage="1" rank="6" fitness="148.31002406781926" generation="17" index="83" scene="plain" terrain="smooth" map_seed="1" trial_seeds="17247185561465542569">
    <genome version="2">
      <lrf orientation="250" range="210" threshold="87" />
      <horizontal>
        <mul>
          <cos>
            <sub>
              <segment_id />
              <add>
                <add>
                  <time />
                  <segment_id />
                </add>
                <sub>
                  <time />
                  <segment_id />
                </sub>
              </add>
            </sub>
          </cos>
          <cos>
            <sub>
              <cos>
                <const value="0.2468232346318595" />
              </cos>
              <const value="0.131090261166235" />
            </sub>
          </cos>
        </mul>
      </horizontal>
      <vertical>
        <div>
          <add>
            <sin>
              <div>
                <sub>
                  <pi />
                  <segment_id />
                </sub>
                <cos>
                  <adf />
                </cos>
              </div>
            </sin>
            <add>
              <cos>
                <div>
                  <const value="0.891049841827839" />
                  <segment_id />
                </div>
              </cos>
              <mul>
                <mul>
                  <cos>
                    <div>
                      <pi />
                      <segment_id />
                    </div>
                  </cos>
                  <mul>
                    <sub>
                      <const value="0.46991416316986134" />
                      <const value="1.641543423818939" />
                    </sub>
                    <div>
                      <const value="0.49244010429629914" />
                      <segment_id />
                    </div>
                  </mul>
                </mul>
                <sub>
                  <adf />
                  <adf />
                </sub>
              </mul>
            </add>
          </add>
          <sub>
            <add>
              <mul>
                <div>
                  <const value="0.8347427652319301" />
                  <adf />
                </div>
                <div>
                  <time />
                  <const value="1.0215462407416234" />
                </div>
              </mul>
              <add>
                <sin>
                  <time />
                </sin>
                <const value="1.3736258310852223" />
              </add>
            </add>
            <sub>
              <add>
                <cos>
                  <adf />
                </cos>
                <sin>
                  <time />
                </sin>
              </add>
              <div>
                <cos>
                  <const value="1.9043220189197292" />
                </cos>
                <sub>
                  <pi />
                  <const value="0.8003095504899964" />
                </sub>
              </div>
            </sub>
          </sub>
        </div>
      </vertical>
    </genome>
  </entry>
  <entry stage="1" rank="7" fitness="139.8427172583182" generation="20" index="145" scene="plain" terrain="smooth" map_seed="1" trial_seeds="11203868881873014388">
    <genome version="2">
      <lrf orientation="250" range="210" threshold="87" />
      <horizontal>
        <cos>
          <sub>
            <time />
            <segment_id />
          </sub>
        </cos>
      </horizontal>
      <vertical>
        <div>
          <add>
            <sin>
              <adf />
            </sin>
            <add>
              <cos>
                <div>
                  <const value="0.891049841827839" />
                  <segment_id />
                </div>
              </cos>
              <mul>
                <mul>
                  <sin>
                    <time />
                  </sin>
                  <mul>
                    <sub>
                      <const value="0.46991416316986134" />
                      <const value="1.641543423818939" />
                    </sub>
                    <cos>
                      <adf />
                    </cos>
                  </mul>
                </mul>
                <sub>
                  <adf />
                  <adf />
                </sub>
              </mul>
            </add>
          </add>
          <sub>
            <add>
              <mul>
                <div>
                  <const value="0.8347427652319301" />
                  <adf />
                </div>
                <div>
                  <time />
                  <const value="1.0215462407416234" />
                </div>
              </mul>
              <add>
                <sin>
                  <time />
                </sin>
                <const value="1.3736258310852223" />
              </add>
            </add>
            <div>
              <sub>
                <pi />
                <segment_id />
              </sub>
              <cos>
                <sin>
                  <mul>
                    <adf />
                    <const value="1.9163452324751529" />
                  </mul>
                </sin>
              </cos>
            </div>
          </sub>
        </div>
      </vertical>
    </genome>
  </entry>
  <entry stage="1" rank="8" fitness="136.97488593451678" generation="24" index="34" scene="plain" terrain="smooth" map_seed="1" trial_seeds="2703756856642304021">
    <genome version="2">
      <lrf orientation="250" range="210" threshold="87" />
      <horizontal>
        <mul>
          <cos>
            <sub>
              <segment_id />
              <add>
                <add>
                  <time />
                  <segment_id />
                </add>
                <sub>
                  <time />
                  <segment_id />
                </sub>
              </add>
            </sub>
          </cos>
          <cos>
            <cos>
              <pi />
            </cos>
          </cos>
        </mul>
      </horizontal>
      <vertical>
        <div>
          <add>
            <sin>
              <div>
                <sub>
                  <pi />
                  <segment_id />
                </sub>
                <cos>
                  <adf />
                </cos>
              </div>
            </sin>
            <add>
              <cos>
                <div>
                  <const value="0.891049841827839" />
                  <segment_id />
                </div>
              </cos>
              <div>
                <const value="0.891049841827839" />
                <segment_id />
              </div>
            </add>
          </add>
          <sub>
            <add>
              <mul>
                <div>
                  <const value="0.8347427652319301" />
                  <adf />
                </div>
                <div>
                  <time />
                  <const value="1.0215462407416234" />
                </div>
              </mul>
              <add>
                <mul>
                  <sub>
                    <const value="0.46991416316986134" />
                    <const value="1.641543423818939" />
                  </sub>
                  <div>
                    <const value="0.8347427652319301" />
                    <adf />
                  </div>
                </mul>
                <const value="1.3736258310852223" />
              </add>
            </add>
            <sub>
              <add>
                <cos>
                  <adf />
                </cos>
                <sin>
                  <time />
                </sin>
              </add>
              <div>
                <cos>
                  <const value="1.9043220189197292" />
                </cos>
                <sub>
                  <pi />
                  <const value="0.8003095504899964" />
                </sub>
              </div>
            </sub>
          </sub>
        </div>
      </vertical>
    </genome>
  </entry>
  <entry stage="1" rank="9" fitness="136.68358552818782" generation="24" index="164" scene="plain" terrain="smooth" map_seed="1" trial_seeds="2703756856642304021">
    <genome version="2">
      <lrf orientation="250" range="210" threshold="87" />
      <horizontal>
        <mul>
          <cos>
            <sub>
              <segment_id />
              <add>
                <add>
                  <time />
                  <segment_id />
                </add>
                <sub>
                  <time />
                  <segment_id />
                </sub>
              </add>
            </sub>
          </cos>
          <cos>
            <sub>
              <cos>
                <const value="0.2468232346318595" />
              </cos>
              <const value="0.131090261166235" />
            </sub>
          </cos>
        </mul>
      </horizontal>
      <vertical>
        <div>
          <add>
            <sin>
              <div>
                <sub>
                  <pi />
                  <segment_id />
                </sub>
                <cos>
                  <adf />
                </cos>
              </div>
            </sin>
            <add>
              <cos>
                <div>
                  <const value="0.891049841827839" />
                  <segment_id />
                </div>
              </cos>
              <div>
                <const value="0.891049841827839" />
                <segment_id />
              </div>
            </add>
          </add>
          <sub>
            <add>
              <mul>
                <div>
                  <const value="0.8347427652319301" />
                  <adf />
                </div>
                <div>
                  <time />
                  <const value="1.0215462407416234" />
                </div>
              </mul>
              <mul>
                <div>
                  <const value="0.8347427652319301" />
                  <adf />
                </div>
                <div>
                  <time />
                  <const value="1.0215462407416234" />
                </div>
              </mul>
            </add>
            <sub>
              <add>
                <cos>
                  <adf />
                </cos>
                <sin>
                  <time />
                </sin>
              </add>
              <div>
                <cos>
                  <const value="1.9043220189197292" />
                </cos>
                <sub>
                  <pi />
                  <const value="0.8003095504899964" />
                </sub>
              </div>
            </sub>
          </sub>
        </div>
      </vertical>
    </genome>
  </entry>
</hall_of_fame>
