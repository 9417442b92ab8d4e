<?xml version="1.0" encoding="UTF-8"?>
<hall_of_fame version="1" size="10" aggregate="mean">
  <entry stage="2" rank="0" fitness="65.49963429394873" generation="0" index="73" scene="corridor" terrain="smooth" map_seed="1" trial_seeds="571211938158851150">
    <genome version="2">
      <lrf orientation="100" range="206" threshold="109" />
      <horizontal>
        <sin>
          <add>
            <sub>
              <add>
                <pi />
                <segment_id />
              </add>
              <sub>
                <const value="1.4945362061173566" />
                <time />
              </sub>
            </sub>
            <sub>
              <div>
                <time />
                <lrf />
              </div>
              <div>
                <const value="0.35780166199186025" />
                <lrf />
              </div>
            </sub>
          </add>
        </sin>
      </horizontal>
      <vertical>
        <sub>
          <div>
            <sin>
              <add>
                <segment_id />
                <pi />
              </add>
            </sin>
            <sub>
              <mul>
                <time />
                <pi />
              </mul>
              <sin>
                <adf />
              </sin>
            </sub>
          </div>
          <mul>
            <sin>
              <mul>
                <pi />
                <adf />
              </mul>
            </sin>
            <cos>
              <div>
                <adf />
                <lrf />
              </div>
            </cos>
          </mul>
        </sub>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="1" fitness="42.09896626791122" generation="0" index="143" scene="corridor" terrain="smooth" map_seed="1" trial_seeds="571211938158851150">
    <genome version="2">
      <lrf orientation="19" range="65" threshold="192" />
      <horizontal>
        <mul>
          <sin>
            <cos>
              <sin>
                <pi />
              </sin>
            </cos>
          </sin>
          <sin>
            <cos>
              <div>
                <pi />
                <segment_id />
              </div>
            </cos>
          </sin>
        </mul>
      </horizontal>
      <vertical>
        <div>
          <mul>
            <add>
              <cos>
                <const value="0.36314928237111666" />
              </cos>
              <cos>
                <adf />
              </cos>
            </add>
            <mul>
              <sin>
                <const value="1.7037755742582148" />
              </sin>
              <sin>
                <time />
              </sin>
            </mul>
          </mul>
          <cos>
            <mul>
              <add>
                <segment_id />
                <const value="0.7835268052514204" />
              </add>
              <mul>
                <const value="1.6479716773660806" />
                <lrf />
              </mul>
            </mul>
          </cos>
        </div>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="2" fitness="30.515572153150124" generation="0" index="0" scene="corridor" terrain="smooth" map_seed="1" trial_seeds="571211938158851150">
    <genome version="2">
      <lrf orientation="191" range="55" threshold="169" />
      <horizontal>
        <sub>
          <cos>
            <time />
          </cos>
          <pi />
        </sub>
      </horizontal>
      <vertical>
        <add>
          <cos>
            <cos>
              <mul>
                <add>
                  <cos>
                    <adf />
                  </cos>
                  <add>
                    <cos>
                      <cos>
                        <adf />
                      </cos>
                    </cos>
                    <sin>
                      <pi />
                    </sin>
                  </add>
                </add>
                <mul>
                  <mul>
                    <adf />
                    <adf />
                  </mul>
                  <sub>
                    <mul>
                      <pi />
                      <segment_id />
                    </mul>
                    <add>
                      <pi />
                      <add>
                        <cos>
                          <mul>
                            <sub>
                              <div>
                                <time />
                                <const value="1.4366238983494692" />
                              </div>
                              <sin>
                                <time />
                              </sin>
                            </sub>
                            <segment_id />
                          </mul>
                        </cos>
                        <pi />
                      </add>
                    </add>
                  </sub>
                </mul>
              </mul>
            </cos>
          </cos>
          <mul>
            <mul>
              <cos>
                <sub>
                  <cos>
                    <mul>
                      <add>
                        <cos>
                          <adf />
                        </cos>
                        <add>
                          <cos>
                            <const value="1.959589498714584" />
                          </cos>
                          <mul>
                            <sub>
                              <mul>
                                <pi />
                                <segment_id />
                              </mul>
                              <adf />
                            </sub>
                            <segment_id />
                          </mul>
                        </add>
                      </add>
                      <add>
                        <adf />
                        <time />
                      </add>
                    </mul>
                  </cos>
                  <sin>
                    <pi />
                  </sin>
                </sub>
              </cos>
              <sin>
                <time />
              </sin>
            </mul>
            <segment_id />
          </mul>
        </add>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="3" fitness="29.178501375159367" generation="0" index="154" scene="corridor" terrain="smooth" map_seed="1" trial_seeds="571211938158851150">
    <genome version="2">
      <lrf orientation="170" range="162" threshold="192" />
      <horizontal>
        <div>
          <div>
            <sin>
              <cos>
                <add>
                  <time />
                  <lrf />
                </add>
              </cos>
            </sin>
            <div>
              <sub>
                <sin>
                  <const value="0.12707824735814244" />
                </sin>
                <cos>
                  <pi />
                </cos>
              </sub>
              <sub>
                <mul>
                  <const value="1.6646225061263062" />
                  <lrf />
                </mul>
                <sub>
                  <lrf />
                  <time />
                </sub>
              </sub>
            </div>
          </div>
          <cos>
            <add>
              <add>
                <sub>
                  <segment_id />
                  <segment_id />
                </sub>
                <add>
                  <const value="0.21145565905409303" />
                  <const value="0.9339528583954346" />
                </add>
              </add>
              <div>
                <cos>
                  <pi />
                </cos>
                <sin>
                  <pi />
                </sin>
              </div>
            </add>
          </cos>
        </div>
      </horizontal>
      <vertical>
        <mul>
          <mul>
            <sub>
              <div>
                <sin>
                  <const value="0.851909809009721" />
                </sin>
                <cos>
                  <lrf />
                </cos>
              </div>
              <add>
                <div>
                  <const value="0.8872014455302781" />
                  <lrf />
                </div>
                <sin>
                  <pi />
                </sin>
              </add>
            </sub>
            <cos>
              <mul>
                <sin>
                  <adf />
                </sin>
                <sub>
                  <lrf />
                  <adf />
                </sub>
              </mul>
            </cos>
          </mul>
          <cos>
            <div>
              <div>
                <cos>
                  <segment_id />
                </cos>
                <sin>
                  <time />
                </sin>
              </div>
              <mul>
                <add>
                  <time />
                  <pi />
                </add>
                <mul>
                  <pi />
                  <adf />
                </mul>
              </mul>
            </div>
          </cos>
        </mul>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="4" fitness="26.721758560414763" generation="0" index="74" scene="corridor" terrain="smooth" map_seed="1" trial_seeds="571211938158851150">
    <genome version="2">
      <lrf orientation="129" range="131" threshold="193" />
      <horizontal>
        <cos>
          <add>
            <div>
              <add>
                <sin>
                  <lrf />
                </sin>
                <cos>
                  <lrf />
                </cos>
              </add>
              <add>
                <sin>
                  <segment_id />
                </sin>
                <cos>
                  <segment_id />
                </cos>
              </add>
            </div>
            <mul>
              <cos>
                <add>
                  <time />
                  <lrf />
                </add>
              </cos>
              <mul>
                <sin>
                  <time />
                </sin>
                <mul>
                  <time />
                  <const value="0.22829179127909804" />
                </mul>
              </mul>
            </mul>
          </add>
        </cos>
      </horizontal>
      <vertical>
        <cos>
          <mul>
            <add>
              <sin>
                <div>
                  <time />
                  <time />
                </div>
              </sin>
              <mul>
                <mul>
                  <time />
                  <pi />
                </mul>
                <add>
                  <time />
                  <lrf />
                </add>
              </mul>
            </add>
            <div>
              <div>
                <cos>
                  <lrf />
                </cos>
                <cos>
                  <adf />
                </cos>
              </div>
              <sin>
                <div>
                  <time />
                  <time />
                </div>
              </sin>
            </div>
          </mul>
        </cos>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="5" fitness="22.712461508853792" generation="0" index="123" scene="corridor" terrain="smooth" map_seed="1" trial_seeds="571211938158851150">
    <genome version="2">
      <lrf orientation="10" range="204" threshold="184" />
      <horizontal>
        <div>
          <cos>
            <sin>
              <sub>
                <const value="0.39563304414071965" />
                <pi />
              </sub>
            </sin>
          </cos>
          <cos>
            <cos>
              <cos>
                <time />
              </cos>
            </cos>
          </cos>
        </div>
      </horizontal>
      <vertical>
        <mul>
          <add>
            <sin>
              <add>
                <adf />
                <const value="0.9047840871659549" />
              </add>
            </sin>
            <sub>
              <div>
                <time />
                <const value="0.5886058610988634" />
              </div>
              <sin>
                <segment_id />
              </sin>
            </sub>
          </add>
          <cos>
            <mul>
              <add>
                <lrf />
                <adf />
              </add>
              <cos>
                <lrf />
              </cos>
            </mul>
          </cos>
        </mul>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="6" fitness="20.791363867272892" generation="0" index="52" scene="corridor" terrain="smooth" map_seed="1" trial_seeds="571211938158851150">
    <genome version="2">
      <lrf orientation="204" range="152" threshold="49" />
      <horizontal>
        <sin>
          <sub>
            <sin>
              <lrf />
            </sin>
            <cos>
              <time />
            </cos>
          </sub>
        </sin>
      </horizontal>
      <vertical>
        <sub>
          <div>
            <sub>
              <const value="0.7468010636646922" />
              <const value="0.14143240089386677" />
            </sub>
            <mul>
              <adf />
              <const value="1.003992176333782" />
            </mul>
          </div>
          <sin>
            <sub>
              <lrf />
              <const value="1.3298565412329262" />
            </sub>
          </sin>
        </sub>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="7" fitness="19.894964097121544" generation="0" index="37" scene="corridor" terrain="smooth" map_seed="1" trial_seeds="571211938158851150">
    <genome version="2">
      <lrf orientation="231" range="13" threshold="92" />
      <horizontal>
        <sin>
          <mul>
            <sub>
              <lrf />
              <time />
            </sub>
            <pi />
          </mul>
        </sin>
      </horizontal>
      <vertical>
        <div>
          <add>
            <lrf />
            <mul>
              <const value="1.124368479951827" />
              <time />
            </mul>
          </add>
          <div>
            <sin>
              <lrf />
            </sin>
            <sin>
              <lrf />
            </sin>
          </div>
        </div>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="8" fitness="17.696784490206124" generation="0" index="58" scene="corridor" terrain="smooth" map_seed="1" trial_seeds="571211938158851150">
    <genome version="2">
      <lrf orientation="148" range="196" threshold="145" />
      <horizontal>
        <sin>
          <div>
            <sin>
              <sub>
                <lrf />
                <lrf />
              </sub>
            </sin>
            <mul>
              <sub>
                <lrf />
                <lrf />
              </sub>
              <mul>
                <pi />
                <const value="0.102846084027584" />
              </mul>
            </mul>
          </div>
        </sin>
      </horizontal>
      <vertical>
        <sin>
          <sub>
            <time />
            <sub>
              <div>
                <lrf />
                <pi />
              </div>
              <add>
                <lrf />
                <const value="0.5712524134823027" />
              </add>
            </sub>
          </sub>
        </sin>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="9" fitness="16.236145625512815" generation="0" index="11" scene="corridor" terrain="smooth" map_seed="1" trial_seeds="571211938158851150">
    <genome version="2">
      <lrf orientation="210" range="67" threshold="184" />
      <horizontal>
        <cos>
          <mul>
            <time />
            <time />
          </mul>
        </cos>
      </horizontal>
      <vertical>
        <sin>
          <sub>
            <lrf />
            <adf />
          </sub>
        </sin>
      </vertical>
    </genome>
  </entry>
  <entry stage="1" rank="0" fitness="55.649998689461285" generation="17" index="198" scene="plain" terrain="smooth" map_seed="1" trial_seeds="18229173755539461662">
    <genome version="2">
      <lrf orientation="181" range="240" threshold="96" />
      <horizontal>
        <div>
          <sub>
            <sin>
              <sub>
                <mul>
                  <pi />
                  <pi />
                </mul>
                <div>
                  <time />
                  <time />
                </div>
              </sub>
            </sin>
            <div>
              <add>
                <add>
                  <sin>
                    <pi />
                  </sin>
                  <mul>
                    <cos>
                      <cos>
                        <add>
                          <sin>
                            <pi />
                          </sin>
                          <add>
                            <time />
                            <const value="0.23416666513576234" />
                          </add>
                        </add>
                      </cos>
                    </cos>
                    <time />
                  </mul>
                </add>
                <div>
                  <const value="0.17679204586298414" />
                  <pi />
                </div>
              </add>
              <sub>
                <cos>
                  <segment_id />
                </cos>
                <sin>
                  <segment_id />
                </sin>
              </sub>
            </div>
          </sub>
          <sin>
            <add>
              <sub>
                <add>
                  <cos>
                    <add>
                      <mul>
                        <const value="0.06684965749294669" />
                        <segment_id />
                      </mul>
                      <sin>
                        <cos>
                          <time />
                        </cos>
                      </sin>
                    </add>
                  </cos>
                  <div>
                    <const value="0.17679204586298414" />
                    <pi />
                  </div>
                </add>
                <sin>
                  <segment_id />
                </sin>
              </sub>
              <cos>
                <time />
              </cos>
            </add>
          </sin>
        </div>
      </horizontal>
      <vertical>
        <add>
          <cos>
            <mul>
              <pi />
              <pi />
            </mul>
          </cos>
          <mul>
            <sin>
              <time />
            </sin>
            <segment_id />
          </mul>
        </add>
      </vertical>
    </genome>
  </entry>
  <entry stage="1" rank="1" fitness="54.96112562125921" generation="18" index="170" scene="plain" terrain="smooth" map_seed="1" trial_seeds="4558112397379537117">
    <genome version="2">
      <lrf orientation="181" range="240" threshold="96" />
      <horizontal>
        <div>
          <sub>
            <sin>
              <sub>
                <mul>
                  <pi />
                  <pi />
                </mul>
                <sin>
                  <time />
                </sin>
              </sub>
            </sin>
            <div>
              <add>
                <cos>
                  <add>
                    <mul>
                      <const value="0.06684965749294669" />
                      <segment_id />
                    </mul>
                    <sub>
                      <add>
                        <pi />
                        <segment_id />
                      </add>
                      <div>
                        <const value="0.19835834526237317" />
                        <segment_id />
                      </div>
                    </sub>
                  </add>
                </cos>
                <div>
                  <const value="0.17679204586298414" />
                  <pi />
                </div>
              </add>
              <sub>
                <add>
                  <div>
                    <segment_id />
                    <time />
                  </div>
                  <add>
                    <segment_id />
                    <const value="1.1963908516703685" />
                  </add>
                </add>
                <pi />
              </sub>
            </div>
          </sub>
          <sin>
            <add>
              <sub>
                <mul>
                  <pi />
                  <pi />
                </mul>
                <sin>
                  <segment_id />
                </sin>
              </sub>
              <sub>
                <div>
                  <const value="1.2378779708635088" />
                  <add>
                    <pi />
                    <segment_id />
                  </add>
                </div>
                <sub>
                  <add>
                    <const value="0.12797408484569783" />
                    <pi />
                  </add>
                  <add>
                    <const value="1.824220541724275" />
                    <time />
                  </add>
                </sub>
              </sub>
            </add>
          </sin>
        </div>
      </horizontal>
      <vertical>
        <add>
          <sub>
            <sub>
              <cos>
                <add>
                  <cos>
                    <cos>
                      <mul>
                        <mul>
                          <adf />
                          <adf />
                        </mul>
                        <sub>
                          <mul>
                            <pi />
                            <segment_id />
                          </mul>
                          <add>
                            <pi />
                            <pi />
                          </add>
                        </sub>
                      </mul>
                    </cos>
                  </cos>
                  <mul>
                    <pi />
                    <segment_id />
                  </mul>
                </add>
              </cos>
              <mul>
                <add>
                  <pi />
                  <const value="0.9096457477447057" />
                </add>
                <add>
                  <mul>
                    <add>
                      <time />
                      <div>
                        <sub>
                          <mul>
                            <time />
                            <segment_id />
                          </mul>
                          <mul>
                            <sub>
                              <const value="0.6908449829128862" />
                              <add>
                                <div>
                                  <pi />
                                  <const value="0.25741444107447653" />
                                </div>
                                <segment_id />
                              </add>
                            </sub>
                            <mul>
                              <pi />
                              <time />
                            </mul>
                          </mul>
                        </sub>
                        <mul>
                          <pi />
                          <time />
                        </mul>
                      </div>
                    </add>
                    <add>
                      <const value="1.354831420022631" />
                      <adf />
                    </add>
                  </mul>
                  <mul>
                    <cos>
                      <cos>
                        <mul>
                          <mul>
                            <adf />
                            <adf />
                          </mul>
                          <add>
                            <adf />
                            <time />
                          </add>
                        </mul>
                      </cos>
                    </cos>
                    <div>
                      <adf />
                      <adf />
                    </div>
                  </mul>
                </add>
              </mul>
            </sub>
            <cos>
              <cos>
                <adf />
              </cos>
            </cos>
          </sub>
          <mul>
            <segment_id />
            <pi />
          </mul>
        </add>
      </vertical>
    </genome>
  </entry>
  <entry stage="1" rank="2" fitness="53.75780324016142" generation="20" index="146" scene="plain" terrain="smooth" map_seed="1" trial_seeds="2347512145675568131">
    <genome version="2">
      <lrf orientation="191" range="55" threshold="169" />
      <horizontal>
        <cos>
          <sub>
            <time />
            <cos>
              <add>
                <mul>
                  <const value="0.06684965749294669" />
                  <segment_id />
                </mul>
                <sub>
                  <add>
                    <pi />
                    <segment_id />
                  </add>
                  <div>
                    <const value="0.19835834526237317" />
                    <segment_id />
                  </div>
                </sub>
              </add>
            </cos>
          </sub>
        </cos>
      </horizontal>
      <vertical>
        <sin>
          <add>
            <sin>
              <sin>
                <time />
              </sin>
            </sin>
            <mul>
              <sin>
                <time />
              </sin>
              <segment_id />
            </mul>
          </add>
        </sin>
      </vertical>
    </genome>
  </entry>
  <entry stage="1" rank="3" fitness="51.01973300455784" generation="22" index="59" scene="plain" terrain="smooth" map_seed="1" trial_seeds="14326435363328719159">
    <genome version="2">
      <lrf orientation="181" range="240" threshold="96" />
      <horizontal>
        <div>
          <sub>
            <cos>
              <div>
                <cos>
                  <mul>
                    <const value="0.06684965749294669" />
                    <segment_id />
                  </mul>
                </cos>
                <div>
                  <time />
                  <const value="0.12396440802375874" />
                </div>
              </div>
            </cos>
            <div>
              <add>
                <sub>
                  <sub>
                    <sin>
                      <segment_id />
                    </sin>
                    <pi />
                  </sub>
                  <add>
                    <sin>
                      <segment_id />
                    </sin>
                    <cos>
                      <sub>
                        <cos>
                          <add>
                            <add>
                              <time />
                              <segment_id />
                            </add>
                            <div>
                              <pi />
                              <add>
                                <cos>
                                  <sub>
                                    <time />
                                    <pi />
                                  </sub>
                                </cos>
                                <const value="0.23416666513576234" />
                              </add>
                            </div>
                          </add>
                        </cos>
                        <sin>
                          <add>
                            <mul>
                              <time />
                              <time />
                            </mul>
                            <cos>
                              <time />
                            </cos>
                          </add>
                        </sin>
                      </sub>
                    </cos>
                  </add>
                </sub>
                <div>
                  <const value="0.17679204586298414" />
                  <pi />
                </div>
              </add>
              <div>
                <sin>
                  <sub>
                    <mul>
                      <pi />
                      <pi />
                    </mul>
                    <div>
                      <time />
                      <time />
                    </div>
                  </sub>
                </sin>
                <sub>
                  <cos>
                    <segment_id />
                  </cos>
                  <sin>
                    <segment_id />
                  </sin>
                </sub>
              </div>
            </div>
          </sub>
          <sin>
            <add>
              <sub>
                <mul>
                  <pi />
                  <pi />
                </mul>
                <sin>
                  <segment_id />
                </sin>
              </sub>
              <cos>
                <time />
              </cos>
            </add>
          </sin>
        </div>
      </horizontal>
      <vertical>
        <adf />
      </vertical>
    </genome>
  </entry>
  <entry stage="1" rank="4" fitness="50.75288759131038" generation="10" index="199" scene="plain" terrain="smooth" map_seed="1" trial_seeds="15262291887836289118">
    <genome version="2">
      <lrf orientation="139" range="252" threshold="76" />
      <horizontal>
        <div>
          <add>
            <segment_id />
            <mul>
              <time />
              <time />
            </mul>
          </add>
          <cos>
            <time />
          </cos>
        </div>
      </horizontal>
      <vertical>
        <div>
          <sub>
            <sin>
              <time />
            </sin>
            <sin>
              <segment_id />
            </sin>
          </sub>
          <add>
            <cos>
              <const value="1.959589498714584" />
            </cos>
            <add>
              <segment_id />
              <segment_id />
            </add>
          </add>
        </div>
      </vertical>
    </genome>
  </entry>
  <entry stage="1" rank="5" fitness="49.761466221318834" generation="26" index="53" scene="plain" terrain="smooth" map_seed="1" trial_seeds="2340629860320861622">
    <genome version="2">
      <lrf orientation="191" range="55" threshold="169" />
      <horizontal>
        <sub>
          <sub>
            <mul>
              <div>
                <div>
                  <const value="1.2487850011354928" />
                  <const value="1.7602163863944618" />
                </div>
                <pi />
              </div>
              <cos>
                <pi />
              </cos>
            </mul>
            <cos>
              <sin>
                <segment_id />
              </sin>
            </cos>
          </sub>
          <pi />
        </sub>
      </horizontal>
      <vertical>
        <add>
          <cos>
            <cos>
              <mul>
                <add>
                  <cos>
                    <adf />
                  </cos>
                  <add>
                    <cos>
                      <mul>
                        <cos>
                          <sub>
                            <mul>
                              <pi />
                              <segment_id />
                            </mul>
                            <sin>
                              <pi />
                            </sin>
                          </sub>
                        </cos>
                        <add>
                          <adf />
                          <cos>
                            <div>
                              <time />
                              <const value="1.4366238983494692" />
                            </div>
                          </cos>
                        </add>
                      </mul>
                    </cos>
                    <sin>
                      <pi />
                    </sin>
                  </add>
                </add>
                <add>
                  <adf />
                  <time />
                </add>
              </mul>
            </cos>
          </cos>
          <mul>
            <mul>
              <cos>
                <sub>
                  <cos>
                    <mul>
                      <add>
                        <cos>
                          <adf />
                        </cos>
                        <add>
                          <cos>
                            <const value="1.959589498714584" />
                          </cos>
                          <mul>
                            <sub>
                              <div>
                                <time />
                                <const value="1.4366238983494692" />
                              </div>
                              <adf />
                            </sub>
                            <segment_id />
                          </mul>
                        </add>
                      </add>
                      <add>
                        <adf />
                        <time />
                      </add>
                    </mul>
                  </cos>
                  <sin>
                    <pi />
                  </sin>
                </sub>
              </cos>
              <sin>
                <time />
              </sin>
            </mul>
            <segment_id />
          </mul>
        </add>
      </vertical>
    </genome>
  </entry>
  <entry stage="1" rank="6" fitness="49.705007599052585" generation="23" index="138" scene="plain" terrain="smooth" map_seed="1" trial_seeds="17881523647663385606">
    <genome version="2">
      <lrf orientation="191" range="55" threshold="169" />
      <horizontal>
        <sub>
          <div>
            <sin>
              <sin>
                <sin>
                  <segment_id />
                </sin>
              </sin>
            </sin>
            <sub>
              <cos>
                <time />
              </cos>
              <time />
            </sub>
          </div>
          <pi />
        </sub>
      </horizontal>
      <vertical>
        <add>
          <cos>
            <cos>
              <mul>
                <add>
                  <cos>
                    <adf />
                  </cos>
                  <add>
                    <cos>
                      <const value="1.959589498714584" />
                    </cos>
                    <mul>
                      <sub>
                        <div>
                          <time />
                          <const value="1.4366238983494692" />
                        </div>
                        <adf />
                      </sub>
                      <segment_id />
                    </mul>
                  </add>
                </add>
                <sub>
                  <const value="0.6908449829128862" />
                  <add>
                    <mul>
                      <time />
                      <segment_id />
                    </mul>
                    <segment_id />
                  </add>
                </sub>
              </mul>
            </cos>
          </cos>
          <mul>
            <mul>
              <cos>
                <time />
              </cos>
              <sin>
                <sub>
                  <sin>
                    <time />
                  </sin>
                  <sin>
                    <segment_id />
                  </sin>
                </sub>
              </sin>
            </mul>
            <segment_id />
          </mul>
        </add>
      </vertical>
    </genome>
  </entry>
  <entry stage="1" rank="7" fitness="46.346361082112615" generation="13" index="33" scene="plain" terrain="smooth" map_seed="1" trial_seeds="1670630435709290212">
    <genome version="2">
      <lrf orientation="181" range="240" threshold="96" />
      <horizontal>
        <div>
          <sub>
            <sin>
              <sub>
                <mul>
                  <pi />
                  <pi />
                </mul>
                <div>
                  <time />
                  <time />
                </div>
              </sub>
            </sin>
            <div>
              <add>
                <cos>
                  <sub>
                    <segment_id />
                    <segment_id />
                  </sub>
                </cos>
                <div>
                  <const value="0.17679204586298414" />
                  <pi />
                </div>
              </add>
              <sub>
                <cos>
                  <segment_id />
                </cos>
                <sin>
                  <segment_id />
                </sin>
              </sub>
            </div>
          </sub>
          <sin>
            <add>
              <sub>
                <mul>
                  <pi />
                  <pi />
                </mul>
                <sin>
                  <segment_id />
                </sin>
              </sub>
              <cos>
                <time />
              </cos>
            </add>
          </sin>
        </div>
      </horizontal>
      <vertical>
        <add>
          <cos>
            <mul>
              <pi />
              <pi />
            </mul>
          </cos>
          <mul>
            <sin>
              <time />
            </sin>
            <segment_id />
          </mul>
        </add>
      </vertical>
    </genome>
  </entry>
  <entry stage="1" rank="8" fitness="44.616152610553826" generation="13" index="167" scene="plain" terrain="smooth" map_seed="1" trial_seeds="1670630435709290212">
    <genome version="2">
      <lrf orientation="92" range="163" threshold="57" />
      <horizontal>
        <sub>
          <sin>
            <sub>
              <mul>
                <pi />
                <pi />
              </mul>
              <sin>
                <time />
              </sin>
            </sub>
          </sin>
          <div>
            <add>
              <time />
              <add>
                <sin>
                  <pi />
                </sin>
                <div>
                  <add>
                    <segment_id />
                    <mul>
                      <time />
                      <time />
                    </mul>
                  </add>
                  <cos>
                    <time />
                  </cos>
                </div>
              </add>
            </add>
            <sub>
              <cos>
                <segment_id />
              </cos>
              <sin>
                <segment_id />
              </sin>
            </sub>
          </div>
        </sub>
      </horizontal>
      <vertical>
        <mul>
          <mul>
            <adf />
            <adf />
          </mul>
          <add>
            <adf />
            <time />
          </add>
        </mul>
      </vertical>
    </genome>
  </entry>
  <entry stage="1" rank="9" fitness="44.37188232429213" generation="5" index="86" scene="plain" terrain="smooth" map_seed="1" trial_seeds="2375509294086502272">
    <genome version="2">
      <lrf orientation="92" range="163" threshold="57" />
      <horizontal>
        <cos>
          <sub>
            <add>
              <pi />
              <div>
                <segment_id />
                <time />
              </div>
            </add>
            <segment_id />
          </sub>
        </cos>
      </horizontal>
      <vertical>
        <div>
          <mul>
            <cos>
              <adf />
            </cos>
            <cos>
              <cos>
                <time />
              </cos>
            </cos>
          </mul>
          <cos>
            <mul>
              <div>
                <add>
                  <segment_id />
                  <segment_id />
                </add>
                <add>
                  <adf />
                  <const value="1.3440352212618425" />
                </add>
              </div>
              <div>
                <sin>
                  <time />
                </sin>
                <sub>
                  <time />
                  <pi />
                </sub>
              </div>
            </mul>
          </cos>
        </div>
      </vertical>
    </genome>
  </entry>
</hall_of_fame>
