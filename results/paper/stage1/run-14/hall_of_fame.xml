<?xml version="1.0" encoding="UTF-8"?>
<hall_of_fame version="1" size="10" aggregate="mean">
  <entry stage="1" rank="0" fitness="165.6559200842211" generation="30" index="167" scene="plain" terrain="smooth" map_seed="1" trial_seeds="11414367197100794746">
    <genome version="2">
      <lrf orientation="5" range="60" threshold="164" />
      <horizontal>
        <sub>
          <div>
            <const value="0.7510305559283019" />
            <sub>
              <div>
                <cos>
                  <div>
                    <add>
                      <time />
                      <pi />
                    </add>
                    <mul>
                      <time />
                      <pi />
                    </mul>
                  </div>
                </cos>
                <sin>
                  <add>
                    <sin>
                      <pi />
                    </sin>
                    <add>
                      <segment_id />
                      <time />
                    </add>
                  </add>
                </sin>
              </div>
              <div>
                <sin>
                  <add>
                    <pi />
                    <const value="0.6066989477242639" />
                  </add>
                </sin>
                <sin>
                  <sub>
                    <const value="1.6309501458540598" />
                    <pi />
                  </sub>
                </sin>
              </div>
            </sub>
          </div>
          <const value="1.3254756758003707" />
        </sub>
      </horizontal>
      <vertical>
        <sub>
          <div>
            <mul>
              <cos>
                <time />
              </cos>
              <div>
                <const value="1.1512086795607401" />
                <time />
              </div>
            </mul>
            <const value="0.4839029005661599" />
          </div>
          <adf />
        </sub>
      </vertical>
    </genome>
  </entry>
  <entry stage="1" rank="1" fitness="85.6307853216316" generation="37" index="151" scene="plain" terrain="smooth" map_seed="1" trial_seeds="11376646894857389952">
    <genome version="2">
      <lrf orientation="118" range="136" threshold="55" />
      <horizontal>
        <div>
          <sub>
            <sin>
              <add>
                <pi />
                <const value="0.6066989477242639" />
              </add>
            </sin>
            <sub>
              <time />
              <time />
            </sub>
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
      </vertical>
    </genome>
  </entry>
  <entry stage="1" rank="2" fitness="84.68206703497435" generation="39" index="84" scene="plain" terrain="smooth" map_seed="1" trial_seeds="1153631523769446764">
    <genome version="2">
      <lrf orientation="118" range="136" threshold="55" />
      <horizontal>
        <div>
          <sub>
            <const value="1.6309501458540598" />
            <pi />
          </sub>
          <sub>
            <sub>
              <cos>
                <div>
                  <sub>
                    <time />
                    <time />
                  </sub>
                  <mul>
                    <time />
                    <pi />
                  </mul>
                </div>
              </cos>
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
            <cos>
              <add>
                <const value="0.42005291921744803" />
                <add>
                  <time />
                  <pi />
                </add>
              </add>
            </cos>
          </sub>
        </div>
      </horizontal>
      <vertical>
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
      </vertical>
    </genome>
  </entry>
  <entry stage="1" rank="3" fitness="84.52600345829856" generation="36" index="195" scene="plain" terrain="smooth" map_seed="1" trial_seeds="13188517493857647756">
    <genome version="2">
      <lrf orientation="118" range="136" threshold="55" />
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
        <sin>
          <mul>
            <sub>
              <cos>
                <time />
              </cos>
              <adf />
            </sub>
            <div>
              <const value="1.1512086795607401" />
              <time />
            </div>
          </mul>
        </sin>
      </vertical>
    </genome>
  </entry>
  <entry stage="1" rank="4" fitness="84.21531279964552" generation="34" index="0" scene="plain" terrain="smooth" map_seed="1" trial_seeds="7129678651834554414">
    <genome version="2">
      <lrf orientation="118" range="136" threshold="55" />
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
      </vertical>
    </genome>
  </entry>
  <entry stage="1" rank="5" fitness="84.02260997620874" generation="38" index="32" scene="plain" terrain="smooth" map_seed="1" trial_seeds="4216398224516936841">
    <genome version="2">
      <lrf orientation="118" range="136" threshold="55" />
      <horizontal>
        <div>
          <sub>
            <const value="1.6309501458540598" />
            <pi />
          </sub>
          <sub>
            <sub>
              <cos>
                <div>
                  <sub>
                    <time />
                    <time />
                  </sub>
                  <mul>
                    <time />
                    <pi />
                  </mul>
                </div>
              </cos>
              <div>
                <add>
                  <div>
                    <cos>
                      <div>
                        <sub>
                          <time />
                          <time />
                        </sub>
                        <mul>
                          <time />
                          <pi />
                        </mul>
                      </div>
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
            <cos>
              <add>
                <const value="0.42005291921744803" />
                <add>
                  <time />
                  <pi />
                </add>
              </add>
            </cos>
          </sub>
        </div>
      </horizontal>
      <vertical>
        <sin>
          <sin>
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
          </sin>
        </sin>
      </vertical>
    </genome>
  </entry>
  <entry stage="1" rank="6" fitness="83.84178336118973" generation="34" index="199" scene="plain" terrain="smooth" map_seed="1" trial_seeds="7129678651834554414">
    <genome version="2">
      <lrf orientation="118" range="136" threshold="55" />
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
                          <sin>
                            <time />
                          </sin>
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
      </horizontal>
      <vertical>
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
      </vertical>
    </genome>
  </entry>
  <entry stage="1" rank="7" fitness="83.81128777955138" generation="36" index="0" scene="plain" terrain="smooth" map_seed="1" trial_seeds="13188517493857647756">
    <genome version="2">
      <lrf orientation="118" range="136" threshold="55" />
      <horizontal>
        <div>
          <div>
            <cos>
              <div>
                <sub>
                  <time />
                  <time />
                </sub>
                <sin>
                  <time />
                </sin>
              </div>
            </cos>
            <sin>
              <div>
                <div>
                  <cos>
                    <div>
                      <cos>
                        <add>
                          <time />
                          <pi />
                        </add>
                      </cos>
                      <div>
                        <add>
                          <div>
                            <cos>
                              <div>
                                <sub>
                                  <time />
                                  <time />
                                </sub>
                                <sin>
                                  <time />
                                </sin>
                              </div>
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
                    </div>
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
                <pi />
              </div>
            </sin>
          </div>
          <sub>
            <mul>
              <add>
                <pi />
                <const value="0.6066989477242639" />
              </add>
              <add>
                <cos>
                  <pi />
                </cos>
                <add>
                  <div>
                    <div>
                      <cos>
                        <div>
                          <sub>
                            <time />
                            <time />
                          </sub>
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
                        </div>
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
                    <sub>
                      <mul>
                        <add>
                          <sub>
                            <div>
                              <const value="0.7510305559283019" />
                              <add>
                                <pi />
                                <const value="0.6066989477242639" />
                              </add>
                            </div>
                            <const value="1.3254756758003707" />
                          </sub>
                          <time />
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
      </horizontal>
      <vertical>
        <sin>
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
        </sin>
      </vertical>
    </genome>
  </entry>
  <entry stage="1" rank="8" fitness="83.8003177127356" generation="39" index="162" scene="plain" terrain="smooth" map_seed="1" trial_seeds="1153631523769446764">
    <genome version="2">
      <lrf orientation="118" range="136" threshold="55" />
      <horizontal>
        <div>
          <div>
            <cos>
              <sin>
                <sin>
                  <add>
                    <time />
                    <pi />
                  </add>
                </sin>
              </sin>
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
          <sub>
            <mul>
              <sin>
                <sub>
                  <time />
                  <sub>
                    <time />
                    <const value="1.6309501458540598" />
                  </sub>
                </sub>
              </sin>
              <add>
                <add>
                  <time />
                  <pi />
                </add>
                <sub>
                  <time />
                  <time />
                </sub>
              </add>
            </mul>
            <div>
              <add>
                <add>
                  <sin>
                    <const value="1.3600646701092924" />
                  </sin>
                  <add>
                    <segment_id />
                    <time />
                  </add>
                </add>
                <add>
                  <add>
                    <time />
                    <pi />
                  </add>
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
      </horizontal>
      <vertical>
        <sin>
          <mul>
            <cos>
              <cos>
                <time />
              </cos>
            </cos>
            <mul>
              <cos>
                <time />
              </cos>
              <div>
                <const value="1.1512086795607401" />
                <time />
              </div>
            </mul>
          </mul>
        </sin>
      </vertical>
    </genome>
  </entry>
  <entry stage="1" rank="9" fitness="83.65357806996263" generation="36" index="12" scene="plain" terrain="smooth" map_seed="1" trial_seeds="13188517493857647756">
    <genome version="2">
      <lrf orientation="118" range="136" threshold="55" />
      <horizontal>
        <div>
          <sub>
            <sin>
              <add>
                <pi />
                <const value="0.6066989477242639" />
              </add>
            </sin>
            <sub>
              <time />
              <time />
            </sub>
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
      </horizontal>
      <vertical>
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
      </vertical>
    </genome>
  </entry>
</hall_of_fame>
