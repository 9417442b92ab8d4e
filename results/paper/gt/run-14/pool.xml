<?xml version="1.0" encoding="UTF-8"?>
<genomes version="2">
  <genome version="2" fitness="83.92374702834113" recorded_fitness="84.68206703497435" label="from /work/main/results/paper/stage1/run-14/pool.xml: stage 1 generation 39; fitness: mean of 1 trials on the plain, trial seeds 13279775917843569064">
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
  <genome version="2" fitness="83.52520227387856" recorded_fitness="85.6307853216316" label="from /work/main/results/paper/stage1/run-14/pool.xml: stage 1 generation 37; fitness: mean of 1 trials on the plain, trial seeds 13279775917843569064">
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
  <genome version="2" fitness="82.12893271208651" recorded_fitness="84.21531279964552" label="from /work/main/results/paper/stage1/run-14/pool.xml: stage 1 generation 34; fitness: mean of 1 trials on the plain, trial seeds 13279775917843569064">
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
  <genome version="2" fitness="81.80467525707773" recorded_fitness="84.02260997620874" label="from /work/main/results/paper/stage1/run-14/pool.xml: stage 1 generation 38; fitness: mean of 1 trials on the plain, trial seeds 13279775917843569064">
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
  <genome version="2" fitness="81.71523870049637" recorded_fitness="83.65357806996263" label="from /work/main/results/paper/stage1/run-14/pool.xml: stage 1 generation 36; fitness: mean of 1 trials on the plain, trial seeds 13279775917843569064">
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
  <genome version="2" fitness="80.13017360788396" recorded_fitness="83.8003177127356" label="from /work/main/results/paper/stage1/run-14/pool.xml: stage 1 generation 39; fitness: mean of 1 trials on the plain, trial seeds 13279775917843569064">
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
</genomes>
