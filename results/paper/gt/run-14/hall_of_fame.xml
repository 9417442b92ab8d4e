<?xml version="1.0" encoding="UTF-8"?>
<hall_of_fame version="1" size="10" aggregate="mean">
  <entry stage="2" rank="0" fitness="51.99268662388021" generation="13" index="117" scene="corridor" terrain="smooth" map_seed="1" trial_seeds="16915574937586978566">
    <genome version="2">
      <lrf orientation="199" range="148" threshold="205" />
      <horizontal>
        <add>
          <div>
            <sub>
              <sin>
                <add>
                  <pi />
                  <const value="0.6066989477242639" />
                </add>
              </sin>
              <const value="1.3254756758003707" />
            </sub>
            <sub>
              <mul>
                <sin>
                  <sub>
                    <time />
                    <sin>
                      <const value="1.3600646701092924" />
                    </sin>
                  </sub>
                </sin>
                <add>
                  <cos>
                    <pi />
                  </cos>
                  <add>
                    <div>
                      <sub>
                        <sub>
                          <time />
                          <time />
                        </sub>
                        <const value="1.3254756758003707" />
                      </sub>
                      <sub>
                        <mul>
                          <add>
                            <const value="1.6868089843251737" />
                            <pi />
                          </add>
                          <add>
                            <cos>
                              <mul>
                                <segment_id />
                                <segment_id />
                              </mul>
                            </cos>
                            <add>
                              <const value="0.42005291921744803" />
                              <sin>
                                <const value="1.0304061411824577" />
                              </sin>
                            </add>
                          </add>
                        </mul>
                        <div>
                          <add>
                            <sin>
                              <const value="1.3600646701092924" />
                            </sin>
                            <add>
                              <segment_id />
                              <time />
                            </add>
                          </add>
                          <sin>
                            <div>
                              <pi />
                              <lrf />
                            </div>
                          </sin>
                        </div>
                      </sub>
                    </div>
                    <sin>
                      <const value="1.0304061411824577" />
                    </sin>
                  </add>
                </add>
              </mul>
              <div>
                <add>
                  <sin>
                    <const value="1.3600646701092924" />
                  </sin>
                  <add>
                    <time />
                    <pi />
                  </add>
                </add>
                <sin>
                  <add>
                    <time />
                    <pi />
                  </add>
                </sin>
              </div>
            </sub>
          </div>
          <mul>
            <lrf />
            <div>
              <cos>
                <segment_id />
              </cos>
              <mul>
                <add>
                  <cos>
                    <mul>
                      <time />
                      <lrf />
                    </mul>
                  </cos>
                  <segment_id />
                </add>
                <mul>
                  <const value="0.12955746989769645" />
                  <time />
                </mul>
              </mul>
            </div>
          </mul>
        </add>
      </horizontal>
      <vertical>
        <cos>
          <sub>
            <sin>
              <lrf />
            </sin>
            <sub>
              <time />
              <const value="0.5761732039060616" />
            </sub>
          </sub>
        </cos>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="1" fitness="50.05176411172225" generation="10" index="0" scene="corridor" terrain="smooth" map_seed="1" trial_seeds="13875739078669316788">
    <genome version="2">
      <lrf orientation="199" range="232" threshold="155" />
      <horizontal>
        <add>
          <div>
            <sub>
              <sin>
                <add>
                  <pi />
                  <const value="0.6066989477242639" />
                </add>
              </sin>
              <const value="1.3254756758003707" />
            </sub>
            <sub>
              <mul>
                <sin>
                  <sub>
                    <time />
                    <sin>
                      <const value="1.3600646701092924" />
                    </sin>
                  </sub>
                </sin>
                <add>
                  <cos>
                    <pi />
                  </cos>
                  <add>
                    <div>
                      <sub>
                        <sub>
                          <time />
                          <time />
                        </sub>
                        <const value="1.3254756758003707" />
                      </sub>
                      <sub>
                        <mul>
                          <add>
                            <const value="1.6868089843251737" />
                            <pi />
                          </add>
                          <add>
                            <cos>
                              <mul>
                                <segment_id />
                                <segment_id />
                              </mul>
                            </cos>
                            <add>
                              <const value="0.42005291921744803" />
                              <sin>
                                <const value="1.0304061411824577" />
                              </sin>
                            </add>
                          </add>
                        </mul>
                        <div>
                          <add>
                            <sin>
                              <const value="1.3600646701092924" />
                            </sin>
                            <add>
                              <segment_id />
                              <time />
                            </add>
                          </add>
                          <sin>
                            <div>
                              <pi />
                              <lrf />
                            </div>
                          </sin>
                        </div>
                      </sub>
                    </div>
                    <sin>
                      <const value="1.0304061411824577" />
                    </sin>
                  </add>
                </add>
              </mul>
              <div>
                <add>
                  <sin>
                    <const value="1.3600646701092924" />
                  </sin>
                  <add>
                    <time />
                    <pi />
                  </add>
                </add>
                <sin>
                  <add>
                    <time />
                    <pi />
                  </add>
                </sin>
              </div>
            </sub>
          </div>
          <mul>
            <lrf />
            <div>
              <cos>
                <segment_id />
              </cos>
              <mul>
                <add>
                  <cos>
                    <mul>
                      <time />
                      <lrf />
                    </mul>
                  </cos>
                  <segment_id />
                </add>
                <mul>
                  <div>
                    <cos>
                      <div>
                        <pi />
                        <cos>
                          <lrf />
                        </cos>
                      </div>
                    </cos>
                    <div>
                      <sin>
                        <lrf />
                      </sin>
                      <mul>
                        <mul>
                          <add>
                            <mul>
                              <segment_id />
                              <lrf />
                            </mul>
                            <lrf />
                          </add>
                          <div>
                            <add>
                              <div>
                                <segment_id />
                                <lrf />
                              </div>
                              <mul>
                                <sin>
                                  <time />
                                </sin>
                                <sub>
                                  <time />
                                  <cos>
                                    <time />
                                  </cos>
                                </sub>
                              </mul>
                            </add>
                            <sub>
                              <div>
                                <cos>
                                  <segment_id />
                                </cos>
                                <sub>
                                  <lrf />
                                  <lrf />
                                </sub>
                              </div>
                              <cos>
                                <add>
                                  <time />
                                  <pi />
                                </add>
                              </cos>
                            </sub>
                          </div>
                        </mul>
                        <cos>
                          <time />
                        </cos>
                      </mul>
                    </div>
                  </div>
                  <sub>
                    <div>
                      <cos>
                        <segment_id />
                      </cos>
                      <div>
                        <segment_id />
                        <segment_id />
                      </div>
                    </div>
                    <cos>
                      <sub>
                        <pi />
                        <segment_id />
                      </sub>
                    </cos>
                  </sub>
                </mul>
              </mul>
            </div>
          </mul>
        </add>
      </horizontal>
      <vertical>
        <cos>
          <sub>
            <sin>
              <lrf />
            </sin>
            <sub>
              <time />
              <const value="0.5761732039060616" />
            </sub>
          </sub>
        </cos>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="2" fitness="49.447003003608316" generation="21" index="2" scene="corridor" terrain="smooth" map_seed="1" trial_seeds="3632940214756901936">
    <genome version="2">
      <lrf orientation="33" range="243" threshold="185" />
      <horizontal>
        <sub>
          <div>
            <sub>
              <sin>
                <add>
                  <pi />
                  <const value="0.6066989477242639" />
                </add>
              </sin>
              <const value="1.3254756758003707" />
            </sub>
            <sub>
              <mul>
                <sin>
                  <sub>
                    <time />
                    <sin>
                      <const value="1.3600646701092924" />
                    </sin>
                  </sub>
                </sin>
                <add>
                  <cos>
                    <pi />
                  </cos>
                  <add>
                    <div>
                      <sin>
                        <add>
                          <pi />
                          <const value="0.6066989477242639" />
                        </add>
                      </sin>
                      <sub>
                        <mul>
                          <add>
                            <const value="1.6868089843251737" />
                            <pi />
                          </add>
                          <add>
                            <cos>
                              <pi />
                            </cos>
                            <add>
                              <const value="0.42005291921744803" />
                              <sin>
                                <const value="1.0304061411824577" />
                              </sin>
                            </add>
                          </add>
                        </mul>
                        <div>
                          <add>
                            <div>
                              <cos>
                                <add>
                                  <time />
                                  <sub>
                                    <time />
                                    <time />
                                  </sub>
                                </add>
                              </cos>
                              <sin>
                                <sin>
                                  <add>
                                    <pi />
                                    <const value="0.6066989477242639" />
                                  </add>
                                </sin>
                              </sin>
                            </div>
                            <add>
                              <segment_id />
                              <time />
                            </add>
                          </add>
                          <sin>
                            <add>
                              <time />
                              <pi />
                            </add>
                          </sin>
                        </div>
                      </sub>
                    </div>
                    <sin>
                      <const value="1.0304061411824577" />
                    </sin>
                  </add>
                </add>
              </mul>
              <div>
                <add>
                  <sin>
                    <const value="1.3600646701092924" />
                  </sin>
                  <add>
                    <time />
                    <pi />
                  </add>
                </add>
                <sin>
                  <add>
                    <time />
                    <pi />
                  </add>
                </sin>
              </div>
            </sub>
          </div>
          <mul>
            <lrf />
            <mul>
              <sub>
                <lrf />
                <time />
              </sub>
              <sub>
                <mul>
                  <cos>
                    <mul>
                      <lrf />
                      <time />
                    </mul>
                  </cos>
                  <time />
                </mul>
                <add>
                  <div>
                    <add>
                      <sin>
                        <const value="1.3600646701092924" />
                      </sin>
                      <add>
                        <segment_id />
                        <time />
                      </add>
                    </add>
                    <sub>
                      <sin>
                        <lrf />
                      </sin>
                      <add>
                        <const value="1.6868089843251737" />
                        <pi />
                      </add>
                    </sub>
                  </div>
                  <sub>
                    <mul>
                      <cos>
                        <segment_id />
                      </cos>
                      <mul>
                        <const value="1.9226852508427639" />
                        <lrf />
                      </mul>
                    </mul>
                    <cos>
                      <div>
                        <pi />
                        <segment_id />
                      </div>
                    </cos>
                  </sub>
                </add>
              </sub>
            </mul>
          </mul>
        </sub>
      </horizontal>
      <vertical>
        <add>
          <sin>
            <mul>
              <cos>
                <time />
              </cos>
              <cos>
                <sub>
                  <sin>
                    <adf />
                  </sin>
                  <mul>
                    <sin>
                      <cos>
                        <time />
                      </cos>
                    </sin>
                    <lrf />
                  </mul>
                </sub>
              </cos>
            </mul>
          </sin>
          <cos>
            <time />
          </cos>
        </add>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="3" fitness="49.37793256258297" generation="15" index="84" scene="corridor" terrain="smooth" map_seed="1" trial_seeds="2207974419235775945">
    <genome version="2">
      <lrf orientation="27" range="121" threshold="215" />
      <horizontal>
        <add>
          <div>
            <sub>
              <sin>
                <add>
                  <pi />
                  <const value="0.6066989477242639" />
                </add>
              </sin>
              <const value="1.3254756758003707" />
            </sub>
            <sub>
              <mul>
                <sin>
                  <sub>
                    <time />
                    <sin>
                      <const value="1.3600646701092924" />
                    </sin>
                  </sub>
                </sin>
                <add>
                  <cos>
                    <pi />
                  </cos>
                  <add>
                    <div>
                      <sub>
                        <sub>
                          <time />
                          <time />
                        </sub>
                        <const value="1.3254756758003707" />
                      </sub>
                      <sub>
                        <mul>
                          <add>
                            <const value="1.6868089843251737" />
                            <pi />
                          </add>
                          <add>
                            <cos>
                              <pi />
                            </cos>
                            <add>
                              <const value="0.42005291921744803" />
                              <sin>
                                <const value="1.0304061411824577" />
                              </sin>
                            </add>
                          </add>
                        </mul>
                        <div>
                          <add>
                            <sin>
                              <const value="1.3600646701092924" />
                            </sin>
                            <add>
                              <segment_id />
                              <time />
                            </add>
                          </add>
                          <sin>
                            <add>
                              <time />
                              <pi />
                            </add>
                          </sin>
                        </div>
                      </sub>
                    </div>
                    <sin>
                      <const value="1.0304061411824577" />
                    </sin>
                  </add>
                </add>
              </mul>
              <div>
                <add>
                  <add>
                    <pi />
                    <const value="0.6066989477242639" />
                  </add>
                  <add>
                    <time />
                    <pi />
                  </add>
                </add>
                <sin>
                  <add>
                    <time />
                    <pi />
                  </add>
                </sin>
              </div>
            </sub>
          </div>
          <mul>
            <lrf />
            <sub>
              <const value="0.06910533117349416" />
              <add>
                <pi />
                <add>
                  <sub>
                    <cos>
                      <add>
                        <segment_id />
                        <cos>
                          <segment_id />
                        </cos>
                      </add>
                    </cos>
                    <sub>
                      <sin>
                        <const value="0.45962286372607397" />
                      </sin>
                      <mul>
                        <add>
                          <time />
                          <pi />
                        </add>
                        <cos>
                          <lrf />
                        </cos>
                      </mul>
                    </sub>
                  </sub>
                  <sub>
                    <cos>
                      <sub>
                        <const value="0.8239462966711002" />
                        <lrf />
                      </sub>
                    </cos>
                    <cos>
                      <mul>
                        <lrf />
                        <lrf />
                      </mul>
                    </cos>
                  </sub>
                </add>
              </add>
            </sub>
          </mul>
        </add>
      </horizontal>
      <vertical>
        <sub>
          <cos>
            <sub>
              <sin>
                <lrf />
              </sin>
              <sub>
                <time />
                <const value="0.5761732039060616" />
              </sub>
            </sub>
          </cos>
          <mul>
            <lrf />
            <time />
          </mul>
        </sub>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="4" fitness="48.78121656537993" generation="12" index="127" scene="corridor" terrain="smooth" map_seed="1" trial_seeds="4568515020186604047">
    <genome version="2">
      <lrf orientation="118" range="159" threshold="162" />
      <horizontal>
        <div>
          <sub>
            <sin>
              <add>
                <pi />
                <const value="0.6066989477242639" />
              </add>
            </sin>
            <const value="1.3254756758003707" />
          </sub>
          <sub>
            <mul>
              <sin>
                <sub>
                  <time />
                  <sin>
                    <const value="1.3600646701092924" />
                  </sin>
                </sub>
              </sin>
              <add>
                <cos>
                  <pi />
                </cos>
                <add>
                  <add>
                    <cos>
                      <pi />
                    </cos>
                    <add>
                      <div>
                        <sub>
                          <sub>
                            <time />
                            <time />
                          </sub>
                          <const value="1.3254756758003707" />
                        </sub>
                        <sub>
                          <mul>
                            <add>
                              <const value="1.6868089843251737" />
                              <pi />
                            </add>
                            <add>
                              <cos>
                                <pi />
                              </cos>
                              <add>
                                <const value="0.42005291921744803" />
                                <sin>
                                  <const value="1.0304061411824577" />
                                </sin>
                              </add>
                            </add>
                          </mul>
                          <div>
                            <div>
                              <sub>
                                <time />
                                <time />
                              </sub>
                              <sub>
                                <time />
                                <time />
                              </sub>
                            </div>
                            <sin>
                              <add>
                                <mul>
                                  <segment_id />
                                  <lrf />
                                </mul>
                                <lrf />
                              </add>
                            </sin>
                          </div>
                        </sub>
                      </div>
                      <sin>
                        <sin>
                          <add>
                            <pi />
                            <const value="0.6066989477242639" />
                          </add>
                        </sin>
                      </sin>
                    </add>
                  </add>
                  <add>
                    <cos>
                      <sub>
                        <const value="0.06602448563064067" />
                        <lrf />
                      </sub>
                    </cos>
                    <segment_id />
                  </add>
                </add>
              </add>
            </mul>
            <div>
              <add>
                <sin>
                  <const value="1.3600646701092924" />
                </sin>
                <add>
                  <time />
                  <pi />
                </add>
              </add>
              <sin>
                <add>
                  <time />
                  <pi />
                </add>
              </sin>
            </div>
          </sub>
        </div>
      </horizontal>
      <vertical>
        <cos>
          <sub>
            <sin>
              <lrf />
            </sin>
            <sub>
              <time />
              <const value="0.5761732039060616" />
            </sub>
          </sub>
        </cos>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="5" fitness="48.30362627757485" generation="11" index="42" scene="corridor" terrain="smooth" map_seed="1" trial_seeds="9357936826090541810">
    <genome version="2">
      <lrf orientation="199" range="148" threshold="205" />
      <horizontal>
        <add>
          <div>
            <sub>
              <sin>
                <add>
                  <pi />
                  <const value="0.6066989477242639" />
                </add>
              </sin>
              <const value="1.3254756758003707" />
            </sub>
            <sub>
              <mul>
                <sin>
                  <sub>
                    <time />
                    <sin>
                      <const value="1.3600646701092924" />
                    </sin>
                  </sub>
                </sin>
                <add>
                  <cos>
                    <pi />
                  </cos>
                  <add>
                    <div>
                      <sub>
                        <sub>
                          <time />
                          <time />
                        </sub>
                        <const value="1.3254756758003707" />
                      </sub>
                      <sub>
                        <mul>
                          <add>
                            <const value="1.6868089843251737" />
                            <pi />
                          </add>
                          <add>
                            <cos>
                              <mul>
                                <segment_id />
                                <segment_id />
                              </mul>
                            </cos>
                            <add>
                              <const value="0.42005291921744803" />
                              <sin>
                                <const value="1.0304061411824577" />
                              </sin>
                            </add>
                          </add>
                        </mul>
                        <div>
                          <add>
                            <sin>
                              <const value="1.3600646701092924" />
                            </sin>
                            <add>
                              <segment_id />
                              <time />
                            </add>
                          </add>
                          <sin>
                            <div>
                              <pi />
                              <lrf />
                            </div>
                          </sin>
                        </div>
                      </sub>
                    </div>
                    <sin>
                      <const value="1.0304061411824577" />
                    </sin>
                  </add>
                </add>
              </mul>
              <div>
                <add>
                  <sin>
                    <const value="1.3600646701092924" />
                  </sin>
                  <add>
                    <time />
                    <pi />
                  </add>
                </add>
                <sin>
                  <add>
                    <time />
                    <pi />
                  </add>
                </sin>
              </div>
            </sub>
          </div>
          <mul>
            <lrf />
            <div>
              <cos>
                <segment_id />
              </cos>
              <mul>
                <add>
                  <cos>
                    <mul>
                      <time />
                      <lrf />
                    </mul>
                  </cos>
                  <segment_id />
                </add>
                <mul>
                  <div>
                    <cos>
                      <div>
                        <pi />
                        <cos>
                          <lrf />
                        </cos>
                      </div>
                    </cos>
                    <div>
                      <sin>
                        <lrf />
                      </sin>
                      <mul>
                        <mul>
                          <add>
                            <mul>
                              <segment_id />
                              <lrf />
                            </mul>
                            <lrf />
                          </add>
                          <div>
                            <add>
                              <div>
                                <segment_id />
                                <lrf />
                              </div>
                              <mul>
                                <sin>
                                  <time />
                                </sin>
                                <sub>
                                  <time />
                                  <cos>
                                    <time />
                                  </cos>
                                </sub>
                              </mul>
                            </add>
                            <sub>
                              <div>
                                <cos>
                                  <segment_id />
                                </cos>
                                <sub>
                                  <lrf />
                                  <lrf />
                                </sub>
                              </div>
                              <cos>
                                <add>
                                  <time />
                                  <pi />
                                </add>
                              </cos>
                            </sub>
                          </div>
                        </mul>
                        <cos>
                          <time />
                        </cos>
                      </mul>
                    </div>
                  </div>
                  <sub>
                    <div>
                      <cos>
                        <segment_id />
                      </cos>
                      <div>
                        <segment_id />
                        <segment_id />
                      </div>
                    </div>
                    <cos>
                      <sub>
                        <pi />
                        <segment_id />
                      </sub>
                    </cos>
                  </sub>
                </mul>
              </mul>
            </div>
          </mul>
        </add>
      </horizontal>
      <vertical>
        <cos>
          <sub>
            <sin>
              <lrf />
            </sin>
            <sub>
              <time />
              <const value="0.5761732039060616" />
            </sub>
          </sub>
        </cos>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="6" fitness="48.15065082264786" generation="36" index="28" scene="corridor" terrain="smooth" map_seed="1" trial_seeds="4034593902491441282">
    <genome version="2">
      <lrf orientation="241" range="148" threshold="220" />
      <horizontal>
        <add>
          <div>
            <sub>
              <sin>
                <add>
                  <pi />
                  <const value="0.6066989477242639" />
                </add>
              </sin>
              <const value="1.3254756758003707" />
            </sub>
            <sub>
              <mul>
                <sin>
                  <sub>
                    <time />
                    <time />
                  </sub>
                </sin>
                <add>
                  <cos>
                    <pi />
                  </cos>
                  <add>
                    <div>
                      <sub>
                        <sub>
                          <time />
                          <time />
                        </sub>
                        <const value="1.3254756758003707" />
                      </sub>
                      <sub>
                        <mul>
                          <add>
                            <add>
                              <cos>
                                <pi />
                              </cos>
                              <add>
                                <div>
                                  <sub>
                                    <sub>
                                      <time />
                                      <time />
                                    </sub>
                                    <const value="1.3254756758003707" />
                                  </sub>
                                  <sub>
                                    <mul>
                                      <add>
                                        <const value="1.6868089843251737" />
                                        <pi />
                                      </add>
                                      <add>
                                        <cos>
                                          <pi />
                                        </cos>
                                        <add>
                                          <const value="0.42005291921744803" />
                                          <sin>
                                            <const value="1.0304061411824577" />
                                          </sin>
                                        </add>
                                      </add>
                                    </mul>
                                    <div>
                                      <div>
                                        <sub>
                                          <time />
                                          <time />
                                        </sub>
                                        <sub>
                                          <time />
                                          <time />
                                        </sub>
                                      </div>
                                      <sin>
                                        <add>
                                          <time />
                                          <pi />
                                        </add>
                                      </sin>
                                    </div>
                                  </sub>
                                </div>
                                <sin>
                                  <sin>
                                    <add>
                                      <pi />
                                      <const value="0.6066989477242639" />
                                    </add>
                                  </sin>
                                </sin>
                              </add>
                            </add>
                            <pi />
                          </add>
                          <add>
                            <cos>
                              <pi />
                            </cos>
                            <add>
                              <const value="0.42005291921744803" />
                              <sin>
                                <const value="1.0304061411824577" />
                              </sin>
                            </add>
                          </add>
                        </mul>
                        <div>
                          <add>
                            <sin>
                              <const value="1.3600646701092924" />
                            </sin>
                            <add>
                              <segment_id />
                              <time />
                            </add>
                          </add>
                          <sin>
                            <add>
                              <time />
                              <pi />
                            </add>
                          </sin>
                        </div>
                      </sub>
                    </div>
                    <sin>
                      <const value="1.0304061411824577" />
                    </sin>
                  </add>
                </add>
              </mul>
              <div>
                <add>
                  <sin>
                    <const value="1.3600646701092924" />
                  </sin>
                  <add>
                    <time />
                    <pi />
                  </add>
                </add>
                <sin>
                  <add>
                    <time />
                    <pi />
                  </add>
                </sin>
              </div>
            </sub>
          </div>
          <mul>
            <lrf />
            <div>
              <add>
                <const value="1.8395005821543255" />
                <time />
              </add>
              <sub>
                <div>
                  <cos>
                    <mul>
                      <lrf />
                      <segment_id />
                    </mul>
                  </cos>
                  <segment_id />
                </div>
                <div>
                  <add>
                    <add>
                      <div>
                        <sub>
                          <sin>
                            <add>
                              <pi />
                              <const value="0.6066989477242639" />
                            </add>
                          </sin>
                          <const value="1.3254756758003707" />
                        </sub>
                        <sub>
                          <mul>
                            <sin>
                              <sub>
                                <time />
                                <sin>
                                  <const value="1.3600646701092924" />
                                </sin>
                              </sub>
                            </sin>
                            <add>
                              <cos>
                                <pi />
                              </cos>
                              <add>
                                <div>
                                  <sub>
                                    <sub>
                                      <time />
                                      <time />
                                    </sub>
                                    <const value="1.3254756758003707" />
                                  </sub>
                                  <sub>
                                    <mul>
                                      <add>
                                        <const value="1.6868089843251737" />
                                        <pi />
                                      </add>
                                      <add>
                                        <cos>
                                          <pi />
                                        </cos>
                                        <mul>
                                          <segment_id />
                                          <lrf />
                                        </mul>
                                      </add>
                                    </mul>
                                    <div>
                                      <add>
                                        <sin>
                                          <const value="1.3600646701092924" />
                                        </sin>
                                        <add>
                                          <segment_id />
                                          <time />
                                        </add>
                                      </add>
                                      <sin>
                                        <add>
                                          <time />
                                          <pi />
                                        </add>
                                      </sin>
                                    </div>
                                  </sub>
                                </div>
                                <sin>
                                  <const value="1.0304061411824577" />
                                </sin>
                              </add>
                            </add>
                          </mul>
                          <div>
                            <add>
                              <sin>
                                <const value="1.3600646701092924" />
                              </sin>
                              <mul>
                                <sin>
                                  <sub>
                                    <time />
                                    <sin>
                                      <const value="1.3600646701092924" />
                                    </sin>
                                  </sub>
                                </sin>
                                <add>
                                  <cos>
                                    <pi />
                                  </cos>
                                  <add>
                                    <div>
                                      <sub>
                                        <sub>
                                          <time />
                                          <time />
                                        </sub>
                                        <const value="1.3254756758003707" />
                                      </sub>
                                      <sub>
                                        <mul>
                                          <cos>
                                            <time />
                                          </cos>
                                          <sin>
                                            <time />
                                          </sin>
                                        </mul>
                                        <div>
                                          <add>
                                            <sin>
                                              <const value="1.3600646701092924" />
                                            </sin>
                                            <add>
                                              <segment_id />
                                              <time />
                                            </add>
                                          </add>
                                          <sin>
                                            <add>
                                              <time />
                                              <pi />
                                            </add>
                                          </sin>
                                        </div>
                                      </sub>
                                    </div>
                                    <sin>
                                      <const value="1.0304061411824577" />
                                    </sin>
                                  </add>
                                </add>
                              </mul>
                            </add>
                            <sin>
                              <add>
                                <time />
                                <pi />
                              </add>
                            </sin>
                          </div>
                        </sub>
                      </div>
                      <sin>
                        <add>
                          <time />
                          <pi />
                        </add>
                      </sin>
                    </add>
                    <sub>
                      <div>
                        <add>
                          <sin>
                            <const value="1.3600646701092924" />
                          </sin>
                          <add>
                            <segment_id />
                            <time />
                          </add>
                        </add>
                        <sin>
                          <add>
                            <time />
                            <pi />
                          </add>
                        </sin>
                      </div>
                      <sub>
                        <sub>
                          <mul>
                            <mul>
                              <segment_id />
                              <segment_id />
                            </mul>
                            <segment_id />
                          </mul>
                          <add>
                            <add>
                              <div>
                                <time />
                                <const value="1.6795218496014845" />
                              </div>
                              <mul>
                                <sin>
                                  <const value="0.34271332690940604" />
                                </sin>
                                <mul>
                                  <segment_id />
                                  <sin>
                                    <mul>
                                      <div>
                                        <sub>
                                          <segment_id />
                                          <const value="0.6014061188600601" />
                                        </sub>
                                        <lrf />
                                      </div>
                                      <sub>
                                        <lrf />
                                        <lrf />
                                      </sub>
                                    </mul>
                                  </sin>
                                </mul>
                              </mul>
                            </add>
                            <add>
                              <mul>
                                <cos>
                                  <segment_id />
                                </cos>
                                <sub>
                                  <const value="1.9572887137260926" />
                                  <pi />
                                </sub>
                              </mul>
                              <cos>
                                <div>
                                  <segment_id />
                                  <time />
                                </div>
                              </cos>
                            </add>
                          </add>
                        </sub>
                        <cos>
                          <pi />
                        </cos>
                      </sub>
                    </sub>
                  </add>
                  <add>
                    <add>
                      <mul>
                        <segment_id />
                        <lrf />
                      </mul>
                      <lrf />
                    </add>
                    <cos>
                      <sub>
                        <segment_id />
                        <segment_id />
                      </sub>
                    </cos>
                  </add>
                </div>
              </sub>
            </div>
          </mul>
        </add>
      </horizontal>
      <vertical>
        <sub>
          <sin>
            <div>
              <sin>
                <mul>
                  <cos>
                    <time />
                  </cos>
                  <div>
                    <const value="1.1512086795607401" />
                    <time />
                  </div>
                </mul>
              </sin>
              <cos>
                <cos>
                  <mul>
                    <cos>
                      <time />
                    </cos>
                    <div>
                      <const value="1.1512086795607401" />
                      <time />
                    </div>
                  </mul>
                </cos>
              </cos>
            </div>
          </sin>
          <mul>
            <lrf />
            <div>
              <sin>
                <time />
              </sin>
              <mul>
                <lrf />
                <time />
              </mul>
            </div>
          </mul>
        </sub>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="7" fitness="48.15065082264786" generation="36" index="60" scene="corridor" terrain="smooth" map_seed="1" trial_seeds="4034593902491441282">
    <genome version="2">
      <lrf orientation="241" range="188" threshold="205" />
      <horizontal>
        <add>
          <div>
            <sub>
              <sin>
                <add>
                  <pi />
                  <const value="0.6066989477242639" />
                </add>
              </sin>
              <const value="1.3254756758003707" />
            </sub>
            <sub>
              <mul>
                <sin>
                  <sub>
                    <time />
                    <time />
                  </sub>
                </sin>
                <add>
                  <cos>
                    <pi />
                  </cos>
                  <add>
                    <div>
                      <sub>
                        <sub>
                          <time />
                          <time />
                        </sub>
                        <const value="1.3254756758003707" />
                      </sub>
                      <sub>
                        <mul>
                          <add>
                            <add>
                              <cos>
                                <pi />
                              </cos>
                              <add>
                                <div>
                                  <sub>
                                    <sub>
                                      <time />
                                      <time />
                                    </sub>
                                    <const value="1.3254756758003707" />
                                  </sub>
                                  <sub>
                                    <mul>
                                      <add>
                                        <const value="1.6868089843251737" />
                                        <pi />
                                      </add>
                                      <add>
                                        <cos>
                                          <pi />
                                        </cos>
                                        <add>
                                          <const value="0.42005291921744803" />
                                          <sin>
                                            <const value="1.0304061411824577" />
                                          </sin>
                                        </add>
                                      </add>
                                    </mul>
                                    <div>
                                      <div>
                                        <sub>
                                          <time />
                                          <time />
                                        </sub>
                                        <sub>
                                          <time />
                                          <time />
                                        </sub>
                                      </div>
                                      <sin>
                                        <add>
                                          <time />
                                          <pi />
                                        </add>
                                      </sin>
                                    </div>
                                  </sub>
                                </div>
                                <sin>
                                  <sin>
                                    <add>
                                      <pi />
                                      <const value="0.6066989477242639" />
                                    </add>
                                  </sin>
                                </sin>
                              </add>
                            </add>
                            <pi />
                          </add>
                          <add>
                            <cos>
                              <pi />
                            </cos>
                            <add>
                              <const value="0.42005291921744803" />
                              <sin>
                                <const value="1.0304061411824577" />
                              </sin>
                            </add>
                          </add>
                        </mul>
                        <div>
                          <add>
                            <sin>
                              <const value="1.3600646701092924" />
                            </sin>
                            <add>
                              <segment_id />
                              <time />
                            </add>
                          </add>
                          <sin>
                            <add>
                              <time />
                              <pi />
                            </add>
                          </sin>
                        </div>
                      </sub>
                    </div>
                    <sin>
                      <const value="1.0304061411824577" />
                    </sin>
                  </add>
                </add>
              </mul>
              <div>
                <add>
                  <sin>
                    <const value="1.3600646701092924" />
                  </sin>
                  <add>
                    <time />
                    <pi />
                  </add>
                </add>
                <sin>
                  <add>
                    <time />
                    <pi />
                  </add>
                </sin>
              </div>
            </sub>
          </div>
          <mul>
            <lrf />
            <div>
              <add>
                <const value="1.8395005821543255" />
                <time />
              </add>
              <sub>
                <div>
                  <cos>
                    <mul>
                      <lrf />
                      <segment_id />
                    </mul>
                  </cos>
                  <segment_id />
                </div>
                <div>
                  <add>
                    <add>
                      <div>
                        <sub>
                          <sin>
                            <add>
                              <pi />
                              <const value="0.6066989477242639" />
                            </add>
                          </sin>
                          <const value="1.3254756758003707" />
                        </sub>
                        <sub>
                          <mul>
                            <sin>
                              <sub>
                                <time />
                                <sin>
                                  <const value="1.3600646701092924" />
                                </sin>
                              </sub>
                            </sin>
                            <add>
                              <cos>
                                <pi />
                              </cos>
                              <add>
                                <div>
                                  <sub>
                                    <sub>
                                      <time />
                                      <time />
                                    </sub>
                                    <const value="1.3254756758003707" />
                                  </sub>
                                  <sub>
                                    <mul>
                                      <add>
                                        <const value="1.6868089843251737" />
                                        <pi />
                                      </add>
                                      <add>
                                        <cos>
                                          <pi />
                                        </cos>
                                        <mul>
                                          <segment_id />
                                          <lrf />
                                        </mul>
                                      </add>
                                    </mul>
                                    <div>
                                      <add>
                                        <sin>
                                          <const value="1.3600646701092924" />
                                        </sin>
                                        <add>
                                          <segment_id />
                                          <time />
                                        </add>
                                      </add>
                                      <sin>
                                        <add>
                                          <time />
                                          <pi />
                                        </add>
                                      </sin>
                                    </div>
                                  </sub>
                                </div>
                                <sin>
                                  <const value="1.0304061411824577" />
                                </sin>
                              </add>
                            </add>
                          </mul>
                          <div>
                            <add>
                              <sin>
                                <const value="1.3600646701092924" />
                              </sin>
                              <mul>
                                <sin>
                                  <sub>
                                    <time />
                                    <sin>
                                      <const value="1.3600646701092924" />
                                    </sin>
                                  </sub>
                                </sin>
                                <add>
                                  <cos>
                                    <pi />
                                  </cos>
                                  <add>
                                    <div>
                                      <sub>
                                        <sub>
                                          <time />
                                          <time />
                                        </sub>
                                        <const value="1.3254756758003707" />
                                      </sub>
                                      <sub>
                                        <mul>
                                          <cos>
                                            <time />
                                          </cos>
                                          <sin>
                                            <time />
                                          </sin>
                                        </mul>
                                        <div>
                                          <add>
                                            <sin>
                                              <const value="1.3600646701092924" />
                                            </sin>
                                            <add>
                                              <segment_id />
                                              <time />
                                            </add>
                                          </add>
                                          <sin>
                                            <add>
                                              <time />
                                              <pi />
                                            </add>
                                          </sin>
                                        </div>
                                      </sub>
                                    </div>
                                    <sin>
                                      <const value="1.0304061411824577" />
                                    </sin>
                                  </add>
                                </add>
                              </mul>
                            </add>
                            <sin>
                              <add>
                                <time />
                                <pi />
                              </add>
                            </sin>
                          </div>
                        </sub>
                      </div>
                      <sin>
                        <add>
                          <time />
                          <pi />
                        </add>
                      </sin>
                    </add>
                    <sub>
                      <div>
                        <add>
                          <sin>
                            <const value="1.3600646701092924" />
                          </sin>
                          <add>
                            <segment_id />
                            <time />
                          </add>
                        </add>
                        <sin>
                          <add>
                            <time />
                            <pi />
                          </add>
                        </sin>
                      </div>
                      <sub>
                        <sub>
                          <mul>
                            <mul>
                              <segment_id />
                              <segment_id />
                            </mul>
                            <segment_id />
                          </mul>
                          <add>
                            <add>
                              <div>
                                <time />
                                <const value="1.6795218496014845" />
                              </div>
                              <mul>
                                <sin>
                                  <const value="0.34271332690940604" />
                                </sin>
                                <mul>
                                  <segment_id />
                                  <sin>
                                    <mul>
                                      <div>
                                        <sub>
                                          <segment_id />
                                          <const value="0.6014061188600601" />
                                        </sub>
                                        <lrf />
                                      </div>
                                      <sub>
                                        <lrf />
                                        <lrf />
                                      </sub>
                                    </mul>
                                  </sin>
                                </mul>
                              </mul>
                            </add>
                            <add>
                              <mul>
                                <cos>
                                  <segment_id />
                                </cos>
                                <sub>
                                  <const value="1.9572887137260926" />
                                  <pi />
                                </sub>
                              </mul>
                              <cos>
                                <div>
                                  <segment_id />
                                  <time />
                                </div>
                              </cos>
                            </add>
                          </add>
                        </sub>
                        <cos>
                          <pi />
                        </cos>
                      </sub>
                    </sub>
                  </add>
                  <add>
                    <add>
                      <mul>
                        <segment_id />
                        <lrf />
                      </mul>
                      <lrf />
                    </add>
                    <cos>
                      <sub>
                        <segment_id />
                        <segment_id />
                      </sub>
                    </cos>
                  </add>
                </div>
              </sub>
            </div>
          </mul>
        </add>
      </horizontal>
      <vertical>
        <sub>
          <sin>
            <div>
              <sin>
                <mul>
                  <cos>
                    <time />
                  </cos>
                  <div>
                    <const value="1.1512086795607401" />
                    <time />
                  </div>
                </mul>
              </sin>
              <cos>
                <cos>
                  <mul>
                    <cos>
                      <time />
                    </cos>
                    <div>
                      <const value="1.1512086795607401" />
                      <time />
                    </div>
                  </mul>
                </cos>
              </cos>
            </div>
          </sin>
          <mul>
            <lrf />
            <lrf />
          </mul>
        </sub>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="8" fitness="48.15065082264786" generation="36" index="83" scene="corridor" terrain="smooth" map_seed="1" trial_seeds="4034593902491441282">
    <genome version="2">
      <lrf orientation="241" range="148" threshold="220" />
      <horizontal>
        <add>
          <div>
            <sub>
              <sin>
                <add>
                  <pi />
                  <const value="0.6066989477242639" />
                </add>
              </sin>
              <const value="1.3254756758003707" />
            </sub>
            <sub>
              <mul>
                <sin>
                  <sub>
                    <time />
                    <time />
                  </sub>
                </sin>
                <add>
                  <cos>
                    <pi />
                  </cos>
                  <add>
                    <div>
                      <sub>
                        <sub>
                          <time />
                          <time />
                        </sub>
                        <const value="1.3254756758003707" />
                      </sub>
                      <sub>
                        <mul>
                          <add>
                            <add>
                              <cos>
                                <pi />
                              </cos>
                              <add>
                                <div>
                                  <sub>
                                    <sub>
                                      <time />
                                      <time />
                                    </sub>
                                    <const value="1.3254756758003707" />
                                  </sub>
                                  <sub>
                                    <mul>
                                      <add>
                                        <const value="1.6868089843251737" />
                                        <pi />
                                      </add>
                                      <add>
                                        <cos>
                                          <pi />
                                        </cos>
                                        <add>
                                          <const value="0.42005291921744803" />
                                          <sin>
                                            <const value="1.0304061411824577" />
                                          </sin>
                                        </add>
                                      </add>
                                    </mul>
                                    <div>
                                      <div>
                                        <sub>
                                          <time />
                                          <time />
                                        </sub>
                                        <sub>
                                          <time />
                                          <time />
                                        </sub>
                                      </div>
                                      <sin>
                                        <add>
                                          <time />
                                          <pi />
                                        </add>
                                      </sin>
                                    </div>
                                  </sub>
                                </div>
                                <sin>
                                  <sin>
                                    <add>
                                      <pi />
                                      <const value="0.6066989477242639" />
                                    </add>
                                  </sin>
                                </sin>
                              </add>
                            </add>
                            <pi />
                          </add>
                          <add>
                            <cos>
                              <pi />
                            </cos>
                            <add>
                              <const value="0.42005291921744803" />
                              <sin>
                                <const value="1.0304061411824577" />
                              </sin>
                            </add>
                          </add>
                        </mul>
                        <div>
                          <add>
                            <sin>
                              <const value="1.3600646701092924" />
                            </sin>
                            <add>
                              <segment_id />
                              <time />
                            </add>
                          </add>
                          <sin>
                            <add>
                              <time />
                              <pi />
                            </add>
                          </sin>
                        </div>
                      </sub>
                    </div>
                    <sin>
                      <const value="1.0304061411824577" />
                    </sin>
                  </add>
                </add>
              </mul>
              <div>
                <add>
                  <sin>
                    <const value="1.3600646701092924" />
                  </sin>
                  <add>
                    <time />
                    <pi />
                  </add>
                </add>
                <sin>
                  <add>
                    <time />
                    <pi />
                  </add>
                </sin>
              </div>
            </sub>
          </div>
          <mul>
            <lrf />
            <div>
              <add>
                <const value="1.8395005821543255" />
                <time />
              </add>
              <sub>
                <div>
                  <cos>
                    <mul>
                      <lrf />
                      <segment_id />
                    </mul>
                  </cos>
                  <segment_id />
                </div>
                <div>
                  <add>
                    <add>
                      <add>
                        <div>
                          <sub>
                            <sub>
                              <time />
                              <time />
                            </sub>
                            <const value="1.3254756758003707" />
                          </sub>
                          <sub>
                            <mul>
                              <add>
                                <const value="1.6868089843251737" />
                                <pi />
                              </add>
                              <add>
                                <cos>
                                  <pi />
                                </cos>
                                <sin>
                                  <time />
                                </sin>
                              </add>
                            </mul>
                            <div>
                              <div>
                                <sub>
                                  <time />
                                  <time />
                                </sub>
                                <sub>
                                  <time />
                                  <time />
                                </sub>
                              </div>
                              <sin>
                                <add>
                                  <mul>
                                    <time />
                                    <div>
                                      <lrf />
                                      <time />
                                    </div>
                                  </mul>
                                  <lrf />
                                </add>
                              </sin>
                            </div>
                          </sub>
                        </div>
                        <sin>
                          <sin>
                            <add>
                              <pi />
                              <const value="0.6066989477242639" />
                            </add>
                          </sin>
                        </sin>
                      </add>
                      <sin>
                        <add>
                          <time />
                          <pi />
                        </add>
                      </sin>
                    </add>
                    <sub>
                      <div>
                        <add>
                          <sin>
                            <const value="1.3600646701092924" />
                          </sin>
                          <add>
                            <segment_id />
                            <time />
                          </add>
                        </add>
                        <sin>
                          <add>
                            <time />
                            <pi />
                          </add>
                        </sin>
                      </div>
                      <sub>
                        <sub>
                          <mul>
                            <mul>
                              <segment_id />
                              <segment_id />
                            </mul>
                            <segment_id />
                          </mul>
                          <add>
                            <add>
                              <div>
                                <time />
                                <const value="1.6795218496014845" />
                              </div>
                              <mul>
                                <sin>
                                  <const value="0.34271332690940604" />
                                </sin>
                                <mul>
                                  <segment_id />
                                  <sin>
                                    <mul>
                                      <div>
                                        <sub>
                                          <segment_id />
                                          <const value="0.6014061188600601" />
                                        </sub>
                                        <lrf />
                                      </div>
                                      <sub>
                                        <lrf />
                                        <lrf />
                                      </sub>
                                    </mul>
                                  </sin>
                                </mul>
                              </mul>
                            </add>
                            <add>
                              <mul>
                                <cos>
                                  <segment_id />
                                </cos>
                                <sub>
                                  <const value="1.9572887137260926" />
                                  <pi />
                                </sub>
                              </mul>
                              <cos>
                                <div>
                                  <segment_id />
                                  <time />
                                </div>
                              </cos>
                            </add>
                          </add>
                        </sub>
                        <cos>
                          <pi />
                        </cos>
                      </sub>
                    </sub>
                  </add>
                  <add>
                    <add>
                      <mul>
                        <segment_id />
                        <lrf />
                      </mul>
                      <lrf />
                    </add>
                    <cos>
                      <sub>
                        <segment_id />
                        <segment_id />
                      </sub>
                    </cos>
                  </add>
                </div>
              </sub>
            </div>
          </mul>
        </add>
      </horizontal>
      <vertical>
        <sub>
          <sin>
            <div>
              <sin>
                <mul>
                  <cos>
                    <time />
                  </cos>
                  <div>
                    <const value="1.1512086795607401" />
                    <time />
                  </div>
                </mul>
              </sin>
              <cos>
                <cos>
                  <mul>
                    <cos>
                      <time />
                    </cos>
                    <div>
                      <const value="1.1512086795607401" />
                      <time />
                    </div>
                  </mul>
                </cos>
              </cos>
            </div>
          </sin>
          <mul>
            <lrf />
            <div>
              <sin>
                <time />
              </sin>
              <mul>
                <div>
                  <const value="1.1512086795607401" />
                  <time />
                </div>
                <sin>
                  <adf />
                </sin>
              </mul>
            </div>
          </mul>
        </sub>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="9" fitness="48.15065082264786" generation="36" index="110" scene="corridor" terrain="smooth" map_seed="1" trial_seeds="4034593902491441282">
    <genome version="2">
      <lrf orientation="241" range="188" threshold="205" />
      <horizontal>
        <add>
          <div>
            <sub>
              <sin>
                <add>
                  <pi />
                  <const value="0.6066989477242639" />
                </add>
              </sin>
              <const value="1.3254756758003707" />
            </sub>
            <sub>
              <mul>
                <sin>
                  <sub>
                    <time />
                    <time />
                  </sub>
                </sin>
                <add>
                  <cos>
                    <pi />
                  </cos>
                  <add>
                    <div>
                      <sub>
                        <sub>
                          <time />
                          <time />
                        </sub>
                        <const value="1.3254756758003707" />
                      </sub>
                      <sub>
                        <mul>
                          <add>
                            <add>
                              <cos>
                                <pi />
                              </cos>
                              <add>
                                <div>
                                  <sub>
                                    <sub>
                                      <time />
                                      <time />
                                    </sub>
                                    <const value="1.3254756758003707" />
                                  </sub>
                                  <sub>
                                    <mul>
                                      <add>
                                        <const value="1.6868089843251737" />
                                        <pi />
                                      </add>
                                      <add>
                                        <cos>
                                          <pi />
                                        </cos>
                                        <add>
                                          <const value="0.42005291921744803" />
                                          <sin>
                                            <const value="1.0304061411824577" />
                                          </sin>
                                        </add>
                                      </add>
                                    </mul>
                                    <div>
                                      <div>
                                        <sub>
                                          <time />
                                          <time />
                                        </sub>
                                        <sub>
                                          <time />
                                          <time />
                                        </sub>
                                      </div>
                                      <sin>
                                        <add>
                                          <time />
                                          <pi />
                                        </add>
                                      </sin>
                                    </div>
                                  </sub>
                                </div>
                                <sin>
                                  <sin>
                                    <add>
                                      <pi />
                                      <const value="0.6066989477242639" />
                                    </add>
                                  </sin>
                                </sin>
                              </add>
                            </add>
                            <pi />
                          </add>
                          <add>
                            <cos>
                              <pi />
                            </cos>
                            <add>
                              <const value="0.42005291921744803" />
                              <sin>
                                <const value="1.0304061411824577" />
                              </sin>
                            </add>
                          </add>
                        </mul>
                        <div>
                          <add>
                            <sin>
                              <const value="1.3600646701092924" />
                            </sin>
                            <add>
                              <segment_id />
                              <time />
                            </add>
                          </add>
                          <sin>
                            <add>
                              <time />
                              <pi />
                            </add>
                          </sin>
                        </div>
                      </sub>
                    </div>
                    <sin>
                      <const value="1.0304061411824577" />
                    </sin>
                  </add>
                </add>
              </mul>
              <div>
                <add>
                  <sin>
                    <const value="1.3600646701092924" />
                  </sin>
                  <add>
                    <time />
                    <pi />
                  </add>
                </add>
                <sin>
                  <add>
                    <time />
                    <pi />
                  </add>
                </sin>
              </div>
            </sub>
          </div>
          <mul>
            <lrf />
            <div>
              <add>
                <const value="1.8395005821543255" />
                <time />
              </add>
              <sub>
                <div>
                  <cos>
                    <mul>
                      <lrf />
                      <segment_id />
                    </mul>
                  </cos>
                  <segment_id />
                </div>
                <div>
                  <add>
                    <add>
                      <div>
                        <sub>
                          <sin>
                            <add>
                              <pi />
                              <const value="0.6066989477242639" />
                            </add>
                          </sin>
                          <const value="1.3254756758003707" />
                        </sub>
                        <sub>
                          <mul>
                            <sin>
                              <sub>
                                <time />
                                <sin>
                                  <const value="1.3600646701092924" />
                                </sin>
                              </sub>
                            </sin>
                            <add>
                              <cos>
                                <pi />
                              </cos>
                              <add>
                                <div>
                                  <sub>
                                    <sub>
                                      <time />
                                      <time />
                                    </sub>
                                    <const value="1.3254756758003707" />
                                  </sub>
                                  <sub>
                                    <mul>
                                      <add>
                                        <const value="1.6868089843251737" />
                                        <pi />
                                      </add>
                                      <add>
                                        <cos>
                                          <pi />
                                        </cos>
                                        <mul>
                                          <segment_id />
                                          <lrf />
                                        </mul>
                                      </add>
                                    </mul>
                                    <div>
                                      <add>
                                        <sin>
                                          <const value="1.3600646701092924" />
                                        </sin>
                                        <add>
                                          <segment_id />
                                          <time />
                                        </add>
                                      </add>
                                      <sin>
                                        <add>
                                          <time />
                                          <pi />
                                        </add>
                                      </sin>
                                    </div>
                                  </sub>
                                </div>
                                <sin>
                                  <const value="1.0304061411824577" />
                                </sin>
                              </add>
                            </add>
                          </mul>
                          <div>
                            <add>
                              <sin>
                                <const value="1.3600646701092924" />
                              </sin>
                              <mul>
                                <sin>
                                  <sub>
                                    <time />
                                    <sin>
                                      <const value="1.3600646701092924" />
                                    </sin>
                                  </sub>
                                </sin>
                                <add>
                                  <cos>
                                    <pi />
                                  </cos>
                                  <add>
                                    <div>
                                      <sub>
                                        <sub>
                                          <time />
                                          <time />
                                        </sub>
                                        <const value="1.3254756758003707" />
                                      </sub>
                                      <sub>
                                        <mul>
                                          <cos>
                                            <time />
                                          </cos>
                                          <sin>
                                            <time />
                                          </sin>
                                        </mul>
                                        <div>
                                          <add>
                                            <sin>
                                              <const value="1.3600646701092924" />
                                            </sin>
                                            <add>
                                              <segment_id />
                                              <time />
                                            </add>
                                          </add>
                                          <sin>
                                            <add>
                                              <time />
                                              <pi />
                                            </add>
                                          </sin>
                                        </div>
                                      </sub>
                                    </div>
                                    <sin>
                                      <const value="1.0304061411824577" />
                                    </sin>
                                  </add>
                                </add>
                              </mul>
                            </add>
                            <sin>
                              <add>
                                <time />
                                <pi />
                              </add>
                            </sin>
                          </div>
                        </sub>
                      </div>
                      <sin>
                        <add>
                          <time />
                          <pi />
                        </add>
                      </sin>
                    </add>
                    <sub>
                      <div>
                        <add>
                          <sin>
                            <const value="1.3600646701092924" />
                          </sin>
                          <add>
                            <segment_id />
                            <time />
                          </add>
                        </add>
                        <sin>
                          <add>
                            <time />
                            <pi />
                          </add>
                        </sin>
                      </div>
                      <sub>
                        <sub>
                          <mul>
                            <mul>
                              <segment_id />
                              <segment_id />
                            </mul>
                            <segment_id />
                          </mul>
                          <add>
                            <add>
                              <div>
                                <time />
                                <const value="1.6795218496014845" />
                              </div>
                              <sub>
                                <time />
                                <time />
                              </sub>
                            </add>
                            <add>
                              <mul>
                                <cos>
                                  <segment_id />
                                </cos>
                                <sub>
                                  <const value="1.9572887137260926" />
                                  <pi />
                                </sub>
                              </mul>
                              <cos>
                                <div>
                                  <segment_id />
                                  <time />
                                </div>
                              </cos>
                            </add>
                          </add>
                        </sub>
                        <cos>
                          <pi />
                        </cos>
                      </sub>
                    </sub>
                  </add>
                  <add>
                    <add>
                      <mul>
                        <segment_id />
                        <lrf />
                      </mul>
                      <lrf />
                    </add>
                    <cos>
                      <sub>
                        <segment_id />
                        <segment_id />
                      </sub>
                    </cos>
                  </add>
                </div>
              </sub>
            </div>
          </mul>
        </add>
      </horizontal>
      <vertical>
        <sub>
          <sin>
            <div>
              <sin>
                <mul>
                  <cos>
                    <time />
                  </cos>
                  <div>
                    <const value="1.1512086795607401" />
                    <time />
                  </div>
                </mul>
              </sin>
              <cos>
                <cos>
                  <mul>
                    <cos>
                      <time />
                    </cos>
                    <div>
                      <const value="1.1512086795607401" />
                      <time />
                    </div>
                  </mul>
                </cos>
              </cos>
            </div>
          </sin>
          <mul>
            <lrf />
            <div>
              <sin>
                <time />
              </sin>
              <mul>
                <div>
                  <const value="1.1512086795607401" />
                  <time />
                </div>
                <sin>
                  <adf />
                </sin>
              </mul>
            </div>
          </mul>
        </sub>
      </vertical>
    </genome>
  </entry>
</hall_of_fame>
