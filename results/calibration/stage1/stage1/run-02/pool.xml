<?xml version="1.0" encoding="UTF-8"?>
<genomes version="2">
  <genome version="2" fitness="250.16553668967114">
    <lrf orientation="114" range="84" threshold="242" />
    <horizontal>
      <add>
        <sin>
          <sub>
            <time />
            <const value="1.5290495967184947" />
          </sub>
        </sin>
        <mul>
          <sub>
            <mul>
              <add>
                <mul>
                  <time />
                  <cos>
                    <const value="0.3642556015385612" />
                  </cos>
                </mul>
                <sub>
                  <div>
                    <sub>
                      <time />
                      <const value="1.5290495967184947" />
                    </sub>
                    <time />
                  </div>
                  <add>
                    <mul>
                      <add>
                        <mul>
                          <time />
                          <cos>
                            <const value="0.3642556015385612" />
                          </cos>
                        </mul>
                        <sub>
                          <div>
                            <sub>
                              <const value="0.9491357557270206" />
                              <segment_id />
                            </sub>
                            <time />
                          </div>
                          <add>
                            <mul>
                              <add>
                                <pi />
                                <pi />
                              </add>
                              <sub>
                                <segment_id />
                                <time />
                              </sub>
                            </mul>
                            <mul>
                              <sub>
                                <segment_id />
                                <time />
                              </sub>
                              <div>
                                <div>
                                  <pi />
                                  <pi />
                                </div>
                                <sin>
                                  <const value="0.387029351809961" />
                                </sin>
                              </div>
                            </mul>
                          </add>
                        </sub>
                      </add>
                      <sub>
                        <segment_id />
                        <time />
                      </sub>
                    </mul>
                    <add>
                      <add>
                        <sin>
                          <sin>
                            <mul>
                              <div>
                                <pi />
                                <pi />
                              </div>
                              <add>
                                <segment_id />
                                <time />
                              </add>
                            </mul>
                          </sin>
                        </sin>
                        <sin>
                          <const value="1.3711158796280285" />
                        </sin>
                      </add>
                      <add>
                        <segment_id />
                        <sin>
                          <time />
                        </sin>
                      </add>
                    </add>
                  </add>
                </sub>
              </add>
              <sub>
                <time />
                <const value="1.5290495967184947" />
              </sub>
            </mul>
            <sub>
              <mul>
                <sin>
                  <const value="1.3711158796280285" />
                </sin>
                <sub>
                  <time />
                  <const value="1.5290495967184947" />
                </sub>
              </mul>
              <mul>
                <mul>
                  <div>
                    <const value="1.3463787191340486" />
                    <const value="1.354303545485959" />
                  </div>
                  <segment_id />
                </mul>
                <cos>
                  <pi />
                </cos>
              </mul>
            </sub>
          </sub>
          <cos>
            <add>
              <sin>
                <cos>
                  <sin>
                    <time />
                  </sin>
                </cos>
              </sin>
              <sub>
                <time />
                <segment_id />
              </sub>
            </add>
          </cos>
        </mul>
      </add>
    </horizontal>
    <vertical>
      <add>
        <cos>
          <add>
            <cos>
              <div>
                <time />
                <mul>
                  <segment_id />
                  <pi />
                </mul>
              </div>
            </cos>
            <sin>
              <add>
                <add>
                  <segment_id />
                  <pi />
                </add>
                <const value="1.29310631449126" />
              </add>
            </sin>
          </add>
        </cos>
        <mul>
          <sub>
            <add>
              <sin>
                <const value="1.231638586573929" />
              </sin>
              <mul>
                <adf />
                <pi />
              </mul>
            </add>
            <mul>
              <time />
              <sub>
                <sin>
                  <sub>
                    <sub>
                      <sin>
                        <segment_id />
                      </sin>
                      <segment_id />
                    </sub>
                    <time />
                  </sub>
                </sin>
                <cos>
                  <cos>
                    <cos>
                      <cos>
                        <pi />
                      </cos>
                    </cos>
                  </cos>
                </cos>
              </sub>
            </mul>
          </sub>
          <sub>
            <sin>
              <sub>
                <sub>
                  <sin>
                    <segment_id />
                  </sin>
                  <segment_id />
                </sub>
                <time />
              </sub>
            </sin>
            <div>
              <mul>
                <segment_id />
                <pi />
              </mul>
              <cos>
                <pi />
              </cos>
            </div>
          </sub>
        </mul>
      </add>
    </vertical>
  </genome>
  <genome version="2" fitness="245.81583057521644">
    <lrf orientation="114" range="84" threshold="242" />
    <horizontal>
      <add>
        <sin>
          <sub>
            <mul>
              <time />
              <cos>
                <const value="0.3642556015385612" />
              </cos>
            </mul>
            <segment_id />
          </sub>
        </sin>
        <mul>
          <sub>
            <mul>
              <add>
                <mul>
                  <time />
                  <cos>
                    <const value="0.3642556015385612" />
                  </cos>
                </mul>
                <sub>
                  <div>
                    <sub>
                      <time />
                      <const value="1.5290495967184947" />
                    </sub>
                    <time />
                  </div>
                  <add>
                    <mul>
                      <add>
                        <mul>
                          <time />
                          <cos>
                            <const value="0.3642556015385612" />
                          </cos>
                        </mul>
                        <sub>
                          <div>
                            <sub>
                              <const value="0.9491357557270206" />
                              <segment_id />
                            </sub>
                            <time />
                          </div>
                          <add>
                            <mul>
                              <mul>
                                <sin>
                                  <const value="1.3711158796280285" />
                                </sin>
                                <sub>
                                  <time />
                                  <const value="1.5290495967184947" />
                                </sub>
                              </mul>
                              <sub>
                                <segment_id />
                                <time />
                              </sub>
                            </mul>
                            <mul>
                              <sub>
                                <segment_id />
                                <time />
                              </sub>
                              <div>
                                <div>
                                  <pi />
                                  <pi />
                                </div>
                                <sin>
                                  <const value="0.387029351809961" />
                                </sin>
                              </div>
                            </mul>
                          </add>
                        </sub>
                      </add>
                      <sub>
                        <segment_id />
                        <time />
                      </sub>
                    </mul>
                    <add>
                      <sin>
                        <const value="0.33563683900089525" />
                      </sin>
                      <add>
                        <segment_id />
                        <sin>
                          <time />
                        </sin>
                      </add>
                    </add>
                  </add>
                </sub>
              </add>
              <sub>
                <time />
                <const value="1.5290495967184947" />
              </sub>
            </mul>
            <sub>
              <mul>
                <sin>
                  <const value="1.3711158796280285" />
                </sin>
                <sub>
                  <time />
                  <const value="1.5290495967184947" />
                </sub>
              </mul>
              <mul>
                <mul>
                  <div>
                    <const value="1.3463787191340486" />
                    <const value="1.354303545485959" />
                  </div>
                  <segment_id />
                </mul>
                <cos>
                  <pi />
                </cos>
              </mul>
            </sub>
          </sub>
          <cos>
            <add>
              <sin>
                <cos>
                  <sin>
                    <time />
                  </sin>
                </cos>
              </sin>
              <sub>
                <time />
                <segment_id />
              </sub>
            </add>
          </cos>
        </mul>
      </add>
    </horizontal>
    <vertical>
      <add>
        <cos>
          <add>
            <cos>
              <div>
                <time />
                <mul>
                  <segment_id />
                  <pi />
                </mul>
              </div>
            </cos>
            <sin>
              <add>
                <add>
                  <segment_id />
                  <pi />
                </add>
                <const value="1.29310631449126" />
              </add>
            </sin>
          </add>
        </cos>
        <mul>
          <sub>
            <add>
              <sin>
                <const value="1.231638586573929" />
              </sin>
              <mul>
                <adf />
                <pi />
              </mul>
            </add>
            <mul>
              <time />
              <cos>
                <adf />
              </cos>
            </mul>
          </sub>
          <sub>
            <sin>
              <sub>
                <sub>
                  <mul>
                    <adf />
                    <pi />
                  </mul>
                  <segment_id />
                </sub>
                <time />
              </sub>
            </sin>
            <div>
              <mul>
                <segment_id />
                <pi />
              </mul>
              <cos>
                <pi />
              </cos>
            </div>
          </sub>
        </mul>
      </add>
    </vertical>
  </genome>
  <genome version="2" fitness="214.49627291497387">
    <lrf orientation="114" range="84" threshold="242" />
    <horizontal>
      <add>
        <sin>
          <sub>
            <mul>
              <time />
              <cos>
                <const value="0.3642556015385612" />
              </cos>
            </mul>
            <segment_id />
          </sub>
        </sin>
        <mul>
          <sub>
            <mul>
              <add>
                <mul>
                  <time />
                  <cos>
                    <const value="0.3642556015385612" />
                  </cos>
                </mul>
                <sub>
                  <div>
                    <sub>
                      <time />
                      <const value="1.5290495967184947" />
                    </sub>
                    <time />
                  </div>
                  <add>
                    <mul>
                      <add>
                        <mul>
                          <time />
                          <cos>
                            <const value="0.3642556015385612" />
                          </cos>
                        </mul>
                        <sub>
                          <div>
                            <sub>
                              <const value="0.9491357557270206" />
                              <segment_id />
                            </sub>
                            <time />
                          </div>
                          <add>
                            <mul>
                              <mul>
                                <sin>
                                  <mul>
                                    <sin>
                                      <pi />
                                    </sin>
                                    <segment_id />
                                  </mul>
                                </sin>
                                <sub>
                                  <time />
                                  <const value="1.5290495967184947" />
                                </sub>
                              </mul>
                              <sub>
                                <segment_id />
                                <time />
                              </sub>
                            </mul>
                            <mul>
                              <sub>
                                <segment_id />
                                <time />
                              </sub>
                              <div>
                                <div>
                                  <pi />
                                  <pi />
                                </div>
                                <sin>
                                  <const value="0.387029351809961" />
                                </sin>
                              </div>
                            </mul>
                          </add>
                        </sub>
                      </add>
                      <sub>
                        <segment_id />
                        <time />
                      </sub>
                    </mul>
                    <add>
                      <sin>
                        <const value="0.33563683900089525" />
                      </sin>
                      <add>
                        <segment_id />
                        <sin>
                          <time />
                        </sin>
                      </add>
                    </add>
                  </add>
                </sub>
              </add>
              <sub>
                <time />
                <const value="1.5290495967184947" />
              </sub>
            </mul>
            <sub>
              <mul>
                <sin>
                  <const value="1.3711158796280285" />
                </sin>
                <sub>
                  <time />
                  <const value="1.5290495967184947" />
                </sub>
              </mul>
              <mul>
                <mul>
                  <div>
                    <const value="1.3463787191340486" />
                    <const value="1.354303545485959" />
                  </div>
                  <segment_id />
                </mul>
                <cos>
                  <pi />
                </cos>
              </mul>
            </sub>
          </sub>
          <cos>
            <add>
              <sin>
                <cos>
                  <sin>
                    <time />
                  </sin>
                </cos>
              </sin>
              <sub>
                <time />
                <segment_id />
              </sub>
            </add>
          </cos>
        </mul>
      </add>
    </horizontal>
    <vertical>
      <add>
        <cos>
          <add>
            <cos>
              <div>
                <time />
                <mul>
                  <segment_id />
                  <pi />
                </mul>
              </div>
            </cos>
            <sin>
              <add>
                <add>
                  <segment_id />
                  <pi />
                </add>
                <const value="1.29310631449126" />
              </add>
            </sin>
          </add>
        </cos>
        <mul>
          <sub>
            <add>
              <sin>
                <const value="1.231638586573929" />
              </sin>
              <mul>
                <adf />
                <pi />
              </mul>
            </add>
            <mul>
              <time />
              <cos>
                <adf />
              </cos>
            </mul>
          </sub>
          <sub>
            <sin>
              <sub>
                <sub>
                  <sin>
                    <segment_id />
                  </sin>
                  <segment_id />
                </sub>
                <time />
              </sub>
            </sin>
            <div>
              <mul>
                <segment_id />
                <pi />
              </mul>
              <segment_id />
            </div>
          </sub>
        </mul>
      </add>
    </vertical>
  </genome>
  <genome version="2" fitness="206.83348332673359">
    <lrf orientation="114" range="84" threshold="242" />
    <horizontal>
      <add>
        <sin>
          <sub>
            <const value="0.9491357557270206" />
            <cos>
              <time />
            </cos>
          </sub>
        </sin>
        <mul>
          <sub>
            <mul>
              <add>
                <mul>
                  <time />
                  <cos>
                    <const value="0.3642556015385612" />
                  </cos>
                </mul>
                <sub>
                  <div>
                    <sin>
                      <const value="0.387029351809961" />
                    </sin>
                    <time />
                  </div>
                  <add>
                    <mul>
                      <add>
                        <mul>
                          <time />
                          <cos>
                            <const value="0.3642556015385612" />
                          </cos>
                        </mul>
                        <sub>
                          <time />
                          <add>
                            <mul>
                              <add>
                                <pi />
                                <pi />
                              </add>
                              <sub>
                                <segment_id />
                                <time />
                              </sub>
                            </mul>
                            <add>
                              <sin>
                                <cos>
                                  <sin>
                                    <time />
                                  </sin>
                                </cos>
                              </sin>
                              <sub>
                                <time />
                                <segment_id />
                              </sub>
                            </add>
                          </add>
                        </sub>
                      </add>
                      <add>
                        <time />
                        <div>
                          <cos>
                            <segment_id />
                          </cos>
                          <add>
                            <pi />
                            <const value="0.6945441630855085" />
                          </add>
                        </div>
                      </add>
                    </mul>
                    <add>
                      <sin>
                        <const value="0.33563683900089525" />
                      </sin>
                      <add>
                        <segment_id />
                        <sin>
                          <time />
                        </sin>
                      </add>
                    </add>
                  </add>
                </sub>
              </add>
              <sub>
                <time />
                <const value="1.5290495967184947" />
              </sub>
            </mul>
            <sub>
              <mul>
                <sin>
                  <const value="1.3711158796280285" />
                </sin>
                <sub>
                  <time />
                  <const value="1.5290495967184947" />
                </sub>
              </mul>
              <mul>
                <mul>
                  <div>
                    <const value="1.3463787191340486" />
                    <const value="1.354303545485959" />
                  </div>
                  <segment_id />
                </mul>
                <cos>
                  <pi />
                </cos>
              </mul>
            </sub>
          </sub>
          <cos>
            <add>
              <sin>
                <cos>
                  <sin>
                    <time />
                  </sin>
                </cos>
              </sin>
              <sub>
                <time />
                <segment_id />
              </sub>
            </add>
          </cos>
        </mul>
      </add>
    </horizontal>
    <vertical>
      <sub>
        <sub>
          <mul>
            <segment_id />
            <pi />
          </mul>
          <segment_id />
        </sub>
        <add>
          <add>
            <div>
              <time />
              <const value="0.009115852658664103" />
            </div>
            <cos>
              <pi />
            </cos>
          </add>
          <add>
            <add>
              <time />
              <segment_id />
            </add>
            <mul>
              <adf />
              <segment_id />
            </mul>
          </add>
        </add>
      </sub>
    </vertical>
  </genome>
  <genome version="2" fitness="183.36751907617167">
    <lrf orientation="114" range="84" threshold="242" />
    <horizontal>
      <add>
        <sin>
          <sin>
            <div>
              <time />
              <add>
                <segment_id />
                <pi />
              </add>
            </div>
          </sin>
        </sin>
        <mul>
          <sub>
            <mul>
              <add>
                <mul>
                  <time />
                  <cos>
                    <const value="0.3642556015385612" />
                  </cos>
                </mul>
                <sub>
                  <div>
                    <sub>
                      <time />
                      <const value="1.5290495967184947" />
                    </sub>
                    <time />
                  </div>
                  <add>
                    <mul>
                      <add>
                        <mul>
                          <time />
                          <cos>
                            <const value="0.3642556015385612" />
                          </cos>
                        </mul>
                        <sub>
                          <div>
                            <sub>
                              <const value="0.9491357557270206" />
                              <segment_id />
                            </sub>
                            <time />
                          </div>
                          <sin>
                            <cos>
                              <sin>
                                <const value="0.387029351809961" />
                              </sin>
                            </cos>
                          </sin>
                        </sub>
                      </add>
                      <sub>
                        <segment_id />
                        <time />
                      </sub>
                    </mul>
                    <add>
                      <sin>
                        <const value="0.33563683900089525" />
                      </sin>
                      <add>
                        <segment_id />
                        <sin>
                          <time />
                        </sin>
                      </add>
                    </add>
                  </add>
                </sub>
              </add>
              <sub>
                <time />
                <const value="1.5290495967184947" />
              </sub>
            </mul>
            <sub>
              <mul>
                <sin>
                  <const value="1.3711158796280285" />
                </sin>
                <sub>
                  <time />
                  <const value="1.5290495967184947" />
                </sub>
              </mul>
              <mul>
                <mul>
                  <div>
                    <const value="1.3463787191340486" />
                    <const value="1.354303545485959" />
                  </div>
                  <segment_id />
                </mul>
                <cos>
                  <pi />
                </cos>
              </mul>
            </sub>
          </sub>
          <cos>
            <mul>
              <div>
                <pi />
                <pi />
              </div>
              <add>
                <segment_id />
                <time />
              </add>
            </mul>
          </cos>
        </mul>
      </add>
    </horizontal>
    <vertical>
      <add>
        <cos>
          <add>
            <cos>
              <mul>
                <segment_id />
                <pi />
              </mul>
            </cos>
            <sin>
              <add>
                <add>
                  <segment_id />
                  <pi />
                </add>
                <const value="1.29310631449126" />
              </add>
            </sin>
          </add>
        </cos>
        <mul>
          <sub>
            <add>
              <sin>
                <const value="1.231638586573929" />
              </sin>
              <mul>
                <adf />
                <pi />
              </mul>
            </add>
            <cos>
              <adf />
            </cos>
          </sub>
          <sub>
            <sin>
              <mul>
                <segment_id />
                <pi />
              </mul>
            </sin>
            <div>
              <mul>
                <segment_id />
                <pi />
              </mul>
              <cos>
                <pi />
              </cos>
            </div>
          </sub>
        </mul>
      </add>
    </vertical>
  </genome>
  <genome version="2" fitness="178.7670029722144">
    <lrf orientation="114" range="84" threshold="242" />
    <horizontal>
      <add>
        <sin>
          <sub>
            <sub>
              <time />
              <pi />
            </sub>
            <segment_id />
          </sub>
        </sin>
        <mul>
          <sub>
            <mul>
              <add>
                <mul>
                  <time />
                  <cos>
                    <const value="0.3642556015385612" />
                  </cos>
                </mul>
                <sub>
                  <div>
                    <sin>
                      <const value="0.387029351809961" />
                    </sin>
                    <time />
                  </div>
                  <add>
                    <mul>
                      <add>
                        <mul>
                          <sub>
                            <const value="0.7682673773857054" />
                            <segment_id />
                          </sub>
                          <cos>
                            <const value="0.3642556015385612" />
                          </cos>
                        </mul>
                        <sub>
                          <time />
                          <add>
                            <mul>
                              <add>
                                <pi />
                                <pi />
                              </add>
                              <sub>
                                <segment_id />
                                <time />
                              </sub>
                            </mul>
                            <sin>
                              <pi />
                            </sin>
                          </add>
                        </sub>
                      </add>
                      <add>
                        <time />
                        <sin>
                          <time />
                        </sin>
                      </add>
                    </mul>
                    <add>
                      <sin>
                        <const value="0.33563683900089525" />
                      </sin>
                      <add>
                        <segment_id />
                        <sin>
                          <time />
                        </sin>
                      </add>
                    </add>
                  </add>
                </sub>
              </add>
              <mul>
                <segment_id />
                <pi />
              </mul>
            </mul>
            <sub>
              <mul>
                <sin>
                  <const value="1.3711158796280285" />
                </sin>
                <pi />
              </mul>
              <mul>
                <mul>
                  <div>
                    <const value="1.3463787191340486" />
                    <const value="1.354303545485959" />
                  </div>
                  <segment_id />
                </mul>
                <cos>
                  <pi />
                </cos>
              </mul>
            </sub>
          </sub>
          <cos>
            <add>
              <sin>
                <cos>
                  <sin>
                    <time />
                  </sin>
                </cos>
              </sin>
              <sub>
                <time />
                <segment_id />
              </sub>
            </add>
          </cos>
        </mul>
      </add>
    </horizontal>
    <vertical>
      <add>
        <sin>
          <segment_id />
        </sin>
        <sub>
          <time />
          <add>
            <adf />
            <adf />
          </add>
        </sub>
      </add>
    </vertical>
  </genome>
</genomes>
