<?xml version="1.0" encoding="UTF-8"?>
<genomes version="2">
  <genome version="2" fitness="31.750615204353558">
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
  <genome version="2" fitness="25.3851713467402">
    <lrf orientation="20" range="105" threshold="249" />
    <horizontal>
      <sub>
        <sin>
          <sin>
            <div>
              <sin>
                <add>
                  <const value="1.824220541724275" />
                  <time />
                </add>
              </sin>
              <mul>
                <sub>
                  <add>
                    <time />
                    <const value="0.23416666513576234" />
                  </add>
                  <add>
                    <segment_id />
                    <const value="1.1963908516703685" />
                  </add>
                </sub>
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
              </mul>
            </div>
          </sin>
        </sin>
        <add>
          <add>
            <add>
              <sin>
                <segment_id />
              </sin>
              <time />
            </add>
            <sub>
              <sin>
                <segment_id />
              </sin>
              <sub>
                <sub>
                  <time />
                  <div>
                    <div>
                      <cos>
                        <pi />
                      </cos>
                      <const value="1.7602163863944618" />
                    </div>
                    <add>
                      <const value="0.7971310754883039" />
                      <time />
                    </add>
                  </div>
                </sub>
                <add>
                  <const value="1.824220541724275" />
                  <time />
                </add>
              </sub>
            </sub>
          </add>
          <segment_id />
        </add>
      </sub>
    </horizontal>
    <vertical>
      <add>
        <cos>
          <const value="1.959589498714584" />
        </cos>
        <add>
          <sin>
            <time />
          </sin>
          <mul>
            <cos>
              <sin>
                <time />
              </sin>
            </cos>
            <cos>
              <cos>
                <cos>
                  <mul>
                    <add>
                      <segment_id />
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
              </cos>
            </cos>
          </mul>
        </add>
      </add>
    </vertical>
  </genome>
  <genome version="2" fitness="21.314312412162057">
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
                <time />
                <add>
                  <cos>
                    <mul>
                      <time />
                      <mul>
                        <sub>
                          <segment_id />
                          <adf />
                        </sub>
                        <segment_id />
                      </mul>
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
        <add>
          <cos>
            <cos>
              <add>
                <sub>
                  <mul>
                    <add>
                      <mul>
                        <const value="0.8603949499539427" />
                        <segment_id />
                      </mul>
                      <segment_id />
                    </add>
                    <mul>
                      <pi />
                      <time />
                    </mul>
                  </mul>
                  <div>
                    <adf />
                    <cos>
                      <adf />
                    </cos>
                  </div>
                </sub>
                <div>
                  <const value="0.02005608050655061" />
                  <adf />
                </div>
              </add>
            </cos>
          </cos>
          <mul>
            <mul>
              <mul>
                <sin>
                  <time />
                </sin>
                <div>
                  <segment_id />
                  <segment_id />
                </div>
              </mul>
              <mul>
                <mul>
                  <adf />
                  <adf />
                </mul>
                <add>
                  <cos>
                    <cos>
                      <adf />
                    </cos>
                  </cos>
                  <mul>
                    <mul>
                      <add>
                        <pi />
                        <time />
                      </add>
                      <cos>
                        <sin>
                          <sin>
                            <time />
                          </sin>
                        </sin>
                      </cos>
                    </mul>
                    <add>
                      <add>
                        <segment_id />
                        <segment_id />
                      </add>
                      <add>
                        <cos>
                          <mul>
                            <cos>
                              <sin>
                                <mul>
                                  <time />
                                  <segment_id />
                                </mul>
                              </sin>
                            </cos>
                            <add>
                              <mul>
                                <mul>
                                  <cos>
                                    <time />
                                  </cos>
                                  <sin>
                                    <time />
                                  </sin>
                                </mul>
                                <segment_id />
                              </mul>
                              <time />
                            </add>
                          </mul>
                        </cos>
                        <pi />
                      </add>
                    </add>
                  </mul>
                </add>
              </mul>
            </mul>
            <segment_id />
          </mul>
        </add>
      </add>
    </vertical>
  </genome>
  <genome version="2" fitness="21.237499615073382">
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
          <div>
            <time />
            <const value="1.4366238983494692" />
          </div>
        </mul>
      </add>
    </vertical>
  </genome>
  <genome version="2" fitness="20.418256521269825">
    <lrf orientation="191" range="55" threshold="169" />
    <horizontal>
      <sub>
        <add>
          <const value="1.824220541724275" />
          <time />
        </add>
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
  <genome version="2" fitness="20.263504310145347">
    <lrf orientation="191" range="55" threshold="169" />
    <horizontal>
      <sub>
        <cos>
          <sin>
            <pi />
          </sin>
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
                <cos>
                  <mul>
                    <add>
                      <segment_id />
                      <add>
                        <cos>
                          <mul>
                            <time />
                            <mul>
                              <sub>
                                <segment_id />
                                <adf />
                              </sub>
                              <segment_id />
                            </mul>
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
</genomes>
