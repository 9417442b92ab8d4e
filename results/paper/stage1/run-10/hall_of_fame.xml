<?xml version="1.0" encoding="UTF-8"?>
<hall_of_fame version="1" size="10" aggregate="mean">
  <entry stage="1" rank="0" fitness="240.1245937105627" generation="38" index="30" scene="plain" terrain="smooth" map_seed="1" trial_seeds="3982217889933570930">
    <genome version="2">
      <lrf orientation="112" range="131" threshold="26" />
      <horizontal>
        <sin>
          <sin>
            <sin>
              <cos>
                <sub>
                  <segment_id />
                  <time />
                </sub>
              </cos>
            </sin>
          </sin>
        </sin>
      </horizontal>
      <vertical>
        <adf />
      </vertical>
    </genome>
  </entry>
  <entry stage="1" rank="1" fitness="109.58207468184881" generation="20" index="132" scene="plain" terrain="smooth" map_seed="1" trial_seeds="16847004722973259048">
    <genome version="2">
      <lrf orientation="51" range="154" threshold="158" />
      <horizontal>
        <cos>
          <sub>
            <sub>
              <time />
              <sub>
                <const value="1.431019327032203" />
                <segment_id />
              </sub>
            </sub>
            <sin>
              <sin>
                <add>
                  <sin>
                    <const value="0.36769571838129433" />
                  </sin>
                  <div>
                    <segment_id />
                    <time />
                  </div>
                </add>
              </sin>
            </sin>
          </sub>
        </cos>
      </horizontal>
      <vertical>
        <sin>
          <mul>
            <sub>
              <segment_id />
              <sub>
                <adf />
                <segment_id />
              </sub>
            </sub>
            <div>
              <adf />
              <sub>
                <time />
                <adf />
              </sub>
            </div>
          </mul>
        </sin>
      </vertical>
    </genome>
  </entry>
  <entry stage="1" rank="2" fitness="103.45384328224362" generation="39" index="9" scene="plain" terrain="smooth" map_seed="1" trial_seeds="1795261414572303574">
    <genome version="2">
      <lrf orientation="187" range="111" threshold="120" />
      <horizontal>
        <sub>
          <sin>
            <sin>
              <cos>
                <sub>
                  <segment_id />
                  <time />
                </sub>
              </cos>
            </sin>
          </sin>
          <cos>
            <sub>
              <sin>
                <sub>
                  <const value="0.1001865707318137" />
                  <sin>
                    <sin>
                      <sin>
                        <time />
                      </sin>
                    </sin>
                  </sin>
                </sub>
              </sin>
              <sin>
                <sin>
                  <add>
                    <sin>
                      <const value="0.36769571838129433" />
                    </sin>
                    <div>
                      <segment_id />
                      <time />
                    </div>
                  </add>
                </sin>
              </sin>
            </sub>
          </cos>
        </sub>
      </horizontal>
      <vertical>
        <sub>
          <div>
            <div>
              <add>
                <time />
                <adf />
              </add>
              <div>
                <time />
                <const value="0.3718771344530565" />
              </div>
            </div>
            <sub>
              <time />
              <segment_id />
            </sub>
          </div>
          <adf />
        </sub>
      </vertical>
    </genome>
  </entry>
  <entry stage="1" rank="3" fitness="102.34109415072975" generation="35" index="70" scene="plain" terrain="smooth" map_seed="1" trial_seeds="13670577092603882418">
    <genome version="2">
      <lrf orientation="112" range="131" threshold="26" />
      <horizontal>
        <sin>
          <cos>
            <sub>
              <segment_id />
              <time />
            </sub>
          </cos>
        </sin>
      </horizontal>
      <vertical>
        <div>
          <adf />
          <time />
        </div>
      </vertical>
    </genome>
  </entry>
  <entry stage="1" rank="4" fitness="73.41605060914365" generation="37" index="142" scene="plain" terrain="smooth" map_seed="1" trial_seeds="240985721545204959">
    <genome version="2">
      <lrf orientation="187" range="111" threshold="120" />
      <horizontal>
        <sub>
          <sin>
            <sub>
              <const value="0.1001865707318137" />
              <sin>
                <sin>
                  <add>
                    <sub>
                      <segment_id />
                      <time />
                    </sub>
                    <add>
                      <sub>
                        <segment_id />
                        <time />
                      </sub>
                      <div>
                        <segment_id />
                        <time />
                      </div>
                    </add>
                  </add>
                </sin>
              </sin>
            </sub>
          </sin>
          <cos>
            <sub>
              <sin>
                <sub>
                  <const value="0.1001865707318137" />
                  <sin>
                    <sin>
                      <sin>
                        <time />
                      </sin>
                    </sin>
                  </sin>
                </sub>
              </sin>
              <sin>
                <sin>
                  <add>
                    <sin>
                      <const value="0.36769571838129433" />
                    </sin>
                    <div>
                      <segment_id />
                      <time />
                    </div>
                  </add>
                </sin>
              </sin>
            </sub>
          </cos>
        </sub>
      </horizontal>
      <vertical>
        <sub>
          <div>
            <div>
              <add>
                <time />
                <adf />
              </add>
              <div>
                <time />
                <const value="0.3718771344530565" />
              </div>
            </div>
            <sub>
              <sub>
                <time />
                <adf />
              </sub>
              <segment_id />
            </sub>
          </div>
          <adf />
        </sub>
      </vertical>
    </genome>
  </entry>
  <entry stage="1" rank="5" fitness="71.13573885201112" generation="36" index="1" scene="plain" terrain="smooth" map_seed="1" trial_seeds="14293164907364884608">
    <genome version="2">
      <lrf orientation="112" range="131" threshold="26" />
      <horizontal>
        <sin>
          <sin>
            <sin>
              <cos>
                <sub>
                  <segment_id />
                  <time />
                </sub>
              </cos>
            </sin>
          </sin>
        </sin>
      </horizontal>
      <vertical>
        <div>
          <adf />
          <time />
        </div>
      </vertical>
    </genome>
  </entry>
  <entry stage="1" rank="6" fitness="69.8672521422523" generation="17" index="49" scene="plain" terrain="smooth" map_seed="1" trial_seeds="1260677550975975154">
    <genome version="2">
      <lrf orientation="112" range="131" threshold="26" />
      <horizontal>
        <sub>
          <add>
            <sub>
              <mul>
                <const value="1.2581352546221685" />
                <time />
              </mul>
              <sub>
                <cos>
                  <sin>
                    <const value="0.36769571838129433" />
                  </sin>
                </cos>
                <const value="1.9398495057135754" />
              </sub>
            </sub>
            <cos>
              <pi />
            </cos>
          </add>
          <time />
        </sub>
      </horizontal>
      <vertical>
        <sub>
          <sub>
            <cos>
              <sub>
                <adf />
                <segment_id />
              </sub>
            </cos>
            <mul>
              <div>
                <cos>
                  <pi />
                </cos>
                <div>
                  <time />
                  <const value="0.3718771344530565" />
                </div>
              </div>
              <pi />
            </mul>
          </sub>
          <mul>
            <div>
              <cos>
                <pi />
              </cos>
              <div>
                <time />
                <const value="0.3718771344530565" />
              </div>
            </div>
            <pi />
          </mul>
        </sub>
      </vertical>
    </genome>
  </entry>
  <entry stage="1" rank="7" fitness="59.34138421953491" generation="14" index="1" scene="plain" terrain="smooth" map_seed="1" trial_seeds="3690719974205903454">
    <genome version="2">
      <lrf orientation="36" range="11" threshold="198" />
      <horizontal>
        <div>
          <sub>
            <sub>
              <const value="0.1001865707318137" />
              <sin>
                <sin>
                  <add>
                    <sin>
                      <const value="0.36769571838129433" />
                    </sin>
                    <div>
                      <segment_id />
                      <time />
                    </div>
                  </add>
                </sin>
              </sin>
            </sub>
            <mul>
              <const value="1.8468223882575006" />
              <pi />
            </mul>
          </sub>
          <mul>
            <const value="0.9398788184590969" />
            <sin>
              <time />
            </sin>
          </mul>
        </div>
      </horizontal>
      <vertical>
        <div>
          <pi />
          <adf />
        </div>
      </vertical>
    </genome>
  </entry>
  <entry stage="1" rank="8" fitness="57.79607031814059" generation="13" index="1" scene="plain" terrain="smooth" map_seed="1" trial_seeds="3012980173288859804">
    <genome version="2">
      <lrf orientation="204" range="74" threshold="69" />
      <horizontal>
        <sin>
          <sub>
            <pi />
            <pi />
          </sub>
        </sin>
      </horizontal>
      <vertical>
        <sin>
          <add>
            <add>
              <time />
              <const value="0.08271272105921601" />
            </add>
            <sub>
              <time />
              <sub>
                <mul>
                  <add>
                    <segment_id />
                    <const value="1.8032319248481186" />
                  </add>
                  <mul>
                    <adf />
                    <time />
                  </mul>
                </mul>
                <div>
                  <segment_id />
                  <sub>
                    <cos>
                      <const value="1.2848809151116873" />
                    </cos>
                    <adf />
                  </sub>
                </div>
              </sub>
            </sub>
          </add>
        </sin>
      </vertical>
    </genome>
  </entry>
  <entry stage="1" rank="9" fitness="57.12870681576392" generation="29" index="146" scene="plain" terrain="smooth" map_seed="1" trial_seeds="12140730740006694780">
    <genome version="2">
      <lrf orientation="187" range="111" threshold="120" />
      <horizontal>
        <sub>
          <sin>
            <sub>
              <const value="0.1001865707318137" />
              <sin>
                <sin>
                  <add>
                    <time />
                    <mul>
                      <const value="1.8468223882575006" />
                      <pi />
                    </mul>
                  </add>
                </sin>
              </sin>
            </sub>
          </sin>
          <cos>
            <time />
          </cos>
        </sub>
      </horizontal>
      <vertical>
        <sub>
          <div>
            <sub>
              <div>
                <div>
                  <adf />
                  <time />
                </div>
                <segment_id />
              </div>
              <mul>
                <div>
                  <mul>
                    <const value="1.6831698540401558" />
                    <adf />
                  </mul>
                  <sub>
                    <adf />
                    <sub>
                      <time />
                      <adf />
                    </sub>
                  </sub>
                </div>
                <sin>
                  <div>
                    <mul>
                      <mul>
                        <adf />
                        <pi />
                      </mul>
                      <adf />
                    </mul>
                    <div>
                      <time />
                      <const value="0.3718771344530565" />
                    </div>
                  </div>
                </sin>
              </mul>
            </sub>
            <sub>
              <time />
              <adf />
            </sub>
          </div>
          <adf />
        </sub>
      </vertical>
    </genome>
  </entry>
</hall_of_fame>
